//! The seed corpus (`fuzz/corpus/<target>/`), written by `cargo run --example write_seeds`:
//! inputs that reach deep into the FMU, for the fuzzer to mutate.

use crate::fmi3::{self, Flags};
use crate::me::MeCall;
use crate::ops::{At, Kind, Op, encode};
use crate::ops3::{self, Kind as Kind3, Op3};
use crate::tracks::track_index;
use crate::{Drive, HEADER_LEN, Input, Vehicle, instantiate, serialize};
use raildrive_core::glue::exports::*;
use raildrive_core::glue::fmi3::exports::{
    fmi3DoStep, fmi3EnterContinuousTimeMode, fmi3EnterEventMode, fmi3EnterInitializationMode,
    fmi3EnterStepMode, fmi3ExitInitializationMode, fmi3FreeInstance, fmi3SetTime, fmi3Terminate,
    fmi3UpdateDiscreteStates,
};
use raildrive_core::glue::fmi3::types::fmi3OK;
use raildrive_core::glue::types::*;
use std::ptr::null_mut;

/// A value reference of RailDrive.
fn vr(name: &str) -> u32 {
    crate::vr::<Drive>(name)
}

/// A step of `h` on slot 0 from its current time.
fn step(h: f64) -> Op {
    Op::DoStep {
        slot: 0,
        at: At::Now,
        h,
    }
}

/// On slot 0 in initialization: the Reals `vrs` set to `values`, the slope of one input
/// (reference, value), the end of initialization and a step of 2 s.
fn set_exit_step(vrs: Vec<u32>, values: Vec<f64>, (input, slope): (u32, f64)) -> [Op; 4] {
    [
        Op::SetReal {
            slot: 0,
            vrs,
            values,
        },
        Op::SetInputDerivatives {
            slot: 0,
            vrs: vec![input],
            orders: vec![1],
            values: vec![slope],
        },
        Op::Exit { slot: 0 },
        step(2.0),
    ]
}

/// The model-exchange calls from the end of initialization on: the event iteration,
/// continuous-time evaluations with state component `index` moved to `value`, a completed
/// step, the directional derivative of `unknown` along `known`.
fn me_evaluations(index: u8, value: f64, unknown: u32, known: u32) -> Vec<MeCall> {
    vec![
        MeCall::Update,
        MeCall::EnterContinuousTimeMode,
        MeCall::SetTime(0.5),
        MeCall::SetStates { index, value },
        MeCall::Indicators,
        MeCall::Derivatives,
        MeCall::CompletedIntegratorStep,
        MeCall::Directional {
            unknown,
            known,
            seed: 1.0,
        },
    ]
}

/// Model exchange on slot 0: the end of initialization, [`me_evaluations`], an FMU state in
/// slot 0, an event, the states.
fn me_round(index: u8, value: f64, unknown: u32, known: u32) -> Vec<Op> {
    let me_call = |call| Op::Me { slot: 0, call };
    let mut ops = vec![Op::Exit { slot: 0 }];
    ops.extend(
        me_evaluations(index, value, unknown, known)
            .into_iter()
            .map(me_call),
    );
    ops.extend([
        Op::GetState {
            slot: 0,
            state: 0,
            in_place: false,
        },
        me_call(MeCall::EnterEventMode),
        me_call(MeCall::Update),
        me_call(MeCall::States),
    ]);
    ops
}

/// [`me_round`] in FMI 3.0, without the last read of the states.
fn me_round3(index: u8, value: f64, unknown: u32, known: u32) -> Vec<Op3> {
    let me_call = |call| Op3::Me { slot: 0, call };
    let mut ops = vec![Op3::ExitInitialization { slot: 0 }];
    ops.extend(
        me_evaluations(index, value, unknown, known)
            .into_iter()
            .map(me_call),
    );
    ops.extend([
        Op3::GetState { slot: 0, state: 0 },
        me_call(MeCall::EnterEventMode),
        me_call(MeCall::Update),
    ]);
    ops
}

