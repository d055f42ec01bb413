//! Equations of motion (docs/model.md §3) with the four Coulomb elements of the drive (§4).
//!
//! The drive has four generalized velocities u = (w1, w2, w3, v) with the diagonal mass
//! matrix diag(J1, J2, J3, m), and four dry-friction elements, each a linear velocity
//! g_e = G_e·u with a force λ_e acting along G_eᵀ:
//!
//! | element | g_e | λ_e | static limit S_e | kinetic limit K_e |
//! |---|---|---|---|---|
//! | contact 2 / 3 | v_i0 = v - r_i w_i | F_i (rail force on the vehicle) | f0_i P_i | fk_ratio f0_i P_i |
//! | rotation 2 / 3 | w_i | -R_i (rolling resistance moment) | k P_i | k P_i |
//!
//! A stuck element keeps g_e = 0 with |λ_e| <= S_e; a sliding one has λ_e = -K_e·d_e with
//! d_e = sign(g_e). For a given set of stuck elements the accelerations solve
//! M a = Q + Gᵀλ, G a = 0 (the stuck rows), a linear map of the applied forces Q that
//! [`ModeSystem`] precomputes once per mode change. The one rank-deficient set, all four
//! stuck (the vehicle at rest on both wheels), is statically indeterminate — the redundant
//! constraint itself — and gets the resolution documented on [`rest_forces`].

use super::inputs::Inputs;
use super::params::{Mechanism, Params};
use super::signals::Wheel;
use nalgebra::{Matrix4, Vector4};
use serde::{Deserialize, Serialize};

/// Length of the state vector (the components in [`ix`]).
pub(crate) const DIM: usize = 14;

/// The drive's state vector.
pub(crate) type Vector = crate::solver::Vector<DIM>;

/// Indices into the state vector.
pub(crate) mod ix {
    /// Rotor angle, rad.
    pub const PHI1: usize = 0;
    pub const W1: usize = 1;
    /// Twist of branch 2: psi2 - phi2 (psi2 = phi1 + delta), rad.
    pub const E2: usize = 2;
    pub const W2: usize = 3;
    /// Twist of branch 3: psi3 - phi3 (psi3 = phi1 - delta), rad.
    pub const E3: usize = 4;
    pub const W3: usize = 5;
    pub const DELTA: usize = 6;
    pub const X: usize = 7;
    pub const V: usize = 8;
    /// Work of the motor, J.
    pub const E_MOTOR: usize = 9;
    /// Friction work at contacts 2 and 3, J.
    pub const W_SLIP2: usize = 10;
    pub const W_SLIP3: usize = 11;
    /// Energy dissipated in the branch dampers, J.
    pub const E_DAMP: usize = 12;
    /// Energy dissipated by rolling resistance, J.
    pub const E_ROLL: usize = 13;
}

/// Number of switching functions ([`switching`]): two per element. They are the event
/// indicators of Model Exchange.
pub(crate) const EVENT_INDICATORS: usize = 8;

/// Element indices: contacts 2, 3 and wheel rotations 2, 3.
pub(crate) const C2: usize = 0;
pub(crate) const C3: usize = 1;
pub(crate) const R2: usize = 2;
pub(crate) const R3: usize = 3;

/// True for the wheel-rail contacts (C2, C3), false for the wheel rotations (R2, R3).
pub(crate) fn is_contact(e: usize) -> bool {
    e == C2 || e == C3
}

/// The wheel element `e` belongs to.
pub(crate) fn wheel_of(e: usize) -> Wheel {
    if e == C2 || e == R2 {
        Wheel::Left
    } else {
        Wheel::Right
    }
}

/// The contact element of wheel `w`.
pub(crate) fn contact_of(w: Wheel) -> usize {
    match w {
        Wheel::Left => C2,
        Wheel::Right => C3,
    }
}

