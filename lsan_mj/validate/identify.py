"""Identification of the twin's physical parameters from a run log, with `mujoco.sysid`.

``lsan identify LOG.csv SCENARIO``: the log (`lsan_mj.runlog`: time, commanded and
measured actuator heights, tracked object positions) is replayed open loop through the
twin's model of ``SCENARIO`` (its logged commands, held between rows, drive
``mujoco.rollout`` through `mujoco.sysid`'s residual functions), and `mujoco.sysid.optimize`
(MuJoCo's Levenberg-Marquardt: its finite differences one batch of rollouts in parallel;
a column already rolled out is taken from a cache) fits the parameters by nonlinear least
squares on the difference between the simulated and the logged signals, in stages:

1. ``time_constant`` (s, the actuators' first-order lag ``tau``) from the measured heights,
   on the model without its objects (6x cheaper; their weight on the actuators is
   taken into account at the end, stage 3: one Gauss-Newton step from the heights of
   stage 2's last rollout, no rollout of its own);
2. ``friction`` (the objects' Coulomb coefficient mu) and ``viscous_friction`` (the
   paper's ``b_f``, 1/s) from the tracked positions, with ``tau`` fixed at stage 1's value.
   A global stage comes first, one batch of rollouts: the scenario's values, those times
   each of `START_FACTORS`, and a direct estimate (`direct_estimate`: the paper's
   equation of motion with Coulomb friction, linear in mu and b_f, regressed on the
   log's own accelerations and slopes, no rollout); the least squares starts from the
   one that fits the log best. A parameter the log does not determine there (its
   interval wider than `HOLD_RATIO` times its value: boxes that mostly rest say little
   about b_f) is held at that start. The least squares stops at a step worth less than
   `STOP_CHI2`.

The replay runs at `REPLAY_TIMESTEP` (or the scenario's timestep if coarser): the cost is
the objects' contacts at every physics step (docs/identify.md, measured). The positions
are predicted as the tracker saw them: an engine's log (``step`` rows) through the
scenario's ``[tracker]`` (rate and delay, `lsan_mj.tracker.Tracker`), a bridge log
shifted by the tracker's delay.

Intervals (95 %) account for model mismatch: each is the larger of the residual-scaled
one (the noise level from the stage's own residuals, widened by Newey-West's factor for
residuals correlated in time) and a delete-one-segment
jackknife over `SEGMENTS` consecutive pieces of the log, linearized at the optimum (the
spread of the estimate when a piece of the log is left out; correlated residuals, the
signature of a model that does not fit the log, widen it), plus the Gauss-Newton step
still left where the least squares stopped. For mu and b_f the Jacobian is a central
difference over +/- the interval, and the replay's jitter is added (`_Fit.probe`: in the
default contact mode a box's contacts come and go with the parameters, so a rollout
jumps by 0.5-3 mm where b_f changes by 2 %; the second differences, moved through the
least squares), and the shift a rollout at the scenario's own timestep and solver
causes. A parameter the log does not
determine (a log without motion) has no interval: `Estimate.unidentifiable` says why.

Needs the ``mujoco[sysid]`` extra (scipy and friends); without it ``import mujoco.sysid``
succeeds but the module is empty, which `require_sysid` turns into one line.
"""

from __future__ import annotations

import dataclasses
import io
import math
import warnings
from pathlib import Path

import numpy as np

from lsan_mj import kinematics, runlog
from lsan_mj.errors import UserError
from lsan_mj.scenario import Scenario

__all__ = ["LogData", "Estimate", "Identification", "read_log", "require_sysid", "identify",
           "direct_estimate", "with_parameters", "synthetic_log", "PARAMETERS", "TAU_START",
           "REPLAY_TIMESTEP", "SEGMENTS", "MAX_LOG_SECONDS", "HOLD_RATIO",
           "START_FACTORS"]

