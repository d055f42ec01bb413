//! The packaged binary's C API called directly, through the `fmi-sys` bindings (the `fmi`
//! crate's own): an instance in any phase, its log messages (they arrive through fmi-sys's
//! variadic logger and the `log` facade), its FMU state as bytes, the functions with the
//! phases FMI 2.0 allows them in, and the check of a refused call.
#![allow(dead_code)] // each test binary uses a different part of this module

use crate::packaged::{self, guid, vr};
use fmi_sys::fmi2 as sys;
use fmu_interface::{Causality, FmiType};
use log::Level;
use raildrive::model::variables::VARIABLES;
use std::ffi::CString;
use std::ptr::{null, null_mut};
use std::sync::{Mutex, Once, OnceLock};
pub use sys::{fmi2Component, fmi2FMUstate, fmi2Status};

pub const OK: fmi2Status = sys::fmi2Status_fmi2OK;
pub const DISCARD: fmi2Status = sys::fmi2Status_fmi2Discard;
pub const ERROR: fmi2Status = sys::fmi2Status_fmi2Error;

pub fn lib() -> &'static sys::Fmi2Binding {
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

/// The messages logged for the instance named `name`, in order.
pub fn messages_of(name: &str) -> Vec<(Level, String)> {
    let all = CAPTURE.0.lock().unwrap();
    all.iter()
        .filter(|(n, _, _)| n == name)
        .map(|(_, l, m)| (*l, m.clone()))
        .collect()
}

