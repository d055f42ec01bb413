//! RailVehicle in model exchange, through the packaged binary's C API: its own rows of the
//! FMI 2.0 ME bad-input rules (its 32 states and 26 event indicators, checked against the
//! model's description; each refused with fmi2Error and a message naming function, what and
//! why, and changing nothing: states, derivatives, event indicators and the serialized FMU
//! state read the same bits before and after) and a few of FMI 3.0's (fmi3SetContinuousStates'
//! length and NaN, the derivatives' and indicators' lengths), a spot check of the state machine (fmi2DoStep
//! on an ME instance, fmi2SetContinuousStates on a CS instance), the FMU state of an ME
//! instance integrated by a forward-Euler master (`euler.rs`, over the C API here): kept,
//! serialized, deserialized and restored, the continuations are bit-identical; and ME
//! instances with different parameters integrated in threads equal their serial runs.

use crate::common::*;
use crate::euler::{self, Euler};
use crate::parallel;
use fmi_sys::fmi2 as sys;
use fmu_interface::{Causality, FmiType};
use raildrive_core::vehicle::variables::RAILVEHICLE;
use std::ptr::{null, null_mut};

type Call = fn(&Fmu) -> fmi2Status;

/// The name of continuous state `k`, from the description.
fn state_name(k: usize) -> &'static str {
    RAILVEHICLE.variables[RAILVEHICLE.continuous_states()[k].0 as usize].name
}

fn event_info() -> sys::fmi2EventInfo {
    sys::fmi2EventInfo {
        newDiscreteStatesNeeded: 0,
        terminateSimulation: 0,
        nominalsOfContinuousStatesChanged: 0,
        valuesOfContinuousStatesChanged: 0,
        nextEventTimeDefined: 0,
        nextEventTime: 0.0,
    }
}

/// The event iteration of an instance in Event Mode; true if it changed the states.
fn event_iteration(f: fmi2Component) -> bool {
    let mut changed = false;
    loop {
        let mut info = event_info();
        // SAFETY: a live instance and an event info to write.
        assert_eq!(unsafe { lib().fmi2NewDiscreteStates(f, &mut info) }, OK);
        assert_eq!(info.terminateSimulation, 0);
        changed |= info.valuesOfContinuousStatesChanged != 0;
        if info.newDiscreteStatesNeeded == 0 {
            return changed;
        }
    }
}

/// An ME instance set up by `setup` in Initialization Mode, then in `phase` ("event mode"
/// or "continuous-time mode").
fn me(name: &str, phase: &str, setup: impl FnOnce(&Fmu)) -> Fmu {
    let f = Fmu::model_exchange(name);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(lib().fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(lib().fmi2EnterInitializationMode(f.c), OK);
        setup(&f);
        assert_eq!(lib().fmi2ExitInitializationMode(f.c), OK, "{}", f.last());
        event_iteration(f.c);
        match phase {
            "event mode" => {}
            "continuous-time mode" => assert_eq!(lib().fmi2EnterContinuousTimeMode(f.c), OK),
            _ => panic!("no phase {phase}"),
        }
    }
    f
}

/// States, derivatives and event indicators, as bits.
fn reads(f: &Fmu) -> Vec<u64> {
    let (mut x, mut dx, mut z) = ([0.0; NX], [0.0; NX], [0.0; NZ]);
    // SAFETY: a live instance and arrays of their lengths.
    unsafe {
        assert_eq!(lib().fmi2GetContinuousStates(f.c, x.as_mut_ptr(), NX), OK);
        assert_eq!(lib().fmi2GetDerivatives(f.c, dx.as_mut_ptr(), NX), OK);
        assert_eq!(lib().fmi2GetEventIndicators(f.c, z.as_mut_ptr(), NZ), OK);
    }
    x.iter().chain(&dx).chain(&z).map(|v| v.to_bits()).collect()
}

