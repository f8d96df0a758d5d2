"""The surface's actuators in numpy, for the kinematic surface (``[twin] surface =
"kinematic"``): every tip's vertical slide and position servo integrated as MuJoCo
integrates the mechanism's (`lsan_mj.twin.model.surface._tips`), vectorized over the
actuators, so the kinematic model holds no tip joints. Pure numpy (no MuJoCo).

One physics step of a tip, as MuJoCo 3-4 steps a slide joint on the world body with a
``position`` actuator (``dyntype filterexact``, ``actearly``), joint damping and armature,
gravity compensated, under the ``implicitfast`` integrator (MuJoCo docs, "Computation":
actuation, "Numerical integration"; tests/test_kinematic_surface.py compares the two):

* the command clamped to the stroke (``ctrlrange``), its filter state advanced first
  (``actearly``): ``act' = act + (u - act) (1 - exp(-dt / tau_f))``;
* the servo force ``F = kp act' - kp q``, clamped to ``+-force_limit`` (``forcerange``);
* the smooth acceleration ``a0 = (F - d v) / M`` (``M`` the tip's mass plus armature; its
  weight cancelled by gravity compensation), a joint-limit row where the tip is past an
  end of the stroke (MuJoCo's soft constraint: `limit_force`);
* damping implicit: ``a = (F - d v + f_limit) / (M + dt d)``, then semi-implicit Euler
  ``v' = v + dt a``, ``q' = q + dt v'``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from lsan_mj.layout import CORNERS
from lsan_mj.scenario import Scenario
from lsan_mj.twin.model.params import (
    SHOE_MASS,
    TIP_MASS,
    actuator_params,
    panel_params,
)

__all__ = ["TipServoParams", "tip_servo_params", "tip_masses", "step", "limit_force"]

# MuJoCo's default joint solref and solimp (MuJoCo docs, "Solver parameters"; the tips'
# slides set neither): the stroke's end stops of the mechanism's tips.
LIMIT_SOLREF = (0.02, 1.0)  # timeconst s, damping ratio
LIMIT_SOLIMP = (0.9, 0.95, 0.001, 0.5, 2.0)  # dmin, dmax, width m, midpoint, power
_MINVAL = 1e-15  # MuJoCo's mjMINVAL


@dataclasses.dataclass(frozen=True, kw_only=True)
class TipServoParams:
    """Every tip's servo, as `lsan_mj.twin.model.surface._tips` builds it in MuJoCo."""

    kp: float
    """Servo stiffness, N/m (`actuator_params`)."""
    damping: float
    """Slide damping, N s/m."""
    force_limit: float
    """Largest servo force, N."""
    filter_time: float
    """Time constant of the command filter, s (the configured lag less the servo's own,
    ``_tips``); 0: no filter (the force from the command itself)."""
    mass: np.ndarray
    """``(A,)`` moving mass of each tip (rod and its share of the panels and shoes), kg,
    in ``layout.actuators`` order (`tip_masses`)."""
    armature: float
    """Reflected inertia of the drive, kg."""
    stroke: float
    """Range of the tip and of its command, ``[0, stroke]``, m."""


def tip_masses(scenario: Scenario) -> np.ndarray:
    """``(A,)`` kg: each tip's rod (`TIP_MASS`) and a quarter of every adjacent cell's
    panel and shoes, as the mechanism's servos move them (their inertia is comparable to
    the servo's armature: 2.8 kg of panel and 0.9 kg of shoes against 2.7 kg on the paper's
    2 m cells); their weight is compensated (nothing sags onto the stroke's end)."""
    layout = scenario.layout
    share = (panel_params(layout).mass + 3 * SHOE_MASS) / 4
    carried = np.zeros(layout.actuator_mask.shape)
    for di, dj in CORNERS:
        np.add.at(carried, (layout.cells[:, 0] + di, layout.cells[:, 1] + dj), share)
    return TIP_MASS + carried[layout.actuators[:, 0], layout.actuators[:, 1]]