/// The indices of element `e`'s two switching functions in [`switching`]: one per side of
/// its limit (a sliding element uses only the first).
pub(crate) const fn switches_of(e: usize) -> [usize; 2] {
    [2 * e, 2 * e + 1]
}

/// The element whose switching function has index `j` (the inverse of [`switches_of`]).
pub(crate) const fn element_of_switch(j: usize) -> usize {
    j / 2
}

/// State of one friction element.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub(crate) enum Mode {
    Stuck,
    /// Sliding with g_e > 0.
    Pos,
    /// Sliding with g_e < 0.
    Neg,
}

impl Mode {
    pub fn dir(self) -> f64 {
        match self {
            Mode::Stuck => 0.0,
            Mode::Pos => 1.0,
            Mode::Neg => -1.0,
        }
    }

    pub fn sliding(dir: f64) -> Mode {
        if dir > 0.0 { Mode::Pos } else { Mode::Neg }
    }

    /// The FMU's integer code: 0 stick, +1 / -1 sliding forward / backward.
    pub fn code(self) -> i8 {
        self.dir() as i8
    }
}

pub(crate) type Modes = [Mode; 4];

/// Constraint rows G_e over u = (w1, w2, w3, v).
fn rows(p: &Params) -> [[f64; 4]; 4] {
    [
        [0.0, -p.r2, 0.0, 1.0],
        [0.0, 0.0, -p.r3, 1.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ]
}

/// Static and kinetic limits of the four elements under the inputs `u`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Limits {
    pub stat: [f64; 4],
    pub kin: [f64; 4],
}

impl Limits {
    /// Static limits S = (f0_2 P2, f0_3 P3, k P2, k P3); kinetic ones K_e = kinetic_ratio S_e.
    pub fn new(p: &Params, u: &Inputs) -> Limits {
        Limits::with_stat(p, [u.f0_2 * u.p2, u.f0_3 * u.p3, p.k * u.p2, p.k * u.p3])
    }

    /// The time derivatives of the limits under inputs `u` changing at the rate `du`
    /// (the product rule on [`Limits::new`]).
    pub fn rate(p: &Params, u: &Inputs, du: &Inputs) -> Limits {
        Limits::with_stat(
            p,
            [
                du.f0_2 * u.p2 + u.f0_2 * du.p2,
                du.f0_3 * u.p3 + u.f0_3 * du.p3,
                p.k * du.p2,
                p.k * du.p3,
            ],
        )
    }

    fn with_stat(p: &Params, stat: [f64; 4]) -> Limits {
        Limits {
            stat,
            kin: std::array::from_fn(|e| kinetic_ratio(p, e) * stat[e]),
        }
    }
}

/// Kinetic / static limit of element `e`: fk_ratio for a contact (Coulomb friction drops
/// once it slides), 1 for a rotation (rolling resistance does not).
fn kinetic_ratio(p: &Params, e: usize) -> f64 {
    if is_contact(e) { p.fk_ratio } else { 1.0 }
}

/// The linear maps a = acc·Q and λ = lam·Q for one set of stuck elements.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct ModeSystem {
    pub modes: Modes,
    /// All four elements stuck: the vehicle at rest on both wheels (see [`rest_forces`]).
    pub rest: bool,
    /// Sliding directions d_e (0 for stuck elements).
    dir: [f64; 4],
    acc: [[f64; 4]; 4],
    lam: [[f64; 4]; 4],
}

