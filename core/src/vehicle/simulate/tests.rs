use super::*;
use crate::boundary::{InputRamp, Model, Settings};
use crate::model::{Drive, EventKind, Inputs, ModeEvent, Params, Wheel};
use crate::vehicle::forces::RunningGear;
use crate::vehicle::frame::{Frame, FrameParams, GRAVITY};
use crate::vehicle::rhs::VehicleInputs;
use crate::vehicle::track::Track;

/// An event as (time, contact or rotation, wheel 2 or 3, old, new), the drive's terms.
type Change = (f64, EventKind, Wheel, i8, i8);

/// The changes of drive group `g` in the drive's terms: a contact change is c, a rotation
/// change s (a sticking wheel turns with the vehicle, as the drive's rotation element).
fn group_changes(changes: &[ModeChange], g: usize) -> Vec<Change> {
    let mut out = Vec::new();
    for ch in changes {
        for (k, side) in [(0, Wheel::Left), (1, Wheel::Right)] {
            let (old, new) = (ch.old.wheels[2 * g + k], ch.new.wheels[2 * g + k]);
            if old.c != new.c {
                out.push((ch.time, EventKind::Contact, side, old.c, new.c));
            }
            if old.s != new.s {
                out.push((ch.time, EventKind::Rotation, side, old.s, new.s));
            }
        }
    }
    out
}

/// Reduction (docs/vehicle.md section 8): a perfect track, cx = cy = h = 0, both groups
/// alike with radii 0.49 / 0.51 m so that the left wheels slip within 4 s: each group has
/// RailDrive's (m = M/2, P = M g / 4) mode sequence, times within 1e-6 s (over 6 s: the
/// move-off and two slips of the left wheels, ten changes per group, within 2e-9 s).
#[test]
fn each_group_has_the_drive_s_mode_sequence() {
    let fp = FrameParams {
        h: 0.0,
        ..FrameParams::default()
    };
    let frame = Frame::new(fp);
    let drive = Params {
        r2: 0.49,
        r3: 0.51,
        m: fp.m / 2.0,
        ..Params::default()
    };
    let drives = [drive; 2];
    let gear = RunningGear::new(&drive, &drive, fp.m);
    let track = Track::default();
    let zero = VehicleInputs {
        tau_ext: [0.0; 2],
        f0: [0.0; 4],
        zr: [0.0; 4],
    };
    let seg = Segment {
        drives: &drives,
        frame: &frame,
        gear: &gear,
        track: &track,
        mode: VehicleMode {
            wheels: [WheelMode {
                on: true,
                c: 0,
                s: 0,
            }; 4],
            veh: 0,
        },
        axle: [-1, -1],
        t0: 0.0,
        inputs: InputRamp {
            value: VehicleInputs {
                f0: [0.25; 4],
                ..zero
            },
            slope: zero,
        },
    };
    let t_end = 6.0;
    let run = run(&seg, t_end, 1e-10).unwrap();

    let load = fp.m * GRAVITY / 4.0;
    let inputs = Inputs {
        p2: load,
        p3: load,
        ..Inputs::default()
    };
    let mut d = Drive::new(drive, inputs, Settings::default(), 0.0, None).unwrap();
    let mut expected: Vec<Change> = Vec::new();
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
            .any(|e| e.1 == EventKind::Contact && e.0 > 0.1),
        "the drive slips: {expected:?}"
    );
    for g in 0..2 {
        let got = group_changes(&run.changes, g);
        assert_eq!(
            got.len(),
            expected.len(),
            "group {g}: {got:?}\nagainst {expected:?}"
        );
        for (a, b) in got.iter().zip(&expected) {
            assert_eq!(
                (a.1, a.2, a.3, a.4),
                (b.1, b.2, b.3, b.4),
                "group {g}: {a:?} against {b:?}"
            );
            assert!((a.0 - b.0).abs() <= 1e-6, "group {g}: {a:?} against {b:?}");
        }
    }
}

/// The energy balance of docs/vehicle.md section 6 over a run with events: the default
/// vehicle (traction pitches the frame, the heave and pitch modes ring) moves off and runs
/// 3 s; the residual stays within 1e-6 of the motor work.
#[test]
fn energy_balances_over_a_run() {
    let fp = FrameParams::default();
    let frame = Frame::new(fp);
    let drives = [Params::default(); 2];
    let gear = RunningGear::new(&drives[0], &drives[1], fp.m);
    let track = Track::default();
    let zero = VehicleInputs {
        tau_ext: [0.0; 2],
        f0: [0.0; 4],
        zr: [0.0; 4],
    };
    let seg = Segment {
        drives: &drives,
        frame: &frame,
        gear: &gear,
        track: &track,
        mode: VehicleMode {
            wheels: [WheelMode {
                on: true,
                c: 0,
                s: 0,
            }; 4],
            veh: 0,
        },
        axle: [-1, -1],
        t0: 0.0,
        inputs: InputRamp {
            value: VehicleInputs {
                f0: [0.25; 4],
                ..zero
            },
            slope: zero,
        },
    };
    let run = run(&seg, 3.0, 1e-10).unwrap();
    assert_eq!(run.mode.veh, 1, "it moved off");
    assert!(run.changes[0].time < 0.01, "{:?}", run.changes[0]);
    let at = |y: &Vector| {
        Segment {
            mode: run.mode,
            ..seg
        }
        .energy(3.0, y)
    };
    let (start, end) = (at(&run.start), at(&run.y));
    let supplied = end.supplied - start.supplied;
    assert!(supplied > 1e3, "{supplied} J");
    let residual = end.residual(&start);
    assert!(
        residual.abs() <= 1e-6 * supplied,
        "residual {residual} J of {supplied} J"
    );
}

