//! The pieces of the vehicle's event-exact integration (docs/vehicle.md sections 4 and 5),
//! which the event loop of [`super::Vehicle`] and its Model Exchange share: the static start,
//! the step bound [`MAX_STEP`] and the error weights, the location of the first crossing
//! (every switching function sampled at θ = 0, 1/4, 1/2, 3/4, 1 of each step; between the
//! samples, on a segment where they are all affine in the state ([`affine`]), the quartic
//! each of them is along the dense output excludes a zero or gives the point to check
//! ([`quartic_dips`]), elsewhere the step is bounded and checked at its eighths; the crossing
//! located on the dense output), and the decision at an instant ([`decide`], with every
//! function of the old mode already negative at that instant decided in turn: simultaneous
//! events, bounded by [`MAX_EVENTS_AT_ONCE`]) with what it books.

use super::contact::{ContactLaw, LIFT_MARGIN, TOUCH_LEVEL};
use super::decision::{Fired, Unsettled, decide, project};
use super::forces::{VehicleMode, WheelMode};
use super::frame::CannotRest;
use super::rhs::{DIM, Segment, Vector, ix};
use super::support::RailUnder;
use super::switching::{AXLES, COUNT, PER_WHEEL, VEHICLE, switching};
use crate::model::peaks::Quartic;
use crate::solver::{Dense, Tolerance, bracket_crossing};
use serde::{Deserialize, Serialize};

/// The largest internal step where the switching functions are not all affine in the state
/// ([`affine`], [`quartic_dips`]), s: the reference's bound, everywhere. Where they are,
/// the error control alone sets the step (docs/vehicle.md section 4).
pub const MAX_STEP: f64 = 2e-3;
/// Decisions at one instant before a run gives up (the modes chatter).
pub const MAX_EVENTS_AT_ONCE: usize = 32;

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

/// The points of a step where the switching functions are sampled: θ = i / 4 (the peaks'
/// samples, [`crate::model::peaks::Quartic::through`], use the same evaluations).
pub const SAMPLES: usize = 5;

/// The switching functions at the samples θ = i / 4 of a step, `[i][slot]`.
pub type Samples = [[f64; COUNT]; SAMPLES];

/// Check points of a step at most: the samples, and dips of the quartics between them.
const MAX_POINTS: usize = 16;

/// Whether every switching function of `seg` is affine in the state and in time, so that on
/// any step it is a quartic in θ (the dense output is one, docs/vehicle.md section 4): the
/// vehicle moving (at rest the rolling moments' share N / Dk is a quotient) and no friction
/// coefficient ramped (f0_j P_j would be a quintic). Within it, [`quartic_dips`] must still
/// find every load in contact clear of the clamp max(P, 0), and every lifted wheel's
/// touch-down function, a maximum of two affine parts, clear of zero by one of them.
pub fn affine(seg: &Segment) -> bool {
    seg.mode.veh != 0 && seg.inputs.slope.f0.iter().all(|&s| s == 0.0)
}

/// The two affine parts of each wheel's touch-down function TOUCH_LEVEL - min(kv d_j,
/// kv d_j + dv d_j') at the samples, `[i][j]`: TOUCH_LEVEL - kv d_j and
/// TOUCH_LEVEL - (kv d_j + dv d_j') (the function is their maximum).
pub type Touch = [[[f64; 2]; 4]; SAMPLES];

/// The parts of [`Touch`] at one sample, from the compressions `d` and their rates.
pub fn touch_parts(law: &ContactLaw, d: &[f64; 4], d_rate: &[f64; 4]) -> [[f64; 2]; 4] {
    std::array::from_fn(|j| {
        [
            TOUCH_LEVEL - law.kv * d[j],
            TOUCH_LEVEL - law.force(d[j], d_rate[j]),
        ]
    })
}

/// The lowest value, lowest inner Bernstein coefficient and largest size of the quartic
/// through the samples `v`.
fn bounds(v: &[f64; SAMPLES]) -> (f64, f64, f64) {
    let lowest = v.iter().fold(f64::INFINITY, |m: f64, &x| m.min(x));
    let size = v.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
    let bernstein = INNER_BERNSTEIN
        .iter()
        .fold(f64::INFINITY, |m: f64, (w, d)| {
            m.min((w[0] * v[0] + w[1] * v[1] + w[2] * v[2] + w[3] * v[3] + w[4] * v[4]) / d)
        });
    (lowest, bernstein, size)
}

