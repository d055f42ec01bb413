//! The vehicle through the model boundary: the reduction to the drive, the reference's cases
//! (docs/vehicle.md section 9: event times, counters, peaks; the reference values are the
//! Python reference's, `validation/reference/vehicle.py` on `validation/vehicle_cases.py`),
//! the energy balance read from the outputs, step-size independence and the early return.

use super::*;
use crate::boundary::Model;
use crate::model::{Drive, EventKind, Inputs, Mechanism, ModeEvent, Wheel};
use crate::vehicle::cases::{DIP_LEFT, FRICTION_PATCH, RAIL_RAMPS, fast, run};
use crate::vehicle::frame::GRAVITY;
use crate::vehicle::outputs::signal::{self, group, wheel};

fn start(p: VehicleParams) -> Vehicle {
    Vehicle::new(p, VehicleInputs::default(), Settings::default(), 0.0, None).unwrap()
}

/// The contact events as the reference lists them: (time, wheel, kind, old, new) with kind
/// "contact" (c changes of a wheel in contact), "lift_off" (1 -> 0) or "touch_down".
fn contact_events(changes: &[ModeChange]) -> Vec<(f64, usize, &'static str, i8, i8)> {
    let mut out = Vec::new();
    for ch in changes {
        for (j, (o, n)) in ch.old.wheels.iter().zip(&ch.new.wheels).enumerate() {
            match (o.on, n.on) {
                (true, false) => out.push((ch.time, j, "lift_off", 1, 0)),
                (false, true) => out.push((ch.time, j, "touch_down", 0, 1)),
                (true, true) if o.c != n.c => out.push((ch.time, j, "contact", o.c, n.c)),
                _ => {}
            }
        }
    }
    out
}

/// `got` has the reference's contact events `expected`, in order, each within `tol` s.
fn assert_events(got: &[ModeChange], expected: &[(f64, usize, &str, i8, i8)], tol: f64) {
    let got = contact_events(got);
    assert_eq!(got.len(), expected.len(), "{got:?}");
    for (g, e) in got.iter().zip(expected) {
        assert_eq!((g.1, g.2, g.3, g.4), (e.1, e.2, e.3, e.4), "{got:?}");
        assert!(
            (g.0 - e.0).abs() <= tol,
            "{g:?} against the reference's {e:?}"
        );
    }
}

/// The energy balance of section 6 read from the outputs: supplied (motors, rails,
/// weight transfer) less stored (kinetic, elastic, potential) less dissipated (damping,
/// rolling, slip, released), relative to the motor work.
fn energy_residual(start: &[f64; signal::COUNT], end: &[f64; signal::COUNT]) -> f64 {
    use signal::*;
    let d = |k: usize| end[k] - start[k];
    let supplied = d(E_MOTOR) + d(W_RAIL) + d(W_TRANSFER);
    let stored = d(E_KINETIC) + d(E_ELASTIC) + d(E_POTENTIAL);
    let slip: f64 = (0..4).map(|j| d(wheel(j, W_SLIP))).sum();
    let dissipated = d(E_DAMPING) + d(E_ROLLING) + slip + d(E_RELEASED);
    (supplied - stored - dissipated) / d(E_MOTOR)
}

/// Reduction (docs/vehicle.md section 8) through the model boundary: a perfect track,
/// cx = cy = h = 0, both groups alike with radii 0.49 / 0.51 m so that the left wheels slip
/// within 4 s: each group has RailDrive's (m = M/2, P = M g / 4) mode sequence, slip times
/// within 1e-6 s, in 50 ms communication steps.
#[test]
fn each_group_is_the_drive() {
    let mut p = VehicleParams::default();
    p.frame.h = 0.0;
    p.r = [0.49, 0.51, 0.49, 0.51];
    let mut v = start(p.clone());
    let t_end = 6.0;
    let changes = run(&mut v, t_end, 0.05, &[]);

    let load = p.frame.m * GRAVITY / 4.0;
    let inputs = Inputs {
        p2: load,
        p3: load,
        ..Inputs::default()
    };
    let drive = crate::model::Params {
        m: p.frame.m / 2.0,
        ..p.drives()[0]
    };
    let mut d = Drive::new(drive, inputs, Settings::default(), 0.0, None).unwrap();
    let mut expected = Vec::new();
    let ramp = InputRamp {
        value: inputs,
        slope: Inputs::ZERO,
    };
    d.advance_to(t_end, &ramp, &mut |e: &ModeEvent| {
        expected.push((e.time, e.kind, e.wheel, e.old, e.new));
    })
    .unwrap();
    assert!(
        expected
            .iter()
            .filter(|e| e.1 == EventKind::Contact)
            .count()
            >= 2,
        "the drive slips: {expected:?}"
    );
    for g in 0..2 {
        let mut got = Vec::new();
        for ch in &changes {
            for (k, side) in [(0, Wheel::Left), (1, Wheel::Right)] {
                let (old, new) = (ch.old.wheels[2 * g + k], ch.new.wheels[2 * g + k]);
                if old.c != new.c {
                    got.push((ch.time, EventKind::Contact, side, old.c, new.c));
                }
                if old.s != new.s {
                    got.push((ch.time, EventKind::Rotation, side, old.s, new.s));
                }
            }
        }
        assert_eq!(
            got.len(),
            expected.len(),
            "group {g}: {got:?}\n{expected:?}"
        );
        for (a, b) in got.iter().zip(&expected) {
            assert_eq!((a.1, a.2, a.3, a.4), (b.1, b.2, b.3, b.4), "group {g}");
            assert!((a.0 - b.0).abs() <= 1e-6, "group {g}: {a:?} against {b:?}");
        }
    }
}

