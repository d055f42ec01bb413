//! The rigid frame on four wheels (docs/vehicle.md sections 1, 3 and 5): its geometry, its
//! equations of motion and its static rest on the track.
//!
//! Wheels in the order A2, A3, B2, B3 at (x_j, y_j) = (+a, +b), (+a, -b), (-a, +b), (-a, -b)
//! from the centre of the wheel rectangle; frame coordinates q = (z, sx, sy) (heave, pitch
//! slope front up, roll slope left up); wheel j's tread is at u_j = X_j . q - e_j with
//! X_j = (1, x_j, y_j). With G = (1, cx, cy):
//!
//! ```text
//! (M G G^T + diag(0, Iy, Ix)) q'' = -M g G + sum_j P_j X_j + (0, h F_total, 0).
//! ```

use fmu_interface::{Num, Rule, ValueError};
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.80665;

/// Margins of the validity test of a set of wheels at rest (the rounding of a 3×3 solve): a
/// wheel in the set may carry down to -LOAD_MARGIN M g, a wheel outside it may reach
/// GAP_MARGIN into its rail.
const LOAD_MARGIN: f64 = 1e-9;
const GAP_MARGIN: f64 = 1e-12;

/// The frame's parameters (docs/vehicle.md section 7; the defaults are assumptions, the
/// paper gives none of them).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FrameParams {
    /// Mass of the frame with everything it carries, kg.
    pub m: f64,
    /// Moments of inertia about the centre of mass: pitch, roll, kg m².
    pub iy: f64,
    pub ix: f64,
    /// Half wheel base and half track gauge, m.
    pub a: f64,
    pub b: f64,
    /// Centre of mass from the rectangle's centre, and its height above rail level, m.
    pub cx: f64,
    pub cy: f64,
    pub h: f64,
    /// Stiffness (N/m) and damping (N s/m) of each wheel's contact.
    pub kv: f64,
    pub dv: f64,
    /// Mounting errors e_A2 .. e_B3 (positive: the wheel sits lower than nominal), m.
    pub e: [f64; 4],
}

impl Default for FrameParams {
    fn default() -> Self {
        FrameParams {
            m: 168_000.0,
            iy: 560_000.0,
            ix: 182_000.0,
            a: 2.0,
            b: 0.75,
            cx: 0.0,
            cy: 0.0,
            h: 1.5,
            kv: 1e8,
            dv: 5e5,
            e: [0.0; 4],
        }
    }
}

impl FrameParams {
    /// The rules of docs/vehicle.md section 7: every value finite; M, Iy, Ix, a, b, kv > 0;
    /// dv, h >= 0; |cx| < a, |cy| < b (the centre of mass inside the wheel rectangle, so that
    /// the frame can rest on the track).
    pub fn validate(&self) -> Result<(), ValueError> {
        for (name, value) in [
            ("M", self.m),
            ("Iy", self.iy),
            ("Ix", self.ix),
            ("a", self.a),
            ("b", self.b),
            ("kv", self.kv),
        ] {
            Rule::POSITIVE.check(name, value)?;
        }
        for (name, value) in [("dv", self.dv), ("h", self.h)] {
            Rule::NON_NEGATIVE.check(name, value)?;
        }
        for (name, value) in [("cx", self.cx), ("cy", self.cy)] {
            Rule::FINITE.check(name, value)?;
        }
        for (name, value) in super::WHEELS.iter().zip(self.e) {
            Rule::FINITE.check(format!("e_{name}"), value)?;
        }
        if self.cx.abs() >= self.a {
            return Err(ValueError {
                name: "cx".into(),
                value: self.cx,
                text: None,
                rule: "must satisfy |cx| < a (the centre of mass inside the wheel rectangle)"
                    .into(),
            });
        }
        if self.cy.abs() >= self.b {
            return Err(ValueError {
                name: "cy".into(),
                value: self.cy,
                text: None,
                rule: "must satisfy |cy| < b (the centre of mass inside the wheel rectangle)"
                    .into(),
            });
        }
        // Each of M, Iy, Ix positive makes the mass matrix regular (its determinant is
        // M Iy Ix), but in floating point their proportions can still leave it singular or
        // its inverse overflowing (Iy = 1e-312, say).
        if self.mass().is_none() {
            return Err(ValueError {
                name: "M".into(),
                value: self.m,
                text: None,
                rule: format!(
                    "out of all proportion to Iy = {}, Ix = {}, cx = {} and cy = {}: the frame's \
                     mass matrix M G G^T + diag(0, Iy, Ix) has no finite inverse",
                    Num(self.iy),
                    Num(self.ix),
                    Num(self.cx),
                    Num(self.cy)
                )
                .into(),
            });
        }
        Ok(())
    }

