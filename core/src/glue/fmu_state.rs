//! [`FmuState`]: everything an instance simulates, in one plain-data value that is also what
//! `fmi2GetFMUstate` copies and `fmi2SerializeFMUstate` writes; and its life cycle (set-up,
//! initialization, steps, termination) as safe Rust.

use super::live::Live;
use super::phase::Phase;
use super::{Error, Outcome, Result};
use crate::boundary::{AdvanceError, InputRamp, Model, Reached, Settings};
use fmu_interface::{Access, Num};
use serde::{Deserialize, Serialize};

/// Two times closer than this, relative to max(1, |t|), are the same communication point.
/// Masters compute communication points as `start + n*h` while the FMU adds up the steps, so
/// the two differ by a few rounding errors; anything more is a master error.
pub const TIME_RESOLUTION: f64 = 1e-12;

/// Times that are not finite are never the same: relative to an infinite time, any
/// difference would be a rounding error.
pub fn same_time(a: f64, b: f64) -> bool {
    a.is_finite()
        && b.is_finite()
        && (a - b).abs() <= TIME_RESOLUTION * a.abs().max(b.abs()).max(1.0)
}

/// What `fmi2SetupExperiment` said (or the defaults, if it was not called).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Experiment {
    /// Relative tolerance of the internal solver.
    pub tolerance: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
}

/// Why the last `fmi2DoStep` returned `fmi2Discard`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Failure {
    /// The simulation cannot go on from where it stopped (`fmi2Terminated` is true); a step
    /// limit, in contrast, can be retried with a shorter communication step.
    pub terminal: bool,
}

/// The FMI 2.0 interface an instance was instantiated for (`fmuType`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

impl Interface {
    pub fn name(self) -> &'static str {
        match self {
            Interface::CoSimulation => "co-simulation",
            Interface::ModelExchange => "model exchange",
        }
    }
}

/// The state of one simulation: FMI phase, experiment, parameters, inputs, model.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct FmuState<M: Model> {
    pub phase: Phase,
    pub experiment: Experiment,
    /// Set before initialization; after it, equal to the model's.
    pub params: M::Params,
    /// The inputs at the current time and their first derivatives: the ramp every step uses.
    pub ramp: InputRamp<M::Inputs>,
    /// The simulated model, from `fmi2ExitInitializationMode` on.
    pub model: Live<M>,
    pub failure: Option<Failure>,
    /// Co-simulation or model exchange: which state machine the phase follows.
    pub interface: Interface,
}

impl<M: Model> Default for FmuState<M> {
    /// The state after `fmi2Instantiate` or `fmi2Reset`: the start values, not yet initialized.
    fn default() -> Self {
        let m = M::interface();
        FmuState {
            phase: Phase::Instantiated,
            experiment: Experiment {
                tolerance: m.experiment.tolerance,
                start_time: m.experiment.start_time,
                stop_time: None,
            },
            params: (m.default_params)(),
            ramp: InputRamp {
                value: (m.default_inputs)(),
                slope: M::ZERO_SLOPE,
            },
            model: Live::default(),
            failure: None,
            interface: Interface::CoSimulation,
        }
    }
}

/// The first output or local among the real signals `reals` of a model `M` whose value is
/// not finite, with the value; the table is searched only for a name.
pub fn non_finite_output<M: Model>(reals: &M::Reals) -> Option<(&'static str, f64)> {
    let (signal, x) = reals
        .as_ref()
        .iter()
        .enumerate()
        .find(|(_, x)| !x.is_finite())?;
    let name = M::interface()
        .variables
        .iter()
        .find_map(|v| match v.access {
            Access::Output(s) | Access::Local(s) if s == signal => Some(v.name),
            _ => None,
        });
    Some((name.unwrap_or("(an internal signal)"), *x))
}

impl<M: Model> FmuState<M> {
    /// The state after `fmi2Instantiate` or `fmi2Reset` of an instance for `interface`.
    pub fn new(interface: Interface) -> Self {
        FmuState {
            interface,
            ..FmuState::default()
        }
    }

    /// Refuses a function of the other interface than the instance's.
    pub fn require(&self, interface: Interface) -> Result<()> {
        if self.interface == interface {
            return Ok(());
        }
        Err(Error(format!(
            "illegal call: a function of {}, but the instance was instantiated for {}",
            interface.name(),
            self.interface.name()
        )))
    }

