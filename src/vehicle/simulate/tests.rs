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
