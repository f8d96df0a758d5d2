"""Benchmark of the kinematic surface (issue 15, item 1: large surfaces). Not a test.

``[twin] surface = "kinematic"`` (`lsan_mj.twin.model.kinematic`) poses the panels from
the actuator model each step (the tips' servos, `lsan_mj.twin.model.tip_servos`,
compiled with the posing where numba imports), so only the objects are solved. This script prices it
against the full mechanism and measures how far it moves the results:

1. ``speed``: the closed loop (the law at every control instant, `make_environment`'s
   ``env.step`` between them, model build excluded) on S(32,32) with 100 objects in
   kinematic mode (goal: real-time factor >= 1), the full mechanism on the same surface
   (context), and the kinematic / full speed-up on the paper's S(5,6) with 20 objects.
   Best of N interleaved repeats (kinematic, full, kinematic, ...), so both modes see the
   same machine load. Then where one kinematic S(32,32) step goes (``breakdown``: the
   step's parts, ``prepare`` (the servos, `pose` of the cells near the objects),
   ``mj_step1``, `carry`, ``mj_step2``, timed in one loop in the step's order, best of 5 x
   100 steps on the loop's state; then MuJoCo's timers of its stages).
2. ``deviation``: kinematic against full on the closed-form cases (a box and a rolling
   sphere set on a fixed tilt, against g (sin - mu cos) t^2 / 2 and (5/7) g sin t^2 / 2;
   a box on a rising panel) and the cross-engine cases (arrival times on track10 with
   one object, and all ten; paper_s56_twin, 30 s, beside the full twin against itself
   with one object moved 1 um).

The base scenario is ``paper_s56_twin`` (2 m cells, 1 m stroke, 0.5 s lag, 2.5 ms
timestep); S(32,32) is `scripts/bench_twin.py`'s ``grid_scenario`` (objects uniform at
random, seed 0), its first 100 objects. ``figures(quick)`` returns the figures for
``scripts/bench.py``; ``main()`` prints them with the machine's load.

Usage: ``python scripts/bench_large.py [--quick]``.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys
import time

os.environ.setdefault("MUJOCO_GL", "egl")  # scripts may set it; the library never does

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib  # noqa: E402
from bench_twin import grid_scenario  # noqa: E402

from lsan_mj import controllers, twin  # noqa: E402
from lsan_mj import scenario as scenario_mod  # noqa: E402
from lsan_mj.twin import one_cell  # noqa: E402
from lsan_mj.twin.environment import make_environment  # noqa: E402

LARGE_OBJECTS = 100  # issue 15: S(32,32) with 100 objects


def with_surface(s: scenario_mod.Scenario, surface: str) -> scenario_mod.Scenario:
    return s.replace(twin=dataclasses.replace(s.twin, surface=surface))


class Loop:
    """The closed loop of one scenario, stepped in timed chunks (model built once)."""

    def __init__(self, s: scenario_mod.Scenario):
        self.scenario = s
        self.env = make_environment(s.replace(duration=1e5))
        self.law = controllers.make(s)
        self.ts = self.env.reset()
        self.mask = s.layout.actuator_mask

    def run(self, steps: int) -> float:
        """Wall seconds of ``steps`` control steps (the law, then ``env.step``)."""
        t0 = time.perf_counter()
        ts = self.ts
        for _ in range(steps):
            h = self.law(ts.observation["positions"][None]).heights[0]
            ts = self.env.step(h[self.mask])
        self.ts = ts
        return time.perf_counter() - t0


def real_time_factors(s: scenario_mod.Scenario, steps: dict[str, int], repeats: int
                      ) -> tuple[dict[str, float], dict[str, Loop]]:
    """Real-time factor of each mode (best of ``repeats`` interleaved chunks of
    ``steps[mode]`` control steps, after one chunk of warm-up each), and the loops."""
    loops = {mode: Loop(with_surface(s, mode)) for mode in steps}
    period = s.controller.period
    for mode, loop in loops.items():
        loop.run(max(1, steps[mode] // 4))
    best = {mode: np.inf for mode in steps}
    for _ in range(repeats):
        for mode, loop in loops.items():
            best[mode] = min(best[mode], loop.run(steps[mode]))
    return {mode: steps[mode] * period / best[mode] for mode in steps}, loops


TIMERS = ("POS_KINEMATICS", "POS_INERTIA", "COL_BROAD", "COL_NARROW", "POS_MAKE", "POS_PROJECT",
          "VELOCITY", "ACTUATION", "CONSTRAINT", "ADVANCE")
"""MuJoCo's timers (``mujoco.mjtTimer.mjTIMER_*``) that `breakdown` reports: the stages of
``mj_step1`` and ``mj_step2`` (MuJoCo docs, "Simulation pipeline")."""


def breakdown(loop: Loop, steps: int = 100, repeats: int = 5) -> list[benchlib.Figure]:
    """Where one physics step of a kinematic loop goes, microseconds: `KinematicSurface.step`'s
    parts (``prepare``: the servos, the cells near the objects posed, the collision mask;
    ``mj_step1``, ``carry``, ``mj_step2``) timed in the step's own order, in one loop, best
    of ``repeats`` x ``steps`` steps (timed apart, each part repeated on one state, the
    parts ran 1.4-1.7x faster than inside the step, from warm caches); then MuJoCo's own
    timers (`TIMERS`) over ``steps`` more steps."""
    physics = loop.env.physics
    m, d, surf = physics.model.ptr, physics.data.ptr, physics.surface
    clock = time.perf_counter
    names = ["prepare (servos, near, pose, collision mask)", "mj_step1", "carry", "mj_step2"]
    best, total, cells = np.full(len(names), np.inf), np.inf, 0
    for _ in range(repeats):
        t = np.zeros(len(names) + 1)
        for _ in range(steps):
            # KinematicSurface.step, a clock reading after each of its parts.
            t0 = clock()
            cells = len(surf.prepare(m, d))
            t1 = clock()
            mujoco.mj_step1(m, d)
            t2 = clock()
            surf.carry(d)
            t3 = clock()
            mujoco.mj_step2(m, d)
            t4 = clock()
            t += np.diff([t0, t1, t2, t3, t4], prepend=t0)
        total = min(total, t.sum() / steps)
        best = np.minimum(best, t[1:] / steps)
    kernel = "compiled" if surf._jit is not None else "numpy"
    names[0] = f"prepare ({kernel}: servos, near, pose of {cells} cells, collision mask)"
    names[2] = f"carry ({kernel}, {d.ncon} contacts)"
    note = f"best of {repeats} x {steps} steps on the loop's state, the parts timed in one loop"
    out = [benchlib.Figure("S(32,32), 100 objects, kinematic: one physics step", 1e6 * total,
                           "us", None, False, f"real-time factor of the step alone "
                           f"{m.opt.timestep / total:.2f}; {note}")]
    out += [benchlib.Figure(f"  of which {what}", 1e6 * t, "us", None, False,
                            f"{100 * t / total:.0f} % of the step")
            for what, t in zip(names, best, strict=True)]
    # MuJoCo's timers: they count only with a clock callback (seconds -> us).
    timers = [getattr(mujoco.mjtTimer, f"mjTIMER_{n}") for n in TIMERS]
    for tm in timers:
        d.timer[tm].duration, d.timer[tm].number = 0.0, 0
    mujoco.set_mjcb_time(lambda: 1e6 * clock())
    try:
        t0 = clock()
        for _ in range(steps):
            surf.step(m, d)
        timed = (clock() - t0) / steps
    finally:
        mujoco.set_mjcb_time(None)
    out += [benchlib.Figure(f"  MuJoCo's {name}", d.timer[tm].duration / steps, "us", None,
                            False, f"{100 * d.timer[tm].duration / steps / (1e6 * timed):.0f} % "
                            f"of the step (timers on, {steps} steps)")
            for name, tm in zip(TIMERS, timers, strict=True)]
    return out


def speed(quick: bool) -> list[benchlib.Figure]:
    base = scenario_mod.load("paper_s56_twin")
    large = grid_scenario(32, base)
    large = large.with_objects(positions=large.objects.positions[:LARGE_OBJECTS])
    repeats = 2 if quick else 5
    # Control steps per chunk: 0.5 s of simulation kinematic, 0.1 s full (31 ms a step).
    per = round(1.0 / base.controller.period)
    big, loops = real_time_factors(
        large, {"kinematic": max(1, per // 2 // (2 if quick else 1)), "full": max(1, per // 10)},
        repeats)
    small, _ = real_time_factors(base, {"kinematic": per, "full": per}, repeats)
    note = (f"closed loop, best of {repeats} interleaved repeats, model build excluded; "
            f"timestep {base.twin.timestep:g} s")
    return [
        benchlib.Figure("S(32,32), 100 objects, kinematic surface: real-time factor",
                        big["kinematic"], "x", 1.0, True, note),
        benchlib.Figure("S(32,32), 100 objects, full mechanism: real-time factor",
                        big["full"], "x", None, True, note + " (context)"),
        benchlib.Figure("S(32,32), 100 objects: kinematic / full speed-up",
                        big["kinematic"] / big["full"], "x", None, True, "same run"),
        benchlib.Figure("S(5,6), 20 objects: kinematic / full speed-up",
                        small["kinematic"] / small["full"], "x", None, True,
                        f"real-time factors {small['kinematic']:.2f} / {small['full']:.2f}; "
                        + note),
    ] + breakdown(loops["kinematic"])


def _arrivals(s: scenario_mod.Scenario) -> np.ndarray:
    a = twin.run(s).summary["arrival_times"]
    return np.array([np.nan if v is None else v for v in a])


def cross_engine(label: str, s: scenario_mod.Scenario) -> benchlib.Figure:
    """Largest |kinematic - full| arrival time of one case, s."""
    full, kin = (_arrivals(with_surface(s, m)) for m in ("full", "kinematic"))
    d = np.abs(kin - full)
    worst = float(np.nanmax(d)) if np.isfinite(d).any() else np.inf
    what = f"{label}: arrival times, largest kinematic - full difference"
    return benchlib.Figure(what, worst, "s", None, False,
                           f"median {np.nanmedian(d):.3g} s; full {np.round(full, 2).tolist()}, "
                           f"kinematic {np.round(kin, 2).tolist()}")


def deviation(quick: bool) -> list[benchlib.Figure]:
    # The closed-form cases (`lsan_mj.twin.one_cell`, tests/test_kinematic_surface.py's).
    out = []
    for shape, mu, tan in (("box", 0.3, 0.5), ("sphere", 0.5, 0.3)):
        kin, textbook = one_cell.slide("kinematic", shape, mu, tan)
        full, _ = one_cell.slide("full", shape, mu, tan)
        out.append(benchlib.Figure(
            f"{shape} on a fixed tilt (tan {tan:g}, mu {mu:g}): kinematic vs textbook",
            100 * abs(kin / textbook - 1), "%", None, False,
            f"full mechanism {100 * abs(full / textbook - 1):.2f} %, kinematic vs full "
            f"{100 * abs(kin / full - 1):.2f} % (distance after 0.8 s)"))
    sink = {m: -1e3 * one_cell.lift(m).min() for m in ("kinematic", "full")}
    bare = -1e3 * one_cell.lift("kinematic", False).min()
    out.append(benchlib.Figure("box on a rising panel (0.4 m, 0.5 s lag): deepest sink below "
                               "its resting height, kinematic", sink["kinematic"], "mm", None,
                               False, f"full mechanism {sink['full']:.2f} mm; without the "
                               f"plates' motion {bare:.1f} mm"))
    if quick:
        return out
    t10 = scenario_mod.load("track10").replace(duration=40.0)
    out.append(cross_engine("track10, one object at x = 19 m",
                            t10.with_objects(positions=[[19.0, 1.0]])))
    out.append(cross_engine("track10, ten objects", t10))
    s56 = scenario_mod.load("paper_s56_twin").replace(duration=30.0)
    out.append(cross_engine("paper_s56_twin, 30 s", s56))
    # The control: the full twin against itself with one object's start moved 1 um (on
    # a pile of colliding objects arrival times are chaotic, bench_twin.py's accuracy).
    moved = s56.objects.positions.copy()
    moved[0, 0] += 1e-6  # m
    full, nudged = (_arrivals(with_surface(x, "full")) for x in (s56, s56.with_objects(
        positions=moved)))
    d = np.abs(nudged - full)
    out.append(benchlib.Figure("paper_s56_twin, 30 s: full twin against itself, object 0 "
                               "moved 1 um: arrival times, largest difference",
                               float(np.nanmax(d)), "s", None, False,
                               f"median {np.nanmedian(d):.3g} s (context: the chaos of the pile)"))
    return out


def figures(quick: bool = False) -> list[benchlib.Figure]:
    """The kinematic surface's figures (`scripts/bench.py`): speed, then deviation."""
    return speed(quick) + deviation(quick)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--quick", action="store_true", help="fewer repeats, no cross-engine runs")
    args = p.parse_args()
    load0 = benchlib.load()
    figs = figures(args.quick)
    print(f"[bench_large] {load0} at the start, {benchlib.load()} at the end")
    print(benchlib.table(figs))


if __name__ == "__main__":
    main()
