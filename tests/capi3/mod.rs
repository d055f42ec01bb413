//! The packaged FMI 3.0 binary's C API called directly, through the `fmi-sys` FMI 3.0
//! bindings: instances with or without event mode, early return and the intermediate-update
//! callback, their log messages (a logger of this module) and their FMU states as bytes.
#![allow(dead_code)] // each test binary uses a different part of this module

use crate::packaged::{self, vr};
use fmi_sys::fmi3 as sys;
use std::ffi::{CStr, CString, c_char, c_void};
use std::ptr::{null, null_mut};
use std::sync::{Mutex, OnceLock};
pub use sys::{fmi3FMUState, fmi3Instance, fmi3Status};

pub const OK: fmi3Status = sys::fmi3Status_fmi3OK;
pub const DISCARD: fmi3Status = sys::fmi3Status_fmi3Discard;
pub const ERROR: fmi3Status = sys::fmi3Status_fmi3Error;

pub fn lib() -> &'static sys::Fmi3Binding {
    static LIB: OnceLock<sys::Fmi3Binding> = OnceLock::new();
    // SAFETY: the FMU binary has no initialization side effects.
    LIB.get_or_init(|| {
        unsafe { sys::Fmi3Binding::new(packaged::binary3()) }.expect("load the FMU binary")
    })
}

/// The value reference of the independent variable `time` (FMI 3.0 only).
pub fn time_vr() -> u32 {
    raildrive::model::variables::VARIABLES.len() as u32
}

/// The instantiation token of the packaged description.
pub fn token() -> &'static str {
    raildrive::fmi3::instantiation_token()
}

