"""Videos: frame times, the MP4 sink (mediapy + imageio-ffmpeg), filming a saved
trajectory or a live twin run through the staged pipeline (`lsan_mj.render.pipeline`).
"""

from __future__ import annotations

import contextlib
import signal
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np

from lsan_mj.errors import TwinDivergence
from lsan_mj.render.config import VideoConfig
from lsan_mj.render.gl import GLInfo, gl_info
from lsan_mj.render.overlays import Renderer
from lsan_mj.render.pipeline import FramePipeline, StageTimes
from lsan_mj.render.scene import Scene
from lsan_mj.scenario import Scenario


def frame_times(duration: float, config: VideoConfig) -> np.ndarray:
    """Sim times of the frames of a ``duration``-second run: ``round(duration / speed *
    fps)`` frames, ``k speed / fps`` apart from 0 (the video lasts ``duration / speed``)."""
    n = max(1, round(duration / config.speed * config.fps + 1e-9))
    return np.arange(n) * (config.speed / config.fps)


def interpolate_positions(traj, t: float) -> np.ndarray:
    """``(N, 2)`` positions of a `Trajectory` at time ``t`` (linear between samples)."""
    time = traj.time
    k = int(np.clip(np.searchsorted(time, t, side="right") - 1, 0, len(time) - 1))
    if k + 1 >= len(time) or time[k + 1] <= time[k]:
        return traj.positions[k].copy()
    a = (t - time[k]) / (time[k + 1] - time[k])
    a = min(max(a, 0.0), 1.0)
    return (1 - a) * traj.positions[k] + a * traj.positions[k + 1]


def interpolate_heights(traj, t: float) -> np.ndarray:
    """``(n+1, m+1)`` actuator heights of a `Trajectory` at time ``t`` (linear)."""
    time = traj.time
    k = int(np.clip(np.searchsorted(time, t, side="right") - 1, 0, len(time) - 1))
    if k + 1 >= len(time) or time[k + 1] <= time[k]:
        return traj.heights[k].copy()
    a = min(max((t - time[k]) / (time[k + 1] - time[k]), 0.0), 1.0)
    return (1 - a) * traj.heights[k] + a * traj.heights[k + 1]


# -- video files ------------------------------------------------------------------------------

KEPT_ON = (KeyboardInterrupt, TwinDivergence)
"""Stops after which a video keeps the frames written, a playable file (an interruption:
Ctrl-C, SIGTERM as the CLI raises it; a diverged twin: the CLI keeps what was computed
too). Any other error removes the video."""


class VideoSink:
    """An MP4 written frame by frame with mediapy and imageio-ffmpeg's ffmpeg binary.

    Use as a context manager. ffmpeg writes a temporary file beside ``path``
    (`lsan_mj.io.AtomicPath`), renamed over ``path`` when the sink closes on success or
    on one of the stops of `KEPT_ON` (then ``path`` holds a playable video of the frames
    written) and removed on any other error or when no frame was written: ``path`` never
    holds a half-written video. The encoder is started with SIGINT and SIGTERM blocked,
    so a terminal's Ctrl-C (or a SIGTERM to the process group) reaches only this process,
    which then closes the encoder itself instead of racing it.
    """

    def __init__(self, path: str | Path, *, width: int, height: int, fps: float,
                 crf: float = 23.0):
        self.path = Path(path)
        self.frames = 0
        self._shape, self._fps, self._crf = (height, width), fps, crf
        self._writer = None
        self._file = None

    def __enter__(self) -> VideoSink:
        import imageio_ffmpeg
        import mediapy

        from lsan_mj.io import AtomicPath

        mediapy.set_ffmpeg(imageio_ffmpeg.get_ffmpeg_exe())
        self._file = AtomicPath(self.path, suffix=self.path.suffix or ".mp4")
        # x264 "superfast": a fraction of the CPU of its default ("medium") at the same
        # crf, for larger files; the encoder shares the CPU with the renderer.
        self._writer = mediapy.VideoWriter(self._file.tmp, shape=self._shape, fps=self._fps,
                                           crf=self._crf, codec="h264",
                                           ffmpeg_args=["-preset", "superfast"])
        try:
            with _signals_blocked():
                self._writer.__enter__()
        except BaseException:
            self._writer = None
            self._file.discard()
            raise
        return self

    def add(self, frame: np.ndarray) -> None:
        """Append one ``(height, width, 3)`` uint8 frame."""
        self._writer.add_image(frame)
        self.frames += 1

    def close(self, *, keep: bool = True) -> None:
        """Close the encoder; ``keep`` (and a frame written): the video becomes ``path``,
        else it is removed."""
        writer, self._writer = self._writer, None
        if writer is None:
            return
        try:
            writer.close()
        except BaseException:
            self._file.discard()
            raise
        if keep and self.frames:
            self._file.commit()
        else:
            self._file.discard()

    def __exit__(self, exc_type, *exc) -> None:
        self.close(keep=exc_type is None or issubclass(exc_type, KEPT_ON))


