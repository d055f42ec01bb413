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
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_norm_is_the_rms_over_the_controlled_components() {
        let tol = Tolerance {
            rtol: 0.5,
            atol: [1.0, 1.0, 1.0],
            controlled: [true, true, false],
        };
        // sc = 1 + 0.5 * max(|y0|, |y1|) = [2, 3, 1]; the third component is left out.
        let (y0, y1) = ([2.0, -4.0, 0.0], [-1.0, 2.0, 0.0]);
        let e = tol.norm(&[2.0, 6.0, 1e300], &y0, &y1);
        // sqrt(((2/2)² + (6/3)²) / 2) = sqrt(5/2)
        assert_eq!(e, (2.5f64).sqrt());
    }

    #[test]
    fn no_controlled_component_gives_a_zero_norm() {
        let tol = Tolerance {
            rtol: 1e-6,
            atol: [1e-9; 2],
            controlled: [false; 2],
        };
        assert_eq!(tol.norm1(&[1.0, 1.0], &[0.0, 0.0]), 0.0);
    }
}
