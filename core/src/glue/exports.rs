//! The 44 functions of the FMI 2.0 API (the common, co-simulation and model-exchange ones), as
//! Rust functions generic over the model; [`export_fmi2!`](crate::export_fmi2) exports them
//! under their C names for one model. An instance is one of co-simulation or model exchange
//! (`fmuType`); the functions of the other interface refuse it.
//!
//! Every function that takes an instance goes through [`guarded`]: the instance pointer must
//! be one this binary handed out and has not freed; the instance's phase must be one the
//! function is allowed in (else "illegal call sequence"); the body runs with panics caught; an
//! error is logged with the function's name. A panic is a bug in the FMU: it is logged and the
//! instance enters the `Error` phase (see `phase`), from which `fmi2SetFMUstate` or
//! `fmi2Reset` recover it; it never crosses the C boundary.
//!
//! Array arguments may be null only when their length is zero; every other null pointer is an
//! `fmi2Error`. Unsupported functions (directional derivatives, `fmi2CancelStep`) return
//! `fmi2Error` with a message; status kinds the FMU cannot report return `fmi2Discard`, as
//! FMI 2.0 (4.2.3) says. Directional derivatives are provided to model-exchange instances.

#![allow(non_snake_case, non_upper_case_globals)] // the C API's own names

use super::fmu_state::{FmuState, Interface};
use super::logger::{Category, Logger};
use super::phase::{
    ANY, ANY_BUT_ERROR, CONTINUOUS_TIME, EVALUABLE, EVENT_MODE, EVENT_OR_CONTINUOUS,
    INITIALIZATION, INSTANTIATED, NOMINALS, Phase, READABLE, SETTABLE, SIMULATED, STATUS,
    STEP_COMPLETE, STEPPING,
};
use super::registry::{INSTANCES, Registry, STATES};
use super::types::*;
use super::{Error, Instance, Outcome, Result, guid, snapshot};
use crate::boundary::Model;
use std::any::Any;
use std::ffi::{CStr, CString, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr;

/// The message of a caught panic.
pub(super) fn panic_message(payload: &(dyn Any + Send)) -> &str {
    payload
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| payload.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("(no message)")
}

/// Runs `body` on the instance `c` if `c` is a live instance in one of the `allowed` phases.
fn guarded<M: Model>(
    c: fmi2Component,
    function: &str,
    allowed: &[Phase],
    body: impl FnOnce(&mut Instance<M>) -> Result<Outcome>,
) -> fmi2Status {
    if !INSTANCES.contains(c) {
        // Not an instance of this binary (null, freed or foreign): there is no logger to use.
        return fmi2Error;
    }
    // SAFETY: registered pointers come from `Box::into_raw` in fmi2Instantiate and are removed
    // before the box is freed; FMI 2.0 lets an importer call one instance from one thread at
    // a time, so this is the only reference.
    let instance = unsafe { &mut *c.cast::<Instance<M>>() };
    let phase = instance.state.phase;
    if !allowed.contains(&phase) {
        let message = format!(
            "{function}: illegal call sequence: not allowed in the {} state",
            phase.name()
        );
        instance.logger.log(Category::StatusError, &message);
        return fmi2Error;
    }
    // The body gets the instance by `&mut`; after a panic the instance is put in the Error
    // phase, where only reads and the wholesale replacements (set state, reset) are allowed.
    match catch_unwind(AssertUnwindSafe(|| body(instance))) {
        Ok(Ok(Outcome::Ok)) => fmi2OK,
        Ok(Ok(Outcome::Discard(message))) => {
            instance
                .logger
                .log(Category::StatusDiscard, &format!("{function}: {message}"));
            fmi2Discard
        }
        Ok(Err(Error(message))) => {
            instance
                .logger
                .log(Category::StatusError, &format!("{function}: {message}"));
            fmi2Error
        }
        Err(payload) => {
            instance.state.phase = Phase::Error;
            let message = format!(
                "{function}: internal error: {}; the instance is in the error state: restore an \
                 FMU state (fmi2SetFMUstate), reset it (fmi2Reset) or free it",
                panic_message(payload.as_ref())
            );
            instance.logger.log(Category::StatusError, &message);
            fmi2Error
        }
    }
}

/// Checks an array argument of `n` elements.
pub(super) fn check_array<T>(p: *const T, n: usize, what: &str) -> Result<()> {
    if p.is_null() {
        Err(Error(format!("{what} is a null pointer")))
    } else if !p.is_aligned() {
        Err(Error(format!("{what} is not aligned for its type")))
    } else if n > isize::MAX as usize / size_of::<T>().max(1) {
        Err(Error(format!("{what} cannot have {n} elements")))
    } else {
        Ok(())
    }
}

/// The array `p[0..n]`; `p` may be null if `n` is 0.
///
/// # Safety
/// A non-null `p` points to `n` initialized elements that outlive the call.
pub(super) unsafe fn array<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    check_array(p, n, what)?;
    // SAFETY: checked non-null and aligned; the caller guarantees the elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// The output array `p[0..n]`; `p` may be null if `n` is 0.
///
/// # Safety
/// A non-null `p` points to `n` writable elements that outlive the call.
pub(super) unsafe fn array_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    check_array(p, n, what)?;
    // SAFETY: checked non-null and aligned; the caller guarantees the elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// The output argument `*p`.
///
/// # Safety
/// A non-null `p` points to a writable `T` that outlives the call.
pub(super) unsafe fn out<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T> {
    check_array(p, 1, what)?;
    // SAFETY: checked non-null and aligned; the caller guarantees the target.
    Ok(unsafe { &mut *p })
}

/// A NUL-terminated UTF-8 string argument.
///
/// # Safety
/// A non-null `p` points to a NUL-terminated string that outlives the call.
pub(super) unsafe fn string<'a>(p: fmi2String, what: &str) -> Result<&'a str> {
    if p.is_null() {
        return Err(Error(format!("{what} is a null pointer")));
    }
    // SAFETY: non-null; the caller guarantees the NUL terminator.
    let s = unsafe { CStr::from_ptr(p) };
    s.to_str()
        .map_err(|_| Error(format!("{what} = {s:?} is not UTF-8")))
}

/// `fmi2GetString` / `fmi3GetString`: the String values of `vrs` into `out`, kept alive in
/// `kept` until the next such call on the instance (FMI requires them valid until the next
/// call).
pub(super) fn get_strings<M: Model>(
    state: &FmuState<M>,
    kept: &mut Vec<CString>,
    vrs: &[u32],
    out: &mut [*const c_char],
) -> Result<()> {
    *kept = state.get_strings(vrs)?;
    for (slot, s) in out.iter_mut().zip(kept.iter()) {
        *slot = s.as_ptr();
    }
    Ok(())
}

/// `fmi2SetString` / `fmi3SetString`: the C strings `values` for the variables `vrs`; a null
/// or non-UTF-8 one is an error naming its variable.
///
/// # Safety
/// Each non-null entry of `values` is a NUL-terminated string that outlives the call.
pub(super) unsafe fn set_strings<M: Model>(
    state: &mut FmuState<M>,
    vrs: &[u32],
    values: &[*const c_char],
) -> Result<()> {
    let texts = vrs
        .iter()
        .zip(values)
        .enumerate()
        .map(|(i, (&vr, &p))| {
            let what = format!("value[{i}] (for {})", FmuState::<M>::name_of(vr));
            // SAFETY: forwarded.
            unsafe { string(p, &what) }
        })
        .collect::<Result<Vec<&str>>>()?;
    state.set_strings(vrs, &texts)
}

/// The FMU state behind a pointer this binary handed out (for FMI 2.0).
///
/// # Safety
/// None beyond the registry: the pointer is dereferenced only if it is registered.
unsafe fn fmu_state<'a, M: Model>(p: fmi2FMUstate, what: &str) -> Result<&'a mut FmuState<M>> {
    // SAFETY: forwarded.
    unsafe { fmu_state_in(&STATES, p, what) }
}

/// The FMU state behind a pointer registered in `registry`.
///
/// # Safety
/// Every pointer in `registry` is a live `Box<FmuState<M>>`.
pub(super) unsafe fn fmu_state_in<'a, M: Model>(
    registry: &Registry,
    p: *mut c_void,
    what: &str,
) -> Result<&'a mut FmuState<M>> {
    if p.is_null() {
        return Err(Error(format!("{what} is a null pointer")));
    }
    if !registry.contains(p) {
        return Err(Error(format!(
            "{what} = {p:?} is not an FMU state of this FMU, or was freed"
        )));
    }
    // SAFETY: registered pointers come from `Box::into_raw` of an FmuState and are removed
    // before the box is freed.
    Ok(unsafe { &mut *p.cast::<FmuState<M>>() })
}

