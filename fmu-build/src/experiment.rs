//! The default experiment (the paper case) run through the packaged FMU with the `fmi-rs`
//! importer, as a user's tool would run it.

use crate::Result;
use fmi_rs::fmi2::log::Logger;
use fmi_rs::fmi2::types::{fmi2Status, fmi2True};
use fmi_rs::fmi2::{CS, FMU2};
use fmi_rs::model_description::fmi2::ModelDescription;
use std::fmt::Write;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// The outputs recorded at every communication point.
const RECORDED: [&str; 2] = ["M12", "M13"];
/// Where the motor's work goes: the stores and losses of the energy balance.
const ENERGY_SINKS: [&str; 6] = [
    "E_kinetic",
    "E_elastic",
    "E_damping",
    "E_rolling",
    "W_slip_2",
    "W_slip_3",
];

/// The outputs read once, at the end (the energy sinks among them).
const FINAL: [&str; 12] = [
    "M12_peak",
    "M13_peak",
    "E_motor",
    ENERGY_SINKS[0],
    ENERGY_SINKS[1],
    ENERGY_SINKS[2],
    ENERGY_SINKS[3],
    ENERGY_SINKS[4],
    ENERGY_SINKS[5],
    "x",
    "v",
    "w1",
];

/// What the run gives: the branch moments over time and the figures of the summary.
pub struct Results {
    pub stop_time: f64,
    pub step_size: f64,
    pub time: Vec<f64>,
    pub m12: Vec<f64>,
    pub m13: Vec<f64>,
    /// The FMU's `logEvents` messages.
    pub events: Vec<String>,
    /// The first communication step in which a slip counter rose: (end time, wheel).
    pub first_slip: Option<(f64, u32)>,
    pub slips: [i32; 2],
    /// `FINAL`'s values, in order.
    pub last: Vec<f64>,
    pub elapsed: Duration,
}

/// Collects the FMU's log messages.
#[derive(Default)]
struct Collector {
    events: Mutex<Vec<String>>,
    problems: Mutex<Vec<String>>,
}

impl Logger for Collector {
    fn log_call(&self, _status: fmi2Status, _message: &str) {}

    fn log_message(&self, status: fmi2Status, category: &str, message: &str) {
        let list = if category == "logEvents" {
            &self.events
        } else {
            &self.problems
        };
        let entry = if category == "logEvents" {
            message.to_owned()
        } else {
            format!("{status:?} [{category}] {message}")
        };
        list.lock().unwrap_or_else(|e| e.into_inner()).push(entry);
    }
}

fn attribute(value: &Option<String>, name: &str) -> Result<f64> {
    let text = value
        .as_deref()
        .ok_or(format!("DefaultExperiment has no {name}"))?;
    Ok(text.parse()?)
}

