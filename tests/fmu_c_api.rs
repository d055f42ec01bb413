//! The packaged binary's C API called directly, through the `fmi-sys` bindings (the `fmi`
//! crate's own): every function in every phase (the state machine), null and foreign
//! pointers, argument errors, input ramps, output derivatives, status queries and the log
//! categories. Log messages arrive through fmi-sys's variadic logger and the `log` facade.

mod packaged;

use fmi_sys::fmi2 as sys;
use log::Level;
use packaged::{GUID, vr};
use std::ffi::{CString, c_char, c_void};
use std::ptr::{null, null_mut};
use std::sync::{Mutex, Once, OnceLock};
use sys::{fmi2Component, fmi2FMUstate, fmi2Status};

const OK: fmi2Status = sys::fmi2Status_fmi2OK;
const DISCARD: fmi2Status = sys::fmi2Status_fmi2Discard;
const ERROR: fmi2Status = sys::fmi2Status_fmi2Error;

fn lib() -> &'static sys::Fmi2Binding {
    static LIB: OnceLock<sys::Fmi2Binding> = OnceLock::new();
    // SAFETY: the FMU binary has no initialization side effects.
    LIB.get_or_init(|| {
        unsafe { sys::Fmi2Binding::new(packaged::binary()) }.expect("load the FMU binary")
    })
}

/// Every log record, as (instance name, level, message).
struct Capture(Mutex<Vec<(String, Level, String)>>);

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        self.0
            .lock()
            .unwrap()
            .push((r.target().into(), r.level(), r.args().to_string()));
    }
    fn flush(&self) {}
}

static CAPTURE: Capture = Capture(Mutex::new(Vec::new()));

/// One instance, named uniquely per test so that its log records can be told apart.
struct Fmu {
    c: fmi2Component,
    name: String,
}

fn callbacks() -> sys::fmi2CallbackFunctions {
    sys::fmi2CallbackFunctions {
        logger: Some(sys::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    }
}

fn instantiate(name: &str, kind: sys::fmi2Type, guid: &str, logging_on: bool) -> fmi2Component {
    static INSTALL: Once = Once::new();
    INSTALL.call_once(|| {
        log::set_logger(&CAPTURE).expect("no other logger");
        log::set_max_level(log::LevelFilter::Trace);
    });
    let (name, guid) = (CString::new(name).unwrap(), CString::new(guid).unwrap());
    // The callbacks live on this stack frame only: the FMU must copy them.
    let callbacks = callbacks();
    // SAFETY: valid strings and callbacks for the duration of the call.
    unsafe {
        lib().fmi2Instantiate(
            name.as_ptr(),
            kind,
            guid.as_ptr(),
            null(),
            &callbacks,
            0,
            logging_on.into(),
        )
    }
}

impl Fmu {
    fn new(name: &str, logging_on: bool) -> Fmu {
        let c = instantiate(name, sys::fmi2Type_fmi2CoSimulation, GUID, logging_on);
        assert!(!c.is_null(), "instantiate {name}");
        Fmu {
            c,
            name: name.into(),
        }
    }

    /// An instance in `phase` (one of the names the FMU's messages use).
    fn in_phase(name: &str, phase: &str) -> Fmu {
        let f = Fmu::new(name, false);
        let l = lib();
        // SAFETY: a live instance.
        unsafe {
            if phase == "instantiated" {
                return f;
            }
            assert_eq!(l.fmi2EnterInitializationMode(f.c), OK);
            if phase == "step failed" {
                assert_eq!(f.set_real("tau_ext", 1e300), OK);
            }
            if phase != "initialization mode" {
                assert_eq!(l.fmi2ExitInitializationMode(f.c), OK);
            }
            match phase {
                "step failed" => assert_eq!(l.fmi2DoStep(f.c, 0.0, 1.0, 1), DISCARD),
                "terminated" => assert_eq!(l.fmi2Terminate(f.c), OK),
                _ => {}
            }
        }
        f
    }

    fn messages(&self) -> Vec<(Level, String)> {
        let all = CAPTURE.0.lock().unwrap();
        all.iter()
            .filter(|(n, _, _)| *n == self.name)
            .map(|(_, l, m)| (*l, m.clone()))
            .collect()
    }

    fn last(&self) -> String {
        self.messages()
            .last()
            .map(|(_, m)| m.clone())
            .unwrap_or_default()
    }

    fn set_real(&self, name: &str, value: f64) -> fmi2Status {
        // SAFETY: one value reference and one value.
        unsafe { lib().fmi2SetReal(self.c, &vr(name), 1, &value) }
    }

    fn get_real(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        // SAFETY: one value reference and one value.
        assert_eq!(
            unsafe { lib().fmi2GetReal(self.c, &vr(name), 1, &mut v) },
            OK,
            "get {name}"
        );
        v
    }

    fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { lib().fmi2DoStep(self.c, t, h, 1) }
    }

    fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = null_mut();
        // SAFETY: a live instance and an output slot.
        assert_eq!(unsafe { lib().fmi2GetFMUstate(self.c, &mut s) }, OK);
        s
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { lib().fmi2FreeInstance(self.c) }
    }
}

