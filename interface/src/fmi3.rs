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
//! With model exchange (`ModelExchange` given), the description also declares the continuous
//! states (their `der(...)` variables with `derivative=`, the states with `nominal=`), the
//! `ModelStructure` elements `ContinuousStateDerivative`, the states and derivatives as
//! `InitialUnknown`, and the event indicators: FMI 3.0 lists them by the value reference of a
//! variable, so the description adds one `Float64` local per switching function,
//! `event_indicator_1` ... (value references [`event_indicator_reference`], after `time`),
//! that exists in the FMI 3.0 description only.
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

/// The model-exchange capabilities the FMI 3.0 glue implements (the `ModelExchange` element).
pub struct ModelExchange {
    pub needs_completed_integrator_step: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivatives: bool,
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

/// The value reference of event indicator `k` (0-based, FMI 3.0 model exchange): after
/// `time`.
pub fn event_indicator_reference<Q: Quantities>(m: &ModelInterface<Q>, k: usize) -> u32 {
    time_value_reference(m) + 1 + k as u32
}

/// The variables only the FMI 3.0 description has, after the model's own.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi3Only {
    /// The independent variable `time`.
    Time,
    /// Event indicator `k` (0-based), `event_indicator_{k+1}`.
    EventIndicator(usize),
}

/// Which of the FMI 3.0 description's own variables `vr` is, if any.
pub fn fmi3_only<Q: Quantities>(m: &ModelInterface<Q>, vr: u32) -> Option<Fmi3Only> {
    let time = time_value_reference(m);
    match vr.checked_sub(time)? {
        0 => Some(Fmi3Only::Time),
        k if (k as usize) <= m.event_indicators => Some(Fmi3Only::EventIndicator(k as usize - 1)),
        _ => None,
    }
}

/// The name of event indicator `k` (0-based).
pub fn event_indicator_name(k: usize) -> String {
    format!("event_indicator_{}", k + 1)
}

/// The FMI 3.0 model description of `m` with the co-simulation capabilities `cs` and, when
/// given, the model-exchange ones `me` with the nominals of the continuous states at the
/// start (`nominals`, in state-vector order; empty: none written).
pub fn model_description<Q: Quantities>(
    m: &ModelInterface<Q>,
    cs: &CoSimulation,
    me: Option<&ModelExchange>,
    nominals: &[f64],
) -> Generated {
    let token = format_guid(fnv1a_128(render(m, cs, me, nominals, "").as_bytes()));
    Generated {
        xml: render(m, cs, me, nominals, &token),
        instantiation_token: token,
    }
}

/// Value references of the named variables, space separated (FMI 3.0 dependencies).
fn references<Q: Quantities>(m: &ModelInterface<Q>, names: &[&str]) -> String {
    joined(crate::fmi2::references(m, names).into_iter())
}

fn render<Q: Quantities>(
    m: &ModelInterface<Q>,
    cs: &CoSimulation,
    me: Option<&ModelExchange>,
    nominals: &[f64],
    token: &str,
) -> String {
    let (params, inputs) = ((m.default_params)(), (m.default_inputs)());
    let states = if me.is_some() {
        m.continuous_states()
    } else {
        Vec::new()
    };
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
    if let Some(me) = me {
        let _ = writeln!(
            w,
            "  <ModelExchange\n    modelIdentifier=\"{name}\"\n    needsExecutionTool=\"false\"\n    \
             canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canGetAndSetFMUState=\"{}\"\n    \
             canSerializeFMUState=\"{}\"\n    providesDirectionalDerivatives=\"{}\"\n    \
             providesAdjointDerivatives=\"false\"\n    needsCompletedIntegratorStep=\"{}\"\n    \
             providesEvaluateDiscreteStates=\"false\"/>",
            b(me.can_get_and_set_fmu_state),
            b(me.can_serialize_fmu_state),
            b(me.provides_directional_derivatives),
            b(me.needs_completed_integrator_step),
        );
    }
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
        if let Some(k) = states.iter().position(|&(s, _)| s == vr as u32)
            && let Some(n) = nominals.get(k)
        {
            let _ = write!(w, " nominal=\"{n}\"");
        }
        if let Access::Derivative { state, .. } = v.access
            && let Some(&(of, _)) = states.get(state)
        {
            let _ = write!(w, " derivative=\"{of}\"");
        }
        w.push_str("/>\n");
    }
    if me.is_some() {
        for k in 0..m.event_indicators {
            let _ = writeln!(
                w,
                "    <Float64 name=\"{}\" valueReference=\"{}\" description=\"switching function \
                 {} of the contact modes (model exchange's event indicator; positive while the \
                 modes are consistent)\" causality=\"local\" variability=\"continuous\" \
                 initial=\"calculated\"/>",
                event_indicator_name(k),
                event_indicator_reference(m, k),
                k + 1,
            );
        }
    }
    w.push_str("  </ModelVariables>\n");

    // The outputs on their inputs and states (no `dependencies`: on all knowns, as declared).
    // The initial unknowns are the outputs and, with model exchange, the continuous states and
    // their derivatives (on all knowns: no `dependencies`), in value-reference order, as in
    // FMI 2.0; no calculated parameters.
    w.push_str("  <ModelStructure>\n");
    let outputs: Vec<(u32, &Variable<Q>)> = m.of(Causality::Output).collect();
    for (vr, v) in &outputs {
        if v.on_all_knowns {
            let _ = writeln!(w, "    <Output valueReference=\"{vr}\"/>");
        } else {
            let _ = writeln!(
                w,
                "    <Output valueReference=\"{vr}\" dependencies=\"{}\"/>",
                references(m, v.depends_on)
            );
        }
    }
    for &(_, der) in &states {
        let _ = writeln!(
            w,
            "    <ContinuousStateDerivative valueReference=\"{der}\" dependencies=\"{}\"/>",
            references(m, m.variables[der as usize].depends_on)
        );
    }
    for (vr, v) in m.variables.iter().enumerate() {
        let vr = vr as u32;
        if v.causality() == Causality::Output {
            let _ = writeln!(
                w,
                "    <InitialUnknown valueReference=\"{vr}\" dependencies=\"{}\"/>",
                references(m, v.initially_depends_on)
            );
        } else if states.iter().any(|&(s, d)| s == vr || d == vr) {
            let _ = writeln!(w, "    <InitialUnknown valueReference=\"{vr}\"/>");
        }
    }
    if me.is_some() {
        for k in 0..m.event_indicators {
            let _ = writeln!(
                w,
                "    <EventIndicator valueReference=\"{}\"/>",
                event_indicator_reference(m, k)
            );
        }
    }
    w.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}