    /// Refuses a saved state `other` (the argument `what`) of the other interface.
    pub fn check_same_interface(&self, other: &Self, what: &str) -> Result<()> {
        if other.interface == self.interface {
            return Ok(());
        }
        Err(Error(format!(
            "{what} was saved by an instance for {}; this instance is for {}",
            other.interface.name(),
            self.interface.name()
        )))
    }

    /// The solver settings of this experiment.
    pub fn settings(&self) -> Settings {
        Settings {
            rel_tol: self.experiment.tolerance,
            ..Settings::default()
        }
    }

    /// The current simulation time.
    pub fn time(&self) -> f64 {
        self.model
            .as_ref()
            .map_or(self.experiment.start_time, M::time)
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<()> {
        if !start_time.is_finite() {
            return Err(Error(format!(
                "startTime = {} must be a finite number",
                Num(start_time)
            )));
        }
        if let Some(stop) = stop_time
            && (!stop.is_finite() || stop < start_time)
        {
            return Err(Error(format!(
                "stopTime = {} must be a finite number >= startTime = {}",
                Num(stop),
                Num(start_time)
            )));
        }
        let tolerance = tolerance.unwrap_or(M::interface().experiment.tolerance);
        let settings = Settings {
            rel_tol: tolerance,
            ..self.settings()
        };
        settings.validate().map_err(|e| Error(format!("{e}")))?;
        self.experiment = Experiment {
            tolerance,
            start_time,
            stop_time,
        };
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) {
        self.phase = Phase::InitializationMode;
    }

    /// A model at the start of the experiment with the parameters and inputs set so far.
    pub fn initial_model(&self) -> Result<M> {
        M::validate_params(&self.params).map_err(|e| Error(format!("parameter {e}")))?;
        let e = &self.experiment;
        M::new(
            self.params.clone(),
            self.ramp.value,
            self.settings(),
            e.start_time,
            e.stop_time,
        )
        .map_err(|e| Error(format!("{e}")))
    }

    /// Validates the parameters and starts the model; on an error the instance stays in
    /// initialization mode, so the importer can correct the values.
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        let mut model = self
            .initial_model()
            .map_err(|Error(e)| Error(format!("{e}; the instance stays in initialization mode")))?;
        self.phase = match self.interface {
            Interface::CoSimulation => Phase::StepComplete,
            Interface::ModelExchange => {
                model.hand_over_integration();
                Phase::EventMode
            }
        };
        self.model = Live::new(Some(model));
        Ok(())
    }

    pub fn terminate(&mut self) {
        self.phase = Phase::Terminated;
    }

    /// `fmi2DoStep`: advances from the current time to `t + h` with the current input ramp,
    /// passing every mode change to `on_event`.
    pub fn do_step(
        &mut self,
        t: f64,
        h: f64,
        on_event: &mut dyn FnMut(&M::Event),
    ) -> Result<Outcome> {
        let target = self.step_target(t, h)?;
        self.advance(target, false, on_event)
            .map(|(outcome, _)| outcome)
    }

    /// The time a step from `t` by `h` ends at, after every check of its arguments; an error
    /// changes nothing.
    pub fn step_target(&self, t: f64, h: f64) -> Result<f64> {
        let Some(model) = self.model.as_ref() else {
            return Err(Error(
                "the instance has no model; initialize it first".into(),
            ));
        };
        let now = model.time();
        if !(h > 0.0 && h.is_finite()) {
            return Err(Error(format!(
                "communicationStepSize = {h} must be a finite number > 0",
                h = Num(h)
            )));
        }
        if !same_time(t, now) {
            return Err(Error(format!(
                "currentCommunicationPoint = {t} is not the instance's current time {now}",
                t = Num(t),
                now = Num(now)
            )));
        }
        let mut target = t + h;
        if !target.is_finite() {
            return Err(Error(format!(
                "the step from {t} by {h} overflows the time range",
                t = Num(t),
                h = Num(h)
            )));
        }
        if let Some(stop) = self.experiment.stop_time {
            if target > stop && !same_time(target, stop) {
                return Err(Error(format!(
                    "the step from {t} by {h} to {target} would pass stopTime = {stop}",
                    t = Num(t),
                    h = Num(h),
                    target = Num(target),
                    stop = Num(stop)
                )));
            }
            // A target a rounding error past the stop time is the stop time.
            target = target.min(stop);
        }
        if target <= now {
            return Err(Error(format!(
                "communicationStepSize = {h} is below the time resolution at t = {now}",
                h = Num(h),
                now = Num(now)
            )));
        }
        Ok(target)
    }

