"""The MuJoCo twin: the generated model (`lsan_mj.twin.model`) as a `dm_env` environment.

Built on dm_control (`dm_control.mujoco.Physics`, `dm_control.rl.control.Environment`):

* **action**: ``(A,)`` actuator height commands, metres, one per entry of
  ``layout.actuators`` in that order (the ``(n+1, m+1)`` grid of a `controllers` Command
  restricted to ``layout.actuator_mask``: ``heights[layout.actuator_mask]``; the grid
  itself is accepted too, its non-actuator points ignored). They go to
  the position servos ``act_{ia}_{ja}`` through ``data.ctrl``, held for one control step.
* **observation**: ``positions`` ``(N, 2)``, the objects' horizontal positions (metres) as
  the tracker sees them (`lsan_mj.tracker.Tracker`: sample rate, delay and Gaussian noise of
  ``scenario.tracker``), and ``heights`` ``(A,)``, the measured slide positions (metres).
* **control timestep**: ``scenario.controller.period``; the physics runs
  ``period / scenario.twin.timestep`` steps per action (an integer, or `ScenarioError`).
* **reward**: the fraction of objects inside the reference cell.
* **termination**: discount 0 when every object is lost over a wall (nothing left to
  convey); the episode is otherwise truncated (discount 1) at ``scenario.duration``.

`run` drives the same ``controllers.make(scenario)`` code closed loop (a batch of one) and
returns the foundation's result schema plus the twin's own figures. Arrival times are
tracked at every physics step, so their resolution is the physics timestep; the
`Trajectory` is sampled at control instants. A divergence (a non-finite state or any
MuJoCo warning) raises `TwinDivergence`, which carries the partial trajectory and summary.
"""

from __future__ import annotations

import collections
import dataclasses
import time as _time
from collections.abc import Callable
from typing import Any

import dm_env
import mujoco
import numpy as np
from dm_control import mujoco as dm_mujoco
from dm_control.mujoco import wrapper
from dm_control.rl import control
from dm_env import specs

from lsan_mj.errors import Interrupted, TwinDivergence
from lsan_mj.scenario import Scenario, ScenarioError
from lsan_mj.tracker import Tracker
from lsan_mj.twin.names import Addresses
from lsan_mj.twin.names import name as _name

__all__ = [
    "check_scenario",
    "TwinDivergence",
    "Tracker",
    "TwinPhysics",
    "ConveyorTask",
    "make_environment",
    "n_sub_steps",
    "run",
]

_TIME_EPS = 1e-9  # s, time comparisons (lsan_mj.tracker.TIME_EPS)
# Tolerance on "is an integer multiple", relative; dm_control's compute_n_steps uses 1e-8.
_MULTIPLE_RTOL = 1e-8
LOST_DROP = 0.01
"""m. An object lower than it rested at the start by more than its size or this (1 cm,
whichever is larger) has fallen off the surface: MuJoCo's soft contacts sink a resting
object by 0.6-2.7 mm (docs/seams.md), and the surface never sinks below its start."""
AIRBORNE_TIME = 0.2
"""s. An object out of contact with every panel for longer than this has left the
surface (reported): a ballistic hop of 0.2 s rises g t^2 / 8 = 4.9 cm at 9.81 m/s^2.
Checked at every control instant, so spans are known to a control period."""
RESIDUAL_BOUND = 0.01
"""Share of the shorter cell side. A corner constraint violated by more (2 cm on 2 m
cells, 3 mm on 0.3 m ones; runs at the twin scenarios' steps stay under 0.5 mm) means
the panels no longer sit on their tips: the timestep is too long for the mechanism."""


def n_sub_steps(scenario: Scenario) -> int:
    """Physics steps per control step, ``period / timestep``; `ScenarioError` if not whole."""
    period, dt = scenario.controller.period, scenario.twin.timestep
    ratio = period / dt
    k = round(ratio)
    if k < 1 or abs(ratio - k) > _MULTIPLE_RTOL * ratio:
        raise ScenarioError(
            f"[twin] timestep = {dt:g}: the control period ([controller] period = {period:g} s) "
            f"must be a whole multiple of it (period / timestep = {ratio:.6g})")
    return int(k)


SPAWN_DROP = 1e-3
"""m: a fed object is put this far above its resting height on the plate (ours: clear of
the contact margin, a fall of 14 ms that lands at 0.14 m/s)."""


def park_spot(layout) -> list[float]:
    """Where delivered objects are held out of play (twin and videos): off the footprint
    (a cell's extent south-west of the surface) and under it, metres."""
    ex, ey = layout.extent
    return [-ex, -ey, -2.0 * layout.stroke]