/// Every message, as (instance environment, status, category, message).
static MESSAGES: Mutex<Vec<(usize, u32, String, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn log_message(
    env: *mut c_void,
    status: fmi3Status,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: the FMU passes NUL-terminated strings.
    let (c, m) = unsafe { (CStr::from_ptr(category), CStr::from_ptr(message)) };
    MESSAGES.lock().unwrap().push((
        env as usize,
        status,
        c.to_string_lossy().into(),
        m.to_string_lossy().into(),
    ));
}

/// What happens at an intermediate update: the callback's record and its answer.
pub struct Updates {
    /// (time, canReturnEarly, M12 and mode_2 read from inside the callback).
    pub seen: Vec<(f64, bool, f64, i32)>,
    /// The early return the callback asks for at each update: None = none.
    pub ask: Option<fn(f64) -> f64>,
    /// The instance, to read outputs from inside the callback.
    pub instance: fmi3Instance,
}

unsafe extern "C" fn intermediate_update(
    env: *mut c_void,
    time: f64,
    _set_requested: bool,
    get_allowed: bool,
    _step_finished: bool,
    can_return_early: bool,
    early_return_requested: *mut bool,
    early_return_time: *mut f64,
) {
    // SAFETY: the environment is the test's Updates, which outlives the instance.
    let u = unsafe { &mut *env.cast::<Updates>() };
    assert!(get_allowed);
    let (mut m12, mut mode) = (f64::NAN, -9);
    // SAFETY: re-entering the FMU from its callback, as FMI 3.0 allows for reads.
    unsafe {
        assert_eq!(
            lib().fmi3GetFloat64(u.instance, &vr("M12"), 1, &mut m12, 1),
            OK
        );
        assert_eq!(
            lib().fmi3GetInt32(u.instance, &vr("mode_2"), 1, &mut mode, 1),
            OK
        );
    }
    u.seen.push((time, can_return_early, m12, mode));
    if let Some(ask) = u.ask {
        // SAFETY: the FMU's output slots.
        unsafe {
            *early_return_requested = true;
            *early_return_time = ask(time);
        }
    }
}

/// How an instance is instantiated.
#[derive(Clone, Copy, Default)]
pub struct Flags {
    pub event_mode: bool,
    pub early_return: bool,
    pub callback: bool,
    pub logging: bool,
}

/// One instance; its environment is its `Updates` (boxed, so that it does not move).
pub struct Fmu3 {
    pub c: fmi3Instance,
    pub name: String,
    pub updates: Box<Updates>,
}

/// What fmi3DoStep returned.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    pub status: fmi3Status,
    pub event_handling_needed: bool,
    pub terminate: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

pub fn instantiate(name: &str, token: &str, flags: Flags, env: *mut c_void) -> fmi3Instance {
    let (n, t) = (CString::new(name).unwrap(), CString::new(token).unwrap());
    // SAFETY: valid strings, callbacks and environment.
    unsafe {
        lib().fmi3InstantiateCoSimulation(
            n.as_ptr(),
            t.as_ptr(),
            null(),
            false,
            flags.logging,
            flags.event_mode,
            flags.early_return,
            null(),
            0,
            env,
            Some(log_message),
            if flags.callback {
                Some(intermediate_update)
            } else {
                None
            },
        )
    }
}

impl Fmu3 {
    pub fn new(name: &str, flags: Flags) -> Fmu3 {
        let mut updates = Box::new(Updates {
            seen: vec![],
            ask: None,
            instance: null_mut(),
        });
        let env = (&mut *updates as *mut Updates).cast();
        let c = instantiate(name, token(), flags, env);
        assert!(!c.is_null(), "instantiate {name}");
        updates.instance = c;
        Fmu3 {
            c,
            name: name.into(),
            updates,
        }
    }

    /// An instance after fmi3ExitInitializationMode (in Event Mode with `event_mode`, then
    /// in Step Mode), with `mechanism` and a stop time.
    pub fn started(name: &str, flags: Flags, mechanism: i64, stop: f64) -> Fmu3 {
        let f = Fmu3::new(name, flags);
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                lib().fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, true, stop),
                OK
            );
            assert_eq!(
                lib().fmi3SetInt64(f.c, &vr("mechanism"), 1, &mechanism, 1),
                OK
            );
            assert_eq!(lib().fmi3ExitInitializationMode(f.c), OK, "{}", f.last());
            if flags.event_mode {
                f.update_discrete_states();
                assert_eq!(lib().fmi3EnterStepMode(f.c), OK);
            }
        }
        f
    }

    fn env(&self) -> usize {
        &*self.updates as *const Updates as usize
    }

    /// This instance's messages, as (status, category, message).
    pub fn messages(&self) -> Vec<(u32, String, String)> {
        let env = self.env();
        MESSAGES
            .lock()
            .unwrap()
            .iter()
            .filter(|m| m.0 == env)
            .map(|(_, s, c, m)| (*s, c.clone(), m.clone()))
            .collect()
    }

    pub fn last(&self) -> String {
        self.messages()
            .last()
            .map(|m| m.2.clone())
            .unwrap_or_default()
    }

    pub fn step(&self, t: f64, h: f64) -> Step {
        let mut s = Step {
            status: 99,
            event_handling_needed: true,
            terminate: true,
            early_return: true,
            last_successful_time: f64::NAN,
        };
        // SAFETY: a live instance and four output slots.
        s.status = unsafe {
            lib().fmi3DoStep(
                self.c,
                t,
                h,
                true,
                &mut s.event_handling_needed,
                &mut s.terminate,
                &mut s.early_return,
                &mut s.last_successful_time,
            )
        };
        s
    }

    /// fmi3UpdateDiscreteStates; returns valuesOfContinuousStatesChanged.
    pub fn update_discrete_states(&self) -> bool {
        let mut b = [true; 5];
        let mut next = f64::NAN;
        // SAFETY: a live instance and six output slots.
        let status = unsafe {
            let [a, t, n, v, d] = &mut b;
            lib().fmi3UpdateDiscreteStates(self.c, a, t, n, v, d, &mut next)
        };
        assert_eq!(status, OK, "{}", self.last());
        assert_eq!((b[0], b[1], b[2], b[4]), (false, false, false, false));
        b[3]
    }

    pub fn get_reals(&self, vrs: &[u32]) -> Vec<f64> {
        let mut v = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of vrs.len() elements.
        let status = unsafe {
            lib().fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len())
        };
        assert_eq!(status, OK, "{}", self.last());
        v
    }

    pub fn get_ints(&self, vrs: &[u32]) -> Vec<i32> {
        let mut v = vec![0; vrs.len()];
        // SAFETY: arrays of vrs.len() elements.
        let status =
            unsafe { lib().fmi3GetInt32(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len()) };
        assert_eq!(status, OK, "{}", self.last());
        v
    }

    pub fn get_bools(&self, vrs: &[u32]) -> Vec<bool> {
        let mut v = vec![false; vrs.len()];
        // SAFETY: arrays of vrs.len() elements.
        let status = unsafe {
            lib().fmi3GetBoolean(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len())
        };
        assert_eq!(status, OK, "{}", self.last());
        v
    }

    pub fn set_real(&self, name: &str, x: f64) -> fmi3Status {
        // SAFETY: one value reference and one value.
        unsafe { lib().fmi3SetFloat64(self.c, &vr(name), 1, &x, 1) }
    }

    pub fn get_state(&self) -> fmi3FMUState {
        let mut s: fmi3FMUState = null_mut();
        // SAFETY: a live instance and an output slot.
        assert_eq!(
            unsafe { lib().fmi3GetFMUState(self.c, &mut s) },
            OK,
            "{}",
            self.last()
        );
        s
    }

    pub fn set_state(&self, s: fmi3FMUState) -> fmi3Status {
        // SAFETY: a state of this binary (or the refusal under test).
        unsafe { lib().fmi3SetFMUState(self.c, s) }
    }

    pub fn free_state(&self, mut s: fmi3FMUState) {
        // SAFETY: a live state.
        assert_eq!(unsafe { lib().fmi3FreeFMUState(self.c, &mut s) }, OK);
    }

    pub fn serialize(&self, s: fmi3FMUState) -> Vec<u8> {
        let mut size = 0;
        // SAFETY: a live state, an output slot, then a buffer of `size` bytes.
        unsafe {
            assert_eq!(lib().fmi3SerializedFMUStateSize(self.c, s, &mut size), OK);
            let mut blob = vec![0u8; size];
            assert_eq!(
                lib().fmi3SerializeFMUState(self.c, s, blob.as_mut_ptr(), size),
                OK
            );
            blob
        }
    }

    /// Everything the instance simulates, as bytes.
    pub fn snapshot(&self) -> Vec<u8> {
        let s = self.get_state();
        let blob = self.serialize(s);
        self.free_state(s);
        blob
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        // SAFETY: a live instance, freed once.
        unsafe { lib().fmi3FreeInstance(self.c) }
    }
}

