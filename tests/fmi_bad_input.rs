//! docs/interface.md "Bad input", row by row, through the packaged binary's C API, for FMI 2.0
//! and FMI 3.0 (both exported by the one binary): every bad value, reference, type,
//! causality, pointer, serialized state, step and experiment the interface names, and calls
//! in the wrong phase. Each row must be refused as `capi::assert_refused` (FMI 2.0) and
//! `capi3::assert_refused` (FMI 3.0) say: the error status, a message starting with the
//! function's name and naming what and why, nothing changed, recovery working.
//!
//! One table, [`shared_rows`], holds the rules the two versions share; it is written once in
//! version-neutral calls ([`Op`]) and run against both, the version only choosing the
//! function and argument names the message uses. The rules that differ are apart:
//! [`fmi2_rows`] (input derivatives, String variables, status queries, the Integer type that
//! also serves Enumerations) and [`fmi3_rows`] (nValues, the independent variable, the
//! Float32 / Int64 types, fmi3DoStep's output slots, Event Mode, unsupported functions,
//! refused instantiations). The full state machines are the state-machine tests of
//! `fmu_c_api.rs` and `fmi3_c_api.rs`, which check their refusals the same way.

mod capi;
mod capi3;
mod packaged;

use capi::Fmu;
use capi3::{Flags, Fmu3, lib as lib3, time_vr};
use fmu_interface::{Causality, FmiType};
use packaged::vr;
use raildrive::model::variables::{VARIABLES, by_name};
use std::ffi::c_char;
use std::ptr::{null, null_mut};

#[derive(Clone, Copy, Debug, PartialEq)]
enum Version {
    Fmi2,
    Fmi3,
}

use Version::{Fmi2, Fmi3};

impl Version {
    /// The function's name in this version, from its FMI 2.0 name (the shared rows use those).
    fn function(self, fmi2: &str) -> String {
        match self {
            Fmi2 => fmi2.into(),
            Fmi3 => match fmi2 {
                "fmi2SetReal" => "fmi3SetFloat64".into(),
                "fmi2GetReal" => "fmi3GetFloat64".into(),
                "fmi2SetInteger" => "fmi3SetInt32".into(),
                "fmi2GetInteger" => "fmi3GetInt32".into(),
                "fmi2GetRealOutputDerivatives" => "fmi3GetOutputDerivatives".into(),
                "fmi2SetupExperiment" => "fmi3EnterInitializationMode".into(),
                "fmi2DeSerializeFMUstate" => "fmi3DeserializeFMUState".into(),
                _ => fmi2.replace("fmi2", "fmi3").replace("FMUstate", "FMUState"),
            },
        }
    }

    /// An argument's name in this version's messages, from its FMI 2.0 name.
    fn argument(self, fmi2: &str) -> &str {
        match (self, fmi2) {
            (Fmi3, "vr[]") => "valueReferences[]",
            (Fmi3, "value[]") => "values[]",
            (Fmi3, "order[]") => "orders[]",
            (Fmi3, "FMUstate") => "FMUState",
            _ => fmi2,
        }
    }

    /// The name of a type of variables in this version.
    fn type_name(self, t: FmiType) -> &'static str {
        match self {
            Fmi2 => t.name(),
            Fmi3 => t.fmi3_name(),
        }
    }

    /// The first value reference past the last variable (FMI 3.0 has `time` there).
    fn past_the_last(self) -> u32 {
        match self {
            Fmi2 => VARIABLES.len() as u32,
            Fmi3 => time_vr() + 1,
        }
    }

    /// Whether the Get/Set functions of type `ty` serve a variable of type `found`.
    fn serves(self, ty: FmiType, found: FmiType) -> bool {
        ty == found || (self == Fmi2 && ty == FmiType::Integer && found == FmiType::Enumeration)
    }

    /// The phase names the version's messages use.
    fn phase_words(self, p: Phase) -> &'static str {
        match (self, p) {
            (Fmi2, Phase::Instantiated) => "the instantiated state",
            (Fmi2, Phase::Initialization) => "the initialization mode state",
            (Fmi2, Phase::Step) => "the step complete state",
            (Fmi3, Phase::Instantiated) => "the instantiated state",
            (Fmi3, Phase::Initialization) => "initialization mode",
            (Fmi3, Phase::Step) => "step mode",
        }
    }
}

/// The phases both versions have.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Phase {
    Instantiated,
    Initialization,
    Step,
}

/// How a row's instance is made: the phase, the experiment (start time, stop time) and Real
/// parameters or inputs set in it (each must be accepted).
#[derive(Clone)]
struct Setup {
    phase: Phase,
    start: f64,
    stop: Option<f64>,
    then: Vec<(&'static str, f64)>,
}

fn in_phase(phase: Phase) -> Setup {
    Setup {
        phase,
        start: 0.0,
        stop: None,
        then: vec![],
    }
}

/// The types of variables the shared rows get and set by reference (Enumerations differ).
const TYPES: [FmiType; 3] = [FmiType::Real, FmiType::Integer, FmiType::Boolean];

/// One of the arguments a state function takes.
#[derive(Clone, Copy, Debug)]
enum Slot {
    State,
    Size,
    Buffer,
    Out,
}

/// A serialized state made from the instance's own.
#[derive(Clone, Copy, Debug)]
enum Blob {
    /// This many zero bytes.
    Zeros(usize),
    /// The instance's own, this many bytes short.
    Short(usize),
    /// The instance's own with the last byte flipped (its checksum no longer matches).
    Flipped,
    /// A state of the other version's instance.
    OtherVersion,
}

/// A version-neutral call: what the shared rows do, as each version spells it.
#[derive(Clone, Debug)]
enum Op {
    /// Set Reals (fmi2SetReal / fmi3SetFloat64), all or nothing.
    SetReals(Vec<u32>, Vec<f64>),
    /// Set the Enumeration `mechanism` (fmi2SetInteger / fmi3SetInt64).
    SetMechanism(i64),
    /// Get one variable of a type by reference.
    Get(FmiType, u32),
    /// Set one variable of a type by reference, to a valid value.
    Set(FmiType, u32),
    /// Get or set (`true`) one variable of a type with a null value-reference array.
    NullReferences(FmiType, bool),
    /// Get or set (`true`) one variable of a type with a null value array.
    NullValues(FmiType, bool),
    /// The output derivative of `vr` of an order.
    OutputDerivative(u32, i32),
    /// The first output derivative of `x` with a null reference (State), order (Out) or
    /// value (Buffer) array.
    NullDerivative(Slot),
    /// fmi2SetupExperiment / fmi3EnterInitializationMode.
    Experiment {
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    EnterInitialization,
    ExitInitialization,
    DoStep(f64, f64),
    /// SetDebugLogging with a null category array (`true`) or a null first category.
    NullCategories(bool),
    /// SetDebugLogging with one unknown category.
    UnknownCategory,
    GetStateNull,
    SetStateNull,
    FreeStateNull,
    /// SerializedFMUstateSize with the slot null.
    SizeNull(Slot),
    /// SerializeFMUstate of a state with the slot null.
    SerializeNull(Slot),
    /// SerializeFMUstate of a state into a buffer of this size.
    SerializeInto(usize),
    /// DeSerializeFMUstate with the slot null.
    DeserializeNull(Slot),
    DeserializeBlob(Blob),
}

impl Op {
    /// The FMI 2.0 name of the function the call goes to.
    fn fmi2_function(&self) -> &'static str {
        let typed = |t: &FmiType, get: bool| match (t, get) {
            (FmiType::Real, true) => "fmi2GetReal",
            (FmiType::Real, false) => "fmi2SetReal",
            (FmiType::Boolean, true) => "fmi2GetBoolean",
            (FmiType::Boolean, false) => "fmi2SetBoolean",
            (_, true) => "fmi2GetInteger",
            (_, false) => "fmi2SetInteger",
        };
        match self {
            Op::SetReals(..) => "fmi2SetReal",
            Op::SetMechanism(_) => "fmi2SetInteger",
            Op::Get(t, _) => typed(t, true),
            Op::Set(t, _) => typed(t, false),
            Op::NullReferences(t, set) | Op::NullValues(t, set) => typed(t, !set),
            Op::OutputDerivative(..) | Op::NullDerivative(_) => "fmi2GetRealOutputDerivatives",
            Op::Experiment { .. } => "fmi2SetupExperiment",
            Op::EnterInitialization => "fmi2EnterInitializationMode",
            Op::ExitInitialization => "fmi2ExitInitializationMode",
            Op::DoStep(..) => "fmi2DoStep",
            Op::NullCategories(_) | Op::UnknownCategory => "fmi2SetDebugLogging",
            Op::GetStateNull => "fmi2GetFMUstate",
            Op::SetStateNull => "fmi2SetFMUstate",
            Op::FreeStateNull => "fmi2FreeFMUstate",
            Op::SizeNull(_) => "fmi2SerializedFMUstateSize",
            Op::SerializeNull(_) | Op::SerializeInto(_) => "fmi2SerializeFMUstate",
            Op::DeserializeNull(_) | Op::DeserializeBlob(_) => "fmi2DeSerializeFMUstate",
        }
    }

