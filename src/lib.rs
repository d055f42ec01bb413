//! RailDrive: an FMI 2.0 co-simulation model of a rail vehicle's drive with a redundant
//! frictional constraint (rigid axle) and of the proposed cure (an ideal differential).
//!
//! - [`model`]: the physics, contact modes and the event-exact simulation ([`model::Drive`]).
//! - [`solver`]: the Dormand–Prince 5(4) integrator with dense output and root location.
//! - [`fmi`]: the FMI 2.0 C API; the only module that contains `unsafe`.
//! - [`variables`]: the FMU's interface as data; [`description`] generates the model
//!   description from it.

#![deny(unsafe_code)]

pub mod description;
#[allow(unsafe_code)]
pub mod fmi;
mod fnv;
pub mod model;
pub mod solver;
pub mod variables;

/// The model description generated from [`variables`] at build time (by `build.rs`, with the
/// same [`description`] code); `tests/model_description.rs` compares it with the committed copy.
pub const MODEL_DESCRIPTION_XML: &str =
    include_str!(concat!(env!("OUT_DIR"), "/modelDescription.xml"));
