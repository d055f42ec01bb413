//! The reference's seven cases (docs/vehicle.md section 9, `validation/vehicle_cases.py`):
//! their parameters, piecewise-linear inputs and stop times, the co-simulation run of a case
//! in communication steps, and the vehicles a run visits (every mode it enters, with its
//! state), for the tests of the model-exchange Jacobian and dependencies.

use super::events::ModeChange;
use super::model::Vehicle;
use super::params::VehicleParams;
use super::rhs::VehicleInputs;
use crate::boundary::{InputRamp, Model, Reached, Settings};
use crate::model::Mechanism;
use std::sync::OnceLock;

pub const DIP_LEFT: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../validation/tracks/dip_left.csv"
);

/// Piecewise-linear inputs through (time, value) points; a repeated time is a jump.
pub struct Pl(pub &'static [(f64, f64)]);

impl Pl {
    /// The value just after `t` (`right`) or just before it.
    pub fn at(&self, t: f64, right: bool) -> f64 {
        let p = self.0;
        let k = p
            .iter()
            .rposition(|&(tk, _)| if right { tk <= t } else { tk < t });
        match k {
            None => p[0].1,
            Some(k) if k + 1 == p.len() => p[k].1,
            Some(k) => {
                let ((t0, v0), (t1, v1)) = (p[k], p[k + 1]);
                v0 + (v1 - v0) * (t - t0) / (t1 - t0)
            }
        }
    }
}

/// Inputs from the default with piecewise-linear overrides `(setter, curve)`.
pub type Schedule = &'static [(fn(&mut VehicleInputs) -> &mut f64, Pl)];

pub fn inputs_at(schedule: Schedule, t: f64, right: bool) -> VehicleInputs {
    let mut u = VehicleInputs::default();
    for (slot, curve) in schedule {
        *slot(&mut u) = curve.at(t, right);
    }
    u
}

/// The inputs of `schedule` over the communication step (t0, t1) as a ramp: the value just
/// after t0, the slope to the value just before t1 (exact: the breakpoints are
/// communication points).
pub fn ramp_over(schedule: Schedule, t0: f64, t1: f64) -> InputRamp<VehicleInputs> {
    let value = inputs_at(schedule, t0, true);
    let end = inputs_at(schedule, t1, false);
    let rate = |a: f64, b: f64| (b - a) / (t1 - t0);
    let slope = VehicleInputs {
        tau_ext: std::array::from_fn(|g| rate(value.tau_ext[g], end.tau_ext[g])),
        f0: std::array::from_fn(|j| rate(value.f0[j], end.f0[j])),
        zr: std::array::from_fn(|j| rate(value.zr[j], end.zr[j])),
        zr_rate: std::array::from_fn(|j| rate(value.zr_rate[j], end.zr_rate[j])),
    };
    InputRamp { value, slope }
}

/// Advances `v` to `t_end` in communication steps of `dt`, the inputs of `schedule` ramped
/// over each step, and returns every mode change.
pub fn run(v: &mut Vehicle, t_end: f64, dt: f64, schedule: Schedule) -> Vec<ModeChange> {
    let mut changes = Vec::new();
    let n = (t_end / dt).round() as usize;
    for k in 0..n {
        let (t0, t1) = (k as f64 * dt, (k + 1) as f64 * dt);
        let ramp = ramp_over(schedule, t0, t1);
        v.advance_to(t1, &ramp, &mut |c| changes.push(*c)).unwrap();
    }
    changes
}

/// The reference's fast motor (motor.a = 40 kN m).
pub fn fast() -> VehicleParams {
    let mut p = VehicleParams::default();
    p.drive.motor_a = 40e3;
    p
}

/// One of the reference's cases.
pub struct Case {
    pub name: &'static str,
    pub params: fn() -> VehicleParams,
    pub inputs: Schedule,
    pub t_end: f64,
}

fn f0_a3(u: &mut VehicleInputs) -> &mut f64 {
    &mut u.f0[1]
}
fn f0_b3(u: &mut VehicleInputs) -> &mut f64 {
    &mut u.f0[3]
}
fn zr_a2(u: &mut VehicleInputs) -> &mut f64 {
    &mut u.zr[0]
}
fn zr_b3(u: &mut VehicleInputs) -> &mut f64 {
    &mut u.zr[3]
}

/// friction_patch's inputs: f0 jumps to 0.05 under A3 at 1.5..1.8 s and under B3 at
/// 2.0..2.3 s.
pub const FRICTION_PATCH: Schedule = &[
    (
        f0_a3,
        Pl(&[
            (0.0, 0.25),
            (1.5, 0.25),
            (1.5, 0.05),
            (1.8, 0.05),
            (1.8, 0.25),
        ]),
    ),
    (
        f0_b3,
        Pl(&[
            (0.0, 0.25),
            (2.0, 0.25),
            (2.0, 0.05),
            (2.3, 0.05),
            (2.3, 0.25),
        ]),
    ),
];

/// rail_ramps' inputs: the rail under A2 ramps down 25 mm over 0.5..1.0 s and back over
/// 1.6..1.8 s, under B3 up 5 mm over 0.5..1.5 s.
pub const RAIL_RAMPS: Schedule = &[
    (
        zr_a2,
        Pl(&[
            (0.0, 0.0),
            (0.5, 0.0),
            (1.0, -0.025),
            (1.6, -0.025),
            (1.8, 0.0),
        ]),
    ),
    (zr_b3, Pl(&[(0.0, 0.0), (0.5, 0.0), (1.5, 0.005)])),
];

/// The seven cases of `validation/vehicle_cases.py`.
pub static CASES: [Case; 7] = [
    Case {
        name: "perfect_track",
        params: VehicleParams::default,
        inputs: &[],
        t_end: 3.0,
    },
    Case {
        name: "warp_below",
        params: || {
            let mut p = VehicleParams::default();
            p.frame.e[0] = 0.005;
            p
        },
        inputs: &[],
        t_end: 3.0,
    },
    Case {
        name: "warp_beyond",
        params: || {
            let mut p = VehicleParams::default();
            p.frame.e[0] = 0.03;
            p
        },
        inputs: &[],
        t_end: 3.0,
    },
    Case {
        name: "dip_left",
        params: || VehicleParams {
            track: DIP_LEFT.into(),
            ..fast()
        },
        inputs: &[],
        t_end: 8.0,
    },
    Case {
        name: "offcentre_differential",
        params: || {
            let mut p = fast();
            p.drive.mechanism = Mechanism::Differential;
            p.frame.cx = 0.4;
            p.frame.cy = 0.5;
            p
        },
        inputs: &[],
        t_end: 3.0,
    },
    Case {
        name: "friction_patch",
        params: fast,
        inputs: FRICTION_PATCH,
        t_end: 3.0,
    },
    Case {
        name: "rail_ramps",
        params: VehicleParams::default,
        inputs: RAIL_RAMPS,
        t_end: 3.0,
    },
];

/// The time between the samples of a run beside its events (s).
const SAMPLE: f64 = 0.01;

/// The vehicles the seven cases visit in co-simulation: the start, the present right after
/// every decision (so every mode a run enters, however briefly) and every [`SAMPLE`] s; run
/// once per test binary.
pub fn visited() -> &'static [(&'static str, Vehicle)] {
    static VISITED: OnceLock<Vec<(&'static str, Vehicle)>> = OnceLock::new();
    VISITED.get_or_init(|| {
        let mut out = Vec::new();
        for case in &CASES {
            let u = inputs_at(case.inputs, 0.0, true);
            let mut v = Vehicle::new((case.params)(), u, Settings::default(), 0.0, None).unwrap();
            out.push((case.name, v.clone()));
            let n = (case.t_end / SAMPLE).round() as usize;
            for k in 0..n {
                let (t0, t1) = (k as f64 * SAMPLE, (k + 1) as f64 * SAMPLE);
                let mut ramp = ramp_over(case.inputs, t0, t1);
                while v.advance_to_event(t1, &ramp, &mut |_| {}).unwrap() == Reached::Event {
                    out.push((case.name, v.clone()));
                    // Go on with the same functions of time: their value at the present.
                    ramp.value = v.inputs();
                }
                out.push((case.name, v.clone()));
            }
        }
        out
    })
}
