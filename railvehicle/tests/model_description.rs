//! The committed RailVehicle model descriptions (modelDescription/RailVehicle/) and the
//! variable table of docs/vehicle.md must be what the variable declarations
//! (core/src/vehicle/variables.rs) generate, and the binary must check the GUID of the
//! description it ships.

use raildrive_core::vehicle::variables::RAILVEHICLE;

const REGENERATE: &str = "regenerate with `cargo run -p fmu-build -- --write-model-description`";

#[test]
fn committed_model_description_is_the_generated_one() {
    let committed = include_str!("../../modelDescription/RailVehicle/modelDescription.xml");
    assert!(
        committed == railvehicle::model_description().xml,
        "modelDescription/RailVehicle/modelDescription.xml differs from what \
         core/src/vehicle/variables.rs generates; {REGENERATE}"
    );
}

#[test]
fn committed_fmi3_model_description_is_the_generated_one() {
    let committed = include_str!("../../modelDescription/RailVehicle/fmi3/modelDescription.xml");
    assert!(
        committed == railvehicle::model_description_fmi3().xml,
        "modelDescription/RailVehicle/fmi3/modelDescription.xml differs from what \
         core/src/vehicle/variables.rs generates; {REGENERATE}"
    );
}

#[test]
fn the_variable_table_of_docs_vehicle_md_is_the_generated_one() {
    let doc = include_str!("../../docs/vehicle.md");
    assert!(
        doc.contains(&fmu_interface::markdown::variable_table(&RAILVEHICLE)),
        "docs/vehicle.md's variable table differs from core/src/vehicle/variables.rs; \
         {REGENERATE}"
    );
}

#[test]
fn the_binary_checks_the_guid_of_the_description_it_ships() {
    let generated = railvehicle::model_description();
    assert_eq!(generated.guid, railvehicle::fmi::guid());
    assert!(
        generated
            .xml
            .contains(&format!("guid=\"{}\"", generated.guid))
    );
    assert!(generated.xml.contains("modelIdentifier=\"RailVehicle\""));
    let generated3 = railvehicle::model_description_fmi3();
    assert_eq!(
        generated3.instantiation_token,
        railvehicle::fmi3::instantiation_token()
    );
}
