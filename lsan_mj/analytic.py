"""The paper's point-mass engine, integrated exactly.

Each object obeys eq. ``eom`` on the cell under it: a constant forcing ``a`` (gravity
projected on the cell's plane) plus viscous friction ``-b v``. Under a held command,
inside one cell, that linear ODE has the closed form (``E1 = (1 - e^{-bt}) / b``,
``E2 = (t - E1) / b``)::

    x(t) = x0 + v0 E1(t) + a E2(t),      v(t) = v0 e^{-bt} + a E1(t)

so the engine advances each object in one jump per control period and locates cell
crossings and wall hits as events (first root of ``x(t) = boundary``; ``x`` has at most one
extremum, so each monotone piece is bracketed and solved by safeguarded Newton to
machine precision). Elastic barriers stand at the outer margins and at the edges of
holes; a hit reflects the 3-D velocity about the wall's normal within the cell's plane,
which conserves kinetic energy. Objects that meet a wall slower than `REST_SPEED` while
gravity presses them into it rest against it instead of bouncing forever.

With an actuator lag or rate limit the surface moves within a control period; the period
is then cut into ``max_step`` pieces over which the cell slopes are held at their
mid-piece value (second-order accurate; `max_step` must be chosen small, see README).

Everything is vectorized over a batch of ``B`` scenarios that share a layout and a law.
"""

from __future__ import annotations

import dataclasses
import math
import time as _time
from collections.abc import Callable

import numpy as np

from lsan_mj import laws
from lsan_mj.controllers import Controller
from lsan_mj.coulomb import CoulombStepper
from lsan_mj.errors import Interrupted
from lsan_mj.exits import Exit
from lsan_mj.layout import Layout
from lsan_mj.metrics import ArrivalTracker
from lsan_mj.scenario import START_STATES, TrackerConfig
from lsan_mj.stepper import REST_SPEED, Stepper
from lsan_mj.summary import add_stalls_and_feed, common
from lsan_mj.tracker import TIME_EPS, Tracker
from lsan_mj.trajectory import RunResult, Trajectory

__all__ = ["RunResult", "BatchRollout", "Stepper", "make_stepper", "control_steps", "simulate",
           "run", "REST_SPEED"]



@dataclasses.dataclass
class BatchRollout:
    """A batch of runs. Arrays have a leading batch axis ``B``; sampled ones then ``T``."""

    time: np.ndarray  # (T,) s
    positions: np.ndarray | None  # (B, T, N, 2) m; None when not recorded
    velocities: np.ndarray | None  # (B, T, N, 2) m/s
    observed: np.ndarray | None  # (B, T, N, 2) m, what the law saw (the tracker's frames)
    commands: np.ndarray | None  # (B, T, n+1, m+1) m
    heights: np.ndarray | None  # (B, T, n+1, m+1) m
    final_positions: np.ndarray  # (B, N, 2) m
    final_velocities: np.ndarray  # (B, N, 2) m/s
    arrivals: ArrivalTracker
    exit_times: np.ndarray  # (B, N) s, when each object left through the exit; NaN: never
    events: int  # cell crossings and wall hits located, all runs
    event_overflows: int
    steps: int  # control periods simulated

    def converged_at(self) -> np.ndarray:
        """``(B,)`` converged_at of every run, s; NaN where some object ends outside."""
        return self.arrivals.converged_at()

    def trajectory(self, b: int = 0, meta: dict | None = None) -> Trajectory:
        """Run ``b`` as a `Trajectory` (needs ``record=True``)."""
        if self.positions is None:
            raise ValueError("this rollout was simulated with record=False")
        return Trajectory(
            time=self.time, positions=self.positions[b], velocities=self.velocities[b],
            observed=self.observed[b], commands=self.commands[b], heights=self.heights[b],
            meta=meta or {},
        )


PROGRESS_EVERY = 200
"""Control periods between two calls of `simulate`'s ``progress``."""


