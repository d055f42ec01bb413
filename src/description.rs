//! Generates the FMI 2.0 `modelDescription.xml`, its GUID and the README's variable table from
//! [`crate::variables`], so that none of them is ever edited by hand against the code.
//!
//! The GUID is the 128-bit FNV-1a hash of the description rendered with an empty GUID: any
//! change to the interface changes it, and `fmi2Instantiate` refuses a description that does not
//! belong to the binary. Std-only: `build.rs` and `fmu-build` include this file with `#[path]`.

use crate::fnv::fnv1a_128;
use crate::variables::{
    Causality, DEFAULT_EXPERIMENT, FmiType, LOG_CATEGORIES, MECHANISM_ITEMS, MECHANISM_TYPE,
    MODEL_DESCRIPTION, MODEL_NAME, UNITS, VARIABLES, Variable, by_name,
};
use std::fmt::Write;

/// The generated model description.
pub struct Generated {
    pub xml: String,
    /// `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`
    pub guid: String,
}

pub fn generate() -> Generated {
    let guid = format_guid(fnv1a_128(render("").as_bytes()));
    Generated {
        xml: render(&guid),
        guid,
    }
}

fn format_guid(h: u128) -> String {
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
fn esc(s: &str) -> String {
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

pub fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

/// Parameters are fixed; inputs and real outputs continuous; integer and boolean outputs
/// change only at events.
pub fn variability_name(v: &Variable) -> &'static str {
    match (v.causality(), v.fmi_type()) {
        (Causality::Parameter, _) => "fixed",
        (_, FmiType::Real) => "continuous",
        _ => "discrete",
    }
}

/// `initial` as FMI 2.0 requires it: parameters `exact`, computed variables `calculated`,
/// inputs none.
fn initial_name(v: &Variable) -> Option<&'static str> {
    match v.causality() {
        Causality::Parameter => Some("exact"),
        Causality::Input => None,
        Causality::Output | Causality::Local => Some("calculated"),
    }
}

pub fn type_name(t: FmiType) -> &'static str {
    match t {
        FmiType::Real => "Real",
        FmiType::Integer => "Integer",
        FmiType::Boolean => "Boolean",
        FmiType::Enumeration => "Enumeration",
    }
}

/// A start value as the model description writes it (integers without a fraction).
pub fn format_start(v: &Variable) -> Option<String> {
    v.start.map(|s| match v.fmi_type() {
        FmiType::Real => format!("{s}"),
        _ => format!("{}", s as i64),
    })
}

/// 1-based `ModelVariables` indices of the named variables, space separated. Panics on an
/// unknown name: a typo in the table fails the build.
fn indices(names: &[&str]) -> String {
    let mut ix: Vec<u32> = names
        .iter()
        .map(|n| {
            by_name(n)
                .unwrap_or_else(|| panic!("unknown variable {n:?} in a dependency list"))
                .0
                + 1
        })
        .collect();
    ix.sort_unstable();
    ix.iter().map(u32::to_string).collect::<Vec<_>>().join(" ")
}

