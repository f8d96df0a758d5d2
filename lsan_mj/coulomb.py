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

from lsan_mj.analytic import BT_SERIES, _Stepper

__all__ = ["CoulombStepper"]


class CoulombStepper(_Stepper):
    """`lsan_mj.analytic._Stepper` with Coulomb friction ``friction (B,)`` (sliding, mu)
    and a static threshold ``static_friction (B,)`` (mu_s >= mu); see the module doc."""

    def __init__(self, layout, gravity, b, x, reference, period, *, friction, static_friction):
        super().__init__(layout, gravity, b, x, reference, period)
        nobj = self.nobj
        self.mu = np.repeat(np.asarray(friction, float), nobj)  # (K,)
        self.mu_s = np.repeat(np.asarray(static_friction, float), nobj)
        if (self.mu < 0).any() or (self.mu_s < self.mu).any():
            raise ValueError("Coulomb friction needs 0 <= mu <= mu_s")

    def _forcing(self, idx):
        cell = self._cell(idx)
        a, s = self.accel[cell], self.slope[cell]
        v = self.v[idx]
        speed = np.linalg.norm(v, axis=-1)
        moving = speed > 0
        tan = np.linalg.norm(s, axis=-1)
        with np.errstate(invalid="ignore", divide="ignore"):
            # At rest: the steepest descent (the direction of `a`, parallel to s).
            d = np.where(moving[:, None], v / speed[:, None], s / tan[:, None])
        d = np.where(np.isfinite(d), d, 0.0)
        nz = 1.0 / np.sqrt(1.0 + tan * tan)
        kappa = 1.0 / np.sqrt(1.0 + (s * d).sum(-1) ** 2)
        forcing = a - (self.mu[idx] * self.g * nz * kappa)[:, None] * d
        stuck = ~moving & (tan <= self.mu_s[idx])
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
        # Sliding objects: re-freeze their friction's direction at every piece.
        self.stale |= self.v.any(-1)
        return super().advance(t0, t1, t_end)
