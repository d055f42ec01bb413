//! The frame on its four contacts at one instant (docs/vehicle.md section 2): the rail
//! height under each wheel, the compressions, the loads and the contact switching functions.
//!
//! Rail height under wheel j at track position s_j = x + x_j:
//! zeta_j = zr_j + alpha_j + sigma_j s_j on the track interval of its axle (z = alpha +
//! sigma s there, [`Track::line`]), with rate zeta_j' = zr_j' + sigma_j v. Compression
//! d_j = zeta_j - u_j with u_j = X_j . q - e_j, rate d_j' = zeta_j' - X_j . q'.

use super::contact::ContactLaw;
use super::frame::Frame;
use super::track::Track;

/// The rail under one wheel: its height zeta_j and rate zeta_j'.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RailUnder {
    pub height: f64,
    pub rate: f64,
}

impl RailUnder {
    /// The rail under wheel `j` of `frame` (rail: left for A2, B2, right for A3, B3) on
    /// interval `k` of `track`, the vehicle at `x` with speed `v`, with the rail-height
    /// input `zr` and its rate `zr_rate`.
    pub fn of_wheel(
        frame: &Frame,
        track: &Track,
        j: usize,
        k: isize,
        (x, v): (f64, f64),
        (zr, zr_rate): (f64, f64),
    ) -> RailUnder {
        let (alpha, sigma) = track.line(k, super::RAILS[j]);
        RailUnder {
            height: zr + alpha + sigma * (x + frame.rows[j][1]),
            rate: zr_rate + sigma * v,
        }
    }
}

/// The four contacts at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Support {
    /// Compressions d_j (m) and their rates d_j' (m/s).
    pub d: [f64; 4],
    pub d_rate: [f64; 4],
    /// The loads the contacts carry (max(kv d + dv d', 0) in contact, 0 lifted), N.
    pub loads: [f64; 4],
    /// Each contact's switching function ([`ContactLaw::switching`]): lift-off in contact,
    /// touch-down lifted; positive while its state holds.
    pub switching: [f64; 4],
}

impl Support {
    /// The contacts of `frame` at frame coordinates `q` with rates `dq` over the rails
    /// `rails`, the wheels `on` in contact.
    pub fn new(
        frame: &Frame,
        on: &[bool; 4],
        q: &[f64; 3],
        dq: &[f64; 3],
        rails: &[RailUnder; 4],
    ) -> Support {
        let law = ContactLaw {
            kv: frame.params.kv,
            dv: frame.params.dv,
        };
        let d: [f64; 4] = std::array::from_fn(|j| rails[j].height - frame.tread(j, q));
        let d_rate: [f64; 4] = std::array::from_fn(|j| {
            let x = &frame.rows[j];
            rails[j].rate - (x[0] * dq[0] + x[1] * dq[1] + x[2] * dq[2])
        });
        Support {
            d,
            d_rate,
            loads: std::array::from_fn(|j| law.load(on[j], d[j], d_rate[j])),
            switching: std::array::from_fn(|j| law.switching(on[j], d[j], d_rate[j])),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Wheel;
    use crate::vehicle::frame::FrameParams;

    /// The dynamic contacts at the static rest give the rest's loads, and a lifted wheel of a
    /// diagonal rest is clear of its rail (its touch-down function positive).
    #[test]
    fn the_static_rest_is_carried_by_the_contact_law() {
        for e in [[0.004, -0.001, 0.0, 0.002], [0.03, 0.0, 0.0, 0.0]] {
            let frame = Frame::new(FrameParams {
                e,
                ..FrameParams::default()
            });
            let rest = frame.rest(&e).unwrap();
            let rails = [RailUnder {
                height: 0.0,
                rate: 0.0,
            }; 4];
            let s = Support::new(&frame, &rest.contact, &rest.q, &[0.0; 3], &rails);
            for j in 0..4 {
                let scale = frame.params.m * 9.80665;
                assert!(
                    (s.loads[j] - rest.loads[j]).abs() <= 1e-9 * scale,
                    "{j}: {s:?}"
                );
                assert!(s.switching[j] > 0.0, "{j} would switch at once: {s:?}");
            }
        }
    }

    /// The rail under a wheel moving over a sloped interval rises at sigma v, plus the
    /// input's rate; the rear axle sees the profile 2a behind the front.
    #[test]
    fn rail_under_a_moving_wheel_follows_the_profile() {
        let frame = Frame::new(FrameParams::default());
        let track = Track::parse_text("s,z2,z3\n0,0,0\n10,-0.01,0.02\n").unwrap();
        let x = 3.0;
        let front = RailUnder::of_wheel(
            &frame,
            &track,
            1,
            track.interval(x + 2.0, 1),
            (x, 2.0),
            (0.001, 0.5),
        );
        assert!(
            (front.height - (0.001 + 0.002 * 5.0)).abs() < 1e-15,
            "{front:?}"
        );
        assert!(
            (front.rate - (0.5 + 0.002 * 2.0)).abs() < 1e-15,
            "{front:?}"
        );
        let rear = RailUnder::of_wheel(
            &frame,
            &track,
            2,
            track.interval(x - 2.0, 1),
            (x, 2.0),
            (0.0, 0.0),
        );
        assert!(
            (rear.height - track.height(Wheel::Left, 1.0)).abs() < 1e-15,
            "{rear:?}"
        );
        assert!((rear.rate + 0.001 * 2.0).abs() < 1e-15, "{rear:?}");
    }
}
