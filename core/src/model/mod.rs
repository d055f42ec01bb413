//! The drive model (docs/model.md): parameters, inputs, equations of motion, contact modes, and
//! [`Drive`], which simulates them with every mode change located as an event.

mod drive;
pub(crate) mod dynamics;
mod exchange;
mod inputs;
mod modes;
pub(crate) mod outputs;
mod params;
pub(crate) mod peaks;
mod restore;
mod signals;
mod tangent;
pub mod variables;

pub use crate::boundary::{AdvanceError, Model, Settings};
pub use drive::Drive;
pub use fmu_interface::{Num, ValueError};
pub use inputs::{InputRamp, Inputs};
pub use params::{Mechanism, Params};
pub use signals::{EventKind, ModeEvent, Signal, Wheel};
