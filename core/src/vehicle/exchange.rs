//! Model Exchange for [`Vehicle`]: the importer's solver integrates the 32-component state
//! vector, the vehicle evaluates it in its current modes, and at an event decides the new
//! modes with the co-simulation loop's own decision and projection
//! ([`Vehicle::decide_now`], `events::settle`). The event indicators are the switching
//! functions (docs/vehicle.md section 4), the ones co-simulation locates.

use super::decision::Fired;
use super::events::ModeChange;
use super::model::{Vehicle, tracked};
use super::rhs::{DIM, Vector, VehicleInputs};
use super::switching::{COUNT, switching};
use crate::boundary::{AdvanceError, DiscreteUpdate, InputRamp};
use crate::solver::Rhs as _;

/// Look-ahead along the derivative for a function at zero at an event (s), as the drive's.
const SIMULTANEOUS: f64 = 1e-9;
/// The directional derivative's step: this fraction of the nominal scales.
const TANGENT_STEP: f64 = 1e-6;
/// The inputs' nominal scales for that step: motor torques, friction coefficients, rail
/// heights.
const INPUT_SCALE: VehicleInputs = VehicleInputs {
    tau_ext: [1e4; 2],
    f0: [0.25; 4],
    zr: [1e-3; 4],
};

impl Vehicle {
    /// f(t, y) in the current modes with the inputs `ramp` (the present's by default).
    fn rates(&self, y: &Vector, ramp: InputRamp<VehicleInputs>) -> Vector {
        let seg = super::model::segment(&self.fixed, self.mode, self.axle, self.t_in, ramp);
        let mut f = [0.0; DIM];
        seg.eval(self.t, y, &mut f);
        f
    }

    pub(super) fn exchange_derivatives(&self) -> Vector {
        self.rates(&self.y, self.ramp)
    }

    pub(super) fn exchange_indicators(&self) -> [f64; COUNT] {
        let seg = self.segment();
        switching(&seg, &self.y, &seg.evaluate(self.t, &self.y))
    }

    /// The error scales of the internal solver where it controls a component; 1 for the
    /// angles, position and energy integrals it leaves out.
    pub(super) fn exchange_nominals(&self) -> Vector {
        std::array::from_fn(|i| {
            if self.tol.controlled[i] {
                self.tol.atol[i] / self.tol.rtol
            } else {
                1.0
            }
        })
    }

    /// The directional derivative of f along (dx, du) by a central difference with a step
    /// of [`TANGENT_STEP`] of the nominal scales. In one mode f is a polynomial of degree at
    /// most three in (y, u): the loads, forces and accelerations are linear, the power
    /// integrands bilinear, the slip power f0 P v0 cubic; so the central difference has no
    /// error of first or second order, its truncation error is of order TANGENT_STEP² of the
    /// slip power's third derivative, and its rounding about 1e-10 relative. A step across
    /// a load's clamp at zero (a wheel in contact within TANGENT_STEP of zero load) would
    /// not be the current mode's derivative; the decision lifts such a wheel off.
    pub(super) fn exchange_tangent(&self, dx: &[f64], du: &VehicleInputs) -> Vector {
        let n = self.exchange_nominals();
        let du_parts = du.tau_ext.iter().chain(&du.f0).chain(&du.zr);
        let scales = INPUT_SCALE;
        let u_scales = scales.tau_ext.iter().chain(&scales.f0).chain(&scales.zr);
        let size = dx
            .iter()
            .zip(&n)
            .map(|(d, s)| (d / s).abs())
            .chain(du_parts.zip(u_scales).map(|(d, s)| (d / s).abs()))
            .fold(0.0, f64::max);
        if size == 0.0 {
            return [0.0; DIM];
        }
        let h = TANGENT_STEP / size;
        let side = |s: f64| {
            let y: Vector = std::array::from_fn(|i| self.y[i] + s * h * dx[i]);
            let v = &self.ramp.value;
            let value = VehicleInputs {
                tau_ext: std::array::from_fn(|g| v.tau_ext[g] + s * h * du.tau_ext[g]),
                f0: std::array::from_fn(|j| v.f0[j] + s * h * du.f0[j]),
                zr: std::array::from_fn(|j| v.zr[j] + s * h * du.zr[j]),
            };
            self.rates(&y, InputRamp { value, ..self.ramp })
        };
        let (plus, minus) = (side(1.0), side(-1.0));
        std::array::from_fn(|i| (plus[i] - minus[i]) / (2.0 * h))
    }

    /// Folds the present's signals into the running peaks (an accepted step).
    pub(super) fn exchange_fold_peaks(&mut self) {
        self.peaks.restart(tracked(&self.now()));
    }

    /// The first switching slot negative at the present or [`SIMULTANEOUS`] after it along
    /// the current derivative (an importer's root finder stops a rounding error before or
    /// after a crossing).
    fn firing(&self) -> Option<usize> {
        let now = self.exchange_indicators();
        if let Some(k) = now.iter().position(|&h| h < 0.0) {
            return Some(k);
        }
        let f = self.exchange_derivatives();
        let y: Vector = std::array::from_fn(|i| self.y[i] + SIMULTANEOUS * f[i]);
        let t = self.t + SIMULTANEOUS;
        let seg = self.segment();
        switching(&seg, &y, &seg.evaluate(t, &y))
            .iter()
            .position(|&h| h < 0.0)
    }

    /// Decides the modes at an event with co-simulation's decision: the fired slot, then
    /// every function still negative at the instant in turn (so no further update is asked
    /// for at the same instant).
    pub(super) fn exchange_update(
        &mut self,
        on_event: &mut dyn FnMut(&ModeChange),
    ) -> Result<DiscreteUpdate, AdvanceError> {
        let Some(slot) = self.firing() else {
            return Ok(DiscreteUpdate {
                states_changed: false,
                again: false,
            });
        };
        let before = self.y;
        self.exchange_fold_peaks();
        let fired = Fired::of_slot(&self.mode, slot);
        self.decide_now(Some(fired), on_event)?;
        Ok(DiscreteUpdate {
            states_changed: self.y != before,
            again: false,
        })
    }
}