pub fn run_default(fmu: &std::path::Path) -> Result<Results> {
    let dir = tempfile::tempdir()?;
    fmi_rs::zip::extract_zip_archive(fmu, dir.path())?;
    let md = ModelDescription::from_path(&dir.path().join("modelDescription.xml"))?;
    let de = md
        .defaultExperiment
        .as_ref()
        .ok_or("no DefaultExperiment")?;
    let (start, stop) = (
        attribute(&de.startTime, "startTime")?,
        attribute(&de.stopTime, "stopTime")?,
    );
    let (tolerance, h) = (
        attribute(&de.tolerance, "tolerance")?,
        attribute(&de.stepSize, "stepSize")?,
    );
    let vrs = |names: &[&str]| -> Result<Vec<u32>> {
        names
            .iter()
            .map(|n| Ok(md.variable_by_name(n)?.valueReference))
            .collect()
    };
    let (recorded, last_vrs, slip_vrs) =
        (vrs(&RECORDED)?, vrs(&FINAL)?, vrs(&["slips_2", "slips_3"])?);

    let collector = Arc::new(Collector::default());
    let logger: Arc<dyn Logger> = collector.clone();
    let fmu = FMU2::<CS>::new(
        dir.path(),
        "RailDrive",
        "paper_case",
        &md.guid,
        false,
        true,
        false,
        logger,
        false,
    )?;
    let problems = || {
        collector
            .problems
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .join("\n  ")
    };
    let call = |what: &str, status: fmi2Status| -> Result<()> {
        if status == fmi2Status::Ok {
            Ok(())
        } else {
            Err(format!("{what} returned {status:?}:\n  {}", problems()).into())
        }
    };

    let clock = Instant::now();
    call(
        "fmi2SetupExperiment",
        fmu.setupExperiment(Some(tolerance), start, Some(stop)),
    )?;
    call("fmi2EnterInitializationMode", fmu.enterInitializationMode())?;
    call("fmi2ExitInitializationMode", fmu.exitInitializationMode())?;
    let steps = ((stop - start) / h).round() as usize;
    let mut r = Results {
        stop_time: stop,
        step_size: h,
        time: Vec::with_capacity(steps + 1),
        m12: Vec::with_capacity(steps + 1),
        m13: Vec::with_capacity(steps + 1),
        events: Vec::new(),
        first_slip: None,
        slips: [0; 2],
        last: vec![0.0; FINAL.len()],
        elapsed: Duration::ZERO,
    };
    let mut values = [0.0; RECORDED.len()];
    let mut t = start;
    for n in 0..=steps {
        if n > 0 {
            let next = start + n as f64 * h;
            call("fmi2DoStep", fmu.doStep(t, next - t, fmi2True))?;
            t = next;
        }
        call("fmi2GetReal", fmu.getReal(&recorded, &mut values))?;
        r.time.push(t);
        r.m12.push(values[0]);
        r.m13.push(values[1]);
        let mut slips = [0; 2];
        call("fmi2GetInteger", fmu.getInteger(&slip_vrs, &mut slips))?;
        if r.first_slip.is_none() {
            r.first_slip = slips.iter().position(|&s| s > 0).map(|i| (t, i as u32 + 2));
        }
        r.slips = slips;
    }
    call("fmi2GetReal", fmu.getReal(&last_vrs, &mut r.last))?;
    call("fmi2Terminate", fmu.terminate())?;
    r.elapsed = clock.elapsed();
    r.events = std::mem::take(&mut *collector.events.lock().unwrap_or_else(|e| e.into_inner()));
    Ok(r)
}

impl Results {
    pub fn last(&self, name: &str) -> f64 {
        self.last[FINAL.iter().position(|n| *n == name).expect("one of FINAL")]
    }

    /// The first `logEvents` message of a wheel leaving stick, if any.
    pub fn first_slip_event(&self) -> Option<&str> {
        self.events
            .iter()
            .map(String::as_str)
            .find(|e| e.contains("contact stick ->"))
    }

    /// E_motor minus every energy it went into: zero to solver tolerance.
    pub fn energy_residual(&self) -> f64 {
        self.last("E_motor") - ENERGY_SINKS.iter().map(|n| self.last(n)).sum::<f64>()
    }

    pub fn summary(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "paper case (default experiment, {} s in steps of {} s, run in {:.2} s):",
            self.stop_time,
            self.step_size,
            self.elapsed.as_secs_f64()
        );
        match (self.first_slip, self.first_slip_event()) {
            (_, Some(event)) => {
                let _ = writeln!(s, "  first slip:          {event}");
            }
            (Some((t, wheel)), None) => {
                let _ = writeln!(
                    s,
                    "  first slip:          wheel {wheel}, in the step ending at t = {t} s"
                );
            }
            (None, _) => s.push_str("  first slip:          none\n"),
        }
        let _ = writeln!(
            s,
            "  slips:               {} (wheel 2: {}, wheel 3: {}); {} mode events logged",
            self.slips[0] + self.slips[1],
            self.slips[0],
            self.slips[1],
            self.events.len()
        );
        let _ = writeln!(
            s,
            "  peak branch moments: M12 {:.2} kN.m, M13 {:.2} kN.m",
            self.last("M12_peak") / 1e3,
            self.last("M13_peak") / 1e3
        );
        let e_motor = self.last("E_motor");
        let _ = writeln!(
            s,
            "  motor energy:        {:.1} kJ (energy balance residual {:.1e} relative)",
            e_motor / 1e3,
            self.energy_residual() / e_motor
        );
        let _ = writeln!(
            s,
            "  at t = {} s:          x = {:.2} m, v = {:.4} m/s, w1 = {:.4} rad/s",
            self.stop_time,
            self.last("x"),
            self.last("v"),
            self.last("w1")
        );
        s
    }
}
