//! The switching functions of the vehicle's discrete state (docs/vehicle.md section 4),
//! positive while the mode holds; an event when one falls through zero.
//!
//! | slots | state | function |
//! |---|---|---|
//! | wheel j, 0 | in contact / lifted | P_j + LIFT_MARGIN / TOUCH_LEVEL - min(kv d_j, kv d_j + dv d_j') |
//! | wheel j, 1 and 2 | sticking | f0_j P_j (1 + REL) + ABS - F_j and ... + F_j |
//! | wheel j, 1 | slipping | c_j v0_j |
//! | wheel j, 3 | slipping, turning, vehicle moving | s_j w_j |
//! | wheel j, 3 and 4 | slipping, held (moving or at rest) | k P_j (1 + REL) + ABS - R_j and ... + R_j |
//! | vehicle, 0 | moving | veh v |
//! | vehicle, 0 and 1 | at rest | Dk (1 + REL) + ABS - N and ... + N |
//! | axle a, 0 and 1 | on track interval [s_lo, s_hi] | s_hi - s_a and s_a - s_lo |
//!
//! A turning wheel of a vehicle at rest has no rotation function: there w_j = -v0_j / r_j,
//! so its slip function c_j v0_j crosses where its rotation does. A held one has its two:
//! the vehicle's rest does not hold a wheel whose rolling moment passes k P_j (a wheel at
//! zero load with the drive's moment on it turns from the start, as a lifted one does).
//!
//! Slots a state does not use hold +1 (never crossed). REL and ABS keep a value exactly at
//! its limit (the start, a projection) from firing; the mode decision's consistency tests
//! must use the same margins ([`with_margin`]), so that a decided mode restarts with every
//! function non-negative.

use super::rhs::{Evaluation, Segment, Vector, ix, speed_index};

/// Relative and absolute margin on every friction limit (N or N m).
pub const REL: f64 = 1e-12;
pub const ABS: f64 = 1e-9;

/// Slots per wheel; the first slot of the vehicle's and of the axles' functions.
pub const PER_WHEEL: usize = 5;
pub const VEHICLE: usize = 4 * PER_WHEEL;
pub const AXLES: usize = VEHICLE + 2;
/// The number of switching functions.
pub const COUNT: usize = AXLES + 4;

/// A limit with its margins: limit (1 + REL) + ABS.
pub fn with_margin(limit: f64) -> f64 {
    limit * (1.0 + REL) + ABS
}

/// The switching functions of `seg`'s mode at state `y` with its evaluation `ev`.
pub fn switching(seg: &Segment, y: &Vector, ev: &Evaluation) -> [f64; COUNT] {
    let mut h = [1.0; COUNT];
    let (f, loads) = (&ev.forces, &ev.support.loads);
    for (j, w) in seg.mode.wheels.iter().enumerate() {
        let slot = &mut h[PER_WHEEL * j..PER_WHEEL * (j + 1)];
        slot[0] = ev.support.switching[j];
        if !w.on {
            continue;
        }
        if w.c == 0 {
            let limit = with_margin(ev.inputs.f0[j] * loads[j]);
            slot[1] = limit - f.f[j];
            slot[2] = limit + f.f[j];
        } else {
            slot[1] = f64::from(w.c) * ev.v0[j];
            if w.s != 0 {
                // At rest w_j = -v0_j / r_j: the slip function covers the rotation.
                if seg.mode.veh != 0 {
                    slot[3] = f64::from(w.s) * y[speed_index(j)];
                }
            } else {
                let limit = with_margin(seg.gear.k * loads[j]);
                slot[3] = limit - f.rolling[j];
                slot[4] = limit + f.rolling[j];
            }
        }
    }
    match f.rest {
        Some(share) => {
            let limit = with_margin(share.capacity);
            h[VEHICLE] = limit - share.demand;
            h[VEHICLE + 1] = limit + share.demand;
        }
        None => h[VEHICLE] = f64::from(seg.mode.veh) * y[ix::V],
    }
    for (a, &k) in seg.axle.iter().enumerate() {
        let s_axle = y[ix::X] + seg.frame.rows[2 * a][1];
        let (lo, hi) = seg.track.bounds(k);
        h[AXLES + 2 * a] = hi - s_axle;
        h[AXLES + 2 * a + 1] = s_axle - lo;
    }
    h
}

#[cfg(test)]
mod tests;
