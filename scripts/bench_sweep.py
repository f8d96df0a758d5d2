"""Benchmarks of issues 7, 14 and 15: the friction mode's cost against the default contact
settings and against the friction mode with MuJoCo's default contact impedance (solimp
(0.9, 0.95, 0.001), the mode before issue 14's impedance; impratio 10 was priced against
issue 7's impratio 1 the same way: no measurable cost, docs/twin.md), the break-away
sweep's simulations per second at 1 and 2 `mujoco.batch` threads, and the batched closed
loop (issue 15, item 2: `lsan_mj.twin.batch_loop`) against the per-run loop.
Ratios from one run (the machine is shared and noisy).

    python scripts/bench_sweep.py            # all
    python scripts/bench_sweep.py friction   # the friction mode's cost only
    python scripts/bench_sweep.py loop       # the batched closed loop only
    python scripts/bench_sweep.py loop --quick

`figures(quick)` gives the batched closed loop's figures to scripts/bench.py.
"""

from __future__ import annotations

import dataclasses
import os
import sys
import time
from pathlib import Path

from lsan_mj import scenario as sc
from lsan_mj import twin

# The friction mode with MuJoCo's default solimp, against which issue 14's impedance is priced.
MUJOCO_SOLIMP = {"solimp": sc.CONTACT_MODES["default"]["solimp"]}


def friction_mode_cost() -> None:
    print("friction mode against default and the friction mode with MuJoCo's solimp, "
          "closed-loop twin run (one thread):")
    for name, duration in (("prototype_t", 20.0), ("paper_s56_cm_twin", 5.0)):
        base = sc.load(name).replace(duration=duration)
        walls = {}
        for label in ("default", "friction", "MuJoCo-solimp friction"):
            if label == "MuJoCo-solimp friction":
                s = base.with_contact("friction")
                s = s.replace(twin=dataclasses.replace(s.twin, **MUJOCO_SOLIMP))
            else:
                s = base.with_contact(label)
            twin.run(s.replace(duration=s.controller.period * 2))  # warm caches, creep floor
            t0 = time.perf_counter()
            twin.run(s)
            walls[label] = time.perf_counter() - t0
        d, f, old = walls["default"], walls["friction"], walls["MuJoCo-solimp friction"]
        print(f"  {name:<18} {duration:5.1f} s simulated: default {d:.2f} s, friction "
              f"{f:.2f} s ({f / d:.2f} x), with MuJoCo's solimp {old:.2f} s ({old / d:.2f} x) "
              f"wall -> friction / MuJoCo-solimp friction {f / old:.2f} x")


def batch_speedup(nsim: int = 128, repeats: int = 3) -> None:
    """One break-away batch (prototype_t's half-sphere, mu 0.3, 1 s each) at 1 and 2
    mujoco.batch threads, both contact modes, interleaved ``repeats`` times; the best of
    each (the least disturbed by other jobs on a shared machine). The rig model is built
    once per process (cached, as in a sweep's worker)."""
    from lsan_mj.validate import friction_sweep as fs

    s = sc.load("prototype_t")
    ratios = [0.5 + k / nsim for k in range(nsim)]
    points = [{"shape": "half-sphere", "mu": 0.3, "a": 1.0, "slope": 0.3 * r} for r in ratios]
    fs.break_away_task(s.to_toml(), "friction", points[:2], 1)  # warm-up
    rates: dict[tuple[str, int], float] = {}
    for _ in range(repeats):
        for contact in ("friction", "default"):
            for nthread in (1, 2):
                t0 = time.perf_counter()
                recs = fs.break_away_task(s.to_toml(), contact, points, nthread)
                rate = nsim / (time.perf_counter() - t0)
                rates[contact, nthread] = max(rates.get((contact, nthread), 0.0), rate)
                assert all(r["status"] == "ok" for r in recs)
    print(f"break-away batch, {nsim} simulations of {fs.duration(s):g} s "
          f"({round(fs.duration(s) / s.twin.timestep)} steps) each, best of {repeats}:")
    for contact in ("friction", "default"):
        r1, r2 = rates[contact, 1], rates[contact, 2]
        print(f"  {contact:<8}: {r1:6.1f} simulations/s at 1 thread, {r2:6.1f} at 2 threads "
              f"-> speed-up {r2 / r1:.2f} (goal >= 1.8)")
    print(f"  friction mode cost in the batch: {rates['default', 1] / rates['friction', 1]:.2f} x "
          "at 1 thread")


