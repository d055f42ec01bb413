//! Replays a `deserialize_state` input outside libFuzzer, without sanitizers, and prints what
//! the FMU did with it and how long its step took, to read a finding (a timeout, say):
//! `RUSTFLAGS="--cfg fuzzing" RUSTC_BOOTSTRAP=1 cargo run --release --example replay_state --
//! artifacts/deserialize_state/...` (`cfg(fuzzing)`: the fuzz build's step limit, which the
//! states it found hold)

use raildrive_core::boundary::Model;
use raildrive_core::glue::exports::*;
use raildrive_core::glue::types::*;
use raildrive_fuzz::{
    Drive, Vehicle, framed, header_prefix, instantiate, last_successful_time, take_messages,
};
use std::ptr::null_mut;
use std::time::Instant;

fn main() -> std::io::Result<()> {
    let path = std::env::args().nth(1).expect("usage: replay_state INPUT");
    let data = std::fs::read(path)?;
    let Some((&form, rest)) = data.split_first() else {
        println!("empty input: nothing to replay");
        return Ok(());
    };
    // The target's bit 2: RailVehicle.
    if form & 4 == 4 {
        replay::<Vehicle>(form, rest);
    } else {
        replay::<Drive>(form, rest);
    }
    Ok(())
}

/// Replays the input of first byte `form` through FMI 2.0 on an instance of `M`.
fn replay<M: Model>(form: u8, rest: &[u8]) {
    // The same framing as the target's: odd first byte, the rest gets a valid header.
    let blob = if form & 1 == 1 {
        framed(&header_prefix::<M>(), rest)
    } else {
        rest.to_vec()
    };
    let c = instantiate::<M>("replay", true);
    let mut state: fmi2FMUstate = null_mut();
    // SAFETY: `blob` is readable for its length; `state` is an output slot holding NULL; the
    // instance is live throughout.
    unsafe {
        let status = fmi2DeSerializeFMUstate::<M>(c, blob.as_ptr().cast(), blob.len(), &mut state);
        println!("fmi2DeSerializeFMUstate: {status}");
        if status == fmi2OK {
            println!("fmi2SetFMUstate: {}", fmi2SetFMUstate::<M>(c, state));
            if let Some(t) = last_successful_time::<M>(c) {
                let clock = Instant::now();
                let status = fmi2DoStep::<M>(c, t, 1e-3, fmi2True);
                println!("fmi2DoStep from t = {t}: {status} in {:?}", clock.elapsed());
            }
            fmi2FreeFMUstate::<M>(c, &mut state);
        }
        let messages = take_messages();
        println!("{} messages; the last ten:", messages.len());
        for m in messages.iter().rev().take(10).rev() {
            println!("  {m:?}");
        }
        fmi2FreeInstance::<M>(c);
    }
}
