//! Getting and setting variables by value reference, with FMI 2.0's type and causality rules,
//! and the mapping of the variable table's bindings onto the model.
//!
//! Sets are all-or-nothing: every value of a call is checked on a copy before any is applied.
//! A set of an input resets that input's derivative to zero: a master that interpolates calls
//! `fmi2SetRealInputDerivatives` after `fmi2SetReal`, and one that does not gets inputs that
//! are constant over the step, rather than a slope left over from an earlier step.

use super::fmu_state::FmuState;
use super::phase::Phase;
use super::{Error, Result};
use crate::description::type_name;
use crate::model::{Drive, InputRamp, Inputs, Mechanism, Num, Params, Signal, Wheel as ModelWheel};
use crate::variables::{
    Binding, Causality, FmiType, Input, Param, Real, VARIABLES, Variable, Wheel, by_reference,
};
use std::cell::OnceCell;

/// Generates, for a struct of f64 fields and an enum naming them, a getter and a `&mut` slot;
/// variants listed after `;` have no f64 field.
macro_rules! real_fields {
    ($get:ident, $slot:ident, $S:ty, $E:ident { $($v:ident => $f:ident),* $(,)? } $(; $($other:ident),*)?) => {
        fn $get(s: &$S, e: $E) -> Option<f64> {
            match e {
                $($E::$v => Some(s.$f),)*
                $($($E::$other)|* => None,)?
            }
        }
        fn $slot(s: &mut $S, e: $E) -> Option<&mut f64> {
            match e {
                $($E::$v => Some(&mut s.$f),)*
                $($($E::$other)|* => None,)?
            }
        }
    };
}

real_fields!(param_value, param_slot, Params, Param {
    J1 => j1, J2 => j2, J3 => j3, C12 => c12, C13 => c13, B12 => b12, B13 => b13,
    MotorA => motor_a, MotorB => motor_b, R2 => r2, R3 => r3, K => k, FkRatio => fk_ratio, M => m,
}; Mechanism);

real_fields!(input_value, input_slot, Inputs, Input {
    TauExt => tau_ext, F0_2 => f0_2, F0_3 => f0_3, P2 => p2, P3 => p3,
});

fn signal(r: Real) -> Signal {
    match r {
        Real::M12 => Signal::M12,
        Real::M13 => Signal::M13,
        Real::V20 => Signal::V20,
        Real::V30 => Signal::V30,
        Real::W1 => Signal::W1,
        Real::W2 => Signal::W2,
        Real::W3 => Signal::W3,
        Real::V => Signal::V,
        Real::X => Signal::X,
        Real::F2 => Signal::F2,
        Real::F3 => Signal::F3,
        Real::MMotor => Signal::MMotor,
        Real::M12Peak => Signal::M12Peak,
        Real::M13Peak => Signal::M13Peak,
        Real::WSlip2 => Signal::WSlip2,
        Real::WSlip3 => Signal::WSlip3,
        Real::EMotor => Signal::EMotor,
        Real::EKinetic => Signal::EKinetic,
        Real::EElastic => Signal::EElastic,
        Real::EDamping => Signal::EDamping,
        Real::ERolling => Signal::ERolling,
        Real::Phi1 => Signal::Phi1,
        Real::Phi2 => Signal::Phi2,
        Real::Phi3 => Signal::Phi3,
        Real::Delta => Signal::Delta,
    }
}

fn wheel(w: Wheel) -> ModelWheel {
    match w {
        Wheel::Left => ModelWheel::Left,
        Wheel::Right => ModelWheel::Right,
    }
}

/// Under the test-only feature `panic-probe` (never in the shipped FMU), the value reference
/// whose look-up panics: no input makes the FMU panic, so the test of its panic boundary
/// (`tests/fmi_panic.rs`) needs a trigger, deep inside every function that takes references.
#[cfg(feature = "panic-probe")]
pub const PANIC_PROBE: u32 = 0xDEAD;

/// The variable behind `vr`, which must have type `ty` (Integer accepts Enumeration).
#[inline]
fn variable(vr: u32, ty: FmiType) -> Result<&'static Variable> {
    #[cfg(feature = "panic-probe")]
    if vr == PANIC_PROBE {
        panic!("panic probe: value reference {vr}");
    }
    match by_reference(vr) {
        Some(v) if v.fmi_type() == ty => Ok(v),
        Some(v) if ty == FmiType::Integer && v.fmi_type() == FmiType::Enumeration => Ok(v),
        _ => Err(wrong_reference(vr, ty)),
    }
}

/// Why `vr` is not a variable of type `ty`. (Out of line: the look-up above is in every
/// get and set.)
#[cold]
#[inline(never)]
fn wrong_reference(vr: u32, ty: FmiType) -> Error {
    match by_reference(vr) {
        None => Error(format!("unknown value reference {vr}")),
        Some(v) => Error(format!(
            "{} (value reference {vr}) is of type {}, not {}",
            v.name,
            type_name(v.fmi_type()),
            type_name(ty)
        )),
    }
}

