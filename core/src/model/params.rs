//! Parameters of the drive (docs/model.md §6) and their validation.

use fmu_interface::ValueError;
use serde::{Deserialize, Serialize};

/// Which transmission connects the rotor to the two wheels (docs/model.md §1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mechanism {
    /// Both branches driven from one rotor angle: statically indeterminate (paper eq. 2-6).
    RigidAxle = 1,
    /// Ideal massless differential: M12 = M13 at every instant (paper eq. 7).
    Differential = 2,
}

impl Mechanism {
    /// The enumeration value used by the FMU (`Mechanism` type in the model description).
    pub fn from_index(i: i32) -> Option<Mechanism> {
        match i {
            1 => Some(Mechanism::RigidAxle),
            2 => Some(Mechanism::Differential),
            _ => None,
        }
    }
}

/// Physical parameters. Defaults are the paper's parameter set (docs/model.md §6).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    pub mechanism: Mechanism,
    /// Rotor inertia reduced to the wheel axis, kg m².
    pub j1: f64,
    /// Left / right branch inertia, kg m².
    pub j2: f64,
    pub j3: f64,
    /// Branch torsional stiffness, N m/rad.
    pub c12: f64,
    pub c13: f64,
    /// Branch damping, N m s/rad.
    pub b12: f64,
    pub b13: f64,
    /// Motor characteristic M = a - b*w1: N m and N m s/rad.
    pub motor_a: f64,
    pub motor_b: f64,
    /// Wheel radii, m.
    pub r2: f64,
    pub r3: f64,
    /// Coefficient of rolling friction (a length), m.
    pub k: f64,
    /// Kinetic / static friction coefficient, in (0, 1].
    pub fk_ratio: f64,
    /// Mass carried by this drive (half the vehicle), kg.
    pub m: f64,
    /// The mechanism as a plain Integer, for importers that ignore Enumerations (libcosim):
    /// 0 leaves [`Params::mechanism`] as it is set, 1 or 2 sets it (see
    /// [`Params::set_mechanism_code`]).
    pub mechanism_code: i32,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            mechanism: Mechanism::RigidAxle,
            j1: 850.0,
            j2: 400.0,
            j3: 400.0,
            c12: 4e6,
            c13: 4e6,
            b12: 1e4,
            b13: 1e4,
            motor_a: 7200.0,
            motor_b: 25400.0,
            r2: 0.4989,
            r3: 0.5011,
            k: 0.0012,
            fk_ratio: 0.6,
            m: 95000.0,
            mechanism_code: 0,
        }
    }
}

impl Params {
    /// `mechanism_code = code` (0, 1 or 2; the glue checks the range): 1 or 2 sets the
    /// mechanism as well, 0 leaves it as `mechanism` says.
    pub fn set_mechanism_code(&mut self, code: i32) {
        self.mechanism_code = code;
        if let Some(m) = Mechanism::from_index(code) {
            self.mechanism = m;
        }
    }

    /// Every parameter under the rule its declaration gives ([`super::variables`]), then
    /// their proportions.
    pub fn validate(&self) -> Result<(), ValueError> {
        super::variables::RAILDRIVE.validate_params(self)?;
        // Set after mechanism_code, mechanism may contradict it: say so rather than pick one.
        if self.mechanism_code != 0 && self.mechanism_code != self.mechanism as i32 {
            return Err(ValueError {
                name: "mechanism_code".into(),
                value: f64::from(self.mechanism_code),
                text: None,
                rule: "contradicts mechanism, set to the other mechanism after it: set one of \
                       the two (mechanism_code = 0 leaves the choice to mechanism)"
                    .into(),
            });
        }
        // Each value may be fine and their proportions still leave the stick constraints
        // without an accurate solution (m = 1e308 against J2 = 400, say).
        if !super::dynamics::constraints_solvable(self) {
            return Err(ValueError {
                name: "m".into(),
                value: self.m,
                text: None,
                rule: "out of all proportion to J1, J2, J3, r2 and r3: the contact constraints \
                       are numerically singular"
                    .into(),
            });
        }
        Ok(())
    }
}
