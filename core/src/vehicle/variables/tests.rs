//! The declared dependencies against the model: in every mode the reference's cases visit,
//! each state and input moved, which derivatives and outputs follow.

use super::*;
use crate::boundary::Model as _;
use crate::vehicle::cases::visited;
use crate::vehicle::probe::directions;
use crate::vehicle::rhs::DIM;
use fmu_interface::Access;

/// Relative step of the moves, in units of each direction's scale. Within a mode the
/// derivatives and the outputs are at most quadratic in the state and inputs (but the rail
/// forces at rest, shared as N / Dk), so any step works; a large one keeps rounding far
/// below the changes.
const STEP: f64 = 1e-3;

/// A change counts as a dependency seen when it exceeds this fraction of the largest change
/// of the same derivative or output along any direction in any visited state (rounding in a
/// sum whose terms cancel, kv d d' - kv d d' say, stays below 1e-12 of it).
const SEEN: f64 = 1e-9;

/// For each row (a derivative or an output) and each direction: whether the row moved at all
/// in some visited state, and the largest change per unit step seen.
struct Pattern {
    moved: Vec<Vec<bool>>,
    size: Vec<Vec<f64>>,
}

impl Pattern {
    fn new(rows: usize, cols: usize) -> Pattern {
        Pattern {
            moved: vec![vec![false; cols]; rows],
            size: vec![vec![0.0; cols]; rows],
        }
    }

    fn add(&mut self, row: usize, col: usize, at: f64, plus: f64, minus: f64) {
        self.moved[row][col] |= plus != at || minus != at;
        let change = (plus - minus).abs() / (2.0 * STEP);
        self.size[row][col] = self.size[row][col].max(change);
    }

    /// The directions row `row` moved along (`moved`) and those it changed along by more
    /// than [`SEEN`] of its largest change (`seen`).
    fn of(&self, row: usize, names: &[&'static str]) -> (Vec<&'static str>, Vec<&'static str>) {
        let largest = self.size[row].iter().fold(0.0f64, |m, &x| m.max(x));
        let pick = |keep: &dyn Fn(usize) -> bool| -> Vec<&'static str> {
            let mut v: Vec<_> = (0..names.len())
                .filter(|&c| keep(c))
                .map(|c| names[c])
                .collect();
            v.sort_unstable();
            v
        };
        (
            pick(&|c| self.moved[row][c]),
            pick(&|c| self.size[row][c] > SEEN * largest),
        )
    }
}

/// Compares a row's declared dependencies with what the model showed: a direction it
/// changed along that is not declared is missing; a declared one never seen is an
/// over-approximation unless `unseen` lists it (a dependency the cases cannot show).
/// Moves at the level of rounding only (`moved` but not `seen`) must be declared or be
/// rounding: they are reported if they are neither.
fn check(
    name: &str,
    declared: &[&str],
    (moved, seen): (Vec<&str>, Vec<&str>),
    unseen: &[&str],
    wrong: &mut Vec<String>,
) {
    let missing: Vec<_> = seen.iter().filter(|n| !declared.contains(n)).collect();
    let over: Vec<_> = declared
        .iter()
        .filter(|n| !seen.contains(n) && !unseen.contains(n))
        .collect();
    let stale: Vec<_> = unseen.iter().filter(|n| seen.contains(n)).collect();
    let rounding: Vec<_> = moved
        .iter()
        .filter(|n| !seen.contains(n) && !declared.contains(n))
        .collect();
    if !(missing.is_empty() && over.is_empty() && stale.is_empty()) {
        wrong.push(format!(
            "{name}: missing {missing:?}, declared but never seen {over:?}, listed as unseen \
             but seen {stale:?} (moved by rounding only: {rounding:?})"
        ));
    }
}

/// The declared dependencies of derivatives and outputs the seven cases cannot show, with the
/// reason: each holds in a mode or for parameters or a track the cases do not visit.
const UNSEEN: &[(&str, &[&str])] = &[
    // delta' = (c13 q3 - c12 q2 + b13 (w1 - w3) - b12 (w1 - w2)) / (b12 + b13): w1 cancels
    // with equal branch damping, as in every case.
    ("der(A.delta)", &["A.w1"]),
    ("der(B.delta)", &["B.w1"]),
    // The heave takes the traction's pitch moment only with cx != 0 (z'' = G.q'' - cx sx''
    // - cy sy''): in offcentre_differential, where only the right wheels slip.
    ("der(z_rate)", &["A2.f0", "B2.f0"]),
    // kv d d' - kv d d' cancels in the track damping's power P d' - kv d d' = dv d'^2 but
    // where the clamp holds a load at zero within 1e-6 N of its lift-off (-kv d d'), a band
    // no sample of the cases falls in.
    (
        "der(E_damping_track)",
        &["z", "sx", "sy", "A2.zr", "A3.zr", "B2.zr", "B3.zr"],
    ),
    // The right rails have no profile in the cases (dip_left's dip is under the left rail)
    // and no rail rises under A3: its load does not move with x and its rail does no work.
    ("der(A3.W_slip)", &["x"]),
    ("der(B3.W_slip)", &["x"]),
    ("der(W_rail)", &["A3.zr"]),
    // For the same reason a right wheel's load takes neither x nor v (the profile's slope
    // times v is its rail's rate).
    ("A3.P", &["x", "v"]),
    ("B3.P", &["x", "v"]),
];

