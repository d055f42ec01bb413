//! Prints the calls a `call_sequence` input decodes to, one a line, to read a finding:
//! `RUSTC_BOOTSTRAP=1 cargo run --example show_calls -- artifacts/call_sequence/crash-...`

use raildrive_fuzz::{Input, ops, ops3};

fn main() -> std::io::Result<()> {
    let path = std::env::args().nth(1).expect("usage: show_calls INPUT");
    let data = std::fs::read(path)?;
    let Some(input) = Input::parse(&data) else {
        println!("empty input: no calls");
        return Ok(());
    };
    let version = if input.fmi3 { "FMI 3.0" } else { "FMI 2.0" };
    let fmu = if input.vehicle {
        "RailVehicle"
    } else {
        "RailDrive"
    };
    println!("{version}, {fmu}");
    if input.fmi3 {
        ops3::decode(input.calls)
            .iter()
            .for_each(|op| println!("{op:?}"));
    } else {
        ops::decode(input.calls)
            .iter()
            .for_each(|op| println!("{op:?}"));
    }
    Ok(())
}
