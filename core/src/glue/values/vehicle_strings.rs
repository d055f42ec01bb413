//! String variables through the glue's shared code: the vehicle's parameter `track` set,
//! read back and used at initialization.

use super::super::exports::{get_strings, set_strings};
use super::super::fmu_state::FmuState;
use super::super::phase::Phase;
use crate::boundary::Model as _;
use crate::vehicle::Vehicle;
use crate::vehicle::variables::RAILVEHICLE;

fn vr(name: &str) -> u32 {
    RAILVEHICLE.by_name(name).unwrap().0
}

fn initializing() -> FmuState<Vehicle> {
    FmuState {
        phase: Phase::InitializationMode,
        ..FmuState::default()
    }
}

/// A track file in a fresh directory whose name has a space.
fn track_file(name: &str, content: &str) -> String {
    let dir = std::env::temp_dir().join(format!("railvehicle vars {}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, content).unwrap();
    path.to_str().unwrap().to_owned()
}

#[test]
fn the_track_is_set_read_back_and_read_at_initialization() {
    let mut s = initializing();
    let start = s.get_strings(&[vr("track")]).unwrap();
    assert_eq!(start[0].to_str(), Ok(""), "the perfect track by default");
    let good = track_file("dip.csv", "s,z2,z3\n0,0,0\n10,-0.01,0\n");
    s.set_strings(&[vr("track")], &[good.as_str()]).unwrap();
    assert_eq!(
        s.get_strings(&[vr("track")]).unwrap()[0].to_str(),
        Ok(good.as_str())
    );
    s.exit_initialization_mode().unwrap();
    assert_eq!(s.model.as_ref().unwrap().params().track, good);
    let e = s.set_strings(&[vr("track")], &["other.csv"]).unwrap_err().0;
    assert!(e.contains("track") && e.contains("fixed"), "{e}");
}

#[test]
fn a_bad_track_file_is_refused_at_initialization_naming_file_line_and_reason() {
    let bad = track_file("bad.csv", "s,z2,z3\n0,0,0\nx,0,0\n");
    let mut s = initializing();
    s.set_strings(&[vr("track")], &[bad.as_str()]).unwrap();
    let e = s.exit_initialization_mode().unwrap_err().0;
    assert!(
        e.contains(&bad) && e.contains("line 3") && e.contains("'x' is not a number"),
        "{e}"
    );
    assert_eq!(
        s.phase,
        Phase::InitializationMode,
        "the importer may correct it"
    );
    let e = s.set_reals(&[vr("track")], &[1.0]).unwrap_err().0;
    assert!(e.contains("track") && e.contains("String"), "{e}");
}

/// The C boundary's conversion: a null or non-UTF-8 string names its variable; the
/// pointers a get returns point at the values until the next get.
#[test]
fn c_strings_are_checked_and_kept() {
    let mut s = initializing();
    let track = vr("track");
    // SAFETY: a null pointer (refused) and a NUL-terminated byte string.
    let e = unsafe { set_strings(&mut s, &[track], &[std::ptr::null()]) }
        .unwrap_err()
        .0;
    assert_eq!(e, "value[0] (for track) is a null pointer");
    let latin1 = c"caf\xe9.csv";
    // SAFETY: as above.
    let e = unsafe { set_strings(&mut s, &[track], &[latin1.as_ptr()]) }
        .unwrap_err()
        .0;
    assert!(
        e.starts_with("value[0] (for track) = ") && e.ends_with("is not UTF-8"),
        "{e}"
    );
    let path = c"tracks/dip left.csv";
    // SAFETY: as above.
    unsafe { set_strings(&mut s, &[track], &[path.as_ptr()]) }.unwrap();
    let mut kept = Vec::new();
    let mut out = [std::ptr::null(); 2];
    get_strings(&s, &mut kept, &[track, track], &mut out).unwrap();
    // SAFETY: the pointers point into `kept`, alive here.
    let read = unsafe { std::ffi::CStr::from_ptr(out[1]) };
    assert_eq!(read, path);
    assert_eq!(out[0], kept[0].as_ptr());
}
