//! Running peaks over the internal solution (docs/vehicle.md section 6), as the drive's
//! (`model::peaks`): the branch moments' |M12|, |M13| of both drive groups and each wheel's
//! largest and smallest load. On a segment each of them is a quartic in θ: a moment is a
//! linear functional of the state, a load (in contact kv d + dv d', with the rail's ramp and
//! its profile's line on the segment's track interval) affine in the state and in time; the
//! quartic is taken through five samples ([`Quartic::through`]) and its interior extrema
//! located once per step, so that a peak between communication points is not missed and a
//! peak served at time t never includes the solution after t.

use crate::model::peaks::{Extrema, Quartic};
use serde::{Deserialize, Serialize};

/// The tracked signals: A.M12, A.M13, B.M12, B.M13, then the loads of A2, A3, B2, B3.
pub const TRACKED: usize = 8;
/// The first load among the tracked signals.
pub const LOADS: usize = 4;

/// The level a running maximum takes of a tracked signal: |M| of a moment, P of a load.
fn level(k: usize, x: f64) -> f64 {
    if k < LOADS { x.abs() } else { x }
}

/// The running peaks: up to the start of the current segment (`base_*`), on it (its
/// quartics and their extrema) and at the present.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Peaks {
    seg: [Quartic; TRACKED],
    extrema: [Extrema; TRACKED],
    base_max: [f64; TRACKED],
    base_min: [f64; 4],
    /// At the present: the maxima of |M| and P, and the loads' minima.
    pub max: [f64; TRACKED],
    pub min: [f64; 4],
}

impl Peaks {
    /// The peaks of a start with the signals `x`.
    pub fn start(x: [f64; TRACKED]) -> Peaks {
        let max = std::array::from_fn(|k| level(k, x[k]));
        let min = std::array::from_fn(|j| x[LOADS + j]);
        Peaks {
            seg: x.map(|v| Quartic::from_dense([v, 0.0, 0.0, 0.0, 0.0])),
            extrema: [Extrema::NONE; TRACKED],
            base_max: max,
            base_min: min,
            max,
            min,
        }
    }

    /// A restart at the present with the signals `x` (after a decision: a touch-down's load
    /// jumps to its shock, a lift-off's to zero): they join the peaks, and the new segment
    /// starts from them.
    pub fn restart(&mut self, x: [f64; TRACKED]) {
        let mut next = Peaks::start(x);
        for k in 0..TRACKED {
            next.max[k] = next.max[k].max(self.max[k]);
        }
        for j in 0..4 {
            next.min[j] = next.min[j].min(self.min[j]);
        }
        next.base_max = next.max;
        next.base_min = next.min;
        *self = next;
    }

    /// A new segment whose signals take the values `samples[k]` at θ = 0, 1/4, 1/2, 3/4, 1.
    pub fn on_segment(&mut self, samples: [[f64; 5]; TRACKED]) {
        for ((seg, extrema), sample) in self.seg.iter_mut().zip(&mut self.extrema).zip(samples) {
            *seg = Quartic::through(sample);
            *extrema = seg.extrema();
        }
    }

    /// The peaks at θ of the current segment, made the present.
    pub fn serve(&mut self, theta: f64) {
        for k in 0..TRACKED {
            self.max[k] = self.base_max[k]
                .max(level(k, self.seg[k].at(theta)))
                .max(self.extrema[k].max_until(theta));
        }
        for j in 0..4 {
            let k = LOADS + j;
            self.min[j] = self.base_min[j]
                .min(self.seg[k].at(theta))
                .min(self.extrema[k].min_until(theta));
        }
    }

    /// Folds the segment up to θ into the base before moving past it.
    pub fn close(&mut self, theta: f64) {
        let present = (self.max, self.min);
        self.serve(theta);
        self.base_max = self.max;
        self.base_min = self.min;
        (self.max, self.min) = present;
        self.extrema = [Extrema::NONE; TRACKED];
    }

    /// Every number finite and every extremum one [`Quartic::extrema`] can produce (a
    /// decoded FMU state is checked with it).
    pub fn is_valid(&self) -> bool {
        self.seg.iter().all(Quartic::is_finite)
            && self.extrema.iter().all(Extrema::is_valid)
            && self
                .base_max
                .iter()
                .chain(&self.base_min)
                .chain(&self.max)
                .chain(&self.min)
                .all(|v| v.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A load that rises to an interior maximum and falls below its start: the peak is the
    /// interior one, served only from its time on; the minimum is the end's.
    #[test]
    fn an_interior_load_peak_counts_from_its_time_on() {
        let load = |th: f64| 4e5 + 1e5 * th * (1.0 - th) - 1e4 * th;
        let mut x = [0.0; TRACKED];
        x[LOADS] = load(0.0);
        let mut p = Peaks::start(x);
        let mut samples = [[0.0; 5]; TRACKED];
        samples[LOADS] = std::array::from_fn(|i| load(i as f64 / 4.0));
        p.on_segment(samples);
        let top = 0.45; // where 1e5 (1 - 2 th) = 1e4
        p.serve(0.4);
        assert!((p.max[LOADS] - load(0.4)).abs() < 1e-6, "{}", p.max[LOADS]);
        p.serve(1.0);
        assert!((p.max[LOADS] - load(top)).abs() < 1e-6, "{}", p.max[LOADS]);
        assert!((p.min[0] - load(1.0)).abs() < 1e-6, "the end is the lowest");
        p.close(1.0);
        p.restart(x.map(|_| 0.0));
        assert_eq!(p.min[0], 0.0, "a lift-off's zero load is the new minimum");
        assert!((p.max[LOADS] - load(top)).abs() < 1e-6, "the peak stays");
    }
}
