"""Surface layouts: which cells exist, where the actuators stand, and how they are coupled.

A layout is a set of rectangular cells on an ``n x m`` grid (``n`` columns along x, ``m``
rows along y) carried by the tips of an ``(n+1) x (m+1)`` grid of vertical actuators
(paper, Section "System Description"; conventions in ``docs/paper.md``).

Index conventions used everywhere in this package (0-based in code, 1-based in the paper
and in scenario files):

* cell ``(i, j)`` is the paper's ``C[I, J]`` with ``I = i + 1``, ``J = j + 1``; it covers
  ``x in [i W, (i+1) W]``, ``y in [j L, (j+1) L]``;
* actuator ``(ia, ja)`` stands at ``(ia W, ja L)``;
* a cell's corners ``P1..P4`` are SW, SE, NE, NW, i.e. actuators ``(i, j)``, ``(i+1, j)``,
  ``(i+1, j+1)``, ``(i, j+1)`` (eq. ``four-actuators``).

Heights are always carried on the full ``(n+1, m+1)`` actuator grid; grid points that no
cell uses are not actuators (``actuator_mask`` is False there) and are kept at 0.
"""

from __future__ import annotations

import dataclasses
from collections import deque
from functools import cached_property

import numpy as np

__all__ = ["Layout", "LayoutError", "PROTOTYPE_T"]

# The prototype's 'T' of 4 square cells on 10 actuators (paper, Section "Experimental
# Prototype"): a bar of three cells with the stem below its middle cell.
PROTOTYPE_T = """
###
.#.
"""

# Corner offsets (di, dj) of P1..P4 = SW, SE, NE, NW (eq. four-actuators).
CORNERS = np.array([[0, 0], [1, 0], [1, 1], [0, 1]])


class LayoutError(ValueError):
    """A layout that cannot be built (bad size, empty or disconnected mask)."""


