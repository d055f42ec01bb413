//! An FMI 3.0 instance driven through the exported `fmi3*` functions of the library itself
//! (no loader), as a minimal master: shared by `tests/fmi_alloc.rs` and `benches/fmi3.rs`,
//! which load `direct.rs` beside it (its model-exchange master is `direct::euler`).
#![allow(dead_code)] // each user takes a different part

use raildrive::fmi3::types::*;
use raildrive::fmi3::*;
use raildrive::model::variables::by_name;
use std::ffi::CString;
use std::ptr::{null, null_mut};

/// A co-simulation instance in Step Mode at t = 0, stop time `stop`, logging off, no
/// callbacks, with the Float64 parameters or inputs `values` (name, value) set in
/// initialization mode; with `event_mode`, the Event Mode after initialization has been left
/// already.
pub fn instance(
    stop: f64,
    early_return: bool,
    event_mode: bool,
    values: &[(&str, f64)],
) -> fmi3Instance {
    let token = CString::new(instantiation_token()).unwrap();
    // SAFETY: valid strings; no callbacks.
    unsafe {
        let c = fmi3InstantiateCoSimulation(
            c"direct3".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            event_mode,
            early_return,
            null(),
            0,
            null_mut(),
            None,
            None,
        );
        assert!(!c.is_null());
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, true, stop),
            fmi3OK
        );
        for (name, x) in values {
            let vr = by_name(name).expect("a variable").0;
            assert_eq!(fmi3SetFloat64(c, &vr, 1, x, 1), fmi3OK);
        }
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        if event_mode {
            update_discrete_states(c);
            assert_eq!(fmi3EnterStepMode(c), fmi3OK);
        }
        c
    }
}

/// What one `fmi3DoStep` returned: (eventHandlingNeeded, earlyReturn, lastSuccessfulTime).
pub fn step(c: fmi3Instance, t: f64, h: f64) -> (bool, bool, f64) {
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, f64::NAN);
    // SAFETY: a live instance and four output slots.
    let status = unsafe {
        fmi3DoStep(
            c,
            t,
            h,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        )
    };
    debug_assert_eq!(status, fmi3OK);
    (event, early, last)
}

/// `fmi3GetFloat64` of `vrs` into `out`.
pub fn read(c: fmi3Instance, vrs: &[u32], out: &mut [f64]) {
    // SAFETY: arrays of the given lengths.
    let status = unsafe { fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) };
    debug_assert_eq!(status, fmi3OK);
}

/// `fmi3UpdateDiscreteStates` in Event Mode (its flags are not needed here).
pub fn update_discrete_states(c: fmi3Instance) {
    let mut b = [false; 5];
    let mut next = 0.0;
    let [a, t, n, v, d] = &mut b;
    // SAFETY: a live instance and six output slots.
    let status = unsafe { fmi3UpdateDiscreteStates(c, a, t, n, v, d, &mut next) };
    assert_eq!(status, fmi3OK);
}

pub fn free(c: fmi3Instance) {
    // SAFETY: a live instance, freed once.
    unsafe { fmi3FreeInstance(c) }
}

/// The number of continuous states and of event indicators of the model description.
pub const NX: usize = 14;
pub const NZ: usize = 8;

/// A model-exchange instance, logging off, initialized with the Float64 parameters or inputs
/// `values` and through the initial event iteration: in Continuous-Time Mode at t = 0.
pub fn me_instance(values: &[(&str, f64)]) -> fmi3Instance {
    let token = CString::new(instantiation_token()).unwrap();
    // SAFETY: valid strings; no callbacks.
    unsafe {
        let c = fmi3InstantiateModelExchange(
            c"direct3 me".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            null_mut(),
            None,
        );
        assert!(!c.is_null());
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            fmi3OK
        );
        for (name, x) in values {
            let vr = by_name(name).expect("a variable").0;
            assert_eq!(fmi3SetFloat64(c, &vr, 1, x, 1), fmi3OK);
        }
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        me_event_iteration(c);
        assert_eq!(fmi3EnterContinuousTimeMode(c), fmi3OK);
        c
    }
}

/// fmi3UpdateDiscreteStates until no update is needed (in Event Mode); true if the
/// continuous states changed.
pub fn me_event_iteration(c: fmi3Instance) -> bool {
    let mut changed = false;
    loop {
        let (mut again, mut terminate, mut nominals, mut values, mut timed, mut next) =
            (false, false, false, false, false, 0.0);
        // SAFETY: a live instance and six output slots.
        let status = unsafe {
            fmi3UpdateDiscreteStates(
                c,
                &mut again,
                &mut terminate,
                &mut nominals,
                &mut values,
                &mut timed,
                &mut next,
            )
        };
        assert_eq!(status, fmi3OK);
        assert!(!terminate);
        changed |= values;
        if !again {
            return changed;
        }
    }
}

use super::direct::euler;

/// The FMI 3.0 model-exchange calls of an instance, for the [`euler::Euler`] master.
pub struct Calls(pub fmi3Instance);

impl euler::Calls for Calls {
    fn get_states(&self, x: &mut [f64]) {
        // SAFETY: a live instance and an array of its length.
        assert_eq!(
            unsafe { fmi3GetContinuousStates(self.0, x.as_mut_ptr(), x.len()) },
            fmi3OK
        );
    }

    fn get_indicators(&self, z: &mut [f64]) {
        // SAFETY: a live instance and an array of its length.
        assert_eq!(
            unsafe { fmi3GetEventIndicators(self.0, z.as_mut_ptr(), z.len()) },
            fmi3OK
        );
    }

    #[inline]
    fn evaluate(&self, t: f64, x: &[f64], dx: &mut [f64], z: &mut [f64]) -> bool {
        // SAFETY: a live instance in Continuous-Time Mode and arrays of their lengths.
        unsafe {
            fmi3SetTime(self.0, t) == fmi3OK
                && fmi3SetContinuousStates(self.0, x.as_ptr(), x.len()) == fmi3OK
                && fmi3GetContinuousStateDerivatives(self.0, dx.as_mut_ptr(), dx.len()) == fmi3OK
                && fmi3GetEventIndicators(self.0, z.as_mut_ptr(), z.len()) == fmi3OK
        }
    }

    fn completed_step(&self) -> bool {
        let (mut enter, mut terminate) = (false, false);
        // SAFETY: a live instance in Continuous-Time Mode, two flags to write.
        let status =
            unsafe { fmi3CompletedIntegratorStep(self.0, true, &mut enter, &mut terminate) };
        assert_eq!(status, fmi3OK);
        enter
    }

    fn handle_event(&self, x: &mut [f64]) {
        // SAFETY: a live instance in Continuous-Time Mode.
        assert_eq!(unsafe { fmi3EnterEventMode(self.0) }, fmi3OK);
        if me_event_iteration(self.0) {
            euler::Calls::get_states(self, x);
        }
        // SAFETY: a live instance in Event Mode.
        assert_eq!(unsafe { fmi3EnterContinuousTimeMode(self.0) }, fmi3OK);
    }
}

/// The FMI 3.0 model-exchange master over an instance of [`me_instance`]: forward Euler, the
/// event indicators checked after every step. One evaluation is fmi3SetTime +
/// fmi3SetContinuousStates + fmi3GetContinuousStateDerivatives + fmi3GetEventIndicators.
pub type Euler3 = euler::Euler<Calls, NX, NZ>;
