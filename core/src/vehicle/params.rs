//! The vehicle's parameters (docs/vehicle.md section 7): the drive's, shared by both drive
//! groups, the four wheel radii, the frame's and the track file.

use super::frame::FrameParams;
use crate::model::Params;
use fmu_interface::ValueError;
use serde::{Deserialize, Serialize};

/// RailVehicle's parameters. `drive` holds the parameters both drive groups share
/// (`mechanism`, J1, J2, J3, c12, c13, b12, b13, motor.a, motor.b, k, fk_ratio); its radii
/// and mass are not the vehicle's (they are `r` and `frame.m`) and [`VehicleParams::drives`]
/// replaces them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct VehicleParams {
    pub drive: Params,
    /// Wheel radii r_A2, r_A3, r_B2, r_B3, m.
    pub r: [f64; 4],
    pub frame: FrameParams,
    /// The track file's path (absolute or relative to the working directory); empty: the
    /// perfect track.
    pub track: String,
}

impl Default for VehicleParams {
    /// Section 7's defaults: the paper's drive, its radii 0.4989 / 0.5011 m on both axles.
    fn default() -> Self {
        let drive = Params::default();
        VehicleParams {
            r: [drive.r2, drive.r3, drive.r2, drive.r3],
            drive,
            frame: FrameParams::default(),
            track: String::new(),
        }
    }
}

impl VehicleParams {
    /// Drive groups A and B: the shared parameters with each group's radii and half the
    /// vehicle's mass (used only by the drive's check that its constraints are solvable).
    pub fn drives(&self) -> [Params; 2] {
        std::array::from_fn(|g| Params {
            r2: self.r[2 * g],
            r3: self.r[2 * g + 1],
            m: self.frame.m / 2.0,
            ..self.drive
        })
    }

    /// Every declared rule ([`super::variables`]), then the frame's relations (|cx| < a,
    /// |cy| < b) and the drive groups' proportions. Whether the frame can rest on the track
    /// at all depends on the track file and the rail inputs: [`super::Vehicle`]'s start
    /// checks it.
    pub fn validate(&self) -> Result<(), ValueError> {
        super::variables::RAILVEHICLE.validate_params(self)?;
        self.frame.validate()?;
        for (g, p) in self.drives().iter().enumerate() {
            if !crate::model::dynamics::constraints_solvable(p) {
                return Err(ValueError {
                    name: "J1".into(),
                    value: p.j1,
                    text: None,
                    rule: format!(
                        "out of all proportion to M, J2, J3 and the radii of group {}: the \
                         contact constraints are numerically singular",
                        ["A", "B"][g]
                    )
                    .into(),
                });
            }
        }
        Ok(())
    }
}
