"""The paper's point-mass engine, integrated exactly.

Each object obeys eq. ``eom`` on the cell under it: a constant forcing ``a`` (gravity
projected on the cell's plane) plus viscous friction ``-b v``. Under a held command,
inside one cell, that linear ODE has the closed form (``E1 = (1 - e^{-bt}) / b``,
``E2 = (t - E1) / b``)::

    x(t) = x0 + v0 E1(t) + a E2(t),      v(t) = v0 e^{-bt} + a E1(t)

so the engine advances each object in one jump per control period and locates cell
crossings and wall hits as events (first root of ``x(t) = boundary``; ``x`` has at most one
extremum, so each monotone piece is bracketed and solved by safeguarded Newton to
machine precision). Elastic barriers stand at the outer margins and at the edges of
holes; a hit reflects the 3-D velocity about the wall's normal within the cell's plane,
which conserves kinetic energy. Objects that meet a wall slower than `REST_SPEED` while
gravity presses them into it rest against it instead of bouncing forever.

With an actuator lag or rate limit the surface moves within a control period; the period
is then cut into ``max_step`` pieces over which the cell slopes are held at their
mid-piece value (second-order accurate; `max_step` must be chosen small, see README).

Everything is vectorized over a batch of ``B`` scenarios that share a layout and a law.
"""

from __future__ import annotations

import dataclasses
import math
import time as _time
from collections.abc import Callable

import numpy as np

import controllers
from lsan_mj import kinematics
from lsan_mj.layout import Layout
from lsan_mj.metrics import ArrivalTracker
from lsan_mj.trajectory import Trajectory

__all__ = ["RunResult", "BatchRollout", "simulate", "run", "REST_SPEED"]

REST_SPEED = 1e-4
"""m/s. Below this normal speed a wall hit ends in resting contact (see module doc)."""
MAX_EVENTS = 200
"""Events per object and period before the engine gives up locating them (then counted
in ``event_overflows`` and the object is clamped to its cell for the rest of the period)."""
_NEWTON_ITERATIONS = 60
_ROOT_TOL = 1e-12  # s: event times are located to a picosecond ...
_ROOT_XTOL = 1e-12  # m: ... or to a picometre of the boundary


@dataclasses.dataclass
class RunResult:
    """One run: its sampled trajectory and the result-file fields."""

    trajectory: Trajectory
    summary: dict


@dataclasses.dataclass
class BatchRollout:
    """A batch of runs. Arrays have a leading batch axis ``B``; sampled ones then ``T``."""

    time: np.ndarray  # (T,) s
    positions: np.ndarray | None  # (B, T, N, 2) m; None when not recorded
    velocities: np.ndarray | None  # (B, T, N, 2) m/s
    commands: np.ndarray | None  # (B, T, n+1, m+1) m
    heights: np.ndarray | None  # (B, T, n+1, m+1) m
    final_positions: np.ndarray  # (B, N, 2) m
    final_velocities: np.ndarray  # (B, N, 2) m/s
    arrivals: ArrivalTracker
    events: int  # cell crossings and wall hits located, all runs
    event_overflows: int
    steps: int  # control periods simulated

    def converged_at(self) -> np.ndarray:
        """``(B,)`` converged_at of every run, s; NaN where some object ends outside."""
        return self.arrivals.converged_at()

    def trajectory(self, b: int = 0, meta: dict | None = None) -> Trajectory:
        """Run ``b`` as a `Trajectory` (needs ``record=True``)."""
        if self.positions is None:
            raise ValueError("this rollout was simulated with record=False")
        return Trajectory(
            time=self.time, positions=self.positions[b], velocities=self.velocities[b],
            observed=self.positions[b], commands=self.commands[b], heights=self.heights[b],
            meta=meta or {},
        )


