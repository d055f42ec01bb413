//! Generates `modelDescription.xml` from the variable table into OUT_DIR, embeds its GUID in
//! the binary (`RAILDRIVE_GUID`), and hides every dynamic symbol of the FMU binary but the
//! `fmi2*` functions (linker version script).

#[path = "src/description.rs"]
#[allow(dead_code)] // build.rs uses only the model description, not the README table
mod description;
#[path = "src/fnv.rs"]
mod fnv;
#[path = "src/variables.rs"]
#[allow(dead_code)]
mod variables;

use std::path::PathBuf;

fn main() {
    for f in [
        "src/description.rs",
        "src/fnv.rs",
        "src/variables.rs",
        "src/fmi/exports.map",
    ] {
        println!("cargo:rerun-if-changed={f}");
    }
    let generated = description::generate();
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    std::fs::write(out.join("modelDescription.xml"), &generated.xml)
        .expect("write modelDescription.xml to OUT_DIR");
    println!("cargo:rustc-env=RAILDRIVE_GUID={}", generated.guid);

    let manifest = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets it"));
    let script = manifest.join("src/fmi/exports.map");
    println!(
        "cargo:rustc-cdylib-link-arg=-Wl,--version-script={}",
        script.display()
    );
}
