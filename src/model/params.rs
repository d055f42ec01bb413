//! Parameters of the drive (MODEL.md §6, INTERFACE.md "Parameters") and their validation.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Which transmission connects the rotor to the two wheels (MODEL.md §1).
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

/// Physical parameters. Defaults are the paper's parameter set (MODEL.md §6).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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
        }
    }
}

/// A parameter (or input) value that breaks a rule: names the variable, its value and the rule.
#[derive(Clone, Debug, PartialEq)]
pub struct ValueError {
    pub name: &'static str,
    pub value: f64,
    pub rule: &'static str,
}

impl fmt::Display for ValueError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} = {} is invalid: {}",
            self.name,
            super::Num(self.value),
            self.rule
        )
    }
}

impl std::error::Error for ValueError {}

/// Checks one value against a rule; `ok` is the predicate on finite values.
pub(crate) fn check(
    name: &'static str,
    value: f64,
    ok: fn(f64) -> bool,
    rule: &'static str,
) -> Result<(), ValueError> {
    if !value.is_finite() {
        return Err(ValueError {
            name,
            value,
            rule: "must be a finite number",
        });
    }
    if ok(value) {
        Ok(())
    } else {
        Err(ValueError { name, value, rule })
    }
}

pub(crate) fn positive(v: f64) -> bool {
    v > 0.0
}
pub(crate) fn non_negative(v: f64) -> bool {
    v >= 0.0
}
fn any(_: f64) -> bool {
    true
}
fn unit_interval(v: f64) -> bool {
    v > 0.0 && v <= 1.0
}

impl Params {
    /// Every parameter with its FMU name, value and rule, in model-description order.
    pub fn validate(&self) -> Result<(), ValueError> {
        const POS: &str = "must be > 0";
        const NONNEG: &str = "must be >= 0";
        check("J1", self.j1, positive, POS)?;
        check("J2", self.j2, positive, POS)?;
        check("J3", self.j3, positive, POS)?;
        check("c12", self.c12, positive, POS)?;
        check("c13", self.c13, positive, POS)?;
        check("b12", self.b12, non_negative, NONNEG)?;
        check("b13", self.b13, non_negative, NONNEG)?;
        check("motor.a", self.motor_a, any, "")?;
        check("motor.b", self.motor_b, non_negative, NONNEG)?;
        check("r2", self.r2, positive, POS)?;
        check("r3", self.r3, positive, POS)?;
        check("k", self.k, non_negative, NONNEG)?;
        check(
            "fk_ratio",
            self.fk_ratio,
            unit_interval,
            "must lie in (0, 1]",
        )?;
        check("m", self.m, positive, POS)?;
        // Each value may be fine and their proportions still leave the stick constraints
        // without an accurate solution (m = 1e308 against J2 = 400, say).
        if !super::dynamics::constraints_solvable(self) {
            return Err(ValueError {
                name: "m",
                value: self.m,
                rule: "out of all proportion to J1, J2, J3, r2 and r3: the contact constraints \
                       are numerically singular",
            });
        }
        Ok(())
    }
}