def simulate(
    layout: Layout,
    law: Callable[[np.ndarray], controllers.Command],
    positions: np.ndarray,
    *,
    reference: tuple[int, int],
    duration: float,
    period: float,
    gravity: float = 9.81,
    viscous_friction: float | np.ndarray = 0.1,
    time_constant: float = 0.0,
    speed_limit: float = 0.0,
    max_step: float | None = None,
    record: bool = True,
    progress: Callable[[float], None] | None = None,
) -> BatchRollout:
    """Simulate a batch of surfaces under one control law.

    Args:
      layout: the surface, shared by the batch.
      law: positions ``(B, N, 2)`` to a `controllers.Command`, called once per period.
      positions: ``(B, N, 2)`` initial positions, metres; objects start at rest.
      reference: ``(ir, jr)``, 0-based reference cell (for the arrival bookkeeping).
      duration: simulated time, s (rounded to whole periods).
      period: control period, s, zero-order hold.
      gravity: ``g``, m/s^2.
      viscous_friction: ``b``, 1/s, scalar or ``(B,)``.
      time_constant: first-order actuator lag, s; 0 = ideal actuators (the paper).
      speed_limit: actuator tip speed limit, m/s; 0 = none.
      max_step: longest integration piece, s; default the period (exact without lag).
      record: keep the sampled time series.
      progress: called with the simulated time now and then.
    """
    x = np.array(positions, float)
    if x.ndim != 3 or x.shape[-1] != 2:
        raise ValueError(f"positions must be (B, N, 2), got {x.shape}")
    if not layout.contains(x).all():
        raise ValueError("every initial position must lie on a cell of the surface")
    bsz, nobj, _ = x.shape
    steps = max(1, round(duration / period))
    pieces = max(1, math.ceil(period / max_step - 1e-9)) if max_step else 1
    lagging = time_constant > 0 or speed_limit > 0
    if lagging and max_step is None:
        pieces = max(pieces, math.ceil(period / min(0.005, period)))
    dt = period / pieces
    b = np.broadcast_to(np.asarray(viscous_friction, float), (bsz,))
    stepper = _Stepper(layout, gravity, np.repeat(b, nobj))

    v = np.zeros_like(x)
    ij = layout.cell_of(x).reshape(-1, 2)
    flat_x, flat_v = x.reshape(-1, 2), v.reshape(-1, 2)
    arrivals = ArrivalTracker(layout, reference, (bsz, nobj))
    arrivals.observe(0.0, x)
    ref = np.array(reference)

    grid = (layout.n + 1, layout.m + 1)
    shape_t = (bsz, steps + 1)
    rec_p = np.empty(shape_t + (nobj, 2)) if record else None
    rec_v = np.empty(shape_t + (nobj, 2)) if record else None
    rec_c = np.empty(shape_t + grid) if record else None
    rec_h = np.empty(shape_t + grid) if record else None

    # Lagging actuators start settled at the first command.
    heights = np.array(np.broadcast_to(law(x).heights, (bsz,) + grid)) if lagging else None
    events = overflows = 0
    held = None  # the surface the stepper holds, to skip recomputing an unchanged one
    for k in range(steps + 1):
        t0 = k * period
        command = np.broadcast_to(law(x).heights, (bsz,) + grid)
        if not lagging:
            heights = command
        if record:
            rec_p[:, k], rec_v[:, k], rec_c[:, k], rec_h[:, k] = x, v, command, heights
        if k == steps:
            break
        for p in range(pieces):
            if lagging:
                mid = _actuate(heights, command, dt / 2, time_constant, speed_limit)
                stepper.set_surface(mid)
                heights = _actuate(heights, command, dt, time_constant, speed_limit)
            elif p == 0 and not (held is not None and np.array_equal(held, heights)):
                stepper.set_surface(heights)
                held = heights
            t_start = t0 + p * dt
            ev, of, entries, exits, t_local = stepper.advance(flat_x, flat_v, ij, dt, ref)
            events += ev
            overflows += of
            if entries is not None:
                inside = arrivals.inside.copy().reshape(-1)
                inside[entries] = True
                inside[exits & ~entries] = False
                arrivals.update((t_start + t_local).reshape(bsz, nobj),
                                inside.reshape(bsz, nobj), entered=entries.reshape(bsz, nobj))
        if progress is not None and k % 200 == 0:
            progress(t0 + period)
    if progress is not None:
        progress(steps * period)
    return BatchRollout(
        time=np.arange(steps + 1) * period, positions=rec_p, velocities=rec_v,
        commands=rec_c, heights=rec_h, final_positions=x, final_velocities=v,
        arrivals=arrivals, events=events, event_overflows=overflows, steps=steps,
    )


