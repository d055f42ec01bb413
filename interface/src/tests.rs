//! A String parameter through every writer: a two-variable model with a path that needs
//! escaping.

use crate::interface::{DefaultExperiment, ModelInterface};
use crate::variable::{Causality, FmiType, Quantities, Variability, Variable};
use crate::{Rule, field, fmi2, fmi3, markdown, text_field};

struct Probe;

struct Params {
    path: String,
    x: f64,
}

impl Quantities for Probe {
    type Params = Params;
    type Inputs = ();
    type Model = ();
}

static VARIABLES: &[Variable<Probe>] = &[
    Variable::string_parameter("path", text_field!(Params, path), "a file's path"),
    Variable::parameter("x", field!(Params, x), "m", Rule::FINITE, "a length"),
];

static PROBE: ModelInterface<Probe> = ModelInterface {
    name: "Probe",
    description: "String probe",
    version: "0",
    units: &[crate::Unit {
        name: "m",
        base: &[("m", 1)],
        display: &[],
    }],
    enumerations: &[],
    log_categories: &[],
    experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 1.0,
        tolerance: 1e-6,
        step_size: 0.1,
    },
    variables: VARIABLES,
    event_indicators: 0,
    default_params: || Params {
        path: "a <b> & \"c\".csv".into(),
        x: 1.5,
    },
    default_inputs: || (),
};

#[test]
fn a_string_parameter_is_a_fixed_parameter_of_type_string() {
    let v = &VARIABLES[0];
    assert_eq!(v.fmi_type(), FmiType::String);
    assert_eq!(v.causality(), Causality::Parameter);
    assert_eq!(v.variability(), Variability::Fixed);
    let mut p = (PROBE.default_params)();
    assert_eq!(v.start(&p, &()), None, "no number");
    assert_eq!(v.start_text(&p), Some("a <b> & \"c\".csv"));
    assert_eq!(VARIABLES[1].start_text(&p), None);
    let crate::Access::StringParameter(f) = &v.access else {
        panic!("a String field")
    };
    *(f.slot)(&mut p) = "other.csv".into();
    assert_eq!((f.get)(&p), "other.csv");
    assert_eq!(PROBE.validate_params(&p), Ok(()), "no rule on a String");
}

#[test]
fn fmi2_writes_a_string_start_attribute_escaped() {
    let cs = fmi2::CoSimulation {
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: true,
        max_output_derivative_order: 1,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: false,
    };
    let xml = fmi2::model_description(&PROBE, &cs, None).xml;
    assert!(
        xml.contains(
            "causality=\"parameter\" variability=\"fixed\" initial=\"exact\">\n      \
             <String start=\"a &lt;b&gt; &amp; &quot;c&quot;.csv\"/>"
        ),
        "{xml}"
    );
    assert!(xml.contains("<Real unit=\"m\" start=\"1.5\"/>"), "{xml}");
}

#[test]
fn fmi3_writes_a_string_start_element_escaped() {
    let cs = fmi3::CoSimulation {
        can_handle_variable_communication_step_size: true,
        max_output_derivative_order: 1,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        has_event_mode: true,
        provides_intermediate_update: true,
        might_return_early_from_do_step: true,
        can_return_early_after_intermediate_update: true,
    };
    let xml = fmi3::model_description(&PROBE, &cs, None, &[]).xml;
    assert!(
        xml.contains("<String name=\"path\" valueReference=\"0\" description=\"a file's path\""),
        "{xml}"
    );
    assert!(
        xml.contains(
            "initial=\"exact\">\n      <Start value=\"a &lt;b&gt; &amp; &quot;c&quot;.csv\"/>\n    </String>\n"
        ),
        "{xml}"
    );
    assert!(xml.contains("<Float64 name=\"x\""), "{xml}");
}

#[test]
fn the_markdown_table_shows_a_string_start() {
    let table = markdown::variable_table(&PROBE);
    assert!(
        table.contains("| `path` | parameter | String | - | a <b> & \"c\".csv | a file's path |"),
        "{table}"
    );
}
