//! The vehicle model's pieces (docs/vehicle.md), beside the drive of [`crate::model`]: the
//! rigid frame on four wheels and its static rest ([`frame`]), the unilateral Kelvin-Voigt
//! contact of a wheel with its rail ([`contact`]) and the rail-height profile read from a
//! track file ([`track`]).
//!
//! [`Vehicle`] is the whole model on the model boundary ([`crate::boundary::Model`]): its
//! event loop (`model`), outputs, variables, FMU-state checks and Model Exchange. The RailVehicle
//! FMU crate exports the FMI glue for it (docs/vehicle.md section 11).

#[cfg(test)]
mod cases;
pub mod contact;
pub mod decision;
pub mod events;
mod exchange;
pub mod forces;
pub mod frame;
mod memo;
mod model;
mod model_boundary;
pub mod outputs;
pub mod params;
mod peaks;
#[cfg(test)]
mod probe;
mod restore;
pub mod rhs;
pub mod support;
pub mod switching;
mod tangent;
pub mod track;
pub mod variables;

pub use model::{Vehicle, VehicleRamp};
pub use params::VehicleParams;
pub use rhs::VehicleInputs;

/// The wheels, in the order of every per-wheel array: front pair A (left A2, right A3), rear
/// pair B (left B2, right B3) (docs/vehicle.md section 1).
pub const WHEELS: [&str; 4] = ["A2", "A3", "B2", "B3"];

/// The rail each wheel runs on, in the order of [`WHEELS`]: wheel 2 of a group on the left
/// rail, wheel 3 on the right.
pub const RAILS: [crate::model::Wheel; 4] = {
    use crate::model::Wheel::{Left, Right};
    [Left, Right, Left, Right]
};
