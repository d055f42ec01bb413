//! RailVehicle through the C ABI: the exported `fmi2*` functions called as a minimal
//! co-simulation master would (60,000 × `fmi2DoStep` of 1 ms + `fmi2GetReal` of every Real
//! output), on the perfect track, over the dip of `validation/tracks/dip_left.csv`, and over
//! tracks with more and more drops, for the cost growth with the number of events.
//! `cargo bench -p railvehicle --bench fmi`; targets and figures in BENCHMARKS.md.

#[path = "../tests/support/direct.rs"]
mod direct;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use direct::{free, instance, integer, real_outputs, run, track};
use std::hint::black_box;
use std::path::PathBuf;

const WHEELS: [&str; 4] = ["A2", "A3", "B2", "B3"];

/// A track file under the left rail with `n` drops of 40 mm, 0.27 m long, every 0.7 m from
/// s = 2.3 m on (the vehicle of the paper's drives covers about 7 m in 60 s).
fn drops(n: usize) -> String {
    let mut csv = String::from("s,z2,z3\n0,0,0\n");
    for k in 0..n {
        let s = 2.3 + 0.7 * k as f64;
        for (ds, z) in [(0.0, 0.0), (0.03, -0.04), (0.30, -0.04), (0.33, 0.0)] {
            csv += &format!("{},{z},0\n", s + ds);
        }
    }
    csv += "100,0,0\n";
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("drops_{n}.csv"));
    std::fs::write(&path, csv).expect("write the track file");
    path.to_string_lossy().into_owned()
}

/// Events of a run: every slip and lift-off the counters show at its end.
fn events(c: direct::Component) -> i32 {
    WHEELS
        .iter()
        .map(|j| integer(c, &format!("{j}.slips")) + integer(c, &format!("{j}.lift_offs")))
        .sum()
}

fn master(c: &mut Criterion) {
    let vrs = real_outputs();
    let mut out = vec![0.0; vrs.len()];
    let mut g = c.benchmark_group("vehicle_c_abi");
    g.sample_size(10);
    for (name, path) in [
        ("perfect", String::new()),
        ("dip_left", track("dip_left.csv")),
    ] {
        g.bench_function(format!("{name}_60s_1ms_dostep_getreal"), |b| {
            b.iter(|| {
                let c = instance(60.0, &path, &[]);
                let s = run(c, 60.0, 1e-3, &vrs, &mut out);
                free(c);
                black_box(s)
            })
        });
    }
    g.finish();
}

fn growth(c: &mut Criterion) {
    let vrs = real_outputs();
    let mut out = vec![0.0; vrs.len()];
    let mut g = c.benchmark_group("vehicle_events");
    g.sample_size(10);
    for n in [0, 2, 4, 8] {
        let path = if n == 0 { String::new() } else { drops(n) };
        let inst = instance(60.0, &path, &[]);
        run(inst, 60.0, 1e-3, &vrs, &mut out);
        let count = events(inst);
        free(inst);
        println!("vehicle_events/{n} drops: {count} slips and lift-offs in 60 s");
        g.bench_with_input(BenchmarkId::new("drops_60s_1ms", n), &path, |b, path| {
            b.iter(|| {
                let c = instance(60.0, path, &[]);
                let s = run(c, 60.0, 1e-3, &vrs, &mut out);
                free(c);
                black_box(s)
            })
        });
    }
    g.finish();
}

criterion_group!(benches, master, growth);
criterion_main!(benches);
