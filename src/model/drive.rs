//! [`Drive`]: parameters, state and solver in one plain-data value.

use super::{InputRamp, Inputs, ModeEvent, Params, Signal, ValueError, Wheel};
use serde::{Deserialize, Serialize};
use std::fmt;

/// Solver settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Settings {
    /// Relative tolerance of the step control (the FMU's `tolerance`).
    pub rel_tol: f64,
    /// Internal steps one `advance_to` may take before it gives up with
    /// [`AdvanceError::StepLimit`]; bounds the time of every call.
    pub max_steps_per_advance: u64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings { rel_tol: 1e-6, max_steps_per_advance: 2_000_000 }
    }
}

/// Why an advance stopped short. The drive stays valid at [`Drive::time`], the last time it
/// reached.
#[derive(Clone, Debug, PartialEq)]
pub enum AdvanceError {
    /// `t` is before the current time, not finite, or past the stop time.
    BadTarget { target: f64, now: f64, reason: &'static str },
    /// The step limit of [`Settings::max_steps_per_advance`] was reached.
    StepLimit { reached: f64, steps: u64 },
    /// The step size fell below what the time's resolution allows (a stiff or singular case).
    StepSizeUnderflow { reached: f64, step: f64 },
    /// The solution stopped being finite.
    NonFinite { reached: f64 },
    /// The inputs given for the advance are invalid.
    BadInput(ValueError),
}

impl fmt::Display for AdvanceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AdvanceError::BadTarget { target, now, reason } => {
                write!(f, "cannot advance from t = {now} to t = {target}: {reason}")
            }
            AdvanceError::StepLimit { reached, steps } => write!(
                f,
                "internal step limit of {steps} steps reached at t = {reached}"
            ),
            AdvanceError::StepSizeUnderflow { reached, step } => {
                write!(f, "step size {step} s too small at t = {reached}")
            }
            AdvanceError::NonFinite { reached } => {
                write!(f, "solution is no longer finite at t = {reached}")
            }
            AdvanceError::BadInput(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for AdvanceError {}

/// The simulated drive: parameters, inputs, continuous state, contact modes, counters and the
/// solver's own state, all plain data. `Clone` it (or serialize it with serde) to save a state;
/// restoring the copy and repeating an advance reproduces the result bit for bit.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Drive {
    _todo: (),
}

impl Drive {
    /// A drive at rest with untwisted shafts at time `t0`, with the given start inputs.
    /// `stop_time`, when given, is a horizon the integrator never steps past.
    pub fn new(
        params: Params,
        inputs: Inputs,
        settings: Settings,
        t0: f64,
        stop_time: Option<f64>,
    ) -> Result<Drive, ValueError> {
        let _ = (params, inputs, settings, t0, stop_time);
        todo!()
    }

    /// Advances to `t` with the inputs `ramp` (value at the current time, constant slope).
    /// Every mode change on the way is passed to `on_event` at the time it happens.
    pub fn advance_to(
        &mut self,
        t: f64,
        ramp: &InputRamp,
        on_event: &mut dyn FnMut(&ModeEvent),
    ) -> Result<(), AdvanceError> {
        let _ = (t, ramp, on_event);
        todo!()
    }

    /// Current time.
    pub fn time(&self) -> f64 {
        todo!()
    }
    pub fn params(&self) -> &Params {
        todo!()
    }
    pub fn settings(&self) -> &Settings {
        todo!()
    }
    /// The inputs in effect now.
    pub fn inputs(&self) -> Inputs {
        todo!()
    }
    /// A real output or local at the current time.
    pub fn real(&self, s: Signal) -> f64 {
        let _ = s;
        todo!()
    }
    /// The first time derivative of `s` at the current time, where it is defined (not for the
    /// peaks, and not at an instant where the signal jumps).
    pub fn derivative(&self, s: Signal) -> Option<f64> {
        let _ = s;
        todo!()
    }
    /// Contact mode of a wheel: 0 stick, +1 skid (v_i0 > 0), -1 spin (v_i0 < 0).
    pub fn mode(&self, w: Wheel) -> i32 {
        let _ = w;
        todo!()
    }
    /// Number of stick -> slip transitions of a wheel so far.
    pub fn slips(&self, w: Wheel) -> u32 {
        let _ = w;
        todo!()
    }
    /// True while the vehicle is held at rest (v = 0 kept by the constraints).
    pub fn at_rest(&self) -> bool {
        todo!()
    }
    /// Checks a deserialized drive before it is used: parameters valid, every number finite,
    /// modes consistent with the state. A foreign or tampered state is refused here.
    pub fn validate(&self) -> Result<(), ValueError> {
        todo!()
    }
}
