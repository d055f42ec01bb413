//! The rail forces, rolling moments and accelerations of the four wheels and the vehicle in
//! one contact mode (docs/vehicle.md section 4): RailDrive's contact modes and rolling
//! resistance (docs/model.md section 4) for four wheels on one vehicle speed.
//!
//! With M1j wheel j's branch moment, P_j its load and r_j, J_j its radius and inertia:
//!
//! - lifted: F_j = R_j = 0, J_j w_j' = M1j (it turns freely);
//! - slipping (c_j = +1 skid, -1 spin): F_j = -c_j fk_ratio f0_j P_j; turning (s_j = +-1):
//!   R_j = k P_j s_j, J_j w_j' = M1j - r_j F_j - R_j; held (s_j = 0): w_j' = 0,
//!   R_j = M1j - r_j F_j;
//! - moving vehicle (veh = +-1), sticking wheels: R_j = k P_j veh, w_j' = v' / r_j and
//!   v' (M + sum_stick J_j / r_j^2) = sum_stick (M1j - R_j) / r_j + sum_others F_j, then
//!   F_j = (M1j - R_j - J_j v' / r_j) / r_j;
//! - vehicle at rest (veh = 0): v' = 0, the sticking wheels held, and the static rolling
//!   moments shared in proportion to the loads: with the demand
//!   N = sum_stick M1j / r_j + sum_others F_j and the capacity Dk = sum_stick k P_j / r_j,
//!   R_j = (N / Dk) k P_j and F_j = (M1j - R_j) / r_j, so that sum_j F_j = 0. The rest holds
//!   while |N| <= Dk.

use crate::model::Params;
use serde::{Deserialize, Serialize};

/// The contact mode of one wheel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct WheelMode {
    /// In contact with its rail.
    pub on: bool,
    /// Contact mode: 0 stick, +1 skid (v0 > 0), -1 spin (v0 < 0); 0 while lifted.
    pub c: i8,
    /// Rotation sign, 0 held at w = 0; for a sticking wheel the vehicle's direction; 0 while
    /// lifted.
    pub s: i8,
}

impl WheelMode {
    /// In contact and sticking: it rolls with the vehicle, w = v / r.
    pub fn sticking(&self) -> bool {
        self.on && self.c == 0
    }
}

/// The contact modes of the four wheels (A2, A3, B2, B3) and the vehicle's direction of
/// travel (`veh`: 0 at rest).
#[derive(Clone, Copy, Debug, Eq, Serialize, Deserialize)]
pub struct VehicleMode {
    pub wheels: [WheelMode; 4],
    pub veh: i8,
}

/// Field by field as a derived comparison, but without an early exit (a kept evaluation's
/// key compares the mode at every output read).
impl PartialEq for VehicleMode {
    fn eq(&self, other: &VehicleMode) -> bool {
        let VehicleMode { wheels, veh } = self;
        wheels
            .iter()
            .zip(&other.wheels)
            .fold(*veh == other.veh, |all, (a, b)| {
                let WheelMode { on, c, s } = a;
                all & (*on == b.on) & (*c == b.c) & (*s == b.s)
            })
    }
}

/// What the wheels' running gear needs from the parameters: the vehicle's mass, each wheel's
/// radius and inertia, the rolling-resistance length k and fk_ratio (shared by both groups),
/// and what [`forces`] divides by, inverted once (a division costs as much as a dozen
/// multiplications, and the forces are evaluated at every stage of every step). Derived
/// from the parameters only ([`RunningGear::new`]): an FMU state holds the parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunningGear {
    pub mass: f64,
    pub radius: [f64; 4],
    pub inertia: [f64; 4],
    pub k: f64,
    pub fk_ratio: f64,
    /// 1 / r_j.
    per_radius: [f64; 4],
    /// J_j / r_j^2: a sticking wheel's inertia as a mass on the vehicle.
    rolling_mass: [f64; 4],
}

