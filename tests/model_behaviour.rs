//! Behaviour of the drive model: energy balance, symmetry, rest, lift-off, chunking, and the
//! paper's self-oscillation.

mod support;
use raildrive::model::*;
use support::*;

#[test]
fn energy_balance_closes_over_the_paper_case() {
    for p in [paper(), differential()] {
        let r = run(p, 60.0, 0.001);
        let res = r.energy_residual();
        assert!(
            res.abs() < 1e-6,
            "{:?}: relative residual {res}",
            p.mechanism
        );
    }
}

#[test]
fn energy_balance_closes_with_slip_rest_and_lift_off() {
    // A torque pulse, a lifted wheel that touches down again, and coasting to rest.
    let p = Params {
        motor_a: 0.0,
        motor_b: 0.0,
        ..paper()
    };
    let r = run_with(p, 40.0, 0.01, |t| Inputs {
        tau_ext: if t < 3.0 { 6000.0 } else { 0.0 },
        p3: if (2.0..2.5).contains(&t) {
            0.0
        } else {
            412_000.0
        },
        ..Inputs::default()
    });
    assert!(r.drive.at_rest());
    assert!(r.drive.slips(Wheel::Right) >= 1);
    assert!(
        r.energy_residual().abs() < 1e-6,
        "residual {}",
        r.energy_residual()
    );
}

/// Mirror symmetry: reversing the motor (a -> -a) reverses every velocity, moment and force,
/// and swaps skid and spin.
#[test]
fn a_negative_drive_mirrors_a_positive_one() {
    let fwd = run(paper(), 40.0, 0.01);
    let rev = run(
        Params {
            motor_a: -7200.0,
            ..paper()
        },
        40.0,
        0.01,
    );
    for s in [
        Signal::M12,
        Signal::M13,
        Signal::V,
        Signal::W1,
        Signal::F2,
        Signal::V20,
        Signal::X,
    ] {
        let (a, b) = (fwd.column(s), rev.column(s));
        let scale = max_abs(&a);
        for k in 0..a.len() {
            assert!(
                (a[k] + b[k]).abs() <= 1e-9 * scale,
                "{s:?} at {}: {} vs {}",
                fwd.times[k],
                a[k],
                b[k]
            );
        }
    }
    let (ef, er) = (fwd.contact_events(), rev.contact_events());
    assert_eq!(ef.len(), er.len());
    for (a, b) in ef.iter().zip(&er) {
        assert_eq!((a.wheel, a.old, a.new), (b.wheel, -b.old, -b.new));
        assert!((a.time - b.time).abs() < 1e-9);
    }
    assert_eq!(
        fwd.drive.real(Signal::M12Peak),
        rev.drive.real(Signal::M12Peak)
    );
}

/// Swapping the two wheels' parameters and inputs swaps their outputs: wheel 3 slips first.
#[test]
fn swapping_the_wheels_swaps_the_outputs() {
    let p = paper();
    let q = Params {
        r2: p.r3,
        r3: p.r2,
        ..p
    };
    let a = run(p, 40.0, 0.01);
    let b = run(q, 40.0, 0.01);
    for (s, t) in [
        (Signal::M12, Signal::M13),
        (Signal::F2, Signal::F3),
        (Signal::V20, Signal::V30),
        (Signal::W2, Signal::W3),
    ] {
        let (x, y) = (a.column(s), b.column(t));
        let scale = max_abs(&x);
        for k in 0..x.len() {
            assert!(
                (x[k] - y[k]).abs() <= 1e-6 * scale,
                "{s:?}/{t:?} at {}",
                a.times[k]
            );
        }
    }
    let (ea, eb) = (a.slip_starts(Wheel::Left), b.slip_starts(Wheel::Right));
    assert_eq!(ea.len(), 2);
    assert_eq!(ea.len(), eb.len());
    for (x, y) in ea.iter().zip(&eb) {
        assert!((x - y).abs() < 1e-6);
    }
    assert!(b.slip_starts(Wheel::Left).is_empty());
}

#[test]
fn zero_drive_from_rest_stays_exactly_at_rest() {
    let p = Params {
        motor_a: 0.0,
        ..paper()
    };
    let r = run(p, 10.0, 0.1);
    for s in [
        Signal::V,
        Signal::X,
        Signal::W1,
        Signal::W2,
        Signal::W3,
        Signal::M12,
        Signal::EMotor,
    ] {
        assert!(r.column(s).iter().all(|&v| v == 0.0), "{s:?} moved");
    }
    assert!(r.drive.at_rest());
    assert!(r.events.is_empty());
}

