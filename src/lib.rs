//! RailDrive: an FMI 2.0 co-simulation model of a rail vehicle's drive with a redundant
//! frictional constraint (rigid axle) and of the proposed cure (an ideal differential).
//!
//! The layers, each using only the ones below it (README "Layout"):
//! - [`fmi`]: the exported C API of this binary: the glue instantiated for [`model::Drive`].
//! - [`glue`]: the FMI 2.0 glue, generic over [`boundary::Model`]: state machine, pointer
//!   registry, logging, get/set by value reference, FMU state and its serialization; the only
//!   module with `unsafe` besides the exports.
//! - [`boundary`]: what the glue asks of a model.
//! - [`model`]: the drive's physics, contact modes, event-exact simulation and its variable
//!   declarations ([`model::variables`]).
//! - [`solver`]: the Dormand–Prince 5(4) integrator with dense output and root location.
//!
//! The interface crate [`fmu_interface`] (variable declarations, model-description writer,
//! GUID) is used by all of them and uses none.

#![deny(unsafe_code)]

pub mod boundary;
#[allow(unsafe_code)]
pub mod glue;
pub mod model;
pub mod solver;
pub mod vehicle;

/// The RailDrive FMU's C API: every `fmi2*` function for [`model::Drive`], and its GUID.
#[allow(unsafe_code)]
pub mod fmi {
    #[cfg(feature = "panic-probe")]
    pub use crate::glue::PANIC_PROBE;
    pub use crate::glue::types;
    crate::export_fmi2!(crate::model::Drive);
}

/// The RailDrive FMU's FMI 3.0 C API, in the same binary: every `fmi3*` function a
/// co-simulation FMU exports, for [`model::Drive`], and its instantiation token.
#[allow(unsafe_code)]
pub mod fmi3 {
    pub use crate::glue::fmi3::types;
    crate::export_fmi3!(crate::model::Drive);
}

/// The FMI 2.0 model description of the RailDrive FMU, generated from its variable
/// declarations; `tests/model_description.rs` compares it with the committed copy.
pub fn model_description() -> fmu_interface::fmi2::Generated {
    glue::fmi2_description::<model::Drive>()
}

/// The FMI 3.0 model description of the RailDrive FMU, from the same declarations.
pub fn model_description_fmi3() -> fmu_interface::fmi3::Generated {
    glue::fmi3::fmi3_description::<model::Drive>()
}