const PHASES: [&str; 5] = [
    "instantiated",
    "initialization mode",
    "step complete",
    "step failed",
    "terminated",
];
const ANY: &[&str] = &PHASES;
const INSTANTIATED: &[&str] = &["instantiated"];
const READABLE: &[&str] = &[
    "initialization mode",
    "step complete",
    "step failed",
    "terminated",
];
const SETTABLE: &[&str] = &["instantiated", "initialization mode", "step complete"];
const SIMULATED: &[&str] = &["step complete", "step failed", "terminated"];
const STATUS: &[&str] = SIMULATED;

type Call = fn(&Fmu) -> fmi2Status;

/// Every function that takes an instance, with the phases FMI 2.0 allows it in and a call
/// whose arguments are valid.
#[rustfmt::skip]
const FUNCTIONS: &[(&str, &[&str], Call)] = &[
    ("fmi2SetDebugLogging", ANY, |f| unsafe { lib().fmi2SetDebugLogging(f.c, 1, 0, null()) }),
    ("fmi2SetupExperiment", INSTANTIATED, |f| unsafe { lib().fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0) }),
    ("fmi2EnterInitializationMode", INSTANTIATED, |f| unsafe { lib().fmi2EnterInitializationMode(f.c) }),
    ("fmi2ExitInitializationMode", &["initialization mode"], |f| unsafe { lib().fmi2ExitInitializationMode(f.c) }),
    ("fmi2Terminate", &["step complete", "step failed"], |f| unsafe { lib().fmi2Terminate(f.c) }),
    ("fmi2Reset", ANY, |f| unsafe { lib().fmi2Reset(f.c) }),
    ("fmi2GetReal", READABLE, |f| { let mut v = 0.0; unsafe { lib().fmi2GetReal(f.c, &vr("M12"), 1, &mut v) } }),
    ("fmi2GetInteger", READABLE, |f| { let mut v = 0; unsafe { lib().fmi2GetInteger(f.c, &vr("mode_2"), 1, &mut v) } }),
    ("fmi2GetBoolean", READABLE, |f| { let mut v = 0; unsafe { lib().fmi2GetBoolean(f.c, &vr("at_rest"), 1, &mut v) } }),
    ("fmi2GetString", READABLE, |f| unsafe { lib().fmi2GetString(f.c, null(), 0, null_mut()) }),
    ("fmi2SetReal", SETTABLE, |f| f.set_real("tau_ext", 1.0)),
    ("fmi2SetInteger", SETTABLE, |f| unsafe { lib().fmi2SetInteger(f.c, null(), 0, null()) }),
    ("fmi2SetBoolean", SETTABLE, |f| unsafe { lib().fmi2SetBoolean(f.c, null(), 0, null()) }),
    ("fmi2SetString", SETTABLE, |f| unsafe { lib().fmi2SetString(f.c, null(), 0, null()) }),
    ("fmi2GetFMUstate", ANY, |f| {
        let mut s: fmi2FMUstate = null_mut();
        let status = unsafe { lib().fmi2GetFMUstate(f.c, &mut s) };
        unsafe { lib().fmi2FreeFMUstate(f.c, &mut s) };
        status
    }),
    ("fmi2SetFMUstate", ANY, |f| {
        let donor = Fmu::new(&format!("{}-donor", f.name), false);
        let mut s = donor.get_state();
        let status = unsafe { lib().fmi2SetFMUstate(f.c, s) };
        unsafe { lib().fmi2FreeFMUstate(donor.c, &mut s) };
        status
    }),
    ("fmi2FreeFMUstate", ANY, |f| { let mut s: fmi2FMUstate = null_mut(); unsafe { lib().fmi2FreeFMUstate(f.c, &mut s) } }),
    ("fmi2SerializedFMUstateSize", ANY, |f| {
        let donor = Fmu::new(&format!("{}-donor", f.name), false);
        let (mut s, mut size) = (donor.get_state(), 0);
        let status = unsafe { lib().fmi2SerializedFMUstateSize(f.c, s, &mut size) };
        unsafe { lib().fmi2FreeFMUstate(donor.c, &mut s) };
        status
    }),
    ("fmi2GetRealOutputDerivatives", SIMULATED, |f| {
        let mut v = 0.0;
        unsafe { lib().fmi2GetRealOutputDerivatives(f.c, &vr("x"), 1, &1, &mut v) }
    }),
    ("fmi2SetRealInputDerivatives", SETTABLE, |f| unsafe { lib().fmi2SetRealInputDerivatives(f.c, &vr("tau_ext"), 1, &1, &0.0) }),
    ("fmi2DoStep", &["step complete"], |f| f.step(0.0, 0.001)),
    ("fmi2GetStatus", STATUS, |f| { let mut s = 0; unsafe { lib().fmi2GetStatus(f.c, sys::fmi2StatusKind_fmi2DoStepStatus, &mut s) } }),
    ("fmi2GetRealStatus", STATUS, |f| { let mut t = 0.0; unsafe { lib().fmi2GetRealStatus(f.c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) } }),
    ("fmi2GetIntegerStatus", STATUS, |f| { let mut i = 0; unsafe { lib().fmi2GetIntegerStatus(f.c, sys::fmi2StatusKind_fmi2DoStepStatus, &mut i) } }),
    ("fmi2GetBooleanStatus", STATUS, |f| { let mut b = 0; unsafe { lib().fmi2GetBooleanStatus(f.c, sys::fmi2StatusKind_fmi2Terminated, &mut b) } }),
    ("fmi2GetStringStatus", STATUS, |f| { let mut s = null(); unsafe { lib().fmi2GetStringStatus(f.c, sys::fmi2StatusKind_fmi2PendingStatus, &mut s) } }),
];

