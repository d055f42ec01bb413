//! The workspace's location and target directory (from `cargo metadata`, so that
//! `CARGO_TARGET_DIR` and `.cargo/config` are honoured), and the release build of an FMU
//! binary.

use crate::Result;
use std::path::PathBuf;
use std::process::Command;

pub struct Workspace {
    pub root: PathBuf,
    pub target: PathBuf,
}

/// The cargo that runs us, or the one on the PATH.
fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

/// The string value of `"key":"..."` in cargo's JSON output (paths: no escapes but `\\` and
/// `\"`), so that this tool needs no JSON crate.
fn json_string(json: &str, key: &str) -> Option<String> {
    let start = json.find(&format!("\"{key}\":\""))? + key.len() + 4;
    let mut out = String::new();
    let mut chars = json[start..].chars();
    while let Some(c) = chars.next() {
        match c {
            '"' => return Some(out),
            '\\' => out.push(chars.next()?),
            c => out.push(c),
        }
    }
    None
}

impl Workspace {
    pub fn locate() -> Result<Workspace> {
        let manifest = concat!(env!("CARGO_MANIFEST_DIR"), "/../Cargo.toml");
        let out = cargo()
            .args([
                "metadata",
                "--format-version",
                "1",
                "--no-deps",
                "--manifest-path",
                manifest,
            ])
            .output()?;
        if !out.status.success() {
            return Err(format!(
                "cargo metadata failed: {}",
                String::from_utf8_lossy(&out.stderr)
            )
            .into());
        }
        let json = String::from_utf8(out.stdout)?;
        let field = |key| json_string(&json, key).ok_or(format!("cargo metadata has no {key}"));
        Ok(Workspace {
            root: field("workspace_root")?.into(),
            target: field("target_directory")?.into(),
        })
    }

    /// Builds the shared library of cargo package `package` (library name `lib`) in release
    /// mode and returns its path.
    pub fn build_cdylib(&self, package: &str, lib: &str) -> Result<PathBuf> {
        let status = cargo()
            .current_dir(&self.root)
            .args(["build", "--release", "--lib", "-p", package])
            .status()?;
        if !status.success() {
            return Err(
                format!("cargo build of the FMU binary {package} failed ({status})").into(),
            );
        }
        Ok(self.target.join(format!("release/lib{lib}.so")))
    }
}

#[cfg(test)]
mod tests {
    use super::json_string;

    #[test]
    fn reads_string_fields() {
        let json = r#"{"a":1,"target_directory":"/x/t \"q\"\\y","workspace_root":"/x"}"#;
        assert_eq!(
            json_string(json, "target_directory").unwrap(),
            r#"/x/t "q"\y"#
        );
        assert_eq!(json_string(json, "workspace_root").unwrap(), "/x");
        assert_eq!(json_string(json, "missing"), None);
    }
}
