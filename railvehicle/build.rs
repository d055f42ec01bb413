//! Hides every dynamic symbol of the RailVehicle FMU binary but the `fmi2*` and `fmi3*`
//! functions: the same linker version script and helper as the RailDrive crate's build script.

include!("../core/src/glue/version_script.rs");

fn main() {
    link_with_version_script("../core/src/glue/exports.map");
}
