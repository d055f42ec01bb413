//! The `fmi3*` functions of an FMI 3.0 co-simulation FMU, as Rust functions generic over the
//! model; [`export_fmi3!`](crate::export_fmi3) exports them under their C names: every
//! function of `fmi3Functions.h`, the Model Exchange and Scheduled Execution ones included
//! (fmpy 0.3.32 loads all of them, whatever the interface type).
//!
//! Every function that takes an instance goes through [`guarded`], as in FMI 2.0: the pointer
//! must be a live FMI 3.0 instance of this binary, the phase one the function is allowed in,
//! panics are caught and put the instance in the error phase, errors are logged with the
//! function's name. The functions of interface types and features the FMU does not have
//! (Model Exchange, Scheduled Execution, clocks, configuration mode, derivatives, per-element
//! dependencies, `fmi3EvaluateDiscreteStates`) are exported and refuse with a logged message.
//!
//! `fmi3DoStep` calls the importer's intermediate-update callback at every event inside the
//! step; the importer may read outputs from it (re-entering the FMU), so no Rust reference to
//! the instance lives across that call (see [`fmi3DoStep`]).

#![allow(non_snake_case, non_upper_case_globals)] // the C API's own names

use super::phase::{
    ANY, ANY_BUT_ERROR, EVENT_MODE, INITIALIZATION, INSTANTIATED, READABLE, SETTABLE, SIMULATED,
    STEP_MODE, TERMINATE,
};
use super::types::*;
use super::{Instance3, VERSION, in_fmi3_words, instantiation_token};
use crate::boundary::{Model, Reached};
use crate::glue::exports::{
    array, array_mut, fmu_state_in, get_strings, out, panic_message, set_strings, store_state_in,
    string,
};
use crate::glue::fmu_state::FmuState;
use crate::glue::logger::{Category, Logger, Sink};
use crate::glue::phase::Phase;
use crate::glue::registry::{INSTANCES3, STATES3};
use crate::glue::{Error, Outcome, Result, snapshot};
use fmu_interface::Num;
use fmu_interface::fmi3::time_value_reference;
use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr;

/// Runs `body` on the instance `c` if `c` is a live FMI 3.0 instance in one of the `allowed`
/// phases. `body` gets the raw pointer: [`fmi3DoStep`] must not hold a reference across the
/// importer's callback; every other function goes through [`with`].
fn guarded<M: Model>(
    c: fmi3Instance,
    function: &str,
    allowed: &[Phase],
    body: impl FnOnce(*mut Instance3<M>) -> Result<Outcome>,
) -> fmi3Status {
    if !INSTANCES3.contains(c) {
        // Not an FMI 3.0 instance of this binary (null, freed, foreign or FMI 2.0): there is
        // no logger to use.
        return fmi3Error;
    }
    let p = c.cast::<Instance3<M>>();
    // SAFETY: registered pointers come from `Box::into_raw` in fmi3InstantiateCoSimulation and
    // are removed before the box is freed; the reference ends with this statement.
    let phase = unsafe { &*p }.state.phase;
    if !allowed.contains(&phase) {
        let message = format!(
            "{function}: illegal call sequence: not allowed in {}",
            phase_words(phase)
        );
        // SAFETY: as above.
        unsafe { &*p }.logger.log(Category::StatusError, &message);
        return fmi3Error;
    }
    let result = catch_unwind(AssertUnwindSafe(|| body(p)));
    // SAFETY: as above; the body's references have ended (the instance cannot be freed inside
    // it: fmi3FreeInstance refuses in intermediate update mode).
    let instance = unsafe { &mut *p };
    match result {
        Ok(Ok(Outcome::Ok)) => fmi3OK,
        Ok(Ok(Outcome::Discard(message))) => {
            let message = in_fmi3_words(&format!("{function}: {message}"));
            instance.logger.log(Category::StatusDiscard, &message);
            fmi3Discard
        }
        Ok(Err(Error(message))) => {
            let message = in_fmi3_words(&format!("{function}: {message}"));
            instance.logger.log(Category::StatusError, &message);
            fmi3Error
        }
        Err(payload) => {
            instance.state.phase = Phase::Error;
            let message = format!(
                "{function}: internal error: {}; the instance is in the error state: restore an \
                 FMU state (fmi3SetFMUState), reset it (fmi3Reset) or free it",
                panic_message(payload.as_ref())
            );
            instance.logger.log(Category::StatusError, &message);
            fmi3Error
        }
    }
}

/// The FMI 3.0 name of a phase, for messages.
fn phase_words(phase: Phase) -> &'static str {
    match phase {
        Phase::Instantiated => "the instantiated state",
        Phase::InitializationMode => "initialization mode",
        Phase::StepComplete => "step mode",
        Phase::EventMode => "event mode",
        Phase::StepFailed => {
            "step mode after a discarded step (restore a state, reset or terminate)"
        }
        Phase::Terminated => "the terminated state",
        Phase::Error => "the error state",
        Phase::IntermediateUpdate => {
            "intermediate update mode (inside the intermediate-update callback only fmi3GetXXX \
             is allowed)"
        }
        // (FMI 2.0 model exchange's only: an FMI 3.0 instance never enters it.)
        Phase::ContinuousTimeMode => "continuous-time mode",
    }
}

/// [`guarded`] with the instance as a reference, for every function that calls no callback.
fn with<M: Model>(
    c: fmi3Instance,
    function: &str,
    allowed: &[Phase],
    body: impl FnOnce(&mut Instance3<M>) -> Result<Outcome>,
) -> fmi3Status {
    // SAFETY: `guarded` passes a live, registered instance and holds no reference meanwhile.
    guarded::<M>(c, function, allowed, |p| body(unsafe { &mut *p }))
}

/// The FMI 3.0 type name of the variable `vr` (the independent variable `time` included).
fn type_name<M: Model>(vr: u32) -> Option<&'static str> {
    if vr == time_value_reference(M::interface()) {
        return Some("Float64");
    }
    M::interface()
        .by_reference(vr)
        .map(|v| v.fmi_type().fmi3_name())
}

/// Checks that every `vrs` names a variable of FMI 3.0 type `ty` ("unknown value reference",
/// "... is of type X, not Y" otherwise). For the types that have no variables at all, any
/// reference is an error.
fn check_types<M: Model>(vrs: &[u32], ty: &'static str) -> Result<()> {
    for &vr in vrs {
        match type_name::<M>(vr) {
            Some(t) if t == ty => {}
            None => return Err(Error(format!("unknown value reference {vr}"))),
            Some(t) => {
                let name = M::interface().by_reference(vr).map_or("time", |v| v.name);
                let hint = if t == "Enumeration" {
                    " (FMI 3.0 reads and writes Enumerations with fmi3GetInt64 / fmi3SetInt64)"
                } else {
                    ""
                };
                return Err(Error(format!(
                    "{name} (value reference {vr}) is of type {t}, not {ty}{hint}"
                )));
            }
        }
    }
    Ok(())
}