class TwinPhysics(dm_mujoco.Physics):
    """`dm_control.mujoco.Physics` that calls ``substep_hook()`` after every ``mj_step``.

    ``step(nstep)`` runs ``nstep`` single ``mj_step`` calls (not one batched call) so the
    twin can track arrivals and check for divergence at physics-step resolution.
    """

    substep_hook: Callable[[], None] | None = None
    end_time: float = np.inf
    """No step goes past this time, s (a run's last control step may be shorter)."""

    def step(self, nstep: int = 1) -> None:
        m, d = self.model.ptr, self.data.ptr
        hook = self.substep_hook
        if np.isfinite(self.end_time):
            left = round((self.end_time - d.time) / m.opt.timestep)
            nstep = max(0, min(nstep, left))
        with self.check_invalid_state():
            for _ in range(nstep):
                mujoco.mj_step(m, d)
                if hook is not None:
                    hook()


class ConveyorTask(control.Task):
    """Convey every object into the reference cell (see the module docstring)."""

    def __init__(self, scenario: Scenario, physics: TwinPhysics):
        self.scenario = scenario
        self.layout = layout = scenario.layout
        m = physics.model
        # Named access, resolved once to index arrays (lsan_mj.twin.names).
        self.addresses = adr = Addresses(m, layout, scenario.n_objects)
        self._act_ids = adr.actuators
        self._slide_qadr = adr.slide_qpos
        self._obj_q = adr.object_xyz
        self._obj_v = adr.object_qvel[:, None] + np.arange(2)
        count = len(layout.actuators)
        if m.nu and m.actuator_ctrllimited[self._act_ids].all():
            lo, hi = m.actuator_ctrlrange[self._act_ids].T
        else:
            lo = np.zeros(count)
            hi = np.full(count, layout.stroke)
        self._action_spec = specs.BoundedArray(
            (count,), np.float64, lo.copy(), hi.copy(), name="heights")
        self.tracker = Tracker(scenario.tracker, period=scenario.controller.period)
        self._plates = adr.plate_geoms if layout.cells.size else np.zeros(0, int)
        self._object_of_geom = np.full(m.ngeom, -1)
        if scenario.n_objects:
            self._object_of_geom[adr.object_geoms] = np.arange(scenario.n_objects)
        self.reference = np.array(scenario.reference)
        # Exit (`lsan_mj.exits`): objects past the opening are delivered, then parked.
        self.exit = scenario.exit_opening()
        self._object_geoms = adr.object_geoms if scenario.n_objects else np.zeros(0, int)
        self._contype = m.geom_contype[self._object_geoms].copy()
        self._conaffinity = m.geom_conaffinity[self._object_geoms].copy()
        self.delivered = np.zeros(scenario.n_objects, bool)
        self.parked = np.zeros(scenario.n_objects, bool)
        self.exit_time = np.full(scenario.n_objects, np.nan)
        # Continuous feed (`lsan_mj.feed`, `set_feed`): objects parked until their time.
        self.spawn_time = np.zeros(scenario.n_objects)  # s, planned
        self.spawn_xy = np.zeros((scenario.n_objects, 2))  # m, the inlet of each
        self.spawned_at = np.zeros(scenario.n_objects)  # s, when each went on (NaN: not yet)
        self.spawned = np.ones(scenario.n_objects, bool)
        self._feeding = False
        self.on_substep: Callable[[float, np.ndarray], None] | None = None
        self._physics = physics
        physics.substep_hook = self._substep

    def set_feed(self, spawn_time: np.ndarray, spawn_xy: np.ndarray) -> None:
        """Feed object ``k`` at ``spawn_xy[k]`` (m) at ``spawn_time[k]`` (s); objects with a
        time > 0 stay parked (no contacts, under the surface) until then (before reset)."""
        self.spawn_time = np.asarray(spawn_time, float).copy()
        self.spawn_xy = np.asarray(spawn_xy, float).copy()
        self._feeding = bool((self.spawn_time > 0).any())
        m = self._physics.model
        # The free joint's quaternion and the shell's ball joint (`model.objects`): reset
        # to upright and still when an object goes on.
        n = self.scenario.n_objects
        spin = [m.joint(_name("obj", k, "spin")) for k in range(n)]
        self._spin_q = np.array([j.qposadr[0] for j in spin], int)
        self._spin_v = np.array([j.dofadr[0] for j in spin], int)
        from lsan_mj.twin.model.params import object_geometry

        self._rest, _ = object_geometry(self.scenario.objects.shape, self.scenario.objects.size)

    # -- state views -------------------------------------------------------------------

    def object_xyz(self, physics) -> np.ndarray:
        """``(N, 3)`` object positions, metres."""
        return physics.data.qpos[self._obj_q]

    def object_velocity(self, physics) -> np.ndarray:
        """``(N, 2)`` horizontal object velocities, m/s."""
        return physics.data.qvel[self._obj_v]

    def actuator_heights(self, physics) -> np.ndarray:
        """``(A,)`` measured slide positions, metres."""
        return physics.data.qpos[self._slide_qadr]

    def actuator_force(self, physics) -> np.ndarray:
        """``(A,)`` actuator forces, N."""
        return physics.data.actuator_force[self._act_ids]

    def lost(self, physics) -> np.ndarray:
        """``(N,)`` bool, objects over a wall: off the footprint or below the surface.

        An object is lost when it lies farther than its size off the cells, or lower than
        it rested at the start by more than its size or `LOST_DROP` (the laws only raise
        actuators above the level reference cell, so the surface never sinks below its
        start; the contact's own sink is a few millimetres).
        """
        xyz = self.object_xyz(physics)
        size = self.scenario.objects.size
        lx, ly = self.layout.extent
        x, y = xyz[:, 0], xyz[:, 1]
        outside = (x < -size) | (x > lx + size) | (y < -size) | (y > ly + size)
        outside |= ~self.layout.contains(np.clip(xyz[:, :2], 0.0, [lx, ly]))
        return ((outside | (xyz[:, 2] < self._z0 - max(size, LOST_DROP)))
                & ~self.delivered & self.spawned)

    def on_surface(self, physics) -> np.ndarray:
        """``(N,)`` bool, objects touching a panel's plate now (MuJoCo's contact list)."""
        d = physics.data
        ncon = d.ncon
        touching = np.zeros(self.scenario.n_objects, bool)
        if not ncon:
            return touching
        pairs = np.asarray(d.contact.geom[:ncon])
        plate = np.isin(pairs, self._plates)
        for a, b in ((0, 1), (1, 0)):
            hit = plate[:, b]
            if hit.any():
                k = self._object_of_geom[pairs[hit, a]]
                touching[k[k >= 0]] = True
        return touching

    def inside_reference(self, xy: np.ndarray) -> np.ndarray:
        """``(N,)`` bool, points inside the reference cell (`Layout.in_cell`)."""
        return self.layout.in_cell(xy, self.scenario.reference)

    # -- dm_control Task ------------------------------------------------------------------

    def initialize_episode(self, physics) -> None:
        key = mujoco.mj_name2id(physics.model.ptr, mujoco.mjtObj.mjOBJ_KEY, "home")
        if key >= 0:
            physics.reset(key)
        self._z0 = self.object_xyz(physics)[:, 2].copy()
        m = physics.model
        m.geom_contype[self._object_geoms] = self._contype  # parking changed them
        m.geom_conaffinity[self._object_geoms] = self._conaffinity
        self.delivered[:] = self.parked[:] = False
        self.exit_time[:] = np.nan
        pending = self.spawn_time > 0  # not yet fed: parked, NaN to the tracker
        self.spawned = ~pending
        self.spawned_at = np.where(pending, np.nan, 0.0)
        if pending.any():
            self.parked |= pending
            m.geom_contype[self._object_geoms[pending]] = 0
            m.geom_conaffinity[self._object_geoms[pending]] = 0
            self._z0[pending] = self._rest
        self.tracker.reset(physics.data.time, np.where(
            pending[:, None], np.nan, self.object_xyz(physics)[:, :2]))
        self.lost_ever = np.zeros(self.scenario.n_objects, bool)
        self.lost_at: dict[int, tuple[float, list[float]]] = {}

    def before_step(self, action, physics) -> None:
        action = np.asarray(action, float)
        if action.shape == self.layout.actuator_mask.shape:  # the (n+1, m+1) grid
            action = action[self.layout.actuator_mask]
        if action.shape != self._action_spec.shape:
            raise ValueError(f"action has shape {action.shape}, expected "
                             f"{self._action_spec.shape} (one height per layout.actuators) or "
                             f"the grid {self.layout.actuator_mask.shape}")
        physics.data.ctrl[self._act_ids] = action

    def after_step(self, physics) -> None:
        lost = self.lost(physics)
        xyz = self.object_xyz(physics)
        for k in np.flatnonzero(lost & ~self.lost_ever):
            self.lost_at[int(k)] = (float(physics.data.time), xyz[k].tolist())
        self.lost_ever |= lost

    def _substep(self) -> None:
        physics = self._physics
        d = physics.data
        xy = d.qpos[self._obj_q[:, :2]]
        if self._feeding:
            self._feed(physics)
            xy = d.qpos[self._obj_q[:, :2]]
        if self.exit is None and not self._feeding:
            self.tracker.capture(d.time, xy)
            if self.on_substep is not None:
                self.on_substep(d.time, xy)
            return
        if self.exit is not None:
            self._exits(physics)
        # Delivered objects are out of play: the laws see NaN (they ignore them), the
        # arrival bookkeeping sees them at the exit (they made it); objects not yet fed
        # too (NaN for the laws; where they are parked, off the surface, for the rest).
        gone = self.delivered[:, None]
        self.tracker.capture(d.time, np.where(gone | ~self.spawned[:, None], np.nan, xy))
        if self.on_substep is not None:
            self.on_substep(d.time, xy if self.exit is None else
                            np.where(gone, np.asarray(self.exit.point), xy))

    def _feed(self, physics) -> None:
        """Put on the plate the parked objects whose spawn time has come and whose inlet
        is clear (no object in play within two sizes of it)."""
        d, m = physics.data, physics.model
        due = ~self.spawned & (self.spawn_time <= d.time + 1e-12)
        waiting = np.flatnonzero(~self.spawned)
        if len(waiting):  # held still off the surface (as `_exits` holds delivered ones)
            d.qpos[self._obj_q[waiting]] = park_spot(self.layout)
            d.qvel[self.addresses.object_qvel[waiting, None] + np.arange(6)] = 0.0
        if not due.any():
            return
        r = self.scenario.objects.size
        live = self.spawned & ~self.parked
        xy = d.qpos[self._obj_q[:, :2]]
        lay = self.layout
        grid = np.zeros((lay.n + 1, lay.m + 1))
        grid[lay.actuator_mask] = self.actuator_heights(physics)
        for k in np.flatnonzero(due):
            p = self.spawn_xy[k]
            if live.any() and (np.linalg.norm(xy[live] - p, axis=-1) < 2 * r).any():
                continue  # the inlet is taken: try again next step
            q = self._obj_q[k]
            # Onto the plate under the inlet (its corners' heights, bilinear: the plate is
            # flat), at rest, upright, from 1 mm above its resting height.
            i, j = lay.cell_of(p)
            u, v = p / np.array(lay.cell_size) - (i, j)
            z = ((1 - u) * (1 - v) * grid[i, j] + u * (1 - v) * grid[i + 1, j]
                 + (1 - u) * v * grid[i, j + 1] + u * v * grid[i + 1, j + 1])
            d.qpos[q] = [p[0], p[1], z + self._rest + SPAWN_DROP]
            d.qpos[q[0] + 3:q[0] + 7] = [1.0, 0.0, 0.0, 0.0]
            d.qpos[self._spin_q[k]:self._spin_q[k] + 4] = [1.0, 0.0, 0.0, 0.0]
            d.qvel[self.addresses.object_qvel[k] + np.arange(6)] = 0.0
            d.qvel[self._spin_v[k] + np.arange(3)] = 0.0
            g = self._object_geoms[k]
            m.geom_contype[g], m.geom_conaffinity[g] = self._contype[k], self._conaffinity[k]
            self.spawned[k], self.parked[k] = True, False
            self.spawned_at[k] = d.time
            live[k] = True
            xy[k] = p

    def _exits(self, physics) -> None:
        """Deliver objects whose centre crossed the exit; park those past the chute's
        start (no contacts, held still under the surface)."""
        from lsan_mj.twin.model.params import PARK_DISTANCE

        d, m, ex = physics.data, physics.model, self.exit
        xyz = d.qpos[self._obj_q]
        new = ~self.delivered & ex.crossed(xyz[:, :2])
        if new.any():
            self.delivered |= new
            self.exit_time[new] = d.time
        past = (xyz[:, ex.axis] - ex.edge) * (1.0 if ex.side else -1.0)
        park = self.delivered & ~self.parked & (past > PARK_DISTANCE
                                                * self.scenario.objects.size)
        if park.any():
            self.parked |= park
            m.geom_contype[self._object_geoms[park]] = 0
            m.geom_conaffinity[self._object_geoms[park]] = 0
        if self.parked.any():
            k = np.flatnonzero(self.parked)
            d.qpos[self._obj_q[k]] = park_spot(self.layout)
            d.qvel[self.addresses.object_qvel[k, None] + np.arange(6)] = 0.0

    def action_spec(self, physics) -> specs.BoundedArray:
        return self._action_spec

    def observation_spec(self, physics) -> collections.OrderedDict:
        n, a = self.scenario.n_objects, len(self.layout.actuators)
        return collections.OrderedDict(
            positions=specs.Array((n, 2), np.float64, name="positions"),
            heights=specs.Array((a,), np.float64, name="heights"))

    def get_observation(self, physics) -> collections.OrderedDict:
        return collections.OrderedDict(
            positions=self.tracker.observe(physics.data.time),
            heights=self.actuator_heights(physics).copy())

    def get_reward(self, physics) -> float:
        inside = self.inside_reference(self.object_xyz(physics)[:, :2]) | self.delivered
        return float(inside.mean())

    def get_termination(self, physics) -> float | None:
        return 0.0 if self.lost_ever.all() else None


