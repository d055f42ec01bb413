//! Values that break their rules, and how numbers appear in messages.

use std::borrow::Cow;
use std::fmt;

/// What a parameter's or input's value must satisfy, with the words a message gives for it.
/// Every rule also requires a finite number.
#[derive(Clone, Copy)]
pub struct Rule {
    /// The predicate on finite values.
    pub ok: fn(f64) -> bool,
    /// How a message states it: "must be > 0".
    pub text: &'static str,
}

impl Rule {
    /// Any finite number.
    pub const FINITE: Rule = Rule {
        ok: |_| true,
        text: "must be a finite number",
    };
    pub const POSITIVE: Rule = Rule {
        ok: |v| v > 0.0,
        text: "must be > 0",
    };
    pub const NON_NEGATIVE: Rule = Rule {
        ok: |v| v >= 0.0,
        text: "must be >= 0",
    };

    /// `value` under this rule, for the variable `name`.
    pub fn check(&self, name: impl Into<Cow<'static, str>>, value: f64) -> Result<(), ValueError> {
        let rule = if !value.is_finite() {
            Rule::FINITE.text
        } else if (self.ok)(value) {
            return Ok(());
        } else {
            self.text
        };
        Err(ValueError {
            name: name.into(),
            value,
            text: None,
            rule: rule.into(),
        })
    }
}

impl fmt::Debug for Rule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Rule({:?})", self.text)
    }
}

/// A value that breaks a rule: names the variable, its value and the rule.
#[derive(Clone, Debug, PartialEq)]
pub struct ValueError {
    pub name: Cow<'static, str>,
    pub value: f64,
    /// The value as a message shows it when it is not a number (a String variable's text,
    /// quoted); `value` is then NaN.
    pub text: Option<String>,
    pub rule: Cow<'static, str>,
}

impl ValueError {
    /// The String variable `name` whose value `text` breaks a rule, for the reason `rule`.
    pub fn of_string(name: impl Into<Cow<'static, str>>, text: &str, rule: String) -> ValueError {
        ValueError {
            name: name.into(),
            value: f64::NAN,
            text: Some(format!("'{text}'")),
            rule: rule.into(),
        }
    }
}

impl fmt::Display for ValueError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.text {
            Some(text) => write!(f, "{} = {text} is invalid: {}", self.name, self.rule),
            None => write!(
                f,
                "{} = {} is invalid: {}",
                self.name,
                Num(self.value),
                self.rule
            ),
        }
    }
}

impl std::error::Error for ValueError {}

/// `x` for a message: the shortest digits that read back as `x`, positional for
/// 1e-5 <= |x| < 1e15 (and for zero, the infinities and NaN), in exponent form outside, so
/// that 1e-300 is not three hundred digits long nor 1e308 309.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || !a.is_finite() || (1e-5..1e15).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extreme_magnitudes_take_the_exponent_form_and_read_back() {
        let shown = |x: f64| Num(x).to_string();
        assert_eq!(shown(103000.0), "103000");
        assert_eq!(shown(-0.25), "-0.25");
        assert_eq!(shown(1e-5), "0.00001");
        assert_eq!(shown(0.0), "0");
        assert_eq!(shown(f64::NEG_INFINITY), "-inf");
        assert_eq!(shown(f64::NAN), "NaN");
        assert_eq!(shown(1e308), "1e308");
        assert_eq!(shown(-1e-300), "-1e-300");
        assert_eq!(shown(1e15), "1e15");
        assert_eq!(shown(5.972887158420601e-300), "5.972887158420601e-300");
        assert_eq!(shown(4.9e-324), "5e-324");
        for x in [
            1e308,
            5.972887158420601e-300,
            1.4019633517142665e44,
            9.99e-6,
            123.456,
        ] {
            assert_eq!(shown(x).parse::<f64>(), Ok(x));
        }
    }

    #[test]
    fn a_rule_names_the_variable_the_value_and_why() {
        assert_eq!(Rule::POSITIVE.check("J1", 1.0), Ok(()));
        let e = Rule::POSITIVE.check("J1", -1.0).unwrap_err();
        assert_eq!(e.to_string(), "J1 = -1 is invalid: must be > 0");
        let e = Rule::NON_NEGATIVE.check("P2", f64::NAN).unwrap_err();
        assert_eq!(
            e.to_string(),
            "P2 = NaN is invalid: must be a finite number"
        );
        assert!(Rule::FINITE.check("x", f64::INFINITY).is_err());
    }

    #[test]
    fn a_string_value_is_shown_quoted() {
        let e = ValueError::of_string("track", "a b.csv", "line 3: not a number".into());
        assert_eq!(
            e.to_string(),
            "track = 'a b.csv' is invalid: line 3: not a number"
        );
        assert!(e.value.is_nan());
    }
}
