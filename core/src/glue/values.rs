//! Getting and setting variables by value reference, with FMI 2.0's type and causality rules,
//! through the model's variable declarations ([`fmu_interface::Access`]).
//!
//! Sets are all-or-nothing: every value of a call is checked on a copy before any is applied.
//! A set of an input resets that input's derivative to zero: a master that interpolates calls
//! `fmi2SetRealInputDerivatives` after `fmi2SetReal`, and one that does not gets inputs that
//! are constant over the step, rather than a slope left over from an earlier step.

use super::fmu_state::FmuState;
use super::phase::Phase;
use super::{Error, Result};
use crate::boundary::{InputRamp, Model};
use fmu_interface::{Access, Causality, FmiType, Num, Variable};
use std::cell::OnceCell;
use std::ffi::CString;

/// Under the test-only feature `panic-probe` (never in the shipped FMU), the value reference
/// whose look-up panics: no input makes the FMU panic, so the test of its panic boundary
/// (`tests/fmi_panic.rs`) needs a trigger, deep inside every function that takes references.
#[cfg(feature = "panic-probe")]
pub const PANIC_PROBE: u32 = 0xDEAD;

/// The variable behind `vr`, which must have type `ty` (Integer accepts Enumeration).
#[inline]
fn variable<M: Model>(vr: u32, ty: FmiType) -> Result<&'static Variable<M>> {
    #[cfg(feature = "panic-probe")]
    if vr == PANIC_PROBE {
        panic!("panic probe: value reference {vr}");
    }
    match M::interface().by_reference(vr) {
        Some(v) if v.fmi_type() == ty => Ok(v),
        Some(v) if ty == FmiType::Integer && v.fmi_type() == FmiType::Enumeration => Ok(v),
        _ => Err(wrong_reference::<M>(vr, ty)),
    }
}

/// Why `vr` is not a variable of type `ty`. (Out of line: the look-up above is in every
/// get and set.)
#[cold]
#[inline(never)]
fn wrong_reference<M: Model>(vr: u32, ty: FmiType) -> Error {
    match M::interface().by_reference(vr) {
        None => Error(format!("unknown value reference {vr}")),
        Some(v) => Error(format!(
            "{} (value reference {vr}) is of type {}, not {}",
            v.name,
            v.fmi_type().name(),
            ty.name()
        )),
    }
}

/// The model `get` made because a computed variable was asked for.
fn computed<M>(model: Option<&M>) -> &M {
    model.expect("get() makes the model for outputs and locals")
}

fn pairs<'a, T: Copy>(vrs: &'a [u32], values: &'a [T]) -> impl Iterator<Item = (u32, T)> + 'a {
    vrs.iter().copied().zip(values.iter().copied())
}

impl<M: Model> FmuState<M> {
    /// Runs `f` on the model as outputs see it now: after initialization the model itself,
    /// which has the inputs set since the last step (see `set`); in initialization mode one
    /// made from the values set so far, and not kept. (No `Cow` here: moving one copies a
    /// whole model on every call.)
    pub(super) fn with_model<R>(&self, f: impl FnOnce(&M) -> Result<R>) -> Result<R> {
        match self.model.as_ref() {
            Some(model) => f(model),
            None => f(&self
                .initial_model()
                .map_err(|Error(e)| Error(format!("cannot compute the outputs: {e}")))?),
        }
    }

    /// Makes `ramp` the instance's input ramp; a running model takes it at once, so that
    /// outputs with direct feedthrough show it before the next step.
    fn apply_ramp(&mut self, ramp: InputRamp<M::Inputs>) -> Result<()> {
        if let Some(model) = self.model.as_mut() {
            model
                .set_inputs(&ramp)
                .map_err(|e| Error(format!("input {e}")))?;
        }
        self.ramp = ramp;
        Ok(())
    }

