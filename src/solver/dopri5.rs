//! The Dormand–Prince 5(4) embedded Runge–Kutta pair (Hairer, Nørsett, Wanner, *Solving
//! Ordinary Differential Equations I*, §II.5 and §II.6) with its 4th-order continuous
//! extension, FSAL, and the standard step-size controller with Lund stabilisation.
//!
//! Everything is fixed-size plain data: a step allocates nothing, and a [`Dense`] segment
//! can be stored, cloned and serialized.

use serde::{Deserialize, Serialize};

/// Length of the state vector the solver integrates (the drive model's state).
pub const DIM: usize = 14;

/// A state vector.
pub type Vector = [f64; DIM];

/// Right-hand side y' = f(t, y).
pub trait Rhs {
    fn eval(&self, t: f64, y: &Vector, dy: &mut Vector);
}

// Butcher tableau (nodes C, coefficients A, 5th-order weights B = last row of A).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error estimate: 5th-order minus embedded 4th-order weights.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Continuous extension (Shampine's dense output as given by Hairer).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// One accepted step [t0, t0 + h] with its continuous extension:
/// y(t0 + θh) = r0 + θ(r1 + (1-θ)(r2 + θ(r3 + (1-θ) r4))),  0 <= θ <= 1.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Dense {
    pub t0: f64,
    pub h: f64,
    pub r: [Vector; 5],
}

impl Dense {
    /// A degenerate segment that holds `y` at `t` (used before the first step).
    pub fn point(t: f64, y: &Vector) -> Dense {
        Dense {
            t0: t,
            h: 0.0,
            r: [*y, [0.0; DIM], [0.0; DIM], [0.0; DIM], [0.0; DIM]],
        }
    }

    pub fn t1(&self) -> f64 {
        self.t0 + self.h
    }

    /// θ of time `t` in this segment, clamped to [0, 1].
    pub fn theta(&self, t: f64) -> f64 {
        if self.h == 0.0 {
            0.0
        } else {
            ((t - self.t0) / self.h).clamp(0.0, 1.0)
        }
    }

    /// The state at θ.
    pub fn eval(&self, theta: f64, y: &mut Vector) {
        let s = 1.0 - theta;
        let [r0, r1, r2, r3, r4] = &self.r;
        for i in 0..DIM {
            y[i] = r0[i] + theta * (r1[i] + s * (r2[i] + theta * (r3[i] + s * r4[i])));
        }
    }

    /// The five coefficients of a linear functional l·y(θ), for scalar work on the segment.
    pub fn functional(&self, l: &Vector) -> [f64; 5] {
        let mut p = [0.0; 5];
        for (pk, rk) in p.iter_mut().zip(&self.r) {
            *pk = l.iter().zip(rk).map(|(a, b)| a * b).sum();
        }
        p
    }

    /// The state at the end of the segment, exactly as the step computed it.
    pub fn end(&self) -> Vector {
        let mut y = [0.0; DIM];
        for i in 0..DIM {
            y[i] = self.r[0][i] + self.r[1][i];
        }
        y
    }
}

/// Error weights: component i contributes err_i / (atol_i + rtol * max|y_i|); a zero
/// `atol_scale` entry leaves the component out of the error norm (quadratures whose accuracy
/// follows from the controlled states).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tolerance {
    pub rtol: f64,
    pub atol: Vector,
    pub controlled: [bool; DIM],
}

impl Tolerance {
    fn norm(&self, err: &Vector, y0: &Vector, y1: &Vector) -> f64 {
        let mut sum = 0.0;
        let mut n = 0usize;
        for i in 0..DIM {
            if self.controlled[i] {
                let sc = self.atol[i] + self.rtol * y0[i].abs().max(y1[i].abs());
                let q = err[i] / sc;
                sum += q * q;
                n += 1;
            }
        }
        (sum / n.max(1) as f64).sqrt()
    }

    fn norm1(&self, v: &Vector, y: &Vector) -> f64 {
        self.norm(v, y, y)
    }
}

/// The controller's memory between steps: plain data, part of the snapshot.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Controller {
    /// Step size to try next.
    pub h: f64,
    /// Error of the last accepted step (Lund stabilisation), at least 1e-4.
    pub err_old: f64,
    /// The last attempt was rejected: do not grow the step right after.
    pub rejected: bool,
}

const SAFETY: f64 = 0.9;
const BETA: f64 = 0.04;
const FAC_MIN: f64 = 0.2; // hnew >= 0.2 h
const FAC_MAX: f64 = 10.0; // hnew <= 10 h

/// Outcome of one attempt.
pub enum Attempt {
    /// The step was accepted; `f1` is f(t1, y1) (first stage of the next step, FSAL).
    Accepted { dense: Dense, f1: Vector },
    /// Rejected; the controller already holds the smaller step to retry with.
    Rejected,
}

impl Controller {
    pub fn new(h: f64) -> Controller {
        Controller {
            h,
            err_old: 1e-4,
            rejected: false,
        }
    }

    /// Attempts one step of size `min(self.h, h_max)` from (t, y) with f0 = f(t, y).
    pub fn attempt<R: Rhs>(
        &mut self,
        rhs: &R,
        tol: &Tolerance,
        t: f64,
        y: &Vector,
        f0: &Vector,
        h_max: f64,
    ) -> Attempt {
        let h = self.h.min(h_max);
        let capped = h < self.h;
        let mut k2 = [0.0; DIM];
        let mut k3 = [0.0; DIM];
        let mut k4 = [0.0; DIM];
        let mut k5 = [0.0; DIM];
        let mut k6 = [0.0; DIM];
        let mut k7 = [0.0; DIM];
        let mut ys = [0.0; DIM];
        let k1 = f0;
        for i in 0..DIM {
            ys[i] = y[i] + h * A21 * k1[i];
        }
        rhs.eval(t + C2 * h, &ys, &mut k2);
        for i in 0..DIM {
            ys[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
        }
        rhs.eval(t + C3 * h, &ys, &mut k3);
        for i in 0..DIM {
            ys[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
        }
        rhs.eval(t + C4 * h, &ys, &mut k4);
        for i in 0..DIM {
            ys[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
        }
        rhs.eval(t + C5 * h, &ys, &mut k5);
        for i in 0..DIM {
            ys[i] =
                y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
        }
        let t1 = t + h;
        rhs.eval(t1, &ys, &mut k6);
        let mut y1 = [0.0; DIM];
        for i in 0..DIM {
            y1[i] =
                y[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
        }
        rhs.eval(t1, &y1, &mut k7);
        let mut err = [0.0; DIM];
        for i in 0..DIM {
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
            let mut r = [[0.0; DIM]; 5];
            for i in 0..DIM {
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
pub fn initial_step<R: Rhs>(
    rhs: &R,
    tol: &Tolerance,
    t: f64,
    y: &Vector,
    f0: &Vector,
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
    let mut y1 = [0.0; DIM];
    for i in 0..DIM {
        y1[i] = y[i] + h0 * f0[i];
    }
    let mut f1 = [0.0; DIM];
    rhs.eval(t + h0, &y1, &mut f1);
    let mut diff = [0.0; DIM];
    for i in 0..DIM {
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
