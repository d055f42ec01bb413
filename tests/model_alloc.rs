//! `Drive::advance_to` allocates nothing: a counting global allocator over a whole paper case
//! with slips, events, rest and input changes.

use raildrive::model::*;
use std::alloc::{GlobalAlloc, Layout, System};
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
fn advance_to_allocates_nothing() {
    for mechanism in [Mechanism::RigidAxle, Mechanism::Differential] {
        let p = Params {
            mechanism,
            ..Params::default()
        };
        let mut d = Drive::new(p, Inputs::default(), Settings::default(), 0.0, Some(60.0)).unwrap();
        let mut events = 0usize;
        let mut outputs = 0.0;
        let before = ALLOCATIONS.load(Ordering::SeqCst);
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
        let after = ALLOCATIONS.load(Ordering::SeqCst);
        assert_eq!(
            after - before,
            0,
            "{mechanism:?}: {} allocations",
            after - before
        );
        assert!(events > 2 && outputs.is_finite());
    }
}
