//! `cargo run --release -p fmu-build`: builds every FMU of the workspace ([`fmus::ALL`]:
//! RailDrive, the drive, and RailVehicle, the whole vehicle), and for each packages
//! `<name>.fmu` (FMI 2.0) and `fmi3/<name>.fmu` (FMI 3.0, the same binary), checks the
//! archives and their exported symbols, then runs the default experiment through the packaged
//! FMI 2.0 FMU and prints a summary.
//!
//! Needs nothing but the Rust toolchain (and the C compiler some crates use).

mod archive;
mod cargo;
mod docs;
mod experiment;
mod fmus;
mod icon;
mod plot;

use archive::Version;
use fmus::Fmu;
use std::path::PathBuf;
use std::process::ExitCode;

type Result<T> = std::result::Result<T, Box<dyn std::error::Error>>;

const USAGE: &str = "\
usage: cargo run --release -p fmu-build [-- OPTIONS]

  (no options)                build, package and check every FMU, run its default experiment
  --fmu NAME                  only the FMU NAME (RailDrive, RailVehicle); may be repeated
  --no-experiment             build, package and check only
  --output PATH               write the FMU to PATH (default: <target dir>/fmu/<NAME>.fmu);
                              needs exactly one --fmu
  --output3 PATH              write the FMI 3.0 FMU to PATH
                              (default: <target dir>/fmu/fmi3/<NAME>.fmu); needs one --fmu
  --write-model-description   regenerate the committed model descriptions (modelDescription/)
                              and the variable tables (README.md) from the variable
                              declarations, then exit
  --check-model-description   fail if those committed files are out of date, then exit";

struct Options {
    experiment: bool,
    fmus: Vec<&'static Fmu>,
    output: Option<PathBuf>,
    output3: Option<PathBuf>,
    description: Option<DescriptionAction>,
}

enum DescriptionAction {
    Write,
    Check,
}

fn parse_args() -> std::result::Result<Options, String> {
    let mut o = Options {
        experiment: true,
        fmus: Vec::new(),
        output: None,
        output3: None,
        description: None,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--no-experiment" => o.experiment = false,
            "--fmu" => {
                let name = args.next().ok_or("--fmu needs a name")?;
                let fmu = fmus::by_name(&name).ok_or(format!("there is no FMU {name:?}"))?;
                if !o.fmus.iter().any(|f| f.name == fmu.name) {
                    o.fmus.push(fmu);
                }
            }
            "--output" => o.output = Some(args.next().ok_or("--output needs a path")?.into()),
            "--output3" => o.output3 = Some(args.next().ok_or("--output3 needs a path")?.into()),
            "--write-model-description" => o.description = Some(DescriptionAction::Write),
            "--check-model-description" => o.description = Some(DescriptionAction::Check),
            "-h" | "--help" => return Err(String::new()),
            other => return Err(format!("unknown argument {other:?}")),
        }
    }
    if (o.output.is_some() || o.output3.is_some()) && o.fmus.len() != 1 {
        return Err("--output and --output3 need exactly one --fmu".into());
    }
    if o.fmus.is_empty() {
        o.fmus = fmus::ALL.to_vec();
    }
    Ok(o)
}

fn main() -> ExitCode {
    let options = match parse_args() {
        Ok(o) => o,
        Err(why) => {
            if !why.is_empty() {
                eprintln!("fmu-build: {why}");
            }
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    match run(&options) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-build: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run(options: &Options) -> Result<()> {
    let ws = cargo::Workspace::locate()?;
    match options.description {
        Some(DescriptionAction::Write) => return docs::write_committed(&ws.root, &options.fmus),
        Some(DescriptionAction::Check) => return docs::check_committed(&ws.root, &options.fmus),
        None => {}
    }
    for fmu in &options.fmus {
        build(&ws, fmu, options)?;
    }
    Ok(())
}

fn fail_on(path: &std::path::Path, problems: Vec<String>) -> Result<()> {
    if problems.is_empty() {
        return Ok(());
    }
    Err(format!(
        "{} is not right:\n  {}",
        path.display(),
        problems.join("\n  ")
    )
    .into())
}

/// Builds, packages and checks one FMU (both archives), and runs its default experiment.
fn build(ws: &cargo::Workspace, fmu: &Fmu, options: &Options) -> Result<()> {
    let path = options
        .output
        .clone()
        .unwrap_or_else(|| ws.target.join(format!("fmu/{}.fmu", fmu.name)));
    let generated = (fmu.description)();
    println!(
        "building the {} FMU binary (cargo build --release --lib -p {})",
        fmu.name, fmu.package
    );
    let so = std::fs::read(ws.build_cdylib(fmu.package, fmu.lib)?)?;
    let mut contents = archive::Contents {
        version: Version::Fmi2,
        identifier: fmu.name,
        model_description: generated.xml.clone(),
        binary: so,
        icon: icon::png(),
        documentation: docs::documentation(&ws.root, fmu, None)?,
    };
    archive::write(&path, &contents)?;
    let results = if options.experiment {
        // Run through the packaged FMU, then package it again with the documentation that
        // shows the results: the binary and the description stay the same bytes.
        let r = experiment::run_default(&path, fmu.name, fmu.plan)?;
        contents.documentation = docs::documentation(&ws.root, fmu, Some(&r))?;
        archive::write(&path, &contents)?;
        Some(r)
    } else {
        None
    };
    fail_on(&path, archive::check(&path, fmu.name)?)?;
    println!(
        "wrote {} (GUID {}; archive layout and exported symbols checked)",
        path.display(),
        generated.guid
    );
    // The FMI 3.0 archive: the same binary (it exports both APIs) and documentation, the FMI
    // 3.0 description of the same declarations.
    let path3 = options
        .output3
        .clone()
        .unwrap_or_else(|| ws.target.join(format!("fmu/fmi3/{}.fmu", fmu.name)));
    let generated3 = (fmu.description3)();
    let contents3 = archive::Contents {
        version: Version::Fmi3,
        model_description: generated3.xml,
        ..contents
    };
    archive::write(&path3, &contents3)?;
    fail_on(
        &path3,
        archive::check3(&path3, fmu.name, &generated3.instantiation_token)?,
    )?;
    println!(
        "wrote {} (FMI 3.0, instantiation token {}; layout and exported symbols checked)",
        path3.display(),
        generated3.instantiation_token
    );
    if let Some(r) = results {
        print!("{}", (fmu.summary)(&r));
    }
    Ok(())
}
