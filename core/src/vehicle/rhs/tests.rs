use super::*;
use crate::model::Inputs;
use crate::model::dynamics::{self, Mode, ModeSystem};
use crate::solver::{Attempt, Controller, Rhs as _, Tolerance, initial_step};
use crate::vehicle::forces::WheelMode;
use crate::vehicle::frame::{FrameParams, GRAVITY};

const ROLLING: WheelMode = WheelMode {
    on: true,
    c: 0,
    s: 1,
};

fn start_inputs() -> VehicleInputs {
    VehicleInputs {
        tau_ext: [0.0; 2],
        f0: [0.25; 4],
        zr: [0.0; 4],
        zr_rate: [0.0; 4],
    }
}

/// Integrates `seg` from `y` over `duration` with relative tolerance 1e-10, returning the
/// largest |residual| of the energy balance over the accepted steps and the largest
/// supplied or dissipated energy.
fn balance_over(seg: &Segment, y: Vector, duration: f64) -> (f64, f64) {
    let tol = Tolerance {
        rtol: 1e-10,
        atol: [1e-12; DIM],
        controlled: [true; DIM],
    };
    let start = seg.energy(0.0, &y);
    let (mut t, mut y) = (0.0, y);
    let mut f = [0.0; DIM];
    seg.eval(t, &y, &mut f);
    let mut ctrl = Controller::new(initial_step(seg, &tol, t, &y, &f, duration));
    let (mut worst, mut scale) = (0.0f64, 0.0f64);
    while t < duration {
        match ctrl.attempt(seg, &tol, t, &y, &f, duration - t) {
            Attempt::Rejected => continue,
            Attempt::Accepted { dense, f1 } => {
                (t, y, f) = (dense.t1(), dense.end(), f1);
                let now = seg.energy(t, &y);
                worst = worst.max(now.residual(&start).abs());
                scale = scale
                    .max((now.supplied - start.supplied).abs())
                    .max(now.dissipated - start.dissipated);
            }
        }
    }
    (worst, scale)
}

/// The energy balance of section 6 in one mode with every term at work: a warped,
/// off-centre frame heaving, pitching and rolling on a sloped track and a rising rail
/// input, the vehicle moving, one wheel skidding, both motors driving, twisted shafts.
#[test]
fn energy_balances_in_one_mode() {
    let fp = FrameParams {
        e: [0.004, 0.0, -0.001, 0.0],
        cx: 0.3,
        cy: -0.2,
        ..FrameParams::default()
    };
    let frame = Frame::new(fp);
    let drives = [Params::default(), Params::default()];
    let gear = RunningGear::new(&drives[0], &drives[1], fp.m);
    let track = Track::parse_text("s,z2,z3\n-100,-0.02,0.01\n100,0.02,-0.01\n").unwrap();
    let v = 2.0;
    let mut y = [0.0; DIM];
    y[ix::V] = v;
    let rest = frame.rest(&fp.e).unwrap();
    assert_eq!(rest.contact, [true; 4]);
    y[ix::Q..ix::Q + 3].copy_from_slice(&rest.q);
    (y[ix::DQ], y[ix::DQ + 1], y[ix::DQ + 2]) = (0.01, -0.002, 0.003);
    for j in 0..4 {
        y[speed_index(j)] = v / gear.radius[j];
    }
    y[speed_index(1)] *= 0.95; // A3 turns slower than it rolls: it skids
    for g in 0..2 {
        let o = ix::GROUP * g;
        (y[o + ix::W1], y[o + ix::Q2], y[o + ix::Q3]) = (4.0, 0.002, -0.001);
    }
    let slope = VehicleInputs {
        tau_ext: [0.0; 2],
        f0: [0.0; 4],
        zr: [0.0, 0.0, 0.002, 0.0],
        zr_rate: [0.0; 4],
    };
    let seg = Segment {
        drives: &drives,
        frame: &frame,
        gear: &gear,
        track: &track,
        mode: VehicleMode {
            wheels: [
                ROLLING,
                WheelMode {
                    on: true,
                    c: 1,
                    s: 1,
                },
                ROLLING,
                ROLLING,
            ],
            veh: 1,
        },
        axle: [0, 0],
        t0: 0.0,
        inputs: &InputRamp {
            value: start_inputs(),
            slope,
        },
    };
    let (worst, scale) = balance_over(&seg, y, 0.3);
    assert!(scale > 1e3, "the terms are at work: {scale} J");
    assert!(worst <= 1e-6 * scale, "residual {worst} J of {scale} J");
}