fn dot4(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

/// The maps a = acc·Q and λ = lam·Q for the stuck elements `stuck` (not all four), or None
/// when the parameters make them numerically singular: W = G M⁻¹ Gᵀ cannot be inverted to
/// working accuracy (a mass or inertia out of all proportion to the others) or a map is not
/// finite (a reciprocal overflowed).
/// The maps (acc, lam) of one set of stuck elements.
type StuckMaps = ([[f64; 4]; 4], [[f64; 4]; 4]);

fn stuck_maps(p: &Params, stuck: [bool; 4]) -> Option<StuckMaps> {
    let minv = Vector4::new(1.0 / p.j1, 1.0 / p.j2, 1.0 / p.j3, 1.0 / p.m);
    // G with zero rows for sliding elements; W = G M⁻¹ Gᵀ padded with 1 on their diagonal so
    // that it stays invertible. λ = -W⁻¹ G M⁻¹ Q, a = M⁻¹ (Q + Gᵀ λ).
    let all = rows(p);
    let mut g = Matrix4::zeros();
    for e in (0..4).filter(|&e| stuck[e]) {
        for j in 0..4 {
            g[(e, j)] = all[e][j];
        }
    }
    let gm = g * Matrix4::from_diagonal(&minv);
    let mut w = gm * g.transpose();
    for e in (0..4).filter(|&e| !stuck[e]) {
        w[(e, e)] = 1.0;
    }
    let winv = w.try_inverse()?;
    // W·W⁻¹ is dimensionless: far from I, the reactions would be rounding noise.
    let residual = (w * winv - Matrix4::identity()).amax();
    if residual.is_nan() || residual > 1e-6 {
        return None;
    }
    let l = -(winv * gm);
    let a = Matrix4::from_diagonal(&minv) * (Matrix4::identity() + g.transpose() * l);
    let array = |m: Matrix4<f64>| -> [[f64; 4]; 4] {
        std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
    };
    let (acc, lam) = (array(a), array(l));
    acc.iter()
        .chain(&lam)
        .flatten()
        .all(|x| x.is_finite())
        .then_some((acc, lam))
}

/// Every set of stuck elements can be solved: all but the rest set through [`stuck_maps`],
/// the rest set through 1/J1. `Params::validate` refuses parameters for which they cannot.
pub(crate) fn constraints_solvable(p: &Params) -> bool {
    (1.0 / p.j1).is_finite()
        && (0..15u8)
            .all(|set| stuck_maps(p, std::array::from_fn(|e| set & (1 << e) != 0)).is_some())
}

impl ModeSystem {
    pub fn new(p: &Params, modes: Modes) -> ModeSystem {
        let stuck = modes.map(|m| m == Mode::Stuck);
        let minv = Vector4::new(1.0 / p.j1, 1.0 / p.j2, 1.0 / p.j3, 1.0 / p.m);
        let rest = stuck.iter().all(|&s| s);
        let mut acc = [[0.0; 4]; 4];
        let mut lam = [[0.0; 4]; 4];
        if rest {
            acc[0][0] = minv[0];
        } else {
            (acc, lam) = stuck_maps(p, stuck).expect(
                "Params::validate refuses parameters with a singular set of stuck elements",
            );
        }
        ModeSystem {
            modes,
            rest,
            dir: modes.map(Mode::dir),
            acc,
            lam,
        }
    }
}

impl ModeSystem {
    /// The accelerations a = acc·Q for applied forces `q` (linear in q: it maps force rates
    /// to accelerations too). At rest only the rotor moves, a = (Q_0 / J1, 0, 0, 0).
    pub fn acceleration(&self, q: &[f64; 4]) -> [f64; 4] {
        let mut a = [0.0; 4];
        if self.rest {
            a[0] = self.acc[0][0] * q[0];
        } else {
            for (ai, row) in a.iter_mut().zip(&self.acc) {
                *ai = dot4(row, q);
            }
        }
        a
    }

    /// The reaction λ_e of stuck element `e` for applied forces `q` (linear in q; also maps
    /// force rates to reaction rates). Not for the rest set.
    pub fn reaction(&self, e: usize, q: &[f64; 4]) -> f64 {
        dot4(&self.lam[e], q)
    }
}

/// Everything the equations give at one instant: moments, forces, accelerations, element
/// velocities and limits.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Eval {
    pub m12: f64,
    pub m13: f64,
    /// delta' (zero for the rigid axle).
    pub ddelta: f64,
    /// Twist rates psi2' - w2 and psi3' - w3.
    pub de2: f64,
    pub de3: f64,
    pub m_motor: f64,
    /// Accelerations (w1', w2', w3', v').
    pub a: [f64; 4],
    /// Element forces λ_e (stuck: the reaction; sliding: -K_e d_e).
    pub lam: [f64; 4],
    /// Element velocities g_e.
    pub g: [f64; 4],
    pub limits: Limits,
}

