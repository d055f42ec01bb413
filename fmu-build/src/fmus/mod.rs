//! The FMUs this tool builds, each described once: its identifier, cargo package, model
//! description generators, documentation page and figure, committed generated files, and
//! what its default experiment records and prints. Everything else (build, packaging,
//! checks, the experiment's run) is the same code for all of them.

mod raildrive;
mod railvehicle;

use crate::Result;
use crate::docs::Figure;
use crate::experiment::{Plan, Results};
use std::path::Path;

/// Committed files generated from the variable declarations: (path from the workspace root,
/// content).
pub type Committed = Vec<(&'static str, String)>;

/// Where an FMU's committed generated files are, from the workspace root: its two model
/// descriptions, and the document that holds its variable table (as Markdown, between the
/// marker `table_begin` and `<!-- variables:end -->`).
pub struct CommittedFiles {
    pub description: &'static str,
    pub description3: &'static str,
    pub table_in: &'static str,
    pub table_begin: &'static str,
    /// The variable table in Markdown (`fmu_interface::markdown::variable_table`).
    pub markdown_table: fn() -> String,
}

/// One FMU.
pub struct Fmu {
    /// `modelName` and `modelIdentifier`: the archive's and the binary's name.
    pub name: &'static str,
    /// The cargo package of the FMU binary (a cdylib) ...
    pub package: &'static str,
    /// ... and its library name (the build writes `lib<lib>.so`).
    pub lib: &'static str,
    /// The FMI 2.0 model description, from the glue's generator for the FMU's model, the one
    /// the FMU crate's `model_description()` calls and whose hash the binary checks GUIDs
    /// against.
    pub description: fn() -> fmu_interface::fmi2::Generated,
    /// The FMI 3.0 model description of the same declarations.
    pub description3: fn() -> fmu_interface::fmi3::Generated,
    /// The hand-written documentation page (under the workspace root), with the markers
    /// `<!-- figure -->` and `<!-- variables -->`.
    pub page: &'static str,
    /// The variable table as HTML (`docs::variable_table` of the FMU's interface).
    pub variable_table: fn() -> String,
    /// The documentation's figure, from the default experiment's results when there are any.
    pub figure: fn(&Path, Option<&Results>) -> Result<Figure>,
    /// The committed files generated from the variable declarations.
    pub committed: CommittedFiles,
    /// What the default experiment records.
    pub plan: &'static Plan,
    /// The summary of the default experiment printed at the end.
    pub summary: fn(&Results) -> String,
}

/// Every FMU, in the order they are built.
pub const ALL: [&Fmu; 2] = [&raildrive::RAILDRIVE, &railvehicle::RAILVEHICLE];

/// The FMU called `name`.
pub fn by_name(name: &str) -> Option<&'static Fmu> {
    ALL.into_iter().find(|f| f.name == name)
}
