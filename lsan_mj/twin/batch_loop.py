"""Closed-loop twin runs as one `mujoco.batch.Batch`: many runs of one model stepped
together, the law evaluated for the whole batch between `Batch.step` calls.

`run_batch` takes the runs (`lsan_mj.plan.RunPlan` or scenarios) and returns what
`lsan_mj.twin.run` returns for each, in order: a `RunResult`, or the `TwinDivergence` (or
any other exception) its run raised. Runs whose compiled models have the same sizes share
one batch; each simulation steps on its own compiled model (`Batch.set_models`: the model
`twin.run` would build, with its own start positions, friction and, for a feed, its own
parking edits), so nothing of a run's model is approximated. A run has no dm_control
`Physics` of its own (`_RunPhysics` until the batch exists); it is reset on its row.

The per-step bookkeeping is the single loop's (`lsan_mj.twin.closed_loop`), not a copy of
it: each run keeps its `_ClosedLoop` (reset, samples, summary) and its `ConveyorTask`
(tracker, feed, exits, losses), which read and write the batch's rows through a small
physics view (`_SimPhysics`); the divergence test is `closed_loop.step_fault`. What the
batch does at once, over the runs still going: the physics step, the arrival tracking
(one `ArrivalTracker` of shape ``(B, N)``), the peak actuator force, the corner
constraints' residual, and the registry's laws (one call per law and control settings:
they are vectorized over a leading batch axis). As in the single loop, every run is
checked once per control step (`_BatchLoop.block`). A control step's physics steps are
one `Batch.rollout` for the runs without an exit or a feed (on the batch's threads, its
records the rows after each step; if MuJoCo warns in any, they are put back and stepped
one step at a time), one `Batch.step` a step for the others, with the task's exit and
feed edits (``ConveyorTask._edit``) and a copy of the rows after each. A run ends
where its single loop would (its duration, every object lost, a divergence) and stops
stepping then.

Equal to the per-run loop (tests/test_batch_loop.py): trajectories and summaries
bit-identical but for ``wall_time`` and ``max_constraint_residual``. The residual is the
largest component of the connect constraints' gaps, computed here from the bodies' poses
(``xpos + xmat @ anchor``, as MuJoCo's ``mj_instantiateEquality``) because a batch does not
expose ``efc_pos`` (the arena): equal to round-off, within 1e-12 m (`RESIDUAL_TOL`). The
contacts the airborne check reads at a control instant are recomputed
(``mj_fwdPosition``) from the state the last physics step started from, where the single
loop's ``mj_step`` found them.
"""

from __future__ import annotations

import time as _time
from collections.abc import Sequence

import dm_env
import mujoco
import mujoco.batch
import numpy as np

from lsan_mj.errors import TwinDivergence
from lsan_mj.twin.closed_loop import _ClosedLoop, step_fault

__all__ = ["RESIDUAL_TOL", "run_batch"]

RESIDUAL_TOL = 1e-12
"""m: ``max_constraint_residual`` of a batched run against the single loop's (round-off of
the pose products; the residuals themselves are 1e-6 to 1e-3 m)."""
_NUMBER = 1  # column of `Batch.warning` holding mjWarningStat.number (lastinfo is 0)
_RECORD = (mujoco.mjtState.mjSTATE_TIME, "qpos", "actuator_force", "xpos", "xmat")
"""What `_BatchLoop.block` keeps of each physics step (`Batch.rollout`'s records)."""


class _SimData:
    """One simulation's `MjData` as the twin's task reads it: live views of the batch's
    state rows (qpos, qvel, ctrl, time) and outputs (actuator_force, warning counts);
    the contacts from a scratch `MjData` posed at the state the last step started from."""

    def __init__(self, loop: _BatchLoop, i: int):
        self._loop, self._i = loop, i
        b = loop.batch
        self.qpos, self.qvel, self.ctrl = b.bind("qpos")[i], b.bind("qvel")[i], b.bind("ctrl")[i]
        self.actuator_force = b.bind("actuator_force")[i]
        self.warning = _Warnings(b.warning[i, :, _NUMBER])

    @property
    def time(self) -> float:
        return float(self._loop.time[self._i])

    @property
    def ncon(self) -> int:
        return self._loop.contacts(self._i).ncon

    @property
    def contact(self):
        return self._loop.contacts(self._i).contact


