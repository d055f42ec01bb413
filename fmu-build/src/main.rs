//! `cargo run --release -p fmu-build`: builds the RailDrive FMU binary, packages
//! `RailDrive.fmu` (FMI 2.0) and `fmi3/RailDrive.fmu` (FMI 3.0, the same binary), checks the
//! archives and their exported symbols, then runs the paper case (the default experiment)
//! through the packaged FMI 2.0 FMU and prints a summary.
//!
//! Needs nothing but the Rust toolchain (and the C compiler some crates use).

mod archive;
mod cargo;
mod docs;
mod experiment;
mod icon;
mod plot;

use std::path::PathBuf;
use std::process::ExitCode;

type Result<T> = std::result::Result<T, Box<dyn std::error::Error>>;

const USAGE: &str = "\
usage: cargo run --release -p fmu-build [-- OPTIONS]

  (no options)                build, package, check, run the default experiment
  --no-experiment             build, package and check only
  --output PATH               write the FMU to PATH (default: <target dir>/fmu/RailDrive.fmu)
  --output3 PATH              write the FMI 3.0 FMU to PATH
                              (default: <target dir>/fmu/fmi3/RailDrive.fmu)
  --write-model-description   regenerate modelDescription/modelDescription.xml and the
                              variable table of README.md from the variable declarations
                              (core/src/model/variables.rs), then exit
  --check-model-description   fail if those two committed files are out of date, then exit";

struct Options {
    experiment: bool,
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
        output: None,
        output3: None,
        description: None,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--no-experiment" => o.experiment = false,
            "--output" => o.output = Some(args.next().ok_or("--output needs a path")?.into()),
            "--output3" => o.output3 = Some(args.next().ok_or("--output3 needs a path")?.into()),
            "--write-model-description" => o.description = Some(DescriptionAction::Write),
            "--check-model-description" => o.description = Some(DescriptionAction::Check),
            "-h" | "--help" => return Err(String::new()),
            other => return Err(format!("unknown argument {other:?}")),
        }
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
        Some(DescriptionAction::Write) => return docs::write_committed(&ws.root),
        Some(DescriptionAction::Check) => return docs::check_committed(&ws.root),
        None => {}
    }
    let fmu = options
        .output
        .clone()
        .unwrap_or_else(|| ws.target.join("fmu/RailDrive.fmu"));
    // The FMU crate's own generator: the packaged XML is the one the binary checks GUIDs with.
    let generated = raildrive::model_description();
    println!("building the FMU binary (cargo build --release --lib -p raildrive)");
    let so = std::fs::read(ws.build_cdylib()?)?;
    let mut contents = archive::Contents {
        binary_path: archive::BINARY,
        model_description: generated.xml.clone(),
        binary: so,
        icon: icon::png(),
        documentation: docs::documentation(&ws.root, None)?,
    };
    archive::write(&fmu, &contents)?;
    let results = if options.experiment {
        // Run through the packaged FMU, then package it again with the documentation that
        // shows the results: the binary and the description stay the same bytes.
        let r = experiment::run_default(&fmu)?;
        contents.documentation = docs::documentation(&ws.root, Some(&r))?;
        archive::write(&fmu, &contents)?;
        Some(r)
    } else {
        None
    };
    let problems = archive::check(&fmu)?;
    if !problems.is_empty() {
        return Err(format!(
            "{} is not right:\n  {}",
            fmu.display(),
            problems.join("\n  ")
        )
        .into());
    }
    println!(
        "wrote {} (GUID {}; archive layout and exported symbols checked)",
        fmu.display(),
        generated.guid
    );
    // The FMI 3.0 archive: the same binary (it exports both APIs) and documentation, the FMI
    // 3.0 description of the same declarations.
    let fmu3 = options
        .output3
        .clone()
        .unwrap_or_else(|| ws.target.join("fmu/fmi3/RailDrive.fmu"));
    let generated3 = raildrive::model_description_fmi3();
    let contents3 = archive::Contents {
        binary_path: archive::BINARY3,
        model_description: generated3.xml,
        ..contents
    };
    archive::write(&fmu3, &contents3)?;
    let problems = archive::check3(&fmu3, &generated3.instantiation_token)?;
    if !problems.is_empty() {
        return Err(format!(
            "{} is not right:\n  {}",
            fmu3.display(),
            problems.join("\n  ")
        )
        .into());
    }
    println!(
        "wrote {} (FMI 3.0, instantiation token {}; layout and exported symbols checked)",
        fmu3.display(),
        generated3.instantiation_token
    );
    if let Some(r) = results {
        print!("{}", r.summary());
    }
    Ok(())
}