    /// Advances the model to `target` (checked by [`Self::step_target`]) with the current
    /// input ramp; with `stop_at_event`, only up to the first event after the current time
    /// ([`Model::advance_to_event`]). A failure is a discard, as `fmi2DoStep` reports it.
    pub fn advance(
        &mut self,
        target: f64,
        stop_at_event: bool,
        on_event: &mut dyn FnMut(&M::Event),
    ) -> Result<(Outcome, Reached)> {
        let Some(model) = self.model.as_mut() else {
            return Err(Error(
                "the instance has no model; initialize it first".into(),
            ));
        };
        let result = if stop_at_event {
            model.advance_to_event(target, &self.ramp, on_event)
        } else {
            model
                .advance_to(target, &self.ramp, on_event)
                .map(|()| Reached::Target)
        };
        // Wherever the model stopped, the ramp's value is now the input there.
        self.ramp.value = model.inputs();
        // A finite state can still give outputs that overflow (E_kinetic = J w^2 / 2, dense
        // output between step ends): they would be garbage, so the step cannot go on either.
        // (The signals computed here are what the master reads next.)
        let (why, terminal) = match result {
            Ok(reached) => match self.model.signals().and_then(non_finite_output::<M>) {
                None => return Ok((Outcome::Ok, reached)),
                Some((name, x)) => (
                    format!("output {name} = {x} is not finite (overflow)"),
                    true,
                ),
            },
            Err(e @ (AdvanceError::BadTarget { .. } | AdvanceError::BadInput(_))) => {
                return Err(Error(format!("{e}")));
            }
            Err(e) => (format!("{e}"), !matches!(e, AdvanceError::StepLimit { .. })),
        };
        self.failure = Some(Failure { terminal });
        self.phase = Phase::StepFailed;
        let next = if terminal {
            "the simulation cannot go on (fmi2Terminated is true)"
        } else {
            "restore an earlier FMU state and retry with a shorter communication step"
        };
        Ok((
            Outcome::Discard(format!(
                "the step to {} stopped at t = {}: {why}; {next}",
                Num(target),
                Num(self.time())
            )),
            Reached::Target,
        ))
    }