/// A drive below rolling resistance: the rotor winds the shafts up until a - b w1 is taken by
/// them (w1 -> 0), M12 + M13 -> a = 450 N m. A step torque can overshoot its static twist at
/// most twofold (undamped), so M12/r2 + M13/r3 stays below 2 * 450 / 0.4989 = 1804 N, under
/// k (P2/r2 + P3/r3) = 1978 N: the vehicle never moves. (With a = 900 the overshoot does
/// move it off by a few micrometres, as it should.)
#[test]
fn a_drive_below_rolling_resistance_does_not_move_the_vehicle() {
    let p = Params {
        motor_a: 450.0,
        ..paper()
    };
    let r = run(p, 20.0, 0.1);
    assert!(r.column(Signal::V).iter().all(|&v| v == 0.0));
    assert!(r.column(Signal::X).iter().all(|&v| v == 0.0));
    assert!(r.drive.at_rest());
    let m = r.drive.real(Signal::M12) + r.drive.real(Signal::M13);
    assert!((m - 450.0).abs() < 1.0, "M12 + M13 = {m}");
    assert!(
        r.drive.real(Signal::W1).abs() < 1e-5,
        "w1 settles to solver tolerance"
    );
}

#[test]
fn a_coasting_vehicle_comes_to_rest_and_stays() {
    let p = Params {
        motor_a: 0.0,
        motor_b: 0.0,
        ..paper()
    };
    // Pulse: w reaches about (8000 - 989) * 2 / 25400 = 0.55 rad/s (25400 kg m2 is the
    // rotor, wheels and vehicle reduced to the axle); rolling resistance then takes
    // 989 / 25400 = 0.039 rad/s2 off: at rest about 14 s later.
    let r = run_with(p, 40.0, 0.01, |t| Inputs {
        tau_ext: if t < 2.0 { 8000.0 } else { 0.0 },
        ..Inputs::default()
    });
    let v = r.column(Signal::V);
    let k_stop = (0..v.len())
        .find(|&k| v[k..].iter().all(|&x| x == 0.0))
        .expect("the vehicle stops for good");
    assert!(
        r.times[k_stop] > 12.0 && r.times[k_stop] < 20.0,
        "stopped at {}",
        r.times[k_stop]
    );
    assert!(v[..k_stop].iter().any(|&x| x > 0.2));
    assert!(r.drive.at_rest());
    let x_end = r.drive.real(Signal::X);
    assert_eq!(
        r.column(Signal::X)[k_stop..]
            .iter()
            .filter(|&&x| x != x_end)
            .count(),
        0
    );
    // No chatter: a handful of events in all.
    assert!(r.events.len() < 20, "{} events", r.events.len());
}

#[test]
fn a_lifted_wheel_carries_no_force_and_slips_then_sticks_on_touch_down() {
    let lifted = |t: f64| (10.0..10.5).contains(&t);
    let r = run_with(paper(), 15.0, 0.001, |t| Inputs {
        p3: if lifted(t) { 0.0 } else { 412_000.0 },
        ..Inputs::default()
    });
    let f3 = r.column(Signal::F3);
    for (k, &t) in r.times.iter().enumerate() {
        if t > 10.0 + 1e-9 && t < 10.5 - 1e-9 {
            assert_eq!(f3[k], 0.0, "F3 at {t}");
        }
    }
    let after: Vec<&ModeEvent> = r
        .contact_events()
        .iter()
        .filter(|e| e.wheel == Wheel::Right)
        .map(|e| r.events.iter().find(|x| *x == e).unwrap())
        .collect();
    // Lift-off: the contact lets go at 10 s; touch-down: it slips and then sticks again.
    assert!(
        after
            .iter()
            .any(|e| (e.time - 10.0).abs() < 2e-3 && e.old == 0)
    );
    let last = after.last().unwrap();
    assert_eq!(last.new, 0, "wheel 3 sticks again");
    assert!(last.time > 10.5);
    assert_eq!(r.drive.mode(Wheel::Right), 0);
}

/// The same run advanced in 1 ms and in 1 s chunks: the integrator's steps do not depend on
/// the chunks, so events and outputs agree (here: exactly).
#[test]
fn chunking_does_not_change_events_or_outputs() {
    let fine = run(paper(), 60.0, 0.001);
    let coarse = run(paper(), 60.0, 1.0);
    assert_eq!(fine.events.len(), coarse.events.len());
    for (a, b) in fine.events.iter().zip(&coarse.events) {
        assert!((a.time - b.time).abs() < 1e-6);
        assert_eq!(
            (a.kind, a.wheel, a.old, a.new),
            (b.kind, b.wheel, b.old, b.new)
        );
    }
    for (k, t) in coarse.times.iter().enumerate() {
        let kf = fine
            .times
            .iter()
            .position(|x| (x - t).abs() < 1e-9)
            .unwrap();
        for (i, s) in Signal::ALL.iter().enumerate() {
            let (a, b) = (fine.samples[kf][i], coarse.samples[k][i]);
            assert!(
                (a - b).abs() <= 1e-9 * a.abs().max(1.0),
                "{s:?} at {t}: {a} vs {b}"
            );
        }
    }
}