    /// Reads through `read` each variable of `vrs` (all of type `ty`) into `out`, with the
    /// model of [`Self::with_model`]; in initialization mode that one is made only if a
    /// computed variable is asked for.
    fn get<T>(
        &self,
        vrs: &[u32],
        out: &mut [T],
        ty: FmiType,
        read: impl Fn(&FmuState<M>, &Access<M>, Option<&M>) -> T,
    ) -> Result<()> {
        let mut read_all = |model: Option<&M>| -> Result<()> {
            for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
                *slot = read(self, &variable::<M>(*vr, ty)?.access, model);
            }
            Ok(())
        };
        let computed = |vr: &u32| {
            M::interface()
                .by_reference(*vr)
                .is_some_and(Variable::is_computed)
        };
        if self.model.is_none() && !vrs.iter().any(computed) {
            return read_all(None);
        }
        self.with_model(|model| read_all(Some(model)))
    }

    /// Reals; a value that is not finite (an output of a simulation that overflowed, after
    /// fmi2DoStep returned fmi2Discard) is an error, never a value.
    pub fn get_reals(&self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        // A master reads many outputs at once: all of them are computed in one pass, once
        // per state of a running model (`Live`), once per call in initialization mode.
        let made = OnceCell::new();
        let derivatives = OnceCell::new();
        self.get(vrs, out, FmiType::Real, |s, access, model| match access {
            Access::Parameter(f) => (f.get)(&s.params),
            Access::Input(f) => (f.get)(&s.ramp.value),
            Access::Output(i) | Access::Local(i) => match s.model.signals() {
                Some(signals) => signals.as_ref()[*i],
                None => made.get_or_init(|| computed(model).reals()).as_ref()[*i],
            },
            Access::State(i) => computed(model).continuous_states()[*i],
            Access::Derivative { state, .. } => derivatives
                .get_or_init(|| {
                    let mut dx = M::StateVector::default();
                    computed(model).derivatives(dx.as_mut());
                    dx
                })
                .as_ref()[*state],
            _ => unreachable!("only the accesses above are of type Real"),
        })?;
        self.finite(vrs, out, "")
    }

    /// Checks that every value read is finite; `der` wraps the name (derivatives).
    fn finite(&self, vrs: &[u32], values: &[f64], der: &str) -> Result<()> {
        match vrs.iter().zip(values).find(|(_, x)| !x.is_finite()) {
            None => Ok(()),
            Some((vr, x)) => Err(Error(format!(
                "{der}{}{} = {x} at t = {} is not finite: the simulation overflowed",
                M::interface().variables[*vr as usize].name,
                if der.is_empty() { "" } else { ")" },
                Num(self.time())
            ))),
        }
    }

    pub fn get_integers(&self, vrs: &[u32], out: &mut [i32]) -> Result<()> {
        self.get(
            vrs,
            out,
            FmiType::Integer,
            |s, access, model| match access {
                Access::EnumParameter { get, .. } | Access::IntegerParameter { get, .. } => {
                    get(&s.params)
                }
                Access::IntegerOutput(get) => get(computed(model)),
                _ => unreachable!("only the accesses above are of type Integer"),
            },
        )
    }

    pub fn get_booleans(&self, vrs: &[u32], out: &mut [bool]) -> Result<()> {
        self.get(
            vrs,
            out,
            FmiType::Boolean,
            |_, access, model| match access {
                Access::BooleanOutput(get) => get(computed(model)),
                _ => unreachable!("only the accesses above are of type Boolean"),
            },
        )
    }

    /// Checks that `v` may be set in the current phase.
    fn settable(&self, v: &Variable<M>) -> Result<()> {
        match (v.causality(), self.phase) {
            (Causality::Parameter, Phase::Instantiated | Phase::InitializationMode) => Ok(()),
            (Causality::Parameter, _) => Err(Error(format!(
                "parameter {} has variability fixed: it cannot be set after \
                 fmi2ExitInitializationMode",
                v.name
            ))),
            (Causality::Input, _) => Ok(()),
            (Causality::Output | Causality::Local, _) => Err(Error(format!(
                "{} is computed by the FMU (causality {}): only parameters and inputs can be set",
                v.name,
                v.causality().name()
            ))),
        }
    }

    /// Applies `values` to copies of the parameters and inputs; commits only if all are valid.
    fn set<T: Copy>(
        &mut self,
        vrs: &[u32],
        values: &[T],
        ty: FmiType,
        mut write: impl FnMut(&Variable<M>, T, &mut M::Params, &mut InputRamp<M::Inputs>) -> Result<()>,
    ) -> Result<()> {
        let mut params = self.params.clone();
        let mut ramp = self.ramp;
        for (vr, x) in pairs(vrs, values) {
            let v = variable::<M>(vr, ty)?;
            self.settable(v)?;
            write(v, x, &mut params, &mut ramp)?;
        }
        // A running model checks the inputs it is given (apply_ramp); before it exists, the
        // declared rules are checked here.
        if self.model.is_none() {
            M::interface()
                .validate_inputs(&ramp.value)
                .map_err(|e| Error(format!("input {e}")))?;
        }
        self.apply_ramp(ramp)?;
        self.params = params;
        Ok(())
    }

    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        self.set(vrs, values, FmiType::Real, |v, x, params, ramp| {
            if !x.is_finite() {
                return Err(Error(format!(
                    "{} = {x} is invalid: must be a finite number",
                    v.name
                )));
            }
            match &v.access {
                Access::Parameter(f) => *(f.slot)(params) = x,
                Access::Input(f) => {
                    *(f.slot)(&mut ramp.value) = x;
                    *(f.slot)(&mut ramp.slope) = 0.0;
                }
                _ => unreachable!("settable() admits only parameters and inputs"),
            }
            Ok(())
        })
    }

    pub fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        self.set(vrs, values, FmiType::Integer, |v, x, params, _| {
            let rule = match &v.access {
                Access::EnumParameter { ty, set, .. } if set(params, x) => return Ok(()),
                Access::EnumParameter { ty, .. } => ty.choices(),
                Access::IntegerParameter { min, max, set, .. } if (*min..=*max).contains(&x) => {
                    set(params, x);
                    return Ok(());
                }
                Access::IntegerParameter { min, max, .. } => {
                    format!("an integer in [{min}, {max}]")
                }
                _ => unreachable!("settable() admits only parameters of type Integer here"),
            };
            Err(Error(format!(
                "{} = {x} is invalid: must be {rule}",
                v.name
            )))
        })
    }

    /// There is no settable Boolean: this only reports why a set is refused.
    pub fn set_booleans(&mut self, vrs: &[u32], values: &[bool]) -> Result<()> {
        self.set(vrs, values, FmiType::Boolean, |_, _, _, _| {
            unreachable!("no settable Boolean")
        })
    }

    /// `fmi2SetRealInputDerivatives`: first-order derivatives of inputs.
    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<()> {
        let mut slope = self.ramp.slope;
        for ((vr, order), x) in vrs.iter().zip(orders).zip(values) {
            let v = variable::<M>(*vr, FmiType::Real)?;
            let Access::Input(f) = &v.access else {
                return Err(Error(format!("{} is not an input", v.name)));
            };
            if *order != 1 {
                return Err(Error(format!(
                    "order {order} of der({}) is not supported: inputs are linear within a step \
                     (order 1 only)",
                    v.name
                )));
            }
            if !x.is_finite() {
                return Err(Error(format!(
                    "der({}) = {x} is invalid: must be a finite number",
                    v.name
                )));
            }
            *(f.slot)(&mut slope) = *x;
        }
        self.apply_ramp(InputRamp { slope, ..self.ramp })
    }

    /// `fmi2GetRealOutputDerivatives`: first-order derivatives of outputs, where defined.
    pub fn get_output_derivatives(
        &self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<()> {
        self.with_model(|model| {
            for ((vr, order), slot) in vrs.iter().zip(orders).zip(out.iter_mut()) {
                let v = variable::<M>(*vr, FmiType::Real)?;
                let Access::Output(signal) = v.access else {
                    return Err(Error(format!("{} is not a Real output", v.name)));
                };
                if *order != 1 {
                    return Err(Error(format!(
                        "order {order} of der({}) is not supported (maxOutputDerivativeOrder = 1)",
                        v.name
                    )));
                }
                *slot = model.derivative(signal).ok_or_else(|| {
                    Error(format!(
                        "der({}) is not defined at t = {}",
                        v.name,
                        Num(model.time())
                    ))
                })?;
            }
            Ok(())
        })?;
        self.finite(vrs, out, "der(")
    }

    /// `fmi2GetString`: the String parameters of `vrs`, as C strings (the caller keeps
    /// them alive until its next call on the instance, as FMI requires). A value holding a
    /// NUL cannot be set (C strings end there), so every value converts.
    pub fn get_strings(&self, vrs: &[u32]) -> Result<Vec<CString>> {
        vrs.iter()
            .map(|&vr| match &variable::<M>(vr, FmiType::String)?.access {
                Access::StringParameter(f) => CString::new((f.get)(&self.params))
                    .map_err(|_| Error("a String value holds a NUL byte".into())),
                _ => unreachable!("only String parameters are of type String"),
            })
            .collect()
    }

    /// `fmi2SetString`: sets the String parameters of `vrs` (all or nothing).
    pub fn set_strings(&mut self, vrs: &[u32], values: &[&str]) -> Result<()> {
        self.set(vrs, values, FmiType::String, |v, x, params, _| {
            match &v.access {
                Access::StringParameter(f) => *(f.slot)(params) = x.to_owned(),
                _ => unreachable!("settable() admits only parameters of type String here"),
            }
            Ok(())
        })
    }

    /// The name of the variable behind `vr`, for a message about its value ("value
    /// reference 7" when there is none).
    pub fn name_of(vr: u32) -> String {
        M::interface()
            .by_reference(vr)
            .map_or_else(|| format!("value reference {vr}"), |v| v.name.to_owned())
    }
}

