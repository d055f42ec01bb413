//! How numbers appear in messages.

use std::fmt;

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
    use super::Num;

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
}
