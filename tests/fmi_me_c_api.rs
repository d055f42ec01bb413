//! Model exchange through the packaged binary's C API (fmi-sys bindings): the FMI 2.0 ME state
//! machine for every function (the co-simulation ones refused), the FMU state of an ME
//! instance (its phase and time kept, bit-identical continuation, refused by a co-simulation
//! instance and the other way round). The bad arguments of the ME functions are rows of
//! `fmi_bad_input.rs`.

mod capi;
mod packaged;

use capi::*;
use fmi_sys::fmi2 as sys;
use packaged::{guid, vr};
use std::ptr::null_mut;

use capi::me_phases::{ANY, CONTINUOUS, EVENT, NOMINALS, NONE, READABLE, SETTABLE, STEPPING};

/// The FMI 2.0 model-exchange functions and the co-simulation ones (allowed nowhere in a
/// model-exchange instance), with valid arguments.
#[rustfmt::skip]
const ME_FUNCTIONS: &[(&str, &[&str], Call)] = &[
    ("fmi2SetupExperiment", &["instantiated"], |f| unsafe { lib().fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0) }),
    ("fmi2EnterInitializationMode", &["instantiated"], |f| unsafe { lib().fmi2EnterInitializationMode(f.c) }),
    ("fmi2ExitInitializationMode", &["initialization mode"], |f| unsafe { lib().fmi2ExitInitializationMode(f.c) }),
    ("fmi2Terminate", STEPPING, |f| unsafe { lib().fmi2Terminate(f.c) }),
    ("fmi2Reset", ANY, |f| unsafe { lib().fmi2Reset(f.c) }),
    ("fmi2GetReal", READABLE, |f| { let mut v = 0.0; unsafe { lib().fmi2GetReal(f.c, &vr("der(w1)"), 1, &mut v) } }),
    ("fmi2SetReal", SETTABLE, |f| f.set_real("tau_ext", 1.0)),
    ("fmi2EnterEventMode", STEPPING, |f| unsafe { lib().fmi2EnterEventMode(f.c) }),
    ("fmi2NewDiscreteStates", EVENT, |f| { let mut i = info(); unsafe { lib().fmi2NewDiscreteStates(f.c, &mut i) } }),
    ("fmi2EnterContinuousTimeMode", EVENT, |f| unsafe { lib().fmi2EnterContinuousTimeMode(f.c) }),
    ("fmi2CompletedIntegratorStep", CONTINUOUS, |f| { let (mut e, mut t) = (0, 0); unsafe { lib().fmi2CompletedIntegratorStep(f.c, 1, &mut e, &mut t) } }),
    ("fmi2SetTime", STEPPING, |f| unsafe { lib().fmi2SetTime(f.c, 0.0) }),
    ("fmi2SetContinuousStates", CONTINUOUS, |f| unsafe { lib().fmi2SetContinuousStates(f.c, [0.0; NX].as_ptr(), NX) }),
    ("fmi2GetDerivatives", READABLE, |f| unsafe { lib().fmi2GetDerivatives(f.c, [0.0; NX].as_mut_ptr(), NX) }),
    ("fmi2GetEventIndicators", READABLE, |f| unsafe { lib().fmi2GetEventIndicators(f.c, [0.0; NZ].as_mut_ptr(), NZ) }),
    ("fmi2GetContinuousStates", READABLE, |f| unsafe { lib().fmi2GetContinuousStates(f.c, [0.0; NX].as_mut_ptr(), NX) }),
    ("fmi2GetNominalsOfContinuousStates", NOMINALS, |f| unsafe { lib().fmi2GetNominalsOfContinuousStates(f.c, [0.0; NX].as_mut_ptr(), NX) }),
    ("fmi2GetDirectionalDerivative", READABLE, |f| {
        let mut dv = 0.0;
        unsafe { lib().fmi2GetDirectionalDerivative(f.c, &vr("der(w2)"), 1, &vr("e2"), 1, &1.0, &mut dv) }
    }),
    ("fmi2DoStep", NONE, |f| f.step(0.0, 0.001)),
    ("fmi2SetRealInputDerivatives", NONE, |f| unsafe { lib().fmi2SetRealInputDerivatives(f.c, &vr("tau_ext"), 1, &1, &0.0) }),
    ("fmi2GetRealOutputDerivatives", NONE, |f| { let mut v = 0.0; unsafe { lib().fmi2GetRealOutputDerivatives(f.c, &vr("x"), 1, &1, &mut v) } }),
    ("fmi2GetRealStatus", NONE, |f| { let mut t = 0.0; unsafe { lib().fmi2GetRealStatus(f.c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) } }),
    ("fmi2GetBooleanStatus", NONE, |f| { let mut b = 0; unsafe { lib().fmi2GetBooleanStatus(f.c, sys::fmi2StatusKind_fmi2Terminated, &mut b) } }),
    ("fmi2CancelStep", NONE, |f| unsafe { lib().fmi2CancelStep(f.c) }),
];

