"""Reference model of RailVehicle (docs/vehicle.md), written independently of the FMU.

A rigid frame (heave z, pitch slope sx, roll slope sy) on four wheels A2, A3, B2, B3 with
unilateral spring-damper contacts, a rail-height profile per rail, and two drive groups A
(front) and B (rear), each RailDrive's drive (docs/model.md sections 3-4), on one vehicle
speed v.  Per wheel j (docs/vehicle.md section 2):

    d_j = zeta_j - u_j,  zeta_j = zr_j(t) + z_rail(x + x_j),  u_j = z + x_j sx + y_j sy - e_j
    P_j = kv d_j + dv d_j'   while the wheel is in contact, else 0
    lift-off when P_j falls through -LIFT_MARGIN, touch-down when
    min(kv d_j, kv d_j + dv d_j') rises through TOUCH_LEVEL (the force hysteresis)

Drives and longitudinal motion (docs/vehicle.md section 4):

    J1 w1' = M_motor - M12 - M13                (per group, M_motor = a - b w1 + tau_ext)
    J_j w_j' = M1j - r_j F_j - R_j              (per wheel; J2 for the left, J3 the right)
    M v' = F_A2 + F_A3 + F_B2 + F_B3,   x' = v

with RailDrive's contact modes per wheel (stick, skid, spin; rolling resistance R_j = k P_j
against the wheel's rotation, set-valued at w_j = 0) and the vehicle at rest as in
docs/model.md section 4, generalised to four wheels: at rest the sticking wheels share the
rolling-resistance reaction in proportion to their loads, R_j = lambda k P_j with
lambda = N / Dk, N = sum_stick M1j/r_j + sum_slip F_j, Dk = sum_stick k P_j / r_j.

The frame (frame.py, docs/vehicle.md section 3):

    (M G G^T + diag(0, Iy, Ix)) q'' = -M g G + sum_j P_j X_j + (0, h F_total, 0)

Discrete state (class Mode): per wheel `on` (in contact), `c` (0 stick, +1 skid, -1 spin),
`s` (rotation sign, 0 held at w = 0); `veh` (0 at rest, else the direction of travel).  A
lifted wheel has no friction state (c = s = 0): it turns freely, J_j w_j' = M1j.

Events (terminal, located by scipy on the dense output, every function positive while the
mode is valid, crossing downwards):

    wheel in contact   P_j + LIFT_MARGIN                              ('lift')
    wheel lifted       TOUCH_LEVEL - min(kv d_j, P_j)                 ('touch')
    wheel sticks       f0_j P_j (1 + REL) + ABS -/+ F_j               ('limit')
    wheel slips        c_j v0_j ('slipzero'); turning, moving: s_j w_j ('rot'; at rest
                       w_j = -v0_j / r_j, so 'slipzero' covers it); held, moving or at rest:
                       k P_j (1 + REL) + ABS -/+ R_j ('hold')
    moving vehicle     veh v;  at rest: Dk (1 + REL) + ABS -/+ N
    axle at a knot     s_hi - s_axle (forward), s_axle - s_lo (backward) ('knot')

scipy tests signs at step ends only: the step is bounded (max_step) and every step is
sampled at four inner points afterwards, so that a function that crosses and re-crosses
between two step ends stops the segment too (_crossing_inside_steps).

After every stop the contacts are settled first (a fired lift-off or touch-down, and any
load that jumped past a threshold at a knot or input kink), then the friction modes: the
fired function names the variable that changes; the rest is made consistent by repeatedly
fixing the first inconsistency (this finds chains of slips across both drive groups), with
an enumeration of the assignments of every variable sitting at zero as the fallback.  The
consistency tests use the same margins as the switching functions, so a mode that passes
them restarts with every function non-negative.
"""

from __future__ import annotations

import functools
import itertools
import math
from dataclasses import dataclass, fields, replace

import numpy as np
from scipy.optimize import brentq

from .frame import GRAVITY, WHEELS, Frame
from .model import (Params as DriveParams, PiecewiseLinear, SwitchingFunctions, _sgn,
                    branch_moments, integrate_segment, linear_segment, running_maxima,
                    vehicle_violations)
from .track import Track

GROUPS = ("A", "B")

# force hysteresis of the unilateral contact (docs/vehicle.md): a wheel lifts off when its
# load falls through -LIFT_MARGIN and touches down when min(kv d, kv d + dv d') rises through
# TOUCH_LEVEL; together well under the 1 N the contract allows
LIFT_MARGIN = 1e-6        # N
TOUCH_LEVEL = 0.5         # N
# margins of the friction limits, the same in the switching functions and the consistency
# tests (a relative and an absolute part, far below any force of the model)
REL = 1e-12
ABS = 1e-9                # N (N m for the rolling-resistance limits)
# the decision fixes at most MAX_FIXES inconsistencies one by one before it enumerates
MAX_FIXES = 40
# knots: an axle within KNOT_TOL of a knot at a stop has reached it
KNOT_TOL = 1e-9           # m

# continuous state: per group (offset 7 g) phi1, w1, q2, w2, q3, w3, delta; then the vehicle,
# the frame and the energy integrals
PHI1, W1, Q2, W2, Q3, W3, DELTA = range(7)
X, V, Z, SX, SY, ZD, SXD, SYD = range(14, 22)
EMOT, EDAMP, EROLL, WS0, ETDAMP, WRAIL, WTRANS = 22, 23, 24, 25, 29, 30, 31
NSTATE = 32


