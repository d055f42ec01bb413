//! The real-valued quantities a [`Drive`](super::Drive) reports (docs/model.md §5), and the
//! events it reports as they happen.

use fmu_interface::Num;
use std::fmt;

/// A real-valued output or inspectable local of the drive, evaluated at the current time.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Signal {
    /// Branch moments, elastic plus dissipative (paper M12R, M13R), N m.
    M12,
    M13,
    /// Contact-point slip velocities v - r_i*w_i, m/s.
    V20,
    V30,
    /// Rotor and wheel speeds, rad/s.
    W1,
    W2,
    W3,
    /// Vehicle velocity m/s and position m.
    V,
    X,
    /// Tangential rail forces on the vehicle, forward positive, N.
    F2,
    F3,
    /// Total motor torque a - b*w1 + tau_ext, N m.
    MMotor,
    /// Running maxima of abs(M12), abs(M13) over the internal solution, N m.
    M12Peak,
    M13Peak,
    /// Friction work dissipated at each contact, J.
    WSlip2,
    WSlip3,
    /// Work done by the motor, J.
    EMotor,
    /// Angles: rotor, wheels, half the differential's output-shaft angle, rad.
    Phi1,
    Phi2,
    Phi3,
    Delta,
    /// Energy terms of the balance E_motor = kinetic + elastic + damping + rolling + slip, J.
    EKinetic,
    EElastic,
    EDamping,
    ERolling,
}

impl Signal {
    /// Every signal, in declaration order: `Signal::ALL[s as usize] == s`.
    pub const ALL: [Signal; 25] = [
        Signal::M12,
        Signal::M13,
        Signal::V20,
        Signal::V30,
        Signal::W1,
        Signal::W2,
        Signal::W3,
        Signal::V,
        Signal::X,
        Signal::F2,
        Signal::F3,
        Signal::MMotor,
        Signal::M12Peak,
        Signal::M13Peak,
        Signal::WSlip2,
        Signal::WSlip3,
        Signal::EMotor,
        Signal::Phi1,
        Signal::Phi2,
        Signal::Phi3,
        Signal::Delta,
        Signal::EKinetic,
        Signal::EElastic,
        Signal::EDamping,
        Signal::ERolling,
    ];
}

/// Which wheel: 2 (left) or 3 (right), as in the paper's indices.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Wheel {
    Left,
    Right,
}

impl Wheel {
    /// The paper's index: 2 (left) or 3 (right).
    pub fn number(self) -> u8 {
        match self {
            Wheel::Left => 2,
            Wheel::Right => 3,
        }
    }
}

/// A contact-mode or rolling-direction change, reported as it happens inside an advance
/// (the FMU logs these under `logEvents`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModeEvent {
    pub time: f64,
    pub kind: EventKind,
    pub wheel: Wheel,
    /// Old and new mode: for a contact 0 stick, +1 skid, -1 spin; for a wheel's rotation
    /// 0 held by rolling resistance, +1 / -1 turning forward / backward.
    pub old: i8,
    pub new: i8,
    /// The element's force at the event (contact: F_i in N; rotation: rolling moment in N m)
    /// and its static limit (f0_i*P_i or k*P_i).
    pub force: f64,
    pub limit: f64,
}

impl fmt::Display for ModeEvent {
    /// `t = 25.31 s: wheel 2 contact stick -> skid (force -103000 N, limit 103000 N)`
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (what, names, unit) = match self.kind {
            EventKind::Contact => ("contact", ["spin", "stick", "skid"], "N"),
            EventKind::Rotation => ("rotation", ["backward", "held", "forward"], "N.m"),
        };
        let name = |m: i8| {
            names
                .get((i32::from(m) + 1) as usize)
                .copied()
                .unwrap_or("?")
        };
        write!(
            f,
            "t = {} s: wheel {} {what} {} -> {} (force {} {unit}, limit {} {unit})",
            Num(self.time),
            self.wheel.number(),
            name(self.old),
            name(self.new),
            Num(self.force),
            Num(self.limit)
        )
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EventKind {
    /// Wheel-rail contact: stick / skid / spin.
    Contact,
    /// Wheel rotation against rolling resistance: turning forward, backward, or held.
    Rotation,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn events_name_the_wheel_modes_force_and_limit() {
        let e = ModeEvent {
            time: 25.3,
            kind: EventKind::Contact,
            wheel: Wheel::Left,
            old: 0,
            new: 1,
            force: -103000.0,
            limit: 103000.0,
        };
        assert_eq!(
            e.to_string(),
            "t = 25.3 s: wheel 2 contact stick -> skid (force -103000 N, limit 103000 N)"
        );
    }
}