/// A set of one Real on slot 0.
fn set_real(name: &str, value: f64) -> Op {
    Op::SetReal {
        slot: 0,
        vrs: vec![vr(name)],
        values: vec![value],
    }
}

/// Named call sequences (each within `ops::MAX_STEPS`): a run with outputs, states and their round trip; a discard (the solution overflows); bad
/// values, references and sequences; two instances sharing a state.
pub fn call_sequences() -> Vec<(&'static str, Vec<Op>)> {
    let start = [
        Op::Instantiate {
            slot: 0,
            logging_on: true,
            me: false,
        },
        Op::Setup {
            slot: 0,
            tolerance: Some(1e-6),
            start: 0.0,
            stop: Some(30.0),
        },
        Op::Enter { slot: 0 },
    ];
    let outputs = Op::Get {
        slot: 0,
        kind: Kind::Real,
        vrs: vec![vr("M12"), vr("v20"), vr("E_motor"), vr("M12_peak")],
    };
    let mut run = start.to_vec();
    run.extend(set_exit_step(
        vec![vr("r3"), vr("tau_ext")],
        vec![0.502, 500.0],
        (vr("P2"), -1000.0),
    ));
    run.extend([
        outputs.clone(),
        Op::Get {
            slot: 0,
            kind: Kind::Integer,
            vrs: vec![vr("mode_2"), vr("slips_2")],
        },
        Op::GetOutputDerivatives {
            slot: 0,
            vrs: vec![vr("x"), vr("M_motor")],
            orders: vec![1, 1],
        },
        Op::GetState {
            slot: 0,
            state: 0,
            in_place: false,
        },
        Op::RoundTrip {
            slot: 0,
            state: 0,
            into: 1,
            corrupt: None,
        },
        step(1.0),
        Op::SetState { slot: 0, state: 1 },
        step(1.0),
        Op::Status {
            slot: 0,
            kind: fmi2LastSuccessfulTime,
            of: Kind::Real,
        },
        Op::Terminate { slot: 0 },
        Op::Reset { slot: 0 },
    ]);

    let mut discard = start.to_vec();
    discard.extend([
        set_real("tau_ext", 1e300),
        Op::Exit { slot: 0 },
        Op::GetState {
            slot: 0,
            state: 2,
            in_place: false,
        },
        step(1.0),
        Op::Status {
            slot: 0,
            kind: fmi2Terminated,
            of: Kind::Boolean,
        },
        Op::SetState { slot: 0, state: 2 },
        step(0.01),
    ]);

    let mut bad = start.to_vec();
    bad.extend([
        Op::SetReal {
            slot: 0,
            vrs: vec![vr("J1"), vr("m")],
            values: vec![900.0, f64::NAN],
        },
        set_real("P2", -1.0),
        set_real("fk_ratio", 1.5),
        Op::Exit { slot: 0 },
        set_real("fk_ratio", 0.5),
        Op::SetInteger {
            slot: 0,
            vrs: vec![vr("J1"), 9999],
            values: vec![1, 2],
        },
        Op::SetBoolean {
            slot: 0,
            vrs: vec![vr("at_rest")],
            values: vec![1],
        },
        Op::Get {
            slot: 0,
            kind: Kind::String,
            vrs: vec![vr("M12")],
        },
        Op::Exit { slot: 0 },
        Op::DoStep {
            slot: 0,
            at: At::Off(0.5),
            h: 0.1,
        },
        step(-1.0),
        step(f64::NAN),
        step(100.0),
        set_real("J1", 1.0),
        Op::Enter { slot: 0 },
        Op::SetDebugLogging {
            slot: 0,
            on: true,
            categories: 0b10_0001,
        },
        Op::Unsupported {
            slot: 0,
            directional: true,
        },
        Op::RoundTrip {
            slot: 0,
            state: 0,
            into: 0,
            corrupt: Some(40),
        },
        Op::Free { slot: 0 },
        step(0.1),
    ]);

    let mut shared = start.to_vec();
    shared.extend([
        Op::Exit { slot: 0 },
        step(2.0),
        Op::GetState {
            slot: 0,
            state: 0,
            in_place: false,
        },
        Op::Instantiate {
            slot: 1,
            logging_on: false,
            me: false,
        },
        Op::SetState { slot: 1, state: 0 },
        Op::DoStep {
            slot: 1,
            at: At::Now,
            h: 0.5,
        },
        Op::GetState {
            slot: 1,
            state: 0,
            in_place: true,
        },
        Op::FreeState { slot: 0, state: 0 },
        Op::Free { slot: 0 },
        Op::SetState { slot: 1, state: 0 },
    ]);

    // Model exchange: initialization, the event iteration, continuous-time evaluations with a
    // state the importer moved, an event, FMU states of both interfaces, calls of the other
    // interface.
    let me_call = |call| Op::Me { slot: 0, call };
    let mut me = vec![
        Op::Instantiate {
            slot: 0,
            logging_on: true,
            me: true,
        },
        me_call(MeCall::Nominals),
        Op::Enter { slot: 0 },
        me_call(MeCall::Derivatives),
    ];
    me.extend(me_round(2, 0.02, vr("der(w2)"), vr("e2")));
    me.extend([
        Op::DoStep {
            slot: 0,
            at: At::Now,
            h: 0.1,
        },
        Op::Instantiate {
            slot: 1,
            logging_on: false,
            me: false,
        },
        Op::SetState { slot: 1, state: 0 },
        Op::SetState { slot: 0, state: 0 },
        Op::Me {
            slot: 1,
            call: MeCall::Derivatives,
        },
        Op::RoundTrip {
            slot: 0,
            state: 0,
            into: 1,
            corrupt: None,
        },
        Op::SetState { slot: 0, state: 1 },
        Op::Terminate { slot: 0 },
    ]);
    me.push(me_call(MeCall::Indicators));

    vec![
        ("run", run),
        ("discard", discard),
        ("bad_input", bad),
        ("two_instances", shared),
        ("model_exchange", me),
    ]
}

