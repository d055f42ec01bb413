//! An FMI 3.0 instance driven through the exported `fmi3*` functions of the library itself
//! (no loader), as a minimal master: shared by `tests/fmi_alloc.rs` and `benches/fmi3.rs`.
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

/// The FMI 3.0 twin of `direct::Euler`: forward Euler with step `h`, the event indicators
/// checked after every step. One evaluation is fmi3SetTime + fmi3SetContinuousStates +
/// fmi3GetContinuousStateDerivatives + fmi3GetEventIndicators.
pub struct Euler3 {
    pub c: fmi3Instance,
    pub t: f64,
    pub x: [f64; NX],
    pub dx: [f64; NX],
    pub z: [f64; NZ],
    pub events: usize,
}

impl Euler3 {
    /// A master over an instance of [`me_instance`], at its current time `t`.
    pub fn new(c: fmi3Instance, t: f64) -> Euler3 {
        let mut e = Euler3 {
            c,
            t,
            x: [0.0; NX],
            dx: [0.0; NX],
            z: [0.0; NZ],
            events: 0,
        };
        // SAFETY: a live instance in Continuous-Time Mode and arrays of their lengths.
        unsafe {
            assert_eq!(fmi3GetContinuousStates(c, e.x.as_mut_ptr(), NX), fmi3OK);
            assert_eq!(fmi3GetEventIndicators(c, e.z.as_mut_ptr(), NZ), fmi3OK);
        }
        e.evaluate();
        e
    }

    /// One evaluation at (t, x): derivatives and event indicators.
    #[inline]
    pub fn evaluate(&mut self) {
        // SAFETY: a live instance in Continuous-Time Mode and arrays of their lengths.
        unsafe {
            let ok = fmi3SetTime(self.c, self.t) == fmi3OK
                && fmi3SetContinuousStates(self.c, self.x.as_ptr(), NX) == fmi3OK
                && fmi3GetContinuousStateDerivatives(self.c, self.dx.as_mut_ptr(), NX) == fmi3OK
                && fmi3GetEventIndicators(self.c, self.z.as_mut_ptr(), NZ) == fmi3OK;
            assert!(ok, "an evaluation failed at t = {}", self.t);
        }
    }

    /// One Euler step of `h`; at a sign change of an indicator, the event iteration at the
    /// step's end.
    pub fn step(&mut self, h: f64) {
        let before = self.z;
        for (x, dx) in self.x.iter_mut().zip(&self.dx) {
            *x += h * dx;
        }
        self.t += h;
        self.evaluate();
        let (mut enter, mut terminate) = (false, false);
        // SAFETY: a live instance in Continuous-Time Mode, two flags to write.
        unsafe {
            assert_eq!(
                fmi3CompletedIntegratorStep(self.c, true, &mut enter, &mut terminate),
                fmi3OK
            );
        }
        let crossed = before
            .iter()
            .zip(&self.z)
            .any(|(a, b)| (*a > 0.0) != (*b > 0.0));
        if crossed || enter {
            self.events += 1;
            // SAFETY: a live instance; the event iteration, then the states it projected.
            unsafe {
                assert_eq!(fmi3EnterEventMode(self.c), fmi3OK);
                if me_event_iteration(self.c) {
                    assert_eq!(
                        fmi3GetContinuousStates(self.c, self.x.as_mut_ptr(), NX),
                        fmi3OK
                    );
                }
                assert_eq!(fmi3EnterContinuousTimeMode(self.c), fmi3OK);
            }
            self.evaluate();
        }
    }

    /// Steps of `h` until `t_end`.
    pub fn run_to(&mut self, t_end: f64, h: f64) {
        while self.t < t_end - 0.5 * h {
            self.step(h);
        }
    }
}
