//! The vehicle's state vector (docs/vehicle.md section 1) and its right-hand side on one
//! segment: a contact mode, the inputs as ramps and the track interval of each axle fixed
//! (section 2 restarts the integration when one of them changes). The energy terms of
//! section 6 are read from the state.
//!
//! The order of evaluation has no algebraic loop (section 3): the frame state gives the
//! loads ([`Support`]), the loads and the branch moments give the forces in the mode
//! ([`forces`]), their total gives the frame's q'' ([`Frame::accelerations`]).

use super::forces::{Forces, RunningGear, VehicleMode, forces};
use super::frame::Frame;
use super::support::{RailUnder, Support};
use super::track::Track;
use crate::boundary::InputRamp;
use crate::model::Params;
use crate::model::dynamics::{Branches, branches};
use serde::{Deserialize, Serialize};

/// Length of the state vector (the components in [`ix`]).
pub const DIM: usize = 32;

/// The vehicle's state vector.
pub type Vector = crate::solver::Vector<DIM>;

/// Indices into the state vector.
pub mod ix {
    /// Drive group g's components start at GROUP * g (A = 0, B = 1), in RailDrive's order:
    /// rotor angle, rotor speed, twist of branch 2, wheel-2 speed, twist of branch 3,
    /// wheel-3 speed, the differential's angle.
    pub const GROUP: usize = 7;
    pub const PHI1: usize = 0;
    pub const W1: usize = 1;
    pub const Q2: usize = 2;
    pub const W2: usize = 3;
    pub const Q3: usize = 4;
    pub const W3: usize = 5;
    pub const DELTA: usize = 6;
    /// Vehicle position and speed.
    pub const X: usize = 14;
    pub const V: usize = 15;
    /// Frame coordinates q = (z, sx, sy) from Q, their rates from DQ.
    pub const Q: usize = 16;
    pub const DQ: usize = 19;
    /// Work of both motors, J.
    pub const E_MOTOR: usize = 22;
    /// Energy dissipated in the shaft dampers and by rolling resistance, J.
    pub const E_SHAFT: usize = 23;
    pub const E_ROLL: usize = 24;
    /// Slip work of wheels A2, A3, B2, B3 from W_SLIP, J.
    pub const W_SLIP: usize = 25;
    /// Energy dissipated in the track dampers, J.
    pub const E_TRACK: usize = 29;
    /// Work of the moving rails and of the weight-transfer term, J.
    pub const W_RAIL: usize = 30;
    pub const W_TRANSFER: usize = 31;
}

/// The index of wheel j's speed: wheel 2 or 3 of group j / 2.
pub fn speed_index(j: usize) -> usize {
    ix::GROUP * (j / 2) + [ix::W2, ix::W3][j % 2]
}

/// The inputs: per drive group the external motor torque (N m), per wheel the static
/// friction coefficient, the rail-height offset (m) and the rate of that offset (m/s) that
/// an importer gives where it cannot give input derivatives (model exchange; docs/vehicle.md
/// section 2: the rails' rate is zr_rate plus the input derivative of zr).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct VehicleInputs {
    pub tau_ext: [f64; 2],
    pub f0: [f64; 4],
    pub zr: [f64; 4],
    pub zr_rate: [f64; 4],
}

/// Equal as numbers, field by field as a derived comparison, but without an early exit (a
/// few vector instructions: every advance compares the ramp it is given with its own). The
/// destructuring names every field, so that one added cannot be left out.
impl PartialEq for VehicleInputs {
    fn eq(&self, other: &VehicleInputs) -> bool {
        let VehicleInputs {
            tau_ext,
            f0,
            zr,
            zr_rate,
        } = self;
        let same = |a: &[f64], b: &[f64]| a.iter().zip(b).fold(true, |all, (x, y)| all & (x == y));
        same(tau_ext, &other.tau_ext)
            & same(f0, &other.f0)
            & same(zr, &other.zr)
            & same(zr_rate, &other.zr_rate)
    }
}

impl VehicleInputs {
    /// All zero (input slopes of zero: held inputs).
    pub const ZERO: VehicleInputs = VehicleInputs {
        tau_ext: [0.0; 2],
        f0: [0.0; 4],
        zr: [0.0; 4],
        zr_rate: [0.0; 4],
    };
}

impl Default for VehicleInputs {
    /// Section 7's start values: no external torque, f0 = 0.25, no rail offset.
    fn default() -> Self {
        VehicleInputs {
            f0: [0.25; 4],
            ..VehicleInputs::ZERO
        }
    }
}

