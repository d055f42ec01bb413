"""Reference model of the RailDrive drive (docs/model.md), written independently of the FMU.

Physics (docs/model.md sections 2-5):

    M12 = c12*q2 + b12*q2',  q2 = phi1 + delta - phi2   (twist of branch 2)
    M13 = c13*q3 + b13*q3',  q3 = phi1 - delta - phi3   (twist of branch 3)
    J1 w1' = M_motor - M12 - M13,       M_motor = a - b*w1 + tau_ext
    J_i w_i' = M1i - r_i F_i - R_i      (i = 2, 3)
    m v' = F2 + F3
    differential: (b12+b13) delta' = c13 q3 - c12 q2 + b13 (w1-w3) - b12 (w1-w2)
    rigid axle:   delta = 0

The twists q2, q3 are integrated instead of the absolute wheel angles: the branch moments
depend only on them, and they stay small while phi grows, so their accuracy does not degrade
with the distance travelled.  phi2 = phi1 + delta - q2, phi3 = phi1 - delta - q3.

Discrete state (class Mode):

    c[i]   contact of wheel i: 0 stick, +1 skid (v_i0 > 0), -1 spin (v_i0 < 0)
    s[i]   rotation of wheel i: sign of w_i, 0 = held at w_i = 0 by the (set-valued)
           rolling-resistance moment.  For a sticking wheel s[i] == veh (canonical).
    veh    vehicle: 0 = at rest (v = 0, sticking wheels held), else the direction of travel
           (+1/-1), which is the rotation sign of the sticking wheels.

Forces:  slipping wheel F_i = -c_i fk_i P_i, sticking wheel F_i from the constraint
v' = r_i w_i'.  Rolling resistance R_i = k P_i s_i for a turning wheel; for a held wheel it
is the reaction that keeps w_i' = 0 (at most k P_i).  At rest the sticking wheels share the
rolling-resistance reaction in proportion to their capacity: R_i = lambda k P_i with one
common lambda, |lambda| <= 1 (the rest condition of docs/model.md section 4 is |lambda| <= 1).
A lifted wheel (P_i = 0) has a zero friction limit and zero rolling resistance: it is a
slipping wheel with zero force, so lift-off and touch-down need no special mode.

Events (all terminal, located by scipy on the dense output, direction -1, every function
positive while the mode is valid):

    stick wheel     f0_i P_i - F_i,  f0_i P_i + F_i          ('limit')
    slip wheel      c_i v_i0                                  ('slipzero')
    slip wheel      s_i w_i  (turning; moving only: at rest w_i = -v_i0/r_i and 'slipzero'
                    covers it) ('rot'),  k P_i -/+ R_i (held, moving or at rest) ('hold')
    moving vehicle  veh * v                                   ('vel')
    vehicle at rest Dk - N, Dk + N  (N = drive, Dk = capacity of the rolling resistance)

Input breakpoints (kinks and steps of the piecewise-linear inputs) end a segment too.
After every stop the new mode is chosen by `_settle` (docs/model.md section 4): the fired
function names the variable that changes; the rest is made consistent by an iteration,
with an enumeration of all assignments of the variables that sit at zero as a fallback.
"""

from __future__ import annotations

import bisect
import itertools
import math
from dataclasses import dataclass, field, fields, replace

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import minimize_scalar

OUTPUT_NAMES = [
    "M12", "M13", "v20", "v30", "w1", "w2", "w3", "v", "x", "F2", "F3", "M_motor",
    "mode_2", "mode_3", "at_rest", "M12_peak", "M13_peak", "slips_2", "slips_3",
    "W_slip_2", "W_slip_3", "E_motor",
]
INPUT_NAMES = ["tau_ext", "f0_2", "f0_3", "P2", "P3"]

# continuous state layout
(PHI1, W1, Q2, W2, Q3, W3, DELTA, X, V,
 EMOT, EDAMP, EROLL, WS2, WS3) = range(14)
NSTATE = 14


# --------------------------------------------------------------------------------------
# parameters and inputs
# --------------------------------------------------------------------------------------

