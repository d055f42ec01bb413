//! The packaged FMI 3.0 FMU through its C API: results equal to the FMI 2.0 FMU's bit for
//! bit; early return at every event of the paper case at the independent reference's event
//! times; Event Mode; the intermediate-update callback (re-entered for reads, and asking for
//! an early return); the state machine; refused instantiations; FMU states and their
//! serialization; instances in threads. Bad input is `fmi_bad_input.rs`'s, with FMI 2.0's.

mod capi;
mod capi3;
mod packaged;

use capi::Fmu;
use capi3::{ERROR, Flags, Fmu3, OK, lib, time_vr, token};
use fmu_interface::{Causality, FmiType};
use packaged::vr;
use raildrive::model::variables::VARIABLES;
use std::ptr::{null, null_mut};

/// The outputs by type: (Real, Integer, Boolean) value references.
fn outputs() -> (Vec<u32>, Vec<u32>, Vec<u32>) {
    let of = |t: FmiType| -> Vec<u32> {
        (0..VARIABLES.len() as u32)
            .filter(|&r| {
                let v = &VARIABLES[r as usize];
                v.causality() == Causality::Output && v.fmi_type() == t
            })
            .collect()
    };
    (
        of(FmiType::Real),
        of(FmiType::Integer),
        of(FmiType::Boolean),
    )
}

/// Every output's bits, FMI 3.0.
fn bits3(f: &Fmu3) -> Vec<u64> {
    let (r, i, b) = outputs();
    let mut v: Vec<u64> = f.get_reals(&r).iter().map(|x| x.to_bits()).collect();
    v.extend(f.get_ints(&i).iter().map(|x| *x as u64));
    v.extend(f.get_bools(&b).iter().map(|x| u64::from(*x)));
    v
}

/// Every output's bits, FMI 2.0.
fn bits2(f: &Fmu) -> Vec<u64> {
    let (r, i, b) = outputs();
    let l = capi::lib();
    let mut v: Vec<u64> = f
        .get_reals(&r)
        .unwrap()
        .iter()
        .map(|x| x.to_bits())
        .collect();
    let (mut ints, mut bools) = (vec![0; i.len()], vec![0; b.len()]);
    // SAFETY: arrays of the lengths given.
    unsafe {
        assert_eq!(
            l.fmi2GetInteger(f.c, i.as_ptr(), i.len(), ints.as_mut_ptr()),
            capi::OK
        );
        assert_eq!(
            l.fmi2GetBoolean(f.c, b.as_ptr(), b.len(), bools.as_mut_ptr()),
            capi::OK
        );
    }
    v.extend(ints.iter().map(|x| *x as u64));
    v.extend(bools.iter().map(|x| u64::from(*x != 0)));
    v
}

fn fmi2_started(name: &str, mechanism: i32, stop: f64) -> Fmu {
    let f = Fmu::new(name, false);
    let l = capi::lib();
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(l.fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 1, stop), capi::OK);
        assert_eq!(l.fmi2EnterInitializationMode(f.c), capi::OK);
        assert_eq!(
            l.fmi2SetInteger(f.c, &vr("mechanism"), 1, &mechanism),
            capi::OK
        );
        assert_eq!(l.fmi2ExitInitializationMode(f.c), capi::OK);
    }
    f
}

#[test]
fn results_equal_the_fmi2_fmus_bit_for_bit() {
    for mechanism in [1, 2] {
        let f2 = fmi2_started(&format!("eq2-{mechanism}"), mechanism, 60.0);
        let f3 = Fmu3::started(
            &format!("eq3-{mechanism}"),
            Flags::default(),
            mechanism.into(),
            60.0,
        );
        assert_eq!(bits2(&f2), bits3(&f3), "at the start");
        let mut t = 0.0;
        for k in 1..=60_000 {
            let next = k as f64 * 1e-3;
            assert_eq!(f2.step(t, next - t), capi::OK);
            let s = f3.step(t, next - t);
            assert_eq!(s.status, OK, "{}", f3.last());
            assert!(!s.early_return && !s.event_handling_needed && !s.terminate);
            assert_eq!(s.last_successful_time, next);
            // Every output at every 7th step (all of them every step takes minutes in debug).
            if k % 7 == 0 || k == 60_000 {
                assert_eq!(bits2(&f2), bits3(&f3), "mechanism {mechanism}, t = {next}");
            }
            t = next;
        }
    }
}

/// The independent reference's event times of the paper case (rigid axle), one per instant.
fn reference_event_times() -> Vec<f64> {
    let csv = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/validation/traces/paper_rigid_events.csv"
    ))
    .unwrap();
    let mut times: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .filter(|t: &f64| *t > 0.0)
        .collect();
    times.dedup_by(|a, b| (*a - *b).abs() < 1e-6);
    times
}

