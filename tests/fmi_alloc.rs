//! fmi2DoStep, fmi2GetReal and fmi2SetReal, and fmi3DoStep (with and without early return,
//! with Event Mode updates), fmi3GetFloat64 and fmi3SetFloat64, and FMI 2.0 and FMI 3.0 model
//! exchange's evaluations and event iterations allocate nothing (a counting
//! global allocator around a whole paper case with input changes, slips and events; logging
//! off).

#[path = "support/counting.rs"]
mod counting;
#[path = "support/direct.rs"]
mod direct;
#[path = "support/direct3.rs"]
mod direct3;

use raildrive::fmi::fmi2SetReal;
use raildrive::fmi::types::fmi2OK;
use raildrive::fmi3::types::fmi3OK;
use raildrive::fmi3::{fmi3EnterEventMode, fmi3EnterStepMode, fmi3SetFloat64};

/// The load on wheel 3 at `t`: lifted between 40 and 41 s (input changes, lift-off and
/// touch-down).
fn load(t: f64) -> f64 {
    if (40.0..41.0).contains(&t) {
        0.0
    } else {
        412_000.0
    }
}

#[test]
fn stepping_reading_and_setting_allocate_nothing() {
    let c = direct::instance(60.0, &[]);
    let outputs = direct::real_outputs();
    let p3 = direct::vr("P3");
    let mut out = vec![0.0; outputs.len()];
    let allocations = counting::allocations_in(|| {
        for k in 0..60_000 {
            let t = k as f64 * 1e-3;
            // SAFETY: a live instance, one value.
            assert_eq!(unsafe { fmi2SetReal(c, &p3, 1, &load(t)) }, fmi2OK);
            direct::step_and_read(c, t, 1e-3, &outputs, &mut out);
        }
    });
    assert_eq!(allocations, 0);
    assert!(out.iter().all(|v| v.is_finite()));
    direct::free(c);
}

/// The paper case through FMI 3.0 at 1 ms steps, going on from every early return; at each
/// one with eventHandlingNeeded, Event Mode with an input set at the event. Returns the
/// allocations and the number of early returns.
fn fmi3_run(early_return: bool, event_mode: bool) -> (usize, usize) {
    let c = direct3::instance(60.0, early_return, event_mode, &[]);
    let outputs = direct::real_outputs();
    let (p3, tau) = (direct::vr("P3"), direct::vr("tau_ext"));
    let mut out = vec![0.0; outputs.len()];
    let mut early_returns = 0;
    let allocations = counting::allocations_in(|| {
        let mut t = 0.0;
        for k in 1..=60_000 {
            let next = k as f64 * 1e-3;
            // SAFETY: a live instance, one value.
            assert_eq!(unsafe { fmi3SetFloat64(c, &p3, 1, &load(t), 1) }, fmi3OK);
            loop {
                let (event, early, last) = direct3::step(c, t, next - t);
                direct3::read(c, &outputs, &mut out);
                t = last;
                if !early {
                    break;
                }
                early_returns += 1;
                if event {
                    // SAFETY: a live instance, one value.
                    unsafe {
                        assert_eq!(fmi3EnterEventMode(c), fmi3OK);
                        assert_eq!(fmi3SetFloat64(c, &tau, 1, &0.0, 1), fmi3OK);
                        direct3::update_discrete_states(c);
                        assert_eq!(fmi3EnterStepMode(c), fmi3OK);
                    }
                }
            }
        }
    });
    assert!(out.iter().all(|v| v.is_finite()));
    direct3::free(c);
    (allocations, early_returns)
}

#[test]
fn fmi3_stepping_reading_and_setting_allocate_nothing() {
    assert_eq!(fmi3_run(false, false), (0, 0), "no early return");
    let (allocations, returns) = fmi3_run(true, false);
    assert_eq!(allocations, 0, "with early return");
    assert!(
        returns >= 7,
        "the slips, re-sticks, lift-off and touch-down: {returns}"
    );
    let (allocations, returns) = fmi3_run(true, true);
    assert_eq!(allocations, 0, "with Event Mode at every early return");
    assert!(returns >= 7, "{returns} early returns");
}

#[test]
fn model_exchange_evaluations_and_events_allocate_nothing() {
    // The paper case to 30 s by forward Euler at 1 ms (the first slip at 25.34 s and the stick
    // after it are events): fmi2SetTime, fmi2SetContinuousStates, fmi2GetDerivatives,
    // fmi2GetEventIndicators, fmi2CompletedIntegratorStep and the event iterations.
    let c = direct::me_instance(&[]);
    let mut master = direct::Euler::new(direct::Calls(c), 0.0);
    let allocations = counting::allocations_in(|| master.run_to(30.0, 1e-3));
    assert_eq!(allocations, 0);
    assert!(
        master.events >= 3,
        "{} events: the start-up, the slip and the stick",
        master.events
    );
    assert!(master.x.iter().all(|v| v.is_finite()));
    direct::free(c);
}

#[test]
fn fmi3_model_exchange_evaluations_and_events_allocate_nothing() {
    // The same run through FMI 3.0 model exchange: fmi3SetTime, fmi3SetContinuousStates,
    // fmi3GetContinuousStateDerivatives, fmi3GetEventIndicators, fmi3CompletedIntegratorStep
    // and the event iterations (fmi3EnterEventMode, fmi3UpdateDiscreteStates,
    // fmi3EnterContinuousTimeMode).
    let c = direct3::me_instance(&[]);
    let mut master = direct3::Euler3::new(direct3::Calls(c), 0.0);
    let allocations = counting::allocations_in(|| master.run_to(30.0, 1e-3));
    assert_eq!(allocations, 0);
    assert!(master.events >= 3, "{} events", master.events);
    assert!(master.x.iter().all(|v| v.is_finite()));
    direct3::free(c);
}