def run(scenario, *, progress: Callable[[float], None] | None = None) -> RunResult:
    """Run one scenario (`lsan_mj.scenario.Scenario`) on the analytic engine."""
    start = _time.perf_counter()
    c, act = scenario.controller, scenario.actuators
    out = simulate(
        scenario.layout, controllers.make(scenario), scenario.objects.positions[None],
        reference=scenario.reference, duration=scenario.duration, period=c.period,
        gravity=scenario.gravity, viscous_friction=scenario.objects.viscous_friction,
        time_constant=act.time_constant, speed_limit=act.speed_limit,
        max_step=scenario.max_step, progress=progress,
    )
    wall = _time.perf_counter() - start
    summary = {
        "engine": "analytic",
        "controller": c.name,
        **out.arrivals.summary(0),
        "final_positions": out.final_positions[0].tolist(),
        "sim_time": float(out.time[-1]),
        "wall_time": wall,
        "events": out.events,
        "event_overflows": out.event_overflows,
    }
    return RunResult(out.trajectory(0, meta={"engine": "analytic", "scenario": scenario.text}),
                     summary)


def _actuate(h, command, dt, tau, vmax):
    """Actuator heights after ``dt`` of a first-order lag ``tau`` (exact) and a rate limit."""
    target = command if tau <= 0 else command + (h - command) * math.exp(-dt / tau)
    if vmax > 0:
        target = h + np.clip(target - h, -vmax * dt, vmax * dt)
    return target