/// Named inputs of the deserialize target: the payloads of states in every phase (framed by
/// the target, first byte 1) and one whole blob (first byte 0).
pub fn serialized_states() -> Vec<(&'static str, Vec<u8>)> {
    let c = instantiate::<Drive>("seeds", false);
    let mut taken = vec![];
    let mut take = |name: &'static str| {
        let mut s: fmi2FMUstate = null_mut();
        // SAFETY: a live instance and a new state, freed below.
        unsafe {
            assert_eq!(fmi2GetFMUstate::<Drive>(c, &mut s), fmi2OK);
            taken.push((name, serialize::<Drive>(c, s)));
            assert_eq!(fmi2FreeFMUstate::<Drive>(c, &mut s), fmi2OK);
        }
    };
    // SAFETY: valid calls on a live instance.
    unsafe {
        take("instantiated");
        assert_eq!(fmi2EnterInitializationMode::<Drive>(c), fmi2OK);
        take("initialization");
        assert_eq!(fmi2ExitInitializationMode::<Drive>(c), fmi2OK);
        assert_eq!(fmi2DoStep::<Drive>(c, 0.0, 27.0, fmi2True), fmi2OK); // wheel 2 slips at about 25 s
        take("slipping");
        assert_eq!(fmi2Terminate::<Drive>(c), fmi2OK);
        take("terminated");
        assert_eq!(fmi2Reset::<Drive>(c), fmi2OK);
        assert_eq!(fmi2SetInteger::<Drive>(c, &vr("mechanism"), 1, &2), fmi2OK);
        assert_eq!(fmi2SetReal::<Drive>(c, &vr("tau_ext"), 1, &1e300), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode::<Drive>(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode::<Drive>(c), fmi2OK);
        assert_eq!(fmi2DoStep::<Drive>(c, 0.0, 1.0, fmi2True), fmi2Discard);
        take("step_failed");
        fmi2FreeInstance::<Drive>(c);
    }
    let mut seeds: Vec<(&str, Vec<u8>)> = taken
        .iter()
        .map(|(name, blob)| (*name, [&[1u8][..], &blob[HEADER_LEN..]].concat()))
        .collect();
    seeds.push(("whole_blob", [&[0u8][..], &taken[2].1].concat()));
    seeds
}

