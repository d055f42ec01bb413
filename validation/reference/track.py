"""Track profile of the vehicle reference: rail heights per rail from a CSV file.

docs/vehicle.md section 2.  The file has the header `s,z2,z3` and one row per knot: the track
position s [m] (strictly increasing), the left (z2) and right (z3) rail height [m].  Between
knots the heights are linear in s, beyond the ends they are constant:

    z_rail(s) = z_k + (z_{k+1} - z_k) (s - s_k) / (s_{k+1} - s_k)     on [s_k, s_{k+1}]

A wheel therefore meets a height that is linear in its position on the open interval between
two knots, and the simulation restarts the integrator where a wheel axle crosses a knot (the
slope, and so the damping force dv*d', jumps there).  Intervals are numbered k = -1 (before
the first knot) to n - 1 (after the last one).
"""

from __future__ import annotations

import bisect
import math

HEADER = ("s", "z2", "z3")


class TrackFileError(ValueError):
    """A track file that cannot be used, with the file, the line (0: none) and the reason."""

    def __init__(self, path: str, line: int, reason: str):
        self.path = path
        self.line = line
        self.reason = reason
        where = f"line {line}" if line else "no line"
        super().__init__(f"track file {path!r}, {where}: {reason}")


class Track:
    """Rail heights z2(s) (left rail), z3(s) (right rail); a perfect track has no knots."""

    def __init__(self, s=(), z2=(), z3=()):
        self.s = [float(x) for x in s]
        self.z = ([float(x) for x in z2], [float(x) for x in z3])

    @classmethod
    def read(cls, path: str) -> "Track":
        """Read a track file; an empty path is the perfect track.  Raises TrackFileError."""
        if path == "":
            return cls()
        try:
            with open(path, encoding="utf-8-sig", newline="") as f:
                lines = f.read().splitlines()
        except OSError as e:
            raise TrackFileError(path, 0, f"cannot be read ({e.strerror or e})") from None
        except UnicodeDecodeError:
            raise TrackFileError(path, 0, "is not UTF-8 text") from None
        if not any(line.strip() for line in lines):
            raise TrackFileError(path, 1, "the file is empty (expected the header s,z2,z3)")
        header = tuple(f.strip() for f in lines[0].split(","))
        if header != HEADER:
            raise TrackFileError(path, 1, f"the header must be s,z2,z3, found {lines[0]!r}")
        s, z2, z3 = [], [], []
        last_line = 0
        for n, line in enumerate(lines[1:], start=2):
            if not line.strip():
                continue
            fields = [f.strip() for f in line.split(",")]
            if len(fields) != 3:
                raise TrackFileError(path, n, f"expected 3 fields (s,z2,z3), found {len(fields)}")
            row = []
            for name, text in zip(HEADER, fields):
                try:
                    value = float(text)
                except ValueError:
                    raise TrackFileError(path, n, f"{name} = {text!r} is not a number") from None
                if not math.isfinite(value):
                    raise TrackFileError(path, n, f"{name} = {text!r} is not finite")
                row.append(value)
            if s and not row[0] > s[-1]:
                raise TrackFileError(path, n, f"s = {row[0]!r} does not increase (s = {s[-1]!r} "
                                              f"on line {last_line}): s must increase")
            s.append(row[0])
            z2.append(row[1])
            z3.append(row[2])
            last_line = n
        if not s:
            raise TrackFileError(path, len(lines) + 1, "no data rows after the header")
        return cls(s, z2, z3)

    @property
    def knots(self) -> int:
        return len(self.s)

    def interval(self, pos: float, direction: int) -> int:
        """Index k of the interval [s_k, s_{k+1}] holding pos; at a knot the one ahead in the
        direction of travel (forward for direction >= 0)."""
        if direction >= 0:
            return bisect.bisect_right(self.s, pos) - 1
        return bisect.bisect_left(self.s, pos) - 1

    def bounds(self, k: int):
        """(lower, upper) knot of interval k, infinite beyond the ends."""
        lo = self.s[k] if k >= 0 else -math.inf
        hi = self.s[k + 1] if k + 1 < len(self.s) else math.inf
        return lo, hi

    def line(self, k: int, rail: int):
        """(alpha, sigma) with z_rail(s) = alpha + sigma*s on interval k (rail 0 left, 1 right)."""
        z = self.z[rail]
        if not z:
            return 0.0, 0.0
        if k < 0:
            return z[0], 0.0
        if k + 1 >= len(z):
            return z[-1], 0.0
        sigma = (z[k + 1] - z[k]) / (self.s[k + 1] - self.s[k])
        return z[k] - sigma * self.s[k], sigma

    def height(self, rail: int, pos: float) -> float:
        """Rail height at track position pos."""
        alpha, sigma = self.line(self.interval(pos, 1), rail)
        return alpha + sigma * pos
