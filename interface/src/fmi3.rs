//! The FMI 3.0 `modelDescription.xml` of a model's interface, and its instantiation token.
//!
//! Generated from the same declarations as the FMI 2.0 description ([`crate::fmi2`]), with
//! what FMI 3.0 spells differently: `Float64` / `Int32` / `Boolean` / `Enumeration` elements,
//! `EnumerationType`, `ModelStructure` entries by value reference, the co-simulation
//! capabilities of event mode and early return, and the independent variable `time`, which
//! FMI 3.0 requires (value reference [`time_value_reference`], after the model's variables,
//! so that every other value reference is the FMI 2.0 one). Outputs are marked
//! `intermediateUpdate="true"`: a master may read them inside its intermediate-update
//! callback.
//!
//! The token is the 128-bit FNV-1a hash of the description rendered with an empty token, as
//! the FMI 2.0 GUID is; the two descriptions differ, so do the two.

use crate::fmi2::{
    esc, format_guid, format_start, initial_name, joined, write_default_experiment, write_header,
    write_log_categories, write_units,
};
use crate::fnv::fnv1a_128;
use crate::interface::ModelInterface;
use crate::variable::{Access, Causality, Quantities, Variable};
use std::fmt::Write;

/// The co-simulation capabilities the FMI 3.0 glue implements (the `CoSimulation` element).
pub struct CoSimulation {
    pub can_handle_variable_communication_step_size: bool,
    pub max_output_derivative_order: u32,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub has_event_mode: bool,
    pub provides_intermediate_update: bool,
    pub might_return_early_from_do_step: bool,
    pub can_return_early_after_intermediate_update: bool,
}

/// A generated model description.
pub struct Generated {
    pub xml: String,
    /// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`
    pub instantiation_token: String,
}

/// The value reference of the independent variable `time`: one past the model's variables.
pub fn time_value_reference<Q: Quantities>(m: &ModelInterface<Q>) -> u32 {
    m.variables.len() as u32
}

/// The FMI 3.0 model description of `m` with the capabilities `cs`.
pub fn model_description<Q: Quantities>(m: &ModelInterface<Q>, cs: &CoSimulation) -> Generated {
    let token = format_guid(fnv1a_128(render(m, cs, "").as_bytes()));
    Generated {
        xml: render(m, cs, &token),
        instantiation_token: token,
    }
}

/// Value references of the named variables, space separated (FMI 3.0 dependencies).
fn references<Q: Quantities>(m: &ModelInterface<Q>, names: &[&str]) -> String {
    joined(crate::fmi2::references(m, names).into_iter())
}

