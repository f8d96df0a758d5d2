"""Benchmark of the MuJoCo twin (issue 3, item 6). Not a test: it prints figures.

Sections (all on one thread; MuJoCo steps single-threaded unless a thread pool is set):

1. ``rtf``: real-time factor of the paper's S(5,6) with 20 objects: the bare ``mj_step``
   loop under the wave law's command at the start; the whole closed loop
   (`lsan_mj.twin.run`, with its bookkeeping) while the objects move and once every one
   is in the reference cell; its wall time against the bare ``mj_step`` loop replaying
   its recorded commands (the same physics, bit for bit), best of ``--repeats``
   interleaved runs.
2. ``scaling``: mean ``mj_step`` time from S(4,4) to S(32,32) with objects in proportion
   (20 per 30 cells, as in the paper), for the panel mechanism as built (CG), with the
   Newton solver, and for ``build_spec(..., open_chain=True)`` (each panel on its own slide and
   hinges, no shared actuators); the exponent of a log-log fit of step time against cells.
3. ``accuracy`` (``--accuracy``): the paper's S(5,6) closed loop at ``dt`` and ``dt / 2``,
   and, as a control, with one object's start moved by 1 um at each timestep.
4. ``profile`` (``--profile``): MuJoCo's timers and the step time under option variants
   (solvers, tolerances, islands, sleep).
5. ``corners`` (``--corners``): the corner designs (shoes, one-row rods,
   `lsan_mj.twin.model.CORNER_DESIGNS`) on S(5,6): size, timer shares, bare ``mj_step``
   best of interleaved runs.

`figures` (for scripts/bench.py) gives issue 15 item 1's figures from one run: the
closed-loop real-time factors, moving and with every object in, and at rest with
``[twin] sleep`` (`measure_rest`), closed loop / bare, and the halving check at the
scenario's step.

The base scenario is the built-in ``paper_s56_twin`` (the paper's S(5,6) with a 0.5 s
actuator lag and a 2.5 ms timestep; its comments give the reasons). The last line
(``[summary]``) repeats the headline figures: real-time factor, per-size step times,
fitted exponent and the panel/open-chain ratio.

Usage: ``python scripts/bench_twin.py [--timestep 0.0025] [--sizes 4 8 16 32] [--steps 40]
[--duration 60] [--repeats 2] [--accuracy [--accuracy-duration 30] [--laws wave]]
[--profile] [--corners]``.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import time

os.environ.setdefault("MUJOCO_GL", "egl")  # scripts may set it; the library never does

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from lsan_mj import (
    controllers,  # noqa: E402
    twin,  # noqa: E402
)
from lsan_mj import scenario as scenario_mod  # noqa: E402
from lsan_mj.layout import Layout  # noqa: E402
from lsan_mj.twin import model as model_builder  # noqa: E402

# Objects per cell in the paper's study: 20 objects on S(5,6) (paper, "Numerical Simulations").
OBJECTS_PER_CELL = 20 / 30


def grid_scenario(k: int, base: scenario_mod.Scenario) -> scenario_mod.Scenario:
    """S(k, k) with the paper's cells, stroke and law, objects in proportion to cells
    (uniform at random, seed 0, none overlapping), and the base scenario's actuator and
    twin settings."""
    count = max(1, round(OBJECTS_PER_CELL * k * k))
    layout = Layout.grid(k, k, cell_size=base.layout.cell_size, stroke=base.layout.stroke)
    # Uniform at random, redrawing any object that would overlap an earlier one (the twin
    # refuses overlapping starts, `lsan_mj.twin.model.start_positions`).
    rng = np.random.default_rng(0)
    positions = scenario_mod.random_positions(layout, count, rng)
    gap = 2.0 * base.objects.size
    for k in range(count):
        while (np.hypot(*(positions[:k] - positions[k]).T) < gap).any():
            positions[k] = scenario_mod.random_positions(layout, 1, rng)[0]
    return base.replace(layout=layout, name=f"S({k},{k})").with_objects(positions=positions)


def compiled(sc, *, open_chain: bool = False, solver=None,
             corners: str = model_builder.DEFAULT_CORNERS) -> mujoco.MjModel:
    """The scenario's model; ``solver`` (a ``mujoco.mjtSolver``) overrides the model's;
    ``corners`` the corner design (`lsan_mj.twin.model.CORNER_DESIGNS`)."""
    if open_chain:
        m = model_builder.build_spec(sc, open_chain=True).compile()
    else:
        m = model_builder.build_model(sc, corners=corners)
    m.opt.timestep = sc.twin.timestep
    if solver is not None:
        m.opt.solver = solver
    return m


def held_command(sc, m: mujoco.MjModel) -> np.ndarray:
    """``(nu,)`` ctrl: the law's heights at the initial positions, or 0 for open chains."""
    ctrl = np.zeros(m.nu)
    lay = sc.layout
    heights = controllers.make(sc)(sc.objects.positions[None]).heights[0]
    for (ia, ja), h in zip(lay.actuators, heights[lay.actuator_mask], strict=True):
        i = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"act_{ia}_{ja}")
        if i >= 0:
            ctrl[i] = h
    return ctrl