impl Eval {
    /// Rail force F_i on the vehicle (i = element C2 or C3).
    pub fn force(&self, e: usize) -> f64 {
        self.lam[e]
    }

    /// Element acceleration g_e' = G_e·a.
    pub fn g_dot(&self, p: &Params, e: usize) -> f64 {
        let r = rows(p)[e];
        (0..4).map(|j| r[j] * self.a[j]).sum()
    }

    /// Power into or out of each energy store, in state-derivative order (see [`ix`]).
    pub fn rates(&self, y: &Vector, p: &Params, sys: &ModeSystem, dy: &mut Vector) {
        dy[ix::PHI1] = y[ix::W1];
        dy[ix::W1] = self.a[0];
        dy[ix::E2] = self.de2;
        dy[ix::W2] = self.a[1];
        dy[ix::E3] = self.de3;
        dy[ix::W3] = self.a[2];
        dy[ix::DELTA] = self.ddelta;
        dy[ix::X] = y[ix::V];
        dy[ix::V] = self.a[3];
        dy[ix::E_MOTOR] = self.m_motor * y[ix::W1];
        // Dissipation -λ_e g_e = K_e d_e g_e of each sliding element (zero when stuck).
        let diss = |e: usize| {
            let d = sys.modes[e].dir();
            self.limits.kin[e] * d * self.g[e]
        };
        dy[ix::W_SLIP2] = diss(C2);
        dy[ix::W_SLIP3] = diss(C3);
        dy[ix::E_DAMP] = p.b12 * self.de2 * self.de2 + p.b13 * self.de3 * self.de3;
        dy[ix::E_ROLL] = diss(R2) + diss(R3);
    }
}

/// delta' of the massless differential from M12 = M13 (docs/model.md §3), from the twists and
/// the speeds: (b12 + b13) delta' = c13 e3 - c12 e2 + b13 (w1 - w3) - b12 (w1 - w2); without
/// damping the elastic balance c12 e2 = c13 e3 is kept:
/// (c12 + c13) delta' = c13 (w1 - w3) - c12 (w1 - w2). Linear: given the rates of the twists
/// and the accelerations instead, it gives delta''; given a unit vector, a coefficient of the
/// functional.
pub(crate) fn delta_rate(p: &Params, [e2, e3, w1, w2, w3]: [f64; 5]) -> f64 {
    let bsum = p.b12 + p.b13;
    if bsum > 0.0 {
        (p.c13 * e3 - p.c12 * e2 + p.b13 * (w1 - w3) - p.b12 * (w1 - w2)) / bsum
    } else {
        (p.c13 * (w1 - w3) - p.c12 * (w1 - w2)) / (p.c12 + p.c13)
    }
}

/// The two branches of a drive at one instant (docs/model.md §3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Branches {
    /// delta' (zero for the rigid axle).
    pub ddelta: f64,
    /// Twist rates psi2' - w2 = w1 + delta' - w2 and psi3' - w3 = w1 - delta' - w3.
    pub de2: f64,
    pub de3: f64,
    /// Branch moments M12 = c12 e2 + b12 e2', M13 = c13 e3 + b13 e3'.
    pub m12: f64,
    pub m13: f64,
}

