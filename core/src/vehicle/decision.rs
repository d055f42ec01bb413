//! The mode decision after a stop (docs/vehicle.md section 4), bounded and without
//! enumeration: first the contacts (the fired lift-off or touch-down and any load already
//! past its threshold), then the friction modes by RailDrive's rule: the fired function
//! names the variable that changes (a stuck wheel whose limit was crossed slides in the
//! relieving direction by the trend, without a re-test of its limit), then the first
//! inconsistency is fixed, repeatedly, at most [`MAX_FIXES`] times. This finds the chains of
//! slips across both drive groups (one wheel's slip changes v', and another wheel's required
//! force passes its limit at the same instant). An iteration that revisits a mode or runs
//! out of fixes is [`Unsettled`]: the caller reports it (the FMU as chattering).
//!
//! Consistency (the margins are the switching functions', [`with_margin`]): a sticking
//! wheel's force is within its limit; a slip or rotation that has just left zero
//! accelerates in its assumed direction; a held wheel's rolling moment is within k P; the
//! vehicle at rest has |N| <= Dk (and a wheel sticking), one leaving v = 0 accelerates in
//! its direction.

use super::forces::{VehicleMode, WheelMode};
use super::rhs::{Segment, Vector, speed_index};
use super::switching::{AXLES, PER_WHEEL, VEHICLE, with_margin};

/// Fixes of one decision before it gives up (the reference's bound).
pub const MAX_FIXES: usize = 40;

/// What fired at a stop, from the switching slot of the old mode ([`Fired::of_slot`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fired {
    Lift(usize),
    Touch(usize),
    /// A sticking wheel's force passed its limit on `side` (+1: F above +limit).
    Limit(usize, i8),
    /// A slipping wheel's slip velocity reached zero.
    SlipZero(usize),
    /// A slipping wheel's rotation reached zero.
    Rotation(usize),
    /// A held wheel's rolling moment passed its limit on `side`.
    Hold(usize, i8),
    /// The moving vehicle's speed reached zero.
    Speed,
    /// The drive passed the rolling capacity at rest on `side`.
    Rest(i8),
    /// An axle reached a knot of the track.
    Knot(usize),
}

impl Fired {
    /// The event of switching slot `slot` of `mode` (see [`super::switching`]).
    pub fn of_slot(mode: &VehicleMode, slot: usize) -> Fired {
        if slot >= AXLES {
            return Fired::Knot((slot - AXLES) / 2);
        }
        if slot >= VEHICLE {
            let side = if slot == VEHICLE { 1 } else { -1 };
            return if mode.veh == 0 {
                Fired::Rest(side)
            } else {
                Fired::Speed
            };
        }
        let (j, k) = (slot / PER_WHEEL, slot % PER_WHEEL);
        let w = mode.wheels[j];
        match (k, w.on, w.c) {
            (0, true, _) => Fired::Lift(j),
            (0, false, _) => Fired::Touch(j),
            (1, _, 0) => Fired::Limit(j, 1),
            (2, _, 0) => Fired::Limit(j, -1),
            (1, _, _) => Fired::SlipZero(j),
            (3, _, _) if w.s != 0 => Fired::Rotation(j),
            (3, _, _) => Fired::Hold(j, 1),
            _ => Fired::Hold(j, -1),
        }
    }
}

/// A decision that found no consistent mode within [`MAX_FIXES`] fixes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unsettled {
    /// The last mode tried.
    pub mode: VehicleMode,
    pub fixes: usize,
}

/// A friction variable of the mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Var {
    Contact(usize),
    Rotation(usize),
    Vehicle,
}

/// Which friction quantities sit exactly at zero at the stop.
struct AtZero {
    c: [bool; 4],
    s: [bool; 4],
    veh: bool,
}

fn sign(x: f64) -> i8 {
    if x > 0.0 {
        1
    } else if x < 0.0 {
        -1
    } else {
        0
    }
}

