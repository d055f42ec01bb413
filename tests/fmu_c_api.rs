//! The packaged binary's C API called directly (through `capi`): every function in every
//! phase (the state machine), foreign, stale and doubly freed pointers, refused
//! instantiations, input ramps, output derivatives, status queries and the log categories.
//! Bad arguments and values are `tests/fmi_bad_input.rs`'s.

mod capi;
mod packaged;

use capi::*;
use fmi_sys::fmi2 as sys;
use log::Level;
use packaged::{guid, vr};
use std::ffi::{CString, c_void};
use std::ptr::{null, null_mut};

#[test]
fn every_function_is_guarded_by_the_state_machine() {
    for (function, allowed, call) in FUNCTIONS {
        for phase in PHASES {
            let f = Fmu::in_phase(&format!("machine {function} {phase}"), phase);
            if allowed.contains(&phase) {
                let status = call(&f);
                assert!(
                    !f.last().contains("illegal call sequence"),
                    "{function} is allowed in {phase}"
                );
                assert!(
                    status == OK || status == DISCARD,
                    "{function} in {phase}: {status}: {}",
                    f.last()
                );
            } else {
                let illegal = format!("illegal call sequence: not allowed in the {phase} state");
                assert_refused(&f, function, &[illegal], call);
            }
        }
    }
}

#[test]
fn unsupported_functions_say_so() {
    let f = Fmu::in_phase("unsupported", "step complete");
    let mut dv = 0.0;
    // SAFETY: one unknown, one known.
    let status = unsafe {
        lib().fmi2GetDirectionalDerivative(f.c, &vr("M12"), 1, &vr("tau_ext"), 1, &1.0, &mut dv)
    };
    assert_eq!(status, ERROR);
    assert!(
        f.last()
            .contains("directional derivatives are not supported"),
        "{}",
        f.last()
    );
    assert_eq!(unsafe { lib().fmi2CancelStep(f.c) }, ERROR);
    assert!(
        f.last()
            .starts_with("fmi2CancelStep: fmi2DoStep is synchronous"),
        "{}",
        f.last()
    );
}

#[test]
fn null_and_foreign_pointers_are_errors_not_crashes() {
    let l = lib();
    // SAFETY: the calls under test must survive these arguments.
    unsafe {
        assert_eq!(l.fmi2DoStep(null_mut(), 0.0, 1.0, 1), ERROR);
        assert_eq!(l.fmi2Reset(null_mut()), ERROR);
        let mut local = 0u64;
        let foreign = (&raw mut local).cast::<c_void>();
        assert_eq!(
            l.fmi2Terminate(foreign),
            ERROR,
            "not an instance of this FMU"
        );
        l.fmi2FreeInstance(null_mut());
        l.fmi2FreeInstance(foreign);

        let f = Fmu::in_phase("pointers", "step complete");
        assert_eq!(
            l.fmi2GetReal(f.c, null(), 0, null_mut()),
            OK,
            "no values, no pointers needed"
        );
        assert_eq!(l.fmi2SetFMUstate(f.c, foreign), ERROR);
        assert!(
            f.last().contains("is not an FMU state of this FMU"),
            "{}",
            f.last()
        );
        let mut garbage = foreign;
        assert_eq!(
            l.fmi2GetFMUstate(f.c, &mut garbage),
            ERROR,
            "*FMUstate must be NULL or a state"
        );
        let mut s = f.get_state();
        let stale = s;
        assert_eq!(l.fmi2FreeFMUstate(f.c, &mut s), OK);
        assert!(s.is_null());
        assert_eq!(
            l.fmi2FreeFMUstate(f.c, &mut s),
            OK,
            "freeing NULL is nothing"
        );
        let mut again = stale;
        assert_eq!(
            l.fmi2FreeFMUstate(f.c, &mut again),
            ERROR,
            "a double free is refused"
        );
        assert_eq!(
            l.fmi2SetFMUstate(f.c, stale),
            ERROR,
            "a freed state is refused"
        );

        let c = f.c;
        drop(f);
        assert_eq!(
            l.fmi2DoStep(c, 0.0, 1.0, 1),
            ERROR,
            "a freed instance is refused"
        );
        l.fmi2FreeInstance(c);
    }
}

