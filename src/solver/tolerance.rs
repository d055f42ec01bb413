//! The error norm that decides acceptance and step size.

use super::rhs::Vector;
use super::serde_array;
use serde::{Deserialize, Serialize};

/// Error weights: the norm of an error estimate e between the states y0 and y1 is the RMS
/// over the controlled components,
/// ‖e‖ = sqrt(1/n Σ_i (e_i / sc_i)²),  sc_i = atol_i + rtol · max(|y0_i|, |y1_i|),
/// and a step is accepted when ‖e‖ <= 1. A component with `controlled[i] == false` is left
/// out of the norm (and of n): quadratures, say, whose accuracy follows from the controlled
/// states.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tolerance<const N: usize> {
    pub rtol: f64,
    #[serde(with = "serde_array")]
    pub atol: Vector<N>,
    #[serde(with = "serde_array")]
    pub controlled: [bool; N],
}

impl<const N: usize> Tolerance<N> {
    /// ‖err‖ with the scale taken from both ends of the step, y0 and y1.
    pub(super) fn norm(&self, err: &Vector<N>, y0: &Vector<N>, y1: &Vector<N>) -> f64 {
        let mut sum = 0.0;
        let mut n = 0usize;
        for i in 0..N {
            if self.controlled[i] {
                let sc = self.atol[i] + self.rtol * y0[i].abs().max(y1[i].abs());
                let q = err[i] / sc;
                sum += q * q;
                n += 1;
            }
        }
        (sum / n.max(1) as f64).sqrt()
    }

    /// ‖v‖ with the scale taken from the one state y.
    pub(super) fn norm1(&self, v: &Vector<N>, y: &Vector<N>) -> f64 {
        self.norm(v, y, y)
    }
}