/// Every Real output's value reference.
fn real_outputs() -> Vec<u32> {
    RAILVEHICLE
        .variables
        .iter()
        .filter(|v| v.causality() == Causality::Output && v.fmi_type() == FmiType::Real)
        .map(|v| vr(v.name))
        .collect()
}

/// The FMI 2.0 model-exchange calls of the packaged binary, for the Euler master.
struct Calls(fmi2Component);

impl euler::Calls for Calls {
    fn get_states(&self, x: &mut [f64]) {
        // SAFETY: a live instance and an array of its length.
        let status = unsafe { lib().fmi2GetContinuousStates(self.0, x.as_mut_ptr(), x.len()) };
        assert_eq!(status, OK);
    }

    fn get_indicators(&self, z: &mut [f64]) {
        // SAFETY: a live instance and an array of its length.
        let status = unsafe { lib().fmi2GetEventIndicators(self.0, z.as_mut_ptr(), z.len()) };
        assert_eq!(status, OK);
    }

    fn evaluate(&self, t: f64, x: &[f64], dx: &mut [f64], z: &mut [f64]) -> bool {
        let l = lib();
        // SAFETY: a live instance in continuous-time mode and arrays of their lengths.
        unsafe {
            l.fmi2SetTime(self.0, t) == OK
                && l.fmi2SetContinuousStates(self.0, x.as_ptr(), x.len()) == OK
                && l.fmi2GetDerivatives(self.0, dx.as_mut_ptr(), dx.len()) == OK
                && l.fmi2GetEventIndicators(self.0, z.as_mut_ptr(), z.len()) == OK
        }
    }

    fn completed_step(&self) -> bool {
        let (mut enter, mut terminate) = (0, 0);
        // SAFETY: a live instance in continuous-time mode, two flags to write.
        let status =
            unsafe { lib().fmi2CompletedIntegratorStep(self.0, 1, &mut enter, &mut terminate) };
        assert_eq!(status, OK);
        enter != 0
    }

    fn handle_event(&self, x: &mut [f64]) {
        // SAFETY: a live instance in continuous-time mode.
        assert_eq!(unsafe { lib().fmi2EnterEventMode(self.0) }, OK);
        if event_iteration(self.0) {
            self.get_states(x);
        }
        // SAFETY: a live instance in event mode.
        assert_eq!(unsafe { lib().fmi2EnterContinuousTimeMode(self.0) }, OK);
    }
}

type Master = Euler<Calls, NX, NZ>;

/// The Euler master's step, short enough for RailVehicle's stiffest modes.
const H: f64 = 1e-4;

/// `steps` Euler steps from a fresh master at `t`: after each, the states, derivatives and
/// event indicators, and every `every` steps every Real output too, as bits; and how many
/// events the indicators showed.
fn continue_from(f: &Fmu, t: f64, steps: usize, every: usize) -> (Vec<Vec<u64>>, usize) {
    let mut e = Master::new(Calls(f.c), t);
    let outputs = real_outputs();
    let mut record = vec![];
    for n in 1..=steps {
        e.step(H);
        let mut bits: Vec<u64> =
            e.x.iter()
                .chain(&e.dx)
                .chain(&e.z)
                .map(|v| v.to_bits())
                .collect();
        if n % every == 0 {
            bits.extend(f.get_reals(&outputs).iter().map(|v| v.to_bits()));
        }
        record.push(bits);
    }
    (record, e.events)
}

fn track(name: &str) -> String {
    let path = root().join("validation/tracks").join(name);
    path.to_str().expect("UTF-8").to_string()
}

#[test]
fn the_description_has_the_dimensions_the_tests_use() {
    assert_eq!(RAILVEHICLE.continuous_states().len(), NX);
    assert_eq!(RAILVEHICLE.event_indicators, NZ);
    let xml =
        std::fs::read_to_string(root().join("modelDescription/RailVehicle/modelDescription.xml"))
            .expect("the committed description");
    assert!(xml.contains(&format!("numberOfEventIndicators=\"{NZ}\"")));
}