/// Reduction (section 8) on the right-hand side: a perfect track, cx = cy = h = 0 and both
/// groups in the same state, each group's derivatives are the drive's with m = M/2,
/// P = M g / 4, and the frame stays at rest.
#[test]
fn each_group_moves_as_the_drive() {
    let fp = FrameParams {
        h: 0.0,
        ..FrameParams::default()
    };
    let frame = Frame::new(fp);
    let drive = Params {
        m: fp.m / 2.0,
        ..Params::default()
    };
    let drives = [drive, drive];
    let gear = RunningGear::new(&drive, &drive, fp.m);
    let track = Track::default();
    let rest = frame.rest(&[0.0; 4]).unwrap();
    let v = 1.5;
    let spin = WheelMode {
        on: true,
        c: -1,
        s: 1,
    };
    let mut y = [0.0; DIM];
    y[ix::V] = v;
    y[ix::Q..ix::Q + 3].copy_from_slice(&rest.q);
    let mut yd = [0.0; dynamics::DIM];
    (
        yd[dynamics::ix::V],
        yd[dynamics::ix::E2],
        yd[dynamics::ix::E3],
    ) = (v, 0.012, -0.004);
    (yd[dynamics::ix::W1], yd[dynamics::ix::W2]) = (3.1, v / drive.r2 * 1.02);
    yd[dynamics::ix::W3] = v / drive.r3;
    for g in 0..2 {
        let o = ix::GROUP * g;
        y[o + ix::W1] = yd[dynamics::ix::W1];
        y[o + ix::Q2] = yd[dynamics::ix::E2];
        y[o + ix::W2] = yd[dynamics::ix::W2];
        y[o + ix::Q3] = yd[dynamics::ix::E3];
        y[o + ix::W3] = yd[dynamics::ix::W3];
    }
    let seg = Segment {
        drives: &drives,
        frame: &frame,
        gear: &gear,
        track: &track,
        mode: VehicleMode {
            wheels: [spin, ROLLING, spin, ROLLING],
            veh: 1,
        },
        axle: [-1, -1],
        t0: 0.0,
        inputs: &InputRamp {
            value: start_inputs(),
            slope: VehicleInputs {
                tau_ext: [0.0; 2],
                f0: [0.0; 4],
                zr: [0.0; 4],
                zr_rate: [0.0; 4],
            },
        },
    };
    let mut dy = [0.0; DIM];
    seg.eval(0.0, &y, &mut dy);
    let load = fp.m * GRAVITY / 4.0;
    let u = Inputs {
        p2: load,
        p3: load,
        ..Inputs::default()
    };
    let sys = ModeSystem::new(&drive, [Mode::Neg, Mode::Stuck, Mode::Pos, Mode::Pos]);
    let ev = dynamics::evaluate(&drive, &sys, &yd, &u);
    let close = |a: f64, b: f64, what: &str| {
        assert!(
            (a - b).abs() <= 1e-12 * b.abs().max(1.0),
            "{what}: {a} against {b}"
        );
    };
    for g in 0..2 {
        let o = ix::GROUP * g;
        close(dy[o + ix::W1], ev.a[0], "w1'");
        close(dy[o + ix::W2], ev.a[1], "w2'");
        close(dy[o + ix::W3], ev.a[2], "w3'");
        close(dy[o + ix::Q2], ev.de2, "q2'");
        close(dy[o + ix::Q3], ev.de3, "q3'");
    }
    close(dy[ix::V], ev.a[3], "v'");
    let ev_vehicle = seg.evaluate(0.0, &y);
    for p in ev_vehicle.support.loads {
        close(p, load, "load");
    }
    for k in 0..3 {
        assert!(
            dy[ix::DQ + k].abs() <= 1e-9,
            "q'' {:?}",
            &dy[ix::DQ..ix::DQ + 3]
        );
    }
}