/// What docs/interface.md "Bad input" demands of a refused FMI 3.0 call, as
/// [`crate::capi::assert_refused`] for FMI 2.0: `fmi3Error`; a message that starts with the
/// instance's and the function's name and contains each of `says`; the instance exactly as before (its FMU state
/// byte for byte, and the parameters and inputs read back where they can be read); and the
/// calls allowed after an error working: fmi3SetFMUState (back to the state before),
/// fmi3Reset and a fresh start.
pub fn assert_refused(f: &Fmu3, function: &str, says: &[String], call: impl FnOnce(&Fmu3) -> u32) {
    let before = f.get_state();
    let bytes = f.serialize(before);
    let knowns = crate::capi::knowns();
    let read = |f: &Fmu3| {
        let mut v = vec![f64::NAN; knowns.len()];
        // SAFETY: arrays of knowns.len() elements.
        let status = unsafe {
            lib().fmi3GetFloat64(f.c, knowns.as_ptr(), knowns.len(), v.as_mut_ptr(), v.len())
        };
        (status == OK).then(|| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>())
    };
    let values = read(f);
    let status = call(f);
    let message = f.last();
    let context = format!("{function} ({}): {message:?}", f.name);
    assert_eq!(status, ERROR, "{context}");
    let named = format!("{}: {function}: ", f.name);
    assert!(message.starts_with(&named), "{context}");
    for s in says {
        assert!(message.contains(s.as_str()), "{context} should say {s:?}");
    }
    assert!(
        f.snapshot() == bytes,
        "{context}: the refused call changed the instance"
    );
    assert_eq!(read(f), values, "{context}: values read back");
    assert_eq!(
        f.set_state(before),
        OK,
        "{context}: fmi3SetFMUState after the error"
    );
    assert!(
        f.snapshot() == bytes,
        "{context}: fmi3SetFMUState restores the state"
    );
    f.free_state(before);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(
            lib().fmi3Reset(f.c),
            OK,
            "{context}: fmi3Reset after the error"
        );
        assert_eq!(
            lib().fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, false, 0.0),
            OK,
            "{context}: a fresh start"
        );
        assert_eq!(
            lib().fmi3ExitInitializationMode(f.c),
            OK,
            "{context}: a fresh start"
        );
    }
}

