//! FMI 3.0 model exchange through the packaged binary's C API (fmi-sys bindings): the FMI 3.0
//! ME state machine for every function (the co-simulation ones refused), the ME functions
//! refusing a co-simulation instance, the FMU state of an ME instance (its phase and time kept,
//! bit-identical continuation in the same and another instance, refused by a co-simulation
//! instance and the other way round), the same evaluations as FMI 2.0 model exchange bit for
//! bit, the event-indicator variables and the directional derivatives. The bad arguments of
//! the ME functions are rows of `fmi_bad_input.rs`.

mod capi;
mod capi3;
mod packaged;

use capi::ME_PHASES;
use capi3::{ERROR, Flags, Fmu3, NX, NZ, OK, assert_refused, instantiate_me, lib};
use fmi_sys::fmi3 as sys;
use packaged::vr;
use raildrive::model::variables::RAILDRIVE;
use std::ptr::null_mut;

type Call = fn(&Fmu3) -> u32;

use capi::me_phases::{ANY, CONTINUOUS, EVENT, NOMINALS, NONE, READABLE, SETTABLE, STEPPING};

fn update(f: &Fmu3) -> u32 {
    let mut b = [false; 5];
    let mut next = 0.0;
    let [a, t, n, v, d] = &mut b;
    // SAFETY: a live instance and six output slots.
    unsafe { lib().fmi3UpdateDiscreteStates(f.c, a, t, n, v, d, &mut next) }
}

/// The FMI 3.0 model-exchange functions and the co-simulation ones (allowed nowhere in a
/// model-exchange instance), with valid arguments.
#[rustfmt::skip]
const ME_FUNCTIONS: &[(&str, &[&str], Call)] = &[
    ("fmi3EnterInitializationMode", &["instantiated"], |f| unsafe { lib().fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, false, 0.0) }),
    ("fmi3ExitInitializationMode", &["initialization mode"], |f| unsafe { lib().fmi3ExitInitializationMode(f.c) }),
    ("fmi3Terminate", STEPPING, |f| unsafe { lib().fmi3Terminate(f.c) }),
    ("fmi3Reset", ANY, |f| unsafe { lib().fmi3Reset(f.c) }),
    ("fmi3GetFloat64", READABLE, |f| { let mut v = 0.0; unsafe { lib().fmi3GetFloat64(f.c, &vr("der(w1)"), 1, &mut v, 1) } }),
    ("fmi3SetFloat64", SETTABLE, |f| f.set_real("tau_ext", 1.0)),
    ("fmi3EnterEventMode", CONTINUOUS, |f| unsafe { lib().fmi3EnterEventMode(f.c) }),
    ("fmi3UpdateDiscreteStates", EVENT, update),
    ("fmi3EnterContinuousTimeMode", EVENT, |f| unsafe { lib().fmi3EnterContinuousTimeMode(f.c) }),
    ("fmi3CompletedIntegratorStep", CONTINUOUS, |f| { let (mut e, mut t) = (true, true); unsafe { lib().fmi3CompletedIntegratorStep(f.c, true, &mut e, &mut t) } }),
    ("fmi3SetTime", STEPPING, |f| unsafe { lib().fmi3SetTime(f.c, 0.0) }),
    ("fmi3SetContinuousStates", CONTINUOUS, |f| unsafe { lib().fmi3SetContinuousStates(f.c, [0.0; NX].as_ptr(), NX) }),
    ("fmi3GetContinuousStateDerivatives", READABLE, |f| unsafe { lib().fmi3GetContinuousStateDerivatives(f.c, [0.0; NX].as_mut_ptr(), NX) }),
    ("fmi3GetEventIndicators", READABLE, |f| unsafe { lib().fmi3GetEventIndicators(f.c, [0.0; NZ].as_mut_ptr(), NZ) }),
    ("fmi3GetContinuousStates", READABLE, |f| unsafe { lib().fmi3GetContinuousStates(f.c, [0.0; NX].as_mut_ptr(), NX) }),
    ("fmi3GetNominalsOfContinuousStates", NOMINALS, |f| unsafe { lib().fmi3GetNominalsOfContinuousStates(f.c, [0.0; NX].as_mut_ptr(), NX) }),
    ("fmi3GetNumberOfContinuousStates", ANY, |f| { let mut n = 0; unsafe { lib().fmi3GetNumberOfContinuousStates(f.c, &mut n) } }),
    ("fmi3GetNumberOfEventIndicators", ANY, |f| { let mut n = 0; unsafe { lib().fmi3GetNumberOfEventIndicators(f.c, &mut n) } }),
    ("fmi3GetDirectionalDerivative", READABLE, |f| {
        let mut dv = 0.0;
        unsafe { lib().fmi3GetDirectionalDerivative(f.c, &vr("der(w2)"), 1, &vr("e2"), 1, &1.0, 1, &mut dv, 1) }
    }),
    ("fmi3DoStep", NONE, |f| f.step(0.0, 0.001).status),
    ("fmi3EnterStepMode", NONE, |f| unsafe { lib().fmi3EnterStepMode(f.c) }),
    ("fmi3GetOutputDerivatives", NONE, |f| { let mut v = 0.0; unsafe { lib().fmi3GetOutputDerivatives(f.c, &vr("x"), 1, &1, &mut v, 1) } }),
];