    /// `fmi2Terminated`: the simulation cannot go on.
    pub fn terminated(&self) -> bool {
        self.phase == Phase::Terminated || self.failure.is_some_and(|f| f.terminal)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::variables::{DEFAULT_EXPERIMENT, RAILDRIVE};

    type FmuState = super::FmuState<crate::model::Drive>;

    fn stepping() -> FmuState {
        let mut s = FmuState::default();
        s.setup_experiment(None, 0.0, Some(1.0)).unwrap();
        s.enter_initialization_mode();
        s.exit_initialization_mode().unwrap();
        s
    }

    fn step(s: &mut FmuState, t: f64, h: f64) -> Result<Outcome> {
        s.do_step(t, h, &mut |_| {})
    }

    #[test]
    fn setup_experiment_checks_its_arguments() {
        let mut s = FmuState::default();
        assert!(s.setup_experiment(None, f64::NAN, None).is_err());
        assert!(s.setup_experiment(None, 1.0, Some(0.5)).is_err());
        assert!(s.setup_experiment(Some(-1e-6), 0.0, None).is_err());
        assert!(s.setup_experiment(Some(f64::NAN), 0.0, None).is_err());
        assert_eq!(
            s.experiment.tolerance, DEFAULT_EXPERIMENT.tolerance,
            "nothing was changed"
        );
        s.setup_experiment(Some(1e-8), 2.0, Some(3.0)).unwrap();
        assert_eq!(
            s.experiment,
            Experiment {
                tolerance: 1e-8,
                start_time: 2.0,
                stop_time: Some(3.0)
            }
        );
        assert_eq!(s.settings().rel_tol, 1e-8);
    }

    #[test]
    fn invalid_parameters_keep_initialization_mode() {
        let mut s = FmuState::default();
        s.enter_initialization_mode();
        s.params.fk_ratio = 1.5;
        let Error(e) = s.exit_initialization_mode().unwrap_err();
        assert!(e.contains("fk_ratio = 1.5") && e.contains("(0, 1]"), "{e}");
        assert_eq!(s.phase, Phase::InitializationMode);
        assert!(s.model.is_none());
        s.params.fk_ratio = 0.6;
        s.exit_initialization_mode().unwrap();
        assert_eq!(s.phase, Phase::StepComplete);
    }

    #[test]
    fn do_step_checks_its_arguments_and_changes_nothing_when_refusing() {
        let mut s = stepping();
        for (t, h, why) in [
            (0.0, 0.0, "communicationStepSize"),
            (0.0, -0.1, "communicationStepSize"),
            (0.0, f64::NAN, "communicationStepSize"),
            (0.1, 0.1, "current time"),
            (f64::INFINITY, 0.1, "current time"),
            (0.0, 1.5, "stopTime"),
        ] {
            let Error(e) = step(&mut s, t, h).unwrap_err();
            assert!(e.contains(why), "{e}");
            assert_eq!(s.time(), 0.0);
            assert_eq!(s.phase, Phase::StepComplete);
        }
        assert_eq!(step(&mut s, 0.0, 0.25).unwrap(), Outcome::Ok);
        assert_eq!(s.time(), 0.25);
    }

    #[test]
    fn outputs_that_overflow_end_the_simulation() {
        // The state stays finite, but w1^2 in E_kinetic = J w^2 / 2 overflows.
        let mut s = FmuState::default();
        s.enter_initialization_mode();
        (s.params.j1, s.params.j2, s.params.j3) = (1e-3, 1e-3, 1e-3);
        (s.params.b12, s.params.b13, s.params.motor_b) = (0.0, 0.0, 0.0);
        s.ramp.value.tau_ext = 1e152;
        s.exit_initialization_mode().unwrap();
        let Outcome::Discard(why) = step(&mut s, 0.0, 1.0).unwrap() else {
            panic!("an infinite output was reported as a successful step")
        };
        eprintln!("{why}");
        assert!(why.contains("is not finite (overflow)"), "{why}");
        assert!(s.terminated());
    }

    #[test]
    fn outputs_that_are_not_finite_are_refused_not_read() {
        // The fuzzer's case: the step is discarded where the solution stopped being finite.
        let mut s = FmuState::default();
        s.setup_experiment(Some(1e-6), 0.0, Some(30.0)).unwrap();
        s.enter_initialization_mode();
        s.params.r3 = 0.502;
        s.ramp.value.tau_ext = 6.7039039649712985e156;
        s.ramp.slope.p2 = -1000.0;
        s.exit_initialization_mode().unwrap();
        assert!(matches!(step(&mut s, 0.0, 2.0), Ok(Outcome::Discard(_))));
        let e_motor = RAILDRIVE.by_name("E_motor").unwrap().0;
        let Error(e) = s.get_reals(&[e_motor], &mut [0.0]).unwrap_err();
        assert!(
            e.contains("E_motor = -inf at t = ") && e.contains("is not finite"),
            "{e}"
        );
    }

    #[test]
    fn a_step_past_the_largest_time_is_refused() {
        let mut s = FmuState::default();
        s.setup_experiment(None, f64::MAX, None).unwrap();
        s.enter_initialization_mode();
        s.exit_initialization_mode().unwrap();
        let Error(e) = step(&mut s, f64::MAX, f64::MAX).unwrap_err();
        assert!(e.contains("overflows the time range"), "{e}");
    }

    #[test]
    fn communication_points_may_differ_by_rounding_only() {
        let mut s = stepping();
        let mut t = 0.0;
        // 0.1 + 0.2 != 0.3: a master that computes n*h meets an FMU that added the steps.
        for n in 1..=10 {
            let next = n as f64 * 0.1;
            step(&mut s, t, next - t).unwrap();
            t = next;
        }
        assert!(same_time(s.time(), 1.0));
        assert!(
            step(&mut s, 1.0 - 1e-9, 1e-9).is_err(),
            "1e-9 off is not a rounding error"
        );
        assert!(!same_time(1.0, 1.0 + 1e-10));
    }

    #[test]
    fn a_step_to_the_stop_time_within_rounding_ends_on_it() {
        let mut s = stepping();
        step(&mut s, 0.0, 0.7).unwrap();
        step(&mut s, 0.7, 0.30000000000000004).unwrap();
        assert_eq!(s.time(), 1.0);
    }

    #[test]
    fn a_step_the_solver_cannot_finish_is_discarded_where_it_stopped() {
        let mut s = FmuState::default();
        s.enter_initialization_mode();
        s.ramp.value.tau_ext = 1e300; // the solution overflows
        s.exit_initialization_mode().unwrap();
        let Outcome::Discard(why) = step(&mut s, 0.0, 1.0).unwrap() else {
            panic!("not discarded")
        };
        assert!(why.contains("stopped at"), "{why}");
        assert_eq!(s.phase, Phase::StepFailed);
        assert!(s.terminated());
        assert!(s.time() < 1.0);
    }
}
