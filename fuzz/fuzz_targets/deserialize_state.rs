//! Arbitrary bytes as a serialized FMU state, through fmi2DeSerializeFMUstate or
//! fmi3DeserializeFMUState on a real instance. The first byte chooses: bit 2 the FMU (set:
//! RailVehicle, clear: RailDrive); bit 1 the version (set: FMI 3.0, on an instance with Event
//! Mode and early return); bit 0 the form (set: the rest is a payload that gets a valid
//! header of that FMU and version, so that the fuzzer reaches the payload decoder and the
//! state checks; clear: the rest is the whole blob, for the header checks). A state the FMU accepts must restore (or, a model-exchange state, be refused by
//! this co-simulation instance for that reason), step without a crash, give finite outputs
//! and repeat its step bit for bit.
#![no_main]

use libfuzzer_sys::fuzz_target;
use raildrive_core::boundary::Model;
use raildrive_core::glue::exports::*;
use raildrive_core::glue::fmi3::exports::{
    fmi3DeserializeFMUState, fmi3DoStep, fmi3FreeFMUState, fmi3Reset, fmi3SetFMUState,
};
use raildrive_core::glue::fmi3::types::{
    fmi3Error, fmi3FMUState, fmi3Instance, fmi3OK, fmi3Status,
};
use raildrive_core::glue::types::*;
use raildrive_fuzz::fmi3::{self as v3, Flags};
use raildrive_fuzz::{
    Drive, Vehicle, checked, framed, header_prefix, instantiate, last_successful_time,
    message_count, messages_since, read_reals,
};
use std::ptr::null_mut;
use std::sync::LazyLock;

/// One instance of each version of a model for the whole run, as an importer keeps one, and
/// the header each version writes.
struct Fixture {
    c: usize,
    prefix: Vec<u8>,
    c3: usize,
    prefix3: Vec<u8>,
}

impl Fixture {
    fn new<M: Model>() -> Fixture {
        let flags = Flags {
            event_mode: true,
            early_return: true,
            ..Flags::default()
        };
        Fixture {
            c: instantiate::<M>("deserialize", true) as usize,
            prefix: header_prefix::<M>(),
            c3: v3::instantiate::<M>("deserialize3", flags, null_mut()) as usize,
            prefix3: v3::header_prefix::<M>(),
        }
    }
}

static DRIVE: LazyLock<Fixture> = LazyLock::new(Fixture::new::<Drive>);
static VEHICLE: LazyLock<Fixture> = LazyLock::new(Fixture::new::<Vehicle>);

/// Steps the restored instance once (if its phase allows) and returns its outputs.
fn step_once<M: Model>(c: fmi2Component) -> Option<(fmi2Status, Vec<f64>)> {
    let t = last_successful_time::<M>(c)?;
    // SAFETY: a live instance.
    let status = checked("fmi2DoStep", unsafe {
        fmi2DoStep::<M>(c, t, 1e-3, fmi2True)
    });
    let outputs = read_reals::<M>(c).unwrap_or_default();
    Some((status, outputs))
}

/// FMI 3.0: steps the restored instance once (if its phase allows) and returns its outputs.
fn step_once3<M: Model>(c: fmi3Instance) -> Option<(fmi3Status, bool, Vec<f64>)> {
    let t = v3::time::<M>(c)?;
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, f64::NAN);
    // SAFETY: a live instance and four output slots.
    let status = unsafe {
        fmi3DoStep::<M>(
            c,
            t,
            1e-3,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        )
    };
    let status = v3::checked("fmi3DoStep", status);
    Some((status, early, v3::read_floats::<M>(c).unwrap_or_default()))
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|x| x.to_bits()).collect()
}

