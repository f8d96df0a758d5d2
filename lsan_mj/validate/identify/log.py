"""The run log as `lsan identify` reads it, its parameters set on a scenario, a log of
known parameters, and the direct estimate of mu and b_f from the log alone (no rollout)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from lsan_mj import kinematics, runlog
from lsan_mj.errors import UserError
from lsan_mj.scenario import Scenario

PARAMETERS = {
    # name: (unit, lower bound, upper bound); bounds are the search box, wide on purpose.
    "time_constant": ("s", None, 20.0),  # lower bound: just above the servo's own lag
    "friction": ("", 1e-4, 3.0),
    "viscous_friction": ("1/s", 1e-4, 50.0),
}
MAX_LOG_SECONDS = 60.0
"""s: the longest log replayed: about 3 minutes of fitting (a 20 s log of 3 boxes takes
the time in docs/identify.md; the cost grows with the log)."""
MOVING_SPEED = 0.01
"""m/s: the direct estimate uses the instants an object moves faster than this (sliding;
below it the static friction force is any value up to mu N)."""


@dataclasses.dataclass(frozen=True)
class LogData:
    """A run log's signals, each with its own times (``A`` actuators, ``N`` objects): an
    engine's log has all three on every ``step`` row, the bridge's on separate frames."""

    command_time: np.ndarray  # (Tc,) s, since the start of the run
    commands: np.ndarray  # (Tc, A) m, in layout.actuators order, held until the next
    height_time: np.ndarray  # (Th,) s
    heights: np.ndarray  # (Th, A) m, measured
    position_time: np.ndarray  # (Tp,) s
    positions: np.ndarray  # (Tp, N, 2) m, tracked
    engine: bool = True  # the positions come from an engine's step rows (the tracker's view)

    @property
    def time(self) -> np.ndarray:
        """The tracked positions' times, s (an engine's log: every step row's)."""
        return self.position_time

    @property
    def end(self) -> float:
        """The last measurement's time, s."""
        return float(max(self.height_time[-1], self.position_time[-1]))


def read_log(path: str | Path, scenario: Scenario) -> LogData:
    """The log's commands, heights and positions (each from the rows that carry all of its
    fields); `UserError` naming the file and the line if its columns do not match the
    scenario's actuators and objects, a signal has fewer than 3 rows or repeats a time, a
    height or command is off the stroke (``[-l, 2 l]``), a position off the surface by
    more than its size, or the log is longer than `MAX_LOG_SECONDS` (and everything
    `lsan_mj.runlog.read` refuses)."""
    path = Path(path)
    header, events, values = runlog.read(path)
    want = runlog.columns(scenario.layout, scenario.n_objects)
    if header != want:
        n_act = len(scenario.layout.actuators)
        got_act = sum(c.startswith("cmd_") for c in header)
        got_obj = sum(c.startswith("x_") for c in header)
        raise UserError(
            f"{path}: its columns do not match {scenario.name} (the log has {got_act} "
            f"actuator and {got_obj} object columns, the scenario {n_act} actuators and "
            f"{scenario.n_objects} objects, header as lsan_mj.runlog.columns)")
    n_act = len(scenario.layout.actuators)
    t = values[:, 0]
    if len(t) and t[-1] > MAX_LOG_SECONDS:
        raise UserError(f"{path}: line {len(t) + 1}: time {t[-1]:g} s; identify replays at "
                        f"most {MAX_LOG_SECONDS:g} s of log (the fit's time grows with it; "
                        "cut the log)")
    lay = scenario.layout
    stroke, ext = lay.stroke, np.array(lay.extent)
    margin = 2 * max(lay.cell_size)
    lo_hi = {"commands": (-stroke, 2 * stroke), "heights": (-stroke, 2 * stroke)}
    blocks = {"commands": values[:, 1:1 + n_act], "heights": values[:, 1 + n_act:1 + 2 * n_act],
              "positions": values[:, 1 + 2 * n_act:]}
    pos_lo = np.tile(-margin * np.ones(2), scenario.n_objects)
    pos_hi = np.tile(ext + margin, scenario.n_objects)
    got = {}
    for name, block in blocks.items():
        lo, hi = lo_hi.get(name, (pos_lo, pos_hi))
        bad = np.isfinite(block) & ((block < lo) | (block > hi))
        if bad.any():
            r, c = np.argwhere(bad)[0]
            col = header[2 + (0 if name == "commands" else n_act if name == "heights"
                              else 2 * n_act) + c]
            where = ("[-l, 2 l] of the stroke l = " f"{stroke:g} m" if name != "positions"
                     else f"the surface ({ext[0]:g} x {ext[1]:g} m) and {margin:g} m around it")
            raise UserError(f"{path}: line {r + 2}, {col}: {block[r, c]:g} m, outside {where}")
        rows = np.flatnonzero(np.isfinite(block).all(1))
        if len(rows) < 3:
            raise UserError(f"{path}: needs at least 3 rows with every {name} field (it has "
                            f"{len(rows)})")
        rep = np.flatnonzero(np.diff(t[rows]) <= 0)
        if len(rep):
            r = rows[rep[0] + 1]
            raise UserError(f"{path}: line {r + 2}: {name} at time {t[r]!r} s again (line "
                            f"{rows[rep[0]] + 2}); each signal's times must increase")
        got[name] = (t[rows], block[rows], rows)
    pos_rows = got["positions"][2]
    return LogData(command_time=got["commands"][0], commands=got["commands"][1],
                   height_time=got["heights"][0], heights=got["heights"][1],
                   position_time=got["positions"][0],
                   positions=got["positions"][1].reshape(-1, scenario.n_objects, 2),
                   engine=all(events[r] == "step" for r in pos_rows))


