//! [`Drive`]: parameters, state and solver in one plain-data value, and its event loop: the
//! model boundary ([`Model`]) and the integration from event to event. What it reports is in
//! `outputs`, the checks of a restored state in `restore`.

use super::dynamics::{
    self, DIM, Eval, Mode, ModeSystem, Modes, Vector, element_of_switch, evaluate, is_contact, ix,
    moment_functionals, switches_of, switching, wheel_of,
};
use super::inputs::InputFunction;
use super::modes::decide;
use super::peaks::{Extrema, Quartic};
use super::{EventKind, InputRamp, Inputs, Mechanism, ModeEvent, Params, Signal};
use crate::boundary::{
    AdvanceError, Burst, DiscreteUpdate, Model, Reached, Settings, check_target, check_times,
};
use crate::solver::{
    Attempt, Controller, Dense, Rhs as _, Tolerance, bracket_crossing, initial_step,
};
use fmu_interface::ValueError;
use serde::{Deserialize, Serialize};

/// Two events closer than this (s) are one event: their elements are decided together.
pub(super) const SIMULTANEOUS: f64 = 1e-9;
/// Events located to this width (s), relative to max(1, |t|).
const EVENT_WIDTH: f64 = 1e-12;

/// The simulated drive: parameters, inputs, continuous state, contact modes, counters and the
/// solver's own state, all plain data. `Clone` it (or serialize it with serde) to save a state;
/// restoring the copy and repeating an advance reproduces the result bit for bit.
///
/// The integrator takes its own steps, independent of the times `advance_to` is called with:
/// the solution at such a time is served from the dense output of the step that covers it, and
/// the integration restarts there only when the inputs change. So results do not depend on the
/// communication step, and small steps cost little.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Drive {
    pub(super) params: Params,
    pub(super) settings: Settings,
    pub(super) stop_time: Option<f64>,
    pub(super) tol: Tolerance<DIM>,
    /// M12 = l[0]·y, M13 = l[1]·y.
    pub(super) moments: [Vector; 2],
    pub(super) inputs: InputFunction,
    pub(super) sys: ModeSystem,

    /// The current segment of the solution: the dense output of the last step, from its start
    /// to `seg_end` (θ; below 1 when the step was cut at an event).
    pub(super) seg: Dense<DIM>,
    pub(super) seg_end: f64,
    /// Elements whose switching function fired at the end of the segment.
    pub(super) seg_event: Option<[bool; 4]>,
    /// f(t, y) and the switching functions at the end of the segment.
    pub(super) f_end: Vector,
    pub(super) h_end: [f64; 8],
    /// None until the first step.
    pub(super) ctrl: Option<Controller>,
    /// M12, M13 on the segment and their interior extrema (when they may exceed the peak).
    pub(super) seg_moment: [Quartic; 2],
    pub(super) seg_extrema: [Extrema; 2],
    /// Peaks of |M12|, |M13| up to the start of the segment.
    pub(super) peak_base: [f64; 2],

    /// The present: time, state, evaluation, peaks and counters at `t`.
    pub(super) t: f64,
    pub(super) y: Vector,
    pub(super) now: Eval,
    pub(super) peaks: [f64; 2],
    pub(super) slips: [u32; 2],
    /// The inputs changed at `t`: the integration restarts there before it goes on.
    pub(super) restart_pending: bool,
    /// Guard against chattering modes ([`Burst`]).
    pub(super) burst: Burst,
    /// The importer integrates (Model Exchange, [`Model::hand_over_integration`]): `t` and `y` are
    /// what it set, and the segment is unused.
    pub(super) external: bool,
}

impl Drive {
    /// The event loop of [`Model::advance_to`] and [`Model::advance_to_event`]: with
    /// `stop_at_event`, it returns right after the first mode decision before `t`.
    fn advance(
        &mut self,
        t: f64,
        ramp: &InputRamp,
        on_event: &mut dyn FnMut(&ModeEvent),
        stop_at_event: bool,
    ) -> Result<Reached, AdvanceError> {
        check_target(t, self.t, self.stop_time)?;
        self.set_inputs(ramp).map_err(AdvanceError::BadInput)?;
        if self.restart_pending {
            self.restart_pending = false;
            self.settle(on_event)?;
        }
        let mut steps = 0u64;
        loop {
            let t_end = self.seg_t_end();
            if t < t_end || (t == t_end && self.seg_event.is_none()) {
                self.serve(t);
                return Ok(Reached::Target);
            }
            self.close_segment();
            if let Some(fired) = self.seg_event.take() {
                self.serve(t_end);
                let trend = self.now;
                self.on_event_at_now(fired, &trend, on_event)?;
                if t == self.t {
                    return Ok(Reached::Target);
                }
                if stop_at_event {
                    return Ok(Reached::Event);
                }
            }
            if let Err(e) = self.step(&mut steps) {
                let t_reached = self.seg_t_end();
                self.serve(t_reached);
                return Err(e);
            }
        }
    }