def make_physics(scenario: Scenario) -> TwinPhysics:
    """The compiled model of `lsan_mj.twin.model.build_model` with the scenario's timestep."""
    from lsan_mj.twin import model as model_builder

    m = model_builder.build_model(scenario)
    # The twin owns the timestep (scenario [twin] timestep, seconds).
    m.opt.timestep = scenario.twin.timestep
    return TwinPhysics.from_model(wrapper.MjModel(m))


def check_scenario(scenario: Scenario) -> None:
    """Refuse, before any work, a scenario the twin cannot run: one `ScenarioError` for a
    timestep that does not divide the control period, a start other than level, objects
    larger than a cell or that would start overlapping. `make_environment` refuses the
    same when it builds the twin; the CLI calls this before it starts anything."""
    from lsan_mj.twin.model import start_positions

    n_sub_steps(scenario)
    if scenario.actuators.start != "level":
        raise ScenarioError(f"[actuators] start = {scenario.actuators.start!r}: the twin starts "
                            "level (its objects rest on the flat surface); use \"level\" to "
                            "compare the engines")
    size, side = scenario.objects.size, min(scenario.layout.cell_size)
    if 2 * size > side:
        raise ScenarioError(f"[objects] size = {size:g}: the twin's objects must fit on a cell "
                            f"(radius or half side at most half the smaller cell side, "
                            f"{side / 2:g} m)")
    start_positions(scenario)