def with_parameters(scenario: Scenario, values: dict[str, float]) -> Scenario:
    """``scenario`` with the named `PARAMETERS` set (e.g. an identification's estimates:
    ``{k: e.value for k, e in result.estimates.items()}``, or the truth of a synthetic
    log); the others as they are."""
    unknown = sorted(set(values) - set(PARAMETERS))
    if unknown:
        raise ValueError(f"unknown parameters {unknown}: identify fits {list(PARAMETERS)}")
    objects = {k: float(values[k]) for k in ("friction", "viscous_friction") if k in values}
    out = scenario.with_objects(**objects) if objects else scenario
    if "time_constant" in values:
        out = out.replace(actuators=dataclasses.replace(
            out.actuators, time_constant=float(values["time_constant"])))
    return out


def synthetic_log(scenario: Scenario, path: str | Path):
    """Run ``scenario`` closed loop on the twin and write its run log to ``path`` (the
    positions as its ``[tracker]`` saw them, `lsan_mj.runlog.write_trajectory`): a log of
    known parameters, for checking a fit. Returns the run's `Trajectory`."""
    from lsan_mj.twin import run as twin_run

    trajectory = twin_run(scenario).trajectory
    runlog.write_trajectory(path, trajectory, scenario.layout)
    return trajectory


def direct_estimate(scenario: Scenario, log: LogData) -> tuple[float, float] | None:
    """``(mu, b_f)`` from the log alone, or None when no object slides in it.

    The paper's point mass on the cell under it (eq. ``eom``, with Coulomb friction
    ``mu g cos(theta)`` against the velocity) is linear in mu and b_f: a least-squares
    fit of ``a - forcing = -mu g_n v/|v| - b_f v`` over the instants an object moves
    faster than `MOVING_SPEED`, with velocities and accelerations from central
    differences over 0.1 s and the slopes from the measured heights (robust: a second
    pass without the samples off by more than 3 median deviations: knocks, walls, folds).
    """
    lay = scenario.layout
    t, p = log.position_time, log.positions
    if len(t) < 5:
        return None
    w, l_ = lay.cell_size
    g = scenario.gravity
    k = max(1, int(round(0.1 / float(np.median(np.diff(t))))))
    if len(t) <= 2 * k:
        return None
    i = np.arange(k, len(t) - k)
    d1, d0 = (t[i + k] - t[i])[:, None, None], (t[i] - t[i - k])[:, None, None]
    v = (p[i + k] - p[i - k]) / (d1 + d0)
    a = 2 * ((p[i + k] - p[i]) / d1 - (p[i] - p[i - k]) / d0) / (d1 + d0)
    grid = np.zeros((len(i), lay.n + 1, lay.m + 1))
    for c, (ia, ja) in enumerate(lay.actuators):
        grid[:, ia, ja] = np.interp(t[i], log.height_time, log.heights[:, c])
    dz1, dz2 = kinematics.drops(grid)
    ij = lay.cell_of(p[i])
    on = (ij >= 0).all(-1)
    ii, jj = np.where(on, ij[..., 0], 0), np.where(on, ij[..., 1], 0)
    rows = np.arange(len(i))[:, None]
    grad = np.stack([-dz1[rows, ii, jj] / w, -dz2[rows, ii, jj] / l_], -1)  # dz/dx, dz/dy
    tan2 = (grad ** 2).sum(-1, keepdims=True)
    forcing = -g * grad / (1 + tan2)
    g_n = g / np.sqrt(1 + tan2)
    speed = np.linalg.norm(v, axis=-1, keepdims=True)
    use = on & (speed[..., 0] > MOVING_SPEED)
    if use.sum() < 10:
        return None
    a_mat = np.stack([(-g_n * v / np.maximum(speed, 1e-12))[use], -v[use]], -1)  # (S, 2, 2)
    y = (a - forcing)[use]
    a_mat, y = a_mat.reshape(-1, 2), y.reshape(-1)
    keep = np.ones(len(y), bool)
    for _ in range(2):
        sol, *_ = np.linalg.lstsq(a_mat[keep], y[keep], rcond=None)
        dev = np.abs(a_mat @ sol - y)
        keep = dev <= 3 * max(float(np.median(dev)), 1e-12)
    mu, b = (float(x) for x in sol)
    return mu, b