@dataclasses.dataclass(frozen=True, eq=False)
class Layout:
    """A surface of flat cells on the tips of vertical linear actuators.

    Attributes:
      mask: ``(n, m)`` bool, ``mask[i, j]`` is True where cell ``C[i+1, j+1]`` exists.
      cell_size: ``(W, L)``, distance between adjacent actuators along x and y, metres.
        Default 2 m x 2 m (paper, Section "Numerical Simulations": L = W = 200 cm).
      stroke: ``l``, actuator stroke, metres. Default 1 m (paper, same section: l = 100 cm).
    """

    mask: np.ndarray
    cell_size: tuple[float, float] = (2.0, 2.0)
    stroke: float = 1.0

    def __post_init__(self):
        mask = np.asarray(self.mask, dtype=bool)
        if mask.ndim != 2 or mask.size == 0:
            raise LayoutError(f"mask must be a non-empty 2-D grid of cells, got shape {mask.shape}")
        if not mask.any():
            raise LayoutError("mask has no cells: at least one '#' is needed")
        w, l_ = (float(v) for v in self.cell_size)
        if not (w > 0 and l_ > 0 and np.isfinite(w) and np.isfinite(l_)):
            raise LayoutError(f"cell size must be positive, got {list(self.cell_size)}")
        if not (self.stroke > 0 and np.isfinite(self.stroke)):
            raise LayoutError(f"stroke must be positive, got {self.stroke}")
        mask.setflags(write=False)
        object.__setattr__(self, "mask", mask)
        object.__setattr__(self, "cell_size", (w, l_))
        object.__setattr__(self, "stroke", float(self.stroke))
        if not _connected(mask):
            raise LayoutError("mask is not connected: every cell must be reachable from every "
                              "other through shared edges")

    # -- constructors ------------------------------------------------------------------

    @classmethod
    def grid(cls, n: int, m: int, **kwargs) -> Layout:
        """The full rectangular surface ``S(n, m)``."""
        if int(n) != n or int(m) != m or n < 1 or m < 1:
            raise LayoutError(f"S(n, m) needs positive integers, got n={n}, m={m}")
        return cls(np.ones((int(n), int(m)), bool), **kwargs)

    @classmethod
    def from_text(cls, text: str, **kwargs) -> Layout:
        """A mask drawn as text: ``#`` a cell, ``.`` none, the top line the northmost row."""
        lines = [ln.strip() for ln in text.strip("\n").splitlines() if ln.strip()]
        if not lines:
            raise LayoutError("mask text is empty: draw cells with '#' and gaps with '.'")
        width = max(len(ln) for ln in lines)
        for ln in lines:
            bad = set(ln) - {"#", "."}
            if bad:
                raise LayoutError(f"mask line {ln!r} has {sorted(bad)}: only '#' and '.' allowed")
        rows = [ln.ljust(width, ".") for ln in reversed(lines)]  # rows[j] is row j from the south
        mask = np.array([[rows[j][i] == "#" for j in range(len(rows))] for i in range(width)])
        return cls(mask, **kwargs)

    @classmethod
    def prototype(cls, **kwargs) -> Layout:
        """The prototype's T of 4 cells on 10 actuators (paper, "Experimental Prototype")."""
        return cls.from_text(PROTOTYPE_T, **kwargs)

    # -- sizes ---------------------------------------------------------------------------

    @property
    def n(self) -> int:
        """Columns along x."""
        return self.mask.shape[0]

    @property
    def m(self) -> int:
        """Rows along y."""
        return self.mask.shape[1]

    @property
    def width(self) -> float:
        """Cell size W along x, metres."""
        return self.cell_size[0]

    @property
    def length(self) -> float:
        """Cell size L along y, metres."""
        return self.cell_size[1]

    @property
    def extent(self) -> tuple[float, float]:
        """Size of the bounding box of the surface, ``(n W, m L)`` metres."""
        return self.n * self.width, self.m * self.length

    @property
    def is_full(self) -> bool:
        """True for a full rectangular grid S(n, m)."""
        return bool(self.mask.all())

    def to_text(self) -> str:
        """The mask as text (inverse of `from_text`)."""
        return "\n".join(
            "".join("#" if self.mask[i, j] else "." for i in range(self.n))
            for j in reversed(range(self.m))
        )

    # -- cells and actuators -----------------------------------------------------------

    @cached_property
    def cells(self) -> np.ndarray:
        """``(C, 2)`` int, the ``(i, j)`` of every cell, column-major (i, then j)."""
        return np.argwhere(self.mask)

    @cached_property
    def actuator_mask(self) -> np.ndarray:
        """``(n+1, m+1)`` bool, True where a grid point carries an actuator."""
        am = np.zeros((self.n + 1, self.m + 1), bool)
        for di, dj in CORNERS:
            am[di : di + self.n, dj : dj + self.m] |= self.mask
        am.setflags(write=False)
        return am

    @cached_property
    def actuators(self) -> np.ndarray:
        """``(A, 2)`` int, the ``(ia, ja)`` of every actuator, column-major."""
        return np.argwhere(self.actuator_mask)

    @cached_property
    def incidence(self) -> np.ndarray:
        """``(C, 4)`` int, the index into `actuators` of corners P1..P4 of every cell."""
        index = -np.ones(self.actuator_mask.shape, int)
        index[self.actuator_mask] = np.arange(len(self.actuators))
        corners = self.cells[:, None, :] + CORNERS[None]
        return index[corners[..., 0], corners[..., 1]]

    @cached_property
    def constraint_matrix(self) -> np.ndarray:
        """``(C, A)`` planarity constraints ``Z1 - Z2 + Z3 - Z4 = 0`` (eq. ``4-1``), by cell.

        Dense, ``C A`` floats: for small layouts and as the tests' oracle for
        `constraint_rank` (S(200, 200) would take 12 GiB).
        """
        a = np.zeros((len(self.cells), len(self.actuators)))
        rows = np.arange(len(self.cells))
        for corner, sign in enumerate((1.0, -1.0, 1.0, -1.0)):
            a[rows, self.incidence[:, corner]] = sign
        return a

    @property
    def constraint_rank(self) -> int:
        """Rank of the planarity constraints: the number of cells, for every mask.

        Proof: order the cells lexicographically by ``(i, j)`` and give each its NE
        corner ``P3 = (i+1, j+1)``. That actuator is also a corner of cells ``(i+1, j)``,
        ``(i, j+1)`` and ``(i+1, j+1)`` only, all later in the order. So the square
        submatrix of `constraint_matrix` on the cells' NE corners (distinct actuators,
        since a cell is its NE corner minus ``(1, 1)``) is triangular with ``+1`` on its
        diagonal, its determinant is 1, and the ``C`` rows are independent. The tests
        compare this with the dense rank on random masks.
        """
        return len(self.cells)

    @property
    def dof(self) -> int:
        """Degrees of freedom of the surface: actuators minus the rank of the constraints."""
        return len(self.actuators) - self.constraint_rank

    @cached_property
    def column_runs(self) -> list[tuple[int, int, int]]:
        """Runs of vertically adjacent cells, ``(i, j_first, j_last)``; each shares one pitch."""
        return _runs(self.mask)

    @cached_property
    def row_runs(self) -> list[tuple[int, int, int]]:
        """Runs of horizontally adjacent cells, ``(j, i_first, i_last)``; each shares one roll."""
        return _runs(self.mask.T)

    def facts(self, *, reference: tuple[int, int] | None = None) -> dict:
        """The kinematic facts ``lsan analyze --json`` prints, JSON-ready.

        Sizes, the constraint rank and DOF (`constraint_rank`), and the independent
        control inputs: one drop ``DZ1`` per column run and one ``DZ2`` per row run,
        indices 1-based as in the paper. ``reference``, a 0-based cell ``(i, j)``, is
        added 1-based when given. Linear in the number of cells (S(500, 500) included).
        """
        rank = self.constraint_rank
        info = {
            "surface": f"S({self.n},{self.m})" if self.is_full else "mask",
            "mask": self.to_text(),
            "cell_size": list(self.cell_size),
            "stroke": self.stroke,
            "cells": len(self.cells),
            "actuators": len(self.actuators),
            "constraints_rank": rank,
            "dof": self.dof,
            "orientation_dof": self.dof - 1,
            "inputs": {
                "columns": [{"I": i + 1, "J": [j0 + 1, j1 + 1], "input": f"DZ1 of column {i + 1}"}
                            for i, j0, j1 in self.column_runs],
                "rows": [{"J": j + 1, "I": [i0 + 1, i1 + 1], "input": f"DZ2 of row {j + 1}"}
                         for j, i0, i1 in self.row_runs],
            },
        }
        if reference is not None:
            info["reference"] = [int(reference[0]) + 1, int(reference[1]) + 1]
        return info

    # -- geometry ------------------------------------------------------------------------

    def cell_of(self, xy: np.ndarray) -> np.ndarray:
        """Cell ``(i, j)`` under each point, ``(..., 2)`` int; -1 where no cell is there.

        A point on a shared edge belongs to the cell to its north-east; the outer
        east and north margins belong to the last cell.
        """
        xy = np.asarray(xy, float)
        xy = np.where(np.isfinite(xy), xy, -1.0)  # NaN (out of play): on no cell
        # Far off the surface stays off it, in int range (1e300 m would not cast).
        xy = np.clip(xy, -1.0, 2.0 * np.array(self.extent))
        ij = np.floor(xy / np.array(self.cell_size)).astype(int)
        ij -= xy == np.array(self.extent)  # the east and north margins close the last cell
        inside = (ij >= 0).all(-1) & (ij < np.array([self.n, self.m])).all(-1)
        ok = np.zeros(inside.shape, bool)
        ok[inside] = self.mask[ij[inside, 0], ij[inside, 1]]
        return np.where(ok[..., None], ij, -1)

    def in_cell(self, xy: np.ndarray, cell: tuple[int, int]) -> np.ndarray:
        """True where a point lies in cell ``(i, j)``, ``(...,)`` bool: the one inside test.

        A point is in the cell `cell_of` gives it: the bounds are half-open,
        ``[i W, (i+1) W) x [j L, (j+1) L)``, closed at the surface's east and north
        margins, so a point on an edge shared with a neighbour is in exactly one of the
        two cells. The engines (the analytic engine's cell bookkeeping starts from
        `cell_of`), the arrival times (`lsan_mj.metrics`), the twin's reward and the plots
        all ask this function "is this object inside the reference cell?".
        """
        xy = np.asarray(xy, float)
        i, j = cell
        if not (0 <= i < self.n and 0 <= j < self.m and self.mask[i, j]):
            return (self.cell_of(xy) == np.asarray(cell)).all(-1)  # (-1, -1): off the cells
        # `cell_of`'s arithmetic for the one cell (its clip and NaN rule change no answer
        # here), in fewer array passes: the twin asks every control step.
        q = np.floor(xy / self.cell_size)
        q -= xy == self.extent
        return (q == cell).all(-1)

    def contains(self, xy: np.ndarray) -> np.ndarray:
        """True where a point lies on a cell of the surface, ``(...,)`` bool."""
        return (self.cell_of(xy) >= 0).all(-1)

    def cell_distances(self, cell: tuple[int, int], *, along_x: bool = True,
                       along_y: bool = True) -> np.ndarray:
        """Steps through shared sides from every cell to ``cell`` (breadth-first search on
        the cell graph), ``(n, m)`` int; -1 in holes and where ``cell`` cannot be reached.
        ``along_x=False`` (``along_y=False``) forbids steps along x (y)."""
        steps = [s for s, ok in (((-1, 0), along_x), ((1, 0), along_x), ((0, -1), along_y),
                                 ((0, 1), along_y)) if ok]
        dist = -np.ones((self.n, self.m), int)
        dist[cell] = 0
        queue = deque([tuple(cell)])
        while queue:
            i, j = queue.popleft()
            for di, dj in steps:
                p, q = i + di, j + dj
                if 0 <= p < self.n and 0 <= q < self.m and self.mask[p, q] and dist[p, q] < 0:
                    dist[p, q] = dist[i, j] + 1
                    queue.append((p, q))
        return dist

    def check_heights(self, heights: np.ndarray, *, atol: float = 1e-9) -> None:
        """Raise `ValueError` if an actuator height leaves the stroke ``[0, l]``."""
        h = np.asarray(heights)[..., self.actuator_mask]
        lo, hi = h.min(initial=0.0), h.max(initial=0.0)
        if lo < -atol or hi > self.stroke + atol:
            raise ValueError(f"actuator heights span [{lo:.6g}, {hi:.6g}] m, outside the "
                             f"stroke [0, {self.stroke:g}] m")


