//! `Drive::advance_to_event` (the boundary's early stop, for FMI 3.0's early return): it stops
//! right after each event after the current time, at the event's time, and going on from
//! there gives the uninterrupted solution bit for bit, with the same events.

mod support;

use raildrive::boundary::Reached;
use raildrive::model::*;
use support::*;

/// Bits of every real signal and the counters.
fn bits(d: &Drive) -> Vec<u64> {
    let mut b: Vec<u64> = Signal::ALL.iter().map(|s| d.real(*s).to_bits()).collect();
    b.extend([d.mode(Wheel::Left), d.mode(Wheel::Right)].map(|m| m as u64));
    b
}

/// 1 s steps; with `stop`, every step is cut at each event and resumed. Returns the bits at
/// every whole second, the events, and the times the advance stopped early.
fn stepped(
    p: Params,
    inputs: impl Fn(f64) -> Inputs,
    stop: bool,
) -> (Vec<Vec<u64>>, Vec<ModeEvent>, Vec<f64>) {
    let mut d = drive(p, inputs(0.0), 60.0);
    let (mut rows, mut events, mut stops) = (vec![], vec![], vec![]);
    for k in 1..=60 {
        let t = k as f64;
        let ramp = InputRamp::constant(inputs(d.time()));
        loop {
            let mut seen = 0;
            let mut on_event = |e: &ModeEvent| {
                events.push(*e);
                seen += 1;
            };
            if !stop {
                d.advance_to(t, &ramp, &mut on_event).unwrap();
                break;
            }
            let stopped = d.advance_to_event(t, &ramp, &mut on_event).unwrap();
            if stopped == Reached::Target {
                break;
            }
            assert!(seen > 0, "stopped at {} without an event", d.time());
            assert!(d.time() < t, "stopped at the target {t} but said early");
            assert_eq!(
                events.last().unwrap().time,
                d.time(),
                "stops at the event's time"
            );
            stops.push(d.time());
        }
        assert_eq!(d.time(), t);
        rows.push(bits(&d));
    }
    (rows, events, stops)
}

#[test]
fn stopping_at_every_event_changes_nothing() {
    let lifted = |t: f64| Inputs {
        p3: if (40.2..41.3).contains(&t) {
            0.0
        } else {
            412_000.0
        },
        ..Inputs::default()
    };
    for (p, case) in [(paper(), "paper"), (differential(), "differential")] {
        let (whole, events, _) = stepped(p, lifted, false);
        let (cut, cut_events, stops) = stepped(p, lifted, true);
        assert_eq!(whole, cut, "{case}: the solution differs");
        assert_eq!(events, cut_events, "{case}: the events differ");
        // Every event not at a step start (input changes happen only there) was a stop.
        let inside: Vec<f64> = events
            .iter()
            .map(|e| e.time)
            .filter(|t| t.fract() != 0.0)
            .collect::<Vec<_>>();
        let mut distinct = inside.clone();
        distinct.dedup();
        assert_eq!(stops, distinct, "{case}");
    }
    let (_, events, stops) = stepped(paper(), |_| Inputs::default(), true);
    let slips = events
        .iter()
        .filter(|e| e.kind == EventKind::Contact && e.old == 0)
        .count();
    assert!(
        slips >= 3 && stops.len() >= 2 * slips,
        "{slips} slips, stops {stops:?}"
    );
}
