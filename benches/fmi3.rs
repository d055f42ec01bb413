//! FMI 3.0 through the C ABI, beside FMI 2.0: the paper case as 60,000 `fmi3DoStep` +
//! `fmi3GetFloat64` of every Real output at 1 ms steps (target: within 10 % of the same loop
//! through `fmi2DoStep` + `fmi2GetReal`); and what an early return costs against an ordinary
//! step end (target: no more). For the second, both start from the same FMU state at 25.34 s,
//! 0.55 ms before the paper case's first slip onset, and end there, with one `fmi3DoStep` and one
//! `fmi3GetFloat64` of every Real output: one by early return from a 1 s step, the other by a
//! step whose end is the onset. The integration is the same; the difference of the two is what
//! the early return costs more (or less) than a step end. The paper case in 1 s steps with and
//! without early return shows the whole-run view. And model exchange through FMI 3.0 beside
//! FMI 2.0 (`model_exchange`). `cargo bench --bench fmi3`; figures in BENCHMARKS.md.

#[path = "../tests/support/direct.rs"]
mod direct;
#[path = "../tests/support/direct3.rs"]
mod direct3;

use criterion::{Criterion, criterion_group, criterion_main};
use raildrive::fmi3::types::{fmi3FMUState, fmi3Instance, fmi3OK};
use raildrive::fmi3::{fmi3FreeFMUState, fmi3GetFMUState, fmi3SetFMUState};
use std::hint::black_box;
use std::ptr::null_mut;

/// The paper case from 0 through the communication points `points`, going on from early
/// returns (with `early_return`); reads every Real output after each return. Returns a
/// checksum and the number of early returns.
fn run3(early_return: bool, points: &[f64], vrs: &[u32], out: &mut [f64]) -> (f64, usize) {
    let c = direct3::instance(60.0, early_return, false, &[]);
    let (mut sum, mut early_returns, mut t) = (0.0, 0, 0.0);
    for &next in points {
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

/// Communication points every `h` to 60 s.
fn grid(h: f64) -> Vec<f64> {
    let n = (60.0 / h).round() as usize;
    (1..=n).map(|k| k as f64 * h).collect()
}

/// An instance at `start` on the paper case, with or without early return (going on from the
/// early returns before it), and its FMU state there.
fn at(start: f64, early_return: bool) -> (fmi3Instance, fmi3FMUState) {
    let c = direct3::instance(60.0, early_return, false, &[]);
    let mut t = 0.0;
    while t < start {
        t = direct3::step(c, t, start - t).2;
    }
    let mut s = null_mut();
    // SAFETY: a live instance and an output slot.
    assert_eq!(unsafe { fmi3GetFMUState(c, &mut s) }, fmi3OK);
    (c, s)
}

/// From the FMU state `s` at `t`, one `fmi3DoStep` by `h` and a `fmi3GetFloat64` of every
/// Real output; returns where the step ended.
fn restore_step_read(
    c: fmi3Instance,
    s: fmi3FMUState,
    t: f64,
    h: f64,
    vrs: &[u32],
    out: &mut [f64],
) -> f64 {
    // SAFETY: a live instance and one of its states.
    unsafe { fmi3SetFMUState(c, s) };
    let (_, _, last) = direct3::step(c, t, h);
    direct3::read(c, vrs, out);
    last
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
    let ms = grid(1e-3);
    g.bench_function("fmi3_paper_60s_1ms_dostep_getfloat64", |b| {
        b.iter(|| black_box(run3(false, &ms, &vrs, &mut out)))
    });
    let seconds = grid(1.0);
    for (name, early) in [
        ("fmi3_paper_60s_1s_steps", false),
        ("fmi3_paper_60s_1s_steps_early_return", true),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let (s, returns) = run3(early, &seconds, &vrs, &mut out);
                assert_eq!(returns > 0, early);
                black_box(s)
            })
        });
    }
    // Early return against an ordinary step end at the same time, from the same FMU state
    // 0.55 ms before the first slip onset: the same integration, one call each.
    let start = 25.34;
    let (early, s_early) = at(start, true);
    let (plain, s_plain) = at(start, false);
    let onset = restore_step_read(early, s_early, start, 1.0, &vrs, &mut out);
    assert!(
        onset > start && onset < start + 1e-3,
        "the slip onset at {onset}"
    );
    g.bench_function("fmi3_from_25.34s_early_return_at_the_slip_onset", |b| {
        b.iter(|| {
            let t = restore_step_read(early, s_early, start, 1.0, &vrs, &mut out);
            assert_eq!(t, onset);
            black_box(out[0])
        })
    });
    g.bench_function("fmi3_from_25.34s_step_end_at_the_slip_onset", |b| {
        b.iter(|| {
            let t = restore_step_read(plain, s_plain, start, onset - start, &vrs, &mut out);
            assert_eq!(t, onset);
            black_box(out[0])
        })
    });
    g.finish();
    for (c, mut s) in [(early, s_early), (plain, s_plain)] {
        // SAFETY: a live instance and its state, freed once.
        unsafe { fmi3FreeFMUState(c, &mut s) };
        direct3::free(c);
    }
}

/// Model exchange through FMI 3.0 beside FMI 2.0: one evaluation (SetTime +
/// SetContinuousStates + GetContinuousStateDerivatives / GetDerivatives + GetEventIndicators)
/// at the wound-up state of 20 s, and the paper case's 60 s by forward Euler at 1 ms (target:
/// at most 0.15 µs per evaluation, as FMI 2.0).
fn model_exchange(c: &mut Criterion) {
    let mut g = c.benchmark_group("model_exchange_fmi3_vs_fmi2");
    g.sample_size(20);
    let inst3 = direct3::me_instance(&[]);
    let mut at3 = direct3::Euler3::new(direct3::Calls(inst3), 0.0);
    at3.run_to(20.0, 1e-3);
    g.bench_function("fmi3_evaluation", |b| {
        b.iter(|| {
            at3.evaluate();
            black_box(at3.dx[1] + at3.z[0])
        })
    });
    direct3::free(inst3);
    let inst2 = direct::me_instance(&[]);
    let mut at2 = direct::Euler::new(direct::Calls(inst2), 0.0);
    at2.run_to(20.0, 1e-3);
    g.bench_function("fmi2_evaluation", |b| {
        b.iter(|| {
            at2.evaluate();
            black_box(at2.dx[1] + at2.z[0])
        })
    });
    direct::free(inst2);
    g.bench_function("fmi3_paper_60s_euler_1ms", |b| {
        b.iter(|| {
            let inst = direct3::me_instance(&[]);
            let mut m = direct3::Euler3::new(direct3::Calls(inst), 0.0);
            m.run_to(60.0, 1e-3);
            direct3::free(inst);
            black_box(m.events)
        })
    });
    g.finish();
}

criterion_group!(benches, compare, model_exchange);
criterion_main!(benches);