/// (phase, function, what the message says, the call). Each call's pointers are null or
/// arrays at least as long as the count it passes (SAFETY of the rows' unsafe blocks).
fn rows() -> Vec<(&'static str, &'static str, String, Call)> {
    #[rustfmt::skip]
    let rows: Vec<(&'static str, &'static str, String, Call)> = vec![
        ("continuous-time mode", "fmi2SetContinuousStates", format!("nx = {} is not the number of continuous states, {NX}", NX - 1),
            |f| unsafe { lib().fmi2SetContinuousStates(f.c, [0.0; NX].as_ptr(), NX - 1) }),
        ("continuous-time mode", "fmi2SetContinuousStates", "x[] is a null pointer".into(),
            |f| unsafe { lib().fmi2SetContinuousStates(f.c, null(), NX) }),
        ("continuous-time mode", "fmi2SetContinuousStates", format!("x[3] = NaN ({}) is invalid: must be a finite number", state_name(3)),
            |f| { let mut x = [0.0; NX]; x[3] = f64::NAN; unsafe { lib().fmi2SetContinuousStates(f.c, x.as_ptr(), NX) } }),
        ("continuous-time mode", "fmi2SetContinuousStates", format!("x[{}] = inf ({})", NX - 1, state_name(NX - 1)),
            |f| { let mut x = [0.0; NX]; x[NX - 1] = f64::INFINITY; unsafe { lib().fmi2SetContinuousStates(f.c, x.as_ptr(), NX) } }),
        ("continuous-time mode", "fmi2SetTime", "time = NaN must be a finite number".into(),
            |f| unsafe { lib().fmi2SetTime(f.c, f64::NAN) }),
        ("event mode", "fmi2SetTime", "time = -inf must be a finite number".into(),
            |f| unsafe { lib().fmi2SetTime(f.c, f64::NEG_INFINITY) }),
        ("event mode", "fmi2GetDerivatives", format!("nx = {} is not the number of continuous states, {NX}", NX + 1),
            |f| unsafe { lib().fmi2GetDerivatives(f.c, [0.0; NX + 1].as_mut_ptr(), NX + 1) }),
        ("continuous-time mode", "fmi2GetDerivatives", "derivatives[] is a null pointer".into(),
            |f| unsafe { lib().fmi2GetDerivatives(f.c, null_mut(), NX) }),
        ("continuous-time mode", "fmi2GetEventIndicators", format!("ni = {} is not the number of event indicators, {NZ}", NZ - 1),
            |f| unsafe { lib().fmi2GetEventIndicators(f.c, [0.0; NZ].as_mut_ptr(), NZ - 1) }),
        ("event mode", "fmi2GetEventIndicators", "eventIndicators[] is a null pointer".into(),
            |f| unsafe { lib().fmi2GetEventIndicators(f.c, null_mut(), NZ) }),
        ("continuous-time mode", "fmi2GetDirectionalDerivative", format!("vUnknown_ref {} is not a state derivative (der(...))", vr("A2.P")),
            |f| { let mut dv = 0.0; unsafe { lib().fmi2GetDirectionalDerivative(f.c, &vr("A2.P"), 1, &vr("A2.zr"), 1, &1.0, &mut dv) } }),
        ("continuous-time mode", "fmi2GetDirectionalDerivative", format!("vKnown_ref {} is not a continuous state or an input (M)", vr("M")),
            |f| { let mut dv = 0.0; unsafe { lib().fmi2GetDirectionalDerivative(f.c, &vr("der(A2.w)"), 1, &vr("M"), 1, &1.0, &mut dv) } }),
        ("continuous-time mode", "fmi2GetDirectionalDerivative", format!("dvKnown = NaN (value reference {}) is invalid", vr("A.tau_ext")),
            |f| { let mut dv = 0.0; unsafe { lib().fmi2GetDirectionalDerivative(f.c, &vr("der(A.w1)"), 1, &vr("A.tau_ext"), 1, &f64::NAN, &mut dv) } }),
    ];
    rows
}

