//! An instance driven through the exported `fmi2*` functions of the library itself (no
//! loader), as a minimal master: shared by `tests/fmi_alloc.rs` and `benches/fmi.rs`.
#![allow(dead_code)] // each user takes a different part

use raildrive::fmi::types::*;
use raildrive::fmi::*;
use raildrive::variables::{Causality, FmiType, VARIABLES, by_name};
use std::ffi::CString;
use std::ptr::{null, null_mut};

/// An initialized co-simulation instance, logging off, stop time `stop`, with the Real
/// parameters or inputs `values` (name, value) set in initialization mode.
pub fn instance(stop: f64, values: &[(&str, f64)]) -> fmi2Component {
    let name = CString::new("direct").unwrap();
    let guid = CString::new(GUID).unwrap();
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    // SAFETY: valid strings and callbacks for the duration of each call.
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            &callbacks,
            0,
            0,
        );
        assert!(!c.is_null());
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
