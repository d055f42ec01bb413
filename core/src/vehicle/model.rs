//! [`Vehicle`]: the vehicle model of docs/vehicle.md on the model boundary ([`Model`]), its
//! parameters, state and solver in one plain-data value, and its event loop. The loop is the
//! drive's (`model::Drive`): the integrator takes its own steps, independent of the times an
//! advance is called with, a communication point is served from the dense output of the step
//! that covers it, and the integration restarts only at events and where the inputs change.
//! Its steps, event location and decisions are `events`' ([`MAX_STEP`],
//! [`first_crossing`], [`settle`]). What it reports is in `outputs`, the checks of a restored
//! state in `restore`, Model Exchange in `exchange`.

use super::contact::ContactLaw;
use super::decision::Fired;
use super::events::{
    MAX_EVENTS_AT_ONCE, MAX_STEP, ModeChange, RunError, SAMPLES, Samples, Tally, Touch, affine,
    first_crossing, quartic_dips, settle, static_start, tolerance, touch_parts,
};
use super::forces::{RunningGear, VehicleMode};
use super::frame::Frame;
use super::memo::Memo;
use super::params::VehicleParams;
use super::peaks::{LOADS, Peaks, TRACKED};
use super::rhs::{DIM, Evaluation, Segment, Vector, VehicleInputs, ix};
use super::switching::{COUNT, switching};
use super::track::Track;
use crate::boundary::{
    AdvanceError, Burst, InputRamp, Model as _, Reached, Settings, check_target, check_times,
};
use crate::model::Params;
use crate::solver::{Attempt, Controller, Dense, Tolerance, initial_step};
use fmu_interface::ValueError;
use serde::{Deserialize, Serialize};

/// The vehicle's inputs as a ramp (value at the ramp's start, constant slope).
pub type VehicleRamp = InputRamp<VehicleInputs>;

/// What is fixed from initialization on: the parameters, the track read from their file, and
/// what follows from them. An FMU state holds the parameters and the track; the rest is
/// derived again when it is decoded.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(into = "FixedData", try_from = "FixedData")]
pub(super) struct Fixed {
    pub params: VehicleParams,
    pub track: Track,
    pub drives: [Params; 2],
    pub frame: Frame,
    pub gear: RunningGear,
}

/// The serialized form of [`Fixed`].
#[derive(Clone, Serialize, Deserialize)]
struct FixedData {
    params: VehicleParams,
    track: Track,
}

impl Fixed {
    /// The fixed part of parameters `params` (validated) and their track.
    pub fn new(params: VehicleParams, track: Track) -> Fixed {
        let drives = params.drives();
        Fixed {
            frame: Frame::new(params.frame),
            gear: RunningGear::new(&drives[0], &drives[1], params.frame.m),
            drives,
            params,
            track,
        }
    }
}

impl From<Fixed> for FixedData {
    fn from(f: Fixed) -> FixedData {
        FixedData {
            params: f.params,
            track: f.track,
        }
    }
}

impl TryFrom<FixedData> for Fixed {
    type Error = String;

    /// A decoded state's parameters and track, checked before anything is derived from them.
    fn try_from(d: FixedData) -> Result<Fixed, String> {
        d.params.validate().map_err(|e| e.to_string())?;
        if !d.track.is_valid() {
            return Err("the saved track is not one a track file gives".into());
        }
        Ok(Fixed::new(d.params, d.track))
    }
}

/// The segment of the fixed part in `mode` with the axles on their intervals `axle` and the
/// inputs `ramp` from time `t_in` (a free function: the caller may hold other fields of the
/// vehicle mutably).
pub(super) fn segment<'a>(
    fixed: &'a Fixed,
    mode: VehicleMode,
    axle: [isize; 2],
    t_in: f64,
    ramp: &'a VehicleRamp,
) -> Segment<'a> {
    Segment {
        drives: &fixed.drives,
        frame: &fixed.frame,
        gear: &fixed.gear,
        track: &fixed.track,
        mode,
        axle,
        t0: t_in,
        inputs: ramp,
    }
}

