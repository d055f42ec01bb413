//! An instance driven through the exported `fmi2*` functions of the library itself (no
//! loader), as a minimal master: shared by `tests/fmi_alloc.rs`, `tests/fmi_panic.rs`,
//! `benches/fmi.rs` and the fuzz targets (`fuzz/src/lib.rs`).
#![allow(dead_code)] // each user takes a different part

use fmu_interface::{Causality, FmiType};
use raildrive::fmi::types::*;
use raildrive::fmi::*;
use raildrive::model::variables::{VARIABLES, by_name};
use std::ffi::CString;
use std::ptr::{null, null_mut};

/// A co-simulation instance named `name` with `callbacks`: arguments that are valid, so
/// instantiation must succeed.
///
/// # Safety
/// `callbacks` points to valid callback functions for the duration of the call (the FMU
/// copies them).
pub unsafe fn instantiate(
    name: &str,
    callbacks: *const fmi2CallbackFunctions,
    logging_on: bool,
) -> fmi2Component {
    let name = CString::new(name).expect("no NUL in the name");
    let guid = CString::new(guid()).expect("no NUL in the GUID");
    // SAFETY: valid strings; the caller vouches for the callbacks.
    let c = unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            callbacks,
            fmi2False,
            logging_on.into(),
        )
    };
    assert!(!c.is_null(), "fmi2Instantiate with valid arguments failed");
    c
}

/// An initialized co-simulation instance, logging off, stop time `stop`, with the Real
/// parameters or inputs `values` (name, value) set in initialization mode.
pub fn instance(stop: f64, values: &[(&str, f64)]) -> fmi2Component {
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    // SAFETY: valid callbacks for the duration of each call.
    unsafe {
        let c = instantiate("direct", &callbacks, false);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, stop), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        for (n, v) in values {
            let vr = by_name(n).expect("a variable").0;
            assert_eq!(fmi2SetReal(c, &vr, 1, v), fmi2OK);
        }
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        c
    }
}

/// Value references of every Real output.
pub fn real_outputs() -> Vec<fmi2ValueReference> {
    VARIABLES
        .iter()
        .filter(|v| v.causality() == Causality::Output && v.fmi_type() == FmiType::Real)
        .map(|v| by_name(v.name).unwrap().0)
        .collect()
}

pub fn vr(name: &str) -> fmi2ValueReference {
    by_name(name).expect("a variable").0
}

/// One `fmi2DoStep` from `t` by `h`, then `fmi2GetReal` of `vrs` into `out`.
pub fn step_and_read(
    c: fmi2Component,
    t: f64,
    h: f64,
    vrs: &[fmi2ValueReference],
    out: &mut [f64],
) {
    assert_eq!(out.len(), vrs.len());
    // SAFETY: a live instance and arrays of the given length.
    unsafe {
        assert_eq!(fmi2DoStep(c, t, h, 1), fmi2OK);
        assert_eq!(
            fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
            fmi2OK
        );
    }
}

pub fn free(c: fmi2Component) {
    // SAFETY: a live instance, freed once.
    unsafe { fmi2FreeInstance(c) }
}
