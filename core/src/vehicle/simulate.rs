//! A plain event-exact run of the vehicle from its static start (docs/vehicle.md sections 4
//! and 5) with inputs that ramp from t = 0: what the `Model` implementation will build on
//! (it adds the communication points, the outputs, the peaks and the FMU state). Every
//! switching function is checked at the end of each step and at four points inside it
//! (the step is bounded to [`MAX_STEP`]); the first crossing is located on the dense output
//! and decided ([`decide`]), with every function of the old mode already negative at that
//! instant decided in turn (simultaneous events), bounded by [`MAX_EVENTS_AT_ONCE`].

use super::decision::{Fired, Unsettled, decide, project};
use super::forces::{VehicleMode, WheelMode};
use super::frame::CannotRest;
use super::rhs::{DIM, Segment, Vector, ix};
use super::support::RailUnder;
use super::switching::{AXLES, COUNT, switching};
use crate::solver::{
    Attempt, Controller, Dense, Rhs as _, Tolerance, bracket_crossing, initial_step,
};

/// The largest internal step, s (the reference's bound).
pub const MAX_STEP: f64 = 2e-3;
/// Decisions at one instant before a run gives up (the modes chatter).
pub const MAX_EVENTS_AT_ONCE: usize = 32;
/// Inner points of a step where the switching functions are checked.
const INNER: [f64; 4] = [0.2, 0.4, 0.6, 0.8];

/// A change of the mode at `time`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModeChange {
    pub time: f64,
    pub old: VehicleMode,
    pub new: VehicleMode,
}

/// Why a run stopped short.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RunError {
    CannotRest(CannotRest),
    Unsettled { time: f64, why: Unsettled },
    Chattering { time: f64 },
    StepSizeUnderflow { time: f64 },
}

/// The end of a run: its state, mode and every mode change on the way.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// The state at the start (the static rest) and at the end.
    pub start: Vector,
    pub y: Vector,
    pub mode: VehicleMode,
    pub changes: Vec<ModeChange>,
    /// E_released of section 6: the track springs' energy at the lift-offs less the same
    /// at the touch-downs, J.
    pub released: f64,
}

/// What a run records at its decisions.
struct Record {
    changes: Vec<ModeChange>,
    released: f64,
}

/// Runs `seg` (its mode and axle intervals are replaced by the start's) from its static
/// start at t = 0 to `t_end` with relative tolerance `rtol`.
pub fn run(seg: &Segment, t_end: f64, rtol: f64) -> Result<Run, RunError> {
    let frame = seg.frame;
    let u0 = seg.inputs_at(0.0);
    let axle0 = [
        seg.track.interval(frame.rows[0][1], 1),
        seg.track.interval(frame.rows[2][1], 1),
    ];
    let support: [f64; 4] = std::array::from_fn(|j| {
        let rail = RailUnder::of_wheel(
            frame,
            seg.track,
            j,
            axle0[j / 2],
            (0.0, 0.0),
            (u0.zr[j], 0.0),
        );
        rail.height + frame.params.e[j]
    });
    let rest = frame.rest(&support).map_err(RunError::CannotRest)?;
    let mut y = [0.0; DIM];
    y[ix::Q..ix::Q + 3].copy_from_slice(&rest.q);
    let held = |on: bool| WheelMode { on, c: 0, s: 0 };
    let mut seg = Segment {
        mode: VehicleMode {
            wheels: rest.contact.map(held),
            veh: 0,
        },
        axle: axle0,
        ..*seg
    };
    let mut record = Record {
        changes: Vec::new(),
        released: 0.0,
    };
    let mut t = 0.0;
    let start = y;
    settle(&mut seg, None, t, &mut y, &mut record)?;
    let tol = tolerance(rtol);
    let mut step: Option<Controller> = None;
    while t < t_end {
        let mut f = [0.0; DIM];
        seg.eval(t, &y, &mut f);
        let h_max = MAX_STEP.min(t_end - t);
        let mut ctrl =
            step.unwrap_or_else(|| Controller::new(initial_step(&seg, &tol, t, &y, &f, h_max)));
        let h0 = switching(&seg, &y, &seg.evaluate(t, &y));
        let (dense, fired) = loop {
            if ctrl.h < 1e-14 * t.abs().max(1.0) {
                return Err(RunError::StepSizeUnderflow { time: t });
            }
            let dense = match ctrl.attempt(&seg, &tol, t, &y, &f, h_max.min(t_end - t)) {
                Attempt::Rejected => continue,
                Attempt::Accepted { dense, .. } => dense,
            };
            break (dense, first_crossing(&seg, &dense, &h0));
        };
        match fired {
            None => {
                t = dense.t1();
                y = dense.end();
                step = Some(ctrl);
            }
            Some((theta, slot)) => {
                t = dense.t0 + theta * dense.h;
                dense.eval(theta, &mut y);
                let what = Fired::of_slot(&seg.mode, slot);
                settle(&mut seg, Some(what), t, &mut y, &mut record)?;
                step = None;
            }
        }
    }
    Ok(Run {
        start,
        y,
        mode: seg.mode,
        changes: record.changes,
        released: record.released,
    })
}