/// perfect_track and warp_below (3 s): the loads' running maxima and minima and the branch
/// moments' peaks, to 1e-6 of the reference's (both over the internal solution). The
/// traction unloads the front and loads the rear; warp_below adds kv W / 4 to A2 and B3.
#[test]
fn load_and_moment_peaks_as_the_reference() {
    let moments = [4908.222050319041, 5206.8607876245];
    let perfect = (
        [411879.3, 411879.3, 420452.77920548065, 420452.77920548065],
        [403305.8207945194, 403305.8207945194, 411879.3, 411879.3],
    );
    let warped = (
        [536879.3, 286879.3, 295452.7792054806, 545452.7792054806],
        [528305.8207945193, 278305.82079451927, 286879.3, 536879.3],
    );
    for (e_a2, (peak, min)) in [(0.0, perfect), (0.005, warped)] {
        let mut p = VehicleParams::default();
        p.frame.e[0] = e_a2;
        let mut v = start(p);
        let changes = run(&mut v, 3.0, 0.01, &[]);
        assert_events(&changes, &[], 0.0);
        let s = v.reals();
        let near = |got: f64, want: f64| (got - want).abs() <= 1e-6 * want.abs();
        for j in 0..4 {
            let (gp, gm) = (s[wheel(j, signal::P_PEAK)], s[wheel(j, signal::P_MIN)]);
            assert!(near(gp, peak[j]), "e_A2 {e_a2}, wheel {j}: P_peak {gp}");
            assert!(near(gm, min[j]), "e_A2 {e_a2}, wheel {j}: P_min {gm}");
        }
        for g in 0..2 {
            for (k, want) in [signal::M12_PEAK, signal::M13_PEAK]
                .into_iter()
                .zip(moments)
            {
                assert!(near(s[group(g, k)], want), "group {g}: {}", s[group(g, k)]);
            }
        }
        assert!(energy_residual(&start_signals(e_a2), &s).abs() <= 1e-9);
    }
}

fn start_signals(e_a2: f64) -> [f64; signal::COUNT] {
    let mut p = VehicleParams::default();
    p.frame.e[0] = e_a2;
    start(p).reals()
}

/// dip_left through its track file (8 s, fast motor): the reference's events, each within
/// 2 ms; its counters per wheel (A2, A3, B2, B3); its load peaks (the touch-down shocks)
/// and moment peaks to 1e-7 (measured: 1.6e-9); every load's minimum zero
/// (each wheel lifted once at least); and the energy balance closes to 1e-9 of the motor
/// work only with E_released booked.
#[test]
fn dip_left_as_the_reference() {
    let mut p = fast();
    p.track = DIP_LEFT.into();
    let mut v = start(p);
    let s0 = v.reals();
    let changes = run(&mut v, 8.0, 0.01, &[]);
    let got = contact_events(&changes);
    let count = |what: &str| got.iter().filter(|e| e.2 == what).count();
    assert_eq!(count("lift_off"), 6, "{got:?}");
    assert_eq!(std::array::from_fn(|j| v.slips(j)), [2, 2, 4, 2], "{got:?}");
    assert_eq!(
        std::array::from_fn(|j| v.lift_offs(j)),
        [1, 1, 2, 2],
        "{got:?}"
    );
    for (time, j, what) in [
        (1.2312249271918583, 3, "contact"),
        (2.0748, 3, "touch_down"),
        (2.2896, 0, "touch_down"),
        (6.7019, 2, "lift_off"),
        (7.3233, 2, "touch_down"),
    ] {
        assert!(
            got.iter()
                .any(|e| e.1 == j && e.2 == what && (e.0 - time).abs() <= 2e-3),
            "no {what} of wheel {j} near {time} s: {got:?}"
        );
    }
    let s = v.reals();
    let peaks = [
        933794.9462096826,
        850783.7080137171,
        874454.3622899135,
        931760.8958730841,
    ];
    for j in 0..4 {
        let got = s[wheel(j, signal::P_PEAK)];
        assert!(
            (got - peaks[j]).abs() <= 1e-7 * peaks[j],
            "wheel {j}: {got}"
        );
        assert_eq!(s[wheel(j, signal::P_MIN)], 0.0, "wheel {j}");
    }
    let moments = [
        [50878.01744038367, 52080.810753326856],
        [50740.38392092155, 51854.33126293057],
    ];
    for g in 0..2 {
        for (k, want) in [signal::M12_PEAK, signal::M13_PEAK]
            .into_iter()
            .zip(moments[g])
        {
            let got = s[group(g, k)];
            assert!((got - want).abs() <= 1e-7 * want, "group {g}: {got}");
        }
    }
    let residual = energy_residual(&s0, &s);
    let released = s[signal::E_RELEASED] / (s[signal::E_MOTOR] - s0[signal::E_MOTOR]);
    assert!(residual.abs() <= 1e-9, "residual {residual}");
    assert!(
        released > 1e-6,
        "without E_released it would not close: {released}"
    );
}

