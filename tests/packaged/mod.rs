//! The packaged FMU under test. Each test binary packages it once, with
//! `cargo run --release -p fmu-build -- --no-experiment`, so that the tests always load the
//! binary the current sources give (cargo's fingerprints make this cheap when nothing
//! changed), and unpacks it once.
#![allow(dead_code, unused_imports)] // each test binary uses a different part of this module

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

pub use raildrive::fmi::guid;
use raildrive::model::variables::by_name;

/// The packaged FMI 2.0 FMU: built for the tests, apart from the one `fmu-build` writes by
/// default (with the FMI 3.0 one, [`fmu3`]).
pub fn fmu() -> &'static Path {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("RailDrive.fmu");
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let status = Command::new(cargo)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .args(["run", "--release", "--quiet", "-p", "fmu-build", "--"])
            .args(["--fmu", "RailDrive", "--no-experiment", "--output"])
            .arg(&path)
            .arg("--output3")
            .arg(fmu3_path())
            .status()
            .expect("run cargo");
        assert!(status.success(), "packaging the FMU with fmu-build failed");
        path
    })
}

fn fmu3_path() -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fmi3/RailDrive.fmu")
}

/// The packaged FMI 3.0 FMU, written with [`fmu`].
pub fn fmu3() -> PathBuf {
    fmu();
    fmu3_path()
}

/// The FMI 3.0 FMU unpacked, as [`unpacked`].
pub fn unpacked3() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| unpack(&fmu3(), "unpacked3"))
}

/// The FMI 3.0 FMU's shared library, unpacked.
pub fn binary3() -> PathBuf {
    unpacked3().join("binaries/x86_64-linux/RailDrive.so")
}

/// The FMU unpacked into a directory that lives as long as the test process.
pub fn unpacked() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| unpack(fmu(), "unpacked"))
}

/// `archive` unpacked into `<prefix>-<test binary>`: one directory per test binary (they run
/// one after the other), emptied first.
fn unpack(archive: &Path, prefix: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("the test binary's path");
    let name = exe
        .file_stem()
        .expect("a file name")
        .to_string_lossy()
        .into_owned();
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("{prefix}-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    fmi_rs::zip::extract_zip_archive(archive, &dir).expect("unpack the FMU");
    dir
}

/// The FMU's shared library, unpacked.
pub fn binary() -> PathBuf {
    unpacked().join("binaries/linux64/RailDrive.so")
}

/// The value reference of a variable.
pub fn vr(name: &str) -> u32 {
    by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .0
}

/// Value references of several variables.
pub fn vrs(names: &[&str]) -> Vec<u32> {
    names.iter().map(|n| vr(n)).collect()
}