PARAMETERS = {
    # name: (unit, lower bound, upper bound); bounds are the search box, wide on purpose.
    "time_constant": ("s", None, 20.0),  # lower bound: just above the servo's own lag
    "friction": ("", 1e-4, 3.0),
    "viscous_friction": ("1/s", 1e-4, 50.0),
}
TAU_START = 0.2
"""s: stage 1's start when the scenario's actuators have no lag of their own."""
REPLAY_TIMESTEP = 0.005
"""s: the replay's physics timestep when the scenario's is finer (the twin's default 2 ms
costs 2.5x more, docs/identify.md; 10 ms loses contacts). Every fit checks it with one
rollout at the scenario's own step, whose effect widens the intervals."""
SEGMENTS = 8
"""Consecutive pieces of the log the jackknife leaves out one at a time."""
MAX_LOG_SECONDS = 60.0
"""s: the longest log replayed: about 3 minutes of fitting (a 20 s log of 3 boxes takes
the time in docs/identify.md; the cost grows with the log)."""
MOVING_SPEED = 0.01
"""m/s: the direct estimate uses the instants an object moves faster than this (sliding;
below it the static friction force is any value up to mu N)."""
_SCALE = 1e-3
"""m: residuals are in millimetres (a normalization only: intervals use the residuals'
own variance)."""
_Z95 = 1.959963984540054  # two-sided 95 % normal quantile
FD_STEP = 1e-2
"""The least squares' finite-difference step, relative (the parameters are fitted in
units of their start): a rollout through contacts is smooth on this scale only."""
START_FACTORS = (0.5, 0.7, 1.4, 2.0)
"""Stage 2's global stage also tries mu and b_f at these multiples of the scenario's."""
HOLD_RATIO = 10.0
"""A parameter whose 95 % interval at stage 2's start is wider than this many times its
value is held there (`_Fit.determined`); the final intervals report one wider than the
value as undetermined."""
STOP_CHI2 = 2.0
"""The least squares also stops at a step that lowers chi^2 (the cost in units of the
noise variance, estimated from the residuals) by less than this: a change inside the
95 % interval (chi^2 3.84 for one parameter), whose rest the intervals add. A 20 s log of
3 boxes spent 10 rollouts on two steps of 0.9 each, and from another start 8 on a step
of 1.1 and a last one that found nothing better."""
XTOL = 1e-3
"""The least squares stops when its step is below this fraction of the parameters (far
inside their intervals; the step still left widens them)."""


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


@dataclasses.dataclass(frozen=True)
class Estimate:
    name: str
    unit: str
    value: float
    interval: float | None  # 95 % half width; None: unidentifiable
    start: float  # the scenario's value (or TAU_START)
    unidentifiable: str | None = None  # why the log does not determine it


@dataclasses.dataclass(frozen=True)
class Identification:
    estimates: dict[str, Estimate]
    rows: int  # log rows of tracked positions used
    duration: float  # s of log replayed
    rms_height: float  # m, residual after stage 1
    rms_position: float  # m, residual after stage 2
    rollouts: int  # model rollouts run
    timestep: float  # s, the replay's physics timestep
    stage2_start: dict[str, float]  # where the least squares of stage 2 started
    start_from: str  # "direct estimate", "scenario" or "scenario x F" (`START_FACTORS`)

    def to_dict(self) -> dict:
        return {
            "estimates": {k: dataclasses.asdict(e) for k, e in self.estimates.items()},
            "rows": self.rows, "duration": self.duration, "rms_height": self.rms_height,
            "rms_position": self.rms_position, "rollouts": self.rollouts,
            "timestep": self.timestep, "stage2_start": self.stage2_start,
            "start_from": self.start_from,
        }


def require_sysid():
    """`mujoco.sysid`, or `UserError` when the ``mujoco[sysid]`` extra is missing."""
    import mujoco.sysid as sysid

    if not hasattr(sysid, "optimize"):
        raise UserError('mujoco.sysid is empty: install the extra with '
                        'pip install "mujoco[sysid]" (it needs scipy and friends)')
    return sysid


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