def control_steps(duration: float, period: float) -> tuple[int, float]:
    """``(steps, end)``: control periods a run of ``duration`` takes and the time it ends.

    Every period is whole but the last, which ends at ``duration`` (shorter) unless
    ``duration`` is a whole number of periods to a relative 1e-9 (then ``end`` is
    ``steps * period`` exactly). Both engines cut their runs this way.
    """
    ratio = duration / period
    steps = max(1, math.ceil(ratio * (1 - 1e-9)))
    full = abs(steps * period - duration) <= 1e-9 * duration
    return steps, steps * period if full else duration


def simulate(
    layout: Layout,
    law: Controller,
    positions: np.ndarray,
    *,
    reference: tuple[int, int],
    duration: float,
    period: float,
    gravity: float = 9.81,
    viscous_friction: float | np.ndarray = 0.1,
    time_constant: float = 0.0,
    speed_limit: float = 0.0,
    max_step: float | None = None,
    start: str = "level",
    tracker: TrackerConfig | None = None,
    friction: float | np.ndarray | None = None,
    static_friction: float | np.ndarray | None = None,
    footprint: float = 0.0,
    exit: Exit | None = None,
    spawn_times: np.ndarray | None = None,
    record: bool = True,
    progress: Callable[[float], None] | None = None,
    kernel: str = "auto",
) -> BatchRollout:
    """Simulate a batch of surfaces under one control law.

    Args:
      layout: the surface, shared by the batch.
      law: positions ``(B, N, 2)`` to a `lsan_mj.controllers.Command`, called once per
        period.
      positions: ``(B, N, 2)`` initial positions, metres; objects start at rest.
      reference: ``(ir, jr)``, 0-based reference cell (for the arrival bookkeeping).
      duration: simulated time, s; the last control period ends at ``duration``
        (`control_steps`).
      period: control period, s, zero-order hold.
      gravity: ``g``, m/s^2.
      viscous_friction: ``b``, 1/s, scalar or ``(B,)``.
      time_constant: first-order actuator lag, s; 0 = ideal actuators (the paper).
      speed_limit: actuator tip speed limit, m/s; 0 = none.
      max_step: longest integration piece, s; default the period (exact without lag).
      start: lagging actuators' state at t = 0: ``"level"`` (every tip at 0, the twin's
        start) or ``"settled"`` (at the first command); ideal actuators are always at it.
      tracker: what the law sees (`lsan_mj.tracker.Tracker`); None or the default config:
        the true positions at every control instant. Frames are captured at the exact
        sample instants (the integration is cut there, which changes no trajectory).
      friction: None: the paper's viscous model; else the Coulomb coefficient mu,
        scalar or ``(B,)``, of the Coulomb engine (`lsan_mj.coulomb`; its pieces are then
        at most 5 ms unless ``max_step`` says otherwise).
      static_friction: Coulomb engine: mu_s >= mu, scalar or ``(B,)``; default mu.
      footprint: Coulomb engine: half length of the objects' flat face, m; within it of a
        valley fold an object rests on both planes (`lsan_mj.coulomb`); 0: point masses.
      exit: the reference cell's exit (`lsan_mj.exits.Exit`), or None. An object whose
        path meets the exit side inside the opening leaves at that instant (an event,
        like a wall hit): its exit time is kept, and from then on its position is NaN
        (out of play: the laws ignore it) and its velocity 0.
      spawn_times: ``(N,)`` s, shared by the batch: object ``k`` is out of play (NaN
        position, ignored by the laws) until ``spawn_times[k]``, then put at rest at its
        ``positions`` entry at exactly that time (a continuous feed, `lsan_mj.feed`; the
        integration is cut there, which changes no other trajectory). None: every
        object from t = 0.
      record: keep the sampled time series.
      progress: called with the simulated time now and then.
      kernel: ``"auto"`` (the compiled kernel, `lsan_mj.kernel`, when numba imports, else
        numpy), ``"numba"`` or ``"numpy"`` (the oracle); they agree to 1e-12 m.
    """
    x0 = np.array(positions, float)
    if x0.ndim != 3 or x0.shape[-1] != 2:
        raise ValueError(f"positions must be (B, N, 2), got {x0.shape}")
    if not layout.contains(x0).all():
        raise ValueError("every initial position must lie on a cell of the surface")
    if start not in START_STATES:
        raise ValueError(f"start must be one of {START_STATES}, got {start!r}")
    bsz, nobj, _ = x0.shape
    spawn_at = np.zeros(nobj) if spawn_times is None else np.asarray(spawn_times, float)
    if spawn_at.shape != (nobj,):
        raise ValueError(f"spawn_times must be ({nobj},), got {spawn_at.shape}")
    pieces = max(1, math.ceil(period / max_step - 1e-9)) if max_step else 1
    lagging = time_constant > 0 or speed_limit > 0
    if (lagging or friction is not None) and max_step is None:
        pieces = max(pieces, math.ceil(period / min(0.005, period)))
    b = np.broadcast_to(np.asarray(viscous_friction, float), (bsz,))
    stepper = make_stepper(layout, gravity, b, x0, reference, period, friction=friction,
                           static_friction=static_friction, footprint=footprint,
                           kernel=kernel)
    stepper.exit = exit
    rollout = _Rollout(layout, law, stepper, x0, spawn_at, reference=reference,
                       duration=duration, period=period, pieces=pieces,
                       actuator=(time_constant, speed_limit) if lagging else None,
                       start=start, tracker=tracker, record=record)
    return rollout.run(progress)