def bare_batch_speedup(nsim: int = 128, repeats: int = 5) -> None:
    """The physics alone: `Batch.step(nstep=500)` of the same rig (no model build, no
    analysis), 1 against 2 threads, interleaved, best of ``repeats``."""
    import mujoco.batch
    import numpy as np

    from lsan_mj.twin.model import build_model
    from lsan_mj.validate import friction_sweep as fs

    s = sc.load("prototype_t").with_contact("friction")
    m = build_model(fs.rig_scenario(s, "half-sphere"))
    best = {1: 0.0, 2: 0.0}
    for _ in range(repeats):
        for nthread in (1, 2):
            b = mujoco.batch.Batch(m, nsim=nsim, nthread=nthread)
            b.reset(keyframe=np.zeros(nsim, int))
            t0 = time.perf_counter()
            b.step(nstep=500)
            best[nthread] = max(best[nthread], nsim / (time.perf_counter() - t0))
    print(f"  bare Batch.step, {nsim} x 500 steps, best of {repeats}: {best[1]:.1f} "
          f"simulations/s at 1 thread, {best[2]:.1f} at 2 -> speed-up {best[2] / best[1]:.2f}")


def loop_points(nsim: int) -> list[dict]:
    """``nsim`` validate points on prototype_t: wave and funnel x mu 0.1 and 0.3 x seeds."""
    return [{"engine": "mujoco", "law": ("wave", "funnel")[k % 2], "mu": (0.1, 0.3)[k // 2 % 2],
             "seed": k // 4} for k in range(nsim)]


def batch_loop_speedup(nsim: int = 64, duration: float = 0.5, repeats: int = 2) -> dict:
    """The validate matrix's twin runs (`loop_points`, prototype_t in the friction mode,
    ``duration`` s each): the per-run loop (`lsan_mj.twin.run`, one after the other, what
    matrix_task ran before the batch) against `lsan_mj.twin.batch_loop.run_batch` at 1
    and 2 threads, interleaved ``repeats`` times, the best of each (the least disturbed on
    a shared machine). Both build every run's model; the creep floors are measured once
    before (cached per process, as in a sweep's worker). Returns the walls (s), the ratios
    and the load."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    import benchlib

    from lsan_mj.twin.batch_loop import run_batch
    from lsan_mj.validate import matrix

    base = sc.load("prototype_t").with_contact("friction").replace(duration=duration)
    runs = [matrix._point_scenario(base, p) for p in loop_points(nsim)]
    for s in runs[:4]:  # warm-up: imports, caches, both mus' creep floors
        twin.run(s.replace(duration=s.controller.period))
    import mujoco.batch
    import numpy as np

    from lsan_mj.twin.model import build_model

    models = [build_model(s) for s in runs]  # the physics alone, for the bound
    for m in models:
        m.opt.timestep = base.twin.timestep
    steps = round(duration / base.twin.timestep)
    load0 = benchlib.load()
    walls = {"per-run": float("inf"), 1: float("inf"), 2: float("inf"), "physics": float("inf")}
    for _ in range(repeats):
        bare = mujoco.batch.Batch(models[0], nsim=nsim, nthread=1)
        bare.set_models(models)
        bare.reset(keyframe=np.zeros(nsim, int))
        t0 = time.perf_counter()
        bare.step(nstep=steps)
        walls["physics"] = min(walls["physics"], time.perf_counter() - t0)
        t0 = time.perf_counter()
        single = [twin.run(s) for s in runs]
        walls["per-run"] = min(walls["per-run"], time.perf_counter() - t0)
        for nthread in (1, 2):
            t0 = time.perf_counter()
            batched = run_batch(runs, nthread=nthread)
            walls[nthread] = min(walls[nthread], time.perf_counter() - t0)
            for a, b in zip(single, batched, strict=True):  # the same results
                assert a.summary["final_positions"] == b.summary["final_positions"]
    total, parallel = _physics_share(lambda: run_batch(runs, nthread=1))
    serial = total - parallel
    out = {"nsim": nsim, "duration": duration, "repeats": repeats, "walls": walls,
           "speedup": walls["per-run"] / walls[1], "threads": walls[1] / walls[2],
           "bound": walls["per-run"] / walls["physics"],
           "serial": serial / total, "threads_bound": total / (serial + parallel / 2),
           "load": f"{load0} before, {benchlib.load()} after", "cores": os.cpu_count()}
    return out


def _physics_share(f) -> tuple[float, float]:
    """``(wall of f(), wall inside its Batch.step and Batch.rollout calls)``, s: a
    batched loop's physics, the part its threads share (the rest runs on one)."""
    import mujoco.batch

    spent = [0.0]

    def timed(fn):
        def call(*args, **kwargs):
            t0 = time.perf_counter()
            try:
                return fn(*args, **kwargs)
            finally:
                spent[0] += time.perf_counter() - t0
        return call

    originals = {name: getattr(mujoco.batch.Batch, name) for name in ("step", "rollout")}
    try:
        for name, fn in originals.items():
            setattr(mujoco.batch.Batch, name, timed(fn))
        t0 = time.perf_counter()
        f()
        total = time.perf_counter() - t0
    finally:
        for name, fn in originals.items():
            setattr(mujoco.batch.Batch, name, fn)
    return total, spent[0]


def _loop_report(r: dict) -> None:
    w = r["walls"]
    print(f"batched closed loop, {r['nsim']} validate runs of prototype_t ({r['duration']:g} s "
          f"each, friction mode), best of {r['repeats']} interleaved; {r['load']}:")
    print(f"  per-run loop {w['per-run']:.2f} s, batch at 1 thread {w[1]:.2f} s -> "
          f"{r['speedup']:.2f} x (goal >= 3)")
    print(f"  batch at 2 threads {w[2]:.2f} s -> {r['threads']:.2f} x over 1 thread "
          f"(goal >= 1.8 when a second core is free)")
    print(f"  the physics alone (bare Batch.step, 1 thread) {w['physics']:.2f} s: no loop "
          f"with these results beats the per-run loop by more than {r['bound']:.2f} x")
    print(f"  outside the batch's physics calls (one thread whatever --threads): "
          f"{r['serial']:.1%} of a 1-thread batch -> 2 threads give at most "
          f"{r['threads_bound']:.2f} x")


def figures(quick: bool = False) -> list:
    """The batched closed loop's goals (issue 15, item 2) as `benchlib.Figure`."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from benchlib import Figure

    r = (batch_loop_speedup(nsim=16, duration=0.25, repeats=1) if quick
         else batch_loop_speedup())
    w, how = r["walls"], (f"{r['nsim']} validate runs of prototype_t, {r['duration']:g} s "
                          f"each, best of {r['repeats']} interleaved; {r['load']}")
    return [
        Figure(f"batched closed loop, {r['nsim']} runs, 1 thread, against the per-run loop",
               r["speedup"], "x", 3.0, note=f"{w['per-run']:.1f} s against {w[1]:.1f} s; {how}"),
        Figure("batched closed loop, 2 threads against 1", r["threads"], "x", 1.8,
               note=f"{w[1]:.1f} s against {w[2]:.1f} s; a second core free only when the "
               "load is under 1"),
        Figure("bound on the 1-thread speed-up: per-run loop / bare Batch.step", r["bound"],
               "x", note=f"{w['per-run']:.1f} s against {w['physics']:.1f} s of physics alone"),
        Figure("bound on the 2-thread speed-up: 1-thread batch / (serial + physics / 2)",
               r["threads_bound"], "x", note=f"{r['serial']:.1%} of the 1-thread batch outside "
               "Batch.step and Batch.rollout"),
    ]


def main() -> None:
    args = sys.argv[1:]
    if args == ["friction"]:
        friction_mode_cost()
        return
    if args[:1] == ["loop"]:
        quick = "--quick" in args
        _loop_report(batch_loop_speedup(nsim=16, duration=0.25, repeats=1) if quick
                     else batch_loop_speedup())
        return
    batch_speedup()
    bare_batch_speedup()
    _loop_report(batch_loop_speedup())
    friction_mode_cost()


if __name__ == "__main__":
    main()