/// Scalar variables only: `nValues` must equal `nValueReferences`.
fn check_counts(nvr: usize, n_values: usize) -> Result<()> {
    if nvr != n_values {
        return Err(Error(format!(
            "nValues = {n_values} differs from nValueReferences = {nvr}: every variable of this \
             FMU is a scalar"
        )));
    }
    Ok(())
}

fn unsupported(what: &str) -> Result<Outcome> {
    Err(Error(format!("{what} is not supported by this FMU")))
}

pub fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// Logs `why` through `logMessage` (if any) for a refused instantiation.
fn refuse_instantiation(
    log_message: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
    name: &CStr,
    function: &str,
    why: &str,
) -> fmi3Instance {
    let logger = Logger::with_sink(
        Sink::Fmi3(log_message),
        environment,
        name.to_owned(),
        false,
        &[fmu_interface::LogCategory {
            name: "logStatusError",
            description: "",
        }],
    );
    logger.log(Category::StatusError, &format!("{function}: {why}"));
    ptr::null_mut()
}

/// # Safety
/// The arguments as FMI 3.0 defines them.
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3InstantiateCoSimulation<M: Model>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let instantiate = || -> fmi3Instance {
        // SAFETY: a non-null instanceName is a NUL-terminated string.
        let name = (!instanceName.is_null()).then(|| unsafe { CStr::from_ptr(instanceName) });
        let refuse = |why: String| {
            refuse_instantiation(
                logMessage,
                instanceEnvironment,
                name.unwrap_or_default(),
                "fmi3InstantiateCoSimulation",
                &why,
            )
        };
        if name.is_none_or(CStr::is_empty) {
            return refuse("instanceName must be a non-empty string".into());
        }
        // SAFETY: a non-null token is a NUL-terminated string.
        match unsafe { string(instantiationToken, "instantiationToken") } {
            Err(Error(why)) => return refuse(why),
            Ok(given) if given != instantiation_token::<M>() => {
                return refuse(format!(
                    "instantiationToken {given} does not match the token {} of this binary's \
                     FMI 3.0 model description: modelDescription.xml and binary come from \
                     different builds",
                    instantiation_token::<M>()
                ));
            }
            Ok(_) => {}
        }
        // SAFETY: FMI 3.0 arguments.
        let required = match unsafe {
            array(
                requiredIntermediateVariables,
                nRequiredIntermediateVariables,
                "requiredIntermediateVariables[]",
            )
        } {
            Ok(r) => r,
            Err(Error(why)) => return refuse(why),
        };
        if let Some(vr) = required.first() {
            return refuse(format!(
                "requiredIntermediateVariables names value reference {vr}: no input of this FMU \
                 can be set in intermediate update mode (none has intermediateUpdate = true)"
            ));
        }
        let logger = Logger::with_sink(
            Sink::Fmi3(logMessage),
            instanceEnvironment,
            name.unwrap_or_default().to_owned(),
            loggingOn,
            M::interface().log_categories,
        );
        let instance = Box::new(Instance3::<M> {
            logger,
            state: FmuState::default(),
            event_mode_used: eventModeUsed,
            early_return_allowed: earlyReturnAllowed,
            intermediate_update: intermediateUpdate,
            environment: instanceEnvironment,
            strings: Vec::new(),
        });
        let c = Box::into_raw(instance).cast::<c_void>();
        INSTANCES3.insert(c);
        c
    };
    catch_unwind(instantiate).unwrap_or(ptr::null_mut())
}

/// # Safety
/// The arguments as FMI 3.0 defines them.
pub unsafe fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    // SAFETY: a non-null instanceName is a NUL-terminated string.
    let name = (!instanceName.is_null()).then(|| unsafe { CStr::from_ptr(instanceName) });
    let refuse = || {
        refuse_instantiation(
            logMessage,
            instanceEnvironment,
            name.unwrap_or_default(),
            "fmi3InstantiateModelExchange",
            "this FMU is a co-simulation FMU only (no ModelExchange element)",
        )
    };
    catch_unwind(refuse).unwrap_or(ptr::null_mut())
}

/// # Safety
/// The arguments as FMI 3.0 defines them.
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    // SAFETY: a non-null instanceName is a NUL-terminated string.
    let name = (!instanceName.is_null()).then(|| unsafe { CStr::from_ptr(instanceName) });
    let refuse = || {
        refuse_instantiation(
            logMessage,
            instanceEnvironment,
            name.unwrap_or_default(),
            "fmi3InstantiateScheduledExecution",
            "this FMU is a co-simulation FMU only (no ScheduledExecution element)",
        )
    };
    catch_unwind(refuse).unwrap_or(ptr::null_mut())
}

/// # Safety
/// `instance` as FMI 3.0 defines it; a pointer that is not a live instance is ignored, and an
/// instance inside its intermediate-update callback is not freed (the step is still running).
pub unsafe fn fmi3FreeInstance<M: Model>(instance: fmi3Instance) {
    if !INSTANCES3.contains(instance) {
        return;
    }
    let p = instance.cast::<Instance3<M>>();
    // SAFETY: registered, so a live instance; the reference ends with the block.
    {
        let i = unsafe { &*p };
        if i.state.phase == Phase::IntermediateUpdate {
            i.logger.log(
                Category::StatusError,
                "fmi3FreeInstance: not allowed inside the intermediate-update callback: the \
                 instance was not freed",
            );
            return;
        }
    }
    if INSTANCES3.remove(instance) {
        // SAFETY: it was registered, so it is a live Box<Instance3<M>>, and it no longer is.
        let instance = unsafe { Box::from_raw(p) };
        let _ = catch_unwind(AssertUnwindSafe(|| drop(instance)));
    }
}