def step_time(m: mujoco.MjModel, ctrl: np.ndarray, steps: int, warmup: int) -> dict:
    """Mean wall time of one ``mj_step``, s, after ``warmup`` steps under held ``ctrl``."""
    d = mujoco.MjData(m)
    key = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_KEY, "home")
    if key >= 0:
        mujoco.mj_resetDataKeyframe(m, d, key)
    d.ctrl[:] = ctrl
    mujoco.mj_step(m, d, warmup)
    iters = nefc = ncon = 0
    t0 = time.perf_counter()
    for _ in range(steps):
        mujoco.mj_step(m, d)
    wall = (time.perf_counter() - t0) / steps
    # Solver statistics over a few more steps (outside the timed loop).
    for _ in range(10):
        mujoco.mj_step(m, d)
        iters += d.solver_niter[0]
        nefc += d.nefc
        ncon += d.ncon
    warn = {w: int(c) for w, c in zip(mujoco.mjtWarning.__members__, d.warning.number,
                                      strict=False) if c}
    return {"step": wall, "iters": iters / 10, "nefc": nefc / 10, "ncon": ncon / 10,
            "nv": m.nv, "warnings": warn}


def fit_exponent(cells, times) -> float:
    return float(np.polyfit(np.log(cells), np.log(times), 1)[0])


def _clocks() -> np.ndarray:
    """Wall and this process's CPU seconds now. On a shared machine the wall clock counts
    the time other jobs held the core; the CPU clock is what a free core would take."""
    return np.array([time.perf_counter(), time.process_time()])


def _replay(sc, commands: np.ndarray) -> np.ndarray:
    """The bare ``mj_step`` loop under a closed loop's recorded commands (same model, same
    start, so the same physics bit for bit): ``(wall, CPU)`` seconds from the first
    simulated second on (the span `_closed_loop` times), and the objects' final ``(N, 2)``
    positions, m."""
    env = twin.make_environment(sc)
    physics, task = env.physics, env.task
    m, d = physics.model.ptr, physics.data.ptr
    env.reset()
    k = twin.n_sub_steps(sc)
    mask, act = sc.layout.actuator_mask, task.addresses.actuators
    first = round(1.0 / sc.controller.period)
    c0 = None
    for p, grid in enumerate(commands[:-1]):
        if p == first:
            c0 = _clocks()
        d.ctrl[act] = grid[mask]
        mujoco.mj_step(m, d, k)
    return _clocks() - c0, task.object_xyz(physics)[:, :2].copy()


def _closed_loop(sc):
    """`twin.run` with the clocks read at every simulated second (its progress callback):
    ``(result, sim times (T,) s, clocks (T, 2) s)``."""
    stamps = []
    res = twin.run(sc, progress=lambda t: stamps.append((t, _clocks())))
    return res, np.array([t for t, _ in stamps]), np.array([c for _, c in stamps])