#[test]
fn every_function_follows_the_model_exchange_state_machine() {
    for (function, allowed, call) in ME_FUNCTIONS {
        for phase in ME_PHASES {
            let f = me_in_phase(&format!("me machine {function} {phase}"), phase);
            if allowed.contains(&phase) {
                let status = call(&f);
                assert_eq!(status, OK, "{function} in {phase}: {}", f.last());
            } else {
                assert_refused(&f, function, &["illegal call".into()], call);
            }
        }
    }
}

#[test]
fn model_exchange_functions_refuse_a_co_simulation_instance() {
    for (function, call) in [
        ("fmi2GetDerivatives", ME_FUNCTIONS[13].2),
        ("fmi2GetEventIndicators", ME_FUNCTIONS[14].2),
        ("fmi2GetContinuousStates", ME_FUNCTIONS[15].2),
    ] {
        let f = Fmu::in_phase(&format!("cs {function}"), "initialization mode");
        let says = "a function of model exchange, but the instance was instantiated for \
                    co-simulation";
        assert_refused(&f, function, &[says.into()], call);
    }
}

/// The continuous states and derivatives of an instance in continuous-time mode after `n`
/// forward-Euler steps of 1 ms from its present (the derivatives as it gives them).
fn euler(f: &Fmu, t0: f64, n: usize) -> Vec<[f64; NX]> {
    let l = lib();
    let mut x = [0.0; NX];
    let mut dx = [0.0; NX];
    let mut out = Vec::new();
    // SAFETY: a live instance in continuous-time mode; arrays of their lengths.
    unsafe {
        assert_eq!(l.fmi2GetContinuousStates(f.c, x.as_mut_ptr(), NX), OK);
        for k in 1..=n {
            assert_eq!(l.fmi2GetDerivatives(f.c, dx.as_mut_ptr(), NX), OK);
            for i in 0..NX {
                x[i] += 1e-3 * dx[i];
            }
            assert_eq!(l.fmi2SetTime(f.c, t0 + k as f64 * 1e-3), OK);
            assert_eq!(l.fmi2SetContinuousStates(f.c, x.as_ptr(), NX), OK);
            out.push(x);
        }
    }
    out
}

#[test]
fn an_fmu_state_keeps_the_phase_time_and_states_and_stays_with_its_interface() {
    let f = me_in_phase("me state", "continuous-time mode");
    euler(&f, 0.0, 200);
    let saved = f.get_state();
    let blob = f.serialize(saved);
    let first = euler(&f, 0.2, 300);
    assert_eq!(f.set_state(saved), OK, "{}", f.last());
    assert_eq!(
        euler(&f, 0.2, 300),
        first,
        "the continuation after fmi2SetFMUstate"
    );

    let other = me_in_phase("me state, second", "instantiated");
    let mut restored: sys::fmi2FMUstate = null_mut();
    // SAFETY: a serialized state of `blob.len()` bytes, a slot for the new state.
    let status = unsafe {
        lib().fmi2DeSerializeFMUstate(other.c, blob.as_ptr().cast(), blob.len(), &mut restored)
    };
    assert_eq!(status, OK, "{}", other.last());
    assert_eq!(other.set_state(restored), OK, "{}", other.last());
    assert_eq!(
        euler(&other, 0.2, 300),
        first,
        "the continuation in a second instance, in continuous-time mode at once"
    );
    other.free_state(restored);

    let cs = Fmu::in_phase("cs, given an me state", "step complete");
    assert_refused(
        &cs,
        "fmi2SetFMUstate",
        &["saved by an instance for model exchange; this instance is for co-simulation".into()],
        |c| c.set_state(saved),
    );
    let cs_state = cs.get_state();
    assert_refused(
        &f,
        "fmi2SetFMUstate",
        &["saved by an instance for co-simulation; this instance is for model exchange".into()],
        |m| m.set_state(cs_state),
    );
    cs.free_state(cs_state);
    f.free_state(saved);
}

#[test]
fn unknown_interfaces_are_refused_at_instantiation() {
    assert!(instantiate("me refusal", 2, guid(), false).is_null());
    let last = messages_of("me refusal").pop().unwrap().1;
    assert!(
        last.contains("fmuType = 2 is not an FMI 2.0 interface"),
        "{last}"
    );
}
