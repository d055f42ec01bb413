//! The drive model (MODEL.md): parameters, inputs, equations of motion, contact modes, and
//! [`Drive`], which simulates them with every mode change located as an event.

mod inputs;
mod num;
mod params;
mod signals;

pub use inputs::{InputRamp, Inputs};
pub use num::Num;
pub use params::{Mechanism, Params, ValueError};
pub use signals::{EventKind, ModeEvent, Signal, Wheel};
mod drive;

pub use drive::{AdvanceError, Drive, Settings};
mod dynamics;
mod modes;
mod peaks;