    /// The function the call goes to in `v`; FMI 3.0 names the Enumeration setter Int64.
    fn function(&self, v: Version) -> String {
        match (self, v) {
            (Op::SetMechanism(_), Fmi3) => "fmi3SetInt64".into(),
            _ => v.function(self.fmi2_function()),
        }
    }
}

/// A call of a row: version-neutral, or one version's own (named by its function).
enum Call {
    Shared(Op),
    Fmi2(&'static str, Box<dyn Fn(&Fmu) -> u32>),
    Fmi3(&'static str, Box<dyn Fn(&Fmu3) -> u32>),
}

impl Call {
    fn function(&self, v: Version) -> String {
        match self {
            Call::Shared(op) => op.function(v),
            Call::Fmi2(name, _) | Call::Fmi3(name, _) => name.to_string(),
        }
    }
}

/// One row: the instance, the call, what the message must say.
struct Row {
    setup: Setup,
    call: Call,
    says: Vec<String>,
}

fn row(setup: Setup, op: Op, says: &[String]) -> Row {
    Row {
        setup,
        call: Call::Shared(op),
        says: says.to_vec(),
    }
}

/// A row of FMI 2.0's own.
fn row2(
    phase: Phase,
    function: &'static str,
    says: &[String],
    call: impl Fn(&Fmu) -> u32 + 'static,
) -> Row {
    Row {
        setup: in_phase(phase),
        call: Call::Fmi2(function, Box::new(call)),
        says: says.to_vec(),
    }
}

/// A row of FMI 3.0's own.
fn row3(
    phase: Phase,
    function: &'static str,
    says: &[String],
    call: impl Fn(&Fmu3) -> u32 + 'static,
) -> Row {
    Row {
        setup: in_phase(phase),
        call: Call::Fmi3(function, Box::new(call)),
        says: says.to_vec(),
    }
}

const NON_FINITE: [f64; 3] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];

/// Real parameters and inputs.
fn settable_reals(c: Causality) -> impl Iterator<Item = &'static str> {
    VARIABLES
        .iter()
        .filter(move |v| v.fmi_type() == FmiType::Real && v.causality() == c)
        .map(|v| v.name)
}

/// The phases a variable of causality `c` may be set in.
fn set_phases(c: Causality) -> &'static [Phase] {
    match c {
        Causality::Parameter => &[Phase::Instantiated, Phase::Initialization],
        _ => &[Phase::Instantiated, Phase::Initialization, Phase::Step],
    }
}

/// A valid value and a bad one set in one call (all or nothing).
fn set_pair(name: &'static str, x: f64) -> Op {
    let companion = if name == "tau_ext" { "f0_2" } else { "tau_ext" };
    Op::SetReals(vec![vr(companion), vr(name)], vec![0.3, x])
}

/// Values, when set: non-finite Reals, negative loads and friction coefficients, an invalid
/// mechanism, unsupported output derivative orders.
fn value_rows(rows: &mut Vec<Row>) {
    for c in [Causality::Parameter, Causality::Input] {
        for name in settable_reals(c) {
            for &phase in set_phases(c) {
                for x in NON_FINITE {
                    let says = [format!("{name} = {x} is invalid: must be a finite number")];
                    rows.push(row(in_phase(phase), set_pair(name, x), &says));
                }
            }
        }
    }
    for name in ["f0_2", "f0_3", "P2", "P3"] {
        for &phase in set_phases(Causality::Input) {
            // Very small and very large values are shown in exponent form.
            for (x, shown) in [(-1.0, "-1"), (-1e-300, "-1e-300")] {
                let says = [format!("{name} = {shown} is invalid: must be >= 0")];
                rows.push(row(in_phase(phase), set_pair(name, x), &says));
            }
        }
    }
    for x in [0, 3, -1] {
        let says = [format!(
            "mechanism = {x} is invalid: must be 1 (rigid_axle) or 2 (differential)"
        )];
        rows.push(row(
            in_phase(Phase::Instantiated),
            Op::SetMechanism(x),
            &says,
        ));
    }
    let says = ["order 2 of der(x) is not supported".to_string()];
    let op = Op::OutputDerivative(vr("x"), 2);
    rows.push(row(in_phase(Phase::Step), op, &says));
}