#[test]
fn every_function_follows_the_model_exchange_state_machine() {
    for (function, allowed, call) in ME_FUNCTIONS {
        for phase in ME_PHASES {
            let f = Fmu3::me_in_phase(&format!("me3 machine {function} {phase}"), phase);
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
fn the_initial_event_iteration_ends_and_needs_no_time_event() {
    let f = Fmu3::me_in_phase("me3 initial", "initialization mode");
    // SAFETY: a live instance.
    assert_eq!(unsafe { lib().fmi3ExitInitializationMode(f.c) }, OK);
    let [again, terminate, nominals, _, time_event] = f.update_me();
    assert!(!again && !terminate && !nominals && !time_event);
}

#[test]
fn model_exchange_functions_refuse_a_co_simulation_instance() {
    let says = "a function of model exchange, but the instance was instantiated for co-simulation";
    for (function, call) in [
        ("fmi3GetContinuousStateDerivatives", ME_FUNCTIONS[12].2),
        ("fmi3GetEventIndicators", ME_FUNCTIONS[13].2),
        ("fmi3GetContinuousStates", ME_FUNCTIONS[14].2),
        ("fmi3GetNumberOfContinuousStates", ME_FUNCTIONS[16].2),
        ("fmi3GetNumberOfEventIndicators", ME_FUNCTIONS[17].2),
    ] {
        // (Initialization mode: a phase both interfaces have, so the interface decides.)
        let f = Fmu3::new(&format!("cs3 {function}"), Flags::default());
        assert_eq!(ME_FUNCTIONS[0].2(&f), OK);
        assert_refused(&f, function, &[says.into()], call);
    }
    let f = Fmu3::started(
        "cs3 fmi3EnterContinuousTimeMode",
        Flags {
            event_mode: true,
            ..Flags::default()
        },
        1,
        1.0,
    );
    // SAFETY: a live instance.
    assert_eq!(unsafe { lib().fmi3EnterEventMode(f.c) }, OK);
    assert_refused(
        &f,
        "fmi3EnterContinuousTimeMode",
        &[says.into()],
        ME_FUNCTIONS[8].2,
    );
    let f = Fmu3::started("cs3 fmi3GetDirectionalDerivative", Flags::default(), 1, 1.0);
    assert_refused(
        &f,
        "fmi3GetDirectionalDerivative",
        &["not supported in co-simulation".into()],
        ME_FUNCTIONS[18].2,
    );
    // And the other way round: Step Mode is co-simulation's.
    let me = Fmu3::me_in_phase("me3 fmi3EnterStepMode", "event mode");
    assert_refused(
        &me,
        "fmi3EnterStepMode",
        &[
            "a function of co-simulation, but the instance was instantiated for model exchange"
                .into(),
        ],
        ME_FUNCTIONS[20].2,
    );
}

#[test]
fn counts_and_event_indicator_variables() {
    let f = Fmu3::me_in_phase("me3 counts", "continuous-time mode");
    let (mut nx, mut nz) = (0, 0);
    // SAFETY: a live instance and output slots.
    unsafe {
        assert_eq!(lib().fmi3GetNumberOfContinuousStates(f.c, &mut nx), OK);
        assert_eq!(lib().fmi3GetNumberOfEventIndicators(f.c, &mut nz), OK);
    }
    assert_eq!((nx, nz), (NX, NZ));
    let mut z = [f64::NAN; NZ];
    // SAFETY: an array of NZ.
    assert_eq!(
        unsafe { lib().fmi3GetEventIndicators(f.c, z.as_mut_ptr(), NZ) },
        OK
    );
    let vrs: Vec<u32> = (0..NZ)
        .map(|k| fmu_interface::fmi3::event_indicator_reference(&RAILDRIVE, k))
        .collect();
    let read = f.get_reals(&vrs);
    assert_eq!(
        read.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        z.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        "event_indicator_k is indicator k"
    );
    assert_refused(
        &f,
        "fmi3SetFloat64",
        &["event_indicator_1".into(), "cannot be set".into()],
        |f| {
            // SAFETY: one value reference and one value.
            unsafe { lib().fmi3SetFloat64(f.c, &vrs[0], 1, &1.0, 1) }
        },
    );
}

/// The continuous states of an instance in continuous-time mode after `n` forward-Euler steps
/// of 1 ms from its present (the derivatives as it gives them), with the derivatives and
/// indicators of each step, as bits.
fn euler3(f: &Fmu3, t0: f64, n: usize) -> Vec<Vec<u64>> {
    let l = lib();
    let mut x = [0.0; NX];
    let mut dx = [0.0; NX];
    let mut z = [0.0; NZ];
    let mut out = Vec::new();
    // SAFETY: a live instance in continuous-time mode; arrays of their lengths.
    unsafe {
        assert_eq!(l.fmi3GetContinuousStates(f.c, x.as_mut_ptr(), NX), OK);
        for k in 1..=n {
            assert_eq!(
                l.fmi3GetContinuousStateDerivatives(f.c, dx.as_mut_ptr(), NX),
                OK
            );
            assert_eq!(l.fmi3GetEventIndicators(f.c, z.as_mut_ptr(), NZ), OK);
            for i in 0..NX {
                x[i] += 1e-3 * dx[i];
            }
            assert_eq!(l.fmi3SetTime(f.c, t0 + k as f64 * 1e-3), OK);
            assert_eq!(l.fmi3SetContinuousStates(f.c, x.as_ptr(), NX), OK);
            let (mut e, mut t) = (true, true);
            assert_eq!(l.fmi3CompletedIntegratorStep(f.c, true, &mut e, &mut t), OK);
            assert!(!e && !t);
            out.push(x.iter().chain(&dx).chain(&z).map(|v| v.to_bits()).collect());
        }
    }
    out
}

/// The same as [`euler3`] through FMI 2.0 model exchange.
fn euler2(f: &capi::Fmu, t0: f64, n: usize) -> Vec<Vec<u64>> {
    let l = capi::lib();
    let mut x = [0.0; NX];
    let mut dx = [0.0; NX];
    let mut z = [0.0; NZ];
    let mut out = Vec::new();
    // SAFETY: a live instance in continuous-time mode; arrays of their lengths.
    unsafe {
        assert_eq!(l.fmi2GetContinuousStates(f.c, x.as_mut_ptr(), NX), capi::OK);
        for k in 1..=n {
            assert_eq!(l.fmi2GetDerivatives(f.c, dx.as_mut_ptr(), NX), capi::OK);
            assert_eq!(l.fmi2GetEventIndicators(f.c, z.as_mut_ptr(), NZ), capi::OK);
            for i in 0..NX {
                x[i] += 1e-3 * dx[i];
            }
            assert_eq!(l.fmi2SetTime(f.c, t0 + k as f64 * 1e-3), capi::OK);
            assert_eq!(l.fmi2SetContinuousStates(f.c, x.as_ptr(), NX), capi::OK);
            let (mut e, mut t) = (1, 1);
            assert_eq!(
                l.fmi2CompletedIntegratorStep(f.c, 1, &mut e, &mut t),
                capi::OK
            );
            out.push(x.iter().chain(&dx).chain(&z).map(|v| v.to_bits()).collect());
        }
    }
    out
}

#[test]
fn the_evaluations_are_fmi2_model_exchange_bit_for_bit() {
    let f3 = Fmu3::me_in_phase("me3 vs me2", "continuous-time mode");
    let f2 = capi::me_in_phase("me2 vs me3", "continuous-time mode");
    assert_eq!(euler3(&f3, 0.0, 500), euler2(&f2, 0.0, 500));
    let (mut n3, mut n2) = ([0.0; NX], [0.0; NX]);
    // SAFETY: arrays of NX.
    unsafe {
        assert_eq!(
            lib().fmi3GetNominalsOfContinuousStates(f3.c, n3.as_mut_ptr(), NX),
            OK
        );
        assert_eq!(
            capi::lib().fmi2GetNominalsOfContinuousStates(f2.c, n2.as_mut_ptr(), NX),
            capi::OK
        );
    }
    assert_eq!(n3, n2);
    // The nominals at the start are the description's.
    let xml = raildrive::model_description_fmi3().xml;
    for (k, &(state, _)) in RAILDRIVE.continuous_states().iter().enumerate() {
        let name = RAILDRIVE.variables[state as usize].name;
        let at = xml.find(&format!(" name=\"{name}\" ")).unwrap();
        let element = &xml[at..at + xml[at..].find("/>").unwrap()];
        assert!(
            element.contains(&format!(" nominal=\"{}\"", n3[k])),
            "{element}"
        );
    }
}

#[test]
fn an_fmu_state_keeps_the_phase_time_and_states_and_stays_with_its_interface() {
    let f = Fmu3::me_in_phase("me3 state", "continuous-time mode");
    euler3(&f, 0.0, 200);
    let saved = f.get_state();
    let blob = f.serialize(saved);
    let first = euler3(&f, 0.2, 300);
    assert_eq!(f.set_state(saved), OK, "{}", f.last());
    assert_eq!(
        euler3(&f, 0.2, 300),
        first,
        "the continuation after fmi3SetFMUState"
    );

    let other = Fmu3::me_in_phase("me3 state, second", "instantiated");
    let mut restored: sys::fmi3FMUState = null_mut();
    // SAFETY: a serialized state of `blob.len()` bytes, a slot for the new state.
    let status =
        unsafe { lib().fmi3DeserializeFMUState(other.c, blob.as_ptr(), blob.len(), &mut restored) };
    assert_eq!(status, OK, "{}", other.last());
    assert_eq!(other.set_state(restored), OK, "{}", other.last());
    assert_eq!(
        euler3(&other, 0.2, 300),
        first,
        "the continuation in a second instance, in continuous-time mode at once"
    );
    other.free_state(restored);

    let cs = Fmu3::started("cs3, given an me state", Flags::default(), 1, 1.0);
    assert_refused(
        &cs,
        "fmi3SetFMUState",
        &["saved by an instance for model exchange; this instance is for co-simulation".into()],
        |c| c.set_state(saved),
    );
    let cs_state = cs.get_state();
    assert_refused(
        &f,
        "fmi3SetFMUState",
        &["saved by an instance for co-simulation; this instance is for model exchange".into()],
        |m| m.set_state(cs_state),
    );
    cs.free_state(cs_state);
    f.free_state(saved);

    // An FMI 2.0 model-exchange blob is not an FMI 3.0 one.
    let f2 = capi::me_in_phase("me2 blob", "continuous-time mode");
    let s2 = f2.get_state();
    let blob2 = f2.serialize(s2);
    f2.free_state(s2);
    let mut none: sys::fmi3FMUState = null_mut();
    assert_refused(
        &f,
        "fmi3DeserializeFMUState",
        &["FMI 2.0".into()],
        |m| unsafe {
            // SAFETY: a blob of its length, a slot.
            lib().fmi3DeserializeFMUState(m.c, blob2.as_ptr(), blob2.len(), &mut none)
        },
    );
}

#[test]
fn directional_derivatives_are_fmi2_s_and_only_of_state_derivatives() {
    let f3 = Fmu3::me_in_phase("me3 jacobian", "continuous-time mode");
    let f2 = capi::me_in_phase("me2 jacobian", "continuous-time mode");
    let states = RAILDRIVE.continuous_states();
    let unknowns: Vec<u32> = states.iter().map(|&(_, d)| d).collect();
    let mut knowns: Vec<u32> = states.iter().map(|&(s, _)| s).collect();
    knowns.push(vr("tau_ext"));
    knowns.push(vr("f0_2"));
    for (j, _) in knowns.iter().enumerate() {
        let mut seed = vec![0.0; knowns.len()];
        seed[j] = 1.0;
        let (mut d3, mut d2) = (vec![0.0; NX], vec![0.0; NX]);
        // SAFETY: arrays of their lengths.
        unsafe {
            assert_eq!(
                lib().fmi3GetDirectionalDerivative(
                    f3.c,
                    unknowns.as_ptr(),
                    NX,
                    knowns.as_ptr(),
                    knowns.len(),
                    seed.as_ptr(),
                    seed.len(),
                    d3.as_mut_ptr(),
                    NX
                ),
                OK,
                "{}",
                f3.last()
            );
            assert_eq!(
                capi::lib().fmi2GetDirectionalDerivative(
                    f2.c,
                    unknowns.as_ptr(),
                    NX,
                    knowns.as_ptr(),
                    knowns.len(),
                    seed.as_ptr(),
                    d2.as_mut_ptr()
                ),
                capi::OK
            );
        }
        assert_eq!(d3, d2, "column {j}");
    }
    // An output is not an unknown the FMU differentiates: refused with its name.
    assert_refused(
        &f3,
        "fmi3GetDirectionalDerivative",
        &[
            "unknowns 20 is not a state derivative".into(),
            "(M12)".into(),
        ],
        |f| {
            let mut dv = 0.0;
            // SAFETY: one unknown, one known, one seed, one sensitivity.
            unsafe {
                lib().fmi3GetDirectionalDerivative(
                    f.c,
                    &vr("M12"),
                    1,
                    &vr("e2"),
                    1,
                    &1.0,
                    1,
                    &mut dv,
                    1,
                )
            }
        },
    );
    assert_refused(
        &f3,
        "fmi3GetDirectionalDerivative",
        &["nSeed = 2 differs from nKnowns = 1".into()],
        |f| {
            let mut dv = 0.0;
            // SAFETY: seeds of two.
            unsafe {
                lib().fmi3GetDirectionalDerivative(
                    f.c,
                    &vr("der(w1)"),
                    1,
                    &vr("e2"),
                    1,
                    [1.0, 1.0].as_ptr(),
                    2,
                    &mut dv,
                    1,
                )
            }
        },
    );
}

#[test]
fn instantiation_checks_the_token_and_the_name() {
    assert!(instantiate_me("me3 bad token", "{0}", null_mut()).is_null());
    assert!(instantiate_me("", capi3::token(), null_mut()).is_null());
    // A model-exchange instance is an FMI 3.0 instance: FMI 2.0 refuses its pointer.
    let f = Fmu3::me("me3 pointer");
    // SAFETY: the wrong pointer under test is checked against the registry.
    assert_eq!(unsafe { capi::lib().fmi2Reset(f.c) }, capi::ERROR);
    let _ = ERROR;
}

#[test]
fn a_state_with_the_importer_s_time_past_the_stop_time_round_trips() {
    // The fuzzer's case: the importer's solver evaluates past stopTime; the FMU state taken
    // there must deserialize (it was refused as inconsistent).
    let f = Fmu3::me("me3 past stop");
    // SAFETY: a live instance; each call's arguments are valid.
    unsafe {
        assert_eq!(
            lib().fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, true, 1e-9),
            OK
        );
        assert_eq!(lib().fmi3ExitInitializationMode(f.c), OK);
        while f.update_me()[0] {}
        assert_eq!(lib().fmi3EnterContinuousTimeMode(f.c), OK);
        assert_eq!(lib().fmi3SetTime(f.c, 0.5), OK);
    }
    let s = f.get_state();
    let blob = f.serialize(s);
    let mut restored: sys::fmi3FMUState = null_mut();
    // SAFETY: a blob of its length, a slot.
    let status =
        unsafe { lib().fmi3DeserializeFMUState(f.c, blob.as_ptr(), blob.len(), &mut restored) };
    assert_eq!(status, OK, "{}", f.last());
    assert_eq!(f.set_state(restored), OK, "{}", f.last());
    f.free_state(restored);
    f.free_state(s);
}

#[test]
fn an_overflowed_state_gives_errors_or_finite_values() {
    let f = Fmu3::me_in_phase("me3 overflow", "continuous-time mode");
    let mut x = [0.0; NX];
    // SAFETY: arrays of NX.
    unsafe {
        assert_eq!(lib().fmi3GetContinuousStates(f.c, x.as_mut_ptr(), NX), OK);
        x[2] = 1e308; // e2: the branch moment c12 * e2 overflows
        x[3] = -1e308;
        assert_eq!(lib().fmi3SetContinuousStates(f.c, x.as_ptr(), NX), OK);
    }
    assert_refused(
        &f,
        "fmi3GetContinuousStateDerivatives",
        &["is not finite".into()],
        |f| unsafe { lib().fmi3GetContinuousStateDerivatives(f.c, [0.0; NX].as_mut_ptr(), NX) },
    );
    let mut z = [f64::NAN; NZ];
    // SAFETY: an array of NZ.
    if unsafe { lib().fmi3GetEventIndicators(f.c, z.as_mut_ptr(), NZ) } == OK {
        assert!(z.iter().all(|v| v.is_finite()), "{z:?}");
    } else {
        assert!(
            f.last().contains("is not finite: the state overflowed"),
            "{}",
            f.last()
        );
    }
}
