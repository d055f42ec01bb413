//! The FMI 2.0 state machines of co-simulation (FMI 2.0, 4.2.4) and of model exchange
//! (3.2.3): the phases an instance goes through and, for every function, the phases it may be
//! called in. The two share the phases from instantiation to initialization and after
//! termination; between them a co-simulation instance steps (`StepComplete`, `StepFailed`),
//! a model-exchange one alternates between `EventMode` and `ContinuousTimeMode`. The functions
//! of one interface refuse an instance of the other (`FmuState::require`).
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
    /// Event Mode (after the first phases, so that their serialized codes stay): FMI 3.0
    /// co-simulation's, between `fmi3EnterEventMode` (or `fmi3ExitInitializationMode` with
    /// `eventModeUsed`) and `fmi3EnterStepMode`; model exchange's (FMI 2.0 and 3.0), after
    /// `fmi2ExitInitializationMode` or `fmi2EnterEventMode` and until
    /// `fmi2EnterContinuousTimeMode`, and their `fmi3` counterparts.
    EventMode,
    /// FMI 3.0 only: inside the importer's intermediate-update callback, during
    /// `fmi3DoStep`; only reads are allowed. Never in a saved FMU state.
    IntermediateUpdate,
    /// Model exchange (FMI 2.0 and 3.0): between `fmi2EnterContinuousTimeMode` and
    /// `fmi2EnterEventMode` (or `fmi2Terminate`), and their `fmi3` counterparts.
    ContinuousTimeMode,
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
            ContinuousTimeMode => "continuous-time mode",
        }
    }
}

/// Sets of phases a function is allowed in. (Event Mode and Continuous-Time Mode are
/// model exchange's; a co-simulation FMI 2.0 instance never enters them.)
pub const ANY: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
];
pub const ANY_BUT_ERROR: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    EventMode,
    ContinuousTimeMode,
    Terminated,
];
pub const INSTANTIATED: &[Phase] = &[Instantiated];
pub const INITIALIZATION: &[Phase] = &[InitializationMode];
pub const STEP_COMPLETE: &[Phase] = &[StepComplete];
/// `fmi2Terminate`.
pub const STEPPING: &[Phase] = &[StepComplete, StepFailed, EventMode, ContinuousTimeMode];
/// `fmi2GetXXX`: once values exist (initialization mode on).
pub const READABLE: &[Phase] = &[
    InitializationMode,
    StepComplete,
    StepFailed,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
];
/// `fmi2SetXXX`, `fmi2SetRealInputDerivatives`; each variable's causality narrows it further.
pub const SETTABLE: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
];
/// `fmi2GetRealOutputDerivatives`: once the drive exists.
pub const SIMULATED: &[Phase] = &[StepComplete, StepFailed, Terminated, Error];
/// `fmi2GetXXXStatus`.
pub const STATUS: &[Phase] = &[StepComplete, StepFailed, Terminated];
/// `fmi2NewDiscreteStates`, `fmi2EnterContinuousTimeMode`.
pub const EVENT_MODE: &[Phase] = &[EventMode];
/// `fmi2CompletedIntegratorStep`, `fmi2SetContinuousStates`.
pub const CONTINUOUS_TIME: &[Phase] = &[ContinuousTimeMode];
/// `fmi2SetTime`, `fmi2EnterEventMode`.
pub const EVENT_OR_CONTINUOUS: &[Phase] = &[EventMode, ContinuousTimeMode];
/// `fmi2GetDerivatives`, `fmi2GetEventIndicators`, `fmi2GetContinuousStates`,
/// `fmi2GetDirectionalDerivative` (model exchange).
pub const EVALUABLE: &[Phase] = &[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
];
/// `fmi2GetNominalsOfContinuousStates`.
pub const NOMINALS: &[Phase] = &[
    Instantiated,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
];
