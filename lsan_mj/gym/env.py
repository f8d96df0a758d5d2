"""`ConveyorEnv`: a scenario as a Gymnasium environment (docs/gym.md).

* **action** ``"heights"``: ``(A,)`` actuator height commands, metres, one per entry of
  ``layout.actuators`` (the twin's action, `lsan_mj.twin.environment`); ``"split"``:
  ``(n + m,)`` the drops ``DZ1`` of every column then ``DZ2`` of every row, metres, which
  the paper's length update (`lsan_mj.kinematics.length_update`, eqs. ``Z_IA_A``,
  ``Z_JA_A``) turns into heights, every cell flat, the reference cell level at 0, clipped
  to the stroke. Held for one control period (``[controller] period``).
* **observation** (a ``Dict``): ``positions`` ``(N, 2)`` m, what the scenario's tracker
  gives (rate, delay, noise of ``[tracker]``; 0 for an object out of play);
  ``in_play`` ``(N,)`` 0/1, 0 once an object left through the exit or fell off;
  ``heights`` ``(A,)`` m, the actuators' measured heights.
* **reward**: minus the mean distance of the objects to the reference cell (0 inside it),
  each a share of the surface's diagonal; an object delivered through the exit counts 0,
  one lost over a wall 1. From -1 to 0, 0 when every object is in or out.
* **terminated**: nothing left to convey (every object delivered or lost);
  **truncated**: the scenario's duration reached (``[run] duration``).
* **start** (`reset`): the scenario's positions (the twin's home key); with
  ``random_start=True`` positions drawn from the reset's seed by the project's placement
  (`lsan_mj.scenario.random_positions`: uniform over the cells, clear of the walls and of
  each other by the objects' size, the same draws on both engines);
  ``options={"positions": (N, 2)}`` names them for one episode. Objects start at rest.
* **info**: ``time`` (s), ``arrival_times`` ``(N,)`` s (the last entry into the reference
  cell of objects inside it now, ``inf`` otherwise: ``lsan run``'s ``arrival_times``, its
  None as ``inf``), ``converged_at`` (s, ``inf`` until every object is in), ``delivered``,
  ``lost`` ``(N,)`` bool.
"""

from __future__ import annotations

from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from lsan_mj.gym.engines import make_engine
from lsan_mj.kinematics import length_update
from lsan_mj.scenario import Scenario, load, random_positions

__all__ = ["ACTIONS", "ConveyorEnv"]

ACTIONS = ("heights", "split")
"""What an action is (module docstring)."""