fn render<Q: Quantities>(m: &ModelInterface<Q>, cs: &CoSimulation, token: &str) -> String {
    let (params, inputs) = ((m.default_params)(), (m.default_inputs)());
    let mut x = String::new();
    let w = &mut x;
    write_header(w);
    let name = m.name;
    let _ = writeln!(
        w,
        "<fmiModelDescription\n  fmiVersion=\"3.0\"\n  modelName=\"{name}\"\n  \
         instantiationToken=\"{token}\"\n  description=\"{}\"\n  version=\"{}\"\n  \
         generationTool=\"RailDrive (fmu-interface)\"\n  variableNamingConvention=\"structured\">",
        esc(m.description),
        esc(m.version),
    );
    let b = |x: bool| if x { "true" } else { "false" };
    let _ = writeln!(
        w,
        "  <CoSimulation\n    modelIdentifier=\"{name}\"\n    needsExecutionTool=\"false\"\n    \
         canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canGetAndSetFMUState=\"{}\"\n    \
         canSerializeFMUState=\"{}\"\n    providesDirectionalDerivatives=\"false\"\n    \
         providesAdjointDerivatives=\"false\"\n    \
         canHandleVariableCommunicationStepSize=\"{}\"\n    maxOutputDerivativeOrder=\"{}\"\n    \
         providesIntermediateUpdate=\"{}\"\n    mightReturnEarlyFromDoStep=\"{}\"\n    \
         canReturnEarlyAfterIntermediateUpdate=\"{}\"\n    hasEventMode=\"{}\"\n    \
         providesEvaluateDiscreteStates=\"false\"/>",
        b(cs.can_get_and_set_fmu_state),
        b(cs.can_serialize_fmu_state),
        b(cs.can_handle_variable_communication_step_size),
        cs.max_output_derivative_order,
        b(cs.provides_intermediate_update),
        b(cs.might_return_early_from_do_step),
        b(cs.can_return_early_after_intermediate_update),
        b(cs.has_event_mode),
    );

    // The independent variable's unit, if the model's own units lack it.
    let mut units = String::new();
    write_units(&mut units, m.units);
    if !m.units.iter().any(|u| u.name == "s") {
        units = units.replace(
            "  </UnitDefinitions>\n",
            "    <Unit name=\"s\">\n      <BaseUnit s=\"1\"/>\n    </Unit>\n  </UnitDefinitions>\n",
        );
    }
    w.push_str(&units);

    w.push_str("  <TypeDefinitions>\n");
    for t in m.enumerations {
        let _ = writeln!(w, "    <EnumerationType name=\"{}\">", esc(t.name));
        for (name, value, description) in t.items {
            let _ = writeln!(
                w,
                "      <Item name=\"{name}\" value=\"{value}\" description=\"{}\"/>",
                esc(description)
            );
        }
        w.push_str("    </EnumerationType>\n");
    }
    w.push_str("  </TypeDefinitions>\n");

    // The categories' descriptions name FMI 2.0 statuses; here they are FMI 3.0's.
    write_log_categories(w, m.log_categories, |d| d.replace("fmi2", "fmi3"));
    write_default_experiment(w, &m.experiment);

    w.push_str("  <ModelVariables>\n");
    let _ = writeln!(
        w,
        "    <Float64 name=\"time\" valueReference=\"{}\" causality=\"independent\" \
         variability=\"continuous\" unit=\"s\" description=\"simulation time\"/>",
        time_value_reference(m)
    );
    for (vr, v) in m.variables.iter().enumerate() {
        let _ = write!(
            w,
            "    <{} name=\"{}\" valueReference=\"{vr}\" description=\"{}\" causality=\"{}\" \
             variability=\"{}\"",
            v.fmi_type().fmi3_name(),
            esc(v.name),
            esc(v.description),
            v.causality().name(),
            v.variability().name(),
        );
        if let Some(initial) = initial_name(v) {
            let _ = write!(w, " initial=\"{initial}\"");
        }
        if v.causality() == Causality::Output {
            w.push_str(" intermediateUpdate=\"true\"");
        }
        match &v.access {
            Access::EnumParameter { ty, .. } => {
                let _ = write!(w, " declaredType=\"{}\"", esc(ty.name));
            }
            Access::IntegerParameter { min, max, .. } => {
                let _ = write!(w, " min=\"{min}\" max=\"{max}\"");
            }
            _ => {}
        }
        if let Some(unit) = v.unit {
            let _ = write!(w, " unit=\"{}\"", esc(unit));
        }
        if let Some(display) = v.display_unit {
            let _ = write!(w, " displayUnit=\"{}\"", esc(display));
        }
        // A String's start is an element of its own in FMI 3.0.
        match (v.start_text(&params), format_start(v, &params, &inputs)) {
            (Some(text), _) => {
                let _ = write!(
                    w,
                    ">\n      <Start value=\"{}\"/>\n    </String>\n",
                    esc(text)
                );
                continue;
            }
            (None, Some(start)) => {
                let _ = write!(w, " start=\"{}\"", esc(&start));
            }
            (None, None) => {}
        }
        w.push_str("/>\n");
    }
    w.push_str("  </ModelVariables>\n");

    // Outputs are the only initial unknowns, as in FMI 2.0: no exposed states, no calculated
    // parameters.
    w.push_str("  <ModelStructure>\n");
    let outputs: Vec<(u32, &Variable<Q>)> = m.of(Causality::Output).collect();
    for (vr, v) in &outputs {
        let _ = writeln!(
            w,
            "    <Output valueReference=\"{vr}\" dependencies=\"{}\"/>",
            references(m, v.depends_on)
        );
    }
    for (vr, v) in &outputs {
        let _ = writeln!(
            w,
            "    <InitialUnknown valueReference=\"{vr}\" dependencies=\"{}\"/>",
            references(m, v.initially_depends_on)
        );
    }
    w.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}