#[test]
fn every_function_is_guarded_by_the_state_machine() {
    for (function, allowed, call) in FUNCTIONS {
        for phase in PHASES {
            let f = Fmu::in_phase(&format!("machine {function} {phase}"), phase);
            let status = call(&f);
            let illegal =
                format!("{function}: illegal call sequence: not allowed in the {phase} state");
            if allowed.contains(&phase) {
                assert_ne!(f.last(), illegal, "{function} is allowed in {phase}");
                assert!(
                    status == OK || status == DISCARD,
                    "{function} in {phase}: {status}: {}",
                    f.last()
                );
            } else {
                assert_eq!((status, f.last()), (ERROR, illegal.clone()));
            }
        }
    }
}

#[test]
fn unsupported_functions_say_so() {
    let f = Fmu::in_phase("unsupported", "step complete");
    let mut dv = 0.0;
    // SAFETY: one unknown, one known.
    let status = unsafe {
        lib().fmi2GetDirectionalDerivative(f.c, &vr("M12"), 1, &vr("tau_ext"), 1, &1.0, &mut dv)
    };
    assert_eq!(status, ERROR);
    assert!(
        f.last()
            .contains("directional derivatives are not supported"),
        "{}",
        f.last()
    );
    assert_eq!(unsafe { lib().fmi2CancelStep(f.c) }, ERROR);
    assert!(
        f.last()
            .starts_with("fmi2CancelStep: fmi2DoStep is synchronous"),
        "{}",
        f.last()
    );
}

