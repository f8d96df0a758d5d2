"""The closed form of eq. ``eom`` under a held command inside one cell, and its events.

With a constant in-plane forcing ``a`` and viscous friction ``b`` (docs/paper.md), an
object's position ``s`` after its anchor ``(xa, va)`` is::

    x(s) = xa + va E1(s) + a E2(s),   E1 = (1 - e^{-bs}) / b,   E2 = (s - E1) / b

(`kernels`, `position`). ``x`` has at most one turning point, so the first crossing of a
cell boundary is bracketed on its monotone piece and solved by safeguarded Newton
(`first_exit`, `root`); a wall hit mirrors the 3-D velocity in the cell's plane
(`reflect`). Pure numpy, vectorized; `lsan_mj.analytic` and `lsan_mj.coulomb` step with it.
"""

from __future__ import annotations

import numpy as np

__all__ = ["BT_SERIES", "kernels", "position", "first_exit", "root", "reflect"]

NEWTON_ITERATIONS = 60
"""Most safeguarded-Newton steps a root takes (each converges to two ulps far sooner)."""


BT_SERIES = 1e-4
"""Below this ``b t`` the kernels use their Taylor series (the closed forms divide by b
and cancel; above it they lose at most ~1e-11 relatively, the series less, tests)."""


def kernels(b, t):
    """``E1 = (1 - e^{-bt}) / b``, ``E2 = (t - E1) / b`` and ``e^{-bt}``, accurate for every
    ``b >= 0`` (their ``b -> 0`` limits are ``t`` and ``t^2 / 2``).

    For ``b t >= BT_SERIES``: ``E1`` from ``expm1`` and ``E2 = (t - E1) / b``, whose
    cancellation costs a relative ``~2 eps / (b t)`` (<= 5e-12). Below: the series
    ``E1 = t (1 - x/2 + x^2/6 - x^3/24)``, ``E2 = t^2 (1/2 - x/6 + x^2/24 - x^3/120)``
    (``x = b t``, truncation <= x^4 / 60 < 2e-17 relative), which also holds for ``b = 0``
    and subnormal ``b``, where ``b t`` underflows.
    """
    bt = b * t
    decay = np.exp(-bt)
    small = bt < BT_SERIES
    if not small.any():
        e1 = -np.expm1(-bt) / b
        return e1, (t - e1) / b, decay
    safe_b = np.where(small, 1.0, b)
    e1 = np.where(small, t * (1 - bt * (1 / 2 - bt * (1 / 6 - bt / 24))),
                  -np.expm1(-bt) / safe_b)
    e2 = np.where(small, t * t * (1 / 2 - bt * (1 / 6 - bt * (1 / 24 - bt / 120))),
                  (t - e1) / safe_b)
    return e1, e2, decay


def position(xa, va, aa, b, s):
    """``x(s) = xa + va E1(s) + aa E2(s)``: the closed form ``s`` after the anchor."""
    e1, e2, _ = kernels(b, s)
    return xa + va * e1 + aa * e2