/// Stores `state` in `*slot`: in place if `*slot` is an FMU state already (as FMI 2.0 says for
/// fmi2GetFMUstate and fmi2DeSerializeFMUstate), else in a new allocation.
///
/// # Safety
/// `slot` as for [`out`].
unsafe fn store_state<M: Model>(slot: *mut fmi2FMUstate, state: &FmuState<M>) -> Result<()> {
    // SAFETY: forwarded.
    unsafe { store_state_in(&STATES, slot, state) }
}

/// [`store_state`] with the states of `registry`.
///
/// # Safety
/// `slot` as for [`out`]; every pointer in `registry` is a live `Box<FmuState<M>>`.
pub(super) unsafe fn store_state_in<M: Model>(
    registry: &Registry,
    slot: *mut *mut c_void,
    state: &FmuState<M>,
) -> Result<()> {
    // SAFETY: forwarded.
    let slot = unsafe { out(slot, "FMUstate") }?;
    if slot.is_null() {
        let p = Box::into_raw(Box::new(state.clone())).cast::<c_void>();
        registry.insert(p);
        *slot = p;
    } else {
        // SAFETY: only a registered pointer is dereferenced.
        // (Cloned in place: a state is kilobytes, and a move through the calls would copy it
        // again.)
        unsafe { fmu_state_in::<M>(registry, *slot, "*FMUstate (pass NULL for a new state)") }?
            .clone_from(state);
    }
    Ok(())
}

fn boolean(b: fmi2Boolean) -> bool {
    b != fmi2False
}