/// warp_beyond (e_A2 = 30 mm, 3 s): A3 at zero load spins at once (it turns from the
/// start: its friction and rolling limits are 0) and lifts as traction rocks the frame, B2
/// touches down skidding, sticks, slips and lifts, at the reference's times within 1e-9 s
/// (measured 2.6e-11 s; the first, A3's slip, is located 5.3e-13 s after the start against
/// the reference's 5.9e-15 s); its counters, and the touch-down shock on B2 to 1e-8 of the
/// reference's peak (measured 1.0e-10).
#[test]
fn warp_beyond_as_the_reference() {
    let mut p = VehicleParams::default();
    p.frame.e[0] = 0.03;
    let mut v = start(p);
    let changes = run(&mut v, 3.0, 0.01, &[]);
    assert_events(
        &changes,
        &[
            (5.915763888883269e-15, 1, "contact", 0, -1),
            (0.006186414367435153, 1, "lift_off", 1, 0),
            (0.6828361638877889, 2, "touch_down", 0, 1),
            (0.6832421806046127, 2, "contact", 1, 0),
            (0.8383038948115225, 2, "contact", 0, 1),
            (0.841073614228483, 2, "lift_off", 1, 0),
        ],
        1e-9,
    );
    assert_eq!(std::array::from_fn(|j| v.slips(j)), [0, 1, 1, 0]);
    assert_eq!(std::array::from_fn(|j| v.lift_offs(j)), [0, 1, 1, 0]);
    let shock = v.reals()[wheel(2, signal::P_PEAK)];
    assert!(
        (shock - 83987.85191025621).abs() <= 1e-8 * 83987.9,
        "{shock}"
    );
}

/// offcentre_differential (3 s): the light right wheels spin at the start-up and stick
/// again, at the reference's times; M12 = M13 in both groups.
#[test]
fn offcentre_differential_as_the_reference() {
    let mut p = fast();
    p.drive.mechanism = Mechanism::Differential;
    p.frame.cx = 0.4;
    p.frame.cy = 0.5;
    let mut v = start(p);
    let changes = run(&mut v, 3.0, 0.01, &[]);
    assert_events(
        &changes,
        &[
            (0.0077, 3, "contact", 0, -1),
            (0.0273, 1, "contact", 0, -1),
            (0.3697, 1, "contact", -1, 0),
            (1.8218, 3, "contact", -1, 0),
        ],
        2e-3,
    );
    let s = v.reals();
    for g in 0..2 {
        let (m12, m13) = (s[group(g, signal::M12)], s[group(g, signal::M13)]);
        assert!((m12 - m13).abs() <= 1e-9 * m12.abs(), "{m12} {m13}");
    }
}

/// friction_patch (fast motor, 3 s): f0 jumps to 0.05 under A3 at 1.5..1.8 s and under B3
/// at 2.0..2.3 s (inputs set between advances): the wound-up right wheels spin at the
/// patch and stick again 60 ms later, at the reference's times.
#[test]
fn friction_patch_as_the_reference() {
    let mut v = start(fast());
    let changes = run(&mut v, 3.0, 1e-3, FRICTION_PATCH);
    assert_events(
        &changes,
        &[
            (1.5, 1, "contact", 0, -1),
            (1.5604995705663856, 1, "contact", -1, 0),
            (2.0, 3, "contact", 0, -1),
            (2.0600527812041536, 3, "contact", -1, 0),
        ],
        2e-3,
    );
    assert_eq!(std::array::from_fn(|j| v.slips(j)), [0, 1, 0, 1]);
}

