//! The FMI 2.0 co-simulation state machine (FMI 2.0, 4.2.4): the phases an instance goes
//! through and, for every function, the phases it may be called in.
//!
//! An `fmi2Error` that rejects a call (bad argument, illegal call sequence, invalid value)
//! leaves the instance exactly as it was, phase included, so the importer may go on; that is
//! more forgiving than the standard requires, and `fmi2SetFMUstate`, `fmi2Reset` and
//! `fmi2FreeInstance` work as it demands. The `Error` phase is entered only when the
//! instance's own consistency is in doubt: a panic inside the FMU (a bug) was caught. The
//! `Fatal` phase is never entered: instances share nothing, so no failure of one can corrupt
//! another.

use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    /// After `fmi2Instantiate` or `fmi2Reset`: parameters and start inputs may be set.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Initialized and between steps (the standard's "stepComplete").
    StepComplete,
    /// `fmi2DoStep` returned `fmi2Discard`: restore a state, reset or terminate.
    StepFailed,
    /// After `fmi2Terminate`: outputs may still be read.
    Terminated,
    /// A panic was caught: only reads, state restore, reset and free.
    Error,
    /// FMI 3.0 only (after the FMI 2.0 phases, so that their serialized codes stay): Event
    /// Mode, between `fmi3EnterEventMode` (or `fmi3ExitInitializationMode` with
    /// `eventModeUsed`) and `fmi3EnterStepMode`.
    EventMode,
    /// FMI 3.0 only: inside the importer's intermediate-update callback, during
    /// `fmi3DoStep`; only reads are allowed. Never in a saved FMU state.
    IntermediateUpdate,
}

use Phase::*;

impl Phase {
    pub fn name(self) -> &'static str {
        match self {
            Instantiated => "instantiated",
            InitializationMode => "initialization mode",
            StepComplete => "step complete",
            StepFailed => "step failed",
            Terminated => "terminated",
            Error => "error",
            EventMode => "event mode",
            IntermediateUpdate => "intermediate update mode",
        }
    }
}

/// Sets of phases a function is allowed in.
pub const ANY: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
pub const ANY_BUT_ERROR: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
];
pub const INSTANTIATED: &[Phase] = &[Instantiated];
pub const INITIALIZATION: &[Phase] = &[InitializationMode];
pub const STEP_COMPLETE: &[Phase] = &[StepComplete];
/// `fmi2Terminate`.
pub const STEPPING: &[Phase] = &[StepComplete, StepFailed];
/// `fmi2GetXXX`: once values exist (initialization mode on).
pub const READABLE: &[Phase] = &[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
];
/// `fmi2SetXXX`, `fmi2SetRealInputDerivatives`; each variable's causality narrows it further.
pub const SETTABLE: &[Phase] = &[Instantiated, InitializationMode, StepComplete];
/// `fmi2GetRealOutputDerivatives`: once the drive exists.
pub const SIMULATED: &[Phase] = &[StepComplete, StepFailed, Terminated, Error];
/// `fmi2GetXXXStatus`.
pub const STATUS: &[Phase] = &[StepComplete, StepFailed, Terminated];
