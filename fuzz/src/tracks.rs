//! The track files the call-sequence target gives RailVehicle's String parameter `track`
//! (a file read at fmi2ExitInitializationMode / fmi3ExitInitializationMode): a few prepared
//! ones, written once per process to a temporary folder whose name has spaces, that an op
//! picks by index ([`track_file`]), rather than file contents fuzzed onto the disk at every
//! run. The folder is the same for every process (the seeds' FMU states hold the paths), and
//! a file is written only if it does not hold its content yet, so that fuzzing processes in
//! parallel do not see one another's half-written files. The parser itself is tested on its
//! own (core/src/vehicle/track.rs); what the fuzzer varies is when and where a path is set,
//! restored and refused.

use std::ffi::CString;
use std::path::PathBuf;
use std::sync::LazyLock;

/// One prepared value of `track`.
pub struct TrackFile {
    pub name: &'static str,
    /// The value set: an absolute path, or empty (the perfect track).
    pub path: CString,
    /// Whether initialization accepts it.
    pub valid: bool,
}

/// (name, content or `None` for no file, whether initialization accepts it).
const FILES: [(&str, Option<&str>, bool); 8] = [
    ("perfect", None, true),
    (
        "drop_left",
        Some(include_str!("../../validation/tracks/drop_left.csv")),
        true,
    ),
    ("empty", Some(""), false),
    ("header_only", Some("s,z2,z3\n"), false),
    ("unsorted", Some("s,z2,z3\n0,0,0\n5,0,0\n3,0,0\n"), false),
    ("non_numeric", Some("s,z2,z3\n0,0,0\nx,0,0\n"), false),
    ("non_finite", Some("s,z2,z3\n0,0,0\n1,inf,0\n"), false),
    ("missing", None, false),
];

static PREPARED: LazyLock<Vec<TrackFile>> = LazyLock::new(|| {
    let dir = std::env::temp_dir().join("raildrive fuzz tracks");
    std::fs::create_dir_all(&dir).expect("a temporary folder for the track files");
    FILES
        .iter()
        .map(|&(name, content, valid)| {
            let path: PathBuf = dir.join(format!("{name}.csv"));
            let value = match (content, valid) {
                (Some(text), _) => {
                    if std::fs::read(&path).ok().as_deref() != Some(text.as_bytes()) {
                        std::fs::write(&path, text).expect("a track file written");
                    }
                    path.to_str().expect("a UTF-8 path").to_owned()
                }
                // The perfect track is the empty path; a missing file one never written.
                (None, true) => String::new(),
                (None, false) => {
                    let _ = std::fs::remove_file(&path);
                    path.to_str().expect("a UTF-8 path").to_owned()
                }
            };
            TrackFile {
                name,
                path: CString::new(value).expect("no NUL in a path"),
                valid,
            }
        })
        .collect()
});

/// The prepared track file `index` picks (modulo their number); 0 is the perfect track, the
/// default value.
pub fn track_file(index: u8) -> &'static TrackFile {
    &PREPARED[index as usize % FILES.len()]
}

/// The index of the prepared file `name` (for the seeds).
pub fn track_index(name: &str) -> u8 {
    FILES
        .iter()
        .position(|f| f.0 == name)
        .expect("a prepared track file") as u8
}