class _Warnings:
    """``data.warning.number``'s stand-in: the counts by `mujoco.mjtWarning`."""

    def __init__(self, number: np.ndarray):
        self.number = number


class _SimPhysics:
    """What `ConveyorTask` and `_ClosedLoop` read of a physics: its model (the run's own
    compiled `MjModel` under dm_control's wrapper, which the batch steps it on), its data
    (`_SimData`) and ``reset``."""

    def __init__(self, model, data: _SimData):
        self.model, self.data = model, data

    def reset(self, keyframe_id: int) -> None:
        """The run's row to the keyframe, as dm_control's ``Physics.reset`` (but for the
        derived fields, which the rows' next step computes and nothing reads before)."""
        d = self.data
        d._loop.batch.reset(ids=[d._i], keyframe=keyframe_id,
                            stage=mujoco.mjtStage.mjSTAGE_NONE)


def _sizes(m: mujoco.MjModel) -> tuple[int, ...]:
    """What must agree for models to share a batch (`Batch.set_models`: the layout of
    their MjData)."""
    return (m.nq, m.nv, m.nu, m.na, m.nbody, m.njnt, m.ngeom, m.neq, m.nsite, m.nmocap,
            m.nsensordata, m.nuserdata, m.nhistory, m.narena, m.nbuffer)


def run_batch(runs: Sequence, *, controllers: Sequence | None = None, nthread: int = 1
              ) -> list:
    """Run every run closed loop on the twin, those of one model size in one batch.

    Args:
      runs: scenarios or `lsan_mj.plan.RunPlan` (what `lsan_mj.twin.run` takes).
      controllers: one per run (None: the scenario's law), as `twin.run`'s ``controller``.
      nthread: `mujoco.batch` threads.
    Returns:
      Per run, in order: its `RunResult`, or the exception its run raised
      (`TwinDivergence` with the partial trajectory and summary, like `twin.run`'s).
    Raises:
      What `twin.run` raises before any work (`OutOfBounds`, `ScenarioError`,
      `ControllerError`): a run that cannot start.
    """
    from lsan_mj.plan import planned

    controllers = [None] * len(runs) if controllers is None else list(controllers)
    if len(controllers) != len(runs):
        raise ValueError(f"{len(controllers)} controllers for {len(runs)} runs")
    from lsan_mj.errors import TwinDivergence
    from lsan_mj.twin.model import is_kinematic

    wall0 = _time.perf_counter()
    models = _Models()
    plans = [planned(s, "mujoco", c) for s, c in zip(runs, controllers, strict=True)]
    out: list = [None] * len(plans)
    # The kinematic surface poses its panels between mj_step1 and mj_step2 in Python
    # (`lsan_mj.twin.model.KinematicSurface`), which a `Batch.step` cannot: one by one.
    for k, p in enumerate(plans):
        if is_kinematic(p.scenario):
            try:
                out[k] = _ClosedLoop(p, wall0).run(None, None)
            except TwinDivergence as e:
                out[k] = e
    loops = {k: _ClosedLoop(p, wall0, physics=models.physics)
             for k, p in enumerate(plans) if not is_kinematic(p.scenario)}
    groups: dict[tuple, list[int]] = {}
    for k, cl in loops.items():  # in lockstep: one timestep, control step and end
        key = (_sizes(cl.physics.model.ptr), cl.scenario.twin.timestep,
               cl.env.control_timestep(), cl.physics.end_time)
        groups.setdefault(key, []).append(k)
    for ks in groups.values():
        for k, r in zip(ks, _BatchLoop([loops[k] for k in ks], nthread).run(), strict=True):
            out[k] = r
    return out


