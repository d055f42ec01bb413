//! A panic inside an entry point is caught at the C boundary: the call returns fmi2Error with
//! a message, never aborts the importer's process; the instance is then in the error state,
//! where only reads and recovery are allowed, and fmi2SetFMUstate, fmi2Reset and
//! fmi2FreeInstance recover or release it. The panic comes from the test-only feature
//! `panic-probe` (its value reference panics when looked up), so this test calls the library
//! built with it, not the shipped binary.

mod capi;
#[path = "support/direct.rs"]
mod direct;
mod packaged;

use raildrive::fmi::types::*;
use raildrive::fmi::*;
use raildrive::model::variables::by_name;
use std::ptr::null_mut;

fn vr(name: &str) -> u32 {
    by_name(name).expect("a variable").0
}

fn instance(name: &str) -> fmi2Component {
    capi::capture_log();
    let callbacks = capi::callbacks();
    // SAFETY: fmi-sys's callbacks struct is the standard's, as this crate's is
    // (tests/abi_types.rs).
    let c = unsafe { direct::instantiate(name, (&raw const callbacks).cast(), false) };
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
    }
    c
}

fn last_message(name: &str) -> String {
    capi::messages_of(name)
        .pop()
        .map(|(_, m)| m)
        .unwrap_or_default()
}

type Probe = unsafe fn(fmi2Component) -> fmi2Status;

/// Every function that looks value references up, called with the probe.
#[rustfmt::skip]
const PROBES: &[(&str, Probe)] = &[
    ("fmi2GetReal", |c| unsafe { let mut v = 0.0; fmi2GetReal(c, &PANIC_PROBE, 1, &mut v) }),
    ("fmi2GetInteger", |c| unsafe { let mut v = 0; fmi2GetInteger(c, &PANIC_PROBE, 1, &mut v) }),
    ("fmi2GetBoolean", |c| unsafe { let mut v = 0; fmi2GetBoolean(c, &PANIC_PROBE, 1, &mut v) }),
    ("fmi2SetReal", |c| unsafe { fmi2SetReal(c, &PANIC_PROBE, 1, &1.0) }),
    ("fmi2SetInteger", |c| unsafe { fmi2SetInteger(c, &PANIC_PROBE, 1, &1) }),
    ("fmi2SetBoolean", |c| unsafe { fmi2SetBoolean(c, &PANIC_PROBE, 1, &1) }),
    ("fmi2SetRealInputDerivatives", |c| unsafe { fmi2SetRealInputDerivatives(c, &PANIC_PROBE, 1, &1, &1.0) }),
    ("fmi2GetRealOutputDerivatives", |c| unsafe { let mut v = 0.0; fmi2GetRealOutputDerivatives(c, &PANIC_PROBE, 1, &1, &mut v) }),
];

#[test]
fn a_panic_is_caught_logged_and_recovered_from() {
    for (k, &(function, probe)) in PROBES.iter().enumerate() {
        // Recovery alternates between the two ways the standard allows.
        let by_state = k % 2 == 0;
        let name = format!("panic {function}");
        let c = instance(&name);
        // SAFETY: a live instance and valid arguments, but for the probe under test.
        unsafe {
            assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), fmi2OK);
            let mut saved: fmi2FMUstate = null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut saved), fmi2OK);

            let status = probe(c);
            assert!(
                status == fmi2Error || status == fmi2Fatal,
                "{function}: {status}"
            );
            let last = last_message(&name);
            assert!(
                last.starts_with(&format!("{function}: internal error: panic probe"))
                    && last.contains("the instance is in the error state"),
                "{last}"
            );

            // The error state: reads are allowed, nothing else but recovery.
            let mut m12 = f64::NAN;
            assert_eq!(fmi2GetReal(c, &vr("M12"), 1, &mut m12), fmi2OK);
            assert!(m12.is_finite());
            assert_eq!(fmi2DoStep(c, 0.5, 0.5, 1), fmi2Error);
            let last = last_message(&name);
            assert!(last.ends_with("not allowed in the error state"), "{last}");
            let mut copy: fmi2FMUstate = null_mut();
            assert_eq!(
                fmi2GetFMUstate(c, &mut copy),
                fmi2Error,
                "no state of a broken instance"
            );

            if by_state {
                assert_eq!(fmi2SetFMUstate(c, saved), fmi2OK);
                assert_eq!(
                    fmi2DoStep(c, 0.5, 0.5, 1),
                    fmi2OK,
                    "back where the state was taken"
                );
            } else {
                assert_eq!(fmi2Reset(c), fmi2OK);
                assert_eq!(
                    fmi2EnterInitializationMode(c),
                    fmi2OK,
                    "back to instantiated"
                );
            }
            assert_eq!(fmi2FreeFMUstate(c, &mut saved), fmi2OK);
            fmi2FreeInstance(c);
        }
    }
    // A broken instance can be freed as it is.
    let c = instance("panic free");
    // SAFETY: a live instance, freed once.
    unsafe {
        assert_eq!(PROBES[0].1(c), fmi2Error);
        fmi2FreeInstance(c);
        assert_eq!(fmi2Reset(c), fmi2Error, "freed");
    }
}
