"""The output of every control law, and the occupied column/row sets they share."""

from __future__ import annotations

import dataclasses

import numpy as np

from lsan_mj.kinematics import length_update
from lsan_mj.layout import Layout


@dataclasses.dataclass(frozen=True)
class Command:
    """A control law's output for a batch of surfaces.

    Attributes:
      dz1: ``(B, n)`` drop ``Z1 - Z2`` of every column, metres (the path law: ``(B, n, m)``,
        of every cell, 0 in holes).
      dz2: ``(B, m)`` drop ``Z1 - Z4`` of every row, metres (the path law: ``(B, n, m)``).
      heights: ``(B, n+1, m+1)`` actuator height commands, metres.
    """

    dz1: np.ndarray
    dz2: np.ndarray
    heights: np.ndarray


@dataclasses.dataclass(frozen=True, kw_only=True)
class MultiCellLaw:
    """Shared parts of the multi-cell laws (paper, Section "Multi-Cell Control").

    Attributes:
      layout: the surface.
      reference: ``(ir, jr)``, 0-based reference cell.
      a, b: shares of the stroke along x and y, ``a + b = 1``.
    """

    layout: Layout
    reference: tuple[int, int]
    a: float = 0.5
    b: float = 0.5

    cell_based = True
    """The command depends on the positions only through the occupied cells."""

    def __post_init__(self):
        if self.a < 0 or self.b < 0 or abs(self.a + self.b - 1.0) > 1e-9:
            raise ValueError(f"a and b must be >= 0 with a + b = 1, got a={self.a}, b={self.b}")

    def __call__(self, positions: np.ndarray) -> Command:
        positions = np.asarray(positions, float)
        if positions.ndim != 3 or positions.shape[-1] != 2:
            raise ValueError(f"positions must be (B, N, 2), got {positions.shape}")
        dz1, dz2 = self.drops(positions)
        heights = length_update(dz1, dz2, self.reference)
        if not self.layout.is_full:
            heights = heights * self.layout.actuator_mask
        return Command(dz1, dz2, heights)

    def drops(self, positions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        raise NotImplementedError

    def columns_rows(self, positions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Column ``i`` and row ``j`` of every object, two ``(B, N)`` int arrays."""
        lay = self.layout
        i = np.clip((positions[..., 0] // lay.width).astype(int), 0, lay.n - 1)
        j = np.clip((positions[..., 1] // lay.length).astype(int), 0, lay.m - 1)
        return i, j

    def occupied(self, positions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Columns ``(B, n)`` and rows ``(B, m)`` holding at least one object (the sets
        C-bar and R-bar of Section "Distributed Allocation Control Logic")."""
        lay = self.layout
        i, j = self.columns_rows(positions)
        bsz = positions.shape[0]
        rows = np.arange(bsz)[:, None]
        cols = np.zeros((bsz, lay.n), bool)
        cols[rows, i] = True
        rws = np.zeros((bsz, lay.m), bool)
        rws[rows, j] = True
        return cols, rws

    @property
    def strokes(self) -> tuple[float, float]:
        """``(a l, b l)``: the stroke each side may spend along x and along y, metres."""
        return self.a * self.layout.stroke, self.b * self.layout.stroke


def sides(k: int, r: int) -> tuple[np.ndarray, np.ndarray]:
    """Masks of the indices below and above the reference index ``r`` among ``k``."""
    idx = np.arange(k)
    return idx < r, idx > r
