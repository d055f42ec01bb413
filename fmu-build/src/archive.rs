//! Writing the `.fmu` archive and checking it: layout, model description, exported symbols.

use crate::Result;
use fmi_rs::model_description::fmi2::ModelDescription;
use object::{Object, ObjectSymbol};
use std::collections::BTreeSet;
use std::io::{Read, Write};
use std::path::Path;
use zip::write::SimpleFileOptions;

/// The FMI version of an archive.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    Fmi2,
    Fmi3,
}

/// The binary's path in the archive of the FMU `identifier`: FMI 2.0 wants
/// `binaries/linux64/<modelIdentifier>.so`, no `lib` prefix; FMI 3.0 the platform tuple
/// `x86_64-linux`.
pub fn binary_path(version: Version, identifier: &str) -> String {
    match version {
        Version::Fmi2 => format!("binaries/linux64/{identifier}.so"),
        Version::Fmi3 => format!("binaries/x86_64-linux/{identifier}.so"),
    }
}

/// The entries an archive must hold: the icon only in FMI 2.0 (FMI 3.0 would want
/// terminalsAndIcons/, which these FMUs do not have).
fn required(version: Version, identifier: &str) -> Vec<String> {
    let mut names = vec![
        "modelDescription.xml".to_owned(),
        binary_path(version, identifier),
        "documentation/index.html".to_owned(),
    ];
    if version == Version::Fmi2 {
        names.push("model.png".to_owned());
    }
    names
}

/// The 44 functions of the FMI 2.0 API, co-simulation and model exchange: the binary exports
/// these and the FMI 3.0 ones below, no others.
const FMI2_FUNCTIONS: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

/// Every function of the FMI 3.0 API (fmi3Functions.h): the common ones, the co-simulation
/// ones and, refusing, those of Model Exchange and Scheduled Execution. The binary exports
/// these too.
const FMI3_CO_SIMULATION: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    // Model Exchange and Scheduled Execution: exported (importers such as fmpy load every
    // function of fmi3Functions.h), each refusing with a logged message.
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3ActivateModelPartition",
];

/// What goes into the archive.
pub struct Contents {
    pub version: Version,
    /// The model identifier: the binary's name.
    pub identifier: &'static str,
    pub model_description: String,
    pub binary: Vec<u8>,
    pub icon: Vec<u8>,
    /// Files under `documentation/`, by name.
    pub documentation: Vec<(String, Vec<u8>)>,
}

/// Writes the archive next to `path` and renames it into place, so that a reader never sees a
/// half-written FMU.
pub fn write(path: &Path, c: &Contents) -> Result<()> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let partial = path.with_extension("fmu.partial");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&partial)?);
    // A fixed time stamp: the same inputs give the same archive.
    let file = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    let mut entries: Vec<(String, &[u8], SimpleFileOptions)> = vec![
        (
            "modelDescription.xml".into(),
            c.model_description.as_bytes(),
            file,
        ),
        (
            binary_path(c.version, c.identifier),
            &c.binary,
            file.unix_permissions(0o755),
        ),
    ];
    // FMI 2.0's icon; FMI 3.0 would want terminalsAndIcons/, which these FMUs do not have.
    if c.version == Version::Fmi2 {
        entries.push(("model.png".into(), &c.icon, file));
    }
    for (name, bytes) in &c.documentation {
        entries.push((format!("documentation/{name}"), bytes, file));
    }
    for (name, bytes, options) in entries {
        zip.start_file(name, options)?;
        zip.write_all(bytes)?;
    }
    zip.finish()?;
    std::fs::rename(&partial, path)?;
    Ok(())
}

/// Everything wrong with the FMI 3.0 archive at `path` of the FMU `identifier` whose
/// description has the instantiation token `token` (empty: nothing). The description itself
/// is checked by the FMI 3.0 importers of the tests (fmpy validate, the `fmi` crate).
pub fn check3(path: &Path, identifier: &str, token: &str) -> Result<Vec<String>> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path)?)?;
    let mut problems = layout_problems(&zip, &required(Version::Fmi3, identifier))?;
    if !problems.is_empty() {
        return Ok(problems);
    }
    let mut read = |name: &str| read_entry(&mut zip, name);
    let xml = String::from_utf8(read("modelDescription.xml")?)?;
    for (needed, what) in [
        ("fmiVersion=\"3.0\"", "fmiVersion 3.0"),
        (
            &format!("instantiationToken=\"{token}\""),
            "the binary's instantiation token",
        ),
        (
            &format!("modelIdentifier=\"{identifier}\""),
            &format!("modelIdentifier {identifier}"),
        ),
        ("hasEventMode=\"true\"", "hasEventMode"),
    ] {
        if !xml.contains(needed) {
            problems.push(format!("modelDescription.xml lacks {what}"));
        }
    }
    let binary = binary_path(Version::Fmi3, identifier);
    problems.extend(check_exports(&binary, &read(&binary)?));
    Ok(problems)
}

