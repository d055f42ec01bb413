//! Evaluations the event loop has already made, kept for the next use at the same point: the
//! step's end evaluation is the next step's start (its right-hand side, switching functions
//! and first peak sample), and the present's evaluation after an advance serves the outputs
//! of `fmi2DoStep`'s finiteness check and of every `fmi2GetReal` until the next change.
//!
//! A kept evaluation is used only where its key is bit for bit the one asked for (time,
//! state, mode, axle intervals and input ramp: everything [`Segment::evaluate`] reads), so
//! the results are those without it, bit for bit; nothing needs to forget it when the state
//! changes by another way. It is not part of the saved state: it is neither serialized nor
//! compared (a restored vehicle evaluates again and gets the same bits).

use super::forces::VehicleMode;
use super::model::VehicleRamp;
use super::rhs::{Evaluation, Segment, Vector, VehicleInputs};

/// What an evaluation was made for.
#[derive(Clone, Copy, Debug)]
struct Key {
    t: f64,
    y: Vector,
    mode: VehicleMode,
    axle: [isize; 2],
    t_in: f64,
    ramp: VehicleRamp,
}

/// Whether two inputs are the same bit for bit. The destructuring names every field, so that
/// an input added to [`VehicleInputs`] cannot be left out of the key (it fails to compile
/// here until it is compared).
fn same_inputs(a: &VehicleInputs, b: &VehicleInputs) -> bool {
    let VehicleInputs {
        tau_ext,
        f0,
        zr,
        zr_rate,
    } = a;
    same_bits(tau_ext, &b.tau_ext)
        && same_bits(f0, &b.f0)
        && same_bits(zr, &b.zr)
        && same_bits(zr_rate, &b.zr_rate)
}

/// Whether `a` and `b` are the same bit for bit: the differences of all the bits are joined
/// without an early exit, which compiles to a few vector instructions (a key is compared on
/// every output read).
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.iter()
        .zip(b)
        .fold(0, |any, (x, y)| any | (x.to_bits() ^ y.to_bits()))
        == 0
}

impl Key {
    fn of(seg: &Segment, t: f64, y: &Vector) -> Key {
        Key {
            t,
            y: *y,
            mode: seg.mode,
            axle: seg.axle,
            t_in: seg.t0,
            ramp: *seg.inputs,
        }
    }

    /// Whether this is the key of `seg` at (t, y), compared in place.
    fn is(&self, seg: &Segment, t: f64, y: &Vector) -> bool {
        same_bits(&[self.t, self.t_in], &[t, seg.t0])
            && same_bits(&self.y, y)
            && self.mode == seg.mode
            && self.axle == seg.axle
            && same_inputs(&self.ramp.value, &seg.inputs.value)
            && same_inputs(&self.ramp.slope, &seg.inputs.slope)
    }
}

/// One kept evaluation.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Memo(Option<(Key, Evaluation)>);

impl Memo {
    /// The kept evaluation if it is `seg`'s at (t, y).
    pub fn get(&self, seg: &Segment, t: f64, y: &Vector) -> Option<&Evaluation> {
        match &self.0 {
            Some((key, ev)) if key.is(seg, t, y) => Some(ev),
            _ => None,
        }
    }

    /// `seg`'s evaluation at (t, y): the kept one if it was made there, else a new one.
    pub fn evaluate(&self, seg: &Segment, t: f64, y: &Vector) -> Evaluation {
        self.get(seg, t, y)
            .copied()
            .unwrap_or_else(|| seg.evaluate(t, y))
    }

    /// Keeps `ev`, `seg`'s evaluation at (t, y).
    pub fn keep(&mut self, seg: &Segment, t: f64, y: &Vector, ev: Evaluation) {
        self.0 = Some((Key::of(seg, t, y), ev));
    }
}

/// Not part of the state: any two memos are equal (see the module's documentation).
impl PartialEq for Memo {
    fn eq(&self, _: &Memo) -> bool {
        true
    }
}