@contextlib.contextmanager
def _signals_blocked() -> Iterator[None]:
    """Block SIGINT and SIGTERM in this thread while children are spawned (they inherit
    the mask)."""
    if not hasattr(signal, "pthread_sigmask"):
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def read_video(path: str | Path) -> tuple[np.ndarray, float]:
    """The frames of a video file and its frame rate: ``(frames (F, H, W, 3) uint8, fps)``.

    Read with imageio-ffmpeg's reader and the ffmpeg binary it ships (no system ffmpeg;
    mediapy's own reader passes an option that binary no longer accepts)::

        frames, fps = lsan_mj.render.read_video("demo.mp4")
        PIL.Image.fromarray(frames[int(10 * fps)]).save("t10.png")  # the frame at 10 s

    Raises `OSError` when the file cannot be read as a video.
    """
    import imageio_ffmpeg

    path = Path(path)
    if not path.is_file():
        raise OSError(f"{path}: no such file")
    try:
        gen = imageio_ffmpeg.read_frames(str(path))
        meta = next(gen)
        w, h = meta["size"]
        frames = [np.frombuffer(f, np.uint8).reshape(h, w, 3) for f in gen]
    except (RuntimeError, StopIteration, OSError) as e:
        raise OSError(f"{path}: not a readable video ({e})") from None
    return np.array(frames).reshape(-1, h, w, 3), float(meta["fps"])


# -- whole runs -------------------------------------------------------------------------------


def _ghost_source(ghosts):
    return None if ghosts is None else (lambda t: interpolate_positions(ghosts, t))


def render_trajectory(scenario: Scenario, traj, path: str | Path, *,
                      config: VideoConfig = VideoConfig(), ghosts=None,
                      label: str = "analytic model (paper's kinematics)",
                      on_frame: Callable[[int, int, float], None] | None = None,
                      threads: bool = True) -> dict:
    """Film a recorded `Trajectory` through the visual-only scene (no physics).

    Panels are posed from the trajectory's ``heights`` and objects placed at its
    ``positions`` (both interpolated to the frame times) on this thread while the frames
    are drawn and encoded on others (`lsan_mj.render.pipeline`).

    Args:
      ghosts: another `Trajectory` drawn as ghost markers (e.g. the analytic one under a
        hardware log); None: none.
      on_frame: called ``(frames done, frames in all, sim time)`` after every frame.
      threads: False: pose, draw and encode one after another on this thread (the same
        frames, bit for bit).
    Returns:
      ``{"frames", "fps", "duration", "path", "gl", "stages"}`` (video seconds in
      ``duration``; ``stages``: each stage's CPU and waiting, `pipeline.StageTimes`).
    """
    times = frame_times(float(traj.time[-1]) if len(traj.time) else 0.0, config)
    scene = Scene(scenario, width=config.width, height=config.height,
                  object_scale=config.object_scale)
    ghost = _ghost_source(ghosts)
    with VideoSink(path, width=config.width, height=config.height, fps=config.fps,
                   crf=config.crf) as sink:
        stages = FramePipeline(lambda: Renderer(scene, config, label=label), sink,
                               threads=threads, on_frame=on_frame, total=len(times))
        with _filming(stages):
            for t in times:
                pose = scene.pose_from_state(interpolate_heights(traj, t),
                                             interpolate_positions(traj, t))
                stages.put(float(t), pose, None if ghost is None else ghost(t))
    return {"frames": sink.frames, "fps": config.fps, "duration": sink.frames / config.fps,
            "path": str(path), "gl": gl_info().describe(), "stages": stages.times}