/// The first slot whose function crosses zero on `dense` (non-negative at its start, `h0`,
/// negative at an inner point or the end), located to 1e-12 s: (theta just past it, slot).
fn first_crossing(seg: &Segment, dense: &Dense<DIM>, h0: &[f64; COUNT]) -> Option<(f64, usize)> {
    let at = |theta: f64| {
        let mut y = [0.0; DIM];
        dense.eval(theta, &mut y);
        if theta == 1.0 {
            y = dense.end();
        }
        switching(seg, &y, &seg.evaluate(dense.t0 + theta * dense.h, &y))
    };
    let mut lo = (0.0, *h0);
    for theta in INNER.into_iter().chain([1.0]) {
        let h = at(theta);
        let crossed = (0..COUNT).filter(|&k| lo.1[k] >= 0.0 && h[k] < 0.0);
        let tol = 1e-12 * dense.t0.abs().max(1.0) / dense.h;
        let first = crossed
            .map(|k| {
                let (_, hi) = bracket_crossing(|th| at(th)[k], lo.0, lo.1[k], theta, h[k], tol);
                (hi, k)
            })
            .min_by(|a, b| a.0.total_cmp(&b.0));
        if first.is_some() {
            return first;
        }
        lo = (theta, h);
    }
    None
}

/// Decides the mode at (t, y) after `fired`, then every function of the old mode still
/// negative in the new one, in turn; projects and records the changes.
fn settle(
    seg: &mut Segment,
    fired: Option<Fired>,
    t: f64,
    y: &mut Vector,
    record: &mut Record,
) -> Result<(), RunError> {
    let mut next = fired;
    let at_stop = seg.evaluate(t, y);
    let old_h = switching(seg, y, &at_stop);
    let kv = seg.frame.params.kv;
    for _ in 0..MAX_EVENTS_AT_ONCE {
        let old = seg.mode;
        let new = decide(seg, next, t, y).map_err(|why| RunError::Unsettled { time: t, why })?;
        project(seg, &old, &new, next, y);
        if let Some(Fired::Knot(a)) = next {
            let s_axle = y[ix::X] + seg.frame.rows[2 * a][1];
            let dir = if y[ix::V] < 0.0 { -1 } else { 1 };
            seg.axle[a] = seg.track.interval(s_axle, dir);
        }
        seg.mode = new;
        if new != old {
            record.changes.push(ModeChange { time: t, old, new });
        }
        // The track spring's energy kv d^2 / 2 leaves at a lift-off (section 6) and, with
        // the opposite sign, appears at a touch-down (d is the frame's: the projection
        // leaves it).
        for (j, (o, n)) in old.wheels.iter().zip(&new.wheels).enumerate() {
            let spring = 0.5 * kv * at_stop.support.d[j] * at_stop.support.d[j];
            match (o.on, n.on) {
                (true, false) => record.released += spring,
                (false, true) => record.released -= spring,
                _ => {}
            }
        }
        let h = switching(seg, y, &seg.evaluate(t, y));
        let pending = (0..COUNT).find(|&k| {
            h[k] < 0.0
                && (k >= AXLES || old_h[k] < 0.0 || next.is_none())
                && Fired::of_slot(&new, k) == Fired::of_slot(&old, k)
        });
        match pending {
            None => return Ok(()),
            Some(k) => next = Some(Fired::of_slot(&new, k)),
        }
    }
    Err(RunError::Chattering { time: t })
}

/// Error weights: the dynamic states controlled with absolute tolerances rtol times a
/// scale (twists 0.01 rad, speeds 1, frame 1 mm and 1 cm/s); angles, the position and the
/// energy integrals are quadratures and left out.
fn tolerance(rtol: f64) -> Tolerance<DIM> {
    let mut atol = [0.0; DIM];
    let mut controlled = [false; DIM];
    let mut set = |i: usize, scale: f64| {
        atol[i] = rtol * scale;
        controlled[i] = true;
    };
    for g in 0..2 {
        let o = ix::GROUP * g;
        for (i, scale) in [
            (ix::W1, 1.0),
            (ix::Q2, 0.01),
            (ix::W2, 1.0),
            (ix::Q3, 0.01),
            (ix::W3, 1.0),
            (ix::DELTA, 0.01),
        ] {
            set(o + i, scale);
        }
    }
    set(ix::V, 1.0);
    for k in 0..3 {
        set(ix::Q + k, 1e-3);
        set(ix::DQ + k, 1e-2);
    }
    Tolerance {
        rtol,
        atol,
        controlled,
    }
}

#[cfg(test)]
mod tests;