/// Physical parameters are checked when initialization mode ends (set, they can still be
/// corrected): zero or negative inertias, stiffnesses, radii and mass, negative damping,
/// motor slope and rolling friction, fk_ratio outside (0, 1], and a mass so far out of
/// proportion to the inertias that the contact constraints are singular.
fn parameter_rows(rows: &mut Vec<Row>) {
    const POSITIVE: &[f64] = &[0.0, -1.0];
    const NON_NEGATIVE: &[f64] = &[-1.0];
    let rules: &[(&'static str, &[f64], &str)] = &[
        ("J1", POSITIVE, "must be > 0"),
        ("J2", POSITIVE, "must be > 0"),
        ("J3", POSITIVE, "must be > 0"),
        ("c12", POSITIVE, "must be > 0"),
        ("c13", POSITIVE, "must be > 0"),
        ("b12", NON_NEGATIVE, "must be >= 0"),
        ("b13", NON_NEGATIVE, "must be >= 0"),
        ("motor.b", NON_NEGATIVE, "must be >= 0"),
        ("r2", POSITIVE, "must be > 0"),
        ("r3", POSITIVE, "must be > 0"),
        ("k", NON_NEGATIVE, "must be >= 0"),
        (
            "fk_ratio",
            &[0.0, -0.5, 1.5, 1.000001],
            "must lie in (0, 1]",
        ),
        ("m", POSITIVE, "must be > 0"),
        (
            "m",
            &[1e308],
            "out of all proportion to J1, J2, J3, r2 and r3",
        ),
    ];
    let with = |name: &'static str, x: f64| Setup {
        then: vec![(name, x)],
        ..in_phase(Phase::Initialization)
    };
    for &(name, values, rule) in rules {
        for &x in values {
            // 1e308 reads "1e308", not 309 digits.
            let shown = if x.abs() >= 1e15 {
                format!("{x:e}")
            } else {
                format!("{x}")
            };
            let says = [
                format!("parameter {name} = {shown} is invalid: {rule}"),
                "the instance stays in initialization mode".into(),
            ];
            rows.push(row(with(name, x), Op::ExitInitialization, &says));
        }
    }
    // Outputs need a drive, and a drive needs valid parameters.
    let says = ["cannot compute the outputs: parameter J1 = -1 is invalid: must be > 0".into()];
    rows.push(row(
        with("J1", -1.0),
        Op::Get(FmiType::Real, vr("M12")),
        &says,
    ));
}

/// Unknown value references, variables of another type, and sets that the variable's
/// causality forbids in the phase.
fn reference_rows(v: Version, rows: &mut Vec<Row>) {
    for ty in TYPES {
        for (get, phase) in [(true, Phase::Step), (false, Phase::Initialization)] {
            let op = |r| if get { Op::Get(ty, r) } else { Op::Set(ty, r) };
            for unknown in [v.past_the_last(), 9999, u32::MAX] {
                let says = [format!("unknown value reference {unknown}")];
                rows.push(row(in_phase(phase), op(unknown), &says));
            }
            for other in ["M12", "mode_2", "mechanism", "at_rest"] {
                let found = by_name(other).expect("a variable").1.fmi_type();
                if v.serves(ty, found) {
                    continue;
                }
                let r = vr(other);
                let says = [
                    format!("{other} (value reference {r}) is"),
                    format!("not {}", v.type_name(ty)),
                ];
                rows.push(row(in_phase(phase), op(r), &says));
            }
        }
    }
    for unknown in [v.past_the_last(), 9999, u32::MAX] {
        let says = [format!("unknown value reference {unknown}")];
        rows.push(row(
            in_phase(Phase::Step),
            Op::OutputDerivative(unknown, 1),
            &says,
        ));
    }
    for var in VARIABLES {
        let r = vr(var.name);
        let ty = var.fmi_type();
        let causality = var.causality();
        if matches!(causality, Causality::Output | Causality::Local) {
            let says = [format!("{} is computed by the FMU", var.name)];
            rows.push(row(in_phase(Phase::Initialization), Op::Set(ty, r), &says));
        }
        if causality == Causality::Parameter {
            let says = [format!("parameter {} has variability fixed", var.name)];
            let op = if ty == FmiType::Enumeration {
                Op::SetMechanism(1)
            } else {
                Op::Set(ty, r)
            };
            rows.push(row(in_phase(Phase::Step), op, &says));
        }
        let says = if ty != FmiType::Real {
            vec![
                format!("{} (value reference {r}) is", var.name),
                format!("not {}", v.type_name(FmiType::Real)),
            ]
        } else if causality != Causality::Output {
            vec![format!("{} is not a Real output", var.name)]
        } else {
            continue;
        };
        rows.push(row(
            in_phase(Phase::Step),
            Op::OutputDerivative(r, 1),
            &says,
        ));
    }
}

/// Every pointer argument null (with a length of one), the sizes of buffers and blobs, and
/// serialized states that are not this instance's: too short, a broken checksum, a state of
/// the other version.
fn pointer_rows(v: Version, rows: &mut Vec<Row>) {
    let null = |what: &str| [format!("{what} is a null pointer")];
    let step = || in_phase(Phase::Step);
    for ty in TYPES {
        for set in [false, true] {
            let phase = if set {
                Phase::Initialization
            } else {
                Phase::Step
            };
            let says = null(v.argument("vr[]"));
            rows.push(row(in_phase(phase), Op::NullReferences(ty, set), &says));
            let says = null(v.argument("value[]"));
            rows.push(row(in_phase(phase), Op::NullValues(ty, set), &says));
        }
    }
    for (slot, what) in [
        (Slot::State, "vr[]"),
        (Slot::Out, "order[]"),
        (Slot::Buffer, "value[]"),
    ] {
        let says = null(v.argument(what));
        rows.push(row(step(), Op::NullDerivative(slot), &says));
    }
    let state = v.argument("FMUstate");
    rows.push(row(
        step(),
        Op::UnknownCategory,
        &["unknown log category".into()],
    ));
    rows.push(row(step(), Op::NullCategories(true), &null("categories[]")));
    rows.push(row(
        step(),
        Op::NullCategories(false),
        &null("categories[0]"),
    ));
    rows.push(row(step(), Op::GetStateNull, &null(state)));
    rows.push(row(step(), Op::SetStateNull, &null(state)));
    rows.push(row(step(), Op::FreeStateNull, &null(state)));
    rows.push(row(step(), Op::SizeNull(Slot::State), &null(state)));
    rows.push(row(step(), Op::SizeNull(Slot::Size), &null("size")));
    rows.push(row(step(), Op::SerializeNull(Slot::State), &null(state)));
    let says = null("serializedState[]");
    rows.push(row(step(), Op::SerializeNull(Slot::Buffer), &says));
    rows.push(row(step(), Op::DeserializeNull(Slot::Buffer), &says));
    rows.push(row(step(), Op::DeserializeNull(Slot::Out), &null(state)));
    let says = ["size = 3 is not the serialized size".to_string()];
    rows.push(row(step(), Op::SerializeInto(3), &says));
    let other = match v {
        Fmi2 => "FMI 3.0 FMU",
        Fmi3 => "FMI 2.0 FMU",
    };
    for (blob, says) in [
        (Blob::Zeros(10), "10 bytes are fewer"),
        (Blob::Short(1), "payload bytes"),
        (Blob::Flipped, "checksum"),
        (Blob::OtherVersion, other),
    ] {
        let says = [
            "refused the serialized FMU state: ".to_string(),
            says.into(),
        ];
        rows.push(row(step(), Op::DeserializeBlob(blob), &says));
    }
}