class _Rollout:
    """One `simulate` call in named steps: `__init__` (the feed's queue, the arrivals, the
    tracker, the records, the first heights), `spawn` and the `advance*` cuts (the feed's
    spawn instants, the tracker's sample instants), `control` (the law at one control
    instant), `period_from` (the pieces of one control period; on the compiled kernel
    `held_periods`, the periods up to the instant the law must look again, `quiet_until`,
    and `held_period`, the last one), `arrive` (an entry into the reference cell booked),
    `run` (the loop) and `rollout` (what was recorded up to a control instant)."""

    def __init__(self, layout: Layout, law: Controller, stepper: Stepper, x0: np.ndarray,
                 spawn_at: np.ndarray, *, reference, duration: float, period: float,
                 pieces: int, actuator: tuple[float, float] | None, start: str,
                 tracker: TrackerConfig | None, record: bool):
        bsz, nobj, _ = x0.shape
        self.law, self.stepper, self.bsz, self.nobj = law, stepper, bsz, nobj
        self.steps, self.t_final = control_steps(duration, period)
        self.period, self.pieces, self.dt = period, pieces, period / pieces
        self.actuator, self.record = actuator, record
        # Continuous feed: objects not yet in play, in spawn order (`spawn`).
        order = np.argsort(spawn_at, kind="stable")
        self.order = order[spawn_at[order] > 0]
        self.spawn_at, self.spawn_xy = spawn_at, x0.copy()
        if len(self.order):
            stepper.hold_out(_every_run(self.order, bsz, nobj))
        self.queue = 0  # next entry of `order` to spawn
        self.x, self.v = stepper.x.reshape(bsz, nobj, 2), stepper.v.reshape(bsz, nobj, 2)  # views
        self.arrivals = ArrivalTracker(layout, reference, (bsz, nobj))
        self.arrivals.observe(0.0, self.x)
        self.camera = Tracker(tracker or TrackerConfig(), period=period)
        self.seeing = self.camera.active
        self.camera.reset(0.0, self.x)

        grid = (layout.n + 1, layout.m + 1)
        shape_t = (bsz, self.steps + 1)
        self.rec_p = np.empty(shape_t + (nobj, 2)) if record else None
        self.rec_v = np.empty(shape_t + (nobj, 2)) if record else None
        self.rec_o = np.empty(shape_t + (nobj, 2)) if record and self.seeing else self.rec_p
        self.rec_c = np.empty(shape_t + grid) if record else None
        self.rec_h = np.empty(shape_t + grid) if record else None

        self.heights = None
        if actuator is not None:
            self.heights = (np.zeros((bsz,) + grid) if start == "level" else np.array(
                np.broadcast_to(law(self.camera.observe(0.0)).heights, (bsz,) + grid)))
        # Laws that see only which cells are occupied (`cell_based`) are re-evaluated only
        # after some object changed cell: same command, a fraction of the cost. A tracker's
        # view changes on its own clock, so then the law runs every period.
        self.cell_based = getattr(law, "cell_based", False) and not self.seeing
        self.command = np.zeros((bsz,) + grid)
        self.unchanged = np.zeros(bsz, bool)
        self.done = -1  # the last control instant recorded

    def spawn(self, t: float) -> None:
        """Put in play every object whose spawn time is at or before ``t``."""
        order, q = self.order, self.queue
        stop = q
        while stop < len(order) and self.spawn_at[order[stop]] <= t + TIME_EPS:
            stop += 1
        if stop == q:
            return
        objs = order[q:stop]
        self.queue = stop
        bsz, nobj, arrivals = self.bsz, self.nobj, self.arrivals
        self.stepper.spawn(_every_run(objs, bsz, nobj), self.spawn_xy[:, objs].reshape(-1, 2),
                           t)
        inside = arrivals.inside.copy()
        now = arrivals.is_inside(self.spawn_xy[:, objs])
        inside[:, objs] = now
        entered = np.zeros_like(inside)
        entered[:, objs] = now
        arrivals.update(t, inside, entered=entered)

    def next_spawn(self) -> float:
        return self.spawn_at[self.order[self.queue]] if self.queue < len(self.order) \
            else math.inf

    def advance(self, ta: float, tb: float, t_end: float) -> None:
        # Cut at the feed's spawn instants: the objects enter at exactly their time.
        while self.next_spawn() < tb - TIME_EPS:
            ts = max(self.next_spawn(), ta)
            self.advance_cut(ta, ts, t_end)
            self.spawn(ts)
            ta = ts
        self.advance_cut(ta, tb, t_end)

    def advance_cut(self, ta: float, tb: float, t_end: float) -> None:
        # Cut at the tracker's sample instants (closed forms: the cut changes nothing).
        camera = self.camera
        while self.seeing and camera.next_capture < tb - TIME_EPS:
            tc = max(camera.next_capture, ta)
            self.advance_to(ta, tc, t_end)
            camera.capture(tc, self.x)
            ta = tc
        self.advance_to(ta, tb, t_end)

    def advance_to(self, ta: float, tb: float, t_end: float) -> None:
        if tb <= ta:
            return
        entered, inside = self.stepper.advance(ta, tb, t_end)
        if entered is not None:
            self.arrive(entered, inside)

    def control(self, k: int, t0: float) -> np.ndarray:
        """The law at control instant ``k`` (time ``t0``) and its samples: the ``(B,)`` runs
        whose command changed."""
        stepper, command, bsz = self.stepper, self.command, self.bsz
        if k < self.steps:
            self.spawn(t0)  # at a control instant: before the law looks
        if self.seeing:
            self.camera.capture(t0, self.x)
            seen = self.camera.observe(t0)
        else:
            seen = self.x
        rows = stepper.crossed.nonzero()[0] if self.cell_based else None
        if rows is None or rows.size == bsz:
            new = self.law(seen).heights
            changed = _any(new != command, axis=(1, 2)) if k else np.ones(bsz, bool)
            command[:] = new
        elif rows.size:
            new = self.law(seen[rows]).heights
            changed = np.zeros(bsz, bool)
            changed[rows] = _any(new != command[rows], axis=(1, 2))
            command[rows] = new
        else:
            changed = self.unchanged
        stepper.crossed[:] = False
        if self.actuator is None:
            self.heights = command
        if self.record:
            self.rec_p[:, k], self.rec_v[:, k] = self.x, self.v
            self.rec_c[:, k], self.rec_h[:, k] = command, self.heights
            if self.seeing:
                self.rec_o[:, k] = seen
            self.done = k
        return changed

    def period_from(self, k: int, t0: float, changed: np.ndarray) -> int:
        """Integrate control period ``k`` from ``t0`` in its pieces (and, on the compiled
        kernel, the periods after it while the law need not look: `held_periods`); returns
        the next control instant."""
        period, dt, steps = self.period, self.dt, self.steps
        # Control instants are k * period exactly, however the period is cut; the last
        # period ends at t_final (shorter when the duration is not whole periods).
        t_stop = (k + 1) * period if k < steps - 1 else self.t_final
        if self.actuator is None and self.stepper.compiled and self.uncut(t_stop):
            if k < steps - 1:
                return self.held_periods(k, changed)
            self.held_period(k, t0, t_stop, changed)
            return k + 1
        for p in range(self.pieces):
            ts = t0 + p * dt
            if ts >= t_stop - TIME_EPS:
                break
            nominal = (k + 1) * period if p == self.pieces - 1 else t0 + (p + 1) * dt
            t1 = min(nominal, t_stop)
            h = dt if t1 == nominal else t1 - ts  # a piece cut short by the end of the run
            if self.actuator is not None:
                tau, vmax = self.actuator
                mid = _actuate(self.heights, self.command, h / 2, tau, vmax)
                self.stepper.set_surface(mid)  # every run, every piece: the surface moves
                self.heights = _actuate(self.heights, self.command, h, tau, vmax)
            elif p == 0 and _any(changed):
                self.stepper.set_surface(self.heights, np.flatnonzero(changed))
            self.advance(ts, t1, (k + 1) * period)
        return k + 1

    def uncut(self, t_stop: float) -> bool:
        """No spawn instant and no tracker frame before ``t_stop``: `advance` cuts none of
        the pieces that end by then."""
        eps = t_stop - TIME_EPS
        return self.next_spawn() >= eps and not (self.seeing
                                                 and self.camera.next_capture < eps)

    def quiet_until(self, k: int) -> int:
        """The control instant up to which the periods from ``k`` may run in one kernel
        call (`held_periods`): a law that sees only occupied cells (`cell_based`) needs
        no look while no object changes cell, so every instant up to the last whole period
        (the last one ends at ``t_final``) before the next spawn, at most
        `PROGRESS_EVERY` of them; any other law looks at every instant (``k + 1``)."""
        if not self.cell_based:
            return k + 1
        # At most to the next multiple of PROGRESS_EVERY: `run` reports progress there,
        # and a Ctrl-C waits for the kernel call.
        k1 = min(self.steps - 1, (k // PROGRESS_EVERY + 1) * PROGRESS_EVERY)
        spawn, period = self.next_spawn(), self.period
        if spawn < math.inf:  # every period before it uncut, no spawn at its instants
            k1 = min(k1, int((spawn + TIME_EPS) // period))
            while k1 > k + 1 and k1 * period - TIME_EPS > spawn:
                k1 -= 1
        return max(k1, k + 1)

    def held_periods(self, k: int, changed: np.ndarray) -> int:
        """`period_from` of whole periods ``k..`` under a held surface with nothing to cut
        at, in the compiled kernel (`lsan_mj.stepper.Stepper.advance_periods`: the same
        pieces, each the same `advance`) up to the instant the law must look again
        (`quiet_until`, or after a period in which an object changed cell), the entries
        into the reference cell booked there as `arrive` books them. The instants passed
        are recorded as `control` records them (the command held). Returns the instant
        reached."""
        rows = changed.nonzero()[0]
        if rows.size:
            self.stepper.set_surface(self.heights, rows)
        rec = (self.rec_p, self.rec_v) if self.record else (None, None)
        at = self.stepper.advance_periods(k, self.quiet_until(k), self.period, self.dt,
                                          self.pieces, TIME_EPS, self.arrivals, *rec)
        if self.record and at > k + 1:  # the instants the kernel passed (it kept x, v)
            self.rec_c[:, k + 1:at] = self.command[:, None]
            self.rec_h[:, k + 1:at] = self.heights[:, None]
            self.done = at - 1
        return at

    def held_period(self, k: int, t0: float, t_stop: float, changed: np.ndarray) -> None:
        """`period_from` of the last period (to ``t_stop``) under a held surface with
        nothing to cut at, its pieces in the compiled kernel
        (`lsan_mj.stepper.Stepper.advance_pieces`: the same pieces, each the same
        `advance`), back here only to book an entry into the reference cell."""
        if t0 >= t_stop - TIME_EPS:
            return
        if _any(changed):
            self.stepper.set_surface(self.heights, np.flatnonzero(changed))
        p, t_end = 0, (k + 1) * self.period
        while p < self.pieces:
            p, entered, inside = self.stepper.advance_pieces(
                t0, self.dt, p, self.pieces, t_stop, t_end, TIME_EPS)
            if entered is not None:
                self.arrive(entered, inside)

    def arrive(self, entered: np.ndarray, inside: np.ndarray) -> None:
        """Book the entries into the reference cell of one `Stepper.advance`."""
        bsz, nobj = self.bsz, self.nobj
        self.arrivals.update(self.stepper.t_entry.reshape(bsz, nobj),
                             inside.reshape(bsz, nobj), entered=entered.reshape(bsz, nobj))

    def run(self, progress: Callable[[float], None] | None) -> BatchRollout:
        """The control loop; Ctrl-C midway raises `Interrupted` with what was recorded."""
        steps, period = self.steps, self.period
        try:
            k = 0
            while True:
                t0 = k * period if k < steps else self.t_final
                changed = self.control(k, t0)
                if k == steps:
                    break
                at = self.period_from(k, t0, changed)
                last = (at - 1) // PROGRESS_EVERY * PROGRESS_EVERY  # the last such period
                if progress is not None and last >= k:
                    progress(last * period + period)
                k = at
        except KeyboardInterrupt:
            if not self.record or self.done < 0:
                raise
            # Keep what was recorded: control instants 0..done (Ctrl-C or SIGTERM midway).
            partial = self.rollout(self.done)
            t = float(partial.time[-1])
            raise Interrupted(f"interrupted at t = {partial.time[-1]:.2f} s", time=t,
                              partial=partial) from None
        if progress is not None:
            progress(self.t_final)
        return self.rollout(steps)

    def rollout(self, done: int) -> BatchRollout:
        """The `BatchRollout` of control instants ``0..done``."""
        time = np.arange(done + 1) * self.period
        if done == self.steps:
            time[-1] = self.t_final
        stepper, bsz, nobj = self.stepper, self.bsz, self.nobj
        if done == self.steps:
            rec = (self.rec_p, self.rec_v, self.rec_o, self.rec_c, self.rec_h)
            final_p, final_v = self.x.copy(), self.v.copy()
        else:
            cut = slice(0, done + 1)
            rec = tuple(r[:, cut] for r in (self.rec_p, self.rec_v, self.rec_o, self.rec_c,
                                            self.rec_h))
            final_p, final_v = self.rec_p[:, done].copy(), self.rec_v[:, done].copy()
        return BatchRollout(
            time=time, positions=rec[0], velocities=rec[1], observed=rec[2],
            commands=rec[3], heights=rec[4], final_positions=final_p, final_velocities=final_v,
            arrivals=self.arrivals, exit_times=stepper.exit_time.reshape(bsz, nobj).copy(),
            events=stepper.events, event_overflows=stepper.overflows, steps=done,
        )


def run(scenario, *, controller=None, progress: Callable[[float], None] | None = None,
        kernel: str = "auto") -> RunResult:
    """Run one scenario (`lsan_mj.scenario.Scenario`, or its `lsan_mj.plan.RunPlan`) on
    the analytic engine.

    ``controller``: None (the scenario's law) or any controller `lsan_mj.laws.prepare`
    takes (a spec string, a factory, a `Controller` object); with a plan, its own law.
    ``kernel``: as `simulate`'s (``"numpy"``: the oracle).

    Raises `lsan_mj.limits.OutOfBounds` before any work if the run passes a size limit,
    and `lsan_mj.errors.Interrupted` (a KeyboardInterrupt) with the trajectory and summary
    up to the last control instant when Ctrl-C stops it midway.
    """
    from lsan_mj.plan import planned

    p = planned(scenario, "analytic", controller)
    scenario, law = p.scenario, p.law
    start = _time.perf_counter()
    c, act = scenario.controller, scenario.actuators
    mu, mu_s, b = scenario.analytic.coefficients(scenario.objects)
    from lsan_mj.feed import pool

    spawn_times, positions = pool(scenario)
    try:
        out = simulate(
            scenario.layout, law.controller, positions[None],
            reference=scenario.reference, duration=scenario.duration, period=c.period,
            gravity=scenario.gravity, viscous_friction=b,
            time_constant=act.time_constant, speed_limit=act.speed_limit,
            max_step=scenario.max_step, start=act.start, tracker=scenario.tracker,
            friction=mu, static_friction=mu_s, footprint=scenario.analytic.footprint,
            exit=p.exit,
            spawn_times=spawn_times if scenario.feed is not None else None,
            progress=progress, kernel=kernel,
        )
    except Interrupted as e:
        if e.partial is None:
            raise
        result = _result(scenario, law, e.partial, _time.perf_counter() - start, mu, mu_s, b,
                         spawn_times)
        result.summary["interrupted"] = str(e)
        raise Interrupted(str(e), time=e.time, trajectory=result.trajectory,
                          summary=result.summary) from None
    return _result(scenario, law, out, _time.perf_counter() - start, mu, mu_s, b, spawn_times)


def _result(scenario, law: laws.Law, out: BatchRollout, wall: float, mu, mu_s, b,
            spawn_times=None) -> RunResult:
    """The trajectory and the result summary of a rollout of ``scenario``."""
    summary = common("analytic", scenario, law.name, out.arrivals.summary(0),
                     out.final_positions[0], out.exit_times[0], float(out.time[-1]), wall)
    summary.update(events=out.events, event_overflows=out.event_overflows)
    if mu is not None:
        summary.update(friction_model="coulomb", friction=mu, static_friction=mu_s,
                       viscous_friction=b, footprint=scenario.analytic.footprint)
    meta = {"engine": "analytic", "name": scenario.name, "scenario": scenario.to_toml(),
            **law.meta(), "summary": summary}
    result = RunResult(out.trajectory(0, meta=meta), summary)
    # Static friction can stall an object: the Coulomb option and a feed report stalls.
    feed = scenario.feed is not None
    add_stalls_and_feed(summary, result.trajectory, scenario, stalls=mu is not None,
                        spawn_times=spawn_times if feed else None,
                        exit_times=out.exit_times[0])
    return result


def _every_run(objs: np.ndarray, bsz: int, nobj: int) -> np.ndarray:
    """Flat stepper indices ``(B * len(objs),)`` of objects ``objs`` in every run."""
    return (np.arange(bsz)[:, None] * nobj + np.asarray(objs)[None]).reshape(-1)


def _actuate(h, command, dt, tau, vmax):
    """Actuator heights after ``dt`` of a first-order lag ``tau`` (exact) and a rate limit."""
    target = command if tau <= 0 else command + (h - command) * math.exp(-dt / tau)
    if vmax > 0:
        target = h + np.clip(target - h, -vmax * dt, vmax * dt)
    return target


def make_stepper(layout: Layout, gravity: float, b: np.ndarray, x: np.ndarray,
                 reference: tuple[int, int], period: float, *,
                 friction: float | np.ndarray | None = None,
                 static_friction: float | np.ndarray | None = None,
                 footprint: float = 0.0, kernel: str = "auto") -> Stepper:
    """The stepper of a batch: `Stepper` (the paper's viscous model) when ``friction`` is
    None, else `lsan_mj.coulomb.CoulombStepper` with mu = ``friction`` and mu_s =
    ``static_friction`` (default mu), scalars or ``(B,)``, and the objects' ``footprint``
    (m). ``b (B,)`` viscous friction 1/s, ``x (B, N, 2)`` initial positions m;
    ``kernel`` as `simulate`'s."""
    if friction is None:
        return Stepper(layout, gravity, b, x, reference, period, kernel=kernel)
    bsz = x.shape[0]
    mu = np.broadcast_to(np.asarray(friction, float), (bsz,))
    mu_s = mu if static_friction is None else np.broadcast_to(
        np.asarray(static_friction, float), (bsz,))
    return CoulombStepper(layout, gravity, b, x, reference, period, friction=mu,
                          static_friction=mu_s, footprint=footprint, kernel=kernel)


_any = np.logical_or.reduce  # ndarray.any without its Python-level wrapper (hot loop)