/// FMI 3.0 call sequences (each within `ops::MAX_STEPS`): Event Mode with early return and
/// an input set at the event, FMU states and their round trip; the intermediate-update
/// callback asking for early returns; bad values, references and sequences.
pub fn call_sequences3() -> Vec<(&'static str, Vec<Op3>)> {
    let flags = Flags {
        logging_on: true,
        event_mode: true,
        early_return: true,
        callback: false,
        model_exchange: false,
    };
    let start = |flags, ask| {
        [
            Op3::Instantiate {
                slot: 0,
                flags,
                ask,
            },
            Op3::EnterInitialization {
                slot: 0,
                tolerance: Some(1e-6),
                start: 0.0,
                stop: Some(30.0),
            },
        ]
    };
    let real = |name: &str, x: f64| Op3::Set {
        slot: 0,
        kind: Kind3::Float64,
        vrs: vec![vr(name)],
        values: vec![x],
    };
    let step = |h| Op3::DoStep {
        slot: 0,
        at: At::Now,
        h,
    };
    let mut event_mode = start(flags, false).to_vec();
    event_mode.extend([
        real("r3", 0.502),
        Op3::ExitInitialization { slot: 0 },
        Op3::UpdateDiscreteStates { slot: 0 },
        Op3::EnterStepMode { slot: 0 },
        step(30.0),
        Op3::GetState { slot: 0, state: 0 },
        Op3::EnterEventMode { slot: 0 },
        real("tau_ext", -500.0),
        Op3::UpdateDiscreteStates { slot: 0 },
        Op3::GetState { slot: 0, state: 1 },
        Op3::RoundTrip {
            slot: 0,
            state: 1,
            into: 1,
            corrupt: None,
        },
        Op3::EnterStepMode { slot: 0 },
        step(1.0),
        Op3::Get {
            slot: 0,
            kind: Kind3::Float64,
            vrs: vec![vr("M12"), vr("v20"), 51],
        },
        Op3::Get {
            slot: 0,
            kind: Kind3::Int32,
            vrs: vec![vr("mode_2"), vr("slips_2")],
        },
        Op3::Get {
            slot: 0,
            kind: Kind3::Int64,
            vrs: vec![vr("mechanism")],
        },
        Op3::Get {
            slot: 0,
            kind: Kind3::Boolean,
            vrs: vec![vr("at_rest")],
        },
        Op3::GetOutputDerivatives {
            slot: 0,
            vrs: vec![vr("x")],
            orders: vec![1],
        },
        Op3::SetState { slot: 0, state: 0 },
        Op3::Terminate { slot: 0 },
        Op3::Reset { slot: 0 },
        Op3::FreeState { slot: 0, state: 0 },
    ]);
    let callback = Flags {
        callback: true,
        ..flags
    };
    let mut asking = start(
        Flags {
            event_mode: false,
            ..callback
        },
        true,
    )
    .to_vec();
    asking.extend([
        Op3::ExitInitialization { slot: 0 },
        step(27.0),
        step(1.0),
        Op3::Instantiate {
            slot: 1,
            flags: callback,
            ask: false,
        },
        Op3::GetState { slot: 0, state: 0 },
        Op3::SetState { slot: 1, state: 0 },
        Op3::Free { slot: 0 },
    ]);
    let mut bad = vec![
        Op3::Instantiate {
            slot: 0,
            flags: Flags::default(),
            ask: false,
        },
        step(1.0),
        Op3::ExitInitialization { slot: 0 },
        Op3::EnterInitialization {
            slot: 0,
            tolerance: Some(f64::NAN),
            start: 0.0,
            stop: None,
        },
        Op3::EnterInitialization {
            slot: 0,
            tolerance: None,
            start: 0.0,
            stop: Some(10.0),
        },
        real("P2", -1.0),
        real("J1", 0.0),
        Op3::ExitInitialization { slot: 0 },
        real("J1", 1.0),
    ];
    bad.extend([
        Op3::ExitInitialization { slot: 0 },
        Op3::EnterEventMode { slot: 0 },
        Op3::Get {
            slot: 0,
            kind: Kind3::Int32,
            vrs: vec![vr("mechanism"), 9999],
        },
        Op3::Set {
            slot: 0,
            kind: Kind3::Float64,
            vrs: vec![51],
            values: vec![1.0],
        },
        Op3::GetState { slot: 0, state: 0 },
        Op3::RoundTrip {
            slot: 0,
            state: 0,
            into: 1,
            corrupt: Some(40),
        },
        Op3::DoStep {
            slot: 0,
            at: At::Off(0.5),
            h: 1.0,
        },
        Op3::Free { slot: 0 },
        Op3::Reset { slot: 0 },
    ]);
    // Model exchange: the event iteration, continuous-time evaluations with a state the
    // importer moved, an event, an FMU state and its round trip, co-simulation calls refused.
    let me_flags = Flags {
        logging_on: true,
        model_exchange: true,
        ..Flags::default()
    };
    let me_call = |call| Op3::Me { slot: 0, call };
    let mut me = start(me_flags, false).to_vec();
    me.extend([me_call(MeCall::Nominals)]);
    me.extend(me_round3(2, 0.02, vr("der(w2)"), vr("e2")));
    me.extend([
        Op3::EnterStepMode { slot: 0 },
        me_call(MeCall::States),
        Op3::RoundTrip {
            slot: 0,
            state: 0,
            into: 1,
            corrupt: None,
        },
        Op3::SetState { slot: 0, state: 1 },
        me_call(MeCall::Derivatives),
        Op3::Terminate { slot: 0 },
    ]);

    vec![
        ("fmi3_event_mode", event_mode),
        ("fmi3_callback_asks", asking),
        ("fmi3_bad_input", bad),
        ("fmi3_model_exchange", me),
    ]
}