pub fn callbacks() -> sys::fmi2CallbackFunctions {
    sys::fmi2CallbackFunctions {
        logger: Some(sys::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    }
}

/// Makes the `log` facade, which fmi-sys's logger writes to, keep every record.
pub fn capture_log() {
    static INSTALL: Once = Once::new();
    INSTALL.call_once(|| {
        log::set_logger(&CAPTURE).expect("no other logger");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

pub fn instantiate(name: &str, kind: sys::fmi2Type, guid: &str, logging_on: bool) -> fmi2Component {
    capture_log();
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

/// One instance, named uniquely per test so that its log records can be told apart.
pub struct Fmu {
    pub c: fmi2Component,
    pub name: String,
}

impl Fmu {
    pub fn new(name: &str, logging_on: bool) -> Fmu {
        let c = instantiate(name, sys::fmi2Type_fmi2CoSimulation, guid(), logging_on);
        assert!(!c.is_null(), "instantiate {name}");
        Fmu {
            c,
            name: name.into(),
        }
    }

    /// An instance in `phase` (one of [`PHASES`], the names the FMU's messages use).
    pub fn in_phase(name: &str, phase: &str) -> Fmu {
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

    /// An instance stepping from 0 with the Real parameters and inputs `values` set in
    /// initialization mode, and a stop time.
    pub fn initialized(name: &str, values: &[(&str, f64)], stop: Option<f64>) -> Fmu {
        let f = Fmu::new(name, false);
        // SAFETY: a live instance.
        unsafe {
            let (defined, stop) = (stop.is_some().into(), stop.unwrap_or(0.0));
            assert_eq!(
                lib().fmi2SetupExperiment(f.c, 0, 0.0, 0.0, defined, stop),
                OK
            );
            assert_eq!(lib().fmi2EnterInitializationMode(f.c), OK);
        }
        for (name, x) in values {
            assert_eq!(f.set_real(name, *x), OK, "{name} = {x}: {}", f.last());
        }
        // SAFETY: a live instance.
        assert_eq!(
            unsafe { lib().fmi2ExitInitializationMode(f.c) },
            OK,
            "{}",
            f.last()
        );
        f
    }

    pub fn messages(&self) -> Vec<(Level, String)> {
        messages_of(&self.name)
    }

    pub fn last(&self) -> String {
        self.messages()
            .last()
            .map(|(_, m)| m.clone())
            .unwrap_or_default()
    }

    pub fn set_real(&self, name: &str, value: f64) -> fmi2Status {
        // SAFETY: one value reference and one value.
        unsafe { lib().fmi2SetReal(self.c, &vr(name), 1, &value) }
    }

    pub fn get_real(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        // SAFETY: one value reference and one value.
        assert_eq!(
            unsafe { lib().fmi2GetReal(self.c, &vr(name), 1, &mut v) },
            OK,
            "get {name}"
        );
        v
    }

    /// Reals by value reference, or `None` where they cannot be read.
    pub fn get_reals(&self, vrs: &[u32]) -> Option<Vec<f64>> {
        let mut v = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of vrs.len() elements.
        let status = unsafe { lib().fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (status == OK).then_some(v)
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { lib().fmi2DoStep(self.c, t, h, 1) }
    }

    /// fmi2LastSuccessfulTime.
    pub fn time(&self) -> f64 {
        let mut t = f64::NAN;
        // SAFETY: an output slot.
        let status = unsafe {
            lib().fmi2GetRealStatus(self.c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t)
        };
        assert_eq!(status, OK, "fmi2LastSuccessfulTime: {}", self.last());
        t
    }

    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = null_mut();
        // SAFETY: a live instance and an output slot.
        assert_eq!(unsafe { lib().fmi2GetFMUstate(self.c, &mut s) }, OK);
        s
    }

    pub fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        // SAFETY: a state of this binary (or the refusal under test).
        unsafe { lib().fmi2SetFMUstate(self.c, s) }
    }

    pub fn free_state(&self, mut s: fmi2FMUstate) {
        // SAFETY: a live state.
        assert_eq!(unsafe { lib().fmi2FreeFMUstate(self.c, &mut s) }, OK);
    }

    /// The serialized form of the FMU state `s`.
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0;
        // SAFETY: a live state, an output slot, then a buffer of `size` bytes.
        unsafe {
            assert_eq!(lib().fmi2SerializedFMUstateSize(self.c, s, &mut size), OK);
            let mut blob = vec![0u8; size];
            let status = lib().fmi2SerializeFMUstate(self.c, s, blob.as_mut_ptr().cast(), size);
            assert_eq!(status, OK);
            blob
        }
    }

    /// Everything the instance simulates, as bytes: two are equal exactly when the
    /// instances are in the same state.
    pub fn snapshot(&self) -> Vec<u8> {
        let s = self.get_state();
        let blob = self.serialize(s);
        self.free_state(s);
        blob
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { lib().fmi2FreeInstance(self.c) }
    }
}

pub const PHASES: [&str; 5] = [
    "instantiated",
    "initialization mode",
    "step complete",
    "step failed",
    "terminated",
];
const ANY: &[&str] = &PHASES;
const INSTANTIATED: &[&str] = &["instantiated"];
pub const READABLE: &[&str] = &[
    "initialization mode",
    "step complete",
    "step failed",
    "terminated",
];
const SETTABLE: &[&str] = &["instantiated", "initialization mode", "step complete"];
const SIMULATED: &[&str] = &["step complete", "step failed", "terminated"];
const STATUS: &[&str] = SIMULATED;

pub type Call = fn(&Fmu) -> fmi2Status;

/// Every function that takes an instance, with the phases FMI 2.0 allows it in and a call
/// whose arguments are valid.
#[rustfmt::skip]
pub const FUNCTIONS: &[(&str, &[&str], Call)] = &[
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
        let s = donor.get_state();
        let status = f.set_state(s);
        donor.free_state(s);
        status
    }),
    ("fmi2FreeFMUstate", ANY, |f| { let mut s: fmi2FMUstate = null_mut(); unsafe { lib().fmi2FreeFMUstate(f.c, &mut s) } }),
    ("fmi2SerializedFMUstateSize", ANY, |f| {
        let donor = Fmu::new(&format!("{}-donor", f.name), false);
        let (s, mut size) = (donor.get_state(), 0);
        let status = unsafe { lib().fmi2SerializedFMUstateSize(f.c, s, &mut size) };
        donor.free_state(s);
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

/// The value references of the Real parameters and inputs.
pub fn knowns() -> Vec<u32> {
    (0..VARIABLES.len() as u32)
        .filter(|&r| {
            let v = &VARIABLES[r as usize];
            v.fmi_type() == FmiType::Real
                && matches!(v.causality(), Causality::Parameter | Causality::Input)
        })
        .collect()
}

/// What docs/interface.md "Bad input" demands of a refused call `call` on `f`, named `function`:
/// `fmi2Error`; a message that starts with the function's name and contains each of `says`;
/// the instance exactly as before (its FMU state, byte for byte, and the parameters and inputs
/// read back where they can be read); and the calls the standard
/// allows after an error working: fmi2SetFMUstate (back to the state before), fmi2Reset,
/// and afterwards a fresh start (fmi2FreeInstance follows when `f` is dropped).
pub fn assert_refused(
    f: &Fmu,
    function: &str,
    says: &[String],
    call: impl FnOnce(&Fmu) -> fmi2Status,
) {
    let before = f.get_state();
    let bytes = f.serialize(before);
    let knowns = knowns();
    let values = f.get_reals(&knowns);
    let status = call(f);
    let message = f.last();
    let context = format!("{function} ({}): {message:?}", f.name);
    assert_eq!(status, ERROR, "{context}");
    assert!(message.starts_with(&format!("{function}: ")), "{context}");
    for s in says {
        assert!(message.contains(s.as_str()), "{context} should say {s:?}");
    }
    assert!(
        f.snapshot() == bytes,
        "{context}: the refused call changed the instance"
    );
    let bits = |v: Option<Vec<f64>>| v.map(|v| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>());
    assert_eq!(
        bits(f.get_reals(&knowns)),
        bits(values),
        "{context}: values read back"
    );
    assert_eq!(
        f.set_state(before),
        OK,
        "{context}: fmi2SetFMUstate after the error"
    );
    assert!(
        f.snapshot() == bytes,
        "{context}: fmi2SetFMUstate restores the state"
    );
    f.free_state(before);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(
            lib().fmi2Reset(f.c),
            OK,
            "{context}: fmi2Reset after the error"
        );
        assert_eq!(
            lib().fmi2EnterInitializationMode(f.c),
            OK,
            "{context}: a fresh start"
        );
        assert_eq!(
            lib().fmi2ExitInitializationMode(f.c),
            OK,
            "{context}: a fresh start"
        );
    }
}

/// The numbers of continuous states and event indicators (model exchange).
pub const NX: usize = 14;
pub const NZ: usize = 8;

pub const ME_PHASES: [&str; 5] = [
    "instantiated",
    "initialization mode",
    "event mode",
    "continuous-time mode",
    "terminated",
];

/// The model-exchange phases in which a function may be called, by what it does (the same
/// sets in FMI 2.0 and 3.0): the rows of the ME state-machine tables.
pub mod me_phases {
    pub const ANY: &[&str] = &super::ME_PHASES;
    pub const NONE: &[&str] = &[];
    pub const READABLE: &[&str] = &[
        "initialization mode",
        "event mode",
        "continuous-time mode",
        "terminated",
    ];
    pub const SETTABLE: &[&str] = &[
        "instantiated",
        "initialization mode",
        "event mode",
        "continuous-time mode",
    ];
    pub const EVENT: &[&str] = &["event mode"];
    pub const CONTINUOUS: &[&str] = &["continuous-time mode"];
    pub const STEPPING: &[&str] = &["event mode", "continuous-time mode"];
    pub const NOMINALS: &[&str] = &[
        "instantiated",
        "event mode",
        "continuous-time mode",
        "terminated",
    ];
}

pub fn info() -> sys::fmi2EventInfo {
    sys::fmi2EventInfo {
        newDiscreteStatesNeeded: 0,
        terminateSimulation: 0,
        nominalsOfContinuousStatesChanged: 0,
        valuesOfContinuousStatesChanged: 0,
        nextEventTimeDefined: 0,
        nextEventTime: 0.0,
    }
}

/// A model-exchange instance in `phase` (one of [`ME_PHASES`]).
pub fn me_in_phase(name: &str, phase: &str) -> Fmu {
    let c = instantiate(name, sys::fmi2Type_fmi2ModelExchange, guid(), false);
    assert!(!c.is_null(), "instantiate {name} for model exchange");
    let f = Fmu {
        c,
        name: name.into(),
    };
    let l = lib();
    // SAFETY: a live instance; each call's arguments are valid.
    unsafe {
        if phase == "instantiated" {
            return f;
        }
        assert_eq!(l.fmi2EnterInitializationMode(f.c), OK);
        if phase == "initialization mode" {
            return f;
        }
        assert_eq!(l.fmi2ExitInitializationMode(f.c), OK);
        let mut i = info();
        assert_eq!(l.fmi2NewDiscreteStates(f.c, &mut i), OK);
        match phase {
            "event mode" => {}
            "continuous-time mode" => assert_eq!(l.fmi2EnterContinuousTimeMode(f.c), OK),
            "terminated" => assert_eq!(l.fmi2Terminate(f.c), OK),
            _ => panic!("no phase {phase}"),
        }
    }
    f
}
