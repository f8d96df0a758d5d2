"""The run log: one CSV row per control step or per serial frame, line-flushed.

Written by ``lsan run --log`` (either engine) and by the hardware bridge (``lsan hw run
--log``); read by the identification (``lsan identify``). Columns, in order:

===============  =====  =================================================================
column           unit   meaning
===============  =====  =================================================================
``time``         s      time since the start of the run
``event``               what the row records: ``step`` (a control step of an engine), or
                        ``tx:TYPE`` / ``rx:TYPE`` (a frame sent / received on the line),
                        ``sim:POSITIONS`` (the hardware host's stand-in camera)
``cmd_I_J``      m      commanded height of actuator (I, J), 1-based as in the paper
                        (column I along x, row J along y); one per present actuator
``z_I_J``        m      measured height of actuator (I, J)
``x_K``, ``y_K`` m      tracked position of object K (1-based)
===============  =====  =================================================================

An empty field means "not in this row" (a heartbeat carries no heights, say). Actuator
columns list the present actuators in row-major order of ``(I, J)``.
"""

from __future__ import annotations

import csv
from collections.abc import Iterable
from pathlib import Path
from typing import IO

import numpy as np

from lsan_mj.layout import Layout

__all__ = ["RunLog", "columns", "read", "write_trajectory"]


def columns(layout: Layout, n_objects: int) -> list[str]:
    """The header of a log for ``layout`` and ``n_objects`` objects."""
    act = [f"{ia + 1}_{ja + 1}" for ia, ja in np.argwhere(layout.actuator_mask)]
    objs = [f"{c}_{k + 1}" for k in range(n_objects) for c in ("x", "y")]
    return ["time", "event", *(f"cmd_{a}" for a in act), *(f"z_{a}" for a in act), *objs]


class RunLog:
    """Append rows to a run log; every row is flushed at once (a killed run keeps its log).

    Args:
      path: the CSV file (created or truncated).
      layout: the surface; fixes the actuator columns.
      n_objects: number of tracked objects; fixes the position columns.
    """

    def __init__(self, path: str | Path, layout: Layout, n_objects: int):
        self._mask = layout.actuator_mask
        self._n = n_objects
        self._file: IO = open(path, "w", newline="", encoding="utf-8")  # noqa: SIM115
        self._writer = csv.writer(self._file)
        self._writer.writerow(columns(layout, n_objects))
        self._file.flush()

    def row(self, time: float, event: str = "step", *, commands=None, heights=None,
            positions=None) -> None:
        """Write one row. ``commands``, ``heights``: (n+1, m+1) m; ``positions``: (N, 2) m."""
        n_act = int(self._mask.sum())
        cells: list[str] = [repr(float(time)), event]
        for grid in (commands, heights):
            cells += _fields(None if grid is None else np.asarray(grid)[self._mask], n_act)
        cells += _fields(None if positions is None else np.asarray(positions).reshape(-1),
                         2 * self._n)
        self._writer.writerow(cells)
        self._file.flush()

    def close(self) -> None:
        self._file.close()

    def __enter__(self) -> RunLog:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def write_trajectory(path: str | Path, traj, layout: Layout) -> None:
    """Write a run's `lsan_mj.trajectory.Trajectory` as a log (``lsan run --log``): one
    ``step`` row per control instant with the commands, the measured heights and the
    positions the controller was given (``observed``: the tracker's, noise and delay
    included). Written to a temporary file and renamed, so a failed write loses nothing."""
    path = Path(path)
    part = path.with_name(f".{path.name}.part")
    try:
        with RunLog(part, layout, traj.observed.shape[1]) as log:
            for k, t in enumerate(traj.time):
                log.row(float(t), "step", commands=traj.commands[k], heights=traj.heights[k],
                        positions=traj.observed[k])
        part.replace(path)
    finally:
        part.unlink(missing_ok=True)


def _fields(values: Iterable[float] | None, count: int) -> list[str]:
    if values is None:
        return [""] * count
    return [repr(float(v)) for v in values]


def read(path: str | Path) -> tuple[list[str], list[str], np.ndarray]:
    """Read a run log: (header, event per row, values). ``values`` has one row per log
    row and ``len(header) - 1`` columns: the time, then every data column after ``event``,
    NaN where a field was empty."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty log")
    header, body = rows[0], rows[1:]
    if header[:2] != ["time", "event"]:
        raise ValueError(f"{path}: not a run log (first columns {header[:2]}, expected "
                         "['time', 'event'])")
    values = np.full((len(body), len(header) - 1), np.nan)
    for r, line in enumerate(body):
        if len(line) != len(header):
            raise ValueError(f"{path}: line {r + 2} has {len(line)} fields, the header "
                             f"{len(header)}")
        values[r, 0] = float(line[0])
        for c, v in enumerate(line[2:], start=1):
            if v:
                values[r, c] = float(v)
    return header, [line[1] for line in body], values