/// FMI 3.0 states as deserialize_state inputs (form 3: FMI 3.0, framed payload): in every
/// phase of an instance with Event Mode and early return.
pub fn serialized_states3() -> Vec<(&'static str, Vec<u8>)> {
    let flags = Flags {
        event_mode: true,
        early_return: true,
        ..Flags::default()
    };
    let c = fmi3::instantiate::<Drive>("seeds3", flags, null_mut());
    let mut taken = vec![];
    let mut take = |name: &'static str| {
        let blob = fmi3::snapshot::<Drive>(c).expect("a state in every phase here");
        taken.push((name, [&[3u8][..], &blob[HEADER_LEN..]].concat()));
    };
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    let mut flags = [false; 5];
    // SAFETY: valid calls on a live instance.
    unsafe {
        take("fmi3_instantiated");
        assert_eq!(
            fmi3EnterInitializationMode::<Drive>(c, false, 0.0, 0.0, false, 0.0),
            fmi3OK
        );
        take("fmi3_initialization");
        assert_eq!(fmi3ExitInitializationMode::<Drive>(c), fmi3OK);
        take("fmi3_event_mode");
        let [a, b, d, e, f] = &mut flags;
        assert_eq!(
            fmi3UpdateDiscreteStates::<Drive>(c, a, b, d, e, f, &mut last),
            fmi3OK
        );
        assert_eq!(fmi3EnterStepMode::<Drive>(c), fmi3OK);
        while last < 25.0 {
            let t = last;
            let s = fmi3DoStep::<Drive>(
                c,
                t,
                27.0 - t,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            );
            assert_eq!(s, fmi3OK);
            assert_eq!(fmi3EnterEventMode::<Drive>(c), fmi3OK);
            assert_eq!(
                fmi3UpdateDiscreteStates::<Drive>(c, a, b, d, e, f, &mut 0.0),
                fmi3OK
            );
            assert_eq!(fmi3EnterStepMode::<Drive>(c), fmi3OK);
        }
        take("fmi3_slipping");
        assert_eq!(fmi3Terminate::<Drive>(c), fmi3OK);
        take("fmi3_terminated");
        fmi3FreeInstance::<Drive>(c);
    }
    // A model-exchange state in Continuous-Time Mode (the target's co-simulation instance
    // refuses it for its interface).
    let me = fmi3::instantiate::<Drive>(
        "seeds3 me",
        Flags {
            model_exchange: true,
            ..Flags::default()
        },
        null_mut(),
    );
    let mut flags = [false; 5];
    // SAFETY: valid calls on a live instance.
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode::<Drive>(me, false, 0.0, 0.0, false, 0.0),
            fmi3OK
        );
        assert_eq!(fmi3ExitInitializationMode::<Drive>(me), fmi3OK);
        let [a, b, d, e, f] = &mut flags;
        assert_eq!(
            fmi3UpdateDiscreteStates::<Drive>(me, a, b, d, e, f, &mut 0.0),
            fmi3OK
        );
        assert_eq!(fmi3EnterContinuousTimeMode::<Drive>(me), fmi3OK);
        assert_eq!(fmi3SetTime::<Drive>(me, 0.25), fmi3OK);
        let blob = fmi3::snapshot::<Drive>(me).expect("a state in continuous-time mode");
        taken.push((
            "fmi3_model_exchange",
            [&[3u8][..], &blob[HEADER_LEN..]].concat(),
        ));
        fmi3FreeInstance::<Drive>(me);
    }
    taken
}