    pub(super) fn rhs(&self) -> dynamics::Rhs<'_> {
        dynamics::Rhs {
            p: &self.params,
            sys: &self.sys,
            inputs: &self.inputs,
        }
    }

    /// The time the served segment reaches: its end, or the event that cut it.
    pub(super) fn seg_t_end(&self) -> f64 {
        self.seg.time_at(self.seg_end)
    }

    /// Makes time `t` (inside the segment) the present.
    fn serve(&mut self, t: f64) {
        let theta = if t >= self.seg_t_end() {
            self.seg_end
        } else {
            self.seg.theta(t)
        };
        self.y = self.seg.state_at(theta);
        self.t = t;
        self.now = evaluate(&self.params, &self.sys, &self.y, &self.inputs.at(t));
        for k in 0..2 {
            let m = if k == 0 { self.now.m12 } else { self.now.m13 };
            self.peaks[k] = self.peak_base[k]
                .max(m.abs())
                .max(self.seg_extrema[k].max_until(theta));
        }
    }

    /// Folds the segment's peaks into the base before moving past it.
    fn close_segment(&mut self) {
        for k in 0..2 {
            let end = self.seg_moment[k].at(self.seg_end).abs();
            self.peak_base[k] = self.peak_base[k]
                .max(end)
                .max(self.seg_extrema[k].max_until(self.seg_end));
            self.seg_extrema[k] = Extrema::NONE;
        }
    }

    /// Restarts the integration at the present: re-decides the modes if a switching function
    /// is negative (an input jumped, or the start), then takes f and the switching functions
    /// there.
    fn settle(&mut self, on_event: &mut dyn FnMut(&ModeEvent)) -> Result<(), AdvanceError> {
        let h = switching(&self.sys, &self.now);
        let fired: [bool; 4] = std::array::from_fn(|e| switches_of(e).iter().any(|&j| h[j] < 0.0));
        if fired.iter().any(|&f| f) {
            let trend = self.now;
            self.on_event_at_now(fired, &trend, on_event)
        } else {
            self.restart_here();
            Ok(())
        }
    }

    /// Decides the modes after the elements `fired` at the present, reports and counts the
    /// changes, and restarts the integration. `trend` is the evaluation in the old modes
    /// whose element forces give a fired stuck element its relieving direction -sign(λ_e):
    /// the present's where the present is just past the crossing (co-simulation's located
    /// events), one a little further along where the present may sit on the limit itself
    /// (Model Exchange: at the start a lifted wheel's limit and force are both 0).
    pub(super) fn on_event_at_now(
        &mut self,
        fired: [bool; 4],
        trend: &Eval,
        on_event: &mut dyn FnMut(&ModeEvent),
    ) -> Result<(), AdvanceError> {
        self.burst.count(self.t)?;
        let u = self.inputs.at(self.t);
        let old: Modes = self.sys.modes;
        let decision = decide(&self.params, &u, &mut self.y, &old, trend, fired);
        for (e, (&was, &new)) in old.iter().zip(&decision.sys.modes).enumerate() {
            if new == was {
                continue;
            }
            if is_contact(e) && was == Mode::Stuck {
                self.slips[e] = self.slips[e].saturating_add(1);
            }
            // Report the force just before the change and the static limit.
            let (kind, force) = if is_contact(e) {
                (EventKind::Contact, self.now.lam[e])
            } else {
                (EventKind::Rotation, -self.now.lam[e])
            };
            on_event(&ModeEvent {
                time: self.t,
                kind,
                wheel: wheel_of(e),
                old: was.code(),
                new: new.code(),
                force,
                limit: self.now.limits.stat[e],
            });
        }
        self.sys = decision.sys;
        self.now = decision.eval;
        for k in 0..2 {
            let m = if k == 0 { self.now.m12 } else { self.now.m13 };
            self.peaks[k] = self.peaks[k].max(m.abs());
        }
        self.restart_here();
        Ok(())
    }

    /// A new segment of zero length at the present.
    fn restart_here(&mut self) {
        self.seg = Dense::point(self.t, &self.y);
        self.seg_end = 1.0;
        self.seg_event = None;
        self.seg_moment = [
            Quartic::from_dense([self.now.m12, 0.0, 0.0, 0.0, 0.0]),
            Quartic::from_dense([self.now.m13, 0.0, 0.0, 0.0, 0.0]),
        ];
        self.seg_extrema = [Extrema::NONE; 2];
        self.peak_base = self.peaks;
        let mut f = [0.0; DIM];
        self.rhs().eval(self.t, &self.y, &mut f);
        self.f_end = f;
        self.h_end = switching(&self.sys, &self.now);
    }

    /// Takes one accepted step from the end of the segment, cut at the first event in it.
    fn step(&mut self, steps: &mut u64) -> Result<(), AdvanceError> {
        let t0 = self.seg_t_end();
        let y0 = self.seg.state_at(self.seg_end);
        let h_max = self.stop_time.map_or(f64::INFINITY, |ts| ts - t0);
        let tiny = 1e-14 * t0.abs().max(1.0);
        let mut ctrl = match self.ctrl.take() {
            Some(c) => c,
            None => Controller::new(initial_step(
                &self.rhs(),
                &self.tol,
                t0,
                &y0,
                &self.f_end,
                h_max,
            )),
        };
        let result = loop {
            if *steps >= self.settings.max_steps_per_advance {
                break Err(AdvanceError::StepLimit {
                    reached: t0,
                    steps: *steps,
                });
            }
            *steps += 1;
            if ctrl.h.min(h_max) < tiny {
                break Err(AdvanceError::StepSizeUnderflow {
                    reached: t0,
                    step: ctrl.h,
                });
            }
            match ctrl.attempt(&self.rhs(), &self.tol, t0, &y0, &self.f_end, h_max) {
                Attempt::Rejected => continue,
                Attempt::Accepted { dense, f1 } => break Ok((dense, f1)),
            }
        };
        self.ctrl = Some(ctrl);
        let (dense, f1) = result?;
        let y1 = dense.end();
        if y1.iter().chain(&f1).any(|v| !v.is_finite()) {
            return Err(AdvanceError::NonFinite { reached: t0 });
        }
        let t1 = dense.t1();
        let ev1 = evaluate(&self.params, &self.sys, &y1, &self.inputs.at(t1));
        let h1 = switching(&self.sys, &ev1);
        self.seg = dense;
        self.seg_end = 1.0;
        self.seg_event = None;
        self.f_end = f1;
        if let Some((theta, fired)) = self.locate_event(&h1) {
            self.seg_end = theta;
            self.seg_event = Some(fired);
            // f and the switching functions at the cut are recomputed after the event.
        } else {
            self.h_end = h1;
        }
        for k in 0..2 {
            self.seg_moment[k] = Quartic::from_dense(self.seg.functional(&self.moments[k]));
            self.seg_extrema[k] = if self.seg_moment[k].bound() > self.peak_base[k] {
                self.seg_moment[k].extrema()
            } else {
                Extrema::NONE
            };
        }
        Ok(())
    }

    /// The first zero crossing of a switching function on the new segment: its θ (just past
    /// the crossing) and the elements that fire there (all whose crossings lie within
    /// [`SIMULTANEOUS`] of the first).
    fn locate_event(&self, h1: &[f64; 8]) -> Option<(f64, [bool; 4])> {
        let h0 = self.h_end;
        let seg_len = self.seg.h;
        let tol = EVENT_WIDTH * self.seg.t0.abs().max(1.0) / seg_len;
        let mut hi_theta = [f64::INFINITY; 8];
        let mut first = f64::INFINITY;
        for j in 0..8 {
            if h1[j] < 0.0 {
                let f = |theta: f64| {
                    let y = self.seg.state_at(theta);
                    let t = self.seg.t0 + theta * seg_len;
                    let ev = evaluate(&self.params, &self.sys, &y, &self.inputs.at(t));
                    switching(&self.sys, &ev)[j]
                };
                let (_, hi) = bracket_crossing(f, 0.0, h0[j].max(0.0), 1.0, h1[j], tol);
                hi_theta[j] = hi;
                first = first.min(hi);
            }
        }
        if first.is_infinite() {
            return None;
        }
        let window = SIMULTANEOUS / seg_len;
        let mut fired = [false; 4];
        let mut theta = first;
        for j in 0..8 {
            if hi_theta[j] <= first + window {
                fired[element_of_switch(j)] = true;
                theta = theta.max(hi_theta[j]);
            }
        }
        Some((theta, fired))
    }
}

