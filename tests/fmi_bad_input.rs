//! docs/interface.md "Bad input", row by row, through the packaged binary's C API: every bad
//! value, reference, type, causality, pointer, step and experiment the interface names, in the
//! phases where it can be given. Each row must be refused as `capi::assert_refused` says
//! (fmi2Error, a message naming what and why, nothing changed, recovery works). Illegal call
//! sequences are the rows of `fmu_c_api.rs`'s state-machine test, which checks them the same
//! way.

mod capi;
mod packaged;

use capi::*;
use fmu_interface::{Causality, FmiType};
use packaged::vr;
use raildrive::model::variables::{VARIABLES, by_name};
use std::ffi::c_char;
use std::ptr::{null, null_mut};

/// One bad call: the instance it is made on, the function, what its message must say.
struct Row {
    make: Box<dyn Fn(&str) -> Fmu>,
    function: &'static str,
    says: Vec<String>,
    call: Box<dyn Fn(&Fmu) -> fmi2Status>,
}

fn in_phase(phase: &'static str) -> Box<dyn Fn(&str) -> Fmu> {
    Box::new(move |name| Fmu::in_phase(name, phase))
}

fn row(
    make: Box<dyn Fn(&str) -> Fmu>,
    function: &'static str,
    says: &[String],
    call: impl Fn(&Fmu) -> fmi2Status + 'static,
) -> Row {
    Row {
        make,
        function,
        says: says.to_vec(),
        call: Box::new(call),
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
fn set_phases(c: Causality) -> &'static [&'static str] {
    match c {
        Causality::Parameter => &["instantiated", "initialization mode"],
        _ => &["instantiated", "initialization mode", "step complete"],
    }
}

/// `fmi2SetReal` of a valid value and a bad one in one call (all or nothing).
fn set_pair(name: &'static str, x: f64) -> impl Fn(&Fmu) -> fmi2Status {
    let companion = if name == "tau_ext" { "f0_2" } else { "tau_ext" };
    move |f| {
        let refs = [vr(companion), vr(name)];
        // SAFETY: two references, two values.
        unsafe { lib().fmi2SetReal(f.c, refs.as_ptr(), 2, [0.3, x].as_ptr()) }
    }
}

/// Values, when set: non-finite Reals, negative loads and friction coefficients, an invalid
/// mechanism, non-finite input derivatives and unsupported derivative orders.
fn value_rows(rows: &mut Vec<Row>) {
    for c in [Causality::Parameter, Causality::Input] {
        for name in settable_reals(c) {
            for &phase in set_phases(c) {
                for x in NON_FINITE {
                    let says = [format!("{name} = {x} is invalid: must be a finite number")];
                    rows.push(row(
                        in_phase(phase),
                        "fmi2SetReal",
                        &says,
                        set_pair(name, x),
                    ));
                }
            }
        }
    }
    for name in ["f0_2", "f0_3", "P2", "P3"] {
        for &phase in set_phases(Causality::Input) {
            // Very small and very large values are shown in exponent form.
            for (x, shown) in [(-1.0, "-1"), (-1e-300, "-1e-300")] {
                let says = [format!("{name} = {shown} is invalid: must be >= 0")];
                rows.push(row(
                    in_phase(phase),
                    "fmi2SetReal",
                    &says,
                    set_pair(name, x),
                ));
            }
        }
    }
    for x in [0, 3, -1] {
        let says = [format!(
            "mechanism = {x} is invalid: must be 1 (rigid_axle) or 2 (differential)"
        )];
        rows.push(row(
            in_phase("instantiated"),
            "fmi2SetInteger",
            &says,
            move |f| unsafe { lib().fmi2SetInteger(f.c, &vr("mechanism"), 1, &x) },
        ));
    }
    for name in settable_reals(Causality::Input) {
        for (order, x) in NON_FINITE
            .map(|x| (1, x))
            .into_iter()
            .chain([(0, 1.0), (2, 1.0)])
        {
            let says = [if order == 1 {
                format!("der({name}) = {x} is invalid: must be a finite number")
            } else {
                format!("order {order} of der({name}) is not supported")
            }];
            rows.push(row(
                in_phase("step complete"),
                "fmi2SetRealInputDerivatives",
                &says,
                move |f| {
                    let (refs, orders) = ([vr("tau_ext"), vr(name)], [1, order]);
                    // SAFETY: arrays of two.
                    unsafe {
                        lib().fmi2SetRealInputDerivatives(
                            f.c,
                            refs.as_ptr(),
                            2,
                            orders.as_ptr(),
                            [5.0, x].as_ptr(),
                        )
                    }
                },
            ));
        }
    }
    let says = ["order 2 of der(x) is not supported".to_string()];
    rows.push(row(
        in_phase("step complete"),
        "fmi2GetRealOutputDerivatives",
        &says,
        |f| {
            let mut d = 0.0;
            // SAFETY: one of each.
            unsafe { lib().fmi2GetRealOutputDerivatives(f.c, &vr("x"), 1, &2, &mut d) }
        },
    ));
}

/// Physical parameters are checked at fmi2ExitInitializationMode (set, they can still be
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
    for &(name, values, rule) in rules {
        for &x in values {
            let make = Box::new(move |n: &str| {
                let f = Fmu::in_phase(n, "initialization mode");
                assert_eq!(f.set_real(name, x), OK, "a parameter is checked when used");
                f
            });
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
            rows.push(row(make, "fmi2ExitInitializationMode", &says, |f| unsafe {
                lib().fmi2ExitInitializationMode(f.c)
            }));
        }
    }
    // Outputs need a drive, and a drive needs valid parameters.
    let make = Box::new(|n: &str| {
        let f = Fmu::in_phase(n, "initialization mode");
        assert_eq!(f.set_real("J1", -1.0), OK);
        f
    });
    let says = ["cannot compute the outputs: parameter J1 = -1 is invalid: must be > 0".into()];
    rows.push(row(make, "fmi2GetReal", &says, |f| {
        let mut v = 0.0;
        // SAFETY: one of each.
        unsafe { lib().fmi2GetReal(f.c, &vr("M12"), 1, &mut v) }
    }));
}

