"""What the controller sees of the objects: an overhead camera's samples, late and noisy.

One home for both engines (the analytic engine and the MuJoCo twin feed it the true
positions at every integration instant; the controller reads `Tracker.observe`). Pure
numpy. The prototype tracked its objects with an overhead webcam at 7 Hz (paper,
"Experimental Prototype"); ``[tracker]`` in a scenario sets rate, delay, noise and seed.
"""

from __future__ import annotations

import collections

import numpy as np

from lsan_mj.scenario import TrackerConfig

__all__ = ["Tracker", "TIME_EPS"]

TIME_EPS = 1e-9
"""Time comparisons between sums of integration steps and sample instants, seconds (far
below any step we use, far above the rounding of a sum of 1e6 steps of 1 ms: ~1e-10 s)."""


class Tracker:
    """What an overhead camera reports: samples at ``rate``, late by ``delay``, with noise.

    A frame is captured at every integration instant that reaches the next sample instant
    ``k / rate`` (``rate = 0``: at every control instant ``k * period``), with independent
    Gaussian noise of standard deviation ``noise`` per axis drawn from its own generator
    (``seed``). At time ``t`` the controller sees the newest frame captured at or before
    ``t - delay``; until the first frame is that old it sees the frame captured at the
    start (the initial positions, which a real system knows when it places the objects).
    Positions may have any shape ``(..., 2)`` (the analytic engine passes a batch).

    `active` is False for the default configuration (every control step sees the true
    positions), which engines use to skip the bookkeeping.
    """

    def __init__(self, config: TrackerConfig, *, period: float):
        self.config = config
        self.interval = 1.0 / config.rate if config.rate > 0 else period
        self._rng = np.random.default_rng(config.seed)
        self._frames: collections.deque[tuple[float, np.ndarray]] = collections.deque()
        self._k = 0
        self._t0 = 0.0

    @property
    def active(self) -> bool:
        """Whether the controller's view differs from the true positions at control instants."""
        c = self.config
        return c.rate > 0 or c.delay > 0 or c.noise > 0

    def reset(self, t: float, positions: np.ndarray) -> None:
        """Start over at time ``t`` with a frame of ``positions``."""
        self._rng = np.random.default_rng(self.config.seed)
        self._frames.clear()
        self._k = 0
        self._t0 = t
        self.capture(t, positions)

    @property
    def next_capture(self) -> float:
        """The next sample instant, seconds."""
        return self._t0 + self._k * self.interval

    def capture(self, t: float, positions: np.ndarray) -> None:
        """Take a frame now if a sample instant has been reached (call at every step)."""
        if t < self.next_capture - TIME_EPS:
            return
        frame = np.array(positions, float)
        if self.config.noise > 0:
            frame += self._rng.normal(0.0, self.config.noise, frame.shape)
        self._frames.append((t, frame))
        # The next instant after t (a step longer than the interval skips instants).
        self._k = int(np.floor((t - self._t0 + TIME_EPS) / self.interval)) + 1

    def capture_steps(self, times: np.ndarray, positions: np.ndarray) -> None:
        """`capture` at each of ``times`` ``(K,)`` in turn, ``positions[i]`` at ``times[i]``
        (the steps of a control step, sampled as a block). The instants are found by
        bisection (``times`` increase): a frame or two per block, not a test per step."""
        times = np.asarray(times)
        if len(positions) != len(times):
            raise ValueError(f"{len(times)} times but {len(positions)} positions")
        i = 0
        while True:
            i += int(np.searchsorted(times[i:], self.next_capture - TIME_EPS))
            if i >= len(times):
                return
            self.capture(times[i], positions[i])
            i += 1

    def observe(self, t: float) -> np.ndarray:
        """The frame the controller has at time ``t``."""
        frames, delay = self._frames, self.config.delay
        while len(frames) > 1 and frames[1][0] + delay <= t + TIME_EPS:
            frames.popleft()
        return frames[0][1].copy()
