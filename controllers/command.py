"""The output of every control law, and the occupied column/row sets they share."""

from __future__ import annotations

import dataclasses
import fractions
import functools
import math

import numpy as np

from lsan_mj.kinematics import length_update
from lsan_mj.layout import Layout

FLOOR_DIVIDE_BELOW = 2048
"""Positions (x and y counted apart) below which `MultiCellLaw.cells` floor-divides (fewer
numpy calls: one run's law) instead of rounding and correcting (a batch's)."""
BREAK_MARGIN = 0.05
"""Break-away mode: the slope a cell must keep is ``tan = mu_s (1 + BREAK_MARGIN)``. The
twin's measured break-away lies within 2 % of mu for flat objects (README, "Break-away");
5 % is ours."""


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
      exit: a point ``(x, y)`` (metres) on a wall side of the reference cell, or None.
        With an exit the reference cell is not held level: it tilts towards the exit with
        the stroke the law leaves unused (our variant of the paper's single-cell law, see
        `exit_tilt`).
      static_friction: mu_s the law must break (`break_away`), or None: the split as given.
    """

    layout: Layout
    reference: tuple[int, int]
    a: float = 0.5
    b: float = 0.5
    exit: tuple[float, float] | None = None
    static_friction: float | None = None

    cell_based = True
    """The command depends on the positions only through the occupied cells."""

    def __post_init__(self):
        if self.a < 0 or self.b < 0 or abs(self.a + self.b - 1.0) > 1e-9:
            raise ValueError(f"a and b must be >= 0 with a + b = 1, got a={self.a}, b={self.b}")

    def __call__(self, positions: np.ndarray) -> Command:
        positions = np.asarray(positions, float)
        if positions.ndim != 3 or positions.shape[-1] != 2:
            raise ValueError(f"positions must be (B, N, 2), got {positions.shape}")
        dz1, dz2, heights = self.surface(positions)
        if self.exit is not None:
            heights = self.exit_tilt(heights)
        grid = self._grid
        if not grid.full:
            heights = heights * grid.actuators
        return Command(dz1, dz2, heights)

    def surface(self, positions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(dz1, dz2, heights)`` before the exit's tilt and the holes' mask: the law's
        drops (`break_away` applied) and their heights by the length update."""
        dz1, dz2 = self.drops(positions)
        if self.static_friction is not None:
            dz1, dz2 = self.break_away(positions, dz1, dz2)
        return dz1, dz2, length_update(dz1, dz2, self.reference)

    def exit_tilt(self, heights: np.ndarray) -> np.ndarray:
        """Tilt the reference cell towards the exit by the stroke left unused.

        The paper's length update holds the reference cell level at height 0. With an
        exit, every actuator on the far side of the reference cell's column (exit west or
        east) or row (exit south or north) from the exit is raised by ``l - range``, the
        stroke the law's own surface leaves free (``range``: its highest minus its lowest
        actuator): a step ``u[ia]`` or ``v[ja]`` added to every height keeps every cell
        flat (eq. ``4-1``). The reference cell then drops ``l - range`` towards the exit
        (the single-cell law's saturated tilt, at most ``l``), and so does the rest of its
        column or row; with objects still out on the surface the law keeps its slopes.
        """
        lay = self.layout
        size = np.array(lay.cell_size)
        ref = np.array(self.reference)
        ex = np.asarray(self.exit, float)
        axis = int(np.argmin(np.minimum(np.abs(ex - ref * size), np.abs(ex - (ref + 1) * size))
                             / size))
        east = bool(np.isclose(ex[axis], (ref[axis] + 1) * size[axis]))
        live = heights[..., lay.actuator_mask]
        spare = lay.stroke - (live.max(-1) - live.min(-1))  # (B,)
        line = np.arange((lay.n, lay.m)[axis] + 1)
        raised = line <= ref[axis] if east else line > ref[axis]
        step = spare[:, None] * raised  # (B, n+1) or (B, m+1)
        return heights + (step[:, :, None] if axis == 0 else step[:, None, :])

    def drops(self, positions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        raise NotImplementedError

    def break_away(self, positions, dz1, dz2):
        """Switch to the prototype's full-inclination mode where the split cannot break
        static friction (paper, "Experimental Prototype": a, b in {0, 1}).

        An object off the reference column needs a slope along x, one off the reference
        row a slope along y. Where the most the split gives there, ``a l / W`` or
        ``b l / L``, is below ``tan = mu_s (1 + BREAK_MARGIN)``, that surface of the batch
        takes the law's drops for ``a, b = 1, 0`` while some object is still off the
        reference column, then ``0, 1`` (columns first, then rows: stateless, so it holds
        under any control period and actuator speed). The law's own shape is kept: where
        it spreads the stroke over several columns (funnel, distributed) or tilts only
        the outermost (wave), so does the full mode. When ``l / W`` itself is below the
        threshold no split breaks friction on that axis; the full mode is still the most
        slope there is.
        """
        lay = self.layout
        i, j = self.columns_rows(positions)
        off_col = (i != self.reference[0]).any(-1)  # (B,): some object needs x
        off_row = (j != self.reference[1]).any(-1)
        tan = self.static_friction * (1.0 + BREAK_MARGIN)
        al, bl = self.strokes
        short = (off_col & (al / lay.width < tan)) | (off_row & (bl / lay.length < tan))
        if not short.any():
            return dz1, dz2
        x1, x2 = dataclasses.replace(self, a=1.0, b=0.0, static_friction=None).drops(positions)
        y1, y2 = dataclasses.replace(self, a=0.0, b=1.0, static_friction=None).drops(positions)
        along_x = (short & off_col)[:, None]
        along_y = (short & ~off_col)[:, None]
        dz1 = np.where(along_x, x1, np.where(along_y, y1, dz1))
        dz2 = np.where(along_x, x2, np.where(along_y, y2, dz2))
        return dz1, dz2

    def columns_rows(self, positions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Column ``i`` and row ``j`` of every object, two ``(B, N)`` int arrays."""
        ij = self.cells(positions)
        return ij[:, 0], ij[:, 1]

    def cells(self, positions: np.ndarray) -> np.ndarray:
        """`columns_rows` as one ``(B, 2, N)`` int array (columns, then rows)."""
        # The objects along the last axis: reductions over them run contiguous.
        return self._cells(np.ascontiguousarray(positions.transpose(0, 2, 1)))

    def cells_by_object(self, positions: np.ndarray) -> np.ndarray:
        """`cells` as ``(N, 2, B)``: a batch's reductions over the objects (axis 0) then
        run over whole rows of ``B`` (`lsan_mj.controllers.wave`: 6x faster than along
        the last axis for 550 runs)."""
        return self._cells(np.ascontiguousarray(positions.transpose(1, 2, 0)))

    def _cells(self, p: np.ndarray) -> np.ndarray:
        """The cells of positions ``p`` (``(..., 2, ...)``: x then y on axis 1), ints of
        its shape. Objects out of play (positions not finite: delivered through an exit)
        count as in the reference cell, whose column and row every law ignores. Both axes
        in one pass of each step (a law is called on 20 objects: numpy's per-call cost
        rules)."""
        grid = self._grid
        finite = np.isfinite(p)
        every = np.count_nonzero(finite) == finite.size  # ndarray.all, 3x cheaper here
        if not every:
            p = np.where(finite, p, 0.0)
        if p.size < FLOOR_DIVIDE_BELOW:
            ij = (p // grid.size).astype(int)
        else:
            # p // size without numpy's float floor_divide (an fmod per element: 550 of a
            # 550-run law's 1,940 us): the quotient rounded, then one lower where p lies
            # below the cell's first float (`_edges`): the same integers, about half the
            # cost of the floor division and its cast.
            ij = (p / grid.size).astype(int)
            np.minimum(np.maximum(ij, 0, out=ij), grid.top + 1, out=ij)
            ij -= p < grid.edges[ij + grid.offset]
        np.minimum(np.maximum(ij, 0, out=ij), grid.top, out=ij)  # np.clip(ij, 0, top)
        if every:
            return ij
        live = finite[:, :1] & finite[:, 1:]
        return np.where(live, ij, grid.ref)

    @functools.cached_property
    def _grid(self) -> _Grid:
        """The layout's constants the laws read at every call, made once."""
        lay = self.layout
        edges = np.full((2, max(lay.n, lay.m) + 1), np.inf)
        edges[0, :lay.n + 1], edges[1, :lay.m + 1] = (_edges(size, k) for size, k in
                                                      zip(lay.cell_size, (lay.n, lay.m)))
        return _Grid(size=np.array(lay.cell_size, float)[:, None],
                     top=np.array([[lay.n - 1], [lay.m - 1]]), k=np.array([[lay.n], [lay.m]]),
                     edges=edges.ravel(), offset=np.array([[0], [edges.shape[1]]]),
                     ref=np.array(self.reference)[:, None], n=lay.n, m=lay.m,
                     full=lay.is_full, actuators=lay.actuator_mask)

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


@dataclasses.dataclass(frozen=True)
class _Grid:
    """`MultiCellLaw._grid`: a layout's constants (numpy arrays where the laws compute)."""

    size: np.ndarray  # (2, 1) the cell size (W, L), m
    top: np.ndarray  # (2, 1) the last column and row (n - 1, m - 1)
    k: np.ndarray  # (2, 1) the columns and rows (n, m)
    ref: np.ndarray  # (2, 1) the reference cell (ir, jr)
    edges: np.ndarray  # (2 K,) per axis (K apart, `offset`): `_edges` of its columns or rows
    offset: np.ndarray  # (2, 1) each axis' first entry in edges (0, K)
    n: int
    m: int
    full: bool  # Layout.is_full
    actuators: np.ndarray  # (n+1, m+1) bool, Layout.actuator_mask


def _edges(size: float, k: int) -> np.ndarray:
    """``(k + 1,)``: -inf, then for ``q = 1..k`` the least float ``x`` with ``x // size >= q``
    (the first float at or past ``q size`` in exact arithmetic, where numpy's floor division,
    fmod-exact, turns), so ``p // size`` is ``q - (p < edges[q])`` for ``q = int(p / size)``
    (a rounded quotient is the exact floor or one above it)."""
    out = [-math.inf]
    for q in range(1, k + 1):
        exact = fractions.Fraction(q) * fractions.Fraction(size)
        x = float(exact)
        out.append(x if fractions.Fraction(x) >= exact else math.nextafter(x, math.inf))
    return np.array(out)


def sides(k: int, r: int) -> tuple[np.ndarray, np.ndarray]:
    """Masks of the indices below and above the reference index ``r`` among ``k``."""
    idx = np.arange(k)
    return idx < r, idx > r
