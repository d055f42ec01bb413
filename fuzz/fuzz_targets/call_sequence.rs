//! Random sequences of FMI calls with random arguments (see `raildrive_fuzz::ops` for the
//! input format and the checks every call must pass).
#![no_main]

use libfuzzer_sys::fuzz_target;
use raildrive_fuzz::ops::{Session, decode};

fuzz_target!(|data: &[u8]| {
    raildrive_fuzz::take_messages();
    let mut session = Session::default();
    for op in decode(data) {
        session.run(&op);
    }
});
