//! Numerical robustness through the packaged C API: extreme but valid parameters either
//! simulate with finite outputs or are refused at initialization with a message naming the
//! parameter; every fmi2DoStep returns in bounded time, the internal step limit as
//! fmi2Discard with fmi2LastSuccessfulTime where it stopped, after which the instance can be
//! restored and go on. (`tests/model_robustness.rs` covers the model itself.)

mod capi;
mod packaged;

use capi::*;
use fmi_sys::fmi2 as sys;
use fmu_interface::{Causality, FmiType};
use raildrive::model::variables::VARIABLES;
use std::time::{Duration, Instant};

/// The Real outputs and locals: all must be finite after every step.
fn computed() -> Vec<u32> {
    VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            v.fmi_type() == FmiType::Real
                && matches!(v.causality(), Causality::Output | Causality::Local)
        })
        .map(|(i, _)| i as u32)
        .collect()
}

/// How a case ended.
#[derive(Debug, PartialEq)]
enum End {
    Simulated,
    Refused(String),
    StepLimit,
}

/// The case `values` (Real parameters and inputs) with `mechanism`, over 1 s in steps of 0.1 s.
fn simulate(name: &str, mechanism: i32, values: &[(&str, f64)]) -> End {
    let f = Fmu::new(name, false);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(lib().fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 1, 1.0), OK);
        assert_eq!(lib().fmi2EnterInitializationMode(f.c), OK);
        assert_eq!(
            lib().fmi2SetInteger(f.c, &packaged::vr("mechanism"), 1, &mechanism),
            OK
        );
    }
    for (n, x) in values {
        assert_eq!(
            f.set_real(n, *x),
            OK,
            "{name}: {n} = {x} is accepted when set"
        );
    }
    // SAFETY: a live instance.
    if unsafe { lib().fmi2ExitInitializationMode(f.c) } != OK {
        let why = f.last();
        assert!(
            why.contains("is invalid") && why.contains("stays in initialization mode"),
            "{why}"
        );
        return End::Refused(why);
    }
    let outputs = computed();
    for k in 0..10 {
        let t = k as f64 * 0.1;
        match f.step(t, 0.1) {
            OK => {}
            DISCARD => {
                assert!(
                    f.last().contains("internal step limit"),
                    "{name}: {}",
                    f.last()
                );
                let reached = f.time();
                assert!(
                    reached >= t && reached < t + 0.1,
                    "{name}: stopped at {reached}"
                );
                return End::StepLimit;
            }
            status => panic!("{name}: step from {t}: status {status}: {}", f.last()),
        }
        let values = f.get_reals(&outputs).expect("outputs after a step");
        for (r, x) in outputs.iter().zip(&values) {
            assert!(
                x.is_finite(),
                "{name}: {} = {x} at {}",
                VARIABLES[*r as usize].name,
                t + 0.1
            );
        }
    }
    End::Simulated
}

#[test]
fn extreme_valid_parameters_simulate_finitely_or_are_refused_clearly() {
    let cases: &[(&str, &[(&str, f64)])] = &[
        ("J = 1e-3", &[("J1", 1e-3), ("J2", 1e-3), ("J3", 1e-3)]),
        ("J = 1e6", &[("J1", 1e6), ("J2", 1e6), ("J3", 1e6)]),
        (
            "J1 = 1e6, J2 = J3 = 1e-3",
            &[("J1", 1e6), ("J2", 1e-3), ("J3", 1e-3)],
        ),
        ("c = 1e3", &[("c12", 1e3), ("c13", 1e3)]),
        ("c = 1e9", &[("c12", 1e9), ("c13", 1e9)]),
        ("no damping", &[("b12", 0.0), ("b13", 0.0)]),
        ("r2 = r3", &[("r2", 0.5), ("r3", 0.5)]),
        ("f0 = 0", &[("f0_2", 0.0), ("f0_3", 0.0)]),
        ("both wheels lifted", &[("P2", 0.0), ("P3", 0.0)]),
        ("no rolling friction, lifted", &[("k", 0.0), ("P2", 0.0)]),
        ("fk_ratio = 1", &[("fk_ratio", 1.0)]),
        ("m = 1e-3", &[("m", 1e-3)]),
        ("no motor", &[("motor.a", 0.0), ("motor.b", 0.0)]),
        ("J = 1e-6", &[("J1", 1e-6), ("J2", 1e-6), ("J3", 1e-6)]),
        ("m = 1e300", &[("m", 1e300)]),
    ];
    let mut ends = vec![];
    for (case, values) in cases {
        for mechanism in [1, 2] {
            let end = simulate(&format!("{case}, mechanism {mechanism}"), mechanism, values);
            ends.push((*case, mechanism, end));
        }
    }
    for (case, mechanism, end) in &ends {
        let expected_refusal = matches!(*case, "J = 1e-6" | "m = 1e300");
        match end {
            End::Simulated => assert!(!expected_refusal, "{case}, {mechanism}: simulated"),
            End::Refused(why) => {
                assert!(expected_refusal, "{case}, {mechanism}: refused: {why}");
                assert!(why.contains("parameter m = "), "{why}");
            }
            End::StepLimit => panic!("{case}, {mechanism}: 0.1 s steps stay within the step limit"),
        }
    }
}