def _rtf(t: np.ndarray, clocks: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """Simulated seconds over ``(wall, CPU)`` seconds between the stamps at ``lo``, ``hi``."""
    i = np.searchsorted(t, lo - 1e-9)
    j = min(np.searchsorted(t, hi - 1e-9), len(t) - 1)
    return (t[j] - t[i]) / (clocks[j] - clocks[i])


def measure_rtf(base, duration: float, repeats: int) -> dict:
    """Real-time factors of `twin.run` on ``base`` for ``duration`` s, best of ``repeats``
    interleaved with the bare replay of its commands, each ``(wall, CPU)``: ``moving`` (1 s
    to converged_at), ``in`` (converged_at + 5 s to the end: every object in the reference
    cell); ``closed`` and ``bare`` seconds over the same span (1 s to the end)."""
    sc = base.replace(duration=duration)
    best = {"moving": np.zeros(2), "in": np.zeros(2), "closed": np.full(2, np.inf),
            "bare": np.full(2, np.inf)}
    for _ in range(repeats):
        res, t, clocks = _closed_loop(sc)
        conv = res.summary["converged_at"]
        best["moving"] = np.maximum(best["moving"], _rtf(t, clocks, 1.0, conv or t[-1]))
        if conv is not None and conv + 5.0 < t[-1] - 1.0:
            best["in"] = np.maximum(best["in"], _rtf(t, clocks, conv + 5.0, t[-1]))
        best["closed"] = np.minimum(best["closed"], clocks[-1] - clocks[0])
        bare, xy = _replay(sc, res.trajectory.commands)
        best["bare"] = np.minimum(best["bare"], bare)
    best.update(converged_at=conv,
                identical=bool(np.array_equal(res.trajectory.positions[-1], xy)),
                span=float(t[-1] - t[0]), summary=res.summary)
    return best


# [twin] rolling_friction of the at-rest run (`measure_rest`): the hard-ball end of the
# rolling resistance coefficients (0.001-0.0015, hardened steel balls on steel; Wikipedia,
# "Rolling resistance"); it holds the spheres on the slope the servos' sag leaves on a
# level cell (docs/twin.md "Sleeping islands").
REST_ROLLING_FRICTION = 0.001


def measure_rest(base, duration: float) -> dict:
    """`twin.run` of ``base`` for ``duration`` s with ``[twin] sleep`` and
    `REST_ROLLING_FRICTION`: ``rest``, the first control instant from which every object
    is exactly still (a sleeping tree's velocity is zero; None if never), and the
    real-time factors ``(wall, CPU)`` from it (``asleep``) and from converged_at + 5 s
    (``in``) to the end."""
    sc = base.replace(duration=duration, twin=dataclasses.replace(
        base.twin, sleep=True, rolling_friction=REST_ROLLING_FRICTION))
    res, t, clocks = _closed_loop(sc)
    tr, conv = res.trajectory, res.summary["converged_at"]
    moving = np.flatnonzero(np.linalg.norm(tr.velocities, axis=-1).max(1) > 0)
    rest = None if moving[-1] == len(tr.time) - 1 else float(tr.time[moving[-1] + 1])
    out = {"rest": rest, "converged_at": conv, "asleep": np.zeros(2), "in": np.zeros(2),
           "summary": res.summary}
    if rest is not None and rest + 1.0 < t[-1]:
        out["asleep"] = _rtf(t, clocks, np.ceil(rest), t[-1])
    if conv is not None and conv + 5.0 < t[-1] - 1.0:
        out["in"] = _rtf(t, clocks, conv + 5.0, t[-1])
    return out


def halving(laws, duration: float | None = None) -> dict:
    """Largest relative change of arrival times when the twin's step is halved, on the
    closed-loop track of tests/test_twin.py (its criterion: under 2 %), per law, %."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
    from test_twin import TRACK  # the track the test runs

    dt = scenario_mod.load("paper_s56_twin").twin.timestep
    out = {}
    for law in laws:
        sc = scenario_mod.parse(TRACK.format(law=law))
        if duration is not None:
            sc = sc.replace(duration=duration)
        a, b = (np.array(twin.run(sc.replace(twin=dataclasses.replace(sc.twin, timestep=h)))
                         .summary["arrival_times"], float) for h in (dt, dt / 2))
        out[law] = float(np.nanmax(np.abs(a - b) / b) * 100)
    return out


def figures(quick: bool = False) -> list:
    """Issue 15 item 1's figures (scripts/benchlib.Figure), measured in one run. The
    real-time factors are CPU-clock ones (what a free core gives; the wall clock's are in
    the note: the machine is shared)."""
    from benchlib import Figure

    base = scenario_mod.load("paper_s56_twin")
    dt = base.twin.timestep
    # 40 s: the wave law has every object in by about 22 s (converged_at); two repeats
    # keep the whole measurement near 2 minutes of CPU on this machine.
    r = measure_rtf(base, 30.0 if quick else 40.0, 1 if quick else 2)
    # 60 s: with sleep the wave law has every object in at 25 s and still at 37 s (measured).
    rest_s = 45.0 if quick else 60.0
    z = measure_rest(base, rest_s)
    h = halving(["wave"] if quick else ["funnel", "distributed", "wave"])
    reps = "1 run" if quick else "best of 2 interleaved runs"
    ratio = r["closed"] / r["bare"]
    return [
        Figure(f"twin closed-loop real-time factor, S(5,6) 20 objects, {dt * 1e3:g} ms, "
               "1 thread, objects moving", float(r["moving"][1]), "x", 10.0, True,
               f"CPU clock (wall {r['moving'][0]:.2f}), 1 s to converged_at "
               f"{r['converged_at'] or np.nan:.2f} s of paper_s56_twin, {reps}"),
        Figure("the same, every object in the reference cell",
               float(r["in"][1]), "x", None, True,
               f"CPU clock (wall {r['in'][0]:.2f}), converged_at + 5 s to the "
               "end; the objects still roll at about 1 cm/s there, so nothing sleeps "
               "(docs/twin.md#speed)"),
        Figure("the same with [twin] sleep = true, rolling_friction = "
               f"{REST_ROLLING_FRICTION:g}, every object at rest",
               float(z["asleep"][1]), "x", 20.0, True,
               f"CPU clock (wall {z['asleep'][0]:.2f}), from the first second with every "
               f"object still ({z['rest'] or np.nan:.2f} s; converged_at "
               f"{z['converged_at'] or np.nan:.2f} s) to {rest_s:g} s; "
               f"converged_at + 5 s to the end {z['in'][1]:.2f}, 1 run"),
        Figure("closed loop / bare mj_step loop, same commands", float(ratio[1]), "x",
               1.10, False, f"CPU clock (wall {ratio[0]:.3f}), {r['span']:g} s simulated "
               "each; bare = the recorded commands replayed, final state identical: "
               f"{r['identical']}"),
        Figure(f"halving check at {dt * 1e3:g} ms: largest arrival change", max(h.values()),
               "%", 2.0, False, "tests/test_twin.py track, " + ", ".join(
                   f"{k} {v:.2f} %" for k, v in h.items())),
    ]


def section_rtf(base, duration: float, steps: int, repeats: int = 3) -> dict:
    dt = base.twin.timestep
    m = compiled(base)
    r0 = step_time(m, held_command(base, m), steps=max(steps, 1000), warmup=200)
    print(f"[rtf] S(5,6), {base.n_objects} objects, timestep {dt:g} s (solver "
          f"{mujoco.mjtSolver(m.opt.solver).name}): nv {r0['nv']}, nefc {r0['nefc']:.0f}, "
          f"iterations {r0['iters']:.1f}")
    print(f"[rtf]   bare mj_step at the start, held command: {r0['step'] * 1e6:.1f} us/step "
          f"-> real-time factor {dt / r0['step']:.1f}")
    r = measure_rtf(base, duration, repeats)
    s = r["summary"]
    ratio = r["closed"] / r["bare"]
    print(f"[rtf]   twin.run closed loop ({base.controller.name}, {duration:g} s, best of "
          f"{repeats}, CPU clock / wall): real-time factor {r['moving'][1]:.2f} / "
          f"{r['moving'][0]:.2f} moving (1 s to converged_at {s['converged_at']}), "
          f"{r['in'][1]:.2f} / {r['in'][0]:.2f} with every object in")
    print(f"[rtf]   closed loop {r['closed'][1]:.2f} s / bare replay of its commands "
          f"{r['bare'][1]:.2f} s = {ratio[1]:.3f} (wall {ratio[0]:.3f}; final state "
          f"identical: {r['identical']}); peak force {s['peak_actuator_force']:.0f} N, "
          f"residual {s['max_constraint_residual']:.2e} m, lost {s['objects_lost']}, "
          f"warnings {s['warnings']}")
    return {"as built": (dt / r0["step"], r["moving"][1]), "closed/bare": ratio[1]}


def section_scaling(base, sizes, steps: int) -> None:
    print(f"[scaling] {'surface':>9} {'cells':>5} {'objs':>5} {'nv':>6} {'panel us':>10} "
          f"{'nefc':>6} {'iters':>5} {'Newton us':>11} {'iters':>5} {'open us':>9} "
          f"{'panel/open':>10} {'Newton/open':>11}")
    cells = []
    times: dict[str, list[float]] = {"panel": [], "panel Newton": [], "open": []}
    for k in sizes:
        sc = grid_scenario(k, base)
        warm = max(20, steps // 2)
        runs = {}
        for name, kw in (("panel", {}),
                         ("panel Newton", {"solver": mujoco.mjtSolver.mjSOL_NEWTON}),
                         ("open", {"open_chain": True})):
            m = compiled(sc, **kw)
            runs[name] = step_time(m, held_command(sc, m), steps, warm)
            times[name].append(runs[name]["step"])
        cells.append(k * k)
        a, c, b = runs["panel"], runs["panel Newton"], runs["open"]
        warn = {n: r["warnings"] for n, r in runs.items() if r["warnings"]}
        print(f"[scaling] {f'S({k},{k})':>9} {k * k:>5} {sc.n_objects:>5} {a['nv']:>6} "
              f"{a['step'] * 1e6:>10.1f} {a['nefc']:>6.0f} {a['iters']:>5.1f} "
              f"{c['step'] * 1e6:>11.1f} {c['iters']:>5.1f} {b['step'] * 1e6:>9.1f} "
              f"{a['step'] / b['step']:>10.2f} {c['step'] / b['step']:>11.2f}"
              + (f"  warnings {warn}" if warn else ""))
    print("[scaling] fitted exponent (step time ~ cells^p): " + ", ".join(
        f"{name} p = {fit_exponent(cells, t):.3f}" for name, t in times.items()))
    return cells, times


def section_accuracy(base, duration: float, laws) -> None:
    """Halve the timestep; and, at each timestep, move one object's start by 1 um.

    On a pile of 20 colliding objects, arrival times (last entries into the reference
    cell) are chaotic: the 1 um control run shows how much of the timestep's effect is
    sensitivity to any perturbation rather than integration error.
    """
    dt = base.twin.timestep
    # Random starts may overlap a wall (the paper's seed-0 positions put objects 5 and 8
    # within one radius of it); the wall then expels them with a speed set by its
    # timestep-scaled stiffness, which would dominate the comparison. Start them clear.
    size, extent = base.objects.size, np.array(base.layout.extent)
    start = np.clip(base.objects.positions, size, extent - size)
    moved_in = np.flatnonzero((start != base.objects.positions).any(-1))
    if moved_in.size:
        print(f"[accuracy] objects {moved_in.tolist()} start within one radius ({size:g} m) "
              "of a wall; moved clear of it")
    base = base.with_objects(positions=start)

    def arrivals(sc):
        s = twin.run(sc).summary
        return np.array([np.nan if v is None else v for v in s["arrival_times"]]), s

    def change(a, b):
        rel = np.abs(a - b) / np.maximum(b, 1e-9) * 100
        return f"max {np.nanmax(rel):.2f}%, median {np.nanmedian(rel):.2f}%"

    print(f"[accuracy] S(5,6) closed loop, {duration:g} s, timestep {dt:g} s vs {dt / 2:g} s")
    for law in laws:
        sc = base.with_controller(name=law).replace(duration=duration)
        moved = sc.objects.positions.copy()
        moved[0, 0] += 1e-6  # metres
        out = {}
        for h in (dt, dt / 2):
            s_h = sc.replace(twin=dataclasses.replace(sc.twin, timestep=h))
            out[h] = arrivals(s_h)
            out[h, "moved"] = arrivals(s_h.with_objects(positions=moved))
        a, b = out[dt], out[dt / 2]
        print(f"[accuracy] {law:>11}: converged_at {a[1]['converged_at']} vs "
              f"{b[1]['converged_at']} s; arrival times {change(a[0], b[0])}")
        for h in (dt, dt / 2):
            print(f"[accuracy] {'':>11}  object 0 moved 1 um at {h:g} s: arrival times "
                  f"{change(out[h, 'moved'][0], out[h][0])}")


def timer_shares(m: mujoco.MjModel, ctrl: np.ndarray, steps: int, top: int = 7) -> str:
    """MuJoCo's timers over ``steps`` steps under held ``ctrl`` (after 50): the ``top``
    stages' shares of ``mj_step``, one line."""
    d = mujoco.MjData(m)
    key = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_KEY, "home")
    if key >= 0:
        mujoco.mj_resetDataKeyframe(m, d, key)
    d.ctrl[:] = ctrl
    mujoco.mj_step(m, d, 50)
    # MuJoCo's timers run only with a clock callback (MuJoCo docs, "mjcb_time").
    mujoco.set_mjcb_time(time.perf_counter)
    try:
        for timer in d.timer:
            timer.duration, timer.number = 0.0, 0
        mujoco.mj_step(m, d, steps)
    finally:
        mujoco.set_mjcb_time(None)
    timers = {t.name[len("mjTIMER_"):].lower(): d.timer[t.value].duration
              for t in mujoco.mjtTimer.__members__.values() if t.name != "mjNTIMER"}
    total = timers.pop("step")
    timers.pop("forward")
    return ", ".join(f"{name} {dur / total * 100:.0f}%"
                     for name, dur in sorted(timers.items(), key=lambda kv: -kv[1])[:top])


