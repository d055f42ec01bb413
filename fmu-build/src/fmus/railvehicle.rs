//! The RailVehicle FMU (crate `railvehicle`): the whole vehicle, its default experiment the
//! perfect track (docs/vehicle.md section 9, `perfect_track`).

use super::{CommittedFiles, Fmu};
use crate::Result;
use crate::docs::{self, Figure};
use crate::experiment::{Plan, Results};
use crate::plot::{self, Series};
use fmu_interface::markdown::variable_table as markdown_table;
use raildrive_core::glue;
use raildrive_core::vehicle::Vehicle;
use raildrive_core::vehicle::variables::RAILVEHICLE as INTERFACE;
use std::fmt::Write;
use std::path::Path;

pub const RAILVEHICLE: Fmu = Fmu {
    name: "RailVehicle",
    package: "railvehicle",
    lib: "railvehicle",
    // What the crate's railvehicle::model_description{,_fmi3} return.
    description: glue::fmi2_description::<Vehicle>,
    description3: glue::fmi3::fmi3_description::<Vehicle>,
    page: "docs/vehicle.html",
    variable_table: || docs::variable_table(&INTERFACE),
    figure,
    committed: CommittedFiles {
        description: "modelDescription/RailVehicle/modelDescription.xml",
        description3: "modelDescription/RailVehicle/fmi3/modelDescription.xml",
        table_in: "docs/vehicle.md",
        table_begin: "<!-- variables:begin (generated from core/src/vehicle/variables.rs) -->\n",
        markdown_table: || markdown_table(&INTERFACE),
    },
    plan: &PLAN,
    summary,
};

const WHEELS: [&str; 4] = ["A2", "A3", "B2", "B3"];
const LOADS: [&str; 4] = ["A2.P", "A3.P", "B2.P", "B3.P"];
const MOMENTS: [&str; 4] = ["A.M12", "A.M13", "B.M12", "B.M13"];
/// What goes into the vehicle (docs/vehicle.md section 6) ...
const ENERGY_INPUTS: [&str; 3] = ["E_motor", "W_rail", "W_transfer"];
/// ... and where it goes (E_elastic counted from its start value).
const ENERGY_SINKS: [&str; 10] = [
    "E_kinetic",
    "E_elastic",
    "E_potential",
    "E_damping",
    "E_rolling",
    "E_released",
    "A2.W_slip",
    "A3.W_slip",
    "B2.W_slip",
    "B3.W_slip",
];

static PLAN: Plan = Plan {
    instance: "perfect_track",
    recorded: &[
        MOMENTS[0],
        MOMENTS[1],
        MOMENTS[2],
        MOMENTS[3],
        LOADS[0],
        LOADS[1],
        LOADS[2],
        LOADS[3],
        ENERGY_INPUTS[0],
        ENERGY_INPUTS[1],
        ENERGY_INPUTS[2],
        ENERGY_SINKS[0],
        ENERGY_SINKS[1],
        ENERGY_SINKS[2],
        ENERGY_SINKS[3],
        ENERGY_SINKS[4],
        ENERGY_SINKS[5],
        ENERGY_SINKS[6],
        ENERGY_SINKS[7],
        ENERGY_SINKS[8],
        ENERGY_SINKS[9],
    ],
    counters: &[
        "A2.slips",
        "A3.slips",
        "B2.slips",
        "B3.slips",
        "A2.lift_offs",
        "A3.lift_offs",
        "B2.lift_offs",
        "B3.lift_offs",
    ],
    finals: &[
        "A.M12_peak",
        "A.M13_peak",
        "B.M12_peak",
        "B.M13_peak",
        "A2.P_peak",
        "A3.P_peak",
        "B2.P_peak",
        "B3.P_peak",
        "A2.P_min",
        "A3.P_min",
        "B2.P_min",
        "B3.P_min",
        "x",
        "v",
    ],
};

fn kilo(v: &[f64]) -> Vec<f64> {
    v.iter().map(|x| x / 1e3).collect()
}

const COLORS: [&str; 4] = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"];

/// The committed figure of a wheel losing its rail (validation/vehicle_figure.py, drawn from
/// this FMU), embedded as a file.
const LIFT_OFF_FIGURE: &str = "validation/figures/vehicle_lift_off.png";