    /// The mass matrix M G G^T + diag(0, Iy, Ix) of the frame coordinates (z, sx, sy), with
    /// G = (1, cx, cy), and its inverse; `None` unless both are finite.
    fn mass(&self) -> Option<(Matrix3<f64>, Matrix3<f64>)> {
        let g = Vector3::new(1.0, self.cx, self.cy);
        let mass = self.m * g * g.transpose()
            + Matrix3::from_diagonal(&Vector3::new(0.0, self.iy, self.ix));
        let inverse = mass.try_inverse()?;
        let finite = |m: &Matrix3<f64>| m.iter().all(|x| x.is_finite());
        (finite(&mass) && finite(&inverse)).then_some((mass, inverse))
    }
}

/// The frame of one parameter set: wheel rows X_j, the mass matrix and its inverse.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    pub params: FrameParams,
    /// X_j = (1, x_j, y_j).
    pub rows: [[f64; 3]; 4],
    /// M G G^T + diag(0, Iy, Ix).
    pub mass: Matrix3<f64>,
    mass_inv: Matrix3<f64>,
}

/// The frame at static rest on the track.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rest {
    /// q = (z, sx, sy).
    pub q: [f64; 3],
    /// Which wheels touch their rails.
    pub contact: [bool; 4],
    /// P_j = kv (w_j - X_j . q) for the wheels in contact, 0 for the others, N.
    pub loads: [f64; 4],
}

/// A frame that no set of wheels carries with non-negative loads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CannotRest {
    /// The support heights w_j the rest was sought on, m.
    pub w: [f64; 4],
}

impl std::fmt::Display for CannotRest {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let [a2, a3, b2, b3] = self.w.map(Num);
        write!(
            f,
            "the frame cannot rest on the track: no set of wheels in contact carries it with \
             non-negative loads (rail height plus mounting error A2 {a2}, A3 {a3}, B2 {b2}, \
             B3 {b3} m)"
        )
    }
}

impl std::error::Error for CannotRest {}

impl Frame {
    /// The frame of `params`, which [`FrameParams::validate`] has accepted (the mass matrix
    /// is then positive definite, its determinant M Iy Ix, and its inverse finite).
    pub fn new(params: FrameParams) -> Frame {
        let p = &params;
        let rows = [
            [1.0, p.a, p.b],
            [1.0, p.a, -p.b],
            [1.0, -p.a, p.b],
            [1.0, -p.a, -p.b],
        ];
        let (mass, mass_inv) = p
            .mass()
            .expect("FrameParams::validate checks that the mass matrix has a finite inverse");
        Frame {
            params,
            rows,
            mass,
            mass_inv,
        }
    }

    /// Wheel j's tread height u_j = X_j . q - e_j.
    pub fn tread(&self, j: usize, q: &[f64; 3]) -> f64 {
        dot3(&self.rows[j], q) - self.params.e[j]
    }

    /// q'' from the four loads P_j and the total traction F_total (section 3).
    pub fn accelerations(&self, loads: &[f64; 4], f_total: f64) -> [f64; 3] {
        let p = &self.params;
        let weight = p.m * GRAVITY;
        let mut f = Vector3::new(-weight, -weight * p.cx + p.h * f_total, -weight * p.cy);
        for (row, load) in self.rows.iter().zip(loads) {
            f += *load * Vector3::from(*row);
        }
        (self.mass_inv * f).into()
    }