def make_environment(scenario: Scenario, *, physics: TwinPhysics | None = None
                     ) -> control.Environment:
    """The twin as a `dm_env.Environment` (`dm_control.rl.control.Environment`).

    ``physics`` defaults to `make_physics` (pass one to run a hand-made model).
    """
    k = n_sub_steps(scenario)
    from lsan_mj.twin.model import twin_actuators

    scenario, _ = twin_actuators(scenario)  # the default actuator where none is named
    if scenario.actuators.start != "level":
        raise ScenarioError(f"[actuators] start = {scenario.actuators.start!r}: the twin starts "
                            "level (its objects rest on the flat surface); use \"level\" to "
                            "compare the engines")
    physics = make_physics(scenario) if physics is None else physics
    physics.model.opt.timestep = scenario.twin.timestep
    task = ConveyorTask(scenario, physics)
    # The run ends at the scenario's duration, to a whole timestep: a duration that is not
    # whole control periods ends with a shorter last step (as the analytic engine's).
    dt = scenario.twin.timestep
    physics.end_time = dt * max(1, round(scenario.duration / dt))
    # Half a timestep short, so that dm_control's step count (time_limit / control step)
    # ends on the step that reaches end_time, however the quotient rounds.
    return control.Environment(physics, task, time_limit=physics.end_time - dt / 2,
                               n_sub_steps=k, legacy_step=False)


