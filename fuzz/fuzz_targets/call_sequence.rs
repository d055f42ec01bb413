//! Random sequences of FMI calls with random arguments. The first byte chooses
//! ([`raildrive_fuzz::Input`]): bit 7 the version (set: FMI 3.0 calls, `raildrive_fuzz::ops3`;
//! clear: FMI 2.0 calls, `raildrive_fuzz::ops`), bit 6 the FMU (set: RailVehicle; clear:
//! RailDrive); the rest is the calls. Each module gives its input format and the checks every
//! call must pass.
#![no_main]

use libfuzzer_sys::fuzz_target;
use raildrive_fuzz::{Drive, Input, Vehicle, ops, ops3};

fuzz_target!(|data: &[u8]| {
    raildrive_fuzz::take_messages();
    let Some(input) = Input::parse(data) else {
        return;
    };
    match (input.fmi3, input.vehicle) {
        (false, false) => ops::run::<Drive>(input.calls),
        (false, true) => ops::run::<Vehicle>(input.calls),
        (true, false) => ops3::run::<Drive>(input.calls),
        (true, true) => ops3::run::<Vehicle>(input.calls),
    }
});
