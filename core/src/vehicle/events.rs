//! The pieces of the vehicle's event-exact integration (docs/vehicle.md sections 4 and 5),
//! which the event loop of [`super::Vehicle`] and its Model Exchange share: the static start,
//! the step bound [`MAX_STEP`] and the error weights, the location of the first crossing
//! (every switching function is checked at the end of each step and at four points inside
//! it, the crossing located on the dense output), and the decision at an instant
//! ([`decide`], with every function of the old mode already negative at that instant decided
//! in turn: simultaneous events, bounded by [`MAX_EVENTS_AT_ONCE`]) with what it books.

use super::decision::{Fired, Unsettled, decide, project};
use super::forces::{VehicleMode, WheelMode};
use super::frame::CannotRest;
use super::rhs::{DIM, Segment, Vector, ix};
use super::support::RailUnder;
use super::switching::{AXLES, COUNT, switching};
use crate::solver::{Dense, Tolerance, bracket_crossing};
use serde::{Deserialize, Serialize};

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

/// "t = 1.2312 s: B3 contact 0 -> -1, B3 lift-off": each wheel's changes (contact,
/// lift-off, touch-down, rotation sign), and the vehicle's start or stop (the FMU's
/// `logEvents` line).
impl std::fmt::Display for ModeChange {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut parts = Vec::new();
        for (j, (o, n)) in self.old.wheels.iter().zip(&self.new.wheels).enumerate() {
            let name = super::WHEELS[j];
            match (o.on, n.on) {
                (true, false) => parts.push(format!("{name} lift-off")),
                (false, true) => parts.push(format!("{name} touch-down in mode {}", n.c)),
                _ => {
                    if o.c != n.c {
                        parts.push(format!("{name} contact {} -> {}", o.c, n.c));
                    }
                    if o.s != n.s {
                        parts.push(format!("{name} rotation {} -> {}", o.s, n.s));
                    }
                }
            }
        }
        if self.old.veh != self.new.veh {
            parts.push(format!("vehicle {} -> {}", self.old.veh, self.new.veh));
        }
        write!(
            f,
            "t = {} s: {}",
            fmu_interface::Num(self.time),
            parts.join(", ")
        )
    }
}

/// Why a decision found no lasting mode: the decision itself ([`decide`]), or too many
/// decisions at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RunError {
    Unsettled { time: f64, why: Unsettled },
    Chattering { time: f64 },
}

/// What the decisions book besides the mode (section 6): E_released, the track springs'
/// energy at the lift-offs less the same at the touch-downs (J), and per wheel the
/// stick -> slip transitions (a touch-down in slip is not one) and the lift-offs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Tally {
    pub released: f64,
    pub slips: [u32; 4],
    pub lift_offs: [u32; 4],
}

impl Tally {
    /// Books the change `old` -> `new` with the compressions `d` at the stop and the track
    /// stiffness `kv`.
    fn book(&mut self, old: &VehicleMode, new: &VehicleMode, d: &[f64; 4], kv: f64) {
        for (j, (o, n)) in old.wheels.iter().zip(&new.wheels).enumerate() {
            // The track spring's energy kv d^2 / 2 leaves at a lift-off (section 6) and,
            // with the opposite sign, appears at a touch-down (d is the frame's: the
            // projection leaves it).
            let spring = 0.5 * kv * d[j] * d[j];
            match (o.on, n.on) {
                (true, false) => {
                    self.released += spring;
                    self.lift_offs[j] = self.lift_offs[j].saturating_add(1);
                }
                (false, true) => self.released -= spring,
                (true, true) if o.c == 0 && n.c != 0 => {
                    self.slips[j] = self.slips[j].saturating_add(1);
                }
                _ => {}
            }
        }
    }
}

/// The static start of `seg` at t = 0 (section 5): the frame at rest on the track and its
/// rail inputs, everything else at rest; the contact mode of the rest (every wheel in
/// contact held) and the axles' track intervals.
pub fn static_start(seg: &Segment) -> Result<(Vector, VehicleMode, [isize; 2]), CannotRest> {
    let frame = seg.frame;
    let u0 = seg.inputs_at(seg.t0);
    let axle = [
        seg.track.interval(frame.rows[0][1], 1),
        seg.track.interval(frame.rows[2][1], 1),
    ];
    let support: [f64; 4] = std::array::from_fn(|j| {
        let rail = RailUnder::of_wheel(
            frame,
            seg.track,
            j,
            axle[j / 2],
            (0.0, 0.0),
            (u0.zr[j], 0.0),
        );
        rail.height + frame.params.e[j]
    });
    let rest = frame.rest(&support)?;
    let mut y = [0.0; DIM];
    y[ix::Q..ix::Q + 3].copy_from_slice(&rest.q);
    let held = |on: bool| WheelMode { on, c: 0, s: 0 };
    let mode = VehicleMode {
        wheels: rest.contact.map(held),
        veh: 0,
    };
    Ok((y, mode, axle))
}

/// The first slot whose function crosses zero on `dense` (non-negative at its start, `h0`,
/// negative at an inner point or the end, `h1`), located to 1e-12 s: (theta just past it,
/// slot).
pub(super) fn first_crossing(
    seg: &Segment,
    dense: &Dense<DIM>,
    h0: &[f64; COUNT],
    h1: &[f64; COUNT],
) -> Option<(f64, usize)> {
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
        let h = if theta == 1.0 { *h1 } else { at(theta) };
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
/// negative in the new one, in turn; projects, books the changes in `tally` and passes each
/// to `report` as it is decided.
pub(super) fn settle(
    seg: &mut Segment,
    fired: Option<Fired>,
    t: f64,
    y: &mut Vector,
    tally: &mut Tally,
    report: &mut dyn FnMut(&ModeChange),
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
            report(&ModeChange { time: t, old, new });
            tally.book(&old, &new, &at_stop.support.d, kv);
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
pub(super) fn tolerance(rtol: f64) -> Tolerance<DIM> {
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