#[test]
fn null_and_foreign_pointers_are_errors_not_crashes() {
    let l = lib();
    // SAFETY: the calls under test must survive these arguments.
    unsafe {
        assert_eq!(l.fmi2DoStep(null_mut(), 0.0, 1.0, 1), ERROR);
        assert_eq!(l.fmi2Reset(null_mut()), ERROR);
        let mut local = 0u64;
        let foreign = (&raw mut local).cast::<c_void>();
        assert_eq!(
            l.fmi2Terminate(foreign),
            ERROR,
            "not an instance of this FMU"
        );
        l.fmi2FreeInstance(null_mut());
        l.fmi2FreeInstance(foreign);

        let f = Fmu::in_phase("pointers", "step complete");
        let mut v = 0.0;
        assert_eq!(l.fmi2GetReal(f.c, null(), 1, &mut v), ERROR);
        assert!(f.last().contains("vr[] is a null pointer"), "{}", f.last());
        assert_eq!(l.fmi2GetReal(f.c, &vr("M12"), 1, null_mut()), ERROR);
        assert!(
            f.last().contains("value[] is a null pointer"),
            "{}",
            f.last()
        );
        assert_eq!(
            l.fmi2GetReal(f.c, null(), 0, null_mut()),
            OK,
            "no values, no pointers needed"
        );
        assert_eq!(l.fmi2SetReal(f.c, &vr("tau_ext"), 1, null()), ERROR);
        assert_eq!(l.fmi2SetDebugLogging(f.c, 1, 1, null()), ERROR);
        let no_name: *const c_char = null();
        assert_eq!(l.fmi2SetDebugLogging(f.c, 1, 1, &no_name), ERROR);
        assert!(
            f.last().contains("categories[0] is a null pointer"),
            "{}",
            f.last()
        );

        assert_eq!(l.fmi2GetFMUstate(f.c, null_mut()), ERROR);
        assert_eq!(l.fmi2SetFMUstate(f.c, null_mut()), ERROR);
        assert_eq!(l.fmi2SetFMUstate(f.c, foreign), ERROR);
        assert!(
            f.last().contains("is not an FMU state of this FMU"),
            "{}",
            f.last()
        );
        let mut garbage = foreign;
        assert_eq!(
            l.fmi2GetFMUstate(f.c, &mut garbage),
            ERROR,
            "*FMUstate must be NULL or a state"
        );
        let mut s = f.get_state();
        let stale = s;
        assert_eq!(l.fmi2SerializedFMUstateSize(f.c, s, null_mut()), ERROR);
        assert_eq!(l.fmi2FreeFMUstate(f.c, &mut s), OK);
        assert!(s.is_null());
        assert_eq!(
            l.fmi2FreeFMUstate(f.c, &mut s),
            OK,
            "freeing NULL is nothing"
        );
        let mut again = stale;
        assert_eq!(
            l.fmi2FreeFMUstate(f.c, &mut again),
            ERROR,
            "a double free is refused"
        );
        assert_eq!(
            l.fmi2SetFMUstate(f.c, stale),
            ERROR,
            "a freed state is refused"
        );
        assert_eq!(l.fmi2DeSerializeFMUstate(f.c, null(), 10, &mut s), ERROR);

        let c = f.c;
        drop(f);
        assert_eq!(
            l.fmi2DoStep(c, 0.0, 1.0, 1),
            ERROR,
            "a freed instance is refused"
        );
        l.fmi2FreeInstance(c);
    }
}

