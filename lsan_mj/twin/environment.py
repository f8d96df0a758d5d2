"""The MuJoCo twin: the generated model (`lsan_mj.twin.model`) as a `dm_env` environment.

Built on dm_control (`dm_control.mujoco.Physics`, `dm_control.rl.control.Environment`):

* **action**: ``(A,)`` actuator height commands, metres, one per entry of
  ``layout.actuators`` in that order (the ``(n+1, m+1)`` grid of a `controllers` Command
  restricted to ``layout.actuator_mask``: ``heights[layout.actuator_mask]``; the grid
  itself is accepted too, its non-actuator points ignored). They go to
  the position servos ``act_{ia}_{ja}`` through ``data.ctrl`` (the kinematic surface's
  numpy servos through ``data.userdata``, `TwinPhysics.surface`), held for one control step.
* **observation**: ``positions`` ``(N, 2)``, the objects' horizontal positions (metres) as
  the tracker sees them (`lsan_mj.tracker.Tracker`: sample rate, delay and Gaussian noise of
  ``scenario.tracker``), and ``heights`` ``(A,)``, the measured slide positions (metres).
* **control timestep**: ``scenario.controller.period``; the physics runs
  ``period / scenario.twin.timestep`` steps per action (an integer, or `ScenarioError`).
* **reward**: the fraction of objects inside the reference cell.
* **termination**: discount 0 when every object is lost over a wall (nothing left to
  convey); the episode is otherwise truncated (discount 1) at ``scenario.duration``.

The closed-loop run on it is `lsan_mj.twin.closed_loop.run`.
"""

from __future__ import annotations

import collections
import warnings
from collections.abc import Callable

import mujoco
import numpy as np

with warnings.catch_warnings():
    # dm_control picks its own GL backend when imported, GLFW first while MUJOCO_GL is
    # unset; without a display GLFW warns ("GLFWError: ... DISPLAY environment variable is
    # missing") and dm_control moves on. The twin never renders through dm_control
    # (lsan_mj.render uses mujoco.Renderer, whose GL starts lazily: lsan_mj.offscreen), so
    # importing this module stays silent.
    warnings.simplefilter("ignore")
    from dm_control import mujoco as dm_mujoco
from dm_control.mujoco import wrapper
from dm_control.rl import control
from dm_env import specs

from lsan_mj.scenario import Scenario, ScenarioError
from lsan_mj.tracker import Tracker
from lsan_mj.twin.names import Addresses
from lsan_mj.twin.names import name as _name
from lsan_mj.twin.sleep import Sleep, equality_rows
from lsan_mj.twin.steplog import StepLog

__all__ = [
    "check_scenario",
    "Tracker",
    "TwinPhysics",
    "ConveyorTask",
    "StepLog",
    "make_environment",
    "make_physics",
    "n_sub_steps",
    "park_spot",
]

# Tolerance on "is an integer multiple", relative; dm_control's compute_n_steps uses 1e-8.
_MULTIPLE_RTOL = 1e-8
LOST_DROP = 0.01
"""m. An object lower than it rested at the start by more than its size or this (1 cm,
whichever is larger) has fallen off the surface: MuJoCo's soft contacts sink a resting
object by 0.6-2.7 mm (docs/seams.md), and the surface never sinks below its start."""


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
    """`dm_control.mujoco.Physics` whose ``step(nstep)`` hands the ``nstep`` physics steps
    to ``stepper`` (`ConveyorTask` installs its own, which tracks arrivals and checks for
    divergence at physics-step resolution); without one, a single ``mj_step(m, d, nstep)``.
    """

    stepper: Callable[[int], None] | None = None
    surface = None
    """The kinematic surface (`lsan_mj.twin.model.KinematicSurface`), whose ``step(model,
    data)`` is each physics step in place of ``mj_step``, its tips' state in
    ``data.userdata``; None: the mechanism's MuJoCo tips and ``mj_step``."""
    end_time: float = np.inf
    """No step goes past this time, s (a run's last control step may be shorter)."""

    def step(self, nstep: int = 1) -> None:
        m, d = self.model.ptr, self.data.ptr
        if np.isfinite(self.end_time):
            left = round((self.end_time - d.time) / m.opt.timestep)
            nstep = max(0, min(nstep, left))
        with self.check_invalid_state():
            if self.stepper is not None:
                self.stepper(nstep)
            elif self.surface is not None:
                for _ in range(nstep):
                    self.surface.step(m, d)
            elif nstep:
                mujoco.mj_step(m, d, nstep)