/// The contact events of a run as (time, wheel, what): "slip" (stick -> skid or spin of a
/// wheel in contact), "lift" and "touch".
fn contact_events(changes: &[ModeChange]) -> Vec<(f64, usize, &'static str)> {
    let mut out = Vec::new();
    for ch in changes {
        for (j, (o, n)) in ch.old.wheels.iter().zip(&ch.new.wheels).enumerate() {
            if o.on && !n.on {
                out.push((ch.time, j, "lift"));
            } else if !o.on && n.on {
                out.push((ch.time, j, "touch"));
            } else if o.on && o.c == 0 && n.c != 0 {
                out.push((ch.time, j, "slip"));
            }
        }
    }
    out
}

/// A run of the default vehicle with the drive parameters `drives`, the frame `fp` and the
/// track `track` from its static start to `t_end`.
fn run_case(fp: FrameParams, drives: [Params; 2], track: &Track, t_end: f64) -> Run {
    let frame = Frame::new(fp);
    let gear = RunningGear::new(&drives[0], &drives[1], fp.m);
    let zero = VehicleInputs {
        tau_ext: [0.0; 2],
        f0: [0.0; 4],
        zr: [0.0; 4],
    };
    let seg = Segment {
        drives: &drives,
        frame: &frame,
        gear: &gear,
        track,
        mode: VehicleMode {
            wheels: [WheelMode {
                on: true,
                c: 0,
                s: 0,
            }; 4],
            veh: 0,
        },
        axle: [-1, -1],
        t0: 0.0,
        inputs: InputRamp {
            value: VehicleInputs {
                f0: [0.25; 4],
                ..zero
            },
            slope: zero,
        },
    };
    run(&seg, t_end, 1e-10).unwrap()
}

/// The reference's dip_left case (docs/vehicle.md section 9: the track file
/// validation/tracks/dip_left.csv, a 40 mm dip under the left rail at s = 2.3..3.3 m,
/// motor.a = 40 kN m, 8 s): 10 slips and 6 lift-offs, and the events the reference's table
/// names within 2 ms of its times (as stated there, to 1 or 10 ms): B3 spins at 1.231 s and lifts at 1.276 s, A2 skids at
/// 1.262 s and lifts at 1.286 s, B3 touches down at 2.07 s and A2 at 2.29 s, the rear left
/// B2 meets the dip 4 m later, lifts at 6.70 s and touches down at 7.32 s.
#[test]
fn dip_left_as_the_reference() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../validation/tracks/dip_left.csv"
    );
    let track = Track::read(path).unwrap();
    let drives = [Params {
        motor_a: 40e3,
        ..Params::default()
    }; 2];
    let run = run_case(FrameParams::default(), drives, &track, 8.0);
    let got = contact_events(&run.changes);
    let count = |what: &str| got.iter().filter(|e| e.2 == what).count();
    assert_eq!((count("slip"), count("lift")), (10, 6), "{got:?}");
    // The table states times to 1 ms or 10 ms: within 2 ms of the reference's time, the
    // stated figure's rounding added.
    for (time, unit, j, what) in [
        (1.231, 1e-3, 3, "slip"),
        (1.276, 1e-3, 3, "lift"),
        (1.262, 1e-3, 0, "slip"),
        (1.286, 1e-3, 0, "lift"),
        (2.07, 1e-2, 3, "touch"),
        (2.29, 1e-2, 0, "touch"),
        (6.70, 1e-2, 2, "lift"),
        (7.32, 1e-2, 2, "touch"),
    ] {
        let near = |e: &&(f64, usize, &str)| {
            e.1 == j && e.2 == what && (e.0 - time).abs() <= 2e-3 + unit / 2.0
        };
        assert!(
            got.iter().any(|e| near(&e)),
            "no {what} of wheel {j} near {time} s: {got:?}"
        );
    }
}

