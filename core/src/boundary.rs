//! The model boundary: what the FMI glue asks of a model, as the Reference-FMUs keep
//! `model.h` apart from `fmi2Functions.c`.
//!
//! A model is plain data (it is its own FMU state: clone it to save it, serialize it with
//! serde) with start values, get and set through its variable declarations
//! ([`fmu_interface`]), initialization ([`Model::new`]), an advance to a time with every event
//! reported as it happens ([`Model::advance_to`]), its outputs and their derivatives, and the
//! validation of a restored state. The glue (state machine, pointer registry, logging,
//! serialization, panics) is generic over it, so that a second model or a second FMI version
//! plugs in without a copy of the glue.

use fmu_interface::{ModelInterface, Num, Quantities, Rule, ValueError};
use serde::{Deserialize, Serialize, de::DeserializeOwned};
use std::fmt;

/// A model the FMI glue can run.
pub trait Model:
    Quantities<
        Model = Self,
        Params: Clone + fmt::Debug + PartialEq + Serialize + DeserializeOwned,
        Inputs: Copy + fmt::Debug + PartialEq + Serialize + DeserializeOwned,
    > + Clone
    + fmt::Debug
    + Serialize
    + DeserializeOwned
{
    /// The real signals at one instant; [`fmu_interface::Access::Output`] and `Local` index
    /// into them.
    type Reals: AsRef<[f64]> + Clone + fmt::Debug;
    /// What the model reports as it happens inside an advance (logged under `logEvents`).
    type Event: fmt::Display;

    /// The variable declarations and what the model description states besides.
    fn interface() -> &'static ModelInterface<Self>;

    /// Input slopes of zero: the inputs held constant.
    const ZERO_SLOPE: Self::Inputs;

    /// Checks parameters before a model is made of them: every declared rule, and whatever
    /// holds only between parameters.
    fn validate_params(p: &Self::Params) -> Result<(), ValueError>;

    /// The model at time `t0` with `params` and the start inputs `inputs`. `stop_time`, when
    /// given, is a horizon the integration never steps past.
    fn new(
        params: Self::Params,
        inputs: Self::Inputs,
        settings: Settings,
        t0: f64,
        stop_time: Option<f64>,
    ) -> Result<Self, ValueError>;

    fn time(&self) -> f64;
    fn params(&self) -> &Self::Params;
    fn settings(&self) -> &Settings;
    /// The inputs in effect now.
    fn inputs(&self) -> Self::Inputs;

    /// Sets the inputs from now on; the outputs reflect them at once.
    fn set_inputs(&mut self, ramp: &InputRamp<Self::Inputs>) -> Result<(), ValueError>;

    /// Advances to `t` with the inputs `ramp`, passing every event to `on_event` at the time
    /// it happens. On an error the model stays valid at [`Model::time`], where it stopped.
    fn advance_to(
        &mut self,
        t: f64,
        ramp: &InputRamp<Self::Inputs>,
        on_event: &mut dyn FnMut(&Self::Event),
    ) -> Result<(), AdvanceError>;

    /// [`Model::advance_to`], but returning [`Reached::Event`] right after the first event
    /// after the current time and before `t`, at its time ([`Model::time`]); events at the
    /// current time itself (inputs changed there) do not stop it. Going on with `advance_to`
    /// must give the same results, bit for bit, as one uninterrupted advance: the FMI 3.0
    /// glue's early return and intermediate updates rely on it.
    fn advance_to_event(
        &mut self,
        t: f64,
        ramp: &InputRamp<Self::Inputs>,
        on_event: &mut dyn FnMut(&Self::Event),
    ) -> Result<Reached, AdvanceError>;

    /// Every real signal now, in one pass.
    fn reals(&self) -> Self::Reals;

    /// The first time derivative of real signal `signal` now, where it is defined.
    fn derivative(&self, signal: usize) -> Option<f64>;

    /// Checks a deserialized model before it is used, its parameters included (as
    /// [`Model::validate_params`]): a foreign or tampered state is refused.
    fn validate(&self) -> Result<(), ValueError>;

    // Model Exchange: the importer's solver integrates the model. Time, continuous state and
    // inputs are what the importer sets; the model evaluates, and decides its discrete state
    // (the contact modes) at events.

    /// The length of the continuous-state vector.
    const STATES: usize;
    /// A continuous-state vector ([`Model::STATES`] components, zero by default), for
    /// buffers that must not allocate.
    type StateVector: AsRef<[f64]> + AsMut<[f64]> + Default + Copy;

    /// Hands the integration over to the importer: from now on [`Model::advance_to`] is not
    /// called, and time and state may be set.
    fn hand_over_integration(&mut self);

    /// Sets the time (inputs that are ramps are evaluated there); any finite time, since an
    /// importer's solver evaluates ahead and steps back.
    fn set_time(&mut self, t: f64);

    /// The continuous-state vector ([`Model::STATES`] components).
    fn continuous_states(&self) -> &[f64];

    /// Sets the continuous-state vector; `x` has [`Model::STATES`] finite components.
    fn set_continuous_states(&mut self, x: &[f64]);

    /// The time derivative of the continuous-state vector, in the current modes.
    fn derivatives(&self, dx: &mut [f64]);

    /// The event indicators (the interface's `event_indicators` of them): positive while the
    /// current modes are consistent, crossing zero where an event is due.
    fn event_indicators(&self, z: &mut [f64]);

    /// The nominal magnitude of each continuous state, for the importer's error weights.
    fn nominals(&self, n: &mut [f64]);

    /// The directional derivative of [`Model::derivatives`] along the state direction `dx`
    /// and the input direction `du`, in the current modes: the Jacobian times a vector.
    fn directional_derivative(&self, dx: &[f64], du: &Self::Inputs, out: &mut [f64]);

    /// The importer accepted a step at the present time and state (running maxima).
    fn completed_step(&mut self);

    /// At an event: decides the modes for the present time, state and inputs, with the same
    /// decision as [`Model::advance_to`] makes, projecting the state onto the new
    /// constraints; every change goes to `on_event`.
    fn update_discrete_states(
        &mut self,
        on_event: &mut dyn FnMut(&Self::Event),
    ) -> Result<DiscreteUpdate, AdvanceError>;

    /// Input values under their declared rules; slopes need only be finite.
    fn validate_ramp(ramp: &InputRamp<Self::Inputs>) -> Result<(), ValueError> {
        let m = Self::interface();
        m.validate_inputs(&ramp.value)?;
        m.validate_slopes(&ramp.slope)
    }
}