impl Model for Drive {
    type Reals = [f64; Signal::ALL.len()];
    type Event = ModeEvent;
    const ZERO_SLOPE: Inputs = Inputs::ZERO;

    fn interface() -> &'static fmu_interface::ModelInterface<Drive> {
        &super::variables::RAILDRIVE
    }

    fn validate_params(p: &Params) -> Result<(), ValueError> {
        p.validate()
    }

    /// A drive at rest with untwisted shafts at time `t0`, with the given start inputs.
    /// `stop_time`, when given, is a horizon the integrator never steps past.
    fn new(
        params: Params,
        inputs: Inputs,
        settings: Settings,
        t0: f64,
        stop_time: Option<f64>,
    ) -> Result<Drive, ValueError> {
        params.validate()?;
        inputs.validate()?;
        settings.validate()?;
        check_times(t0, stop_time)?;
        let tol = tolerance(&params, &inputs, settings.rel_tol);
        let moments = moment_functionals(&params);
        let sys = ModeSystem::new(&params, [Mode::Stuck; 4]);
        let y = [0.0; DIM];
        let u = InputFunction {
            t0,
            ramp: InputRamp::constant(inputs),
        };
        let now = evaluate(&params, &sys, &y, &inputs);
        let mut drive = Drive {
            params,
            settings,
            stop_time,
            tol,
            moments,
            inputs: u,
            sys,
            seg: Dense::point(t0, &y),
            seg_end: 0.0,
            seg_event: None,
            f_end: [0.0; DIM],
            h_end: [0.0; 8],
            ctrl: None,
            seg_moment: [Quartic::from_dense([0.0; 5]); 2],
            seg_extrema: [Extrema::NONE; 2],
            peak_base: [0.0; 2],
            t: t0,
            y,
            now,
            peaks: [0.0; 2],
            slips: [0; 2],
            restart_pending: false,
            burst: Burst::NONE,
            external: false,
        };
        // The start need not be consistent with "all stuck" (a lifted wheel, say).
        drive.settle(&mut |_| {}).map_err(|_| ValueError {
            name: "startTime".into(),
            value: t0,
            text: None,
            rule: "no consistent contact mode at the start".into(),
        })?;
        Ok(drive)
    }

    fn time(&self) -> f64 {
        self.t
    }
    fn params(&self) -> &Params {
        &self.params
    }
    fn settings(&self) -> &Settings {
        &self.settings
    }
    /// The inputs in effect now.
    fn inputs(&self) -> Inputs {
        self.inputs.at(self.t)
    }

    /// Sets the inputs from the current time on (value now, constant slope). The outputs
    /// reflect them at once (M_motor, the rail forces); the contact modes are decided for them
    /// when time next advances, so that several inputs set one after another at one instant are
    /// decided together. Setting the function already in use changes nothing.
    fn set_inputs(&mut self, ramp: &InputRamp) -> Result<(), ValueError> {
        // Fast path: the same constant inputs as before (validated when they were set).
        if ramp.slope == Inputs::ZERO && *ramp == self.inputs.ramp {
            return Ok(());
        }
        Drive::validate_ramp(ramp)?;
        if !self.inputs.continues(self.t, ramp) {
            self.inputs = InputFunction {
                t0: self.t,
                ramp: *ramp,
            };
            self.now = evaluate(&self.params, &self.sys, &self.y, &self.inputs.at(self.t));
            self.restart_pending = true;
        }
        Ok(())
    }

    /// Advances to `t` with the inputs `ramp` (value at the current time, constant slope).
    /// Every mode change on the way is passed to `on_event` at the time it happens.
    /// On an error the drive stays valid at [`Drive::time`], the furthest time it reached.
    fn advance_to(
        &mut self,
        t: f64,
        ramp: &InputRamp,
        on_event: &mut dyn FnMut(&ModeEvent),
    ) -> Result<(), AdvanceError> {
        self.advance(t, ramp, on_event, false).map(|_| ())
    }

    /// [`Model::advance_to`], but returning right after the first mode decision after the
    /// current time and before `t`, at the event time; mode decisions at the current time
    /// itself (inputs changed there) do not stop it. Going on with `advance_to` gives the
    /// same solution, bit for bit, as one advance: the integrator's steps do not depend on
    /// where an advance ends.
    fn advance_to_event(
        &mut self,
        t: f64,
        ramp: &InputRamp,
        on_event: &mut dyn FnMut(&ModeEvent),
    ) -> Result<Reached, AdvanceError> {
        self.advance(t, ramp, on_event, true)
    }

    /// Every real output and local at the current time, in the order of [`Signal::ALL`]
    /// (index `s as usize`): one pass without a match per signal, for readers of many.
    #[inline]
    fn reals(&self) -> [f64; Signal::ALL.len()] {
        Signal::ALL.map(|s| self.real(s))
    }

    fn derivative(&self, signal: usize) -> Option<f64> {
        Drive::derivative(self, *Signal::ALL.get(signal)?)
    }

    fn validate(&self) -> Result<(), ValueError> {
        self.check_restored()
    }

    const STATES: usize = DIM;
    type StateVector = Vector;

    fn hand_over_integration(&mut self) {
        self.external = true;
    }

    fn set_time(&mut self, t: f64) {
        self.exchange_set_time(t);
    }

    fn continuous_states(&self) -> &[f64] {
        &self.y
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        self.exchange_set_states(x);
    }

    fn derivatives(&self, dx: &mut [f64]) {
        dx.copy_from_slice(&self.exchange_derivatives());
    }

    fn event_indicators(&self, z: &mut [f64]) {
        z.copy_from_slice(&self.exchange_indicators());
    }

    fn nominals(&self, n: &mut [f64]) {
        n.copy_from_slice(&self.exchange_nominals());
    }

    fn directional_derivative(&self, dx: &[f64], du: &Inputs, out: &mut [f64]) {
        out.copy_from_slice(&self.exchange_tangent(dx, du));
    }

    fn completed_step(&mut self) {
        self.exchange_fold_peaks();
    }

    fn update_discrete_states(
        &mut self,
        on_event: &mut dyn FnMut(&ModeEvent),
    ) -> Result<DiscreteUpdate, AdvanceError> {
        self.exchange_update(on_event)
    }
}