    /// The change of q'' with the loads' changes `d_loads` and the traction's `d_total`
    /// ([`Frame::accelerations`] is affine in both: its weight term drops out).
    pub fn acceleration_change(&self, d_loads: &[f64; 4], d_total: f64) -> [f64; 3] {
        let mut f = Vector3::new(0.0, self.params.h * d_total, 0.0);
        for (row, load) in self.rows.iter().zip(d_loads) {
            f += *load * Vector3::from(*row);
        }
        (self.mass_inv * f).into()
    }

    /// Kinetic energy of heave, pitch and roll, q'^T (M G G^T + diag(0, Iy, Ix)) q' / 2.
    pub fn kinetic(&self, dq: &[f64; 3]) -> f64 {
        let v = Vector3::from(*dq);
        0.5 * v.dot(&(self.mass * v))
    }

    /// Gravity's potential M g G . q, J (from q = 0).
    pub fn potential(&self, q: &[f64; 3]) -> f64 {
        let p = &self.params;
        p.m * GRAVITY * (q[0] + p.cx * q[1] + p.cy * q[2])
    }

    /// The equilibrium on the wheels `set` over support heights `w` (w_j = zeta_j + e_j):
    /// kv sum_{j in set} X_j X_j^T q = kv sum_{j in set} w_j X_j - M g G, and the loads
    /// kv (w_j - X_j . q) of all four wheels (negative: a gap). None for fewer than three
    /// wheels (the frame is then not held).
    fn equilibrium(&self, set: [bool; 4], w: &[f64; 4]) -> Option<([f64; 3], [f64; 4])> {
        let p = &self.params;
        let mut a = Matrix3::zeros();
        let mut rhs = -p.m * GRAVITY * Vector3::new(1.0, p.cx, p.cy);
        for j in (0..4).filter(|&j| set[j]) {
            let x = Vector3::from(self.rows[j]);
            a += p.kv * x * x.transpose();
            rhs += p.kv * w[j] * x;
        }
        let q: [f64; 3] = a.lu().solve(&rhs)?.into();
        Some((
            q,
            std::array::from_fn(|j| p.kv * (w[j] - dot3(&self.rows[j], &q))),
        ))
    }

    /// The static rest on support heights `w` (docs/vehicle.md section 5): all four wheels
    /// when their loads are all non-negative (that set is unique: its stiffness matrix is
    /// positive definite), else the sets of three whose loads are non-negative and whose
    /// fourth wheel stays clear of its rail. Two such sets (the frame balances on a diagonal
    /// pair, each set's third wheel at zero load) are decided by the contract's tie rule:
    /// the third wheel that touches is the one with the larger w_j, the front one on a tie.
    pub fn rest(&self, w: &[f64; 4]) -> Result<Rest, CannotRest> {
        let tol_load = LOAD_MARGIN * self.params.m * GRAVITY;
        let valid = |set: [bool; 4]| {
            let (q, loads) = self.equilibrium(set, w)?;
            (0..4)
                .all(|j| {
                    if set[j] {
                        loads[j] >= -tol_load
                    } else {
                        loads[j] / self.params.kv <= GAP_MARGIN
                    }
                })
                .then_some((set, q, loads))
        };
        let all = valid([true; 4]);
        let three = || {
            let mut best: Option<([bool; 4], [f64; 3], [f64; 4])> = None;
            for lifted in 0..4 {
                let Some(found) = valid(std::array::from_fn(|j| j != lifted)) else {
                    continue;
                };
                // The set's least loaded wheel is the one that touches at zero load.
                let touching = |(set, _, loads): &([bool; 4], [f64; 3], [f64; 4])| {
                    (0..4)
                        .filter(|&j| set[j])
                        .min_by(|&i, &k| loads[i].total_cmp(&loads[k]))
                        .expect("a set of three wheels")
                };
                let better = best.as_ref().is_none_or(|b| {
                    let (new, old) = (touching(&found), touching(b));
                    w[new] > w[old] || (w[new] == w[old] && new < old)
                });
                if better {
                    best = Some(found);
                }
            }
            best
        };
        let (set, q, loads) = all.or_else(three).ok_or(CannotRest { w: *w })?;
        Ok(Rest {
            q,
            contact: set,
            loads: std::array::from_fn(|j| if set[j] { loads[j] } else { 0.0 }),
        })
    }
}