#[cfg(test)]
mod vehicle_strings;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::variables::{RAILDRIVE, VARIABLES};
    use crate::model::{Drive, Mechanism, Signal, Wheel as ModelWheel};
    use std::collections::{BTreeMap, BTreeSet};

    type FmuState = super::FmuState<Drive>;

    fn by_name(name: &str) -> Option<(u32, &'static Variable<Drive>)> {
        RAILDRIVE.by_name(name)
    }

    fn vr(name: &str) -> u32 {
        by_name(name).unwrap().0
    }

    fn initializing() -> FmuState {
        FmuState {
            phase: Phase::InitializationMode,
            ..FmuState::default()
        }
    }

    #[test]
    fn start_values_are_the_model_defaults() {
        let s = FmuState::default();
        let (params, inputs) = (
            crate::model::Params::default(),
            crate::model::Inputs::default(),
        );
        for (i, v) in VARIABLES.iter().enumerate() {
            let Some(start) = v.start(&params, &inputs) else {
                continue;
            };
            let got = match v.fmi_type() {
                FmiType::Real => {
                    let mut x = [0.0];
                    s.get_reals(&[i as u32], &mut x).unwrap();
                    x[0]
                }
                _ => {
                    let mut x = [0];
                    s.get_integers(&[i as u32], &mut x).unwrap();
                    f64::from(x[0])
                }
            };
            assert_eq!(got, start, "{}", v.name);
        }
    }

    #[test]
    fn every_signal_is_exposed_once() {
        let exposed: Vec<Signal> = VARIABLES
            .iter()
            .filter_map(|v| match v.access {
                Access::Output(i) | Access::Local(i) => Some(Signal::ALL[i]),
                _ => None,
            })
            .collect();
        for s in Signal::ALL {
            assert_eq!(exposed.iter().filter(|e| **e == s).count(), 1, "{s:?}");
        }
        assert_eq!(exposed.len(), Signal::ALL.len());
    }

    #[test]
    fn a_set_is_all_or_nothing() {
        let mut s = initializing();
        let Error(e) = s
            .set_reals(&[vr("J1"), vr("P2")], &[1.0, -5.0])
            .unwrap_err();
        assert!(e.contains("P2") && e.contains("-5"), "{e}");
        assert_eq!(s.params.j1, 850.0, "J1 was not set either");
        let Error(e) = s
            .set_reals(&[vr("c12"), vr("m")], &[2.0, f64::NAN])
            .unwrap_err();
        assert!(e.contains("m = NaN"), "{e}");
        assert_eq!(s.params.c12, 4e6);
        s.set_reals(&[vr("J1"), vr("P2")], &[900.0, 1000.0])
            .unwrap();
        assert_eq!((s.params.j1, s.ramp.value.p2), (900.0, 1000.0));
    }

    #[test]
    fn types_causalities_and_references_are_checked() {
        let mut s = initializing();
        let Error(e) = s.set_integers(&[vr("J1")], &[1]).unwrap_err();
        assert!(e.contains("J1") && e.contains("Real"), "{e}");
        let Error(e) = s.set_reals(&[vr("M12")], &[1.0]).unwrap_err();
        assert!(e.contains("M12") && e.contains("output"), "{e}");
        let Error(e) = s.set_reals(&[vr("phi1")], &[1.0]).unwrap_err();
        assert!(e.contains("local"), "{e}");
        let Error(e) = s.set_reals(&[9999], &[1.0]).unwrap_err();
        assert!(e.contains("9999"), "{e}");
        let Error(e) = s.set_booleans(&[vr("at_rest")], &[true]).unwrap_err();
        assert!(e.contains("at_rest"), "{e}");
        let Error(e) = s.set_integers(&[vr("mechanism")], &[3]).unwrap_err();
        assert!(e.contains("mechanism = 3"), "{e}");
        s.set_integers(&[vr("mechanism")], &[2]).unwrap();
        assert_eq!(s.params.mechanism, Mechanism::Differential);
        let Error(e) = s.get_strings(&[vr("J1")]).unwrap_err();
        assert!(e.contains("J1") && e.contains("not String"), "{e}");
    }

    #[test]
    fn parameters_are_fixed_after_initialization() {
        let mut s = initializing();
        s.exit_initialization_mode().unwrap();
        let Error(e) = s.set_reals(&[vr("J1")], &[900.0]).unwrap_err();
        assert!(e.contains("fixed"), "{e}");
        s.set_reals(&[vr("tau_ext")], &[100.0]).unwrap();
    }

    #[test]
    fn a_set_of_an_input_resets_its_derivative() {
        let mut s = initializing();
        s.set_input_derivatives(&[vr("P2"), vr("tau_ext")], &[1, 1], &[-10.0, 5.0])
            .unwrap();
        assert_eq!((s.ramp.slope.p2, s.ramp.slope.tau_ext), (-10.0, 5.0));
        s.set_reals(&[vr("P2")], &[400000.0]).unwrap();
        assert_eq!((s.ramp.slope.p2, s.ramp.slope.tau_ext), (0.0, 5.0));
        let Error(e) = s
            .set_input_derivatives(&[vr("P2")], &[2], &[1.0])
            .unwrap_err();
        assert!(e.contains("order 2"), "{e}");
        let Error(e) = s
            .set_input_derivatives(&[vr("J1")], &[1], &[1.0])
            .unwrap_err();
        assert!(e.contains("not an input"), "{e}");
    }

    /// The outputs a step computed and kept (`Live`) are not what a read after a change of
    /// the inputs gets: M_motor = a - b w1 + tau_ext feeds tau_ext through.
    #[test]
    fn an_output_read_after_an_input_set_shows_the_input() {
        let mut s = initializing();
        s.exit_initialization_mode().unwrap();
        s.do_step(0.0, 0.5, &mut |_| {}).unwrap();
        let (m, tau) = (vr("M_motor"), vr("tau_ext"));
        let mut before = [0.0];
        s.get_reals(&[m], &mut before).unwrap();
        s.set_reals(&[tau], &[1000.0]).unwrap();
        let mut after = [0.0];
        s.get_reals(&[m], &mut after).unwrap();
        assert_eq!(after[0] - before[0], 1000.0, "{before:?} -> {after:?}");
        s.do_step(0.5, 0.5, &mut |_| {}).unwrap();
        let mut fresh = [0.0];
        s.get_reals(&[m], &mut fresh).unwrap();
        let Access::Output(signal) = VARIABLES[m as usize].access else {
            unreachable!("M_motor is an output")
        };
        let model = s.model.as_ref().unwrap();
        assert_eq!(
            fresh[0],
            model.reals().as_ref()[signal],
            "the new state's, after a step"
        );
    }

    #[test]
    fn outputs_in_initialization_mode_need_valid_parameters() {
        let mut s = initializing();
        let mut x = [0.0];
        s.get_reals(&[vr("M_motor")], &mut x).unwrap();
        assert_eq!(x[0], 7200.0, "a - b*0 + 0 at rest");
        s.set_reals(&[vr("J1")], &[-1.0]).unwrap();
        let Error(e) = s.get_reals(&[vr("M12")], &mut x).unwrap_err();
        assert!(e.contains("J1 = -1"), "{e}");
        s.get_reals(&[vr("J1")], &mut x).unwrap();
        assert_eq!(x[0], -1.0, "parameters themselves can always be read");
    }

    /// The outputs whose value differs between two states (bit for bit).
    fn differing_outputs(a: &FmuState, b: &FmuState) -> BTreeSet<&'static str> {
        let read = |s: &FmuState, i: usize| -> u64 {
            let v = &VARIABLES[i];
            let r = [i as u32];
            match v.fmi_type() {
                FmiType::Real => {
                    let mut x = [0.0];
                    s.get_reals(&r, &mut x).unwrap();
                    x[0].to_bits()
                }
                FmiType::Boolean => {
                    let mut x = [false];
                    s.get_booleans(&r, &mut x).unwrap();
                    u64::from(x[0])
                }
                _ => {
                    let mut x = [0];
                    s.get_integers(&r, &mut x).unwrap();
                    x[0] as u64
                }
            }
        };
        (0..VARIABLES.len())
            .filter(|&i| VARIABLES[i].causality() == Causality::Output && read(a, i) != read(b, i))
            .map(|i| VARIABLES[i].name)
            .collect()
    }

    /// A copy of `base` with the parameter or input `name` changed a little.
    fn perturbed(base: &FmuState, name: &str) -> FmuState {
        let mut s = base.clone();
        let (i, v) = by_name(name).unwrap();
        if matches!(v.fmi_type(), FmiType::Enumeration | FmiType::Integer) {
            s.set_integers(&[i], &[2]).unwrap();
        } else {
            let mut x = [0.0];
            s.get_reals(&[i], &mut x).unwrap();
            s.set_reals(&[i], &[x[0] * 1.01 + 0.01]).unwrap();
        }
        s
    }

    /// For each output, the knowns (among `knowns`) whose change changes it in some of `probes`.
    fn observed(
        probes: &[FmuState],
        knowns: &[&'static str],
    ) -> BTreeMap<&'static str, BTreeSet<&'static str>> {
        let mut found: BTreeMap<_, BTreeSet<_>> = VARIABLES
            .iter()
            .filter(|v| v.causality() == Causality::Output)
            .map(|v| (v.name, BTreeSet::new()))
            .collect();
        for probe in probes {
            for known in knowns {
                for output in differing_outputs(probe, &perturbed(probe, known)) {
                    found.get_mut(output).unwrap().insert(*known);
                }
            }
        }
        found
    }

    fn declared(
        deps: fn(&Variable<Drive>) -> &'static [&'static str],
    ) -> BTreeMap<&'static str, BTreeSet<&'static str>> {
        VARIABLES
            .iter()
            .filter(|v| v.causality() == Causality::Output)
            .map(|v| (v.name, deps(v).iter().copied().collect()))
            .collect()
    }

    fn names_of(c: Causality) -> Vec<&'static str> {
        VARIABLES
            .iter()
            .filter(|v| v.causality() == c)
            .map(|v| v.name)
            .collect()
    }

    /// Stepped in 1 ms steps until `until` holds (or `t_max`).
    fn stepped(setup: &[(&str, f64)], t_max: f64, until: impl Fn(&FmuState) -> bool) -> FmuState {
        let mut s = initializing();
        for (name, x) in setup {
            s.set_reals(&[vr(name)], &[*x]).unwrap();
        }
        s.exit_initialization_mode().unwrap();
        let mut t = 0.0;
        let mut n = 0;
        while t < t_max && !until(&s) {
            n += 1;
            let next = n as f64 * 1e-3;
            s.do_step(t, next - t, &mut |_| {}).unwrap();
            t = next;
        }
        s
    }

    fn slipping(s: &FmuState, w: ModelWheel) -> bool {
        s.model.as_ref().unwrap().mode(w) != 0
    }

    /// ModelStructure/Outputs: each output depends on exactly the inputs the table says, in
    /// states that show every contact mode (at rest, rolling, wheel 2 slipping, wheel 3
    /// slipping, the differential).
    #[test]
    fn output_dependencies_are_the_true_ones() {
        let probes = [
            stepped(&[], 0.01, |_| false),
            stepped(&[], 10.0, |_| false),
            stepped(&[], 30.0, |s| slipping(s, ModelWheel::Left)),
            stepped(&[("r2", 0.5011), ("r3", 0.4989)], 30.0, |s| {
                slipping(s, ModelWheel::Right)
            }),
        ];
        assert!(slipping(&probes[2], ModelWheel::Left) && slipping(&probes[3], ModelWheel::Right));
        let mut differential = initializing();
        differential.set_integers(&[vr("mechanism")], &[2]).unwrap();
        differential.exit_initialization_mode().unwrap();
        differential.do_step(0.0, 5.0, &mut |_| {}).unwrap();
        let mut all = probes.to_vec();
        all.push(differential);
        // The declared inputs: the states among the dependencies are `model::tangent`'s.
        let inputs = names_of(Causality::Input);
        let mut expected = declared(|v| v.depends_on);
        for deps in expected.values_mut() {
            deps.retain(|d| inputs.contains(d));
        }
        assert_eq!(observed(&all, &inputs), expected);
    }

    /// ModelStructure/InitialUnknowns: what each output at the start depends on.
    #[test]
    fn initial_dependencies_are_the_true_ones() {
        let mut knowns = names_of(Causality::Parameter);
        knowns.extend(names_of(Causality::Input));
        let lifted = {
            let mut s = initializing();
            s.set_reals(&[vr("P2")], &[0.0]).unwrap();
            s
        };
        let found = observed(&[initializing(), lifted], &knowns);
        assert_eq!(found, declared(|v| v.initially_depends_on));
    }
}
