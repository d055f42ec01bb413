//! The exact directional derivative of the vehicle's right-hand side in one mode (Model
//! Exchange's `fmi2GetDirectionalDerivative`), by the chain rule through the evaluation of
//! `rhs.rs`, as `model::tangent` does for the drive.
//!
//! In one mode every piece but two is linear in the state and the inputs, and its tangent is
//! the piece itself applied to the direction: the branch moments (`branches`), the rails and
//! compressions, the loads kv d + dv d' (zero where the clamp holds them at zero), the frame's
//! q'' ([`Frame::acceleration_change`]), and the forces of [`forces`] at fixed friction
//! coefficients, which are linear in the branch moments and the loads jointly. The two
//! exceptions: the forces are affine in f0 (a slipping wheel's -c fk f0 P), whose part is
//! forces(0, P, f0 + df0) - forces(0, P, f0); and at rest the rolling moments' share
//! R_j = (N / Dk) k P_j, whose ratio is differentiated as a quotient. The power integrands
//! are products, differentiated by the product rule.

use super::forces::forces;
use super::model::Vehicle;
use super::rhs::{DIM, Vector, VehicleInputs, ix, speed_index};
use crate::model::dynamics::branches;

impl Vehicle {
    /// df along the state direction `dx` and the input direction `du` at the present.
    pub(super) fn exact_tangent(&self, dx: &[f64], du: &VehicleInputs) -> Vector {
        let seg = self.segment();
        let (t, y) = (self.t, &self.y);
        let ev = seg.evaluate(t, y);
        let (gear, frame) = (seg.gear, seg.frame);
        let (kv, dv) = (frame.params.kv, frame.params.dv);
        // A friction coefficient a ramp holds at zero does not move.
        let df0: [f64; 4] =
            std::array::from_fn(|j| if ev.inputs.f0[j] > 0.0 { du.f0[j] } else { 0.0 });
        let mut out = [0.0; DIM];
        let mut d_branch = [0.0; 4];
        let mut d_motor_power = 0.0;
        let mut d_shaft = 0.0;
        for (g, p) in seg.drives.iter().enumerate() {
            let o = ix::GROUP * g;
            let b = &ev.branches[g];
            let db = branches(
                p,
                [
                    dx[o + ix::Q2],
                    dx[o + ix::Q3],
                    dx[o + ix::W1],
                    dx[o + ix::W2],
                    dx[o + ix::W3],
                ],
            );
            let dm = -p.motor_b * dx[o + ix::W1] + du.tau_ext[g];
            out[o + ix::PHI1] = dx[o + ix::W1];
            out[o + ix::W1] = (dm - db.m12 - db.m13) / p.j1;
            out[o + ix::Q2] = db.de2;
            out[o + ix::Q3] = db.de3;
            out[o + ix::DELTA] = db.ddelta;
            d_branch[2 * g] = db.m12;
            d_branch[2 * g + 1] = db.m13;
            d_motor_power += dm * y[o + ix::W1] + ev.m_motor[g] * dx[o + ix::W1];
            d_shaft += 2.0 * (p.b12 * b.de2 * db.de2 + p.b13 * b.de3 * db.de3);
        }
        // Rails, compressions and loads.
        let s = &ev.support;
        let mut dd = [0.0; 4];
        let mut dd_rate = [0.0; 4];
        let mut d_rail_rate = [0.0; 4];
        let mut dp = [0.0; 4];
        for j in 0..4 {
            let (_, sigma) = seg.track.line(seg.axle[j / 2], super::RAILS[j]);
            let row = &frame.rows[j];
            let dot = |v: &[f64]| row[0] * v[0] + row[1] * v[1] + row[2] * v[2];
            d_rail_rate[j] = du.zr_rate[j] + sigma * dx[ix::V];
            dd[j] = du.zr[j] + sigma * dx[ix::X] - dot(&dx[ix::Q..ix::Q + 3]);
            dd_rate[j] = d_rail_rate[j] - dot(&dx[ix::DQ..ix::DQ + 3]);
            if seg.mode.wheels[j].on && kv * s.d[j] + dv * s.d_rate[j] > 0.0 {
                dp[j] = kv * dd[j] + dv * dd_rate[j];
            }
        }
        // Forces: linear in (branch, loads) at fixed f0, affine in f0.
        let linear = forces(gear, &seg.mode, &d_branch, &dp, &ev.inputs.f0);
        let f0_moved: [f64; 4] = std::array::from_fn(|j| ev.inputs.f0[j] + df0[j]);
        let zero = [0.0; 4];
        let with = forces(gear, &seg.mode, &zero, &s.loads, &f0_moved);
        let without = forces(gear, &seg.mode, &zero, &s.loads, &ev.inputs.f0);
        let f = &ev.forces;
        let d_f: [f64; 4] = std::array::from_fn(|j| linear.f[j] + (with.f[j] - without.f[j]));
        let mut d_rolling: [f64; 4] =
            std::array::from_fn(|j| linear.rolling[j] + (with.rolling[j] - without.rolling[j]));
        let d_w_dot: [f64; 4] =
            std::array::from_fn(|j| linear.w_dot[j] + (with.w_dot[j] - without.w_dot[j]));
        let d_v_dot = linear.v_dot + (with.v_dot - without.v_dot);
        if let (Some(share), Some(lin), Some(w), Some(wo)) =
            (f.rest, linear.rest, with.rest, without.rest)
        {
            // R_j = (N / Dk) k P_j for the sticking wheels: the quotient rule.
            let dn = lin.demand + (w.demand - wo.demand);
            let ddk = lin.capacity;
            let (ratio, d_ratio) = if share.capacity != 0.0 {
                let c = share.capacity;
                (share.demand / c, (dn * c - share.demand * ddk) / (c * c))
            } else {
                (0.0, 0.0)
            };
            for j in (0..4).filter(|&j| seg.mode.wheels[j].sticking()) {
                d_rolling[j] = d_ratio * gear.k * s.loads[j] + ratio * gear.k * dp[j];
            }
        }
        let d_total: f64 = if f.rest.is_some() {
            0.0
        } else {
            d_f.iter().sum()
        };
        for g in 0..2 {
            let o = ix::GROUP * g;
            out[o + ix::W2] = d_w_dot[2 * g];
            out[o + ix::W3] = d_w_dot[2 * g + 1];
        }
        out[ix::X] = dx[ix::V];
        out[ix::V] = d_v_dot;
        out[ix::Q..ix::Q + 3].copy_from_slice(&dx[ix::DQ..ix::DQ + 3]);
        out[ix::DQ..ix::DQ + 3].copy_from_slice(&frame.acceleration_change(&dp, d_total));
        out[ix::E_MOTOR] = d_motor_power;
        out[ix::E_SHAFT] = d_shaft;
        out[ix::E_ROLL] = (0..4)
            .map(|j| d_rolling[j] * y[speed_index(j)] + f.rolling[j] * dx[speed_index(j)])
            .sum();
        let (mut track, mut rail) = (0.0, 0.0);
        for (j, w) in seg.mode.wheels.iter().enumerate() {
            if w.on && w.c != 0 {
                let d_v0 = dx[ix::V] - gear.radius[j] * dx[speed_index(j)];
                out[ix::W_SLIP + j] = -(d_f[j] * ev.v0[j] + f.f[j] * d_v0);
            }
            if w.on {
                track += dp[j] * s.d_rate[j] + s.loads[j] * dd_rate[j]
                    - kv * (dd[j] * s.d_rate[j] + s.d[j] * dd_rate[j]);
                rail += dp[j] * ev.rails[j].rate + s.loads[j] * d_rail_rate[j];
            }
        }
        out[ix::E_TRACK] = track;
        out[ix::W_RAIL] = rail;
        out[ix::W_TRANSFER] =
            frame.params.h * (d_total * y[ix::DQ + 1] + f.total() * dx[ix::DQ + 1]);
        out
    }
}

