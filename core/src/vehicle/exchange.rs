//! Model Exchange for [`Vehicle`]: the importer's solver integrates the 32-component state
//! vector, the vehicle evaluates it in its current modes, and at an event decides the new
//! modes with the co-simulation loop's own decision and projection
//! ([`Vehicle::decide_now`], `events::settle`). The event indicators are the switching
//! functions (docs/vehicle.md section 4), the ones co-simulation locates; the directional
//! derivative is exact (`tangent.rs`).

use super::decision::Fired;
use super::events::ModeChange;
use super::model::{Vehicle, tracked};
use super::rhs::{DIM, Vector, VehicleInputs};
use super::switching::{AXLES, COUNT, switching};
use crate::boundary::{AdvanceError, DiscreteUpdate, InputRamp};
use crate::solver::Rhs as _;

/// Look-ahead along the derivative for a function at zero at an event (s), as the drive's.
const SIMULTANEOUS: f64 = 1e-9;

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
        let mut h = switching(&seg, &self.y, &seg.evaluate(self.t, &self.y));
        // An axle's knot beyond the track's ends is at infinity (its function +inf): it is
        // never crossed, so the importer gets +1, as for an unused slot (the FMI glue
        // refuses an indicator that is not finite).
        for v in &mut h[AXLES..] {
            if *v == f64::INFINITY {
                *v = 1.0;
            }
        }
        h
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

    /// The directional derivative of f along (dx, du), exact (`tangent.rs`).
    pub(super) fn exchange_tangent(&self, dx: &[f64], du: &VehicleInputs) -> Vector {
        self.exact_tangent(dx, du)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::boundary::{Model as _, Settings};
    use crate::vehicle::VehicleParams;
    use crate::vehicle::rhs::ix;

    /// The vehicle of `p` advanced to `t` with the default inputs.
    fn at(p: VehicleParams, t: f64) -> Vehicle {
        let u = VehicleInputs::default();
        let mut v = Vehicle::new(p, u, Settings::default(), 0.0, None).unwrap();
        let ramp = InputRamp {
            value: u,
            slope: VehicleInputs::ZERO,
        };
        v.advance_to(t, &ramp, &mut |_| {}).unwrap();
        v
    }

    /// Under model exchange the importer sets the time, past the stop time too (solvers
    /// evaluate ahead of it): such a state is one some run reaches, so what
    /// fmi3GetFMUState gives restores (found by fuzzing RailVehicle's model exchange: the
    /// restore check refused it, as RailDrive's once did).
    #[test]
    fn a_state_with_the_importer_s_time_past_the_stop_time_restores() {
        let u = VehicleInputs::default();
        let settings = Settings::default();
        let mut v = Vehicle::new(VehicleParams::default(), u, settings, 0.0, Some(1e-302)).unwrap();
        v.hand_over_integration();
        v.set_time(0.5);
        v.validate().unwrap();
        let mut co_simulation =
            Vehicle::new(VehicleParams::default(), u, settings, 0.0, Some(1.0)).unwrap();
        co_simulation.t = 2.0;
        let e = co_simulation.validate().unwrap_err();
        assert_eq!(e.name, "stopTime", "{e}");
    }

    /// The largest component of |a - b| relative to the largest of |b| (1 at least).
    fn distance(a: &Vector, b: &Vector) -> f64 {
        let scale = b.iter().fold(1.0, |m: f64, x| m.max(x.abs()));
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
            / scale
    }

    /// The exact directional derivative against central differences (a step of 1e-6 of the
    /// nominal scales along a direction in every state and input: they agree to 1e-6,
    /// measured 1e-10), in the modes of the differential with a spinning wheel, a rolling
    /// vehicle, a lifted and a slipping wheel, and a vehicle at rest; along a pure speed
    /// direction der(x) = v gives exactly 1.
    #[test]
    fn the_directional_derivative_agrees_with_central_differences() {
        let mut warped = VehicleParams::default();
        warped.frame.e[0] = 0.03;
        let mut dip = VehicleParams::default();
        dip.drive.motor_a = 40e3;
        dip.track = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../validation/tracks/dip_left.csv"
        )
        .into();
        let mut differential = VehicleParams::default();
        differential.drive.mechanism = crate::model::Mechanism::Differential;
        differential.drive.motor_a = 40e3;
        differential.frame.cx = 0.4;
        differential.frame.cy = 0.5;
        let cases = [
            at(differential, 0.1),
            at(VehicleParams::default(), 1.0),
            at(warped, 0.5),
            at(VehicleParams::default(), 0.0),
            at(dip, 1.27),
        ];
        assert!(
            cases[0].mode.wheels[3].c != 0,
            "B3 spins on the differential"
        );
        assert!(!cases[2].mode.wheels[1].on, "A3 lifted");
        assert!(
            cases[4].mode.wheels.iter().any(|w| w.on && w.c != 0),
            "a wheel slips"
        );
        assert_eq!(cases[3].mode.veh, 0, "at rest");
        for v in &cases {
            let n = v.exchange_nominals();
            let dx: Vector = std::array::from_fn(|i| n[i] * ((i * 7 % 11) as f64 - 5.0) / 5.0);
            let du = VehicleInputs {
                tau_ext: [300.0, -200.0],
                f0: [0.01, -0.02, 0.015, 0.005],
                zr: [1e-5, -2e-5, 0.0, 3e-5],
            };
            let exact = v.exchange_tangent(&dx, &du);
            let h = 1e-6;
            let side = |s: f64| {
                let y: Vector = std::array::from_fn(|i| v.y[i] + s * h * dx[i]);
                let u = &v.ramp.value;
                let value = VehicleInputs {
                    tau_ext: std::array::from_fn(|g| u.tau_ext[g] + s * h * du.tau_ext[g]),
                    f0: std::array::from_fn(|j| u.f0[j] + s * h * du.f0[j]),
                    zr: std::array::from_fn(|j| u.zr[j] + s * h * du.zr[j]),
                };
                v.rates(&y, InputRamp { value, ..v.ramp })
            };
            let (plus, minus) = (side(1.0), side(-1.0));
            let central: Vector = std::array::from_fn(|i| (plus[i] - minus[i]) / (2.0 * h));
            let d = distance(&exact, &central);
            assert!(d <= 1e-6, "t = {}: {d:e}", v.t);
            let mut speed = [0.0; DIM];
            speed[ix::V] = 1.0;
            let along = v.exchange_tangent(&speed, &VehicleInputs::ZERO);
            assert!((along[ix::X] - 1.0).abs() <= 1e-9, "{}", along[ix::X]);
        }
    }

    /// Every event indicator is finite on the perfect track, whose one interval is
    /// unbounded on both sides (the axles' knots at infinity give +1).
    #[test]
    fn the_event_indicators_are_finite_on_an_unbounded_track() {
        let mut v = at(VehicleParams::default(), 0.0);
        v.hand_over_integration();
        let mut z = [0.0; COUNT];
        v.event_indicators(&mut z);
        assert!(z.iter().all(|h| h.is_finite() && *h >= 0.0), "{z:?}");
        assert_eq!(z[AXLES..], [1.0; 4]);
    }

    /// Shafts twisted by the importer far beyond the rolling capacity at rest: an event
    /// indicator is negative, one update decides the move-off, and every indicator is then
    /// non-negative; a second update changes nothing.
    #[test]
    fn an_inconsistent_state_set_by_the_importer_is_decided_at_once() {
        let mut v = at(VehicleParams::default(), 0.0);
        v.hand_over_integration();
        let mut x = v.y;
        for g in 0..2 {
            x[ix::GROUP * g + ix::Q2] = 0.01;
            x[ix::GROUP * g + ix::Q3] = 0.01;
        }
        v.set_continuous_states(&x);
        let mut z = [0.0; COUNT];
        v.event_indicators(&mut z);
        assert!(z.iter().any(|&h| h < 0.0), "{z:?}");
        let mut events = 0;
        let update = v.update_discrete_states(&mut |_| events += 1).unwrap();
        assert!(
            events > 0 && !update.again,
            "{update:?} after {events} changes"
        );
        assert_eq!(v.mode.veh, 1, "it moves off");
        v.event_indicators(&mut z);
        assert!(z.iter().all(|&h| h >= 0.0), "{z:?}");
        let again = v.update_discrete_states(&mut |_| events += 1).unwrap();
        assert_eq!(
            again,
            DiscreteUpdate {
                states_changed: false,
                again: false
            }
        );
        let mut dx = [0.0; DIM];
        v.derivatives(&mut dx);
        assert!(dx[ix::V] > 0.0, "the vehicle accelerates: {}", dx[ix::V]);
    }

    /// Decisions at ever closer instants (a Zeno sequence the mode logic might produce) end
    /// in chattering once a burst holds more than Burst::MAX of them.
    #[test]
    fn a_burst_of_decisions_is_chattering() {
        let mut v = at(VehicleParams::default(), 0.0);
        v.hand_over_integration();
        v.burst = crate::boundary::Burst {
            start: 0.0,
            events: crate::boundary::Burst::MAX,
        };
        let mut x = v.y;
        x[ix::Q2] = 0.01;
        v.set_continuous_states(&x);
        let err = v.update_discrete_states(&mut |_| {}).unwrap_err();
        assert!(matches!(err, AdvanceError::Chattering { .. }), "{err}");
        let mut saved = v.clone();
        saved.burst.events = crate::boundary::Burst::MAX + 2;
        assert_eq!(saved.validate().unwrap_err().name, "event guard");
    }

    /// One classical Runge-Kutta step of length `h` from (t, y0) through the model-exchange
    /// calls an importer makes; leaves the vehicle at (t + h, y1).
    fn rk4(v: &mut Vehicle, t: f64, y0: &Vector, h: f64) -> Vector {
        let f = |v: &mut Vehicle, t: f64, y: &Vector| {
            v.set_time(t);
            v.set_continuous_states(y);
            let mut dx = [0.0; DIM];
            v.derivatives(&mut dx);
            dx
        };
        let along = |k: &Vector, s: f64| -> Vector { std::array::from_fn(|i| y0[i] + s * k[i]) };
        let k1 = f(v, t, y0);
        let k2 = f(v, t + h / 2.0, &along(&k1, h / 2.0));
        let k3 = f(v, t + h / 2.0, &along(&k2, h / 2.0));
        let k4 = f(v, t + h, &along(&k3, h));
        let y1: Vector =
            std::array::from_fn(|i| y0[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        v.set_time(t + h);
        v.set_continuous_states(&y1);
        y1
    }

    /// An importer's loop: fixed RK4 steps of `h`, a step whose end has an event indicator
    /// below zero (that was not at its start) cut by bisection to 1e-12 s, then the
    /// discrete-state update; returns the mode changes.
    fn model_exchange_run(p: VehicleParams, t_end: f64, h: f64) -> Vec<ModeChange> {
        let mut v = at(p, 0.0);
        v.hand_over_integration();
        let mut changes = Vec::new();
        let mut t = 0.0;
        let crossed =
            |z0: &[f64; COUNT], z: &[f64; COUNT]| (0..COUNT).any(|k| z0[k] >= 0.0 && z[k] < 0.0);
        while t < t_end {
            let y0 = v.y;
            let z0 = v.exchange_indicators();
            rk4(&mut v, t, &y0, h);
            if !crossed(&z0, &v.exchange_indicators()) {
                t += h;
                v.completed_step();
                continue;
            }
            let (mut lo, mut hi) = (0.0, h);
            while hi - lo > 1e-12 {
                let mid = 0.5 * (lo + hi);
                rk4(&mut v, t, &y0, mid);
                if crossed(&z0, &v.exchange_indicators()) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            rk4(&mut v, t, &y0, hi);
            t += hi;
            v.completed_step();
            v.update_discrete_states(&mut |c| changes.push(*c)).unwrap();
        }
        changes
    }

    /// warp_beyond's first 0.9 s through Model Exchange: A3 (at zero load) spins and lifts
    /// off, the traction rocks the frame onto B2, which touches down, sticks and slips, as
    /// in co-simulation: the same six contact changes, each within 1e-6 s of co-simulation's
    /// (measured 2.5e-11 s).
    #[test]
    fn model_exchange_finds_co_simulation_s_events() {
        let mut p = VehicleParams::default();
        p.frame.e[0] = 0.03;
        let contacts = |changes: &[ModeChange]| -> Vec<(f64, [(bool, i8); 4])> {
            changes
                .iter()
                .filter(|c| {
                    (0..4).any(|j| {
                        let (o, n) = (c.old.wheels[j], c.new.wheels[j]);
                        o.on != n.on || o.c != n.c
                    })
                })
                .map(|c| (c.time, c.new.wheels.map(|w| (w.on, w.c))))
                .collect()
        };
        let me = contacts(&model_exchange_run(p.clone(), 0.9, 1e-5));
        let mut v = at(p, 0.0);
        let mut cs = Vec::new();
        let ramp = InputRamp {
            value: VehicleInputs::default(),
            slope: VehicleInputs::ZERO,
        };
        v.advance_to(0.9, &ramp, &mut |c| cs.push(*c)).unwrap();
        let cs = contacts(&cs);
        assert!(cs.len() >= 5, "{cs:?}");
        assert_eq!(me.len(), cs.len(), "{me:?}\n{cs:?}");
        for (a, b) in me.iter().zip(&cs) {
            assert_eq!(a.1, b.1, "{me:?}\n{cs:?}");
            assert!((a.0 - b.0).abs() <= 1e-6, "{a:?} against {b:?}");
        }
    }
}