/// Declares the functions that take an instance: the function's phases, then its body, which
/// runs inside [`with`] with `instance` resolved.
macro_rules! with_instance {
    ($(
        $(#[doc = $doc:literal])*
        fn $name:ident($($arg:ident: $ty:ty),* $(,)?) in $allowed:expr => |$inst:ident| $body:block
    )*) => {$(
        $(#[doc = $doc])*
        ///
        /// # Safety
        /// The arguments as FMI 3.0 defines them; null pointers are checked.
        #[allow(unused_variables, clippy::too_many_arguments)]
        pub unsafe fn $name<M: Model>(instance: fmi3Instance, $($arg: $ty),*) -> fmi3Status {
            with::<M>(instance, stringify!($name), $allowed, |$inst: &mut Instance3<M>| $body)
        }
    )*};
}

/// Getters and setters of the types no variable of the model has: any value reference is an
/// error ("unknown", or "of type X, not Y").
macro_rules! no_variables_of {
    ($($get:ident, $set:ident: $t:ty, $name:literal;)*) => {
        with_instance! {$(
            fn $get(vr: *const fmi3ValueReference, nvr: usize, values: *mut $t, nValues: usize) in READABLE => |_inst| {
                // SAFETY: FMI 3.0 arguments.
                let vr = unsafe { array(vr, nvr, "valueReferences[]") }?;
                check_types::<M>(vr, $name)?;
                Ok(Outcome::Ok)
            }
            fn $set(vr: *const fmi3ValueReference, nvr: usize, values: *const $t, nValues: usize) in SETTABLE => |_inst| {
                // SAFETY: FMI 3.0 arguments.
                let vr = unsafe { array(vr, nvr, "valueReferences[]") }?;
                check_types::<M>(vr, $name)?;
                Ok(Outcome::Ok)
            }
        )*}
    };
}

no_variables_of! {
    fmi3GetFloat32, fmi3SetFloat32: fmi3Float32, "Float32";
    fmi3GetInt8, fmi3SetInt8: fmi3Int8, "Int8";
    fmi3GetUInt8, fmi3SetUInt8: fmi3UInt8, "UInt8";
    fmi3GetInt16, fmi3SetInt16: fmi3Int16, "Int16";
    fmi3GetUInt16, fmi3SetUInt16: fmi3UInt16, "UInt16";
    fmi3GetUInt32, fmi3SetUInt32: fmi3UInt32, "UInt32";
    fmi3GetUInt64, fmi3SetUInt64: fmi3UInt64, "UInt64";
}

with_instance! {
    /// Switches log categories, as in FMI 2.0.
    fn fmi3SetDebugLogging(loggingOn: fmi3Boolean, nCategories: usize, categories: *const fmi3String) in ANY => |inst| {
        // SAFETY: FMI 3.0 arguments.
        let pointers = unsafe { array(categories, nCategories, "categories[]") }?;
        let names = pointers
            .iter()
            .enumerate()
            // SAFETY: each entry is a NUL-terminated string.
            .map(|(i, p)| unsafe { string(*p, &format!("categories[{i}]")) })
            .collect::<Result<Vec<&str>>>()?;
        inst.logger.set_categories(loggingOn, &names).map_err(Error)?;
        Ok(Outcome::Ok)
    }

    /// The experiment (FMI 2.0's fmi2SetupExperiment) and initialization mode, all or nothing.
    fn fmi3EnterInitializationMode(
        toleranceDefined: fmi3Boolean,
        tolerance: fmi3Float64,
        startTime: fmi3Float64,
        stopTimeDefined: fmi3Boolean,
        stopTime: fmi3Float64,
    ) in INSTANTIATED => |inst| {
        let tolerance = toleranceDefined.then_some(tolerance);
        let stop = stopTimeDefined.then_some(stopTime);
        inst.state.setup_experiment(tolerance, startTime, stop)?;
        inst.state.enter_initialization_mode();
        Ok(Outcome::Ok)
    }

    /// Validates the parameters and starts the model; then Event Mode if the importer uses
    /// it, else Step Mode.
    fn fmi3ExitInitializationMode() in INITIALIZATION => |inst| {
        inst.state.exit_initialization_mode()?;
        if inst.event_mode_used {
            inst.state.phase = Phase::EventMode;
        }
        Ok(Outcome::Ok)
    }

    /// From Step Mode, when the importer said eventModeUsed.
    fn fmi3EnterEventMode() in STEP_MODE => |inst| {
        if !inst.event_mode_used {
            return Err(Error("the instance was instantiated with eventModeUsed = false".into()));
        }
        inst.state.phase = Phase::EventMode;
        Ok(Outcome::Ok)
    }

    /// Decides the contact modes for the inputs set in Event Mode, at the event time (the
    /// same decision an FMI 2.0 step makes at its start). The FMU needs one pass: it never
    /// asks for another (discreteStatesNeedUpdate false), never for termination, and has no
    /// time events.
    fn fmi3UpdateDiscreteStates(
        discreteStatesNeedUpdate: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
        nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
        valuesOfContinuousStatesChanged: *mut fmi3Boolean,
        nextEventTimeDefined: *mut fmi3Boolean,
        nextEventTime: *mut fmi3Float64,
    ) in EVENT_MODE => |inst| {
        // SAFETY: FMI 3.0 arguments.
        let outs = unsafe {
            (
                out(discreteStatesNeedUpdate, "discreteStatesNeedUpdate")?,
                out(terminateSimulation, "terminateSimulation")?,
                out(nominalsOfContinuousStatesChanged, "nominalsOfContinuousStatesChanged")?,
                out(valuesOfContinuousStatesChanged, "valuesOfContinuousStatesChanged")?,
                out(nextEventTimeDefined, "nextEventTimeDefined")?,
                out(nextEventTime, "nextEventTime")?,
            )
        };
        let Instance3 { logger, state, .. } = inst;
        let mut events = 0usize;
        let now = state.time();
        let (outcome, _) = state.advance(now, false, &mut |e| {
            events += 1;
            logger.event(e);
        })?;
        *outs.0 = false;
        *outs.1 = state.terminated();
        *outs.2 = false;
        *outs.3 = events > 0;
        *outs.4 = false;
        *outs.5 = 0.0;
        Ok(outcome)
    }

    fn fmi3EnterStepMode() in EVENT_MODE => |inst| {
        inst.state.phase = Phase::StepComplete;
        Ok(Outcome::Ok)
    }

    fn fmi3Terminate() in TERMINATE => |inst| {
        inst.state.terminate();
        Ok(Outcome::Ok)
    }

    /// Back to the state after instantiation; the log settings and the instantiation's
    /// choices stay.
    fn fmi3Reset() in ANY => |inst| {
        inst.state = FmuState::default();
        Ok(Outcome::Ok)
    }

    /// Float64 variables, and the independent variable `time`.
    fn fmi3GetFloat64(vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Float64, nValues: usize) in READABLE => |inst| {
        check_counts(nvr, nValues)?;
        // SAFETY: FMI 3.0 arguments.
        let (vr, values) = unsafe { (array(vr, nvr, "valueReferences[]")?, array_mut(values, nvr, "values[]")?) };
        let time = time_value_reference(M::interface());
        if !vr.contains(&time) {
            // A refusal of the shared code names FMI 2.0's types; a type error gets FMI 3.0's.
            inst.state.get_reals(vr, values).or_else(|e| check_types::<M>(vr, "Float64").and(Err(e)))?;
            return Ok(Outcome::Ok);
        }
        check_types::<M>(vr, "Float64")?;
        for (r, x) in vr.iter().zip(values.iter_mut()) {
            if *r == time {
                *x = inst.state.time();
            } else {
                inst.state.get_reals(std::slice::from_ref(r), std::slice::from_mut(x))?;
            }
        }
        Ok(Outcome::Ok)
    }

    fn fmi3SetFloat64(vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Float64, nValues: usize) in SETTABLE => |inst| {
        check_counts(nvr, nValues)?;
        // SAFETY: FMI 3.0 arguments.
        let (vr, values) = unsafe { (array(vr, nvr, "valueReferences[]")?, array(values, nvr, "values[]")?) };
        if vr.contains(&time_value_reference(M::interface())) {
            return Err(Error("time is the independent variable: it cannot be set".into()));
        }
        inst.state.set_reals(vr, values).or_else(|e| check_types::<M>(vr, "Float64").and(Err(e)))?;
        Ok(Outcome::Ok)
    }

    /// Int32 variables (not Enumerations: those are Int64 in FMI 3.0).
    fn fmi3GetInt32(vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Int32, nValues: usize) in READABLE => |inst| {
        check_counts(nvr, nValues)?;
        // SAFETY: FMI 3.0 arguments.
        let (vr, values) = unsafe { (array(vr, nvr, "valueReferences[]")?, array_mut(values, nvr, "values[]")?) };
        check_types::<M>(vr, "Int32")?;
        inst.state.get_integers(vr, values)?;
        Ok(Outcome::Ok)
    }

    fn fmi3SetInt32(vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Int32, nValues: usize) in SETTABLE => |inst| {
        check_counts(nvr, nValues)?;
        // SAFETY: FMI 3.0 arguments.
        let (vr, values) = unsafe { (array(vr, nvr, "valueReferences[]")?, array(values, nvr, "values[]")?) };
        check_types::<M>(vr, "Int32")?;
        inst.state.set_integers(vr, values)?;
        Ok(Outcome::Ok)
    }

    /// Enumerations, as FMI 3.0 reads them.
    fn fmi3GetInt64(vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Int64, nValues: usize) in READABLE => |inst| {
        check_counts(nvr, nValues)?;
        // SAFETY: FMI 3.0 arguments.
        let (vr, values) = unsafe { (array(vr, nvr, "valueReferences[]")?, array_mut(values, nvr, "values[]")?) };
        check_types::<M>(vr, "Enumeration").map_err(|Error(e)| Error(format!("{e} (fmi3GetInt64 reads Enumerations only)")))?;
        for (r, x) in vr.iter().zip(values.iter_mut()) {
            let mut v = [0];
            inst.state.get_integers(std::slice::from_ref(r), &mut v)?;
            *x = i64::from(v[0]);
        }
        Ok(Outcome::Ok)
    }

    /// Enumerations, all or nothing.
    fn fmi3SetInt64(vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Int64, nValues: usize) in SETTABLE => |inst| {
        check_counts(nvr, nValues)?;
        // SAFETY: FMI 3.0 arguments.
        let (vr, values) = unsafe { (array(vr, nvr, "valueReferences[]")?, array(values, nvr, "values[]")?) };
        check_types::<M>(vr, "Enumeration").map_err(|Error(e)| Error(format!("{e} (fmi3SetInt64 writes Enumerations only)")))?;
        let narrow = vr
            .iter()
            .zip(values)
            .map(|(r, x)| {
                i32::try_from(*x).map_err(|_| {
                    let name = M::interface().by_reference(*r).map_or("?", |v| v.name);
                    Error(format!("{name} = {x} is invalid: not an item of its enumeration"))
                })
            })
            .collect::<Result<Vec<i32>>>()?;
        inst.state.set_integers(vr, &narrow)?;
        Ok(Outcome::Ok)
    }

    fn fmi3GetBoolean(vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Boolean, nValues: usize) in READABLE => |inst| {
        check_counts(nvr, nValues)?;
        // SAFETY: FMI 3.0 arguments; the FMU writes only true and false.
        let (vr, values) = unsafe { (array(vr, nvr, "valueReferences[]")?, array_mut(values, nvr, "values[]")?) };
        check_types::<M>(vr, "Boolean")?;
        inst.state.get_booleans(vr, values)?;
        Ok(Outcome::Ok)
    }

    /// There is no settable Boolean: this reports why a set is refused.
    fn fmi3SetBoolean(vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Boolean, nValues: usize) in SETTABLE => |inst| {
        check_counts(nvr, nValues)?;
        // SAFETY: FMI 3.0 arguments, read as bytes (any byte, not only 0 and 1, is defined).
        let (vr, bytes) = unsafe { (array(vr, nvr, "valueReferences[]")?, array(values.cast::<u8>(), nvr, "values[]")?) };
        check_types::<M>(vr, "Boolean")?;
        let flags: Vec<bool> = bytes.iter().map(|b| *b != 0).collect();
        inst.state.set_booleans(vr, &flags)?;
        Ok(Outcome::Ok)
    }

    /// The String parameters; the pointers stay valid until the next fmi3GetString on this
    /// instance (or its end).
    fn fmi3GetString(vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3String, nValues: usize) in READABLE => |inst| {
        check_counts(nvr, nValues)?;
        // SAFETY: FMI 3.0 arguments.
        let (vr, values) = unsafe { (array(vr, nvr, "valueReferences[]")?, array_mut(values, nvr, "values[]")?) };
        check_types::<M>(vr, "String")?;
        get_strings(&inst.state, &mut inst.strings, vr, values)?;
        Ok(Outcome::Ok)
    }

    /// The String parameters (the track file's path), copied.
    fn fmi3SetString(vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3String, nValues: usize) in SETTABLE => |inst| {
        check_counts(nvr, nValues)?;
        // SAFETY: FMI 3.0 arguments; each string as fmi3SetString defines it.
        unsafe {
            let (vr, values) = (array(vr, nvr, "valueReferences[]")?, array(values, nvr, "values[]")?);
            check_types::<M>(vr, "String")?;
            set_strings(&mut inst.state, vr, values)?;
        }
        Ok(Outcome::Ok)
    }

    fn fmi3GetBinary(vr: *const fmi3ValueReference, nvr: usize, valueSizes: *mut usize, values: *mut fmi3Binary, nValues: usize) in READABLE => |_inst| {
        // SAFETY: FMI 3.0 arguments.
        let vr = unsafe { array(vr, nvr, "valueReferences[]") }?;
        check_types::<M>(vr, "Binary")?;
        Ok(Outcome::Ok)
    }

    fn fmi3SetBinary(vr: *const fmi3ValueReference, nvr: usize, valueSizes: *const usize, values: *const fmi3Binary, nValues: usize) in SETTABLE => |_inst| {
        // SAFETY: FMI 3.0 arguments.
        let vr = unsafe { array(vr, nvr, "valueReferences[]") }?;
        check_types::<M>(vr, "Binary")?;
        Ok(Outcome::Ok)
    }

    fn fmi3GetClock(vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Clock) in READABLE => |_inst| {
        // SAFETY: FMI 3.0 arguments.
        let vr = unsafe { array(vr, nvr, "valueReferences[]") }?;
        check_types::<M>(vr, "Clock")?;
        Ok(Outcome::Ok)
    }

    fn fmi3SetClock(vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Clock) in SETTABLE => |_inst| {
        // SAFETY: FMI 3.0 arguments.
        let vr = unsafe { array(vr, nvr, "valueReferences[]") }?;
        check_types::<M>(vr, "Clock")?;
        Ok(Outcome::Ok)
    }

    fn fmi3GetNumberOfVariableDependencies(valueReference: fmi3ValueReference, nDependencies: *mut usize) in ANY => |_inst| {
        unsupported("fmi3GetNumberOfVariableDependencies (providesPerElementDependencies = false; the dependencies are in ModelStructure)")
    }

    fn fmi3GetVariableDependencies(
        dependent: fmi3ValueReference,
        elementIndicesOfDependent: *mut usize,
        independents: *mut fmi3ValueReference,
        elementIndicesOfIndependents: *mut usize,
        dependencyKinds: *mut fmi3DependencyKind,
        nDependencies: usize,
    ) in ANY => |_inst| {
        unsupported("fmi3GetVariableDependencies (providesPerElementDependencies = false; the dependencies are in ModelStructure)")
    }

    /// A copy of everything the instance simulates (not of its log settings).
    fn fmi3GetFMUState(FMUState: *mut fmi3FMUState) in ANY_BUT_ERROR => |inst| {
        // SAFETY: FMI 3.0 argument; the registry holds FmuState<M> only.
        unsafe { store_state_in(&STATES3, FMUState, &inst.state) }?;
        Ok(Outcome::Ok)
    }

    /// A state in Event Mode goes only to an instance that uses Event Mode.
    fn fmi3SetFMUState(FMUState: fmi3FMUState) in ANY => |inst| {
        // SAFETY: checked against the registry.
        let state = unsafe { fmu_state_in::<M>(&STATES3, FMUState, "FMUState") }?;
        if state.phase == Phase::EventMode && !inst.event_mode_used {
            return Err(Error("the FMU state is in event mode, but this instance was instantiated with eventModeUsed = false".into()));
        }
        inst.state = state.clone();
        Ok(Outcome::Ok)
    }

    fn fmi3FreeFMUState(FMUState: *mut fmi3FMUState) in ANY => |_inst| {
        // SAFETY: FMI 3.0 argument.
        let slot = unsafe { out(FMUState, "FMUState") }?;
        let state = *slot;
        if !state.is_null() {
            // SAFETY: checked against the registry, then unregistered before it is freed.
            unsafe { fmu_state_in::<M>(&STATES3, state, "*FMUState") }?;
            STATES3.remove(state);
            // SAFETY: it was registered, so it is a live Box<FmuState<M>>.
            drop(unsafe { Box::from_raw(state.cast::<FmuState<M>>()) });
            *slot = ptr::null_mut();
        }
        Ok(Outcome::Ok)
    }

    fn fmi3SerializedFMUStateSize(FMUState: fmi3FMUState, size: *mut usize) in ANY => |_inst| {
        // SAFETY: FMI 3.0 arguments; the state is checked against the registry.
        let (state, size) = unsafe { (fmu_state_in::<M>(&STATES3, FMUState, "FMUState")?, out(size, "size")?) };
        *size = snapshot::encoded_len_for(VERSION, state)?;
        Ok(Outcome::Ok)
    }

    fn fmi3SerializeFMUState(FMUState: fmi3FMUState, serializedState: *mut fmi3Byte, size: usize) in ANY => |_inst| {
        // SAFETY: FMI 3.0 arguments; the state is checked against the registry.
        let state = unsafe { fmu_state_in::<M>(&STATES3, FMUState, "FMUState") }?;
        let blob = snapshot::encode_for(VERSION, state)?;
        if size != blob.len() {
            return Err(Error(format!(
                "size = {size} is not the serialized size {} (fmi3SerializedFMUStateSize)",
                blob.len()
            )));
        }
        // SAFETY: FMI 3.0 arguments.
        let target = unsafe { array_mut(serializedState, size, "serializedState[]") }?;
        target.copy_from_slice(&blob);
        Ok(Outcome::Ok)
    }

    /// Decodes and checks a serialized state; a refused one changes nothing.
    fn fmi3DeserializeFMUState(serializedState: *const fmi3Byte, size: usize, FMUState: *mut fmi3FMUState) in ANY => |_inst| {
        // SAFETY: FMI 3.0 arguments.
        let blob = unsafe { array(serializedState, size, "serializedState[]") }?;
        let state = snapshot::decode_for::<M>(VERSION, blob)?;
        // SAFETY: FMI 3.0 argument.
        unsafe { store_state_in(&STATES3, FMUState, &state) }?;
        Ok(Outcome::Ok)
    }

    fn fmi3GetDirectionalDerivative(
        unknowns: *const fmi3ValueReference, nUnknowns: usize,
        knowns: *const fmi3ValueReference, nKnowns: usize,
        seed: *const fmi3Float64, nSeed: usize,
        sensitivity: *mut fmi3Float64, nSensitivity: usize,
    ) in ANY => |_inst| {
        unsupported("fmi3GetDirectionalDerivative (providesDirectionalDerivatives = false)")
    }

    fn fmi3GetAdjointDerivative(
        unknowns: *const fmi3ValueReference, nUnknowns: usize,
        knowns: *const fmi3ValueReference, nKnowns: usize,
        seed: *const fmi3Float64, nSeed: usize,
        sensitivity: *mut fmi3Float64, nSensitivity: usize,
    ) in ANY => |_inst| {
        unsupported("fmi3GetAdjointDerivative (providesAdjointDerivatives = false)")
    }

    fn fmi3EnterConfigurationMode() in ANY => |_inst| {
        unsupported("configuration mode (there are no structural parameters)")
    }

    fn fmi3ExitConfigurationMode() in ANY => |_inst| {
        unsupported("configuration mode (there are no structural parameters)")
    }

    fn fmi3GetIntervalDecimal(vr: *const fmi3ValueReference, nvr: usize, intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier) in ANY => |_inst| {
        unsupported("fmi3GetIntervalDecimal (there are no clocks)")
    }

    fn fmi3GetIntervalFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier) in ANY => |_inst| {
        unsupported("fmi3GetIntervalFraction (there are no clocks)")
    }

    fn fmi3GetShiftDecimal(vr: *const fmi3ValueReference, nvr: usize, shifts: *mut fmi3Float64) in ANY => |_inst| {
        unsupported("fmi3GetShiftDecimal (there are no clocks)")
    }

    fn fmi3GetShiftFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64) in ANY => |_inst| {
        unsupported("fmi3GetShiftFraction (there are no clocks)")
    }

    fn fmi3SetIntervalDecimal(vr: *const fmi3ValueReference, nvr: usize, intervals: *const fmi3Float64) in ANY => |_inst| {
        unsupported("fmi3SetIntervalDecimal (there are no clocks)")
    }

    fn fmi3SetIntervalFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) in ANY => |_inst| {
        unsupported("fmi3SetIntervalFraction (there are no clocks)")
    }

    fn fmi3SetShiftDecimal(vr: *const fmi3ValueReference, nvr: usize, shifts: *const fmi3Float64) in ANY => |_inst| {
        unsupported("fmi3SetShiftDecimal (there are no clocks)")
    }

    fn fmi3SetShiftFraction(vr: *const fmi3ValueReference, nvr: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) in ANY => |_inst| {
        unsupported("fmi3SetShiftFraction (there are no clocks)")
    }

    fn fmi3EvaluateDiscreteStates() in ANY => |_inst| {
        unsupported("fmi3EvaluateDiscreteStates (providesEvaluateDiscreteStates = false)")
    }

    fn fmi3EnterContinuousTimeMode() in ANY => |_inst| {
        unsupported("fmi3EnterContinuousTimeMode (Model Exchange)")
    }

    fn fmi3CompletedIntegratorStep(noSetFMUStatePriorToCurrentPoint: fmi3Boolean, enterEventMode: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean) in ANY => |_inst| {
        unsupported("fmi3CompletedIntegratorStep (Model Exchange)")
    }

    fn fmi3SetTime(time: fmi3Float64) in ANY => |_inst| {
        unsupported("fmi3SetTime (Model Exchange)")
    }

    fn fmi3SetContinuousStates(continuousStates: *const fmi3Float64, nContinuousStates: usize) in ANY => |_inst| {
        unsupported("fmi3SetContinuousStates (Model Exchange)")
    }

    fn fmi3GetContinuousStateDerivatives(derivatives: *mut fmi3Float64, nContinuousStates: usize) in ANY => |_inst| {
        unsupported("fmi3GetContinuousStateDerivatives (Model Exchange)")
    }

    fn fmi3GetEventIndicators(eventIndicators: *mut fmi3Float64, nEventIndicators: usize) in ANY => |_inst| {
        unsupported("fmi3GetEventIndicators (Model Exchange)")
    }

    fn fmi3GetContinuousStates(continuousStates: *mut fmi3Float64, nContinuousStates: usize) in ANY => |_inst| {
        unsupported("fmi3GetContinuousStates (Model Exchange)")
    }

    fn fmi3GetNominalsOfContinuousStates(nominals: *mut fmi3Float64, nContinuousStates: usize) in ANY => |_inst| {
        unsupported("fmi3GetNominalsOfContinuousStates (Model Exchange)")
    }

    fn fmi3GetNumberOfEventIndicators(nEventIndicators: *mut usize) in ANY => |_inst| {
        unsupported("fmi3GetNumberOfEventIndicators (Model Exchange)")
    }

    fn fmi3GetNumberOfContinuousStates(nContinuousStates: *mut usize) in ANY => |_inst| {
        unsupported("fmi3GetNumberOfContinuousStates (Model Exchange)")
    }

    fn fmi3ActivateModelPartition(clockReference: fmi3ValueReference, activationTime: fmi3Float64) in ANY => |_inst| {
        unsupported("fmi3ActivateModelPartition (Scheduled Execution)")
    }

    fn fmi3GetOutputDerivatives(
        vr: *const fmi3ValueReference,
        nvr: usize,
        orders: *const fmi3Int32,
        values: *mut fmi3Float64,
        nValues: usize,
    ) in SIMULATED => |inst| {
        check_counts(nvr, nValues)?;
        // SAFETY: FMI 3.0 arguments.
        let (vr, orders, values) = unsafe {
            (array(vr, nvr, "valueReferences[]")?, array(orders, nvr, "orders[]")?, array_mut(values, nvr, "values[]")?)
        };
        inst.state.get_output_derivatives(vr, orders, values).or_else(|e| check_types::<M>(vr, "Float64").and(Err(e)))?;
        Ok(Outcome::Ok)
    }
}