fn dot3(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(e: [f64; 4], cx: f64, cy: f64) -> Frame {
        let p = FrameParams {
            e,
            cx,
            cy,
            ..FrameParams::default()
        };
        p.validate().unwrap();
        Frame::new(p)
    }

    fn weight() -> f64 {
        FrameParams::default().m * GRAVITY
    }

    fn close(a: f64, b: f64, rel: f64, what: &str) {
        assert!(
            (a - b).abs() <= rel * b.abs().max(1.0),
            "{what}: {a} against {b} (relative tolerance {rel})"
        );
    }

    /// Perfect track, centred load, no errors: P_j = M g / 4 on every wheel, and the heave
    /// is the static sag -M g / (4 kv).
    #[test]
    fn perfect_track_carries_a_quarter_of_the_weight_on_each_wheel() {
        let f = frame([0.0; 4], 0.0, 0.0);
        let rest = f.rest(&[0.0; 4]).unwrap();
        assert_eq!(rest.contact, [true; 4]);
        for load in rest.loads {
            close(load, weight() / 4.0, 1e-9, "load");
        }
        close(rest.q[0], -weight() / (4.0 * f.params.kv), 1e-9, "heave");
    }

    /// Below the lift-off warp the loads follow M g / 4 +- kv W / 4 with
    /// W = e_A2 - e_A3 - e_B2 + e_B3, whatever the other (rigid-body) parts of the errors.
    #[test]
    fn warp_below_lift_off_follows_the_warp_formula() {
        for e in [
            [0.005, 0.0, 0.0, 0.0],
            [0.003, -0.002, 0.004, 0.001],
            [-0.004, 0.006, 0.001, -0.003],
        ] {
            let f = frame(e, 0.0, 0.0);
            let rest = f.rest(&e).unwrap();
            let warp = e[0] - e[1] - e[2] + e[3];
            let kw = f.params.kv * warp / 4.0;
            assert!(warp.abs() < weight() / f.params.kv);
            assert_eq!(rest.contact, [true; 4]);
            let expect = [
                weight() / 4.0 + kw,
                weight() / 4.0 - kw,
                weight() / 4.0 - kw,
                weight() / 4.0 + kw,
            ];
            for ((load, expect), name) in rest.loads.iter().zip(expect).zip(super::super::WHEELS) {
                close(*load, expect, 1e-9, name);
            }
        }
    }

    /// Beyond the lift-off warp the frame rests on the lower diagonal pair with M g / 2 on
    /// each; of the other two the one with the larger support height touches at zero load
    /// (the front one on a tie) and the fourth is lifted.
    #[test]
    fn warp_beyond_lift_off_rests_on_the_lower_diagonal_pair() {
        // W > 0 (A2 low): A2 and B3 carry; A3 and B2 tie, the front A3 touches.
        let e = [0.03, 0.0, 0.0, 0.0];
        let rest = frame(e, 0.0, 0.0).rest(&e).unwrap();
        assert_eq!(rest.contact, [true, true, false, true]);
        close(rest.loads[0], weight() / 2.0, 1e-9, "A2");
        close(rest.loads[3], weight() / 2.0, 1e-9, "B3");
        assert!(
            rest.loads[1].abs() <= 1e-9 * weight(),
            "A3 {}",
            rest.loads[1]
        );
        // W < 0 (A3 low) with B3 the higher support of the free pair: B3 touches, not A2.
        let e = [0.0, 0.03, 0.0, 0.001];
        let rest = frame(e, 0.0, 0.0).rest(&e).unwrap();
        assert_eq!(rest.contact, [false, true, true, true]);
        close(rest.loads[1], weight() / 2.0, 1e-9, "A3");
        close(rest.loads[2], weight() / 2.0, 1e-9, "B2");
    }

    /// An off-centre load: the loads balance the weight and its moments about both axes.
    #[test]
    fn off_centre_load_balances_force_and_moments() {
        for (cx, cy) in [(0.4, 0.5), (-1.2, 0.1), (1.9, -0.7)] {
            let f = frame([0.0; 4], cx, cy);
            let rest = f.rest(&[0.0; 4]).unwrap();
            let sum = |k: usize| -> f64 { (0..4).map(|j| rest.loads[j] * f.rows[j][k]).sum() };
            close(sum(0), weight(), 1e-9, "sum P");
            close(sum(1), weight() * cx, 1e-9, "sum P x");
            close(sum(2), weight() * cy, 1e-9, "sum P y");
            assert!(rest.loads.iter().all(|&p| p >= -1e-9 * weight()));
            // The equilibrium is a rest of the equations of motion.
            let acc = f.accelerations(&rest.loads, 0.0);
            let scale = weight() / f.params.m;
            assert!(acc.iter().all(|a| a.abs() <= 1e-9 * scale), "{acc:?}");
        }
    }

    /// Traction lifts the front: with F_total > 0 the pitch acceleration is positive.
    #[test]
    fn traction_pitches_the_front_up() {
        let f = frame([0.0; 4], 0.0, 0.0);
        let rest = f.rest(&[0.0; 4]).unwrap();
        let acc = f.accelerations(&rest.loads, 1e4);
        close(acc[1], f.params.h * 1e4 / f.params.iy, 1e-9, "sx''");
    }

    /// The kinetic energy is the quadratic form of the mass matrix: pure heave gives
    /// M z'^2 / 2, pure pitch (Iy + M cx^2) sx'^2 / 2.
    #[test]
    fn kinetic_energy_is_the_mass_matrix_form() {
        let f = frame([0.0; 4], 0.3, 0.0);
        close(
            f.kinetic(&[2.0, 0.0, 0.0]),
            0.5 * f.params.m * 4.0,
            1e-12,
            "heave",
        );
        let iy = f.params.iy + f.params.m * 0.09;
        close(f.kinetic(&[0.0, 0.5, 0.0]), 0.5 * iy * 0.25, 1e-12, "pitch");
    }

    #[test]
    fn bad_frame_parameters_are_named() {
        let bad = |p: FrameParams| p.validate().unwrap_err();
        let d = FrameParams::default();
        assert_eq!(bad(FrameParams { kv: 0.0, ..d }).name, "kv");
        assert_eq!(bad(FrameParams { dv: -1.0, ..d }).name, "dv");
        assert_eq!(bad(FrameParams { m: f64::NAN, ..d }).name, "M");
        let e = bad(FrameParams { cx: 2.0, ..d });
        assert_eq!((e.name.as_ref(), e.value), ("cx", 2.0));
        assert!(e.rule.contains("|cx| < a"));
        assert_eq!(bad(FrameParams { cy: -0.75, ..d }).name, "cy");
        let e = bad(FrameParams {
            e: [0.0, 0.0, f64::INFINITY, 0.0],
            ..d
        });
        assert_eq!(e.name, "e_B2");
    }

    /// Each of M, Iy, Ix positive and the mass matrix still not invertible in floating point
    /// (found by fuzzing RailVehicle's FMU states: Iy = 2.5e-312, whose reciprocal
    /// overflows; Frame::new then panicked): refused, naming M and the proportion.
    #[test]
    fn a_mass_matrix_singular_in_floating_point_is_refused() {
        let d = FrameParams::default();
        for p in [
            FrameParams { iy: 2.5e-312, ..d },
            FrameParams {
                m: 1e-200,
                iy: 1e-200,
                ix: 1e-200,
                ..d
            },
        ] {
            let e = p.validate().unwrap_err();
            assert_eq!(e.name, "M", "{p:?}");
            assert!(e.rule.contains("mass matrix"), "{}", e.rule);
        }
        let extreme = FrameParams {
            m: 1e-3,
            iy: 1e6,
            ix: 1e-3,
            ..d
        };
        extreme.validate().unwrap();
        assert!(Frame::new(extreme).mass_inv.iter().all(|x| x.is_finite()));
    }
}