class _Monitor:
    """Per-physics-step bookkeeping of `run`: arrivals, peaks, divergence."""

    def __init__(self, scenario: Scenario, task: ConveyorTask, physics: TwinPhysics):
        from lsan_mj.metrics import ArrivalTracker

        self.arrivals = ArrivalTracker(scenario.layout, scenario.reference,
                                       (1, scenario.n_objects))
        self.task, self.physics = task, physics
        self._warnings = physics.data.warning.number  # a live view
        self.peak_force = 0.0
        self.peak_residual = 0.0
        self.dt = scenario.twin.timestep
        self.t_ok = float(physics.data.time)
        """Time of the last physics step that passed the checks, s."""

    def __call__(self, t: float, xy: np.ndarray) -> None:
        d = self.physics.data
        # MuJoCo resets the state (time included) on a bad qpos/qvel/qacc, so the step's
        # time is taken from the last good step.
        if self._warnings.any():
            names = [w for w, c in zip(mujoco.mjtWarning.__members__, self._warnings,
                                       strict=False) if c]
            raise _Diverged(f"MuJoCo warning {', '.join(names)} in the step ending at "
                            f"t = {self.t_ok + self.dt:.4f} s")
        if not np.isfinite(xy).all():
            raise _Diverged(f"non-finite object position at t = {self.t_ok + self.dt:.4f} s")
        self.t_ok = float(t)
        self.arrivals.observe(t, xy[None])
        f = np.abs(d.actuator_force[self.task._act_ids]).max(initial=0.0)
        if f > self.peak_force:
            self.peak_force = float(f)
        # Equality constraints come first among the efc rows, d.ne of them (MuJoCo docs,
        # "Constraint model"); efc_pos of a connect constraint is its violation in metres.
        ne = d.ne
        if ne:
            r = np.abs(d.efc_pos[:ne]).max()
            if r > self.peak_residual:
                self.peak_residual = float(r)


