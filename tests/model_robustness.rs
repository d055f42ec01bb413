//! Extreme but valid parameters either simulate with finite outputs or stop with a clear
//! error in bounded time (the FMU turns a step limit into fmi2Discard).

use raildrive::model::*;

enum Outcome {
    Finite,
    StepLimit,
}

fn simulate(p: Params, u: Inputs, stop: f64) -> Outcome {
    let settings = Settings {
        max_steps_per_advance: 200_000,
        ..Settings::default()
    };
    let mut d = Drive::new(p, u, settings, 0.0, Some(stop)).expect("valid parameters are accepted");
    let ramp = InputRamp::constant(u);
    let n = (stop / 0.05).round() as usize;
    for k in 1..=n {
        match d.advance_to(k as f64 * 0.05, &ramp, &mut |_| {}) {
            Ok(()) => {}
            Err(AdvanceError::StepLimit { reached, steps }) => {
                assert_eq!(steps, 200_000);
                assert_eq!(reached, d.time(), "the drive stays valid where it stopped");
                assert!(Signal::ALL.iter().all(|s| d.real(*s).is_finite()));
                return Outcome::StepLimit;
            }
            Err(e) => panic!("unexpected error: {e}"),
        }
        for s in Signal::ALL {
            assert!(
                d.real(s).is_finite(),
                "{s:?} = {} at {}",
                d.real(s),
                d.time()
            );
        }
    }
    Outcome::Finite
}

#[test]
fn extreme_valid_parameters_simulate_finitely_or_stop_at_the_step_limit() {
    let base = Params::default();
    let u = Inputs::default();
    let mut cases: Vec<(String, Params, Inputs)> = vec![];
    for mech in [Mechanism::RigidAxle, Mechanism::Differential] {
        let b = Params {
            mechanism: mech,
            ..base
        };
        for j in [1e-3, 1e6] {
            cases.push((
                format!("{mech:?} J = {j}"),
                Params {
                    j1: j,
                    j2: j,
                    j3: j,
                    ..b
                },
                u,
            ));
        }
        for c in [1e3, 1e9] {
            cases.push((
                format!("{mech:?} c = {c}"),
                Params {
                    c12: c,
                    c13: c,
                    ..b
                },
                u,
            ));
        }
        cases.push((
            format!("{mech:?} no damping"),
            Params {
                b12: 0.0,
                b13: 0.0,
                ..b
            },
            u,
        ));
        cases.push((
            format!("{mech:?} r2 = r3"),
            Params {
                r2: 0.5,
                r3: 0.5,
                ..b
            },
            u,
        ));
        cases.push((
            format!("{mech:?} f0 = 0"),
            b,
            Inputs {
                f0_2: 0.0,
                f0_3: 0.0,
                ..u
            },
        ));
        cases.push((
            format!("{mech:?} both lifted"),
            b,
            Inputs {
                p2: 0.0,
                p3: 0.0,
                ..u
            },
        ));
        cases.push((format!("{mech:?} k = 0"), Params { k: 0.0, ..b }, u));
        cases.push((
            format!("{mech:?} fk_ratio = 1"),
            Params { fk_ratio: 1.0, ..b },
            u,
        ));
        cases.push((format!("{mech:?} m = 1e-3"), Params { m: 1e-3, ..b }, u));
    }
    let mut limited = vec![];
    for (name, p, u) in cases {
        if let Outcome::StepLimit = simulate(p, u, 2.0) {
            limited.push(name);
        }
    }
    // Only the stiff small-inertia case (b/J = 1e7 1/s) needs more steps than the limit.
    assert!(
        limited.iter().all(|n| n.contains("J = 0.001")),
        "step limit hit by {limited:?}"
    );
}

#[test]
fn both_wheels_lifted_leave_the_vehicle_alone_while_the_wheels_spin() {
    let u = Inputs {
        p2: 0.0,
        p3: 0.0,
        ..Inputs::default()
    };
    let mut d = Drive::new(Params::default(), u, Settings::default(), 0.0, None).unwrap();
    d.advance_to(5.0, &InputRamp::constant(u), &mut |_| {})
        .unwrap();
    assert!(d.real(Signal::V).abs() < 1e-12);
    assert!(d.real(Signal::W2) > 0.2, "the free wheel turns");
    assert_eq!(d.real(Signal::F2), 0.0);
    assert_eq!(d.real(Signal::WSlip2), 0.0);
}
