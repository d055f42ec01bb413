//! What a [`Drive`] reports at the present: its real signals (docs/model.md §5) and their time
//! derivatives, contact modes, slip counters and the rest flag.

use super::Drive;
use super::dynamics::{
    C2, C3, DIM, Eval, Limits, Mode, R2, R3, Vector, applied_forces, branches, contact_of, ix,
};
use super::params::Params;
use super::{Signal, Wheel};
use crate::solver::Rhs as _;

impl Drive {
    /// A real output or local at the current time.
    #[inline]
    pub fn real(&self, s: Signal) -> f64 {
        real_at(&self.params, &self.y, &self.now, &self.peaks, s)
    }

    /// The first time derivative of `s` at the current time, where it is defined: not for the
    /// peaks, and not for the rail forces while the vehicle is at rest on both wheels (where
    /// they are statically indeterminate). At an event instant it is the derivative after it.
    pub fn derivative(&self, s: Signal) -> Option<f64> {
        let (p, y, ev) = (&self.params, &self.y, &self.now);
        let a = ev.a;
        let slope = self.inputs.ramp.slope;
        // The moments' rates: the branches of the twists' rates and the accelerations.
        let rates = branches(p, [ev.de2, ev.de3, a[0], a[1], a[2]]);
        let (dm12, dm13) = (rates.m12, rates.m13);
        let dm_motor = -p.motor_b * a[0] + slope.tau_ext;
        let mut dy = [0.0; DIM];
        self.rhs().eval(self.t, y, &mut dy);
        // Rates of the sliding elements' forces -K_e d_e; stuck ones react (0 here).
        let dkin = Limits::rate(p, &self.inputs.at(self.t), &slope).kin;
        let dlam: [f64; 4] = std::array::from_fn(|e| match self.sys.modes[e] {
            Mode::Stuck => 0.0,
            m => -dkin[e] * m.dir(),
        });
        let force_rate = |e: usize| -> Option<f64> {
            match self.sys.modes[e] {
                Mode::Stuck if self.sys.rest => None,
                Mode::Stuck => {
                    let dq = applied_forces(p, dm_motor, dm12, dm13, &dlam);
                    Some(self.sys.reaction(e, &dq))
                }
                _ => Some(dlam[e]),
            }
        };
        Some(match s {
            Signal::M12 => dm12,
            Signal::M13 => dm13,
            Signal::V20 => a[3] - p.r2 * a[1],
            Signal::V30 => a[3] - p.r3 * a[2],
            Signal::W1 => a[0],
            Signal::W2 => a[1],
            Signal::W3 => a[2],
            Signal::V => a[3],
            Signal::X => y[ix::V],
            Signal::F2 => return force_rate(C2),
            Signal::F3 => return force_rate(C3),
            Signal::MMotor => dm_motor,
            Signal::M12Peak | Signal::M13Peak => return None,
            Signal::WSlip2 => dy[ix::W_SLIP2],
            Signal::WSlip3 => dy[ix::W_SLIP3],
            Signal::EMotor => dy[ix::E_MOTOR],
            Signal::Phi1 => y[ix::W1],
            Signal::Phi2 => y[ix::W2],
            Signal::Phi3 => y[ix::W3],
            Signal::Delta => ev.ddelta,
            Signal::EKinetic => {
                p.j1 * y[ix::W1] * a[0]
                    + p.j2 * y[ix::W2] * a[1]
                    + p.j3 * y[ix::W3] * a[2]
                    + p.m * y[ix::V] * a[3]
            }
            Signal::EElastic => p.c12 * y[ix::E2] * ev.de2 + p.c13 * y[ix::E3] * ev.de3,
            Signal::EDamping => dy[ix::E_DAMP],
            Signal::ERolling => dy[ix::E_ROLL],
        })
    }

    /// Contact mode of a wheel: 0 stick, +1 skid (v_i0 > 0), -1 spin (v_i0 < 0).
    pub fn mode(&self, w: Wheel) -> i32 {
        self.sys.modes[contact_of(w)].code() as i32
    }

    /// Number of stick -> slip transitions of a wheel so far.
    pub fn slips(&self, w: Wheel) -> u32 {
        self.slips[contact_of(w)]
    }

    /// True while the vehicle is held at rest: some wheel sticks to its rail and is held by
    /// rolling resistance, so v = 0 is kept by the constraints.
    pub fn at_rest(&self) -> bool {
        let m = &self.sys.modes;
        (m[C2] == Mode::Stuck && m[R2] == Mode::Stuck)
            || (m[C3] == Mode::Stuck && m[R3] == Mode::Stuck)
    }
}

/// A real output or local as a function of the present: the parameters, the continuous state
/// `y`, its evaluation `ev` (of `y` and the inputs in the present modes) and the running
/// peaks. In model exchange this is every real output's value in Continuous-Time Mode
/// (the peaks are held between steps and events); `model::tangent`'s tests perturb it to
/// check the outputs' declared dependencies.
#[inline]
pub(crate) fn real_at(p: &Params, y: &Vector, ev: &Eval, peaks: &[f64; 2], s: Signal) -> f64 {
    match s {
        Signal::M12 => ev.m12,
        Signal::M13 => ev.m13,
        Signal::V20 => ev.g[C2],
        Signal::V30 => ev.g[C3],
        Signal::W1 => y[ix::W1],
        Signal::W2 => y[ix::W2],
        Signal::W3 => y[ix::W3],
        Signal::V => y[ix::V],
        Signal::X => y[ix::X],
        Signal::F2 => ev.force(C2),
        Signal::F3 => ev.force(C3),
        Signal::MMotor => ev.m_motor,
        Signal::M12Peak => peaks[0],
        Signal::M13Peak => peaks[1],
        Signal::WSlip2 => y[ix::W_SLIP2],
        Signal::WSlip3 => y[ix::W_SLIP3],
        Signal::EMotor => y[ix::E_MOTOR],
        Signal::Phi1 => y[ix::PHI1],
        Signal::Phi2 => y[ix::PHI1] + y[ix::DELTA] - y[ix::E2],
        Signal::Phi3 => y[ix::PHI1] - y[ix::DELTA] - y[ix::E3],
        Signal::Delta => y[ix::DELTA],
        Signal::EKinetic => {
            0.5 * (p.j1 * y[ix::W1].powi(2)
                + p.j2 * y[ix::W2].powi(2)
                + p.j3 * y[ix::W3].powi(2)
                + p.m * y[ix::V].powi(2))
        }
        Signal::EElastic => 0.5 * (p.c12 * y[ix::E2].powi(2) + p.c13 * y[ix::E3].powi(2)),
        Signal::EDamping => y[ix::E_DAMP],
        Signal::ERolling => y[ix::E_ROLL],
    }
}