/// The figure of a wheel losing its rail, when it is committed, and two plots of the default
/// experiment: the four wheel loads and the four branch moments.
fn figure(root: &Path, results: Option<&Results>) -> Result<Figure> {
    let png = root.join(LIFT_OFF_FIGURE);
    let (lift_off, file) = if png.is_file() {
        let html = "<figure><img src=\"vehicle_lift_off.png\" alt=\"a wheel losing its rail\" \
             style=\"max-width:100%\"><figcaption>A wheel losing its rail (this FMU, fmpy, 1 ms \
             steps; the independent reference dashed). Left: the rail under A2 drops 40 mm and \
             comes back 27 cm later; A2 lifts off, and its touch-down load peaks at 4.4 times \
             the static M g / 4 while the unsprung frame bounces. Right: a dip of the same depth \
             with 40 cm ramps rocks the frame onto its diagonal A3-B2 instead (A2 and B3 lift), \
             with gentle touch-downs. Rows: the four wheel loads, the branch moments of drive \
             group A, the slip velocity of A2.</figcaption></figure>\n";
        (html, Some(("vehicle_lift_off.png", std::fs::read(png)?)))
    } else {
        ("", None)
    };
    let Some(r) = results else {
        return Ok(match file {
            Some(file) => Figure {
                html: lift_off.into(),
                file: Some(file),
            },
            None => docs::figure_pending(),
        });
    };
    let plot_of = |names: &[&'static str; 4], y_label: &str| {
        let values: Vec<Vec<f64>> = names.iter().map(|n| kilo(r.series(n))).collect();
        let series: Vec<Series> = names
            .iter()
            .zip(&values)
            .zip(COLORS)
            .map(|((label, values), color)| Series {
                label,
                color,
                values,
            })
            .collect();
        plot::svg(&r.time, &series, "t / s", y_label)
    };
    let loads = plot_of(&LOADS, "wheel load / kN");
    let moments = plot_of(&MOMENTS, "moment / kN.m");
    // Without the run time, so that the same sources give the same archive.
    let summary = docs::html_escape(&summary_of(r, false));
    Ok(Figure {
        html: format!(
            "{lift_off}<figure>{loads}<figcaption>Wheel loads in the default experiment (perfect track, \
             centred load): M g / 4 each at rest; as the vehicle starts, the traction's weight \
             transfer h F_total loads the rear axle (B) and relieves the front one (A), with a \
             pitch oscillation of the frame that dies out; the transfer shrinks as the \
             traction falls with speed.</figcaption></figure>\n\
             <figure>{moments}<figcaption>Branch moments of the two drive groups in the same \
             run: the rigid axles wind up as the unequal radii roll.</figcaption></figure>\n\
             <pre>{summary}</pre>"
        ),
        file,
    })
}

/// The energy balance's residual, largest over the run, relative to the largest energy put
/// in (docs/vehicle.md section 6): what went in less where it went, E_elastic from its start.
fn energy_residual(r: &Results) -> f64 {
    let elastic0 = r.series("E_elastic")[0];
    let (mut worst, mut scale) = (0.0f64, 0.0f64);
    for i in 0..r.time.len() {
        let input: f64 = ENERGY_INPUTS.iter().map(|n| r.series(n)[i]).sum();
        let sinks: f64 = ENERGY_SINKS.iter().map(|n| r.series(n)[i]).sum::<f64>() - elastic0;
        worst = worst.max((input - sinks).abs());
        scale = scale.max(input.abs());
    }
    worst / scale.max(f64::MIN_POSITIVE)
}

/// `j: value` for each wheel, `value` of `name(j)`.
fn per_wheel(f: impl Fn(&str) -> String) -> String {
    WHEELS
        .iter()
        .map(|j| format!("{j} {}", f(j)))
        .collect::<Vec<_>>()
        .join(", ")
}

fn summary(r: &Results) -> String {
    summary_of(r, true)
}

/// The summary, with the run's wall-clock time or without.
fn summary_of(r: &Results, with_time: bool) -> String {
    let mut s = String::new();
    let time = if with_time {
        format!(", run in {:.2} s", r.elapsed.as_secs_f64())
    } else {
        String::new()
    };
    let _ = writeln!(
        s,
        "RailVehicle default experiment ({} s in steps of {} s{time}):",
        r.stop_time, r.step_size
    );
    let _ = writeln!(
        s,
        "  loads at t = 0:      {} kN",
        per_wheel(|j| format!("{:.2}", r.series(&format!("{j}.P"))[0] / 1e3))
    );
    let _ = writeln!(
        s,
        "  load range:          {} kN",
        per_wheel(|j| format!(
            "{:.2}..{:.2}",
            r.last(&format!("{j}.P_min")) / 1e3,
            r.last(&format!("{j}.P_peak")) / 1e3
        ))
    );
    let count = |kind: &str| -> (i32, String) {
        let total = WHEELS
            .iter()
            .map(|j| r.final_count(&format!("{j}.{kind}")))
            .sum();
        let each = per_wheel(|j| r.final_count(&format!("{j}.{kind}")).to_string());
        (total, each)
    };
    let (lift_offs, each) = count("lift_offs");
    let _ = writeln!(s, "  lift-offs:           {lift_offs} ({each})");
    let (slips, each) = count("slips");
    let _ = writeln!(
        s,
        "  slips:               {slips} ({each}); {} mode changes logged",
        r.events.len()
    );
    let _ = writeln!(
        s,
        "  peak branch moments: A.M12 {:.2}, A.M13 {:.2}, B.M12 {:.2}, B.M13 {:.2} kN.m",
        r.last("A.M12_peak") / 1e3,
        r.last("A.M13_peak") / 1e3,
        r.last("B.M12_peak") / 1e3,
        r.last("B.M13_peak") / 1e3
    );
    let e_motor = r.series("E_motor").last().copied().unwrap_or(0.0);
    let _ = writeln!(
        s,
        "  motor energy:        {:.1} kJ (energy balance residual {:.1e} relative)",
        e_motor / 1e3,
        energy_residual(r)
    );
    let _ = writeln!(
        s,
        "  at t = {} s:           x = {:.3} m, v = {:.4} m/s",
        r.stop_time,
        r.last("x"),
        r.last("v")
    );
    s
}