#[test]
fn every_bad_model_exchange_input_is_refused_with_a_reason_and_changes_nothing() {
    for (i, (phase, function, says, call)) in rows().into_iter().enumerate() {
        let f = me(&format!("ME bad input {i}"), phase, |_| {});
        let (before, bytes) = (reads(&f), f.snapshot());
        let status = call(&f);
        let message = f.last();
        let context = format!("row {i}, {function} in {phase}: {message:?}");
        assert_eq!(status, ERROR, "{context}");
        assert!(message.starts_with(&format!("{function}: ")), "{context}");
        assert!(message.contains(&says), "{context} should say {says:?}");
        assert_eq!(
            reads(&f),
            before,
            "{context}: the refused call changed a value"
        );
        assert!(
            f.snapshot() == bytes,
            "{context}: the refused call changed the instance"
        );
    }
}

#[test]
fn a_co_simulation_call_on_an_me_instance_and_an_me_call_on_a_cs_one_are_refused() {
    let f = me("ME doing a step", "continuous-time mode", |_| {});
    assert_eq!(f.step(0.0, 0.01), ERROR);
    assert!(f.last().starts_with("fmi2DoStep"), "{:?}", f.last());
    let f = Fmu::initializing("CS setting states", 1.0);
    assert_eq!(f.exit_initialization(), OK);
    // SAFETY: a live instance and an array of NX states.
    let status = unsafe { lib().fmi2SetContinuousStates(f.c, [0.0; NX].as_ptr(), NX) };
    assert_eq!(status, ERROR);
    assert!(
        f.last().starts_with("fmi2SetContinuousStates"),
        "{:?}",
        f.last()
    );
}

/// Motor torque rising at 40 kN·m/s on the drop track: the wheels slip and the track moves.
fn eventful(f: &Fmu) {
    assert_eq!(f.set_real("motor.a", 40000.0), OK);
    assert_eq!(f.set_string("track", &track("drop_left.csv")), OK);
}

#[test]
fn an_me_fmu_state_kept_serialized_and_restored_continues_bit_for_bit() {
    const BEFORE: usize = 9500;
    const AFTER: usize = 5000;
    let f = me("ME FMU state", "continuous-time mode", eventful);
    let mut lead = Master::new(Calls(f.c), 0.0);
    lead.run_to(BEFORE as f64 * H, H);
    let t = lead.t;
    let events_before = lead.events;
    let l = lib();
    let mut kept: fmi2FMUstate = null_mut();
    let mut size = 0;
    // SAFETY: a live instance and output slots.
    let blob = unsafe {
        assert_eq!(l.fmi2GetFMUstate(f.c, &mut kept), OK);
        assert_eq!(l.fmi2SerializedFMUstateSize(f.c, kept, &mut size), OK);
        let mut blob = vec![0u8; size];
        let status = l.fmi2SerializeFMUstate(f.c, kept, blob.as_mut_ptr().cast(), size);
        assert_eq!(status, OK);
        blob
    };
    let (first, events) = continue_from(&f, t, AFTER, 10);
    let mut read: fmi2FMUstate = null_mut();
    // SAFETY: a live instance, a buffer of `size` bytes, a state slot.
    unsafe {
        let status = l.fmi2DeSerializeFMUstate(f.c, blob.as_ptr().cast(), size, &mut read);
        assert_eq!(status, OK, "{}", f.last());
        assert_eq!(l.fmi2SetFMUstate(f.c, read), OK, "{}", f.last());
    }
    let (deserialized, _) = continue_from(&f, t, AFTER, 10);
    // SAFETY: a live instance and its kept state.
    unsafe { assert_eq!(l.fmi2SetFMUstate(f.c, kept), OK, "{}", f.last()) };
    let (restored, _) = continue_from(&f, t, AFTER, 10);
    // SAFETY: states of this instance, freed once.
    unsafe {
        assert_eq!(l.fmi2FreeFMUstate(f.c, &mut kept), OK);
        assert_eq!(l.fmi2FreeFMUstate(f.c, &mut read), OK);
    }
    eprintln!("ME FMU state: {events_before} events before t = {t}, {events} after; {size} bytes");
    assert!(events > 0, "no event in the continuation");
    assert!(
        first == deserialized,
        "the deserialized state continues otherwise"
    );
    assert!(first == restored, "the restored state continues otherwise");
}

