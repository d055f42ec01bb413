//! The track profile: left and right rail heights from a CSV file (docs/vehicle.md
//! section 2).
//!
//! The file has the header `s,z2,z3` and one row per knot: track position s (m, strictly
//! increasing), left (z2) and right (z3) rail height (m). Fields are separated by commas,
//! surrounding spaces are ignored, blank lines are skipped, a UTF-8 byte-order mark and CRLF
//! line ends are accepted. Between knots the heights are linear, beyond the ends constant:
//!
//! ```text
//! z(s) = z_k + (z_{k+1} - z_k) (s - s_k) / (s_{k+1} - s_k)   on [s_k, s_{k+1}].
//! ```
//!
//! Intervals are numbered k = -1 (before the first knot) to n - 1 (after the last one); the
//! simulation restarts its integrator where an axle crosses a knot (the slope, and so the
//! damping force dv d', jumps there).

use crate::model::Wheel;
use fmu_interface::Num;
use serde::{Deserialize, Serialize};
use std::fmt;

/// The header a track file starts with.
const HEADER: [&str; 3] = ["s", "z2", "z3"];

/// Rail heights z2(s) (left rail) and z3(s) (right rail); the perfect track has no knots.
/// Part of the vehicle's FMU state (the file is read once, at initialization).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Track {
    s: Vec<f64>,
    z2: Vec<f64>,
    z3: Vec<f64>,
}

/// A track file that cannot be used: the file, the line (0: none) and the reason.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TrackFileError {
    pub path: String,
    pub line: usize,
    pub reason: String,
}

impl fmt::Display for TrackFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "track file '{}', ", self.path)?;
        if self.line == 0 {
            write!(f, "no line: {}", self.reason)
        } else {
            write!(f, "line {}: {}", self.line, self.reason)
        }
    }
}

impl std::error::Error for TrackFileError {}

impl Track {
    /// Reads the track file at `path` (absolute, or relative to the working directory); the
    /// empty path is the perfect track.
    pub fn read(path: &str) -> Result<Track, TrackFileError> {
        if path.is_empty() {
            return Ok(Track::default());
        }
        let error = |line: usize, reason: String| TrackFileError {
            path: path.to_owned(),
            line,
            reason,
        };
        let bytes = std::fs::read(path)
            .map_err(|e| error(0, format!("cannot be read ({})", os_reason(&e))))?;
        let text = String::from_utf8(bytes).map_err(|_| error(0, "is not UTF-8 text".into()))?;
        Track::parse_text(text.strip_prefix('\u{feff}').unwrap_or(&text))
            .map_err(|(n, r)| error(n, r))
    }

    /// The rows of a track file's text, or the line (1-based) and the reason it is refused.
    pub(crate) fn parse_text(text: &str) -> Result<Track, (usize, String)> {
        let lines: Vec<&str> = text.lines().collect();
        if lines.iter().all(|l| l.trim().is_empty()) {
            return Err((1, "the file is empty (expected the header s,z2,z3)".into()));
        }
        let header: Vec<&str> = lines[0].split(',').map(str::trim).collect();
        if header != HEADER {
            return Err((
                1,
                format!("the header must be s,z2,z3, found '{}'", lines[0]),
            ));
        }
        let mut track = Track::default();
        let mut last_line = 0;
        for (i, line) in lines.iter().enumerate().skip(1) {
            let n = i + 1;
            if line.trim().is_empty() {
                continue;
            }
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            if fields.len() != 3 {
                let found = fields.len();
                return Err((n, format!("expected 3 fields (s,z2,z3), found {found}")));
            }
            let mut row = [0.0; 3];
            for ((value, name), text) in row.iter_mut().zip(HEADER).zip(&fields) {
                *value = text
                    .parse::<f64>()
                    .map_err(|_| (n, format!("{name} = '{text}' is not a number")))?;
                if !value.is_finite() {
                    return Err((n, format!("{name} = '{text}' is not finite")));
                }
            }
            if let Some(&prev) = track.s.last()
                && row[0] <= prev
            {
                return Err((
                    n,
                    format!(
                        "s = {} does not increase (s = {} on line {last_line}): s must increase",
                        Num(row[0]),
                        Num(prev)
                    ),
                ));
            }
            track.s.push(row[0]);
            track.z2.push(row[1]);
            track.z3.push(row[2]);
            last_line = n;
        }
        if track.s.is_empty() {
            return Err((lines.len() + 1, "no data rows after the header".into()));
        }
        Ok(track)
    }

