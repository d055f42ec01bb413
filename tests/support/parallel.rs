//! The thread-safety check of both FMUs (`tests/fmi_threads.rs`, RailVehicle's
//! `tests/fmu/threads.rs`): runs that differ from each other give the same results when they
//! run in parallel threads as when they run one after the other.

/// Runs `run(0..instances)` one after the other, then all at once in threads, and asserts
/// that each run's `record` is the same both ways, and that the runs are not all alike
/// (`last` of neighbours differs), so the comparison is not one of equal runs.
pub fn assert_parallel_runs_equal_serial_ones<R: PartialEq + Send, L: PartialEq>(
    instances: usize,
    run: impl Fn(usize) -> R + Sync,
    last: impl Fn(&R) -> L,
) {
    let serial: Vec<R> = (0..instances).map(&run).collect();
    let parallel: Vec<R> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..instances)
            .map(|k| {
                let run = &run;
                s.spawn(move || run(k))
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a run"))
            .collect()
    });
    for (k, (a, b)) in serial.iter().zip(&parallel).enumerate() {
        assert!(
            a == b,
            "instance {k} differs between serial and parallel runs"
        );
    }
    assert!(
        serial.windows(2).all(|w| last(&w[0]) != last(&w[1])),
        "two neighbouring runs end alike: the runs must differ for the comparison to mean anything"
    );
}
