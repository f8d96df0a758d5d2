"""Wave (paper, Section "Wave Control Logic")."""

from __future__ import annotations

import dataclasses
import functools

import numpy as np

from lsan_mj.controllers.command import MultiCellLaw
from lsan_mj.kinematics import length_update


@dataclasses.dataclass(frozen=True, kw_only=True)
class Wave(MultiCellLaw):
    """Full slope at the outermost occupied column and row on each side, zero elsewhere.

    ``DZ1[I] = a l`` at ``I = min(C_l)``, ``-a l`` at ``I = max(C_r)``, else 0; rows
    ``b l`` at ``min(R_d)``, ``-b l`` at ``max(R_u)`` (the paper's ``min(R_r)`` is a
    typo, docs/paper.md, correction 4).
    """

    def drops(self, positions):
        lay = self.layout
        al, bl = self.strokes
        i, j = self.columns_rows(positions)
        return _ripple(i, lay.n, self.reference[0], al), _ripple(j, lay.m, self.reference[1], bl)

    def surface(self, positions):
        """`MultiCellLaw.surface` from `_waves`, the same numbers in fewer numpy calls (a law
        is called on a handful of objects, where each call costs more than its arithmetic);
        with break-away or a table too large, the general path."""
        waves = self._waves
        if self.static_friction is not None or waves is None:
            return super().surface(positions)
        grid = self._grid
        ref = grid.ref
        # A batch's objects on axis 0 (`cells_by_object`), one run's on the last.
        batch = len(positions) >= BY_OBJECT_FROM
        ij = self.cells_by_object(positions) if batch else self.cells(positions)
        axis = 0 if batch else -1
        # (2, B): min(C_l), min(R_d) (n, m: none); max(C_r), max(R_u) (-1: none, slot k + 1)
        first = np.minimum.reduce(np.where(ij < ref, ij, grid.k), axis=axis)
        last = np.maximum.reduce(np.where(ij > ref, ij, -1), axis=axis)
        if not batch:
            first, last = first.T, last.T
        x = waves[0][first[0], last[0]]  # (B, 2n + 1): dz1, then the columns' heights
        y = waves[1][first[1], last[1]]
        n, m = grid.n, grid.m
        return x[:, :n], y[:, :m], x[:, n:, None] + y[:, None, m:]

    @functools.cached_property
    def _waves(self) -> tuple[np.ndarray, np.ndarray] | None:
        """Every wave the law can make, per axis: ``[first, last]`` (the outermost occupied
        column below the reference and above it, ``k`` and ``k + 1`` for none) -> its drops
        ``(k,)`` then the heights its length update gives the ``k + 1`` actuator lines
        (eqs. ``Z_IA_A``, ``Z_JA_A``; `length_update`'s own numbers, the other axis level):
        two ``(k + 2, k + 2, 2k + 1)`` tables, made once. None past `TABLE_LIMIT`."""
        lay = self.layout
        out = []
        for axis, (k, stroke) in enumerate(((lay.n, self.strokes[0]),
                                            (lay.m, self.strokes[1]))):
            if (k + 2) ** 2 * (2 * k + 1) > TABLE_LIMIT:
                return None
            first, last = (g.ravel() for g in np.indices((k + 2, k + 2)))
            dz = _scatter(first, last, k, stroke)  # (C, k)
            level = np.zeros((len(dz), (lay.m, lay.n)[axis]))
            lines = (length_update(dz, level, self.reference)[:, :, 0] if axis == 0 else
                     length_update(level, dz, self.reference)[:, 0, :])
            out.append(np.concatenate([dz, lines], -1).reshape(k + 2, k + 2, 2 * k + 1))
        return out[0], out[1]


BY_OBJECT_FROM = 8
"""Runs from which `Wave.surface` reduces over the objects on axis 0 (fewer, longer numpy
loops); below, one run's few objects stay on the last axis (fewer strides per call)."""
TABLE_LIMIT = 2_000_000
"""Entries of one `Wave._waves` table at most (16 MB): past it (a line of some 100 cells)
the law takes the general path."""


def _ripple(index: np.ndarray, k: int, r: int, stroke: float) -> np.ndarray:
    """``(B, N)`` column (or row) of every object to the ``(B, k)`` wave drops."""
    first = np.minimum.reduce(np.where(index < r, index, k), axis=-1)  # min(C_l); k: empty
    # max(C_r); -1 if C_r is empty, which indexes the last spare slot (k + 1)
    last = np.maximum.reduce(np.where(index > r, index, -1), axis=-1)
    return _scatter(first, last, k, stroke)


def _scatter(first: np.ndarray, last: np.ndarray, k: int, stroke: float) -> np.ndarray:
    """``(B, k)`` drops: ``stroke`` at column ``first``, ``-stroke`` at ``last`` (``(B,)``
    each; ``k`` and ``k + 1`` or ``-1``: none), 0 elsewhere."""
    out = np.zeros((len(first), k + 2))  # two spare slots take the "no object" case
    batch = np.arange(len(first))
    out[batch, first] = stroke
    out[batch, last] = -stroke
    return out[:, :k]