def section_corners(base, steps: int, repeats: int) -> None:
    """The corner designs priced on ``base``: each model's size, MuJoCo's timer shares,
    and the bare ``mj_step`` under the law's held command at the start, best of
    ``repeats`` interleaved runs (`step_time`)."""
    models = {c: compiled(base, corners=c) for c in model_builder.CORNER_DESIGNS}
    ctrl = {c: held_command(base, m) for c, m in models.items()}
    for c, m in models.items():
        print(f"[corners] {c:>4}: nv {m.nv}, neq {m.neq}, share of mj_step: "
              + timer_shares(m, ctrl[c], steps, top=5))
    best = {c: np.inf for c in models}
    for _ in range(repeats):
        for c, m in models.items():
            r = step_time(m, ctrl[c], steps, max(20, steps // 2))
            best[c] = min(best[c], r["step"])
            print(f"[corners] {c:>4}: {r['step'] * 1e6:7.1f} us/step, nefc {r['nefc']:.0f}, "
                  f"iterations {r['iters']:.1f}, contacts {r['ncon']:.1f}"
                  + (f", warnings {r['warnings']}" if r["warnings"] else ""))
    print(f"[corners] best of {repeats}: " + ", ".join(
        f"{c} {t * 1e6:.0f} us" for c, t in best.items())
        + f"; shoe / rod {best['shoe'] / best['rod']:.2f}")


def section_profile(base, sizes, steps: int) -> None:
    variants = {
        "as built": {},
        "integrator Euler": {"integrator": mujoco.mjtIntegrator.mjINT_EULER},
        "jacobian dense": {"jacobian": mujoco.mjtJacobian.mjJAC_DENSE},
        "jacobian sparse": {"jacobian": mujoco.mjtJacobian.mjJAC_SPARSE},
        "cone pyramidal": {"cone": mujoco.mjtCone.mjCONE_PYRAMIDAL},
        "cone elliptic": {"cone": mujoco.mjtCone.mjCONE_ELLIPTIC},
        "solver CG": {"solver": mujoco.mjtSolver.mjSOL_CG},
        "solver Newton": {"solver": mujoco.mjtSolver.mjSOL_NEWTON},
        "islands off": {"disableflags": mujoco.mjtDisableBit.mjDSBL_ISLAND},
        "iterations 10": {"iterations": 10},
        "tolerance 1e-6": {"tolerance": 1e-6},
        "tolerance 1e-5": {"tolerance": 1e-5},
        "sleep on": {"enableflags": mujoco.mjtEnableBit.mjENBL_SLEEP},
    }
    for k in sizes:
        sc = grid_scenario(k, base)
        m0 = compiled(sc)
        opt = m0.opt
        print(f"[profile] S({k},{k}): integrator {opt.integrator}, solver {opt.solver}, "
              f"cone {opt.cone}, jacobian {opt.jacobian}, iterations {opt.iterations}, "
              f"tolerance {opt.tolerance:g}")
        print("[profile]   share of mj_step: " + timer_shares(m0, held_command(sc, m0), steps))
        ctrl = held_command(sc, m0)
        for name, change in variants.items():
            m = compiled(sc)
            for field, value in change.items():
                # A flag is added to the model's own (as built: none set).
                setattr(m.opt, field, getattr(m.opt, field) | value if field.endswith("flags")
                        else value)
            r = step_time(m, ctrl, steps, max(20, steps // 2))
            print(f"[profile]   {name:>16}: {r['step'] * 1e6:9.1f} us/step, iterations "
                  f"{r['iters']:5.1f}, nefc {r['nefc']:6.0f}"
                  + (f", warnings {r['warnings']}" if r["warnings"] else ""))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--sizes", type=int, nargs="+", default=[4, 8, 16, 32])
    p.add_argument("--steps", type=int, default=200, help="timed steps per size")
    p.add_argument("--duration", type=float, default=60.0,
                   help="simulated seconds of the closed-loop real-time-factor run")
    p.add_argument("--repeats", type=int, default=2,
                   help="interleaved closed-loop / bare runs, best of them")
    p.add_argument("--accuracy", action="store_true", help="run the timestep check")
    p.add_argument("--accuracy-duration", type=float, default=600.0)
    p.add_argument("--laws", nargs="+", default=["funnel", "distributed", "wave"])
    p.add_argument("--profile", action="store_true")
    p.add_argument("--corners", action="store_true",
                   help="price the corner designs (shoe, rod) on S(5,6)")
    p.add_argument("--figures", action="store_true",
                   help="also print figures() (what scripts/bench.py prints) as a table")
    p.add_argument("--skip", nargs="*", default=[], choices=["rtf", "scaling"])
    p.add_argument("--timestep", type=float, default=None,
                   help="physics timestep, s (default: the scenario's [twin] timestep)")
    p.add_argument("--time-constant", type=float, default=None,
                   help="actuator lag tau, s (default: paper_s56_twin's 0.5 s; the paper's "
                   "ideal actuators, 0, step the surface and throw objects)")
    args = p.parse_args()
    base = scenario_mod.load("paper_s56_twin")
    if args.time_constant is not None:
        base = base.replace(actuators=dataclasses.replace(base.actuators,
                                                          time_constant=args.time_constant))
    if args.timestep is not None:
        base = base.replace(twin=dataclasses.replace(base.twin, timestep=args.timestep))
    print(f"[bench] mujoco {mujoco.__version__}, paper S(5,6) timestep "
          f"{base.twin.timestep:g} s, control period {base.controller.period:g} s")
    rtf = (section_rtf(base, args.duration, args.steps, args.repeats) if "rtf" not in args.skip
           else None)
    scal = (section_scaling(base, args.sizes, args.steps) if "scaling" not in args.skip
            else None)
    parts = []
    if rtf:
        bare, loop = rtf["as built"]
        parts.append(f"RTF S(5,6) {loop:.1f} closed loop moving ({bare:.1f} bare mj_step at "
                     f"the start), closed loop / bare {rtf['closed/bare']:.3f}")
    if scal:
        cells, times = scal
        parts.append("step us " + ", ".join(
            f"{c} cells {t * 1e6:.0f}" for c, t in zip(cells, times["panel"], strict=True)))
        parts.append(f"exponent {fit_exponent(cells, times['panel']):.2f} (Newton "
                     f"{fit_exponent(cells, times['panel Newton']):.2f}, open chain "
                     f"{fit_exponent(cells, times['open']):.2f})")
        parts.append("panel/open-chain " + ", ".join(
            f"{a / b:.2f}" for a, b in zip(times["panel"], times["open"], strict=True)))
    if parts:
        print("[summary] " + "; ".join(parts))
    if args.accuracy:
        section_accuracy(base, args.accuracy_duration, args.laws)
    if args.profile:
        section_profile(base, [args.sizes[0], args.sizes[-1]], args.steps)
    if args.corners:
        section_corners(base, max(args.steps, 500), max(args.repeats, 3))
    if args.figures:
        import benchlib

        print(f"[figures] {benchlib.load()}")
        print(benchlib.table(figures()))


if __name__ == "__main__":
    main()