/// Both corpora, as (target, name, bytes).
pub fn all() -> Vec<(&'static str, &'static str, Vec<u8>)> {
    let input =
        |fmi3, vehicle, calls: Vec<u8>| [vec![Input::header(fmi3, vehicle)], calls].concat();
    let calls = call_sequences()
        .into_iter()
        .map(|(name, ops)| (name, input(false, false, encode(&ops))))
        .chain(
            vehicle_sequences()
                .into_iter()
                .map(|(name, ops)| (name, input(false, true, encode(&ops)))),
        )
        .chain(
            call_sequences3()
                .into_iter()
                .map(|(name, ops)| (name, input(true, false, ops3::encode(&ops)))),
        )
        .chain(
            vehicle_sequences3()
                .into_iter()
                .map(|(name, ops)| (name, input(true, true, ops3::encode(&ops)))),
        )
        .map(|(name, bytes)| ("call_sequence", name, bytes));
    let states = serialized_states()
        .into_iter()
        .chain(serialized_states3())
        .chain(vehicle_states())
        .map(|(name, bytes)| ("deserialize_state", name, bytes));
    calls.chain(states).collect()
}

/// A value reference of RailVehicle.
fn vv(name: &str) -> u32 {
    crate::vr::<Vehicle>(name)
}

/// RailVehicle's FMI 2.0 call sequences (each within `ops::MAX_STEPS`): a run over a track
/// with a drop, with outputs, states and their round trip; every bad track file refused at
/// initialization, then a good one; model exchange over the track.
pub fn vehicle_sequences() -> Vec<(&'static str, Vec<Op>)> {
    let track = |file: &str| Op::SetString {
        slot: 0,
        vrs: vec![vv("track")],
        file: track_index(file),
    };
    let start = |me| {
        [
            Op::Instantiate {
                slot: 0,
                logging_on: true,
                me,
            },
            Op::Setup {
                slot: 0,
                tolerance: Some(1e-6),
                start: 0.0,
                stop: Some(30.0),
            },
            Op::Enter { slot: 0 },
            track("drop_left"),
        ]
    };
    let mut run = start(false).to_vec();
    run.extend(set_exit_step(
        vec![vv("A.tau_ext"), vv("B2.f0")],
        vec![5000.0, 0.1],
        (vv("A2.zr"), -0.001),
    ));
    run.extend([
        Op::Get {
            slot: 0,
            kind: Kind::Real,
            vrs: vec![vv("A.M12"), vv("A2.P"), vv("v"), vv("E_kinetic")],
        },
        Op::Get {
            slot: 0,
            kind: Kind::Integer,
            vrs: vec![
                vv("A2.mode"),
                vv("B3.slips"),
                vv("A2.lift_offs"),
                vv("mechanism"),
            ],
        },
        Op::Get {
            slot: 0,
            kind: Kind::Boolean,
            vrs: vec![vv("A2.contact"), vv("at_rest")],
        },
        Op::Get {
            slot: 0,
            kind: Kind::String,
            vrs: vec![vv("track")],
        },
        Op::GetState {
            slot: 0,
            state: 0,
            in_place: false,
        },
        Op::RoundTrip {
            slot: 0,
            state: 0,
            into: 1,
            corrupt: None,
        },
        step(1.0),
        Op::SetState { slot: 0, state: 1 },
        step(0.5),
        track("perfect"),
        Op::Terminate { slot: 0 },
        Op::Reset { slot: 0 },
    ]);

    let mut bad = start(false).to_vec();
    for file in [
        "empty",
        "header_only",
        "unsorted",
        "non_numeric",
        "non_finite",
        "missing",
    ] {
        bad.extend([track(file), Op::Exit { slot: 0 }]);
    }
    bad.extend([
        Op::SetReal {
            slot: 0,
            vrs: vec![vv("kv"), vv("A2.f0")],
            values: vec![-1.0, -0.5],
        },
        Op::SetString {
            slot: 0,
            vrs: vec![vv("track"), vv("M")],
            file: track_index("drop_left"),
        },
        track("drop_left"),
        Op::Exit { slot: 0 },
        track("missing"),
        step(0.5),
    ]);

    let mut me = start(true).to_vec();
    me.extend(me_round(12, 2.25, vv("der(v)"), vv("A.tau_ext")));
    me.extend([
        Op::Me {
            slot: 0,
            call: MeCall::Nominals,
        },
        Op::Instantiate {
            slot: 1,
            logging_on: false,
            me: true,
        },
        Op::SetState { slot: 1, state: 0 },
        Op::Me {
            slot: 1,
            call: MeCall::Derivatives,
        },
        Op::Terminate { slot: 0 },
    ]);

    vec![
        ("vehicle_run", run),
        ("vehicle_bad_tracks", bad),
        ("vehicle_model_exchange", me),
    ]
}