#[cfg(test)]
mod tests {
    use crate::vehicle::Vehicle;
    use crate::vehicle::cases::visited;
    use crate::vehicle::probe::{Direction, directions};
    use crate::vehicle::rhs::DIM;

    /// Step of the central differences, in units of each direction's scale. Within a mode
    /// the derivatives are at most quadratic along a direction, so central differences are
    /// exact up to rounding for any step that stays in the mode.
    const STEP: f64 = 1e-6;

    /// A load of `v` in contact at the corner of its clamp max(kv d + dv d', 0): within 1 N
    /// of it, where a step of the differences crosses it (warp_beyond's A3 at its start, at
    /// zero load), and the derivative is the one-sided one of the branch in use.
    fn at_a_corner(v: &Vehicle) -> bool {
        let (s, p) = (v.now().support, v.fixed.frame.params);
        (0..4).any(|j| v.mode.wheels[j].on && (p.kv * s.d[j] + p.dv * s.d_rate[j]).abs() < 1.0)
    }

    /// The differences along every direction at one visited state: central ones, or at a
    /// corner of a clamp the one-sided ones forward and backward, each extrapolated from the
    /// steps h and h/2 (exact for the derivatives, at most quadratic along a direction).
    fn differences(v: &Vehicle, dirs: &[Direction]) -> Vec<[[f64; DIM]; 2]> {
        let at = v.exchange_derivatives();
        let corner = at_a_corner(v);
        dirs.iter()
            .map(|d| {
                let (plus, minus) = (d.rates(v, STEP), d.rates(v, -STEP));
                if !corner {
                    let central = std::array::from_fn(|k| (plus[k] - minus[k]) / (2.0 * STEP));
                    return [central; 2];
                }
                let (half_plus, half_minus) = (d.rates(v, STEP / 2.0), d.rates(v, -STEP / 2.0));
                [
                    std::array::from_fn(|k| (4.0 * half_plus[k] - 3.0 * at[k] - plus[k]) / STEP),
                    std::array::from_fn(|k| (3.0 * at[k] - 4.0 * half_minus[k] + minus[k]) / STEP),
                ]
            })
            .collect()
    }

