//! Prints the calls a `call_sequence` input decodes to, one a line, to read a finding:
//! `RUSTC_BOOTSTRAP=1 cargo run --example show_calls -- artifacts/call_sequence/crash-...`

fn main() -> std::io::Result<()> {
    let path = std::env::args().nth(1).expect("usage: show_calls INPUT");
    for op in raildrive_fuzz::ops::decode(&std::fs::read(path)?) {
        println!("{op:?}");
    }
    Ok(())
}
