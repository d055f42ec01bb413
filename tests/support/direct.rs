//! An instance driven through the exported `fmi2*` functions of the library itself (no
//! loader), as a minimal master: shared by tests (`fmi_alloc.rs`, `fmi_panic.rs`,
//! `fmi_me_threads.rs`) and benches (`fmi.rs`, `fmi3.rs`); the fuzz targets call the glue's
//! generic functions instead (`fuzz/src/lib.rs`), for both models.
#![allow(dead_code)] // each user takes a different part

use fmu_interface::{Causality, FmiType};
use raildrive::fmi::types::*;
use raildrive::fmi::*;
use raildrive::model::variables::{VARIABLES, by_name};
use std::ffi::CString;
use std::ptr::{null, null_mut};

/// A co-simulation instance named `name` with `callbacks`: arguments that are valid, so
/// instantiation must succeed.
///
/// # Safety
/// `callbacks` points to valid callback functions for the duration of the call (the FMU
/// copies them).
pub unsafe fn instantiate(
    name: &str,
    callbacks: *const fmi2CallbackFunctions,
    logging_on: bool,
) -> fmi2Component {
    // SAFETY: forwarded.
    unsafe { instantiate_for(fmi2CoSimulation, name, callbacks, logging_on) }
}

/// [`instantiate`] for the interface `kind` (`fmi2CoSimulation`, `fmi2ModelExchange`).
///
/// # Safety
/// As [`instantiate`].
pub unsafe fn instantiate_for(
    kind: fmi2Type,
    name: &str,
    callbacks: *const fmi2CallbackFunctions,
    logging_on: bool,
) -> fmi2Component {
    let name = CString::new(name).expect("no NUL in the name");
    let guid = CString::new(guid()).expect("no NUL in the GUID");
    // SAFETY: valid strings; the caller vouches for the callbacks.
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            kind,
            guid.as_ptr(),
            null(),
            callbacks,
            fmi2False,
            logging_on.into(),
        )
    };
    assert!(!c.is_null(), "fmi2Instantiate with valid arguments failed");
    c
}

/// An initialized co-simulation instance, logging off, stop time `stop`, with the Real
/// parameters or inputs `values` (name, value) set in initialization mode.
pub fn instance(stop: f64, values: &[(&str, f64)]) -> fmi2Component {
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    // SAFETY: valid callbacks for the duration of each call.
    unsafe {
        let c = instantiate("direct", &callbacks, false);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, stop), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        for (n, v) in values {
            let vr = by_name(n).expect("a variable").0;
            assert_eq!(fmi2SetReal(c, &vr, 1, v), fmi2OK);
        }
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        c
    }
}

/// Value references of every Real output.
pub fn real_outputs() -> Vec<fmi2ValueReference> {
    VARIABLES
        .iter()
        .filter(|v| v.causality() == Causality::Output && v.fmi_type() == FmiType::Real)
        .map(|v| by_name(v.name).unwrap().0)
        .collect()
}

pub fn vr(name: &str) -> fmi2ValueReference {
    by_name(name).expect("a variable").0
}

/// One `fmi2DoStep` from `t` by `h`, then `fmi2GetReal` of `vrs` into `out`.
pub fn step_and_read(
    c: fmi2Component,
    t: f64,
    h: f64,
    vrs: &[fmi2ValueReference],
    out: &mut [f64],
) {
    assert_eq!(out.len(), vrs.len());
    // SAFETY: a live instance and arrays of the given length.
    unsafe {
        assert_eq!(fmi2DoStep(c, t, h, 1), fmi2OK);
        assert_eq!(
            fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
            fmi2OK
        );
    }
}

pub fn free(c: fmi2Component) {
    // SAFETY: a live instance, freed once.
    unsafe { fmi2FreeInstance(c) }
}

/// The number of continuous states and of event indicators of the model description.
pub const NX: usize = 14;
pub const NZ: usize = 8;