#[test]
fn instantiate_refuses_what_it_cannot_serve() {
    let l = lib();
    let cs = sys::fmi2Type_fmi2CoSimulation;
    let name = "refusals";
    let messages = || -> Vec<String> {
        let all = CAPTURE.0.lock().unwrap();
        all.iter()
            .filter(|(n, _, _)| n == name)
            .map(|(_, _, m)| m.clone())
            .collect()
    };
    assert!(instantiate(name, sys::fmi2Type_fmi2ModelExchange, GUID, false).is_null());
    assert!(
        messages()
            .last()
            .unwrap()
            .contains("fmuType = 0 is not supported")
    );
    assert!(instantiate(name, cs, "{bad}", false).is_null());
    assert!(
        messages()
            .last()
            .unwrap()
            .contains("fmuGUID {bad} does not match")
    );
    assert!(instantiate("", cs, GUID, false).is_null());
    let guid = CString::new(GUID).unwrap();
    // SAFETY: the refusals under test.
    unsafe {
        assert!(
            l.fmi2Instantiate(c"x".as_ptr(), cs, guid.as_ptr(), null(), null(), 0, 0)
                .is_null()
        );
        let callbacks = callbacks();
        assert!(
            l.fmi2Instantiate(null(), cs, guid.as_ptr(), null(), &callbacks, 0, 0)
                .is_null()
        );
        assert!(
            l.fmi2Instantiate(c"x".as_ptr(), cs, null(), null(), &callbacks, 0, 0)
                .is_null()
        );
        let silent = sys::fmi2CallbackFunctions {
            logger: None,
            ..callbacks
        };
        let c = l.fmi2Instantiate(c"silent".as_ptr(), cs, guid.as_ptr(), null(), &silent, 0, 1);
        assert!(!c.is_null(), "no logger is fine");
        assert_eq!(
            l.fmi2DoStep(c, 0.0, 1.0, 1),
            ERROR,
            "errors without a logger"
        );
        l.fmi2FreeInstance(c);
    }
}

#[test]
fn variables_are_checked_for_reference_type_and_causality() {
    let l = lib();
    let f = Fmu::in_phase("variables", "initialization mode");
    // SAFETY: valid arrays.
    unsafe {
        assert_eq!(l.fmi2SetReal(f.c, &9999, 1, &1.0), ERROR);
        assert!(
            f.last().contains("unknown value reference 9999"),
            "{}",
            f.last()
        );
        assert_eq!(l.fmi2SetInteger(f.c, &vr("J1"), 1, &1), ERROR);
        assert!(f.last().contains("J1 (value reference"), "{}", f.last());
        let mut b = 0;
        assert_eq!(l.fmi2GetBoolean(f.c, &vr("M12"), 1, &mut b), ERROR);
        assert_eq!(l.fmi2SetReal(f.c, &vr("F2"), 1, &1.0), ERROR);
        assert!(
            f.last().contains("F2 is computed by the FMU"),
            "{}",
            f.last()
        );
        assert_eq!(l.fmi2SetBoolean(f.c, &vr("at_rest"), 1, &1), ERROR);
        let mut s: *const c_char = null();
        assert_eq!(l.fmi2GetString(f.c, &vr("J1"), 1, &mut s), ERROR);
        assert!(f.last().contains("not of type String"), "{}", f.last());
        assert_eq!(l.fmi2SetInteger(f.c, &vr("mechanism"), 1, &0), ERROR);
        assert!(
            f.last().contains("mechanism = 0 is invalid"),
            "{}",
            f.last()
        );
        // All or nothing: the valid first value is not applied either.
        let refs = [vr("J2"), vr("f0_2")];
        assert_eq!(
            l.fmi2SetReal(f.c, refs.as_ptr(), 2, [500.0, -0.1].as_ptr()),
            ERROR
        );
        assert!(
            f.last().contains("f0_2 = -0.1 is invalid: must be >= 0"),
            "{}",
            f.last()
        );
        assert_eq!(f.get_real("J2"), 400.0);
        assert_eq!(f.set_real("c13", f64::NAN), ERROR);
        assert!(f.last().contains("c13 = NaN is invalid"), "{}", f.last());
    }
}

