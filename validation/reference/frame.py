"""The rigid frame of the vehicle reference: geometry, mass matrix and the static start.

docs/vehicle.md sections 1, 3 and 5.  Wheels in the order A2, A3, B2, B3 at (x_j, y_j) =
(+a, +b), (+a, -b), (-a, +b), (-a, -b); frame coordinates q = (z, sx, sy) (heave of the
rectangle's centre, pitch slope front up, roll slope left up); wheel j's tread is at height
u_j = X_j . q - e_j with X_j = (1, x_j, y_j).  With G = (1, cx, cy) the equations are

    (M G G^T + diag(0, Iy, Ix)) q'' = -M g G + sum_j P_j X_j + (0, h F_total, 0).

The static start: with w_j = zeta_j + e_j (rail height plus mounting error), a set S of
wheels in contact and P_j = kv (w_j - X_j . q) for j in S,

    kv sum_{j in S} X_j X_j^T q = kv sum_{j in S} w_j X_j - M g G,

valid when every P_j (j in S) is >= 0 and no other wheel reaches its rail (w_j - X_j . q <= 0).
"""

from __future__ import annotations

import itertools

import numpy as np

GRAVITY = 9.80665
WHEELS = ("A2", "A3", "B2", "B3")

# relative margins of the validity test of an active set (rounding of a 3x3 solve)
_LOAD_MARGIN = 1e-9       # times M g
_GAP_MARGIN = 1e-12       # m


class Frame:
    """Geometry and inertia of the frame for one parameter set (attributes of p: M, Iy, Ix,
    a, b, cx, cy, kv)."""

    def __init__(self, p):
        self.x = (p.a, p.a, -p.a, -p.a)
        self.y = (p.b, -p.b, p.b, -p.b)
        self.X = np.array([[1.0, xj, yj] for xj, yj in zip(self.x, self.y)])
        self.G = np.array([1.0, p.cx, p.cy])
        self.mass = p.M * np.outer(self.G, self.G) + np.diag([0.0, p.Iy, p.Ix])
        self.mass_inv = np.linalg.inv(self.mass)
        self._mass_inv = self.mass_inv.tolist()
        self._weight = (p.M * GRAVITY * self.G).tolist()
        self.p = p

    def accelerations(self, loads, F_total):
        """q'' from the four loads and the total traction (floats or arrays)."""
        P0, P1, P2, P3 = loads
        x, y, wg = self.x, self.y, self._weight
        f0 = P0 + P1 + P2 + P3 - wg[0]
        f1 = P0 * x[0] + P1 * x[1] + P2 * x[2] + P3 * x[3] - wg[1] + self.p.h * F_total
        f2 = P0 * y[0] + P1 * y[1] + P2 * y[2] + P3 * y[3] - wg[2]
        return [m0 * f0 + m1 * f1 + m2 * f2 for m0, m1, m2 in self._mass_inv]

    def kinetic(self, qd):
        """Kinetic energy of heave, pitch and roll, 1/2 q'^T (M G G^T + diag(0,Iy,Ix)) q'."""
        return 0.5 * sum(self.mass[i, k] * qd[i] * qd[k] for i in range(3) for k in range(3))

    def _solve(self, S, w):
        p = self.p
        XS = self.X[list(S)]
        A = p.kv * XS.T @ XS
        rhs = p.kv * XS.T @ w[list(S)] - p.M * GRAVITY * self.G
        q = np.linalg.solve(A, rhs)
        return q, p.kv * (w - self.X @ q)

    def rest(self, w):
        """Static equilibrium on rail heights plus mounting errors w (4 values).

        Returns (q, in_contact): the frame coordinates and which wheels touch.  Tries all
        four wheels, then every set of three.  Where the rest is not unique (the frame
        balances on a diagonal pair: two sets of three are valid, each with a third wheel at
        zero load) it touches the one of the other two wheels with the larger w_j, the front
        one on a tie.  Raises ValueError when the frame cannot rest on the track.
        """
        w = np.asarray(w, dtype=float)
        tol_P = _LOAD_MARGIN * self.p.M * GRAVITY
        valid = []
        for size in (4, 3):
            for S in itertools.combinations(range(4), size):
                q, P = self._solve(S, w)
                others = [j for j in range(4) if j not in S]
                if all(P[j] >= -tol_P for j in S) and \
                        all(P[j] / self.p.kv <= _GAP_MARGIN for j in others):
                    valid.append((S, q, P))
            if valid:
                break
        if not valid:
            raise ValueError("the frame cannot rest on the track: no set of wheels in "
                             "contact carries it with non-negative loads")
        if len(valid) > 1:
            # diagonal pair: each valid set has its third wheel at zero load; touch the one
            # with the larger w (index order A before B: the front one on a tie)
            def touching(entry):
                S, _, P = entry
                return min(S, key=lambda j: P[j])
            best = max(valid, key=lambda e: (w[touching(e)], -touching(e)))
            valid = [best]
        S, q, _ = valid[0]
        return q, tuple(j in S for j in range(4))