    /// What a file read gives: as many heights as knots, every value finite, s strictly
    /// increasing (a decoded FMU state is checked with it).
    pub fn is_valid(&self) -> bool {
        let n = self.s.len();
        self.z2.len() == n
            && self.z3.len() == n
            && self
                .s
                .iter()
                .chain(&self.z2)
                .chain(&self.z3)
                .all(|v| v.is_finite())
            && self.s.windows(2).all(|w| w[0] < w[1])
    }

    /// The number of knots (0: the perfect track).
    pub fn knots(&self) -> usize {
        self.s.len()
    }

    /// The index k of the interval [s_k, s_{k+1}] holding `pos`; at a knot, the one ahead in
    /// the direction of travel (forward for `direction >= 0`).
    pub fn interval(&self, pos: f64, direction: i8) -> isize {
        let below = if direction >= 0 {
            self.s.partition_point(|&s| s <= pos)
        } else {
            self.s.partition_point(|&s| s < pos)
        };
        below as isize - 1
    }

    /// The lower and upper knot of interval `k`, infinite beyond the ends.
    pub fn bounds(&self, k: isize) -> (f64, f64) {
        let lo = usize::try_from(k).map_or(f64::NEG_INFINITY, |k| self.s[k]);
        let hi = self
            .s
            .get((k + 1) as usize)
            .copied()
            .unwrap_or(f64::INFINITY);
        (lo, hi)
    }

    /// (alpha, sigma) with z(s) = alpha + sigma s on interval `k` of the `rail` (the rail
    /// wheel 2 or 3 runs on).
    pub fn line(&self, k: isize, rail: Wheel) -> (f64, f64) {
        let z = match rail {
            Wheel::Left => &self.z2,
            Wheel::Right => &self.z3,
        };
        let (Some(&first), Some(&last)) = (z.first(), z.last()) else {
            return (0.0, 0.0);
        };
        let Ok(k) = usize::try_from(k) else {
            return (first, 0.0);
        };
        if k + 1 >= z.len() {
            return (last, 0.0);
        }
        let sigma = (z[k + 1] - z[k]) / (self.s[k + 1] - self.s[k]);
        (z[k] - sigma * self.s[k], sigma)
    }

    /// The height of the `rail` at track position `pos`.
    pub fn height(&self, rail: Wheel, pos: f64) -> f64 {
        let (alpha, sigma) = self.line(self.interval(pos, 1), rail);
        alpha + sigma * pos
    }
}

