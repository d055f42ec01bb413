//! The analytic checks of docs/model.md §7, each with its derivation.

mod support;
use raildrive::model::*;
use support::*;

/// Steady rolling on the motor characteristic. With equal radii the rigid axle winds up
/// nothing; once the transients have decayed all accelerations vanish, so
///   J1 w1' = M_motor - M12 - M13 = 0,  J_i w_i' = M1i - r_i F_i - R_i = 0,  m v' = F2 + F3 = 0
/// with R_i = k P_i (wheels turning forward). Summing the wheel equations divided by r_i
/// with F2 + F3 = 0 and equal radii r: M12 + M13 = k (P2 + P3), hence
/// M_motor = k (P2 + P3) = 988.8 N m, w1 = (a - M_motor) / b, v = r w1.
#[test]
fn steady_rolling_balances_rolling_resistance() {
    let p = Params {
        r2: 0.5,
        r3: 0.5,
        ..paper()
    };
    let r = run(p, 30.0, 0.5);
    let d = &r.drive;
    let u = Inputs::default();
    let m_expected = p.k * (u.p2 + u.p3);
    let w1_expected = (p.motor_a - m_expected) / p.motor_b;
    // The solver holds the equilibrium to its tolerance (1e-6 relative on speeds of the scale of the free-running motor).
    assert!(
        (d.real(Signal::MMotor) - m_expected).abs() < 1e-4 * m_expected,
        "M_motor = {}",
        d.real(Signal::MMotor)
    );
    assert!(
        (d.real(Signal::W1) - w1_expected).abs() < 5e-6 * w1_expected,
        "w1 = {} vs {}",
        d.real(Signal::W1),
        w1_expected
    );
    assert!((d.real(Signal::V) - 0.5 * w1_expected).abs() < 5e-6 * w1_expected);
    assert!(!d.at_rest());
}

/// The differential reaches the same balance: in steady state delta' is constant, so
/// w1 = (w2 + w3) / 2 and, with M12 = M13 = M and w_i = v / r_i, the wheel equations give
/// M = r_i F_i + k P_i for both wheels with F2 + F3 = 0, so 2M = k (P2 + P3) when the radii
/// are nearly equal... exactly: M (1/r2 + 1/r3) = k (P2/r2 + P3/r3), i.e. M = k P for equal
/// loads, and M_motor = 2M = k (P2 + P3).
#[test]
fn differential_settles_at_the_rolling_resistance_moment() {
    let r = run(differential(), 30.0, 0.5);
    let d = &r.drive;
    let kp = paper().k * 412_000.0;
    assert!(
        (d.real(Signal::M12) - kp).abs() < 1e-4 * kp,
        "M12 = {}",
        d.real(Signal::M12)
    );
    assert!((d.real(Signal::MMotor) - 2.0 * kp).abs() < 1e-4 * kp);
    let w1 = d.real(Signal::W1);
    assert!((w1 - 0.5 * (d.real(Signal::W2) + d.real(Signal::W3))).abs() < 5e-6 * w1);
    assert!((w1 - (7200.0 - 2.0 * kp) / 25400.0).abs() < 5e-6 * w1);
}

/// Wind-up of the rigid axle while both wheels stick: with equal stiffness c and damping b,
/// M13 - M12 = c (phi2 - phi3) + b (w2 - w3) and w_i = v / r_i, so
/// d(M13 - M12)/dt = c v (1/r2 - 1/r3) + b v' (1/r2 - 1/r3); at steady speed v' is
/// negligible: about 4e6 * 0.12 * 0.0088 = 4.2 kN m/s.
#[test]
fn rigid_axle_winds_up_linearly_while_both_wheels_stick() {
    let p = paper();
    let r = run(p, 20.0, 0.01);
    let m12 = r.column(Signal::M12);
    let m13 = r.column(Signal::M13);
    let v = r.column(Signal::V);
    for (a, b) in [(500, 1000), (1000, 1500), (1500, 1999)] {
        let (ta, tb) = (r.times[a], r.times[b]);
        let rate = ((m13[b] - m12[b]) - (m13[a] - m12[a])) / (tb - ta);
        let v_mean = v[a..=b].iter().sum::<f64>() / (b - a + 1) as f64;
        let expected = p.c12 * v_mean * (1.0 / p.r2 - 1.0 / p.r3);
        assert!(
            (rate - expected).abs() < 2e-3 * expected,
            "rate {rate} vs {expected} on [{ta}, {tb}]"
        );
        assert!(rate > 4000.0 && rate < 4500.0);
    }
}