/// The experiment's times under their rules: a finite start, and a finite stop time, when
/// given, not before it.
pub fn check_times(t0: f64, stop_time: Option<f64>) -> Result<(), ValueError> {
    Rule::FINITE.check("startTime", t0)?;
    if let Some(ts) = stop_time {
        Rule::FINITE.check("stopTime", ts)?;
        if ts < t0 {
            return Err(ValueError {
                name: "stopTime".into(),
                value: ts,
                text: None,
                rule: "must not be before startTime".into(),
            });
        }
    }
    Ok(())
}

/// The target `t` of an advance from `now`: finite, not before `now` and not past the stop
/// time.
pub fn check_target(t: f64, now: f64, stop_time: Option<f64>) -> Result<(), AdvanceError> {
    let reason = if t.is_nan() {
        "the target is not a number"
    } else if !t.is_finite() || t < now {
        "the target is before the current time"
    } else if stop_time.is_some_and(|ts| t > ts) {
        "the target is past the stop time"
    } else {
        return Ok(());
    };
    Err(AdvanceError::BadTarget {
        target: t,
        now,
        reason,
    })
}

/// The guard against chattering modes, shared by the models: mode decisions within
/// [`Burst::WIDTH`] of the first of them (s, relative to max(1, |t|)) form one burst, and a
/// burst of more than [`Burst::MAX`] ends the advance with [`AdvanceError::Chattering`]. A
/// physical stick-slip cycle or a bounce takes milliseconds; a burst is the mode logic
/// chattering (a Zeno sequence included).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Burst {
    /// The time of the burst's first decision (NaN before any).
    pub start: f64,
    /// The decisions since.
    pub events: u32,
}

impl Burst {
    pub const WIDTH: f64 = 1e-9;
    pub const MAX: u32 = 32;
    pub const NONE: Burst = Burst {
        start: f64::NAN,
        events: 0,
    };

    /// Counts a decision at `t`: one more of the burst, or the first of a new one.
    pub fn count(&mut self, t: f64) -> Result<(), AdvanceError> {
        // NaN (no burst yet) compares false: a new burst.
        if t - self.start <= Burst::WIDTH * t.abs().max(1.0) {
            self.events = self.events.saturating_add(1);
            if self.events > Burst::MAX {
                return Err(AdvanceError::Chattering {
                    reached: t,
                    since: self.start,
                    events: self.events,
                });
            }
        } else {
            self.start = t;
            self.events = 1;
        }
        Ok(())
    }

    /// A guard some run could have left at time `t` (under Model Exchange, `external`, the
    /// importer may have set the time back): no burst yet, or one that began by then and
    /// ended an advance at the most.
    pub fn is_valid(&self, t: f64, external: bool) -> bool {
        if self.start.is_nan() {
            self.events == 0
        } else {
            (external || self.start <= t) && self.events <= Burst::MAX + 1
        }
    }
}