@contextlib.contextmanager
def _filming(stages: FramePipeline) -> Iterator[FramePipeline]:
    """The stages started, then finished (every frame written) on success, stopped on
    an error: the frames drawn still written on a stop of `KEPT_ON`, else dropped."""
    stages.start()
    try:
        yield stages
    except BaseException as e:
        stages.abort(keep=isinstance(e, KEPT_ON))
        raise
    stages.finish()


class TwinVideo:
    """Films the MuJoCo twin while it runs: pass `observe` as ``twin.run``'s observer.

    ``observe(physics, t)`` is called after physics steps; at the first step at or past
    each frame time it copies the twin's ``qpos`` into a pose of the visual scene, which
    the render and encode threads film while the twin goes on
    (`lsan_mj.render.pipeline`). Use as a context manager around the run (the video is
    closed on any exit: kept on success or a stop of `KEPT_ON`, removed on an error)::

        with TwinVideo(scenario, "out.mp4", ghosts=analytic_traj) as video:
            twin.run(scenario, observer=video.observe)
    """

    def __init__(self, scenario: Scenario, path: str | Path, *,
                 config: VideoConfig = VideoConfig(), ghosts=None,
                 label: str = "MuJoCo twin (contact physics)",
                 on_frame: Callable[[int, int, float], None] | None = None,
                 seconds: float | None = None, threads: bool = True):
        """``seconds``: film the first seconds of the run only (None: the whole run).
        ``threads``: False: draw and encode each frame in `observe` (the same frames,
        bit for bit)."""
        self.config = config
        self.times = frame_times(scenario.duration if seconds is None else seconds, config)
        self.scene = scene = Scene(scenario, width=config.width, height=config.height,
                                   object_scale=config.object_scale)
        self._ghost = _ghost_source(ghosts)
        self._sink = VideoSink(path, width=config.width, height=config.height,
                               fps=config.fps, crf=config.crf)
        self._stages = FramePipeline(lambda: Renderer(scene, config, label=label),
                                     self._sink, threads=threads, on_frame=on_frame,
                                     total=len(self.times))
        self._filming = _filming(self._stages)
        self._next = 0
        self._checked = False
        self.path = Path(path)

    @property
    def gl(self) -> GLInfo:
        return gl_info()

    @property
    def frames(self) -> int:
        return self._sink.frames

    @property
    def stage_times(self) -> StageTimes:
        """Each stage's CPU and waiting time so far (`pipeline.StageTimes`)."""
        return self._stages.times

    def __enter__(self) -> TwinVideo:
        self._sink.__enter__()
        try:
            self._filming.__enter__()
        except BaseException:
            self._sink.close(keep=False)
            raise
        return self

    def __exit__(self, *exc) -> None:
        try:
            self._filming.__exit__(*exc)
        except BaseException as e:
            self._sink.__exit__(type(e), e, e.__traceback__)
            raise
        self._sink.__exit__(*exc)

    def observe(self, physics, t: float) -> None:
        """Hand over every frame whose time has come (``t`` the sim time now, seconds)."""
        times = self.times
        # Half a physics step of slack: a step that lands on a frame time films it.
        eps = 0.5 * float(physics.model.opt.timestep)
        if self._next >= len(times) or t + eps < times[self._next]:
            return
        if not self._checked:
            self.scene.check_compatible(physics.model.ptr if hasattr(physics.model, "ptr")
                                        else physics.model)
            self._checked = True
        surface = getattr(physics, "surface", None)  # a kinematic twin's tips: in userdata
        pose = self.scene.pose_from_qpos(np.asarray(physics.data.qpos), None if surface is None
                                         else physics.data.userdata[surface.height_adr])
        while self._next < len(times) and t + eps >= times[self._next]:
            tf = float(times[self._next])
            self._stages.put(tf, pose, None if self._ghost is None else self._ghost(tf))
            self._next += 1

    def summary(self) -> dict:
        return {"frames": self.frames, "fps": self.config.fps,
                "duration": self.frames / self.config.fps, "path": str(self.path),
                "gl": self.gl.describe()}
