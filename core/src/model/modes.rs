//! The consistent choice of element modes after an event (docs/model.md §4).
//!
//! The elements that can change are those at zero velocity: the ones that were stuck and the
//! ones whose switching function fired. Each of them may be stuck or slide either way; every
//! other element keeps sliding in the direction it moves. A candidate assignment is
//! consistent when every stuck element's reaction is within its static limit and every
//! element that starts sliding from zero accelerates in its assumed direction. An element
//! whose stuck limit was exceeded (it fired) slides in the relieving direction d = -sign(λ)
//! by the trend that fired it, without a re-check on the limit itself (docs/model.md §9).
//!
//! Among the consistent candidates we take the one that changes the fewest elements whose
//! function did not fire, then the one closest to the natural flip of the fired ones
//! (stuck -> slide in the relieving direction, sliding -> stuck). This is the fixed point of
//! docs/model.md's flip-and-re-solve iteration when that iteration settles, and its documented
//! fallback (the enumeration of all assignments) when it does not; at most 3^4 = 81
//! small solves per event.

use super::dynamics::{Eval, Mode, ModeSystem, Modes, Vector, evaluate, project};
use super::inputs::Inputs;
use super::params::Params;

/// The outcome of a mode decision.
pub(crate) struct Decision {
    pub sys: ModeSystem,
    pub eval: Eval,
}

/// Decides the new modes at an event. `old_eval` is the evaluation at the event point in the
/// old modes (it gives the relieving direction of fired stuck elements); `y` is projected
/// in place onto the at-zero constraints.
pub(crate) fn decide(
    p: &Params,
    u: &Inputs,
    y: &mut Vector,
    old: &Modes,
    old_eval: &Eval,
    fired: [bool; 4],
) -> Decision {
    let natural: Modes = std::array::from_fn(|e| match (fired[e], old[e]) {
        (false, m) => m,
        (true, Mode::Stuck) => Mode::sliding(-old_eval.lam[e]),
        (true, _) => Mode::Stuck,
    });
    let at_zero: [bool; 4] = std::array::from_fn(|e| fired[e] || old[e] == Mode::Stuck);
    project(p, at_zero, y);

    let mut free = [0usize; 4];
    let mut n_free = 0;
    for e in (0..4).filter(|&e| at_zero[e]) {
        free[n_free] = e;
        n_free += 1;
    }
    let free = &free[..n_free];
    let mut best: Option<((u32, u32), ModeSystem, Eval)> = None;
    let options = [Mode::Stuck, Mode::Pos, Mode::Neg];
    let count = 3usize.pow(n_free as u32);
    for code in 0..count {
        let mut modes = *old;
        let mut c = code;
        for &e in free {
            modes[e] = options[c % 3];
            c /= 3;
        }
        let cost = (
            (0..4).filter(|&e| !fired[e] && modes[e] != old[e]).count() as u32,
            (0..4)
                .filter(|&e| fired[e] && modes[e] != natural[e])
                .count() as u32,
        );
        if best.as_ref().is_some_and(|(b, _, _)| *b <= cost) {
            continue;
        }
        let sys = ModeSystem::new(p, modes);
        let ev = evaluate(p, &sys, y, u);
        let ok = (0..4).all(|e| match modes[e] {
            Mode::Stuck => ev.lam[e].abs() <= ev.limits.stat[e],
            m if at_zero[e] => {
                let relieving = fired[e] && old[e] == Mode::Stuck && m == natural[e];
                relieving || m.dir() * ev.g_dot(p, e) > 0.0
            }
            m => m.dir() * ev.g[e] > 0.0,
        });
        if ok {
            best = Some((cost, sys, ev));
        }
    }
    match best {
        Some((_, sys, eval)) => Decision { sys, eval },
        // No consistent assignment (only at a numerical tie): take the natural flip; if it
        // fires again at once, the caller's guard on repeated events at one instant stops.
        None => {
            let sys = ModeSystem::new(p, natural);
            let eval = evaluate(p, &sys, y, u);
            Decision { sys, eval }
        }
    }
}