/// The branches from the twists and the speeds [e2, e3, w1, w2, w3]. Linear: given the
/// twists' rates and the accelerations [e2', e3', w1', w2', w3'] instead, it gives delta'',
/// the twists' second derivatives and the moments' rates. Drive and vehicle share it.
pub(crate) fn branches(p: &Params, [e2, e3, w1, w2, w3]: [f64; 5]) -> Branches {
    let ddelta = match p.mechanism {
        Mechanism::RigidAxle => 0.0,
        Mechanism::Differential => delta_rate(p, [e2, e3, w1, w2, w3]),
    };
    let de2 = w1 + ddelta - w2;
    let de3 = w1 - ddelta - w3;
    Branches {
        ddelta,
        de2,
        de3,
        m12: p.c12 * e2 + p.b12 * de2,
        m13: p.c13 * e3 + p.b13 * de3,
    }
}

/// The generalized forces on u = (w1, w2, w3, v) applied by the motor (`m_motor`), the
/// branches (`m12`, `m13`) and the element forces `lam` along the rows G_e (contact i acts on
/// w_i with -r_i and on v with 1, rotation i on w_i). Linear: it maps rates to rates.
pub(crate) fn applied_forces(
    p: &Params,
    m_motor: f64,
    m12: f64,
    m13: f64,
    lam: &[f64; 4],
) -> [f64; 4] {
    [
        m_motor - m12 - m13,
        m12 - p.r2 * lam[C2] + lam[R2],
        m13 - p.r3 * lam[C3] + lam[R3],
        lam[C2] + lam[C3],
    ]
}

/// Evaluates the equations at state `y` under inputs `u` in the mode set `sys`.
pub(crate) fn evaluate(p: &Params, sys: &ModeSystem, y: &Vector, u: &Inputs) -> Eval {
    let (w1, w2, w3, v) = (y[ix::W1], y[ix::W2], y[ix::W3], y[ix::V]);
    let Branches {
        ddelta,
        de2,
        de3,
        m12,
        m13,
    } = branches(p, [y[ix::E2], y[ix::E3], w1, w2, w3]);
    let m_motor = p.motor_a - p.motor_b * w1 + u.tau_ext;
    let limits = Limits::new(p, u);
    let g = [v - p.r2 * w2, v - p.r3 * w3, w2, w3];
    // Applied forces: motor and branch moments, plus the sliding elements' forces λ_e G_eᵀ.
    let d = &sys.dir;
    let k = &limits.kin;
    let mut lam = [-k[0] * d[0], -k[1] * d[1], -k[2] * d[2], -k[3] * d[3]];
    let q = applied_forces(p, m_motor, m12, m13, &lam);
    let a = sys.acceleration(&q);
    if sys.rest {
        lam = rest_forces(p, u, q[1], q[2]);
    } else {
        for i in 0..4 {
            if d[i] == 0.0 {
                lam[i] = dot4(&sys.lam[i], &q);
            }
        }
    }
    Eval {
        m12,
        m13,
        ddelta,
        de2,
        de3,
        m_motor,
        a,
        lam,
        g,
        limits,
    }
}

/// Forces of the vehicle at rest on both wheels (w2 = w3 = v = 0 held). The wheel equations
/// 0 = M1i - r_i F_i - R_i and the vehicle's 0 = F2 + F3 leave one force undetermined (the
/// redundant constraint): they fix only the total R2/r2 + R3/r3 = M12/r2 + M13/r3 (the drive,
/// in force units). The rest condition of docs/model.md §4 is |drive| <= k (P2/r2 + P3/r3); we
/// take the resolution in which both wheels use the same fraction s = drive / capacity of
/// their rolling resistance, R_i = s k P_i, so |s| <= 1 is exactly that condition, and
/// F_i = (M1i - R_i) / r_i. Without rolling capacity (k = 0 or both wheels lifted) the drive
/// is split equally, R_i = drive r_i / 2, which violates the zero limits as soon as the drive
/// is not zero. Returns λ = (F2, F3, -R2, -R3).
fn rest_forces(p: &Params, u: &Inputs, m12: f64, m13: f64) -> [f64; 4] {
    let drive = m12 / p.r2 + m13 / p.r3;
    let capacity = p.k * (u.p2 / p.r2 + u.p3 / p.r3);
    let (rr2, rr3) = if capacity > 0.0 {
        let s = drive / capacity;
        (s * p.k * u.p2, s * p.k * u.p3)
    } else {
        (0.5 * drive * p.r2, 0.5 * drive * p.r3)
    };
    [(m12 - rr2) / p.r2, (m13 - rr3) / p.r3, -rr2, -rr3]
}