class ConveyorEnv(gymnasium.Env):
    """A scenario's surface and objects as a Gymnasium environment (module docstring).

    Args:
      scenario: a built-in scenario's name, a scenario file's path or a `Scenario`.
      engine: ``"mujoco"`` (the twin) or ``"analytic"`` (the paper's model).
      action: ``"heights"`` or ``"split"`` (module docstring).
      render_mode: None or ``"rgb_array"`` (`lsan_mj.render`'s off-screen renderer; the
        caller picks the GL backend, ``MUJOCO_GL=egl`` on a headless machine).
      width, height: the frames' size, pixels.
      camera: one of `lsan_mj.render.CAMERAS`.
      random_start: draw the objects' start positions at every reset (module docstring);
        False: the scenario's, so that the paper's laws reproduce ``lsan run``.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(self, scenario: str | Scenario = "prototype_t", *, engine: str = "mujoco",
                 action: str = "heights", render_mode: str | None = None, width: int = 480,
                 height: int = 360, camera: str = "three-quarter",
                 random_start: bool = False):
        if action not in ACTIONS:
            raise ValueError(f"action {action!r}: must be one of {', '.join(ACTIONS)}")
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise ValueError(f"render_mode {render_mode!r}: must be None or 'rgb_array'")
        from lsan_mj import limits

        s = scenario if isinstance(scenario, Scenario) else load(scenario)
        limits.check_run(s, engine if engine in ("mujoco", "analytic") else None)
        if s.feed is not None:
            from lsan_mj.scenario import ScenarioError

            raise ScenarioError("[feed]: an episode has a fixed set of objects; remove "
                                "[feed] (lsan run and lsan capacity run a feed)")
        self.scenario = s
        self.engine_name = engine
        self.engine = make_engine(s, engine)
        self.action_kind = action
        self.random_start = bool(random_start)
        self.render_mode = render_mode
        self._render_size = (width, height)
        self._camera = camera
        self._renderer = None
        self.metadata = {**self.metadata, "render_fps": round(1.0 / s.controller.period)}
        lay = s.layout
        n, a = s.n_objects, len(lay.actuators)
        self.observation_space = spaces.Dict({
            "positions": spaces.Box(-np.inf, np.inf, (n, 2), np.float64),
            "in_play": spaces.MultiBinary(n),
            "heights": spaces.Box(-np.inf, np.inf, (a,), np.float64),
        })
        if action == "heights":
            self.action_space = spaces.Box(self.engine.action_low, self.engine.action_high,
                                           dtype=np.float64)
        else:
            lim = lay.stroke  # a drop of more than the stroke is no surface
            self.action_space = spaces.Box(-lim, lim, (lay.n + lay.m,), np.float64)
        ref = np.array(s.reference)
        size = np.array(lay.cell_size)
        self._ref_lo, self._ref_hi = ref * size, (ref + 1) * size  # the reference cell, m
        self._diagonal = float(np.hypot(*lay.extent))  # m

    # -- Gymnasium API ---------------------------------------------------------------------

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        """Start an episode. ``seed`` seeds the tracker's noise and, with ``random_start``,
        the start positions (the physics is deterministic: without either, every seed
        gives the same episode). ``options``: ``{"positions": (N, 2) m}`` starts the
        objects there for this episode (module docstring)."""
        super().reset(seed=seed)
        if seed is None:  # a seed drawn from the env's generator: reproducible after one
            seed = int(self.np_random.integers(2**31))
        self.engine.reset(seed, self._start(options or {}))
        return self._observation(), self._info()

    def step(self, action):
        self.engine.step(self.heights_of(np.asarray(action, float)))
        e = self.engine
        gone = e.delivered | e.lost
        terminated = bool(gone.all()) and len(gone) > 0
        truncated = e.done and not terminated
        return self._observation(), self._reward(), terminated, truncated, self._info()

    def render(self):
        if self.render_mode is None:
            return None
        from lsan_mj.render import Renderer, Scene, VideoConfig

        if self._renderer is None:
            w, h = self._render_size
            scene = Scene(self.scenario, width=w, height=h)
            if self.engine_name == "mujoco":
                scene.check_compatible(self.engine.physics.model.ptr)
            cfg = VideoConfig(width=w, height=h, camera=self._camera, trail=0.0,
                              ghosts=False)
            self._renderer = Renderer(scene, cfg, label=f"{self.scenario.name} "
                                      f"({self.engine_name})")
        scene = self._renderer.scene
        if self.engine_name == "mujoco":
            scene.set_qpos(self.engine.qpos, self.engine.heights)
        else:
            xy = np.where(self._in_play()[:, None], self.engine.true_positions, np.nan)
            scene.set_state(self.engine.grid, xy)
        return self._renderer.render(self.engine.time)

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    # -- the pieces ------------------------------------------------------------------------

    def heights_of(self, action: np.ndarray) -> np.ndarray:
        """``(A,)`` actuator heights, metres, of an action of this env's kind."""
        if action.shape != self.action_space.shape:
            raise ValueError(f"action has shape {action.shape}, expected "
                             f"{self.action_space.shape} ({self.action_kind!r})")
        if self.action_kind == "heights":
            return action
        lay = self.scenario.layout
        grid = length_update(action[:lay.n], action[lay.n:], self.scenario.reference)
        return np.clip(grid[lay.actuator_mask], self.engine.action_low, self.engine.action_high)

    def _start(self, options: dict[str, Any]) -> np.ndarray | None:
        """The episode's start positions ``(N, 2)`` m, or None for the scenario's."""
        unknown = sorted(set(options) - {"positions"})
        if unknown:
            raise ValueError(f"reset options {unknown}: the only option is 'positions'")
        s = self.scenario
        if "positions" in options:
            xy = np.array(options["positions"], float)
            if (xy.shape != (s.n_objects, 2) or not np.isfinite(xy).all()
                    or not s.layout.contains(xy).all()):
                raise ValueError(f"reset options['positions'] = {xy.tolist()}: must be "
                                 f"{s.n_objects} [x, y] points in metres on the surface's "
                                 "cells")
            return xy
        if not self.random_start:
            return None
        obj = s.objects
        return random_positions(s.layout, s.n_objects, self.np_random, size=obj.size,
                                box=obj.shape == "box")

    def _in_play(self) -> np.ndarray:
        e = self.engine
        return ~(e.delivered | e.lost)

    def _observation(self) -> dict[str, np.ndarray]:
        seen = self.engine.observed
        live = self._in_play() & np.isfinite(seen).all(-1)
        return {"positions": np.where(live[:, None], seen, 0.0),
                "in_play": live.astype(np.int8),
                "heights": self.engine.heights}

    def _reward(self) -> float:
        e = self.engine
        if not len(e.delivered):
            return 0.0
        xy = e.true_positions
        gap = np.maximum(np.maximum(self._ref_lo - xy, xy - self._ref_hi), 0.0)
        d = np.minimum(np.hypot(*gap.T) / self._diagonal, 1.0)
        d = np.where(e.delivered, 0.0, np.where(e.lost | ~np.isfinite(d), 1.0, d))
        return float(-d.mean())

    def _info(self) -> dict[str, Any]:
        e = self.engine
        arr = e.arrivals
        inside = arr.inside[0]
        done = arr.converged_at()[0]
        return {"time": e.time,
                "arrival_times": np.where(inside, arr.last_entry[0], np.inf),
                "converged_at": float(done) if np.isfinite(done) else np.inf,
                "delivered": e.delivered, "lost": e.lost}