class ConveyorTask(control.Task):
    """Convey every object into the reference cell (see the module docstring)."""

    def __init__(self, scenario: Scenario, physics: TwinPhysics):
        self.scenario = scenario
        self.layout = layout = scenario.layout
        m = physics.model
        # Named access, resolved once to index arrays (lsan_mj.twin.names).
        self.addresses = adr = Addresses(m, layout, scenario.n_objects)
        # The tips' commands, heights and forces: (MjData field, (A,) index) of the
        # mechanism's actuators and slides, or of the kinematic surface's numpy servos.
        surf = physics.surface
        if surf is None:
            self._ctrl = ("ctrl", adr.actuators)
            self._height = ("qpos", adr.slide_qpos)
            self._force = ("actuator_force", adr.actuators)
        else:
            self._ctrl = ("userdata", surf.ctrl_adr)
            self._height = ("userdata", surf.height_adr)
            self._force = ("userdata", surf.force_adr)
        self._obj_q = adr.object_xyz
        self._obj_v = adr.object_qvel[:, None] + np.arange(2)
        count = len(layout.actuators)
        if surf is None and m.nu and m.actuator_ctrllimited[adr.actuators].all():
            lo, hi = m.actuator_ctrlrange[adr.actuators].T
        else:
            lo = np.zeros(count)
            hi = np.full(count, layout.stroke)
        self._action_spec = specs.BoundedArray(
            (count,), np.float64, lo.copy(), hi.copy(), name="heights")
        self.tracker = Tracker(scenario.tracker, period=scenario.controller.period)
        self._plates = adr.plate_geoms if layout.cells.size else np.zeros(0, int)
        self._is_plate = np.zeros(m.ngeom, bool)
        self._is_plate[self._plates] = True
        self._object_of_geom = np.full(m.ngeom, -1)
        if scenario.n_objects:
            self._object_of_geom[adr.object_geoms] = np.arange(scenario.n_objects)
        self.reference = np.array(scenario.reference)
        self._full = layout.is_full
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
        self._spin_q = self._spin_v = np.zeros(0, int)  # qpos/dof of the spins (`set_feed`)
        self._rest = 0.0  # m, an object's centre height at rest on a plate (`set_feed`)
        # Per episode (`initialize_episode` resets them): heights at the start, losses.
        self._z0 = np.zeros(scenario.n_objects)  # m
        self.lost_ever = np.zeros(scenario.n_objects, bool)
        """Objects seen lost over a wall at some control instant of this episode."""
        self.lost_at: dict[int, tuple[float, list[float]]] = {}
        """Object -> (time s, position [x, y, z] m) where it was first seen lost."""
        self.on_steps: Callable[[StepLog], None] | None = None
        """Called with the `StepLog` of each block of physics steps (a control step's, or
        one step's with an `observer`): the closed loop's bookkeeping, vectorized."""
        self.observer: Callable[[TwinPhysics, float], None] | None = None
        """Called ``(physics, time s)`` after every physics step, read-only (videos): the
        one consumer of the live state between steps. With one set, the physics steps in
        blocks of one (`on_steps` after each)."""
        self._log = StepLog(m.nq, getattr(physics.data, self._force[0]).size,
                            self._obj_q[:, :2], self._force[1],
                            None if self.exit is None else np.asarray(self.exit.point))
        # What the exit and the feed do between physics steps (`_edit`), resolved at each
        # change of the objects' state (`_held`): index arrays of the objects held still
        # off the surface and of those the exit watches.
        self._spot = np.array(park_spot(layout))
        self._wait_q = self._park_q = np.zeros((0, 3), int)
        self._wait_v = self._park_v = np.zeros((0, 6), int)
        self._watch = np.zeros(0, int)
        self._next_due = np.inf
        if self.exit is not None:
            self._past_edge = np.greater if self.exit.side else np.less
        # The per-run constants of the per-control-step checks (`lost`, `on_surface`).
        self._lost_box = np.array([-scenario.objects.size, *layout.extent])
        self._lost_box[1:] += scenario.objects.size
        self._lost_drop = max(scenario.objects.size, LOST_DROP)
        self._ne = equality_rows(m)
        # [twin] sleep (`lsan_mj.twin.sleep`; the kinematic surface cannot sleep).
        asleep = bool(m.opt.enableflags & mujoco.mjtEnableBit.mjENBL_SLEEP)
        self._sleep = Sleep(m, adr, self._object_geoms) if asleep else None
        self.bind(physics)
        physics.stepper = self._steps

    def bind(self, physics) -> None:
        """Read and write the state through ``physics`` (`lsan_mj.twin.batch_loop` hands
        each run a view of its batch rows)."""
        self._physics = physics
        self._d = _raw(physics.data)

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
        return _raw(physics.data).qpos[self._obj_q]

    def object_velocity(self, physics) -> np.ndarray:
        """``(N, 2)`` horizontal object velocities, m/s."""
        return _raw(physics.data).qvel[self._obj_v]

    def actuator_heights(self, physics) -> np.ndarray:
        """``(A,)`` measured slide positions, metres."""
        field, index = self._height
        return getattr(_raw(physics.data), field)[index]

    def actuator_force(self, physics) -> np.ndarray:
        """``(A,)`` actuator forces, N."""
        field, index = self._force
        return getattr(_raw(physics.data), field)[index]

    def lost(self, physics) -> np.ndarray:
        """``(N,)`` bool, objects over a wall: off the footprint or below the surface.

        An object is lost when it lies farther than its size off the cells, or lower than
        it rested at the start by more than its size or `LOST_DROP` (the laws only raise
        actuators above the level reference cell, so the surface never sinks below its
        start; the contact's own sink is a few millimetres).
        """
        xyz = _raw(physics.data).qpos[self._obj_q]
        x, y = xyz[:, 0], xyz[:, 1]
        lo, hx, hy = self._lost_box  # -size, lx + size, ly + size
        outside = (x < lo) | (x > hx) | (y < lo) | (y > hy)
        if self._full:  # every clipped point is on a cell, but for NaN (as `cell_of`)
            outside |= ~np.isfinite(xyz[:, :2]).all(-1)
        else:
            outside |= ~self.layout.contains(np.clip(xyz[:, :2], 0.0, self.layout.extent))
        return ((outside | (xyz[:, 2] < self._z0 - self._lost_drop))
                & ~self.delivered & self.spawned)

    def on_surface(self, physics) -> np.ndarray:
        """``(N,)`` bool, objects touching a panel's plate now (MuJoCo's contact list)."""
        d = _raw(physics.data)
        touching = np.zeros(self.scenario.n_objects, bool)
        if d.ncon:
            pairs = d.contact.geom  # (ncon, 2) geom ids
            plate, obj = self._is_plate[pairs], self._object_of_geom[pairs]
            # An object geom on one side, a plate on the other (-1: no object).
            hit = np.concatenate([obj[plate[:, 1], 0], obj[plate[:, 0], 1]])
            touching[hit[hit >= 0]] = True
        return touching if self._sleep is None else self._sleep.touching(d, touching)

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
        self.lost_at = {}
        if self._sleep is not None:
            self._sleep.reset()
        self._held()

    def before_step(self, action, physics) -> None:
        action = np.asarray(action, float)
        if action.shape == self.layout.actuator_mask.shape:  # the (n+1, m+1) grid
            action = action[self.layout.actuator_mask]
        if action.shape != self._action_spec.shape:
            raise ValueError(f"action has shape {action.shape}, expected "
                             f"{self._action_spec.shape} (one height per layout.actuators) or "
                             f"the grid {self.layout.actuator_mask.shape}")
        field, index = self._ctrl
        data = getattr(physics.data, field)
        if self._sleep is not None:
            self._sleep.command(self._d, data[index] != action)
        data[index] = action

    def after_step(self, physics) -> None:
        lost = self.lost(physics)
        xyz = self.object_xyz(physics)
        for k in np.flatnonzero(lost & ~self.lost_ever):
            self.lost_at[int(k)] = (float(physics.data.time), xyz[k].tolist())
        self.lost_ever |= lost

    def _steps(self, nstep: int) -> None:
        """``nstep`` physics steps as one block: after each, the exit's and the feed's
        state edits (`_edit`) and a copy of the state into the `StepLog`; then the
        tracker's frames from it and ``on_steps`` once. With an `observer`, blocks of one."""
        if self.observer is not None and nstep > 1:
            for _ in range(nstep):
                self._steps(1)
                if self._log.warned is not None:
                    return
            return
        physics = self._physics
        m, d = physics.model.ptr, physics.data.ptr
        step = mujoco.mj_step if physics.surface is None else physics.surface.step
        # Per step only copies (the state, forces, the equality rows); the indexing and
        # reductions run once per block (`StepLog`). d.ne is every equality's rows (no
        # equality is switched during a run) but while trees sleep (`equality_rows`).
        log, ne = self._log, self._ne
        edits = self.exit is not None or self._feeding
        log.start(nstep, ne)
        if edits:
            log.track(self.delivered, self.spawned)
        t, qbuf, fbuf, ebuf = log._time, log._qpos, log._force, log._efc
        qpos, force = d.qpos, getattr(d, self._force[0])
        warned = physics.data.warning.number
        sleep = self._sleep
        if sleep is not None and not edits and sleep.skip(log, m, d, nstep, force):
            nstep = 0  # every tree asleep: the time advanced (tests/test_sleep.py)
        waking = sleep is not None and sleep.waking
        for i in range(nstep):
            step(m, d)
            if waking:  # the wake's -0.0 N (`Sleep.command`) has done its work
                sleep.woken(d)
                waking = False
            if edits:
                self._edit(i)
            t[i] = d.time
            qbuf[i] = qpos
            fbuf[i] = force
            if d.ne == ne:  # the arena moves with ncon: read it at each step
                ebuf[i] = d.efc_pos[:ne]
            else:  # [twin] sleep: a sleeping tree's equalities make no rows
                ebuf[i] = 0.0
                ebuf[i, :d.ne] = d.efc_pos[:d.ne]
            if np.count_nonzero(warned):  # C-level (ndarray.any() goes through Python)
                log.k, log.warned = i + 1, i
                break
        else:
            if nstep:  # (a skipped block set its own)
                log.k = nstep
        self.tracker.capture_steps(log.time, log.seen)
        if self.on_steps is not None:
            self.on_steps(log)
        if self.observer is not None:
            self.observer(physics, float(d.time))

    def _edit(self, i: int) -> None:
        """The feed's and the exit's work after physics step ``i`` of a block: objects not
        yet fed or parked held still off the surface, fed objects put on, deliveries and
        parking (events recorded in the `StepLog`)."""
        d = self._d
        if self._feeding:
            if len(self._wait_q):  # held still off the surface (as the exit's parked ones)
                d.qpos[self._wait_q] = self._spot
                d.qvel[self._wait_v] = 0.0
            # The earliest spawn time of the objects waiting: none due before it.
            if self._next_due <= d.time + 1e-12:
                self._feed(i)
        if self.exit is not None:
            # Only an object in play past the exit's edge can be delivered or parked (a
            # parked one is delivered already; one waiting for the feed sits at
            # `park_spot`, off the opening's span): the rest of the test only then.
            if self._past_edge(d.qpos[self._watch], self.exit.edge).any():
                self._exits(i)
            if len(self._park_q):
                d.qpos[self._park_q] = self._spot
                d.qvel[self._park_v] = 0.0

    def _held(self) -> None:
        """Index arrays of `_edit` for the objects' state now (after a reset, a spawn, a
        parking)."""
        wait = np.flatnonzero(~self.spawned)
        self._wait_q = self._obj_q[wait]
        self._wait_v = self.addresses.object_qvel[wait, None] + np.arange(6)
        park = np.flatnonzero(self.parked)
        self._park_q = self._obj_q[park]
        self._park_v = self.addresses.object_qvel[park, None] + np.arange(6)
        self._next_due = float(self.spawn_time[wait].min(initial=np.inf))
        if self.exit is not None:
            self._watch = self._obj_q[~self.parked, self.exit.axis]

    def _feed(self, i: int) -> None:
        """Put on the plate the parked objects whose spawn time has come and whose inlet
        is clear (no object in play within two sizes of it), at step ``i`` of a block."""
        physics = self._physics
        d, m = physics.data, physics.model
        due = ~self.spawned & (self.spawn_time <= d.time + 1e-12)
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
            i0, j0 = lay.cell_of(p)
            u, v = p / np.array(lay.cell_size) - (i0, j0)
            z = ((1 - u) * (1 - v) * grid[i0, j0] + u * (1 - v) * grid[i0 + 1, j0]
                 + (1 - u) * v * grid[i0, j0 + 1] + u * v * grid[i0 + 1, j0 + 1])
            d.qpos[q] = [p[0], p[1], z + self._rest + SPAWN_DROP]
            d.qpos[q[0] + 3:q[0] + 7] = [1.0, 0.0, 0.0, 0.0]
            d.qpos[self._spin_q[k]:self._spin_q[k] + 4] = [1.0, 0.0, 0.0, 0.0]
            d.qvel[self.addresses.object_qvel[k] + np.arange(6)] = 0.0
            d.qvel[self._spin_v[k] + np.arange(3)] = 0.0
            g = self._object_geoms[k]
            m.geom_contype[g], m.geom_conaffinity[g] = self._contype[k], self._conaffinity[k]
            self.spawned[k], self.parked[k] = True, False
            self.spawned_at[k] = d.time
            self._log.fed[k] = i
            live[k] = True
            xy[k] = p
        self._held()

    def _exits(self, i: int) -> None:
        """Deliver objects whose centre crossed the exit at step ``i`` of a block; park
        those past the chute's start (no contacts; `_edit` holds them still under the
        surface)."""
        from lsan_mj.twin.model.params import PARK_DISTANCE

        physics = self._physics
        d, m, ex = physics.data, physics.model, self.exit
        xyz = d.qpos[self._obj_q]
        new = ~self.delivered & ex.crossed(xyz[:, :2])
        if new.any():
            self.delivered |= new
            self.exit_time[new] = d.time
            self._log.delivered[new] = i
        past = (xyz[:, ex.axis] - ex.edge) * (1.0 if ex.side else -1.0)
        park = self.delivered & ~self.parked & (past > PARK_DISTANCE
                                                * self.scenario.objects.size)
        if park.any():
            self.parked |= park
            m.geom_contype[self._object_geoms[park]] = 0
            m.geom_conaffinity[self._object_geoms[park]] = 0
            self._held()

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


def _raw(data):
    """The `mujoco.MjData` under dm_control's wrapper (whose field access costs ~3 us
    against MuJoCo's 0.5 us, measured); a batch row's view (`lsan_mj.twin.batch_loop`)
    as it is."""
    return getattr(data, "ptr", data)


def make_physics(scenario: Scenario) -> TwinPhysics:
    """The compiled model of `lsan_mj.twin.model.build_model` with the scenario's timestep."""
    from lsan_mj.twin import model as model_builder

    # The kinematic surface's own model needs no visual plates (videos pose a copy).
    m = model_builder.build_model(scenario, visual=not model_builder.is_kinematic(scenario))
    # The twin owns the timestep (scenario [twin] timestep, seconds).
    m.opt.timestep = scenario.twin.timestep
    physics = TwinPhysics.from_model(wrapper.MjModel(m))
    if model_builder.is_kinematic(scenario):
        physics.surface = model_builder.KinematicSurface(physics.model.ptr, scenario)
    return physics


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
