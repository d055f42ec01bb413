//! The FMI 3.0 co-simulation state machine (FMI 3.0, 4.2): for every function, the phases
//! ([`Phase`], shared with FMI 2.0) it may be called in. Step Mode is FMI 2.0's
//! `StepComplete`; Event Mode and Intermediate Update Mode are FMI 3.0's own. As in FMI 2.0,
//! a refused call changes nothing, the phase included.

use crate::glue::phase::Phase::{self, *};

/// Everything but Intermediate Update Mode (the importer's callback may only read).
pub const ANY: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    EventMode,
    StepFailed,
    Terminated,
    Error,
];
/// `fmi3GetFMUState`: no state of a broken instance.
pub const ANY_BUT_ERROR: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    EventMode,
    StepFailed,
    Terminated,
];
pub const INSTANTIATED: &[Phase] = &[Instantiated];
pub const INITIALIZATION: &[Phase] = &[InitializationMode];
/// `fmi3DoStep`, `fmi3EnterEventMode`.
pub const STEP_MODE: &[Phase] = &[StepComplete];
/// `fmi3UpdateDiscreteStates`, `fmi3EnterStepMode`.
pub const EVENT_MODE: &[Phase] = &[EventMode];
/// `fmi3Terminate`.
pub const TERMINATE: &[Phase] = &[StepComplete, EventMode, StepFailed];
/// `fmi3GetXXX`: once values exist, and inside the intermediate-update callback.
pub const READABLE: &[Phase] = &[
    InitializationMode,
    StepComplete,
    EventMode,
    StepFailed,
    Terminated,
    Error,
    IntermediateUpdate,
];
/// `fmi3SetXXX`; each variable's causality narrows it further (parameters before
/// `fmi3ExitInitializationMode`, inputs in Step and Event Mode too).
pub const SETTABLE: &[Phase] = &[Instantiated, InitializationMode, StepComplete, EventMode];
/// `fmi3GetOutputDerivatives`: once the model exists.
pub const SIMULATED: &[Phase] = &[StepComplete, EventMode, StepFailed, Terminated, Error];
