"""Wave (paper, Section "Wave Control Logic")."""

from __future__ import annotations

import dataclasses

import numpy as np

from lsan_mj.controllers.command import MultiCellLaw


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


def _ripple(index: np.ndarray, k: int, r: int, stroke: float) -> np.ndarray:
    """``(B, N)`` column (or row) of every object to the ``(B, k)`` wave drops."""
    out = np.zeros((index.shape[0], k + 2))  # two spare slots take the "no object" case
    batch = np.arange(index.shape[0])
    first = np.minimum.reduce(np.where(index < r, index, k), axis=-1)  # min(C_l); k: empty
    # max(C_r); -1 if C_r is empty, which indexes the last spare slot (k + 1)
    last = np.maximum.reduce(np.where(index > r, index, -1), axis=-1)
    out[batch, first] = stroke
    out[batch, last] = -stroke
    return out[:, :k]
