//! FMI 3.0 through the C ABI, beside FMI 2.0: the paper case as 60,000 `fmi3DoStep` +
//! `fmi3GetFloat64` of every Real output at 1 ms steps (target: within 10 % of the same loop
//! through `fmi2DoStep` + `fmi2GetReal`), and early return: the paper case in 1 s steps with
//! and without `earlyReturnAllowed`. What an early return costs is the difference of those
//! two runs over the number of early returns; what an ordinary step end costs is the
//! difference of the 1 ms and the 1 s run over the 59,940 step ends more (the same
//! integration, only more communication points). Target: the first no more than the second.
//! `cargo bench --bench fmi3`; figures and the arithmetic in BENCHMARKS.md.

#[path = "../tests/support/direct.rs"]
mod direct;
#[path = "../tests/support/direct3.rs"]
mod direct3;

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

/// Steps from 0 to 60 s at `h`, going on from early returns; reads every Real output after
/// each step. Returns a checksum and the number of early returns.
fn run3(early_return: bool, h: f64, vrs: &[u32], out: &mut [f64]) -> (f64, usize) {
    let c = direct3::instance(60.0, early_return, false);
    let n = (60.0 / h).round() as usize;
    let (mut sum, mut early_returns, mut t) = (0.0, 0, 0.0);
    for k in 1..=n {
        let next = k as f64 * h;
        loop {
            let (_, early, last) = direct3::step(c, t, next - t);
            direct3::read(c, vrs, out);
            sum += out[0];
            t = last;
            if !early {
                break;
            }
            early_returns += 1;
        }
    }
    direct3::free(c);
    (sum, early_returns)
}

fn compare(c: &mut Criterion) {
    let vrs = direct::real_outputs();
    let mut out = vec![0.0; vrs.len()];
    let mut g = c.benchmark_group("fmi3_vs_fmi2");
    g.sample_size(20);
    g.bench_function("fmi2_paper_60s_1ms_dostep_getreal", |b| {
        b.iter(|| {
            let c = direct::instance(60.0, &[]);
            let mut s = 0.0;
            for k in 0..60_000 {
                let t = k as f64 * 1e-3;
                direct::step_and_read(c, t, (k + 1) as f64 * 1e-3 - t, &vrs, &mut out);
                s += out[0];
            }
            direct::free(c);
            black_box(s)
        })
    });
    g.bench_function("fmi3_paper_60s_1ms_dostep_getfloat64", |b| {
        b.iter(|| black_box(run3(false, 1e-3, &vrs, &mut out)))
    });
    for (name, early) in [
        ("fmi3_paper_60s_1s_steps", false),
        ("fmi3_paper_60s_1s_steps_early_return", true),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let (s, returns) = run3(early, 1.0, &vrs, &mut out);
                assert_eq!(returns > 0, early);
                black_box(s)
            })
        });
    }
    g.finish();
}

criterion_group!(benches, compare);
criterion_main!(benches);