#[test]
fn steps_are_checked_against_time_and_stop_time() {
    let l = lib();
    let f = Fmu::new("steps", false);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(l.fmi2SetupExperiment(f.c, 1, f64::NAN, 0.0, 0, 0.0), ERROR);
        assert_eq!(l.fmi2SetupExperiment(f.c, 1, 1e-6, 0.0, 1, -1.0), ERROR);
        assert!(f.last().contains("stopTime = -1"), "{}", f.last());
        assert_eq!(l.fmi2SetupExperiment(f.c, 1, 1e-7, 0.0, 1, 1.0), OK);
        assert_eq!(l.fmi2EnterInitializationMode(f.c), OK);
        assert_eq!(l.fmi2ExitInitializationMode(f.c), OK);
    }
    for (t, h, why) in [
        (0.0, 0.0, "communicationStepSize = 0 must be"),
        (0.0, -1.0, "communicationStepSize = -1 must be"),
        (0.0, f64::NAN, "communicationStepSize = NaN"),
        (
            0.5,
            0.1,
            "currentCommunicationPoint = 0.5 is not the instance's current time 0",
        ),
        (0.0, 1.5, "would pass stopTime = 1"),
    ] {
        assert_eq!(f.step(t, h), ERROR);
        assert!(
            f.last().starts_with("fmi2DoStep: ") && f.last().contains(why),
            "{}",
            f.last()
        );
    }
    assert_eq!(f.step(0.0, 1.0), OK, "the refused steps changed nothing");
    let mut t = 0.0;
    // SAFETY: an output slot.
    assert_eq!(
        unsafe { l.fmi2GetRealStatus(f.c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) },
        OK
    );
    assert_eq!(t, 1.0);
}

#[test]
fn input_ramps_are_integrated_and_output_derivatives_reported() {
    let l = lib();
    let ramped = |name: &str, h: f64| {
        let f = Fmu::in_phase(name, "initialization mode");
        // SAFETY: valid arrays.
        unsafe {
            assert_eq!(
                l.fmi2SetRealInputDerivatives(f.c, &vr("tau_ext"), 1, &1, &2000.0),
                OK
            );
            assert_eq!(l.fmi2ExitInitializationMode(f.c), OK);
        }
        let n = (2.0 / h).round() as usize;
        let mut t = 0.0;
        for k in 1..=n {
            let next = k as f64 * h;
            assert_eq!(f.step(t, next - t), OK);
            t = next;
        }
        f
    };
    let coarse = ramped("ramp coarse", 0.5);
    let fine = ramped("ramp fine", 0.01);
    assert!(
        (coarse.get_real("tau_ext") - 4000.0).abs() < 1e-6,
        "the input follows its ramp"
    );
    for name in ["w1", "M12", "x", "E_motor"] {
        let (a, b) = (coarse.get_real(name), fine.get_real(name));
        assert!(
            (a - b).abs() <= 1e-9 * a.abs().max(1.0),
            "{name}: {a} vs {b}: depends on the step"
        );
    }
    // SAFETY: valid arrays.
    unsafe {
        let f = &fine;
        let mut d = [0.0; 2];
        let refs = [vr("x"), vr("M_motor")];
        assert_eq!(
            l.fmi2GetRealOutputDerivatives(f.c, refs.as_ptr(), 2, [1, 1].as_ptr(), d.as_mut_ptr()),
            OK
        );
        assert!(
            (d[0] - f.get_real("v")).abs() <= 1e-12 * d[0].abs(),
            "der(x) = v"
        );
        assert!(d[1].is_finite());
        assert_eq!(
            l.fmi2GetRealOutputDerivatives(f.c, &vr("M12_peak"), 1, &1, d.as_mut_ptr()),
            ERROR
        );
        assert!(
            f.last().contains("der(M12_peak) is not defined"),
            "{}",
            f.last()
        );
        assert_eq!(
            l.fmi2GetRealOutputDerivatives(f.c, &vr("x"), 1, &2, d.as_mut_ptr()),
            ERROR
        );
        assert_eq!(
            l.fmi2GetRealOutputDerivatives(f.c, &vr("J1"), 1, &1, d.as_mut_ptr()),
            ERROR
        );
        assert_eq!(
            l.fmi2SetRealInputDerivatives(f.c, &vr("P2"), 1, &2, &1.0),
            ERROR
        );
        assert!(f.last().contains("order 2"), "{}", f.last());
        assert_eq!(
            l.fmi2SetRealInputDerivatives(f.c, &vr("J1"), 1, &1, &1.0),
            ERROR
        );
        assert_eq!(
            l.fmi2SetRealInputDerivatives(f.c, &vr("P2"), 1, &1, &f64::INFINITY),
            ERROR
        );
    }
}