#[test]
fn instantiate_refuses_what_it_cannot_serve() {
    let l = lib();
    let cs = sys::fmi2Type_fmi2CoSimulation;
    let name = "refusals";
    let messages = || -> Vec<String> { messages_of(name).into_iter().map(|(_, m)| m).collect() };
    assert!(instantiate(name, 7, guid(), false).is_null());
    assert!(
        messages()
            .last()
            .unwrap()
            .contains("fmuType = 7 is not an FMI 2.0 interface")
    );
    assert!(instantiate(name, cs, "{bad}", false).is_null());
    assert!(
        messages()
            .last()
            .unwrap()
            .contains("fmuGUID {bad} does not match")
    );
    assert!(instantiate("", cs, guid(), false).is_null());
    let guid = CString::new(guid()).unwrap();
    // SAFETY: the refusals under test.
    unsafe {
        assert!(
            l.fmi2Instantiate(c"x".as_ptr(), cs, guid.as_ptr(), null(), null(), 0, 0)
                .is_null()
        );
        let callbacks = callbacks();
        assert!(
            l.fmi2Instantiate(null(), cs, guid.as_ptr(), null(), &callbacks, 0, 0)
                .is_null()
        );
        assert!(
            l.fmi2Instantiate(c"x".as_ptr(), cs, null(), null(), &callbacks, 0, 0)
                .is_null()
        );
        let silent = sys::fmi2CallbackFunctions {
            logger: None,
            ..callbacks
        };
        let c = l.fmi2Instantiate(c"silent".as_ptr(), cs, guid.as_ptr(), null(), &silent, 0, 1);
        assert!(!c.is_null(), "no logger is fine");
        assert_eq!(
            l.fmi2DoStep(c, 0.0, 1.0, 1),
            ERROR,
            "errors without a logger"
        );
        l.fmi2FreeInstance(c);
    }
}

#[test]
fn input_ramps_are_integrated_and_output_derivatives_reported() {
    let l = lib();
    let ramped = |name: &str, h: f64| {
        let f = Fmu::in_phase(name, "initialization mode");
        // SAFETY: valid arrays.
        unsafe {
            assert_eq!(
                l.fmi2SetRealInputDerivatives(f.c, &vr("tau_ext"), 1, &1, &2000.0),
                OK
            );
            assert_eq!(l.fmi2ExitInitializationMode(f.c), OK);
        }
        let n = (2.0 / h).round() as usize;
        let mut t = 0.0;
        for k in 1..=n {
            let next = k as f64 * h;
            assert_eq!(f.step(t, next - t), OK);
            t = next;
        }
        f
    };
    let coarse = ramped("ramp coarse", 0.5);
    let fine = ramped("ramp fine", 0.01);
    assert!(
        (coarse.get_real("tau_ext") - 4000.0).abs() < 1e-6,
        "the input follows its ramp"
    );
    for name in ["w1", "M12", "x", "E_motor"] {
        let (a, b) = (coarse.get_real(name), fine.get_real(name));
        assert!(
            (a - b).abs() <= 1e-9 * a.abs().max(1.0),
            "{name}: {a} vs {b}: depends on the step"
        );
    }
    // SAFETY: valid arrays.
    unsafe {
        let f = &fine;
        let mut d = [0.0; 2];
        let refs = [vr("x"), vr("M_motor")];
        assert_eq!(
            l.fmi2GetRealOutputDerivatives(f.c, refs.as_ptr(), 2, [1, 1].as_ptr(), d.as_mut_ptr()),
            OK
        );
        assert!(
            (d[0] - f.get_real("v")).abs() <= 1e-12 * d[0].abs(),
            "der(x) = v"
        );
        assert!(d[1].is_finite());
        assert_eq!(
            l.fmi2GetRealOutputDerivatives(f.c, &vr("M12_peak"), 1, &1, d.as_mut_ptr()),
            ERROR
        );
        assert!(
            f.last().contains("der(M12_peak) is not defined"),
            "{}",
            f.last()
        );
        assert_eq!(
            l.fmi2GetRealOutputDerivatives(f.c, &vr("x"), 1, &2, d.as_mut_ptr()),
            ERROR
        );
        assert_eq!(
            l.fmi2GetRealOutputDerivatives(f.c, &vr("J1"), 1, &1, d.as_mut_ptr()),
            ERROR
        );
        assert_eq!(
            l.fmi2SetRealInputDerivatives(f.c, &vr("P2"), 1, &2, &1.0),
            ERROR
        );
        assert!(f.last().contains("order 2"), "{}", f.last());
        assert_eq!(
            l.fmi2SetRealInputDerivatives(f.c, &vr("J1"), 1, &1, &1.0),
            ERROR
        );
        assert_eq!(
            l.fmi2SetRealInputDerivatives(f.c, &vr("P2"), 1, &1, &f64::INFINITY),
            ERROR
        );
    }
}

