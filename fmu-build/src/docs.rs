//! An FMU's `documentation/` (its hand-written HTML page under `docs/` with the variable
//! table and the figure filled in), and the committed files generated from the variable
//! declarations (the model descriptions, README.md's variable table), for every FMU alike.

use crate::Result;
use crate::experiment::Results;
use crate::fmus::{Committed, Fmu};
use fmu_interface::fmi2::format_start;
use fmu_interface::{ModelInterface, Quantities};
use std::fmt::Write;
use std::path::Path;

pub fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The variable table of interface `m` as HTML, start values from its defaults.
pub fn variable_table<Q: Quantities>(m: &ModelInterface<Q>) -> String {
    let mut t = String::from(
        "<table>\n<tr><th>name</th><th>causality</th><th>variability</th><th>type</th>\
         <th>unit</th><th>start</th><th>description</th></tr>\n",
    );
    let (params, inputs) = ((m.default_params)(), (m.default_inputs)());
    for v in m.variables {
        let _ = writeln!(
            t,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            v.name,
            v.causality().name(),
            v.variability().name(),
            v.type_name(),
            v.unit.unwrap_or(""),
            html_escape(&format_start(v, &params, &inputs).unwrap_or_default()),
            html_escape(v.description)
        );
    }
    t.push_str("</table>\n");
    t
}

/// A documentation figure: its HTML, and the image file it refers to, if any.
pub struct Figure {
    pub html: String,
    pub file: Option<(&'static str, Vec<u8>)>,
}

/// The note that stands in for the figure before the default experiment has run.
pub fn figure_pending() -> Figure {
    Figure {
        html: "<p>(The figure is drawn from the default experiment by \
               <code>cargo run --release -p fmu-build</code>.)</p>"
            .into(),
        file: None,
    }
}

/// The files of `fmu`'s `documentation/`.
pub fn documentation(
    root: &Path,
    fmu: &Fmu,
    results: Option<&Results>,
) -> Result<Vec<(String, Vec<u8>)>> {
    let template = std::fs::read_to_string(root.join(fmu.page))?;
    let figure = (fmu.figure)(root, results)?;
    for marker in ["<!-- figure -->", "<!-- variables -->"] {
        if !template.contains(marker) {
            return Err(format!("{} has no {marker} marker", fmu.page).into());
        }
    }
    let html = template
        .replace("<!-- figure -->", &figure.html)
        .replace("<!-- variables -->", &(fmu.variable_table)());
    let mut files = vec![("index.html".to_owned(), html.into_bytes())];
    files.extend(figure.file.map(|(name, png)| (name.to_owned(), png)));
    Ok(files)
}

/// `text` with what lies between the markers `begin` and `end` replaced by `table`.
pub fn with_table(text: &str, file: &str, begin: &str, end: &str, table: &str) -> Result<String> {
    let b = text
        .find(begin)
        .ok_or(format!("{file} has no {begin:?} marker"))?;
    let e = text
        .find(end)
        .ok_or(format!("{file} has no {end:?} marker"))?;
    let body = b + begin.len();
    Ok(format!("{}{}{}", &text[..body], table, &text[e..]))
}

/// The end marker of a committed variable table.
const TABLE_END: &str = "<!-- variables:end -->";

/// Every FMU's committed generated files, as they should be: (path, content).
fn committed(root: &Path, fmus: &[&Fmu]) -> Result<Committed> {
    let mut all = Vec::new();
    for fmu in fmus {
        let c = &fmu.committed;
        let doc = std::fs::read_to_string(root.join(c.table_in))?;
        let doc = with_table(
            &doc,
            c.table_in,
            c.table_begin,
            TABLE_END,
            &(c.markdown_table)(),
        )?;
        all.push((c.description, (fmu.description)().xml));
        all.push((c.description3, (fmu.description3)().xml));
        all.push((c.table_in, doc));
    }
    Ok(all)
}

pub fn write_committed(root: &Path, fmus: &[&Fmu]) -> Result<()> {
    for (path, content) in committed(root, fmus)? {
        let path = root.join(path);
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        std::fs::write(&path, content)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

pub fn check_committed(root: &Path, fmus: &[&Fmu]) -> Result<()> {
    let files = committed(root, fmus)?;
    for (path, content) in &files {
        if std::fs::read_to_string(root.join(path)).ok().as_deref() != Some(content.as_str()) {
            return Err(format!(
                "{path} is out of date with the variable declarations; regenerate it with \
                 `cargo run -p fmu-build -- --write-model-description`"
            )
            .into());
        }
    }
    let names: Vec<&str> = files.iter().map(|(p, _)| *p).collect();
    println!("up to date: {}", names.join(", "));
    Ok(())
}