/// The slot whose function forms a pair with `k`'s (the two sides of a friction limit,
/// limit - F and limit + F; the two ends of an axle's interval): their scale is shared.
fn partner(k: usize) -> usize {
    // VEHICLE and AXLES are even: their pairs are (2i, 2i + 1).
    match k {
        _ if k >= VEHICLE => k ^ 1,
        _ => match k % PER_WHEEL {
            0 => k,
            1 | 3 => k + 1,
            _ => k - 1,
        },
    }
}

/// Where the switching functions of an affine segment ([`affine`]) may dip below zero
/// between the samples of a step, from the quartics through them: the θ of every interior
/// minimum of a quartic that comes within its margin of zero, ascending; None where the
/// quartics do not give the functions (a load in contact within its margin of the clamp, a
/// value that is not finite, more dips than a step checks).
///
/// On an affine segment every switching function g is affine in (y, t) (the loads
/// kv d_j + dv d_j' and the compressions are linear in the frame's state and the rail's
/// height on the axle's track interval, the branch moments in the twists and speeds, the
/// rail forces and rolling moments of the mode's linear solve in the moments and loads with
/// f0 held, the slip velocities and speeds in the state); y(θ) of the dense output is a
/// quartic and t linear in θ, so g(θ) is a quartic, exactly the one through its five
/// samples. Its minimum on [0, 1] is at a sample or at an interior extremum: a function
/// non-negative at the samples and above its margin at every interior minimum does not
/// reach zero within the step, and every dip below the margin is checked by a full
/// evaluation at its minimum. The margin, 1e-6 of the function's (or its pair's) largest
/// sample, is far above the rounding of the samples (about 1e-16 of the terms, times the
/// interpolation's Lebesgue constant 3.1 on five equidistant points). The clamp
/// max(kv d_j + dv d_j', 0) of a load is affine where it is not active: the raw load's own
/// quartic (slot 0 less LIFT_MARGIN) must stay above its margin over the whole step. A
/// lifted wheel (`on` false) has the touch-down function max(a, b) of two affine parts
/// (`touch`): it stays positive where one of them provably does (samples and Bernstein
/// coefficients above the margin); else the quartics are left out.
pub fn quartic_dips(
    h: &Samples,
    touch: &Touch,
    on: [bool; 4],
) -> Option<([f64; MAX_POINTS], usize)> {
    let column = |k: usize| -> [f64; SAMPLES] { std::array::from_fn(|i| h[i][k]) };
    let size = |v: &[f64; SAMPLES]| v.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
    let mut dips = [0.0; MAX_POINTS];
    let mut n = 0;
    for k in 0..COUNT {
        let v = column(k);
        if k < VEHICLE && k % PER_WHEEL == 0 && !on[k / PER_WHEEL] {
            let clear = |part: usize| {
                let p: [f64; SAMPLES] = std::array::from_fn(|i| touch[i][k / PER_WHEEL][part]);
                let (lowest, bernstein, size) = bounds(&p);
                size.is_finite() && lowest.min(bernstein) >= 1e-6 * size
            };
            if clear(0) || clear(1) {
                continue;
            }
            return None;
        }
        // A raw load must stay clear of the clamp (slot 0 is P + LIFT_MARGIN): else, or at a
        // lift-off within the step, it is not affine there.
        let load = k < VEHICLE && k % PER_WHEEL == 0;
        if !load && v.iter().all(|&x| x == v[0]) && v[0] >= 0.0 {
            // Constant: a slot the mode does not use, an axle's interval without an end.
            continue;
        }
        if v.iter().any(|x| !x.is_finite()) {
            return None;
        }
        let pair = size(&column(partner(k)));
        let scale = if pair.is_finite() {
            size(&v).max(pair)
        } else {
            size(&v)
        };
        let floor = if load { LIFT_MARGIN } else { 0.0 } + 1e-6 * scale;
        let (lowest, bernstein, _) = bounds(&v);
        if load && lowest < floor {
            return None;
        }
        if lowest < 0.0 {
            // Seen at a sample: the scan over the samples brackets it.
            continue;
        }
        if bernstein >= floor {
            continue;
        }
        let q = Quartic::through(v);
        let ext = q.extrema();
        for th in (0..ext.n)
            .map(|e| ext.theta[e])
            .filter(|&th| q.at(th) < floor)
        {
            if load || n == MAX_POINTS - SAMPLES {
                return None;
            }
            dips[n] = th;
            n += 1;
        }
    }
    dips[..n].sort_by(f64::total_cmp);
    Some((dips, n))
}

