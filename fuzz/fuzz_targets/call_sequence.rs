//! Random sequences of FMI calls with random arguments. The first byte chooses the version:
//! below 0x80 the whole input is FMI 2.0 calls (`raildrive_fuzz::ops`), from 0x80 on the rest
//! is FMI 3.0 calls (`raildrive_fuzz::ops3`); each module gives its input format and the
//! checks every call must pass.
#![no_main]

use libfuzzer_sys::fuzz_target;
use raildrive_fuzz::{Drive, ops, ops3};

fuzz_target!(|data: &[u8]| {
    raildrive_fuzz::take_messages();
    match data.split_first() {
        Some((&version, rest)) if version >= 0x80 => {
            let mut session = ops3::Session3::<Drive>::default();
            for op in ops3::decode(rest) {
                session.run(&op);
            }
        }
        _ => {
            let mut session = ops::Session::<Drive>::default();
            for op in ops::decode(data) {
                session.run(&op);
            }
        }
    }
});