fn fmi2<M: Model>(fixture: &Fixture, blob: &[u8]) {
    let c = fixture.c as fmi2Component;
    let mut state: fmi2FMUstate = null_mut();
    // SAFETY: `blob` is readable for its length; `state` is an output slot holding NULL.
    let status =
        unsafe { fmi2DeSerializeFMUstate::<M>(c, blob.as_ptr().cast(), blob.len(), &mut state) };
    if checked("fmi2DeSerializeFMUstate", status) != fmi2OK {
        assert_eq!(status, fmi2Error);
        assert!(state.is_null(), "a refused state was stored");
        return;
    }
    // SAFETY: the state just decoded, freed at the end.
    unsafe {
        let from = message_count();
        let restored = fmi2SetFMUstate::<M>(c, state);
        if restored != fmi2OK {
            // The one refusal of a decoded state: a model-exchange state into this
            // co-simulation instance (states of either interface decode; each is restored
            // only into an instance of its own).
            let said = messages_since(from);
            assert!(
                restored == fmi2Error
                    && said
                        .iter()
                        .any(|m| m.text.contains("was saved by an instance for")),
                "restoring an accepted state: status {restored}, {said:?}"
            );
            assert_eq!(fmi2FreeFMUstate::<M>(c, &mut state), fmi2OK);
            assert_eq!(fmi2Reset::<M>(c), fmi2OK);
            return;
        }
        read_reals::<M>(c);
        let first = step_once::<M>(c);
        assert_eq!(fmi2SetFMUstate::<M>(c, state), fmi2OK, "restoring it again");
        let again = step_once::<M>(c);
        let bits = |r: &Option<(fmi2Status, Vec<f64>)>| r.as_ref().map(|(s, v)| (*s, bits(v)));
        assert_eq!(
            bits(&first),
            bits(&again),
            "a restored state repeats its step bit for bit"
        );
        assert_eq!(fmi2FreeFMUstate::<M>(c, &mut state), fmi2OK);
        assert_eq!(fmi2Reset::<M>(c), fmi2OK);
    }
}

fn fmi3<M: Model>(fixture: &Fixture, blob: &[u8]) {
    let c = fixture.c3 as fmi3Instance;
    let mut state: fmi3FMUState = null_mut();
    // SAFETY: `blob` is readable for its length; `state` is an output slot holding NULL.
    let status = unsafe { fmi3DeserializeFMUState::<M>(c, blob.as_ptr(), blob.len(), &mut state) };
    if v3::checked("fmi3DeserializeFMUState", status) != fmi3OK {
        assert_eq!(status, fmi3Error);
        assert!(state.is_null(), "a refused state was stored");
        return;
    }
    // SAFETY: the state just decoded, freed at the end.
    unsafe {
        // A state of Event Mode goes to this instance (it uses Event Mode); any other the
        // FMU accepted must restore too, but for a model-exchange state: states of either
        // interface decode (FMI 3.0 has model exchange too), each is restored only into an
        // instance of its own, and this one is for co-simulation.
        let from = message_count();
        let restored = fmi3SetFMUState::<M>(c, state);
        if restored != fmi3OK {
            let said = messages_since(from);
            assert!(
                restored == fmi3Error
                    && said.iter().any(|m| m
                        .text
                        .contains("was saved by an instance for model exchange")),
                "restoring an accepted state: status {restored}, {said:?}"
            );
            assert_eq!(fmi3FreeFMUState::<M>(c, &mut state), fmi3OK);
            assert_eq!(fmi3Reset::<M>(c), fmi3OK);
            return;
        }
        v3::read_floats::<M>(c);
        let first = step_once3::<M>(c);
        assert_eq!(fmi3SetFMUState::<M>(c, state), fmi3OK, "restoring it again");
        let again = step_once3::<M>(c);
        let bits = |r: &Option<(fmi3Status, bool, Vec<f64>)>| {
            r.as_ref().map(|(s, e, v)| (*s, *e, bits(v)))
        };
        assert_eq!(
            bits(&first),
            bits(&again),
            "a restored state repeats its step bit for bit"
        );
        assert_eq!(fmi3FreeFMUState::<M>(c, &mut state), fmi3OK);
        assert_eq!(fmi3Reset::<M>(c), fmi3OK);
    }
}

fuzz_target!(|data: &[u8]| {
    let Some((&form, rest)) = data.split_first() else {
        return;
    };
    let vehicle = form & 4 == 4;
    let fixture: &Fixture = if vehicle { &VEHICLE } else { &DRIVE };
    let fmi3_state = form & 2 == 2;
    let prefix = if fmi3_state {
        &fixture.prefix3
    } else {
        &fixture.prefix
    };
    let blob = if form & 1 == 1 {
        framed(prefix, rest)
    } else {
        rest.to_vec()
    };
    raildrive_fuzz::take_messages();
    match (vehicle, fmi3_state) {
        (false, false) => fmi2::<Drive>(fixture, &blob),
        (false, true) => fmi3::<Drive>(fixture, &blob),
        (true, false) => fmi2::<Vehicle>(fixture, &blob),
        (true, true) => fmi3::<Vehicle>(fixture, &blob),
    }
});