def _w_index(j):
    """State index of wheel j's speed (left wheels are wheel 2 of their group)."""
    return 7 * (j // 2) + (W2 if j % 2 == 0 else W3)


# --------------------------------------------------------------------------------------
# parameters and inputs
# --------------------------------------------------------------------------------------

@dataclass
class VehicleParams:
    """Parameters by docs/vehicle.md; the defaults are the contract's (paper drive set)."""

    mechanism: int = 1
    J1: float = 850.0
    J2: float = 400.0
    J3: float = 400.0
    c12: float = 4e6
    c13: float = 4e6
    b12: float = 1e4
    b13: float = 1e4
    motor_a: float = 7200.0
    motor_b: float = 25400.0
    r_A2: float = 0.4989
    r_A3: float = 0.5011
    r_B2: float = 0.4989
    r_B3: float = 0.5011
    k: float = 0.0012
    fk_ratio: float = 0.6
    M: float = 168000.0
    Iy: float = 560000.0
    Ix: float = 182000.0
    a: float = 2.0
    b: float = 0.75
    cx: float = 0.0
    cy: float = 0.0
    h: float = 1.5
    kv: float = 1e8
    dv: float = 5e5
    e_A2: float = 0.0
    e_A3: float = 0.0
    e_B2: float = 0.0
    e_B3: float = 0.0
    track: str = ""

    _FMU = {"motor_a": "motor.a", "motor_b": "motor.b"}

    def to_fmu(self) -> dict:
        """Parameter values by FMU variable name."""
        out = {}
        for f in fields(self):
            val = getattr(self, f.name)
            name = self._FMU.get(f.name, f.name)
            out[name] = val if f.name == "track" else (
                int(val) if f.name == "mechanism" else float(val))
        return out

    @property
    def radii(self):
        return (self.r_A2, self.r_A3, self.r_B2, self.r_B3)

    @property
    def errors(self):
        return (self.e_A2, self.e_A3, self.e_B2, self.e_B3)

    def drive(self, group: int) -> DriveParams:
        """Drive group A (0) or B (1) as RailDrive's parameters, with m = M/2."""
        r2, r3 = self.radii[2 * group: 2 * group + 2]
        return DriveParams(self.mechanism, self.J1, self.J2, self.J3, self.c12, self.c13,
                           self.b12, self.b13, self.motor_a, self.motor_b, r2, r3, self.k,
                           self.fk_ratio, self.M / 2)

    def check(self):
        """Raise ValueError naming the parameter and the rule it breaks."""
        for f in fields(self):
            val = getattr(self, f.name)
            if f.name != "track" and not math.isfinite(val):
                raise ValueError(f"{self._FMU.get(f.name, f.name)} = {val!r} is not finite")
        for name in ("kv", "M", "Iy", "Ix", "a", "b"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} = {getattr(self, name)!r} must be > 0")
        for name in ("dv", "h"):
            if getattr(self, name) < 0:
                raise ValueError(f"{name} = {getattr(self, name)!r} must be >= 0")
        if not abs(self.cx) < self.a:
            raise ValueError(f"cx = {self.cx!r} must satisfy |cx| < a = {self.a!r}")
        if not abs(self.cy) < self.b:
            raise ValueError(f"cy = {self.cy!r} must satisfy |cy| < b = {self.b!r}")
        for name in ("r_A2", "r_A3", "r_B2", "r_B3"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} = {getattr(self, name)!r} must be > 0")
        if self.motor_b < 0:
            raise ValueError(f"motor.b = {self.motor_b!r} must be >= 0")
        for g in (0, 1):        # the drive's own rules (J1..J3, c, b, k, fk_ratio, mechanism)
            self.drive(g).check()


INPUT_DEFAULTS = {"A.tau_ext": 0.0, "B.tau_ext": 0.0,
                  **{f"{j}.f0": 0.25 for j in WHEELS}, **{f"{j}.zr": 0.0 for j in WHEELS}}
INPUT_NAMES = list(INPUT_DEFAULTS)
TAU, F0, ZR = 0, 2, 6          # offsets of the input groups in INPUT_NAMES


class VehicleInputs:
    """Piecewise-linear inputs by FMU name (constants or PiecewiseLinear); the rest default."""

    def __init__(self, **signals):
        self.signals = {}
        for name, default in INPUT_DEFAULTS.items():
            self.signals[name] = PiecewiseLinear.constant(default)
        for key, sig in signals.items():
            name = key.replace("_", ".", 1) if key not in INPUT_DEFAULTS else key
            if name not in INPUT_DEFAULTS:
                raise ValueError(f"unknown input {key!r}; inputs are {INPUT_NAMES}")
            if not isinstance(sig, PiecewiseLinear):
                sig = PiecewiseLinear.constant(sig)
            self.signals[name] = sig

    def ordered(self):
        return [self.signals[n] for n in INPUT_NAMES]

    def breakpoints(self):
        out = set()
        for s in self.ordered():
            out |= s.breakpoints()
        return out

    def check(self):
        """Finite values, f0 >= 0, continuous rail heights (a step in zr would be an impulse
        of the damper force dv*d')."""
        for name, sig in self.signals.items():
            if any(not math.isfinite(x) for x in sig.v):
                raise ValueError(f"input {name}: non-finite value")
            if name.endswith(".f0") and any(x < 0 for x in sig.v):
                raise ValueError(f"input {name}: negative value")
            if name.endswith(".zr"):
                for (t0, v0), (t1, v1) in zip(sig.points, sig.points[1:]):
                    if t0 == t1 and v0 != v1:
                        raise ValueError(f"input {name}: a step at t = {t0} (rail heights "
                                         "must be continuous: use a ramp)")


# --------------------------------------------------------------------------------------
# modes and the dynamics of one mode
# --------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Mode:
    on: tuple = (True, True, True, True)
    c: tuple = (0, 0, 0, 0)
    s: tuple = (0, 0, 0, 0)
    veh: int = 0

    def canonical(self):
        c = tuple(self.c[j] if self.on[j] else 0 for j in range(4))
        s = tuple(0 if not self.on[j] else (self.veh if c[j] == 0 else self.s[j])
                  for j in range(4))
        return replace(self, c=c, s=s)

    def sticking(self, j):
        return self.on[j] and self.c[j] == 0


def _ratio(num, den):
    if isinstance(den, np.ndarray) or isinstance(num, np.ndarray):
        num, den = np.broadcast_arrays(np.asarray(num, float), np.asarray(den, float))
        return np.divide(num, den, out=np.zeros(num.shape), where=den != 0)
    return num / den if den != 0 else 0.0


@dataclass
class Context:
    """What is fixed on one integration segment: parameters, frame, mode, inputs and the
    track interval of each axle."""

    p: VehicleParams
    frame: Frame
    drives: tuple
    mode: Mode
    ta: float
    useg: list                 # (value at ta+, slope) per input
    axle_k: tuple              # track interval of the front and the rear axle
    track: Track

    def __post_init__(self):
        self.lines = [self.track.line(self.axle_k[j // 2], j % 2) for j in range(4)]
        self.bounds = [self.track.bounds(k) for k in self.axle_k]
        self.r = self.p.radii
        self.J = (self.p.J2, self.p.J3, self.p.J2, self.p.J3)
        self.err = self.p.errors


def evaluate(ctx: Context, t, y, mode: Mode | None = None):
    """Accelerations, forces, loads and switching quantities at (t, y) in ctx's mode (or the
    given one).  y may hold floats or equal-shape numpy arrays (elementwise)."""
    p, fr = ctx.p, ctx.frame
    mode = mode or ctx.mode
    dt = t - ctx.ta
    u = [u0 + sl * dt for u0, sl in ctx.useg]
    zero = 0.0 * y[V]
    pos = np.maximum if isinstance(zero, np.ndarray) else max
    low = np.minimum if isinstance(zero, np.ndarray) else min

    grp = []
    for g in (0, 1):
        o = 7 * g
        dd, q2d, q3d, M12, M13 = branch_moments(ctx.drives[g], y[o + Q2], y[o + Q3],
                                                y[o + W1], y[o + W2], y[o + W3])
        Mm = p.motor_a - p.motor_b * y[o + W1] + u[TAU + g]
        grp.append((dd, q2d, q3d, M12, M13, Mm, (Mm - M12 - M13) / p.J1))
    v = y[V]
    r, J, err = ctx.r, ctx.J, ctx.err
    Mb = [grp[j // 2][3 + j % 2] for j in range(4)]
    w = [y[_w_index(j)] for j in range(4)]

    # vertical contact
    d, dd_, Praw, P, zetad = [], [], [], [], []
    for j in range(4):
        xj, yj = fr.x[j], fr.y[j]
        alpha, sigma = ctx.lines[j]
        uj = y[Z] + xj * y[SX] + yj * y[SY] - err[j]
        udj = y[ZD] + xj * y[SXD] + yj * y[SYD]
        zeta = u[ZR + j] + alpha + sigma * (y[X] + xj)
        zd = ctx.useg[ZR + j][1] + sigma * v
        d.append(zeta - uj)
        dd_.append(zd - udj)
        Praw.append(p.kv * d[j] + p.dv * dd_[j])
        P.append(pos(Praw[j], 0.0) if mode.on[j] else zero)
        zetad.append(zd)

    # friction: contacts, rolling resistance, vehicle
    f0 = u[F0:F0 + 4]
    lim = [f0[j] * P[j] for j in range(4)]
    kP = [p.k * P[j] for j in range(4)]
    F, R, wd = [zero] * 4, [zero] * 4, [None] * 4
    for j in range(4):
        if not mode.on[j]:
            wd[j] = Mb[j] / J[j]
        elif mode.c[j] != 0:
            F[j] = -mode.c[j] * p.fk_ratio * lim[j]
    stick = [mode.sticking(j) for j in range(4)]
    N = zero
    Dk = zero
    if mode.veh == 0:
        for j in range(4):
            if stick[j]:
                N = N + Mb[j] / r[j]
                Dk = Dk + kP[j] / r[j]
            else:
                N = N + F[j]
        lam = _ratio(N, Dk)
        vd = zero
        for j in range(4):
            if stick[j]:
                R[j] = lam * kP[j]
                F[j] = (Mb[j] - R[j]) / r[j]
                wd[j] = zero
    else:
        num, den = zero, p.M
        for j in range(4):
            if stick[j]:
                R[j] = kP[j] * mode.veh
                num = num + (Mb[j] - R[j]) / r[j]
                den = den + J[j] / (r[j] * r[j])
            else:
                num = num + F[j]
        vd = num / den
        for j in range(4):
            if stick[j]:
                wd[j] = vd / r[j]
                F[j] = (Mb[j] - R[j] - J[j] * wd[j]) / r[j]
    for j in range(4):
        if mode.on[j] and not stick[j]:
            if mode.s[j] == 0:          # held at w = 0 by the rolling resistance
                wd[j] = zero
                R[j] = Mb[j] - r[j] * F[j]
            else:
                R[j] = kP[j] * mode.s[j]
                wd[j] = (Mb[j] - r[j] * F[j] - R[j]) / J[j]
    F_total = F[0] + F[1] + F[2] + F[3]
    qdd = fr.accelerations(P, F_total)
    v0 = [v - r[j] * w[j] for j in range(4)]
    return dict(grp=grp, P=P, Praw=Praw, d=d, dd=dd_, zetad=zetad, touch=[
        low(p.kv * d[j], Praw[j]) for j in range(4)], lim=lim, kP=kP, F=F, R=R, wd=wd,
        vd=vd, N=N, Dk=Dk, F_total=F_total, qdd=qdd, v0=v0, w=w, u=u)


def _derivative(ctx, t, y):
    y = y.tolist()          # float arithmetic is much faster on Python floats
    e = evaluate(ctx, t, y)
    p, mode = ctx.p, ctx.mode
    out = np.empty(NSTATE)
    emot = edamp = 0.0
    for g in (0, 1):
        o = 7 * g
        dd, q2d, q3d, M12, M13, Mm, w1d = e["grp"][g]
        out[o + PHI1] = y[o + W1]
        out[o + W1] = w1d
        out[o + Q2] = q2d
        out[o + Q3] = q3d
        out[o + DELTA] = dd
        emot += Mm * y[o + W1]
        edamp += p.b12 * q2d * q2d + p.b13 * q3d * q3d
    for j in range(4):
        out[_w_index(j)] = e["wd"][j]
    out[X] = y[V]
    out[V] = e["vd"]
    out[Z], out[SX], out[SY] = y[ZD], y[SXD], y[SYD]
    out[ZD], out[SXD], out[SYD] = e["qdd"]
    out[EMOT] = emot
    out[EDAMP] = edamp
    out[EROLL] = sum(e["R"][j] * e["w"][j] for j in range(4))
    tdamp = wrail = 0.0
    for j in range(4):
        slipping = mode.on[j] and mode.c[j] != 0
        out[WS0 + j] = abs(e["F"][j] * e["v0"][j]) if slipping else 0.0
        if mode.on[j]:
            # the load's power on the relative motion, less the track spring's: dv d'^2
            # while the load is not clamped (it is exact within the lift-off margin too)
            tdamp += e["P"][j] * e["dd"][j] - p.kv * e["d"][j] * e["dd"][j]
            wrail += e["P"][j] * e["zetad"][j]
    out[ETDAMP] = tdamp
    out[WRAIL] = wrail
    out[WTRANS] = p.h * e["F_total"] * y[SXD]
    return out


def _descriptors(ctx: Context):
    """Switching functions of ctx's mode, as tuples naming kind, wheel or axle, direction."""
    mode = ctx.mode
    out = []
    for j in range(4):
        if not mode.on[j]:
            out.append(("touch", j))
            continue
        out.append(("lift", j))
        if mode.c[j] == 0:
            out += [("limit", j, 1), ("limit", j, -1)]
        else:
            out.append(("slipzero", j))
            if mode.s[j] == 0:
                # held, moving or at rest: the rest does not hold a wheel whose moment
                # passes k P_j (at zero load the drive's moment turns it from the start)
                out += [("hold", j, 1), ("hold", j, -1)]
            elif mode.veh != 0:    # at rest w_j = -v0_j / r_j: 'slipzero' covers 'rot'
                out.append(("rot", j))
    out += [("vel",)] if mode.veh != 0 else [("rest", 1), ("rest", -1)]
    for axle, (lo, hi) in enumerate(ctx.bounds):
        if math.isfinite(hi):
            out.append(("knot", axle, 1))
        if math.isfinite(lo):
            out.append(("knot", axle, -1))
    return out


def _margin(limit):
    return limit * (1 + REL) + ABS


def _gvalue(desc, ctx, e, y):
    kind, mode = desc[0], ctx.mode
    if kind == "lift":
        return e["Praw"][desc[1]] + LIFT_MARGIN
    if kind == "touch":
        return TOUCH_LEVEL - e["touch"][desc[1]]
    if kind == "limit":
        return _margin(e["lim"][desc[1]]) - desc[2] * e["F"][desc[1]]
    if kind == "slipzero":
        return mode.c[desc[1]] * e["v0"][desc[1]]
    if kind == "rot":
        return mode.s[desc[1]] * e["w"][desc[1]]
    if kind == "hold":
        return _margin(e["kP"][desc[1]]) - desc[2] * e["R"][desc[1]]
    if kind == "vel":
        return mode.veh * y[V]
    if kind == "rest":
        return _margin(e["Dk"]) - desc[1] * e["N"]
    if kind == "knot":
        lo, hi = ctx.bounds[desc[1]]
        s_axle = y[X] + (ctx.p.a if desc[1] == 0 else -ctx.p.a)
        return hi - s_axle if desc[2] > 0 else s_axle - lo
    raise AssertionError(kind)


def _switch(ctx: Context):
    """The switching functions of ctx's mode (model.SwitchingFunctions)."""
    desc = _descriptors(ctx)

    def values(t, yl):
        e = evaluate(ctx, t, yl)
        return [_gvalue(ds, ctx, e, yl) for ds in desc]

    return SwitchingFunctions(desc, values)


# --------------------------------------------------------------------------------------
# the decision after a stop
# --------------------------------------------------------------------------------------

@dataclass
class _Zero:
    """Which friction quantities sit exactly at zero at the restart point."""
    c: list
    s: list
    veh: bool


def _violations(ctx, mode, e, zero, fiat):
    """Why `mode` is not consistent at this instant, each with a proposed fix."""
    out = []
    r = ctx.p.radii
    any_stick = False
    for j in range(4):
        if not mode.on[j]:
            continue
        if mode.c[j] == 0:
            any_stick = True
            if abs(e["F"][j]) > _margin(e["lim"][j]):
                out.append((("c", j), -_sgn(e["F"][j])))
            continue
        if zero.c[j] and fiat != ("c", j):
            a0 = e["vd"] - r[j] * e["wd"][j]
            if mode.c[j] * a0 <= 0:
                out.append((("c", j), 0))
        if mode.s[j] == 0:
            if abs(e["R"][j]) > _margin(e["kP"][j]):
                out.append((("s", j), _sgn(e["R"][j])))
        elif zero.s[j] and fiat != ("s", j):
            if mode.s[j] * e["wd"][j] <= 0:
                out.append((("s", j), 0))
    out += vehicle_violations(mode, zero, fiat, any_stick, e["N"], e["vd"], _margin(e["Dk"]))
    return out


def _apply(mode, var, val):
    """Mode with one friction variable changed: ('c', j), ('s', j) or ('veh',)."""
    c, s = list(mode.c), list(mode.s)
    if var[0] == "c":
        c[var[1]] = val
        s[var[1]] = mode.veh            # stick: canonical; new slip: sign(w) = sign(v)
        return Mode(mode.on, tuple(c), tuple(s), mode.veh).canonical()
    if var[0] == "s":
        s[var[1]] = val
        return Mode(mode.on, mode.c, tuple(s), mode.veh).canonical()
    return Mode(mode.on, mode.c, mode.s, val).canonical()


def _settle_contacts(ctx, old, fired, y):
    """New `on` flags: the fired lift-off or touch-down, and any load that is past its
    threshold already (a jump at a knot or an input kink).  A wheel that touches down
    starts in the friction mode of its slip velocity and rotation (0 if exactly zero)."""
    e = evaluate(ctx, ctx.ta, y, old)
    on, c, s = list(old.on), list(old.c), list(old.s)
    touched = [False] * 4
    for j in range(4):
        if fired == ("lift", j) or (old.on[j] and e["Praw"][j] + LIFT_MARGIN < 0):
            on[j], c[j], s[j] = False, 0, 0
        elif fired == ("touch", j) or (not old.on[j] and e["touch"][j] - TOUCH_LEVEL > 0):
            on[j], touched[j] = True, True
            c[j], s[j] = _sgn(e["v0"][j]), _sgn(e["w"][j])
    return Mode(tuple(on), tuple(c), tuple(s), old.veh).canonical(), touched, e


def _settle(ctx, old, fired, y, stats):
    """Choose the modes after a stop at (ctx.ta, y)."""
    y = y.tolist()
    base, touched, e0 = _settle_contacts(ctx, old, fired, y)
    fz = fired[0] if fired else None
    fi = fired[1] if fired and len(fired) > 1 else None
    veh_zero = old.veh == 0 or fz in ("vel", "rest")
    czero, szero = [], []
    for j in range(4):
        if not base.on[j]:
            czero.append(False)
            szero.append(False)
            continue
        new_on = touched[j]
        cz = (new_on and e0["v0"][j] == 0) or (not new_on and (
            old.c[j] == 0 or fired == ("slipzero", j)))
        sz = (new_on and e0["w"][j] == 0) or (not new_on and (
            (old.c[j] != 0 and old.s[j] == 0) or (fz in ("rot", "hold") and fi == j)
            or (old.c[j] == 0 and veh_zero))) or (cz and veh_zero)
        czero.append(cz)
        szero.append(sz)
    zero = _Zero(czero, szero, veh_zero)

    fiat, cand = None, base
    if fz == "limit":
        cand, fiat = _apply(base, ("c", fi), -fired[2]), ("c", fi)
    elif fz == "slipzero":
        cand = _apply(base, ("c", fi), 0)
    elif fz == "rot":
        cand = _apply(base, ("s", fi), -base.s[fi])
    elif fz == "hold":
        cand, fiat = _apply(base, ("s", fi), fired[2]), ("s", fi)
    elif fz == "vel":
        any_stick = any(base.sticking(j) for j in range(4))
        cand = _apply(base, ("veh",), 0 if any_stick else -base.veh)
    elif fz == "rest":
        cand, fiat = _apply(base, ("veh",), fired[1]), ("veh",)

    def check(mode, fiat_):
        return _violations(ctx, mode, evaluate(ctx, ctx.ta, y, mode), zero, fiat_)

    # iteration: fix one violation at a time (chains of slips across both groups)
    seen = {cand}
    mode = cand
    for _ in range(MAX_FIXES):
        viol = check(mode, fiat)
        if not viol:
            stats["iterated"] += 1
            return mode
        mode = _apply(mode, *viol[0])
        if mode in seen:
            break
        seen.add(mode)

    # fallback: the assignments of every variable sitting at zero, cheapest first
    stats["enumerated"] += 1
    named = {var for var, _ in check(cand, fiat)}
    mode, nviol = _enumerate(ctx, base, fired, zero, fiat, y, named)
    if nviol > 0:
        stats["inconsistent"] += 1
    return mode


def _enumerate(ctx, base, fired, zero, fiat, y, named):
    """The cheapest consistent assignment of the friction variables sitting at zero (the
    decision's fallback).  Costs: leaving the fired variable unchanged 100; changing a
    variable that did not fire 1 if the inconsistencies of the first candidate name it
    (`named`: a wheel pushed past its limit by the fired change) and 2 otherwise; changing
    a rotation 0.5.  So where several assignments are consistent (Coulomb friction need not
    have one solution) the one the flip-and-re-solve iteration would reach wins: a wheel
    that is past its limit slips, not its neighbour that is not.  Returns (mode, number of
    violations), the least inconsistent one if none is consistent."""
    fz = fired[0] if fired else None
    fi = fired[1] if fired and len(fired) > 1 else None
    fvar = None
    if fz in ("limit", "slipzero"):
        fvar = ("c", fi)
    elif fz in ("rot", "hold"):
        fvar = ("s", fi)
    elif fz in ("vel", "rest"):
        fvar = ("veh",)
    # a fired limit decides its variable by the trend, as in the iteration: a contact slips
    # in the relieving direction, a held wheel turns with the net moment, a vehicle at rest
    # moves off in the drive's direction
    forced = {}
    if fz == "limit":
        forced[("c", fi)] = -fired[2]
    elif fz in ("hold", "rest"):
        forced[fvar] = fired[-1]

    def options(var, current, at_zero):
        if var in forced:
            return [forced[var]]
        return [current] + [x for x in (0, 1, -1) if x != current] if at_zero else [current]

    veh_opts = options(("veh",), base.veh, zero.veh)
    candidates = []
    for veh in veh_opts:
        per_wheel = []
        for j in range(4):
            if not base.on[j]:
                per_wheel.append([(0, 0)])
                continue
            opts = []
            for cj in options(("c", j), base.c[j], zero.c[j]):
                if cj == 0:
                    opts.append((0, veh))
                elif zero.s[j] or ("s", j) in forced:
                    opts += [(cj, sj) for sj in options(("s", j), base.s[j], True)]
                else:
                    opts.append((cj, base.s[j] if base.c[j] != 0 else base.veh))
            per_wheel.append(opts)
        for combo in itertools.product(*per_wheel):
            m = Mode(base.on, tuple(x[0] for x in combo), tuple(x[1] for x in combo), veh)
            cost = 0.0
            changes = [(("c", j), m.c[j], base.c[j]) for j in range(4)] + \
                      [(("veh",), veh, base.veh)]
            for var, a, b in changes:
                if var == fvar:
                    cost += 100.0 if a == b else 0.0
                elif a != b:
                    cost += 1.0 if var in named else 2.0
            for j in range(4):
                if ("s", j) == fvar:
                    cost += 100.0 if m.s[j] == base.s[j] else 0.0
                elif m.s[j] != base.s[j] and m.c[j] == base.c[j]:
                    cost += 0.5
            candidates.append((cost, m))
    candidates.sort(key=lambda cm: cm[0])
    best = None
    for cost, m in candidates:
        e = evaluate(ctx, ctx.ta, y, m)
        nviol = len(_violations(ctx, m, e, zero, fiat if cost < 100 else None))
        if best is None or (nviol, cost) < best[0]:
            best = ((nviol, cost), m)
        if nviol == 0:
            break
    return best[1], best[0][0]


def _project(p, y, mode, veh_zero, fired):
    """Put the quantities at zero exactly there: rolling contacts w = v / r, held wheels
    w = 0, a vehicle at rest v = 0."""
    y = y.copy()
    if mode.veh == 0 or veh_zero:
        y[V] = 0.0
    for j, rj in enumerate(p.radii):
        if not mode.on[j]:
            continue
        wi = _w_index(j)
        if mode.c[j] == 0 or fired == ("slipzero", j):
            y[wi] = y[V] / rj
        elif mode.s[j] == 0 or (fired is not None and fired[:2] == ("rot", j)):
            y[wi] = 0.0
    return y


# --------------------------------------------------------------------------------------
# simulation
# --------------------------------------------------------------------------------------

@dataclass
class Segment:
    ctx: Context
    ta: float
    tb: float
    sol: object            # dense output on [ctx.ta, tb]
    ts: np.ndarray         # solver step points
    slips: tuple           # per wheel, during the segment
    lift_offs: tuple
    released: float        # track energy released at lift-offs so far (J)


@dataclass
class Result:
    params: VehicleParams
    inputs: VehicleInputs
    t: np.ndarray
    out: dict              # output name -> array on the grid
    extra: dict            # energy parts and the residual on the grid
    events: list           # (time, wheel or 'vehicle', kind, old, new)
    segments: list
    stats: dict
    start: dict            # the static start: q, loads, contact flags

    def summary(self):
        scale = max(float(np.max(np.abs(self.extra["energy_input"]))), 1e-300)
        kinds = {}
        for ev in self.events:
            kinds[ev[2]] = kinds.get(ev[2], 0) + 1
        slips = [ev for ev in self.events if ev[2] == "contact" and ev[3] == 0]
        return {
            "first_slip": (slips[0][0], slips[0][1], slips[0][4]) if slips else None,
            **{f"{j}.slips": int(self.out[f"{j}.slips"][-1]) for j in WHEELS},
            **{f"{j}.lift_offs": int(self.out[f"{j}.lift_offs"][-1]) for j in WHEELS},
            **{f"{j}.P_peak": float(self.out[f"{j}.P_peak"][-1]) for j in WHEELS},
            **{f"{j}.P_min": float(self.out[f"{j}.P_min"][-1]) for j in WHEELS},
            **{f"{g}.M12_peak": float(self.out[f"{g}.M12_peak"][-1]) for g in GROUPS},
            **{f"{g}.M13_peak": float(self.out[f"{g}.M13_peak"][-1]) for g in GROUPS},
            "final_v": float(self.out["v"][-1]),
            "E_motor": float(self.out["E_motor"][-1]),
            "energy_residual_rel": float(np.max(np.abs(self.extra["energy_residual"])) / scale),
            "events": kinds,
            "n_segments": len(self.segments),
            "settle": dict(self.stats),
        }


def start_state(p: VehicleParams, inputs: VehicleInputs, track: Track):
    """Initial state and contact flags: the frame in static equilibrium on the track at
    t = 0 (frame.Frame.rest), everything else at rest with untwisted shafts."""
    fr = Frame(p)
    zeta = [inputs.signals[f"{name}.zr"].right(0.0) + track.height(j % 2, fr.x[j])
            for j, name in enumerate(WHEELS)]
    q, on = fr.rest([zeta[j] + p.errors[j] for j in range(4)])
    y = np.zeros(NSTATE)
    y[Z], y[SX], y[SY] = q
    return y, on


def _axle_intervals(p, track, y, direction, old=None, fired=None):
    """Track interval of each axle for the segment that starts at state y."""
    out = []
    for axle, xa in enumerate((p.a, -p.a)):
        s_axle = y[X] + xa
        k = track.interval(s_axle, direction)
        if old is not None:
            lo, hi = track.bounds(old[axle])
            moving = direction if direction != 0 else 1
            if fired == ("knot", axle, 1) or (moving > 0 and hi - s_axle <= KNOT_TOL):
                k = max(k, old[axle] + 1)
            elif fired == ("knot", axle, -1) or (moving < 0 and s_axle - lo <= KNOT_TOL):
                k = min(k, old[axle] - 1)
        out.append(k)
    return tuple(out)


def simulate(params: VehicleParams | None = None, inputs: VehicleInputs | None = None,
             t_end: float = 10.0, dt_out: float = 1e-3, rtol: float = 1e-10,
             max_step: float = 2e-3) -> Result:
    """Simulate from the static start over [0, t_end]; outputs on a dt_out grid.

    max_step bounds the integrator's step; with the inner samples of each step it keeps a
    switching function from crossing and re-crossing between two step ends unseen.
    """
    p = params or VehicleParams()
    inp = inputs or VehicleInputs()
    p.check()
    inp.check()
    track = Track.read(p.track)
    fr = Frame(p)
    drives = (p.drive(0), p.drive(1))
    atol = np.concatenate([
        np.tile([1e-10, 1e-12, 1e-14, 1e-12, 1e-14, 1e-12, 1e-14], 2),
        [1e-10, 1e-12, 1e-14, 1e-15, 1e-15, 1e-13, 1e-13, 1e-13], np.full(10, 1e-7)])
    bps = sorted(t for t in inp.breakpoints() if 0.0 < t < t_end) + [t_end]
    stats = {"iterated": 0, "enumerated": 0, "inconsistent": 0, "events": 0,
             "inside_step": 0}
    events, segments = [], []
    slips, lift_offs = [0] * 4, [0] * 4
    released = 0.0

    y, on = start_state(p, inp, track)
    start = {"q": y[Z:SY + 1].copy(), "on": on}
    t = 0.0
    axle_k = _axle_intervals(p, track, y, 1)

    def context(mode, ta, axle_k):
        tb = next(b for b in bps if b > ta)
        return Context(p, fr, drives, mode, ta, linear_segment(inp.ordered(), ta, tb),
                       axle_k, track), tb

    ctx, tb = context(Mode(on), 0.0, axle_k)
    start["P"] = [float(P) for P in evaluate(ctx, 0.0, y.tolist())["P"]]
    mode = _settle(ctx, Mode(on), None, y, stats)
    y = _project(p, y, mode, True, None)

    same_time = 0
    while t < t_end:
        ctx, tb = context(mode, t, axle_k)
        switch = _switch(ctx)
        rhs = functools.partial(_derivative, ctx)
        sol, t_stop, y_stop, dense = integrate_segment(rhs, t, tb, y, switch.event_functions(),
                                                       rtol, atol, max_step)
        fired = None
        if sol.status == 1:
            for j, te in enumerate(sol.t_events):
                if len(te) and te[-1] == t_stop:
                    fired = switch.desc[j]
                    break
        inside = _crossing_inside_steps(ctx, switch, dense, sol.t, t_stop)
        if inside is not None:
            # a function crossed and re-crossed between two step ends: stop there instead
            t_cross, fired = inside
            stats["inside_step"] += 1
            sol, t_stop, y_stop, dense = integrate_segment(rhs, t, t_cross, y, None, rtol,
                                                           atol, max_step)
        segments.append(Segment(ctx, t, t_stop, dense, sol.t.copy(), tuple(slips),
                                tuple(lift_offs), released))
        if fired is not None:
            stats["events"] += 1
            same_time = same_time + 1 if t_stop - t < 1e-12 else 0
            if same_time > 40:
                raise RuntimeError(f"event loop at t={t_stop}: {fired} in {mode}")
        elif tb >= t_end:
            break
        direction = mode.veh if mode.veh != 0 else _sgn(y_stop[V])
        axle_k = _axle_intervals(p, track, y_stop, direction, axle_k,
                                 fired if fired and fired[0] == "knot" else None)
        y = y_stop
        pending = _crossed(ctx, t_stop, y, fired)
        for _ in range(40):
            new_ctx, _ = context(mode, t_stop, axle_k)
            veh_zero = mode.veh == 0 or (fired is not None and fired[0] in ("vel", "rest"))
            new = _settle(new_ctx, mode, fired, y, stats)
            e = evaluate(new_ctx, t_stop, y.tolist(), mode)
            for j in range(4):
                if mode.on[j] and not new.on[j]:
                    lift_offs[j] += 1
                    released += 0.5 * p.kv * e["d"][j] ** 2
                elif new.on[j] and not mode.on[j]:
                    released -= 0.5 * p.kv * e["d"][j] ** 2
            _log_changes(events, t_stop, mode, new, slips)
            y = _project(p, y, new, veh_zero, fired)
            mode = new
            fired = next(iter(_crossed(context(mode, t_stop, axle_k)[0], t_stop, y) & pending),
                         None)
            if fired is None:
                break
            pending.discard(fired)
        else:
            raise RuntimeError(f"no consistent mode at t={t_stop}: {fired} in {mode}")
        t = t_stop

    return _sample(p, inp, fr, t_end, dt_out, segments, events, stats, start)


def _crossing_inside_steps(ctx, switch, dense, ts, t_stop):
    """The first switching function that falls below zero between two step ends and is back
    above zero at the next one (scipy tests signs at step ends only), as (time, descriptor),
    or None.  Each step is sampled at four inner points on the dense output; a negative
    sample of a function that was non-negative at the segment start is bracketed and its
    root located (brentq, to 1e-13 s), just past it."""
    ts = ts[ts <= t_stop]
    if ts.size < 2:
        return None
    h = np.diff(ts)
    tt = np.concatenate([[ts[0]]] + [ts[:-1] + f * h for f in (0.2, 0.4, 0.6, 0.8)])
    tt = np.sort(tt)
    Y = dense(tt)
    e = evaluate(ctx, tt, Y)
    G = np.array([np.broadcast_to(_gvalue(ds, ctx, e, Y), tt.shape) for ds in switch.desc])
    watch = G[:, 0] >= 0
    neg = (G[:, 1:] < 0) & watch[:, None]
    if not np.any(neg):
        return None
    best = None
    for row, col in zip(*np.nonzero(neg)):
        k = col + 1
        if best is not None and tt[k - 1] >= best[0]:
            continue
        ds = switch.desc[row]

        def g(tq, ds=ds):
            yq = dense(tq)
            return float(_gvalue(ds, ctx, evaluate(ctx, tq, yq), yq))
        t_root = brentq(g, tt[k - 1], tt[k], xtol=1e-13)
        # just past the crossing, where the function is certainly negative
        while g(t_root) >= 0 and t_root < tt[k]:
            t_root = min(tt[k], t_root + 1e-13)
        if best is None or t_root < best[0]:
            best = (t_root, ds)
    return best


def _crossed(ctx, t, y, fired=None):
    """The switching functions of ctx's mode that are past their crossing at (t, y),
    other than the one that fired and the knots (handled by the axle positions).

    Those of the mode before a stop that are still crossed after the decision are events at
    the same instant that scipy reported once (the wheels of two symmetric drive groups
    turning through zero together, say): they are decided in turn.  Only functions of the
    old mode count, so a quantity that a decision has just put at zero (the slip velocity of
    a wheel that starts to slip, v - r (v / r) in floating point) never fires.
    """
    switch = _switch(ctx)
    return {desc for desc, g in zip(switch.desc, switch.values(t, y))
            if g < 0 and desc[0] != "knot" and desc != fired}


def _log_changes(events, t, old, new, slips):
    rest_changed = (old.veh == 0) != (new.veh == 0)
    if rest_changed:
        events.append((t, "vehicle", "rest", int(old.veh == 0), int(new.veh == 0)))
    for j, name in enumerate(WHEELS):
        if old.on[j] != new.on[j]:
            events.append((t, name, "lift_off" if old.on[j] else "touch_down",
                           int(old.on[j]), int(new.on[j])))
            continue
        if not new.on[j]:
            continue
        if old.c[j] != new.c[j]:
            events.append((t, name, "contact", old.c[j], new.c[j]))
            if old.c[j] == 0:
                slips[j] += 1
        if old.s[j] != new.s[j] and not (old.c[j] == 0 and new.c[j] == 0 and rest_changed):
            events.append((t, name, "rotation", old.s[j], new.s[j]))


# --------------------------------------------------------------------------------------
# sampling on the output grid, running extremes
# --------------------------------------------------------------------------------------

def _extreme_signals(seg, tt):
    """Rows whose running maxima are outputs: |M12|, |M13| per group, P and -P per wheel."""
    Y = seg.sol(tt)
    e = evaluate(seg.ctx, tt, Y)
    rows = [np.abs(e["grp"][g][3 + i]) for g in (0, 1) for i in (0, 1)]
    rows += [np.asarray(e["P"][j]) + 0.0 * tt for j in range(4)]
    rows += [-(np.asarray(e["P"][j]) + 0.0 * tt) for j in range(4)]
    return np.array(rows)


def output_names():
    """The outputs of docs/vehicle.md section 6, in a fixed order."""
    names = []
    for g in GROUPS:
        names += [f"{g}.{n}" for n in ("M12", "M13", "w1", "M_motor", "M12_peak", "M13_peak")]
    for j in WHEELS:
        names += [f"{j}.{n}" for n in ("P", "F", "v0", "w", "mode", "contact", "P_peak",
                                       "P_min", "slips", "lift_offs", "W_slip")]
    names += ["v", "x", "z", "sx", "sy", "at_rest", "E_motor", "E_kinetic", "E_elastic",
              "E_potential", "E_damping", "E_rolling", "E_released", "W_rail", "W_transfer"]
    return names


OUTPUT_NAMES = output_names()


def _sample(p, inp, fr, t_end, dt_out, segments, events, stats, start):
    n = int(round(t_end / dt_out)) + 1
    grid = np.arange(n) * dt_out
    out = {name: np.zeros(n) for name in OUTPUT_NAMES}
    extra = {name: np.zeros(n) for name in ("E_damping_shafts", "E_damping_track",
                                            "energy_input", "energy_residual")}
    q0 = start["q"]
    zG0 = q0[0] + p.cx * q0[1] + p.cy * q0[2]
    el0 = None
    for k, seg in enumerate(segments):
        ta, mode = seg.ctx.ta, seg.ctx.mode
        lo = np.searchsorted(grid, ta, side="left" if k == 0 else "right")
        hi = np.searchsorted(grid, seg.tb, side="right")
        tg = grid[lo:hi]
        if tg.size == 0:
            continue
        Y = seg.sol(tg)
        e = evaluate(seg.ctx, tg, Y)
        sl = slice(lo, hi)
        ones = np.ones(tg.size)
        for g, name in enumerate(GROUPS):
            o = 7 * g
            out[f"{name}.M12"][sl] = e["grp"][g][3]
            out[f"{name}.M13"][sl] = e["grp"][g][4]
            out[f"{name}.w1"][sl] = Y[o + W1]
            out[f"{name}.M_motor"][sl] = e["grp"][g][5]
        for j, name in enumerate(WHEELS):
            out[f"{name}.P"][sl] = e["P"][j] * ones
            out[f"{name}.F"][sl] = e["F"][j] * ones
            out[f"{name}.v0"][sl] = 0.0 if mode.sticking(j) else e["v0"][j]
            out[f"{name}.w"][sl] = e["w"][j]
            out[f"{name}.mode"][sl] = mode.c[j] if mode.on[j] else np.sign(e["v0"][j])
            out[f"{name}.contact"][sl] = 1.0 if mode.on[j] else 0.0
            out[f"{name}.slips"][sl] = seg.slips[j]
            out[f"{name}.lift_offs"][sl] = seg.lift_offs[j]
            out[f"{name}.W_slip"][sl] = Y[WS0 + j]
        out["v"][sl] = Y[V]
        out["x"][sl] = Y[X]
        out["z"][sl] = Y[Z]
        out["sx"][sl] = Y[SX]
        out["sy"][sl] = Y[SY]
        out["at_rest"][sl] = 1.0 if mode.veh == 0 else 0.0
        out["E_motor"][sl] = Y[EMOT]
        kin = 0.5 * p.M * Y[V] ** 2 + fr.kinetic((Y[ZD], Y[SXD], Y[SYD]))
        el = 0.0 * tg
        for g in (0, 1):
            o = 7 * g
            kin = kin + 0.5 * (p.J1 * Y[o + W1] ** 2 + p.J2 * Y[o + W2] ** 2
                               + p.J3 * Y[o + W3] ** 2)
            el = el + 0.5 * (p.c12 * Y[o + Q2] ** 2 + p.c13 * Y[o + Q3] ** 2)
        for j in range(4):
            if mode.on[j]:
                el = el + 0.5 * p.kv * e["d"][j] ** 2
        if el0 is None:
            el0 = float(el[0])
        pot = p.M * GRAVITY * (Y[Z] + p.cx * Y[SX] + p.cy * Y[SY] - zG0)
        out["E_kinetic"][sl] = kin
        out["E_elastic"][sl] = el
        out["E_potential"][sl] = pot
        out["E_damping"][sl] = Y[EDAMP] + Y[ETDAMP]
        out["E_rolling"][sl] = Y[EROLL]
        out["E_released"][sl] = seg.released
        out["W_rail"][sl] = Y[WRAIL]
        out["W_transfer"][sl] = Y[WTRANS]
        extra["E_damping_shafts"][sl] = Y[EDAMP]
        extra["E_damping_track"][sl] = Y[ETDAMP]
        e_in = Y[EMOT] + Y[WRAIL] + Y[WTRANS]
        extra["energy_input"][sl] = e_in
        extra["energy_residual"][sl] = e_in - (
            kin + (el - el0) + pot + Y[EDAMP] + Y[ETDAMP] + Y[EROLL]
            + sum(Y[WS0 + j] for j in range(4)) + seg.released)

    ext = running_maxima(segments, grid, _extreme_signals)
    for row, (g, m) in enumerate((g, m) for g in GROUPS for m in ("M12", "M13")):
        out[f"{g}.{m}_peak"] = ext[row]
    for j, name in enumerate(WHEELS):
        out[f"{name}.P_peak"] = ext[4 + j]
        out[f"{name}.P_min"] = -ext[8 + j]
    return Result(p, inp, grid, out, extra, events, segments, stats, start)
