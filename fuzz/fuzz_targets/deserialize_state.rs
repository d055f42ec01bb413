//! Arbitrary bytes as a serialized FMU state, through fmi2DeSerializeFMUstate on a real
//! instance. The first byte chooses the form: odd, the rest is a payload that gets a valid
//! header (so that the fuzzer reaches the payload decoder and the state checks); even, the
//! rest is the whole blob (the header checks). A state the FMU accepts must restore, step
//! without a crash, give finite outputs and repeat its step bit for bit.
#![no_main]

use libfuzzer_sys::fuzz_target;
use raildrive::fmi::types::*;
use raildrive::fmi::*;
use raildrive_fuzz::{
    checked, framed, header_prefix, instantiate, last_successful_time, read_reals,
};
use std::ptr::null_mut;
use std::sync::LazyLock;

/// One instance for the whole run, as an importer keeps one, and the header this binary writes.
struct Fixture {
    c: usize,
    prefix: Vec<u8>,
}

static FIXTURE: LazyLock<Fixture> = LazyLock::new(|| Fixture {
    c: instantiate("deserialize", true) as usize,
    prefix: header_prefix(),
});

/// Steps the restored instance once (if its phase allows) and returns its outputs.
fn step_once(c: fmi2Component) -> Option<(fmi2Status, Vec<f64>)> {
    let t = last_successful_time(c)?;
    // SAFETY: a live instance.
    let status = checked("fmi2DoStep", unsafe { fmi2DoStep(c, t, 1e-3, fmi2True) });
    let outputs = read_reals(c).unwrap_or_default();
    Some((status, outputs))
}

fuzz_target!(|data: &[u8]| {
    let Some((&form, rest)) = data.split_first() else {
        return;
    };
    let fixture = &*FIXTURE;
    let c = fixture.c as fmi2Component;
    let blob = if form & 1 == 1 {
        framed(&fixture.prefix, rest)
    } else {
        rest.to_vec()
    };
    raildrive_fuzz::take_messages();
    let mut state: fmi2FMUstate = null_mut();
    // SAFETY: `blob` is readable for its length; `state` is an output slot holding NULL.
    let status =
        unsafe { fmi2DeSerializeFMUstate(c, blob.as_ptr().cast(), blob.len(), &mut state) };
    if checked("fmi2DeSerializeFMUstate", status) != fmi2OK {
        assert_eq!(status, fmi2Error);
        assert!(state.is_null(), "a refused state was stored");
        return;
    }
    // SAFETY: the state just decoded, freed at the end.
    unsafe {
        assert_eq!(
            fmi2SetFMUstate(c, state),
            fmi2OK,
            "restoring an accepted state"
        );
        read_reals(c);
        let first = step_once(c);
        assert_eq!(fmi2SetFMUstate(c, state), fmi2OK, "restoring it again");
        let again = step_once(c);
        let bits = |r: &Option<(fmi2Status, Vec<f64>)>| {
            r.as_ref()
                .map(|(s, v)| (*s, v.iter().map(|x| x.to_bits()).collect::<Vec<_>>()))
        };
        assert_eq!(
            bits(&first),
            bits(&again),
            "a restored state repeats its step bit for bit"
        );
        assert_eq!(fmi2FreeFMUstate(c, &mut state), fmi2OK);
        assert_eq!(fmi2Reset(c), fmi2OK);
    }
});
