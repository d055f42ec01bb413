//! Hides every dynamic symbol of the FMU binary but the `fmi2*` functions (linker version
//! script). (The model description and its GUID are generated from the variable declarations
//! by the crate itself, so the build script needs nothing else.)

use std::path::PathBuf;

fn main() {
    println!("cargo:rerun-if-changed=core/src/glue/exports.map");
    let manifest = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets it"));
    let script = manifest.join("core/src/glue/exports.map");
    println!(
        "cargo:rustc-cdylib-link-arg=-Wl,--version-script={}",
        script.display()
    );
}
