"""Identification of the twin's physical parameters from a run log, with `mujoco.sysid`.

``lsan identify LOG.csv SCENARIO``: the log (`lsan_mj.runlog`: time, commanded and
measured actuator heights, tracked object positions) is replayed open loop through the
twin's model of ``SCENARIO`` (its logged commands, held between rows, drive
``mujoco.rollout``), and `mujoco.sysid.optimize` fits the parameters by nonlinear least
squares on the difference between the simulated and the logged signals, in two stages:

1. ``time_constant`` (s, the actuators' first-order lag ``tau``) from the measured heights;
2. ``friction`` (the objects' Coulomb coefficient mu) and ``viscous_friction`` (the
   paper's ``b_f``, 1/s) from the tracked positions, with ``tau`` fixed at stage 1's value.

Each stage has one kind of measurement, so the noise level `mujoco.sysid.calculate_intervals`
estimates from its residuals (one variance for all residuals) is that of its sensor. The
intervals are 95 % (Student t) half widths from the Jacobian at the optimum. Everything
the model does not identify (masses, sizes, the actuators' speed and force limits, the
contact settings) comes from ``SCENARIO``; its values of the three parameters are the
starting point. The positions are taken as measured at their row's time (no tracker delay
is modelled). The actuators' lag is a model structure: a scenario with ``time_constant``
at or below the servo's own lag starts stage 1 from `TAU_START`.

Needs the ``mujoco[sysid]`` extra (scipy and friends); without it ``import mujoco.sysid``
succeeds but the module is empty, which `require_sysid` turns into one line.
"""

from __future__ import annotations

import contextlib
import dataclasses
import io
from pathlib import Path

import numpy as np

from lsan_mj import runlog
from lsan_mj.errors import UserError
from lsan_mj.scenario import Scenario

__all__ = ["LogData", "Estimate", "Identification", "read_log", "require_sysid", "identify",
           "PARAMETERS", "TAU_START"]

PARAMETERS = {
    # name: (unit, lower bound, upper bound); bounds are the search box, wide on purpose.
    "time_constant": ("s", None, 20.0),  # lower bound: just above the servo's own lag
    "friction": ("", 1e-4, 3.0),
    "viscous_friction": ("1/s", 1e-4, 50.0),
}
TAU_START = 0.2
"""s: stage 1's start when the scenario's actuators have no lag of their own."""
GRID_SPAN = 3.0
"""Stage 2's pattern search starts on a grid from start / GRID_SPAN to start x GRID_SPAN."""
GRID_POINTS = 5
"""Points per parameter of that grid (log spaced)."""
GRID_ROUNDS = 10
"""At most this many grids."""
GRID_END = 1.03
"""The search stops once the grid's span falls below this factor."""
_SCALE = 1e-3
"""m: residuals are in millimetres (a normalization only: intervals use the residuals'
own variance)."""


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
    interval: float  # 95 % half width
    start: float  # the scenario's value (or TAU_START)