    /// In every mode the seven cases visit (each wheel's contact, slip and rotation, the
    /// vehicle's direction, the axles' track intervals), at every visited state (the start,
    /// right after every decision, every 10 ms): the exact directional derivative along
    /// every unit vector of the states and inputs equals central differences of the
    /// derivatives to 1e-6 of the largest such change of the same derivative at that state,
    /// or, where all are nearly zero there (the track damping's dv d'^2 at d' = 0), of 1e-6
    /// of its largest change in any visited state (measured: 1.8e-8 at most, over 52 modes).
    #[test]
    fn the_directional_derivative_is_exact_in_every_visited_mode() {
        let dirs = directions();
        let row_scale = |columns: &[[[f64; DIM]; 2]], k: usize| {
            columns.iter().fold(0.0f64, |m, c| m.max(c[0][k].abs()))
        };
        let mut anywhere = [0.0f64; DIM];
        for (_, v) in visited() {
            let columns = differences(v, &dirs);
            for (k, a) in anywhere.iter_mut().enumerate() {
                *a = a.max(row_scale(&columns, k));
            }
        }
        let mut modes = Vec::new();
        let mut worst = (0.0, "", "", 0.0);
        for (case, v) in visited() {
            if !modes.contains(&(v.mode, v.axle)) {
                modes.push((v.mode, v.axle));
            }
            let columns = differences(v, &dirs);
            for k in 0..DIM {
                let scale = row_scale(&columns, k).max(1e-6 * anywhere[k]);
                for (d, central) in dirs.iter().zip(&columns) {
                    let (dx, du) = d.vectors(v);
                    let exact = v.exchange_tangent(&dx, &du)[k];
                    let err = central
                        .iter()
                        .map(|c| (exact - c[k]).abs() / scale)
                        .fold(f64::INFINITY, f64::min);
                    if err > worst.0 {
                        worst = (err, *case, d.name, v.t);
                    }
                    assert!(
                        err <= 1e-6,
                        "{case} at t = {}: d der[{k}] / d {}: exact {exact}, differences {:?}",
                        v.t,
                        d.name,
                        central.map(|c| c[k])
                    );
                }
            }
        }
        eprintln!("{} modes, worst {worst:?}", modes.len());
        let wheels = || modes.iter().flat_map(|(m, _)| m.wheels);
        assert!(wheels().any(|w| !w.on), "a wheel lifted");
        assert!(wheels().any(|w| w.on && w.c == 1), "a wheel skids");
        assert!(wheels().any(|w| w.on && w.c == -1), "a wheel spins");
        assert!(modes.iter().any(|(m, _)| m.veh == 0), "the vehicle at rest");
        assert!(modes.iter().any(|(_, a)| a[0] > 0), "an axle on the dip");
    }
}