/// An I/O error's reason without Rust's " (os error N)" suffix: "No such file or directory".
fn os_reason(e: &std::io::Error) -> String {
    let text = e.to_string();
    match text.rfind(" (os error ") {
        Some(i) if text.ends_with(')') => text[..i].to_owned(),
        _ => text,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    /// A fresh directory with a space in its name, and the path of `name` in it holding
    /// `content`.
    fn file(name: &str, content: &[u8]) -> (PathBuf, String) {
        let dir = std::env::temp_dir().join(format!("raildrive track {}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(name);
        std::fs::write(&path, content).unwrap();
        let text = path.to_str().unwrap().to_owned();
        (path, text)
    }

    fn refused(name: &str, content: &str) -> TrackFileError {
        let (_, path) = file(name, content.as_bytes());
        Track::read(&path).unwrap_err()
    }

    #[test]
    fn reads_a_file_in_a_folder_with_spaces_with_bom_crlf_and_blank_lines() {
        let (_, path) = file(
            "dip track.csv",
            "\u{feff}s, z2 ,z3\r\n0,0,0\r\n\r\n 2.5 , -0.04, 0\r\n3,-0.04,0.01\r\n".as_bytes(),
        );
        assert!(path.contains(' '));
        let t = Track::read(&path).unwrap();
        assert_eq!(t.knots(), 3);
        let close = |a: f64, b: f64| assert!((a - b).abs() < 1e-15, "{a} against {b}");
        close(t.height(Wheel::Left, 1.25), -0.02);
        close(t.height(Wheel::Right, 2.75), 0.005);
        // Constant beyond the ends.
        assert_eq!(t.height(Wheel::Left, -7.0), 0.0);
        assert_eq!(t.height(Wheel::Left, 90.0), -0.04);
        assert_eq!(t.height(Wheel::Right, 90.0), 0.01);
    }

    #[test]
    fn intervals_take_the_one_ahead_at_a_knot() {
        let t = Track::parse_text("s,z2,z3\n0,0,0\n1,0.1,0\n2,0,0\n").unwrap();
        assert_eq!(t.interval(-0.5, 1), -1);
        assert_eq!(t.interval(1.0, 1), 1);
        assert_eq!(t.interval(1.0, -1), 0);
        assert_eq!(t.interval(5.0, 1), 2);
        assert_eq!(t.bounds(-1), (f64::NEG_INFINITY, 0.0));
        assert_eq!(t.bounds(1), (1.0, 2.0));
        assert_eq!(t.bounds(2), (2.0, f64::INFINITY));
        let (alpha, sigma) = t.line(1, Wheel::Left);
        assert!((alpha - 0.2).abs() < 1e-15 && (sigma + 0.1).abs() < 1e-15);
    }

    #[test]
    fn the_empty_path_is_the_perfect_track() {
        let t = Track::read("").unwrap();
        assert_eq!(t.knots(), 0);
        assert_eq!(t.height(Wheel::Right, 12.0), 0.0);
        assert_eq!(t.interval(12.0, 1), -1);
        assert_eq!(t.bounds(-1), (f64::NEG_INFINITY, f64::INFINITY));
    }

    #[test]
    fn a_missing_file_or_a_folder_is_named_with_the_reason() {
        let e = Track::read("/nonexistent dir/track.csv").unwrap_err();
        assert_eq!(
            e.to_string(),
            "track file '/nonexistent dir/track.csv', no line: cannot be read (No such file \
             or directory)"
        );
        let (path, _) = file("x.csv", b"");
        let dir = path.parent().unwrap().to_str().unwrap();
        let e = Track::read(dir).unwrap_err();
        assert_eq!(
            (e.line, e.reason.as_str()),
            (0, "cannot be read (Is a directory)")
        );
    }

    #[test]
    fn bad_contents_are_named_with_line_and_reason() {
        let cases: [(&str, &str, usize, &str); 9] = [
            (
                "empty.csv",
                "",
                1,
                "the file is empty (expected the header s,z2,z3)",
            ),
            (
                "blank.csv",
                "\n  \n",
                1,
                "the file is empty (expected the header s,z2,z3)",
            ),
            (
                "header.csv",
                "s,z1,z3\n0,0,0\n",
                1,
                "the header must be s,z2,z3, found 's,z1,z3'",
            ),
            (
                "norows.csv",
                "s,z2,z3\n\n",
                3,
                "no data rows after the header",
            ),
            (
                "fields.csv",
                "s,z2,z3\n0,0\n",
                2,
                "expected 3 fields (s,z2,z3), found 2",
            ),
            (
                "number.csv",
                "s,z2,z3\n0,0,0\n1,x1,0\n",
                3,
                "z2 = 'x1' is not a number",
            ),
            (
                "finite.csv",
                "s,z2,z3\n0,0,inf\n",
                2,
                "z3 = 'inf' is not finite",
            ),
            (
                "unsorted.csv",
                "s,z2,z3\n0,0,0\n\n2,0,0\n1.5,0,0\n",
                5,
                "s = 1.5 does not increase (s = 2 on line 4): s must increase",
            ),
            (
                "repeated.csv",
                "s,z2,z3\n1,0,0\n1,0,0\n",
                3,
                "s = 1 does not increase (s = 1 on line 2): s must increase",
            ),
        ];
        for (name, content, line, reason) in cases {
            let e = refused(name, content);
            assert_eq!((e.line, e.reason.as_str()), (line, reason), "{name}");
            assert!(e.to_string().contains(name), "{e}");
        }
        let (_, path) = file("latin1.csv", b"s,z2,z3\n0,0,0\xe9\n");
        let e = Track::read(&path).unwrap_err();
        assert_eq!((e.line, e.reason.as_str()), (0, "is not UTF-8 text"));
    }
}
