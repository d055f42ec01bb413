//! The checks of a restored (deserialized) [`Vehicle`]: what `fmi2DeSerializeFMUstate`
//! decodes must be a state some run could have reached. (The parameters and the track are
//! checked as they are decoded, and what follows from them derived again: `model::Fixed`.)

use super::events::tolerance;
use super::model::{Fixed, Vehicle};
use super::switching::COUNT;
use crate::boundary::Model as _;
use fmu_interface::ValueError;

impl Vehicle {
    /// Parameters, track, settings and inputs valid, every number finite, the time inside
    /// its segment, the modes in their normal form, the axles on the intervals that hold
    /// them and the tolerances the settings give.
    pub(super) fn check_restored(&self) -> Result<(), ValueError> {
        let f = &self.fixed;
        f.params.validate()?;
        self.settings.validate()?;
        Vehicle::validate_ramp(&self.ramp)?;
        let bad = |name: &'static str, value: f64| ValueError {
            name: name.into(),
            value,
            text: None,
            rule: "inconsistent saved state".into(),
        };
        if !f.track.is_valid() || *f != Fixed::new(f.params.clone(), f.track.clone()) {
            return Err(bad("track", f64::NAN));
        }
        let numbers = [
            self.t,
            self.t_in,
            self.seg.t0,
            self.seg.h,
            self.seg_end,
            self.tally.released,
            self.start_potential,
        ]
        .into_iter()
        .chain(self.y)
        .chain(self.seg.r.iter().flatten().copied());
        for v in numbers {
            if !v.is_finite() {
                return Err(bad("state", v));
            }
        }
        if !self.peaks.is_valid() {
            return Err(bad("peaks", f64::NAN));
        }
        // (Under Model Exchange the importer sets the time, past the stop time too: solvers
        // evaluate ahead of it.)
        if let Some(ts) = self.stop_time
            && (!ts.is_finite() || (self.t > ts && !self.external))
        {
            return Err(bad("stopTime", ts));
        }
        let in_segment = self.external || (self.t >= self.seg.t0 && self.t <= self.seg_t_end());
        if !(0.0..=1.0).contains(&self.seg_end) || self.seg.h < 0.0 || !in_segment {
            return Err(bad("time", self.t));
        }
        if self.seg_event.is_some_and(|slot| slot >= COUNT) {
            return Err(bad("event", f64::NAN));
        }
        if self.tol != tolerance(self.settings.rel_tol) {
            return Err(bad("tolerance", self.tol.rtol));
        }
        let m = &self.mode;
        let unit = |x: i8| (-1..=1).contains(&x);
        let normal = unit(m.veh)
            && m.wheels.iter().all(|w| {
                unit(w.c)
                    && unit(w.s)
                    && if !w.on {
                        w.c == 0 && w.s == 0
                    } else {
                        w.c != 0 || w.s == m.veh
                    }
            });
        if !normal {
            return Err(bad("mode", f64::NAN));
        }
        if !self.burst.is_valid(self.t, self.external) {
            return Err(bad("event guard", self.burst.start));
        }
        // An axle's interval holds its position (to the width of an event's location).
        for (a, &k) in self.axle.iter().enumerate() {
            let s_axle = self.y[super::rhs::ix::X] + f.frame.rows[2 * a][1];
            let (lo, hi) = f.track.bounds(k);
            let known = k >= -1 && k < f.track.knots() as isize;
            if !known || s_axle < lo - 1e-6 || s_axle > hi + 1e-6 {
                return Err(bad("x", s_axle));
            }
        }
        Ok(())
    }
}
