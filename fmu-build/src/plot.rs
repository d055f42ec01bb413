//! A line plot as inline SVG, for the documentation's figure of the paper case: no image
//! crate, and it scales in the browser.

use std::fmt::Write;

pub struct Series<'a> {
    pub label: &'a str,
    pub color: &'a str,
    pub values: &'a [f64],
}

const WIDTH: f64 = 760.0;
const HEIGHT: f64 = 320.0;
const LEFT: f64 = 60.0;
const RIGHT: f64 = 15.0;
const TOP: f64 = 15.0;
const BOTTOM: f64 = 40.0;

/// A round step giving about five intervals over `span`.
fn tick_step(span: f64) -> f64 {
    let raw = span / 5.0;
    let magnitude = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * magnitude)
        .find(|s| *s >= raw)
        .unwrap_or(raw)
}

/// Plots `series` over `time`. Each pixel column shows the minimum and maximum of the samples
/// it covers, so that short peaks (a slip lasts tens of milliseconds) stay visible.
pub fn svg(time: &[f64], series: &[Series], x_label: &str, y_label: &str) -> String {
    let (t0, t1) = (time[0], time[time.len() - 1]);
    let all = series.iter().flat_map(|s| s.values.iter().copied());
    let (lo, hi) = all.fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let step = tick_step((hi - lo).max(1e-9));
    let (y0, y1) = ((lo / step).floor() * step, (hi / step).ceil() * step);
    let (pw, ph) = (WIDTH - LEFT - RIGHT, HEIGHT - TOP - BOTTOM);
    let x = |t: f64| LEFT + (t - t0) / (t1 - t0) * pw;
    let y = |v: f64| TOP + (y1 - v) / (y1 - y0) * ph;

    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {WIDTH} {HEIGHT}\" \
         font-family=\"sans-serif\" font-size=\"12\">\n\
         <rect x=\"{LEFT}\" y=\"{TOP}\" width=\"{pw}\" height=\"{ph}\" fill=\"none\" stroke=\"#888\"/>\n"
    );
    let mut v = y0;
    while v <= y1 + step / 2.0 {
        let _ = writeln!(
            s,
            "<line x1=\"{LEFT}\" x2=\"{}\" y1=\"{yy:.1}\" y2=\"{yy:.1}\" stroke=\"#ddd\"/>\
             <text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>",
            LEFT + pw,
            LEFT - 5.0,
            y(v) + 4.0,
            v,
            yy = y(v)
        );
        v += step;
    }
    let t_step = tick_step(t1 - t0);
    let mut t = t0;
    while t <= t1 + t_step / 2.0 {
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{}\" text-anchor=\"middle\">{t}</text>",
            x(t),
            TOP + ph + 16.0
        );
        t += t_step;
    }
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{x_label}</text>\
         <text transform=\"translate(14 {}) rotate(-90)\" text-anchor=\"middle\">{y_label}</text>",
        LEFT + pw / 2.0,
        HEIGHT - 4.0,
        TOP + ph / 2.0
    );
    let columns = pw as usize;
    for (k, series) in series.iter().enumerate() {
        let mut points = String::new();
        let mut i = 0;
        for c in 0..columns {
            let end = t0 + (c + 1) as f64 / columns as f64 * (t1 - t0);
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            while i < time.len() && time[i] <= end {
                lo = lo.min(series.values[i]);
                hi = hi.max(series.values[i]);
                i += 1;
            }
            if lo <= hi {
                let px = LEFT + c as f64 + 0.5;
                let _ = write!(points, "{px:.1},{:.1} {px:.1},{:.1} ", y(lo), y(hi));
            }
        }
        let _ = writeln!(
            s,
            "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.2\" points=\"{points}\"/>\
             <text x=\"{}\" y=\"{}\" fill=\"{}\">{}</text>",
            series.color,
            LEFT + 10.0 + 90.0 * k as f64,
            TOP + 16.0,
            series.color,
            series.label
        );
    }
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round() {
        assert_eq!(tick_step(60.0), 20.0);
        assert_eq!(tick_step(52.0), 20.0);
        assert_eq!(tick_step(4.0), 1.0);
    }

    #[test]
    fn a_short_peak_survives_decimation() {
        let time: Vec<f64> = (0..=60000).map(|i| i as f64 * 1e-3).collect();
        let mut v = vec![0.0; time.len()];
        v[30000] = 50.0;
        let svg = svg(
            &time,
            &[Series {
                label: "M12",
                color: "#c00",
                values: &v,
            }],
            "t",
            "M",
        );
        assert!(
            svg.contains(&format!(",{:.1} ", TOP)),
            "the 50 reaches the top of the plot"
        );
    }
}