/// Experiments and steps: tolerance, start and stop time; step sizes <= 0 or not finite, a
/// communication point that is not the instance's time, a step past the stop time, a step
/// too small to advance the time or so large that the time overflows.
fn step_rows(rows: &mut Vec<Row>) {
    let experiments: &[(Option<f64>, f64, Option<f64>, &str)] = &[
        (
            Some(f64::NAN),
            0.0,
            None,
            "tolerance = NaN is invalid: must be a finite number",
        ),
        (
            Some(0.0),
            0.0,
            None,
            "tolerance = 0 is invalid: must lie in [1e-13, 0.1]",
        ),
        (Some(-1e-6), 0.0, None, "tolerance = -1e-6 is invalid"),
        (Some(1.0), 0.0, None, "tolerance = 1 is invalid"),
        (
            None,
            f64::NAN,
            None,
            "startTime = NaN must be a finite number",
        ),
        (
            None,
            f64::INFINITY,
            None,
            "startTime = inf must be a finite number",
        ),
        (
            None,
            0.0,
            Some(-1.0),
            "stopTime = -1 must be a finite number >= startTime = 0",
        ),
        (None, 0.0, Some(f64::NAN), "stopTime = NaN must be"),
        (None, 0.0, Some(f64::INFINITY), "stopTime = inf must be"),
    ];
    for &(tolerance, start, stop, says) in experiments {
        let op = Op::Experiment {
            tolerance,
            start,
            stop,
        };
        rows.push(row(in_phase(Phase::Instantiated), op, &[says.into()]));
    }
    let to_one = || Setup {
        stop: Some(1.0),
        ..in_phase(Phase::Step)
    };
    for h in [0.0, -0.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let says = [format!(
            "communicationStepSize = {h} must be a finite number > 0"
        )];
        rows.push(row(to_one(), Op::DoStep(0.0, h), &says));
    }
    for (t, shown) in [
        (0.5, "0.5"),
        (-1.0, "-1"),
        (1e-9, "1e-9"),
        (f64::NAN, "NaN"),
        (f64::INFINITY, "inf"),
    ] {
        let says = [format!(
            "currentCommunicationPoint = {shown} is not the instance's current time 0"
        )];
        rows.push(row(to_one(), Op::DoStep(t, 0.1), &says));
    }
    let says = ["the step from 0 by 1.5 to 1.5 would pass stopTime = 1".into()];
    rows.push(row(to_one(), Op::DoStep(0.0, 1.5), &says));
    let says = ["would pass stopTime = 1".into()];
    rows.push(row(to_one(), Op::DoStep(0.0, 1.0 + 1e-9), &says));
    let starting_at = |start| Setup {
        start,
        ..in_phase(Phase::Step)
    };
    let says = ["communicationStepSize = 1e-12 is below the time resolution".into()];
    rows.push(row(starting_at(1e6), Op::DoStep(1e6, 1e-12), &says));
    let says = ["the step from 1.7976931348623157e308 by 1.7976931348623157e308 overflows".into()];
    rows.push(row(
        starting_at(f64::MAX),
        Op::DoStep(f64::MAX, f64::MAX),
        &says,
    ));
}

/// Calls in a phase that does not allow them (a sample of the state machines; they are
/// complete in the state-machine tests).
fn phase_rows(v: Version, rows: &mut Vec<Row>) {
    use Phase::*;
    let cases = [
        (Instantiated, Op::DoStep(0.0, 0.1)),
        (Initialization, Op::DoStep(0.0, 0.1)),
        (Instantiated, Op::ExitInitialization),
        (Step, Op::ExitInitialization),
        (Initialization, Op::EnterInitialization),
        (Step, Op::EnterInitialization),
        (Instantiated, Op::Get(FmiType::Real, vr("M12"))),
    ];
    for (phase, op) in cases {
        let says = [format!(
            "illegal call sequence: not allowed in {}",
            v.phase_words(phase)
        )];
        rows.push(row(in_phase(phase), op, &says));
    }
}

/// The rows both versions share, with the version's names.
fn shared_rows(v: Version) -> Vec<Row> {
    let mut rows = vec![];
    value_rows(&mut rows);
    parameter_rows(&mut rows);
    reference_rows(v, &mut rows);
    pointer_rows(v, &mut rows);
    step_rows(&mut rows);
    phase_rows(v, &mut rows);
    rows
}

