"""Seam crossings: one object across the seam of a 2-cell track, twin against references.

Used by ``scripts/seam_study.py`` (the table in ``docs/seams.md``) and
``tests/test_seams.py``. A track is two cells along ``axis`` (x: ``S(2, 1)``, y:
``S(1, 2)``) on the paper's 2 m cells and 1 m stroke; ``line`` gives the heights of the
three actuator lines across the track (m), ``cross`` the heights added along the other
axis (two values, m), so every cell is flat (eq. ``4-1``). The seam is the middle line.

References:

* `paper_crossing`: the paper's point-mass model (eq. ``eom``), closed form per cell
  (``dx / dv = v / (a - b v)``): it keeps the horizontal velocity across a seam;
* `rigid_crossing`: a rigid point mass on the same piecewise-planar surface (pure pitch or
  roll tracks): free flight under gravity and drag, and at every touchdown the velocity
  component normal to the plane is lost (inelastic, frictionless). This is what any rigid
  panel design can at best deliver: at a concave fold it is the projection on the new plane
  (for downhill -> level exactly the paper's rule), at a convex fold a fast object flies.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from lsan_mj import kinematics
from lsan_mj import scenario as sc
from lsan_mj.twin import model as mdl
from lsan_mj.twin.names import Addresses

__all__ = ["Crossing", "track_scenario", "track_heights", "paper_crossing",
           "rigid_crossing", "twin_crossing"]

LAUNCH_MARGIN = 0.003
"""m. An object is *launched* when it leaves the plates by more than the rigid point mass's
free flight off the same fold plus this margin."""
FALL_DEPTH = 0.05
"""m. An object whose centre sinks this far below the surface has *fallen through*."""


@dataclasses.dataclass(frozen=True)
class Crossing:
    """One crossing: the speed along the track at ``end`` (m/s), the time from the start (s)."""

    speed: float
    """Horizontal velocity along the track at the end point, m/s; NaN if it never got
    there (the cross-track component, driven by a roll, is left out: walls reflect it)."""
    time: float
    """Time to reach the end point, s; NaN if it never got there."""
    fell: bool = False
    """The object sank through the surface."""
    snagged: bool = False
    """The object did not reach the end point (stopped or pushed back)."""
    flight: float = 0.0
    """Largest distance between the object and the plates after the start, m."""


def track_scenario(axis: str, *, position: tuple[float, float], shape: str = "box",
                   size: float = 0.1, friction: float = 0.0, viscous_friction: float = 0.1
                   ) -> sc.Scenario:
    """A 2-cell track along ``axis`` (``"x"``: S(2,1), ``"y"``: S(1,2)), one object."""
    cols, rows = (2, 1) if axis == "x" else (1, 2)
    return sc.parse(f"""