#[test]
fn me_instances_in_threads_equal_serial_ones_bit_for_bit() {
    const INSTANCES: usize = 4;
    const STEPS: usize = 12000;
    let run = |k: usize| -> Vec<Vec<u64>> {
        let f = me(&format!("ME thread {k}"), "continuous-time mode", |f| {
            assert_eq!(f.set_real("motor.a", 40000.0), OK);
            assert_eq!(f.set_real("e_A2", 0.004 * k as f64), OK);
            assert_eq!(f.set_real("cy", 0.05 * k as f64), OK);
            if k % 2 == 1 {
                assert_eq!(f.set_string("track", &track("dip_left.csv")), OK);
            }
        });
        let (record, _) = continue_from(&f, 0.0, STEPS, 400);
        record.into_iter().skip(399).step_by(400).collect()
    };
    parallel::assert_parallel_runs_equal_serial_ones(INSTANCES, run, |r| r.last().cloned());
}

/// The packaged FMI 3.0 binary, unpacked beside the FMI 2.0 one.
fn lib3() -> &'static fmi_sys::fmi3::Fmi3Binding {
    static LIB: std::sync::OnceLock<fmi_sys::fmi3::Fmi3Binding> = std::sync::OnceLock::new();
    LIB.get_or_init(|| {
        let archive = fmu()
            .parent()
            .expect("a folder")
            .join("fmi3/RailVehicle.fmu");
        let dir = unpacked().with_extension("fmi3");
        let _ = std::fs::remove_dir_all(&dir);
        fmi_rs::zip::extract_zip_archive(&archive, &dir).expect("unpack the FMI 3.0 FMU");
        let so = dir.join("binaries/x86_64-linux/RailVehicle.so");
        // SAFETY: the FMU binary has no initialization side effects.
        unsafe { fmi_sys::fmi3::Fmi3Binding::new(so) }.expect("load the FMI 3.0 binary")
    })
}

/// The FMI 3.0 messages, as (instance environment, message).
static MESSAGES3: std::sync::Mutex<Vec<(usize, String)>> = std::sync::Mutex::new(Vec::new());

unsafe extern "C" fn log3(
    env: *mut std::ffi::c_void,
    _status: fmi_sys::fmi3::fmi3Status,
    _category: *const std::ffi::c_char,
    message: *const std::ffi::c_char,
) {
    // SAFETY: the FMU passes a NUL-terminated string.
    let m = unsafe { std::ffi::CStr::from_ptr(message) };
    let mut all = MESSAGES3.lock().unwrap_or_else(|e| e.into_inner());
    all.push((env as usize, m.to_string_lossy().into()));
}

/// An FMI 3.0 ME instance in Continuous-Time Mode, its environment `env` (non-zero).
fn me3(env: usize) -> fmi_sys::fmi3::fmi3Instance {
    let l = lib3();
    let name = std::ffi::CString::new(format!("ME3 {env}")).unwrap();
    let token = std::ffi::CString::new(railvehicle::fmi3::instantiation_token()).unwrap();
    // SAFETY: valid strings, callback and environment (never dereferenced by the logger);
    // then a live instance and output slots.
    unsafe {
        let c = l.fmi3InstantiateModelExchange(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            env as *mut std::ffi::c_void,
            Some(log3),
        );
        assert!(!c.is_null());
        assert_eq!(
            l.fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            0
        );
        assert_eq!(l.fmi3ExitInitializationMode(c), 0);
        loop {
            let [mut a, mut t, mut n, mut v, mut d] = [false; 5];
            let mut next = 0.0;
            let status =
                l.fmi3UpdateDiscreteStates(c, &mut a, &mut t, &mut n, &mut v, &mut d, &mut next);
            assert_eq!(status, 0);
            if !a {
                break;
            }
        }
        assert_eq!(l.fmi3EnterContinuousTimeMode(c), 0);
        c
    }
}