/// FMI 2.0's own rules: input derivatives (FMI 3.0 co-simulation has none), String variables
/// (this FMU has none; FMI 2.0 still exports their functions), the status queries.
#[rustfmt::skip]
fn fmi2_rows() -> Vec<Row> {
    let mut rows = vec![];
    let step = Phase::Step;
    for name in settable_reals(Causality::Input) {
        for (order, x) in NON_FINITE.map(|x| (1, x)).into_iter().chain([(0, 1.0), (2, 1.0)]) {
            let says = [if order == 1 {
                format!("der({name}) = {x} is invalid: must be a finite number")
            } else {
                format!("order {order} of der({name}) is not supported")
            }];
            rows.push(row2(step, "fmi2SetRealInputDerivatives", &says, move |f| {
                let (refs, orders) = ([vr("tau_ext"), vr(name)], [1, order]);
                // SAFETY: arrays of two.
                unsafe { capi::lib().fmi2SetRealInputDerivatives(f.c, refs.as_ptr(), 2, orders.as_ptr(), [5.0, x].as_ptr()) }
            }));
        }
    }
    type ByReference = fn(&Fmu, u32) -> u32;
    let by_reference: [(&str, Phase, ByReference); 3] = [
        ("fmi2GetString", step, |f, r| { let mut v: *const c_char = null(); unsafe { capi::lib().fmi2GetString(f.c, &r, 1, &mut v) } }),
        ("fmi2SetString", Phase::Initialization, |f, r| unsafe { capi::lib().fmi2SetString(f.c, &r, 1, &c"x".as_ptr()) }),
        ("fmi2SetRealInputDerivatives", Phase::Initialization, |f, r| unsafe { capi::lib().fmi2SetRealInputDerivatives(f.c, &r, 1, &1, &1.0) }),
    ];
    for (function, phase, call) in by_reference {
        for unknown in [VARIABLES.len() as u32, 9999, u32::MAX] {
            let says = [format!("unknown value reference {unknown}")];
            rows.push(row2(phase, function, &says, move |f| call(f, unknown)));
        }
        let strings = function != "fmi2SetRealInputDerivatives";
        for other in ["M12", "mode_2", "mechanism", "at_rest"] {
            let r = vr(other);
            let found = by_name(other).expect("a variable").1.fmi_type();
            if !strings && found == FmiType::Real {
                continue;
            }
            let why = if strings { "not String".to_string() } else { "not Real".into() };
            let says = [format!("{other} (value reference {r}) is"), why];
            rows.push(row2(phase, function, &says, move |f| call(f, r)));
        }
    }
    for v in VARIABLES.iter().filter(|v| v.fmi_type() == FmiType::Real && v.causality() != Causality::Input) {
        let r = vr(v.name);
        let says = [format!("{} is not an input", v.name)];
        rows.push(row2(step, "fmi2SetRealInputDerivatives", &says, move |f| unsafe { capi::lib().fmi2SetRealInputDerivatives(f.c, &r, 1, &1, &1.0) }));
    }
    type NullRow = (&'static str, Phase, &'static str, fn(&Fmu) -> u32);
    let nulls: [NullRow; 9] = [
        ("fmi2GetString", step, "vr[]", |f| { let mut v: *const c_char = null(); unsafe { capi::lib().fmi2GetString(f.c, null(), 1, &mut v) } }),
        ("fmi2GetString", step, "value[]", |f| unsafe { capi::lib().fmi2GetString(f.c, &0, 1, null_mut()) }),
        ("fmi2SetString", Phase::Instantiated, "vr[]", |f| unsafe { capi::lib().fmi2SetString(f.c, null(), 1, &c"x".as_ptr()) }),
        ("fmi2SetString", Phase::Instantiated, "value[]", |f| unsafe { capi::lib().fmi2SetString(f.c, &0, 1, null()) }),
        ("fmi2SetRealInputDerivatives", step, "vr[]", |f| unsafe { capi::lib().fmi2SetRealInputDerivatives(f.c, null(), 1, &1, &1.0) }),
        ("fmi2SetRealInputDerivatives", step, "order[]", |f| unsafe { capi::lib().fmi2SetRealInputDerivatives(f.c, &vr("P2"), 1, null(), &1.0) }),
        ("fmi2SetRealInputDerivatives", step, "value[]", |f| unsafe { capi::lib().fmi2SetRealInputDerivatives(f.c, &vr("P2"), 1, &1, null()) }),
        ("fmi2GetRealStatus", step, "value", |f| unsafe { capi::lib().fmi2GetRealStatus(f.c, 2, null_mut()) }),
        ("fmi2GetBooleanStatus", step, "value", |f| unsafe { capi::lib().fmi2GetBooleanStatus(f.c, 3, null_mut()) }),
    ];
    for (function, phase, what, call) in nulls {
        rows.push(row2(phase, function, &[format!("{what} is a null pointer")], call));
    }
    rows.push(row2(step, "fmi2GetRealStatus", &["unknown status kind 7".into()], |f| {
        let mut t = 0.0;
        // SAFETY: an output slot.
        unsafe { capi::lib().fmi2GetRealStatus(f.c, 7, &mut t) }
    }));
    rows
}

/// FMI 3.0's own rules: nValues, the independent variable, the types FMI 2.0 has not,
/// fmi3DoStep's output slots, Event Mode and the functions a co-simulation FMU without them
/// refuses.
#[rustfmt::skip]
fn fmi3_rows() -> Vec<Row> {
    let step = Phase::Step;
    let s = |x: &str| [x.to_string()];
    // SAFETY (every call): arrays of the lengths given, or the null pointers under test.
    vec![
        row3(step, "fmi3SetFloat64", &s("time is the independent variable"), |f| unsafe { lib3().fmi3SetFloat64(f.c, &time_vr(), 1, &1.0, 1) }),
        row3(step, "fmi3GetFloat64", &s("nValues = 2 differs from nValueReferences = 1"), |f| { let mut x = [0.0; 2]; unsafe { lib3().fmi3GetFloat64(f.c, &vr("M12"), 1, x.as_mut_ptr(), 2) } }),
        row3(step, "fmi3SetFloat64", &s("nValues = 0 differs from nValueReferences = 1"), |f| unsafe { lib3().fmi3SetFloat64(f.c, &vr("tau_ext"), 1, &1.0, 0) }),
        row3(step, "fmi3GetInt32", &s("mechanism (value reference 0) is of type Enumeration, not Int32 (FMI 3.0 reads and writes Enumerations with fmi3GetInt64"), |f| { let mut x = 0; unsafe { lib3().fmi3GetInt32(f.c, &vr("mechanism"), 1, &mut x, 1) } }),
        row3(step, "fmi3GetInt64", &s("mode_2 (value reference 32) is of type Int32, not Enumeration"), |f| { let mut x = 0; unsafe { lib3().fmi3GetInt64(f.c, &vr("mode_2"), 1, &mut x, 1) } }),
        row3(step, "fmi3GetFloat32", &s("is of type Float64, not Float32"), |f| { let mut x = 0.0f32; unsafe { lib3().fmi3GetFloat32(f.c, &vr("M12"), 1, &mut x, 1) } }),
        row3(step, "fmi3DoStep", &s("lastSuccessfulTime is a null pointer"), |f| {
            let [mut a, mut b, mut c] = [false; 3];
            unsafe { lib3().fmi3DoStep(f.c, 0.0, 0.1, true, &mut a, &mut b, &mut c, null_mut()) }
        }),
        row3(step, "fmi3DoStep", &s("eventHandlingNeeded is a null pointer"), |f| {
            let ([mut b, mut c], mut t) = ([false; 2], 0.0);
            unsafe { lib3().fmi3DoStep(f.c, 0.0, 0.1, true, null_mut(), &mut b, &mut c, &mut t) }
        }),
        row3(step, "fmi3EnterEventMode", &s("eventModeUsed = false"), |f| unsafe { lib3().fmi3EnterEventMode(f.c) }),
        row3(step, "fmi3UpdateDiscreteStates", &s("illegal call sequence: not allowed in step mode"), |f| {
            let ([mut a, mut b, mut c, mut d, mut e], mut t) = ([false; 5], 0.0);
            unsafe { lib3().fmi3UpdateDiscreteStates(f.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t) }
        }),
        row3(step, "fmi3GetDirectionalDerivative", &s("not supported"), |f| unsafe { lib3().fmi3GetDirectionalDerivative(f.c, null(), 0, null(), 0, null(), 0, null_mut(), 0) }),
        row3(step, "fmi3EnterConfigurationMode", &s("not supported"), |f| unsafe { lib3().fmi3EnterConfigurationMode(f.c) }),
        row3(step, "fmi3GetClock", &s("mechanism (value reference 0) is of type Enumeration, not Clock"), |f| { let mut x = false; unsafe { lib3().fmi3GetClock(f.c, &0, 1, &mut x) } }),
    ]
}

/// An instance of either version, made as a [`Setup`] says.
enum Instance {
    V2(Fmu),
    V3(Fmu3),
}

