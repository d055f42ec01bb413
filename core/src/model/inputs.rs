//! The time-varying inputs: constant or linear within an advance.

use fmu_interface::ValueError;
use serde::{Deserialize, Serialize};

/// Values of the five inputs (or, in [`InputRamp::slope`], their time derivatives).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// External motor torque added to the characteristic, N m.
    pub tau_ext: f64,
    /// Static friction coefficient of the rail under wheel 2 / 3.
    pub f0_2: f64,
    pub f0_3: f64,
    /// Vertical wheel loads, N; 0 = wheel lifted off the rail.
    pub p2: f64,
    pub p3: f64,
}

impl Default for Inputs {
    /// The start values of the paper case.
    fn default() -> Self {
        Inputs {
            tau_ext: 0.0,
            f0_2: 0.25,
            f0_3: 0.25,
            p2: 412_000.0,
            p3: 412_000.0,
        }
    }
}

impl Inputs {
    pub const ZERO: Inputs = Inputs {
        tau_ext: 0.0,
        f0_2: 0.0,
        f0_3: 0.0,
        p2: 0.0,
        p3: 0.0,
    };

    /// Every input value under the rule its declaration gives ([`super::variables`]).
    pub fn validate(&self) -> Result<(), ValueError> {
        super::variables::RAILDRIVE.validate_inputs(self)
    }

    fn axpy(&self, s: f64, d: &Inputs) -> Inputs {
        Inputs {
            tau_ext: self.tau_ext + s * d.tau_ext,
            f0_2: self.f0_2 + s * d.f0_2,
            f0_3: self.f0_3 + s * d.f0_3,
            p2: self.p2 + s * d.p2,
            p3: self.p3 + s * d.p3,
        }
    }
}

/// The drive's inputs as a ramp from the start of an advance (value now, constant slope).
pub type InputRamp = crate::boundary::InputRamp<Inputs>;

impl InputRamp {
    pub fn constant(value: Inputs) -> InputRamp {
        InputRamp {
            value,
            slope: Inputs::ZERO,
        }
    }
}

/// The input function the integrator uses: a ramp anchored at time `t0`. Loads and friction
/// coefficients are clamped at zero where a falling ramp would carry them below it (a wheel
/// whose load ramps to zero is lifted, not pulled down).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct InputFunction {
    pub t0: f64,
    pub ramp: InputRamp,
}

impl InputFunction {
    pub fn at(&self, t: f64) -> Inputs {
        let mut u = self.ramp.value.axpy(t - self.t0, &self.ramp.slope);
        u.f0_2 = u.f0_2.max(0.0);
        u.f0_3 = u.f0_3.max(0.0);
        u.p2 = u.p2.max(0.0);
        u.p3 = u.p3.max(0.0);
        u
    }

    /// True when `ramp`, applied from time `t`, is the same function as this one, so the
    /// integration can go on without a restart.
    pub fn continues(&self, t: f64, ramp: &InputRamp) -> bool {
        ramp.slope == self.ramp.slope
            && ramp.value == self.ramp.value.axpy(t - self.t0, &self.ramp.slope)
    }
}
