//! The exact Jacobian of the state derivative within one mode set (docs/model.md, "Model
//! Exchange"), as a directional derivative: J_y·dy + J_u·du.
//!
//! Within a mode set the accelerations are linear in the state and in the sliding elements'
//! forces (the maps of [`ModeSystem`]); the forces K_e = ratio·f0_i·P_i are products of
//! inputs, and the energy rates are products of state components. The chain rule through the
//! same linear maps [`evaluate`](super::dynamics::evaluate) uses gives the derivative exactly,
//! up to rounding: no differencing step.

use super::dynamics::{
    C2, C3, DIM, Eval, Limits, ModeSystem, R2, R3, Vector, applied_forces, delta_rate, ix,
};
use super::inputs::Inputs;
use super::params::{Mechanism, Params};

/// d f(y, u) along (dy, du) in the mode set `sys`, at the state `y` with inputs `u`, whose
/// evaluation is `ev`.
pub(crate) fn tangent(
    p: &Params,
    sys: &ModeSystem,
    y: &Vector,
    u: &Inputs,
    ev: &Eval,
    dy: &Vector,
    du: &Inputs,
) -> Vector {
    let twists = [dy[ix::E2], dy[ix::E3], dy[ix::W1], dy[ix::W2], dy[ix::W3]];
    let d_ddelta = match p.mechanism {
        Mechanism::RigidAxle => 0.0,
        Mechanism::Differential => delta_rate(p, twists),
    };
    let d_de2 = dy[ix::W1] + d_ddelta - dy[ix::W2];
    let d_de3 = dy[ix::W1] - d_ddelta - dy[ix::W3];
    let dm12 = p.c12 * dy[ix::E2] + p.b12 * d_de2;
    let dm13 = p.c13 * dy[ix::E3] + p.b13 * d_de3;
    let dm_motor = -p.motor_b * dy[ix::W1] + du.tau_ext;
    // The sliding elements' forces -K_e d_e change with the inputs only (product rule).
    let dkin = Limits::rate(p, u, du).kin;
    let dir: [f64; 4] = sys.modes.map(|m| m.dir());
    let dlam: [f64; 4] = std::array::from_fn(|e| -dkin[e] * dir[e]);
    let da = sys.acceleration(&applied_forces(p, dm_motor, dm12, dm13, &dlam));
    let dg = [
        dy[ix::V] - p.r2 * dy[ix::W2],
        dy[ix::V] - p.r3 * dy[ix::W3],
        dy[ix::W2],
        dy[ix::W3],
    ];
    // Dissipation K_e d_e g_e of a sliding element: dK d g + K d dg.
    let ddiss = |e: usize| dir[e] * (dkin[e] * ev.g[e] + ev.limits.kin[e] * dg[e]);
    let mut df = [0.0; DIM];
    df[ix::PHI1] = dy[ix::W1];
    df[ix::W1] = da[0];
    df[ix::E2] = d_de2;
    df[ix::W2] = da[1];
    df[ix::E3] = d_de3;
    df[ix::W3] = da[2];
    df[ix::DELTA] = d_ddelta;
    df[ix::X] = dy[ix::V];
    df[ix::V] = da[3];
    df[ix::E_MOTOR] = dm_motor * y[ix::W1] + ev.m_motor * dy[ix::W1];
    df[ix::W_SLIP2] = ddiss(C2);
    df[ix::W_SLIP3] = ddiss(C3);
    df[ix::E_DAMP] = 2.0 * (p.b12 * ev.de2 * d_de2 + p.b13 * ev.de3 * d_de3);
    df[ix::E_ROLL] = ddiss(R2) + ddiss(R3);
    df
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::dynamics::{Mode, evaluate};
    use crate::model::variables::RAILDRIVE;
    use fmu_interface::Access;

    const MODES: [Mode; 3] = [Mode::Stuck, Mode::Pos, Mode::Neg];

    /// Every mode set of both mechanisms, with the paper's parameters made asymmetric (the
    /// branches' damping and stiffness differ: no coefficient cancels) and a state and inputs
    /// where no component is zero.
    fn every_mode_set() -> Vec<(Params, ModeSystem, Vector, Inputs)> {
        let y: Vector =
            std::array::from_fn(|i| 0.3 + 0.17 * i as f64 * if i % 2 == 0 { 1.0 } else { -1.0 });
        let u = Inputs {
            tau_ext: 700.0,
            f0_2: 0.21,
            f0_3: 0.27,
            p2: 3.0e5,
            p3: 5.0e5,
        };
        let mut all = Vec::new();
        for mechanism in [Mechanism::RigidAxle, Mechanism::Differential] {
            let d = Params::default();
            let p = Params {
                mechanism,
                b13: 1.3 * d.b13,
                c13: 0.9 * d.c13,
                ..d
            };
            for code in 0..81 {
                let modes = std::array::from_fn(|e| MODES[(code / 3usize.pow(e as u32)) % 3]);
                all.push((p, ModeSystem::new(&p, modes), y, u));
            }
        }
        all
    }

    fn rhs(p: &Params, sys: &ModeSystem, y: &Vector, u: &Inputs) -> Vector {
        let mut f = [0.0; DIM];
        evaluate(p, sys, y, u).rates(y, p, sys, &mut f);
        f
    }

    /// The knowns of the Jacobian: the 14 states, then the 5 inputs, as unit directions.
    fn directions() -> Vec<(Vector, Inputs, &'static str)> {
        let mut out: Vec<(Vector, Inputs, &'static str)> = Vec::new();
        let states = RAILDRIVE.continuous_states();
        for (k, &(vr, _)) in states.iter().enumerate() {
            let mut dy = [0.0; DIM];
            dy[k] = 1.0;
            out.push((dy, Inputs::ZERO, RAILDRIVE.variables[vr as usize].name));
        }
        for v in RAILDRIVE.variables {
            if let Access::Input(f) = &v.access {
                let mut du = Inputs::ZERO;
                *(f.slot)(&mut du) = 1.0;
                out.push(([0.0; DIM], du, v.name));
            }
        }
        out
    }

    fn axpy(y: &Vector, s: f64, d: &Vector) -> Vector {
        std::array::from_fn(|i| y[i] + s * d[i])
    }

    fn add(u: &Inputs, s: f64, d: &Inputs) -> Inputs {
        Inputs {
            tau_ext: u.tau_ext + s * d.tau_ext,
            f0_2: u.f0_2 + s * d.f0_2,
            f0_3: u.f0_3 + s * d.f0_3,
            p2: u.p2 + s * d.p2,
            p3: u.p3 + s * d.p3,
        }
    }

    #[test]
    fn the_tangent_equals_central_differences_in_every_mode_set() {
        for (p, sys, y, u) in every_mode_set() {
            let ev = evaluate(&p, &sys, &y, &u);
            for (dy, du, name) in directions() {
                let exact = tangent(&p, &sys, &y, &u, &ev, &dy, &du);
                // The derivative is at most quadratic along any one direction: central
                // differences are exact up to rounding, for a step of any size.
                let h = 1e-3 * if du == Inputs::ZERO { 1.0 } else { 1.0e3 };
                let fp = rhs(&p, &sys, &axpy(&y, h, &dy), &add(&u, h, &du));
                let fm = rhs(&p, &sys, &axpy(&y, -h, &dy), &add(&u, -h, &du));
                let scale = exact.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                for i in 0..DIM {
                    let numeric = (fp[i] - fm[i]) / (2.0 * h);
                    assert!(
                        (numeric - exact[i]).abs() <= 1e-7 * scale.max(1e-9),
                        "{:?} {:?}, d der[{i}] / d {name}: exact {}, differences {numeric}",
                        p.mechanism,
                        sys.modes,
                        exact[i]
                    );
                }
            }
        }
    }

    #[test]
    fn the_declared_derivative_dependencies_are_the_true_ones() {
        let names = directions();
        let states = RAILDRIVE.continuous_states();
        let mut union = vec![vec![false; names.len()]; DIM];
        for (p, sys, y, u) in every_mode_set() {
            let ev = evaluate(&p, &sys, &y, &u);
            for (j, (dy, du, _)) in names.iter().enumerate() {
                let col = tangent(&p, &sys, &y, &u, &ev, dy, du);
                for i in 0..DIM {
                    union[i][j] |= col[i] != 0.0;
                }
            }
        }
        let mut wrong = Vec::new();
        for (i, &(_, der)) in states.iter().enumerate() {
            let v = &RAILDRIVE.variables[der as usize];
            let found: Vec<&str> = (0..names.len())
                .filter(|&j| union[i][j])
                .map(|j| names[j].2)
                .collect();
            let mut declared: Vec<&str> = v.depends_on.to_vec();
            let mut found_sorted = found.clone();
            declared.sort_unstable();
            found_sorted.sort_unstable();
            if found_sorted != declared {
                wrong.push(format!(
                    "{}: found {found_sorted:?}, declared {declared:?}",
                    v.name
                ));
            }
        }
        assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    }

    /// Every real output's `depends_on` is exactly the states and inputs its value in
    /// Continuous-Time Mode (a function of the present state, evaluated with the inputs in the
    /// present modes) moves with, in some mode set of either mechanism: perturbed both ways
    /// along each known. The peaks are held between steps and events: declared on all knowns
    /// (no `dependencies` attribute), with nothing in `depends_on`.
    #[test]
    fn the_declared_output_dependencies_are_the_true_ones() {
        use crate::model::Signal;
        use crate::model::outputs::real_at;
        let names = directions();
        let outputs: Vec<_> = RAILDRIVE
            .variables
            .iter()
            .filter_map(|v| match v.access {
                Access::Output(s) => Some((v, Signal::ALL[s])),
                _ => None,
            })
            .collect();
        let mut union = vec![vec![false; names.len()]; outputs.len()];
        let peaks = [1.0e4, 2.0e4];
        for (p, sys, y, u) in every_mode_set() {
            let ev = evaluate(&p, &sys, &y, &u);
            for (j, (dy, du, _)) in names.iter().enumerate() {
                let h = 1e-3 * if *du == Inputs::ZERO { 1.0 } else { 1.0e3 };
                let (yp, up) = (axpy(&y, h, dy), add(&u, h, du));
                let (ym, um) = (axpy(&y, -h, dy), add(&u, -h, du));
                let evp = evaluate(&p, &sys, &yp, &up);
                let evm = evaluate(&p, &sys, &ym, &um);
                for (i, &(_, s)) in outputs.iter().enumerate() {
                    let base = real_at(&p, &y, &ev, &peaks, s);
                    union[i][j] |= real_at(&p, &yp, &evp, &peaks, s) != base
                        || real_at(&p, &ym, &evm, &peaks, s) != base;
                }
            }
        }
        let mut wrong = Vec::new();
        for (i, &(v, _)) in outputs.iter().enumerate() {
            let mut found: Vec<&str> = (0..names.len())
                .filter(|&j| union[i][j])
                .map(|j| names[j].2)
                .collect();
            let mut declared: Vec<&str> = v.depends_on.to_vec();
            found.sort_unstable();
            declared.sort_unstable();
            if v.on_all_knowns {
                if !(declared.is_empty() && found.is_empty()) {
                    wrong.push(format!("{}: on all knowns, found {found:?}", v.name));
                }
            } else if found != declared {
                wrong.push(format!(
                    "{}: found {found:?}, declared {declared:?}",
                    v.name
                ));
            }
        }
        assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    }
}