/// What is fixed on one integration segment.
#[derive(Clone, Copy, Debug)]
pub struct Segment<'a> {
    /// Drive groups A and B (their `m` is not used: the vehicle's mass is the gear's).
    pub drives: &'a [Params; 2],
    pub frame: &'a Frame,
    pub gear: &'a RunningGear,
    pub track: &'a Track,
    pub mode: VehicleMode,
    /// The track interval of the front and the rear axle.
    pub axle: [isize; 2],
    /// The inputs, u(t) = value + slope (t - t0) (borrowed: a segment is made for every
    /// evaluation at the present, and the ramp is the largest part of it).
    pub t0: f64,
    pub inputs: &'a InputRamp<VehicleInputs>,
}

/// Everything the equations give at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluation {
    /// The inputs at the instant.
    pub inputs: VehicleInputs,
    pub(crate) branches: [Branches; 2],
    pub m_motor: [f64; 2],
    pub w1_dot: [f64; 2],
    pub rails: [RailUnder; 4],
    pub support: Support,
    pub forces: Forces,
    pub q_ddot: [f64; 3],
    /// Slip velocities v0_j = v - r_j w_j.
    pub v0: [f64; 4],
}

impl Segment<'_> {
    /// The inputs at time `t`; a friction coefficient a falling ramp would carry below zero
    /// is held at zero (as the drive's).
    pub fn inputs_at(&self, t: f64) -> VehicleInputs {
        let (u, du, dt) = (&self.inputs.value, &self.inputs.slope, t - self.t0);
        VehicleInputs {
            tau_ext: std::array::from_fn(|g| u.tau_ext[g] + du.tau_ext[g] * dt),
            f0: std::array::from_fn(|j| (u.f0[j] + du.f0[j] * dt).max(0.0)),
            zr: std::array::from_fn(|j| u.zr[j] + du.zr[j] * dt),
            zr_rate: std::array::from_fn(|j| u.zr_rate[j] + du.zr_rate[j] * dt),
        }
    }

    /// The equations at (t, y).
    pub fn evaluate(&self, t: f64, y: &Vector) -> Evaluation {
        let u = self.inputs_at(t);
        let branches: [Branches; 2] = std::array::from_fn(|g| {
            let o = ix::GROUP * g;
            branches(
                &self.drives[g],
                [
                    y[o + ix::Q2],
                    y[o + ix::Q3],
                    y[o + ix::W1],
                    y[o + ix::W2],
                    y[o + ix::W3],
                ],
            )
        });
        let m_motor: [f64; 2] = std::array::from_fn(|g| {
            let p = &self.drives[g];
            p.motor_a - p.motor_b * y[ix::GROUP * g + ix::W1] + u.tau_ext[g]
        });
        let w1_dot = std::array::from_fn(|g| {
            (m_motor[g] - branches[g].m12 - branches[g].m13) / self.drives[g].j1
        });
        let (x, v) = (y[ix::X], y[ix::V]);
        let rails = std::array::from_fn(|j| {
            // The rail-height input's rate: its input derivative (co-simulation's ramp) plus
            // the rate input (model exchange's, where there are no input derivatives).
            let zr = (u.zr[j], self.inputs.slope.zr[j] + u.zr_rate[j]);
            RailUnder::of_wheel(self.frame, self.track, j, self.axle[j / 2], (x, v), zr)
        });
        let q = [y[ix::Q], y[ix::Q + 1], y[ix::Q + 2]];
        let dq = [y[ix::DQ], y[ix::DQ + 1], y[ix::DQ + 2]];
        let on = self.mode.wheels.map(|w| w.on);
        let support = Support::new(self.frame, &on, &q, &dq, &rails);
        let moment = |j: usize| {
            let b = &branches[j / 2];
            [b.m12, b.m13][j % 2]
        };
        let branch: [f64; 4] = std::array::from_fn(moment);
        let forces = forces(self.gear, &self.mode, &branch, &support.loads, &u.f0);
        let q_ddot = self.frame.accelerations(&support.loads, forces.total());
        let v0 = std::array::from_fn(|j| v - self.gear.radius[j] * y[speed_index(j)]);
        Evaluation {
            inputs: u,
            branches,
            m_motor,
            w1_dot,
            rails,
            support,
            forces,
            q_ddot,
            v0,
        }
    }

    /// The energy terms of docs/vehicle.md section 6 at state `y`.
    pub fn energy(&self, t: f64, y: &Vector) -> EnergyTerms {
        self.energy_of(y, &self.evaluate(t, y))
    }

    /// The energy terms at state `y` with its evaluation `ev`.
    pub fn energy_of(&self, y: &Vector, ev: &Evaluation) -> EnergyTerms {
        let mut kinetic = 0.5 * self.gear.mass * y[ix::V] * y[ix::V]
            + self
                .frame
                .kinetic(&[y[ix::DQ], y[ix::DQ + 1], y[ix::DQ + 2]]);
        let mut elastic = 0.0;
        for (g, p) in self.drives.iter().enumerate() {
            let o = ix::GROUP * g;
            let (w1, w2, w3) = (y[o + ix::W1], y[o + ix::W2], y[o + ix::W3]);
            kinetic += 0.5 * (p.j1 * w1 * w1 + p.j2 * w2 * w2 + p.j3 * w3 * w3);
            let (q2, q3) = (y[o + ix::Q2], y[o + ix::Q3]);
            elastic += 0.5 * (p.c12 * q2 * q2 + p.c13 * q3 * q3);
        }
        let kv = self.frame.params.kv;
        for (w, d) in self.mode.wheels.iter().zip(ev.support.d) {
            if w.on {
                elastic += 0.5 * kv * d * d;
            }
        }
        EnergyTerms {
            supplied: y[ix::E_MOTOR] + y[ix::W_RAIL] + y[ix::W_TRANSFER],
            kinetic,
            elastic,
            potential: self
                .frame
                .potential(&[y[ix::Q], y[ix::Q + 1], y[ix::Q + 2]]),
            dissipated: y[ix::E_SHAFT]
                + y[ix::E_TRACK]
                + y[ix::E_ROLL]
                + (0..4).map(|j| y[ix::W_SLIP + j]).sum::<f64>(),
        }
    }
}

