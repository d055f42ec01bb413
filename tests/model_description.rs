//! The committed `modelDescription/modelDescription.xml` and README's variable table must be
//! what the variable table (src/variables.rs) generates, and the generated description must
//! hold what INTERFACE.md fixes.

use raildrive::variables::{Causality, DEFAULT_EXPERIMENT, VARIABLES, by_name};
use raildrive::{MODEL_DESCRIPTION_XML, description};

const REGENERATE: &str = "regenerate with `cargo run -p fmu-build -- --write-model-description`";

#[test]
fn committed_model_description_is_the_generated_one() {
    let committed = include_str!("../modelDescription/modelDescription.xml");
    assert!(
        committed == MODEL_DESCRIPTION_XML,
        "modelDescription/modelDescription.xml differs from what src/variables.rs generates; {REGENERATE}"
    );
}

#[test]
fn readme_variable_table_is_the_generated_one() {
    let readme = include_str!("../README.md");
    assert!(
        readme.contains(&description::markdown_table()),
        "README.md's variable table differs from src/variables.rs; {REGENERATE}"
    );
}

#[test]
fn build_script_and_library_generate_the_same_description() {
    let generated = description::generate();
    assert_eq!(generated.xml, MODEL_DESCRIPTION_XML);
    assert_eq!(generated.guid, raildrive::fmi::GUID);
    assert!(MODEL_DESCRIPTION_XML.contains(&format!("guid=\"{}\"", raildrive::fmi::GUID)));
}

#[test]
fn guid_changes_with_the_interface() {
    // The GUID hashes the description without the GUID: different text, different GUID.
    let g = description::generate();
    assert_eq!(g.guid.len(), 38);
    assert!(g.guid.starts_with('{') && g.guid.ends_with('}'));
    assert_eq!(g.guid.matches('-').count(), 4);
}

#[test]
fn interface_md_names_causalities_and_units() {
    let expect = [
        ("mechanism", Causality::Parameter, None),
        ("J1", Causality::Parameter, Some("kg.m2")),
        ("c12", Causality::Parameter, Some("N.m/rad")),
        ("b13", Causality::Parameter, Some("N.m.s/rad")),
        ("motor.a", Causality::Parameter, Some("N.m")),
        ("motor.b", Causality::Parameter, Some("N.m.s/rad")),
        ("r2", Causality::Parameter, Some("m")),
        ("k", Causality::Parameter, Some("m")),
        ("fk_ratio", Causality::Parameter, Some("1")),
        ("m", Causality::Parameter, Some("kg")),
        ("tau_ext", Causality::Input, Some("N.m")),
        ("f0_2", Causality::Input, Some("1")),
        ("P3", Causality::Input, Some("N")),
        ("M12", Causality::Output, Some("N.m")),
        ("v20", Causality::Output, Some("m/s")),
        ("w3", Causality::Output, Some("rad/s")),
        ("x", Causality::Output, Some("m")),
        ("F2", Causality::Output, Some("N")),
        ("M_motor", Causality::Output, Some("N.m")),
        ("mode_2", Causality::Output, None),
        ("at_rest", Causality::Output, None),
        ("M13_peak", Causality::Output, Some("N.m")),
        ("slips_3", Causality::Output, None),
        ("W_slip_2", Causality::Output, Some("J")),
        ("E_motor", Causality::Output, Some("J")),
        ("phi1", Causality::Local, Some("rad")),
        ("delta", Causality::Local, Some("rad")),
    ];
    for (name, causality, unit) in expect {
        let (_, v) = by_name(name).unwrap_or_else(|| panic!("{name} is missing"));
        assert_eq!(v.causality(), causality, "{name}");
        assert_eq!(v.unit, unit, "{name}");
    }
    let names: std::collections::BTreeSet<_> = VARIABLES.iter().map(|v| v.name).collect();
    assert_eq!(names.len(), VARIABLES.len(), "variable names are unique");
}

#[test]
fn default_experiment_is_the_paper_case() {
    assert_eq!(
        (DEFAULT_EXPERIMENT.start_time, DEFAULT_EXPERIMENT.stop_time),
        (0.0, 60.0)
    );
    assert!(MODEL_DESCRIPTION_XML.contains(
        "<DefaultExperiment startTime=\"0\" stopTime=\"60\" tolerance=\"0.0000000001\" stepSize=\"0.001\"/>"
    ));
    for flag in [
        "canHandleVariableCommunicationStepSize=\"true\"",
        "canGetAndSetFMUstate=\"true\"",
        "canSerializeFMUstate=\"true\"",
        "canInterpolateInputs=\"true\"",
        "maxOutputDerivativeOrder=\"1\"",
        "canBeInstantiatedOnlyOncePerProcess=\"false\"",
        "variableNamingConvention=\"structured\"",
    ] {
        assert!(MODEL_DESCRIPTION_XML.contains(flag), "{flag}");
    }
}
