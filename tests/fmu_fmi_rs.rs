//! The packaged FMU through the `fmi-rs` importer (by FMPy's authors): the paper case, set-up,
//! parameters and inputs, FMU states within and across instances, discards, two instances in
//! parallel, and what reaches the logger.

mod packaged;

use fmi_rs::fmi2::log::Logger;
use fmi_rs::fmi2::types::{fmi2FMUstate, fmi2Status, fmi2StatusKind, fmi2True};
use fmi_rs::fmi2::{CS, FMU2};
use packaged::{guid, unpacked, vr, vrs};
use std::ptr;
use std::sync::{Arc, Mutex};

/// Every message the FMU logged: (status, category, message).
#[derive(Default)]
struct Log(Mutex<Vec<(fmi2Status, String, String)>>);

impl Logger for Log {
    fn log_call(&self, _: fmi2Status, _: &str) {}
    fn log_message(&self, status: fmi2Status, category: &str, message: &str) {
        self.0
            .lock()
            .unwrap()
            .push((status, category.into(), message.into()));
    }
}

impl Log {
    fn in_category(&self, category: &str) -> Vec<String> {
        let all = self.0.lock().unwrap();
        all.iter()
            .filter(|(_, c, _)| c == category)
            .map(|(_, _, m)| m.clone())
            .collect()
    }

    /// The last message; panics if there is none.
    fn last(&self) -> (fmi2Status, String, String) {
        self.0
            .lock()
            .unwrap()
            .last()
            .cloned()
            .expect("a message was logged")
    }
}

type Fmu = Arc<FMU2<CS>>;

fn instantiate_with(guid: &str, logging_on: bool) -> (Result<Fmu, String>, Arc<Log>) {
    let log = Arc::new(Log::default());
    let logger: Arc<dyn Logger> = log.clone();
    let fmu = FMU2::<CS>::new(
        unpacked(),
        "RailDrive",
        "fmi-rs",
        guid,
        false,
        logging_on,
        false,
        logger,
        false,
    )
    .map_err(|e| e.to_string());
    (fmu, log)
}

fn instantiate(logging_on: bool) -> (Fmu, Arc<Log>) {
    let (fmu, log) = instantiate_with(guid(), logging_on);
    (fmu.expect("instantiate"), log)
}

const OK: fmi2Status = fmi2Status::Ok;
const ERROR: fmi2Status = fmi2Status::Error;

/// Instantiated, set up for [0, stop] and initialized with `setup` run in initialization mode.
fn started(stop: f64, setup: impl FnOnce(&Fmu)) -> (Fmu, Arc<Log>) {
    let (fmu, log) = instantiate(true);
    assert_eq!(fmu.setupExperiment(Some(1e-6), 0.0, Some(stop)), OK);
    assert_eq!(fmu.enterInitializationMode(), OK);
    setup(&fmu);
    assert_eq!(fmu.exitInitializationMode(), OK);
    (fmu, log)
}

fn real(fmu: &Fmu, name: &str) -> f64 {
    let mut v = [0.0];
    assert_eq!(fmu.getReal(&[vr(name)], &mut v), OK, "get {name}");
    v[0]
}

fn integer(fmu: &Fmu, name: &str) -> i32 {
    let mut v = [0];
    assert_eq!(fmu.getInteger(&[vr(name)], &mut v), OK, "get {name}");
    v[0]
}

/// Steps from `t0` to `t1` in steps of `h` (computed as t0 + n*h, as masters do) and returns
/// the bits of `names` after every step.
fn run(fmu: &Fmu, t0: f64, t1: f64, h: f64, names: &[&str]) -> Vec<Vec<u64>> {
    let refs = vrs(names);
    let mut values = vec![0.0; refs.len()];
    let mut rows = Vec::new();
    let n = ((t1 - t0) / h).round() as usize;
    let mut t = t0;
    for k in 1..=n {
        let next = t0 + k as f64 * h;
        assert_eq!(fmu.doStep(t, next - t, fmi2True), OK, "step at t = {t}");
        t = next;
        assert_eq!(fmu.getReal(&refs, &mut values), OK);
        rows.push(values.iter().map(|v| v.to_bits()).collect());
    }
    rows
}

