//! The FMI 3.0 model description: the committed copy is what the variable declarations
//! generate (drift test), the binary checks the token of the description it ships, and the
//! description states every variable of the FMI 2.0 one with the same value reference,
//! causality, unit and start, plus the independent variable `time`.

use fmu_interface::fmi3::time_value_reference;
use raildrive::model::variables::{RAILDRIVE, VARIABLES};

#[test]
fn committed_fmi3_model_description_is_the_generated_one() {
    let committed = include_str!("../modelDescription/fmi3/modelDescription.xml");
    assert!(
        committed == raildrive::model_description_fmi3().xml,
        "modelDescription/fmi3/modelDescription.xml differs from what core/src/model/variables.rs \
         generates; regenerate with `cargo run -p fmu-build -- --write-model-description`"
    );
}

#[test]
fn the_binary_checks_the_token_of_the_description_it_ships() {
    let g = raildrive::model_description_fmi3();
    assert_eq!(
        g.instantiation_token,
        raildrive::fmi3::instantiation_token()
    );
    assert!(
        g.xml
            .contains(&format!("instantiationToken=\"{}\"", g.instantiation_token))
    );
    assert_ne!(
        g.instantiation_token,
        raildrive::fmi::guid(),
        "the two descriptions differ"
    );
}

/// The attributes of the element declaring the variable `name`.
fn element<'a>(xml: &'a str, name: &str) -> &'a str {
    let at = xml
        .find(&format!(" name=\"{name}\" "))
        .unwrap_or_else(|| panic!("no {name}"));
    let start = xml[..at].rfind('<').unwrap();
    &xml[start..start + xml[start..].find("/>").unwrap()]
}

#[test]
fn every_variable_is_declared_as_in_fmi2_with_its_fmi3_type() {
    let xml = raildrive::model_description_fmi3().xml;
    let (params, inputs) = ((RAILDRIVE.default_params)(), (RAILDRIVE.default_inputs)());
    for (vr, v) in VARIABLES.iter().enumerate() {
        let e = element(&xml, v.name);
        assert!(
            e.starts_with(&format!("<{} ", v.fmi_type().fmi3_name())),
            "{e}"
        );
        assert!(e.contains(&format!(" valueReference=\"{vr}\"")), "{e}");
        assert!(
            e.contains(&format!(" causality=\"{}\"", v.causality().name())),
            "{e}"
        );
        if let Some(u) = v.unit {
            assert!(e.contains(&format!(" unit=\"{u}\"")), "{e}");
        }
        match fmu_interface::fmi2::format_start(v, &params, &inputs) {
            Some(s) => assert!(e.contains(&format!(" start=\"{s}\"")), "{e}"),
            None => assert!(!e.contains(" start="), "{e}"),
        }
    }
    let time = element(&xml, "time");
    assert!(time.contains("causality=\"independent\"") && !time.contains("start="));
    assert!(time.contains(&format!(
        "valueReference=\"{}\"",
        time_value_reference(&RAILDRIVE)
    )));
    for flag in [
        "hasEventMode",
        "canReturnEarlyAfterIntermediateUpdate",
        "providesIntermediateUpdate",
    ] {
        assert!(xml.contains(&format!("{flag}=\"true\"")), "{flag}");
    }
    // Every output in ModelStructure, by value reference, once as output (with its
    // dependencies, or none for one declared on all knowns), once as initial unknown.
    for (vr, v) in RAILDRIVE.of(fmu_interface::Causality::Output) {
        let listed = format!("<Output valueReference=\"{vr}\" dependencies=");
        let on_all = format!("<Output valueReference=\"{vr}\"/>");
        assert_eq!(xml.matches(&listed).count(), usize::from(!v.on_all_knowns));
        assert_eq!(xml.matches(&on_all).count(), usize::from(v.on_all_knowns));
        assert_eq!(
            xml.matches(&format!("<InitialUnknown valueReference=\"{vr}\" "))
                .count(),
            1
        );
    }
}