impl Instance {
    fn new(v: Version, name: &str, s: &Setup) -> Instance {
        let phase = s.phase;
        let stop = (s.stop.is_some(), s.stop.unwrap_or(0.0));
        let instance = match v {
            Fmi2 => {
                let f = Fmu::new(name, false);
                let l = capi::lib();
                // SAFETY: a live instance.
                unsafe {
                    if phase != Phase::Instantiated {
                        let status =
                            l.fmi2SetupExperiment(f.c, 0, 0.0, s.start, stop.0.into(), stop.1);
                        assert_eq!(status, capi::OK);
                        assert_eq!(l.fmi2EnterInitializationMode(f.c), capi::OK);
                    }
                    if phase == Phase::Step {
                        assert_eq!(l.fmi2ExitInitializationMode(f.c), capi::OK);
                    }
                }
                Instance::V2(f)
            }
            Fmi3 => {
                let f = Fmu3::new(name, Flags::default());
                // SAFETY: a live instance.
                unsafe {
                    if phase != Phase::Instantiated {
                        let status = lib3()
                            .fmi3EnterInitializationMode(f.c, false, 0.0, s.start, stop.0, stop.1);
                        assert_eq!(status, capi3::OK);
                    }
                    if phase == Phase::Step {
                        assert_eq!(lib3().fmi3ExitInitializationMode(f.c), capi3::OK);
                    }
                }
                Instance::V3(f)
            }
        };
        for &(name, x) in &s.then {
            assert_eq!(instance.call(&Op::SetReals(vec![vr(name)], vec![x])), 0);
        }
        instance
    }

    fn version(&self) -> Version {
        match self {
            Instance::V2(_) => Fmi2,
            Instance::V3(_) => Fmi3,
        }
    }

    /// The state of the other version's new instance, serialized.
    fn other_versions_state(&self) -> Vec<u8> {
        match self {
            Instance::V2(f) => {
                Fmu3::new(&format!("{} (FMI 3.0)", f.name), Flags::default()).snapshot()
            }
            Instance::V3(f) => Fmu::new(&format!("{} (FMI 2.0)", f.name), false).snapshot(),
        }
    }

    fn blob(&self, b: Blob) -> Vec<u8> {
        let own = || match self {
            Instance::V2(f) => f.snapshot(),
            Instance::V3(f) => f.snapshot(),
        };
        match b {
            Blob::Zeros(n) => vec![0; n],
            Blob::Short(n) => {
                let mut s = own();
                s.truncate(s.len() - n);
                s
            }
            Blob::Flipped => {
                let mut s = own();
                *s.last_mut().unwrap() ^= 0xff;
                s
            }
            Blob::OtherVersion => self.other_versions_state(),
        }
    }

    /// Makes the call `op`; returns its status (0 is OK in both versions).
    fn call(&self, op: &Op) -> u32 {
        match self {
            Instance::V2(f) => call2(f, op, self),
            Instance::V3(f) => call3(f, op, self),
        }
    }

    fn assert_refused(&self, call: &Call, says: &[String]) {
        let function = call.function(self.version());
        match (self, call) {
            (Instance::V2(f), Call::Shared(op)) => {
                capi::assert_refused(f, &function, says, |_| self.call(op))
            }
            (Instance::V3(f), Call::Shared(op)) => {
                capi3::assert_refused(f, &function, says, |_| self.call(op))
            }
            (Instance::V2(f), Call::Fmi2(_, call)) => {
                capi::assert_refused(f, &function, says, call)
            }
            (Instance::V3(f), Call::Fmi3(_, call)) => {
                capi3::assert_refused(f, &function, says, call)
            }
            _ => panic!("{function} is a row of the other version"),
        }
    }
}

#[rustfmt::skip]
fn call2(f: &Fmu, op: &Op, this: &Instance) -> u32 {
    let l = capi::lib();
    let c = f.c;
    // SAFETY (every call): arrays of the lengths given, or the null pointers under test.
    unsafe {
        let with_state = |body: &dyn Fn(capi::fmi2FMUstate) -> u32| {
            let s = f.get_state();
            let status = body(s);
            f.free_state(s);
            status
        };
        match op {
            Op::SetReals(r, x) => l.fmi2SetReal(c, r.as_ptr(), r.len(), x.as_ptr()),
            Op::SetMechanism(x) => l.fmi2SetInteger(c, &vr("mechanism"), 1, &(*x as i32)),
            Op::Get(t, r) => {
                let mut v = [0u64; 1];
                let v = v.as_mut_ptr();
                match t {
                    FmiType::Real => l.fmi2GetReal(c, r, 1, v.cast()),
                    FmiType::Boolean => l.fmi2GetBoolean(c, r, 1, v.cast()),
                    _ => l.fmi2GetInteger(c, r, 1, v.cast()),
                }
            }
            Op::Set(t, r) => match t {
                FmiType::Real => l.fmi2SetReal(c, r, 1, &1.0),
                FmiType::Boolean => l.fmi2SetBoolean(c, r, 1, &1),
                _ => l.fmi2SetInteger(c, r, 1, &1),
            },
            Op::NullReferences(t, set) | Op::NullValues(t, set) => {
                let refs_null = matches!(op, Op::NullReferences(..));
                let r = if refs_null { null() } else { &vr(match t { FmiType::Real => "tau_ext", FmiType::Boolean => "at_rest", _ => "mode_2" }) as *const u32 };
                let mut v = [1u64; 1];
                let (get, put) = if refs_null { (v.as_mut_ptr(), v.as_ptr()) } else { (null_mut(), null()) };
                match (t, set) {
                    (FmiType::Real, false) => l.fmi2GetReal(c, r, 1, get.cast()),
                    (FmiType::Real, true) => l.fmi2SetReal(c, r, 1, put.cast()),
                    (FmiType::Boolean, false) => l.fmi2GetBoolean(c, r, 1, get.cast()),
                    (FmiType::Boolean, true) => l.fmi2SetBoolean(c, r, 1, put.cast()),
                    (_, false) => l.fmi2GetInteger(c, r, 1, get.cast()),
                    (_, true) => l.fmi2SetInteger(c, r, 1, put.cast()),
                }
            }
            Op::OutputDerivative(r, order) => { let mut v = 0.0; l.fmi2GetRealOutputDerivatives(c, r, 1, order, &mut v) }
            Op::NullDerivative(slot) => {
                let (x, mut v) = (vr("x"), 0.0);
                match slot {
                    Slot::State => l.fmi2GetRealOutputDerivatives(c, null(), 1, &1, &mut v),
                    Slot::Out => l.fmi2GetRealOutputDerivatives(c, &x, 1, null(), &mut v),
                    _ => l.fmi2GetRealOutputDerivatives(c, &x, 1, &1, null_mut()),
                }
            }
            Op::Experiment { tolerance, start, stop } => l.fmi2SetupExperiment(
                c, tolerance.is_some().into(), tolerance.unwrap_or(0.0), *start, stop.is_some().into(), stop.unwrap_or(0.0)),
            Op::EnterInitialization => l.fmi2EnterInitializationMode(c),
            Op::ExitInitialization => l.fmi2ExitInitializationMode(c),
            Op::DoStep(t, h) => f.step(*t, *h),
            Op::NullCategories(true) => l.fmi2SetDebugLogging(c, 1, 1, null()),
            Op::NullCategories(false) => { let none: *const c_char = null(); l.fmi2SetDebugLogging(c, 1, 1, &none) }
            Op::UnknownCategory => l.fmi2SetDebugLogging(c, 1, 1, &c"logNonsense".as_ptr()),
            Op::GetStateNull => l.fmi2GetFMUstate(c, null_mut()),
            Op::SetStateNull => f.set_state(null_mut()),
            Op::FreeStateNull => l.fmi2FreeFMUstate(c, null_mut()),
            Op::SizeNull(Slot::State) => { let mut n = 0; l.fmi2SerializedFMUstateSize(c, null_mut(), &mut n) }
            Op::SizeNull(_) => with_state(&|s| l.fmi2SerializedFMUstateSize(c, s, null_mut())),
            Op::SerializeNull(Slot::State) => { let mut b = [0; 8]; l.fmi2SerializeFMUstate(c, null_mut(), b.as_mut_ptr(), 8) }
            Op::SerializeNull(_) => with_state(&|s| l.fmi2SerializeFMUstate(c, s, null_mut(), f.serialize(s).len())),
            Op::SerializeInto(n) => with_state(&|s| { let mut b = vec![0; *n]; l.fmi2SerializeFMUstate(c, s, b.as_mut_ptr(), *n) }),
            Op::DeserializeNull(Slot::Buffer) => { let mut s = null_mut(); l.fmi2DeSerializeFMUstate(c, null(), 60, &mut s) }
            Op::DeserializeNull(_) => { let b = f.snapshot(); l.fmi2DeSerializeFMUstate(c, b.as_ptr().cast(), b.len(), null_mut()) }
            Op::DeserializeBlob(b) => {
                let (b, mut s) = (this.blob(*b), null_mut());
                let status = l.fmi2DeSerializeFMUstate(c, b.as_ptr().cast(), b.len(), &mut s);
                assert!(s.is_null(), "a refused blob gave a state");
                status
            }
        }
    }
}

