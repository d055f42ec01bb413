//! RailDrive: an FMI 2.0 and 3.0 FMU (co-simulation and model exchange) of a rail vehicle's
//! drive with a redundant frictional constraint (rigid axle) and of the proposed cure (an
//! ideal differential).
//!
//! This crate is the FMU binary: it exports the glue of [`raildrive_core`] for
//! [`model::Drive`]. The core's modules are re-exported under their own names, so that the
//! tests, benches and fuzz targets reach the model and the exports through one crate.

#![deny(unsafe_code)]

pub use raildrive_core::{boundary, glue, model, solver, vehicle};

/// The RailDrive FMU's C API: every `fmi2*` function for [`model::Drive`], and its GUID.
#[allow(unsafe_code)]
pub mod fmi {
    #[cfg(feature = "panic-probe")]
    pub use raildrive_core::glue::PANIC_PROBE;
    pub use raildrive_core::glue::types;
    raildrive_core::export_fmi2!(raildrive_core::model::Drive);
}

/// The RailDrive FMU's FMI 3.0 C API, in the same binary: every `fmi3*` function, for
/// [`model::Drive`], and its instantiation token.
#[allow(unsafe_code)]
pub mod fmi3 {
    pub use raildrive_core::glue::fmi3::types;
    raildrive_core::export_fmi3!(raildrive_core::model::Drive);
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
