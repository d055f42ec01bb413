//! An FMU's default experiment run through the packaged FMU with the `fmi-rs` importer, as a
//! user's tool would run it. What is recorded is the FMU's [`Plan`]; what is made of it (the
//! summary, the figure) is the FMU's own (`crate::fmus`).

use crate::Result;
use fmi_rs::fmi2::log::Logger;
use fmi_rs::fmi2::types::{fmi2Status, fmi2True};
use fmi_rs::fmi2::{CS, FMU2};
use fmi_rs::model_description::fmi2::ModelDescription;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// What a run records, by variable name.
pub struct Plan {
    /// The instance name the FMU is instantiated with.
    pub instance: &'static str,
    /// Real outputs read at every communication point.
    pub recorded: &'static [&'static str],
    /// Integer outputs read at every communication point (counters).
    pub counters: &'static [&'static str],
    /// Real outputs read once, at the end.
    pub finals: &'static [&'static str],
}

/// What the run gives.
pub struct Results {
    pub plan: &'static Plan,
    pub stop_time: f64,
    pub step_size: f64,
    /// The communication points, from the start time on.
    pub time: Vec<f64>,
    /// Per [`Plan::recorded`] name, its value at every communication point.
    pub series: Vec<Vec<f64>>,
    /// Per [`Plan::counters`] name, its value at every communication point.
    pub counters: Vec<Vec<i32>>,
    /// The FMU's `logEvents` messages.
    pub events: Vec<String>,
    /// [`Plan::finals`]' values, in order.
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

/// Runs the default experiment of the FMI 2.0 FMU at `fmu`, whose model identifier is
/// `identifier`, in co-simulation at the experiment's step size, recording `plan`.
pub fn run_default(
    fmu: &std::path::Path,
    identifier: &str,
    plan: &'static Plan,
) -> Result<Results> {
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
    let (recorded, counter_vrs, last_vrs) =
        (vrs(plan.recorded)?, vrs(plan.counters)?, vrs(plan.finals)?);

    let collector = Arc::new(Collector::default());
    let logger: Arc<dyn Logger> = collector.clone();
    let fmu = FMU2::<CS>::new(
        dir.path(),
        identifier,
        plan.instance,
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
        plan,
        stop_time: stop,
        step_size: h,
        time: Vec::with_capacity(steps + 1),
        series: vec![Vec::with_capacity(steps + 1); plan.recorded.len()],
        counters: vec![Vec::with_capacity(steps + 1); plan.counters.len()],
        events: Vec::new(),
        last: vec![0.0; plan.finals.len()],
        elapsed: Duration::ZERO,
    };
    let mut values = vec![0.0; plan.recorded.len()];
    let mut counts = vec![0; plan.counters.len()];
    let mut t = start;
    for n in 0..=steps {
        if n > 0 {
            let next = start + n as f64 * h;
            call("fmi2DoStep", fmu.doStep(t, next - t, fmi2True))?;
            t = next;
        }
        call("fmi2GetReal", fmu.getReal(&recorded, &mut values))?;
        r.time.push(t);
        for (s, v) in r.series.iter_mut().zip(&values) {
            s.push(*v);
        }
        if !counter_vrs.is_empty() {
            call("fmi2GetInteger", fmu.getInteger(&counter_vrs, &mut counts))?;
        }
        for (s, c) in r.counters.iter_mut().zip(&counts) {
            s.push(*c);
        }
    }
    call("fmi2GetReal", fmu.getReal(&last_vrs, &mut r.last))?;
    call("fmi2Terminate", fmu.terminate())?;
    r.elapsed = clock.elapsed();
    r.events = std::mem::take(&mut *collector.events.lock().unwrap_or_else(|e| e.into_inner()));
    Ok(r)
}

fn position(names: &[&str], name: &str) -> usize {
    names
        .iter()
        .position(|n| *n == name)
        .unwrap_or_else(|| panic!("{name} is not in the experiment's plan"))
}

impl Results {
    /// The final value of [`Plan::finals`]' `name`.
    pub fn last(&self, name: &str) -> f64 {
        self.last[position(self.plan.finals, name)]
    }

    /// The values of [`Plan::recorded`]' `name` at every communication point.
    pub fn series(&self, name: &str) -> &[f64] {
        &self.series[position(self.plan.recorded, name)]
    }

    /// The values of [`Plan::counters`]' `name` at every communication point.
    pub fn counter(&self, name: &str) -> &[i32] {
        &self.counters[position(self.plan.counters, name)]
    }

    /// The final value of [`Plan::counters`]' `name`.
    pub fn final_count(&self, name: &str) -> i32 {
        self.counter(name).last().copied().unwrap_or(0)
    }

    /// The first communication point at which counter `name` is above zero.
    pub fn first_rise(&self, name: &str) -> Option<f64> {
        let i = self.counter(name).iter().position(|&c| c > 0)?;
        Some(self.time[i])
    }

    /// The first `logEvents` message holding `text`, if any.
    pub fn first_event(&self, text: &str) -> Option<&str> {
        self.events
            .iter()
            .map(String::as_str)
            .find(|e| e.contains(text))
    }
}