/// The simulated vehicle: parameters, inputs, state, modes, peaks, counters and the solver's
/// own state, all plain data. `Clone` it (or serialize it with serde) to save a state;
/// restoring the copy and repeating an advance reproduces the result bit for bit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Vehicle {
    pub(super) fixed: Fixed,
    pub(super) settings: Settings,
    pub(super) stop_time: Option<f64>,
    pub(super) tol: Tolerance<DIM>,
    /// The inputs: u(t) = ramp.value + ramp.slope (t - t_in).
    pub(super) t_in: f64,
    pub(super) ramp: VehicleRamp,
    pub(super) mode: VehicleMode,
    /// The track interval of the front and the rear axle.
    pub(super) axle: [isize; 2],

    /// The current segment of the solution: the dense output of the last step, from its start
    /// to `seg_end` (θ; below 1 when the step was cut at an event), and the switching slot
    /// that fired at its end.
    pub(super) seg: Dense<DIM>,
    pub(super) seg_end: f64,
    pub(super) seg_event: Option<usize>,
    /// None until the first step after a restart.
    pub(super) ctrl: Option<Controller>,
    pub(super) peaks: Peaks,

    /// The present: time and state, E_released and the counters.
    pub(super) t: f64,
    pub(super) y: Vector,
    pub(super) tally: Tally,
    /// Gravity's potential at the start (E_potential is its change).
    pub(super) start_potential: f64,
    /// The inputs changed at `t`: the integration restarts there before it goes on.
    pub(super) restart_pending: bool,
    /// Guard against chattering modes across instants ([`Burst`]; `settle` bounds the
    /// decisions at one instant).
    pub(super) burst: Burst,
    /// The importer integrates (Model Exchange): `t` and `y` are what it set.
    pub(super) external: bool,
    /// The evaluation at the present after an advance (the outputs read it) and at the end
    /// of the last step (the next one starts from it); not part of the state (`memo`).
    #[serde(skip)]
    pub(super) present: Memo,
    #[serde(skip)]
    pub(super) end: Memo,
}

/// The tracked signals of the peaks ([`TRACKED`]) in an evaluation.
pub(super) fn tracked(ev: &Evaluation) -> [f64; TRACKED] {
    let b = &ev.branches;
    let mut x = [b[0].m12, b[0].m13, b[1].m12, b[1].m13, 0.0, 0.0, 0.0, 0.0];
    x[LOADS..].copy_from_slice(&ev.support.loads);
    x
}

/// The error of an advance whose decision found no lasting mode.
fn chattering(e: RunError, t: f64) -> AdvanceError {
    let events = match e {
        RunError::Unsettled { why, .. } => why.fixes as u32,
        _ => MAX_EVENTS_AT_ONCE as u32,
    };
    AdvanceError::Chattering {
        reached: t,
        since: t,
        events,
    }
}

impl Vehicle {
    /// The vehicle at its static start at time `t0` (docs/vehicle.md section 5): the track
    /// file read, the frame at rest on it, everything else at rest, the start's mode decided.
    pub(super) fn start(
        params: VehicleParams,
        inputs: VehicleInputs,
        settings: Settings,
        t0: f64,
        stop_time: Option<f64>,
    ) -> Result<Vehicle, ValueError> {
        params.validate()?;
        super::variables::RAILVEHICLE.validate_inputs(&inputs)?;
        settings.validate()?;
        check_times(t0, stop_time)?;
        let track = Track::read(&params.track)
            .map_err(|e| ValueError::of_string("track", &params.track, e.to_string()))?;
        let fixed = Fixed::new(params, track);
        let ramp = InputRamp {
            value: inputs,
            slope: VehicleInputs::ZERO,
        };
        let placeholder = VehicleMode {
            wheels: [super::forces::WheelMode {
                on: true,
                c: 0,
                s: 0,
            }; 4],
            veh: 0,
        };
        let at_start = |rule: String| ValueError {
            name: "startTime".into(),
            value: t0,
            text: None,
            rule: rule.into(),
        };
        let (y, mode, axle) = static_start(&segment(&fixed, placeholder, [-1; 2], t0, &ramp))
            .map_err(|e| at_start(e.to_string()))?;
        let ev = segment(&fixed, mode, axle, t0, &ramp).evaluate(t0, &y);
        let start_potential = fixed
            .frame
            .potential(&[y[ix::Q], y[ix::Q + 1], y[ix::Q + 2]]);
        let mut vehicle = Vehicle {
            fixed,
            settings,
            stop_time,
            tol: tolerance(settings.rel_tol),
            t_in: t0,
            ramp,
            mode,
            axle,
            seg: Dense::point(t0, &y),
            seg_end: 1.0,
            seg_event: None,
            ctrl: None,
            peaks: Peaks::start(tracked(&ev)),
            t: t0,
            y,
            tally: Tally::default(),
            start_potential,
            restart_pending: false,
            burst: Burst::NONE,
            external: false,
            present: Memo::default(),
            end: Memo::default(),
        };
        vehicle
            .decide_now(None, &mut |_| {})
            .map_err(|e| at_start(format!("no consistent contact mode at the start ({e})")))?;
        Ok(vehicle)
    }