/// The drive `get` computed because a computed variable was asked for.
fn computed(drive: Option<&Drive>) -> &Drive {
    drive.expect("get() computes the drive for outputs and locals")
}

/// The first output or local of `drive` whose value is not finite, with the value.
pub fn non_finite_output(drive: &Drive) -> Option<(&'static str, f64)> {
    let signals = drive.reals();
    VARIABLES.iter().find_map(|v| match v.binding {
        Binding::Output(r) | Binding::Local(r) => {
            let x = signals[signal(r) as usize];
            (!x.is_finite()).then_some((v.name, x))
        }
        _ => None,
    })
}

fn pairs<'a, T: Copy>(vrs: &'a [u32], values: &'a [T]) -> impl Iterator<Item = (u32, T)> + 'a {
    vrs.iter().copied().zip(values.iter().copied())
}

impl FmuState {
    /// Runs `f` on the drive as outputs see it now: after initialization the drive itself,
    /// which has the inputs set since the last step (see `set`); in initialization mode one
    /// made from the values set so far, and not kept. (No `Cow` here: moving one copies a
    /// whole `Drive` on every call.)
    fn with_drive<R>(&self, f: impl FnOnce(&Drive) -> Result<R>) -> Result<R> {
        match &self.drive {
            Some(drive) => f(drive),
            None => f(&self
                .initial_drive()
                .map_err(|Error(e)| Error(format!("cannot compute the outputs: {e}")))?),
        }
    }

    /// Makes `ramp` the instance's input ramp; a running drive takes it at once, so that
    /// outputs with direct feedthrough (M_motor, the rail forces) show it before the next step.
    fn apply_ramp(&mut self, ramp: InputRamp) -> Result<()> {
        if let Some(drive) = &mut self.drive {
            drive
                .set_inputs(&ramp)
                .map_err(|e| Error(format!("input {e}")))?;
        }
        self.ramp = ramp;
        Ok(())
    }