@dataclasses.dataclass(frozen=True)
class Identification:
    estimates: dict[str, Estimate]
    rows: int  # log rows of tracked positions used
    duration: float  # s of log replayed
    rms_height: float  # m, residual after stage 1
    rms_position: float  # m, residual after stage 2
    rollouts: int  # model rollouts run

    def to_dict(self) -> dict:
        return {
            "estimates": {k: dataclasses.asdict(e) for k, e in self.estimates.items()},
            "rows": self.rows, "duration": self.duration, "rms_height": self.rms_height,
            "rms_position": self.rms_position, "rollouts": self.rollouts,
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
    fields); `UserError` if its columns do not match the scenario's actuators and objects
    or a signal has fewer than 3 rows."""
    path = Path(path)
    try:
        header, _events, values = runlog.read(path)
    except (OSError, ValueError) as e:
        raise UserError(f"{path}: cannot read a run log ({e})") from None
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
    if not (np.diff(t) >= 0).all():
        raise UserError(f"{path}: times must not decrease from row to row")
    blocks = {"commands": values[:, 1:1 + n_act], "heights": values[:, 1 + n_act:1 + 2 * n_act],
              "positions": values[:, 1 + 2 * n_act:]}
    got = {}
    for name, block in blocks.items():
        rows = np.isfinite(block).all(1)
        if rows.sum() < 3:
            raise UserError(f"{path}: needs at least 3 rows with every {name} field (it has "
                            f"{int(rows.sum())})")
        got[name] = (t[rows], block[rows])
    return LogData(command_time=got["commands"][0], commands=got["commands"][1],
                   height_time=got["heights"][0], heights=got["heights"][1],
                   position_time=got["positions"][0],
                   positions=got["positions"][1].reshape(-1, scenario.n_objects, 2))


def identify(scenario: Scenario, log: LogData, *, max_iters: int = 25,
             n_threads: int = 2) -> Identification:
    """Fit time_constant, then friction and viscous_friction (see the module docstring)."""
    sysid = require_sysid()
    from absl import logging as absl_logging

    from lsan_mj.twin.model import build_spec, params
    from lsan_mj.twin.names import Addresses, name

    absl_logging.set_verbosity(absl_logging.ERROR)  # sysid logs tables and warnings
    tau_s = params.actuator_params(scenario).servo_lag
    tau0 = scenario.actuators.time_constant
    if tau0 <= 1.5 * tau_s:
        tau0 = TAU_START
    # The model structure needs a command filter: build it with a lag.
    sc = scenario.replace(actuators=dataclasses.replace(scenario.actuators, time_constant=tau0))
    spec = build_spec(sc)
    # A converged constraint solve makes the rollout a smooth function of the parameters
    # (MuJoCo's default tolerance stops early at a point that jitters with them).
    spec.option.tolerance = 1e-10
    spec.option.iterations = 200
    model = spec.compile()
    dt = model.opt.timestep
    lay = scenario.layout
    n_obj = scenario.n_objects
    mass = scenario.objects.mass

    # Controls at every physics step: the logged command held until the next row.
    steps = int(round(log.end / dt))
    t_ctrl = np.arange(steps + 1) * dt
    row = np.searchsorted(log.command_time, t_ctrl + 1e-9, side="right") - 1
    addresses = Addresses(model, lay, n_obj)
    act_ids = addresses.actuators
    ctrl = np.zeros((steps + 1, model.nu))
    # Before the first command: the level start.
    ctrl[:, act_ids] = np.where(row[:, None] >= 0, log.commands[np.maximum(row, 0)], 0.0)
    control = sysid.TimeSeries.from_control_names(t_ctrl, ctrl, model)

    key = model.key("home")
    initial = sysid.create_initial_state(model, key.qpos.copy(), np.zeros(model.nv),
                                         key.act.copy())
    obj_q, slide_q = addresses.object_qpos, addresses.slide_qpos
    # Columns of the mjSTATE_FULLPHYSICS rows: time, qpos, ...
    pos_cols = (1 + obj_q[:, None] + np.arange(2)).reshape(-1)
    h_cols = 1 + slide_q

    measured = {
        "heights": (log.height_time, log.heights, h_cols),
        "positions": (log.position_time, log.positions.reshape(len(log.position_time), -1),
                      pos_cols),
    }

    def residual_for(signal):
        times_m, meas, cols = measured[signal]
        mapping = [(signal, meas.shape[1], sysid.SignalType.CustomObs)]
        meas_ts = sysid.TimeSeries.from_custom_map(times_m, meas, mapping)

        def modify(_params, _pred, _meas, _model, _return_all, state=None, **_):
            times = np.concatenate([[0.0], state[:, 0]])
            sim = np.concatenate([initial[None, cols], state[:, cols]])
            pred = np.stack([np.interp(times_m, times, sim[:, c]) for c in range(len(cols))],
                            -1)
            # The same mapping object: sysid compares mappings (dicts of arrays) with !=.
            pred_ts = sysid.TimeSeries(times_m, pred, meas_ts.signal_mapping)
            return ((pred - meas) / _SCALE).reshape(-1), pred_ts, meas_ts

        seq = sysid.ModelSequences("lsan", spec, "log", initial, control, meas_ts,
                                   allow_missing_sensors=True)
        return sysid.build_residual_fn(models_sequences=[seq], modify_residual=modify,
                                       n_threads=n_threads)

    def set_friction(s, p):
        for k in range(n_obj):
            s.geom(name("obj", k)).friction = [float(p.value[0]), 0.0, 0.0]

    def set_viscous(s, p):
        for k in range(n_obj):
            s.joint(name("obj", k)).damping = [float(p.value[0]) * mass, 0.0, 0.0]

    def set_tau(s, p):
        for ia, ja in lay.actuators:
            a = s.actuator(name("act", ia, ja))
            dynprm = list(a.dynprm)
            dynprm[0] = float(p.value[0]) - tau_s  # the filter gets tau - tau_s (surface.py)
            a.dynprm = dynprm

    starts = {"time_constant": tau0, "friction": scenario.objects.friction,
              "viscous_friction": scenario.objects.viscous_friction}
    lo_tau = 1.01 * tau_s + 1e-4
    box = {k: (lo if lo is not None else lo_tau, hi) for k, (_, lo, hi) in PARAMETERS.items()}
    modifiers = {"time_constant": set_tau, "friction": set_friction,
                 "viscous_friction": set_viscous}
    current = dict(starts)
    for k in ("friction", "viscous_friction"):
        current[k] = float(np.clip(current[k], *box[k]))
    rollouts = [0]
    estimates: dict[str, Estimate] = {}
    rms: dict[str, float] = {}

    def stage(signal: str, names: list[str]):
        pd = sysid.ParameterDict()
        for k in ("time_constant", "friction", "viscous_friction"):
            lo, hi = box[k]
            pd.add(sysid.Parameter(k, current[k], lo, hi, frozen=k not in names,
                                   modifier=modifiers[k]))
            if k not in names:
                pd[k].value = np.atleast_1d(current[k])

        def build(p, s):
            for k in ("time_constant", "friction", "viscous_friction"):
                p[k].apply_modifier(s)  # frozen ones too: they hold other stages' values
            rollouts[0] += 1
            return s.compile()

        fn = residual_for(signal)

        def fn_built(x, p, **kw):
            return fn(x, p, build_model=build, **kw)

        if len(names) > 1:
            # Contact makes the cost a narrow curved valley with local minima (an object
            # that sticks at one mu slides at another; mu and b trade off): a pattern
            # search on log-spaced grids, each evaluated as one batch of rollouts (sysid
            # takes the points as columns), recentred on the best point and narrowed
            # once that point is interior, brings the start into the optimum's basin.
            span = GRID_SPAN
            for _ in range(GRID_ROUNDS):
                axes = [np.clip(current[k] * np.geomspace(1 / span, span, GRID_POINTS),
                                *box[k]) for k in names]
                grid = np.stack([g.reshape(-1) for g in np.meshgrid(*axes, indexing="ij")])
                res_grid, _, _ = fn_built(grid, pd.copy())
                cost = sum((np.asarray(r) ** 2).sum(0) for r in res_grid)
                best = int(np.argmin(cost))
                for k, v in zip(names, grid[:, best], strict=True):
                    pd[k].value = np.atleast_1d(v)
                    current[k] = float(v)
                idx = np.unravel_index(best, (GRID_POINTS,) * len(names))
                if all(0 < i < GRID_POINTS - 1 for i in idx):
                    span = span ** 0.5
                    if span < GRID_END:
                        break
        # scipy's least_squares prints every iteration (sysid passes verbose=2): hush it.
        with contextlib.redirect_stdout(io.StringIO()):
            opt, result = sysid.optimize(pd, fn_built, optimizer="scipy", verbose=False,
                                         max_iters=max_iters, diff_step=1e-2, x_scale="jac")
        res, _, _ = fn_built(opt.as_vector(), opt)
        _, intervals = sysid.calculate_intervals(res, np.asarray(result.jac))
        for k, v, ci in zip(names, opt.as_vector(), intervals, strict=True):
            current[k] = float(v)
            estimates[k] = Estimate(k, PARAMETERS[k][0], float(v), float(ci), starts[k])
        r = np.concatenate(res) * _SCALE
        rms[signal] = float(np.sqrt(np.mean(r * r)))

    stage("heights", ["time_constant"])
    stage("positions", ["friction", "viscous_friction"])
    return Identification(
        estimates={k: estimates[k] for k in ("friction", "viscous_friction", "time_constant")},
        rows=len(log.position_time), duration=log.end, rms_height=rms["heights"],
        rms_position=rms["positions"], rollouts=rollouts[0])