/// The inner Bernstein coefficients b1, b2, b3 of the quartic through the values v_i at
/// θ = i / 4, each (sum_i w_i v_i) / d (b0 = v0, b4 = v4): the rows of the inverse of the
/// Bernstein basis at the five nodes, exact fractions. The quartic lies in the convex hull
/// of its Bernstein coefficients on [0, 1]: it is at least the smallest b_j there.
const INNER_BERNSTEIN: [([f64; SAMPLES], f64); 3] = [
    ([-13.0, 48.0, -36.0, 16.0, -3.0], 12.0),
    ([13.0, -64.0, 120.0, -64.0, 13.0], 18.0),
    ([-3.0, 16.0, -36.0, 48.0, -13.0], 12.0),
];

/// The first slot whose function crosses zero on `dense` (non-negative at its start,
/// negative at a check point), located to 1e-12 s: (θ just past it, slot). The check points
/// are the samples `h` and, on an affine segment, the dips `dips` of [`quartic_dips`]
/// (`None`: not affine there); otherwise the samples and the midpoints between them (the
/// step is then at most [`MAX_STEP`]: checks at most 0.25 ms apart).
pub(super) fn first_crossing(
    seg: &Segment,
    dense: &Dense<DIM>,
    h: &Samples,
    dips: Option<([f64; MAX_POINTS], usize)>,
) -> Option<(f64, usize)> {
    let at = |theta: f64| {
        let mut y = [0.0; DIM];
        dense.eval(theta, &mut y);
        switching(seg, &y, &seg.evaluate(dense.t0 + theta * dense.h, &y))
    };
    let sample = |i: usize| (i as f64 / (SAMPLES - 1) as f64, Some(i));
    let mut points = [(0.0, None); MAX_POINTS];
    let mut n = 0;
    let mut push = |p: (f64, Option<usize>)| {
        points[n] = p;
        n += 1;
    };
    match dips {
        Some((dips, m)) => {
            let mut d = dips[..m].iter().peekable();
            for i in 1..SAMPLES {
                let s = sample(i);
                while let Some(&&th) = d.peek() {
                    if th >= s.0 {
                        break;
                    }
                    push((th, None));
                    d.next();
                }
                push(s);
            }
        }
        None => {
            for i in 1..SAMPLES {
                push(((2 * i - 1) as f64 / (2 * (SAMPLES - 1)) as f64, None));
                push(sample(i));
            }
        }
    }
    let tol = 1e-12 * dense.t0.abs().max(1.0) / dense.h;
    let mut lo = (0.0, h[0]);
    for &(theta, i) in &points[..n] {
        let hi = i.map_or_else(|| at(theta), |i| h[i]);
        let first = (0..COUNT)
            .filter(|&k| lo.1[k] >= 0.0 && hi[k] < 0.0)
            .map(|k| {
                let (_, past) = bracket_crossing(|th| at(th)[k], lo.0, lo.1[k], theta, hi[k], tol);
                (past, k)
            })
            .min_by(|a, b| a.0.total_cmp(&b.0));
        if first.is_some() {
            return first;
        }
        lo = (theta, hi);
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

/// Error weights for the relative tolerance `rtol` (the requested one, as INTERFACE.md has
/// it, and as RailDrive's): the dynamic states controlled with absolute tolerances rtol times
/// a scale (twists 0.01 rad, speeds 1, frame 1 mm and 1 cm/s); angles, the position and the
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Samples of a moving mode far from every threshold: loads of 100 kN, every other slot
    /// at +1.
    fn quiet() -> Samples {
        let mut h = [[1.0; COUNT]; SAMPLES];
        for row in &mut h {
            for j in 0..4 {
                row[PER_WHEEL * j] = 1e5;
            }
        }
        h
    }

    fn sampled(h: &mut Samples, k: usize, g: impl Fn(f64) -> f64) {
        for (i, row) in h.iter_mut().enumerate() {
            row[k] = g(i as f64 / 4.0);
        }
    }

    /// The rows give a quartic's Bernstein coefficients from its values at θ = i / 4.
    #[test]
    fn the_inner_rows_give_the_bernstein_coefficients() {
        let b = [0.3, -1.2, 2.5, 0.7, -3.1];
        let binomial = [1.0, 4.0, 6.0, 4.0, 1.0];
        let q = |t: f64| {
            (0..5)
                .map(|j| b[j] * binomial[j] * t.powi(j as i32) * (1.0 - t).powi(4 - j as i32))
                .sum::<f64>()
        };
        let v: [f64; SAMPLES] = std::array::from_fn(|i| q(i as f64 / 4.0));
        for (j, (w, d)) in INNER_BERNSTEIN.iter().enumerate() {
            let bj = (0..SAMPLES).map(|i| w[i] * v[i]).sum::<f64>() / d;
            assert!((bj - b[j + 1]).abs() < 1e-12, "b{}: {bj}", j + 1);
        }
    }

    /// Far from zero everywhere: nothing to check between the samples.
    #[test]
    fn functions_clear_of_zero_have_no_dips() {
        let mut h = quiet();
        sampled(&mut h, 1, |t| 2e4 - 5e3 * t * t);
        sampled(&mut h, AXLES, |t| 0.3 - 0.01 * t);
        assert_eq!(
            quartic_dips(&h, &[[[1.0; 2]; 4]; SAMPLES], [true; 4]).map(|d| d.1),
            Some(0)
        );
    }

    /// A function that falls through zero and rises again between two samples (positive at
    /// all five): its dip is a check point, at the quartic's minimum; a dip that stays above
    /// zero but within the margin is one too, one well above it is not.
    #[test]
    fn a_crossing_and_recrossing_between_samples_is_a_check_point() {
        for (depth, dips) in [(-1e-3, 1), (1e-9, 1), (1e-3, 0)] {
            let mut h = quiet();
            // Minimum `depth` at θ = 0.375, between the samples 1/4 and 1/2, of a quartic.
            let g = |t: f64| depth + (t - 0.375).powi(2) * (1.0 + (t - 0.375).powi(2));
            sampled(&mut h, PER_WHEEL + 1, g);
            assert!((0..SAMPLES).all(|i| g(i as f64 / 4.0) > 0.0));
            let (points, n) =
                quartic_dips(&h, &[[[1.0; 2]; 4]; SAMPLES], [true; 4]).expect("affine");
            assert_eq!(n, dips, "depth {depth}");
            if n == 1 {
                assert!((points[0] - 0.375).abs() < 1e-9, "{}", points[0]);
            }
        }
    }

    /// A load within its margin of the clamp, a lift-off within the step or a value that is
    /// not finite: the quartics do not give the functions there.
    #[test]
    fn a_load_near_its_clamp_is_not_affine() {
        let mut h = quiet();
        sampled(&mut h, 2 * PER_WHEEL, |t| 1e5 * (1.0 - t) + LIFT_MARGIN);
        assert!(
            quartic_dips(&h, &[[[1.0; 2]; 4]; SAMPLES], [true; 4]).is_none(),
            "a lift-off at the step's end"
        );
        let mut h = quiet();
        sampled(&mut h, 2 * PER_WHEEL, |_| 0.5 * LIFT_MARGIN);
        assert!(
            quartic_dips(&h, &[[[1.0; 2]; 4]; SAMPLES], [true; 4]).is_none(),
            "a constant load at zero"
        );
        let mut h = quiet();
        h[2][3] = f64::NAN;
        assert!(
            quartic_dips(&h, &[[[1.0; 2]; 4]; SAMPLES], [true; 4]).is_none(),
            "NaN"
        );
        let h = quiet();
        let mut touch = [[[1.0; 2]; 4]; SAMPLES];
        for (i, parts) in touch.iter_mut().enumerate() {
            // Lifted B2: the spring part approaches the rail and reaches it, the
            // spring-damper part stays clear: the function stays positive.
            parts[2] = [0.5 - 0.5 * i as f64 / 4.0, 2.0];
        }
        let lifted = [true, true, false, true];
        assert_eq!(quartic_dips(&h, &touch, lifted).map(|d| d.1), Some(0));
        for parts in &mut touch {
            parts[2][1] = 0.1 * parts[2][0];
        }
        assert!(quartic_dips(&h, &touch, lifted).is_none(), "touching down");
        let mut h = quiet();
        sampled(&mut h, AXLES + 1, |_| f64::INFINITY);
        assert!(
            quartic_dips(&h, &[[[1.0; 2]; 4]; SAMPLES], [true; 4]).is_some(),
            "an interval without an end is never crossed"
        );
    }
}