impl RunningGear {
    /// The running gear of drive groups `front` (A) and `rear` (B) on a vehicle of `mass`:
    /// wheel 2 of each group on the left rail, wheel 3 on the right. k and fk_ratio are the
    /// front group's (the vehicle shares them).
    pub fn new(front: &Params, rear: &Params, mass: f64) -> RunningGear {
        let radius = [front.r2, front.r3, rear.r2, rear.r3];
        let inertia = [front.j2, front.j3, rear.j2, rear.j3];
        RunningGear {
            mass,
            radius,
            inertia,
            k: front.k,
            fk_ratio: front.fk_ratio,
            per_radius: radius.map(|r| 1.0 / r),
            rolling_mass: std::array::from_fn(|j| inertia[j] / (radius[j] * radius[j])),
        }
    }
}

/// The static rolling moments' share at rest: demand N and capacity Dk (N, forces).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RestShare {
    pub demand: f64,
    pub capacity: f64,
}

/// Forces and accelerations in one mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Forces {
    /// Rail force on the vehicle F_j, N.
    pub f: [f64; 4],
    /// Rolling-resistance moment R_j against the wheel's rotation, N m.
    pub rolling: [f64; 4],
    /// Wheel accelerations w_j', rad/s².
    pub w_dot: [f64; 4],
    /// Vehicle acceleration v', m/s².
    pub v_dot: f64,
    /// At rest (veh = 0): the demand and capacity of the rolling moments.
    pub rest: Option<RestShare>,
}

impl Forces {
    /// F_total = sum_j F_j: the traction, also the weight-transfer force of the frame.
    pub fn total(&self) -> f64 {
        self.f.iter().sum()
    }
}