class _Stepper:
    """Exact propagation of every object over one held surface, with events."""

    def __init__(self, layout: Layout, gravity: float, b: np.ndarray):
        self.layout = layout
        self.g = gravity
        self.b = b  # (K,) per object
        self.size = np.array(layout.cell_size)
        n, m = layout.n, layout.m
        mask = np.pad(layout.mask, 1)
        # open[i, j, axis, side]: can an object leave cell (i, j) along axis to side (0 = -, 1 = +)?
        self.open = np.zeros((n, m, 2, 2), bool)
        self.open[..., 0, 0] = mask[:-2, 1:-1]
        self.open[..., 0, 1] = mask[2:, 1:-1]
        self.open[..., 1, 0] = mask[1:-1, :-2]
        self.open[..., 1, 1] = mask[1:-1, 2:]
        self.batch = None
        self._kernel_dt = None

    def set_surface(self, heights: np.ndarray) -> None:
        """Hold the surface ``(B, n+1, m+1)`` for the next `advance`."""
        dz1, dz2 = kinematics.drops(heights)
        lay = self.layout
        theta = kinematics.pitch(dz1, lay.width)
        phi = kinematics.roll(dz2, lay.length, theta)
        self.accel = kinematics.eom(theta, phi, gravity=self.g).reshape(-1, 2)  # (B*n*m, 2)
        self.slope = np.stack([dz1 / lay.width, dz2 / lay.length], -1).reshape(-1, 2)
        self.per_batch = lay.n * lay.m
        if self.batch is None:
            self.batch = np.arange(len(self.b)) // (len(self.b) // heights.shape[0])

    def advance(self, x, v, ij, dt, ref):
        """Advance objects ``x, v (K, 2)`` on cells ``ij (K, 2)`` by ``dt``, in place.

        Returns (events, overflows, entered-reference mask or None, left mask, local time of
        the last entry).
        """
        # Fast path: one closed-form jump; objects whose jump may leave the cell (end point
        # outside, or a turning point inside the period) go through `_events`.
        if self._kernel_dt != dt:
            self._kernel_dt = dt
            self._kernel = [k[:, None] for k in _kernels(self.b, np.full(len(self.b), dt))]
        e1, e2, decay = self._kernel
        lay = self.layout
        cell = self.batch * self.per_batch + ij[:, 0] * lay.m + ij[:, 1]
        a = self.accel[cell]
        xn = x + v * e1 + a * e2
        vn = v * decay + a * e1
        suspect = ((xn < ij * self.size) | (xn > (ij + 1) * self.size) | (v * vn < 0)).any(-1)
        if not suspect.any():
            x[:], v[:] = xn, vn
            return 0, 0, None, None, None
        calm = ~suspect
        x[calm], v[calm] = xn[calm], vn[calm]
        return self._events(x, v, ij, dt, ref, np.flatnonzero(suspect))

    def _events(self, x, v, ij, dt, ref, idx):
        """The exact path for objects ``idx``: jump to each event, cross or bounce, repeat."""
        lay = self.layout
        k_all = len(x)
        batch = self.batch
        tau = np.full(k_all, dt)
        events = 0
        entries = exits = t_entry = None
        for _ in range(MAX_EVENTS):
            xi, vi, ci = x[idx], v[idx], ij[idx]
            cell = batch[idx] * self.per_batch + ci[:, 0] * lay.m + ci[:, 1]
            a = self.accel[cell]
            lo, hi = ci * self.size, (ci + 1) * self.size  # one formula per boundary
            bi, ti = self.b[idx], tau[idx]
            # Resting contact: at a wall, not leaving it, pressed into it: no normal motion.
            open_ = self.open[ci[:, 0], ci[:, 1]]
            rest = (((xi <= lo) & ~open_[..., 0] & (vi <= REST_SPEED) & (a < 0))
                    | ((xi >= hi) & ~open_[..., 1] & (vi >= -REST_SPEED) & (a > 0)))
            if rest.any():
                a = np.where(rest, 0.0, a)
                vi = np.where(rest, 0.0, vi)
            t_hit, axis, side = _first_exit(xi, vi, a, bi, lo, hi, ti)
            hit = t_hit < ti
            step = np.where(hit, t_hit, ti)
            xn, vn = _propagate(xi, vi, a, bi, step)
            if not hit.any():
                x[idx], v[idx] = xn, vn
                return events, 0, entries, exits, t_entry
            # Events: put the object exactly on the boundary, then cross or bounce.
            h = np.flatnonzero(hit)
            ax, sd = axis[h], side[h]
            bound = np.where(sd == 1, hi[h, ax], lo[h, ax])
            xn[h, ax] = bound
            crossing = open_[h, ax, sd]
            cross, bounce = h[crossing], h[~crossing]
            new_cell = ci.copy()
            new_cell[cross, ax[crossing]] += 2 * sd[crossing] - 1
            if bounce.size:
                vn[bounce] = _reflect(vn[bounce], ax[~crossing],
                                      self.slope[cell[bounce]])
            events += h.size
            if cross.size:
                was_in = (ci[cross] == ref).all(-1)
                now_in = (new_cell[cross] == ref).all(-1)
                if (was_in != now_in).any():
                    if entries is None:
                        entries = np.zeros(k_all, bool)
                        exits = np.zeros(k_all, bool)
                        t_entry = np.zeros(k_all)
                    objs = idx[cross]
                    entries[objs[now_in]] = True
                    exits[objs[was_in]] = True
                    t_entry[objs[now_in]] = (dt - ti[cross] + step[cross])[now_in]
                    # An entry later undone by an exit in the same period does not count.
                    entries[objs[was_in]] = False
            x[idx], v[idx], ij[idx] = xn, vn, new_cell
            tau[idx] = ti - step
            idx = idx[hit]
        # Out of events: keep the rest of the period inside the cell.
        xi, vi, ci = x[idx], v[idx], ij[idx]
        cell = batch[idx] * self.per_batch + ci[:, 0] * lay.m + ci[:, 1]
        xn, vn = _propagate(xi, vi, self.accel[cell], self.b[idx], tau[idx])
        x[idx] = np.clip(xn, ci * self.size, (ci + 1) * self.size)
        v[idx] = vn
        return events, idx.size, entries, exits, t_entry


