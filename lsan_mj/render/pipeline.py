"""Filming in stages: what each frame shows in, video frames out, the stages overlapped.

The caller's thread computes each frame's pose (the simulation and the ghosts:
`Scene.pose_from_qpos`, `Scene.pose_from_state`) and hands it to `FramePipeline.put`.
A render thread, which builds the `Renderer` and so owns its GL context (a context is
current on one thread), poses the scene and draws the frame; an encoder thread burns the
text in and writes the frame to ffmpeg's pipe. MuJoCo's ``mj_step``, Mesa's rasterizer and
the pipe's write release the GIL, so on a multi-core CPU the stages run at once. Each
stage takes the frames in order, so the frames are the ones the stages would make one
after another (``threads=False``, the same code on the caller's thread).

Bounded queues between the stages keep a fast producer at most `QUEUE_FRAMES` frames
ahead; while stages run, the GIL changes hands every `SWITCH_INTERVAL_S` at most. A
stage's error stops the others and is raised, the same exception, in the caller's thread
at its next `put` or at `finish`; `abort` stops every stage. Either way every thread has
ended when the call returns (and the switch interval is the process's own again).
"""

from __future__ import annotations

import contextlib
import dataclasses
import queue
import sys
import threading
import time
from collections.abc import Callable

import numpy as np

from lsan_mj.render.overlays import Renderer
from lsan_mj.render.scene import Pose

QUEUE_FRAMES = 4
"""Frames a stage may run ahead of the next (each queue; 0.9 MB a 640x480 frame)."""

SWITCH_INTERVAL_S = 0.0005
"""Python's GIL switch interval while stages run (`sys.setswitchinterval`; the default is
5 ms). A stage back from a call that released the GIL (a GL draw, a pipe write, mj_step)
waits for it until the thread holding it is asked to let go, up to the interval, several
times a frame: measured on this 2-core machine (paper_s56, 3 s films, 4 interleaved
pairs), every film faster at 0.5 ms than at 5 ms (analytic 6.9-8.4 s against 8.4-13.1,
twin 10.4-13.7 against 15.0-23.4), the one-thread render-only baseline unchanged."""

_POLL_S = 0.05  # a blocked hand-over looks this often whether the other side has stopped
_END = object()  # no more items


@dataclasses.dataclass
class StageTimes:
    """Where a film's time went, per stage (seconds; `FramePipeline.times`). Each stage's
    ``cpu`` is its thread's own (`time.thread_time`: Mesa's rasterizer threads, ffmpeg's
    process and the caller's work between frames are not in it); ``waiting`` is the time
    it spent blocked on its queues (``"pose"``: the caller's thread in `FramePipeline.put`,
    a full queue ahead; ``"render"``/``"encode"``: for the frame before, then for room in
    the queue ahead). One thread: the stages' CPU all on the caller's, nothing waits."""

    cpu: dict[str, float] = dataclasses.field(default_factory=dict)
    waiting: dict[str, float] = dataclasses.field(default_factory=dict)


class _SwitchInterval:
    """`SWITCH_INTERVAL_S` while any pipeline's stages run, the process's own value
    restored when the last one stops (pipelines may overlap)."""

    def __init__(self):
        self._lock = threading.Lock()
        self._users = 0
        self._saved = 0.0

    def enter(self) -> None:
        with self._lock:
            if self._users == 0:
                self._saved = sys.getswitchinterval()
                sys.setswitchinterval(min(self._saved, SWITCH_INTERVAL_S))
            self._users += 1

    def leave(self) -> None:
        with self._lock:
            self._users -= 1
            if self._users == 0:
                sys.setswitchinterval(self._saved)


_SWITCH = _SwitchInterval()


