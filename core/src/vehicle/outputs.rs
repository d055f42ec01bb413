//! What a [`Vehicle`] reports at the present (docs/vehicle.md section 6): its real signals
//! in a fixed order ([`signal`]), their first time derivatives where defined, and the
//! discrete outputs (modes, contacts, counters, the rest flag).

use super::model::Vehicle;
use super::peaks::LOADS;
use super::rhs::{DIM, ix, speed_index};
use super::{RAILS, frame::GRAVITY};
use crate::model::dynamics::branches;
use crate::solver::Rhs as _;

/// The real signals' indices: per drive group g (A = 0, B = 1) six from `group(g, k)`, per
/// wheel j (A2, A3, B2, B3) seven from `wheel(j, k)`, then the vehicle's.
pub mod signal {
    pub const M12: usize = 0;
    pub const M13: usize = 1;
    pub const W1: usize = 2;
    pub const M_MOTOR: usize = 3;
    pub const M12_PEAK: usize = 4;
    pub const M13_PEAK: usize = 5;
    pub const PER_GROUP: usize = 6;

    pub const P: usize = 0;
    pub const F: usize = 1;
    pub const V0: usize = 2;
    pub const W: usize = 3;
    pub const P_PEAK: usize = 4;
    pub const P_MIN: usize = 5;
    pub const W_SLIP: usize = 6;
    pub const PER_WHEEL: usize = 7;

    const VEHICLE: usize = 2 * PER_GROUP + 4 * PER_WHEEL;
    pub const V: usize = VEHICLE;
    pub const X: usize = VEHICLE + 1;
    pub const Z: usize = VEHICLE + 2;
    pub const SX: usize = VEHICLE + 3;
    pub const SY: usize = VEHICLE + 4;
    pub const E_MOTOR: usize = VEHICLE + 5;
    pub const E_KINETIC: usize = VEHICLE + 6;
    pub const E_ELASTIC: usize = VEHICLE + 7;
    pub const E_POTENTIAL: usize = VEHICLE + 8;
    pub const E_DAMPING: usize = VEHICLE + 9;
    pub const E_ROLLING: usize = VEHICLE + 10;
    pub const E_RELEASED: usize = VEHICLE + 11;
    pub const W_RAIL: usize = VEHICLE + 12;
    pub const W_TRANSFER: usize = VEHICLE + 13;
    /// The number of real signals.
    pub const COUNT: usize = VEHICLE + 14;

    /// Signal `k` of drive group `g`.
    pub const fn group(g: usize, k: usize) -> usize {
        g * PER_GROUP + k
    }

    /// Signal `k` of wheel `j`.
    pub const fn wheel(j: usize, k: usize) -> usize {
        2 * PER_GROUP + j * PER_WHEEL + k
    }
}

fn sign(x: f64) -> i32 {
    if x > 0.0 {
        1
    } else if x < 0.0 {
        -1
    } else {
        0
    }
}

