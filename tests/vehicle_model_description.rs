//! The FMI 2.0 model description of the vehicle (`raildrive_core::vehicle::Vehicle`), as
//! the RailVehicle FMU will ship it: well-formed (read by the `fmi` crate's schema) and
//! listing every variable of VEHICLE.md sections 4 and 5 with its causality and type.

use fmi::schema::fmi2::{Causality, Fmi2ModelDescription, ScalarVariableElement};
use raildrive::glue::fmi2_description;
use raildrive::vehicle::Vehicle;

/// The type a variable must have: Real, Integer, Boolean, String or Enumeration.
fn type_of(e: &ScalarVariableElement) -> &'static str {
    match e {
        ScalarVariableElement::Real(_) => "Real",
        ScalarVariableElement::Integer(_) => "Integer",
        ScalarVariableElement::Boolean(_) => "Boolean",
        ScalarVariableElement::String => "String",
        ScalarVariableElement::Enumeration => "Enumeration",
    }
}

/// Every variable VEHICLE.md names, with its causality and type.
fn expected() -> Vec<(String, Causality, &'static str)> {
    use Causality::{Input, Output, Parameter};
    let mut v: Vec<(String, Causality, &'static str)> = vec![
        ("mechanism".into(), Parameter, "Enumeration"),
        ("track".into(), Parameter, "String"),
    ];
    for p in [
        "J1", "J2", "J3", "c12", "c13", "b12", "b13", "motor.a", "motor.b", "r_A2", "r_A3", "r_B2",
        "r_B3", "k", "fk_ratio", "M", "Iy", "Ix", "a", "b", "cx", "cy", "h", "kv", "dv", "e_A2",
        "e_A3", "e_B2", "e_B3",
    ] {
        v.push((p.into(), Parameter, "Real"));
    }
    for g in ["A", "B"] {
        v.push((format!("{g}.tau_ext"), Input, "Real"));
        for o in ["M12", "M13", "w1", "M_motor", "M12_peak", "M13_peak"] {
            v.push((format!("{g}.{o}"), Output, "Real"));
        }
    }
    for j in ["A2", "A3", "B2", "B3"] {
        v.push((format!("{j}.f0"), Input, "Real"));
        v.push((format!("{j}.zr"), Input, "Real"));
        for o in ["P", "F", "v0", "w", "P_peak", "P_min", "W_slip"] {
            v.push((format!("{j}.{o}"), Output, "Real"));
        }
        for o in ["mode", "slips", "lift_offs"] {
            v.push((format!("{j}.{o}"), Output, "Integer"));
        }
        v.push((format!("{j}.contact"), Output, "Boolean"));
    }
    for o in [
        "v",
        "x",
        "z",
        "sx",
        "sy",
        "E_motor",
        "E_kinetic",
        "E_elastic",
        "E_potential",
        "E_damping",
        "E_rolling",
        "E_released",
        "W_rail",
        "W_transfer",
    ] {
        v.push((o.into(), Output, "Real"));
    }
    v.push(("at_rest".into(), Output, "Boolean"));
    v
}

#[test]
fn the_vehicle_description_is_well_formed_and_lists_every_variable() {
    let generated = fmi2_description::<Vehicle>();
    let md: Fmi2ModelDescription = fmi::schema::deserialize(&generated.xml)
        .unwrap_or_else(|e| panic!("{e}\n{}", generated.xml));
    assert_eq!(md.model_name, "RailVehicle");
    assert!(
        generated
            .xml
            .contains(&format!("guid=\"{}\"", generated.guid))
    );
    let listed: Vec<_> = md.get_model_variables().collect();
    for (vr, v) in listed.iter().enumerate() {
        assert_eq!(v.value_reference, vr as u32, "{}", v.name);
    }
    for (name, causality, ty) in expected() {
        let v = md
            .model_variable_by_name(&name)
            .unwrap_or_else(|_| panic!("{name} is not listed"));
        assert_eq!((&v.causality, type_of(&v.elem)), (&causality, ty), "{name}");
    }
    // Nothing but the spec's variables, the rail heights' rate inputs of model exchange
    // (docs/vehicle.md section 2), the model-exchange derivatives and the continuous states
    // no output shows.
    let additions = [
        "A2.zr_rate",
        "A3.zr_rate",
        "B2.zr_rate",
        "B3.zr_rate",
        "A.phi1",
        "A.q2",
        "A.q3",
        "A.delta",
        "B.phi1",
        "B.q2",
        "B.q3",
        "B.delta",
        "z_rate",
        "sx_rate",
        "sy_rate",
        "E_damping_shafts",
        "E_damping_track",
    ];
    let extra: Vec<_> = listed
        .iter()
        .filter(|v| !expected().iter().any(|e| e.0 == v.name) && !v.name.starts_with("der("))
        .map(|v| v.name.as_str())
        .collect();
    assert_eq!(extra, additions, "not in VEHICLE.md");
    for name in &additions[..4] {
        let v = md.model_variable_by_name(name).unwrap();
        let kind = (&v.causality, type_of(&v.elem));
        assert_eq!(kind, (&Causality::Input, "Real"), "{name}");
    }
    assert_eq!(
        md.num_states(),
        32,
        "every component of the state vector is a state"
    );
    assert_eq!(md.num_event_indicators(), 26, "the switching functions");
    assert!(
        generated.xml.contains("<String start=\"\"/>"),
        "the track's start is the perfect track"
    );
    let fmi3 = raildrive::glue::fmi3::fmi3_description::<Vehicle>().xml;
    assert!(
        fmi3.contains("<Start value=\"\"/>\n    </String>"),
        "{fmi3}"
    );
}
