//! The FMI 2.0 `modelDescription.xml` of a model's interface, and its GUID.
//!
//! The GUID is the 128-bit FNV-1a hash of the description rendered with an empty GUID: any
//! change to the interface changes it, and `fmi2Instantiate` refuses a description that does
//! not belong to the binary.

use crate::fnv::fnv1a_128;
use crate::interface::{DefaultExperiment, LogCategory, ModelInterface, Unit};
use crate::variable::{Causality, FmiType, Quantities, Variable};
use std::fmt::Write;

/// The co-simulation capabilities the FMI 2.0 glue implements (the `CoSimulation` element).
pub struct CoSimulation {
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

/// The model-exchange capabilities the FMI 2.0 glue implements (the `ModelExchange` element).
pub struct ModelExchange {
    pub completed_integrator_step_not_needed: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
}

/// A generated model description.
pub struct Generated {
    pub xml: String,
    /// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`
    pub guid: String,
}

/// The model description of `m` with the co-simulation capabilities `cs` and, when given,
/// the model-exchange ones `me`, without nominals of the continuous states.
pub fn model_description<Q: Quantities>(
    m: &ModelInterface<Q>,
    cs: &CoSimulation,
    me: Option<&ModelExchange>,
) -> Generated {
    model_description_with_nominals(m, cs, me, &[])
}

/// [`model_description`] with the continuous states' `nominal` attributes (`nominals` in
/// state-vector order: the values at the start with the default parameters).
pub fn model_description_with_nominals<Q: Quantities>(
    m: &ModelInterface<Q>,
    cs: &CoSimulation,
    me: Option<&ModelExchange>,
    nominals: &[f64],
) -> Generated {
    let guid = format_guid(fnv1a_128(render(m, cs, me, nominals, "").as_bytes()));
    Generated {
        xml: render(m, cs, me, nominals, &guid),
        guid,
    }
}

pub(crate) fn format_guid(h: u128) -> String {
    let hex = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..]
    )
}

/// XML attribute-value escaping.
pub fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            _ => out.push(c),
        }
    }
    out
}

/// `initial` as FMI 2.0 requires it: parameters `exact`, computed variables `calculated`,
/// inputs none.
pub(crate) fn initial_name<Q: Quantities>(v: &Variable<Q>) -> Option<&'static str> {
    match v.causality() {
        Causality::Parameter => Some("exact"),
        Causality::Input => None,
        Causality::Output | Causality::Local => Some("calculated"),
    }
}

/// A start value as the model description writes it (integers without a fraction, a
/// String's text as it is: the writer escapes it).
pub fn format_start<Q: Quantities>(
    v: &Variable<Q>,
    params: &Q::Params,
    inputs: &Q::Inputs,
) -> Option<String> {
    if let Some(text) = v.start_text(params) {
        return Some(text.to_owned());
    }
    v.start(params, inputs).map(|s| match v.fmi_type() {
        FmiType::Real => format!("{s}"),
        _ => format!("{}", s as i64),
    })
}

/// The value references of the named variables, ascending. Panics on an unknown name: a
/// typo in a dependency list fails every test that generates the description.
pub(crate) fn references<Q: Quantities>(m: &ModelInterface<Q>, names: &[&str]) -> Vec<u32> {
    let mut vrs: Vec<u32> = names
        .iter()
        .map(|n| {
            m.by_name(n)
                .unwrap_or_else(|| panic!("unknown variable {n:?} in a dependency list"))
                .0
        })
        .collect();
    vrs.sort_unstable();
    vrs
}

/// Numbers space separated, as `dependencies` lists them.
pub(crate) fn joined(numbers: impl Iterator<Item = u32>) -> String {
    numbers.map(|n| n.to_string()).collect::<Vec<_>>().join(" ")
}

/// 1-based `ModelVariables` indices of the named variables (FMI 2.0 dependencies).
fn indices<Q: Quantities>(m: &ModelInterface<Q>, names: &[&str]) -> String {
    joined(references(m, names).into_iter().map(|vr| vr + 1))
}

