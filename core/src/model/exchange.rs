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
use super::dynamics::{
    DIM, EVENT_INDICATORS, Eval, Mode, Vector, evaluate, switches_of, switching,
};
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
    /// moving along the current derivative, and the evaluation there: the trend the decision
    /// takes a fired element's direction from (at the start the present's forces are all 0).
    fn firing(&self) -> ([bool; 4], Eval) {
        let f = self.exchange_derivatives();
        let y: Vector = std::array::from_fn(|i| self.y[i] + SIMULTANEOUS * f[i]);
        let t = self.t + SIMULTANEOUS;
        let ahead = evaluate(&self.params, &self.sys, &y, &self.inputs.at(t));
        let h = switching(&self.sys, &ahead);
        let fired = std::array::from_fn(|e| switches_of(e).iter().any(|&j| h[j] < 0.0));
        (fired, ahead)
    }

    pub(super) fn exchange_update(
        &mut self,
        on_event: &mut dyn FnMut(&ModeEvent),
    ) -> Result<DiscreteUpdate, AdvanceError> {
        let (fired, trend) = self.firing();
        if !fired.contains(&true) {
            return Ok(DiscreteUpdate {
                states_changed: false,
                again: false,
            });
        }
        let (before, old) = (self.y, self.sys.modes);
        self.exchange_fold_peaks();
        self.on_event_at_now(fired, &trend, on_event)?;
        let new = self.sys.modes;
        let (again, _) = self.firing();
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
    use crate::model::{EventKind, Wheel};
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

    /// A wheel lifted at the start (P2 = 0 from t = 0; the vehicle at rest on wheel 3 until
    /// it moves off at 3.7 ms): its friction and rolling limits are 0, so the branch moment
    /// M12 turns it forwards from the start, as the reference's (validation/reference) and
    /// co-simulation's (contact stick -> spin and rotation held -> forward 7e-13 s in).
    /// Model Exchange decides the same at t = 0, where every force is still 0, from the
    /// trend SIMULTANEOUS ahead (it decided "backward" from the sign of a zero force), and
    /// its RK4 steps to 2 ms (no event) give co-simulation's w2 within 1e-6.
    #[test]
    fn a_lifted_wheel_at_rest_turns_forward_from_the_start_in_co_simulation_and_model_exchange() {
        use crate::boundary::InputRamp;
        use crate::model::dynamics::{C2, C3, R2, R3};
        let lifted = Inputs {
            p2: 0.0,
            ..Inputs::default()
        };
        let new = || Drive::new(Params::default(), lifted, Settings::default(), 0.0, None);
        let t_end = 2e-3;
        let mut cs = new().unwrap();
        let ramp = InputRamp {
            value: lifted,
            slope: Inputs::ZERO,
        };
        cs.advance_to(t_end, &ramp, &mut |_| {}).unwrap();

        let mut me = new().unwrap();
        me.hand_over_integration();
        let mut changes = Vec::new();
        while me
            .update_discrete_states(&mut |e| changes.push(*e))
            .unwrap()
            .again
        {}
        let start: Vec<_> = changes
            .iter()
            .map(|e| (e.time, e.kind, e.wheel, e.old, e.new))
            .collect();
        assert_eq!(
            start,
            [
                (0.0, EventKind::Contact, Wheel::Left, 0, -1),
                (0.0, EventKind::Rotation, Wheel::Left, 0, 1)
            ]
        );
        let f = |d: &mut Drive, t: f64, y: &Vector| {
            d.set_time(t);
            d.set_continuous_states(y);
            let mut dx = [0.0; DIM];
            d.derivatives(&mut dx);
            dx
        };
        let h = 1e-5;
        let mut y = me.y;
        for k in 0..(t_end / h).round() as usize {
            let t = k as f64 * h;
            let along =
                |dy: &Vector, s: f64| -> Vector { std::array::from_fn(|i| y[i] + s * dy[i]) };
            let k1 = f(&mut me, t, &y);
            let k2 = f(&mut me, t + h / 2.0, &along(&k1, h / 2.0));
            let k3 = f(&mut me, t + h / 2.0, &along(&k2, h / 2.0));
            let k4 = f(&mut me, t + h, &along(&k3, h));
            y = std::array::from_fn(|i| {
                y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            });
            f(&mut me, t + h, &y);
            let mut z = [0.0; EVENT_INDICATORS];
            me.event_indicators(&mut z);
            assert!(z.iter().all(|&g| g >= 0.0), "t = {}: {z:?}", t + h);
        }
        for (how, d) in [("co-simulation", &cs), ("model exchange", &me)] {
            let m = d.sys.modes;
            assert_eq!(
                (m[C2], m[R2], m[C3], m[R3]),
                (Mode::Neg, Mode::Pos, Mode::Stuck, Mode::Stuck),
                "{how}: wheel 2 spins, turning forwards; wheel 3 holds the vehicle at rest"
            );
        }
        let (w_cs, w_me) = (cs.y[ix::W2], me.y[ix::W2]);
        assert!(w_cs > 1e-4, "wheel 2 turns: w2 = {w_cs} rad/s");
        assert!(
            (w_me - w_cs).abs() <= 1e-6 * w_cs,
            "w2: model exchange {w_me}, co-simulation {w_cs} rad/s"
        );
    }
}
