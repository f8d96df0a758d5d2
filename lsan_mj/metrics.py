"""Arrival bookkeeping shared by every engine: who is inside the reference cell, since when.

Definitions (used in every result file):

* an object is *inside* while its (x, y) lies in the reference cell, as `Layout.in_cell`
  decides (half-open bounds: on an edge shared with a neighbour it is in the cell to the
  north-east; the surface's outer margins close the last cells);
* ``arrival_times[k]``: the earliest time after which object ``k`` stays inside until the
  end of the run (the time of its last entry; 0 if it starts inside and never leaves;
  None if it ends outside);
* ``converged_at``: the earliest time after which every object stays inside until the
  end, i.e. the largest arrival time (None if any object ends outside);
* ``first_all_inside``: the first time at which all objects are inside at once (None if
  never).

The analytic engine reports entries at exactly located events; the twin samples every
physics step, so its times carry that resolution. One approximation: the analytic
engine takes ``first_all_inside`` as the latest last-entry at the end of the integration
piece (the control period, by default) in which all objects are first inside together,
so an object that left and re-entered within that same piece shifts it to its re-entry.
"""

from __future__ import annotations

import numpy as np

from lsan_mj.layout import Layout

__all__ = ["ArrivalTracker"]


class ArrivalTracker:
    """Per-object inside/outside state for a batch ``(B, N)`` of runs."""

    def __init__(self, layout: Layout, reference: tuple[int, int], shape: tuple[int, int]):
        self._layout, self._reference = layout, tuple(reference)
        self.inside = np.zeros(shape, bool)
        self.last_entry = np.full(shape, np.nan)
        self.first_all_inside = np.full(shape[0], np.nan)

    def is_inside(self, positions: np.ndarray) -> np.ndarray:
        """``(..., 2)`` positions to ``(...)`` bool: in the reference cell (`Layout.in_cell`)."""
        return self._layout.in_cell(positions, self._reference)

    def update(self, t: float | np.ndarray, inside: np.ndarray,
               entered: np.ndarray | None = None) -> None:
        """Record the state at time ``t`` (scalar, or ``(B, N)`` per-object entry times).

        ``entered`` marks objects whose last entry happened at ``t``; by default those that
        were outside at the previous update and are inside now.
        """
        if entered is None:
            entered = inside & ~self.inside
        self.last_entry = np.where(entered, t, self.last_entry)
        self.inside = inside.copy()
        newly = inside.all(-1) & np.isnan(self.first_all_inside)
        if newly.any():
            # The last object in completes the set.
            self.first_all_inside[newly] = np.nanmax(self.last_entry[newly], -1)

    def observe(self, t: float, positions: np.ndarray) -> None:
        """`update` from positions ``(B, N, 2)`` sampled at time ``t``."""
        self.update(t, self.is_inside(positions))

    def observe_steps(self, times: np.ndarray, positions: np.ndarray) -> None:
        """`observe` at each of ``times`` ``(K,)`` in turn, positions ``(K, B, N, 2)``, in
        one vectorized pass (the same state after as K calls)."""
        k = len(times)
        if not k:
            return
        inside = self.is_inside(positions)  # (K, B, N)
        if (inside == self.inside).all():
            return  # no entry, no exit: nothing changes (all inside: first_all_inside set)
        before = np.concatenate([self.inside[None], inside[:-1]])
        # Index of the latest entry at or before each step (-1: none in this block).
        last = np.maximum.accumulate(
            np.where(inside & ~before, np.arange(k)[:, None, None], -1), axis=0)
        entry = np.where(last >= 0, np.asarray(times, float)[np.maximum(last, 0)],
                         self.last_entry[None])
        newly = inside.all(-1) & np.isnan(self.first_all_inside)[None]  # (K, B)
        rows = newly.any(0)
        if rows.any():
            # At the first step all are inside, the last object in completes the set.
            first = newly.argmax(0)[rows]
            self.first_all_inside[rows] = np.nanmax(entry[first, rows], -1)
        self.last_entry = entry[-1]
        self.inside = inside[-1].copy()

    def summary(self, b: int = 0) -> dict:
        """Result-file fields of run ``b``: arrival_times, converged_at, first_all_inside."""
        arrivals = [float(t) if ok else None
                    for t, ok in zip(self.last_entry[b], self.inside[b], strict=True)]
        done = all(a is not None for a in arrivals)
        fai = self.first_all_inside[b]
        return {
            "converged_at": max(arrivals) if done else None,
            "first_all_inside": None if np.isnan(fai) else float(fai),
            "arrival_times": arrivals,
        }

    def row(self, b: int) -> ArrivalTracker:
        """Run ``b`` alone: a ``(1, N)`` copy of its state (`lsan_mj.twin.batch_loop` tracks
        a whole batch in one tracker and hands each run its row)."""
        out = ArrivalTracker(self._layout, self._reference, (1, self.inside.shape[1]))
        out.inside[0], out.last_entry[0] = self.inside[b], self.last_entry[b]
        out.first_all_inside[0] = self.first_all_inside[b]
        return out

    def converged_at(self) -> np.ndarray:
        """``(B,)`` converged_at of every run; NaN where some object ends outside."""
        return np.where(self.inside.all(-1), np.nanmax(
            np.where(self.inside, self.last_entry, -np.inf), -1), np.nan)