    /// Reads through `read` each variable of `vrs` (all of type `ty`) into `out`, with the drive
    /// of [`Self::with_drive`]; in initialization mode that one is made only if a computed
    /// variable is asked for.
    fn get<T>(
        &self,
        vrs: &[u32],
        out: &mut [T],
        ty: FmiType,
        read: impl Fn(&FmuState, Binding, Option<&Drive>) -> T,
    ) -> Result<()> {
        let mut read_all = |drive: Option<&Drive>| -> Result<()> {
            for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
                *slot = read(self, variable(*vr, ty)?.binding, drive);
            }
            Ok(())
        };
        let computed = |vr: &u32| {
            by_reference(*vr)
                .is_some_and(|v| matches!(v.causality(), Causality::Output | Causality::Local))
        };
        if self.drive.is_none() && !vrs.iter().any(computed) {
            return read_all(None);
        }
        self.with_drive(|drive| read_all(Some(drive)))
    }

    /// Reals; a value that is not finite (an output of a simulation that overflowed, after
    /// fmi2DoStep returned fmi2Discard) is an error, never a value.
    pub fn get_reals(&self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        // A master reads many outputs at once: all of them are computed in one pass, once.
        let signals = OnceCell::new();
        self.get(vrs, out, FmiType::Real, |s, binding, drive| match binding {
            Binding::Param(p) => param_value(&s.params, p).expect("a Real parameter"),
            Binding::Input(i) => input_value(&s.ramp.value, i).expect("every input is Real"),
            Binding::Output(r) | Binding::Local(r) => {
                signals.get_or_init(|| computed(drive).reals())[signal(r) as usize]
            }
            _ => unreachable!("only the bindings above are of type Real"),
        })?;
        self.finite(vrs, out, "")
    }

    /// Checks that every value read is finite; `der` wraps the name (derivatives).
    fn finite(&self, vrs: &[u32], values: &[f64], der: &str) -> Result<()> {
        match vrs.iter().zip(values).find(|(_, x)| !x.is_finite()) {
            None => Ok(()),
            Some((vr, x)) => Err(Error(format!(
                "{der}{}{} = {x} at t = {} is not finite: the simulation overflowed",
                VARIABLES[*vr as usize].name,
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
            |s, binding, drive| match binding {
                Binding::Param(Param::Mechanism) => s.params.mechanism as i32,
                Binding::Mode(w) => computed(drive).mode(wheel(w)),
                Binding::Slips(w) => computed(drive).slips(wheel(w)) as i32,
                _ => unreachable!("only the bindings above are of type Integer"),
            },
        )
    }

    pub fn get_booleans(&self, vrs: &[u32], out: &mut [bool]) -> Result<()> {
        self.get(
            vrs,
            out,
            FmiType::Boolean,
            |_, binding, drive| match binding {
                Binding::AtRest => computed(drive).at_rest(),
                _ => unreachable!("only at_rest is of type Boolean"),
            },
        )
    }

    /// Checks that `v` may be set in the current phase.
    fn settable(&self, v: &Variable) -> Result<()> {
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
                crate::description::causality_name(v.causality())
            ))),
        }
    }

    /// Applies `values` to copies of the parameters and inputs; commits only if all are valid.
    fn set<T: Copy>(
        &mut self,
        vrs: &[u32],
        values: &[T],
        ty: FmiType,
        mut write: impl FnMut(&Variable, T, &mut Params, &mut Inputs, &mut Inputs) -> Result<()>,
    ) -> Result<()> {
        let mut params = self.params.clone();
        let (mut value, mut slope) = (self.ramp.value, self.ramp.slope);
        for (vr, x) in pairs(vrs, values) {
            let v = variable(vr, ty)?;
            self.settable(v)?;
            write(v, x, &mut params, &mut value, &mut slope)?;
        }
        value.validate().map_err(|e| Error(format!("input {e}")))?;
        self.apply_ramp(InputRamp { value, slope })?;
        self.params = params;
        Ok(())
    }

    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        self.set(vrs, values, FmiType::Real, |v, x, params, value, slope| {
            if !x.is_finite() {
                return Err(Error(format!(
                    "{} = {x} is invalid: must be a finite number",
                    v.name
                )));
            }
            match v.binding {
                Binding::Param(p) => *param_slot(params, p).expect("a Real parameter") = x,
                Binding::Input(i) => {
                    *input_slot(value, i).expect("every input is Real") = x;
                    *input_slot(slope, i).expect("every input is Real") = 0.0;
                }
                _ => unreachable!("settable() admits only parameters and inputs"),
            }
            Ok(())
        })
    }

    pub fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        self.set(vrs, values, FmiType::Integer, |v, x, params, _, _| {
            params.mechanism = Mechanism::from_index(x).ok_or_else(|| {
                Error(format!(
                    "{} = {x} is invalid: must be 1 (rigid_axle) or 2 (differential)",
                    v.name
                ))
            })?;
            Ok(())
        })
    }

    /// There is no settable Boolean: this only reports why a set is refused.
    pub fn set_booleans(&mut self, vrs: &[u32], values: &[bool]) -> Result<()> {
        self.set(vrs, values, FmiType::Boolean, |_, _, _, _, _| {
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
            let v = variable(*vr, FmiType::Real)?;
            let Binding::Input(i) = v.binding else {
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
            *input_slot(&mut slope, i).expect("every input is Real") = *x;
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
        self.with_drive(|drive| {
            for ((vr, order), slot) in vrs.iter().zip(orders).zip(out.iter_mut()) {
                let v = variable(*vr, FmiType::Real)?;
                let Binding::Output(r) = v.binding else {
                    return Err(Error(format!("{} is not a Real output", v.name)));
                };
                if *order != 1 {
                    return Err(Error(format!(
                        "order {order} of der({}) is not supported (maxOutputDerivativeOrder = 1)",
                        v.name
                    )));
                }
                *slot = drive.derivative(signal(r)).ok_or_else(|| {
                    Error(format!(
                        "der({}) is not defined at t = {}",
                        v.name,
                        Num(drive.time())
                    ))
                })?;
            }
            Ok(())
        })?;
        self.finite(vrs, out, "der(")
    }

    /// The first parameter whose value is not finite (a set never lets one in; a decoded state
    /// might).
    pub fn params_not_finite(&self) -> Option<&'static str> {
        VARIABLES.iter().find_map(|v| match v.binding {
            Binding::Param(p) => param_value(&self.params, p)
                .filter(|x| !x.is_finite())
                .map(|_| v.name),
            _ => None,
        })
    }

    /// `fmi2GetString` / `fmi2SetString`: there are no String variables, so any value
    /// reference is an error.
    pub fn check_strings(vrs: &[u32]) -> Result<()> {
        let Some(&vr) = vrs.first() else {
            return Ok(());
        };
        Err(Error(match by_reference(vr) {
            None => format!("unknown value reference {vr}"),
            Some(v) => format!("{} (value reference {vr}) is not of type String", v.name),
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::by_name;
    use std::collections::{BTreeMap, BTreeSet};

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
        for (i, v) in VARIABLES.iter().enumerate() {
            let Some(start) = v.start else { continue };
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
            .filter_map(|v| match v.binding {
                Binding::Output(r) | Binding::Local(r) => Some(signal(r)),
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
        let Error(e) = FmuState::check_strings(&[vr("J1")]).unwrap_err();
        assert!(e.contains("String"), "{e}");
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
        if v.fmi_type() == FmiType::Enumeration {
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
        deps: fn(&Variable) -> &'static [&'static str],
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
        s.drive.as_ref().unwrap().mode(w) != 0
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
        assert_eq!(
            observed(&all, &names_of(Causality::Input)),
            declared(|v| v.depends_on)
        );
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
