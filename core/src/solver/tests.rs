//! The solver alone, against problems with known solutions.

use super::{Attempt, Controller, Dense, Rhs, Tolerance, Vector, bracket_crossing, initial_step};
use std::f64::consts::PI;

/// x'' = -ω² x as (x, v): x = A cos(ωt + φ), v = -Aω sin(ωt + φ).
struct Oscillator {
    omega: f64,
}

impl Oscillator {
    const AMPLITUDE: f64 = 1.0;
    const PHASE: f64 = 0.3;

    fn exact(&self, t: f64) -> Vector<2> {
        let a = self.omega * t + Self::PHASE;
        [
            Self::AMPLITUDE * a.cos(),
            -Self::AMPLITUDE * self.omega * a.sin(),
        ]
    }
}

impl Rhs<2> for Oscillator {
    fn eval(&self, _t: f64, y: &Vector<2>, dy: &mut Vector<2>) {
        dy[0] = y[1];
        dy[1] = -self.omega * self.omega * y[0];
    }
}

/// A non-autonomous system of three: a rotation (x, y) and z' = -2tz, so
/// (x, y, z) = (cos t, sin t, exp(-t²)).
struct RotationAndGaussian;

impl RotationAndGaussian {
    fn exact(t: f64) -> Vector<3> {
        [t.cos(), t.sin(), (-t * t).exp()]
    }
}

impl Rhs<3> for RotationAndGaussian {
    fn eval(&self, t: f64, y: &Vector<3>, dy: &mut Vector<3>) {
        dy[0] = -y[1];
        dy[1] = y[0];
        dy[2] = -2.0 * t * y[2];
    }
}

/// y' = y² from y(0) = 1: y = 1 / (1 - t), nonlinear (a linear problem could hide the
/// dense output's order behind the simpler order conditions of linear problems).
struct Quadratic;

impl Rhs<1> for Quadratic {
    fn eval(&self, _t: f64, y: &Vector<1>, dy: &mut Vector<1>) {
        dy[0] = y[0] * y[0];
    }
}

fn rhs_at<R: Rhs<N>, const N: usize>(rhs: &R, t: f64, y: &Vector<N>) -> Vector<N> {
    let mut f = [0.0; N];
    rhs.eval(t, y, &mut f);
    f
}

/// A tolerance that accepts every step: no component in the norm.
fn accept_all<const N: usize>() -> Tolerance<N> {
    Tolerance {
        rtol: 0.0,
        atol: [1.0; N],
        controlled: [false; N],
    }
}

fn tol<const N: usize>(rtol: f64, atol: f64) -> Tolerance<N> {
    Tolerance {
        rtol,
        atol: [atol; N],
        controlled: [true; N],
    }
}

/// `n` steps of size (t1 - t0) / n from (t0, y0), every one accepted.
fn fixed_steps<R: Rhs<N>, const N: usize>(
    rhs: &R,
    t0: f64,
    y0: Vector<N>,
    t1: f64,
    n: usize,
) -> Vec<Dense<N>> {
    let h = (t1 - t0) / n as f64;
    let tol = accept_all();
    let (mut t, mut y, mut f) = (t0, y0, rhs_at(rhs, t0, &y0));
    let mut ctrl = Controller::new(h);
    let mut segments = Vec::with_capacity(n);
    for k in 0..n {
        ctrl.h = h;
        let Attempt::Accepted { dense, f1 } = ctrl.attempt(rhs, &tol, t, &y, &f, h) else {
            panic!("a step with no controlled component was rejected");
        };
        // The step times from the grid, so that the last one ends on t1 exactly.
        assert_eq!(dense.t0, t);
        t = t0 + (k + 1) as f64 * h;
        y = dense.end();
        f = f1;
        segments.push(dense);
    }
    segments
}

/// Adaptive steps from (t0, y0) to t1: the accepted segments and the number of rejections.
fn adaptive<R: Rhs<N>, const N: usize>(
    rhs: &R,
    tol: &Tolerance<N>,
    t0: f64,
    y0: Vector<N>,
    t1: f64,
) -> (Vec<Dense<N>>, usize) {
    let (mut t, mut y, mut f) = (t0, y0, rhs_at(rhs, t0, &y0));
    let mut ctrl = Controller::new(initial_step(rhs, tol, t, &y, &f, t1 - t0));
    let (mut segments, mut rejected) = (Vec::new(), 0);
    while t < t1 {
        match ctrl.attempt(rhs, tol, t, &y, &f, t1 - t) {
            Attempt::Accepted { dense, f1 } => {
                t = dense.t1();
                y = dense.end();
                f = f1;
                segments.push(dense);
            }
            Attempt::Rejected => rejected += 1,
        }
        assert!(
            segments.len() + rejected < 100_000,
            "the integration stalls"
        );
    }
    (segments, rejected)
}

fn max_abs_diff<const N: usize>(a: &Vector<N>, b: &Vector<N>) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The ratios of successive errors as the step is halved.
fn ratios(errors: &[f64]) -> Vec<f64> {
    errors.windows(2).map(|w| w[0] / w[1]).collect()
}