fn render(guid: &str) -> String {
    let mut x = String::new();
    let w = &mut x;
    w.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    // (An XML comment cannot hold a double hyphen, hence no command line.)
    w.push_str(
        "<!-- Generated from src/variables.rs; do not edit. Regenerate it with fmu-build\n     \
         and its option write-model-description (see README.md). -->\n",
    );
    let _ = writeln!(
        w,
        "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{MODEL_NAME}\"\n  guid=\"{guid}\"\n  \
         description=\"{}\"\n  generationTool=\"RailDrive (src/description.rs)\"\n  \
         variableNamingConvention=\"structured\"\n  numberOfEventIndicators=\"0\">",
        esc(MODEL_DESCRIPTION)
    );
    let _ = writeln!(
        w,
        "  <CoSimulation\n    modelIdentifier=\"{MODEL_NAME}\"\n    needsExecutionTool=\"false\"\n    \
         canHandleVariableCommunicationStepSize=\"true\"\n    canInterpolateInputs=\"true\"\n    \
         maxOutputDerivativeOrder=\"1\"\n    canRunAsynchronuously=\"false\"\n    \
         canBeInstantiatedOnlyOncePerProcess=\"false\"\n    \
         canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"true\"\n    \
         canSerializeFMUstate=\"true\"\n    providesDirectionalDerivative=\"false\"/>"
    );

    w.push_str("  <UnitDefinitions>\n");
    for u in UNITS {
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

    let _ = writeln!(
        w,
        "  <TypeDefinitions>\n    <SimpleType name=\"{MECHANISM_TYPE}\">\n      <Enumeration>"
    );
    for (name, value, description) in MECHANISM_ITEMS {
        let _ = writeln!(
            w,
            "        <Item name=\"{name}\" value=\"{value}\" description=\"{}\"/>",
            esc(description)
        );
    }
    w.push_str("      </Enumeration>\n    </SimpleType>\n  </TypeDefinitions>\n");

    w.push_str("  <LogCategories>\n");
    for (name, description) in LOG_CATEGORIES {
        let _ = writeln!(
            w,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            esc(description)
        );
    }
    w.push_str("  </LogCategories>\n");

    let e = &DEFAULT_EXPERIMENT;
    let _ = writeln!(
        w,
        "  <DefaultExperiment startTime=\"{}\" stopTime=\"{}\" tolerance=\"{}\" stepSize=\"{}\"/>",
        e.start_time, e.stop_time, e.tolerance, e.step_size
    );

    w.push_str("  <ModelVariables>\n");
    for (vr, v) in VARIABLES.iter().enumerate() {
        let _ = writeln!(w, "    <!-- index {} -->", vr + 1);
        let _ = write!(
            w,
            "    <ScalarVariable name=\"{}\" valueReference=\"{vr}\" description=\"{}\" \
             causality=\"{}\" variability=\"{}\"",
            esc(v.name),
            esc(v.description),
            causality_name(v.causality()),
            variability_name(v),
        );
        if let Some(initial) = initial_name(v) {
            let _ = write!(w, " initial=\"{initial}\"");
        }
        w.push_str(">\n      <");
        w.push_str(type_name(v.fmi_type()));
        if v.fmi_type() == FmiType::Enumeration {
            let _ = write!(w, " declaredType=\"{MECHANISM_TYPE}\"");
        }
        if let Some(unit) = v.unit {
            let _ = write!(w, " unit=\"{}\"", esc(unit));
        }
        if let Some(display) = v.display_unit {
            let _ = write!(w, " displayUnit=\"{}\"", esc(display));
        }
        if let Some(start) = format_start(v) {
            let _ = write!(w, " start=\"{start}\"");
        }
        w.push_str("/>\n    </ScalarVariable>\n");
    }
    w.push_str("  </ModelVariables>\n");

    let outputs: Vec<(usize, &Variable)> = VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality() == Causality::Output)
        .collect();
    w.push_str("  <ModelStructure>\n    <Outputs>\n");
    for (i, v) in &outputs {
        let _ = writeln!(
            w,
            "      <Unknown index=\"{}\" dependencies=\"{}\"/>",
            i + 1,
            indices(v.depends_on)
        );
    }
    // Outputs are the only initial unknowns: a co-simulation FMU without exposed states or
    // calculated parameters (FMI 2.0, 2.2.8).
    w.push_str("    </Outputs>\n    <InitialUnknowns>\n");
    for (i, v) in &outputs {
        let _ = writeln!(
            w,
            "      <Unknown index=\"{}\" dependencies=\"{}\"/>",
            i + 1,
            indices(v.initially_depends_on)
        );
    }
    w.push_str("    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// The variable table as Markdown, as README.md shows it between the markers
/// `<!-- variables:begin (generated from src/variables.rs) -->` and `<!-- variables:end -->`
/// (`fmu-build --write-model-description` writes it there).
pub fn markdown_table() -> String {
    let mut t = String::from(
        "| name | causality | type | unit | start | description |\n|---|---|---|---|---|---|\n",
    );
    for v in VARIABLES {
        let ty = match v.fmi_type() {
            FmiType::Enumeration => MECHANISM_TYPE,
            other => type_name(other),
        };
        let _ = writeln!(
            t,
            "| `{}` | {} | {} | {} | {} | {} |",
            v.name,
            causality_name(v.causality()),
            ty,
            v.unit.unwrap_or("-"),
            format_start(v).unwrap_or_default(),
            v.description
        );
    }
    t
}
