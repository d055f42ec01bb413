//! RailVehicle: an FMI 2.0 and 3.0 FMU of the paper's whole rail vehicle, with its two
//! redundancies: a rigid frame on four unilateral wheel contacts (the wheel loads are
//! statically indeterminate) and two drive groups with a redundant frictional constraint each
//! (RailDrive's drive). The physics is docs/vehicle.md; the model is
//! [`raildrive_core::vehicle::Vehicle`].
//!
//! This crate is the FMU binary: it exports the glue of [`raildrive_core`] for the vehicle,
//! as the `raildrive` crate does for the drive (a binary exports each `fmi2*` / `fmi3*` name
//! once, so each FMU is a crate of its own over the same core).

#![deny(unsafe_code)]

use raildrive_core::glue;
pub use raildrive_core::vehicle::Vehicle;

/// The RailVehicle FMU's C API: every `fmi2*` function for [`Vehicle`], and its GUID.
#[allow(unsafe_code)]
pub mod fmi {
    pub use raildrive_core::glue::types;
    raildrive_core::export_fmi2!(raildrive_core::vehicle::Vehicle);
}

/// The RailVehicle FMU's FMI 3.0 C API, in the same binary: every `fmi3*` function for
/// [`Vehicle`], and its instantiation token.
#[allow(unsafe_code)]
pub mod fmi3 {
    pub use raildrive_core::glue::fmi3::types;
    raildrive_core::export_fmi3!(raildrive_core::vehicle::Vehicle);
}

/// The FMI 2.0 model description of the RailVehicle FMU, generated from its variable
/// declarations (core/src/vehicle/variables.rs); `railvehicle/tests/model_description.rs`
/// compares it with the committed copy.
pub fn model_description() -> fmu_interface::fmi2::Generated {
    glue::fmi2_description::<Vehicle>()
}

/// The FMI 3.0 model description of the RailVehicle FMU, from the same declarations.
pub fn model_description_fmi3() -> fmu_interface::fmi3::Generated {
    glue::fmi3::fmi3_description::<Vehicle>()
}
