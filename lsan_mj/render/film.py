"""Filming a run: run an engine and write its video, with a progress bar of frames.

`film` is what ``lsan run --video`` and ``lsan demo`` call: on the MuJoCo twin the state is
filmed as it runs with the analytic model's prediction as ghost markers; on the analytic
engine the run's trajectory is filmed through the visual-only scene afterwards. The
simulation (or the posing from the trajectory), rendering and encoding run at once on
their own threads (`lsan_mj.render.pipeline`). An interruption or a diverged twin midway
leaves a playable video of the frames written; any other error leaves no file.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from lsan_mj import progress as _progress
from lsan_mj.render.config import VideoConfig
from lsan_mj.render.video import TwinVideo, frame_times, render_trajectory

__all__ = ["film"]


def film(plan, path: str | Path, config: VideoConfig, *,
         progress: bool = False, analytic_traj=None, seconds: float | None = None,
         log: Callable[[str], None] | None = None):
    """Run ``plan`` (a `lsan_mj.plan.RunPlan`) on its engine (``"analytic"`` or
    ``"mujoco"``), film it to ``path`` and return the `RunResult`.

    mujoco: the twin's state filmed as it runs, the analytic model's prediction (run
    first, or ``analytic_traj``) as ghost markers. analytic: the run, then its trajectory
    filmed through the visual-only scene (panels posed from the paper's kinematics).
    ``seconds``: film the run's first seconds only (mujoco; None: all of it; the run
    goes on to its end). ``progress``: a bar of frames on stderr. ``log`` is given one
    line saying what was filmed, also when the run stops midway (then the file holds a
    playable video of the frames written); None: nothing said. The plan's law runs the
    run and its ghosts.
    """
    from lsan_mj import analytic

    scenario, engine, controller = plan.scenario, plan.engine, plan.law
    path = Path(path)
    filmed = scenario.duration if seconds is None else min(seconds, scenario.duration)
    frames = len(frame_times(filmed if engine == "mujoco" else scenario.duration, config))
    lay = scenario.layout
    where = f"{scenario.name}: " + (f"S({lay.n},{lay.m})" if lay.is_full else
                                      f"{len(lay.cells)} cells") + \
        f", {controller.name} law"
    done = [0]
    with _progress.frames(frames, "   video", enabled=progress) as bar:
        def on_frame(k: int, n: int, t: float) -> None:
            done[0] = k
            if bar is not None:
                bar(k, n, t)

        try:
            if engine == "mujoco":
                from lsan_mj import twin

                if analytic_traj is None:
                    # The ghosts: the analytic model of what the twin runs (the plan's
                    # scenario: its default actuator where the scenario names none).
                    analytic_traj = analytic.run(scenario, controller=controller).trajectory
                video = TwinVideo(scenario, path, config=config, ghosts=analytic_traj,
                                  on_frame=on_frame, seconds=filmed,
                                  label=f"MuJoCo twin (contact physics) | {where}")
                with video:
                    result = twin.run(plan, observer=video.observe)
                info = video.summary()
            else:
                result = analytic.run(plan)
                info = render_trajectory(
                    scenario, result.trajectory, path, config=config, on_frame=on_frame,
                    label=f"analytic model (paper's kinematics) | {where}")
        except BaseException:
            if path.exists() and log is not None:
                log(f"\nlsan: stopped; {path} holds the {done[0]} frames written "
                    f"({done[0] / config.fps:.1f} s of video)")
            raise
    if log is not None:
        log(f"wrote {path}: {info['frames']} frames, {info['duration']:.1f} s at "
            f"{config.fps:g} fps, {config.width}x{config.height}, {config.camera} camera "
            f"({engine} engine)")
    return result