/// The right-hand side for the integrator: a mode set with its inputs as a function of time.
pub(crate) struct Rhs<'a> {
    pub p: &'a Params,
    pub sys: &'a ModeSystem,
    pub inputs: &'a super::inputs::InputFunction,
}

impl crate::solver::Rhs<DIM> for Rhs<'_> {
    fn eval(&self, t: f64, y: &Vector, dy: &mut Vector) {
        let u = self.inputs.at(t);
        let ev = evaluate(self.p, self.sys, y, &u);
        ev.rates(y, self.p, self.sys, dy);
    }
}

/// Switching functions, one pair per element, positive while the mode set is consistent:
/// stuck: S_e - λ_e and S_e + λ_e; sliding: d_e g_e (and an inactive +1).
pub(crate) fn switching(sys: &ModeSystem, ev: &Eval) -> [f64; EVENT_INDICATORS] {
    let mut h = [1.0; EVENT_INDICATORS];
    for e in 0..4 {
        match sys.modes[e] {
            Mode::Stuck => {
                let [below, above] = switches_of(e);
                h[below] = ev.limits.stat[e] - ev.lam[e];
                h[above] = ev.limits.stat[e] + ev.lam[e];
            }
            m => h[switches_of(e)[0]] = m.dir() * ev.g[e],
        }
    }
    h
}

/// Linear functionals l·y giving M12 and M13 (both are linear in the state), for the peak
/// search on a dense-output segment.
pub(crate) fn moment_functionals(p: &Params) -> [Vector; 2] {
    let mut l12 = [0.0; DIM];
    let mut l13 = [0.0; DIM];
    // de2 = w1 + delta' - w2, de3 = w1 - delta' - w3, delta' = d·y (differential): the
    // coefficients of d are delta_rate of the unit vectors.
    let mut dd = [0.0; DIM];
    if p.mechanism == Mechanism::Differential {
        for (k, i) in [ix::E2, ix::E3, ix::W1, ix::W2, ix::W3]
            .into_iter()
            .enumerate()
        {
            dd[i] = delta_rate(p, std::array::from_fn(|j| if j == k { 1.0 } else { 0.0 }));
        }
    }
    for i in 0..DIM {
        l12[i] = p.b12 * dd[i];
        l13[i] = -p.b13 * dd[i];
    }
    l12[ix::E2] += p.c12;
    l12[ix::W1] += p.b12;
    l12[ix::W2] -= p.b12;
    l13[ix::E3] += p.c13;
    l13[ix::W1] += p.b13;
    l13[ix::W3] -= p.b13;
    [l12, l13]
}

/// Puts the elements in `at_zero` exactly at g_e = 0: a wheel whose contact and rotation are
/// both at zero holds the vehicle (v = 0); a contact at zero rolls, w_i = v / r_i (docs/model.md
/// §4); a rotation at zero stops its wheel, w_i = 0.
pub(crate) fn project(p: &Params, at_zero: [bool; 4], y: &mut Vector) {
    if (at_zero[C2] && at_zero[R2]) || (at_zero[C3] && at_zero[R3]) {
        y[ix::V] = 0.0;
    }
    let v = y[ix::V];
    for (c, r, w, radius) in [(C2, R2, ix::W2, p.r2), (C3, R3, ix::W3, p.r3)] {
        if at_zero[c] {
            y[w] = v / radius;
        } else if at_zero[r] {
            y[w] = 0.0;
        }
    }
}