/// The forces in `mode` with the branch moments `branch` (M1j), the loads `loads` (P_j, N)
/// and the static friction coefficients `f0`.
pub fn forces(
    gear: &RunningGear,
    mode: &VehicleMode,
    branch: &[f64; 4],
    loads: &[f64; 4],
    f0: &[f64; 4],
) -> Forces {
    let (r, inertia, per_r) = (&gear.radius, &gear.inertia, &gear.per_radius);
    let kp = loads.map(|p| gear.k * p);
    let mut f = [0.0; 4];
    let mut rolling = [0.0; 4];
    let mut w_dot = [0.0; 4];
    for (j, w) in mode.wheels.iter().enumerate() {
        if !w.on {
            w_dot[j] = branch[j] / inertia[j];
        } else if w.c != 0 {
            f[j] = -f64::from(w.c) * gear.fk_ratio * f0[j] * loads[j];
        }
    }
    let sticking: [bool; 4] = mode.wheels.map(|w| w.sticking());
    let mut v_dot = 0.0;
    let mut rest = None;
    if mode.veh == 0 {
        let (mut demand, mut capacity) = (0.0, 0.0);
        for j in 0..4 {
            if sticking[j] {
                demand += branch[j] * per_r[j];
                capacity += kp[j] * per_r[j];
            } else {
                demand += f[j];
            }
        }
        let ratio = if capacity != 0.0 {
            demand / capacity
        } else {
            0.0
        };
        for j in (0..4).filter(|&j| sticking[j]) {
            rolling[j] = ratio * kp[j];
            f[j] = (branch[j] - rolling[j]) * per_r[j];
        }
        rest = Some(RestShare { demand, capacity });
    } else {
        let veh = f64::from(mode.veh);
        let (mut num, mut den) = (0.0, gear.mass);
        for j in 0..4 {
            if sticking[j] {
                rolling[j] = kp[j] * veh;
                num += (branch[j] - rolling[j]) * per_r[j];
                den += gear.rolling_mass[j];
            } else {
                num += f[j];
            }
        }
        v_dot = num / den;
        for j in (0..4).filter(|&j| sticking[j]) {
            w_dot[j] = v_dot * per_r[j];
            f[j] = (branch[j] - rolling[j] - inertia[j] * w_dot[j]) * per_r[j];
        }
    }
    for (j, w) in mode.wheels.iter().enumerate() {
        if w.on && !sticking[j] {
            if w.s == 0 {
                rolling[j] = branch[j] - r[j] * f[j];
            } else {
                rolling[j] = kp[j] * f64::from(w.s);
                w_dot[j] = (branch[j] - r[j] * f[j] - rolling[j]) / inertia[j];
            }
        }
    }
    Forces {
        f,
        rolling,
        w_dot,
        v_dot,
        rest,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Inputs;
    use crate::model::dynamics::{Mode, ModeSystem, evaluate, ix};
    use crate::vehicle::frame::{FrameParams, GRAVITY};

    const STICK: WheelMode = WheelMode {
        on: true,
        c: 0,
        s: 1,
    };

    fn close(a: f64, b: f64, scale: f64, what: &str) {
        assert!(
            (a - b).abs() <= 1e-12 * scale,
            "{what}: {a} against {b} (scale {scale})"
        );
    }

    /// The drive of one group as RailDrive sees it in the reduction (docs/vehicle.md
    /// section 8): m = M/2, P2 = P3 = M g / 4.
    fn reduced_drive() -> (Params, Inputs, f64) {
        let mass = FrameParams::default().m;
        let p = Params {
            m: mass / 2.0,
            ..Params::default()
        };
        let load = mass * GRAVITY / 4.0;
        let u = Inputs {
            p2: load,
            p3: load,
            ..Inputs::default()
        };
        (p, u, mass)
    }

    /// Reduction: both groups alike in the same state, each group's forces and
    /// accelerations in a vehicle mode are the drive's in the matching element modes.
    fn check_reduction(drive_modes: [Mode; 4], wheel_modes: [WheelMode; 2], veh: i8) {
        let (p, u, mass) = reduced_drive();
        let mut y = [0.0; crate::model::dynamics::DIM];
        (
            y[ix::E2],
            y[ix::E3],
            y[ix::W1],
            y[ix::W2],
            y[ix::W3],
            y[ix::V],
        ) = (0.012, -0.004, 3.1, 2.9, 3.05, 1.5);
        let sys = ModeSystem::new(&p, drive_modes);
        let ev = evaluate(&p, &sys, &y, &u);
        let gear = RunningGear::new(&p, &p, mass);
        let [m2, m3] = wheel_modes;
        let mode = VehicleMode {
            wheels: [m2, m3, m2, m3],
            veh,
        };
        let branch = [ev.m12, ev.m13, ev.m12, ev.m13];
        let vf = forces(&gear, &mode, &branch, &[u.p2; 4], &[u.f0_2; 4]);
        let force_scale = u.f0_2 * u.p2;
        for (j, drive_j) in [(0, 0), (1, 1), (2, 0), (3, 1)] {
            close(vf.f[j], ev.lam[drive_j], force_scale, "F");
            close(vf.rolling[j], -ev.lam[2 + drive_j], force_scale, "R");
            close(vf.w_dot[j], ev.a[1 + drive_j], force_scale / p.j2, "w'");
        }
        close(vf.v_dot, ev.a[3], force_scale / p.m, "v'");
    }

    #[test]
    fn each_group_reduces_to_the_drive_when_rolling() {
        check_reduction(
            [Mode::Stuck, Mode::Stuck, Mode::Pos, Mode::Pos],
            [STICK; 2],
            1,
        );
    }

    #[test]
    fn each_group_reduces_to_the_drive_with_a_spinning_wheel() {
        let spin = WheelMode {
            on: true,
            c: -1,
            s: 1,
        };
        check_reduction(
            [Mode::Neg, Mode::Stuck, Mode::Pos, Mode::Pos],
            [spin, STICK],
            1,
        );
    }

    #[test]
    fn each_group_reduces_to_the_drive_at_rest() {
        let held = WheelMode {
            on: true,
            c: 0,
            s: 0,
        };
        check_reduction([Mode::Stuck; 4], [held; 2], 0);
    }

    /// Unequal everything: M v' = sum_j F_j (the vehicle's Newton law), and each wheel's
    /// moment balance J_j w_j' = M1j - r_j F_j - R_j, with w_j' = v'/r_j while it sticks.
    #[test]
    fn moving_vehicle_balances_every_body() {
        let (p, _, mass) = reduced_drive();
        let rear = Params {
            r2: 0.49,
            r3: 0.51,
            ..p
        };
        let gear = RunningGear::new(&p, &rear, mass);
        let mode = VehicleMode {
            wheels: [
                STICK,
                WheelMode {
                    on: true,
                    c: 1,
                    s: 1,
                },
                WheelMode {
                    on: false,
                    c: 0,
                    s: 0,
                },
                STICK,
            ],
            veh: 1,
        };
        let branch = [30e3, -12e3, 4e3, 21e3];
        let loads = [500e3, 300e3, 0.0, 420e3];
        let vf = forces(&gear, &mode, &branch, &loads, &[0.25, 0.2, 0.3, 0.25]);
        close(mass * vf.v_dot, vf.total(), 1e5, "M v' = sum F");
        for (j, moment) in branch.iter().enumerate() {
            let balance = moment - gear.radius[j] * vf.f[j] - vf.rolling[j];
            close(
                gear.inertia[j] * vf.w_dot[j],
                balance,
                1e5,
                "J w' = M1 - r F - R",
            );
        }
        for j in [0, 3] {
            close(vf.w_dot[j], vf.v_dot / gear.radius[j], 1.0, "rolls");
            close(vf.rolling[j], gear.k * loads[j], 1.0, "R = k P");
        }
        assert_eq!((vf.f[2], vf.rolling[2]), (0.0, 0.0), "lifted");
        close(vf.f[1], -0.6 * 0.2 * 300e3, 1e5, "kinetic friction");
    }

    /// At rest: the forces balance (sum F = 0, so v' = 0 holds), every sticking wheel's
    /// moments balance with w' = 0, and the sticking wheels use one fraction N / Dk of their
    /// rolling capacity.
    #[test]
    fn rest_shares_the_rolling_moments_in_proportion_to_the_loads() {
        let (p, _, mass) = reduced_drive();
        let rear = Params { r2: 0.495, ..p };
        let gear = RunningGear::new(&p, &rear, mass);
        let held = WheelMode {
            on: true,
            c: 0,
            s: 0,
        };
        let mode = VehicleMode {
            wheels: [
                held,
                held,
                WheelMode {
                    on: true,
                    c: -1,
                    s: 0,
                },
                held,
            ],
            veh: 0,
        };
        let branch = [300.0, 250.0, 400.0, -100.0];
        let loads = [500e3, 300e3, 10e3, 420e3];
        let vf = forces(&gear, &mode, &branch, &loads, &[0.25; 4]);
        close(vf.total(), 0.0, 1e5, "sum F");
        let share = vf.rest.unwrap();
        assert!(share.demand.abs() <= share.capacity, "{share:?}");
        for j in [0, 1, 3] {
            assert_eq!(vf.w_dot[j], 0.0);
            let balance = branch[j] - gear.radius[j] * vf.f[j] - vf.rolling[j];
            close(balance, 0.0, 1e5, "M1 - r F - R");
            let fraction = vf.rolling[j] / (gear.k * loads[j]);
            close(fraction, share.demand / share.capacity, 1.0, "fraction");
        }
        // The slipping wheel held at w = 0 carries the rest of its moment in R.
        assert_eq!(vf.w_dot[2], 0.0);
        close(
            vf.rolling[2],
            branch[2] - gear.radius[2] * vf.f[2],
            1e5,
            "held R",
        );
        assert_eq!(vf.v_dot, 0.0);
    }
}
