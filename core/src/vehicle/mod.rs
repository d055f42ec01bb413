//! The vehicle model's pieces (docs/vehicle.md), beside the drive of [`crate::model`]: the
//! rigid frame on four wheels and its static rest ([`frame`]), the unilateral Kelvin-Voigt
//! contact of a wheel with its rail ([`contact`]) and the rail-height profile read from a
//! track file ([`track`]).
//!
//! Not yet here (issue #12, docs/vehicle.md section 11): the vehicle's event loop on the
//! model boundary, its variables and its FMU. These modules hold what that loop will
//! evaluate, each checked on its own against the exact results of docs/vehicle.md.

pub mod contact;
pub mod decision;
pub mod forces;
pub mod frame;
pub mod rhs;
pub mod simulate;
pub mod support;
pub mod switching;
pub mod track;

/// The wheels, in the order of every per-wheel array: front pair A (left A2, right A3), rear
/// pair B (left B2, right B3) (docs/vehicle.md section 1).
pub const WHEELS: [&str; 4] = ["A2", "A3", "B2", "B3"];

/// The rail each wheel runs on, in the order of [`WHEELS`]: wheel 2 of a group on the left
/// rail, wheel 3 on the right.
pub const RAILS: [crate::model::Wheel; 4] = {
    use crate::model::Wheel::{Left, Right};
    [Left, Right, Left, Right]
};
