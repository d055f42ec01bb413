//! The continuous extension of an accepted step: a quartic in θ per component, 4th-order
//! accurate everywhere on the step and equal to the step's own 5th-order solution at θ = 1.

use super::rhs::Vector;
use super::serde_array;
use serde::{Deserialize, Serialize};

/// One accepted step [t0, t0 + h] with its continuous extension:
/// y(t0 + θh) = r0 + θ(r1 + (1-θ)(r2 + θ(r3 + (1-θ) r4))),  0 <= θ <= 1.
///
/// With r0 = y0, r1 = y1 - y0, r2 = h f0 - r1 and r3 = r1 - h f1 - r2 the cubic part is the
/// Hermite interpolant of (y0, f0, y1, f1); r4 = h Σ_j D_j k_j adds θ²(1-θ)² r4, which
/// vanishes with its slope at both ends and lifts the accuracy to 4th order.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Dense<const N: usize> {
    pub t0: f64,
    pub h: f64,
    #[serde(with = "serde_array::nested")]
    pub r: [Vector<N>; 5],
}

impl<const N: usize> Dense<N> {
    /// A degenerate segment that holds `y` at `t` (used before the first step).
    pub fn point(t: f64, y: &Vector<N>) -> Dense<N> {
        Dense {
            t0: t,
            h: 0.0,
            r: [*y, [0.0; N], [0.0; N], [0.0; N], [0.0; N]],
        }
    }

    pub fn t1(&self) -> f64 {
        self.t0 + self.h
    }

    /// θ = (t - t0) / h of time `t` in this segment, clamped to [0, 1] (0 on a point).
    pub fn theta(&self, t: f64) -> f64 {
        if self.h == 0.0 {
            0.0
        } else {
            ((t - self.t0) / self.h).clamp(0.0, 1.0)
        }
    }

    /// The state at θ.
    pub fn eval(&self, theta: f64, y: &mut Vector<N>) {
        let s = 1.0 - theta;
        let [r0, r1, r2, r3, r4] = &self.r;
        for i in 0..N {
            y[i] = r0[i] + theta * (r1[i] + s * (r2[i] + theta * (r3[i] + s * r4[i])));
        }
    }

    /// The five coefficients p_k = l·r_k of a linear functional l·y(θ), which then has the
    /// same form as a component: p0 + θ(p1 + (1-θ)(p2 + θ(p3 + (1-θ) p4))).
    pub fn functional(&self, l: &Vector<N>) -> [f64; 5] {
        let mut p = [0.0; 5];
        for (pk, rk) in p.iter_mut().zip(&self.r) {
            *pk = l.iter().zip(rk).map(|(a, b)| a * b).sum();
        }
        p
    }

    /// The time at θ (θ = 1: t1).
    pub fn time_at(&self, theta: f64) -> f64 {
        self.t0 + theta * self.h
    }

    /// The state at θ; at θ = 1 the step's own end state, not re-interpolated.
    pub fn state_at(&self, theta: f64) -> Vector<N> {
        if theta == 1.0 {
            return self.end();
        }
        let mut y = [0.0; N];
        self.eval(theta, &mut y);
        y
    }

    /// The state at the end of the segment, exactly as the step computed it (r0 + r1 = y1).
    pub fn end(&self) -> Vector<N> {
        std::array::from_fn(|i| self.r[0][i] + self.r[1][i])
    }
}