/// The paper case. Derivation of the first slip: both wheels stick while the wind-up grows at
/// c v (1/r2 - 1/r3); wheel 2 slips when M13 - M12 reaches f0 P (r2 + r3) (F3 = -F2 = f0 P),
/// i.e. after f0 P (r2 + r3) / (c v (1/r2 - 1/r3)) seconds of rolling. Slipping releases
/// the wind-up only partly (kinetic friction acts while the wheel catches up); the cycle then
/// repeats at the same rate. The slipping wheel skids (v20 > 0) and briefly turns backwards.
#[test]
fn the_paper_case_self_oscillates_and_the_differential_does_not() {
    let p = paper();
    let r = run(p, 60.0, 0.001);
    let v_mean = r.column(Signal::V).iter().sum::<f64>() / r.times.len() as f64;
    let f0p = 0.25 * 412_000.0;
    let predicted = f0p * (p.r2 + p.r3) / (p.c12 * v_mean * (1.0 / p.r2 - 1.0 / p.r3));
    let starts = r.slip_starts(Wheel::Left);
    assert!(
        r.slip_starts(Wheel::Right).is_empty(),
        "wheel 3 never slips"
    );
    assert_eq!(starts.len(), 3, "slips at {starts:?}");
    assert!(
        (starts[0] - predicted).abs() < 0.05 * predicted,
        "first slip {} vs {predicted}",
        starts[0]
    );
    assert!(starts[0] > 24.0 && starts[0] < 27.0);
    let periods: Vec<f64> = starts.windows(2).map(|w| w[1] - w[0]).collect();
    for t in &periods {
        assert!(*t > 12.0 && *t < 16.0, "period {t}");
        assert!((t - periods[0]).abs() < 0.01 * periods[0]);
    }
    let slip = r.contact_events().into_iter().find(|e| e.old == 0).unwrap();
    assert_eq!(slip.new, 1, "wheel 2 skids");
    let stick = r.contact_events().into_iter().find(|e| e.new == 0).unwrap();
    assert!(
        stick.time - slip.time > 0.03 && stick.time - slip.time < 0.1,
        "slip lasted {}",
        stick.time - slip.time
    );
    let backwards = r.events.iter().any(|e| {
        e.kind == EventKind::Rotation
            && e.wheel == Wheel::Left
            && e.new == -1
            && e.time > slip.time
            && e.time < stick.time
    });
    assert!(backwards, "the slipping wheel turns backwards");
    assert_eq!(r.drive.slips(Wheel::Left), 3);
    // Peaks: of the order of f0 P r, ten times and more the differential's.
    let peak = r.drive.real(Signal::M13Peak);
    assert!(
        peak > 0.95 * f0p * p.r3 && peak < 1.05 * f0p * p.r3,
        "peak {peak}"
    );

    let d = run(differential(), 60.0, 0.001);
    assert!(d.contact_events().is_empty());
    assert!(d.drive.real(Signal::M12Peak) < peak / 8.0);
}

/// Inputs set at an instant show in the direct-feedthrough outputs at once; the contact modes
/// for them are decided when time advances, all inputs of that instant together.
#[test]
fn set_inputs_feed_through_at_once_and_modes_follow_on_advance() {
    let u = Inputs::default();
    let mut d = drive(paper(), u, 20.0);
    d.advance_to(10.0, &InputRamp::constant(u), &mut |_| {})
        .unwrap();
    let m = d.real(Signal::MMotor);
    let slippery = Inputs {
        tau_ext: 500.0,
        f0_3: 0.01,
        ..u
    };
    d.set_inputs(&InputRamp::constant(slippery)).unwrap();
    assert_eq!(d.real(Signal::MMotor), m + 500.0);
    assert_eq!(d.mode(Wheel::Right), 0, "not decided before time advances");
    let mut events = vec![];
    d.advance_to(10.0, &InputRamp::constant(slippery), &mut |e| {
        events.push(*e)
    })
    .unwrap();
    assert_eq!(d.time(), 10.0);
    assert_eq!(
        d.mode(Wheel::Right),
        -1,
        "wheel 3 spins on the slippery rail at once"
    );
    assert!(
        events
            .iter()
            .any(|e| e.time == 10.0 && e.wheel == Wheel::Right && e.old == 0)
    );
    // A bad input is refused and changes nothing.
    let bad = Inputs { p2: -1.0, ..u };
    let err = d.set_inputs(&InputRamp::constant(bad)).unwrap_err();
    assert_eq!((err.name.as_ref(), err.value), ("P2", -1.0));
    assert_eq!(d.inputs(), slippery);
}
