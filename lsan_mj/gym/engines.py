"""The two engines a `lsan_mj.gym.ConveyorEnv` steps, one control period at a time.

Both have one interface: ``reset(seed, start=None)`` (``start`` ``(N, 2)`` m: the objects'
start positions, at rest; None: the scenario's), ``step(heights)`` (``(A,)`` m, held for one
control period), ``observed`` (``(N, 2)`` m, what the scenario's tracker gives; NaN for an
object out of play), ``heights`` (``(A,)`` m), ``true_positions`` (``(N, 2)`` m), ``time``
(s), ``done`` (the scenario's duration reached), ``arrivals`` (`lsan_mj.metrics.
ArrivalTracker`, updated as ``lsan run`` updates it), ``delivered`` and ``lost`` (``(N,)``
bool), and ``qpos`` / ``grid`` for the renderer.

* `TwinEngine`: the MuJoCo twin's `dm_env` environment (`lsan_mj.twin.make_environment`),
  arrivals tracked at every physics step as `lsan_mj.twin.run` tracks them (from the
  control step's `lsan_mj.twin.steplog.StepLog`);
* `AnalyticEngine`: the paper's model integrated exactly (`lsan_mj.hw.plant.AnalyticPlant`),
  the actuators' first-order lag or rate limit in closed form, the tracker's frames taken
  at its sample instants (as `lsan_mj.analytic.simulate` takes them).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from lsan_mj.analytic import control_steps
from lsan_mj.metrics import ArrivalTracker
from lsan_mj.scenario import Scenario, ScenarioError
from lsan_mj.tracker import TIME_EPS, Tracker

__all__ = ["ENGINES", "AnalyticEngine", "TwinEngine", "make_engine"]


def _seeded(config, seed: int | None):
    """The tracker config with its noise generator seeded by ``seed`` (None: as given)."""
    return config if seed is None else dataclasses.replace(config, seed=int(seed))


class TwinEngine:
    """The MuJoCo twin, one control period per `step`."""

    def __init__(self, scenario: Scenario):
        from lsan_mj.twin import make_environment

        self.scenario = scenario
        self._env = make_environment(scenario)
        self.physics, self.task = self._env.physics, self._env.task
        spec = self.task.action_spec(self.physics)
        self.action_low, self.action_high = spec.minimum.copy(), spec.maximum.copy()
        self._end = self.physics.end_time

    def reset(self, seed: int | None, start: np.ndarray | None = None) -> None:
        task, s = self.task, self.scenario
        task.tracker = Tracker(_seeded(s.tracker, seed), period=s.controller.period)
        task.on_steps = None
        self._ts = self._env.reset()
        if start is not None:
            self._place(start)
        self.arrivals = ArrivalTracker(s.layout, s.reference, (1, s.n_objects))
        self.arrivals.observe(self.time, task.object_xyz(self.physics)[None, :, :2])
        # Every physics step, as `lsan_mj.twin.run` does (a control step's as one block,
        # `lsan_mj.twin.steplog.StepLog`): same arrival times.
        task.on_steps = lambda log: self.arrivals.observe_steps(log.time, log.xy[:, None])

    def _place(self, start: np.ndarray) -> None:
        """Move the objects to ``start`` ``(N, 2)`` m on the reset model (no rebuild).

        The twin's rule for a scenario's positions applies (`lsan_mj.twin.model.params.
        start_positions`: moved off a wall they would start inside, `ScenarioError` when
        two overlap). Height, orientation and spin stay the home key's (upright, centre at
        the resting height on the level plate: the twin always starts level), velocities 0.
        """
        from lsan_mj.twin.model.params import start_positions

        xy, _ = start_positions(self.scenario.with_objects(positions=start))
        physics, task = self.physics, self.task
        adr = task.addresses
        physics.data.qpos[adr.object_xyz[:, :2]] = xy
        physics.data.qvel[adr.object_qvel[:, None] + np.arange(6)] = 0.0  # 6 dof: v, omega
        physics.forward()
        task.tracker.reset(self.time, xy)  # the tracker's first frame: the new start
        self._ts = self._ts._replace(observation=task.get_observation(physics))

    def step(self, heights: np.ndarray) -> None:
        if self.done:  # dm_env would start a new episode by itself
            raise RuntimeError("the episode has ended: call reset()")
        # MuJoCo clamps ctrl to the servos' ctrlrange; clipping here changes nothing.
        self._ts = self._env.step(np.clip(heights, self.action_low, self.action_high))

    @property
    def time(self) -> float:
        return float(self.physics.data.time)

    @property
    def done(self) -> bool:
        return self._ts.last()

    @property
    def observed(self) -> np.ndarray:
        return np.asarray(self._ts.observation["positions"], float)

    @property
    def heights(self) -> np.ndarray:
        return np.asarray(self._ts.observation["heights"], float)

    @property
    def true_positions(self) -> np.ndarray:
        return self.task.object_xyz(self.physics)[:, :2].copy()

    @property
    def delivered(self) -> np.ndarray:
        return self.task.delivered.copy()

    @property
    def lost(self) -> np.ndarray:
        return self.task.lost_ever.copy()

    @property
    def qpos(self) -> np.ndarray:
        return self.physics.data.qpos


class AnalyticEngine:
    """The paper's point-mass model, one control period per `step`.

    The actuators follow their command with the scenario's first-order lag or rate limit
    (``[actuators] time_constant``, ``speed_limit``; ideal when both are 0), evaluated in
    closed form at the middle of each integration piece as the analytic engine does.
    Refuses (`ScenarioError`) what the step-wise plant does not model: an exit, a
    continuous feed, a lag and a rate limit together, and a start other than level when
    the actuators lag.
    """

    def __init__(self, scenario: Scenario):
        act = scenario.actuators
        why = None
        if scenario.exit is not None:
            why = "[reference] exit: the analytic engine's step-wise plant has no exit"
        elif scenario.feed is not None:
            why = "[feed]: the analytic engine's step-wise plant has no feed"
        elif act.time_constant > 0 and act.speed_limit > 0:
            why = "[actuators] time_constant and speed_limit together: set one of them"
        elif (act.time_constant > 0 or act.speed_limit > 0) and act.start != "level":
            why = f"[actuators] start = {act.start!r}: a lagging surface starts level here"
        if why is not None:
            raise ScenarioError(f"{why} (use engine=\"mujoco\")")
        self.scenario = scenario
        lay = scenario.layout
        self.action_low = np.zeros(len(lay.actuators))
        self.action_high = np.full(len(lay.actuators), lay.stroke)
        self._steps, self._t_final = control_steps(scenario.duration,
                                                   scenario.controller.period)

    def reset(self, seed: int | None, start: np.ndarray | None = None) -> None:
        from lsan_mj.hw.plant import AnalyticPlant

        s = self.scenario
        self._plant = AnalyticPlant(s if start is None else s.with_objects(positions=start))
        self._k = 0
        self._tracker = Tracker(_seeded(s.tracker, seed), period=s.controller.period)
        self._tracker.reset(0.0, self._plant.positions)
        self._t0 = 0.0
        self._h0 = self._command = np.zeros(len(s.layout.actuators))  # level start

    def _surface(self, t: float) -> np.ndarray:
        """Actuator heights ``(A,)`` at time ``t`` of the current period, metres."""
        act = self.scenario.actuators
        dt = t - self._t0
        c, h0 = self._command, self._h0
        if act.time_constant > 0:  # first-order lag, exact
            return c + (h0 - c) * math.exp(-dt / act.time_constant)
        if act.speed_limit > 0:  # a ramp at the rate limit
            return h0 + np.clip(c - h0, -act.speed_limit * dt, act.speed_limit * dt)
        return c

    def step(self, heights: np.ndarray) -> None:
        if self.done:
            raise RuntimeError("the episode has ended: call reset()")
        period = self.scenario.controller.period
        self._command = np.asarray(heights, float)
        self._k += 1
        t1 = self._k * period if self._k < self._steps else self._t_final
        cam = self._tracker
        while cam.active and cam.next_capture < t1 - TIME_EPS:  # frames at sample instants
            tc = max(cam.next_capture, self._plant.t)
            self._plant.advance(tc, self._surface)
            cam.capture(tc, self._plant.positions)
        self._plant.advance(t1, self._surface)
        cam.capture(t1, self._plant.positions)
        self._h0 = self._surface(t1)
        self._t0 = t1

    @property
    def time(self) -> float:
        return float(self._plant.t)

    @property
    def done(self) -> bool:
        return self._k >= self._steps

    @property
    def observed(self) -> np.ndarray:
        return self._tracker.observe(self.time)

    @property
    def heights(self) -> np.ndarray:
        return np.asarray(self._plant.heights, float).copy()

    @property
    def true_positions(self) -> np.ndarray:
        return self._plant.positions

    @property
    def arrivals(self) -> ArrivalTracker:
        return self._plant.arrivals

    @property
    def delivered(self) -> np.ndarray:
        return np.zeros(self.scenario.n_objects, bool)

    @property
    def lost(self) -> np.ndarray:
        return np.zeros(self.scenario.n_objects, bool)  # elastic barriers: nothing falls off

    @property
    def grid(self) -> np.ndarray:
        lay = self.scenario.layout
        g = np.zeros((lay.n + 1, lay.m + 1))
        g[lay.actuator_mask] = self.heights
        return g


ENGINES = {"mujoco": TwinEngine, "analytic": AnalyticEngine}
"""The engines by name (the env's ``engine`` argument, as ``lsan run --engine``)."""


def make_engine(scenario: Scenario, engine: str):
    """The engine ``engine`` (a key of `ENGINES`) on ``scenario``; `ValueError` otherwise."""
    if engine not in ENGINES:
        raise ValueError(f"engine {engine!r}: must be one of {', '.join(ENGINES)}")
    return ENGINES[engine](scenario)