class _Models:
    """The runs' compiled models, one compilation per model apart from the objects' start
    positions and friction and the control law (which the model does not read):
    `lsan_mj.twin.model.build_model` for the first run of each, copies of it for the
    others with the fields those set (`patch`)."""

    def __init__(self):
        self._built: dict[str, tuple[mujoco.MjModel, mujoco.MjData]] = {}

    def physics(self, scenario) -> _RunPhysics:
        """What `lsan_mj.twin.environment.make_physics` would make, as a `_RunPhysics`:
        the same compiled model (its own copy), no dm_control `Physics`."""
        import copy
        import dataclasses

        from lsan_mj.scenario import ControllerConfig
        from lsan_mj.twin.model import build_model

        o = scenario.objects
        key = scenario.replace(controller=ControllerConfig(), objects=dataclasses.replace(
            o, positions=np.zeros_like(o.positions), friction=0.0)).to_toml()
        built = self._built.get(key)
        if built is None:
            m = build_model(scenario)
            # pristine: a run's task edits its own; the scratch holds the model's sizes
            built = self._built[key] = (copy.copy(m), mujoco.MjData(m))
        else:
            m = patch(copy.copy(built[0]), scenario)
        m.opt.timestep = scenario.twin.timestep  # as make_physics
        return _RunPhysics(m, built[1])


class _RunPhysics:
    """A run's physics until its batch binds it to its rows (`_BatchLoop`): what
    `make_environment`, `ConveyorTask` and `_ClosedLoop` read or set of a `TwinPhysics`
    before the first reset. ``model`` is the run's compiled model under dm_control's
    wrapper (its API: ``name2id``, ``ptr``); ``data`` a scratch `MjData` of the model's
    sizes shared by the runs of one compilation (`ConveyorTask` reads only its sizes, and
    the batch poses the runs' contacts in it). No dm_control `Physics` per run: its named
    indexers, own `MjData` (an arena of 17 MB on prototype_t) and reset cost 11-13 ms of
    CPU a run, twice the rest of a run's set-up (64 validate runs of prototype_t: 1.1-1.3
    s with them, 0.4 s without), and the batch reads none of them."""

    surface = None  # the kinematic surface's runs go one by one (`run_batch`)
    end_time = np.inf

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData):
        from dm_control.mujoco import wrapper

        self.model, self.data = wrapper.MjModel(model), data

    def timestep(self) -> float:
        return self.model.opt.timestep


def patch(model: mujoco.MjModel, scenario) -> mujoco.MjModel:
    """``model``, compiled for a scenario that differs from ``scenario`` at most in the
    objects' start positions and friction and the control law, made what
    `build_model(scenario)` compiles:
    the objects' body positions, ``qpos0``, ``qpos_spring`` and home key (where
    `start_positions` puts them) and their geoms' friction. ``light_poscom0`` (the
    light's offset from the world's centre of mass, for rendering) keeps the first
    model's. tests/test_batch_loop.py compares every field."""
    from lsan_mj.twin.model import object_geometry, start_positions
    from lsan_mj.twin.names import Addresses, name

    o, n = scenario.objects, scenario.n_objects
    if not n:
        return model
    adr = Addresses(model, scenario.layout, n)
    rest, _ = object_geometry(o.shape, o.size)
    xyz = np.column_stack([start_positions(scenario)[0], np.full(n, rest)])
    q = adr.object_xyz
    model.body_pos[[model.body(name("obj", k)).id for k in range(n)]] = xyz
    model.qpos0[q] = model.qpos_spring[q] = model.key_qpos[0][q] = xyz
    model.geom_friction[adr.object_geoms] = [o.friction, 0.0, 0.0]
    return model