/// Where a step returns early, if at all: `None` goes on.
fn early_return_at(
    at_event: f64,
    can_return_early: bool,
    event_mode_used: bool,
    requested: Option<f64>,
) -> Option<f64> {
    if !can_return_early {
        return None;
    }
    match requested {
        // The importer asked: at its time, or now if that has passed.
        Some(when) => Some(when.max(at_event)),
        // An importer without the callback gets every event; one that uses Event Mode too.
        None if event_mode_used => Some(at_event),
        None => None,
    }
}

/// Advances to `currentCommunicationPoint + communicationStepSize`, every event located
/// inside.
///
/// At every event inside the step (a contact-mode change, a wheel coming to rest or moving
/// off it) the FMU stops there and:
/// - calls the importer's `intermediateUpdate` callback, if it gave one, in Intermediate
///   Update Mode (outputs may be read; `intermediateStepFinished` is true: the outputs are
///   those after the event), with `canReturnEarly = earlyReturnAllowed`;
/// - returns early there (`earlyReturn`, `lastSuccessfulTime` = the event time) when early
///   return is allowed and the importer either gave no callback, or uses Event Mode, or asked
///   for it from the callback (at `earlyReturnTime`, or at once if that has passed);
/// - with Event Mode, an early return at an event sets `eventHandlingNeeded`.
///
/// Otherwise the step goes on, and its results are those of one uninterrupted step (the
/// model's [`Model::advance_to_event`] guarantees it), which are those of FMI 2.0's
/// `fmi2DoStep`. noSetFMUStatePriorToCurrentPoint changes nothing: states are plain copies.
///
/// # Safety
/// The arguments as FMI 3.0 defines them; null pointers are checked.
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi3DoStep<M: Model>(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    guarded::<M>(instance, "fmi3DoStep", STEP_MODE, |p| {
        // SAFETY: FMI 3.0 arguments (the importer's, not the instance's memory).
        let (event_handling, terminate, early, last) = unsafe {
            (
                out(eventHandlingNeeded, "eventHandlingNeeded")?,
                out(terminateSimulation, "terminateSimulation")?,
                out(earlyReturn, "earlyReturn")?,
                out(lastSuccessfulTime, "lastSuccessfulTime")?,
            )
        };
        // SAFETY (every `&mut *p` below): a live instance; each reference ends before the
        // importer's callback is called, and a new one is made after it.
        let (callback, environment, can_return_early, event_mode_used) = {
            let i = unsafe { &*p };
            (
                i.intermediate_update,
                i.environment,
                i.early_return_allowed,
                i.event_mode_used,
            )
        };
        let mut goal = unsafe { &*p }
            .state
            .step_target(currentCommunicationPoint, communicationStepSize)?;
        let full = goal;
        // The plain FMI 2.0 advance when nothing is to happen at events.
        let stop_at_events = callback.is_some() || can_return_early;
        let mut returned_at_event = false;
        let outcome = loop {
            let Instance3 { logger, state, .. } = unsafe { &mut *p };
            let (outcome, reached) =
                state.advance(goal, stop_at_events, &mut |e| logger.event(e))?;
            if outcome != Outcome::Ok || reached == Reached::Target {
                break outcome;
            }
            let at_event = state.time();
            let Some(update) = callback else {
                // No callback: stopping at events is for the early return alone.
                returned_at_event = true;
                break Outcome::Ok;
            };
            state.phase = Phase::IntermediateUpdate;
            let (mut asked, mut when) = (false, at_event);
            // SAFETY: the importer's callback, with pointers to two locals; no reference into
            // the instance lives across it (it may call fmi3GetXXX).
            unsafe {
                update(
                    environment,
                    at_event,
                    false,
                    true,
                    true,
                    can_return_early,
                    &mut asked,
                    &mut when,
                )
            };
            let state = &mut unsafe { &mut *p }.state;
            state.phase = Phase::StepComplete;
            if asked && can_return_early && !when.is_finite() {
                return Err(Error(format!(
                    "earlyReturnTime = {} from the intermediate-update callback is not a finite \
                     number; the step stopped at t = {}",
                    Num(when),
                    Num(at_event)
                )));
            }
            match early_return_at(
                at_event,
                can_return_early,
                event_mode_used,
                asked.then_some(when),
            ) {
                Some(when) if when <= at_event => {
                    returned_at_event = true;
                    break Outcome::Ok;
                }
                Some(when) => goal = when.min(goal),
                None => {}
            }
        };
        let state = &unsafe { &*p }.state;
        *last = state.time();
        *early = outcome == Outcome::Ok && state.time() < full;
        *event_handling = returned_at_event && event_mode_used;
        *terminate = state.terminated();
        Ok(outcome)
    })
}