@dataclass
class Params:
    """Model parameters; defaults are the paper set (docs/model.md section 6)."""

    mechanism: int = 1          # 1 rigid axle, 2 differential
    J1: float = 850.0
    J2: float = 400.0
    J3: float = 400.0
    c12: float = 4e6
    c13: float = 4e6
    b12: float = 1e4
    b13: float = 1e4
    a: float = 7200.0
    b: float = 25400.0
    r2: float = 0.4989
    r3: float = 0.5011
    k: float = 0.0012
    fk_ratio: float = 0.6
    m: float = 95000.0

    _FMU = {"a": "motor.a", "b": "motor.b"}

    def to_fmu(self) -> dict:
        """Parameter values by FMU variable name."""
        out = {}
        for f in fields(self):
            val = getattr(self, f.name)
            out[self._FMU.get(f.name, f.name)] = int(val) if f.name == "mechanism" else float(val)
        return out

    @classmethod
    def from_fmu(cls, values: dict) -> "Params":
        inv = {v: k for k, v in cls._FMU.items()}
        return cls(**{inv.get(k, k): v for k, v in values.items()})

    def check(self):
        if self.mechanism not in (1, 2):
            raise ValueError("mechanism must be 1 (rigid_axle) or 2 (differential)")
        for name in ("J1", "J2", "J3", "m", "r2", "r3"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be > 0")
        for name in ("c12", "c13", "b12", "b13", "k", "b"):
            if getattr(self, name) < 0:
                raise ValueError(f"{name} must be >= 0")
        if not 0 < self.fk_ratio <= 1:
            raise ValueError("fk_ratio must be in (0, 1]")
        if self.mechanism == 2 and self.b12 + self.b13 == 0 and self.c12 + self.c13 == 0:
            raise ValueError("differential needs c12 + c13 > 0 or b12 + b13 > 0")


class PiecewiseLinear:
    """A signal given by (time, value) points, linear in between, held outside.

    Two consecutive points with the same time make a step (the fmpy convention).
    """

    def __init__(self, points):
        pts = [(float(t), float(v)) for t, v in points]
        if not pts:
            raise ValueError("empty signal")
        for (t0, _), (t1, _) in zip(pts, pts[1:]):
            if t1 < t0:
                raise ValueError("times must be non-decreasing")
        for j in range(len(pts) - 2):
            if pts[j][0] == pts[j + 2][0]:
                raise ValueError("at most two points per time")
        self.t = [p[0] for p in pts]
        self.v = [p[1] for p in pts]

    @classmethod
    def constant(cls, value):
        return cls([(0.0, value)])

    @property
    def points(self):
        return list(zip(self.t, self.v))

    def breakpoints(self):
        return set(self.t) if len(self.t) > 1 else set()

    def right(self, t):
        """Value just after t."""
        ts, vs = self.t, self.v
        if t < ts[0]:
            return vs[0]
        if t >= ts[-1]:
            return vs[-1]
        j = bisect.bisect_right(ts, t) - 1
        if ts[j] == t:
            return vs[j]
        return vs[j] + (vs[j + 1] - vs[j]) * (t - ts[j]) / (ts[j + 1] - ts[j])

    def left(self, t):
        """Value just before t."""
        ts, vs = self.t, self.v
        if t <= ts[0]:
            return vs[0]
        if t > ts[-1]:
            return vs[-1]
        j = bisect.bisect_left(ts, t)
        if ts[j] == t:
            return vs[j]
        return vs[j - 1] + (vs[j] - vs[j - 1]) * (t - ts[j - 1]) / (ts[j] - ts[j - 1])


def linear_segment(signals, ta, tb):
    """(value at ta+, slope) of every signal on (ta, tb), where all of them are linear."""
    out = []
    for s in signals:
        u0 = s.right(ta)
        u1 = s.left(tb)
        out.append((u0, (u1 - u0) / (tb - ta) if tb > ta else 0.0))
    return out


@dataclass
class Inputs:
    tau_ext: PiecewiseLinear = field(default_factory=lambda: PiecewiseLinear.constant(0.0))
    f0_2: PiecewiseLinear = field(default_factory=lambda: PiecewiseLinear.constant(0.25))
    f0_3: PiecewiseLinear = field(default_factory=lambda: PiecewiseLinear.constant(0.25))
    P2: PiecewiseLinear = field(default_factory=lambda: PiecewiseLinear.constant(412000.0))
    P3: PiecewiseLinear = field(default_factory=lambda: PiecewiseLinear.constant(412000.0))

    def signals(self):
        return [getattr(self, n) for n in INPUT_NAMES]

    def breakpoints(self):
        out = set()
        for s in self.signals():
            out |= s.breakpoints()
        return out

    def segment(self, ta, tb):
        """(value at ta+, slope) of every input on (ta, tb), where all inputs are linear."""
        return linear_segment(self.signals(), ta, tb)

    def check(self):
        for name in INPUT_NAMES:
            vals = getattr(self, name).v
            if any(not math.isfinite(x) for x in vals):
                raise ValueError(f"{name}: non-finite value")
            if name != "tau_ext" and any(x < 0 for x in vals):
                raise ValueError(f"{name}: negative value")


# --------------------------------------------------------------------------------------
# modes and the dynamics of one mode
# --------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Mode:
    c: tuple = (0, 0)
    s: tuple = (0, 0)
    veh: int = 0

    def canonical(self):
        s = tuple(self.veh if self.c[i] == 0 else self.s[i] for i in (0, 1))
        return replace(self, s=s)

    @property
    def rest(self):
        return self.veh == 0


def _sgn(x):
    return 1 if x > 0 else (-1 if x < 0 else 0)


def branch_moments(p: Params, q2, q3, w1, w2, w3):
    """Differential rate and branch moments of one drive (docs/model.md section 3).

        delta' = (c13 q3 - c12 q2 + b13 (w1-w3) - b12 (w1-w2)) / (b12+b13)   (differential)
        delta' = (c13 (w1-w3) - c12 (w1-w2)) / (c12+c13)          (differential, undamped)
        delta' = 0                                               (rigid axle)
        M12 = c12 q2 + b12 q2',  q2' = w1 + delta' - w2
        M13 = c13 q3 + b13 q3',  q3' = w1 - delta' - w3

    Returns (delta', q2', q3', M12, M13); floats or numpy arrays alike.  The vehicle reference
    (vehicle.py) uses it for each of its two drive groups.
    """
    if p.mechanism == 2:
        bs = p.b12 + p.b13
        if bs > 0:
            dd = (p.c13 * q3 - p.c12 * q2 + p.b13 * (w1 - w3) - p.b12 * (w1 - w2)) / bs
        else:  # massless, undamped: delta follows the elastic balance algebraically
            dd = (p.c13 * (w1 - w3) - p.c12 * (w1 - w2)) / (p.c12 + p.c13)
    else:
        dd = 0.0 * w1
    q2d = w1 + dd - w2
    q3d = w1 - dd - w3
    return dd, q2d, q3d, p.c12 * q2 + p.b12 * q2d, p.c13 * q3 + p.b13 * q3d


def _dynamics(p: Params, mode: Mode, u, q2, q3, w1, w2, w3, v):
    """Accelerations, forces and switching quantities of one mode.

    Works on floats or on numpy arrays (of equal shape) alike: the mode selects the
    formulas, the arithmetic is elementwise.
    """
    tau, f02, f03, P2, P3 = u
    r = (p.r2, p.r3)
    J = (p.J2, p.J3)
    P = (P2, P3)
    f0 = (f02, f03)

    dd, q2d, q3d, M12, M13 = branch_moments(p, q2, q3, w1, w2, w3)
    M = (M12, M13)
    Mm = p.a - p.b * w1 + tau
    w1d = (Mm - M12 - M13) / p.J1

    kP = (p.k * P2, p.k * P3)
    lim = (f02 * P2, f03 * P3)
    F = [None, None]
    R = [None, None]
    wd = [None, None]
    stick = [mode.c[i] == 0 for i in (0, 1)]
    for i in (0, 1):
        if not stick[i]:
            F[i] = -mode.c[i] * p.fk_ratio * f0[i] * P[i]

    N = 0.0
    Dk = 0.0
    if mode.veh == 0:
        # at rest: v' = 0, sticking wheels held, common fraction lambda of k*P_i
        for i in (0, 1):
            if stick[i]:
                N = N + M[i] / r[i]
                Dk = Dk + kP[i] / r[i]
            else:
                N = N + F[i]
        if isinstance(Dk, np.ndarray):
            lam = np.divide(N, Dk, out=np.zeros(np.shape(Dk)), where=Dk != 0)
        else:
            lam = N / Dk if Dk != 0 else 0.0
        vd = 0.0 * w1
        for i in (0, 1):
            if stick[i]:
                R[i] = lam * kP[i]
                F[i] = (M[i] - R[i]) / r[i]
                wd[i] = 0.0 * w1
    else:
        num = 0.0
        den = p.m
        for i in (0, 1):
            if stick[i]:
                R[i] = kP[i] * mode.veh
                num = num + (M[i] - R[i]) / r[i]
                den = den + J[i] / (r[i] * r[i])
            else:
                num = num + F[i]
        vd = num / den
        # N, Dk of the vehicle as if it were held (used only for logging)
        for i in (0, 1):
            if stick[i]:
                wd[i] = vd / r[i]
                F[i] = (M[i] - R[i] - J[i] * wd[i]) / r[i]
    for i in (0, 1):
        if not stick[i]:
            if mode.s[i] == 0:      # held at w_i = 0 by rolling resistance
                wd[i] = 0.0 * w1
                R[i] = M[i] - r[i] * F[i]
            else:
                R[i] = kP[i] * mode.s[i]
                wd[i] = (M[i] - r[i] * F[i] - R[i]) / J[i]

    v20 = v - p.r2 * w2
    v30 = v - p.r3 * w3
    return {
        "dd": dd, "q2d": q2d, "q3d": q3d, "M12": M12, "M13": M13, "Mm": Mm, "w1d": w1d,
        "w2d": wd[0], "w3d": wd[1], "vd": vd, "F2": F[0], "F3": F[1], "R2": R[0], "R3": R[1],
        "N": N, "Dk": Dk, "lim2": lim[0], "lim3": lim[1], "kP2": kP[0], "kP3": kP[1],
        "v20": v20 if mode.c[0] != 0 else 0.0 * v, "v30": v30 if mode.c[1] != 0 else 0.0 * v,
        "v20s": v20, "v30s": v30,
    }


def _eval_state(p, mode, u, y):
    return _dynamics(p, mode, u, y[Q2], y[Q3], y[W1], y[W2], y[W3], y[V])


def _descriptors(mode: Mode):
    """Switching functions of a mode: ('limit', i, +-1), ('slipzero', i), ('rot', i),
    ('hold', i, +-1), ('vel',), ('rest', +-1)."""
    out = []
    for i in (0, 1):
        if mode.c[i] == 0:
            out.append(("limit", i, 1))
            out.append(("limit", i, -1))
        else:
            out.append(("slipzero", i))
            if mode.s[i] == 0:
                # held, moving or at rest: the rest does not hold a wheel whose moment
                # passes k P_i (a lifted wheel, P_i = 0, turns from the start)
                out.append(("hold", i, 1))
                out.append(("hold", i, -1))
            elif mode.veh != 0:     # at rest w_i = -v_i0/r_i: 'slipzero' covers 'rot'
                out.append(("rot", i))
    if mode.veh != 0:
        out.append(("vel",))
    else:
        out.append(("rest", 1))
        out.append(("rest", -1))
    return out


def _gvalue(desc, mode, d, y):
    kind = desc[0]
    if kind == "limit":
        i, sg = desc[1], desc[2]
        return d["lim2" if i == 0 else "lim3"] - sg * d["F2" if i == 0 else "F3"]
    if kind == "slipzero":
        i = desc[1]
        return mode.c[i] * d["v20s" if i == 0 else "v30s"]
    if kind == "rot":
        i = desc[1]
        return mode.s[i] * y[W2 if i == 0 else W3]
    if kind == "hold":
        i, sg = desc[1], desc[2]
        return d["kP2" if i == 0 else "kP3"] - sg * d["R2" if i == 0 else "R3"]
    if kind == "vel":
        return mode.veh * y[V]
    if kind == "rest":
        return d["Dk"] - desc[1] * d["N"]
    raise AssertionError(kind)


# --------------------------------------------------------------------------------------
# mode choice after an event (docs/model.md section 4)
# --------------------------------------------------------------------------------------

@dataclass
class _Zero:
    """Which switching quantities sit exactly at zero at the restart point."""
    c: list        # v_i0 == 0
    s: list        # w_i == 0
    veh: bool      # v == 0


def _violations(p, mode, d, zero, fiat):
    """Reasons why `mode` is not consistent at this instant, each with a proposed fix."""
    out = []
    r = (p.r2, p.r3)
    wd = (d["w2d"], d["w3d"])
    F = (d["F2"], d["F3"])
    R = (d["R2"], d["R3"])
    lim = (d["lim2"], d["lim3"])
    kP = (d["kP2"], d["kP3"])
    any_stick = mode.c[0] == 0 or mode.c[1] == 0
    for i in (0, 1):
        if mode.c[i] == 0:
            if abs(F[i]) > lim[i] * (1 + 1e-12) + 1e-9:
                out.append((("c", i), -_sgn(F[i])))
        else:
            if zero.c[i] and fiat != ("c", i):
                a0 = d["vd"] - r[i] * wd[i]
                if mode.c[i] * a0 <= 0:
                    out.append((("c", i), 0))
            if mode.s[i] == 0:
                if abs(R[i]) > kP[i] * (1 + 1e-12) + 1e-12:
                    out.append((("s", i), _sgn(R[i])))
            elif zero.s[i] and fiat != ("s", i):
                if mode.s[i] * wd[i] <= 0:
                    out.append((("s", i), 0))
    out += vehicle_violations(mode, zero, fiat, any_stick, d["N"], d["vd"],
                              d["Dk"] * (1 + 1e-12) + 1e-12)
    return out


def vehicle_violations(mode, zero, fiat, any_stick, N, vd, margin):
    """The rest variable's violated conditions (one drive or the whole vehicle alike): at rest,
    a drive force N beyond the rolling capacity (its `margin`) moves the vehicle off, or any
    N does once no wheel sticks; moving at v = 0, a vehicle must keep its direction."""
    out = []
    if mode.veh == 0:
        if not any_stick:
            out.append((("veh",), _sgn(N) or 1))
        elif abs(N) > margin:
            out.append((("veh",), _sgn(N)))
    elif zero.veh and fiat != ("veh",):
        if any_stick:
            if mode.veh * vd <= 0:          # a vehicle leaving v = 0 must move that way
                out.append((("veh",), 0))
        elif mode.veh * vd < 0:             # no wheel sticks: veh only tracks sign(v)
            out.append((("veh",), -mode.veh))
    return out


def _apply(mode, var, val):
    if var[0] == "c":
        c = list(mode.c)
        s = list(mode.s)
        c[var[1]] = val
        s[var[1]] = mode.veh           # stick: canonical; new slip: sign(w) = sign(v)
        return Mode(tuple(c), tuple(s), mode.veh).canonical()
    if var[0] == "s":
        s = list(mode.s)
        s[var[1]] = val
        return Mode(mode.c, tuple(s), mode.veh).canonical()
    return Mode(mode.c, mode.s, val).canonical()


def _fired_var(fired):
    if fired is None:
        return None
    kind = fired[0]
    if kind in ("limit", "slipzero"):
        return ("c", fired[1])
    if kind in ("rot", "hold"):
        return ("s", fired[1])
    return ("veh",)


def _settle(p, old: Mode, fired, u, y, stats):
    """Choose the mode after a stop at (t, y). Returns the new mode."""
    fz = fired[0] if fired else None
    fi = fired[1] if fired and len(fired) > 1 else None
    veh_zero = old.veh == 0 or fz in ("vel", "rest")
    czero = [old.c[i] == 0 or (fz == "slipzero" and fi == i) for i in (0, 1)]
    szero = [(old.c[i] != 0 and old.s[i] == 0) or (fz in ("rot", "hold") and fi == i)
             or (old.c[i] == 0 and veh_zero) or (czero[i] and veh_zero) for i in (0, 1)]
    zero = _Zero(czero, szero, veh_zero)

    # the fired function names the variable that changes
    fiat = None
    cand = old
    if fz == "limit":
        cand = _apply(old, ("c", fi), -fired[2])
        fiat = ("c", fi)
    elif fz == "slipzero":
        cand = _apply(old, ("c", fi), 0)
    elif fz == "rot":
        cand = _apply(old, ("s", fi), -old.s[fi])
    elif fz == "hold":
        cand = _apply(old, ("s", fi), fired[2])
        fiat = ("s", fi)
    elif fz == "vel":
        if old.c[0] == 0 or old.c[1] == 0:
            cand = _apply(old, ("veh",), 0)
        else:
            cand = _apply(old, ("veh",), -old.veh)
    elif fz == "rest":
        cand = _apply(old, ("veh",), fired[1])
        fiat = ("veh",)

    def check(mode, fiat_):
        d = _eval_state(p, mode, u, y)
        return _violations(p, mode, d, zero, fiat_)

    # iteration: fix one violation at a time
    seen = {cand}
    mode = cand
    for _ in range(12):
        viol = check(mode, fiat)
        if not viol:
            stats["iterated"] += 1
            return mode
        var, val = viol[0]
        mode = _apply(mode, var, val)
        if mode in seen:
            break
        seen.add(mode)

    # fallback: enumerate the assignments of every variable sitting at zero
    stats["enumerated"] += 1
    fvar = _fired_var(fired)
    c_opts = [[old.c[i]] + [x for x in (0, 1, -1) if x != old.c[i]] if czero[i] else [old.c[i]]
              for i in (0, 1)]
    veh_opts = [old.veh] + [x for x in (0, 1, -1) if x != old.veh] if veh_zero else [old.veh]
    best = None
    for c2, c3, veh in itertools.product(c_opts[0], c_opts[1], veh_opts):
        s_opts = []
        for i, ci in enumerate((c2, c3)):
            if ci == 0:
                s_opts.append([veh])
            elif szero[i]:
                s_opts.append([old.s[i]] + [x for x in (0, 1, -1) if x != old.s[i]])
            else:
                s_opts.append([old.s[i] if old.c[i] != 0 else old.veh])
        for s2, s3 in itertools.product(*s_opts):
            mode = Mode((c2, c3), (s2, s3), veh)
            cost = 0.0
            for var, a, b in ((("c", 0), c2, old.c[0]), (("c", 1), c3, old.c[1]),
                              (("veh",), veh, old.veh)):
                if var == fvar:
                    cost += 100.0 if a == b else 0.0
                elif a != b:
                    cost += 1.0
            for i, (si, ci) in enumerate(((s2, c2), (s3, c3))):
                if ("s", i) == fvar:
                    cost += 100.0 if si == old.s[i] else 0.0
                elif si != old.s[i] and ci == old.c[i]:
                    cost += 0.5
            nviol = len(check(mode, fiat if cost < 100 else None))
            key = (nviol, cost)
            if best is None or key < best[0]:
                best = (key, mode)
    if best[0][0] > 0:
        stats["inconsistent"] += 1
    return best[1]


# --------------------------------------------------------------------------------------
# simulation
# --------------------------------------------------------------------------------------

@dataclass
class Segment:
    ta: float
    tb: float
    mode: Mode
    sol: object            # scipy OdeSolution on [ta, tb]
    ts: np.ndarray         # solver step points
    useg: list             # (u0, slope) per input
    slips: tuple           # (slips_2, slips_3) during the segment


@dataclass
class Result:
    params: Params
    inputs: Inputs
    t: np.ndarray
    out: dict              # output name -> array on the grid
    extra: dict            # energies and locals on the grid
    events: list           # (time, wheel, kind, old, new)
    segments: list
    stats: dict

    def summary(self):
        ev_slip = [e for e in self.events if e[2] == "contact" and e[3] == 0 and e[4] != 0]
        first = ev_slip[0] if ev_slip else None
        res = self.extra["energy_residual"]
        scale = max(np.max(np.abs(self.out["E_motor"])), 1e-300)
        kinds = {}
        for e in self.events:
            kinds[e[2]] = kinds.get(e[2], 0) + 1
        rest_times = [e[0] for e in self.events if e[2] == "rest" and e[4] == 1]
        return {
            "first_slip_time": first[0] if first else None,
            "first_slip_wheel": first[1] if first else None,
            "first_slip_direction": first[4] if first else None,
            "slips_2": int(self.out["slips_2"][-1]),
            "slips_3": int(self.out["slips_3"][-1]),
            "M12_peak": float(self.out["M12_peak"][-1]),
            "M13_peak": float(self.out["M13_peak"][-1]),
            "final_v": float(self.out["v"][-1]),
            "final_x": float(self.out["x"][-1]),
            "final_at_rest": int(self.out["at_rest"][-1]),
            "last_rest_time": rest_times[-1] if rest_times else None,
            "E_motor": float(self.out["E_motor"][-1]),
            "W_slip_2": float(self.out["W_slip_2"][-1]),
            "W_slip_3": float(self.out["W_slip_3"][-1]),
            "energy_residual_rel": float(np.max(np.abs(res)) / scale),
            "events": kinds,
            "n_segments": len(self.segments),
            "settle": dict(self.stats),
        }


def _initial_state():
    return np.zeros(NSTATE)


def _project(p, y, mode, veh_zero, fired):
    y = y.copy()
    if mode.veh == 0 or veh_zero:
        y[V] = 0.0
    for i, (wi, ri) in enumerate(((W2, p.r2), (W3, p.r3))):
        if mode.c[i] == 0:
            y[wi] = y[V] / ri
        elif mode.s[i] == 0:
            y[wi] = 0.0
        elif fired is not None and fired[0] == "rot" and fired[1] == i:
            y[wi] = 0.0
        elif fired is not None and fired[0] == "slipzero" and fired[1] == i:
            y[wi] = y[V] / ri     # v_i0 = 0 exactly where the reversed slip starts
    return y


def integrate_segment(rhs, ta, tb, y0, events, rtol, atol, max_step):
    """Integrate one mode segment from ta to tb or to its first terminal event (DOP853).

    The state at an event comes from the dense interpolant of the step that crossed it,
    which is less accurate than a step; that last partial step is integrated anew, so that
    the event state (and the dense output up to it) has step accuracy.  This keeps the energy
    balance at solver tolerance over many events.

    Returns (sol, t_stop, y_stop, dense): scipy's result, the end time and state, and the
    dense output over [ta, t_stop].
    """
    sol = solve_ivp(rhs, (ta, tb), y0, method="DOP853", rtol=rtol, atol=atol,
                    events=events, dense_output=True, max_step=max_step)
    if sol.status < 0:
        raise RuntimeError(f"integration failed at t={ta}: {sol.message}")
    t_stop = float(sol.t[-1])
    y_stop = sol.y[:, -1].copy()
    dense = sol.sol
    if sol.status == 1 and sol.t.size >= 2 and t_stop > sol.t[-2]:
        t_prev = float(sol.t[-2])
        again = solve_ivp(rhs, (t_prev, t_stop), sol.y[:, -2], method="DOP853",
                          rtol=rtol, atol=atol, max_step=max_step,
                          first_step=t_stop - t_prev, dense_output=True)
        if again.status == 0:
            y_stop = again.y[:, -1].copy()
            dense = JoinedDense(sol.sol, t_prev, again.sol)
    return sol, t_stop, y_stop, dense


def simulate(params: Params | None = None, inputs: Inputs | None = None, t_end: float = 60.0,
             dt_out: float = 1e-3, rtol: float = 1e-10, max_step: float = 5e-3) -> Result:
    """Simulate from rest (untwisted shafts) over [0, t_end], outputs on a dt_out grid."""
    p = params or Params()
    inp = inputs or Inputs()
    p.check()
    inp.check()
    atol = np.array([1e-10, 1e-12, 1e-14, 1e-12, 1e-14, 1e-12, 1e-14, 1e-10, 1e-12,
                     1e-7, 1e-7, 1e-7, 1e-7, 1e-7])
    bps = sorted(t for t in inp.breakpoints() if 0.0 < t < t_end) + [t_end]
    stats = {"iterated": 0, "enumerated": 0, "inconsistent": 0, "events": 0}
    events = []
    segments = []
    slips = [0, 0]

    t = 0.0
    y = _initial_state()
    u = [s.right(0.0) for s in inp.signals()]
    mode = Mode((0, 0), (0, 0), 0)
    mode = _settle(p, mode, None, u, y, stats)
    _log_changes(events, 0.0, Mode((0, 0), (0, 0), 0), mode, slips)
    y = _project(p, y, mode, True, None)

    same_time = 0
    while t < t_end:
        tb = next(b for b in bps if b > t)
        useg = inp.segment(t, tb)
        rhs, switch = _make_segment(p, mode, t, useg)
        evfuns = switch.event_functions()
        sol, t_stop, y_stop, dense = integrate_segment(rhs, t, tb, y, evfuns, rtol, atol,
                                                       max_step)
        u_stop = [u0 + sl * (t_stop - t) for u0, sl in useg]
        fired = None
        segments.append(Segment(t, t_stop, mode, dense, sol.t.copy(), useg, tuple(slips)))
        if sol.status == 1:
            for j, te in enumerate(sol.t_events):
                if len(te) and te[-1] == t_stop:
                    fired = switch.desc[j]
                    break
            stats["events"] += 1
            same_time = same_time + 1 if t_stop - t < 1e-12 else 0
            if same_time > 20:
                raise RuntimeError(f"event loop at t={t_stop}: {fired} in {mode}")
        else:
            t_stop = tb
            if tb >= t_end:
                break
            u_stop = [s.right(tb) for s in inp.signals()]
        veh_zero = mode.veh == 0 or (fired is not None and fired[0] in ("vel", "rest"))
        new = _settle(p, mode, fired, u_stop, y_stop, stats)
        _log_changes(events, t_stop, mode, new, slips)
        y = _project(p, y_stop, new, veh_zero, fired)
        mode = new
        t = t_stop

    return _sample(p, inp, t_end, dt_out, segments, events, stats)


def _log_changes(events, t, old, new, slips):
    rest_changed = (old.veh == 0) != (new.veh == 0)
    if rest_changed:
        events.append((t, 0, "rest", int(old.veh == 0), int(new.veh == 0)))
    for i in (0, 1):
        if old.c[i] != new.c[i]:
            events.append((t, i + 2, "contact", old.c[i], new.c[i]))
            if old.c[i] == 0:
                slips[i] += 1
        if old.s[i] != new.s[i] and not (old.c[i] == 0 and new.c[i] == 0 and rest_changed):
            events.append((t, i + 2, "rotation", old.s[i], new.s[i]))


class JoinedDense:
    """Dense output of a segment whose last partial step was integrated anew."""

    def __init__(self, first, t_split, last):
        self.first = first
        self.t_split = t_split
        self.last = last

    def __call__(self, t):
        if np.ndim(t) == 0:
            return self.last(t) if t > self.t_split else self.first(t)
        t = np.asarray(t, dtype=float)
        out = np.empty((np.size(self.first(self.t_split)), t.size))
        m = t > self.t_split
        if np.any(~m):
            out[:, ~m] = self.first(t[~m])
        if np.any(m):
            out[:, m] = self.last(t[m])
        return out


class SwitchingFunctions:
    """The switching functions of one segment as scipy event functions (terminal, falling
    through zero), sharing one evaluation per (t, y).

    desc names the functions; values(t, y_list) returns all of them.  An exact zero counts
    as "not yet crossed": scipy reports a crossing for g_old >= 0 and g_new <= 0, so a
    function that is identically zero (a wheel that sticks with a zero limit and a zero
    force, nothing moving) would stop the integrator at once, forever.  Real crossings make
    g strictly negative.  The vehicle reference (vehicle.py) uses it too.
    """

    def __init__(self, desc, values):
        self.desc = desc
        self._values = values
        self._key = None
        self._val = None

    def values(self, t, y):
        key = (t, y.tobytes())
        if key != self._key:
            self._val = [g if g != 0.0 else 1e-300 for g in self._values(t, y.tolist())]
            self._key = key
        return self._val

    def event_functions(self):
        funs = []
        for j in range(len(self.desc)):
            def f(t, y, j=j):
                return self.values(t, y)[j]
            f.terminal = True
            f.direction = -1
            funs.append(f)
        return funs


def _switch(p, mode, ta, useg):
    """The switching functions of `mode` on the segment starting at ta."""
    desc = _descriptors(mode)

    def values(t, yl):
        dt = t - ta
        u = [u0 + sl * dt for u0, sl in useg]
        d = _eval_state(p, mode, u, yl)
        return [_gvalue(ds, mode, d, yl) for ds in desc]

    return SwitchingFunctions(desc, values)


def _make_segment(p, mode, ta, useg):
    c = mode.c
    (t0, ts_), (a0, as_), (b0, bs_), (p20, p2s), (p30, p3s) = useg

    def rhs(t, y):
        phi1, w1, q2, w2, q3, w3, delta, x, v = y[:9].tolist()
        dt = t - ta
        u = (t0 + ts_ * dt, a0 + as_ * dt, b0 + bs_ * dt, p20 + p2s * dt, p30 + p3s * dt)
        d = _dynamics(p, mode, u, q2, q3, w1, w2, w3, v)
        q2d = d["q2d"]
        q3d = d["q3d"]
        F2 = d["F2"]
        F3 = d["F3"]
        return np.array([
            w1, d["w1d"], q2d, d["w2d"], q3d, d["w3d"], d["dd"], v, d["vd"],
            d["Mm"] * w1,
            p.b12 * q2d * q2d + p.b13 * q3d * q3d,
            d["R2"] * w2 + d["R3"] * w3,
            abs(F2 * (v - p.r2 * w2)) if c[0] != 0 else 0.0,
            abs(F3 * (v - p.r3 * w3)) if c[1] != 0 else 0.0,
        ])

    return rhs, _switch(p, mode, ta, useg)


# --------------------------------------------------------------------------------------
# sampling on the output grid, running peaks
# --------------------------------------------------------------------------------------

def _moments(p, y):
    """Branch moments from states (rows of y); the same for every mode."""
    _, _, _, M12, M13 = branch_moments(p, y[Q2], y[Q3], y[W1], y[W2], y[W3])
    return M12, M13


def running_maxima(segments, grid, signals):
    """Running maxima over the dense solution of the rows of signals(seg, times), reported
    at each grid time for the solution up to it (the peaks of docs/model.md section 5).

    Each segment (attributes ta, tb, ts: the solver's step points, sol: its dense output)
    is sampled at every step point, four points inside each step and the grid points in
    it; where a parabola through three neighbouring samples has its vertex above the
    running maximum, the local maximum is refined by a bounded scalar search (1e-12 s).
    Returns an array of shape (rows, grid size).  The vehicle reference uses it too.
    """
    times, values = [], []
    run = None
    for k, seg in enumerate(segments):
        ts = seg.ts
        lo = np.searchsorted(grid, seg.ta, side="left" if k == 0 else "right")
        hi = np.searchsorted(grid, seg.tb, side="right")
        inner = [ts]
        if ts.size > 1:
            h = np.diff(ts)
            for frac in (0.2, 0.4, 0.6, 0.8):
                inner.append(ts[:-1] + frac * h)
        tt = np.unique(np.concatenate(inner + [grid[lo:hi]]))
        tt = tt[(tt >= seg.ta) & (tt <= seg.tb)]
        vals = signals(seg, tt)
        if run is None:
            run = np.full(vals.shape[0], -np.inf)
        extra_t, extra_v = [], []
        if tt.size >= 3:
            t0, t1, t2 = tt[:-2], tt[1:-1], tt[2:]
            for row in range(vals.shape[0]):
                f = vals[row]
                # running maximum up to and including each sample
                upto = np.maximum.accumulate(np.concatenate(([run[row]], f)))[1:]
                f0, f1, f2 = f[:-2], f[1:-1], f[2:]
                d1 = (f1 - f0) / (t1 - t0)
                d2 = (f2 - f1) / (t2 - t1)
                curv = (d2 - d1) / (t2 - t0)
                with np.errstate(divide="ignore", invalid="ignore"):
                    tv = 0.5 * (t0 + t1) - d1 / (2 * curv)
                    fv = f1 + d1 * (tv - t1) + curv * (tv - t0) * (tv - t1)
                peak = (f1 >= f0) & (f1 >= f2) & (curv < 0)
                ref = upto[1:-1]
                for j in np.flatnonzero(peak & (fv > ref + 1e-13 * np.abs(ref))) + 1:
                    r = minimize_scalar(
                        lambda tq, row=row: -float(signals(seg, np.array([tq]))[row, 0]),
                        bounds=(tt[j - 1], tt[j + 1]), method="bounded",
                        options={"xatol": 1e-12})
                    extra_t.append(float(r.x))
                    extra_v.append(signals(seg, np.array([float(r.x)]))[:, 0])
        if extra_t:
            tt = np.concatenate((tt, extra_t))
            vals = np.concatenate((vals, np.array(extra_v).T), axis=1)
            order = np.argsort(tt, kind="stable")
            tt, vals = tt[order], vals[:, order]
        run = np.maximum(run, vals.max(axis=1))
        times.append(tt)
        values.append(vals)
    T = np.concatenate(times)
    A = np.maximum.accumulate(np.concatenate(values, axis=1), axis=1)
    return A[:, np.searchsorted(T, grid, side="right") - 1]


def _sample(p, inp, t_end, dt_out, segments, events, stats):
    per_s = round(1.0 / dt_out)
    if abs(per_s * dt_out - 1.0) < 1e-12:
        tg = np.arange(round(t_end * per_s) + 1) / per_s
    else:
        tg = np.arange(round(t_end / dt_out) + 1) * dt_out
    n = tg.size
    out = {name: np.zeros(n) for name in OUTPUT_NAMES}
    extra = {name: np.zeros(n) for name in
             ("phi1", "phi2", "phi3", "delta", "E_kin", "E_el", "E_damp", "E_roll",
              "energy_residual")}

    for k, seg in enumerate(segments):
        # grid points of this segment: (ta, tb], plus t = 0 for the first
        lo = np.searchsorted(tg, seg.ta, side="left" if k == 0 else "right")
        hi = np.searchsorted(tg, seg.tb, side="right")
        tseg = tg[lo:hi]
        if tseg.size == 0:
            continue
        Y = seg.sol(tseg)
        dt = tseg - seg.ta
        u = [u0 + sl * dt for u0, sl in seg.useg]
        d = _dynamics(p, seg.mode, u, Y[Q2], Y[Q3], Y[W1], Y[W2], Y[W3], Y[V])
        sl = slice(lo, hi)
        ones = np.ones(tseg.size)
        out["M12"][sl] = d["M12"]
        out["M13"][sl] = d["M13"]
        out["v20"][sl] = d["v20"] * ones
        out["v30"][sl] = d["v30"] * ones
        out["w1"][sl] = Y[W1]
        out["w2"][sl] = Y[W2]
        out["w3"][sl] = Y[W3]
        out["v"][sl] = Y[V]
        out["x"][sl] = Y[X]
        out["F2"][sl] = d["F2"] * ones
        out["F3"][sl] = d["F3"] * ones
        out["M_motor"][sl] = d["Mm"]
        out["mode_2"][sl] = seg.mode.c[0]
        out["mode_3"][sl] = seg.mode.c[1]
        out["at_rest"][sl] = 1 if seg.mode.veh == 0 else 0
        out["slips_2"][sl] = seg.slips[0]
        out["slips_3"][sl] = seg.slips[1]
        out["W_slip_2"][sl] = Y[WS2]
        out["W_slip_3"][sl] = Y[WS3]
        out["E_motor"][sl] = Y[EMOT]
        extra["phi1"][sl] = Y[PHI1]
        extra["delta"][sl] = Y[DELTA]
        extra["phi2"][sl] = Y[PHI1] + Y[DELTA] - Y[Q2]
        extra["phi3"][sl] = Y[PHI1] - Y[DELTA] - Y[Q3]
        ekin = 0.5 * (p.J1 * Y[W1] ** 2 + p.J2 * Y[W2] ** 2 + p.J3 * Y[W3] ** 2 + p.m * Y[V] ** 2)
        eel = 0.5 * (p.c12 * Y[Q2] ** 2 + p.c13 * Y[Q3] ** 2)
        extra["E_kin"][sl] = ekin
        extra["E_el"][sl] = eel
        extra["E_damp"][sl] = Y[EDAMP]
        extra["E_roll"][sl] = Y[EROLL]
        extra["energy_residual"][sl] = Y[EMOT] - (ekin + eel + Y[EDAMP] + Y[EROLL]
                                                   + Y[WS2] + Y[WS3])

    out["M12_peak"], out["M13_peak"] = running_maxima(
        segments, tg, lambda seg, tt: np.abs(np.array(_moments(p, seg.sol(tt)))))
    return Result(p, inp, tg, out, extra, events, segments, stats)