class _BatchLoop:
    """The closed loops of runs of one model size in one `mujoco.batch.Batch`, in named
    steps: `__init__` (each run reset as its single loop resets, its state copied into
    the batch), `block` (a control step's physics steps, checked once after them),
    `control` (one control instant: the laws, the samples, the runs that end), `run`
    (the loop)."""

    def __init__(self, loops: list[_ClosedLoop], nthread: int):
        from lsan_mj.metrics import ArrivalTracker

        self.loops = loops
        first = loops[0]
        self._models = models = [cl.physics.model.ptr for cl in loops]
        self._scratch = first.physics.data  # the contacts' (`_RunPhysics`: of its sizes)
        n = len(loops)
        b = self.batch = mujoco.batch.Batch(models[0], nsim=n, nthread=nthread)
        b.set_models(models)
        self.time = b.bind("time")
        self._qpos, self._force = b.bind("qpos"), b.bind("actuator_force")
        self._xpos, self._xmat = b.bind("xpos"), b.bind("xmat")
        from lsan_mj.twin.environment import n_sub_steps

        sc = first.scenario
        self.dt, self.k = sc.twin.timestep, n_sub_steps(sc)
        self.end_time = first.physics.end_time
        # Each run's task and loop read the batch from here on, and each run starts as
        # `control.Environment.reset` starts it: the state reset (`mj_resetData`), the
        # task's episode (its home key, `_SimPhysics.reset`), the first observation.
        b.reset(stage=mujoco.mjtStage.mjSTAGE_NONE)
        self.timesteps = []
        for i, cl in enumerate(loops):
            view = _SimPhysics(cl.physics.model, _SimData(self, i))
            cl.task.bind(view)
            cl.physics = view
            cl.task.initialize_episode(view)
            self.timesteps.append(dm_env.restart(cl.task.get_observation(view)))
        xy0 = np.stack([cl.task.object_xyz(cl.physics)[:, :2] for cl in loops])
        self.arrivals = ArrivalTracker(sc.layout, sc.reference, xy0.shape[:2])
        self.arrivals.observe(float(self.time[0]), xy0)
        self.xy = xy0.copy()  # the last good step's positions as the arrivals see them
        self.peak_force = np.zeros(n)
        self.peak_residual = np.zeros(n)
        self.t_ok = np.array([float(cl.physics.data.time) for cl in loops])
        self.acts = first.task.addresses.actuators
        m = models[0]
        connect = (m.eq_type == mujoco.mjtEq.mjEQ_CONNECT) & (m.eq_objtype
                                                             == mujoco.mjtObj.mjOBJ_BODY)
        if m.neq and not connect.all():
            raise ValueError("the batched twin tracks connect constraints between bodies "
                             "only (the twin's corner constraints)")
        self._eq = (m.eq_obj1id.copy(), m.eq_obj2id.copy(), m.eq_data[:, 0:3].copy(),
                    m.eq_data[:, 3:6].copy())
        self._start_qpos = self._qpos.copy()  # each row's state before its last step
        self._blocks = 0  # blocks stepped so far
        self._posed = (-1, -1)  # (run, block count) the scratch is posed at
        self.results: list = [None] * n

    def contacts(self, i: int) -> mujoco.MjData:
        """A scratch `MjData` holding run ``i``'s contacts of its last step: posed at the
        state that step started from (`mujoco.mj_fwdPosition` on the run's model)."""
        if self._posed != (i, self._blocks):
            d = self._scratch
            d.qpos[:] = self._start_qpos[i]
            mujoco.mj_fwdPosition(self._models[i], d)
            self._posed = (i, self._blocks)
        return self._scratch

    def _residuals(self, xpos: np.ndarray, xmat: np.ndarray) -> np.ndarray:
        """``(...)`` largest component of the connect constraints' gaps, m, from the bodies'
        poses ``xpos`` ``(..., nbody, 3)`` and ``xmat`` ``(..., nbody, 9)``."""
        b1, b2, a1, a2 = self._eq
        if not len(b1):
            return np.zeros(xpos.shape[:-2])
        xmat = xmat.reshape(*xmat.shape[:-1], 3, 3)
        p1 = xpos[..., b1, :] + _mul(xmat[..., b1, :, :], a1[:, None])
        p2 = xpos[..., b2, :] + _mul(xmat[..., b2, :, :], a2[:, None])
        return np.abs(p1 - p2).max(axis=(-2, -1))

    def _rollout(self, ids: np.ndarray, rows: np.ndarray, nstep: int, times: np.ndarray,
                 qpos: np.ndarray, force: np.ndarray, residual: np.ndarray) -> np.ndarray:
        """Runs ``ids[rows]`` through ``nstep`` physics steps in one `Batch.rollout` (on the
        batch's threads), its records (the rows after each step) into `block`'s arrays;
        the mask over ``ids`` of the runs done. None is done if MuJoCo warned or raised in
        any: their rows (state and warning counts) are put back as they were, for `block`
        to step one by one and find the step, as the single loop does."""
        b, sub = self.batch, ids[rows]
        state, warning, start = b.state[sub], b.warning[sub], self._qpos[sub]  # copies
        try:
            rec = b.rollout(nstep, record=_RECORD, ids=sub)
            failed = bool(b.warning[sub, :, _NUMBER].any())
        except mujoco.batch.SimulationError:
            failed = True
        if failed:
            b.state[sub], b.warning[sub] = state, warning
            return np.zeros(len(ids), bool)
        q = rec["qpos"]
        times[:] = rec[mujoco.mjtState.mjSTATE_TIME][0, :, 0]
        qpos[:, rows] = q.swapaxes(0, 1)
        force[:, rows] = rec["actuator_force"][:, :, self.acts].swapaxes(0, 1)
        residual[:, rows] = self._residuals(rec["xpos"], rec["xmat"]).T
        self._start_qpos[sub] = q[:, -2] if nstep > 1 else start
        return rows.copy()

    def block(self, ids: np.ndarray, nstep: int) -> None:
        """``nstep`` physics steps of runs ``ids`` as the single loop's
        ``ConveyorTask._steps`` and ``_Monitor.steps`` take them: per step the tasks' edits
        (exit, feed: ``ConveyorTask._edit`` on the batch's rows) and a copy of the rows (a
        run whose MuJoCo warns stops there); then per run the tracker's frames, the checks
        (the first step with a warning or a non-finite position ends it) and, over the
        batch, the arrivals, peak force and residual of the steps before."""
        b, q_xy = len(ids), self.loops[ids[0]].task._obj_q[:, :2]
        tasks = [self.loops[i].task for i in ids]
        edits = np.array([t.exit is not None or t._feeding for t in tasks])
        for r in np.flatnonzero(edits):
            tasks[r]._log.track(tasks[r].delivered, tasks[r].spawned)
        times, qpos = np.full(nstep, np.nan), np.empty((nstep, b, self._qpos.shape[1]))
        force = np.empty((nstep, b, len(self.acts)))
        residual = np.empty((nstep, b))
        k = np.full(b, nstep)  # steps each run took (a warning stops it after that step)
        warned = np.full(b, -1)
        # The runs without exits or feeds in one call; the others (and all, if one of
        # those warned) one step at a time, with the edits after each step.
        going = edits.copy()
        if not edits.all():
            going |= ~self._rollout(ids, ~edits, nstep, times, qpos, force, residual)
        stepped = going.copy()
        for j in range(nstep if going.any() else 0):
            sub = ids[going]
            self._start_qpos[sub] = self._qpos[sub]
            try:
                self.batch.step(ids=sub, nstep=1)
            except mujoco.batch.SimulationError as e:  # MuJoCo raised: those runs end
                for i in e.ids:
                    self._end(int(i), RuntimeError(f"MuJoCo error: {self.batch.error(int(i))}"))
                going &= self.live[ids]
                k[~self.live[ids]] = 0
            for r in np.flatnonzero(edits & going):
                tasks[r]._edit(j)
            if going.any():
                times[j] = self.time[ids[going][0]]
            rows = ids[stepped]
            qpos[j, stepped], force[j, stepped] = self._qpos[rows], self._force[rows][:, self.acts]
            residual[j, stepped] = self._residuals(self._xpos[rows], self._xmat[rows])
            w = going & self.batch.warning[ids, :, _NUMBER].any(1)
            warned[w], k[w] = j, j + 1
            going &= ~w
            if not going.any():
                break
        self._blocks += 1
        xy = qpos[..., q_xy]  # (steps, runs, N, 2)
        seen = np.repeat(self.xy[None], nstep, 0)  # the arrivals' view: frozen but these
        for r, i in enumerate(ids):
            if not self.live[i]:
                continue
            log, kr = tasks[r]._log, k[r]
            raw = xy[:kr, r]
            tasks[r].tracker.capture_steps(times[:kr],
                                           log.tracker_view(raw) if edits[r] else raw)
            xr = log.arrival_view(raw) if edits[r] else raw
            bad = ~np.isfinite(xr).all(axis=(1, 2))
            good = int(bad.argmax()) if bad.any() else kr
            if warned[r] >= 0:
                good = min(good, warned[r])
            if good:
                seen[:good, i], seen[good:, i] = xr[:good], xr[good - 1]
                self.xy[i] = xr[good - 1]
                self.peak_force[i] = max(self.peak_force[i], np.abs(force[:good, r]).max(
                    initial=0.0))
                self.peak_residual[i] = max(self.peak_residual[i], residual[:good, r].max())
                self.t_ok[i] = times[good - 1]
            if good < kr:  # a warning at that step comes first, as in the single loop
                fault = step_fault(self.batch.warning[i, :, _NUMBER] if warned[r] == good
                                   else np.zeros(0), xr[good], self.t_ok[i] + self.dt)
                self._diverged(i, fault)
        self.arrivals.observe_steps(times[:k.max(initial=0)], seen[:k.max(initial=0)])

    def _diverged(self, i: int, fault: str) -> None:
        """Run ``i`` ends in a divergence (``fault``), with what it recorded."""
        cl = self.loops[i]
        self._hand_over(i)
        message = f"twin diverged: {fault}".replace("\n", " ")
        traj, summary = cl.results(message)
        self._end(i, TwinDivergence(message, time=self.t_ok[i] + self.dt, trajectory=traj,
                                    summary=summary))

    def _hand_over(self, i: int) -> None:
        """Run ``i``'s figures the batch kept, as its single loop's monitor holds them."""
        from types import SimpleNamespace

        self.loops[i].monitor = SimpleNamespace(
            arrivals=self.arrivals.row(i), peak_force=float(self.peak_force[i]),
            peak_residual=float(self.peak_residual[i]), t_ok=float(self.t_ok[i]))

    def _end(self, i: int, result) -> None:
        self.results[i] = result
        self.live[i] = False

    def control(self, ids: np.ndarray, first: bool) -> None:
        """One control instant of runs ``ids``: observations, the laws, the samples, the
        runs that end here, and the actions of the others."""
        steps = []
        for i in ids:
            cl = self.loops[i]
            if first:
                steps.append(self.timesteps[i])
                continue
            steps.append(cl.instant())
        commands = self._laws(ids, steps)
        for i, ts, cmd in zip(ids, steps, commands, strict=True):
            cl = self.loops[i]
            action = cl.sample(ts, cmd)
            if ts.last():
                self._hand_over(i)
                from lsan_mj.trajectory import RunResult

                traj, summary = cl.results(None)
                self._end(i, RunResult(trajectory=traj, summary=summary))
                continue
            cl.task.before_step(action, cl.physics)

    def _laws(self, ids: np.ndarray, steps: list) -> list[np.ndarray]:
        """The ``(n+1, m+1)`` command of each run: one call per group of runs with the same
        registry law and control settings (a user's law, whose state and inputs are its
        own, is called per run as the single loop calls it)."""
        from lsan_mj.controllers import LAWS

        out: list = [None] * len(ids)
        groups: dict = {}
        for j, i in enumerate(ids):
            law = self.loops[i].law
            key = ((law.name, self.loops[i].scenario.controller)
                   if law.name in LAWS and law.source_hash is None else ("own", j))
            groups.setdefault(key, []).append(j)
        for js in groups.values():
            law = self.loops[ids[js[0]]].law
            obs = np.stack([steps[j].observation["positions"] for j in js])
            heights = np.asarray(law.controller(obs).heights, float)
            for r, j in enumerate(js):
                out[j] = heights[r]
        return out

    def run(self) -> list:
        """Step every run to its end; each run's result (or exception) in order."""
        n = len(self.loops)
        self.live = np.ones(n, bool)
        self.control(np.arange(n), first=True)
        while self.live.any():
            ids = np.flatnonzero(self.live)
            left = np.maximum(0, np.minimum(self.k, np.round(
                (self.end_time - self.time[ids]) / self.dt).astype(int)))
            for n in np.unique(left[left > 0]):
                self.block(ids[left == n], int(n))
            ids = np.flatnonzero(self.live)
            self.control(ids, first=False)
        return self.results


def _mul(mat: np.ndarray, vec: np.ndarray) -> np.ndarray:
    """``mat @ vec`` over the last two axes of ``mat`` (``(..., 3, 3)``; ``vec``
    ``(..., 1, 3)``), summed in MuJoCo's order (``mju_mulMatVec3``: bit for bit)."""
    return (mat[..., 0] * vec[..., 0] + mat[..., 1] * vec[..., 1]) + mat[..., 2] * vec[..., 2]
