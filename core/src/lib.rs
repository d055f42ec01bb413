//! The core of the RailDrive FMUs: the models, their solver and the FMI glue generic over
//! them. It exports no C symbol: each FMU crate (`raildrive` at the workspace root for the
//! drive, `railvehicle` for the whole vehicle) instantiates the glue for its one model with
//! [`export_fmi2!`] and [`export_fmi3!`], since an FMU binary exports each `fmi2*` / `fmi3*`
//! name once.
//!
//! The layers, each using only the ones below it (README "Layout"):
//! - [`glue`]: the FMI 2.0 and 3.0 glue, generic over [`boundary::Model`]: state machines,
//!   pointer registry, logging, get/set by value reference, FMU state and its serialization;
//!   the only module with `unsafe`.
//! - [`boundary`]: what the glue asks of a model.
//! - [`model`]: the drive's physics, contact modes, event-exact simulation and its variable
//!   declarations ([`model::variables`]).
//! - [`vehicle`]: the whole vehicle (frame, track, two drive groups) on the drive's physics.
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
