//! fmi2DoStep, fmi2GetReal and fmi2SetReal allocate nothing (a counting global allocator
//! around a whole paper case with input changes, slips and events; logging off).

#[path = "support/counting.rs"]
mod counting;
#[path = "support/direct.rs"]
mod direct;

use raildrive::fmi::fmi2SetReal;
use raildrive::fmi::types::fmi2OK;

#[test]
fn stepping_reading_and_setting_allocate_nothing() {
    let c = direct::instance(60.0, &[]);
    let outputs = direct::real_outputs();
    let p3 = direct::vr("P3");
    let mut out = vec![0.0; outputs.len()];
    let allocations = counting::allocations_in(|| {
        for k in 0..60_000 {
            let t = k as f64 * 1e-3;
            // Wheel 3 lifted between 40 and 41 s: input changes, lift-off and touch-down.
            let load = if (40.0..41.0).contains(&t) {
                0.0
            } else {
                412_000.0
            };
            // SAFETY: a live instance, one value.
            assert_eq!(unsafe { fmi2SetReal(c, &p3, 1, &load) }, fmi2OK);
            direct::step_and_read(c, t, 1e-3, &outputs, &mut out);
        }
    });
    assert_eq!(allocations, 0);
    assert!(out.iter().all(|v| v.is_finite()));
    direct::free(c);
}

#[test]
fn model_exchange_evaluations_and_events_allocate_nothing() {
    // The paper case to 30 s by forward Euler at 1 ms (the first slip at 25.34 s and the stick
    // after it are events): fmi2SetTime, fmi2SetContinuousStates, fmi2GetDerivatives,
    // fmi2GetEventIndicators, fmi2CompletedIntegratorStep and the event iterations.
    let c = direct::me_instance(&[]);
    let mut master = direct::Euler::new(c, 0.0);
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
