//! Hides every dynamic symbol of the RailDrive FMU binary but the `fmi2*` and `fmi3*`
//! functions (the linker version script core/src/glue/exports.map, through the helper every
//! FMU crate's build script shares). The model description and its GUID are generated from
//! the variable declarations by the crate itself, so the build script needs nothing else.

include!("core/src/glue/version_script.rs");

fn main() {
    link_with_version_script("core/src/glue/exports.map");
}