/// The numbers of continuous states and event indicators (model exchange).
pub const NX: usize = 14;
pub const NZ: usize = 8;

/// fmi3InstantiateModelExchange with this module's logger.
pub fn instantiate_me(name: &str, token: &str, env: *mut c_void) -> fmi3Instance {
    let (n, t) = (CString::new(name).unwrap(), CString::new(token).unwrap());
    // SAFETY: valid strings, callback and environment.
    unsafe {
        lib().fmi3InstantiateModelExchange(
            n.as_ptr(),
            t.as_ptr(),
            null(),
            false,
            false,
            env,
            Some(log_message),
        )
    }
}

/// What fmi3UpdateDiscreteStates reports: discreteStatesNeedUpdate, terminateSimulation,
/// nominalsOfContinuousStatesChanged, valuesOfContinuousStatesChanged,
/// nextEventTimeDefined.
pub type UpdateFlags = [bool; 5];

impl Fmu3 {
    /// An instance for model exchange.
    pub fn me(name: &str) -> Fmu3 {
        let mut updates = Box::new(Updates {
            seen: vec![],
            ask: None,
            instance: null_mut(),
        });
        let env = (&mut *updates as *mut Updates).cast();
        let c = instantiate_me(name, token(), env);
        assert!(!c.is_null(), "instantiate {name} for model exchange");
        updates.instance = c;
        Fmu3 {
            c,
            name: name.into(),
            updates,
        }
    }

    /// A model-exchange instance in `phase` (one of [`crate::capi::ME_PHASES`], the same as FMI 2.0's), after the initial event
    /// iteration when past initialization.
    pub fn me_in_phase(name: &str, phase: &str) -> Fmu3 {
        let f = Fmu3::me(name);
        let l = lib();
        // SAFETY: a live instance; each call's arguments are valid.
        unsafe {
            if phase == "instantiated" {
                return f;
            }
            assert_eq!(
                l.fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, false, 0.0),
                OK
            );
            if phase == "initialization mode" {
                return f;
            }
            assert_eq!(l.fmi3ExitInitializationMode(f.c), OK, "{}", f.last());
            while f.update_me()[0] {}
            match phase {
                "event mode" => {}
                "continuous-time mode" => assert_eq!(l.fmi3EnterContinuousTimeMode(f.c), OK),
                "terminated" => assert_eq!(l.fmi3Terminate(f.c), OK),
                _ => panic!("no phase {phase}"),
            }
        }
        f
    }

    /// fmi3UpdateDiscreteStates of a model-exchange instance, which must succeed.
    pub fn update_me(&self) -> UpdateFlags {
        let mut b = [true; 5];
        let mut next = f64::NAN;
        // SAFETY: a live instance and six output slots.
        let status = unsafe {
            let [a, t, n, v, d] = &mut b;
            lib().fmi3UpdateDiscreteStates(self.c, a, t, n, v, d, &mut next)
        };
        assert_eq!(status, OK, "{}", self.last());
        b
    }
}