/// Steps from 0 to 60 s in 1 s steps, going on from every early return; at each, `at_event`
/// runs. Returns the early-return times and the outputs at every whole second.
fn run_returning_early(
    f: &Fmu3,
    mut at_event: impl FnMut(&Fmu3, &capi3::Step),
) -> (Vec<f64>, Vec<Vec<u64>>) {
    let (mut times, mut rows) = (vec![], vec![]);
    let mut t = 0.0;
    for k in 1..=60 {
        let next = k as f64;
        loop {
            let s = f.step(t, next - t);
            assert_eq!(s.status, OK, "{}", f.last());
            t = s.last_successful_time;
            if !s.early_return {
                assert_eq!(t, next);
                break;
            }
            assert!(t < next);
            times.push(t);
            at_event(f, &s);
        }
        rows.push(bits3(f));
    }
    (times, rows)
}

fn uninterrupted() -> Vec<Vec<u64>> {
    let f = Fmu3::started("whole", Flags::default(), 1, 60.0);
    (1..=60)
        .map(|k| {
            assert_eq!(f.step(k as f64 - 1.0, 1.0).status, OK);
            bits3(&f)
        })
        .collect()
}

#[test]
fn early_return_at_every_slip_onset_and_re_stick_at_the_reference_times() {
    let flags = Flags {
        early_return: true,
        ..Flags::default()
    };
    let f = Fmu3::started("early", flags, 1, 60.0);
    let mut handling = vec![];
    let (times, rows) = run_returning_early(&f, |_, s| handling.push(s.event_handling_needed));
    let reference = reference_event_times();
    assert_eq!(
        times.len(),
        reference.len(),
        "FMU {times:?}\nreference {reference:?}"
    );
    for (t, r) in times.iter().zip(&reference) {
        assert!(
            (t - r).abs() < 1e-6,
            "early return at {t}, reference event at {r}"
        );
    }
    assert!(
        times.len() >= 7,
        "3 slips and re-sticks and the start-up: {times:?}"
    );
    assert!(
        handling.iter().all(|h| !h),
        "no Event Mode: eventHandlingNeeded stays false"
    );
    assert_eq!(
        rows,
        uninterrupted(),
        "going on after early returns changes the results"
    );
}

#[test]
fn event_mode_at_every_event_changes_nothing_without_new_inputs() {
    let flags = Flags {
        early_return: true,
        event_mode: true,
        ..Flags::default()
    };
    let f = Fmu3::started("event-mode", flags, 1, 60.0);
    let (times, rows) = run_returning_early(&f, |f, s| {
        assert!(s.event_handling_needed);
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(lib().fmi3EnterEventMode(f.c), OK);
            assert!(
                !f.update_discrete_states(),
                "no input changed: no mode decision"
            );
            assert_eq!(lib().fmi3EnterStepMode(f.c), OK);
        }
    });
    assert_eq!(times.len(), reference_event_times().len());
    assert_eq!(rows, uninterrupted());
}

#[test]
fn inputs_set_in_event_mode_take_effect_at_the_event() {
    let flags = Flags {
        early_return: true,
        event_mode: true,
        ..Flags::default()
    };
    let f = Fmu3::started("cut", flags, 1, 30.0);
    let mut t = 0.0;
    let slip = loop {
        let s = f.step(t, 30.0 - t);
        assert_eq!(s.status, OK);
        t = s.last_successful_time;
        if f.get_ints(&[vr("mode_2")])[0] != 0 {
            break t;
        }
        assert!(s.early_return, "the wheel slips before 30 s");
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(lib().fmi3EnterEventMode(f.c), OK);
            f.update_discrete_states();
            assert_eq!(lib().fmi3EnterStepMode(f.c), OK);
        }
    };
    assert!((25.0..26.0).contains(&slip), "first slip at {slip}");
    // SAFETY: a live instance.
    unsafe { assert_eq!(lib().fmi3EnterEventMode(f.c), OK) };
    assert_eq!(f.set_real("tau_ext", -7200.0), OK);
    f.update_discrete_states();
    let m = f.get_reals(&[vr("M_motor"), time_vr()]);
    assert_eq!(m[1], slip, "time is the event time");
    assert!(m[0] < 0.0, "the motor torque is cut at the slip: {}", m[0]);
}