type Call3 = fn(fmi_sys::fmi3::fmi3Instance) -> fmi_sys::fmi3::fmi3Status;

#[test]
fn bad_fmi3_model_exchange_inputs_are_refused_with_a_reason_and_change_nothing() {
    let l = lib3();
    #[rustfmt::skip]
    let rows: Vec<(&str, String, Call3)> = vec![
        ("fmi3SetContinuousStates", format!("nContinuousStates = {} is not the number of continuous states, {NX}", NX - 1),
            |c| unsafe { lib3().fmi3SetContinuousStates(c, [0.0; NX].as_ptr(), NX - 1) }),
        ("fmi3SetContinuousStates", format!("continuousStates[3] = NaN ({}) is invalid: must be a finite number", state_name(3)),
            |c| { let mut x = [0.0; NX]; x[3] = f64::NAN; unsafe { lib3().fmi3SetContinuousStates(c, x.as_ptr(), NX) } }),
        ("fmi3GetContinuousStateDerivatives", format!("nContinuousStates = {} is not the number of continuous states, {NX}", NX + 1),
            |c| unsafe { lib3().fmi3GetContinuousStateDerivatives(c, [0.0; NX + 1].as_mut_ptr(), NX + 1) }),
        ("fmi3GetEventIndicators", format!("nEventIndicators = {} is not the number of event indicators, {NZ}", NZ - 1),
            |c| unsafe { lib3().fmi3GetEventIndicators(c, [0.0; NZ].as_mut_ptr(), NZ - 1) }),
    ];
    let reads = |c| {
        let (mut x, mut dx, mut z) = ([0.0; NX], [0.0; NX], [0.0; NZ]);
        // SAFETY: a live instance and arrays of their lengths.
        unsafe {
            assert_eq!(l.fmi3GetContinuousStates(c, x.as_mut_ptr(), NX), 0);
            assert_eq!(
                l.fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), NX),
                0
            );
            assert_eq!(l.fmi3GetEventIndicators(c, z.as_mut_ptr(), NZ), 0);
        }
        x.iter()
            .chain(&dx)
            .chain(&z)
            .map(|v| v.to_bits())
            .collect::<Vec<_>>()
    };
    for (i, (function, says, call)) in rows.into_iter().enumerate() {
        let env = 1 + i;
        let c = me3(env);
        let before = reads(c);
        let status = call(c);
        let message = MESSAGES3
            .lock()
            .unwrap()
            .iter()
            .rfind(|(e, _)| *e == env)
            .map(|(_, m)| m.clone())
            .unwrap_or_default();
        // FMI 3.0's messages name the instance first (its callback does not).
        let prefix = format!("ME3 {env}: ");
        assert!(message.starts_with(&prefix), "{message:?}");
        let message = &message[prefix.len()..];
        let context = format!("{function}: {message:?}");
        assert_eq!(status, fmi_sys::fmi3::fmi3Status_fmi3Error, "{context}");
        assert!(message.starts_with(&format!("{function}: ")), "{context}");
        assert!(message.contains(&says), "{context} should say {says:?}");
        assert_eq!(
            reads(c),
            before,
            "{context}: the refused call changed a value"
        );
        // SAFETY: a live instance, freed once.
        unsafe { l.fmi3FreeInstance(c) };
    }
}