type ByReference = fn(&Fmu, u32) -> fmi2Status;

/// Every function that takes value references, with the FMI type it serves, a phase it is
/// allowed in, and a call on one reference with a valid value.
#[rustfmt::skip]
const BY_REFERENCE: &[(&str, &str, &str, ByReference)] = &[
    ("fmi2GetReal", "Real", "step complete", |f, r| { let mut v = 0.0; unsafe { lib().fmi2GetReal(f.c, &r, 1, &mut v) } }),
    ("fmi2GetInteger", "Integer", "step complete", |f, r| { let mut v = 0; unsafe { lib().fmi2GetInteger(f.c, &r, 1, &mut v) } }),
    ("fmi2GetBoolean", "Boolean", "step complete", |f, r| { let mut v = 0; unsafe { lib().fmi2GetBoolean(f.c, &r, 1, &mut v) } }),
    ("fmi2GetString", "String", "step complete", |f, r| { let mut v: *const c_char = null(); unsafe { lib().fmi2GetString(f.c, &r, 1, &mut v) } }),
    ("fmi2SetReal", "Real", "initialization mode", |f, r| unsafe { lib().fmi2SetReal(f.c, &r, 1, &1.0) }),
    ("fmi2SetInteger", "Integer", "initialization mode", |f, r| unsafe { lib().fmi2SetInteger(f.c, &r, 1, &1) }),
    ("fmi2SetBoolean", "Boolean", "initialization mode", |f, r| unsafe { lib().fmi2SetBoolean(f.c, &r, 1, &1) }),
    ("fmi2SetString", "String", "initialization mode", |f, r| unsafe { lib().fmi2SetString(f.c, &r, 1, &c"x".as_ptr()) }),
    ("fmi2SetRealInputDerivatives", "Real", "initialization mode", |f, r| unsafe { lib().fmi2SetRealInputDerivatives(f.c, &r, 1, &1, &1.0) }),
    ("fmi2GetRealOutputDerivatives", "Real", "step complete", |f, r| { let mut v = 0.0; unsafe { lib().fmi2GetRealOutputDerivatives(f.c, &r, 1, &1, &mut v) } }),
];