[surface]
columns = {cols}
rows = {rows}
[reference]
cell = [1, 1]
[objects]
positions = [[{position[0]}, {position[1]}]]
shape = "{shape}"
size = {size}
friction = {friction}
viscous_friction = {viscous_friction}
""")


def track_heights(axis: str, line, cross=(0.0, 0.0)) -> np.ndarray:
    """``(n+1, m+1)`` actuator heights: ``line`` (3,) along the track, ``cross`` (2,) across."""
    line, cross = np.asarray(line, float), np.asarray(cross, float)
    h = line[:, None] + cross[None, :]
    return h if axis == "x" else h.T


def _x_of_v(v, v0, a, b):
    """Distance travelled while the speed goes from v0 to v under dv/dt = a - b v."""
    if b == 0:
        return (v * v - v0 * v0) / (2 * a)
    u, u0 = a - b * v, a - b * v0
    return ((u - u0) - a * math.log(u / u0)) / (b * b)


def _t_of_v(v, v0, a, b):
    if b == 0:
        return (v - v0) / a
    return -math.log((a - b * v) / (a - b * v0)) / b


def _reach(dist, v0, a, b):
    """``(v, t)`` after ``dist`` > 0 along the track from speed ``v0`` >= 0 under
    ``dv/dt = a - b v``; None if the object stops (or turns back) before."""
    if b == 0:
        v2 = v0 * v0 + 2 * a * dist
        if v2 < 0 or (a == 0 and v0 == 0):
            return None
        v = math.sqrt(v2)
        return v, ((v - v0) / a if a else dist / v0)
    if a == 0:  # drag only: v = v0 - b x
        v = v0 - b * dist
        return (v, math.log(v0 / v) / b) if v > 0 else None
    vinf = a / b
    if v0 < vinf:  # speeding up towards vinf, which it never reaches: any distance
        lo, hi = v0, vinf * (1 - 1e-15) if vinf > 0 else vinf
    elif v0 > vinf:  # slowing down towards max(vinf, 0)
        lo, hi = max(vinf, 0.0), v0
        if vinf <= 0 and _x_of_v(0.0, v0, a, b) < dist:
            return None
    else:
        return (v0, dist / v0) if v0 > 0 else None
    for _ in range(200):  # bisection on the monotone x(v)
        mid = 0.5 * (lo + hi)
        if (_x_of_v(mid, v0, a, b) > dist) == (v0 < vinf):
            hi = mid
        else:
            lo = mid
    v = 0.5 * (lo + hi)
    return v, _t_of_v(v, v0, a, b)


def paper_crossing(axis: str, heights: np.ndarray, start: float, v0: float, end: float,
                   *, cross: float = 1.0, viscous_friction: float = 0.1,
                   cell_size=(2.0, 2.0)) -> Crossing:
    """The paper's model (eq. ``eom``) from ``start`` (along-track, m) at horizontal speed
    ``v0`` (m/s, along +axis) to ``end``. The cross-track coordinate starts at ``cross``
    and follows its own closed form ``c(t) = c0 + v E1 + a E2`` in each cell."""
    k = 0 if axis == "x" else 1
    size = cell_size[k]
    acc = kinematics.eom(*kinematics.cell_angles(heights, cell_size), gravity=9.81)  # (n, m, 2)
    cells = acc.reshape(2, 2)  # the two cells of the track, in order
    b = viscous_friction
    pos, v, t = start, v0, 0.0
    vc, c = 0.0, cross
    while pos < end - 1e-12:
        i = min(int(pos // size), 1)
        stop = min(end, (i + 1) * size) if i == 0 else end
        out = _reach(stop - pos, v, cells[i][k], b)
        if out is None:
            return Crossing(math.nan, math.nan, snagged=True)
        v, dt = out
        ac = cells[i][1 - k]
        e1 = (1 - math.exp(-b * dt)) / b if b else dt
        e2 = (dt - e1) / b if b else dt * dt / 2
        c, vc = c + vc * e1 + ac * e2, vc * math.exp(-b * dt) + ac * e1
        pos, t = stop, t + dt
    return Crossing(v, t)


def rigid_crossing(line, start: float, v0: float, end: float, *, size: float = 2.0,
                   viscous_friction: float = 0.1, dt: float = 2e-5) -> Crossing:
    """A rigid point mass over the profile ``line`` (3 heights, pure pitch/roll track),
    in the vertical plane of the track: free flight with drag, inelastic frictionless
    touchdowns (the normal velocity is removed). ``flight`` is its largest height above the
    surface, measured normal to the plane below it."""
    g, b = 9.81, viscous_friction
    xs = np.array([0.0, size, 2 * size])
    zs = np.asarray(line, float)

    def surf(x):
        i = min(max(int(x // size), 0), 1)
        k = (zs[i + 1] - zs[i]) / size
        return zs[i] + k * (x - xs[i]), k

    z, k = surf(start)
    x, vx, vz = start, v0, v0 * k
    t, flight = 0.0, 0.0
    while x < end:
        if t > 30.0 or (vx <= 0 and surf(x)[1] >= 0 and t > 0.1):
            return Crossing(math.nan, math.nan, snagged=True, flight=flight)
        vx += -b * vx * dt
        vz += (-g - b * vz) * dt
        x, z, t = x + vx * dt, z + vz * dt, t + dt
        zs_, k = surf(x)
        if z <= zs_:
            # Touchdown: back on the plane, velocity projected on it.
            z = zs_
            tx, tz = 1 / math.hypot(1, k), k / math.hypot(1, k)
            along = vx * tx + vz * tz
            vx, vz = along * tx, along * tz
        else:
            flight = max(flight, (z - zs_) / math.hypot(1, k))
    return Crossing(abs(vx), t, flight=flight)


def twin_crossing(axis: str, line, start: float, v0: float, end: float, *,
                  cross_heights=(0.0, 0.0), cross: float = 1.0, seam: str = mdl.DEFAULT_SEAM,
                  shape: str = "box", size: float = 0.1, viscous_friction: float = 0.1,
                  flight_allowance: float = 0.0, t_max: float = 10.0) -> Crossing:
    """The twin: the object set on the plane at ``start`` (along-track, m; ``cross``
    across) moving along +axis at horizontal speed ``v0`` (velocity in the plane), run
    until it reaches ``end``. ``snagged``: not there by ``t_max``; ``fell``: its centre sank
    `FALL_DEPTH` below the surface; ``flight``: largest object-to-plate distance (m),
    compared by the caller with ``flight_allowance`` + `LAUNCH_MARGIN`."""
    k = 0 if axis == "x" else 1
    xy0 = [start, cross] if axis == "x" else [cross, start]
    s = track_scenario(axis, position=tuple(xy0), shape=shape, size=size,
                       viscous_friction=viscous_friction)
    heights = track_heights(axis, line, cross_heights)
    m = mdl.build_model(s, seam=seam)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    lay = s.layout
    adr = Addresses(m, lay, 1)
    qa, va = adr.object_qpos[0], adr.object_qvel[0]
    d.ctrl[adr.actuators] = heights[tuple(lay.actuators.T)]
    # Hold the object above the surface while the surface moves into place.
    for _ in range(300):
        d.qpos[qa : qa + 3] = [xy0[0], xy0[1], 5.0]
        d.qvel[:] = 0.0
        mujoco.mj_step(m, d)
    rest, _ = mdl.object_geometry(shape, size)
    w, l_ = lay.cell_size
    theta, phi = kinematics.cell_angles(heights, lay.cell_size)
    ij = lay.cell_of(np.array(xy0))
    th, ph = float(theta[tuple(ij)]), float(phi[tuple(ij)])
    rot = kinematics.rotation(th, ph)
    normal = rot[:, 2]
    zs = float(kinematics.height_at(heights, ij, np.array(xy0), lay.cell_size))
    d.qpos[qa : qa + 3] = np.array([xy0[0], xy0[1], zs]) + rest * normal
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, rot.reshape(-1))
    d.qpos[qa + 3 : qa + 7] = quat
    sp = adr.object_spin_qpos[0]
    d.qpos[sp : sp + 4] = [1, 0, 0, 0]
    d.qvel[:] = 0.0
    dz1, dz2 = kinematics.drops(heights)
    vel = np.zeros(3)
    vel[k] = v0
    vel[2] = -(dz1[tuple(ij)] / w * vel[0] + dz2[tuple(ij)] / l_ * vel[1])
    d.qvel[va : va + 3] = vel
    mujoco.mj_forward(m, d)
    t0 = d.time
    plates, obj = adr.plate_geoms.tolist(), int(adr.object_geoms[0])
    dt = m.opt.timestep
    flight, prev_p, prev_v = 0.0, d.qpos[qa + k], d.qvel[va : va + 2].copy()
    while d.time < t0 + t_max:
        mujoco.mj_step(m, d)
        p = d.qpos[qa : qa + 3]
        here = lay.cell_of(p[:2])
        if not lay.contains(p[:2]) or p[2] < float(kinematics.height_at(
                heights, here, p[:2], lay.cell_size)) - FALL_DEPTH:
            return Crossing(math.nan, math.nan, fell=lay.contains(p[:2]), snagged=True,
                            flight=flight)
        gap = min(mujoco.mj_geomDistance(m, d, obj, g, 1.0, None) for g in plates)
        flight = max(flight, gap)
        vh = d.qvel[va : va + 2].copy()
        if p[k] >= end:
            f = (end - prev_p) / (p[k] - prev_p)  # interpolate to the end point
            v = prev_v + f * (vh - prev_v)
            return Crossing(float(v[k]), d.time - t0 - (1 - f) * dt, flight=flight)
        prev_p, prev_v = p[k], vh
    return Crossing(math.nan, math.nan, snagged=True, flight=flight)