    /// The segment of the present mode, axle intervals and inputs.
    pub(super) fn segment(&self) -> Segment<'_> {
        segment(&self.fixed, self.mode, self.axle, self.t_in, &self.ramp)
    }

    /// The equations at the present.
    pub(super) fn now(&self) -> Evaluation {
        self.segment().evaluate(self.t, &self.y)
    }

    /// The event loop of [`Model::advance_to`] and [`Model::advance_to_event`]: with
    /// `stop_at_event`, it returns right after the first decision before `t`.
    pub(super) fn advance(
        &mut self,
        t: f64,
        ramp: &VehicleRamp,
        on_event: &mut dyn FnMut(&ModeChange),
        stop_at_event: bool,
    ) -> Result<Reached, AdvanceError> {
        check_target(t, self.t, self.stop_time)?;
        self.take_inputs(ramp).map_err(AdvanceError::BadInput)?;
        if self.restart_pending {
            self.restart_pending = false;
            self.settle_inputs(on_event)?;
        }
        let mut steps = 0u64;
        loop {
            let t_end = self.seg_t_end();
            if t < t_end || (t == t_end && self.seg_event.is_none()) {
                self.serve(t);
                let seg = segment(&self.fixed, self.mode, self.axle, self.t_in, &self.ramp);
                let ev = self.end.evaluate(&seg, t, &self.y);
                self.present.keep(&seg, t, &self.y, ev);
                return Ok(Reached::Target);
            }
            self.peaks.close(self.seg_end);
            if let Some(slot) = self.seg_event.take() {
                self.serve(t_end);
                let fired = Fired::of_slot(&self.mode, slot);
                self.decide_now(Some(fired), on_event)?;
                if t == self.t {
                    return Ok(Reached::Target);
                }
                if stop_at_event {
                    return Ok(Reached::Event);
                }
            }
            if let Err(e) = self.step(&mut steps) {
                self.serve(self.seg_t_end());
                return Err(e);
            }
        }
    }

    /// Sets the inputs from the present on (value now, constant slope); the same function
    /// as the one in use changes nothing. A change restarts the integration at the next
    /// advance, where the modes are decided for it.
    pub(super) fn take_inputs(&mut self, ramp: &VehicleRamp) -> Result<(), ValueError> {
        if ramp.slope == self.ramp.slope && ramp.value == self.ramp_value_at(self.t) {
            return Ok(());
        }
        Vehicle::validate_ramp(ramp)?;
        self.t_in = self.t;
        self.ramp = *ramp;
        self.restart_pending = true;
        Ok(())
    }

    /// The ramp's value at `t` (unclamped: the function the ramp continues).
    fn ramp_value_at(&self, t: f64) -> VehicleInputs {
        let (u, du, dt) = (&self.ramp.value, &self.ramp.slope, t - self.t_in);
        VehicleInputs {
            tau_ext: std::array::from_fn(|g| u.tau_ext[g] + du.tau_ext[g] * dt),
            f0: std::array::from_fn(|j| u.f0[j] + du.f0[j] * dt),
            zr: std::array::from_fn(|j| u.zr[j] + du.zr[j] * dt),
            zr_rate: std::array::from_fn(|j| u.zr_rate[j] + du.zr_rate[j] * dt),
        }
    }

    /// The restart where the inputs changed: a decision if a switching function of the
    /// present mode is negative for them, else a plain restart.
    fn settle_inputs(&mut self, on_event: &mut dyn FnMut(&ModeChange)) -> Result<(), AdvanceError> {
        let seg = self.segment();
        let h = switching(&seg, &self.y, &seg.evaluate(self.t, &self.y));
        if h.iter().any(|&v| v < 0.0) {
            self.decide_now(None, on_event)
        } else {
            self.restart_here();
            Ok(())
        }
    }

    /// Decides the modes at the present after `fired` (None: a restart), with every
    /// function still negative after it decided in turn, books and reports the changes and
    /// restarts the integration.
    pub(super) fn decide_now(
        &mut self,
        fired: Option<Fired>,
        on_event: &mut dyn FnMut(&ModeChange),
    ) -> Result<(), AdvanceError> {
        self.burst.count(self.t)?;
        let mut seg = segment(&self.fixed, self.mode, self.axle, self.t_in, &self.ramp);
        let result = settle(
            &mut seg,
            fired,
            self.t,
            &mut self.y,
            &mut self.tally,
            on_event,
        );
        (self.mode, self.axle) = (seg.mode, seg.axle);
        result.map_err(|e| chattering(e, self.t))?;
        self.restart_here();
        Ok(())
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
        self.peaks.serve(theta);
    }

    /// A new segment of zero length at the present, a new step-size control, and the
    /// present's signals joined to the peaks.
    pub(super) fn restart_here(&mut self) {
        self.seg = Dense::point(self.t, &self.y);
        self.seg_end = 1.0;
        self.seg_event = None;
        self.ctrl = None;
        let (seg, y) = (
            segment(&self.fixed, self.mode, self.axle, self.t_in, &self.ramp),
            self.y,
        );
        let ev = seg.evaluate(self.t, &y);
        self.present.keep(&seg, self.t, &y, ev);
        self.end.keep(&seg, self.t, &y, ev);
        self.peaks.restart(tracked(&ev));
    }

    /// Takes one accepted step from the end of the segment (see [`Vehicle::attempt_step`]),
    /// cut at the first crossing of a switching function in it.
    fn step(&mut self, steps: &mut u64) -> Result<(), AdvanceError> {
        let (ctrl, result) = self.attempt_step(steps);
        self.ctrl = Some(ctrl);
        let (dense, crossing, samples, end) = result?;
        let seg = segment(&self.fixed, self.mode, self.axle, self.t_in, &self.ramp);
        self.end.keep(&seg, dense.t1(), &dense.end(), end);
        self.seg = dense;
        self.seg_end = 1.0;
        self.seg_event = None;
        if let Some((theta, slot)) = crossing {
            self.seg_end = theta;
            self.seg_event = Some(slot);
        }
        self.peaks.on_segment(samples);
        Ok(())
    }

    /// The step of [`Vehicle::step`] with its controller: the accepted segment, the first
    /// crossing on it, the tracked signals' samples at θ = 0, 1/4, 1/2, 3/4, 1 and the
    /// evaluation at its end. The evaluation at its start is the last step's end (`end`).
    ///
    /// On an affine segment ([`affine`]) the step is as long as the error control allows
    /// (the quartics of the switching functions cover all of it, [`quartic_dips`]); a step
    /// longer than [`MAX_STEP`] on which they turn out not to hold (a load near its clamp, a
    /// lifted wheel near its rail) is taken again at [`MAX_STEP`], the bound of every other
    /// segment, where the switching functions are checked at most 0.25 ms apart.
    #[allow(clippy::type_complexity)]
    fn attempt_step(
        &self,
        steps: &mut u64,
    ) -> (
        Controller,
        Result<
            (
                Dense<DIM>,
                Option<(f64, usize)>,
                [[f64; SAMPLES]; TRACKED],
                Evaluation,
            ),
            AdvanceError,
        >,
    ) {
        let t0 = self.seg_t_end();
        let y0 = self.seg.state_at(self.seg_end);
        let seg = self.segment();
        let start = self.end.evaluate(&seg, t0, &y0);
        let mut f = [0.0; DIM];
        seg.derivatives(&y0, &start, &mut f);
        let stop = self.stop_time.map_or(f64::INFINITY, |ts| ts - t0);
        let affine = affine(&seg);
        let on = seg.mode.wheels.map(|w| w.on);
        let h_max = if affine { stop } else { MAX_STEP.min(stop) };
        let tiny = 1e-14 * t0.abs().max(1.0);
        let mut ctrl = self
            .ctrl
            .unwrap_or_else(|| Controller::new(initial_step(&seg, &self.tol, t0, &y0, &f, h_max)));
        let mut take = |ctrl: &mut Controller, h_max: f64| loop {
            if *steps >= self.settings.max_steps_per_advance {
                return Err(AdvanceError::StepLimit {
                    reached: t0,
                    steps: *steps,
                });
            }
            *steps += 1;
            if ctrl.h.min(h_max) < tiny {
                let step = ctrl.h;
                return Err(AdvanceError::StepSizeUnderflow { reached: t0, step });
            }
            if let Attempt::Accepted { dense, .. } =
                ctrl.attempt(&seg, &self.tol, t0, &y0, &f, h_max)
            {
                if dense.end().iter().any(|v| !v.is_finite()) {
                    return Err(AdvanceError::NonFinite { reached: t0 });
                }
                return Ok(dense);
            }
        };
        let before = ctrl;
        let mut dense = match take(&mut ctrl, h_max) {
            Ok(dense) => dense,
            Err(e) => return (ctrl, Err(e)),
        };
        let mut sampled = self.sample(&seg, &dense, &start);
        let mut dips = quartic_dips(&sampled.1, &sampled.3, on).filter(|_| affine);
        if dips.is_none() && dense.h > MAX_STEP {
            ctrl = before;
            dense = match take(&mut ctrl, MAX_STEP.min(stop)) {
                Ok(dense) => dense,
                Err(e) => return (ctrl, Err(e)),
            };
            sampled = self.sample(&seg, &dense, &start);
            dips = quartic_dips(&sampled.1, &sampled.3, on).filter(|_| affine);
        }
        let (end, h, samples, _) = sampled;
        let crossing = first_crossing(&seg, &dense, &h, dips);
        (ctrl, Ok((dense, crossing, samples, end)))
    }

    /// The evaluation at the end of step `dense` of `seg` (from `start`), the switching
    /// functions, the tracked signals and the touch-down functions' parts at θ = i / 4.
    #[allow(clippy::type_complexity)]
    fn sample(
        &self,
        seg: &Segment,
        dense: &Dense<DIM>,
        start: &Evaluation,
    ) -> (Evaluation, Samples, [[f64; SAMPLES]; TRACKED], Touch) {
        let law = ContactLaw {
            kv: seg.frame.params.kv,
            dv: seg.frame.params.dv,
        };
        let mut touch = [[[0.0; 2]; 4]; SAMPLES];
        let y1 = dense.end();
        let end = seg.evaluate(dense.t1(), &y1);
        let mut h = [[0.0; COUNT]; SAMPLES];
        let mut samples = [[0.0; SAMPLES]; TRACKED];
        for i in 0..SAMPLES {
            let mut y = y1;
            let inner;
            let ev = match i {
                0 => {
                    y = dense.r[0];
                    start
                }
                4 => &end,
                _ => {
                    let theta = i as f64 / 4.0;
                    dense.eval(theta, &mut y);
                    inner = seg.evaluate(dense.t0 + theta * dense.h, &y);
                    &inner
                }
            };
            h[i] = switching(seg, &y, ev);
            if seg.mode.wheels.iter().any(|w| !w.on) {
                touch[i] = touch_parts(&law, &ev.support.d, &ev.support.d_rate);
            }
            for (row, value) in samples.iter_mut().zip(tracked(ev)) {
                row[i] = value;
            }
        }
        (end, h, samples, touch)
    }
}

#[cfg(test)]
mod tests;