/// The mode's normal form: a lifted wheel has c = s = 0, a sticking one s = veh.
fn canonical(mut mode: VehicleMode) -> VehicleMode {
    for w in &mut mode.wheels {
        if !w.on {
            (w.c, w.s) = (0, 0);
        } else if w.c == 0 {
            w.s = mode.veh;
        }
    }
    mode
}

/// `mode` with one variable set to `value`; a contact that starts to slip turns with the
/// vehicle's direction.
fn apply(mut mode: VehicleMode, var: Var, value: i8) -> VehicleMode {
    match var {
        Var::Contact(j) => (mode.wheels[j].c, mode.wheels[j].s) = (value, mode.veh),
        Var::Rotation(j) => mode.wheels[j].s = value,
        Var::Vehicle => mode.veh = value,
    }
    canonical(mode)
}

/// The first reason `mode` is not consistent at (t, y), with its fix, if any.
fn violation(
    seg: &Segment,
    mode: VehicleMode,
    t: f64,
    y: &Vector,
    zero: &AtZero,
    fiat: Option<Var>,
) -> Option<(Var, i8)> {
    let trial = Segment { mode, ..*seg };
    let ev = trial.evaluate(t, y);
    let (f, loads) = (&ev.forces, &ev.support.loads);
    let mut any_stick = false;
    for (j, w) in mode.wheels.iter().enumerate().filter(|(_, w)| w.on) {
        if w.c == 0 {
            any_stick = true;
            if f.f[j].abs() > with_margin(ev.inputs.f0[j] * loads[j]) {
                return Some((Var::Contact(j), -sign(f.f[j])));
            }
            continue;
        }
        if zero.c[j] && fiat != Some(Var::Contact(j)) {
            let slip_acc = f.v_dot - seg.gear.radius[j] * f.w_dot[j];
            if f64::from(w.c) * slip_acc <= 0.0 {
                return Some((Var::Contact(j), 0));
            }
        }
        if w.s == 0 {
            if f.rolling[j].abs() > with_margin(seg.gear.k * loads[j]) {
                return Some((Var::Rotation(j), sign(f.rolling[j])));
            }
        } else if zero.s[j] && fiat != Some(Var::Rotation(j)) && f64::from(w.s) * f.w_dot[j] <= 0.0
        {
            return Some((Var::Rotation(j), 0));
        }
    }
    match (mode.veh, f.rest) {
        (0, Some(share)) => {
            let demand = sign(share.demand);
            if !any_stick {
                return Some((Var::Vehicle, if demand == 0 { 1 } else { demand }));
            }
            if share.demand.abs() > with_margin(share.capacity) {
                return Some((Var::Vehicle, demand));
            }
        }
        (veh, _) if zero.veh && fiat != Some(Var::Vehicle) => {
            let acc = f64::from(veh) * f.v_dot;
            if any_stick && acc <= 0.0 {
                return Some((Var::Vehicle, 0));
            }
            if !any_stick && acc < 0.0 {
                return Some((Var::Vehicle, -veh));
            }
        }
        _ => {}
    }
    None
}

/// The new contact flags: the fired lift-off or touch-down and any load past its threshold.
/// A wheel that touches down starts in the slip of its v0 and the sign of its rotation.
/// Returns the mode and which wheels touched down.
fn settle_contacts(
    seg: &Segment,
    fired: Option<Fired>,
    t: f64,
    y: &Vector,
) -> (VehicleMode, [bool; 4]) {
    let ev = seg.evaluate(t, y);
    let mut mode = seg.mode;
    let mut touched = [false; 4];
    for (j, w) in mode.wheels.iter_mut().enumerate() {
        // The contact's own switching function: below zero, its state has ended.
        let past = ev.support.switching[j] < 0.0;
        if fired == Some(Fired::Lift(j)) || (w.on && past) {
            *w = WheelMode {
                on: false,
                c: 0,
                s: 0,
            };
        } else if fired == Some(Fired::Touch(j)) || (!w.on && past) {
            *w = WheelMode {
                on: true,
                c: sign(ev.v0[j]),
                s: sign(y[speed_index(j)]),
            };
            touched[j] = true;
        }
    }
    (canonical(mode), touched)
}