const WATCHED: [&str; 8] = [
    "M12", "M13", "v20", "w2", "F2", "M12_peak", "W_slip_2", "E_motor",
];

#[test]
fn paper_case_slips_wheel_2_first() {
    let (fmu, log) = started(60.0, |_| {});
    assert_eq!(real(&fmu, "M_motor"), 7200.0, "at rest: M = a");
    assert_eq!(real(&fmu, "v"), 0.0);
    run(&fmu, 0.0, 30.0, 0.01, &[]);
    let events = log.in_category("logEvents");
    let first = events
        .iter()
        .find(|e| e.contains("contact stick ->"))
        .expect("a slip by 30 s");
    assert!(first.contains("wheel 2 contact stick -> skid"), "{first}");
    let t: f64 = first
        .trim_start_matches("t = ")
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((25.0..26.0).contains(&t), "first slip at {t}");
    assert!(integer(&fmu, "slips_2") >= 1);
    let peak = real(&fmu, "M12_peak").max(real(&fmu, "M13_peak"));
    assert!((45e3..60e3).contains(&peak), "peak branch moment {peak}");
    assert_eq!(fmu.terminate(), OK);
    let mut terminated = 0;
    assert_eq!(
        fmu.getBooleanStatus(&fmi2StatusKind::Terminated, &mut terminated),
        OK
    );
    assert_eq!(terminated, fmi2True);
    real(&fmu, "x"); // outputs stay readable after fmi2Terminate
}

#[test]
fn parameters_before_initialization_inputs_any_time() {
    let (fmu, log) = instantiate(true);
    assert_eq!(fmu.setInteger(&[vr("mechanism")], &[2]), OK);
    assert_eq!(
        fmu.setReal(&vrs(&["J1", "P2"]), &[900.0, 400_000.0]),
        OK,
        "set when instantiated"
    );
    assert_eq!(fmu.enterInitializationMode(), OK);
    assert_eq!(
        fmu.setReal(&[vr("c12")], &[3e6]),
        OK,
        "set in initialization mode"
    );
    assert_eq!(real(&fmu, "J1"), 900.0);
    assert_eq!(
        real(&fmu, "M12"),
        0.0,
        "outputs are computed in initialization mode"
    );
    assert_eq!(fmu.exitInitializationMode(), OK);

    assert_eq!(fmu.setReal(&[vr("J1")], &[1000.0]), ERROR);
    let (status, category, message) = log.last();
    assert_eq!((status, category.as_str()), (ERROR, "logStatusError"));
    assert!(
        message.starts_with("fmi2SetReal:") && message.contains("J1"),
        "{message}"
    );
    assert_eq!(real(&fmu, "J1"), 900.0);

    // Direct feedthrough: the motor torque follows tau_ext at once, before any step.
    assert_eq!(fmu.setReal(&[vr("tau_ext")], &[500.0]), OK);
    assert_eq!(real(&fmu, "M_motor"), 7200.0 + 500.0);
    run(&fmu, 0.0, 1.0, 0.1, &[]);
    let w1 = real(&fmu, "w1");
    assert!((real(&fmu, "M_motor") - (7200.0 - 25400.0 * w1 + 500.0)).abs() < 1e-6);
    // The differential keeps both branch moments equal.
    assert!(
        (real(&fmu, "M12") - real(&fmu, "M13")).abs() < 1e-6 * real(&fmu, "M12").abs().max(1.0)
    );
}

#[test]
fn an_invalid_parameter_keeps_initialization_mode_until_fixed() {
    let (fmu, log) = instantiate(false);
    assert_eq!(fmu.enterInitializationMode(), OK);
    assert_eq!(
        fmu.setReal(&[vr("m")], &[-95000.0]),
        OK,
        "checked at exit, not at set"
    );
    assert_eq!(fmu.exitInitializationMode(), ERROR);
    let (_, _, message) = log.last();
    assert!(
        message.contains("fmi2ExitInitializationMode") && message.contains("m = -95000"),
        "{message}"
    );
    assert_eq!(
        fmu.setReal(&[vr("m")], &[f64::INFINITY]),
        ERROR,
        "non-finite: refused at set"
    );
    assert_eq!(
        fmu.setReal(&[vr("m")], &[95000.0]),
        OK,
        "still in initialization mode"
    );
    assert_eq!(fmu.exitInitializationMode(), OK);
    assert_eq!(fmu.doStep(0.0, 0.5, fmi2True), OK);
}

