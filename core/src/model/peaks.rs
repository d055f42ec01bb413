//! Running peaks of |M12| and |M13| over the internal solution (docs/model.md §5).
//!
//! Both moments are linear in the state, so on a dense-output segment each is the quartic
//! M(θ) = p0 + θ(p1 + (1-θ)(p2 + θ(p3 + (1-θ) p4))) of the segment's coefficients. Its interior
//! extrema are the roots of the cubic M'(θ); we locate them once per step (only when the
//! segment could exceed the peak so far) and serve the running peak at any communication
//! point inside the segment from them, so peaks between communication points are not missed
//! and a peak reported at time t never includes the solution after t.

use serde::{Deserialize, Serialize};

/// A quartic in θ on [0, 1], in monomial form c0 + c1 θ + ... + c4 θ⁴.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Quartic([f64; 5]);

impl Quartic {
    pub fn is_finite(&self) -> bool {
        self.0.iter().all(|c| c.is_finite())
    }

    /// From the dense-output coefficients p (see [`crate::solver::Dense::functional`]):
    /// θ(1-θ) = θ - θ², θ²(1-θ) = θ² - θ³, θ²(1-θ)² = θ² - 2θ³ + θ⁴.
    pub fn from_dense(p: [f64; 5]) -> Quartic {
        Quartic([
            p[0],
            p[1] + p[2],
            -p[2] + p[3] + p[4],
            -p[3] - 2.0 * p[4],
            p[4],
        ])
    }

    /// The quartic through the values `m` at θ = 0, 1/4, 1/2, 3/4, 1: a signal that is affine
    /// in the state and in time on a segment (a wheel load with its rail's ramp and profile)
    /// is such a quartic, though not a [`crate::solver::Dense::functional`] of the state.
    /// Newton's divided differences on the equidistant nodes, expanded to monomials.
    pub fn through(m: [f64; 5]) -> Quartic {
        let step = 0.25;
        let mut d = m;
        for k in 1..5 {
            for i in (k..5).rev() {
                d[i] = (d[i] - d[i - 1]) / (k as f64 * step);
            }
        }
        // p(θ) = d0 + (θ - x0)(d1 + (θ - x1)(d2 + (θ - x2)(d3 + (θ - x3) d4))), x_i = i/4:
        // Horner from the inside, each factor (θ - x_i) multiplying the monomial vector.
        let mut c = [d[4], 0.0, 0.0, 0.0, 0.0];
        for i in (0..4).rev() {
            let x = i as f64 * step;
            let mut next = [0.0; 5];
            for k in 0..4 {
                next[k + 1] += c[k];
                next[k] -= x * c[k];
            }
            next[0] += d[i];
            c = next;
        }
        Quartic(c)
    }

    pub fn at(&self, t: f64) -> f64 {
        let c = &self.0;
        c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * c[4])))
    }

    fn slope(&self, t: f64) -> f64 {
        let c = &self.0;
        c[1] + t * (2.0 * c[2] + t * (3.0 * c[3] + t * 4.0 * c[4]))
    }

    fn curvature(&self, t: f64) -> f64 {
        let c = &self.0;
        2.0 * c[2] + t * (6.0 * c[3] + t * 12.0 * c[4])
    }

    /// An upper bound of |M| on [0, 1] (sum of the absolute monomial coefficients).
    pub fn bound(&self) -> f64 {
        self.0.iter().map(|c| c.abs()).sum()
    }

    /// The interior extrema (roots of M' in (0, 1)), ascending; at most three.
    pub fn extrema(&self) -> Extrema {
        // M' is monotone between the roots of M'' (a quadratic); bisect each monotone piece
        // on which M' changes sign.
        let c = &self.0;
        let (qa, qb, qc) = (12.0 * c[4], 6.0 * c[3], 2.0 * c[2]);
        let mut cuts = [0.0, 1.0, 1.0, 1.0];
        let mut n = 1;
        let mut add = |x: f64| {
            if x > 0.0 && x < 1.0 {
                cuts[n] = x;
                n += 1;
            }
        };
        if qa != 0.0 {
            let disc = qb * qb - 4.0 * qa * qc;
            if disc >= 0.0 {
                let s = disc.sqrt();
                let (x1, x2) = ((-qb - s) / (2.0 * qa), (-qb + s) / (2.0 * qa));
                add(x1.min(x2));
                add(x1.max(x2));
            }
        } else if qb != 0.0 {
            add(-qc / qb);
        }
        cuts[n] = 1.0;
        let mut out = Extrema {
            theta: [0.0; 3],
            value: [0.0; 3],
            n: 0,
        };
        for k in 0..n {
            let (mut lo, mut hi) = (cuts[k], cuts[k + 1]);
            let (s_lo, s_hi) = (self.slope(lo), self.slope(hi));
            if s_lo == 0.0 || s_hi == 0.0 || (s_lo > 0.0) == (s_hi > 0.0) {
                continue;
            }
            // Newton on M', kept inside the bracket by bisection when it would leave it.
            let mut t = 0.5 * (lo + hi);
            for _ in 0..100 {
                let st = self.slope(t);
                if (st > 0.0) == (s_lo > 0.0) {
                    lo = t;
                } else {
                    hi = t;
                }
                let newton = t - st / self.curvature(t);
                let next = if newton > lo && newton < hi {
                    newton
                } else {
                    0.5 * (lo + hi)
                };
                if (next - t).abs() <= 1e-15 || hi - lo <= 1e-15 {
                    t = next;
                    break;
                }
                t = next;
            }
            out.theta[out.n] = t;
            out.value[out.n] = self.at(t).abs();
            out.n += 1;
        }
        out
    }
}

