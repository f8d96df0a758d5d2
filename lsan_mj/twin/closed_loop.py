"""The closed loop on the MuJoCo twin (`lsan_mj.twin.environment`).

`run` drives the same controller code as the analytic engine (`lsan_mj.laws.prepare`)
closed loop (a batch of one) and
returns the foundation's result schema plus the twin's own figures. Arrival times are
tracked at every physics step (sampled per control step as one block,
`lsan_mj.twin.steplog.StepLog`), so their resolution is the physics timestep; the
`Trajectory` is sampled at control instants. A divergence (a non-finite state or any
MuJoCo warning) raises `TwinDivergence`, which carries the partial trajectory and summary.
"""

from __future__ import annotations

import dataclasses
import time as _time
from collections.abc import Callable
from typing import Any

import dm_env
import mujoco
import numpy as np
from dm_control.rl import control

from lsan_mj.errors import Interrupted, TwinDivergence
from lsan_mj.scenario import Scenario, ScenarioError
from lsan_mj.stall import DEFAULT_REST_SPEED
from lsan_mj.twin.environment import ConveyorTask, TwinPhysics, make_environment, n_sub_steps

__all__ = ["AIRBORNE_TIME", "RESIDUAL_BOUND", "TwinDivergence", "run", "step_fault"]

_TIME_EPS = 1e-9  # s, time comparisons (lsan_mj.tracker.TIME_EPS)
AIRBORNE_TIME = 0.2
"""s. An object out of contact with every panel for longer than this has left the
surface (reported): a ballistic hop of 0.2 s rises g t^2 / 8 = 4.9 cm at 9.81 m/s^2.
Checked at every control instant, so spans are known to a control period."""
RESIDUAL_BOUND = 0.01
"""Share of the shorter cell side. A corner constraint violated by more (2 cm on 2 m
cells, 3 mm on 0.3 m ones; runs at the twin scenarios' steps stay under 0.5 mm) means
the panels no longer sit on their tips: the timestep is too long for the mechanism."""


class _Monitor:
    """The bookkeeping of `run` at physics-step resolution: arrivals, peaks, divergence."""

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

    def steps(self, log) -> None:
        """The checks and samples of a block of physics steps (`StepLog`), as if taken
        after each of them: the steps before a divergence are recorded, then it raises."""
        t, xy = log.time, log.xy
        bad = ~np.isfinite(xy).all(axis=(1, 2))
        good = int(bad.argmax()) if bad.any() else log.k  # steps that pass the checks
        if log.warned is not None:
            good = min(good, log.warned)
        if good:
            self.arrivals.observe_steps(t[:good], xy[:good, None])
            self.peak_force = max(self.peak_force,
                                  float(np.abs(log.force[:good]).max(initial=0.0)))
            self.peak_residual = max(self.peak_residual, float(log.residual[:good].max()))
            self.t_ok = float(t[good - 1])
        if good < log.k:  # a warning at that step comes first
            warned = self._warnings if log.warned == good else np.zeros(0)
            raise _Diverged(step_fault(warned, log.xy[good], self.t_ok + self.dt))