#[test]
fn the_intermediate_update_callback_sees_every_event_and_may_ask_for_an_early_return() {
    // Without early return: the callback at every event, the step goes on.
    let flags = Flags {
        callback: true,
        ..Flags::default()
    };
    let f = Fmu3::started("callback", flags, 1, 60.0);
    let rows: Vec<Vec<u64>> = (1..=60)
        .map(|k| {
            let s = f.step(k as f64 - 1.0, 1.0);
            assert!(s.status == OK && !s.early_return);
            bits3(&f)
        })
        .collect();
    let reference = reference_event_times();
    let seen = &f.updates.seen;
    assert_eq!(seen.len(), reference.len());
    for ((t, can, m12, _), r) in seen.iter().zip(&reference) {
        assert!((t - r).abs() < 1e-6 && !can && m12.is_finite());
    }
    // At a slip onset, mode_2 read inside the callback is the mode after it.
    assert!(seen.iter().any(|(_, _, _, mode)| *mode != 0));
    assert_eq!(rows, uninterrupted(), "callbacks change nothing");

    // With early return allowed: the FMU returns where the callback asks, not before.
    let flags = Flags {
        callback: true,
        early_return: true,
        ..Flags::default()
    };
    let mut f = Fmu3::started("callback-ask", flags, 1, 60.0);
    f.updates.ask = Some(|t| t + 0.25);
    let s = f.step(0.0, 30.0);
    let first = f.updates.seen[0].0;
    assert!(s.status == OK && s.early_return && !s.event_handling_needed);
    assert_eq!(s.last_successful_time, first + 0.25);
    assert!(f.updates.seen[0].1, "canReturnEarly");
}

#[test]
fn fmu_states_serialize_and_restore_bit_for_bit() {
    let flags = Flags {
        early_return: true,
        event_mode: true,
        ..Flags::default()
    };
    let a = Fmu3::started("state-a", flags, 1, 60.0);
    let s = a.step(0.0, 30.0);
    assert!(s.early_return && s.event_handling_needed);
    // SAFETY: a live instance.
    unsafe { assert_eq!(lib().fmi3EnterEventMode(a.c), OK) };
    let state = a.get_state();
    let blob = a.serialize(state);
    let b = Fmu3::new("state-b", flags);
    let mut restored = null_mut();
    // SAFETY: a blob of its length, an output slot.
    unsafe {
        assert_eq!(
            lib().fmi3DeserializeFMUState(b.c, blob.as_ptr(), blob.len(), &mut restored),
            OK
        );
    }
    assert_eq!(b.set_state(restored), OK, "{}", b.last());
    assert_eq!(b.snapshot(), a.snapshot());
    for f in [&a, &b] {
        f.update_discrete_states();
        // SAFETY: a live instance.
        unsafe { assert_eq!(lib().fmi3EnterStepMode(f.c), OK) };
        let t = f.get_reals(&[time_vr()])[0];
        assert_eq!(f.step(t, 40.0 - t).status, OK);
    }
    assert_eq!(bits3(&a), bits3(&b));
    // A state in Event Mode does not go to an instance without it.
    let plain = Fmu3::new("state-plain", Flags::default());
    assert_eq!(plain.set_state(restored), ERROR);
    assert!(
        plain.last().contains("eventModeUsed = false"),
        "{}",
        plain.last()
    );
    // An FMI 2.0 blob is not an FMI 3.0 state.
    let f2 = Fmu::new("state-fmi2", false);
    let blob2 = f2.snapshot();
    let mut none = null_mut();
    // SAFETY: a blob of its length, an output slot.
    let status =
        unsafe { lib().fmi3DeserializeFMUState(b.c, blob2.as_ptr(), blob2.len(), &mut none) };
    assert_eq!(status, ERROR);
    assert!(b.last().contains("FMI 2.0 FMU"), "{}", b.last());
    a.free_state(state);
    b.free_state(restored);
}

#[test]
fn instantiation_refuses_a_wrong_token_required_inputs_and_other_interface_types() {
    let f = Fmu3::started("instance", Flags::default(), 1, 10.0);
    let wrong = capi3::instantiate(
        "bad-token",
        "{00000000-0000-0000-0000-000000000000}",
        Flags::default(),
        null_mut(),
    );
    assert!(wrong.is_null());
    let fmi2_guid = capi3::instantiate(
        "fmi2-guid",
        raildrive::fmi::guid(),
        Flags::default(),
        null_mut(),
    );
    assert!(
        fmi2_guid.is_null(),
        "the FMI 2.0 GUID is not the FMI 3.0 token"
    );
    // SAFETY: valid strings; a value reference array of one.
    let required = unsafe {
        lib().fmi3InstantiateCoSimulation(
            c"req".as_ptr(),
            std::ffi::CString::new(token()).unwrap().as_ptr(),
            null(),
            false,
            false,
            false,
            true,
            &vr("tau_ext"),
            1,
            null_mut(),
            None,
            None,
        )
    };
    assert!(required.is_null());
    // SAFETY: valid strings.
    let me = unsafe {
        lib().fmi3InstantiateModelExchange(
            c"me".as_ptr(),
            c"x".as_ptr(),
            null(),
            false,
            false,
            null_mut(),
            None,
        )
    };
    assert!(me.is_null());
    // An FMI 2.0 instance is not an FMI 3.0 one, nor the other way round.
    let f2 = Fmu::new("fmi2-pointer", false);
    // SAFETY: the wrong pointers under test are checked against the registries.
    unsafe {
        assert_eq!(lib().fmi3Reset(f2.c), ERROR);
        assert_eq!(capi::lib().fmi2Reset(f.c), capi::ERROR);
    }
}