class FramePipeline:
    """Poses to a video sink through the render and encode stages (module docstring).

    Args:
      make_renderer: builds the `Renderer` (on the render thread, which then owns its GL
        context; called once, at `start`).
      sink: takes the finished frames in order (``sink.add(frame)``, `VideoSink`).
      threads: False: every stage on the caller's thread, one frame after another (the
        oracle of the staged frames).
      on_frame: called ``(frames written, frames in all, sim time)`` on the caller's
        thread, in `put` and `finish`, for every frame the sink has taken since.
      total: frames in all (for ``on_frame``).
    """

    def __init__(self, make_renderer: Callable[[], Renderer], sink, *, threads: bool = True,
                 on_frame: Callable[[int, int, float], None] | None = None, total: int = 0):
        self._make_renderer = make_renderer
        self._sink = sink
        self.threads = threads
        self._on_frame = on_frame
        self._total = total
        self._times: list[float] = []  # sim time of each frame put, in order
        self._written = 0  # frames the sink has taken (the encoder's count)
        self._reported = 0  # of which on_frame has been told
        self._failure: BaseException | None = None
        self._cancel = threading.Event()
        self._poses: queue.Queue = queue.Queue(QUEUE_FRAMES)
        self._frames: queue.Queue = queue.Queue(QUEUE_FRAMES)
        self._renderer: Renderer | None = None
        self._workers: list[threading.Thread] = []
        self.times = StageTimes()
        """Each stage's CPU and waiting time (`StageTimes`), complete once finished."""

    # -- the caller's side ---------------------------------------------------------------

    def start(self) -> FramePipeline:
        """Start the stages (threads: the render and encode threads)."""
        if not self.threads:
            self._renderer = self._make_renderer()
            return self
        self._workers = [threading.Thread(target=self._render_stage, name="lsan-render",
                                          daemon=True),
                         threading.Thread(target=self._encode_stage, name="lsan-encode",
                                          daemon=True)]
        _SWITCH.enter()
        for w in reversed(self._workers):  # each stage's reader running before it
            w.start()
        return self

    def put(self, t: float, pose: Pose, ghosts: np.ndarray | None = None) -> None:
        """Film ``pose`` as the frame of sim time ``t`` (seconds); ``ghosts`` ``(N, 2)``
        analytic positions, metres, or None. Raises a stage's error, if one has failed."""
        self._times.append(t)
        if self.threads:
            self._raise_failure()
            if not self._hand(self._poses, (t, pose, ghosts), self._workers[0], "pose"):
                self._raise_failure()
        else:
            r = self._renderer
            c0 = time.thread_time()
            r.scene.show(pose)
            frame = r.draw(t, ghosts=ghosts)
            c1 = time.thread_time()
            self._sink.add(r.caption(frame, t, ghosts_shown=r.has_ghosts))
            self._count("render", c1 - c0)
            self._count("encode", time.thread_time() - c1)
            self._written += 1
        self._report()

    def finish(self) -> None:
        """Film every frame put, stop the stages; raise a stage's error, if any."""
        try:
            self._stop()
            self._raise_failure()
        finally:
            self._close_renderer()
        self._report()

    def abort(self, *, keep: bool) -> None:
        """Stop now: frames put but not drawn are dropped. ``keep``: the frames drawn are
        still written (an interruption: a playable video of what was filmed); else the
        stages stop at once (an error: the video is discarded). Never raises a stage's
        error nor ``on_frame``'s (the caller is already raising its own); ``on_frame`` is
        told of the frames written."""
        if not keep:
            self._cancel.set()
        self._drain(self._poses)
        try:
            self._stop()
        finally:
            self._close_renderer()
        with contextlib.suppress(Exception):
            self._report()

    @property
    def frames(self) -> int:
        """Frames the sink has taken."""
        return self._written

    # -- the stages ----------------------------------------------------------------------

    def _render_stage(self) -> None:
        c0 = time.thread_time()
        try:
            self._renderer = r = self._make_renderer()
            try:
                while True:
                    item = self._get(self._poses, "render")
                    if item is _END or self._cancel.is_set():
                        break
                    t, pose, ghosts = item
                    r.scene.show(pose)
                    frame = r.draw(t, ghosts=ghosts)
                    if not self._hand(self._frames, (t, frame, r.has_ghosts),
                                      self._workers[1], "render"):
                        break
            finally:
                r.close()  # on this thread: its GL context is current here
        except BaseException as e:  # noqa: BLE001 (raised in the caller's thread)
            self._fail(e)
        finally:
            self._count("render", time.thread_time() - c0)
            self._drain(self._poses)
            self._hand(self._frames, _END, self._workers[1])

    def _encode_stage(self) -> None:
        c0 = time.thread_time()
        try:
            while True:
                item = self._get(self._frames, "encode")
                if item is _END or self._cancel.is_set():
                    break
                t, frame, ghosts_shown = item
                # The renderer was built before its first frame was handed over; its text
                # layer is touched by this thread only (`Renderer.caption`).
                self._sink.add(self._renderer.caption(frame, t, ghosts_shown=ghosts_shown))
                self._written += 1
        except BaseException as e:  # noqa: BLE001 (raised in the caller's thread)
            self._fail(e)
        finally:
            self._count("encode", time.thread_time() - c0)
            self._drain(self._frames)

    # -- hand-overs ----------------------------------------------------------------------

    def _hand(self, q: queue.Queue, item, reader: threading.Thread, stage: str = "") -> bool:
        """Put ``item`` on ``q``, which ``reader`` empties; False (not put) once ``reader``
        has ended, or, but for the end marker, once a stage has failed or the film is
        cancelled: no thread waits on one that has stopped. The time blocked counts as
        ``stage``'s waiting."""
        t0 = time.perf_counter()
        try:
            while True:
                if item is not _END and (self._failure is not None or self._cancel.is_set()):
                    return False
                try:
                    q.put(item, timeout=_POLL_S)
                    return True
                except queue.Full:
                    if not reader.is_alive():
                        return False
        finally:
            if stage:
                self._wait(stage, time.perf_counter() - t0)

    def _get(self, q: queue.Queue, stage: str):
        t0 = time.perf_counter()
        item = q.get()
        self._wait(stage, time.perf_counter() - t0)
        return item

    def _count(self, stage: str, cpu: float) -> None:
        self.times.cpu[stage] = self.times.cpu.get(stage, 0.0) + cpu

    def _wait(self, stage: str, seconds: float) -> None:
        self.times.waiting[stage] = self.times.waiting.get(stage, 0.0) + seconds

    def _drain(self, q: queue.Queue) -> None:
        while True:
            try:
                q.get_nowait()
            except queue.Empty:
                return

    def _fail(self, e: BaseException) -> None:
        if self._failure is None:
            self._failure = e
        self._cancel.set()

    def _stop(self) -> None:
        """End the stages and wait for them (threads: every worker joined)."""
        if not self._workers:
            return
        self._hand(self._poses, _END, self._workers[0])
        for w in self._workers:
            w.join()
        self._workers = []
        _SWITCH.leave()

    def _raise_failure(self) -> None:
        if self._failure is not None:
            e, self._failure = self._failure, None
            self._cancel.set()
            raise e

    def _close_renderer(self) -> None:
        if not self.threads and self._renderer is not None:
            self._renderer.close()

    def _report(self) -> None:
        if self._on_frame is None:
            return
        while self._reported < self._written:
            self._reported += 1
            self._on_frame(self._reported, self._total, float(self._times[self._reported - 1]))
