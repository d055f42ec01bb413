//! The model-exchange operations of an [`FmuState`], as safe Rust, shared by the FMI 2.0 and
//! FMI 3.0 glue: the phases of the event iteration, time and continuous states set by the
//! importer, derivatives, event indicators, nominals and directional derivatives, with the
//! checks of their arguments (named in each version's words, [`ArgNames`]). Every call checks
//! before it changes anything, so a refused call changes nothing.

use super::fmu_state::FmuState;
use super::phase::{EVALUABLE, Phase};
use super::{Error, Outcome, Result};
use crate::boundary::{AdvanceError, Model};
use fmu_interface::{Access, Num};

/// What `fmi2NewDiscreteStates` reports (the fields of `fmi2EventInfo`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub values_of_continuous_states_changed: bool,
}

/// The names of the model-exchange arguments in one FMI version's words, for messages.
pub struct ArgNames {
    pub n_states: &'static str,
    pub n_indicators: &'static str,
    pub states: &'static str,
    pub unknowns: &'static str,
    pub knowns: &'static str,
    pub seed: &'static str,
}

pub const FMI2_ARGS: ArgNames = ArgNames {
    n_states: "nx",
    n_indicators: "ni",
    states: "x",
    unknowns: "vUnknown_ref",
    knowns: "vKnown_ref",
    seed: "dvKnown",
};

pub const FMI3_ARGS: ArgNames = ArgNames {
    n_states: "nContinuousStates",
    n_indicators: "nEventIndicators",
    states: "continuousStates",
    unknowns: "unknowns",
    knowns: "knowns",
    seed: "seed",
};

/// Checks that an array argument has the length the model declares.
fn check_len(what: &str, n: usize, expected: usize, of: &str) -> Result<()> {
    if n == expected {
        Ok(())
    } else {
        Err(Error(format!(
            "{what} = {n} is not the number of {of}, {expected}"
        )))
    }
}

impl<M: Model> FmuState<M> {
    fn exchange_model(&mut self) -> Result<&mut M> {
        self.model
            .as_mut()
            .ok_or_else(|| Error("the instance has no model; initialize it first".into()))
    }

    pub fn enter_event_mode(&mut self) {
        self.phase = Phase::EventMode;
    }

    pub fn enter_continuous_time_mode(&mut self) {
        self.phase = Phase::ContinuousTimeMode;
    }

    /// `fmi2NewDiscreteStates`: the model decides its modes at the present. When the modes
    /// cannot be decided (they chatter), the simulation must end: `terminateSimulation`, with
    /// the reason as a discard.
    pub fn new_discrete_states(
        &mut self,
        on_event: &mut dyn FnMut(&M::Event),
    ) -> Result<(Outcome, EventInfo)> {
        let model = self.exchange_model()?;
        match model.update_discrete_states(on_event) {
            Ok(u) => Ok((
                Outcome::Ok,
                EventInfo {
                    new_discrete_states_needed: u.again,
                    terminate_simulation: false,
                    values_of_continuous_states_changed: u.states_changed,
                },
            )),
            Err(e @ AdvanceError::Chattering { .. }) => Ok((
                Outcome::Discard(format!("{e}; terminateSimulation is true")),
                EventInfo {
                    terminate_simulation: true,
                    ..EventInfo::default()
                },
            )),
            Err(e) => Err(Error(format!("{e}"))),
        }
    }

    /// `fmi2CompletedIntegratorStep`: the importer accepted the present state.
    pub fn completed_integrator_step(&mut self) -> Result<()> {
        self.exchange_model()?.completed_step();
        Ok(())
    }

    pub fn set_time(&mut self, t: f64) -> Result<()> {
        if !t.is_finite() {
            return Err(Error(format!("time = {} must be a finite number", Num(t))));
        }
        self.exchange_model()?.set_time(t);
        Ok(())
    }

    pub fn set_continuous_states(&mut self, x: &[f64], a: &ArgNames) -> Result<()> {
        check_len(a.n_states, x.len(), M::STATES, "continuous states")?;
        if let Some((k, v)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(Error(format!(
                "{}[{k}] = {v} ({}) is invalid: must be a finite number",
                a.states,
                state_name::<M>(k)
            )));
        }
        self.exchange_model()?.set_continuous_states(x);
        Ok(())
    }

    pub fn get_continuous_states(&self, out: &mut [f64], a: &ArgNames) -> Result<()> {
        check_len(a.n_states, out.len(), M::STATES, "continuous states")?;
        self.with_model(|m| {
            out.copy_from_slice(m.continuous_states());
            Ok(())
        })
    }

