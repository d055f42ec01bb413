//! The RailDrive FMU (crate `raildrive` at the workspace root): the paper case.

use super::{CommittedFiles, Fmu};
use crate::Result;
use crate::docs::{self, Figure};
use crate::experiment::{Plan, Results};
use crate::plot::{self, Series};
use fmu_interface::markdown::variable_table as markdown_table;
use raildrive_core::glue;
use raildrive_core::model::Drive;
use raildrive_core::model::variables::RAILDRIVE as INTERFACE;
use std::fmt::Write;
use std::path::Path;

pub const RAILDRIVE: Fmu = Fmu {
    name: "RailDrive",
    package: "raildrive",
    lib: "raildrive",
    // What the crate's raildrive::model_description{,_fmi3} return.
    description: glue::fmi2_description::<Drive>,
    description3: glue::fmi3::fmi3_description::<Drive>,
    page: "docs/model.html",
    variable_table: || docs::variable_table(&INTERFACE),
    figure,
    committed: CommittedFiles {
        description: "modelDescription/modelDescription.xml",
        description3: "modelDescription/fmi3/modelDescription.xml",
        table_in: "README.md",
        table_begin: "<!-- variables:begin (generated from core/src/model/variables.rs) -->\n",
        markdown_table: || markdown_table(&INTERFACE),
    },
    plan: &PLAN,
    summary,
};

/// Where the motor's work goes: the stores and losses of the energy balance.
const ENERGY_SINKS: [&str; 6] = [
    "E_kinetic",
    "E_elastic",
    "E_damping",
    "E_rolling",
    "W_slip_2",
    "W_slip_3",
];

static PLAN: Plan = Plan {
    instance: "paper_case",
    recorded: &["M12", "M13"],
    counters: &["slips_2", "slips_3"],
    finals: &[
        "M12_peak",
        "M13_peak",
        "E_motor",
        ENERGY_SINKS[0],
        ENERGY_SINKS[1],
        ENERGY_SINKS[2],
        ENERGY_SINKS[3],
        ENERGY_SINKS[4],
        ENERGY_SINKS[5],
        "x",
        "v",
        "w1",
    ],
};

/// The figure another part of the project produces from the validation runs, if it is there.
const PAPER_FIGURE: &str = "validation/figures/figure3.png";

/// The figure section: the project's figure if it exists, else a plot of the run, else a note.
fn figure(root: &Path, results: Option<&Results>) -> Result<Figure> {
    let caption = "Branch moments M12, M13 of the rigid axle in the paper case (default \
                   experiment): wind-up while both wheels roll, a slip, and again.";
    let png = root.join(PAPER_FIGURE);
    if png.is_file() {
        let html = "<figure><img src=\"figure3.png\" alt=\"paper case\" style=\"max-width:100%\">\
             <figcaption>The paper's Figure 3 reproduced with this FMU (paper case, 0..60 s): \
             branch moments M12, M13 and contact-point velocity v20 of the rigid axle; M12 with \
             the ideal differential.</figcaption></figure>"
            .to_string();
        return Ok(Figure {
            html,
            file: Some(("figure3.png", std::fs::read(png)?)),
        });
    }
    let Some(r) = results else {
        return Ok(docs::figure_pending());
    };
    let kilo = |v: &[f64]| v.iter().map(|x| x / 1e3).collect::<Vec<_>>();
    let (m12, m13) = (kilo(r.series("M12")), kilo(r.series("M13")));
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
    let summary = docs::html_escape(&summary(r));
    Ok(Figure {
        html: format!(
            "<figure>{svg}<figcaption>{caption}</figcaption></figure>\n<pre>{summary}</pre>"
        ),
        file: None,
    })
}

/// E_motor minus every energy it went into: zero to solver tolerance.
fn energy_residual(r: &Results) -> f64 {
    r.last("E_motor") - ENERGY_SINKS.iter().map(|n| r.last(n)).sum::<f64>()
}

/// The first communication step in which a slip counter rose: (end time, wheel), wheel 2
/// first on a tie.
fn first_slip(r: &Results) -> Option<(f64, u32)> {
    [(r.first_rise("slips_2"), 2), (r.first_rise("slips_3"), 3)]
        .into_iter()
        .filter_map(|(t, wheel)| t.map(|t| (t, wheel)))
        .min_by(|a, b| a.0.total_cmp(&b.0))
}

fn summary(r: &Results) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "paper case (default experiment, {} s in steps of {} s, run in {:.2} s):",
        r.stop_time,
        r.step_size,
        r.elapsed.as_secs_f64()
    );
    match (first_slip(r), r.first_event("contact stick ->")) {
        (_, Some(event)) => {
            let _ = writeln!(s, "  first slip:          {event}");
        }
        (Some((t, wheel)), None) => {
            let _ = writeln!(
                s,
                "  first slip:          wheel {wheel}, in the step ending at t = {t} s"
            );
        }
        (None, _) => s.push_str("  first slip:          none\n"),
    }
    let slips = [r.final_count("slips_2"), r.final_count("slips_3")];
    let _ = writeln!(
        s,
        "  slips:               {} (wheel 2: {}, wheel 3: {}); {} mode events logged",
        slips[0] + slips[1],
        slips[0],
        slips[1],
        r.events.len()
    );
    let _ = writeln!(
        s,
        "  peak branch moments: M12 {:.2} kN.m, M13 {:.2} kN.m",
        r.last("M12_peak") / 1e3,
        r.last("M13_peak") / 1e3
    );
    let e_motor = r.last("E_motor");
    let _ = writeln!(
        s,
        "  motor energy:        {:.1} kJ (energy balance residual {:.1e} relative)",
        e_motor / 1e3,
        energy_residual(r) / e_motor
    );
    let _ = writeln!(
        s,
        "  at t = {} s:          x = {:.2} m, v = {:.4} m/s, w1 = {:.4} rad/s",
        r.stop_time,
        r.last("x"),
        r.last("v"),
        r.last("w1")
    );
    s
}
