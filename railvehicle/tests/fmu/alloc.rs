//! A RailVehicle co-simulation step allocates nothing: `fmi2DoStep` and `fmi2GetReal` of
//! every Real output, on the perfect track and over a track with lift-offs and touch-downs,
//! called in-process (the library's own exports) and counted by the test binary's counting
//! global allocator.

use crate::counting;
use crate::direct::{self, free, instance, integer, real_outputs, run, track};

/// Steps 1 s of warm-up, then counts the allocations of `seconds` more in 1 ms steps.
fn allocations_per_run(path: &str, seconds: f64) -> (usize, i32) {
    let vrs = real_outputs();
    let mut out = vec![0.0; vrs.len()];
    let c = instance(60.0, path, &[("motor.a", 40000.0)]);
    run(c, 1.0, 1e-3, &vrs, &mut out);
    let allocations = counting::allocations_in(|| {
        let n = (seconds / 1e-3).round() as usize;
        for k in 0..n {
            let t = 1.0 + k as f64 * 1e-3;
            direct::step_and_read(c, t, 1e-3, &vrs, &mut out);
        }
    });
    let lift_offs = ["A2", "A3", "B2", "B3"]
        .iter()
        .map(|j| integer(c, &format!("{j}.lift_offs")))
        .sum();
    free(c);
    (allocations, lift_offs)
}

#[test]
fn a_step_on_the_perfect_track_allocates_nothing() {
    assert_eq!(allocations_per_run("", 2.0).0, 0);
}

#[test]
fn steps_through_lift_offs_and_touch_downs_allocate_nothing() {
    let (allocations, lift_offs) = allocations_per_run(&track("drop_left.csv"), 2.0);
    assert!(
        lift_offs >= 2,
        "the drop lifts wheels ({lift_offs} lift-offs)"
    );
    assert_eq!(allocations, 0);
}