/// A wheel slips when its rail force reaches the static limit: at the first slip
/// |F_2| = f0 P2 (to the event location), and in quasi-steady rolling F3 = -F2, so
/// M12 = r2 F2 + k P2 and M13 = r3 F3 + k P3: branch moments of about f0 P r = 51.5 kN m.
#[test]
fn slip_starts_at_the_static_friction_limit() {
    let r = run(paper(), 30.0, 0.01);
    let first = r.contact_events()[0];
    let limit = 0.25 * 412_000.0;
    assert_eq!(first.wheel, Wheel::Left);
    assert!(
        (first.force.abs() - limit).abs() < 1e-6 * limit,
        "force {} at the slip",
        first.force
    );
    assert_eq!(first.limit, limit);
    let d = drive(paper(), Inputs::default(), 30.0);
    let mut d = d;
    let ramp = InputRamp::constant(Inputs::default());
    d.advance_to(first.time - 1e-6, &ramp, &mut |_| {}).unwrap();
    let (m12, m13) = (d.real(Signal::M12), d.real(Signal::M13));
    let kp = 0.0012 * 412_000.0;
    assert!(
        (m12 - (-limit * 0.4989 + kp)).abs() < 0.01 * limit * 0.5,
        "M12 = {m12}"
    );
    assert!(
        (m13 - (limit * 0.5011 + kp)).abs() < 0.01 * limit * 0.5,
        "M13 = {m13}"
    );
}

/// With r2 = r3 and equal branches the two halves of the rigid axle are identical, so nothing
/// winds up, no wheel slips and M12 = M13 throughout.
#[test]
fn equal_radii_never_slip_and_share_the_moment() {
    let p = Params {
        r2: 0.5,
        r3: 0.5,
        ..paper()
    };
    let r = run(p, 60.0, 0.01);
    assert!(r.contact_events().is_empty());
    let diff: Vec<f64> = r
        .column(Signal::M12)
        .iter()
        .zip(r.column(Signal::M13))
        .map(|(a, b)| a - b)
        .collect();
    assert!(max_abs(&diff) <= 1e-9 * max_abs(&r.column(Signal::M12)));
}

/// The differential keeps M12 = M13 by construction (delta' solves M12 - M13 = 0). In the
/// paper case the moment peaks at the start, while the rotor accelerates and the wheels are
/// still nearly at rest (about 5 kN m after a few hundredths of a second), then settles at k P
/// with no self-oscillation.
#[test]
fn differential_keeps_equal_moments_and_peaks_at_the_start() {
    let r = run(differential(), 60.0, 0.001);
    let m12 = r.column(Signal::M12);
    let m13 = r.column(Signal::M13);
    let scale = max_abs(&m12);
    for (a, b) in m12.iter().zip(&m13) {
        assert!((a - b).abs() <= 1e-9 * scale);
    }
    let k_peak = m12.iter().position(|m| m.abs() == scale).unwrap();
    assert!(r.times[k_peak] < 0.2, "peak at {}", r.times[k_peak]);
    assert!(scale > 4000.0 && scale < 6000.0, "peak {scale}");
    assert!(
        r.events
            .iter()
            .all(|e| e.kind == EventKind::Rotation && e.time < 0.01)
    );
    let kp = 0.0012 * 412_000.0;
    assert!(m12[20_000..].iter().all(|m| (m - kp).abs() < 0.01 * kp));
    assert_eq!(r.drive.real(Signal::M12Peak), r.drive.real(Signal::M13Peak));
    assert!(r.drive.real(Signal::M12Peak) >= scale);
}