fn status_kind_name(s: fmi2StatusKind) -> Result<&'static str> {
    match s {
        fmi2DoStepStatus => Ok("fmi2DoStepStatus"),
        fmi2PendingStatus => Ok("fmi2PendingStatus"),
        fmi2LastSuccessfulTime => Ok("fmi2LastSuccessfulTime"),
        fmi2Terminated => Ok("fmi2Terminated"),
        other => Err(Error(format!("unknown status kind {other}"))),
    }
}

/// The answer to a status kind the FMU does not report.
fn status_unavailable(s: fmi2StatusKind) -> Result<Outcome> {
    Ok(Outcome::Discard(format!(
        "{} is not available: fmi2DoStep is synchronous (it never returns fmi2Pending); the FMU \
         reports fmi2LastSuccessfulTime (Real) and fmi2Terminated (Boolean)",
        status_kind_name(s)?
    )))
}

pub fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

pub fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// The arguments as FMI 2.0 defines them; `functions` is only read during the call.
pub unsafe fn fmi2Instantiate<M: Model>(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    _fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let instantiate = || -> Option<fmi2Component> {
        if check_array(functions, 1, "functions").is_err() {
            return None; // no logger to tell
        }
        // SAFETY: checked non-null and aligned; copied, since it may live on the caller's stack.
        let callbacks = unsafe { *functions };
        // SAFETY: a non-null instanceName is a NUL-terminated string.
        let name = (!instanceName.is_null()).then(|| unsafe { CStr::from_ptr(instanceName) });
        let logger = Logger::new(
            &callbacks,
            name.unwrap_or_default().to_owned(),
            boolean(loggingOn),
            M::interface().log_categories,
        );
        let refuse = |why: String| {
            logger.log(Category::StatusError, &format!("fmi2Instantiate: {why}"));
            None
        };
        if name.is_none_or(CStr::is_empty) {
            return refuse("instanceName must be a non-empty string".into());
        }
        let interface = match fmuType {
            fmi2CoSimulation => Interface::CoSimulation,
            fmi2ModelExchange => Interface::ModelExchange,
            _ => {
                return refuse(format!(
                    "fmuType = {fmuType} is not an FMI 2.0 interface: {} supports \
                     model exchange (fmuType {fmi2ModelExchange}) and co-simulation \
                     (fmuType {fmi2CoSimulation})",
                    M::interface().name
                ));
            }
        };
        // SAFETY: a non-null fmuGUID is a NUL-terminated string.
        match unsafe { string(fmuGUID, "fmuGUID") } {
            Err(Error(why)) => return refuse(why),
            Ok(given) if given != guid::<M>() => {
                return refuse(format!(
                    "fmuGUID {given} does not match the GUID {} of this binary's model \
                     description: modelDescription.xml and binary come from different builds",
                    guid::<M>()
                ));
            }
            Ok(_) => {}
        }
        let instance = Box::new(Instance::<M> {
            logger,
            state: FmuState::new(interface),
            strings: Vec::new(),
        });
        let c = Box::into_raw(instance).cast::<c_void>();
        INSTANCES.insert(c);
        Some(c)
    };
    catch_unwind(instantiate)
        .ok()
        .flatten()
        .unwrap_or(ptr::null_mut())
}

/// # Safety
/// `c` as FMI 2.0 defines it; a pointer that is not a live instance is ignored.
pub unsafe fn fmi2FreeInstance<M: Model>(c: fmi2Component) {
    if INSTANCES.remove(c) {
        // SAFETY: it was registered, so it is a live Box<Instance<M>>, and it no longer is.
        let instance = unsafe { Box::from_raw(c.cast::<Instance<M>>()) };
        // Dropping plain data cannot panic in practice; if it did, it must not unwind into C.
        let _ = catch_unwind(AssertUnwindSafe(|| drop(instance)));
    }
}

