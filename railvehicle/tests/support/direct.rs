//! A RailVehicle instance driven through the library's own exported `fmi2*` functions (no
//! loader), as a minimal co-simulation master: shared by `tests/fmi_alloc.rs` and
//! `benches/fmi.rs`.
#![allow(dead_code)] // each user takes a different part

use fmu_interface::{Causality, FmiType};
use raildrive_core::vehicle::variables::{RAILVEHICLE, VARIABLES};
use railvehicle::fmi::types::*;

/// An instance handle.
pub type Component = fmi2Component;
use railvehicle::fmi::*;
use std::ffi::CString;
use std::ptr::{null, null_mut};

/// A track file of the repository's validation suite, by file name.
pub fn track(name: &str) -> String {
    format!("{}/../validation/tracks/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// An initialized co-simulation instance, logging off, stop time `stop`, with the track file
/// `track` (empty: the perfect track) and the Real parameters `values` (name, value).
pub fn instance(stop: f64, track: &str, values: &[(&str, f64)]) -> fmi2Component {
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    let name = CString::new("direct").expect("no NUL");
    let guid = CString::new(guid()).expect("no NUL in the GUID");
    let path = CString::new(track).expect("no NUL in the path");
    // SAFETY: valid strings and callbacks for the duration of each call.
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            &callbacks,
            fmi2False,
            fmi2False,
        );
        assert!(!c.is_null(), "fmi2Instantiate with valid arguments failed");
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, stop), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2SetString(c, &vr("track"), 1, &path.as_ptr()), fmi2OK);
        for (n, v) in values {
            assert_eq!(fmi2SetReal(c, &vr(n), 1, v), fmi2OK);
        }
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        c
    }
}

pub fn vr(name: &str) -> fmi2ValueReference {
    RAILVEHICLE
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .0
}

/// Value references of every Real output.
pub fn real_outputs() -> Vec<fmi2ValueReference> {
    VARIABLES
        .iter()
        .filter(|v| v.causality() == Causality::Output && v.fmi_type() == FmiType::Real)
        .map(|v| vr(v.name))
        .collect()
}

/// One `fmi2DoStep` from `t` by `h`, then `fmi2GetReal` of `vrs` into `out`.
pub fn step_and_read(
    c: fmi2Component,
    t: f64,
    h: f64,
    vrs: &[fmi2ValueReference],
    out: &mut [f64],
) {
    // SAFETY: a live instance and arrays of the given length.
    unsafe {
        assert_eq!(fmi2DoStep(c, t, h, 1), fmi2OK);
        assert_eq!(
            fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
            fmi2OK
        );
    }
}

/// Steps `c` from 0 to `stop` in steps of `h`, reading `vrs` into `out` after each step; the
/// sum of the first output read (for `black_box`).
pub fn run(
    c: fmi2Component,
    stop: f64,
    h: f64,
    vrs: &[fmi2ValueReference],
    out: &mut [f64],
) -> f64 {
    let n = (stop / h).round() as usize;
    let mut sum = 0.0;
    for k in 0..n {
        let t = k as f64 * h;
        let step = if k + 1 == n { stop - t } else { h };
        step_and_read(c, t, step, vrs, out);
        sum += out[0];
    }
    sum
}

/// An Integer output now.
pub fn integer(c: fmi2Component, name: &str) -> i32 {
    let mut v = 0;
    // SAFETY: a live instance, one value.
    assert_eq!(unsafe { fmi2GetInteger(c, &vr(name), 1, &mut v) }, fmi2OK);
    v
}

pub fn free(c: fmi2Component) {
    // SAFETY: a live instance, freed once.
    unsafe { fmi2FreeInstance(c) }
}