/// Entries with a backslash and required entries missing from the archive.
fn layout_problems(
    zip: &zip::ZipArchive<std::fs::File>,
    required: &[String],
) -> Result<Vec<String>> {
    let names = zip
        .file_names()
        .map(|n| n.map(|n| n.into_owned()))
        .collect::<zip::result::ZipResult<BTreeSet<String>>>()?;
    let mut problems: Vec<String> = names
        .iter()
        .filter(|n| n.contains('\\'))
        .map(|n| format!("entry {n:?} has a backslash (FMI wants forward slashes)"))
        .collect();
    for need in required.iter().filter(|n| !names.contains(*n)) {
        problems.push(format!("the archive lacks {need}"));
    }
    Ok(problems)
}

/// The bytes of the archive's entry `name`.
fn read_entry(zip: &mut zip::ZipArchive<std::fs::File>, name: &str) -> Result<Vec<u8>> {
    let mut bytes = Vec::new();
    zip.by_name(name)?.read_to_end(&mut bytes)?;
    Ok(bytes)
}

/// Everything wrong with the FMI 2.0 archive at `path` of the FMU `identifier` (empty:
/// nothing).
pub fn check(path: &Path, identifier: &str) -> Result<Vec<String>> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path)?)?;
    let mut problems = layout_problems(&zip, &required(Version::Fmi2, identifier))?;
    if !problems.is_empty() {
        return Ok(problems);
    }
    let mut read = |name: &str| read_entry(&mut zip, name);
    let xml = String::from_utf8(read("modelDescription.xml")?)?;
    problems.extend(check_model_description(&xml, identifier));
    let binary = binary_path(Version::Fmi2, identifier);
    problems.extend(check_exports(&binary, &read(&binary)?));
    if !read("model.png")?.starts_with(b"\x89PNG\r\n\x1a\n") {
        problems.push("model.png is not a PNG file".into());
    }
    Ok(problems)
}

fn check_model_description(xml: &str, identifier: &str) -> Vec<String> {
    let md = match ModelDescription::from_string(xml) {
        Ok(md) => md,
        Err(e) => return vec![format!("modelDescription.xml does not parse: {e}")],
    };
    let mut problems: Vec<String> = md
        .validate()
        .into_iter()
        .map(|p| format!("modelDescription.xml: {}", p.message))
        .collect();
    match &md.coSimulation {
        Some(cs) if cs.modelIdentifier == identifier => {}
        Some(cs) => problems.push(format!("modelIdentifier is {:?}", cs.modelIdentifier)),
        None => problems.push("modelDescription.xml has no CoSimulation element".into()),
    }
    match &md.modelExchange {
        Some(me) if me.modelIdentifier == identifier => {}
        Some(me) => problems.push(format!("modelIdentifier is {:?}", me.modelIdentifier)),
        None => problems.push("modelDescription.xml has no ModelExchange element".into()),
    }
    problems
}

/// The binary's dynamic symbol table, read from the ELF file itself (no binutils needed):
/// the 44 FMI 2.0 and the 75 FMI 3.0 functions defined, nothing else exported.
fn check_exports(name: &str, binary: &[u8]) -> Vec<String> {
    let file = match object::File::parse(binary) {
        Ok(f) => f,
        Err(e) => return vec![format!("{name} is not an object file: {e}")],
    };
    let exported: BTreeSet<&str> = file
        .dynamic_symbols()
        .filter(|s| s.is_definition() && s.is_global())
        .filter_map(|s| s.name().ok())
        .filter(|n| !n.is_empty())
        .collect();
    let expected: BTreeSet<&str> = FMI2_FUNCTIONS
        .into_iter()
        .chain(FMI3_CO_SIMULATION)
        .collect();
    let mut problems = Vec::new();
    let missing: Vec<&str> = expected.difference(&exported).copied().collect();
    if !missing.is_empty() {
        problems.push(format!("{name} lacks {}", missing.join(", ")));
    }
    let extra: Vec<&str> = exported.difference(&expected).copied().collect();
    if !extra.is_empty() {
        problems.push(format!("{name} also exports {}", extra.join(", ")));
    }
    problems
}
