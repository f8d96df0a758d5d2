"""The log's commands driving rollouts of the twin's model (`mujoco.sysid` residual
functions), each rollout cached by its parameter point."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from lsan_mj.scenario import Scenario
from lsan_mj.validate.identify.log import LogData

REPLAY_TIMESTEP = 0.005
"""s: the replay's physics timestep when the scenario's is finer (the twin's default 2 ms
costs 2.5x more, docs/identify.md; 10 ms loses contacts). Every fit checks it with one
rollout at the scenario's own step, whose effect widens the intervals."""
_SCALE = 1e-3
"""m: residuals are in millimetres (a normalization only: intervals use the residuals'
own variance)."""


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
