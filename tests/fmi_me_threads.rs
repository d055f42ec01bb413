//! Model-exchange instances are independent and may run in parallel threads: four instances
//! with different motor torques, integrated by the minimal forward-Euler master of
//! `support/direct.rs` (events included) in four threads, end bit for bit where the same runs
//! one after the other end, states and event counts.

#[path = "support/direct.rs"]
mod direct;

/// The state bits and event count after 30 s with the external torque `500 k` N.m.
fn run(k: usize) -> (Vec<u64>, usize) {
    let c = direct::me_instance(&[("tau_ext", 500.0 * k as f64)]);
    let mut m = direct::Euler::new(direct::Calls(c), 0.0);
    m.run_to(30.0, 1e-3);
    direct::free(c);
    (m.x.iter().map(|v| v.to_bits()).collect(), m.events)
}

#[test]
fn parallel_model_exchange_instances_equal_serial_ones_bit_for_bit() {
    let serial: Vec<_> = (0..4).map(run).collect();
    let parallel: Vec<_> = (0..4)
        .map(|k| std::thread::spawn(move || run(k)))
        .collect::<Vec<_>>()
        .into_iter()
        .map(|h| h.join().expect("a run panicked"))
        .collect();
    assert_eq!(parallel, serial);
    assert!(
        serial.windows(2).all(|w| w[0] != w[1]),
        "the runs differ from each other, so the comparison can fail"
    );
}
