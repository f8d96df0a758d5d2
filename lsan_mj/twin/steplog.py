"""`StepLog`: what the twin's task samples at every physics step of one control step (the
block its ``on_steps`` callback gets), with the exit's and the feed's events as step
indices so the masks cost nothing per physics step."""

from __future__ import annotations

import numpy as np

__all__ = ["StepLog"]


class StepLog:
    """What `ConveyorTask` samples at every physics step of one control step, for its
    ``on_steps`` callback: ``time`` ``(k,)`` s, ``xy`` ``(k, N, 2)`` m (object positions as
    the arrival bookkeeping sees them: a delivered object at the exit's point), ``seen``
    ``(k, N, 2)`` m (as the tracker takes them: NaN for an object out of play, delivered
    or not yet fed), ``force`` ``(k, A)`` N (actuator forces), ``residual`` ``(k,)`` m (the
    largest equality-constraint violation), ``qpos`` ``(k, nq)`` (the state after each
    step, the task's edits included), and ``warned``: the step, if any, after which MuJoCo
    raised a warning (stepping stops there, so ``k`` is that step + 1). The exit's and
    the feed's events within the block are kept as the first step of each object's new
    state (`delivered`, `fed`), so the masks cost nothing per physics step."""

    _NEVER = np.iinfo(np.int64).max  # step index of an event that did not happen

    def __init__(self, nq: int, nu: int, object_xy: np.ndarray, actuators: np.ndarray,
                 exit_point: np.ndarray | None = None):
        self._sizes, self._xy_adr, self._act = (nq, nu), object_xy, actuators
        # All actuators in model order (the twin's): no column selection per block.
        self._all_act = np.array_equal(actuators, np.arange(nu))
        self._exit_point = exit_point
        self.cap = self.k = 0
        self.warned: int | None = None
        n = len(object_xy)
        self.delivered = np.full(n, self._NEVER)
        """``(N,)`` first step (of this block) at which each object counts delivered."""
        self.fed = np.zeros(n, np.int64)
        """``(N,)`` first step (of this block) at which each object is in play."""
        self._events = False
        self._grow(0, 0)

    def _grow(self, cap: int, ne: int) -> None:
        nq, nu = self._sizes
        self.cap, self.ne = cap, ne
        self._time, self._qpos = np.empty(cap), np.empty((cap, nq))
        self._force, self._efc = np.empty((cap, nu)), np.empty((cap, ne))

    def start(self, nstep: int, ne: int) -> None:
        """Make room for ``nstep`` steps with ``ne`` equality rows each."""
        if nstep > self.cap or ne != self.ne:
            self._grow(max(nstep, self.cap), ne)
        self.k, self.warned = 0, None
        self._events = False

    def track(self, delivered: np.ndarray, spawned: np.ndarray) -> None:
        """Keep this block's exit and feed events, from the objects' state before it
        (``delivered``, ``spawned``: ``(N,)`` bool)."""
        self._events = True
        self.delivered[:] = np.where(delivered, 0, self._NEVER)
        self.fed[:] = np.where(spawned, 0, self._NEVER)

    @property
    def time(self) -> np.ndarray:
        return self._time[:self.k]

    @property
    def qpos(self) -> np.ndarray:
        return self._qpos[:self.k]

    @property
    def xy(self) -> np.ndarray:
        return self.arrival_view(self._qpos[:self.k][:, self._xy_adr])

    @property
    def seen(self) -> np.ndarray:
        return self.tracker_view(self._qpos[:self.k][:, self._xy_adr])

    def _gone(self, k: int) -> np.ndarray:
        """``(k, N)`` bool: delivered at each of the block's first ``k`` steps."""
        return np.arange(k)[:, None] >= self.delivered[None]

    def arrival_view(self, xy: np.ndarray) -> np.ndarray:
        """The block's ``(k, N, 2)`` positions ``xy`` as the arrival bookkeeping sees them
        (a delivered object at the exit's point)."""
        k = len(xy)
        if self._events and self._exit_point is not None and (self.delivered < k).any():
            xy = np.where(self._gone(k)[..., None], self._exit_point, xy)
        return xy

    def tracker_view(self, xy: np.ndarray) -> np.ndarray:
        """The block's ``(k, N, 2)`` positions ``xy`` as the tracker takes them (NaN for
        an object out of play: delivered, or not yet fed)."""
        k = len(xy)
        if self._events and ((self.delivered < k).any() or (self.fed > 0).any()):
            out = self._gone(k) | (np.arange(k)[:, None] < self.fed[None])
            xy = np.where(out[..., None], np.nan, xy)
        return xy

    @property
    def force(self) -> np.ndarray:
        f = self._force[:self.k]
        return f if self._all_act else f[:, self._act]

    @property
    def residual(self) -> np.ndarray:
        # Equality rows come first among the efc rows, d.ne of them (MuJoCo docs,
        # "Constraint model"); efc_pos of a connect constraint is its violation, m.
        return np.abs(self._efc[:self.k]).max(1, initial=0.0)
