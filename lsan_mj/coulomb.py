"""The paper's point-mass model with Coulomb friction: ``[analytic] friction_model =
"coulomb"``.

On a cell whose plane has the slope ``s = (DZ1/W, DZ2/L)`` (minus the height's gradient)
the normal is ``n`` with ``n_z = 1 / sqrt(1 + |s|^2) = cos(psi)``, ``tan(psi) = |s|`` the
cell's inclination. Gravity on the plane gives the horizontal acceleration of eq. ``eom``,
``a = g n_z^2 s``. Coulomb friction adds the in-plane force ``-mu m g n_z u`` (``u`` the
3-D unit velocity, which lies in the plane); its horizontal part, for a horizontal
velocity along the unit vector ``d``, is ``-mu g n_z kappa(d) d`` with
``kappa(d) = 1 / sqrt(1 + (s . d)^2)`` (the horizontal share of the velocity's length).
With the paper's viscous term::

    dv/dt = a - mu g n_z kappa(d) d - b v          (sliding)
    v = 0 while |s| <= mu_s, i.e. tan(psi) <= mu_s   (sticking)

An object at rest sticks while the in-plane gravity ``g sin(psi)`` is at most the static
friction ``mu_s g cos(psi)``; otherwise it starts along the steepest descent ``d = s/|s|``
and, the friction then being parallel to gravity, stays on that line. On that line the
forcing is the constant ``(|a| - mu g n_z^2) d`` and the engine's closed form
(`lsan_mj.analytic`, ``x = x0 + v0 E1 + a E2``) is exact: a block released on a held
tilted cell follows ``x(t) = x0 + g cos^2(psi) (tan(psi) - mu) E2(t)`` to rounding.

An object whose velocity is not along its cell's gravity (after a fold, a bounce or a
change of the surface) turns as it slides; its friction's direction is then held over
each integration piece at its value at the piece's start (``max_step``, 5 ms by
default; first order in the piece for the turning, exact otherwise). A sliding object
whose speed along ``d`` reaches zero within a piece comes to rest there, an event located
in closed form (``v . d = 0`` at ``s* = log(1 + b |v0| / (-a_eff . d)) / b``), and then
sticks or restarts by the static test. Walls, folds, events and the anchors are the
analytic engine's. Pure numpy, vectorized over the batch.
"""

from __future__ import annotations

import numpy as np

from lsan_mj import packed
from lsan_mj.closed_form import BT_SERIES
from lsan_mj.stepper import Stepper

__all__ = ["CoulombStepper", "VALLEY_EPS"]

VALLEY_EPS = 1e-9
"""Slope difference (m/m) below which a fold is flat, not a valley (no footprint band)."""