#[test]
fn status_queries_answer_what_they_can() {
    let l = lib();
    let f = Fmu::in_phase("status", "step complete");
    // SAFETY: output slots.
    unsafe {
        let mut b = 1;
        assert_eq!(
            l.fmi2GetBooleanStatus(f.c, sys::fmi2StatusKind_fmi2Terminated, &mut b),
            OK
        );
        assert_eq!(b, 0);
        let mut s = OK;
        assert_eq!(
            l.fmi2GetStatus(f.c, sys::fmi2StatusKind_fmi2DoStepStatus, &mut s),
            DISCARD
        );
        assert!(
            f.last().contains("fmi2DoStepStatus is not available"),
            "{}",
            f.last()
        );
        let mut i = 0;
        assert_eq!(
            l.fmi2GetIntegerStatus(f.c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut i),
            DISCARD
        );
    }
}

#[test]
fn debug_logging_switches_categories_all_or_nothing() {
    let l = lib();
    let f = Fmu::in_phase("categories", "step complete");
    let names = |list: &[&std::ffi::CStr]| list.iter().map(|c| c.as_ptr()).collect::<Vec<_>>();
    // SAFETY: valid category arrays.
    unsafe {
        let unknown = names(&[c"logEvents", c"50%s"]);
        assert_eq!(l.fmi2SetDebugLogging(f.c, 1, 2, unknown.as_ptr()), ERROR);
        assert!(
            f.last().contains("unknown log category \"50%s\""),
            "a % is no format: {}",
            f.last()
        );
        let before = f.messages().len();
        for k in 1..=260 {
            assert_eq!(f.step((k - 1) as f64 * 0.1, 0.1), OK);
        }
        assert_eq!(
            f.messages().len(),
            before,
            "logEvents stayed off: the refused call changed nothing"
        );

        let events = names(&[c"logEvents"]);
        assert_eq!(l.fmi2SetDebugLogging(f.c, 1, 1, events.as_ptr()), OK);
        let g = Fmu::in_phase("categories events", "step complete");
        assert_eq!(l.fmi2SetDebugLogging(g.c, 1, 1, events.as_ptr()), OK);
        for k in 1..=260 {
            assert_eq!(g.step((k - 1) as f64 * 0.1, 0.1), OK);
        }
        let logged = g.messages();
        assert!(
            logged
                .iter()
                .any(|(level, m)| *level == Level::Info
                    && m.contains("wheel 2 contact stick -> skid"))
        );

        let errors = names(&[c"logStatusError"]);
        assert_eq!(l.fmi2SetDebugLogging(g.c, 0, 1, errors.as_ptr()), OK);
        let count = g.messages().len();
        assert_eq!(g.step(0.0, 0.1), ERROR);
        assert_eq!(
            g.messages().len(),
            count,
            "errors switched off are not logged"
        );
        assert_eq!(l.fmi2SetDebugLogging(g.c, 1, 0, null()), OK);
        assert_eq!(g.step(0.0, 0.1), ERROR);
        assert!(
            g.last()
                .starts_with("fmi2DoStep: currentCommunicationPoint = 0"),
            "{}",
            g.last()
        );
    }
}