class _Replay:
    """The log's commands driving rollouts of one model, and the residuals of one signal."""

    def __init__(self, sysid, scenario: Scenario, log: LogData, *, tau0: float,
                 timestep: float, with_objects: bool, n_threads: int, smooth: bool = True):
        import mujoco

        from lsan_mj.twin.model import build_spec
        from lsan_mj.twin.names import Addresses

        self.sysid, self.log, self.n_threads = sysid, log, n_threads
        sc = scenario.replace(
            actuators=dataclasses.replace(scenario.actuators, time_constant=tau0),
            twin=dataclasses.replace(scenario.twin, timestep=timestep))
        # The model structure needs a command filter: built with a lag.
        spec = build_spec(sc, with_objects=with_objects)
        # A converged constraint solve makes the rollout a smooth function of the
        # parameters (MuJoCo's default tolerance stops early at a point that jitters).
        # Newton's solver reaches it in fewer iterations than the twin's CG (quadratic
        # convergence): 1.85 s against 2.43 s of CPU for a 20 s replay of 3 boxes at 5 ms,
        # positions within 0.006 mm of CG's (docs/identify.md, measured).
        if smooth:
            spec.option.tolerance = 1e-10
            spec.option.iterations = 200
            spec.option.solver = mujoco.mjtSolver.mjSOL_NEWTON
        self.spec = spec
        model = spec.compile()
        dt = model.opt.timestep
        n_obj = scenario.n_objects if with_objects else 0
        # Controls at every physics step: the logged command held until the next row.
        steps = int(math.ceil(log.end / dt - 1e-9))
        self.t_ctrl = np.arange(steps + 1) * dt
        row = np.searchsorted(log.command_time, self.t_ctrl + 1e-9, side="right") - 1
        addresses = Addresses(model, scenario.layout, n_obj)
        ctrl = np.zeros((steps + 1, model.nu))
        ctrl[:, addresses.actuators] = np.where(row[:, None] >= 0,
                                                log.commands[np.maximum(row, 0)], 0.0)
        self.control = sysid.TimeSeries.from_control_names(self.t_ctrl, ctrl, model)
        key = model.key("home")
        self.initial = sysid.create_initial_state(model, key.qpos.copy(), np.zeros(model.nv),
                                                  key.act.copy())
        # Columns of the mjSTATE_FULLPHYSICS rows: time, qpos, ...
        self.h_cols = 1 + addresses.slide_qpos
        self.pos_cols = (1 + addresses.object_qpos[:, None] + np.arange(2)).reshape(-1)
        self.seen = self._seen_times(scenario) if with_objects else None
        # The heights' residual (mm) of each rollout of the positions, by `point_key`.
        self.heights: dict[bytes, np.ndarray] = {}
        self._fns: dict[str, object] = {}  # signal -> its cached residual function

    def _seen_times(self, scenario: Scenario) -> np.ndarray:
        """When the positions logged at each row were captured: an engine's log through
        its tracker (rate, delay), a bridge log late by the tracker's delay."""
        from lsan_mj.tracker import Tracker

        log, tr = self.log, scenario.tracker
        if not log.engine:
            return np.maximum(log.position_time - tr.delay, 0.0)
        if tr.rate == 0 and tr.delay == 0:
            return log.position_time
        tracker = Tracker(dataclasses.replace(tr, noise=0.0),
                          period=scenario.controller.period)
        tracker.reset(0.0, np.zeros((1, 2)))
        seen, j = np.zeros(len(log.position_time)), 0
        for t in self.t_ctrl:
            tracker.capture(t, np.full((1, 2), t))
            while j < len(seen) and log.position_time[j] <= t + 1e-9:
                seen[j] = tracker.observe(log.position_time[j])[0, 0]
                j += 1
        return seen

    def residual_fn(self, signal: str):
        """sysid's residual function of ``"heights"`` or ``"positions"`` (millimetres),
        with a cache shared by every fit of the signal on this replay: a parameter point
        (free and frozen values, `point_key`) already rolled out is not rolled out again,
        and each rollout with the objects also keeps its heights' residual (`heights`), so
        that stage 3 needs no rollout of its own."""
        if signal in self._fns:
            return self._fns[signal]
        sysid, log = self.sysid, self.log
        h_meas = log.heights
        if signal == "heights":
            times_m, meas, cols, at = log.height_time, h_meas, self.h_cols, log.height_time
        else:
            times_m, cols, at = log.position_time, self.pos_cols, self.seen
            meas = log.positions.reshape(len(times_m), -1)
        mapping = [(signal, meas.shape[1], sysid.SignalType.CustomObs)]
        meas_ts = sysid.TimeSeries.from_custom_map(times_m, meas, mapping)
        initial, heights = self.initial, self.heights

        def interp(state, cols, at):
            times = np.concatenate([[0.0], state[:, 0]])
            sim = np.concatenate([initial[None, cols], state[:, cols]])
            return np.stack([np.interp(at, times, sim[:, c]) for c in range(len(cols))], -1)

        def modify(params, _pred, _meas, _model, _return_all, state=None, **_):
            pred = interp(state, cols, at)
            if signal == "positions":
                h = interp(state, self.h_cols, log.height_time)
                fresh.append(((h - h_meas) / _SCALE).reshape(-1))
            # The same mapping object: sysid compares mappings (dicts of arrays) with !=.
            pred_ts = sysid.TimeSeries(times_m, pred, meas_ts.signal_mapping)
            return ((pred - meas) / _SCALE).reshape(-1), pred_ts, meas_ts

        seq = sysid.ModelSequences("lsan", self.spec, "log", initial, self.control, meas_ts,
                                   allow_missing_sensors=True)
        self.rows, self.width = len(times_m), meas.shape[1]
        fn = sysid.build_residual_fn(models_sequences=[seq], modify_residual=modify,
                                     n_threads=self.n_threads)
        done: dict[bytes, np.ndarray] = {}
        fresh: list[np.ndarray] = []

        def cached(x, params, **kw):
            cols_x = np.asarray(x, float).reshape(len(x), -1)
            keys = [point_key(params, cols_x[:, i]) for i in range(cols_x.shape[1])]
            first: dict[bytes, int] = {}
            for i, k in enumerate(keys):
                if k not in done:
                    first.setdefault(k, i)
            new = list(first.values())
            if new:
                fresh.clear()
                res, _, _ = fn(cols_x[:, new], params, **kw)
                got = np.asarray(res[0], float).reshape(-1, len(new))
                for j, i in enumerate(new):
                    done[keys[i]] = got[:, j]
                    if fresh:
                        heights[keys[i]] = fresh[j]
            out = np.column_stack([done[k] for k in keys])
            return [out if np.ndim(x) > 1 else out[:, 0]], None, None

        self._fns[signal] = cached
        return cached


