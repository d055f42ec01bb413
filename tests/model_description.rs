//! The committed `modelDescription/modelDescription.xml` and README's variable table must be
//! what the variable declarations (core/src/model/variables.rs) generate, the GUID must follow the
//! interface, and the generated description must hold what docs/interface.md fixes.

use fmu_interface::fmi2::model_description;
use fmu_interface::{Causality, DefaultExperiment, ModelInterface};
use raildrive::glue::{CAPABILITIES, MODEL_EXCHANGE};
use raildrive::model::variables::{DEFAULT_EXPERIMENT, RAILDRIVE, VARIABLES, by_name};
use raildrive::model::{Drive, Params};

const REGENERATE: &str = "regenerate with `cargo run -p fmu-build -- --write-model-description`";

fn xml() -> String {
    raildrive::model_description().xml
}

#[test]
fn committed_model_description_is_the_generated_one() {
    let committed = include_str!("../modelDescription/modelDescription.xml");
    assert!(
        committed == xml(),
        "modelDescription/modelDescription.xml differs from what core/src/model/variables.rs \
         generates; {REGENERATE}"
    );
}

#[test]
fn readme_variable_table_is_the_generated_one() {
    let readme = include_str!("../README.md");
    assert!(
        readme.contains(&fmu_interface::markdown::variable_table(&RAILDRIVE)),
        "README.md's variable table differs from core/src/model/variables.rs; {REGENERATE}"
    );
}

#[test]
fn the_binary_checks_the_guid_of_the_description_it_ships() {
    let generated = raildrive::model_description();
    assert_eq!(generated.guid, raildrive::fmi::guid());
    assert!(
        generated
            .xml
            .contains(&format!("guid=\"{}\"", generated.guid))
    );
    assert!(
        generated
            .xml
            .contains(&format!("version=\"{}\"", env!("CARGO_PKG_VERSION")))
    );
}

/// RailDrive's interface with some of its parts replaced.
fn variant(
    description: &'static str,
    variables: &'static [fmu_interface::Variable<Drive>],
    default_params: fn() -> Params,
) -> ModelInterface<Drive> {
    ModelInterface {
        description,
        variables,
        default_params,
        ..shallow()
    }
}

/// A field-by-field copy of RailDrive's interface (it holds only references and fn pointers).
fn shallow() -> ModelInterface<Drive> {
    let m = &RAILDRIVE;
    let e = &m.experiment;
    ModelInterface {
        name: m.name,
        description: m.description,
        version: m.version,
        units: m.units,
        enumerations: m.enumerations,
        log_categories: m.log_categories,
        experiment: DefaultExperiment { ..*e },
        variables: m.variables,
        event_indicators: m.event_indicators,
        default_params: m.default_params,
        default_inputs: m.default_inputs,
    }
}

#[test]
fn guid_changes_with_the_interface() {
    let guid =
        |m: &ModelInterface<Drive>| model_description(m, &CAPABILITIES, Some(&MODEL_EXCHANGE)).guid;
    let original = guid(&RAILDRIVE);
    assert_eq!(
        guid(&shallow()),
        original,
        "the same interface, the same GUID"
    );
    let n = VARIABLES.len();
    let heavier = || Params {
        m: 96000.0,
        ..Params::default()
    };
    for (what, changed) in [
        (
            "another description",
            variant("another", VARIABLES, Params::default),
        ),
        (
            "a variable less",
            variant(RAILDRIVE.description, &VARIABLES[..n - 1], Params::default),
        ),
        (
            "another start value",
            variant(RAILDRIVE.description, VARIABLES, heavier),
        ),
    ] {
        let g = model_description(&changed, &CAPABILITIES, Some(&MODEL_EXCHANGE));
        assert_ne!(g.guid, original, "{what}");
        assert!(g.xml.contains(&format!("guid=\"{}\"", g.guid)), "{what}");
    }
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
    let xml = xml();
    assert!(xml.contains(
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
        assert!(xml.contains(flag), "{flag}");
    }
}