fn by_reference(function: &str) -> ByReference {
    BY_REFERENCE
        .iter()
        .find(|e| e.0 == function)
        .expect("a function of the table")
        .3
}

/// Unknown value references, variables of another type, and sets (or derivatives) that the
/// variable's causality forbids in the phase.
fn reference_rows(rows: &mut Vec<Row>) {
    for &(function, ty, phase, call) in BY_REFERENCE {
        for unknown in [VARIABLES.len() as u32, 9999, u32::MAX] {
            let says = [format!("unknown value reference {unknown}")];
            rows.push(row(in_phase(phase), function, &says, move |f| {
                call(f, unknown)
            }));
        }
        for other in ["M12", "mode_2", "mechanism", "at_rest"] {
            let found = by_name(other).expect("a variable").1.fmi_type();
            let accepted = match ty {
                "Real" => found == FmiType::Real,
                "Integer" => matches!(found, FmiType::Integer | FmiType::Enumeration),
                "Boolean" => found == FmiType::Boolean,
                _ => false,
            };
            if accepted {
                continue;
            }
            let r = vr(other);
            let why = if ty == "String" {
                "is not of type String".to_string()
            } else {
                format!("not {ty}")
            };
            let says = [format!("{other} (value reference {r}) is"), why];
            rows.push(row(in_phase(phase), function, &says, move |f| call(f, r)));
        }
    }
    for v in VARIABLES {
        let r = vr(v.name);
        let causality = v.causality();
        let mut refused = |phase: &'static str, function: &'static str, says: String| {
            let call = by_reference(function);
            rows.push(row(in_phase(phase), function, &[says], move |f| call(f, r)));
        };
        if matches!(causality, Causality::Output | Causality::Local) {
            let function = match v.fmi_type() {
                FmiType::Real => "fmi2SetReal",
                FmiType::Boolean => "fmi2SetBoolean",
                _ => "fmi2SetInteger",
            };
            let says = format!("{} is computed by the FMU", v.name);
            refused("initialization mode", function, says);
        }
        if causality == Causality::Parameter {
            let function = if v.fmi_type() == FmiType::Real {
                "fmi2SetReal"
            } else {
                "fmi2SetInteger"
            };
            let says = format!("parameter {} has variability fixed", v.name);
            refused("step complete", function, says);
        }
        if v.fmi_type() == FmiType::Real && causality != Causality::Input {
            let says = format!("{} is not an input", v.name);
            refused("step complete", "fmi2SetRealInputDerivatives", says);
        }
        if v.fmi_type() == FmiType::Real && causality != Causality::Output {
            let says = format!("{} is not a Real output", v.name);
            refused("step complete", "fmi2GetRealOutputDerivatives", says);
        }
    }
}

