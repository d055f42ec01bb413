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