class _Diverged(Exception):
    pass


class _Airborne:
    """Spans during which objects touched no panel, at control instants (`AIRBORNE_TIME`)."""

    def __init__(self, n: int):
        self.since = np.full(n, np.nan)  # time the current span began; NaN: on a panel
        self.long: list[dict[str, float | int]] = []
        self.t = 0.0

    def update(self, t: float, touching: np.ndarray, lost: np.ndarray | None,
               delivered: np.ndarray | None = None) -> None:
        self.t = t
        if delivered is not None:  # left through the exit: its drop off the edge is no fault
            self.since[delivered] = np.nan
        off = ~touching if lost is None else ~touching & ~lost  # lost ones are counted lost
        if delivered is not None:
            off &= ~delivered
        start = off & np.isnan(self.since)
        self.since[start] = t
        for k in np.flatnonzero(~off & ~np.isnan(self.since)):
            self._close(int(k), t)

    def _close(self, k: int, t: float) -> None:
        if t - self.since[k] > AIRBORNE_TIME + _TIME_EPS:
            self.long.append({"object": k, "from": float(self.since[k]), "to": t,
                              "duration": t - float(self.since[k])})
        self.since[k] = np.nan

    def spans(self) -> list[dict[str, float | int]]:
        """Every span longer than `AIRBORNE_TIME`, the open ones up to the last instant."""
        out = list(self.long)
        for k in np.flatnonzero(~np.isnan(self.since)):
            if self.t - self.since[k] > AIRBORNE_TIME + _TIME_EPS:
                out.append({"object": int(k), "from": float(self.since[k]), "to": self.t,
                            "duration": self.t - float(self.since[k])})
        return sorted(out, key=lambda a: (a["from"], a["object"]))


def _alerts(scenario: Scenario, summary: dict[str, Any]) -> list[str]:
    """What a user must hear about a twin run, one line each (the CLI prints them on
    stderr in every output mode): lost objects, objects that left the surface, a
    constraint residual past `RESIDUAL_BOUND`."""
    out = []
    lost = summary["lost_objects"]
    if lost:
        first = lost[0]
        out.append(f"{len(lost)} of {scenario.n_objects} objects lost over a wall (first: "
                   f"object {first['object']} at t = {first['time']:.2f} s)")
    air = summary["airborne"]
    if air:
        worst = max(air, key=lambda a: a["duration"])
        objs = sorted({a["object"] for a in air})
        out.append(f"{len(objs)} object{'s' if len(objs) > 1 else ''} left the surface "
                   f"for more than {AIRBORNE_TIME:g} s "
                   f"({len(air)} times; longest: object {worst['object']}, "
                   f"{worst['duration']:.2f} s from t = {worst['from']:.2f} s)")
    bound = RESIDUAL_BOUND * min(scenario.layout.cell_size)
    res = summary["max_constraint_residual"]
    if res > bound:
        out.append(f"corner constraint residual {1e3 * res:.1f} mm > {1e3 * bound:.1f} mm "
                   f"({RESIDUAL_BOUND:.0%} of the cell): the panels left their tips; "
                   f"shorten [twin] timestep (now {scenario.twin.timestep:g} s)")
    return out