/// RailVehicle's FMI 3.0 call sequences: Event Mode with early return and the
/// intermediate-update callback over the track with a drop, states and their round trip; a
/// bad track refused, then the String read back; model exchange.
pub fn vehicle_sequences3() -> Vec<(&'static str, Vec<Op3>)> {
    let strings = |file| Op3::Strings {
        slot: 0,
        vrs: vec![vv("track")],
        file,
    };
    let start = |flags| {
        [
            Op3::Instantiate {
                slot: 0,
                flags,
                ask: false,
            },
            Op3::EnterInitialization {
                slot: 0,
                tolerance: Some(1e-6),
                start: 0.0,
                stop: Some(30.0),
            },
            strings(Some(track_index("drop_left"))),
        ]
    };
    let step = |h| Op3::DoStep {
        slot: 0,
        at: At::Now,
        h,
    };
    let flags = Flags {
        logging_on: true,
        event_mode: true,
        early_return: true,
        callback: true,
        model_exchange: false,
    };
    let mut event_mode = start(flags).to_vec();
    event_mode.extend([
        Op3::ExitInitialization { slot: 0 },
        Op3::UpdateDiscreteStates { slot: 0 },
        Op3::EnterStepMode { slot: 0 },
        step(3.0),
        Op3::GetState { slot: 0, state: 0 },
        Op3::EnterEventMode { slot: 0 },
        Op3::Set {
            slot: 0,
            kind: Kind3::Float64,
            vrs: vec![vv("A3.zr")],
            values: vec![0.01],
        },
        Op3::UpdateDiscreteStates { slot: 0 },
        Op3::RoundTrip {
            slot: 0,
            state: 0,
            into: 1,
            corrupt: None,
        },
        Op3::EnterStepMode { slot: 0 },
        step(1.0),
        Op3::Get {
            slot: 0,
            kind: Kind3::Int32,
            vrs: vec![vv("B2.mode"), vv("A3.lift_offs")],
        },
        Op3::Get {
            slot: 0,
            kind: Kind3::Boolean,
            vrs: vec![vv("B3.contact")],
        },
        strings(None),
        Op3::SetState { slot: 0, state: 1 },
        Op3::Terminate { slot: 0 },
        Op3::Reset { slot: 0 },
    ]);
    let mut bad = start(Flags::default()).to_vec();
    bad.extend([
        strings(Some(track_index("non_finite"))),
        Op3::ExitInitialization { slot: 0 },
        strings(None),
        Op3::GetState { slot: 0, state: 0 },
        strings(Some(track_index("perfect"))),
        Op3::ExitInitialization { slot: 0 },
        strings(Some(track_index("drop_left"))),
        Op3::SetState { slot: 0, state: 0 },
        Op3::ExitInitialization { slot: 0 },
        step(0.5),
    ]);
    let me_call = |call| Op3::Me { slot: 0, call };
    let mut me = start(Flags {
        logging_on: true,
        model_exchange: true,
        ..Flags::default()
    })
    .to_vec();
    me.extend(me_round3(12, 2.25, vv("der(z_rate)"), vv("A2.zr")));
    me.extend([
        Op3::RoundTrip {
            slot: 0,
            state: 0,
            into: 1,
            corrupt: None,
        },
        Op3::SetState { slot: 0, state: 1 },
        me_call(MeCall::Nominals),
        Op3::Terminate { slot: 0 },
    ]);
    vec![
        ("fmi3_vehicle_event_mode", event_mode),
        ("fmi3_vehicle_bad_track", bad),
        ("fmi3_vehicle_model_exchange", me),
    ]
}

