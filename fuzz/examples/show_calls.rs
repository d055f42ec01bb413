//! Prints the calls a `call_sequence` input decodes to, one a line, to read a finding:
//! `RUSTC_BOOTSTRAP=1 cargo run --example show_calls -- artifacts/call_sequence/crash-...`

use raildrive_fuzz::{ops, ops3};

fn main() -> std::io::Result<()> {
    let path = std::env::args().nth(1).expect("usage: show_calls INPUT");
    let input = std::fs::read(path)?;
    match input.split_first() {
        Some((&version, rest)) if version >= 0x80 => {
            println!("FMI 3.0");
            ops3::decode(rest).iter().for_each(|op| println!("{op:?}"));
        }
        _ => ops::decode(&input).iter().for_each(|op| println!("{op:?}")),
    }
    Ok(())
}