fn unseen(name: &str) -> &'static [&'static str] {
    UNSEEN
        .iter()
        .find(|(n, _)| *n == name)
        .map_or(&[], |(_, deps)| deps)
}

/// Every derivative's `depends_on` is exactly the states and inputs it changes with in the
/// modes the seven cases visit (the start, right after every decision, every 10 ms), but
/// the few of [`UNSEEN`]. Measured: a dependency changes its derivative by 1e-5 of the
/// derivative's largest change at least, rounding (where a dependency cancels) by 6e-14 at
/// most.
#[test]
fn the_derivatives_depend_on_what_they_declare() {
    let dirs = directions();
    let names: Vec<_> = dirs.iter().map(|d| d.name).collect();
    let mut pattern = Pattern::new(DIM, dirs.len());
    for (_, v) in visited() {
        let at = v.exchange_derivatives();
        for (c, d) in dirs.iter().enumerate() {
            let (plus, minus) = (d.rates(v, STEP), d.rates(v, -STEP));
            for k in 0..DIM {
                pattern.add(k, c, at[k], plus[k], minus[k]);
            }
        }
    }
    let mut wrong = Vec::new();
    for (k, &(_, der)) in RAILVEHICLE.continuous_states().iter().enumerate() {
        let v = &RAILVEHICLE.variables[der as usize];
        check(
            v.name,
            v.depends_on,
            pattern.of(k, &names),
            unseen(v.name),
            &mut wrong,
        );
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// The Real outputs declared on all knowns: what the run so far gives, not the present
/// state and inputs.
const HISTORY: &[&str] = &[
    // The running maxima and minima over the internal solution.
    "A.M12_peak",
    "A.M13_peak",
    "B.M12_peak",
    "B.M13_peak",
    "A2.P_peak",
    "A2.P_min",
    "A3.P_peak",
    "A3.P_min",
    "B2.P_peak",
    "B2.P_min",
    "B3.P_peak",
    "B3.P_min",
    // The track spring energy released at the lift-offs so far, less that taken up at the
    // touch-downs: the event loop's tally.
    "E_released",
];

/// Every Real output's `depends_on` is exactly the states and inputs it changes with in the
/// modes the seven cases visit (as the derivatives'), but the few of [`UNSEEN`]; those of
/// [`HISTORY`], and they only, are declared on all knowns, with nothing in `depends_on`, and
/// move with none of them; so are the modes, contacts, counters and the rest flag (discrete
/// states of the event loop). Measured: a dependency changes its output by 4.7e-6 of the
/// output's largest change at least (B2.F along A3.zr_rate); no output moves along an
/// undeclared direction, not even by rounding.
#[test]
fn the_outputs_depend_on_what_they_declare() {
    let dirs = directions();
    let names: Vec<_> = dirs.iter().map(|d| d.name).collect();
    let outputs: Vec<(usize, &V)> = RAILVEHICLE
        .variables
        .iter()
        .filter_map(|v| match v.access {
            Access::Output(s) => Some((s, v)),
            _ => None,
        })
        .collect();
    let mut pattern = Pattern::new(outputs.len(), dirs.len());
    for (_, v) in visited() {
        let at = v.reals();
        for (c, d) in dirs.iter().enumerate() {
            let (plus, minus) = (d.moved(v, STEP).reals(), d.moved(v, -STEP).reals());
            for (row, &(s, _)) in outputs.iter().enumerate() {
                pattern.add(row, c, at[s], plus[s], minus[s]);
            }
        }
    }
    let mut wrong = Vec::new();
    for (row, (_, v)) in outputs.iter().enumerate() {
        if v.on_all_knowns {
            let (moved, _) = pattern.of(row, &names);
            if !(HISTORY.contains(&v.name) && v.depends_on.is_empty() && moved.is_empty()) {
                wrong.push(format!("{}: on all knowns, moved with {moved:?}", v.name));
            }
        } else {
            check(
                v.name,
                v.depends_on,
                pattern.of(row, &names),
                unseen(v.name),
                &mut wrong,
            );
        }
    }
    let on_all: Vec<_> = outputs
        .iter()
        .filter(|(_, v)| v.on_all_knowns)
        .map(|(_, v)| v.name)
        .collect();
    if on_all != HISTORY {
        wrong.push(format!(
            "on all knowns: {on_all:?}, the history outputs {HISTORY:?}"
        ));
    }
    for v in RAILVEHICLE.variables {
        let discrete = matches!(
            v.access,
            Access::IntegerOutput(_) | Access::BooleanOutput(_)
        );
        if discrete && !v.on_all_knowns {
            wrong.push(format!("{}: a discrete output, not on all knowns", v.name));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