/// The reference's warp_beyond case (docs/vehicle.md section 9: e_A2 = 30 mm, 3 s): the
/// frame rests on A2-B3 with A3 touching at zero load; A3 spins at once (zero limit) and
/// lifts as traction rocks the frame (6.2 ms); the traction moment rocks the frame onto B2,
/// which touches down at 0.683 s, then slips at 0.839 s and lifts at 0.841 s. The run has
/// these contact events in this order, each within 2 ms of the reference's time (the
/// validation criterion), and nothing else changes contact.
#[test]
fn warp_beyond_lifts_and_touches_down_as_the_reference() {
    let fp = FrameParams {
        e: [0.03, 0.0, 0.0, 0.0],
        ..FrameParams::default()
    };
    let run = run_case(fp, [Params::default(); 2], &Track::default(), 3.0);
    let got = contact_events(&run.changes);
    let expected = [
        (0.0, 1, "slip"),
        (0.0062, 1, "lift"),
        (0.683, 2, "touch"),
        (0.839, 2, "slip"),
        (0.841, 2, "lift"),
    ];
    assert_eq!(got.len(), expected.len(), "{got:?}");
    for (g, e) in got.iter().zip(&expected) {
        assert_eq!((g.1, g.2), (e.1, e.2), "{got:?}");
        assert!(
            (g.0 - e.0).abs() <= 2e-3,
            "{g:?} against the reference's {e:?}"
        );
    }
}

/// The reference's offcentre_differential case (docs/vehicle.md section 9: the
/// differential, cx = 0.4 m, cy = 0.5 m, motor.a = 40 kN m, 3 s): the light right wheels
/// spin at the start-up (B3 at 7.7 ms, A3 at 27 ms) and stick again at 0.37 s (A3) and
/// 1.82 s (B3); no other contact change. Each within 2 ms of the table's time, its
/// rounding added.
#[test]
fn offcentre_differential_as_the_reference() {
    let drives = [Params {
        motor_a: 40e3,
        mechanism: crate::model::Mechanism::Differential,
        ..Params::default()
    }; 2];
    let fp = FrameParams {
        cx: 0.4,
        cy: 0.5,
        ..FrameParams::default()
    };
    let run = run_case(fp, drives, &Track::default(), 3.0);
    let mut got = Vec::new();
    for ch in &run.changes {
        for (j, (o, n)) in ch.old.wheels.iter().zip(&ch.new.wheels).enumerate() {
            if o.c != n.c || o.on != n.on {
                got.push((ch.time, j, o.c, n.c));
            }
        }
    }
    let expected = [
        (0.0077, 1e-4, 3, 0, -1),
        (0.027, 1e-3, 1, 0, -1),
        (0.37, 1e-2, 1, -1, 0),
        (1.82, 1e-2, 3, -1, 0),
    ];
    assert_eq!(got.len(), expected.len(), "{got:?}");
    for (g, &(time, unit, j, old, new)) in got.iter().zip(&expected) {
        assert_eq!((g.1, g.2, g.3), (j, old, new), "{got:?}");
        assert!(
            (g.0 - time).abs() <= 2e-3 + unit / 2.0,
            "{g:?} against {time} s"
        );
    }
}

/// The energy balance of section 6 with lift-offs and touch-downs: the dip_left run's
/// residual, less the track energy released at its six lift-offs and the one found at its
/// touch-downs, stays within 1e-6 of the motor work.
#[test]
fn energy_balances_with_lift_offs() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../validation/tracks/dip_left.csv"
    );
    let track = Track::read(path).unwrap();
    let drives = [Params {
        motor_a: 40e3,
        ..Params::default()
    }; 2];
    let fp = FrameParams::default();
    let run = run_case(fp, drives, &track, 8.0);
    let frame = Frame::new(fp);
    let gear = RunningGear::new(&drives[0], &drives[1], fp.m);
    let zero = VehicleInputs {
        tau_ext: [0.0; 2],
        f0: [0.0; 4],
        zr: [0.0; 4],
    };
    let segment = |mode: VehicleMode, axle: [isize; 2]| Segment {
        drives: &drives,
        frame: &frame,
        gear: &gear,
        track: &track,
        mode,
        axle,
        t0: 0.0,
        inputs: InputRamp {
            value: VehicleInputs {
                f0: [0.25; 4],
                ..zero
            },
            slope: zero,
        },
    };
    let all_on = VehicleMode {
        wheels: [WheelMode {
            on: true,
            c: 0,
            s: 0,
        }; 4],
        veh: 0,
    };
    let start = segment(all_on, [track.interval(fp.a, 1), track.interval(-fp.a, 1)])
        .energy(0.0, &run.start);
    let s_end = |a: f64| track.interval(run.y[ix::X] + a, 1);
    let end = segment(run.mode, [s_end(fp.a), s_end(-fp.a)]).energy(8.0, &run.y);
    let supplied = end.supplied - start.supplied;
    assert!(
        run.released > 0.0,
        "lift-offs release track energy: {}",
        run.released
    );
    let residual = end.residual(&start) - run.released;
    assert!(
        residual.abs() <= 1e-6 * supplied,
        "residual {residual} J of {supplied} J"
    );
}