/// Every pointer argument null (with a length of one where there is one).
#[rustfmt::skip]
fn null_rows(rows: &mut Vec<Row>) {
    let state = |f: &Fmu, with: &dyn Fn(fmi2FMUstate) -> fmi2Status| {
        let s = f.get_state();
        let status = with(s);
        f.free_state(s);
        status
    };
    type NullRow = (&'static str, &'static str, &'static str, Box<dyn Fn(&Fmu) -> fmi2Status>);
    let nulls: Vec<NullRow> = vec![
        ("fmi2GetReal", "step complete", "vr[]", Box::new(|f| { let mut v = 0.0; unsafe { lib().fmi2GetReal(f.c, null(), 1, &mut v) } })),
        ("fmi2GetReal", "step complete", "value[]", Box::new(|f| unsafe { lib().fmi2GetReal(f.c, &vr("M12"), 1, null_mut()) })),
        ("fmi2GetInteger", "step complete", "vr[]", Box::new(|f| { let mut v = 0; unsafe { lib().fmi2GetInteger(f.c, null(), 1, &mut v) } })),
        ("fmi2GetInteger", "step complete", "value[]", Box::new(|f| unsafe { lib().fmi2GetInteger(f.c, &vr("mode_2"), 1, null_mut()) })),
        ("fmi2GetBoolean", "step complete", "vr[]", Box::new(|f| { let mut v = 0; unsafe { lib().fmi2GetBoolean(f.c, null(), 1, &mut v) } })),
        ("fmi2GetBoolean", "step complete", "value[]", Box::new(|f| unsafe { lib().fmi2GetBoolean(f.c, &vr("at_rest"), 1, null_mut()) })),
        ("fmi2GetString", "step complete", "vr[]", Box::new(|f| { let mut v: *const c_char = null(); unsafe { lib().fmi2GetString(f.c, null(), 1, &mut v) } })),
        ("fmi2GetString", "step complete", "value[]", Box::new(|f| unsafe { lib().fmi2GetString(f.c, &0, 1, null_mut()) })),
        ("fmi2SetReal", "step complete", "vr[]", Box::new(|f| unsafe { lib().fmi2SetReal(f.c, null(), 1, &1.0) })),
        ("fmi2SetReal", "step complete", "value[]", Box::new(|f| unsafe { lib().fmi2SetReal(f.c, &vr("tau_ext"), 1, null()) })),
        ("fmi2SetInteger", "instantiated", "vr[]", Box::new(|f| unsafe { lib().fmi2SetInteger(f.c, null(), 1, &1) })),
        ("fmi2SetInteger", "instantiated", "value[]", Box::new(|f| unsafe { lib().fmi2SetInteger(f.c, &vr("mechanism"), 1, null()) })),
        ("fmi2SetBoolean", "instantiated", "vr[]", Box::new(|f| unsafe { lib().fmi2SetBoolean(f.c, null(), 1, &1) })),
        ("fmi2SetBoolean", "instantiated", "value[]", Box::new(|f| unsafe { lib().fmi2SetBoolean(f.c, &vr("at_rest"), 1, null()) })),
        ("fmi2SetString", "instantiated", "vr[]", Box::new(|f| unsafe { lib().fmi2SetString(f.c, null(), 1, &c"x".as_ptr()) })),
        ("fmi2SetString", "instantiated", "value[]", Box::new(|f| unsafe { lib().fmi2SetString(f.c, &0, 1, null()) })),
        ("fmi2SetRealInputDerivatives", "step complete", "vr[]", Box::new(|f| unsafe { lib().fmi2SetRealInputDerivatives(f.c, null(), 1, &1, &1.0) })),
        ("fmi2SetRealInputDerivatives", "step complete", "order[]", Box::new(|f| unsafe { lib().fmi2SetRealInputDerivatives(f.c, &vr("P2"), 1, null(), &1.0) })),
        ("fmi2SetRealInputDerivatives", "step complete", "value[]", Box::new(|f| unsafe { lib().fmi2SetRealInputDerivatives(f.c, &vr("P2"), 1, &1, null()) })),
        ("fmi2GetRealOutputDerivatives", "step complete", "vr[]", Box::new(|f| { let mut v = 0.0; unsafe { lib().fmi2GetRealOutputDerivatives(f.c, null(), 1, &1, &mut v) } })),
        ("fmi2GetRealOutputDerivatives", "step complete", "order[]", Box::new(|f| { let mut v = 0.0; unsafe { lib().fmi2GetRealOutputDerivatives(f.c, &vr("x"), 1, null(), &mut v) } })),
        ("fmi2GetRealOutputDerivatives", "step complete", "value[]", Box::new(|f| unsafe { lib().fmi2GetRealOutputDerivatives(f.c, &vr("x"), 1, &1, null_mut()) })),
        ("fmi2SetDebugLogging", "step complete", "categories[]", Box::new(|f| unsafe { lib().fmi2SetDebugLogging(f.c, 1, 1, null()) })),
        ("fmi2SetDebugLogging", "step complete", "categories[0]", Box::new(|f| { let none: *const c_char = null(); unsafe { lib().fmi2SetDebugLogging(f.c, 1, 1, &none) } })),
        ("fmi2GetFMUstate", "step complete", "FMUstate", Box::new(|f| unsafe { lib().fmi2GetFMUstate(f.c, null_mut()) })),
        ("fmi2SetFMUstate", "step complete", "FMUstate", Box::new(|f| f.set_state(null_mut()))),
        ("fmi2FreeFMUstate", "step complete", "FMUstate", Box::new(|f| unsafe { lib().fmi2FreeFMUstate(f.c, null_mut()) })),
        ("fmi2SerializedFMUstateSize", "step complete", "FMUstate", Box::new(|f| { let mut n = 0; unsafe { lib().fmi2SerializedFMUstateSize(f.c, null_mut(), &mut n) } })),
        ("fmi2SerializedFMUstateSize", "step complete", "size", Box::new(move |f| state(f, &|s| unsafe { lib().fmi2SerializedFMUstateSize(f.c, s, null_mut()) }))),
        ("fmi2SerializeFMUstate", "step complete", "FMUstate", Box::new(|f| { let mut b = [0; 8]; unsafe { lib().fmi2SerializeFMUstate(f.c, null_mut(), b.as_mut_ptr(), 8) } })),
        ("fmi2SerializeFMUstate", "step complete", "serializedState[]", Box::new(move |f| state(f, &|s| {
            let size = f.serialize(s).len();
            unsafe { lib().fmi2SerializeFMUstate(f.c, s, null_mut(), size) }
        }))),
        ("fmi2DeSerializeFMUstate", "step complete", "serializedState[]", Box::new(|f| { let mut s = null_mut(); unsafe { lib().fmi2DeSerializeFMUstate(f.c, null(), 60, &mut s) } })),
        ("fmi2DeSerializeFMUstate", "step complete", "FMUstate", Box::new(|f| {
            let blob = f.snapshot();
            unsafe { lib().fmi2DeSerializeFMUstate(f.c, blob.as_ptr().cast(), blob.len(), null_mut()) }
        })),
        ("fmi2GetRealStatus", "step complete", "value", Box::new(|f| unsafe { lib().fmi2GetRealStatus(f.c, 2, null_mut()) })),
        ("fmi2GetBooleanStatus", "step complete", "value", Box::new(|f| unsafe { lib().fmi2GetBooleanStatus(f.c, 3, null_mut()) })),
    ];
    for (function, phase, what, call) in nulls {
        let says = [format!("{what} is a null pointer")];
        rows.push(row(in_phase(phase), function, &says, call));
    }
    // Not a pointer, but of the same kind: the size of the buffer and the blob.
    rows.push(row(in_phase("step complete"), "fmi2SerializeFMUstate", &["size = 3 is not the serialized size".into()], move |f| {
        state(f, &|s| { let mut b = [0; 3]; unsafe { lib().fmi2SerializeFMUstate(f.c, s, b.as_mut_ptr(), 3) } })
    }));
    rows.push(row(in_phase("step complete"), "fmi2DeSerializeFMUstate", &["refused the serialized FMU state: 10 bytes are fewer".into()], |f| {
        let (blob, mut s) = ([0; 10], null_mut());
        unsafe { lib().fmi2DeSerializeFMUstate(f.c, blob.as_ptr(), 10, &mut s) }
    }));
    rows.push(row(in_phase("step complete"), "fmi2GetRealStatus", &["unknown status kind 7".into()], |f| {
        let mut t = 0.0;
        unsafe { lib().fmi2GetRealStatus(f.c, 7, &mut t) }
    }));
}

/// Experiments and steps: tolerance, start and stop time; step sizes <= 0 or not finite, a
/// communication point that is not the instance's time, a step past the stop time, a step
/// too small to advance the time or so large that the time overflows.
fn step_rows(rows: &mut Vec<Row>) {
    /// (tolerance defined and value, start, stop defined and value, why)
    type ExperimentRow<'a> = ((i32, f64), f64, (i32, f64), &'a str);
    let experiments: &[ExperimentRow] = &[
        (
            (1, f64::NAN),
            0.0,
            (0, 0.0),
            "tolerance = NaN is invalid: must be a finite number",
        ),
        (
            (1, 0.0),
            0.0,
            (0, 0.0),
            "tolerance = 0 is invalid: must lie in [1e-13, 0.1]",
        ),
        ((1, -1e-6), 0.0, (0, 0.0), "tolerance = -1e-6 is invalid"),
        ((1, 1.0), 0.0, (0, 0.0), "tolerance = 1 is invalid"),
        (
            (0, 0.0),
            f64::NAN,
            (0, 0.0),
            "startTime = NaN must be a finite number",
        ),
        (
            (0, 0.0),
            f64::INFINITY,
            (0, 0.0),
            "startTime = inf must be a finite number",
        ),
        (
            (0, 0.0),
            0.0,
            (1, -1.0),
            "stopTime = -1 must be a finite number >= startTime = 0",
        ),
        ((0, 0.0), 0.0, (1, f64::NAN), "stopTime = NaN must be"),
        ((0, 0.0), 0.0, (1, f64::INFINITY), "stopTime = inf must be"),
    ];
    for &((tol_defined, tol), start, (stop_defined, stop), says) in experiments {
        rows.push(row(
            in_phase("instantiated"),
            "fmi2SetupExperiment",
            &[says.into()],
            move |f| unsafe {
                lib().fmi2SetupExperiment(f.c, tol_defined, tol, start, stop_defined, stop)
            },
        ));
    }
    let to_one =
        || -> Box<dyn Fn(&str) -> Fmu> { Box::new(|n| Fmu::initialized(n, &[], Some(1.0))) };
    type StepRow = (Box<dyn Fn(&str) -> Fmu>, f64, f64, String);
    let mut steps: Vec<StepRow> = vec![];
    for h in [0.0, -0.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        steps.push((
            to_one(),
            0.0,
            h,
            format!("communicationStepSize = {h} must be a finite number > 0"),
        ));
    }
    for (t, shown) in [
        (0.5, "0.5"),
        (-1.0, "-1"),
        (1e-9, "1e-9"),
        (f64::NAN, "NaN"),
        (f64::INFINITY, "inf"),
    ] {
        steps.push((
            to_one(),
            t,
            0.1,
            format!("currentCommunicationPoint = {shown} is not the instance's current time 0"),
        ));
    }
    steps.push((
        to_one(),
        0.0,
        1.5,
        "the step from 0 by 1.5 to 1.5 would pass stopTime = 1".into(),
    ));
    steps.push((to_one(), 0.0, 1.0 + 1e-9, "would pass stopTime = 1".into()));
    let starting_at = |t0: f64| -> Box<dyn Fn(&str) -> Fmu> {
        Box::new(move |n| {
            let f = Fmu::new(n, false);
            // SAFETY: a live instance.
            unsafe {
                assert_eq!(lib().fmi2SetupExperiment(f.c, 0, 0.0, t0, 0, 0.0), OK);
                assert_eq!(lib().fmi2EnterInitializationMode(f.c), OK);
                assert_eq!(lib().fmi2ExitInitializationMode(f.c), OK);
            }
            f
        })
    };
    steps.push((
        starting_at(1e6),
        1e6,
        1e-12,
        "communicationStepSize = 1e-12 is below the time resolution".into(),
    ));
    steps.push((
        starting_at(f64::MAX),
        f64::MAX,
        f64::MAX,
        "the step from 1.7976931348623157e308 by 1.7976931348623157e308 overflows".into(),
    ));
    for (make, t, h, says) in steps {
        rows.push(row(make, "fmi2DoStep", &[says], move |f| f.step(t, h)));
    }
}

/// Model exchange: array lengths that are not the model's, null arrays, states, times and
/// seeds that are not finite, references that are no state derivative, state or input.
fn model_exchange_rows(rows: &mut Vec<Row>) {
    type Bad = (&'static str, &'static str, &'static str, Call);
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
    for &(phase, function, says, call) in table {
        let make: Box<dyn Fn(&str) -> Fmu> = Box::new(move |name| me_in_phase(name, phase));
        rows.push(row(make, function, &[says.to_string()], call));
    }
}

#[test]
fn every_bad_input_is_refused_with_a_reason_and_changes_nothing() {
    let mut rows = vec![];
    value_rows(&mut rows);
    parameter_rows(&mut rows);
    reference_rows(&mut rows);
    null_rows(&mut rows);
    step_rows(&mut rows);
    model_exchange_rows(&mut rows);
    for (i, r) in rows.iter().enumerate() {
        let f = (r.make)(&format!("bad input {i} {}", r.function));
        assert_refused(&f, r.function, &r.says, &r.call);
    }
    assert!(rows.len() > 300, "{} rows", rows.len());
}