/// The XML declaration and the note that the file is generated.
pub(crate) fn write_header(w: &mut String) {
    w.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    // (An XML comment cannot hold a double hyphen, hence no command line.)
    w.push_str(
        "<!-- Generated from the model's variable declarations; do not edit. Regenerate it\n     \
         with fmu-build and its option write-model-description (see README.md). -->\n",
    );
}

fn render<Q: Quantities>(
    m: &ModelInterface<Q>,
    cs: &CoSimulation,
    me: Option<&ModelExchange>,
    nominals: &[f64],
    guid: &str,
) -> String {
    let (params, inputs) = ((m.default_params)(), (m.default_inputs)());
    let states = m.continuous_states();
    let mut x = String::new();
    let w = &mut x;
    write_header(w);
    let name = m.name;
    let _ = writeln!(
        w,
        "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{name}\"\n  guid=\"{guid}\"\n  \
         description=\"{}\"\n  version=\"{}\"\n  generationTool=\"RailDrive (fmu-interface)\"\n  \
         variableNamingConvention=\"structured\"\n  numberOfEventIndicators=\"{}\">",
        esc(m.description),
        esc(m.version),
        if me.is_some() { m.event_indicators } else { 0 },
    );
    let b = |x: bool| if x { "true" } else { "false" };
    if let Some(me) = me {
        let _ = writeln!(
            w,
            "  <ModelExchange\n    modelIdentifier=\"{name}\"\n    needsExecutionTool=\"false\"\n    \
             completedIntegratorStepNotNeeded=\"{}\"\n    \
             canBeInstantiatedOnlyOncePerProcess=\"false\"\n    \
             canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"{}\"\n    \
             canSerializeFMUstate=\"{}\"\n    providesDirectionalDerivative=\"{}\"/>",
            b(me.completed_integrator_step_not_needed),
            b(me.can_get_and_set_fmu_state),
            b(me.can_serialize_fmu_state),
            b(me.provides_directional_derivative),
        );
    }
    let _ = writeln!(
        w,
        "  <CoSimulation\n    modelIdentifier=\"{name}\"\n    needsExecutionTool=\"false\"\n    \
         canHandleVariableCommunicationStepSize=\"{}\"\n    canInterpolateInputs=\"{}\"\n    \
         maxOutputDerivativeOrder=\"{}\"\n    canRunAsynchronuously=\"false\"\n    \
         canBeInstantiatedOnlyOncePerProcess=\"false\"\n    \
         canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"{}\"\n    \
         canSerializeFMUstate=\"{}\"\n    providesDirectionalDerivative=\"{}\"/>",
        b(cs.can_handle_variable_communication_step_size),
        b(cs.can_interpolate_inputs),
        cs.max_output_derivative_order,
        b(cs.can_get_and_set_fmu_state),
        b(cs.can_serialize_fmu_state),
        b(cs.provides_directional_derivative),
    );

    write_units(w, m.units);

    w.push_str("  <TypeDefinitions>\n");
    for t in m.enumerations {
        let _ = writeln!(
            w,
            "    <SimpleType name=\"{}\">\n      <Enumeration>",
            esc(t.name)
        );
        for (name, value, description) in t.items {
            let _ = writeln!(
                w,
                "        <Item name=\"{name}\" value=\"{value}\" description=\"{}\"/>",
                esc(description)
            );
        }
        w.push_str("      </Enumeration>\n    </SimpleType>\n");
    }
    w.push_str("  </TypeDefinitions>\n");

    write_log_categories(w, m.log_categories, |d| d.into());
    write_default_experiment(w, &m.experiment);

    w.push_str("  <ModelVariables>\n");
    for (vr, v) in m.variables.iter().enumerate() {
        let _ = writeln!(w, "    <!-- index {} -->", vr + 1);
        let _ = write!(
            w,
            "    <ScalarVariable name=\"{}\" valueReference=\"{vr}\" description=\"{}\" \
             causality=\"{}\" variability=\"{}\"",
            esc(v.name),
            esc(v.description),
            v.causality().name(),
            v.variability().name(),
        );
        if let Some(initial) = initial_name(v) {
            let _ = write!(w, " initial=\"{initial}\"");
        }
        w.push_str(">\n      <");
        w.push_str(v.fmi_type().name());
        match &v.access {
            crate::Access::EnumParameter { ty, .. } => {
                let _ = write!(w, " declaredType=\"{}\"", esc(ty.name));
            }
            crate::Access::IntegerParameter { min, max, .. } => {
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
        if let Some(start) = format_start(v, &params, &inputs) {
            let _ = write!(w, " start=\"{}\"", esc(&start));
        }
        if me.is_some()
            && let Some(k) = states.iter().position(|&(s, _)| s == vr as u32)
            && let Some(n) = nominals.get(k)
        {
            let _ = write!(w, " nominal=\"{n}\"");
        }
        if let crate::Access::Derivative { state, .. } = v.access {
            let _ = write!(w, " derivative=\"{}\"", states[state].0 + 1);
        }
        w.push_str("/>\n    </ScalarVariable>\n");
    }
    w.push_str("  </ModelVariables>\n");

    // Outputs (inputs and states; none for an output declared on all knowns) and derivatives
    // with their dependencies; the initial unknowns are the outputs,
    // the continuous states and their derivatives (FMI 2.0, 2.2.8), in index order: those that
    // are outputs with their declared initial dependencies, the others on all knowns (no
    // `dependencies` attribute).
    let unknown = |w: &mut String, vr: u32, deps: Option<&[&str]>| {
        let _ = write!(w, "      <Unknown index=\"{}\"", vr + 1);
        if let Some(deps) = deps {
            let _ = write!(w, " dependencies=\"{}\"", indices(m, deps));
        }
        w.push_str("/>\n");
    };
    w.push_str("  <ModelStructure>\n    <Outputs>\n");
    for (vr, v) in m.of(Causality::Output) {
        unknown(w, vr, (!v.on_all_knowns).then_some(v.depends_on));
    }
    w.push_str("    </Outputs>\n");
    if !states.is_empty() {
        w.push_str("    <Derivatives>\n");
        for &(_, der) in &states {
            unknown(w, der, Some(m.variables[der as usize].depends_on));
        }
        w.push_str("    </Derivatives>\n");
    }
    w.push_str("    <InitialUnknowns>\n");
    for (vr, v) in m.variables.iter().enumerate() {
        let vr = vr as u32;
        if v.causality() == Causality::Output {
            unknown(w, vr, Some(v.initially_depends_on));
        } else if states.iter().any(|&(s, d)| s == vr || d == vr) {
            unknown(w, vr, None);
        }
    }
    w.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// `UnitDefinitions`, the same in FMI 2.0 and 3.0.
pub(crate) fn write_units(w: &mut String, units: &[Unit]) {
    w.push_str("  <UnitDefinitions>\n");
    for u in units {
        let _ = writeln!(w, "    <Unit name=\"{}\">", esc(u.name));
        let base: String = u
            .base
            .iter()
            .map(|(b, e)| format!(" {b}=\"{e}\""))
            .collect();
        let _ = writeln!(w, "      <BaseUnit{base}/>");
        for (name, factor) in u.display {
            let _ = writeln!(
                w,
                "      <DisplayUnit name=\"{}\" factor=\"{factor}\"/>",
                esc(name)
            );
        }
        w.push_str("    </Unit>\n");
    }
    w.push_str("  </UnitDefinitions>\n");
}

/// `LogCategories`; `describe` may adapt a description to the FMI version.
pub(crate) fn write_log_categories(
    w: &mut String,
    categories: &[LogCategory],
    describe: impl Fn(&str) -> String,
) {
    w.push_str("  <LogCategories>\n");
    for c in categories {
        let _ = writeln!(
            w,
            "    <Category name=\"{}\" description=\"{}\"/>",
            c.name,
            esc(&describe(c.description))
        );
    }
    w.push_str("  </LogCategories>\n");
}

/// `DefaultExperiment`, the same in FMI 2.0 and 3.0.
pub(crate) fn write_default_experiment(w: &mut String, e: &DefaultExperiment) {
    let _ = writeln!(
        w,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" tolerance=\"{}\" stepSize=\"{}\"/>",
        e.start_time, e.stop_time, e.tolerance, e.step_size
    );
}
