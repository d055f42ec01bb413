// The build-script half of an FMU crate, shared by every FMU crate's build.rs through
// `include!` (this file is no module of the core): it links the crate's cdylib with the
// linker version script `exports.map` beside this file, which exports the `fmi2*` and
// `fmi3*` functions and hides every other dynamic symbol. `map` is the script's path
// relative to the including crate's manifest directory.

/// Passes the version script at `map` (relative to the crate's manifest directory) to the
/// linker of the crate's cdylib, and reruns the build script when it changes.
fn link_with_version_script(map: &str) {
    let manifest = std::path::PathBuf::from(
        std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"),
    );
    let script = manifest.join(map);
    assert!(
        script.is_file(),
        "the version script {} is missing",
        script.display()
    );
    println!("cargo:rerun-if-changed={map}");
    println!(
        "cargo:rustc-cdylib-link-arg=-Wl,--version-script={}",
        script.display()
    );
}
