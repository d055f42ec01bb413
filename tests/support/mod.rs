//! Shared helpers of the model tests: run a drive over a schedule and record what happened.
#![allow(dead_code)] // each test binary uses a different part of this module

use raildrive::model::*;

/// A run's record: samples at each chunk end and every mode event.
pub struct Run {
    pub drive: Drive,
    pub times: Vec<f64>,
    pub samples: Vec<Vec<f64>>,
    pub events: Vec<ModeEvent>,
}

impl Run {
    pub fn column(&self, s: Signal) -> Vec<f64> {
        let k = Signal::ALL.iter().position(|x| *x == s).unwrap();
        self.samples.iter().map(|row| row[k]).collect()
    }

    pub fn contact_events(&self) -> Vec<ModeEvent> {
        self.events
            .iter()
            .filter(|e| e.kind == EventKind::Contact)
            .copied()
            .collect()
    }

    /// Times at which wheel `w` went from stick to slip.
    pub fn slip_starts(&self, w: Wheel) -> Vec<f64> {
        self.contact_events()
            .iter()
            .filter(|e| e.wheel == w && e.old == 0)
            .map(|e| e.time)
            .collect()
    }

    /// E_motor minus every store and loss, relative to E_motor.
    pub fn energy_residual(&self) -> f64 {
        let d = &self.drive;
        let stores = d.real(Signal::EKinetic)
            + d.real(Signal::EElastic)
            + d.real(Signal::EDamping)
            + d.real(Signal::ERolling)
            + d.real(Signal::WSlip2)
            + d.real(Signal::WSlip3);
        (d.real(Signal::EMotor) - stores) / d.real(Signal::EMotor)
    }
}

pub fn drive(params: Params, inputs: Inputs, stop: f64) -> Drive {
    Drive::new(params, inputs, Settings::default(), 0.0, Some(stop)).expect("valid parameters")
}

/// Runs from 0 to `stop` in chunks of `chunk` seconds, with the inputs given by `schedule(t)`
/// at the start of each chunk (held constant over it).
pub fn run_with(params: Params, stop: f64, chunk: f64, schedule: impl Fn(f64) -> Inputs) -> Run {
    let mut d = drive(params, schedule(0.0), stop);
    let mut run = Run {
        drive: d,
        times: vec![],
        samples: vec![],
        events: vec![],
    };
    let n = (stop / chunk).round() as usize;
    for k in 1..=n {
        let t = if k == n { stop } else { k as f64 * chunk };
        let ramp = InputRamp::constant(schedule(d.time()));
        d.advance_to(t, &ramp, &mut |e| run.events.push(*e))
            .expect("advance");
        run.times.push(t);
        run.samples
            .push(Signal::ALL.iter().map(|s| d.real(*s)).collect());
    }
    run.drive = d;
    run
}

pub fn run(params: Params, stop: f64, chunk: f64) -> Run {
    run_with(params, stop, chunk, |_| Inputs::default())
}

pub fn paper() -> Params {
    Params::default()
}

pub fn differential() -> Params {
    Params {
        mechanism: Mechanism::Differential,
        ..Params::default()
    }
}

pub fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}
