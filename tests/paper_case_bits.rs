//! The packaged RailDrive.fmu gives the paper case bit for bit as it did before the
//! architecture change (issue "One core for several models"): both mechanisms, 60 s in 1 ms
//! steps through the C API, every Real, Integer and Boolean output read after every step.
//!
//! `tests/data/paper_case_bits.txt` was recorded with the code before that change: per
//! mechanism, an FNV-1a 64 hash over the bits of every output at every step, and the outputs'
//! bits every 10 s (so that a difference shows where it starts). The variables are found by
//! name in the packaged model description, so the test reads the archive as an importer would.
//! `RAILDRIVE_RECORD_BITS=1` rewrites the file (only ever on purpose, with a reason in the
//! commit).

mod capi;
mod packaged;

use capi::{Fmu, OK, lib};
use std::fmt::Write;

/// (name, type) of every output, in model-description order, read from the packaged archive.
fn outputs() -> Vec<(String, u32, char)> {
    let xml = std::fs::read_to_string(packaged::unpacked().join("modelDescription.xml")).unwrap();
    let mut found = Vec::new();
    for chunk in xml.split("<ScalarVariable").skip(1) {
        let attr = |a: &str| -> String {
            let start = chunk.find(&format!(" {a}=\"")).unwrap() + a.len() + 3;
            chunk[start..start + chunk[start..].find('"').unwrap()].to_string()
        };
        if attr("causality") != "output" {
            continue;
        }
        let body = chunk.trim_start_matches(|c| c != '<');
        let ty = body.chars().nth(1).unwrap(); // R(eal), I(nteger), B(oolean)
        found.push((attr("name"), attr("valueReference").parse().unwrap(), ty));
    }
    found
}

fn fnv(h: u64, x: u64) -> u64 {
    x.to_le_bytes().iter().fold(h, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The record of one mechanism's run, as text.
fn record(mechanism: i32) -> String {
    let outs = outputs();
    let l = lib();
    let mech_vr = packaged::vr("mechanism");
    let fmu = Fmu::new(&format!("bits-m{mechanism}"), false);
    // SAFETY: a live instance, arrays of the lengths given.
    unsafe {
        assert_eq!(l.fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 1, 60.0), OK);
        assert_eq!(l.fmi2EnterInitializationMode(fmu.c), OK);
        assert_eq!(l.fmi2SetInteger(fmu.c, &mech_vr, 1, &mechanism), OK);
        assert_eq!(l.fmi2ExitInitializationMode(fmu.c), OK);
    }
    let mut text = String::new();
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    let mut read = |t: f64, text: &mut String, sample: bool| {
        for (name, vr, ty) in &outs {
            let bits = match ty {
                'R' => {
                    let mut x = 0.0;
                    // SAFETY: one value.
                    assert_eq!(unsafe { l.fmi2GetReal(fmu.c, vr, 1, &mut x) }, OK);
                    x.to_bits()
                }
                'I' => {
                    let mut x = 0;
                    // SAFETY: one value.
                    assert_eq!(unsafe { l.fmi2GetInteger(fmu.c, vr, 1, &mut x) }, OK);
                    x as u64
                }
                _ => {
                    let mut x = 0;
                    // SAFETY: one value.
                    assert_eq!(unsafe { l.fmi2GetBoolean(fmu.c, vr, 1, &mut x) }, OK);
                    x as u64
                }
            };
            hash = fnv(hash, bits);
            if sample {
                let _ = writeln!(text, "mechanism {mechanism} t {t} {name} {bits:016x}");
            }
        }
    };
    read(0.0, &mut text, true);
    let mut t = 0.0;
    for n in 1..=60_000u32 {
        let next = f64::from(n) * 1e-3;
        assert_eq!(fmu.step(t, next - t), OK, "step to {next}: {}", fmu.last());
        t = next;
        read(t, &mut text, n % 10_000 == 0);
    }
    let _ = writeln!(text, "mechanism {mechanism} hash {hash:016x}");
    text
}

#[test]
fn the_paper_case_is_bit_for_bit_what_it_was_before_the_architecture_change() {
    let now = format!("{}{}", record(1), record(2));
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/paper_case_bits.txt"
    );
    if std::env::var_os("RAILDRIVE_RECORD_BITS").is_some() {
        std::fs::write(path, &now).unwrap();
    }
    let recorded = std::fs::read_to_string(path).expect("the recorded bits");
    for (a, b) in recorded.lines().zip(now.lines()) {
        assert_eq!(a, b, "first difference from the recorded paper case");
    }
    assert_eq!(recorded.lines().count(), now.lines().count());
}