#[test]
fn restoring_a_state_repeats_a_step_bit_for_bit() {
    let (fmu, log) = started(60.0, |_| {});
    run(&fmu, 0.0, 25.0, 0.05, &[]);
    let mut state: fmi2FMUstate = ptr::null_mut();
    assert_eq!(fmu.getFMUstate(&mut state), OK);
    let events_before = log.in_category("logEvents").len();
    let first = run(&fmu, 25.0, 27.0, 0.001, &WATCHED);
    let events_first = log.in_category("logEvents")[events_before..].to_vec();
    assert!(
        !events_first.is_empty(),
        "the slip near 25.3 s lies in the repeated interval"
    );
    assert_eq!(fmu.setFMUstate(state), OK);
    let second = run(&fmu, 25.0, 27.0, 0.001, &WATCHED);
    assert!(first == second, "the repeated steps differ");
    let events_second = log.in_category("logEvents")[events_before + events_first.len()..].to_vec();
    assert_eq!(events_first, events_second);
    assert_eq!(fmu.freeFMUstate(&mut state), OK);
    assert!(state.is_null());
}

#[test]
fn a_serialized_state_continues_in_another_instance() {
    let (a, _) = started(60.0, |f| {
        assert_eq!(f.setReal(&[vr("tau_ext")], &[300.0]), OK)
    });
    run(&a, 0.0, 24.0, 0.1, &[]);
    let mut state: fmi2FMUstate = ptr::null_mut();
    assert_eq!(a.getFMUstate(&mut state), OK);
    let mut size = 0;
    assert_eq!(a.serializedFMUstateSize(state, &mut size), OK);
    let mut blob = vec![0u8; size];
    assert_eq!(a.serializeFMUstate(state, &mut blob), OK);
    assert_eq!(a.freeFMUstate(&mut state), OK);

    // A fresh instance, never initialized, takes the state over: phase, parameters, inputs.
    let (b, _) = instantiate(false);
    let mut restored: fmi2FMUstate = ptr::null_mut();
    assert_eq!(b.deSerializeFMUstate(&blob, &mut restored), OK);
    assert_eq!(b.setFMUstate(restored), OK);
    assert_eq!(b.freeFMUstate(&mut restored), OK);
    assert_eq!(real(&b, "tau_ext"), 300.0);
    assert_eq!(
        run(&a, 24.0, 27.0, 0.001, &WATCHED),
        run(&b, 24.0, 27.0, 0.001, &WATCHED),
        "both instances continue identically"
    );
}

#[test]
fn a_corrupt_blob_is_refused_and_changes_nothing() {
    let (fmu, log) = started(10.0, |_| {});
    run(&fmu, 0.0, 1.0, 0.1, &[]);
    let mut state: fmi2FMUstate = ptr::null_mut();
    assert_eq!(fmu.getFMUstate(&mut state), OK);
    let mut size = 0;
    assert_eq!(fmu.serializedFMUstateSize(state, &mut size), OK);
    let mut blob = vec![0u8; size];
    assert_eq!(fmu.serializeFMUstate(state, &mut blob), OK);
    let mut short = vec![0u8; size - 1];
    assert_eq!(
        fmu.serializeFMUstate(state, &mut short),
        ERROR,
        "wrong buffer size"
    );

    let mut kept = state;
    for (at, why) in [
        (0, "magic"),
        (9, "version"),
        (20, "interface"),
        (30, "payload bytes"),
        (size - 3, "checksum"),
    ] {
        let mut bad = blob.clone();
        bad[at] ^= 0x55;
        assert_eq!(fmu.deSerializeFMUstate(&bad, &mut kept), ERROR, "byte {at}");
        assert!(log.last().2.contains(why), "byte {at}: {}", log.last().2);
        assert_eq!(kept, state, "the state object is unchanged");
    }
    assert_eq!(fmu.deSerializeFMUstate(&blob[..40], &mut kept), ERROR);
    assert_eq!(fmu.doStep(1.0, 0.5, fmi2True), OK, "the instance goes on");
    // A blob deserialized into an existing state object updates it in place.
    assert_eq!(fmu.deSerializeFMUstate(&blob, &mut kept), OK);
    assert_eq!(kept, state);
    assert_eq!(fmu.setFMUstate(kept), OK);
    assert_eq!(fmu.doStep(1.0, 0.5, fmi2True), OK, "back at t = 1");
    assert_eq!(fmu.freeFMUstate(&mut kept), OK);
}