/// What [`Model::update_discrete_states`] did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DiscreteUpdate {
    /// The continuous states changed (projected onto the new constraints).
    pub states_changed: bool,
    /// The new modes are not yet consistent at this instant: another update is needed
    /// (FMI's `newDiscreteStatesNeeded`).
    pub again: bool,
}

/// Where [`Model::advance_to_event`] stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reached {
    /// The target time.
    Target,
    /// An event before the target, at the model's time.
    Event,
}

/// Inputs that are linear in time from the start of an advance: u(t) = value + slope*(t - t0).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct InputRamp<I> {
    pub value: I,
    pub slope: I,
}

/// Solver settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Settings {
    /// Relative tolerance of the step control (the FMU's `tolerance`).
    pub rel_tol: f64,
    /// Internal steps one `advance_to` may take before it gives up with
    /// [`AdvanceError::StepLimit`]; bounds the time of every call.
    pub max_steps_per_advance: u64,
}

impl Settings {
    const TOLERANCE: Rule = Rule {
        ok: |v| (1e-13..=0.1).contains(&v),
        text: "must lie in [1e-13, 0.1]",
    };

    pub fn validate(&self) -> Result<(), ValueError> {
        Settings::TOLERANCE.check("tolerance", self.rel_tol)?;
        if self.max_steps_per_advance == 0 {
            return Err(ValueError {
                name: "max_steps_per_advance".into(),
                value: 0.0,
                text: None,
                rule: "must be at least 1".into(),
            });
        }
        Ok(())
    }
}

impl Settings {
    /// The internal steps one advance may take: 2,000,000, well under a second of RailDrive's
    /// integration and about 8 s of RailVehicle's (drive groups with J1 = J2 = J3 = 1e-3 and
    /// b12 = b13 = 1e4: 8.4 s measured). Under the fuzz targets (cargo-fuzz compiles
    /// with `cfg(fuzzing)`) a tenth: the address sanitizer and the coverage instrumentation make
    /// an internal step about 12 times slower, and one RailVehicle step to the full limit
    /// would take about 100 s there, past libFuzzer's per-input timeout; with a tenth the
    /// fuzzers reach the step limit's path ten times sooner.
    pub const MAX_STEPS_PER_ADVANCE: u64 = if cfg!(fuzzing) { 200_000 } else { 2_000_000 };
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            rel_tol: 1e-10,
            max_steps_per_advance: Settings::MAX_STEPS_PER_ADVANCE,
        }
    }
}

/// Why an advance stopped short. The model stays valid at the last time it reached.
#[derive(Clone, Debug, PartialEq)]
pub enum AdvanceError {
    /// `t` is before the current time, not finite, or past the stop time.
    BadTarget {
        target: f64,
        now: f64,
        reason: &'static str,
    },
    /// The step limit of [`Settings::max_steps_per_advance`] was reached.
    StepLimit { reached: f64, steps: u64 },
    /// The step size fell below what the time's resolution allows (a stiff or singular case).
    StepSizeUnderflow { reached: f64, step: f64 },
    /// The solution stopped being finite.
    NonFinite { reached: f64 },
    /// The inputs given for the advance are invalid.
    BadInput(ValueError),
    /// The contact modes chatter: too many mode decisions within a burst of each other (at
    /// one instant, when the mode logic finds no consistent assignment, or at ever closer
    /// instants, a Zeno sequence).
    Chattering {
        reached: f64,
        since: f64,
        events: u32,
    },
}

impl fmt::Display for AdvanceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AdvanceError::BadTarget {
                target,
                now,
                reason,
            } => {
                let (now, target) = (Num(*now), Num(*target));
                write!(f, "cannot advance from t = {now} to t = {target}: {reason}")
            }
            AdvanceError::StepLimit { reached, steps } => write!(
                f,
                "internal step limit of {steps} steps reached at t = {}",
                Num(*reached)
            ),
            AdvanceError::StepSizeUnderflow { reached, step } => write!(
                f,
                "step size {} s too small at t = {}",
                Num(*step),
                Num(*reached)
            ),
            AdvanceError::NonFinite { reached } => {
                write!(f, "solution is no longer finite at t = {}", Num(*reached))
            }
            AdvanceError::BadInput(e) => write!(f, "{e}"),
            AdvanceError::Chattering {
                reached,
                since,
                events,
            } => write!(
                f,
                "the contact modes chatter: {events} mode decisions between t = {} and \
                 t = {}, with no consistent assignment that lasts (the inputs' friction \
                 or rolling limits are out of proportion to the drive's forces)",
                Num(*since),
                Num(*reached)
            ),
        }
    }
}

impl std::error::Error for AdvanceError {}
