//! RailVehicle's own rows of the bad-input rules (docs/vehicle.md section 7, the contract's
//! "Bad input"), through the packaged binary's C API: frame and track parameters out of
//! range, refused where they are set or at fmi2ExitInitializationMode with a message naming
//! the variable and its value; track files that cannot be used, refused at
//! fmi2ExitInitializationMode naming file, line and reason, after which fmi2Reset and a good
//! initialization work; and a track path with spaces, accepted. (The rules RailVehicle shares
//! with RailDrive, through the same glue, are the table of the root crate's
//! tests/fmi_bad_input.rs.)

use crate::common::*;
use fmu_interface::Num;

/// A Real parameter value the contract refuses.
const BAD_PARAMETERS: &[(&str, f64)] = &[
    ("kv", 0.0),
    ("kv", -1e8),
    ("M", 0.0),
    ("M", -168000.0),
    ("Iy", 0.0),
    ("Iy", -1.0),
    ("Ix", 0.0),
    ("Ix", -1.0),
    ("a", 0.0),
    ("a", -2.0),
    ("b", 0.0),
    ("b", -0.75),
    ("dv", -1.0),
    ("dv", -1e-9),
    ("h", -1.0),
    ("h", -1e-9),
    ("cx", 2.0),
    ("cx", -2.0),
    ("cx", 2.5),
    ("cy", 0.75),
    ("cy", -0.75),
    ("cy", -1.0),
    ("kv", f64::NAN),
    ("h", f64::INFINITY),
    // Positive, but with M and Ix the mass matrix has no finite inverse (found by fuzzing
    // RailVehicle's FMU states: the frame's construction panicked).
    ("Iy", 2.5e-312),
];

#[test]
fn bad_parameters_are_refused_naming_the_variable_and_value() {
    for (k, &(name, value)) in BAD_PARAMETERS.iter().enumerate() {
        let f = Fmu::initializing(&format!("parameter {k}"), 1.0);
        let named = format!("{name} = {}", Num(value));
        let status = f.set_real(name, value);
        let (function, message) = if status == ERROR {
            ("fmi2SetReal", f.last())
        } else {
            assert_eq!(status, OK, "{name} = {value}: {}", f.last());
            let exit = f.exit_initialization();
            assert_eq!(exit, ERROR, "{name} = {value} accepted at initialization");
            ("fmi2ExitInitializationMode", f.last())
        };
        assert!(
            message.starts_with(function) && message.contains(&named),
            "{name} = {value}: the message {message:?} does not start with {function} and name \
             {named:?}"
        );
    }
}

#[test]
fn an_unknown_mechanism_is_refused() {
    for (k, value) in [0, 3, -1].into_iter().enumerate() {
        let f = Fmu::initializing(&format!("mechanism {k}"), 1.0);
        let status = f.set_integer("mechanism", value);
        let message = f.last();
        assert!(
            status == ERROR
                && message.starts_with("fmi2SetInteger")
                && message.contains("mechanism"),
            "mechanism = {value}: status {status}, message {message:?}"
        );
        // Nothing changed: the instance initializes with the start value.
        assert_eq!(f.exit_initialization(), OK, "{}", f.last());
    }
}

/// The directory the track files of the tests are written to.
fn track_dir() -> std::path::PathBuf {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("track files");
    std::fs::create_dir_all(&dir).expect("a directory for track files");
    dir
}

#[test]
fn unusable_track_files_are_refused_at_initialization_naming_file_line_and_reason() {
    let rows: &[(&str, Option<&str>, &str)] = &[
        (
            "missing.csv",
            None,
            "no line: cannot be read (No such file or directory)",
        ),
        (
            "empty.csv",
            Some(""),
            "line 1: the file is empty (expected the header s,z2,z3)",
        ),
        (
            "unsorted.csv",
            Some("s,z2,z3\n0,0,0\n2,0,0\n1.5,0,0\n"),
            "line 4: s = 1.5 does not increase (s = 2 on line 3): s must increase",
        ),
        (
            "number.csv",
            Some("s,z2,z3\n0,0,0\n1,x1,0\n"),
            "line 3: z2 = 'x1' is not a number",
        ),
        (
            "finite.csv",
            Some("s,z2,z3\n0,0,0\n1,0,inf\n"),
            "line 3: z3 = 'inf' is not finite",
        ),
    ];
    let dir = track_dir();
    for (file, content, reason) in rows {
        let path = dir.join(file);
        match content {
            Some(text) => std::fs::write(&path, text).expect("write the track file"),
            None => {
                let _ = std::fs::remove_file(&path);
            }
        }
        let path = path.to_str().expect("a UTF-8 path");
        let f = Fmu::initializing(&format!("track {file}"), 1.0);
        assert_eq!(f.set_string("track", path), OK, "{}", f.last());
        assert_eq!(f.exit_initialization(), ERROR, "{file} accepted");
        let wanted = format!("track file '{path}', {reason}");
        let message = f.last();
        assert!(
            message.starts_with("fmi2ExitInitializationMode") && message.contains(&wanted),
            "{file}: the message {message:?} does not name {wanted:?}"
        );
        // What the standard allows after an error works: reset, then a good initialization.
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(lib().fmi2Reset(f.c), OK, "{}", f.last());
            assert_eq!(lib().fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 1, 1.0), OK);
            assert_eq!(lib().fmi2EnterInitializationMode(f.c), OK);
        }
        assert_eq!(f.exit_initialization(), OK, "{}", f.last());
        assert_eq!(f.step(0.0, 0.1), OK, "{}", f.last());
    }
}

/// The outputs of a 1.5 s run over the dip of validation/tracks/dip_left.csv from the track
/// file at `path`, in 10 ms steps.
fn dip_run(name: &str, path: &str) -> Vec<u64> {
    let f = Fmu::initializing(name, 1.5);
    assert_eq!(f.set_string("track", path), OK, "{}", f.last());
    assert_eq!(f.set_real("motor.a", 40000.0), OK);
    assert_eq!(f.exit_initialization(), OK, "{}", f.last());
    let vrs: Vec<u32> = ["A2.P", "A3.P", "B2.P", "B3.P", "A.M12", "B.M13", "x"]
        .iter()
        .map(|n| vr(n))
        .collect();
    let mut bits = Vec::new();
    for n in 0..150 {
        assert_eq!(f.step(n as f64 * 0.01, 0.01), OK, "{}", f.last());
        bits.extend(f.get_reals(&vrs).iter().map(|x| x.to_bits()));
    }
    bits
}

#[test]
fn a_track_path_with_spaces_is_accepted() {
    let original = root().join("validation/tracks/dip_left.csv");
    let dir = track_dir().join("dir with space");
    std::fs::create_dir_all(&dir).expect("a directory with a space");
    let spaced = dir.join("dip left.csv");
    std::fs::copy(&original, &spaced).expect("copy the track file");
    let a = dip_run("spaced path", spaced.to_str().expect("UTF-8"));
    let b = dip_run("original path", original.to_str().expect("UTF-8"));
    assert!(
        a == b,
        "the run differs with the track file under a path with spaces"
    );
}