impl Vehicle {
    /// Every real signal at the present, in the order of [`signal`].
    pub fn signals(&self) -> [f64; signal::COUNT] {
        use signal::*;
        let (seg, y) = (self.segment(), &self.y);
        let fresh;
        let ev = match self.present.get(&seg, self.t, y) {
            Some(ev) => ev,
            None => {
                fresh = seg.evaluate(self.t, y);
                &fresh
            }
        };
        let energy = seg.energy_of(y, ev);
        let mut s = [0.0; COUNT];
        for g in 0..2 {
            let b = &ev.branches[g];
            let o = ix::GROUP * g;
            s[group(g, M12)] = b.m12;
            s[group(g, M13)] = b.m13;
            s[group(g, W1)] = y[o + ix::W1];
            s[group(g, M_MOTOR)] = ev.m_motor[g];
            s[group(g, M12_PEAK)] = self.peaks.max[2 * g];
            s[group(g, M13_PEAK)] = self.peaks.max[2 * g + 1];
        }
        for j in 0..4 {
            let w = self.mode.wheels[j];
            s[wheel(j, P)] = ev.support.loads[j];
            s[wheel(j, F)] = ev.forces.f[j];
            // A sticking wheel rolls: its slip velocity is zero (the state's is rounding).
            s[wheel(j, V0)] = if w.sticking() { 0.0 } else { ev.v0[j] };
            s[wheel(j, W)] = y[speed_index(j)];
            s[wheel(j, P_PEAK)] = self.peaks.max[LOADS + j];
            s[wheel(j, P_MIN)] = self.peaks.min[j];
            s[wheel(j, W_SLIP)] = y[ix::W_SLIP + j];
        }
        s[V] = y[ix::V];
        s[X] = y[ix::X];
        s[Z] = y[ix::Q];
        s[SX] = y[ix::Q + 1];
        s[SY] = y[ix::Q + 2];
        s[E_MOTOR] = y[ix::E_MOTOR];
        s[E_KINETIC] = energy.kinetic;
        s[E_ELASTIC] = energy.elastic;
        s[E_POTENTIAL] = energy.potential - self.start_potential;
        s[E_DAMPING] = y[ix::E_SHAFT] + y[ix::E_TRACK];
        s[E_ROLLING] = y[ix::E_ROLL];
        s[E_RELEASED] = self.tally.released;
        s[W_RAIL] = y[ix::W_RAIL];
        s[W_TRANSFER] = y[ix::W_TRANSFER];
        s
    }

