//! Model Exchange for [`Drive`] (docs/model.md, "Model Exchange"): the importer's solver
//! integrates the state vector, the drive evaluates it in its current modes, and at an event
//! decides the new modes with the co-simulation core's own decision
//! ([`Drive::on_event_at_now`]).
//!
//! The event indicators are the switching functions the co-simulation core locates the roots
//! of. An element fires at an event when its switching function is negative
//! [`SIMULTANEOUS`] after the present along the current derivative: an importer's root finder
//! stops a rounding error before or after the crossing, and both sides must decide the same
//! way. After a decision, another is asked for at the same instant (`again`) only for an
//! element the decision left inconsistent; one that it has just set sliding from zero is not
//! among them: its function is zero there and grows only with the trend that fired it, as the
//! co-simulation core takes it (docs/model.md §9).

use super::Drive;
use super::drive::SIMULTANEOUS;
use super::dynamics::{DIM, EVENT_INDICATORS, Mode, Vector, evaluate, switches_of, switching};
use super::tangent::tangent;
use super::{Inputs, ModeEvent};
use crate::boundary::{AdvanceError, DiscreteUpdate};

impl Drive {
    pub(super) fn exchange_set_time(&mut self, t: f64) {
        self.t = t;
        // The evaluation depends on time only through ramped inputs.
        if self.inputs.ramp.slope != Inputs::ZERO {
            self.reevaluate();
        }
    }

    pub(super) fn exchange_set_states(&mut self, x: &[f64]) {
        self.y.copy_from_slice(x);
        self.reevaluate();
    }

    fn reevaluate(&mut self) {
        self.now = evaluate(&self.params, &self.sys, &self.y, &self.inputs.at(self.t));
    }

    /// f(t, y) in the current modes, from the present evaluation.
    pub(super) fn exchange_derivatives(&self) -> Vector {
        let mut f = [0.0; DIM];
        self.now.rates(&self.y, &self.params, &self.sys, &mut f);
        f
    }

    /// The switching functions at the present.
    pub(super) fn exchange_indicators(&self) -> [f64; EVENT_INDICATORS] {
        switching(&self.sys, &self.now)
    }

    /// The error scales of the internal solver (docs/model.md §6) where it controls a
    /// component; 1 for the angles, position and energy integrals it leaves out.
    pub(super) fn exchange_nominals(&self) -> Vector {
        std::array::from_fn(|i| {
            if self.tol.controlled[i] {
                self.tol.atol[i] / self.tol.rtol
            } else {
                1.0
            }
        })
    }

    pub(super) fn exchange_tangent(&self, dx: &[f64], du: &Inputs) -> Vector {
        let mut dy = [0.0; DIM];
        dy.copy_from_slice(dx);
        let u = self.inputs.at(self.t);
        tangent(&self.params, &self.sys, &self.y, &u, &self.now, &dy, du)
    }

    /// Folds the present moments into the running maxima.
    pub(super) fn exchange_fold_peaks(&mut self) {
        self.peaks[0] = self.peaks[0].max(self.now.m12.abs());
        self.peaks[1] = self.peaks[1].max(self.now.m13.abs());
    }

    /// The elements whose switching function is negative [`SIMULTANEOUS`] after the present,
    /// moving along the current derivative.
    fn firing(&self) -> [bool; 4] {
        let f = self.exchange_derivatives();
        let y: Vector = std::array::from_fn(|i| self.y[i] + SIMULTANEOUS * f[i]);
        let t = self.t + SIMULTANEOUS;
        let h = switching(
            &self.sys,
            &evaluate(&self.params, &self.sys, &y, &self.inputs.at(t)),
        );
        std::array::from_fn(|e| switches_of(e).iter().any(|&j| h[j] < 0.0))
    }

    pub(super) fn exchange_update(
        &mut self,
        on_event: &mut dyn FnMut(&ModeEvent),
    ) -> Result<DiscreteUpdate, AdvanceError> {
        let fired = self.firing();
        if !fired.contains(&true) {
            return Ok(DiscreteUpdate {
                states_changed: false,
                again: false,
            });
        }
        let (before, old) = (self.y, self.sys.modes);
        self.exchange_fold_peaks();
        self.on_event_at_now(fired, on_event)?;
        let new = self.sys.modes;
        let again = self.firing();
        let started = |e: usize| (fired[e] || old[e] == Mode::Stuck) && new[e] != Mode::Stuck;
        Ok(DiscreteUpdate {
            states_changed: self.y != before,
            again: (0..4).any(|e| again[e] && !started(e)),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::boundary::Model as _;
    use crate::model::dynamics::ix;
    use crate::model::{Params, Settings};

    /// The paper drive at rest at t = 0, handed over to an importer, its shafts set to the
    /// twist `e` by the importer (a branch moment far above the rolling capacity: the wheels
    /// must start to turn).
    fn twisted(e: f64) -> Drive {
        let mut d = Drive::new(
            Params::default(),
            Inputs::default(),
            Settings::default(),
            0.0,
            None,
        )
        .unwrap();
        d.hand_over_integration();
        let mut x = d.y;
        x[ix::E2] = e;
        x[ix::E3] = e;
        d.set_continuous_states(&x);
        d
    }

    #[test]
    fn an_inconsistent_state_set_by_the_importer_is_decided_at_once() {
        let mut d = twisted(0.01);
        let mut z = [0.0; EVENT_INDICATORS];
        d.event_indicators(&mut z);
        assert!(
            z.iter().any(|&h| h < 0.0),
            "the rest condition is violated: {z:?}"
        );
        let mut events = 0;
        let u = d.update_discrete_states(&mut |_| events += 1).unwrap();
        assert!(events > 0 && !u.again, "{u:?} after {events} changes");
        d.event_indicators(&mut z);
        assert!(
            z.iter().all(|&h| h >= 0.0),
            "consistent after the decision: {z:?}"
        );
        let again = d.update_discrete_states(&mut |_| events += 1).unwrap();
        assert_eq!(
            again,
            DiscreteUpdate {
                states_changed: false,
                again: false
            }
        );
    }

    #[test]
    fn a_burst_of_decisions_at_one_instant_is_chattering() {
        let mut d = twisted(0.01);
        d.burst = crate::boundary::Burst {
            start: 0.0,
            events: crate::boundary::Burst::MAX,
        };
        let err = d.update_discrete_states(&mut |_| {}).unwrap_err();
        assert!(matches!(err, AdvanceError::Chattering { .. }), "{err}");
    }
}