/// The band a ratio per halving of a 5th-order error must lie in. The error is C h^5 + O(h^6),
/// so the ratio is 2^5 = 32 only as h -> 0; at the steps used here it is within about 20 %
/// of it (measured 29..38). The band still excludes the neighbouring orders 4 (16) and 6
/// (64): a wrong coefficient in the tableau, which drops the order, fails it.
const ORDER_5_BAND: std::ops::Range<f64> = 25.0..40.0;

fn assert_order_5(what: &str, errors: &[f64]) {
    for r in ratios(errors) {
        assert!(
            ORDER_5_BAND.contains(&r),
            "{what}: errors {errors:?}, ratios {:?}",
            ratios(errors)
        );
    }
}

#[test]
fn halving_the_step_cuts_the_global_error_32_times() {
    // The oscillator over [0, 10], h = 0.5 down to 1/64: global errors 1e-4 down to 2e-12,
    // well above rounding.
    let osc = Oscillator { omega: 1.0 };
    let errors: Vec<f64> = [20, 40, 80, 160, 320, 640]
        .iter()
        .map(|&n| {
            let steps = fixed_steps(&osc, 0.0, osc.exact(0.0), 10.0, n);
            max_abs_diff(&steps[n - 1].end(), &osc.exact(10.0))
        })
        .collect();
    assert_order_5("oscillator", &errors);
}

#[test]
fn the_order_holds_in_three_dimensions_with_time_in_the_rhs() {
    // (cos t, sin t, exp(-t²)) over [0, 3], h = 3/80 down to 3/320.
    let p = RotationAndGaussian;
    let errors: Vec<f64> = [80, 160, 320]
        .iter()
        .map(|&n| {
            let steps = fixed_steps(&p, 0.0, RotationAndGaussian::exact(0.0), 3.0, n);
            max_abs_diff(&steps[n - 1].end(), &RotationAndGaussian::exact(3.0))
        })
        .collect();
    assert_order_5("rotation and gaussian", &errors);
}

/// Largest error of the dense output of `step` against `exact` at θ = 0.1, 0.2, ..., 0.9.
fn interior_error<const N: usize>(step: &Dense<N>, exact: impl Fn(f64) -> Vector<N>) -> f64 {
    let mut worst = 0.0f64;
    for j in 1..10 {
        let theta = j as f64 / 10.0;
        let mut y = [0.0; N];
        step.eval(theta, &mut y);
        worst = worst.max(max_abs_diff(&y, &exact(step.t0 + theta * step.h)));
    }
    worst
}

#[test]
fn the_dense_output_is_4th_order_inside_a_step() {
    // One step of y' = y², y(0) = 1 (exact y = 1 / (1 - t)) from the exact value, so that
    // only the continuous extension's own error is seen. Order 4 means a local error
    // O(h^(4+1)): the ratio per halving is 2^5 = 32 (16 for the error per unit step, err/h).
    let exact = |t: f64| [1.0 / (1.0 - t)];
    let mut errors = Vec::new();
    for h in [1.0 / 16.0, 1.0 / 32.0, 1.0 / 64.0, 1.0 / 128.0] {
        let step = &fixed_steps(&Quadratic, 0.0, [1.0], h, 1)[0];
        let inside = interior_error(step, exact);
        // The ends are the step's own values, bit for bit.
        let (mut y0, mut y1) = ([0.0], [0.0]);
        step.eval(0.0, &mut y0);
        step.eval(1.0, &mut y1);
        assert_eq!((y0, y1), ([1.0], step.end()));
        // The end of the step is 5th order (local error O(h^6)), far better than inside.
        let at_end = (step.end()[0] - exact(h)[0]).abs();
        assert!(
            inside > 10.0 * at_end,
            "h = {h}: inside {inside:e}, at the end {at_end:e}"
        );
        errors.push(inside);
    }
    assert_order_5("local error of the dense output", &errors);
}

#[test]
fn between_steps_the_dense_output_is_as_accurate_as_the_steps() {
    // Global errors on the oscillator: the dense output at θ = 0.1..0.9 of every step stays
    // within twice the largest error at the step ends, and follows its h^5.
    let osc = Oscillator { omega: 1.0 };
    let mut errors = Vec::new();
    for n in [20, 40, 80, 160, 320] {
        let steps = fixed_steps(&osc, 0.0, osc.exact(0.0), 10.0, n);
        let at_ends = steps
            .iter()
            .map(|s| max_abs_diff(&s.end(), &osc.exact(s.t1())))
            .fold(0.0, f64::max);
        let inside = steps
            .iter()
            .map(|s| interior_error(s, |t| osc.exact(t)))
            .fold(0.0, f64::max);
        assert!(
            inside <= 2.0 * at_ends,
            "n = {n}: inside {inside:e}, at the ends {at_ends:e}"
        );
        errors.push(inside);
    }
    assert_order_5("global error of the dense output", &errors);
}