def _kernels(b, t):
    """``E1 = (1 - e^{-bt}) / b``, ``E2 = (t - E1) / b`` and ``e^{-bt}``; their b -> 0 limits."""
    bt = b * t
    decay = np.exp(-bt)
    small = bt < 1e-4
    if not small.any():
        e1 = -np.expm1(-bt) / b
        return e1, (t - e1) / b, decay
    safe_b = np.where(small, 1.0, b)
    e1 = np.where(small, t * (1 - bt / 2 + bt * bt / 6), -np.expm1(-bt) / safe_b)
    e2 = np.where(small, t * t * (0.5 - bt / 6 + bt * bt / 24), (t - e1) / safe_b)
    return e1, e2, decay


def _propagate(x, v, a, b, t):
    """Closed-form solution of ``xdd = a - b xd`` after time ``t``; ``(K, 2)`` arrays."""
    e1, e2, decay = _kernels(b[:, None], t[:, None])
    return x + v * e1 + a * e2, v * decay + a * e1


def _first_exit(x, v, a, b, lo, hi, tau):
    """Earliest time in ``[0, tau]`` at which an object leaves its cell.

    Returns ``t (K,)`` (``inf`` if it stays), the axis ``(K,)`` and the side ``(K,)``
    (0: through ``lo``, 1: through ``hi``).
    """
    b2 = b[:, None]
    # The one extremum of x(t): v(t_e) = 0, t_e = log(1 + b r) / b with r = -v0 / a.
    with np.errstate(divide="ignore", invalid="ignore"):
        r = -v / a
        t_ext = np.where(b2 > 0, np.log1p(b2 * r) / np.where(b2 > 0, b2, 1.0), r)
    t_ext = np.where((r > 0) & np.isfinite(t_ext), t_ext, np.inf)
    t1 = np.minimum(t_ext, tau[:, None])
    x1, _ = _propagate_axis(x, v, a, b2, t1)
    x2, _ = _propagate_axis(x, v, a, b2, np.broadcast_to(tau[:, None], x.shape))
    out1 = (x1 > hi) | (x1 < lo)
    out2 = (x2 > hi) | (x2 < lo)
    t_hit = np.full(x.shape, np.inf)
    side = np.zeros(x.shape, int)
    cand = out1 | out2
    if cand.any():
        k, ax = np.nonzero(cand)
        seg1 = out1[k, ax]
        xe = np.where(seg1, x1[k, ax], x2[k, ax])
        s = (xe > hi[k, ax]).astype(int)
        bound = np.where(s == 1, hi[k, ax], lo[k, ax])
        ta = np.where(seg1, 0.0, t1[k, ax])
        tb = np.where(seg1, t1[k, ax], tau[k])
        t_hit[k, ax] = _root(x[k, ax], v[k, ax], a[k, ax], b[k], bound, ta, tb)
        side[k, ax] = s
    axis = np.argmin(t_hit, -1)
    rows = np.arange(len(x))
    return t_hit[rows, axis], axis, side[rows, axis]


def _propagate_axis(x, v, a, b, t):
    e1, e2, decay = _kernels(b, t)
    return x + v * e1 + a * e2, v * decay + a * e1


def _root(x0, v0, a, b, bound, ta, tb):
    """First root of ``x(t) = bound`` on ``[ta, tb]``, where ``x`` is monotone and crosses.

    Safeguarded Newton: a Newton step that leaves the bracket becomes a bisection.
    """
    lo_t, hi_t = ta.copy(), tb.copy()
    f_lo = _propagate_axis(x0, v0, a, b, lo_t)[0] - bound
    t = 0.5 * (lo_t + hi_t)
    for _ in range(_NEWTON_ITERATIONS):
        xt, vt = _propagate_axis(x0, v0, a, b, t)
        f = xt - bound
        if np.all((np.abs(f) < _ROOT_XTOL) | (hi_t - lo_t < _ROOT_TOL)):
            break
        same = np.sign(f) == np.sign(f_lo)
        lo_t = np.where(same, t, lo_t)
        f_lo = np.where(same, f, f_lo)
        hi_t = np.where(same, hi_t, t)
        with np.errstate(divide="ignore", invalid="ignore"):
            newton = t - f / vt
        inside = (newton >= lo_t) & (newton <= hi_t)
        t = np.where(inside, newton, 0.5 * (lo_t + hi_t))
    return np.clip(t, ta, tb)


def _reflect(v, axis, slope):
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
