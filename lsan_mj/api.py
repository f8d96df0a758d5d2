"""The functions of the public API (`lsan_mj`): load a scenario, run it on an engine with
any controller, cross-check the engines, film a result. The CLI calls these same functions.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

from lsan_mj.scenario import Scenario
from lsan_mj.trajectory import RunResult

if TYPE_CHECKING:
    from lsan_mj.plan import RunPlan

__all__ = ["load_scenario", "run", "crosscheck", "render_video", "ENGINES"]

ENGINES = ("analytic", "mujoco")
"""``analytic``: the paper's point-mass model, integrated exactly; ``mujoco``: the contact
physics twin."""

Progress = Callable[[float], None] | bool | None


def load_scenario(path_or_builtin_name: str | Path, **overrides: dict[str, Any]) -> Scenario:
    """A validated `Scenario` from a TOML file or a built-in name (``"track10"``).

    ``overrides``: TOML sections to change, each a dict of keys
    (``load_scenario("track10", run={"duration": 5}, controller={"name": "funnel"})``); the
    result is validated again as a whole. Raises `ScenarioError` (one line: key, value, what
    is allowed).
    """
    from lsan_mj import scenario as sc

    scenario = sc.load(path_or_builtin_name)
    if overrides:
        scenario = sc.override(scenario, overrides,
                               source=f"{scenario.name} with {', '.join(overrides)} overridden")
    return scenario


def run(scenario: Scenario | RunPlan | str | Path, *,
        engine: Literal["analytic", "mujoco"] = "analytic", controller=None,
        duration: float | None = None, progress: Progress = None) -> RunResult:
    """Run ``scenario`` closed loop on ``engine`` and return its `RunResult`.

    Args:
      scenario: a `Scenario`, or a path or built-in name (`load_scenario`), or a
        `lsan_mj.plan.RunPlan` (`lsan_mj.plan.plan`: the run checked and prepared; it runs
        on its own engine with its own law).
      engine: ``"analytic"`` or ``"mujoco"`` (the MuJoCo twin).
      controller: None (the scenario's ``[controller]``), a registry name (``"funnel"``:
        the scenario's law replaced, as ``[controller] name``), a spec
        ``package.module:ATTR`` or ``path/to/file.py:ATTR`` (ATTR called with the scenario
        returns a `Controller`), such a factory itself, or a `Controller` object. The
        summary's ``controller`` names it.
      duration: simulated seconds instead of the scenario's ``[run] duration``.
      progress: a callable given the simulated time now and then, or True for a progress
        bar on stderr.
    Returns:
      `RunResult`: ``.summary`` (the dict ``lsan run --json`` prints), ``.trajectory``.
    Raises:
      ScenarioError: a bad scenario or duration. `lsan_mj.limits.OutOfBounds`: the run
      passes a size limit. `lsan_mj.laws.ControllerError`: the controller cannot be loaded
      or returned a bad command. `lsan_mj.errors.TwinDivergence`: the twin diverged.
    """
    from lsan_mj.plan import RunPlan, plan

    if isinstance(scenario, RunPlan):
        if controller is not None or duration is not None:
            raise ValueError("controller or duration given with a RunPlan: give them to "
                             "`lsan_mj.plan.plan` instead")
        p = scenario
    else:
        if not isinstance(scenario, Scenario):
            scenario = load_scenario(scenario)
        p = plan(scenario, engine, controller=controller, duration=duration)
    if p.engine == "analytic":
        from lsan_mj.analytic import run as engine_run
    else:
        from lsan_mj.twin import run as engine_run
    if progress is True or progress is False:
        from lsan_mj import progress as bars

        with bars.seconds(p.scenario.duration, f"{p.engine:>8}", enabled=progress) as update:
            return engine_run(p, progress=update)
    return engine_run(p, progress=progress)


def crosscheck(scenario: Scenario | str | Path, controller=None, *,
               stall_time: float | None = None, progress=None):
    """Run ``scenario`` on both engines with the same controller and compare them.

    ``controller`` as in `run`; ``progress(engine, t)``. Returns
    `lsan_mj.validate.crosscheck.CrossCheck` (``.to_dict()``, ``.rms``, ``.reasons``;
    `lsan_mj.validate.crosscheck.write_report` writes the report folder).
    """
    from lsan_mj import stall
    from lsan_mj.validate import crosscheck as cc

    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    return cc.crosscheck(scenario, controller=controller, progress=progress,
                         stall_time=stall.DEFAULT_STALL_TIME if stall_time is None
                         else stall_time)


def render_video(result: RunResult, path: str | Path, *, ghosts: RunResult | None = None,
                 **options: Any) -> dict:
    """Film a finished run to an MP4 at ``path`` through the visual-only scene (panels
    posed from the run's heights, objects at its positions).

    ``options``: `lsan_mj.render.VideoConfig` fields (``width``, ``height``, ``fps``,
    ``camera``, ``speed``, ``trail``, ``quality``, ``crf``, ``object_scale``). ``ghosts``:
    another run drawn as ghost markers (e.g. the analytic run under a twin run). Starts
    off-screen GL by itself (EGL, else OSMesa) when ``MUJOCO_GL`` is unset. Returns
    ``{"frames", "fps", "duration", "path", "gl", "stages"}`` (``stages``: each film
    stage's CPU and waiting, `lsan_mj.render.pipeline.StageTimes`).
    """
    from lsan_mj import scenario as sc
    from lsan_mj.render import VideoConfig, render_trajectory

    traj = result.trajectory
    scenario = sc.parse(traj.meta["scenario"], source="the result's scenario")
    engine = traj.meta.get("engine", "?")
    return render_trajectory(scenario, traj, path, config=VideoConfig(**options),
                             ghosts=None if ghosts is None else ghosts.trajectory,
                             label=f"{engine} run | {scenario.name}")
