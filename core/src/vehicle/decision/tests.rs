use super::*;
use crate::boundary::InputRamp;
use crate::model::Params;
use crate::vehicle::forces::RunningGear;
use crate::vehicle::frame::{Frame, FrameParams};
use crate::vehicle::rhs::{DIM, VehicleInputs, ix};
use crate::vehicle::switching::{COUNT, switching};
use crate::vehicle::track::Track;

const ROLLING: WheelMode = WheelMode {
    on: true,
    c: 0,
    s: 1,
};
const HELD: WheelMode = WheelMode {
    on: true,
    c: 0,
    s: 0,
};

struct Case {
    drives: [Params; 2],
    frame: Frame,
    gear: RunningGear,
    track: Track,
    y: Vector,
}

/// Both groups alike on a perfect track at the static rest, both branches 2 twisted by
/// `twist`, the vehicle at speed `v` with every wheel rolling.
fn case(twist: f64, v: f64) -> Case {
    let fp = FrameParams::default();
    let frame = Frame::new(fp);
    let drives = [Params::default(); 2];
    let gear = RunningGear::new(&drives[0], &drives[1], fp.m);
    let mut y = [0.0; DIM];
    y[ix::Q..ix::Q + 3].copy_from_slice(&frame.rest(&[0.0; 4]).unwrap().q);
    y[ix::V] = v;
    for j in 0..4 {
        y[speed_index(j)] = v / gear.radius[j];
    }
    for g in 0..2 {
        y[ix::GROUP * g + ix::Q2] = twist;
        y[ix::GROUP * g + ix::W1] = v / gear.radius[2 * g];
    }
    Case {
        drives,
        frame,
        gear,
        track: Track::default(),
        y,
    }
}

/// Inputs that hold the static friction coefficients `f0` and nothing else.
fn friction(f0: [f64; 4]) -> InputRamp<VehicleInputs> {
    let zero = VehicleInputs {
        tau_ext: [0.0; 2],
        f0: [0.0; 4],
        zr: [0.0; 4],
        zr_rate: [0.0; 4],
    };
    InputRamp {
        value: VehicleInputs { f0, ..zero },
        slope: zero,
    }
}

impl Case {
    fn segment<'a>(
        &'a self,
        mode: VehicleMode,
        inputs: &'a InputRamp<VehicleInputs>,
    ) -> Segment<'a> {
        Segment {
            drives: &self.drives,
            frame: &self.frame,
            gear: &self.gear,
            track: &self.track,
            mode,
            axle: [-1, -1],
            t0: 0.0,
            inputs,
        }
    }
}

fn functions(seg: &Segment, mode: VehicleMode, y: &Vector) -> [f64; COUNT] {
    let s = Segment { mode, ..*seg };
    switching(&s, y, &s.evaluate(0.0, y))
}

/// At rest with the drive beyond the rolling capacity the rest function fires and the
/// vehicle moves off forward with every wheel rolling; the decided mode restarts with no
/// function below zero.
#[test]
fn a_drive_beyond_the_rolling_capacity_moves_off() {
    let c = case(1e-3, 0.0);
    let rest = VehicleMode {
        wheels: [HELD; 4],
        veh: 0,
    };
    let inputs = friction([0.25; 4]);
    let seg = c.segment(rest, &inputs);
    let h = functions(&seg, rest, &c.y);
    assert!(h[VEHICLE] < 0.0, "the rest holds: {}", h[VEHICLE]);
    let mode = decide(&seg, Some(Fired::of_slot(&rest, VEHICLE)), 0.0, &c.y).unwrap();
    assert_eq!(
        mode,
        VehicleMode {
            wheels: [ROLLING; 4],
            veh: 1
        }
    );
    let h = functions(&seg, mode, &c.y);
    assert!(h.iter().all(|&v| v >= 0.0), "{h:?}");
}

/// The chain of docs/vehicle.md section 4: A2's force passes its limit; its slip drops its
/// force to the kinetic one, v' drops and B2's required force rises by J2 dv'/r^2, a few
/// hundred N. B2 100 N inside its limit slips at the same instant; 2 kN inside, it sticks.
#[test]
fn a_slip_that_pushes_another_wheel_past_its_limit_is_one_decision() {
    let c = case(0.01, 1.0);
    let rolling = VehicleMode {
        wheels: [ROLLING; 4],
        veh: 1,
    };
    let inputs = friction([0.25; 4]);
    let probe = c.segment(rolling, &inputs);
    let ev = probe.evaluate(0.0, &c.y);
    let (force, load) = (ev.forces.f[0], ev.support.loads[0]);
    assert!(force > 5e4, "a large traction on the left wheels: {force}");
    assert_eq!(ev.forces.f[2], force, "both groups alike");
    for (inside, chain) in [(100.0, true), (2000.0, false)] {
        let f0 = [
            force / load * (1.0 - 1e-6),
            0.25,
            (force + inside) / load,
            0.25,
        ];
        let inputs = friction(f0);
        let seg = c.segment(rolling, &inputs);
        let h = functions(&seg, rolling, &c.y);
        assert!(
            h[1] < 0.0 && h[2 * PER_WHEEL + 1] > 0.0,
            "only A2 fires: {h:?}"
        );
        let fired = Fired::of_slot(&rolling, 1);
        assert_eq!(fired, Fired::Limit(0, 1));
        let mode = decide(&seg, Some(fired), 0.0, &c.y).unwrap();
        let spin = WheelMode {
            on: true,
            c: -1,
            s: 1,
        };
        let b2 = if chain { spin } else { ROLLING };
        assert_eq!(
            mode.wheels,
            [spin, ROLLING, b2, ROLLING],
            "{inside} N inside"
        );
        assert_eq!(mode.veh, 1);
    }
}