def point_key(params, free: np.ndarray) -> bytes:
    """The cache's key of a parameter point: every parameter of ``params`` in its order,
    the free ones from ``free`` (sysid's vector of the non-frozen values), the frozen ones
    at their values."""
    free = iter(np.asarray(free, float).reshape(-1))
    return np.array([next(free) if not params[k].frozen else float(params[k].value[0])
                     for k in params.keys()]).tobytes()


def _intervals(res: np.ndarray, jac: np.ndarray, rows: int, segments: int
               ) -> tuple[np.ndarray, list[str | None]]:
    """95 % half widths (in the fit's variables) of each parameter: the larger of the
    residual-scaled interval and the delete-one-segment jackknife (module docstring);
    NaN with a reason where the residuals do not depend on the parameter."""
    n, p = jac.shape
    reasons: list[str | None] = [None] * p
    norms = np.linalg.norm(jac, axis=0)
    scale = float(np.linalg.norm(res)) / max(np.sqrt(n), 1.0) + 1e-30
    for c in range(p):
        if not np.isfinite(norms[c]) or norms[c] < 1e-9 * np.sqrt(n) * max(scale, 1e-3):
            reasons[c] = "the logged signal does not change with it (no motion it affects)"
    if any(reasons):
        return np.full(p, np.nan), reasons
    hess = jac.T @ jac
    if np.linalg.cond(hess) > 1e14:
        return np.full(p, np.nan), ["the log determines only a combination of the "
                                    "parameters (their effects cannot be told apart)"] * p
    cov = np.linalg.inv(hess) * float(res @ res) / max(n - p, 1)
    # Residuals correlated in time (a model that misses a smooth part of the motion)
    # carry fewer independent samples: Newey-West's factor 1 + 2 sum_k w_k rho_k over
    # lags up to a quarter of the log (Bartlett weights), from the columns' mean
    # autocorrelation.
    r2 = res.reshape(rows, -1) - res.reshape(rows, -1).mean(0)
    var = float((r2 * r2).sum())
    lags = max(1, rows // 4)
    factor = 1.0
    if var > 0:
        for k in range(1, lags + 1):
            rho = float((r2[k:] * r2[:-k]).sum()) / var
            factor += 2 * (1 - k / (lags + 1)) * rho
    classic = _Z95 * np.sqrt(np.diag(cov) * max(factor, 1.0))
    seg = np.repeat(np.minimum(np.arange(rows) * segments // rows, segments - 1), n // rows)
    grad = jac.T @ res
    shifts = []
    for k in range(segments):
        jk, rk = jac[seg == k], res[seg == k]
        h = hess - jk.T @ jk
        if np.linalg.cond(h) > 1e14:
            return np.full(p, np.nan), ["one piece of the log holds all the information "
                                        "about it (too short a motion to check)"] * p
        shifts.append(-np.linalg.solve(h, grad - jk.T @ rk))
    shifts = np.array(shifts)
    jack = np.sqrt((segments - 1) / segments * ((shifts - shifts.mean(0)) ** 2).sum(0))
    from scipy import stats

    jack *= stats.t.ppf(0.975, segments - 1)
    # Where the optimizer stopped short of the linearized optimum: that step too.
    rest = np.abs(np.linalg.solve(hess, grad))
    return np.maximum(classic, jack) + rest, reasons


def identify(scenario: Scenario, log: LogData, *, max_iters: int = 8,
             n_threads: int = 2, timestep: float | None = None,
             segments: int = SEGMENTS) -> Identification:
    """Fit time_constant, then friction and viscous_friction (see the module docstring).

    Args:
      scenario: the twin's settings; its values of the three parameters are starts.
      log: `read_log`'s signals.
      max_iters: Levenberg-Marquardt iterations per stage (`mujoco.sysid.optimize`).
      n_threads: rollout threads.
      timestep: the replay's physics timestep, s (default: the coarser of the
        scenario's and `REPLAY_TIMESTEP`).
      segments: pieces of the jackknife.
    """
    from absl import logging as absl_logging

    sysid = require_sysid()
    absl_logging.set_verbosity(absl_logging.ERROR)  # sysid logs tables and warnings
    with warnings.catch_warnings():
        # sysid and numpy warn on flat directions and bounds; the result says it instead.
        warnings.simplefilter("ignore", RuntimeWarning)
        return _Fit(sysid, scenario, log, max_iters=max_iters, n_threads=n_threads,
                    timestep=timestep, segments=segments).run()


_ORDER = ("time_constant", "friction", "viscous_friction")


def _modifiers(scenario: Scenario, ref: dict[str, float]) -> dict:
    """Each parameter's sysid modifier: writes its value (``p.value`` in units of ``ref``)
    into the model spec. Plain functions, not methods: sysid deep-copies its parameters
    and their modifiers with them."""
    from lsan_mj.twin.model import params
    from lsan_mj.twin.names import name

    n_obj, mass, lay = scenario.n_objects, scenario.objects.mass, scenario.layout

    def set_friction(s, p):
        for k in range(n_obj):
            s.geom(name("obj", k)).friction = [float(p.value[0]) * ref["friction"], 0.0, 0.0]

    def set_viscous(s, p):
        for k in range(n_obj):
            s.joint(name("obj", k)).damping = [
                float(p.value[0]) * ref["viscous_friction"] * mass, 0.0, 0.0]

    def set_tau(s, p):
        for ia, ja in lay.actuators:
            a = s.actuator(name("act", ia, ja))
            dynprm = list(a.dynprm)
            # The filter gets tau - tau_s, the servo's lag at the model's step (surface.py).
            dynprm[0] = (float(p.value[0]) * ref["time_constant"]
                         - params.servo_lag(s.option.timestep))
            a.dynprm = dynprm

    return {"time_constant": set_tau, "friction": set_friction,
            "viscous_friction": set_viscous}


class _Converged(Exception):
    """Raised from the least squares' iteration callback: its last step lowered the cost
    by less than `STOP_CHI2` noise variances."""


class _Fit:
    """One identification, in named steps: the stages of the module docstring (`run`), the
    residual functions of sysid (`residuals`), the global stage (`start_of_stage2`), the
    parameters held for lack of information (`determined`), one least squares (`solve`),
    the intervals from central differences and the replay's jitter (`probe`), their
    widening by the replay's own error (`replay_error`) and the lag's refinement on the
    full model (`refine_lag`). ``current`` holds each parameter's value as the stages
    move it; ``estimates`` what each stage concluded."""

    def __init__(self, sysid, scenario: Scenario, log: LogData, *, max_iters: int,
                 n_threads: int, timestep: float | None, segments: int):
        from lsan_mj.twin.model import params

        self.sysid, self.scenario, self.log = sysid, scenario, log
        self.max_iters, self.n_threads, self.segments = max_iters, n_threads, segments
        self.dt = dt = (max(scenario.twin.timestep, REPLAY_TIMESTEP) if timestep is None
                        else timestep)
        tau_s = params.servo_lag(dt)
        self.tau0 = scenario.actuators.time_constant
        if self.tau0 <= 1.5 * tau_s:
            self.tau0 = TAU_START
        self.box = {k: (lo if lo is not None else 1.01 * tau_s + 1e-4, hi)
                    for k, (_, lo, hi) in PARAMETERS.items()}
        self.starts = {"time_constant": self.tau0, "friction": scenario.objects.friction,
                       "viscous_friction": scenario.objects.viscous_friction}
        self.current = {k: float(np.clip(v, *self.box[k])) for k, v in self.starts.items()}
        # The fit's variables are the parameters in units of a reference value (x = 1 at
        # it), so that finite differences are relative (`mujoco.minimize` steps by
        # FD_STEP x max(1, |x|): on mu itself 1e-2 would be 20 % of mu = 0.05).
        self.ref = dict(self.current)
        self.modifiers = _modifiers(scenario, self.ref)
        self.rollouts = 0
        self.estimates: dict[str, Estimate] = {}
        self.rms: dict[str, float] = {}

    def _replay(self, *, with_objects: bool, timestep: float, smooth: bool = True) -> _Replay:
        return _Replay(self.sysid, self.scenario, self.log, tau0=self.tau0, timestep=timestep,
                       with_objects=with_objects, n_threads=self.n_threads, smooth=smooth)

    def residuals(self, replay: _Replay, signal: str, names: list[str]):
        """sysid's parameters (the ``names`` free, the others frozen at their current
        values) and the residual function of ``signal`` on ``replay``."""
        sysid, current, ref = self.sysid, self.current, self.ref
        pd = sysid.ParameterDict()
        with_objects = replay.seen is not None
        for k in _ORDER:
            if k != "time_constant" and not with_objects:
                continue
            lo, hi = self.box[k]
            pd.add(sysid.Parameter(k, current[k] / ref[k], lo / ref[k], hi / ref[k],
                                   frozen=k not in names, modifier=self.modifiers[k]))
            if k not in names:
                pd[k].value = np.atleast_1d(current[k] / ref[k])

        def build(p, s):
            for k in p.keys():
                p[k].apply_modifier(s)  # frozen ones too: they hold other stages' values
            self.rollouts += 1
            return s.compile()

        fn = replay.residual_fn(signal)

        def fn_built(x, p, **kw):
            return fn(x, p, build_model=build, **kw)

        return pd, fn_built

    def estimate(self, k: str, half: float, why: str | None) -> None:
        """Record parameter ``k`` at its current value with half width ``half``; no
        interval (and the reason) where it is not finite or wider than the value."""
        v = self.current[k]
        if why is None and not math.isfinite(half):
            why = "no finite interval"
        elif why is None and half >= abs(v):
            why = (f"the log does not determine it: its 95 % interval (+/- {half:.3g}) is "
                   "wider than the estimate")
        self.estimates[k] = Estimate(k, PARAMETERS[k][0], v, None if why else half,
                                     self.starts[k], why)

    def cost_of(self, fn_built, pd, points: list[dict[str, float]], names: list[str]):
        """The cost of each of ``points``, one batch of rollouts."""
        x = np.array([[pt[k] / self.ref[k] for pt in points] for k in names])
        res, _, _ = fn_built(x, pd.copy())  # one batch: (residuals, points)
        return list((np.asarray(res[0], float) ** 2).sum(0))

    def solve(self, replay: _Replay, signal: str, names: list[str], fn_built, pd):
        """`mujoco.sysid.optimize` with MuJoCo's Levenberg-Marquardt (its finite
        differences one batch of rollouts in parallel); its trace goes to a buffer.
        Columns scaled to unit norm and the damping from 1e-3 up by 10x per rejected
        step: with sysid's defaults (1e-6, 10^0.1) a 20 s log of 3 boxes took over 100
        rejected rollouts to damp the step along the flat b_f direction. It gives up at
        a damping of 100 (a step of about 1 % of Gauss-Newton's; sysid's 1e8 cost that
        log 11 rejected rollouts where the rugged cost has no better point near), and
        at a step worth less than `STOP_CHI2`."""
        name = self.scenario.name
        n = replay.rows * replay.width

        def stop(trace):
            last = trace[-1]
            if last.step is None:  # the entry after the last iteration: no step of its own
                return
            noise = 2 * float(last.objective) / max(n - len(names), 1)  # sigma^2, mm^2
            if float(last.reduction) < STOP_CHI2 / 2 * noise:
                raise _Converged(last)

        try:
            opt, result = self.sysid.optimize(
                pd, fn_built, optimizer="mujoco", verbose=False, max_iters=self.max_iters,
                eps=FD_STEP, xtol=XTOL, x_scale="jac", mu_min=1e-3, mu_max=1e2,
                mu_factor=10.0, output=io.StringIO(), iter_callback=stop)
            x = np.asarray(result.x, float).reshape(-1)
            jac = np.asarray(result.jac, float)
        except _Converged as done:
            # The accepted step's end; the Jacobian of its start (a step inside Delta
            # chi^2 < STOP_CHI2, whose rest the intervals add).
            lo, hi = pd.get_bounds()
            last = done.args[0]
            x = np.clip((last.candidate + last.step).reshape(-1), lo, hi)
            jac = np.asarray(last.jacobian, float)
            opt = pd.copy()
            opt.update_from_vector(x)
        except ValueError as e:
            raise UserError(f"cannot fit the log's {signal} with {name}: {e}") from None
        res = np.asarray(fn_built(x, opt)[0][0], float)  # cached: no rollout
        if not (np.isfinite(x).all() and np.isfinite(res).all() and np.isfinite(jac).all()):
            raise UserError(f"cannot fit the log's {signal} with {name}: the replay "
                            "is not finite at the estimate")
        half, reasons = _intervals(res, jac, replay.rows, self.segments)
        for k, v, ci, why in zip(names, x, half, reasons, strict=True):
            self.current[k] = float(v) * self.ref[k]
            self.estimate(k, float(ci) * self.ref[k], why)
        r = res * _SCALE
        self.rms[signal] = float(np.sqrt(np.mean(r * r)))
        return opt, res, jac

    def replay_error(self, fine: _Replay, opt, res, jac, names: list[str]):
        """Widen the intervals by the shift of the estimates that the replay's own
        approximations cause (its timestep and solver against the scenario's): the
        residual of a rollout at the scenario's settings, linearized."""
        pd, fn = self.residuals(fine, "positions", names)
        for k in names:
            pd[k].value = np.atleast_1d(opt[k].value)
        got, _, _ = fn(opt.as_vector(), pd)
        diff = np.asarray(got[0], float).reshape(-1) - res
        hess = jac.T @ jac
        if np.linalg.cond(hess) > 1e14:
            return
        shift = np.abs(np.linalg.solve(hess, jac.T @ diff))
        for k, d in zip(names, shift, strict=True):
            e = self.estimates[k]
            if not math.isfinite(d):
                self.estimate(k, math.nan, "the replay at the scenario's own timestep is not "
                              "finite")
            elif e.interval is not None:
                self.estimate(k, e.interval + float(d) * self.ref[k], None)

    def refine_lag(self, replay: _Replay, r0: np.ndarray, jac: np.ndarray):
        """One Gauss-Newton step of tau from the heights' residual ``r0`` of stage 2's
        last rollout (the full model at the estimate) and stage 1's Jacobian (the bare
        surface's: the objects change d heights / d tau by far less than the 0.1 % they
        change the heights): no rollout."""
        k, ref, box = "time_constant", self.ref, self.box
        x0 = self.current[k] / ref[k]
        step = -float(jac[:, 0] @ r0) / max(float(jac[:, 0] @ jac[:, 0]), 1e-300)
        if not (np.isfinite(r0).all() and math.isfinite(step)):
            raise UserError(f"cannot fit the log's heights with {self.scenario.name}: the "
                            "replay with its objects is not finite")
        x = float(np.clip(x0 + step, box[k][0] / ref[k], box[k][1] / ref[k]))
        r = r0 + jac[:, 0] * (x - x0)  # linearized over the step
        half, reasons = _intervals(r, jac, replay.rows, self.segments)
        self.current[k] = x * ref[k]
        self.estimate(k, float(half[0]) * ref[k], reasons[0])
        self.rms["heights"] = float(np.sqrt(np.mean((r * _SCALE) ** 2)))

    def start_of_stage2(self, fn, pd, names: list[str]) -> tuple[str, dict[str, float]]:
        """The global stage, one batch of rollouts: the scenario's values, each of
        `START_FACTORS` times them and the direct estimate; the one that
        fits the log best becomes the least squares' start. The cost is rugged in mu
        where objects break away or not (a 20 s log of 3 boxes started at 1.4x mu stayed
        there, 41 % high, without it)."""
        current, box = self.current, self.box
        candidates = {"scenario": {k: current[k] for k in names}}
        for f in START_FACTORS:
            candidates[f"scenario x {f:g}"] = {
                k: float(np.clip(f * current[k], *box[k])) for k in names}
        direct = direct_estimate(self.scenario, self.log)
        if direct is not None and min(direct) > 0:  # a negative coefficient: no start
            candidates["direct estimate"] = {
                k: float(np.clip(v, *box[k])) for k, v in zip(names, direct, strict=True)}
        costs = self.cost_of(fn, pd, list(candidates.values()), names)
        costs = [c if math.isfinite(c) else math.inf for c in costs]  # a diverged start
        start_from = list(candidates)[int(np.argmin(costs))]
        for k in names:
            current[k] = candidates[start_from][k]
            pd[k].value = np.atleast_1d(current[k] / self.ref[k])
        return start_from, dict(candidates[start_from])

    def determined(self, replay: _Replay, names: list[str]) -> list[str]:
        """The parameters of ``names`` the log determines, from the Jacobian at stage 2's
        start (the least squares' own first finite differences, so cached for it). One
        whose 95 % interval there is wider than `HOLD_RATIO` times its value (a log whose
        objects mostly rest says little about b_f) is held at its start and reported
        without an interval: fitting it only wanders along a flat valley (a 20 s log of
        3 boxes spent 30 of its 52 rollouts so)."""
        from mujoco import minimize

        pd, fn = self.residuals(replay, "positions", names)
        x = pd.as_vector().reshape(-1, 1)
        lo, hi = (b.reshape(-1, 1) for b in pd.get_bounds())

        def residual(z):
            return np.concatenate(fn(z, pd)[0])

        r0 = residual(x)
        jac, _ = minimize.jacobian_fd(residual, x, r0, np.float64(FD_STEP), 0, [lo, hi])
        half, reasons = _intervals(r0[:, 0], jac, replay.rows, self.segments)
        free = []
        for k, v, ci, why in zip(names, x[:, 0], half, reasons, strict=True):
            if why is None and not ci > HOLD_RATIO * abs(v):
                free.append(k)
                continue
            if why is None:
                why = (f"the log does not determine it: its 95 % interval at the start "
                       f"(+/- {ci * self.ref[k]:.3g}) is {ci / abs(v):.0f} times the value; "
                       "held at the start")
            self.estimate(k, math.nan, why)
        if not free:
            self.rms["positions"] = float(np.sqrt(np.mean((r0 * _SCALE) ** 2)))
        return free

    def probe(self, replay: _Replay, names: list[str], opt, res, jac, fn) -> np.ndarray:
        """Central differences at the estimate over +/- its interval (at least
        2 `FD_STEP`), one batch of rollouts, and the intervals again from them, widened by
        the replay's jitter: the second differences (the part of the rollouts' change no
        straight line through the estimate explains: an object's contacts come and go
        with the parameters in the default contact mode, docs/identify.md), each moved
        through the least squares' solution, root-sum-square. Returns the central
        Jacobian."""
        x = opt.as_vector().astype(float)
        lo, hi = opt.get_bounds()
        p = len(names)
        half = np.array([self.estimates[k].interval or math.nan for k in names])
        half = half / np.array([self.ref[k] for k in names])
        h = np.where(np.isfinite(half), half, 0.25 * np.abs(x))
        h = np.clip(h, 2 * FD_STEP * np.maximum(1.0, np.abs(x)), 0.5 * np.abs(x))
        h = np.minimum(h, np.minimum(x - lo, hi - x))  # inside the search box
        pts = np.column_stack([x + s * h[i] * np.eye(p)[i] for i in range(p) for s in (1, -1)])
        got = np.asarray(fn(pts, opt)[0][0], float)
        plus, minus = got[:, 0::2], got[:, 1::2]
        jac_c = (plus - minus) / (2 * h)
        second = (plus + minus) / 2 - res[:, None]
        if not (np.isfinite(jac_c).all() and np.isfinite(second).all()):
            return jac
        half, reasons = _intervals(res, jac_c, replay.rows, self.segments)
        hess = jac_c.T @ jac_c
        if np.linalg.cond(hess) <= 1e14:
            shifts = np.linalg.solve(hess, jac_c.T @ second)  # (p, p): one column a sample
            half = half + np.sqrt((shifts ** 2).sum(1))
        for k, ci, why in zip(names, half, reasons, strict=True):
            self.estimate(k, float(ci) * self.ref[k], why)
        return jac_c

    def run(self) -> Identification:
        # Stage 1: the lag from the heights, on the surface alone.
        bare = self._replay(with_objects=False, timestep=self.dt)
        pd, fn = self.residuals(bare, "heights", ["time_constant"])
        _, _, jac_lag = self.solve(bare, "heights", ["time_constant"], fn, pd)
        # Stage 2: mu and b_f from the positions, from the global stage's start (its first
        # residual is that batch's).
        full = self._replay(with_objects=True, timestep=self.dt)
        names = ["friction", "viscous_friction"]
        pd, fn = self.residuals(full, "positions", names)
        start_from, stage2_start = self.start_of_stage2(fn, pd, names)
        free = self.determined(full, names)
        if free:
            pd, fn = self.residuals(full, "positions", free)
            opt, res, jac = self.solve(full, "positions", free, fn, pd)
            jac = self.probe(full, free, opt, res, jac, fn)
            fine = self._replay(with_objects=True, timestep=self.scenario.twin.timestep,
                                smooth=False)
            self.replay_error(fine, opt, res, jac, free)
            pd = opt
        # Stage 3: the lag on the full model (the objects load the actuators: the bare
        # surface's estimate is off by about 0.1 %), from stage 2's last rollout.
        self.refine_lag(full, full.heights[point_key(pd, pd.as_vector())], jac_lag)
        return Identification(
            estimates={k: self.estimates[k] for k in ("friction", "viscous_friction",
                                                      "time_constant")},
            rows=len(self.log.position_time), duration=self.log.end,
            rms_height=self.rms["heights"], rms_position=self.rms["positions"],
            rollouts=self.rollouts, timestep=self.dt, stage2_start=stage2_start,
            start_from=start_from)