/// RailVehicle's states as deserialize_state inputs (forms 5 and 7: RailVehicle, framed
/// payload, FMI 2.0 and 3.0): instantiated, in initialization with the track with a drop,
/// and after a step over it.
pub fn vehicle_states() -> Vec<(&'static str, Vec<u8>)> {
    let c = instantiate::<Vehicle>("seeds vehicle", false);
    let track = crate::tracks::track_file(track_index("drop_left"));
    let mut taken = vec![];
    let mut take = |name: &'static str, form: u8, blob: Vec<u8>| {
        taken.push((name, [&[form][..], &blob[HEADER_LEN..]].concat()));
    };
    // SAFETY: valid calls on a live instance.
    unsafe {
        take(
            "vehicle_instantiated",
            5,
            crate::snapshot::<Vehicle>(c).expect("a state"),
        );
        assert_eq!(fmi2EnterInitializationMode::<Vehicle>(c), fmi2OK);
        let vr = vv("track");
        assert_eq!(
            fmi2SetString::<Vehicle>(c, &vr, 1, &track.path.as_ptr()),
            fmi2OK
        );
        take(
            "vehicle_initialization",
            5,
            crate::snapshot::<Vehicle>(c).expect("a state"),
        );
        assert_eq!(fmi2ExitInitializationMode::<Vehicle>(c), fmi2OK);
        assert_eq!(fmi2DoStep::<Vehicle>(c, 0.0, 3.0, fmi2True), fmi2OK);
        take(
            "vehicle_stepped",
            5,
            crate::snapshot::<Vehicle>(c).expect("a state"),
        );
        fmi2FreeInstance::<Vehicle>(c);
    }
    let flags = Flags {
        event_mode: true,
        early_return: true,
        ..Flags::default()
    };
    let c = fmi3::instantiate::<Vehicle>("seeds vehicle3", flags, null_mut());
    // SAFETY: valid calls on a live instance.
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode::<Vehicle>(c, false, 0.0, 0.0, false, 0.0),
            fmi3OK
        );
        assert_eq!(fmi3ExitInitializationMode::<Vehicle>(c), fmi3OK);
        take(
            "fmi3_vehicle_event_mode",
            7,
            fmi3::snapshot::<Vehicle>(c).expect("a state"),
        );
        fmi3FreeInstance::<Vehicle>(c);
    }
    taken
}