    /// The first time derivative of signal `s` at the present, in the present mode (after
    /// an event at its instant): none for the peaks, nor for a sticking wheel's rail force
    /// (a constraint's reaction; at rest statically indeterminate). A load's rate is
    /// kv d' + dv d'' with d'' = zr_rate' + sigma v' - X_j . q'' (a ramp's second derivative
    /// is zero; the rate input's is its slope).
    pub fn signal_derivative(&self, s: usize) -> Option<f64> {
        use signal::*;
        let (seg, y) = (self.segment(), &self.y);
        let ev = seg.evaluate(self.t, y);
        let mut dy = [0.0; DIM];
        seg.eval(self.t, y, &mut dy);
        let frame = &self.fixed.frame;
        let (kv, dv) = (frame.params.kv, frame.params.dv);
        let load_rate = |j: usize| {
            if !self.mode.wheels[j].on || ev.support.loads[j] <= 0.0 {
                return 0.0;
            }
            let (_, sigma) = self.fixed.track.line(self.axle[j / 2], RAILS[j]);
            let x = &frame.rows[j];
            let q_dd = &ev.q_ddot;
            let d_dd = self.ramp.slope.zr_rate[j] + sigma * dy[ix::V]
                - (x[0] * q_dd[0] + x[1] * q_dd[1] + x[2] * q_dd[2]);
            kv * ev.support.d_rate[j] + dv * d_dd
        };
        let slope = &self.ramp.slope;
        if s < 2 * PER_GROUP {
            let (g, k) = (s / PER_GROUP, s % PER_GROUP);
            let o = ix::GROUP * g;
            let p = &self.fixed.drives[g];
            let rates = branches(
                p,
                [
                    dy[o + ix::Q2],
                    dy[o + ix::Q3],
                    dy[o + ix::W1],
                    dy[o + ix::W2],
                    dy[o + ix::W3],
                ],
            );
            return match k {
                M12 => Some(rates.m12),
                M13 => Some(rates.m13),
                W1 => Some(dy[o + ix::W1]),
                M_MOTOR => Some(-p.motor_b * dy[o + ix::W1] + slope.tau_ext[g]),
                _ => None,
            };
        }
        if s < V {
            let (j, k) = (
                (s - 2 * PER_GROUP) / PER_WHEEL,
                (s - 2 * PER_GROUP) % PER_WHEEL,
            );
            let w = self.mode.wheels[j];
            let r = self.fixed.gear.radius[j];
            return match k {
                P => Some(load_rate(j)),
                F if !w.on => Some(0.0),
                F if w.c == 0 => None,
                F => {
                    let c = -f64::from(w.c) * self.fixed.gear.fk_ratio;
                    let f0_rate = if ev.inputs.f0[j] > 0.0 {
                        slope.f0[j]
                    } else {
                        0.0
                    };
                    Some(c * (f0_rate * ev.support.loads[j] + ev.inputs.f0[j] * load_rate(j)))
                }
                V0 if w.sticking() => Some(0.0),
                V0 => Some(dy[ix::V] - r * dy[speed_index(j)]),
                W => Some(dy[speed_index(j)]),
                W_SLIP => Some(dy[ix::W_SLIP + j]),
                _ => None,
            };
        }
        let dq = [y[ix::DQ], y[ix::DQ + 1], y[ix::DQ + 2]];
        Some(match s {
            V => dy[ix::V],
            X => y[ix::V],
            Z | SX | SY => y[ix::DQ + s - Z],
            E_MOTOR => dy[ix::E_MOTOR],
            E_KINETIC => {
                let mut rate = self.fixed.gear.mass * y[ix::V] * dy[ix::V];
                // d/dt q'^T M q' / 2 = q'^T M q''.
                let m_qdd = frame.mass * nalgebra::Vector3::from(ev.q_ddot);
                rate += (0..3).map(|i| dq[i] * m_qdd[i]).sum::<f64>();
                for (g, d) in self.fixed.drives.iter().enumerate() {
                    let o = ix::GROUP * g;
                    rate += d.j1 * y[o + ix::W1] * dy[o + ix::W1]
                        + d.j2 * y[o + ix::W2] * dy[o + ix::W2]
                        + d.j3 * y[o + ix::W3] * dy[o + ix::W3];
                }
                rate
            }
            E_ELASTIC => {
                let mut rate = 0.0;
                for (g, d) in self.fixed.drives.iter().enumerate() {
                    let o = ix::GROUP * g;
                    rate += d.c12 * y[o + ix::Q2] * dy[o + ix::Q2]
                        + d.c13 * y[o + ix::Q3] * dy[o + ix::Q3];
                }
                for j in (0..4).filter(|&j| self.mode.wheels[j].on) {
                    rate += kv * ev.support.d[j] * ev.support.d_rate[j];
                }
                rate
            }
            E_POTENTIAL => {
                let p = &frame.params;
                p.m * GRAVITY * (dq[0] + p.cx * dq[1] + p.cy * dq[2])
            }
            E_DAMPING => dy[ix::E_SHAFT] + dy[ix::E_TRACK],
            E_ROLLING => dy[ix::E_ROLL],
            E_RELEASED => 0.0,
            W_RAIL => dy[ix::W_RAIL],
            W_TRANSFER => dy[ix::W_TRANSFER],
            _ => return None,
        })
    }

    /// Wheel j's contact mode: 0 stick, +1 skid, -1 spin; lifted, the sign of its v0.
    pub fn wheel_mode(&self, j: usize) -> i32 {
        let w = self.mode.wheels[j];
        if w.on {
            i32::from(w.c)
        } else {
            sign(self.now().v0[j])
        }
    }

    /// Wheel j is in contact with its rail.
    pub fn contact(&self, j: usize) -> bool {
        self.mode.wheels[j].on
    }

    /// Wheel j's stick -> slip transitions so far.
    pub fn slips(&self, j: usize) -> u32 {
        self.tally.slips[j]
    }

    /// Wheel j's lift-offs so far.
    pub fn lift_offs(&self, j: usize) -> u32 {
        self.tally.lift_offs[j]
    }

    /// The vehicle is held at rest (its direction of travel is 0).
    pub fn at_rest(&self) -> bool {
        self.mode.veh == 0
    }
}