/// Interior extrema of |M| on a segment: positions θ and values |M(θ)|.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Extrema {
    pub theta: [f64; 3],
    pub value: [f64; 3],
    pub n: usize,
}

impl Extrema {
    pub const NONE: Extrema = Extrema {
        theta: [0.0; 3],
        value: [0.0; 3],
        n: 0,
    };

    /// What [`Quartic::extrema`] can produce: at most three, each finite and inside the
    /// segment. A saved state is checked with it (`Drive::validate`): `n` indexes the arrays.
    pub fn is_valid(&self) -> bool {
        self.n <= self.theta.len()
            && (0..self.n)
                .all(|k| (0.0..=1.0).contains(&self.theta[k]) && self.value[k].is_finite())
    }

    /// The largest |M| among the extrema at or before θ.
    pub fn max_until(&self, theta: f64) -> f64 {
        self.until(theta).fold(0.0, f64::max)
    }

    /// The smallest |M| among the extrema at or before θ (infinite without one): the
    /// running minimum of a signal that stays positive, as a load in contact.
    pub fn min_until(&self, theta: f64) -> f64 {
        self.until(theta).fold(f64::INFINITY, f64::min)
    }

    fn until(&self, theta: f64) -> impl Iterator<Item = f64> + '_ {
        (0..self.n)
            .filter(move |&k| self.theta[k] <= theta)
            .map(|k| self.value[k])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_interior_maximum_of_a_quartic() {
        // M(θ) = -(θ - 0.3)² (θ + 1)... use a simple one: 1 - (θ-0.3)², max at 0.3.
        let q = Quartic([1.0 - 0.09, 0.6, -1.0, 0.0, 0.0]);
        let ex = q.extrema();
        assert_eq!(ex.n, 1);
        assert!((ex.theta[0] - 0.3).abs() < 1e-12);
        assert!((ex.value[0] - 1.0).abs() < 1e-12);
        assert_eq!(ex.max_until(0.2), 0.0);
        assert!((ex.max_until(0.5) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn only_what_extrema_can_produce_is_valid() {
        let q = Quartic([1.0 - 0.09, 0.6, -1.0, 0.0, 0.0]);
        assert!(q.extrema().is_valid() && q.is_finite());
        let n = Extrema {
            n: 4,
            ..Extrema::NONE
        };
        let outside = Extrema {
            n: 1,
            theta: [1.5, 0.0, 0.0],
            value: [1.0; 3],
        };
        let nan = Extrema {
            n: 1,
            value: [f64::NAN; 3],
            ..Extrema::NONE
        };
        assert!(!n.is_valid() && !outside.is_valid() && !nan.is_valid());
        assert!(!Quartic([f64::INFINITY, 0.0, 0.0, 0.0, 0.0]).is_finite());
    }

    #[test]
    fn the_quartic_through_five_values_is_the_sampled_one() {
        let q = Quartic([0.3, -1.2, 2.5, 0.7, -3.1]);
        let fit = Quartic::through(std::array::from_fn(|i| q.at(i as f64 / 4.0)));
        for (a, b) in fit.0.iter().zip(&q.0) {
            assert!((a - b).abs() < 1e-12, "{fit:?} against {q:?}");
        }
        // 1 - (θ - 0.3)² + 2: its minimum on the extrema is the interior maximum's value.
        let p = Quartic([3.0 - 0.09, 0.6, -1.0, 0.0, 0.0]).extrema();
        assert!((p.min_until(1.0) - 3.0).abs() < 1e-12);
        assert_eq!(p.min_until(0.1), f64::INFINITY);
    }

    #[test]
    fn dense_form_and_monomial_form_agree() {
        let p = [0.3, -1.2, 2.5, 0.7, -3.1];
        let q = Quartic::from_dense(p);
        for k in 0..=10 {
            let t = k as f64 / 10.0;
            let s = 1.0 - t;
            let dense = p[0] + t * (p[1] + s * (p[2] + t * (p[3] + s * p[4])));
            assert!((q.at(t) - dense).abs() < 1e-12);
        }
    }
}
