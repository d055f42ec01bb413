//! A model's whole interface: what its model description states besides the variables, and
//! the variables themselves.

use crate::value::ValueError;
use crate::variable::{Access, Causality, Quantities, Variable};

/// A unit with its SI base-unit exponents (kg, m, s, rad) and display units.
pub struct Unit {
    pub name: &'static str,
    pub base: &'static [(&'static str, i32)],
    /// Display units as (name, factor): display value = factor * value.
    pub display: &'static [(&'static str, f64)],
}

/// An enumeration type: its name and items (name, value, description).
pub struct EnumType {
    pub name: &'static str,
    pub items: &'static [(&'static str, i32, &'static str)],
}

impl EnumType {
    /// "1 (rigid_axle) or 2 (differential)", for messages.
    pub fn choices(&self) -> String {
        let items: Vec<String> = self
            .items
            .iter()
            .map(|(name, value, _)| format!("{value} ({name})"))
            .collect();
        match items.split_last() {
            Some((last, [])) => last.clone(),
            Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
            None => String::new(),
        }
    }
}

/// A log category: name and description.
pub struct LogCategory {
    pub name: &'static str,
    pub description: &'static str,
}

/// The `DefaultExperiment`.
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: f64,
    pub step_size: f64,
}

/// Everything a model declares about its interface.
pub struct ModelInterface<Q: Quantities> {
    /// `modelName` and `modelIdentifier`.
    pub name: &'static str,
    pub description: &'static str,
    /// The model's version (the crate's).
    pub version: &'static str,
    pub units: &'static [Unit],
    pub enumerations: &'static [&'static EnumType],
    pub log_categories: &'static [LogCategory],
    pub experiment: DefaultExperiment,
    /// In value-reference order: a variable's value reference is its index.
    pub variables: &'static [Variable<Q>],
    /// The number of event indicators (Model Exchange): the model's switching functions.
    pub event_indicators: usize,
    /// The parameters and inputs the start values are taken from.
    pub default_params: fn() -> Q::Params,
    pub default_inputs: fn() -> Q::Inputs,
}

impl<Q: Quantities> ModelInterface<Q> {
    /// The variable with value reference `vr`, if any.
    #[inline]
    pub fn by_reference(&self, vr: u32) -> Option<&Variable<Q>> {
        self.variables.get(vr as usize)
    }

    /// The value reference and variable named `name`, if any.
    pub fn by_name(&self, name: &str) -> Option<(u32, &Variable<Q>)> {
        let vr = self.variables.iter().position(|v| v.name == name)?;
        Some((vr as u32, &self.variables[vr]))
    }

    /// The variables of one causality, with their value references.
    pub fn of(&self, c: Causality) -> impl Iterator<Item = (u32, &Variable<Q>)> {
        self.variables
            .iter()
            .enumerate()
            .filter(move |(_, v)| v.causality() == c)
            .map(|(i, v)| (i as u32, v))
    }

    /// The continuous states in state-vector order: entry k is (value reference of state k,
    /// value reference of its derivative), from the [`Access::Derivative`] declarations.
    /// Panics if a derivative names no variable or the states are not 0, 1, ... in order:
    /// every test that generates a description then fails.
    pub fn continuous_states(&self) -> Vec<(u32, u32)> {
        let mut states = Vec::new();
        for (vr, v) in self.variables.iter().enumerate() {
            if let Access::Derivative { state, of } = v.access {
                assert_eq!(
                    state,
                    states.len(),
                    "derivative {} out of state-vector order",
                    v.name
                );
                let (of_vr, _) = self
                    .by_name(of)
                    .unwrap_or_else(|| panic!("{} is the derivative of unknown {of:?}", v.name));
                states.push((of_vr, vr as u32));
            }
        }
        states
    }

    /// Every Real parameter under its rule, in table order.
    pub fn validate_params(&self, p: &Q::Params) -> Result<(), ValueError> {
        for v in self.variables {
            if let Access::Parameter(f) = &v.access {
                v.rule.check(v.name, (f.get)(p))?;
            }
        }
        Ok(())
    }

    /// Every input value under its rule, in table order.
    pub fn validate_inputs(&self, u: &Q::Inputs) -> Result<(), ValueError> {
        for v in self.variables {
            if let Access::Input(f) = &v.access {
                v.rule.check(v.name, (f.get)(u))?;
            }
        }
        Ok(())
    }

    /// Input slopes: they only need to be finite.
    pub fn validate_slopes(&self, slope: &Q::Inputs) -> Result<(), ValueError> {
        for v in self.variables {
            if let Access::Input(f) = &v.access {
                let x = (f.get)(slope);
                if !x.is_finite() {
                    // (The name is formatted only here: a valid slope costs no allocation.)
                    crate::Rule::FINITE.check(format!("der({})", v.name), x)?;
                }
            }
        }
        Ok(())
    }

    /// The first Real parameter that is not finite (a set never lets one in; a decoded state
    /// might).
    pub fn non_finite_param(&self, p: &Q::Params) -> Option<&'static str> {
        self.variables.iter().find_map(|v| match &v.access {
            Access::Parameter(f) if !(f.get)(p).is_finite() => Some(v.name),
            _ => None,
        })
    }
}
