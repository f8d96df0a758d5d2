"""The staged least squares of `lsan identify` (`mujoco.sysid.optimize`): the stages,
the global start, the held parameters and the estimates (`lsan_mj.validate.identify`)."""

from __future__ import annotations

import dataclasses
import io
import math
import warnings

import numpy as np

from lsan_mj.errors import UserError
from lsan_mj.scenario import Scenario
from lsan_mj.validate.identify.intervals import SEGMENTS, _intervals
from lsan_mj.validate.identify.log import PARAMETERS, LogData, direct_estimate
from lsan_mj.validate.identify.replay import _SCALE, REPLAY_TIMESTEP, _Replay, point_key

TAU_START = 0.2
"""s: stage 1's start when the scenario's actuators have no lag of their own."""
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

    if scenario.twin.surface != "full":
        # The replay fits the mechanism's actuator lag and contact friction; the kinematic
        # surface has no MuJoCo actuators to replay (its tips are stepped in numpy).
        raise UserError(f"identify replays the panel mechanism: scenario {scenario.name!r} "
                        f'has [twin] surface = "{scenario.twin.surface}"; allowed: "full"')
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
