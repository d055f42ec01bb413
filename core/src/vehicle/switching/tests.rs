use super::*;
use crate::boundary::InputRamp;
use crate::model::Params;
use crate::vehicle::forces::{RunningGear, VehicleMode, WheelMode};
use crate::vehicle::frame::{Frame, FrameParams};
use crate::vehicle::rhs::{DIM, VehicleInputs};
use crate::vehicle::track::Track;

const HELD: WheelMode = WheelMode {
    on: true,
    c: 0,
    s: 0,
};
const LIFTED: WheelMode = WheelMode {
    on: false,
    c: 0,
    s: 0,
};

fn inputs() -> InputRamp<VehicleInputs> {
    let value = VehicleInputs {
        tau_ext: [0.0; 2],
        f0: [0.25; 4],
        zr: [0.0; 4],
        zr_rate: [0.0; 4],
    };
    let slope = VehicleInputs {
        tau_ext: [0.0; 2],
        f0: [0.0; 4],
        zr: [0.0; 4],
        zr_rate: [0.0; 4],
    };
    InputRamp { value, slope }
}

/// The functions of a frame at its static rest on `track` with the given twists of both
/// groups' branch 2, in the rest mode the start uses (every wheel in contact sticking,
/// held; the others lifted).
fn at_rest(fp: FrameParams, track: &Track, twist: f64) -> [f64; COUNT] {
    let frame = Frame::new(fp);
    let drives = [Params::default(); 2];
    let gear = RunningGear::new(&drives[0], &drives[1], fp.m);
    let rest = frame.rest(&fp.e).unwrap();
    let mut y = [0.0; DIM];
    y[ix::Q..ix::Q + 3].copy_from_slice(&rest.q);
    y[ix::Q2] = twist;
    y[ix::GROUP + ix::Q2] = twist;
    let seg = Segment {
        drives: &drives,
        frame: &frame,
        gear: &gear,
        track,
        mode: VehicleMode {
            wheels: rest.contact.map(|on| if on { HELD } else { LIFTED }),
            veh: 0,
        },
        axle: [track.interval(fp.a, 1), track.interval(-fp.a, 1)],
        t0: 0.0,
        inputs: &inputs(),
    };
    switching(&seg, &y, &seg.evaluate(0.0, &y))
}

/// The start is consistent: every function is non-negative at the static rest, a warped
/// frame's wheel at zero load and its lifted partner included, on a track whose knots lie
/// around the axles.
#[test]
fn the_start_fires_nothing() {
    let track = Track::parse_text("s,z2,z3\n-5,0,0\n0,0,0\n5,0,0\n").unwrap();
    for e in [[0.0; 4], [0.005, 0.0, 0.0, 0.0], [0.03, 0.0, 0.0, 0.0]] {
        let fp = FrameParams {
            e,
            cx: 0.4,
            cy: 0.1,
            ..FrameParams::default()
        };
        let h = at_rest(fp, &track, 0.0);
        assert!(h.iter().all(|&v| v >= 0.0), "{e:?}: {h:?}");
    }
}

/// A drive moment beyond the rolling capacity ends the rest in the drive's direction: the
/// rest function of that side falls below zero, the other stays positive.
#[test]
fn drive_beyond_the_rolling_capacity_ends_the_rest() {
    let track = Track::default();
    // Rolling capacity about k M g / r = 4 kN; c12 * 1e-3 / r = 8 kN per wheel.
    let h = at_rest(FrameParams::default(), &track, 1e-3);
    assert!(
        h[VEHICLE] < 0.0 && h[VEHICLE + 1] > 0.0,
        "{:?}",
        &h[VEHICLE..]
    );
    let h = at_rest(FrameParams::default(), &track, 1e-6);
    assert!(
        h[VEHICLE] > 0.0 && h[VEHICLE + 1] > 0.0,
        "{:?}",
        &h[VEHICLE..]
    );
}

/// The axle functions are the distances to the knots around each axle, zero at a knot.
#[test]
fn axle_functions_measure_the_distance_to_the_knots() {
    let track = Track::parse_text("s,z2,z3\n-3,0,0\n1,0,0\n2,0,0\n").unwrap();
    let h = at_rest(FrameParams::default(), &track, 0.0);
    // Front axle at s = 2 (on the last knot: the interval ahead, [2, inf)); rear at -2.
    assert_eq!(h[AXLES], f64::INFINITY);
    assert_eq!(h[AXLES + 1], 0.0);
    assert_eq!((h[AXLES + 2], h[AXLES + 3]), (3.0, 1.0));
}

/// A sticking wheel whose required force passes its limit fires on the side of the force;
/// a slipping wheel's function is c v0, a held one's its rolling limits.
#[test]
fn wheel_functions_follow_their_state() {
    let fp = FrameParams::default();
    let frame = Frame::new(fp);
    let drives = [Params::default(); 2];
    let gear = RunningGear::new(&drives[0], &drives[1], fp.m);
    let track = Track::default();
    let rest = frame.rest(&[0.0; 4]).unwrap();
    let mut y = [0.0; DIM];
    y[ix::Q..ix::Q + 3].copy_from_slice(&rest.q);
    y[ix::V] = 1.0;
    for j in 0..4 {
        y[speed_index(j)] = 1.0 / gear.radius[j];
    }
    y[ix::Q2] = 0.03; // A2's branch: 120 kN m, far past f0 P r = 51 kN m
    y[speed_index(1)] = 0.5; // A3 turns slower than it rolls: it skids
    y[speed_index(2)] = 0.0; // B2 held at w = 0: it skids
    let rolling = WheelMode {
        on: true,
        c: 0,
        s: 1,
    };
    let seg = Segment {
        drives: &drives,
        frame: &frame,
        gear: &gear,
        track: &track,
        mode: VehicleMode {
            wheels: [
                rolling,
                WheelMode {
                    on: true,
                    c: 1,
                    s: 1,
                },
                WheelMode {
                    on: true,
                    c: 1,
                    s: 0,
                },
                rolling,
            ],
            veh: 1,
        },
        axle: [-1, -1],
        t0: 0.0,
        inputs: &inputs(),
    };
    let ev = seg.evaluate(0.0, &y);
    let h = switching(&seg, &y, &ev);
    assert!(h[1] < 0.0 && h[2] > 0.0, "A2 {:?}", &h[..5]);
    let a3 = PER_WHEEL;
    assert_eq!(h[a3 + 1], ev.v0[1]);
    assert_eq!(h[a3 + 3], y[speed_index(1)]);
    let b2 = 2 * PER_WHEEL;
    assert_eq!(h[b2 + 1], ev.v0[2]);
    let limit = with_margin(gear.k * ev.support.loads[2]);
    let held = ev.forces.rolling[2];
    assert_eq!((h[b2 + 3], h[b2 + 4]), (limit - held, limit + held));
    let b3 = 3 * PER_WHEEL;
    assert!(
        h[b3 + 1] > 0.0 && h[b3 + 2] > 0.0 && h[b3 + 3] == 1.0,
        "{:?}",
        &h[b3..]
    );
    assert_eq!(h[VEHICLE], 1.0);
}