class CoulombStepper(Stepper):
    """`lsan_mj.stepper.Stepper` with Coulomb friction ``friction (B,)`` (sliding, mu)
    and a static threshold ``static_friction (B,)`` (mu_s >= mu); see the module doc."""

    _coulomb = True

    def __init__(self, layout, gravity, b, x, reference, period, *, friction, static_friction,
                 footprint: float = 0.0, kernel: str = "auto"):
        super().__init__(layout, gravity, b, x, reference, period, kernel=kernel)
        nobj = self.nobj
        self.mu = self._f[:, packed.MU]  # (K,), views into the packed state
        self.mu_s = self._f[:, packed.MU_S]
        self.mu[:] = np.repeat(np.asarray(friction, float), nobj)
        self.mu_s[:] = np.repeat(np.asarray(static_friction, float), nobj)
        if (self.mu < 0).any() or (self.mu_s < self.mu).any():
            raise ValueError("Coulomb friction needs 0 <= mu <= mu_s")
        if not footprint >= 0:
            raise ValueError(f"footprint must be >= 0, got {footprint}")
        # Half length of a flat object's face, m, at most half a cell.
        self.r = min(float(footprint), 0.5 * min(layout.cell_size))
        # per axis: -1/+1 in the low/high band, 0 (a view into the packed state)
        self.zone = self._i[:, packed.ZONE:packed.ZONE + 2]
        # valley[cell, axis, side]: the fold on that side of the cell is a valley (concave)
        # towards an existing neighbour.
        self.valley = np.zeros((len(self.accel), 2, 2), bool)

    def set_surface(self, heights, rows=None):
        super().set_surface(heights, rows)
        if self.r <= 0:
            return
        lay = self.layout
        n, m = lay.n, lay.m
        s = self.slope.reshape(-1, n, m, 2)
        val = self.valley.reshape(-1, n, m, 2, 2)
        opened = self.open
        # Concave along x between (i, j) and (i+1, j): the height's slope rises, i.e. the
        # slope vector (minus the gradient) falls: s_x(i) > s_x(i+1). Likewise along y.
        vx = (s[:, :-1, :, 0] - s[:, 1:, :, 0] > VALLEY_EPS) & opened[None, :-1, :, 0, 1]
        vy = (s[:, :, :-1, 1] - s[:, :, 1:, 1] > VALLEY_EPS) & opened[None, :, :-1, 1, 1]
        val[:] = False
        val[:, :-1, :, 0, 1] = vx
        val[:, 1:, :, 0, 0] = vx
        val[:, :, :-1, 1, 1] = vy
        val[:, :, 1:, 1, 0] = vy

    def _set_bounds(self, idx):
        super()._set_bounds(idx)
        if self.r <= 0 or not len(idx):
            return
        lo, hi = self.lo[idx], self.hi[idx]
        val = self.valley[self._cell(idx)]
        b1 = np.where(val[..., 0], lo + self.r, lo)
        b2 = np.where(val[..., 1], hi - self.r, hi)
        x, v = self.x[idx], self.v[idx]
        # On a band's side an object belongs to the region it moves into (at rest: the one
        # its cell's gravity pushes it into).
        up = np.where(v != 0, v > 0, self.accel[self._cell(idx)] >= 0)
        low = (b1 > lo) & ((x < b1) | ((x == b1) & ~up))
        high = ~low & (b2 < hi) & ((x > b2) | ((x == b2) & up))
        self.lo[idx] = np.where(low, lo, np.where(high, b2, b1))
        self.hi[idx] = np.where(low, b1, np.where(high, hi, b2))
        self.zone[idx] = np.where(low, -1, np.where(high, 1, 0))

    def _forcing(self, idx):
        cell = self._cell(idx)
        v = self.v[idx]
        speed = np.linalg.norm(v, axis=-1)
        moving = speed > 0
        # A flat object straddling a valley fold rests on both planes, half its weight on
        # each (module doc): its cells' forcing and friction are averaged.
        zx, zy = self.zone[idx, 0], self.zone[idx, 1]
        m = self.layout.m
        cells = [cell, cell + zx * m, cell + zy, cell + zx * m + zy]
        wx, wy = np.where(zx != 0, 0.5, 1.0), np.where(zy != 0, 0.5, 1.0)
        weights = [wx * wy, (1 - wx) * wy, wx * (1 - wy), (1 - wx) * (1 - wy)]
        a = sum(w[:, None] * self.accel[c] for w, c in zip(weights, cells, strict=True))
        norm_a = np.linalg.norm(a, axis=-1)
        with np.errstate(invalid="ignore", divide="ignore"):
            # At rest: along the forcing (one cell: the steepest descent, parallel to s).
            d = np.where(moving[:, None], v / speed[:, None], a / norm_a[:, None])
        d = np.where(np.isfinite(d), d, 0.0)
        cap = np.zeros(len(idx))  # g sum_c w_c cos(psi_c) kappa_c(d): friction per unit mu
        for w, c in zip(weights, cells, strict=True):
            s = self.slope[c]
            nz = 1.0 / np.sqrt(1.0 + (s * s).sum(-1))
            cap += w * nz / np.sqrt(1.0 + (s * d).sum(-1) ** 2)
        cap *= self.g
        forcing = a - (self.mu[idx] * cap)[:, None] * d
        # At rest it sticks while gravity is within static friction: on one cell
        # g cos^2 |s| <= mu_s g cos^2, i.e. tan(psi) <= mu_s.
        # (to rounding: tan(psi) = mu_s exactly holds).
        stuck = ~moving & (norm_a <= self.mu_s[idx] * cap * (1 + 1e-12))
        return np.where(stuck[:, None], 0.0, forcing)

    def _stop_time(self, idx):
        sl = slice(None) if idx is None else idx
        va, aa, b = self.va[sl], self.aa[sl], self.b[sl]
        sp = np.linalg.norm(va, axis=-1)
        with np.errstate(invalid="ignore", divide="ignore"):
            ad = (aa * va).sum(-1) / sp  # forcing along the anchor's velocity
            r = sp / -ad  # the stop time without viscous friction
            bt = b * r
            # log1p(b r) / b, by its series where b r is small (no 0 / 0)
            s = np.where(bt < BT_SERIES, r * (1 - bt / 2 + bt * bt / 3),
                         np.log1p(bt) / np.where(b > 0, b, 1.0))
        return np.where((sp > 0) & (ad < 0) & np.isfinite(s), self.ta[sl] + s, np.inf)

    def advance(self, t0: float, t1: float, t_end: float):
        if self.compiled:
            return self._advance_compiled(t0, t1, t_end)
        if self.r > 0 and self.stale.any():
            # The surface changed under these: their folds' bands moved; anchor them anew.
            st = np.flatnonzero(self.stale)
            self._set_bounds(st)
            self.aa[st] = np.nan
        # Sliding objects: re-freeze their friction's direction at every piece.
        self.stale |= self.v.any(-1)
        return super().advance(t0, t1, t_end)