#[rustfmt::skip]
fn call3(f: &Fmu3, op: &Op, this: &Instance) -> u32 {
    let l = lib3();
    let c = f.c;
    // SAFETY (every call): arrays of the lengths given, or the null pointers under test.
    unsafe {
        let with_state = |body: &dyn Fn(capi3::fmi3FMUState) -> u32| {
            let s = f.get_state();
            let status = body(s);
            f.free_state(s);
            status
        };
        match op {
            Op::SetReals(r, x) => l.fmi3SetFloat64(c, r.as_ptr(), r.len(), x.as_ptr(), x.len()),
            Op::SetMechanism(x) => l.fmi3SetInt64(c, &vr("mechanism"), 1, x, 1),
            Op::Get(t, r) => {
                let mut v = [0u64; 1];
                let v = v.as_mut_ptr();
                match t {
                    FmiType::Real => l.fmi3GetFloat64(c, r, 1, v.cast(), 1),
                    FmiType::Boolean => l.fmi3GetBoolean(c, r, 1, v.cast(), 1),
                    _ => l.fmi3GetInt32(c, r, 1, v.cast(), 1),
                }
            }
            Op::Set(t, r) => match t {
                FmiType::Real => l.fmi3SetFloat64(c, r, 1, &1.0, 1),
                FmiType::Boolean => l.fmi3SetBoolean(c, r, 1, &true, 1),
                _ => l.fmi3SetInt32(c, r, 1, &1, 1),
            },
            Op::NullReferences(t, set) | Op::NullValues(t, set) => {
                let refs_null = matches!(op, Op::NullReferences(..));
                let r = if refs_null { null() } else { &vr(match t { FmiType::Real => "tau_ext", FmiType::Boolean => "at_rest", _ => "mode_2" }) as *const u32 };
                let mut v = [1u64; 1];
                let (get, put) = if refs_null { (v.as_mut_ptr(), v.as_ptr()) } else { (null_mut(), null()) };
                match (t, set) {
                    (FmiType::Real, false) => l.fmi3GetFloat64(c, r, 1, get.cast(), 1),
                    (FmiType::Real, true) => l.fmi3SetFloat64(c, r, 1, put.cast(), 1),
                    (FmiType::Boolean, false) => l.fmi3GetBoolean(c, r, 1, get.cast(), 1),
                    (FmiType::Boolean, true) => l.fmi3SetBoolean(c, r, 1, put.cast(), 1),
                    (_, false) => l.fmi3GetInt32(c, r, 1, get.cast(), 1),
                    (_, true) => l.fmi3SetInt32(c, r, 1, put.cast(), 1),
                }
            }
            Op::OutputDerivative(r, order) => { let mut v = 0.0; l.fmi3GetOutputDerivatives(c, r, 1, order, &mut v, 1) }
            Op::NullDerivative(slot) => {
                let (x, mut v) = (vr("x"), 0.0);
                match slot {
                    Slot::State => l.fmi3GetOutputDerivatives(c, null(), 1, &1, &mut v, 1),
                    Slot::Out => l.fmi3GetOutputDerivatives(c, &x, 1, null(), &mut v, 1),
                    _ => l.fmi3GetOutputDerivatives(c, &x, 1, &1, null_mut(), 1),
                }
            }
            Op::Experiment { tolerance, start, stop } => l.fmi3EnterInitializationMode(
                c, tolerance.is_some(), tolerance.unwrap_or(0.0), *start, stop.is_some(), stop.unwrap_or(0.0)),
            Op::EnterInitialization => l.fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            Op::ExitInitialization => l.fmi3ExitInitializationMode(c),
            Op::DoStep(t, h) => f.step(*t, *h).status,
            Op::NullCategories(true) => l.fmi3SetDebugLogging(c, true, 1, null()),
            Op::NullCategories(false) => { let none: *const c_char = null(); l.fmi3SetDebugLogging(c, true, 1, &none) }
            Op::UnknownCategory => l.fmi3SetDebugLogging(c, true, 1, &c"logNonsense".as_ptr()),
            Op::GetStateNull => l.fmi3GetFMUState(c, null_mut()),
            Op::SetStateNull => f.set_state(null_mut()),
            Op::FreeStateNull => l.fmi3FreeFMUState(c, null_mut()),
            Op::SizeNull(Slot::State) => { let mut n = 0; l.fmi3SerializedFMUStateSize(c, null_mut(), &mut n) }
            Op::SizeNull(_) => with_state(&|s| l.fmi3SerializedFMUStateSize(c, s, null_mut())),
            Op::SerializeNull(Slot::State) => { let mut b = [0; 8]; l.fmi3SerializeFMUState(c, null_mut(), b.as_mut_ptr(), 8) }
            Op::SerializeNull(_) => with_state(&|s| l.fmi3SerializeFMUState(c, s, null_mut(), f.serialize(s).len())),
            Op::SerializeInto(n) => with_state(&|s| { let mut b = vec![0; *n]; l.fmi3SerializeFMUState(c, s, b.as_mut_ptr(), *n) }),
            Op::DeserializeNull(Slot::Buffer) => { let mut s = null_mut(); l.fmi3DeserializeFMUState(c, null(), 60, &mut s) }
            Op::DeserializeNull(_) => { let b = f.snapshot(); l.fmi3DeserializeFMUState(c, b.as_ptr(), b.len(), null_mut()) }
            Op::DeserializeBlob(b) => {
                let (b, mut s) = (this.blob(*b), null_mut());
                let status = l.fmi3DeserializeFMUState(c, b.as_ptr(), b.len(), &mut s);
                assert!(s.is_null(), "a refused blob gave a state");
                status
            }
        }
    }
}

