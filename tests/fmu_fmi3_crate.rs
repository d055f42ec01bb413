//! The packaged FMI 3.0 FMU through the `fmi` crate's FMI 3.0 importer (rust-fmi 0.8): import
//! and its description, co-simulation with and without early return, Event Mode, Enumerations
//! as Int64, refusals.
//!
//! What the crate lacks: its schema refuses the `unit` and `nominal` attributes of `Float64`
//! variables (valid FMI 3.0), so it cannot import the archive as packaged; the tests give it a
//! copy whose description has the `unit`, `displayUnit` and `nominal` attributes removed (same
//! binary, same instantiation token). It has no intermediate-update callback (it passes none to
//! fmi3InstantiateCoSimulation), so that part is tested through the C API
//! (`tests/fmi3_c_api.rs`) and fmpy only.

mod packaged;

use fmi::EventFlags;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use fmi::traits::FmiImport;
use packaged::{fmu3, vr};

/// The packaged archive with the units (and the states' nominals, which the crate's schema
/// refuses too) removed from its description.
fn without_units() -> Vec<u8> {
    use std::io::{Read, Write};
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu3()).unwrap()).unwrap();
    let mut out = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).unwrap();
        let name = entry.name().unwrap().into_owned();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).unwrap();
        if name == "modelDescription.xml" {
            let xml = String::from_utf8(bytes).unwrap();
            let mut kept = String::new();
            for line in xml.lines() {
                let mut l = line.to_owned();
                if l.trim_start().starts_with("<Float64 ") {
                    for attr in [" unit=\"", " displayUnit=\"", " nominal=\""] {
                        if let Some(at) = l.find(attr) {
                            let end = at + attr.len() + l[at + attr.len()..].find('"').unwrap() + 1;
                            l.replace_range(at..end, "");
                        }
                    }
                }
                kept.push_str(&l);
                kept.push('\n');
            }
            bytes = kept.into_bytes();
        }
        let options = zip::write::SimpleFileOptions::default().unix_permissions(0o755);
        out.start_file(name, options).unwrap();
        out.write_all(&bytes).unwrap();
    }
    out.finish().unwrap().into_inner()
}

fn import() -> Fmi3Import {
    fmi::import::new::<_, Fmi3Import>(std::io::Cursor::new(without_units()))
        .expect("import the FMI 3.0 FMU (units removed)")
}

#[test]
fn the_crate_refuses_units_of_float64_variables() {
    let Err(e) = fmi::import::from_path::<Fmi3Import>(fmu3()) else {
        panic!("the fmi crate now reads units of Float64: import the archive as packaged")
    };
    assert!(format!("{e:?}").contains("unit"), "{e:?}");
}

fn started(import: &Fmi3Import, name: &str, event_mode: bool, early: bool) -> InstanceCS {
    let mut cs = import
        .instantiate_cs(name, false, true, event_mode, early, &[])
        .expect("instantiate");
    Common::enter_initialization_mode(&mut cs, None, 0.0, Some(60.0)).unwrap();
    cs.set_int64(&[vr("mechanism")], &[1]).unwrap();
    Common::exit_initialization_mode(&mut cs).unwrap();
    if event_mode {
        cs.update_discrete_states(&mut EventFlags::default())
            .unwrap();
        cs.enter_step_mode().unwrap();
    }
    cs
}

/// 1 s steps to 60 s, going on from early returns (in Event Mode with `event_mode`). Returns
/// the early-return times and M12, slips_2 at the end.
fn run(cs: &mut InstanceCS, event_mode: bool) -> (Vec<f64>, f64, i32) {
    let (mut times, mut t) = (vec![], 0.0);
    for k in 1..=60 {
        loop {
            let (mut handling, mut terminate, mut early, mut last) = (false, false, false, 0.0);
            cs.do_step(
                t,
                k as f64 - t,
                true,
                &mut handling,
                &mut terminate,
                &mut early,
                &mut last,
            )
            .unwrap();
            assert!(!terminate);
            t = last;
            if !early {
                assert_eq!(t, k as f64);
                break;
            }
            times.push(t);
            assert_eq!(handling, event_mode);
            if event_mode {
                cs.enter_event_mode().unwrap();
                cs.update_discrete_states(&mut EventFlags::default())
                    .unwrap();
                cs.enter_step_mode().unwrap();
            }
        }
    }
    let (mut m12, mut slips) = ([0.0], [0]);
    cs.get_float64(&[vr("M12")], &mut m12).unwrap();
    cs.get_int32(&[vr("slips_2")], &mut slips).unwrap();
    (times, m12[0], slips[0])
}

#[test]
fn the_description_is_read_and_matches_the_binary() {
    let import = import();
    let md = import.model_description();
    assert_eq!(md.fmi_version, "3.0");
    assert_eq!(md.model_name, "RailDrive");
    assert_eq!(
        md.instantiation_token,
        raildrive::fmi3::instantiation_token()
    );
    let cs = import
        .instantiate_cs("version", false, false, false, false, &[])
        .unwrap();
    assert_eq!(Common::get_version(&cs), "3.0");
}

#[test]
fn early_return_and_event_mode_give_the_uninterrupted_results() {
    let import = import();
    let (none, m12, slips) = run(&mut started(&import, "plain", false, false), false);
    assert!(none.is_empty() && slips == 3);
    for event_mode in [false, true] {
        let mut cs = started(&import, "early", event_mode, true);
        let (times, m12_early, slips_early) = run(&mut cs, event_mode);
        assert!(times.len() >= 7, "{times:?}");
        assert!(
            times.iter().any(|t| (25.34..25.35).contains(t)),
            "the first slip: {times:?}"
        );
        assert_eq!((m12_early.to_bits(), slips_early), (m12.to_bits(), slips));
    }
}

#[test]
fn refusals_reach_the_importer_as_errors() {
    let import = import();
    let mut cs = started(&import, "refusals", false, false);
    assert!(cs.set_float64(&[vr("P2")], &[f64::NAN]).is_err());
    assert!(
        cs.set_int64(&[vr("mechanism")], &[2]).is_err(),
        "a parameter after initialization"
    );
    assert!(
        cs.enter_event_mode().is_err(),
        "no Event Mode without eventModeUsed"
    );
    let mut x = [0];
    assert!(
        cs.get_int32(&[vr("mechanism")], &mut x).is_err(),
        "an Enumeration is Int64"
    );
    let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
    assert!(
        cs.do_step(0.5, 1.0, true, &mut a, &mut b, &mut c, &mut d)
            .is_err()
    );
    assert!(
        cs.do_step(0.0, 1.0, true, &mut a, &mut b, &mut c, &mut d)
            .is_ok(),
        "nothing changed"
    );
}
