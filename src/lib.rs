//! RailDrive: an FMI 2.0 co-simulation model of a rail vehicle's drive with a redundant
//! frictional constraint (rigid axle) and of the proposed cure (an ideal differential).
//!
//! - [`model`]: the physics, contact modes and the event-exact simulation ([`model::Drive`]).
//! - [`solver`]: the Dormand–Prince 5(4) integrator with dense output and root location.
//! - [`fmi`]: the FMI 2.0 C API; the only module that contains `unsafe`.

#![deny(unsafe_code)]

pub mod model;
pub mod solver;
