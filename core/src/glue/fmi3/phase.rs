//! The FMI 3.0 state machines of co-simulation (FMI 3.0, 4.2) and model exchange (3.2): for
//! every function, the phases ([`Phase`], shared with FMI 2.0) it may be called in. Step Mode
//! is FMI 2.0's `StepComplete`; Event Mode is shared by co-simulation with `eventModeUsed` and
//! model exchange, Continuous-Time Mode is model exchange's, Intermediate Update Mode
//! co-simulation's. A co-simulation instance never enters Continuous-Time Mode, a
//! model-exchange one never Step Mode; the functions of one interface refuse an instance of the
//! other (`FmuState::require`). As in FMI 2.0, a refused call changes nothing, the phase
//! included.

use crate::glue::phase as fmi2;
use crate::glue::phase::Phase::{self, *};

/// Everything but Intermediate Update Mode (the importer's callback may only read).
pub const ANY: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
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
    ContinuousTimeMode,
    StepFailed,
    Terminated,
];
pub const INSTANTIATED: &[Phase] = &[Instantiated];
pub const INITIALIZATION: &[Phase] = &[InitializationMode];
/// `fmi3DoStep`.
pub const STEP_MODE: &[Phase] = &[StepComplete];
/// `fmi3EnterEventMode`: from Step Mode (co-simulation with `eventModeUsed`) or
/// Continuous-Time Mode (model exchange).
pub const STEP_OR_CONTINUOUS: &[Phase] = &[StepComplete, ContinuousTimeMode];
/// `fmi3UpdateDiscreteStates`, `fmi3EnterStepMode`, `fmi3EnterContinuousTimeMode`.
pub const EVENT_MODE: &[Phase] = &[EventMode];
/// `fmi3Terminate`.
pub const TERMINATE: &[Phase] = &[StepComplete, EventMode, ContinuousTimeMode, StepFailed];
/// `fmi3GetXXX`: once values exist, and inside the intermediate-update callback.
pub const READABLE: &[Phase] = &[
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
    StepFailed,
    Terminated,
    Error,
    IntermediateUpdate,
];
/// `fmi3SetXXX` (FMI 2.0's set); each variable's causality narrows it further (parameters
/// before `fmi3ExitInitializationMode`, inputs in Step, Event and Continuous-Time Mode too).
pub const SETTABLE: &[Phase] = fmi2::SETTABLE;
/// `fmi3GetOutputDerivatives` (co-simulation): once the model exists.
pub const SIMULATED: &[Phase] = &[StepComplete, EventMode, StepFailed, Terminated, Error];
/// `fmi3SetContinuousStates`, `fmi3CompletedIntegratorStep`.
pub const CONTINUOUS_TIME: &[Phase] = &[ContinuousTimeMode];
/// `fmi3SetTime`.
pub const EVENT_OR_CONTINUOUS: &[Phase] = &[EventMode, ContinuousTimeMode];
/// `fmi3GetContinuousStateDerivatives`, `fmi3GetEventIndicators`, `fmi3GetContinuousStates`,
/// `fmi3GetDirectionalDerivative` of model exchange: from Initialization Mode on (FMI 2.0's
/// set).
pub const EVALUABLE: &[Phase] = fmi2::EVALUABLE;
/// `fmi3GetNominalsOfContinuousStates`: from instantiation on (FMI 2.0's set).
pub const NOMINALS: &[Phase] = fmi2::NOMINALS;
/// `fmi3GetNumberOfContinuousStates`, `fmi3GetNumberOfEventIndicators`: constants, in every
/// state but Intermediate Update Mode.
pub const COUNTS: &[Phase] = ANY;