#[test]
fn two_instances_run_side_by_side_in_threads() {
    let simulate = |mechanism: i32| {
        let (fmu, _) = started(30.0, |f| {
            assert_eq!(f.setInteger(&[vr("mechanism")], &[mechanism]), OK)
        });
        run(&fmu, 0.0, 30.0, 0.01, &["M12", "M13", "M12_peak"])
    };
    let (rigid, differential) = std::thread::scope(|s| {
        let a = s.spawn(|| simulate(1));
        let b = s.spawn(|| simulate(2));
        (a.join().unwrap(), b.join().unwrap())
    });
    assert_eq!(rigid, simulate(1), "instances do not disturb each other");
    assert_eq!(differential, simulate(2));
    let peak = |rows: &Vec<Vec<u64>>| f64::from_bits(rows.last().unwrap()[2]);
    assert!(
        peak(&rigid) > 40e3,
        "the rigid axle winds up: {}",
        peak(&rigid)
    );
    assert!(
        peak(&differential) < 10e3,
        "the differential does not: {}",
        peak(&differential)
    );
}

#[test]
fn a_step_that_cannot_finish_is_discarded() {
    let (fmu, log) = started(10.0, |f| {
        assert_eq!(f.setReal(&[vr("tau_ext")], &[1e300]), OK)
    });
    assert_eq!(fmu.doStep(0.0, 1.0, fmi2True), fmi2Status::Discard);
    assert_eq!(log.last().1, "logStatusDiscard");
    let mut t = f64::NAN;
    assert_eq!(
        fmu.getRealStatus(&fmi2StatusKind::LastSuccessfulTime, &mut t),
        OK
    );
    assert!((0.0..1.0).contains(&t), "stopped at {t}");
    let mut terminated = 0;
    assert_eq!(
        fmu.getBooleanStatus(&fmi2StatusKind::Terminated, &mut terminated),
        OK
    );
    assert_eq!(terminated, fmi2True);
    assert_eq!(
        fmu.doStep(t, 0.1, fmi2True),
        ERROR,
        "no step after a discard"
    );
    assert!(
        log.last().2.contains("illegal call sequence"),
        "{}",
        log.last().2
    );
    assert_eq!(fmu.terminate(), OK);
    assert_eq!(fmu.reset(), OK);
    assert_eq!(fmu.enterInitializationMode(), OK);
    assert_eq!(fmu.exitInitializationMode(), OK);
    assert_eq!(
        fmu.doStep(0.0, 1.0, fmi2True),
        OK,
        "a reset instance starts over"
    );
}

#[test]
fn a_wrong_guid_is_refused_with_a_message() {
    let (fmu, log) = instantiate_with("{00000000-0000-0000-0000-000000000000}", false);
    assert!(fmu.is_err());
    let (status, category, message) = log.last();
    assert_eq!((status, category.as_str()), (ERROR, "logStatusError"));
    assert!(
        message.contains("fmuGUID") && message.contains(guid()),
        "{message}"
    );
}

#[test]
fn errors_reach_the_logger_without_logging_on_and_events_do_not() {
    let (fmu, log) = instantiate(false);
    assert_eq!(fmu.enterInitializationMode(), OK);
    assert_eq!(fmu.exitInitializationMode(), OK);
    run(&fmu, 0.0, 26.0, 0.1, &[]);
    assert!(integer(&fmu, "slips_2") >= 1);
    assert!(log.in_category("logEvents").is_empty());
    assert_eq!(fmu.doStep(3.0, 0.1, fmi2True), ERROR);
    let (_, category, message) = log.last();
    assert_eq!(category, "logStatusError");
    assert!(
        message.contains("currentCommunicationPoint = 3"),
        "{message}"
    );
}