#[test]
fn a_step_too_large_is_rejected_then_a_smaller_one_accepted() {
    let osc = Oscillator { omega: 1.0 };
    let tol = tol(1e-8, 1e-8);
    let (y, f) = (osc.exact(0.0), rhs_at(&osc, 0.0, &osc.exact(0.0)));
    let h_first = 1.5;
    let mut ctrl = Controller::new(h_first);
    let mut tried = vec![];
    let (step, h_next) = loop {
        let h = ctrl.h;
        tried.push(h);
        match ctrl.attempt(&osc, &tol, 0.0, &y, &f, 10.0) {
            Attempt::Rejected => {
                // The controller shrinks the step, by no more than 5 times.
                assert!(ctrl.rejected);
                assert!(ctrl.h < h && ctrl.h >= h / 5.0, "{h} -> {}", ctrl.h);
            }
            Attempt::Accepted { dense, f1 } => {
                assert_eq!(dense.h, h);
                assert_eq!(f1, rhs_at(&osc, dense.t1(), &dense.end()));
                break (dense, ctrl.h);
            }
        }
        assert!(tried.len() < 20, "never accepted: {tried:?}");
    };
    assert!(tried.len() >= 2, "the first step was not rejected");
    assert!(!ctrl.rejected);
    // No growth right after a rejection.
    assert!(h_next <= step.h);
    // The accepted step meets the tolerance (its error estimate is of the 4th-order
    // solution; the 5th-order one that is kept is better still).
    let err = max_abs_diff(&step.end(), &osc.exact(step.h));
    assert!(err < 1e-8, "error {err:e} of the step h = {}", step.h);
    // Once the step is accurate enough, it grows again.
    let Attempt::Accepted { .. } = ctrl.attempt(
        &osc,
        &tol,
        step.h,
        &step.end(),
        &rhs_at(&osc, step.h, &step.end()),
        10.0,
    ) else {
        panic!("the step after an accepted one was rejected");
    };
    assert!(ctrl.h > h_next);
}

/// y' = 1, but not a number from t > 0.5 on (an overflow on the way, say).
struct NotFiniteLater;

impl Rhs<1> for NotFiniteLater {
    fn eval(&self, t: f64, _y: &Vector<1>, dy: &mut Vector<1>) {
        dy[0] = if t > 0.5 { f64::NAN } else { 1.0 };
    }
}

#[test]
fn a_step_whose_error_is_not_finite_is_rejected_with_a_fifth_of_the_step() {
    let tol = tol(1e-6, 1e-6);
    let mut ctrl = Controller::new(1.0);
    // The stages at 0.8 h and beyond see NaN.
    let Attempt::Rejected = ctrl.attempt(&NotFiniteLater, &tol, 0.0, &[0.0], &[1.0], 10.0) else {
        panic!("a NaN error was accepted");
    };
    assert_eq!(ctrl.h, 0.2);
    assert!(ctrl.rejected);
    // h = 0.2 keeps every stage in t <= 0.2: accepted, and exact for y' = 1.
    let Attempt::Accepted { dense, .. } =
        ctrl.attempt(&NotFiniteLater, &tol, 0.0, &[0.0], &[1.0], 10.0)
    else {
        panic!("the smaller step was rejected");
    };
    assert_eq!(dense.h, 0.2);
    assert!((dense.end()[0] - 0.2).abs() < 1e-15);
}

#[test]
fn zero_crossings_of_an_oscillator_are_located_to_1e_12_s() {
    // x = cos(ωt + φ) crosses zero at t_k = ((k + 1/2)π - φ) / ω, downwards for even k.
    let osc = Oscillator { omega: 2.0 };
    let exact = |k: usize| ((k as f64 + 0.5) * PI - Oscillator::PHASE) / osc.omega;
    let t_end = 10.0;
    let (segments, _) = adaptive(&osc, &tol(1e-12, 1e-12), 0.0, osc.exact(0.0), t_end);
    let mut found = Vec::new();
    for s in &segments {
        let (x0, x1) = (s.r[0][0], s.end()[0]);
        // bracket_crossing wants a downward crossing: look at -x for an upward one.
        let sign = match (x0 >= 0.0 && x1 < 0.0, x0 <= 0.0 && x1 > 0.0) {
            (true, _) => 1.0,
            (_, true) => -1.0,
            _ => continue,
        };
        let x = |t: f64| {
            let mut y = [0.0; 2];
            s.eval(s.theta(t), &mut y);
            sign * y[0]
        };
        let (lo, hi) = bracket_crossing(x, s.t0, sign * x0, s.t1(), sign * x1, 1e-13);
        assert!(hi - lo <= 1e-13);
        found.push((hi, sign > 0.0));
    }
    // Every crossing in [0, 10] once: k = 0..=5 (t_5 = 8.49, t_6 = 10.06).
    assert_eq!(found.len(), 6, "{found:?}");
    for (k, &(t, downwards)) in found.iter().enumerate() {
        assert_eq!(downwards, k % 2 == 0, "direction of crossing {k}");
        assert!(
            (t - exact(k)).abs() < 1e-12,
            "crossing {k}: {t} vs {}",
            exact(k)
        );
    }
}