def _connected(mask: np.ndarray) -> bool:
    """True if every cell reaches every other through shared edges.

    Union-find in numpy (hook each edge's larger root onto the smaller, then compress the
    paths fully): a few passes over the ``(n, m)`` grid, S(500, 500) in tens of ms.
    """
    n, m = mask.shape
    index = np.arange(n * m).reshape(n, m)
    east = mask[:-1, :] & mask[1:, :]
    north = mask[:, :-1] & mask[:, 1:]
    u = np.concatenate([index[:-1, :][east], index[:, :-1][north]])
    v = np.concatenate([index[1:, :][east], index[:, 1:][north]])
    parent = np.arange(n * m)
    while True:
        pu, pv = parent[u], parent[v]  # roots: parent is fully compressed here
        apart = pu != pv
        if not apart.any():
            break
        np.minimum.at(parent, np.maximum(pu, pv)[apart], np.minimum(pu, pv)[apart])
        while not np.array_equal(grand := parent[parent], parent):
            parent = grand
    roots = parent[index[mask]]
    return bool((roots == roots[0]).all())


def _runs(mask: np.ndarray) -> list[tuple[int, int, int]]:
    runs = []
    for i, line in enumerate(mask):
        j = 0
        while j < len(line):
            if line[j]:
                k = j
                while k + 1 < len(line) and line[k + 1]:
                    k += 1
                runs.append((i, j, k))
                j = k + 1
            else:
                j += 1
    return runs


def boundary_edges(layout: Layout) -> list[tuple[float, float, float, float, str]]:
    """``(x0, y0, x1, y1, outward)`` of every cell edge without a neighbour across it."""
    w, l_ = layout.cell_size
    mask = layout.mask
    edges = []

    def cell(i, j):
        return 0 <= i < layout.n and 0 <= j < layout.m and mask[i, j]

    for i, j in layout.cells:
        if not cell(i - 1, j):
            edges.append((i * w, j * l_, i * w, (j + 1) * l_, "-x"))
        if not cell(i + 1, j):
            edges.append(((i + 1) * w, j * l_, (i + 1) * w, (j + 1) * l_, "+x"))
        if not cell(i, j - 1):
            edges.append((i * w, j * l_, (i + 1) * w, j * l_, "-y"))
        if not cell(i, j + 1):
            edges.append((i * w, (j + 1) * l_, (i + 1) * w, (j + 1) * l_, "+y"))
    return edges