/// Exports the FMI 3.0 co-simulation functions for the model `$model` under their C names,
/// with `instantiation_token()`. Each forwards to the generic one of
/// [`crate::glue::fmi3::exports`]; `tests/abi_types.rs` checks every signature against the
/// standard's headers.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        use $crate::glue::fmi3::types::*;

        /// The instantiation token of the exported model's FMI 3.0 description.
        pub fn instantiation_token() -> &'static str {
            $crate::glue::fmi3::instantiation_token::<$model>()
        }

        #[unsafe(no_mangle)]
        pub extern "C" fn fmi3GetVersion() -> *const ::std::ffi::c_char {
            $crate::glue::fmi3::exports::fmi3GetVersion()
        }

        $crate::export_fmi3!(@plain
            fmi3InstantiateModelExchange(instanceName: fmi3String, instantiationToken: fmi3String,
                resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean,
                instanceEnvironment: fmi3InstanceEnvironment, logMessage: fmi3LogMessageCallback)
                -> fmi3Instance;
            fmi3InstantiateScheduledExecution(instanceName: fmi3String,
                instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3Boolean,
                loggingOn: fmi3Boolean, instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: fmi3LogMessageCallback, clockUpdate: fmi3ClockUpdateCallback,
                lockPreemption: fmi3LockPreemptionCallback,
                unlockPreemption: fmi3UnlockPreemptionCallback) -> fmi3Instance;
        );

        $crate::export_fmi3!(@forward $model;
            fmi3InstantiateCoSimulation(instanceName: fmi3String, instantiationToken: fmi3String,
                resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean,
                eventModeUsed: fmi3Boolean, earlyReturnAllowed: fmi3Boolean,
                requiredIntermediateVariables: *const fmi3ValueReference,
                nRequiredIntermediateVariables: usize,
                instanceEnvironment: fmi3InstanceEnvironment, logMessage: fmi3LogMessageCallback,
                intermediateUpdate: fmi3IntermediateUpdateCallback) -> fmi3Instance;
            fmi3FreeInstance(instance: fmi3Instance) -> ();
            fmi3SetDebugLogging(instance: fmi3Instance, loggingOn: fmi3Boolean,
                nCategories: usize, categories: *const fmi3String) -> fmi3Status;
            fmi3EnterInitializationMode(instance: fmi3Instance, toleranceDefined: fmi3Boolean,
                tolerance: fmi3Float64, startTime: fmi3Float64, stopTimeDefined: fmi3Boolean,
                stopTime: fmi3Float64) -> fmi3Status;
            fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status;
            fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status;
            fmi3Terminate(instance: fmi3Instance) -> fmi3Status;
            fmi3Reset(instance: fmi3Instance) -> fmi3Status;
            fmi3GetFloat32(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *mut fmi3Float32, nValues: usize) -> fmi3Status;
            fmi3GetFloat64(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *mut fmi3Float64, nValues: usize) -> fmi3Status;
            fmi3GetInt8(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *mut fmi3Int8, nValues: usize) -> fmi3Status;
            fmi3GetUInt8(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *mut fmi3UInt8, nValues: usize) -> fmi3Status;
            fmi3GetInt16(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *mut fmi3Int16, nValues: usize) -> fmi3Status;
            fmi3GetUInt16(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *mut fmi3UInt16, nValues: usize) -> fmi3Status;
            fmi3GetInt32(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *mut fmi3Int32, nValues: usize) -> fmi3Status;
            fmi3GetUInt32(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *mut fmi3UInt32, nValues: usize) -> fmi3Status;
            fmi3GetInt64(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *mut fmi3Int64, nValues: usize) -> fmi3Status;
            fmi3GetUInt64(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *mut fmi3UInt64, nValues: usize) -> fmi3Status;
            fmi3GetBoolean(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *mut fmi3Boolean, nValues: usize) -> fmi3Status;
            fmi3GetString(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *mut fmi3String, nValues: usize) -> fmi3Status;
            fmi3GetBinary(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                valueSizes: *mut usize, values: *mut fmi3Binary, nValues: usize) -> fmi3Status;
            fmi3GetClock(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *mut fmi3Clock) -> fmi3Status;
            fmi3SetFloat32(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *const fmi3Float32, nValues: usize) -> fmi3Status;
            fmi3SetFloat64(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *const fmi3Float64, nValues: usize) -> fmi3Status;
            fmi3SetInt8(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *const fmi3Int8, nValues: usize) -> fmi3Status;
            fmi3SetUInt8(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *const fmi3UInt8, nValues: usize) -> fmi3Status;
            fmi3SetInt16(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *const fmi3Int16, nValues: usize) -> fmi3Status;
            fmi3SetUInt16(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *const fmi3UInt16, nValues: usize) -> fmi3Status;
            fmi3SetInt32(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *const fmi3Int32, nValues: usize) -> fmi3Status;
            fmi3SetUInt32(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *const fmi3UInt32, nValues: usize) -> fmi3Status;
            fmi3SetInt64(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *const fmi3Int64, nValues: usize) -> fmi3Status;
            fmi3SetUInt64(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *const fmi3UInt64, nValues: usize) -> fmi3Status;
            fmi3SetBoolean(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *const fmi3Boolean, nValues: usize) -> fmi3Status;
            fmi3SetString(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *const fmi3String, nValues: usize) -> fmi3Status;
            fmi3SetBinary(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                valueSizes: *const usize, values: *const fmi3Binary, nValues: usize)
                -> fmi3Status;
            fmi3SetClock(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                values: *const fmi3Clock) -> fmi3Status;
            fmi3GetNumberOfVariableDependencies(instance: fmi3Instance,
                valueReference: fmi3ValueReference, nDependencies: *mut usize) -> fmi3Status;
            fmi3GetVariableDependencies(instance: fmi3Instance, dependent: fmi3ValueReference,
                elementIndicesOfDependent: *mut usize, independents: *mut fmi3ValueReference,
                elementIndicesOfIndependents: *mut usize,
                dependencyKinds: *mut fmi3DependencyKind, nDependencies: usize) -> fmi3Status;
            fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status;
            fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status;
            fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status;
            fmi3SerializedFMUStateSize(instance: fmi3Instance, FMUState: fmi3FMUState,
                size: *mut usize) -> fmi3Status;
            fmi3SerializeFMUState(instance: fmi3Instance, FMUState: fmi3FMUState,
                serializedState: *mut fmi3Byte, size: usize) -> fmi3Status;
            fmi3DeserializeFMUState(instance: fmi3Instance, serializedState: *const fmi3Byte,
                size: usize, FMUState: *mut fmi3FMUState) -> fmi3Status;
            fmi3GetDirectionalDerivative(instance: fmi3Instance,
                unknowns: *const fmi3ValueReference, nUnknowns: usize,
                knowns: *const fmi3ValueReference, nKnowns: usize, seed: *const fmi3Float64,
                nSeed: usize, sensitivity: *mut fmi3Float64, nSensitivity: usize) -> fmi3Status;
            fmi3GetAdjointDerivative(instance: fmi3Instance, unknowns: *const fmi3ValueReference,
                nUnknowns: usize, knowns: *const fmi3ValueReference, nKnowns: usize,
                seed: *const fmi3Float64, nSeed: usize, sensitivity: *mut fmi3Float64,
                nSensitivity: usize) -> fmi3Status;
            fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status;
            fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status;
            fmi3GetIntervalDecimal(instance: fmi3Instance, vr: *const fmi3ValueReference,
                nvr: usize, intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier)
                -> fmi3Status;
            fmi3GetIntervalFraction(instance: fmi3Instance, vr: *const fmi3ValueReference,
                nvr: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64,
                qualifiers: *mut fmi3IntervalQualifier) -> fmi3Status;
            fmi3GetShiftDecimal(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                shifts: *mut fmi3Float64) -> fmi3Status;
            fmi3GetShiftFraction(instance: fmi3Instance, vr: *const fmi3ValueReference,
                nvr: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64)
                -> fmi3Status;
            fmi3SetIntervalDecimal(instance: fmi3Instance, vr: *const fmi3ValueReference,
                nvr: usize, intervals: *const fmi3Float64) -> fmi3Status;
            fmi3SetIntervalFraction(instance: fmi3Instance, vr: *const fmi3ValueReference,
                nvr: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64)
                -> fmi3Status;
            fmi3SetShiftDecimal(instance: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize,
                shifts: *const fmi3Float64) -> fmi3Status;
            fmi3SetShiftFraction(instance: fmi3Instance, vr: *const fmi3ValueReference,
                nvr: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64)
                -> fmi3Status;
            fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status;
            fmi3UpdateDiscreteStates(instance: fmi3Instance,
                discreteStatesNeedUpdate: *mut fmi3Boolean,
                terminateSimulation: *mut fmi3Boolean,
                nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
                valuesOfContinuousStatesChanged: *mut fmi3Boolean,
                nextEventTimeDefined: *mut fmi3Boolean, nextEventTime: *mut fmi3Float64)
                -> fmi3Status;
            fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status;
            fmi3CompletedIntegratorStep(instance: fmi3Instance,
                noSetFMUStatePriorToCurrentPoint: fmi3Boolean, enterEventMode: *mut fmi3Boolean,
                terminateSimulation: *mut fmi3Boolean) -> fmi3Status;
            fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status;
            fmi3SetContinuousStates(instance: fmi3Instance, continuousStates: *const fmi3Float64,
                nContinuousStates: usize) -> fmi3Status;
            fmi3GetContinuousStateDerivatives(instance: fmi3Instance,
                derivatives: *mut fmi3Float64, nContinuousStates: usize) -> fmi3Status;
            fmi3GetEventIndicators(instance: fmi3Instance, eventIndicators: *mut fmi3Float64,
                nEventIndicators: usize) -> fmi3Status;
            fmi3GetContinuousStates(instance: fmi3Instance, continuousStates: *mut fmi3Float64,
                nContinuousStates: usize) -> fmi3Status;
            fmi3GetNominalsOfContinuousStates(instance: fmi3Instance, nominals: *mut fmi3Float64,
                nContinuousStates: usize) -> fmi3Status;
            fmi3GetNumberOfEventIndicators(instance: fmi3Instance, nEventIndicators: *mut usize)
                -> fmi3Status;
            fmi3GetNumberOfContinuousStates(instance: fmi3Instance,
                nContinuousStates: *mut usize) -> fmi3Status;
            fmi3ActivateModelPartition(instance: fmi3Instance, clockReference: fmi3ValueReference,
                activationTime: fmi3Float64) -> fmi3Status;
            fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status;
            fmi3GetOutputDerivatives(instance: fmi3Instance, vr: *const fmi3ValueReference,
                nvr: usize, orders: *const fmi3Int32, values: *mut fmi3Float64, nValues: usize)
                -> fmi3Status;
            fmi3DoStep(instance: fmi3Instance, currentCommunicationPoint: fmi3Float64,
                communicationStepSize: fmi3Float64,
                noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
                eventHandlingNeeded: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean,
                earlyReturn: *mut fmi3Boolean, lastSuccessfulTime: *mut fmi3Float64)
                -> fmi3Status;
        );
    };
    (@forward $model:ty; $($name:ident($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty;)*) => {$(
        /// # Safety
        /// The arguments as FMI 3.0 defines them; the function checks what it can.
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn $name($($arg: $ty),*) -> $ret {
            // SAFETY: forwarded unchanged.
            unsafe { $crate::glue::fmi3::exports::$name::<$model>($($arg),*) }
        }
    )*};
    (@plain $($name:ident($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty;)*) => {$(
        /// # Safety
        /// The arguments as FMI 3.0 defines them; the function checks what it can.
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn $name($($arg: $ty),*) -> $ret {
            // SAFETY: forwarded unchanged.
            unsafe { $crate::glue::fmi3::exports::$name($($arg),*) }
        }
    )*};
}

#[cfg(test)]
mod tests {
    use super::early_return_at;

    #[test]
    fn who_decides_an_early_return() {
        // Not allowed: never.
        assert_eq!(early_return_at(1.0, false, true, Some(1.0)), None);
        // Asked from the callback: at the time asked, not before the event.
        assert_eq!(early_return_at(1.0, true, false, Some(0.5)), Some(1.0));
        assert_eq!(early_return_at(1.0, true, false, Some(1.5)), Some(1.5));
        // Not asked: only with Event Mode.
        assert_eq!(early_return_at(1.0, true, true, None), Some(1.0));
        assert_eq!(early_return_at(1.0, true, false, None), None);
    }
}
