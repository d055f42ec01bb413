//! The unilateral contact of a wheel with its rail (docs/vehicle.md section 2): a massless
//! Kelvin-Voigt spring-damper with compression d = zeta - u (rail height less tread height),
//!
//! ```text
//! P = kv d + dv d'   in contact,   P = 0   lifted,
//! ```
//!
//! and the switching functions of lift-off and touch-down with a force hysteresis.
//!
//! **Hysteresis.** A wheel in contact lifts off when P falls through -[`LIFT_MARGIN`]; a
//! lifted wheel touches down when min(kv d, kv d + dv d') rises through [`TOUCH_LEVEL`]. The
//! band of 0.5 N (within the 1 N the contract allows) keeps a wheel resting at zero load from
//! a Zeno sequence of lift-offs and touch-downs: a wheel that has just touched down carries
//! at least TOUCH_LEVEL, far from lifting again, and one that has just lifted has its touch
//! function at TOUCH_LEVEL + LIFT_MARGIN or more. The tiny lift margin lets the start rest a
//! wheel at exactly zero load (±1e-10 N of rounding) without firing at once. In contact the
//! load used everywhere is max(P, 0): within the margin the contact carries nothing.

/// A wheel in contact lifts off when its load falls through -LIFT_MARGIN, N.
pub const LIFT_MARGIN: f64 = 1e-6;
/// A lifted wheel touches down when min(kv d, kv d + dv d') rises through TOUCH_LEVEL, N.
pub const TOUCH_LEVEL: f64 = 0.5;

/// The contact law of one wheel: stiffness kv (N/m) and damping dv (N s/m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactLaw {
    pub kv: f64,
    pub dv: f64,
}

impl ContactLaw {
    /// kv d + dv d': the load while in contact, before the clamp (N).
    pub fn force(&self, d: f64, d_rate: f64) -> f64 {
        self.kv * d + self.dv * d_rate
    }

    /// The load the contact carries: max(kv d + dv d', 0) in contact, 0 lifted.
    pub fn load(&self, in_contact: bool, d: f64, d_rate: f64) -> f64 {
        if in_contact {
            self.force(d, d_rate).max(0.0)
        } else {
            0.0
        }
    }

    /// The switching function of the contact state, positive while it holds: in contact
    /// P + LIFT_MARGIN (lifts off when it falls through zero), lifted
    /// TOUCH_LEVEL - min(kv d, kv d + dv d') (touches down when it falls through zero).
    pub fn switching(&self, in_contact: bool, d: f64, d_rate: f64) -> f64 {
        let p = self.force(d, d_rate);
        if in_contact {
            p + LIFT_MARGIN
        } else {
            TOUCH_LEVEL - (self.kv * d).min(p)
        }
    }

    /// Elastic energy of the track spring in contact, kv d² / 2 (d > 0 while in contact:
    /// P = kv d + dv d' cannot stay positive through d = 0 falling), J.
    pub fn elastic(&self, d: f64) -> f64 {
        0.5 * self.kv * d * d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const LAW: ContactLaw = ContactLaw { kv: 1e8, dv: 5e5 };

    /// The band between the two thresholds: wherever one state's function is at zero (it
    /// just switched), the other state's function is positive, so the new state does not
    /// switch back at once: over a grid of compressions and rates across both thresholds.
    #[test]
    fn hysteresis_keeps_a_switch_from_reversing_at_once() {
        let mut checked = 0;
        for i in -200..=200 {
            let d = f64::from(i) * 5e-11;
            for k in -200..=200 {
                let rate = f64::from(k) * 1e-8;
                let touch = LAW.switching(false, d, rate);
                let lift = LAW.switching(true, d, rate);
                if touch <= 0.0 {
                    // Touched down: carries at least TOUCH_LEVEL.
                    assert!(lift >= TOUCH_LEVEL, "d {d}, d' {rate}: lift {lift}");
                    checked += 1;
                }
                if lift <= 0.0 {
                    // Lifted: needs TOUCH_LEVEL + LIFT_MARGIN more to touch down.
                    assert!(
                        touch >= TOUCH_LEVEL + LIFT_MARGIN,
                        "d {d}, d' {rate}: touch {touch}"
                    );
                    checked += 1;
                }
            }
        }
        assert!(
            checked > 1000,
            "the grid crosses both thresholds ({checked} points)"
        );
    }

    /// A wheel resting at zero load (rounding of ±1e-10 N) does not lift off.
    #[test]
    fn zero_load_in_contact_does_not_lift_off() {
        for p in [-1e-10, 0.0, 1e-10] {
            assert!(LAW.switching(true, p / LAW.kv, 0.0) > 0.0);
        }
        assert!(LAW.switching(true, -2.0 * LIFT_MARGIN / LAW.kv, 0.0) < 0.0);
    }

    /// Touch-down needs both the spring and the spring-damper at TOUCH_LEVEL: a wheel that
    /// approaches fast (dv d' large) but is not yet compressed stays lifted.
    #[test]
    fn touch_down_needs_compression() {
        let approaching = LAW.switching(false, 0.1 / LAW.kv, 1e-3);
        assert!(approaching > 0.0, "{approaching}");
        assert!(LAW.switching(false, 0.6 / LAW.kv, 1e-3) < 0.0);
        // Compressed but separating fast: kv d + dv d' below the level.
        assert!(LAW.switching(false, 0.6 / LAW.kv, -1e-3) > 0.0);
    }

    #[test]
    fn load_is_clamped_and_zero_when_lifted() {
        assert_eq!(LAW.load(true, 1e-3, -1.0), 0.0);
        assert_eq!(LAW.load(false, 1e-3, 0.0), 0.0);
        let load = LAW.load(true, 1e-3, 1e-4);
        assert!((load - (1e5 + 50.0)).abs() < 1e-9, "{load}");
    }
}