/// Declares the functions that take an instance: the function's phases, then its body, which
/// runs inside [`guarded`] with `c` resolved to the instance.
macro_rules! with_instance {
    ($(
        $(#[doc = $doc:literal])*
        fn $name:ident($($arg:ident: $ty:ty),* $(,)?) in $allowed:expr => |$inst:ident| $body:block
    )*) => {$(
        $(#[doc = $doc])*
        ///
        /// # Safety
        /// The arguments as FMI 2.0 defines them; null pointers are checked.
        pub unsafe fn $name<M: Model>(c: fmi2Component, $($arg: $ty),*) -> fmi2Status {
            guarded::<M>(c, stringify!($name), $allowed, |$inst: &mut Instance<M>| $body)
        }
    )*};
}

with_instance! {
    /// Switches log categories; see `logger` for what is on by default.
    fn fmi2SetDebugLogging(
        loggingOn: fmi2Boolean,
        nCategories: usize,
        categories: *const fmi2String,
    ) in ANY => |inst| {
        // SAFETY: FMI 2.0 arguments.
        let pointers = unsafe { array(categories, nCategories, "categories[]") }?;
        let names = pointers
            .iter()
            .enumerate()
            // SAFETY: each entry is a NUL-terminated string.
            .map(|(i, p)| unsafe { string(*p, &format!("categories[{i}]")) })
            .collect::<Result<Vec<&str>>>()?;
        inst.logger.set_categories(boolean(loggingOn), &names).map_err(Error)?;
        Ok(Outcome::Ok)
    }

    /// Tolerance, start and stop time of the experiment. A tolerance not defined is the
    /// DefaultExperiment's.
    fn fmi2SetupExperiment(
        toleranceDefined: fmi2Boolean,
        tolerance: fmi2Real,
        startTime: fmi2Real,
        stopTimeDefined: fmi2Boolean,
        stopTime: fmi2Real,
    ) in INSTANTIATED => |inst| {
        let tolerance = boolean(toleranceDefined).then_some(tolerance);
        let stop = boolean(stopTimeDefined).then_some(stopTime);
        inst.state.setup_experiment(tolerance, startTime, stop)?;
        Ok(Outcome::Ok)
    }

    fn fmi2EnterInitializationMode() in INSTANTIATED => |inst| {
        inst.state.enter_initialization_mode();
        Ok(Outcome::Ok)
    }

    /// Validates the parameters and starts the drive.
    fn fmi2ExitInitializationMode() in INITIALIZATION => |inst| {
        inst.state.exit_initialization_mode()?;
        Ok(Outcome::Ok)
    }

    fn fmi2Terminate() in STEPPING => |inst| {
        inst.state.terminate();
        Ok(Outcome::Ok)
    }

    /// Back to the state after fmi2Instantiate; the log settings and the interface stay.
    fn fmi2Reset() in ANY => |inst| {
        inst.state = FmuState::new(inst.state.interface);
        Ok(Outcome::Ok)
    }

    fn fmi2GetReal(vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real) in READABLE => |inst| {
        // SAFETY: FMI 2.0 arguments.
        let (vr, value) = unsafe { (array(vr, nvr, "vr[]")?, array_mut(value, nvr, "value[]")?) };
        inst.state.get_reals(vr, value)?;
        Ok(Outcome::Ok)
    }

    fn fmi2GetInteger(vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Integer) in READABLE => |inst| {
        // SAFETY: FMI 2.0 arguments.
        let (vr, value) = unsafe { (array(vr, nvr, "vr[]")?, array_mut(value, nvr, "value[]")?) };
        inst.state.get_integers(vr, value)?;
        Ok(Outcome::Ok)
    }

    fn fmi2GetBoolean(vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Boolean) in READABLE => |inst| {
        // SAFETY: FMI 2.0 arguments.
        let (vr, value) = unsafe { (array(vr, nvr, "vr[]")?, array_mut(value, nvr, "value[]")?) };
        let mut flags = vec![false; nvr];
        inst.state.get_booleans(vr, &mut flags)?;
        for (v, f) in value.iter_mut().zip(flags) {
            *v = if f { fmi2True } else { fmi2False };
        }
        Ok(Outcome::Ok)
    }

    /// The String parameters; the pointers stay valid until the next fmi2GetString on this
    /// instance (or its end).
    fn fmi2GetString(vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String) in READABLE => |inst| {
        // SAFETY: FMI 2.0 arguments.
        let (vr, value) = unsafe { (array(vr, nvr, "vr[]")?, array_mut(value, nvr, "value[]")?) };
        get_strings(&inst.state, &mut inst.strings, vr, value)?;
        Ok(Outcome::Ok)
    }

    fn fmi2SetReal(vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real) in SETTABLE => |inst| {
        // SAFETY: FMI 2.0 arguments.
        let (vr, value) = unsafe { (array(vr, nvr, "vr[]")?, array(value, nvr, "value[]")?) };
        inst.state.set_reals(vr, value)?;
        Ok(Outcome::Ok)
    }

    fn fmi2SetInteger(vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Integer) in SETTABLE => |inst| {
        // SAFETY: FMI 2.0 arguments.
        let (vr, value) = unsafe { (array(vr, nvr, "vr[]")?, array(value, nvr, "value[]")?) };
        inst.state.set_integers(vr, value)?;
        Ok(Outcome::Ok)
    }

    fn fmi2SetBoolean(vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Boolean) in SETTABLE => |inst| {
        // SAFETY: FMI 2.0 arguments.
        let (vr, value) = unsafe { (array(vr, nvr, "vr[]")?, array(value, nvr, "value[]")?) };
        let flags: Vec<bool> = value.iter().copied().map(boolean).collect();
        inst.state.set_booleans(vr, &flags)?;
        Ok(Outcome::Ok)
    }

    /// The String parameters (the track file's path), copied.
    fn fmi2SetString(vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String) in SETTABLE => |inst| {
        // SAFETY: FMI 2.0 arguments; each string as fmi2SetString defines it.
        unsafe {
            let (vr, value) = (array(vr, nvr, "vr[]")?, array(value, nvr, "value[]")?);
            set_strings(&mut inst.state, vr, value)?;
        }
        Ok(Outcome::Ok)
    }

    /// A copy of everything the instance simulates (not of its log settings).
    fn fmi2GetFMUstate(FMUstate: *mut fmi2FMUstate) in ANY_BUT_ERROR => |inst| {
        // SAFETY: FMI 2.0 argument.
        unsafe { store_state(FMUstate, &inst.state) }?;
        Ok(Outcome::Ok)
    }

    /// A state of the other interface (co-simulation, model exchange) is refused.
    fn fmi2SetFMUstate(FMUstate: fmi2FMUstate) in ANY => |inst| {
        // SAFETY: checked against the registry.
        let state = unsafe { fmu_state::<M>(FMUstate, "FMUstate") }?;
        if state.interface != inst.state.interface {
            return Err(Error(format!(
                "FMUstate was saved by an instance for {}; this instance is for {}",
                state.interface.name(),
                inst.state.interface.name()
            )));
        }
        inst.state.clone_from(state);
        Ok(Outcome::Ok)
    }

    fn fmi2FreeFMUstate(FMUstate: *mut fmi2FMUstate) in ANY => |_inst| {
        // SAFETY: FMI 2.0 argument.
        let slot = unsafe { out(FMUstate, "FMUstate") }?;
        let state = *slot;
        if !state.is_null() {
            // SAFETY: checked against the registry, then unregistered before it is freed.
            unsafe { fmu_state::<M>(state, "*FMUstate") }?;
            STATES.remove(state);
            // SAFETY: it was registered, so it is a live Box<FmuState<M>>.
            drop(unsafe { Box::from_raw(state.cast::<FmuState<M>>()) });
            *slot = ptr::null_mut();
        }
        Ok(Outcome::Ok)
    }

    fn fmi2SerializedFMUstateSize(FMUstate: fmi2FMUstate, size: *mut usize) in ANY => |_inst| {
        // SAFETY: FMI 2.0 arguments; the state is checked against the registry.
        let (state, size) = unsafe { (fmu_state::<M>(FMUstate, "FMUstate")?, out(size, "size")?) };
        *size = snapshot::encoded_len(state)?;
        Ok(Outcome::Ok)
    }

    fn fmi2SerializeFMUstate(FMUstate: fmi2FMUstate, serializedState: *mut fmi2Byte, size: usize) in ANY => |_inst| {
        // SAFETY: FMI 2.0 arguments; the state is checked against the registry.
        let state = unsafe { fmu_state::<M>(FMUstate, "FMUstate") }?;
        let blob = snapshot::encode(state)?;
        if size != blob.len() {
            return Err(Error(format!(
                "size = {size} is not the serialized size {} (fmi2SerializedFMUstateSize)",
                blob.len()
            )));
        }
        // SAFETY: FMI 2.0 arguments.
        let target = unsafe { array_mut(serializedState.cast::<u8>(), size, "serializedState[]") }?;
        target.copy_from_slice(&blob);
        Ok(Outcome::Ok)
    }

    /// Decodes and checks a serialized state; a refused one changes nothing.
    fn fmi2DeSerializeFMUstate(serializedState: *const fmi2Byte, size: usize, FMUstate: *mut fmi2FMUstate) in ANY => |_inst| {
        // SAFETY: FMI 2.0 arguments.
        let blob = unsafe { array(serializedState.cast::<u8>(), size, "serializedState[]") }?;
        let state = snapshot::decode::<M>(blob)?;
        // SAFETY: FMI 2.0 argument.
        unsafe { store_state(FMUstate, &state) }?;
        Ok(Outcome::Ok)
    }

    /// Model exchange: the exact Jacobian of the state derivatives in the current modes,
    /// times the seed. Co-simulation instances do not provide it.
    fn fmi2GetDirectionalDerivative(
        vUnknown_ref: *const fmi2ValueReference,
        nUnknown: usize,
        vKnown_ref: *const fmi2ValueReference,
        nKnown: usize,
        dvKnown: *const fmi2Real,
        dvUnknown: *mut fmi2Real,
    ) in ANY => |inst| {
        if inst.state.interface == Interface::CoSimulation {
            return Err(Error("directional derivatives are not supported in co-simulation (providesDirectionalDerivative = false there; an instance for model exchange provides them)".into()));
        }
        // SAFETY: FMI 2.0 arguments.
        let (unknowns, knowns, seed, out) = unsafe {
            (
                array(vUnknown_ref, nUnknown, "vUnknown_ref[]")?,
                array(vKnown_ref, nKnown, "vKnown_ref[]")?,
                array(dvKnown, nKnown, "dvKnown[]")?,
                array_mut(dvUnknown, nUnknown, "dvUnknown[]")?,
            )
        };
        inst.state.get_directional_derivative(unknowns, knowns, seed, out)?;
        Ok(Outcome::Ok)
    }

    /// First-order input derivatives: the inputs are linear within the next steps.
    fn fmi2SetRealInputDerivatives(
        vr: *const fmi2ValueReference,
        nvr: usize,
        order: *const fmi2Integer,
        value: *const fmi2Real,
    ) in SETTABLE => |inst| {
        inst.state.require(Interface::CoSimulation)?;
        // SAFETY: FMI 2.0 arguments.
        let (vr, order, value) = unsafe {
            (array(vr, nvr, "vr[]")?, array(order, nvr, "order[]")?, array(value, nvr, "value[]")?)
        };
        inst.state.set_input_derivatives(vr, order, value)?;
        Ok(Outcome::Ok)
    }

    fn fmi2GetRealOutputDerivatives(
        vr: *const fmi2ValueReference,
        nvr: usize,
        order: *const fmi2Integer,
        value: *mut fmi2Real,
    ) in SIMULATED => |inst| {
        inst.state.require(Interface::CoSimulation)?;
        // SAFETY: FMI 2.0 arguments.
        let (vr, order, value) = unsafe {
            (array(vr, nvr, "vr[]")?, array(order, nvr, "order[]")?, array_mut(value, nvr, "value[]")?)
        };
        inst.state.get_output_derivatives(vr, order, value)?;
        Ok(Outcome::Ok)
    }

    /// Advances to currentCommunicationPoint + communicationStepSize, every event located
    /// inside. noSetFMUStatePriorToCurrentPoint changes nothing: states are plain copies.
    fn fmi2DoStep(
        currentCommunicationPoint: fmi2Real,
        communicationStepSize: fmi2Real,
        _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    ) in STEP_COMPLETE => |inst| {
        let Instance { logger, state, .. } = inst;
        state.do_step(currentCommunicationPoint, communicationStepSize, &mut |e| logger.event(e))
    }

    fn fmi2CancelStep() in ANY => |inst| {
        inst.state.require(Interface::CoSimulation)?;
        Err(Error("fmi2DoStep is synchronous: there is no step in progress to cancel".into()))
    }

    fn fmi2GetStatus(s: fmi2StatusKind, _value: *mut fmi2Status) in STATUS => |inst| {
        inst.state.require(Interface::CoSimulation)?;
        status_unavailable(s)
    }

    /// fmi2LastSuccessfulTime: the time the instance reached (after a discard, where it
    /// stopped).
    fn fmi2GetRealStatus(s: fmi2StatusKind, value: *mut fmi2Real) in STATUS => |inst| {
        inst.state.require(Interface::CoSimulation)?;
        if s != fmi2LastSuccessfulTime {
            return status_unavailable(s);
        }
        // SAFETY: FMI 2.0 argument.
        *unsafe { out(value, "value") }? = inst.state.time();
        Ok(Outcome::Ok)
    }

    fn fmi2GetIntegerStatus(s: fmi2StatusKind, _value: *mut fmi2Integer) in STATUS => |inst| {
        inst.state.require(Interface::CoSimulation)?;
        status_unavailable(s)
    }

    /// fmi2Terminated: true after a discard the simulation cannot go on from, and after
    /// fmi2Terminate.
    fn fmi2GetBooleanStatus(s: fmi2StatusKind, value: *mut fmi2Boolean) in STATUS => |inst| {
        inst.state.require(Interface::CoSimulation)?;
        if s != fmi2Terminated {
            return status_unavailable(s);
        }
        // SAFETY: FMI 2.0 argument.
        *unsafe { out(value, "value") }? = if inst.state.terminated() { fmi2True } else { fmi2False };
        Ok(Outcome::Ok)
    }

    fn fmi2GetStringStatus(s: fmi2StatusKind, _value: *mut fmi2String) in STATUS => |inst| {
        inst.state.require(Interface::CoSimulation)?;
        status_unavailable(s)
    }

    // Model exchange (FMI 2.0, 3.2.3).

    /// Also in Event Mode (a second call changes nothing), as FMI 2.0's table allows.
    fn fmi2EnterEventMode() in EVENT_OR_CONTINUOUS => |inst| {
        inst.state.require(Interface::ModelExchange)?;
        inst.state.enter_event_mode();
        Ok(Outcome::Ok)
    }

    /// Decides the contact modes at the present time and state (the event iteration); no
    /// time events (the inputs are the importer's, the model has no clock of its own).
    fn fmi2NewDiscreteStates(eventInfo: *mut fmi2EventInfo) in EVENT_MODE => |inst| {
        inst.state.require(Interface::ModelExchange)?;
        // SAFETY: FMI 2.0 argument.
        let info = unsafe { out(eventInfo, "eventInfo") }?;
        let Instance { logger, state, .. } = inst;
        let (outcome, e) = state.new_discrete_states(&mut |e| logger.event(e))?;
        let flag = |b: bool| if b { fmi2True } else { fmi2False };
        *info = fmi2EventInfo {
            newDiscreteStatesNeeded: flag(e.new_discrete_states_needed),
            terminateSimulation: flag(e.terminate_simulation),
            nominalsOfContinuousStatesChanged: fmi2False,
            valuesOfContinuousStatesChanged: flag(e.values_of_continuous_states_changed),
            nextEventTimeDefined: fmi2False,
            nextEventTime: 0.0,
        };
        Ok(outcome)
    }

    fn fmi2EnterContinuousTimeMode() in EVENT_MODE => |inst| {
        inst.state.require(Interface::ModelExchange)?;
        inst.state.enter_continuous_time_mode();
        Ok(Outcome::Ok)
    }

    /// Folds the accepted state into the running maxima; never asks for an event (the
    /// event indicators locate every one).
    fn fmi2CompletedIntegratorStep(
        _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
        enterEventMode: *mut fmi2Boolean,
        terminateSimulation: *mut fmi2Boolean,
    ) in CONTINUOUS_TIME => |inst| {
        inst.state.require(Interface::ModelExchange)?;
        // SAFETY: FMI 2.0 arguments.
        let (enter, terminate) = unsafe {
            (out(enterEventMode, "enterEventMode")?, out(terminateSimulation, "terminateSimulation")?)
        };
        inst.state.completed_integrator_step()?;
        (*enter, *terminate) = (fmi2False, fmi2False);
        Ok(Outcome::Ok)
    }

    fn fmi2SetTime(time: fmi2Real) in EVENT_OR_CONTINUOUS => |inst| {
        inst.state.require(Interface::ModelExchange)?;
        inst.state.set_time(time)?;
        Ok(Outcome::Ok)
    }

    fn fmi2SetContinuousStates(x: *const fmi2Real, nx: usize) in CONTINUOUS_TIME => |inst| {
        inst.state.require(Interface::ModelExchange)?;
        // SAFETY: FMI 2.0 arguments.
        let x = unsafe { array(x, nx, "x[]") }?;
        inst.state.set_continuous_states(x)?;
        Ok(Outcome::Ok)
    }

    fn fmi2GetDerivatives(derivatives: *mut fmi2Real, nx: usize) in EVALUABLE => |inst| {
        inst.state.require(Interface::ModelExchange)?;
        // SAFETY: FMI 2.0 arguments.
        let dx = unsafe { array_mut(derivatives, nx, "derivatives[]") }?;
        inst.state.get_derivatives(dx)?;
        Ok(Outcome::Ok)
    }

    fn fmi2GetEventIndicators(eventIndicators: *mut fmi2Real, ni: usize) in EVALUABLE => |inst| {
        inst.state.require(Interface::ModelExchange)?;
        // SAFETY: FMI 2.0 arguments.
        let z = unsafe { array_mut(eventIndicators, ni, "eventIndicators[]") }?;
        inst.state.get_event_indicators(z)?;
        Ok(Outcome::Ok)
    }

    fn fmi2GetContinuousStates(x: *mut fmi2Real, nx: usize) in EVALUABLE => |inst| {
        inst.state.require(Interface::ModelExchange)?;
        // SAFETY: FMI 2.0 arguments.
        let x = unsafe { array_mut(x, nx, "x[]") }?;
        inst.state.get_continuous_states(x)?;
        Ok(Outcome::Ok)
    }

    fn fmi2GetNominalsOfContinuousStates(x_nominal: *mut fmi2Real, nx: usize) in NOMINALS => |inst| {
        inst.state.require(Interface::ModelExchange)?;
        // SAFETY: FMI 2.0 arguments.
        let n = unsafe { array_mut(x_nominal, nx, "x_nominal[]") }?;
        inst.state.get_nominals(n)?;
        Ok(Outcome::Ok)
    }
}

/// Exports the FMI 2.0 functions (co-simulation and model exchange) for the model `$model` under their C names
/// (one model per binary), with `guid()`: the GUID its model description has. Each exported
/// function forwards to the generic one of [`crate::glue::exports`]; `tests/abi_types.rs`
/// checks every signature against the standard's headers.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        use $crate::glue::types::*;

        /// The GUID of the exported model's description.
        pub fn guid() -> &'static str {
            $crate::glue::guid::<$model>()
        }

        #[unsafe(no_mangle)]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
            $crate::glue::exports::fmi2GetTypesPlatform()
        }

        #[unsafe(no_mangle)]
        pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
            $crate::glue::exports::fmi2GetVersion()
        }

        $crate::export_fmi2!(@forward $model;
            fmi2Instantiate(instanceName: fmi2String, fmuType: fmi2Type, fmuGUID: fmi2String,
                fmuResourceLocation: fmi2String, functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean, loggingOn: fmi2Boolean) -> fmi2Component;
            fmi2FreeInstance(c: fmi2Component) -> ();
            fmi2SetDebugLogging(c: fmi2Component, loggingOn: fmi2Boolean, nCategories: usize,
                categories: *const fmi2String) -> fmi2Status;
            fmi2SetupExperiment(c: fmi2Component, toleranceDefined: fmi2Boolean,
                tolerance: fmi2Real, startTime: fmi2Real, stopTimeDefined: fmi2Boolean,
                stopTime: fmi2Real) -> fmi2Status;
            fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status;
            fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status;
            fmi2Terminate(c: fmi2Component) -> fmi2Status;
            fmi2Reset(c: fmi2Component) -> fmi2Status;
            fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                value: *mut fmi2Real) -> fmi2Status;
            fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                value: *mut fmi2Integer) -> fmi2Status;
            fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                value: *mut fmi2Boolean) -> fmi2Status;
            fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                value: *mut fmi2String) -> fmi2Status;
            fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                value: *const fmi2Real) -> fmi2Status;
            fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                value: *const fmi2Integer) -> fmi2Status;
            fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                value: *const fmi2Boolean) -> fmi2Status;
            fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                value: *const fmi2String) -> fmi2Status;
            fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status;
            fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status;
            fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status;
            fmi2SerializedFMUstateSize(c: fmi2Component, state: fmi2FMUstate, size: *mut usize)
                -> fmi2Status;
            fmi2SerializeFMUstate(c: fmi2Component, state: fmi2FMUstate,
                serializedState: *mut fmi2Byte, size: usize) -> fmi2Status;
            fmi2DeSerializeFMUstate(c: fmi2Component, serializedState: *const fmi2Byte,
                size: usize, state: *mut fmi2FMUstate) -> fmi2Status;
            fmi2GetDirectionalDerivative(c: fmi2Component, vUnknown: *const fmi2ValueReference,
                nUnknown: usize, vKnown: *const fmi2ValueReference, nKnown: usize,
                dvKnown: *const fmi2Real, dvUnknown: *mut fmi2Real) -> fmi2Status;
            fmi2SetRealInputDerivatives(c: fmi2Component, vr: *const fmi2ValueReference,
                nvr: usize, order: *const fmi2Integer, value: *const fmi2Real) -> fmi2Status;
            fmi2GetRealOutputDerivatives(c: fmi2Component, vr: *const fmi2ValueReference,
                nvr: usize, order: *const fmi2Integer, value: *mut fmi2Real) -> fmi2Status;
            fmi2DoStep(c: fmi2Component, currentCommunicationPoint: fmi2Real,
                communicationStepSize: fmi2Real, noSetFMUStatePriorToCurrentPoint: fmi2Boolean)
                -> fmi2Status;
            fmi2CancelStep(c: fmi2Component) -> fmi2Status;
            fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status)
                -> fmi2Status;
            fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real)
                -> fmi2Status;
            fmi2GetIntegerStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Integer)
                -> fmi2Status;
            fmi2GetBooleanStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean)
                -> fmi2Status;
            fmi2GetStringStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String)
                -> fmi2Status;
            fmi2EnterEventMode(c: fmi2Component) -> fmi2Status;
            fmi2NewDiscreteStates(c: fmi2Component, eventInfo: *mut fmi2EventInfo) -> fmi2Status;
            fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status;
            fmi2CompletedIntegratorStep(c: fmi2Component,
                noSetFMUStatePriorToCurrentPoint: fmi2Boolean, enterEventMode: *mut fmi2Boolean,
                terminateSimulation: *mut fmi2Boolean) -> fmi2Status;
            fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status;
            fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize)
                -> fmi2Status;
            fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: usize)
                -> fmi2Status;
            fmi2GetEventIndicators(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: usize)
                -> fmi2Status;
            fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize)
                -> fmi2Status;
            fmi2GetNominalsOfContinuousStates(c: fmi2Component, x_nominal: *mut fmi2Real,
                nx: usize) -> fmi2Status;
        );
    };
    (@forward $model:ty; $($name:ident($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty;)*) => {$(
        /// # Safety
        /// The arguments as FMI 2.0 defines them; the function checks what it can.
        #[unsafe(no_mangle)]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn $name($($arg: $ty),*) -> $ret {
            // SAFETY: forwarded unchanged.
            unsafe { $crate::glue::exports::$name::<$model>($($arg),*) }
        }
    )*};
}