def first_exit(x, va, aa, xa, b, lo, hi, s0, s1, w0, w1):
    """First time after the anchor in ``(s0, s1]`` at which an object leaves its cell.

    ``x`` is the state at ``s0``; ``[w0, w1]`` (containing ``[s0, s1]``) is the window the
    root is bracketed in. Returns ``s (K,)`` (``inf`` if it stays), the axis and the side
    (0: through ``lo``, 1: through ``hi``).
    """
    b2, s0c, s1c = b[:, None], s0[:, None], s1[:, None]
    # The one turning point of x(s): v(s_t) = 0, s_t = log(1 + b r) / b, r = -va / aa.
    with np.errstate(divide="ignore", invalid="ignore"):
        r = -va / aa
        s_turn = np.where(b2 > 0, np.log1p(b2 * r) / np.where(b2 > 0, b2, 1.0), r)
    s_turn = np.where((r > 0) & np.isfinite(s_turn), s_turn, np.inf)
    ahead = s_turn > s0c  # the turning point is still to come
    sm = np.where(ahead, np.minimum(s_turn, s1c), s1c)
    bb = np.broadcast_to(b2, x.shape)
    x1 = position(xa, va, aa, bb, sm)
    x2 = position(xa, va, aa, bb, np.broadcast_to(s1c, x.shape))
    out1 = (x1 > hi) | (x1 < lo)
    out2 = (x2 > hi) | (x2 < lo)
    s_hit = np.full(x.shape, np.inf)
    side = np.zeros(x.shape, int)
    cand = out1 | out2
    if cand.any():
        k, ax = np.nonzero(cand)
        seg1 = out1[k, ax]
        xe = np.where(seg1, x1[k, ax], x2[k, ax])
        sd = (xe > hi[k, ax]).astype(int)
        bound = np.where(sd == 1, hi[k, ax], lo[k, ax])
        # The monotone piece of x(s) that holds the crossing, from the anchor alone (not
        # from this period's bounds), so the root does not depend on how time is cut.
        st, before = s_turn[k, ax], ahead[k, ax] & seg1
        piece_lo = np.maximum(np.where(before | ~np.isfinite(st), 0.0, st), w0[k])
        piece_hi = np.minimum(np.where(before, st, np.inf), w1[k])
        s_hit[k, ax] = root(xa[k, ax], va[k, ax], aa[k, ax], b[k], bound, sd == 1,
                             piece_lo, piece_hi)
        side[k, ax] = sd
    axis = np.argmin(s_hit, -1)
    rows = np.arange(len(x))
    return s_hit[rows, axis], axis, side[rows, axis]


def root(xa, va, aa, b, bound, up, lo_s, hi_s):
    """The time ``s`` at which ``x(s)`` reaches ``bound`` in ``[lo_s, hi_s]``, where ``x``
    is monotone and ends past the bound (above it when ``up``, else below).

    Safeguarded Newton (a step that leaves the bracket bisects), each root converged on its
    own to two ulps. The bracket comes from the anchor, the turning point and the control
    period only, so the result is the same float however the period is cut.
    """
    sign = np.where(up, 1.0, -1.0)

    lo_s, hi_s = lo_s.copy(), hi_s.copy()
    s = 0.5 * (lo_s + hi_s)
    live = np.ones(len(s), bool)  # each root stops on its own: no batch dependence
    for _ in range(NEWTON_ITERATIONS):
        e1, e2, decay = kernels(b, s)
        f = sign * (xa + va * e1 + aa * e2 - bound)
        df = sign * (va * decay + aa * e1)
        lo_s = np.where(f <= 0, s, lo_s)
        hi_s = np.where(f > 0, s, hi_s)
        with np.errstate(divide="ignore", invalid="ignore"):
            newton = s - f / df
        ok = (newton > lo_s) & (newton < hi_s)
        new = np.where(ok, newton, 0.5 * (lo_s + hi_s))
        live &= (f != 0) & (np.abs(new - s) > 2 * np.spacing(np.abs(s)))
        s = np.where(live, new, s)
        if not live.any():
            break
    return s


def reflect(v, axis, slope):
    """Elastic bounce off a vertical wall normal to ``axis`` for objects on planes with
    slopes ``slope = (DZ1/W, DZ2/L)``: the 3-D velocity (which lies in the plane) is
    mirrored about the wall's normal within the plane; returns the new ``(vx, vy)``."""
    k = len(v)
    n = np.concatenate([slope, np.ones((k, 1))], -1)  # plane normal kappa (not unit)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    vel = np.concatenate([v, -(slope * v).sum(-1, keepdims=True)], -1)  # z on the plane
    e = np.zeros((k, 3))
    e[np.arange(k), axis] = 1.0
    u = e - (e * n).sum(-1, keepdims=True) * n  # wall normal projected on the plane
    u /= np.linalg.norm(u, axis=-1, keepdims=True)
    vel = vel - 2 * (vel * u).sum(-1, keepdims=True) * u
    return vel[:, :2]