    /// `fmi2GetDerivatives`; a derivative that is not finite (the state overflowed) is an
    /// error, never a value.
    pub fn get_derivatives(&self, out: &mut [f64], a: &ArgNames) -> Result<()> {
        check_len(a.n_states, out.len(), M::STATES, "continuous states")?;
        self.with_model(|m| {
            m.derivatives(out);
            Ok(())
        })?;
        match out.iter().position(|v| !v.is_finite()) {
            None => Ok(()),
            Some(k) => Err(Error(format!(
                "der({}) = {} at t = {} is not finite: the state overflowed",
                state_name::<M>(k),
                out[k],
                Num(self.time())
            ))),
        }
    }

    pub fn get_event_indicators(&self, out: &mut [f64], a: &ArgNames) -> Result<()> {
        check_len(
            a.n_indicators,
            out.len(),
            M::interface().event_indicators,
            "event indicators",
        )?;
        self.with_model(|m| {
            m.event_indicators(out);
            Ok(())
        })?;
        // As with the derivatives: a value that is not finite is an error, never a value.
        match out.iter().position(|v| !v.is_finite()) {
            None => Ok(()),
            Some(k) => Err(Error(format!(
                "event indicator {} = {} at t = {} is not finite: the state overflowed",
                k + 1,
                out[k],
                Num(self.time())
            ))),
        }
    }

    pub fn get_nominals(&self, out: &mut [f64], a: &ArgNames) -> Result<()> {
        check_len(a.n_states, out.len(), M::STATES, "continuous states")?;
        self.with_model(|m| {
            m.nominals(out);
            Ok(())
        })
    }

    /// `fmi2GetDirectionalDerivative`: the derivatives `unknowns` (value references of
    /// `der(...)` variables) along the seed `seed` of the `knowns` (continuous states and
    /// inputs), in the current modes. Every reference is checked before anything is computed.
    pub fn get_directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
        a: &ArgNames,
    ) -> Result<()> {
        if !EVALUABLE.contains(&self.phase) {
            return Err(Error(format!(
                "illegal call sequence: not allowed in the {} state",
                self.phase.name()
            )));
        }
        let m = M::interface();
        let states = m.continuous_states();
        let mut dx = M::StateVector::default();
        let mut du = M::ZERO_SLOPE;
        for (&vr, &s) in knowns.iter().zip(seed) {
            if !s.is_finite() {
                return Err(Error(format!(
                    "{} = {s} (value reference {vr}) is invalid: must be a finite number",
                    a.seed
                )));
            }
            if let Some(k) = states.iter().position(|&(state, _)| state == vr) {
                dx.as_mut()[k] += s;
                continue;
            }
            match m.by_reference(vr).map(|v| &v.access) {
                Some(Access::Input(f)) => *(f.slot)(&mut du) += s,
                _ => {
                    return Err(Error(format!(
                        "{} {vr} is not a continuous state or an input{}",
                        a.knowns,
                        named::<M>(vr)
                    )));
                }
            }
        }
        let mut picks = Vec::with_capacity(unknowns.len());
        for &vr in unknowns {
            match m.by_reference(vr).map(|v| &v.access) {
                Some(Access::Derivative { state, .. }) => picks.push(*state),
                _ => {
                    return Err(Error(format!(
                        "{} {vr} is not a state derivative (der(...)): the FMU \
                         provides the directional derivatives of the state derivatives{}",
                        a.unknowns,
                        named::<M>(vr)
                    )));
                }
            }
        }
        let mut df = M::StateVector::default();
        self.with_model(|model| {
            model.directional_derivative(dx.as_ref(), &du, df.as_mut());
            Ok(())
        })?;
        for (slot, &k) in out.iter_mut().zip(&picks) {
            *slot = df.as_ref()[k];
        }
        match out.iter().position(|v| !v.is_finite()) {
            None => Ok(()),
            Some(i) => Err(Error(format!(
                "the directional derivative of {} = {} at t = {} is not finite: the state \
                 overflowed",
                named::<M>(unknowns[i])
                    .trim_start()
                    .trim_start_matches('(')
                    .trim_end_matches(')'),
                out[i],
                Num(self.time())
            ))),
        }
    }
}

/// The name of continuous state `k`, for messages.
fn state_name<M: Model>(k: usize) -> &'static str {
    let m = M::interface();
    m.continuous_states()
        .get(k)
        .map_or("?", |&(vr, _)| m.variables[vr as usize].name)
}

/// " (name)" of a value reference, if it is one.
fn named<M: Model>(vr: u32) -> String {
    M::interface().by_reference(vr).map_or_else(
        || " (unknown value reference)".into(),
        |v| format!(" ({})", v.name),
    )
}