def tip_servo_params(scenario: Scenario) -> TipServoParams:
    """The tips' servos of a scenario (`actuator_params`, `tip_masses`)."""
    ap = actuator_params(scenario)
    filt = ap.time_constant - ap.servo_lag
    return TipServoParams(kp=ap.kp, damping=ap.damping, force_limit=ap.force_limit,
                          filter_time=filt if filt > 0 else 0.0, mass=tip_masses(scenario),
                          armature=ap.armature, stroke=scenario.layout.stroke)


def limit_force(p: TipServoParams, dt: float, q: np.ndarray, v: np.ndarray,
                a0: np.ndarray) -> np.ndarray:
    """``(A,)`` N: the joint-limit force on tips past an end of the stroke, MuJoCo's soft
    constraint of one row (MuJoCo docs, "Constraint model", "Solver parameters"): with
    ``J = +1`` at the bottom, ``-1`` at the top, distance ``r < 0`` past the end,
    impedance ``imp(|r|)``, ``aref = -b J v - k imp r``, ``R = (1 - imp) / imp / m``
    (``m`` the tip's mass without the armature: MuJoCo's ``dof_invweight0``):
    ``J max(0, (aref - J a0) / (1 / M + R))`` (the solver's optimum for an isolated row)."""
    jac = np.where(q < 0.0, 1.0, np.where(q > p.stroke, -1.0, 0.0))
    if not jac.any():
        return np.zeros_like(q)
    r = np.where(jac > 0, q, p.stroke - q)
    dmin, dmax, width, mid, power = LIMIT_SOLIMP
    x = np.minimum(np.abs(r) / width, 1.0)
    y = np.where(x <= mid, x**power / mid ** (power - 1),
                 1.0 - (1.0 - x) ** power / (1.0 - mid) ** (power - 1))
    imp = np.where(x >= 1.0, dmax, dmin + y * (dmax - dmin))
    timeconst = max(LIMIT_SOLREF[0], 2.0 * dt)  # MuJoCo's refsafe: >= 2 dt
    b = 2.0 / (dmax * timeconst)
    k = 1.0 / (dmax * dmax * timeconst * timeconst * LIMIT_SOLREF[1] ** 2)
    inv_m = 1.0 / (p.mass + p.armature)
    aref = -b * (jac * v) - k * imp * r
    reg = np.maximum(_MINVAL, (1.0 - imp) / imp / p.mass)
    return jac * np.maximum(0.0, (aref - jac * a0) / (inv_m + reg))


def step(p: TipServoParams, dt: float, q: np.ndarray, v: np.ndarray, act: np.ndarray,
         ctrl: np.ndarray) -> tuple[np.ndarray, ...]:
    """One physics step of every tip (module docstring).

    Args:
      p: the servos.
      dt: the timestep, s.
      q, v, act, ctrl: ``(A,)`` heights (m), velocities (m/s), command filter states (m)
        and commands (m) at the step's start.

    Returns:
      ``(q', v', act', force, acc)``: the state after the step, the servo force during it
      (N, MuJoCo's ``actuator_force``) and the tips' acceleration (m/s^2, ``v' = v + dt
      acc``).
    """
    # np.clip's Python wrapper costs more than the two ufuncs on (A,) arrays.
    u = np.minimum(np.maximum(ctrl, 0.0), p.stroke)
    if p.filter_time > 0:
        tau = p.filter_time
        act1 = act + (u - act) / tau * tau * (1.0 - math.exp(-dt / tau))
    else:
        act1 = u
    force = np.minimum(np.maximum(p.kp * act1 - p.kp * q, -p.force_limit), p.force_limit)
    smooth = force - p.damping * v
    inertia = p.mass + p.armature
    if q.min() < 0.0 or q.max() > p.stroke:  # a tip past an end of the stroke
        smooth = smooth + limit_force(p, dt, q, v, smooth / inertia)
    acc = smooth / (inertia + dt * p.damping)
    v1 = v + dt * acc
    return q + dt * v1, v1, act1, force, acc