/// The consistent mode after the stop at (t, y) of `seg` (its mode the old one), `fired`
/// the event that stopped it (None: a restart, the start or changed inputs).
pub fn decide(
    seg: &Segment,
    fired: Option<Fired>,
    t: f64,
    y: &Vector,
) -> Result<VehicleMode, Unsettled> {
    let old = seg.mode;
    let (base, touched) = settle_contacts(seg, fired, t, y);
    let ev = seg.evaluate(t, y);
    let veh_zero = old.veh == 0 || matches!(fired, Some(Fired::Speed | Fired::Rest(_)));
    let mut zero = AtZero {
        c: [false; 4],
        s: [false; 4],
        veh: veh_zero,
    };
    for j in (0..4).filter(|&j| base.wheels[j].on) {
        let was = old.wheels[j];
        let cz = if touched[j] {
            ev.v0[j] == 0.0
        } else {
            was.c == 0 || fired == Some(Fired::SlipZero(j))
        };
        let sz = if touched[j] {
            y[speed_index(j)] == 0.0
        } else {
            (was.c != 0 && was.s == 0)
                || matches!(fired, Some(Fired::Rotation(i) | Fired::Hold(i, _)) if i == j)
                || (was.c == 0 && veh_zero)
        };
        zero.c[j] = cz;
        zero.s[j] = sz || (cz && veh_zero);
    }
    let (candidate, fiat) = match fired {
        Some(Fired::Limit(j, side)) => (apply(base, Var::Contact(j), -side), Some(Var::Contact(j))),
        Some(Fired::SlipZero(j)) => (apply(base, Var::Contact(j), 0), None),
        Some(Fired::Rotation(j)) => (apply(base, Var::Rotation(j), -base.wheels[j].s), None),
        Some(Fired::Hold(j, side)) => (apply(base, Var::Rotation(j), side), Some(Var::Rotation(j))),
        Some(Fired::Speed) => {
            let any_stick = base.wheels.iter().any(WheelMode::sticking);
            let veh = if any_stick { 0 } else { -base.veh };
            (apply(base, Var::Vehicle, veh), None)
        }
        Some(Fired::Rest(side)) => (apply(base, Var::Vehicle, side), Some(Var::Vehicle)),
        _ => (base, None),
    };
    // The modes visited, on the stack: a decision at an event allocates nothing.
    let mut seen = [candidate; MAX_FIXES];
    let mut mode = candidate;
    for fixes in 0..MAX_FIXES {
        let Some((var, value)) = violation(seg, mode, t, y, &zero, fiat) else {
            return Ok(mode);
        };
        seen[fixes] = mode;
        mode = apply(mode, var, value);
        if seen[..=fixes].contains(&mode) {
            return Err(Unsettled {
                mode,
                fixes: fixes + 1,
            });
        }
    }
    Err(Unsettled {
        mode,
        fixes: MAX_FIXES,
    })
}

/// Puts the quantities the decision set at zero exactly there before the restart
/// (docs/vehicle.md section 4): a vehicle at rest or leaving rest has v = 0, a sticking wheel
/// (or one whose slip just ended) rolls, w_j = v / r_j, a held wheel (or one whose rotation
/// just reached zero) stands, w_j = 0. `old` is the mode before the decision, `new` the
/// decided one.
pub fn project(
    seg: &Segment,
    old: &VehicleMode,
    new: &VehicleMode,
    fired: Option<Fired>,
    y: &mut Vector,
) {
    let veh_zero = old.veh == 0 || matches!(fired, Some(Fired::Speed | Fired::Rest(_)));
    if new.veh == 0 || veh_zero {
        y[super::rhs::ix::V] = 0.0;
    }
    let v = y[super::rhs::ix::V];
    for (j, w) in new.wheels.iter().enumerate().filter(|(_, w)| w.on) {
        if w.c == 0 || fired == Some(Fired::SlipZero(j)) {
            y[speed_index(j)] = v / seg.gear.radius[j];
        } else if w.s == 0 || fired == Some(Fired::Rotation(j)) {
            y[speed_index(j)] = 0.0;
        }
    }
}

#[cfg(test)]
mod tests;