fn refuses_every_row(v: Version, rows: &[Row]) {
    for (i, r) in rows.iter().enumerate() {
        let name = format!("bad input {v:?} {i} {}", r.call.function(v));
        Instance::new(v, &name, &r.setup).assert_refused(&r.call, &r.says);
    }
}

/// Model exchange: array lengths that are not the model's, null arrays, states, times and
/// seeds that are not finite, references that are no state derivative, state or input.
/// (The FMI 2.0 rules of its own: run on model-exchange instances, with FMI 2.0's checks.)
fn model_exchange_rows() -> Vec<(&'static str, &'static str, &'static str, capi::Call)> {
    use capi::{NX, NZ, lib};
    type Bad = (&'static str, &'static str, &'static str, capi::Call);
    #[rustfmt::skip]
    let table: &[Bad] = &[
        ("continuous-time mode", "fmi2SetContinuousStates", "nx = 13 is not the number of continuous states, 14", |f| unsafe { lib().fmi2SetContinuousStates(f.c, [0.0; NX].as_ptr(), NX - 1) }),
        ("continuous-time mode", "fmi2SetContinuousStates", "x[] is a null pointer", |f| unsafe { lib().fmi2SetContinuousStates(f.c, null(), NX) }),
        ("continuous-time mode", "fmi2SetContinuousStates", "x[3] = NaN (w2) is invalid: must be a finite number", |f| {
            let mut x = [0.0; NX];
            x[3] = f64::NAN;
            unsafe { lib().fmi2SetContinuousStates(f.c, x.as_ptr(), NX) }
        }),
        ("continuous-time mode", "fmi2SetContinuousStates", "x[0] = inf (phi1)", |f| {
            let mut x = [0.0; NX];
            x[0] = f64::INFINITY;
            unsafe { lib().fmi2SetContinuousStates(f.c, x.as_ptr(), NX) }
        }),
        ("continuous-time mode", "fmi2SetTime", "time = NaN must be a finite number", |f| unsafe { lib().fmi2SetTime(f.c, f64::NAN) }),
        ("event mode", "fmi2SetTime", "time = -inf must be a finite number", |f| unsafe { lib().fmi2SetTime(f.c, f64::NEG_INFINITY) }),
        ("event mode", "fmi2GetDerivatives", "nx = 15 is not the number of continuous states, 14", |f| unsafe { lib().fmi2GetDerivatives(f.c, [0.0; NX + 1].as_mut_ptr(), NX + 1) }),
        ("event mode", "fmi2GetDerivatives", "derivatives[] is a null pointer", |f| unsafe { lib().fmi2GetDerivatives(f.c, null_mut(), NX) }),
        ("continuous-time mode", "fmi2GetEventIndicators", "ni = 7 is not the number of event indicators, 8", |f| unsafe { lib().fmi2GetEventIndicators(f.c, [0.0; NZ].as_mut_ptr(), NZ - 1) }),
        ("continuous-time mode", "fmi2GetContinuousStates", "nx = 0 is not the number of continuous states", |f| unsafe { lib().fmi2GetContinuousStates(f.c, null_mut(), 0) }),
        ("instantiated", "fmi2GetNominalsOfContinuousStates", "x_nominal[] is a null pointer", |f| unsafe { lib().fmi2GetNominalsOfContinuousStates(f.c, null_mut(), NX) }),
        ("event mode", "fmi2NewDiscreteStates", "eventInfo is a null pointer", |f| unsafe { lib().fmi2NewDiscreteStates(f.c, null_mut()) }),
        ("continuous-time mode", "fmi2CompletedIntegratorStep", "terminateSimulation is a null pointer", |f| { let mut e = 0; unsafe { lib().fmi2CompletedIntegratorStep(f.c, 1, &mut e, null_mut()) } }),
        ("continuous-time mode", "fmi2GetDirectionalDerivative", "vUnknown_ref 20 is not a state derivative (der(...))", |f| {
            let mut dv = 0.0;
            unsafe { lib().fmi2GetDirectionalDerivative(f.c, &vr("M12"), 1, &vr("w1"), 1, &1.0, &mut dv) }
        }),
        ("continuous-time mode", "fmi2GetDirectionalDerivative", "vKnown_ref 1 is not a continuous state or an input (J1)", |f| {
            let mut dv = 0.0;
            unsafe { lib().fmi2GetDirectionalDerivative(f.c, &vr("der(w1)"), 1, &vr("J1"), 1, &1.0, &mut dv) }
        }),
        ("continuous-time mode", "fmi2GetDirectionalDerivative", "dvKnown = NaN (value reference 15) is invalid", |f| {
            let mut dv = 0.0;
            unsafe { lib().fmi2GetDirectionalDerivative(f.c, &vr("der(w1)"), 1, &vr("tau_ext"), 1, &f64::NAN, &mut dv) }
        }),
        ("event mode", "fmi2GetDirectionalDerivative", "dvUnknown[] is a null pointer", |f| unsafe {
            lib().fmi2GetDirectionalDerivative(f.c, &vr("der(w1)"), 1, &vr("tau_ext"), 1, &1.0, null_mut())
        }),
    ];
    table.to_vec()
}

#[test]
fn every_bad_input_of_model_exchange_is_refused_with_a_reason_and_changes_nothing() {
    for (i, (phase, function, says, call)) in model_exchange_rows().into_iter().enumerate() {
        let f = capi::me_in_phase(&format!("bad input ME {i} {function}"), phase);
        capi::assert_refused(&f, function, &[says.to_string()], call);
    }
}

#[test]
fn every_bad_input_both_versions_share_is_refused_with_a_reason_and_changes_nothing() {
    for v in [Fmi2, Fmi3] {
        let rows = shared_rows(v);
        refuses_every_row(v, &rows);
        assert!(rows.len() > 300, "{v:?}: {} rows", rows.len());
    }
}

#[test]
fn every_bad_input_of_fmi2_alone_is_refused_with_a_reason_and_changes_nothing() {
    refuses_every_row(Fmi2, &fmi2_rows());
}

#[test]
fn every_bad_input_of_fmi3_alone_is_refused_with_a_reason_and_changes_nothing() {
    refuses_every_row(Fmi3, &fmi3_rows());
}