/// The energy terms at one instant (J): what the motors, the moving rails and the
/// weight-transfer term supplied since the start, what is stored and what was dissipated.
/// The energy released at lift-offs is the event loop's, not the state's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyTerms {
    pub supplied: f64,
    pub kinetic: f64,
    pub elastic: f64,
    /// Gravity's potential M g G . q (from q = 0).
    pub potential: f64,
    pub dissipated: f64,
}

impl EnergyTerms {
    /// supplied - (kinetic + elastic + potential - the same at `start` + dissipated): zero
    /// while no wheel lifts off, to the solver's tolerance (section 6).
    pub fn residual(&self, start: &EnergyTerms) -> f64 {
        let stored = (self.kinetic - start.kinetic)
            + (self.elastic - start.elastic)
            + (self.potential - start.potential);
        (self.supplied - start.supplied) - stored - (self.dissipated - start.dissipated)
    }
}

impl crate::solver::Rhs<DIM> for Segment<'_> {
    fn eval(&self, t: f64, y: &Vector, dy: &mut Vector) {
        self.derivatives(y, &self.evaluate(t, y), dy);
    }
}

impl Segment<'_> {
    /// The right-hand side f(t, y) from the evaluation `ev` at (t, y).
    pub fn derivatives(&self, y: &Vector, ev: &Evaluation, dy: &mut Vector) {
        let f = &ev.forces;
        let mut motor = 0.0;
        let mut shaft = 0.0;
        for (g, p) in self.drives.iter().enumerate() {
            let (o, b) = (ix::GROUP * g, &ev.branches[g]);
            dy[o + ix::PHI1] = y[o + ix::W1];
            dy[o + ix::W1] = ev.w1_dot[g];
            dy[o + ix::Q2] = b.de2;
            dy[o + ix::W2] = f.w_dot[2 * g];
            dy[o + ix::Q3] = b.de3;
            dy[o + ix::W3] = f.w_dot[2 * g + 1];
            dy[o + ix::DELTA] = b.ddelta;
            motor += ev.m_motor[g] * y[o + ix::W1];
            shaft += p.b12 * b.de2 * b.de2 + p.b13 * b.de3 * b.de3;
        }
        dy[ix::X] = y[ix::V];
        dy[ix::V] = f.v_dot;
        dy[ix::Q..ix::Q + 3].copy_from_slice(&y[ix::DQ..ix::DQ + 3]);
        dy[ix::DQ..ix::DQ + 3].copy_from_slice(&ev.q_ddot);
        dy[ix::E_MOTOR] = motor;
        dy[ix::E_SHAFT] = shaft;
        dy[ix::E_ROLL] = (0..4).map(|j| f.rolling[j] * y[speed_index(j)]).sum();
        let kv = self.frame.params.kv;
        let (mut track, mut rail) = (0.0, 0.0);
        for (j, w) in self.mode.wheels.iter().enumerate() {
            // The friction power -F_j v0_j: |F_j v0_j| while the mode holds (c_j v0_j > 0);
            // a sticking wheel has v0_j = 0.
            let slipping = w.on && w.c != 0;
            dy[ix::W_SLIP + j] = if slipping { -f.f[j] * ev.v0[j] } else { 0.0 };
            if w.on {
                let s = &ev.support;
                track += s.loads[j] * s.d_rate[j] - kv * s.d[j] * s.d_rate[j];
                rail += s.loads[j] * ev.rails[j].rate;
            }
        }
        dy[ix::E_TRACK] = track;
        dy[ix::W_RAIL] = rail;
        dy[ix::W_TRANSFER] = self.frame.params.h * f.total() * y[ix::DQ + 1];
    }
}

#[cfg(test)]
mod tests;
