//! The FMU's `documentation/` (the hand-written `docs/model.html` with the variable table and
//! the figure of the paper case filled in), and the committed files generated from the
//! variable table: `modelDescription/modelDescription.xml` and README.md's variable table.

use crate::Result;
use crate::experiment::Results;
use crate::plot::{self, Series};
use fmu_interface::fmi2::format_start;
use fmu_interface::markdown::variable_table as markdown_table;
use raildrive::model::variables::RAILDRIVE;
use raildrive::model::{Inputs, Params};
use std::fmt::Write;
use std::path::Path;

/// The figure another part of the project produces from the validation runs, if it is there.
const PAPER_FIGURE: &str = "validation/figures/figure3.png";
const COMMITTED_DESCRIPTION: &str = "modelDescription/modelDescription.xml";
const COMMITTED_DESCRIPTION_FMI3: &str = "modelDescription/fmi3/modelDescription.xml";
const README: &str = "README.md";
const TABLE_BEGIN: &str = "<!-- variables:begin (generated from core/src/model/variables.rs) -->\n";
const TABLE_END: &str = "<!-- variables:end -->";

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn variable_table() -> String {
    let mut t = String::from(
        "<table>\n<tr><th>name</th><th>causality</th><th>variability</th><th>type</th>\
         <th>unit</th><th>start</th><th>description</th></tr>\n",
    );
    let (params, inputs) = (Params::default(), Inputs::default());
    for v in RAILDRIVE.variables {
        let _ = writeln!(
            t,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            v.name,
            v.causality().name(),
            v.variability().name(),
            v.type_name(),
            v.unit.unwrap_or(""),
            format_start(v, &params, &inputs).unwrap_or_default(),
            html_escape(v.description)
        );
    }
    t.push_str("</table>\n");
    t
}

/// The figure section: the project's figure if it exists, else a plot of the run, else a note.
fn figure(root: &Path, results: Option<&Results>) -> Result<(String, Option<Vec<u8>>)> {
    let caption = "Branch moments M12, M13 of the rigid axle in the paper case (default \
                   experiment): wind-up while both wheels roll, a slip, and again.";
    let png = root.join(PAPER_FIGURE);
    if png.is_file() {
        let html = "<figure><img src=\"figure3.png\" alt=\"paper case\" style=\"max-width:100%\">\
             <figcaption>The paper's Figure 3 reproduced with this FMU (paper case, 0..60 s): \
             branch moments M12, M13 and contact-point velocity v20 of the rigid axle; M12 with \
             the ideal differential.</figcaption></figure>"
            .to_string();
        return Ok((html, Some(std::fs::read(png)?)));
    }
    let Some(r) = results else {
        let note = "<p>(The figure is drawn from the default experiment by \
                    <code>cargo run --release -p fmu-build</code>.)</p>";
        return Ok((note.into(), None));
    };
    let kilo = |v: &[f64]| v.iter().map(|x| x / 1e3).collect::<Vec<_>>();
    let (m12, m13) = (kilo(&r.m12), kilo(&r.m13));
    let svg = plot::svg(
        &r.time,
        &[
            Series {
                label: "M12",
                color: "#1f77b4",
                values: &m12,
            },
            Series {
                label: "M13",
                color: "#d62728",
                values: &m13,
            },
        ],
        "t / s",
        "moment / kN.m",
    );
    let summary = html_escape(&r.summary());
    Ok((
        format!("<figure>{svg}<figcaption>{caption}</figcaption></figure>\n<pre>{summary}</pre>"),
        None,
    ))
}

/// The files of `documentation/`.
pub fn documentation(root: &Path, results: Option<&Results>) -> Result<Vec<(String, Vec<u8>)>> {
    let template = std::fs::read_to_string(root.join("docs/model.html"))?;
    let (figure, png) = figure(root, results)?;
    let html = template
        .replace("<!-- figure -->", &figure)
        .replace("<!-- variables -->", &variable_table());
    let mut files = vec![("index.html".to_owned(), html.into_bytes())];
    files.extend(png.map(|p| ("figure3.png".to_owned(), p)));
    Ok(files)
}

/// README.md with its variable table replaced by the generated one.
fn readme_with_table(readme: &str) -> Result<String> {
    let begin = readme
        .find(TABLE_BEGIN)
        .ok_or(format!("{README} has no {TABLE_BEGIN:?} marker"))?;
    let end = readme
        .find(TABLE_END)
        .ok_or(format!("{README} has no {TABLE_END:?} marker"))?;
    let body = begin + TABLE_BEGIN.len();
    Ok(format!(
        "{}{}{}",
        &readme[..body],
        markdown_table(&RAILDRIVE),
        &readme[end..]
    ))
}

/// The committed files generated from the table, as they should be: (path, content).
fn committed(root: &Path) -> Result<[(&'static str, String); 3]> {
    let readme = readme_with_table(&std::fs::read_to_string(root.join(README))?)?;
    Ok([
        (COMMITTED_DESCRIPTION, raildrive::model_description().xml),
        (
            COMMITTED_DESCRIPTION_FMI3,
            raildrive::model_description_fmi3().xml,
        ),
        (README, readme),
    ])
}

pub fn write_committed(root: &Path) -> Result<()> {
    for (path, content) in committed(root)? {
        let path = root.join(path);
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir)?;
        }
        std::fs::write(&path, content)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

pub fn check_committed(root: &Path) -> Result<()> {
    for (path, content) in committed(root)? {
        if std::fs::read_to_string(root.join(path)).ok().as_deref() != Some(content.as_str()) {
            return Err(format!(
                "{path} is out of date with the variable declarations (core/src/model/variables.rs); regenerate it with \
                 `cargo run -p fmu-build -- --write-model-description`"
            )
            .into());
        }
    }
    println!(
        "{COMMITTED_DESCRIPTION}, {COMMITTED_DESCRIPTION_FMI3} and {README}'s variable table are \
         up to date"
    );
    Ok(())
}
