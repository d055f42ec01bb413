//! FMI 3.0 through the C ABI, beside FMI 2.0: the paper case as 60,000 `fmi3DoStep` +
//! `fmi3GetFloat64` of every Real output at 1 ms steps (target: within 10 % of the same loop
//! through `fmi2DoStep` + `fmi2GetReal`), and early return: the paper case in 1 s steps with
//! and without `earlyReturnAllowed` (the difference, over the events of the run, is what an
//! early return costs; target: no more than an ordinary step end). `cargo bench --bench fmi3`;
//! figures in BENCHMARKS.md.

#[path = "../tests/support/direct.rs"]
mod direct;

use criterion::{Criterion, criterion_group, criterion_main};
use raildrive::fmi3::types::*;
use raildrive::fmi3::*;
use std::ffi::CString;
use std::hint::black_box;
use std::ptr::{null, null_mut};

fn instance3(early_return: bool) -> fmi3Instance {
    let token = CString::new(instantiation_token()).unwrap();
    // SAFETY: valid strings; no callbacks.
    unsafe {
        let c = fmi3InstantiateCoSimulation(
            c"bench".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            false,
            early_return,
            null(),
            0,
            null_mut(),
            None,
            None,
        );
        assert!(!c.is_null());
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, true, 60.0),
            fmi3OK
        );
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        c
    }
}

/// Steps from 0 to 60 s at `h`, going on from early returns; reads every Real output after
/// each step. Returns a checksum and the number of early returns.
fn run3(c: fmi3Instance, h: f64, vrs: &[u32], out: &mut [f64]) -> (f64, usize) {
    let n = (60.0 / h).round() as usize;
    let (mut sum, mut early_returns, mut t) = (0.0, 0, 0.0);
    for k in 1..=n {
        let next = k as f64 * h;
        loop {
            let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
            // SAFETY: a live instance, output slots, arrays of vrs.len() elements.
            unsafe {
                let s = fmi3DoStep(
                    c,
                    t,
                    next - t,
                    true,
                    &mut event,
                    &mut terminate,
                    &mut early,
                    &mut last,
                );
                debug_assert_eq!(s, fmi3OK);
                let s = fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len());
                debug_assert_eq!(s, fmi3OK);
            }
            sum += out[0];
            t = last;
            if !early {
                break;
            }
            early_returns += 1;
        }
    }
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
        b.iter(|| {
            let c = instance3(false);
            let s = run3(c, 1e-3, &vrs, &mut out);
            // SAFETY: a live instance.
            unsafe { fmi3FreeInstance(c) };
            black_box(s)
        })
    });
    for (name, early) in [
        ("fmi3_paper_60s_1s_steps", false),
        ("fmi3_paper_60s_1s_steps_early_return", true),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let c = instance3(early);
                let (s, returns) = run3(c, 1.0, &vrs, &mut out);
                assert_eq!(returns > 0, early);
                // SAFETY: a live instance.
                unsafe { fmi3FreeInstance(c) };
                black_box(s)
            })
        });
    }
    g.finish();
}

criterion_group!(benches, compare);
criterion_main!(benches);
