//! Location of a downward zero crossing of a scalar function on an interval (the
//! Illinois variant of regula falsi: superlinear, and it never leaves the bracket).

/// Narrows [lo, hi], with `f(lo) >= 0 > f(hi)`, to a bracket no wider than `tol`, and returns
/// it. The caller's event is then taken at `hi`, just past the crossing, where the function
/// is certainly negative.
pub fn bracket_crossing(
    mut f: impl FnMut(f64) -> f64,
    mut lo: f64,
    mut f_lo: f64,
    mut hi: f64,
    mut f_hi: f64,
    tol: f64,
) -> (f64, f64) {
    debug_assert!(f_lo >= 0.0 && f_hi < 0.0);
    // Which end was kept on the last iteration: halve its value when kept twice (Illinois).
    let mut side = 0i8;
    for _ in 0..200 {
        if hi - lo <= tol {
            break;
        }
        let mut x = hi - f_hi * (hi - lo) / (f_hi - f_lo);
        // Keep the trial point strictly inside and away from the ends.
        let margin = 0.25 * tol;
        if !(x > lo + margin && x < hi - margin) {
            x = 0.5 * (lo + hi);
        }
        let fx = f(x);
        if fx >= 0.0 {
            lo = x;
            f_lo = fx;
            if side == -1 {
                f_hi *= 0.5;
            }
            side = -1;
        } else {
            hi = x;
            f_hi = fx;
            if side == 1 {
                f_lo *= 0.5;
            }
            side = 1;
        }
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brackets_a_simple_root_tightly() {
        // f(x) = 1 - x^3 crosses zero downwards at x = 1.
        let f = |x: f64| 1.0 - x * x * x;
        let (lo, hi) = bracket_crossing(f, 0.0, f(0.0), 2.0, f(2.0), 1e-12);
        assert!(hi - lo <= 1e-12);
        assert!(f(lo) >= 0.0 && f(hi) < 0.0);
        assert!((hi - 1.0).abs() < 1e-12);
    }

    #[test]
    fn handles_a_root_at_the_left_end() {
        // f(0) = 0 and negative after: the bracket closes onto 0.
        let f = |x: f64| -x;
        let (lo, hi) = bracket_crossing(f, 0.0, 0.0, 1.0, -1.0, 1e-12);
        assert!(lo == 0.0 && hi <= 1e-12);
    }
}