#[test]
fn status_queries_answer_what_they_can() {
    let l = lib();
    let f = Fmu::in_phase("status", "step complete");
    // SAFETY: output slots.
    unsafe {
        let mut b = 1;
        assert_eq!(
            l.fmi2GetBooleanStatus(f.c, sys::fmi2StatusKind_fmi2Terminated, &mut b),
            OK
        );
        assert_eq!(b, 0);
        let mut s = OK;
        assert_eq!(
            l.fmi2GetStatus(f.c, sys::fmi2StatusKind_fmi2DoStepStatus, &mut s),
            DISCARD
        );
        assert!(
            f.last().contains("fmi2DoStepStatus is not available"),
            "{}",
            f.last()
        );
        let mut i = 0;
        assert_eq!(
            l.fmi2GetIntegerStatus(f.c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut i),
            DISCARD
        );
        let mut t = 0.0;
        assert_eq!(l.fmi2GetRealStatus(f.c, 7, &mut t), ERROR);
        assert!(f.last().contains("unknown status kind 7"), "{}", f.last());
        assert_eq!(
            l.fmi2GetRealStatus(f.c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, null_mut()),
            ERROR
        );
    }
}

#[test]
fn debug_logging_switches_categories_all_or_nothing() {
    let l = lib();
    let f = Fmu::in_phase("categories", "step complete");
    let names = |list: &[&std::ffi::CStr]| list.iter().map(|c| c.as_ptr()).collect::<Vec<_>>();
    // SAFETY: valid category arrays.
    unsafe {
        let unknown = names(&[c"logEvents", c"50%s"]);
        assert_eq!(l.fmi2SetDebugLogging(f.c, 1, 2, unknown.as_ptr()), ERROR);
        assert!(
            f.last().contains("unknown log category \"50%s\""),
            "a % is no format: {}",
            f.last()
        );
        let before = f.messages().len();
        for k in 1..=260 {
            assert_eq!(f.step((k - 1) as f64 * 0.1, 0.1), OK);
        }
        assert_eq!(
            f.messages().len(),
            before,
            "logEvents stayed off: the refused call changed nothing"
        );

        let events = names(&[c"logEvents"]);
        assert_eq!(l.fmi2SetDebugLogging(f.c, 1, 1, events.as_ptr()), OK);
        let g = Fmu::in_phase("categories events", "step complete");
        assert_eq!(l.fmi2SetDebugLogging(g.c, 1, 1, events.as_ptr()), OK);
        for k in 1..=260 {
            assert_eq!(g.step((k - 1) as f64 * 0.1, 0.1), OK);
        }
        let logged = g.messages();
        assert!(
            logged
                .iter()
                .any(|(level, m)| *level == Level::Info
                    && m.contains("wheel 2 contact stick -> skid"))
        );

        let errors = names(&[c"logStatusError"]);
        assert_eq!(l.fmi2SetDebugLogging(g.c, 0, 1, errors.as_ptr()), OK);
        let count = g.messages().len();
        assert_eq!(g.step(0.0, 0.1), ERROR);
        assert_eq!(
            g.messages().len(),
            count,
            "errors switched off are not logged"
        );
        assert_eq!(l.fmi2SetDebugLogging(g.c, 1, 0, null()), OK);
        assert_eq!(g.step(0.0, 0.1), ERROR);
        assert!(
            g.last()
                .starts_with("fmi2DoStep: currentCommunicationPoint = 0"),
            "{}",
            g.last()
        );
    }
}