/// rail_ramps (3 s): the rail under A2 ramps down 25 mm over 0.5..1.0 s and back over
/// 1.6..1.8 s, under B3 up 5 mm over 0.5..1.5 s (input ramps within the steps): the
/// reference's lift-offs, touch-downs and slips, each within 2 ms.
#[test]
fn rail_ramps_as_the_reference() {
    let mut v = start(VehicleParams::default());
    let s0 = v.reals();
    let changes = run(&mut v, 3.0, 1e-3, RAIL_RAMPS);
    assert_events(
        &changes,
        &[
            (0.8449727925435202, 3, "contact", 0, -1),
            (0.8546815569052452, 0, "contact", 0, -1),
            (0.8591887844660847, 0, "lift_off", 1, 0),
            (0.8716802091223029, 3, "lift_off", 1, 0),
            (1.286988801830053, 0, "touch_down", 0, 1),
            (1.2883575546421373, 0, "contact", 1, 0),
            (1.4369101041655457, 0, "contact", 0, 1),
            (1.4427704203495952, 0, "lift_off", 1, 0),
            (1.6130058048202756, 0, "touch_down", 0, 1),
            (1.6131275649421393, 0, "contact", 1, 0),
            (1.6646659201174676, 3, "touch_down", 0, 1),
            (1.6647474183537663, 3, "contact", -1, 0),
        ],
        2e-3,
    );
    assert_eq!(std::array::from_fn(|j| v.slips(j)), [2, 0, 0, 1]);
    assert_eq!(std::array::from_fn(|j| v.lift_offs(j)), [2, 0, 0, 1]);
    let residual = energy_residual(&s0, &v.reals());
    assert!(residual.abs() <= 1e-9, "residual {residual}");
}

/// The integration does not depend on the communication step: warp_beyond in 1 ms and in
/// 50 ms steps gives the same events and the same vehicle at 3 s, bit for bit.
#[test]
fn results_do_not_depend_on_the_communication_step() {
    let mut p = VehicleParams::default();
    p.frame.e[0] = 0.03;
    let (mut fine, mut coarse) = (start(p.clone()), start(p));
    let a = run(&mut fine, 3.0, 1e-3, &[]);
    let b = run(&mut coarse, 3.0, 0.05, &[]);
    assert!(a.len() >= 4, "{a:?}");
    assert_eq!(a, b);
    assert_eq!(fine, coarse);
}

/// advance_to_event stops right after each event; going on gives the uninterrupted
/// advance's events and vehicle, bit for bit.
#[test]
fn an_early_return_continues_bit_for_bit() {
    let mut p = VehicleParams::default();
    p.frame.e[0] = 0.03;
    let ramp = InputRamp {
        value: VehicleInputs::default(),
        slope: VehicleInputs::ZERO,
    };
    let mut whole = start(p.clone());
    let mut all = Vec::new();
    whole.advance_to(1.0, &ramp, &mut |c| all.push(*c)).unwrap();
    let mut parts = start(p);
    let mut got = Vec::new();
    let mut stops = 0;
    while parts
        .advance_to_event(1.0, &ramp, &mut |c| got.push(*c))
        .unwrap()
        == Reached::Event
    {
        assert_eq!(
            parts.time(),
            got.last().unwrap().time,
            "stopped at the event"
        );
        stops += 1;
    }
    assert!(stops >= 2, "{stops} stops");
    assert_eq!(got, all);
    assert_eq!(parts, whole);
}

/// Parameters are refused by the rules of section 7, a bad track file names the file, its
/// line and the reason, and a saved state round-trips through serde and is checked.
#[test]
fn bad_parameters_and_states_are_refused() {
    let refused = |p: VehicleParams| {
        Vehicle::new(p, VehicleInputs::default(), Settings::default(), 0.0, None)
            .unwrap_err()
            .to_string()
    };
    let mut p = VehicleParams::default();
    p.frame.cx = 2.0;
    assert!(refused(p).contains("|cx| < a"));
    let mut p = VehicleParams::default();
    p.frame.kv = 0.0;
    assert!(refused(p).starts_with("kv = 0"));
    let p = VehicleParams {
        track: "/no/such dir/track.csv".into(),
        ..VehicleParams::default()
    };
    let e = refused(p);
    assert!(
        e.contains("'/no/such dir/track.csv'") && e.contains("No such file"),
        "{e}"
    );
    let mut v = start(fast());
    run(&mut v, 0.05, 0.01, &[]);
    let bytes = bincode::serialize(&v).unwrap();
    let back: Vehicle = bincode::deserialize(&bytes).unwrap();
    assert_eq!(back, v);
    assert_eq!(back.validate(), Ok(()));
    let mut tampered = v.clone();
    tampered.mode.wheels[0].s = 2;
    assert_eq!(tampered.validate().unwrap_err().name, "mode");
    let mut tampered = v.clone();
    tampered.y[3] = f64::NAN;
    assert_eq!(tampered.validate().unwrap_err().name, "state");
}