/// Every function's phases: a call outside them is "illegal call sequence" and changes
/// nothing.
#[test]
fn the_state_machine() {
    type Call = fn(&Fmu3) -> u32;
    const ALL: &[&str] = &[
        "instantiated",
        "initialization",
        "step",
        "event",
        "terminated",
    ];
    #[rustfmt::skip]
    let table: &[(&str, &[&str], Call)] = &[
        ("fmi3EnterInitializationMode", &["instantiated"], |f| unsafe { lib().fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, false, 0.0) }),
        ("fmi3ExitInitializationMode", &["initialization"], |f| unsafe { lib().fmi3ExitInitializationMode(f.c) }),
        ("fmi3EnterEventMode", &["step"], |f| unsafe { lib().fmi3EnterEventMode(f.c) }),
        ("fmi3EnterStepMode", &["event"], |f| unsafe { lib().fmi3EnterStepMode(f.c) }),
        ("fmi3DoStep", &["step"], |f| f.step(0.0, 0.001).status),
        ("fmi3Terminate", &["step", "event"], |f| unsafe { lib().fmi3Terminate(f.c) }),
        ("fmi3GetFloat64", &["initialization", "step", "event", "terminated"], |f| { let mut x = 0.0; unsafe { lib().fmi3GetFloat64(f.c, &vr("M12"), 1, &mut x, 1) } }),
        ("fmi3SetFloat64", &["instantiated", "initialization", "step", "event"], |f| f.set_real("tau_ext", 1.0)),
        ("fmi3GetOutputDerivatives", &["step", "event", "terminated"], |f| { let mut x = 0.0; unsafe { lib().fmi3GetOutputDerivatives(f.c, &vr("x"), 1, &1, &mut x, 1) } }),
        ("fmi3Reset", ALL, |f| unsafe { lib().fmi3Reset(f.c) }),
    ];
    let flags = Flags {
        event_mode: true,
        early_return: true,
        ..Flags::default()
    };
    let in_phase = |name: &str, phase: &str| -> Fmu3 {
        let f = Fmu3::new(name, flags);
        // SAFETY: a live instance.
        unsafe {
            if phase == "instantiated" {
                return f;
            }
            assert_eq!(
                lib().fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, false, 0.0),
                OK
            );
            if phase == "initialization" {
                return f;
            }
            assert_eq!(lib().fmi3ExitInitializationMode(f.c), OK);
            if phase == "event" {
                return f;
            }
            assert_eq!(lib().fmi3EnterStepMode(f.c), OK);
            if phase == "terminated" {
                assert_eq!(lib().fmi3Terminate(f.c), OK);
            }
        }
        f
    };
    for (function, allowed, call) in table {
        for phase in ALL {
            let f = in_phase(&format!("sm-{function}-{phase}"), phase);
            if allowed.contains(phase) {
                assert_eq!(call(&f), OK, "{function} in {phase}: {}", f.last());
            } else {
                let says = ["illegal call sequence".to_string()];
                capi3::assert_refused(&f, function, &says, call);
            }
        }
    }
}

#[test]
fn instances_in_threads_equal_the_same_runs_in_series() {
    let run = |i: usize| -> Vec<u64> {
        let flags = Flags {
            early_return: i.is_multiple_of(2),
            ..Flags::default()
        };
        let f = Fmu3::started(&format!("thread-{i}"), flags, 1 + (i % 2) as i64, 30.0);
        let mut t = 0.0;
        while t < 30.0 {
            let s = f.step(t, (t + 0.01).min(30.0) - t);
            assert_eq!(s.status, OK);
            t = s.last_successful_time;
        }
        let mut b = bits3(&f);
        b.extend(f.snapshot().iter().map(|x| u64::from(*x)));
        b
    };
    let series: Vec<Vec<u64>> = (0..4).map(run).collect();
    let threads: Vec<Vec<u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..4).map(|i| s.spawn(move || run(i))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(series, threads);
}