def run(scenario: Scenario, *, progress: Callable[[float], None] | None = None,
        observer: Callable[[Any, float], None] | None = None):
    """Run the scenario's controller closed loop on the twin.

    Args:
      scenario: the run description; ``scenario.twin`` and ``scenario.tracker`` set the
        physics and what the controller sees.
      progress: called with the simulated time done, seconds, about once per simulated
        second.
      observer: called ``(physics, sim time)`` once after the reset and after every
        physics step (read-only use, e.g. `lsan_mj.render.TwinVideo.observe`).
    Returns:
      `RunResult` whose summary holds the foundation's keys (engine = "mujoco",
      controller, converged_at, first_all_inside, arrival_times, final_positions,
      sim_time, wall_time) and the twin's: ``peak_actuator_force`` (N),
      ``max_constraint_residual`` (m), ``objects_lost`` (count) and ``lost_objects``
      (``{"object": k, "time": s, "position": [x, y, z] m}`` where each was first seen
      lost, at a control instant), ``warnings`` (MuJoCo warning counts by name),
      ``timestep`` (s), ``n_sub_steps``, ``start_shift`` (m, the largest distance an
      object was moved off a wall at the start, `lsan_mj.twin.model.start_positions`) and
      ``start_shifted`` (``{"object": k, "shift": m}`` for each moved object),
      ``contact`` (the ``[twin] contact`` mode), ``contact_settings`` (cone, impratio,
      noslip_iterations, solref as run) and ``creep_floor`` (m/s, `lsan_mj.twin.creep`:
      objects slower than this are at rest as far as the twin can tell; None if
      frictionless).
    Raises:
      TwinDivergence: on a non-finite state or any MuJoCo warning, with the partial
        trajectory and summary attached.
    """
    import controllers
    from lsan_mj import limits
    from lsan_mj.exits import exit_summary
    from lsan_mj.trajectory import RunResult, Trajectory
    from lsan_mj.twin.creep import creep_floor
    from lsan_mj.twin.model import twin_actuators

    limits.check_run(scenario, "mujoco")  # OutOfBounds before any work
    wall0 = _time.perf_counter()
    scenario, default_actuator = twin_actuators(scenario)
    original = scenario  # what the run saves (with its [feed])
    spawn_times = None
    if scenario.feed is not None:
        # The pool (`lsan_mj.feed`): one body per object, fed ones built off the surface
        # (south-west of it, 3 sizes apart) and parked there until their time.
        from lsan_mj.feed import pool

        spawn_times, inlets = pool(scenario)
        r = scenario.objects.size
        ex, ey = scenario.layout.extent
        start = inlets.copy()
        later = np.flatnonzero(spawn_times > 0)
        start[later] = np.stack([-ex - 3 * r * (1 + np.arange(len(later))),
                                 np.full(len(later), -ey - 3 * r)], -1)
        scenario = scenario.replace(objects=dataclasses.replace(scenario.objects,
                                                                positions=start), feed=None)
    env = make_environment(scenario)
    physics, task = env.physics, env.task
    if spawn_times is not None:
        task.set_feed(spawn_times, inlets)
    layout = scenario.layout
    controller = controllers.make(scenario)
    monitor: _Monitor | None = None
    # Where the model placed the objects (its home key, `start_positions`, computed once
    # when the model was built): the shift off the walls against the scenario's points.
    home = physics.model.key_qpos[physics.model.name2id("home", "key")]
    shift = np.linalg.norm(home[task._obj_q[:, :2]] - scenario.objects.positions, axis=-1)
    shift[shift < 1e-12] = 0.0
    airborne = _Airborne(scenario.n_objects)

    rec: dict[str, list[np.ndarray]] = {k: [] for k in (
        "time", "positions", "velocities", "observed", "commands", "heights")}
    grid = np.zeros((layout.n + 1, layout.m + 1))

    def record(ts: dm_env.TimeStep) -> np.ndarray:
        obs = ts.observation["positions"]
        command = controller(obs[None])
        cmd = np.asarray(command.heights, float)[0]
        h = grid.copy()
        h[layout.actuator_mask] = ts.observation["heights"]
        rec["time"].append(physics.data.time)
        rec["positions"].append(np.where((task.delivered | ~task.spawned)[:, None], np.nan,
                                         task.object_xyz(physics)[:, :2]))
        rec["velocities"].append(task.object_velocity(physics).copy())
        rec["observed"].append(obs)
        rec["commands"].append(cmd)
        rec["heights"].append(h)
        airborne.update(float(physics.data.time), task.on_surface(physics),
                        task.lost_ever if hasattr(task, "lost_ever") else None,
                        task.delivered | ~task.spawned)  # not yet fed: no fault either
        return cmd[layout.actuator_mask]

    tw = scenario.twin

    def results(error: str | None):
        traj = Trajectory(
            time=np.array(rec["time"]), positions=np.array(rec["positions"]),
            velocities=np.array(rec["velocities"]), observed=np.array(rec["observed"]),
            commands=np.array(rec["commands"]), heights=np.array(rec["heights"]),
            meta={"engine": "mujoco", "scenario": original.to_toml(), "name": scenario.name},
        )
        final = traj.positions[-1] if len(traj.time) else scenario.objects.positions
        summary: dict[str, Any] = {"engine": "mujoco", "scenario": scenario.name,
                                   "controller": scenario.controller.name}
        summary.update(monitor.arrivals.summary(0) if monitor else {})
        warn = physics.data.warning.number
        lost = getattr(task, "lost_at", {})
        summary.update(
            final_positions=[None if np.isnan(p).any() else p.tolist()
                             for p in np.asarray(final, float)],
            **exit_summary(task.exit_time, float(traj.time[-1]) if len(traj.time) else 0.0),
            sim_time=float(traj.time[-1]) if len(traj.time) else 0.0,
            wall_time=_time.perf_counter() - wall0,
            peak_actuator_force=monitor.peak_force if monitor else 0.0,
            max_constraint_residual=monitor.peak_residual if monitor else 0.0,
            objects_lost=len(lost),
            lost_objects=[{"object": k, "time": t, "position": xyz}
                          for k, (t, xyz) in sorted(lost.items())],
            warnings={name: int(c) for name, c in zip(mujoco.mjtWarning.__members__, warn,
                                                     strict=False) if c},
            timestep=scenario.twin.timestep,
            n_sub_steps=n_sub_steps(scenario),
            contact=scenario.twin.contact,
            contact_settings={"cone": tw.cone, "impratio": tw.impratio,
                              "noslip_iterations": tw.noslip_iterations,
                              "solref": list(tw.solref)},
            creep_floor=creep_floor(scenario),
            start_shift=float(shift.max(initial=0.0)),
            start_shifted=[{"object": int(k), "shift": float(shift[k])}
                           for k in np.flatnonzero(shift > 0)],
            actuators={"time_constant": scenario.actuators.time_constant,
                       "speed_limit": scenario.actuators.speed_limit,
                       "default": default_actuator},
            airborne=airborne.spans(),
        )
        if original.feed is not None:
            from lsan_mj.feed import feed_summary
            from lsan_mj.validate.stall import stalls_of

            lost_times = np.full(scenario.n_objects, np.nan)
            for k, (t, _) in lost.items():
                lost_times[k] = t
            stalls = stalls_of(RunResult(traj, summary), scenario) if len(traj.time) else []
            summary["stalls"] = [st.to_dict() for st in stalls]
            summary.update(feed_summary(task.spawned_at, task.exit_time, summary["sim_time"],
                                        traj.time, lost_times=lost_times, stalls=stalls))
        summary["alerts"] = _alerts(scenario, summary)
        if error is not None:
            summary["diverged"] = error
        traj.meta["summary"] = summary  # what `lsan rerun` compares against
        return traj, summary

    ts = env.reset()
    monitor = _Monitor(scenario, task, physics)
    monitor.arrivals.observe(physics.data.time, task.object_xyz(physics)[None, :, :2])
    task.on_substep = monitor
    if observer is not None:
        observer(physics, float(physics.data.time))

        def on_substep(t: float, xy: np.ndarray) -> None:
            monitor(t, xy)
            observer(physics, float(t))

        task.on_substep = on_substep
    steps_per_report = max(1, round(1.0 / scenario.controller.period))
    step = 0
    try:
        action = record(ts)
        while True:
            ts = env.step(action)
            step += 1
            if ts.last():
                record(ts)
                break
            action = record(ts)
            if progress is not None and step % steps_per_report == 0:
                progress(float(physics.data.time))
    except (_Diverged, control.PhysicsError) as e:
        message = f"twin diverged: {e}".replace("\n", " ")
        traj, summary = results(message)
        raise TwinDivergence(message, time=monitor.t_ok + scenario.twin.timestep,
                             trajectory=traj, summary=summary) from None
    except KeyboardInterrupt:
        # Ctrl-C or SIGTERM midway: keep the control instants recorded in full.
        done = min(len(v) for v in rec.values())
        if done == 0:
            raise
        for v in rec.values():
            del v[done:]
        message = f"interrupted at t = {rec['time'][-1]:.2f} s"
        traj, summary = results(None)
        summary["interrupted"] = message
        raise Interrupted(message, time=float(rec["time"][-1]), trajectory=traj,
                          summary=summary) from None
    finally:
        task.on_substep = None
    if progress is not None:
        progress(float(physics.data.time))
    traj, summary = results(None)
    return RunResult(trajectory=traj, summary=summary)
