//! `Drive::advance_to` allocates nothing: a counting global allocator over a whole paper case
//! with slips, events, rest and input changes.

#[path = "support/counting.rs"]
mod counting;

use raildrive::model::*;

#[test]
fn advance_to_allocates_nothing() {
    for mechanism in [Mechanism::RigidAxle, Mechanism::Differential] {
        let p = Params {
            mechanism,
            ..Params::default()
        };
        let mut d = Drive::new(p, Inputs::default(), Settings::default(), 0.0, Some(60.0)).unwrap();
        let mut events = 0usize;
        let mut outputs = 0.0;
        let allocations = counting::allocations_in(|| {
            for k in 1..=60_000 {
                let t = k as f64 * 1e-3;
                // A lifted wheel between 40 and 41 s: input changes, lift-off, touch-down.
                let u = Inputs {
                    p3: if (40.0..41.0).contains(&t) {
                        0.0
                    } else {
                        412_000.0
                    },
                    ..Inputs::default()
                };
                d.advance_to(t, &InputRamp::constant(u), &mut |_| events += 1)
                    .unwrap();
                outputs += d.real(Signal::M12) + d.derivative(Signal::V).unwrap();
            }
        });
        assert_eq!(allocations, 0, "{mechanism:?}");
        assert!(events > 2 && outputs.is_finite());
    }
}