def step_fault(warnings: np.ndarray, xy: np.ndarray, t_end: float) -> str | None:
    """Why a physics step ending at ``t_end`` (s) diverged, or None: any MuJoCo warning
    (``warnings``: the counts by `mujoco.mjtWarning`) or a non-finite object position
    ``xy``. MuJoCo resets the state (time included) on a bad qpos/qvel/qacc, so ``t_end``
    is the last good step's time plus a timestep. Shared by `run` and
    `lsan_mj.twin.batch_loop`."""
    if warnings.any():
        names = [w for w, c in zip(mujoco.mjtWarning.__members__, warnings, strict=False)
                 if c]
        return f"MuJoCo warning {', '.join(names)} in the step ending at t = {t_end:.4f} s"
    if not np.isfinite(xy).all():
        return f"non-finite object position at t = {t_end:.4f} s"
    return None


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
    stderr in every output mode): lost objects, objects that left the surface, a creep
    floor above the stall detector's rest speed (`lsan_mj.stall`), a constraint
    residual past `RESIDUAL_BOUND`."""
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
    floor = summary.get("creep_floor")
    if floor is not None and floor > DEFAULT_REST_SPEED:
        out.append(f"creep floor {1e3 * floor:.3g} mm/s > the stall detector's rest speed "
                   f"{1e3 * DEFAULT_REST_SPEED:g} mm/s: objects resting below their friction "
                   f"angle drift ([twin] contact = \"{scenario.twin.contact}\"; "
                   f"\"friction\" holds them, docs/twin.md#contact-modes)")
    bound = RESIDUAL_BOUND * min(scenario.layout.cell_size)
    res = summary["max_constraint_residual"]
    if res > bound:
        out.append(f"corner constraint residual {1e3 * res:.1f} mm > {1e3 * bound:.1f} mm "
                   f"({RESIDUAL_BOUND:.0%} of the cell): the panels left their tips; "
                   f"shorten [twin] timestep (now {scenario.twin.timestep:g} s)")
    return out


def run(scenario: Scenario, *, controller=None,
        progress: Callable[[float], None] | None = None,
        observer: Callable[[Any, float], None] | None = None):
    """Run the scenario's controller closed loop on the twin.

    Args:
      scenario: the run description (or its `lsan_mj.plan.RunPlan`); ``scenario.twin`` and
        ``scenario.tracker`` set the physics and what the controller sees.
      controller: None (the scenario's law) or any controller `lsan_mj.laws.prepare` takes
        (a spec string, a factory, a `Controller` object); with a plan, its own law.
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
      noslip_iterations, solref, solimp as run) and ``creep_floor`` (m/s, `lsan_mj.twin.creep`:
      objects slower than this are at rest as far as the twin can tell; None if
      frictionless).
    Raises:
      TwinDivergence: on a non-finite state or any MuJoCo warning, with the partial
        trajectory and summary attached.
    """
    from lsan_mj.plan import planned

    p = planned(scenario, "mujoco", controller)  # OutOfBounds before any work
    return _ClosedLoop(p, _time.perf_counter()).run(progress, observer)


_RECORDED = ("time", "positions", "velocities", "observed", "commands", "heights")


class _ClosedLoop:
    """One closed-loop run of `run`, in named steps: `__init__` (from its
    `lsan_mj.plan.RunPlan`: the feed's pool, the environment, the start shift), `record`
    (one control instant: the law and the samples), `results` (the trajectory and the
    summary), `run` (the loop)."""

    def __init__(self, plan, wall0: float, physics: Callable | None = None):
        """``physics``: the scenario (feed pool placed) -> its `TwinPhysics`, instead of
        `make_physics` (`lsan_mj.twin.batch_loop` compiles one model per batch)."""
        self.law, self.wall0 = plan.law, wall0
        scenario, self.default_actuator = plan.scenario, plan.default_applied
        self.original = scenario  # what the run saves (with its [feed])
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
        self.scenario = scenario
        if physics is not None and scenario.twin.sleep:
            # mujoco.batch keeps no sleep state between its steps (it refuses the flag).
            raise ScenarioError(f"[twin] sleep = true ({scenario.name}): a sleeping twin "
                                "runs on its own, not in a batched closed loop")
        self.env = make_environment(scenario, physics=None if physics is None
                                    else physics(scenario))
        self.physics, self.task = self.env.physics, self.env.task
        if spawn_times is not None:
            self.task.set_feed(spawn_times, inlets)
        self.monitor: _Monitor | None = None
        # Where the model placed the objects (its home key, `start_positions`, computed once
        # when the model was built): the shift off the walls against the scenario's points.
        model = self.physics.model
        home = model.key_qpos[model.name2id("home", "key")]
        shift = np.linalg.norm(home[self.task.addresses.object_xyz[:, :2]]
                               - scenario.objects.positions, axis=-1)
        shift[shift < 1e-12] = 0.0
        self.shift = shift
        self.airborne = _Airborne(scenario.n_objects)
        self.rec: dict[str, list[np.ndarray]] = {k: [] for k in _RECORDED}
        self.grid = np.zeros((scenario.layout.n + 1, scenario.layout.m + 1))
        # dm_control's step count and limit (`control.Environment`: time_limit over the
        # control timestep), kept here: `step` takes a control step without its wrapper.
        self.n_sub = n_sub_steps(scenario)
        self.step_count = 0
        self.step_limit = ((self.physics.end_time - scenario.twin.timestep / 2)
                           / self.env.control_timestep())

    def step(self, action: np.ndarray) -> dm_env.TimeStep:
        """One control step, as `control.Environment.step` takes it but for the reward
        (the fraction inside, which no result reads): the action, the physics steps
        (one `ConveyorTask._steps` block), then `instant`."""
        self.task.before_step(action, self.physics)
        self.physics.step(self.n_sub)
        return self.instant()

    def instant(self) -> dm_env.TimeStep:
        """The control instant after a control step's physics steps: losses, the
        observation, the end (the duration, or every object lost) as `dm_env` marks it
        (`lsan_mj.twin.batch_loop` steps the physics itself and calls this)."""
        task, physics = self.task, self.physics
        task.after_step(physics)
        obs = task.get_observation(physics)
        self.step_count += 1
        over = (self.step_count >= self.step_limit
                or task.get_termination(physics) is not None)
        return dm_env.TimeStep(dm_env.StepType.LAST if over else dm_env.StepType.MID,
                               None, None, obs)

    def record(self, ts: dm_env.TimeStep) -> np.ndarray:
        """The law at one control instant, and the samples: the action to step with."""
        command = self.law.controller(ts.observation["positions"][None])
        return self.sample(ts, np.asarray(command.heights, float)[0])

    def sample(self, ts: dm_env.TimeStep, cmd: np.ndarray) -> np.ndarray:
        """The samples of one control instant whose law gave ``cmd`` (the ``(n+1, m+1)``
        heights): the action to step with (`lsan_mj.twin.batch_loop` evaluates the law for
        a whole batch and calls this per simulation)."""
        task, physics, rec, layout = self.task, self.physics, self.rec, self.scenario.layout
        obs = ts.observation["positions"]
        h = self.grid.copy()
        h[layout.actuator_mask] = ts.observation["heights"]
        t = float(physics.data.time)
        out = task.delivered | ~task.spawned  # out of play: NaN; not yet fed: no fault
        xy = task.object_xyz(physics)[:, :2]  # a copy (fancy indexing)
        rec["time"].append(t)
        rec["positions"].append(np.where(out[:, None], np.nan, xy) if out.any() else xy)
        rec["velocities"].append(task.object_velocity(physics))  # a copy too
        rec["observed"].append(obs)
        rec["commands"].append(cmd)
        rec["heights"].append(h)
        self.airborne.update(t, task.on_surface(physics), task.lost_ever, out)
        return cmd[layout.actuator_mask]

    def results(self, error: str | None, *, creep: bool = True):
        """``(Trajectory, summary)`` of what was recorded (``error``: the divergence)."""
        from lsan_mj.summary import add_stalls_and_feed, common
        from lsan_mj.trajectory import Trajectory
        from lsan_mj.twin.creep import creep_floor

        scenario, original, task, rec = self.scenario, self.original, self.task, self.rec
        monitor, shift, tw = self.monitor, self.shift, scenario.twin
        traj = Trajectory(
            time=np.array(rec["time"]), positions=np.array(rec["positions"]),
            velocities=np.array(rec["velocities"]), observed=np.array(rec["observed"]),
            commands=np.array(rec["commands"]), heights=np.array(rec["heights"]),
            meta={"engine": "mujoco", "scenario": original.to_toml(), "name": scenario.name,
                  **self.law.meta()},
        )
        final = traj.positions[-1] if len(traj.time) else scenario.objects.positions
        summary = common("mujoco", scenario, self.law.name,
                         monitor.arrivals.summary(0) if monitor else {}, final, task.exit_time,
                         float(traj.time[-1]) if len(traj.time) else 0.0,
                         _time.perf_counter() - self.wall0)
        warn = self.physics.data.warning.number
        lost = task.lost_at
        summary.update(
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
                              "solref": list(tw.solref), "solimp": list(tw.solimp)},
            # Stopped by a signal: no creep test (seconds of physics at a fine timestep).
            creep_floor=creep_floor(scenario) if creep else None,
            start_shift=float(shift.max(initial=0.0)),
            start_shifted=[{"object": int(k), "shift": float(shift[k])}
                           for k in np.flatnonzero(shift > 0)],
            actuators={"time_constant": scenario.actuators.time_constant,
                       "speed_limit": scenario.actuators.speed_limit,
                       "default": self.default_actuator},
            airborne=self.airborne.spans(),
        )
        if original.feed is not None:
            lost_times = np.full(scenario.n_objects, np.nan)
            for k, (t, _) in lost.items():
                lost_times[k] = t
            add_stalls_and_feed(summary, traj, scenario, stalls=True,
                                spawn_times=task.spawned_at, exit_times=task.exit_time,
                                lost_times=lost_times)
        summary["alerts"] = _alerts(scenario, summary)
        if error is not None:
            summary["diverged"] = error
        traj.meta["summary"] = summary  # what `lsan rerun` compares against
        return traj, summary

    def run(self, progress, observer):
        """Reset, then record and step to the end; a divergence or an interruption raises
        with what was recorded up to then."""
        from lsan_mj.trajectory import RunResult

        env, physics, task, scenario = self.env, self.physics, self.task, self.scenario
        ts = env.reset()
        monitor = self.monitor = _Monitor(scenario, task, physics)
        monitor.arrivals.observe(physics.data.time, task.object_xyz(physics)[None, :, :2])
        task.on_steps = monitor.steps
        if observer is not None:
            observer(physics, float(physics.data.time))
            task.observer = observer
        steps_per_report = max(1, round(1.0 / scenario.controller.period))
        step = 0
        try:
            action = self.record(ts)
            while True:
                ts = self.step(action)
                step += 1
                if ts.last():
                    self.record(ts)
                    break
                action = self.record(ts)
                if progress is not None and step % steps_per_report == 0:
                    progress(float(physics.data.time))
        except (_Diverged, control.PhysicsError) as e:
            message = f"twin diverged: {e}".replace("\n", " ")
            traj, summary = self.results(message)
            raise TwinDivergence(message, time=monitor.t_ok + scenario.twin.timestep,
                                 trajectory=traj, summary=summary) from None
        except KeyboardInterrupt:
            # Ctrl-C or SIGTERM midway: keep the control instants recorded in full.
            rec = self.rec
            done = min(len(v) for v in rec.values())
            if done == 0:
                raise
            for v in rec.values():
                del v[done:]
            message = f"interrupted at t = {rec['time'][-1]:.2f} s"
            traj, summary = self.results(None, creep=False)
            summary["interrupted"] = message
            raise Interrupted(message, time=float(rec["time"][-1]), trajectory=traj,
                              summary=summary) from None
        finally:
            task.on_steps = task.observer = None
        if progress is not None:
            progress(float(physics.data.time))
        traj, summary = self.results(None)
        return RunResult(trajectory=traj, summary=summary)