/// A lift-off frees the wheel of every friction mode, and a wheel touching down starts in
/// the slip of its v0.
#[test]
fn contacts_change_first() {
    let mut c = case(0.0, 1.0);
    let rolling = VehicleMode {
        wheels: [ROLLING; 4],
        veh: 1,
    };
    let inputs = friction([0.25; 4]);
    let seg = c.segment(rolling, &inputs);
    let mode = decide(&seg, Some(Fired::Lift(1)), 0.0, &c.y).unwrap();
    let lifted = WheelMode {
        on: false,
        c: 0,
        s: 0,
    };
    assert_eq!(mode.wheels, [ROLLING, lifted, ROLLING, ROLLING]);
    // A3 lifted and turning slower than it would roll: it touches down skidding.
    c.y[speed_index(1)] *= 0.9;
    let up = VehicleMode {
        wheels: [ROLLING, lifted, ROLLING, ROLLING],
        veh: 1,
    };
    let inputs = friction([0.25; 4]);
    let seg = c.segment(up, &inputs);
    let mode = decide(&seg, Some(Fired::Touch(1)), 0.0, &c.y).unwrap();
    assert_eq!(
        mode.wheels[1],
        WheelMode {
            on: true,
            c: 1,
            s: 1
        }
    );
}

#[test]
fn slots_name_what_fired() {
    let mode = VehicleMode {
        wheels: [
            ROLLING,
            WheelMode {
                on: true,
                c: 1,
                s: 0,
            },
            WheelMode {
                on: false,
                c: 0,
                s: 0,
            },
            WheelMode {
                on: true,
                c: -1,
                s: 1,
            },
        ],
        veh: 1,
    };
    let at = |j: usize, k: usize| Fired::of_slot(&mode, PER_WHEEL * j + k);
    assert_eq!(at(0, 0), Fired::Lift(0));
    assert_eq!(at(0, 2), Fired::Limit(0, -1));
    assert_eq!(at(1, 1), Fired::SlipZero(1));
    assert_eq!(at(1, 4), Fired::Hold(1, -1));
    assert_eq!(at(2, 0), Fired::Touch(2));
    assert_eq!(at(3, 3), Fired::Rotation(3));
    assert_eq!(Fired::of_slot(&mode, VEHICLE), Fired::Speed);
    assert_eq!(Fired::of_slot(&mode, AXLES + 3), Fired::Knot(1));
    let rest = VehicleMode { veh: 0, ..mode };
    assert_eq!(Fired::of_slot(&rest, VEHICLE + 1), Fired::Rest(-1));
}

/// The projection: a vehicle come to rest stands exactly (v = 0, its sticking wheels held),
/// a slip that ended rolls exactly, a rotation that reached zero stands.
#[test]
fn projection_puts_the_decided_zeros_exactly_at_zero() {
    let mut c = case(0.0, 3e-17);
    c.y[speed_index(3)] = 1e-3;
    let moving = VehicleMode {
        wheels: [
            ROLLING,
            ROLLING,
            ROLLING,
            WheelMode {
                on: true,
                c: -1,
                s: 1,
            },
        ],
        veh: 1,
    };
    let rest = VehicleMode {
        wheels: [
            HELD,
            HELD,
            HELD,
            WheelMode {
                on: true,
                c: -1,
                s: 0,
            },
        ],
        veh: 0,
    };
    let inputs = friction([0.25; 4]);
    let seg = c.segment(moving, &inputs);
    let mut y = c.y;
    project(&seg, &moving, &rest, Some(Fired::Speed), &mut y);
    assert_eq!(y[ix::V], 0.0);
    for j in 0..4 {
        assert_eq!(y[speed_index(j)], 0.0, "wheel {j}");
    }
    // A moving vehicle: B3's slip ends, A2's rotation reached zero while it skids.
    let mut c = case(0.0, 2.0);
    c.y[speed_index(3)] = 2.0 / c.gear.radius[3] * (1.0 + 1e-13);
    let skid_held = WheelMode {
        on: true,
        c: 1,
        s: 0,
    };
    let new = VehicleMode {
        wheels: [skid_held, ROLLING, ROLLING, ROLLING],
        veh: 1,
    };
    let inputs = friction([0.25; 4]);
    let seg = c.segment(moving, &inputs);
    let mut y = c.y;
    project(&seg, &moving, &new, Some(Fired::SlipZero(3)), &mut y);
    assert_eq!(y[ix::V], 2.0);
    assert_eq!(y[speed_index(0)], 0.0);
    assert_eq!(y[speed_index(3)], 2.0 / c.gear.radius[3]);
}
