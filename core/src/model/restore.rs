//! The checks of a restored (deserialized) [`Drive`]: what `fmi2DeSerializeFMUstate` decodes
//! must be a state some run could have reached.

use super::Drive;
use super::Inputs;
use super::drive::{MAX_EVENTS_IN_BURST, tolerance};
use super::dynamics::{DIM, ModeSystem, evaluate, moment_functionals};
use super::peaks::{Extrema, Quartic};
use crate::boundary::Model as _;
use fmu_interface::ValueError;

impl Drive {
    /// Checks a deserialized drive before it is used: parameters, settings and inputs valid,
    /// every number finite, and everything derived from the parameters (tolerances, mode
    /// matrices, the present evaluation) equal to what they give. A foreign or tampered
    /// state is refused here.
    pub(super) fn check_restored(&self) -> Result<(), ValueError> {
        self.params.validate()?;
        self.settings.validate()?;
        Drive::validate_ramp(&self.inputs.ramp)?;
        let bad = |name: &'static str, value: f64| ValueError {
            name: name.into(),
            value,
            text: None,
            rule: "inconsistent saved state".into(),
        };
        let numbers = [
            self.t,
            self.inputs.t0,
            self.seg.t0,
            self.seg.h,
            self.seg_end,
        ]
        .into_iter()
        .chain(self.y)
        .chain(self.f_end)
        .chain(self.seg.r.iter().flatten().copied())
        .chain(self.peaks)
        .chain(self.peak_base);
        for v in numbers {
            if !v.is_finite() {
                return Err(bad("state", v));
            }
        }
        if let Some(ts) = self.stop_time
            && (!ts.is_finite() || self.t > ts)
        {
            return Err(bad("stopTime", ts));
        }
        // (Under Model Exchange the time is the importer's, apart from the unused segment.)
        let in_segment = self.external || (self.t >= self.seg.t0 && self.t <= self.seg_t_end());
        if !(0.0..=1.0).contains(&self.seg_end) || self.seg.h < 0.0 || !in_segment {
            return Err(bad("time", self.t));
        }
        // The absolute tolerances depend on the start inputs; they must be positive exactly
        // where the mechanism's controlled components are.
        let expected = tolerance(&self.params, &Inputs::default(), self.settings.rel_tol);
        let atol_ok = (0..DIM).all(|i| {
            let a = self.tol.atol[i];
            a.is_finite()
                && if expected.controlled[i] {
                    a > 0.0
                } else {
                    a == 0.0
                }
        });
        if self.tol.rtol != self.settings.rel_tol
            || self.tol.controlled != expected.controlled
            || !atol_ok
        {
            return Err(bad("tolerance", self.tol.rtol));
        }
        if self.moments != moment_functionals(&self.params) {
            return Err(bad("moments", f64::NAN));
        }
        if self.sys != ModeSystem::new(&self.params, self.sys.modes) {
            return Err(bad("mode", f64::NAN));
        }
        if self.now != evaluate(&self.params, &self.sys, &self.y, &self.inputs.at(self.t)) {
            return Err(bad("state", self.t));
        }
        let peaks_ok = self.seg_moment.iter().all(Quartic::is_finite)
            && self.seg_extrema.iter().all(Extrema::is_valid);
        if !peaks_ok {
            return Err(bad("peaks", f64::NAN));
        }
        // No burst yet, or one that began by now and ended an advance at the most.
        let burst_ok = if self.burst_start.is_nan() {
            self.burst_events == 0
        } else {
            (self.external || self.burst_start <= self.t)
                && self.burst_events <= MAX_EVENTS_IN_BURST + 1
        };
        if !burst_ok {
            return Err(bad("event guard", self.burst_start));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Params, Settings};

    #[test]
    fn validate_refuses_an_event_guard_no_advance_can_leave() {
        let d = Drive::new(
            Params::default(),
            Inputs::default(),
            Settings::default(),
            0.0,
            None,
        )
        .unwrap();
        assert_eq!(d.validate(), Ok(()));
        let guard = |start: f64, events: u32| {
            let mut s = d;
            s.burst_start = start;
            s.burst_events = events;
            s.validate().map_err(|e| e.name.into_owned())
        };
        assert_eq!(
            guard(0.0, MAX_EVENTS_IN_BURST + 1),
            Ok(()),
            "a burst that ended an advance"
        );
        for (start, events) in [
            (f64::NAN, 1),
            (1.0, 1),
            (f64::INFINITY, 1),
            (0.0, MAX_EVENTS_IN_BURST + 2),
            (0.0, u32::MAX),
        ] {
            assert_eq!(
                guard(start, events),
                Err("event guard".to_string()),
                "{start} {events}"
            );
        }
    }
}
