//! For the tests of the model-exchange Jacobian and dependencies: the unit directions of
//! the continuous states and the Real inputs, named and scaled as the interface declares
//! them, and the vehicle, its derivatives f(t, y, u) in the present mode, moved along one.

use super::model::Vehicle;
use super::rhs::{DIM, Vector, VehicleInputs};
use super::variables::RAILVEHICLE;
use fmu_interface::Access;

/// One state or input to move.
#[derive(Clone, Copy)]
pub struct Direction {
    pub name: &'static str,
    pub along: Along,
}

#[derive(Clone, Copy)]
pub enum Along {
    /// Component k of the state vector, scaled by its nominal.
    State(usize),
    /// A Real input, scaled by a typical size of its unit.
    Input(fn(&mut VehicleInputs) -> &mut f64, f64),
}

/// Every continuous state (in state-vector order) and every Real input (in value-reference
/// order), named as in the model description.
pub fn directions() -> Vec<Direction> {
    let m = &RAILVEHICLE;
    let mut out: Vec<Direction> = m
        .continuous_states()
        .iter()
        .enumerate()
        .map(|(k, &(vr, _))| Direction {
            name: m.variables[vr as usize].name,
            along: Along::State(k),
        })
        .collect();
    for v in m.variables {
        if let Access::Input(field) = &v.access {
            // A size of the unit: torques of 1 kN m, friction coefficients of 0.1, rail
            // heights of 1 mm and their rates of 1 cm/s.
            let scale = match v.unit {
                Some("N.m") => 1e3,
                Some("1") => 0.1,
                Some("m") => 1e-3,
                Some("m/s") => 1e-2,
                u => panic!("no scale for {}'s unit {u:?}", v.name),
            };
            out.push(Direction {
                name: v.name,
                along: Along::Input(field.slot, scale),
            });
        }
    }
    out
}

impl Direction {
    /// The direction as a state and an input vector, of the length of its scale.
    pub fn vectors(&self, v: &Vehicle) -> (Vector, VehicleInputs) {
        let (mut dx, mut du) = ([0.0; DIM], VehicleInputs::ZERO);
        match self.along {
            Along::State(k) => dx[k] = v.exchange_nominals()[k],
            Along::Input(slot, scale) => *slot(&mut du) = scale,
        }
        (dx, du)
    }

    /// `v` with its state and inputs moved by `h` times [`Direction::vectors`] (the inputs
    /// through their ramp's value), in the same mode.
    pub fn moved(&self, v: &Vehicle, h: f64) -> Vehicle {
        let (dx, _) = self.vectors(v);
        let mut w = v.clone();
        for (y, d) in w.y.iter_mut().zip(dx) {
            *y += h * d;
        }
        if let Along::Input(slot, scale) = self.along {
            *slot(&mut w.ramp.value) += h * scale;
        }
        w
    }

    /// The derivatives of `v`'s present mode at its time with the state and inputs moved by
    /// `h` times [`Direction::vectors`].
    pub fn rates(&self, v: &Vehicle, h: f64) -> Vector {
        let w = self.moved(v, h);
        v.rates(&w.y, w.ramp)
    }
}