/// Error weights: the twists, delta and the speeds are controlled, with absolute tolerances
/// rtol times a scale from the parameters; the angles, position and energy integrals are
/// quadratures of controlled quantities and left out.
/// Scales: a moment Ms (the largest of motor torque, friction and rolling moments), twist
/// Ms/c, speed Ms/(b + b12 + b13) (or Ms/J1 in one second without damping), v = speed * r.
pub(super) fn tolerance(p: &Params, u: &Inputs, rtol: f64) -> Tolerance<DIM> {
    let ms = [
        p.motor_a.abs(),
        u.tau_ext.abs(),
        u.f0_2 * u.p2 * p.r2,
        u.f0_3 * u.p3 * p.r3,
        p.k * (u.p2 + u.p3),
        1.0,
    ]
    .into_iter()
    .fold(0.0, f64::max);
    let damping = p.motor_b + p.b12 + p.b13;
    let ws = if damping > 0.0 {
        ms / damping
    } else {
        ms / p.j1
    };
    let mut atol = [0.0; DIM];
    let mut controlled = [false; DIM];
    let mut set = |i: usize, scale: f64| {
        atol[i] = rtol * scale;
        controlled[i] = true;
    };
    set(ix::E2, ms / p.c12);
    set(ix::E3, ms / p.c13);
    set(ix::W1, ws);
    set(ix::W2, ws);
    set(ix::W3, ws);
    set(ix::V, ws * p.r2.max(p.r3));
    if p.mechanism == Mechanism::Differential {
        set(ix::DELTA, ms / (p.c12 + p.c13));
    }
    Tolerance {
        rtol,
        atol,
        controlled,
    }
}