/// J1 = J2 = J3 = 1e-3 with the default damping is extremely stiff (b/J = 1e7 1/s): a step
/// of 1 s needs more internal steps than the limit allows. It must come back in a few
/// seconds as fmi2Discard where it stopped, not terminated, and a restored state must go on.
#[test]
fn the_step_limit_is_a_discard_in_bounded_time_and_the_instance_recovers() {
    let stiff = [("J1", 1e-3), ("J2", 1e-3), ("J3", 1e-3)];
    let f = Fmu::initialized("step limit", &stiff, None);
    assert_eq!(f.step(0.0, 0.1), OK);
    let before = f.get_state();
    let bytes = f.serialize(before);
    let clock = Instant::now();
    let status = f.step(0.1, 1.0);
    let took = clock.elapsed();
    eprintln!(
        "the stiff step hit the step limit after {took:?}: {}",
        f.last()
    );
    assert_eq!(status, DISCARD, "{}", f.last());
    assert!(took < Duration::from_secs(20), "{took:?}");
    assert!(f.last().contains("internal step limit of"), "{}", f.last());
    let reached = f.time();
    assert!(reached > 0.1 && reached < 1.1, "stopped at {reached}");
    let mut terminated = 1;
    // SAFETY: an output slot.
    unsafe {
        assert_eq!(
            lib().fmi2GetBooleanStatus(f.c, sys::fmi2StatusKind_fmi2Terminated, &mut terminated),
            OK
        );
    }
    assert_eq!(terminated, 0, "a shorter step can succeed");
    assert!(
        f.get_reals(&computed())
            .expect("outputs where it stopped")
            .iter()
            .all(|x| x.is_finite())
    );
    assert_eq!(
        f.step(reached, 0.1),
        ERROR,
        "only restore, reset or terminate follow a discard"
    );

    assert_eq!(f.set_state(before), OK);
    assert!(f.snapshot() == bytes);
    assert_eq!(
        f.step(0.1, 0.1),
        OK,
        "a shorter step from the restored state: {}",
        f.last()
    );
    assert!(
        f.get_reals(&computed())
            .unwrap()
            .iter()
            .all(|x| x.is_finite())
    );
    f.free_state(before);
}

/// Found by fuzzing (fuzz/corpus/deserialize_state/chatter-4899aae0): inputs whose limits are
/// out of all proportion (f0_3 P3 about 1e-255 N while k P3 holds the wheel with 1e41 N.m, a
/// subnormal P2) make the third wheel's contact flip between stick and spin every 1e-14 s. That
/// step used to run into the step limit after 2,000,000 events (33 s); it must end at once
/// with a Discard that says why, and the instance must go on from a restored state.
#[test]
fn chattering_contact_modes_end_the_step_at_once_with_a_clear_discard() {
    let f = Fmu::initialized("chatter", &[], None);
    let mut t = 0.0;
    while t < 27.0 {
        assert_eq!(f.step(t, 1.0), OK, "{}", f.last());
        t += 1.0;
    }
    let before = f.get_state();
    for (n, x) in [
        ("f0_3", 5.972887158420601e-300),
        ("P2", 7.199931718745e-311),
        ("P3", 1.4019633517142665e44),
    ] {
        assert_eq!(f.set_real(n, x), OK, "{n} = {x} is a valid input");
    }
    let clock = Instant::now();
    let status = f.step(27.0, 1e-3);
    let took = clock.elapsed();
    assert_eq!(status, DISCARD, "{}", f.last());
    assert!(took < Duration::from_secs(1), "{took:?}");
    let why = f.last();
    assert!(
        why.contains("the contact modes chatter: 33 mode decisions between t = 27 and")
            && why.contains("fmi2Terminated is true"),
        "{why}"
    );
    let reached = f.time();
    assert!(
        (27.0..27.0 + 1e-6).contains(&reached),
        "stopped at {reached}"
    );
    assert!(
        f.get_reals(&computed())
            .expect("outputs where it stopped")
            .iter()
            .all(|x| x.is_finite())
    );
    assert_eq!(f.set_state(before), OK);
    assert_eq!(
        f.step(27.0, 1.0),
        OK,
        "the restored state goes on: {}",
        f.last()
    );
    f.free_state(before);
}
