//! The packaged FMU through the `fmi` crate's importer (rust-fmi): import, instantiate,
//! parameters and inputs, stepping, FMU states (get, set, serialize into another instance),
//! discards, and the refusals an importer meets.

mod packaged;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS, ModelExchange};
use fmi::fmi2::{Fmi2Error, Fmi2Res};
use fmi::traits::{FmiImport, FmiStatus};
use packaged::{fmu, vr, vrs};

fn import() -> Fmi2Import {
    fmi::import::from_path::<Fmi2Import>(fmu()).expect("import the FMU")
}

fn initialized(import: &Fmi2Import, name: &str, stop: f64) -> InstanceCS {
    let mut cs = import
        .instantiate_cs(name, false, true)
        .expect("instantiate");
    cs.setup_experiment(Some(1e-6), 0.0, Some(stop)).unwrap();
    cs.enter_initialization_mode().unwrap();
    cs.exit_initialization_mode().unwrap();
    cs
}

fn real(cs: &mut InstanceCS, name: &str) -> f64 {
    let mut v = [0.0];
    cs.get_real(&[vr(name)], &mut v).unwrap();
    v[0]
}

fn steps(cs: &mut InstanceCS, t0: f64, n: usize, h: f64) -> f64 {
    let mut t = t0;
    for k in 1..=n {
        let next = t0 + k as f64 * h;
        cs.do_step(t, next - t, true).unwrap();
        t = next;
    }
    t
}

#[test]
fn the_model_description_is_read_and_matches_the_binary() {
    let import = import();
    let md = import.model_description();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.model_name, "RailDrive");
    assert_eq!(md.guid, raildrive::fmi::guid());
    let cs = import.instantiate_cs("version", false, false).unwrap();
    assert_eq!(cs.get_version(), "2.0");
    assert_eq!(cs.get_types_platform(), "default");
}

#[test]
fn model_exchange_runs_through_the_importer() {
    let import = import();
    let mut me = import.instantiate_me("me", false, true).unwrap();
    me.setup_experiment(None, 0.0, None).unwrap();
    me.enter_initialization_mode().unwrap();
    me.exit_initialization_mode().unwrap();
    let mut flags = fmi::EventFlags::default();
    me.new_discrete_states(&mut flags).unwrap();
    assert!(!flags.discrete_states_need_update && !flags.terminate_simulation);
    me.enter_continuous_time_mode().unwrap();
    let (mut x, mut dx) = ([0.0; 14], [0.0; 14]);
    me.set_time(0.5).unwrap();
    x[1] = 0.25; // w1
    me.set_continuous_states(&x).unwrap();
    me.get_derivatives(&mut dx).unwrap();
    assert_eq!(dx[0], 0.25, "der(phi1) = w1");
    let mut back = [0.0; 14];
    me.get_continuous_states(&mut back).unwrap();
    assert_eq!(back, x);
    let mut z = [0.0; 8];
    me.get_event_indicators(&mut z).unwrap();
    assert!(z.iter().all(|v| v.is_finite()));
}

#[test]
fn parameters_inputs_and_steps() {
    let import = import();
    let mut cs = import.instantiate_cs("steps", false, true).unwrap();
    cs.setup_experiment(None, 0.0, Some(5.0)).unwrap();
    cs.set_integer(&[vr("mechanism")], &[2]).unwrap();
    cs.enter_initialization_mode().unwrap();
    cs.set_real(&vrs(&["r2", "r3"]), &[0.5, 0.5]).unwrap();
    assert!(
        cs.set_integer(&[vr("mechanism")], &[0]).is_err(),
        "1 or 2 only"
    );
    cs.exit_initialization_mode().unwrap();
    assert!(
        cs.set_real(&[vr("r2")], &[0.49]).is_err(),
        "fixed after initialization"
    );
    let t = steps(&mut cs, 0.0, 50, 0.1);
    assert!((t - 5.0).abs() < 1e-12);
    let mut mode = [9; 2];
    cs.get_integer(&vrs(&["mode_2", "mode_3"]), &mut mode)
        .unwrap();
    assert_eq!(mode, [0, 0], "equal radii, differential: both wheels roll");
    assert!(real(&mut cs, "v") > 0.0);
    assert!(cs.do_step(t, 0.1, true).is_err(), "past stopTime");
    cs.terminate().unwrap();
}

#[test]
fn states_are_restored_and_serialized_into_another_instance() {
    let import = import();
    let mut a = initialized(&import, "a", 60.0);
    steps(&mut a, 0.0, 100, 0.1);
    let x_at_10 = real(&mut a, "x");
    let saved = a.get_fmu_state().unwrap();
    let blob = a.serialize_fmu_state(&saved).unwrap();
    steps(&mut a, 10.0, 100, 0.1);
    let v20 = real(&mut a, "v20");
    a.set_fmu_state(&saved).ok().unwrap();
    assert_eq!(real(&mut a, "x"), x_at_10);

    // An instance that was never initialized takes over the serialized state.
    let mut b = import.instantiate_cs("b", false, true).unwrap();
    let restored = b.deserialize_fmu_state(&blob).unwrap();
    b.set_fmu_state(&restored).ok().unwrap();
    steps(&mut b, 10.0, 100, 0.1);
    assert_eq!(real(&mut b, "v20").to_bits(), v20.to_bits());
    let mut corrupt = blob.clone();
    corrupt[60] ^= 1;
    assert!(b.deserialize_fmu_state(&corrupt).is_err());
}

#[test]
fn a_discard_reports_where_the_step_stopped() {
    let import = import();
    let mut cs = import.instantiate_cs("discard", false, true).unwrap();
    cs.enter_initialization_mode().unwrap();
    cs.set_real(&[vr("tau_ext")], &[1e300]).unwrap();
    cs.exit_initialization_mode().unwrap();
    assert!(matches!(
        cs.do_step(0.0, 1.0, true),
        Err(Fmi2Error::Discard)
    ));
    let t = cs.last_successful_time().unwrap();
    assert!((0.0..1.0).contains(&t), "{t}");
    assert!(cs.terminated().unwrap());
    assert!(
        matches!(cs.do_step_status(), Err(Fmi2Error::Discard)),
        "never pending"
    );
    assert!(cs.cancel_step().is_err());
    assert!(cs.reset().is_ok());
}

#[test]
fn debug_logging_categories() {
    let import = import();
    let mut cs = import.instantiate_cs("logging", false, false).unwrap();
    assert!(matches!(
        cs.set_debug_logging(true, &["logEvents", "logStatusError"]),
        Ok(Fmi2Res::OK)
    ));
    assert!(cs.set_debug_logging(true, &["logAll"]).is_ok());
    assert!(cs.set_debug_logging(false, &[]).is_ok());
    assert!(cs.set_debug_logging(true, &["logNothing"]).is_err());
}
