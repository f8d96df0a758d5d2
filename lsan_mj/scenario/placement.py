"""Random object placement: positions uniform over the cells, clear of the walls and of
each other for objects of a size."""

from __future__ import annotations

import math

import numpy as np

from lsan_mj.layout import Layout

PLACEMENT_TRIES = 1000
"""Draws per object before `random_positions` gives up on a crowded surface."""
PLACEMENT_DENSITY = 0.4
"""Largest share of the surface the objects' footprints may cover for `random_positions`
(random sequential placement of discs jams near 0.55; beyond 0.4 it slows down sharply)."""


def random_positions(layout: Layout, count: int, rng: np.random.Generator, *,
                     size: float = 0.0, box: bool = False) -> np.ndarray:
    """``(count, 2)`` positions uniform over the cells of a layout, metres.

    With ``size`` r > 0 (the twin's objects: radius, or half side when ``box``), every
    position keeps r from every wall (each closed side of its cell, and each corner whose
    diagonal neighbour is missing) and from the other objects (centres 2 r apart:
    Euclidean, or along one axis at least for boxes, the twin's overlap rule in
    `lsan_mj.twin.model.start_positions`). The first draw is the plain uniform one (the
    same numbers as with r = 0); objects that break the rule are drawn again, in order,
    up to `PLACEMENT_TRIES` times each (`ValueError` if the surface is too crowded).
    """
    cell_size = np.array(layout.cell_size)
    cells = layout.cells[rng.integers(len(layout.cells), size=count)]
    pos = (cells + rng.uniform(size=(count, 2))) * cell_size
    if size <= 0:
        return pos
    if 2 * size >= cell_size.min():
        raise ValueError(f"objects of size {size:g} m do not fit a cell of "
                         f"{cell_size.min():g} m with clearance from its walls")
    footprint = (4.0 if box else math.pi) * size * size
    area = len(layout.cells) * float(np.prod(cell_size))
    if count * footprint > PLACEMENT_DENSITY * area:
        raise ValueError(f"{count} objects of size {size:g} m would cover "
                         f"{count * footprint / area:.0%} of the surface; random placement "
                         f"stops at {PLACEMENT_DENSITY:.0%} (fewer or smaller objects)")
    mask = np.pad(layout.mask, 1)

    def clear(k: int) -> bool:
        i, j = (int(v) for v in cells[k])
        u, v = pos[k] - cells[k] * cell_size  # in the cell, from its SW corner
        du, dv = (u, cell_size[0] - u), (v, cell_size[1] - v)
        for side in (0, 1):
            if not mask[i + 1 + (2 * side - 1), j + 1] and du[side] < size:
                return False
            if not mask[i + 1, j + 1 + (2 * side - 1)] and dv[side] < size:
                return False
        for sx in (0, 1):
            for sy in (0, 1):
                if (not mask[i + 1 + (2 * sx - 1), j + 1 + (2 * sy - 1)]
                        and math.hypot(du[sx], dv[sy]) < size):
                    return False
        d = np.abs(pos[:k] - pos[k])
        apart = (d >= 2 * size).any(-1) if box else np.hypot(d[:, 0], d[:, 1]) >= 2 * size
        return bool(apart.all())

    for k in range(count):
        for _ in range(PLACEMENT_TRIES):
            if clear(k):
                break
            cells[k] = layout.cells[rng.integers(len(layout.cells))]
            pos[k] = (cells[k] + rng.uniform(size=2)) * cell_size
        else:
            raise ValueError(f"cannot place {count} objects of size {size:g} m "
                             f"in {PLACEMENT_TRIES} draws each: the surface is too crowded "
                             "(fewer objects, smaller ones or another seed)")
    return pos