#[cfg(test)]
mod tests {
    use super::*;

    type Drive = crate::model::Drive;

    /// A registered instance, as fmi2Instantiate makes one (without a logger).
    fn instance() -> fmi2Component {
        let c = Box::into_raw(Box::new(Instance::<Drive> {
            logger: crate::glue::logger::without_callback(c"panic", true),
            state: FmuState::default(),
            strings: Vec::new(),
        }))
        .cast();
        INSTANCES.insert(c);
        c
    }

    fn phase(c: fmi2Component) -> Phase {
        // SAFETY: a live instance of this test.
        unsafe { &*c.cast::<Instance<Drive>>() }.state.phase
    }

    #[test]
    fn a_panic_is_caught_and_puts_the_instance_in_the_error_phase() {
        let c = instance();
        let status = guarded::<Drive>(c, "fmi2Test", ANY, |_| panic!("a bug"));
        assert_eq!(status, fmi2Error);
        assert_eq!(phase(c), Phase::Error);
        // SAFETY: a live instance; the calls under test.
        unsafe {
            assert_eq!(
                fmi2EnterInitializationMode::<Drive>(c),
                fmi2Error,
                "only recovery is allowed"
            );
            let mut state: fmi2FMUstate = ptr::null_mut();
            assert_eq!(
                fmi2GetFMUstate::<Drive>(c, &mut state),
                fmi2Error,
                "no state of a broken instance"
            );
            assert_eq!(fmi2Reset::<Drive>(c), fmi2OK);
            assert_eq!(phase(c), Phase::Instantiated);
            assert_eq!(fmi2EnterInitializationMode::<Drive>(c), fmi2OK);
            fmi2FreeInstance::<Drive>(c);
        }
        assert!(!INSTANCES.contains(c));
    }

    #[test]
    fn panic_messages_are_recovered() {
        let payload = std::panic::catch_unwind(|| panic!("formatted {}", 42)).unwrap_err();
        assert_eq!(panic_message(payload.as_ref()), "formatted 42");
        let payload = std::panic::catch_unwind(|| panic!("literal")).unwrap_err();
        assert_eq!(panic_message(payload.as_ref()), "literal");
    }
}