/// A model-exchange instance, logging off, initialized with the Real parameters or inputs
/// `values` and through the initial event iteration: in continuous-time mode at t = 0.
pub fn me_instance(values: &[(&str, f64)]) -> fmi2Component {
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    // SAFETY: valid callbacks for the duration of each call.
    unsafe {
        let c = instantiate_for(fmi2ModelExchange, "direct me", &callbacks, false);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        for (n, v) in values {
            let vr = by_name(n).expect("a variable").0;
            assert_eq!(fmi2SetReal(c, &vr, 1, v), fmi2OK);
        }
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        event_iteration(c);
        assert_eq!(fmi2EnterContinuousTimeMode(c), fmi2OK);
        c
    }
}

/// fmi2NewDiscreteStates until no new discrete states are needed (in event mode); true if
/// the continuous states changed.
pub fn event_iteration(c: fmi2Component) -> bool {
    let mut changed = false;
    loop {
        let mut info = fmi2EventInfo {
            newDiscreteStatesNeeded: fmi2False,
            terminateSimulation: fmi2False,
            nominalsOfContinuousStatesChanged: fmi2False,
            valuesOfContinuousStatesChanged: fmi2False,
            nextEventTimeDefined: fmi2False,
            nextEventTime: 0.0,
        };
        // SAFETY: a live instance and an event info to write.
        assert_eq!(unsafe { fmi2NewDiscreteStates(c, &mut info) }, fmi2OK);
        assert_eq!(info.terminateSimulation, fmi2False);
        changed |= info.valuesOfContinuousStatesChanged != fmi2False;
        if info.newDiscreteStatesNeeded == fmi2False {
            return changed;
        }
    }
}

#[path = "euler.rs"]
pub mod euler;

/// The FMI 2.0 model-exchange calls of an instance, for the [`euler::Euler`] master.
pub struct Calls(pub fmi2Component);

impl euler::Calls for Calls {
    fn get_states(&self, x: &mut [f64]) {
        // SAFETY: a live instance and an array of its length.
        assert_eq!(
            unsafe { fmi2GetContinuousStates(self.0, x.as_mut_ptr(), x.len()) },
            fmi2OK
        );
    }

    fn get_indicators(&self, z: &mut [f64]) {
        // SAFETY: a live instance and an array of its length.
        assert_eq!(
            unsafe { fmi2GetEventIndicators(self.0, z.as_mut_ptr(), z.len()) },
            fmi2OK
        );
    }

    #[inline]
    fn evaluate(&self, t: f64, x: &[f64], dx: &mut [f64], z: &mut [f64]) -> bool {
        // SAFETY: a live instance in continuous-time mode and arrays of their lengths.
        unsafe {
            fmi2SetTime(self.0, t) == fmi2OK
                && fmi2SetContinuousStates(self.0, x.as_ptr(), x.len()) == fmi2OK
                && fmi2GetDerivatives(self.0, dx.as_mut_ptr(), dx.len()) == fmi2OK
                && fmi2GetEventIndicators(self.0, z.as_mut_ptr(), z.len()) == fmi2OK
        }
    }

    fn completed_step(&self) -> bool {
        let (mut enter, mut terminate) = (fmi2False, fmi2False);
        // SAFETY: a live instance in continuous-time mode, two flags to write.
        let status =
            unsafe { fmi2CompletedIntegratorStep(self.0, fmi2True, &mut enter, &mut terminate) };
        assert_eq!(status, fmi2OK);
        enter != fmi2False
    }

    fn handle_event(&self, x: &mut [f64]) {
        // SAFETY: a live instance in continuous-time mode.
        assert_eq!(unsafe { fmi2EnterEventMode(self.0) }, fmi2OK);
        if event_iteration(self.0) {
            euler::Calls::get_states(self, x);
        }
        // SAFETY: a live instance in event mode.
        assert_eq!(unsafe { fmi2EnterContinuousTimeMode(self.0) }, fmi2OK);
    }
}

/// A minimal model-exchange master over an instance of [`me_instance`]: forward Euler, the
/// event indicators checked after every step. One evaluation is fmi2SetTime +
/// fmi2SetContinuousStates + fmi2GetDerivatives + fmi2GetEventIndicators.
pub type Euler = euler::Euler<Calls, NX, NZ>;
