//! One step of the Dormand–Prince 5(4) pair, with FSAL, and the standard step-size
//! controller with Lund stabilisation (Hairer, Nørsett, Wanner, *Solving Ordinary
//! Differential Equations I*, §II.4 and §II.5, and Hairer's `dopri5` code).
//!
//! Everything is fixed-size plain data: a step allocates nothing, and the [`Controller`] is
//! part of a caller's saved state.

use super::dense::Dense;
use super::rhs::{Rhs, Vector};
use super::tableau::*;
use super::tolerance::Tolerance;
use serde::{Deserialize, Serialize};

/// The controller's memory between steps: plain data, part of the snapshot.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Controller {
    /// Step size to try next.
    pub h: f64,
    /// Error of the last accepted step (Lund stabilisation), at least 1e-4.
    pub err_old: f64,
    /// The last attempt was rejected: do not grow the step right after.
    pub rejected: bool,
}

/// Safety factor on the step the error estimate asks for.
const SAFETY: f64 = 0.9;
/// Weight of the previous error in the step-size choice (Lund stabilisation).
const BETA: f64 = 0.04;
/// Bounds on one change of step: 0.2 h <= h_new <= 10 h.
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 10.0;

/// Outcome of one attempt.
pub enum Attempt<const N: usize> {
    /// The step was accepted; `f1` is f(t1, y1) (first stage of the next step, FSAL).
    Accepted { dense: Dense<N>, f1: Vector<N> },
    /// Rejected; the controller already holds the smaller step to retry with.
    Rejected,
}

impl Controller {
    /// A controller that tries `h` first (see [`initial_step`]).
    pub fn new(h: f64) -> Controller {
        Controller {
            h,
            err_old: 1e-4,
            rejected: false,
        }
    }

    /// Attempts one step of size h = min(self.h, h_max) from (t, y) with f0 = f(t, y), and
    /// chooses the next step from the error e = ‖y1 - ŷ1‖ (5th- minus 4th-order solution, see
    /// [`Tolerance`]):
    ///
    /// - accepted (e <= 1): h_new = h · SAFETY · e^-(1/5 - 0.75 β) · e_old^β, within
    ///   [0.2 h, 10 h], no larger than h right after a rejection, and no smaller than the
    ///   step it replaces when h was cut to `h_max` (the cut says nothing about accuracy);
    /// - rejected (e > 1): h_new = h · max(0.2, SAFETY · e^-(1/5 - 0.75 β));
    /// - an error that is not finite (the right-hand side overflowed on the way) rejects
    ///   with h_new = 0.2 h.
    pub fn attempt<R: Rhs<N>, const N: usize>(
        &mut self,
        rhs: &R,
        tol: &Tolerance<N>,
        t: f64,
        y: &Vector<N>,
        f0: &Vector<N>,
        h_max: f64,
    ) -> Attempt<N> {
        let h = self.h.min(h_max);
        let capped = h < self.h;
        let mut k2 = [0.0; N];
        let mut k3 = [0.0; N];
        let mut k4 = [0.0; N];
        let mut k5 = [0.0; N];
        let mut k6 = [0.0; N];
        let mut k7 = [0.0; N];
        let mut ys = [0.0; N];
        let k1 = f0;
        for i in 0..N {
            ys[i] = y[i] + h * A21 * k1[i];
        }
        rhs.eval(t + C2 * h, &ys, &mut k2);
        for i in 0..N {
            ys[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
        }
        rhs.eval(t + C3 * h, &ys, &mut k3);
        for i in 0..N {
            ys[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
        }
        rhs.eval(t + C4 * h, &ys, &mut k4);
        for i in 0..N {
            ys[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
        }
        rhs.eval(t + C5 * h, &ys, &mut k5);
        for i in 0..N {
            ys[i] =
                y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
        }
        let t1 = t + h;
        rhs.eval(t1, &ys, &mut k6);
        let mut y1 = [0.0; N];
        for i in 0..N {
            y1[i] =
                y[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
        }
        rhs.eval(t1, &y1, &mut k7);
        let mut err = [0.0; N];
        for i in 0..N {
            err[i] =
                h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
        }
        let e = tol.norm(&err, y, &y1);
        if !e.is_finite() {
            self.h = h * FAC_MIN;
            self.rejected = true;
            return Attempt::Rejected;
        }
        let fac11 = e.powf(0.2 - 0.75 * BETA);
        if e <= 1.0 {
            // Accept: Lund-stabilised growth, no growth right after a rejection.
            let mut fac = fac11 / self.err_old.powf(BETA) / SAFETY;
            fac = fac.clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
            let mut h_new = h / fac;
            if self.rejected {
                h_new = h_new.min(h);
            }
            // A step shortened only to meet `h_max` says nothing against the longer one.
            self.h = if capped { h_new.max(self.h) } else { h_new };
            self.err_old = e.max(1e-4);
            self.rejected = false;
            let mut r = [[0.0; N]; 5];
            for i in 0..N {
                let ydiff = y1[i] - y[i];
                let bspl = h * k1[i] - ydiff;
                r[0][i] = y[i];
                r[1][i] = ydiff;
                r[2][i] = bspl;
                r[3][i] = ydiff - h * k7[i] - bspl;
                r[4][i] = h
                    * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
            }
            Attempt::Accepted {
                dense: Dense { t0: t, h, r },
                f1: k7,
            }
        } else {
            self.h = h / (1.0 / FAC_MIN).min(fac11 / SAFETY);
            self.rejected = true;
            Attempt::Rejected
        }
    }
}

/// Initial step size (Hairer's `hinit`): h such that an explicit Euler step changes the state
/// by about 1 % of its scale and the local error of order 5 is near the tolerance.
pub fn initial_step<R: Rhs<N>, const N: usize>(
    rhs: &R,
    tol: &Tolerance<N>,
    t: f64,
    y: &Vector<N>,
    f0: &Vector<N>,
    h_max: f64,
) -> f64 {
    let d0 = tol.norm1(y, y);
    let d1 = tol.norm1(f0, y);
    let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    h0 = h0.min(h_max);
    let mut y1 = [0.0; N];
    for i in 0..N {
        y1[i] = y[i] + h0 * f0[i];
    }
    let mut f1 = [0.0; N];
    rhs.eval(t + h0, &y1, &mut f1);
    let mut diff = [0.0; N];
    for i in 0..N {
        diff[i] = f1[i] - f0[i];
    }
    let d2 = tol.norm1(&diff, y) / h0;
    let dm = d1.max(d2);
    let h1 = if dm <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / dm).powf(0.2)
    };
    (100.0 * h0).min(h1).min(h_max)
}
