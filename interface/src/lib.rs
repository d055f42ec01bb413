//! An FMU's interface as data, for every model and FMI version the project builds.
//!
//! A model declares each of its variables once, as a [`Variable`]: name, type, causality,
//! unit, description, the rule a value must follow, and its binding ([`Access`]) to the
//! model's own quantity (a field of its parameters or inputs, an index into its real signals,
//! a function of the simulated model). Everything else is derived from that one table:
//! value references (the position in it), get and set in the FMI glue, the checks of
//! parameters and inputs ([`ModelInterface::validate_params`]), the model description
//! ([`fmi2::model_description`]) and its GUID, the README's variable table
//! ([`markdown::variable_table`]).
//!
//! Std only and free of every other crate of the workspace: the model, the glue and
//! `fmu-build` depend on it, it depends on none of them.
//!
//! - [`variable`]: one variable's declaration and what follows from it (type, causality,
//!   variability).
//! - [`interface`]: a model's whole interface: units, enumerations, log categories, default
//!   experiment, variables; look-up by name and value reference; validation.
//! - [`value`]: [`ValueError`] (a value that breaks its rule) and [`Num`] (numbers in messages).
//! - [`fmi2`]: the FMI 2.0 model description and its GUID.
//! - [`fmi3`]: the FMI 3.0 model description (from the same declarations) and its
//!   instantiation token.
//! - [`markdown`]: the variable table as Markdown, for the README.
//! - [`fnv`]: the 128-bit FNV-1a hash behind the GUID and the FMU-state checksum.

pub mod fmi2;
pub mod fmi3;
pub mod fnv;
pub mod interface;
pub mod markdown;
pub mod value;
pub mod variable;

pub use interface::{DefaultExperiment, EnumType, LogCategory, ModelInterface, Unit};
pub use value::{Num, Rule, ValueError};
pub use variable::{
    Access, Causality, Field, FmiType, Quantities, TextField, Variability, Variable,
};

#[cfg(test)]
mod tests;
