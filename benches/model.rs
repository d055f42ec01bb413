//! Model-only benchmark: the 60 s paper case advanced in 1 ms chunks (target: <= 5 ms).
//! `cargo bench --bench model`; see BENCHMARKS.md.

use criterion::{Criterion, criterion_group, criterion_main};
use raildrive::model::*;
use std::hint::black_box;

fn paper_case(mechanism: Mechanism) -> f64 {
    let p = Params {
        mechanism,
        ..Params::default()
    };
    let mut d = Drive::new(p, Inputs::default(), Settings::default(), 0.0, Some(60.0)).unwrap();
    let ramp = InputRamp::constant(Inputs::default());
    let mut sum = 0.0;
    for k in 1..=60_000 {
        d.advance_to(k as f64 * 1e-3, &ramp, &mut |_| {}).unwrap();
        sum += d.real(Signal::M12);
    }
    sum
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("model");
    g.sample_size(20);
    g.bench_function("paper_rigid_60s_1ms", |b| {
        b.iter(|| black_box(paper_case(Mechanism::RigidAxle)))
    });
    g.bench_function("paper_differential_60s_1ms", |b| {
        b.iter(|| black_box(paper_case(Mechanism::Differential)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
