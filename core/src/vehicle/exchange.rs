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
    pub(super) fn rates(&self, y: &Vector, ramp: InputRamp<VehicleInputs>) -> Vector {
        let seg = super::model::segment(&self.fixed, self.mode, self.axle, self.t_in, &ramp);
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
    use crate::vehicle::cases::{RAIL_RAMPS, Schedule, inputs_at, run};
    use crate::vehicle::outputs::signal;
    use crate::vehicle::rhs::{ix, speed_index};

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

    /// The inputs an importer sets at time t: held values, no input derivatives.
    type Inputs<'a> = &'a dyn Fn(f64) -> VehicleInputs;

    /// One classical Runge-Kutta step of length `h` from (t, y0) through the model-exchange
    /// calls an importer makes, the inputs `u` set at every evaluation; leaves the vehicle
    /// at (t + h, y1).
    fn rk4(v: &mut Vehicle, t: f64, y0: &Vector, h: f64, u: Inputs) -> Vector {
        let f = |v: &mut Vehicle, t: f64, y: &Vector| {
            v.set_time(t);
            v.set_continuous_states(y);
            let value = u(t);
            let slope = VehicleInputs::ZERO;
            v.set_inputs(&InputRamp { value, slope }).unwrap();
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

    /// An importer's loop: fixed RK4 steps of `h` (cut at the breakpoints of the inputs,
    /// where the inputs change and an update follows, as at a time event), a step whose end
    /// has an event indicator below zero (that was not at its start) cut by bisection to
    /// `tol` s, then the discrete-state update; returns the mode changes and the vehicle.
    fn model_exchange_run(
        p: VehicleParams,
        schedule: Schedule,
        t_end: f64,
        h: f64,
        tol: f64,
    ) -> (Vec<ModeChange>, Vehicle) {
        let mut v = Vehicle::new(
            p,
            me_inputs(schedule, 0.0, 0.0),
            Settings::default(),
            0.0,
            None,
        )
        .unwrap();
        v.hand_over_integration();
        let breaks: Vec<f64> = schedule
            .iter()
            .flat_map(|(_, c)| c.0.iter().map(|p| p.0))
            .collect();
        let mut changes = Vec::new();
        let mut t = 0.0;
        let crossed =
            |z0: &[f64; COUNT], z: &[f64; COUNT]| (0..COUNT).any(|k| z0[k] >= 0.0 && z[k] < 0.0);
        while t < t_end - 1e-12 {
            let next = breaks
                .iter()
                .copied()
                .filter(|&b| b > t + 1e-12)
                .fold(t_end, f64::min);
            let step = h.min(next - t);
            // The segment of the inputs this step lies in.
            let mid = t + step / 2.0;
            let u = |tau: f64| me_inputs(schedule, mid, tau);
            let y0 = v.y;
            let z0 = v.exchange_indicators();
            rk4(&mut v, t, &y0, step, &u);
            if !crossed(&z0, &v.exchange_indicators()) {
                t = if step == next - t { next } else { t + step };
                v.completed_step();
                if t == next {
                    let value = me_inputs(schedule, t + 1e-9, t);
                    let slope = VehicleInputs::ZERO;
                    v.set_inputs(&InputRamp { value, slope }).unwrap();
                    v.update_discrete_states(&mut |c| changes.push(*c)).unwrap();
                }
                continue;
            }
            let (mut lo, mut hi) = (0.0, step);
            while hi - lo > tol {
                let mid = 0.5 * (lo + hi);
                rk4(&mut v, t, &y0, mid, &u);
                if crossed(&z0, &v.exchange_indicators()) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            rk4(&mut v, t, &y0, hi, &u);
            t += hi;
            v.completed_step();
            v.update_discrete_states(&mut |c| changes.push(*c)).unwrap();
        }
        (changes, v)
    }

    /// The inputs of `schedule` at `tau` on the segment between breakpoints that holds `at`,
    /// with each rail height's rate `zr_rate` its slope there (what a model-exchange importer
    /// gives: model exchange has no input derivatives).
    fn me_inputs(schedule: Schedule, at: f64, tau: f64) -> VehicleInputs {
        let breaks = schedule.iter().flat_map(|(_, c)| c.0.iter().map(|p| p.0));
        let lo = breaks.clone().filter(|&b| b <= at).fold(0.0, f64::max);
        let hi = breaks.filter(|&b| b > at).fold(f64::INFINITY, f64::min);
        let mut u = inputs_at(schedule, tau, tau < hi);
        if hi.is_finite() {
            let (a, b) = (
                inputs_at(schedule, lo, true),
                inputs_at(schedule, hi, false),
            );
            u.zr_rate = std::array::from_fn(|j| (b.zr[j] - a.zr[j]) / (hi - lo));
        }
        u
    }

    /// The changes of contact (on, c) among `changes`: their times and the wheels' new
    /// (on, c).
    fn contacts(changes: &[ModeChange]) -> Vec<(f64, [(bool, i8); 4])> {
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
    }

    /// warp_beyond's first 0.9 s through Model Exchange: A3 (at zero load) spins and lifts
    /// off, the traction rocks the frame onto B2, which touches down, sticks and slips, as
    /// in co-simulation: the same six contact changes, each within 1e-6 s of co-simulation's
    /// (measured 2.5e-11 s).
    #[test]
    fn model_exchange_finds_co_simulation_s_events() {
        let mut p = VehicleParams::default();
        p.frame.e[0] = 0.03;
        let me = contacts(&model_exchange_run(p.clone(), &[], 0.9, 1e-5, 1e-12).0);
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

    /// rail_ramps (3 s) through Model Exchange, the rails' rates given as the inputs
    /// `j.zr_rate` (no input derivatives): co-simulation's twelve contact changes (given the
    /// rates as input derivatives), each within 1e-6 s (measured 1.3e-8 s), and its W_rail and
    /// motor work at 3 s within 1e-6 (measured 2.8e-9 and 1.7e-11).
    #[test]
    fn model_exchange_takes_the_rails_rates_as_inputs() {
        let p = VehicleParams::default();
        let (changes, me) = model_exchange_run(p.clone(), RAIL_RAMPS, 3.0, 1e-5, 1e-12);
        let me_events = contacts(&changes);
        let mut cs =
            Vehicle::new(p, VehicleInputs::default(), Settings::default(), 0.0, None).unwrap();
        let cs_events = contacts(&run(&mut cs, 3.0, 1e-3, RAIL_RAMPS));
        assert_eq!(cs_events.len(), 12, "{cs_events:?}");
        assert_eq!(
            me_events.len(),
            cs_events.len(),
            "{me_events:?}\n{cs_events:?}"
        );
        let mut worst = 0.0f64;
        for (a, b) in me_events.iter().zip(&cs_events) {
            assert_eq!(a.1, b.1, "{me_events:?}\n{cs_events:?}");
            worst = worst.max((a.0 - b.0).abs());
        }
        let (sm, sc) = (me.reals(), cs.reals());
        let rel = |k: usize| (sm[k] - sc[k]).abs() / sc[k].abs();
        assert!(worst <= 1e-6, "{worst}");
        assert!(rel(signal::W_RAIL) <= 1e-6 && rel(signal::E_MOTOR) <= 1e-6);
    }

    /// warp_beyond's start: the frame rests on A2-B3 and A3 touches with zero load, so its
    /// friction limit f0 P and its rolling limit k P are 0 and the drive's moment M13 turns
    /// it from the start (J3 w' = M13), while the vehicle stays at rest (it moves off at
    /// 6.19 ms). The same in co-simulation and in Model Exchange, whose importer here
    /// locates the crossings to 1e-16 s: the limit is then met where M13 is still inside
    /// A3's rolling margin (ABS = 1e-9 N m), the wheel starts held, and only its hold
    /// function, which exists at rest too, turns it 6e-15 s later. At 5 ms both have A3
    /// spinning and turning forwards with the same speed (within 1e-6; RK4 of 10 us).
    #[test]
    fn a_zero_load_wheel_at_rest_spins_from_the_start_in_co_simulation_and_model_exchange() {
        let mut p = VehicleParams::default();
        p.frame.e[0] = 0.03;
        let t = 5e-3;
        let cs = at(p.clone(), t);
        let (_, me) = model_exchange_run(p, &[], t, 1e-5, 1e-16);
        let a3 = 1;
        for (how, v) in [("co-simulation", &cs), ("model exchange", &me)] {
            let w = v.mode.wheels[a3];
            assert_eq!(v.mode.veh, 0, "{how}: the vehicle is still at rest");
            assert!(w.on && w.c == -1 && w.s == 1, "{how}: A3 {w:?}");
            let p_a3 = v.segment().evaluate(v.t, &v.y).support.loads[a3];
            assert!(p_a3 <= 1e-6, "{how}: A3's load {p_a3} N");
        }
        let (w_cs, w_me) = (cs.y[speed_index(a3)], me.y[speed_index(a3)]);
        assert!(w_cs > 1e-3, "A3 turns: w = {w_cs} rad/s");
        assert!(
            (w_me - w_cs).abs() <= 1e-6 * w_cs,
            "A3's speed: model exchange {w_me}, co-simulation {w_cs} rad/s"
        );
    }
}
