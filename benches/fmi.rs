//! Benchmarks through the C ABI: the exported `fmi2*` functions called as a minimal
//! co-simulation master would, FMU state get/set/serialize, and how the cost grows with
//! simulated time, slip events and the communication step; and a minimal model-exchange
//! master (forward Euler with event-indicator checks) over the paper case, with the cost of
//! one evaluation. `cargo bench --bench fmi`; targets and figures in BENCHMARKS.md.

#[path = "../tests/support/direct.rs"]
mod direct;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use direct::{free, instance, real_outputs, step_and_read};
use raildrive::fmi::types::*;
use raildrive::fmi::*;
use std::hint::black_box;
use std::ptr::null_mut;

/// Steps `c` from 0 to `stop` in steps of `h`, reading every Real output after each step.
fn run(c: fmi2Component, stop: f64, h: f64, vrs: &[fmi2ValueReference], out: &mut [f64]) -> f64 {
    let n = (stop / h).round() as usize;
    let mut sum = 0.0;
    for k in 0..n {
        let t = k as f64 * h;
        let step = if k + 1 == n { stop - t } else { h };
        step_and_read(c, t, step, vrs, out);
        sum += out[0];
    }
    sum
}

fn master(c: &mut Criterion) {
    let vrs = real_outputs();
    let mut out = vec![0.0; vrs.len()];
    let mut g = c.benchmark_group("c_abi");
    g.sample_size(20);
    g.bench_function("paper_60s_1ms_dostep_getreal", |b| {
        b.iter(|| {
            let c = instance(60.0, &[]);
            let s = run(c, 60.0, 1e-3, &vrs, &mut out);
            free(c);
            black_box(s)
        })
    });
    g.finish();
}

fn states(c: &mut Criterion) {
    let vrs = real_outputs();
    let mut out = vec![0.0; vrs.len()];
    let inst = instance(60.0, &[]);
    run(inst, 30.0, 1e-3, &vrs, &mut out);
    let mut g = c.benchmark_group("fmu_state");
    let mut state: fmi2FMUstate = null_mut();
    // SAFETY (all below): a live instance and state, buffers of the sizes the FMU reports.
    unsafe {
        assert_eq!(fmi2GetFMUstate(inst, &mut state), fmi2OK);
        g.bench_function("get", |b| {
            b.iter(|| assert_eq!(fmi2GetFMUstate(inst, &mut state), fmi2OK))
        });
        g.bench_function("set", |b| {
            b.iter(|| assert_eq!(fmi2SetFMUstate(inst, state), fmi2OK))
        });
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(inst, state, &mut size), fmi2OK);
        let mut bytes = vec![0u8; size];
        // Filled here too, so that "deserialize" has a blob when run on its own (a filter).
        assert_eq!(
            fmi2SerializeFMUstate(inst, state, bytes.as_mut_ptr().cast(), size),
            fmi2OK
        );
        g.bench_function("serialize", |b| {
            b.iter(|| {
                assert_eq!(
                    fmi2SerializeFMUstate(inst, state, bytes.as_mut_ptr().cast(), size),
                    fmi2OK
                )
            })
        });
        g.bench_function("deserialize", |b| {
            b.iter(|| {
                let mut s2: fmi2FMUstate = null_mut();
                assert_eq!(
                    fmi2DeSerializeFMUstate(inst, bytes.as_ptr().cast(), size, &mut s2),
                    fmi2OK
                );
                assert_eq!(fmi2FreeFMUstate(inst, &mut s2), fmi2OK);
            })
        });
        assert_eq!(fmi2FreeFMUstate(inst, &mut state), fmi2OK);
    }
    g.finish();
    free(inst);
}

fn growth(c: &mut Criterion) {
    let vrs = real_outputs();
    let mut out = vec![0.0; vrs.len()];
    let mut g = c.benchmark_group("growth");
    g.sample_size(10);
    for stop in [10.0, 100.0, 1000.0] {
        g.bench_with_input(
            BenchmarkId::new("simulated_time_s", stop),
            &stop,
            |b, &stop| {
                b.iter(|| {
                    let c = instance(stop, &[]);
                    let s = run(c, stop, 0.01, &vrs, &mut out);
                    free(c);
                    black_box(s)
                })
            },
        );
    }
    // r3 - r2 from 1 to 16 mm: the wind-up rate, hence the slip rate, grows with it.
    for dr_mm in [1.0, 2.0, 4.0, 8.0, 16.0] {
        let params = [("r2", 0.5 - dr_mm * 5e-4), ("r3", 0.5 + dr_mm * 5e-4)];
        g.bench_with_input(
            BenchmarkId::new("radius_difference_mm", dr_mm),
            &params,
            |b, params| {
                b.iter(|| {
                    let c = instance(60.0, params);
                    let s = run(c, 60.0, 0.01, &vrs, &mut out);
                    free(c);
                    black_box(s)
                })
            },
        );
    }
    for h in [1e-4, 1e-3, 1e-2, 1e-1, 1.0] {
        g.bench_with_input(BenchmarkId::new("communication_step_s", h), &h, |b, &h| {
            b.iter(|| {
                let c = instance(60.0, &[]);
                let s = run(c, 60.0, h, &vrs, &mut out);
                free(c);
                black_box(s)
            })
        });
    }
    g.finish();
}

/// Model exchange: one evaluation (fmi2SetTime + fmi2SetContinuousStates +
/// fmi2GetDerivatives + fmi2GetEventIndicators) at the wound-up state of 20 s, and the paper
/// case's 60 s by forward Euler at 1 ms (60,000 evaluations, the events at the indicators'
/// sign changes).
fn model_exchange(c: &mut Criterion) {
    let mut g = c.benchmark_group("model_exchange");
    g.sample_size(20);
    let inst = direct::me_instance(&[]);
    let mut at = direct::Euler::new(direct::Calls(inst), 0.0);
    at.run_to(20.0, 1e-3);
    g.bench_function("evaluation", |b| {
        b.iter(|| {
            at.evaluate();
            black_box(at.dx[1] + at.z[0])
        })
    });
    free(inst);
    g.bench_function("paper_60s_euler_1ms", |b| {
        b.iter(|| {
            let inst = direct::me_instance(&[]);
            let mut m = direct::Euler::new(direct::Calls(inst), 0.0);
            m.run_to(60.0, 1e-3);
            free(inst);
            black_box(m.events)
        })
    });
    g.finish();
}

criterion_group!(benches, master, states, growth, model_exchange);
criterion_main!(benches);
