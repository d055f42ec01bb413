//! fmi2DoStep, fmi2GetReal and fmi2SetReal allocate nothing (a counting global allocator
//! around a whole paper case with input changes, slips and events; logging off).

use raildrive::fmi::types::*;
use raildrive::fmi::*;
use raildrive::variables::{Causality, FmiType, VARIABLES, by_name};
use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::CString;
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn stepping_reading_and_setting_allocate_nothing() {
    let name = CString::new("alloc").unwrap();
    let guid = CString::new(GUID).unwrap();
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    let outputs: Vec<u32> = VARIABLES
        .iter()
        .filter(|v| v.causality() == Causality::Output && v.fmi_type() == FmiType::Real)
        .map(|v| by_name(v.name).unwrap().0)
        .collect();
    let p3 = by_name("P3").unwrap().0;
    let mut out = vec![0.0; outputs.len()];
    // SAFETY: valid strings, callbacks and arrays for every call; one live instance.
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
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 60.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        let before = ALLOCATIONS.load(Ordering::SeqCst);
        for k in 0..60_000 {
            let t = k as f64 * 1e-3;
            // Wheel 3 lifted between 40 and 41 s: input changes, lift-off and touch-down.
            let load = if (40.0..41.0).contains(&t) {
                0.0
            } else {
                412_000.0
            };
            assert_eq!(fmi2SetReal(c, &p3, 1, &load), fmi2OK);
            assert_eq!(fmi2DoStep(c, t, 1e-3, 1), fmi2OK);
            assert_eq!(
                fmi2GetReal(c, outputs.as_ptr(), outputs.len(), out.as_mut_ptr()),
                fmi2OK
            );
        }
        let after = ALLOCATIONS.load(Ordering::SeqCst);
        assert_eq!(after - before, 0, "{} allocations", after - before);
        assert!(out.iter().all(|v| v.is_finite()));
        fmi2FreeInstance(c);
    }
}
