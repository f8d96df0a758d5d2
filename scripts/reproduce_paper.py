"""Reproduce the paper's simulation study (issue 2, item 7) on the analytic engine.

What it runs (every number in ``docs/reproduction.md`` comes from this script):

1. ``s56``: the paper's S(5,6) experiment (Section "Numerical Simulations"): 20 objects
   at random positions (seeds 0..19, `lsan_mj.scenario.random_positions`), reference
   C[3,1], the funnel, distributed and wave laws on identical initial positions, 600 s,
   ``a = b = 0.5`` and a 0.05 s control period (the paper states neither). Once with the
   parameters as the paper states them in SI (W = L = 2 m, l = 1 m, b = 0.1 1/s,
   g = 9.81 m/s^2) and once with the "cm reading": W = L = 200, l = 100, b = 0.1,
   g = 9.81 taken literally in one length unit, i.e. g = 9.81 cm/s^2 if the lengths are
   cm (the paper writes its lengths in cm; a Simulink model with lengths in cm and
   ``g = 9.81`` would simulate exactly that).
2. ``track``: the 10-cell track (``load("track10")``, one object per cell), same two
   readings, 600 s (the funnel needs more than the scenario's 300 s in the cm reading).
3. ``sweep`` (default on; ``--no-sweep`` skips it): the S(5,6) experiment against the
   damping regime ``Pi = g / (b^2 W)`` (g varied at b = 0.1 1/s, W = 2 m; SI is
   Pi = 490.5, the cm reading Pi = 4.905), against the control period and against the
   split ``a`` (``b = 1 - a``), the last two in both readings.

Why ``Pi``: in eq. ``eom`` the only scales are the time ``1/b`` and the length ``g/b^2``;
with the cell's aspect ``l/W`` fixed, ``b * converged_at`` depends on ``Pi``, ``b T`` and
``a`` only. ``Pi`` is the ratio of the glide length ``g/b^2`` (distance an object coasts
at a slope's terminal speed) to the cell size.

Outputs (atomic writes): ``docs/reproduction.md``, ``docs/reproduction.json`` and the
figures ``docs/fig_s56_positions.png``, ``docs/fig_s56_positions_cm.png``,
``docs/fig_track.png``, ``docs/fig_track_cm.png``, ``docs/fig_sweep.png``.

Usage: ``python scripts/reproduce_paper.py [--out docs] [--jobs 2] [--seeds 20]
[--no-sweep]``. About 4 minutes on 2 busy cores with the sweep, under 1 without.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

# One BLAS thread per worker process: the work is many small numpy ops, parallel over jobs.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402
from reproduce_common import (  # noqa: E402
    B_F,
    DURATION,
    FIG_STRIDE,
    LAW_CLASSES,
    LAWS,
    PAPER,
    PERIOD,
    PERIOD_GRID,
    PI_GRID,
    PI_SI,
    READINGS,
    SPLIT,
    SPLIT_GRID,
    base_scenario,
    paper_distance,
)
from reproduce_figures import fig_s56, fig_sweep, fig_track, track_speeds  # noqa: E402
from reproduce_report import fmt, write_report  # noqa: E402
from tqdm import tqdm  # noqa: E402

from lsan_mj import analytic  # noqa: E402
from lsan_mj import scenario as scenario_mod  # noqa: E402
from lsan_mj.io import write_json  # noqa: E402
from lsan_mj.layout import Layout  # noqa: E402

# --------------------------------------------------------------------------------------
# Simulation tasks (run in worker processes)


def scaled_layout(layout: Layout, scale: float) -> Layout:
    """The same surface with every length multiplied by ``scale``."""
    w, l_ = layout.cell_size
    return Layout(layout.mask, cell_size=(w * scale, l_ * scale), stroke=layout.stroke * scale)


def initial_positions(scenario: str, seeds: tuple[int, ...] | None) -> np.ndarray:
    """``(B, N, 2)`` initial positions in metres: random per seed, or the scenario's own."""
    sc = base_scenario(scenario)
    if seeds is None:
        return sc.objects.positions[None]
    n = len(sc.objects.positions)
    return np.stack([scenario_mod.random_positions(sc.layout, n, np.random.default_rng(s))
                     for s in seeds])


def run_task(task: dict) -> dict:
    """One batched `analytic.simulate` call: one law, every seed of ``task``."""
    sc = base_scenario(task["scenario"])
    scale = task["scale"]
    layout = scaled_layout(sc.layout, scale)
    a = task["a"]
    law = LAW_CLASSES[task["law"]](layout=layout, reference=sc.reference, a=a, b=1.0 - a)
    positions = initial_positions(task["scenario"], task["seeds"]) * scale
    start = time.perf_counter()
    out = analytic.simulate(
        layout, law, positions, reference=sc.reference, duration=task["duration"],
        period=task["period"], gravity=task["gravity"], viscous_friction=B_F,
        record=task["record"],
    )
    res = {
        "key": task["key"],
        "converged_at": _nan_to_none(out.converged_at()),
        "first_all_inside": _nan_to_none(out.arrivals.first_all_inside),
        "arrival_times": [out.arrivals.summary(b)["arrival_times"]
                          for b in range(positions.shape[0])],
        "events": out.events,
        "event_overflows": out.event_overflows,
        "wall_time": time.perf_counter() - start,
    }
    if task["record"]:
        stride = task["stride"]
        res["time"] = out.time[::stride]
        res["positions"] = out.positions[0, ::stride] / scale  # metres
        res["velocities"] = out.velocities[0, ::stride] / scale  # m/s
        res["peak_speed"] = (np.linalg.norm(out.velocities[0], axis=-1).max(0) / scale).tolist()
    return res


def _nan_to_none(a: np.ndarray) -> list:
    return [None if not np.isfinite(x) else float(x) for x in a]


def build_tasks(seeds: tuple[int, ...], sweep: bool) -> list[dict]:
    tasks = []

    def add(key, *, scenario="paper_s56", reading="si", gravity=None, a=SPLIT, period=PERIOD,
            law, record=False, stride=1, task_seeds=seeds):
        scale, g, _ = READINGS[reading]
        tasks.append(dict(key=key, scenario=scenario, scale=scale,
                          gravity=g if gravity is None else gravity, a=a, period=period,
                          duration=DURATION, law=law, record=record, stride=stride,
                          seeds=task_seeds))

    for reading in READINGS:
        for law in LAWS:
            add(("s56", reading, law), reading=reading, law=law)
            add(("s56_fig", reading, law), reading=reading, law=law, record=True,
                stride=FIG_STRIDE, task_seeds=(seeds[0],))
            # One row: all the stroke along x (track10.toml, a = 1).
            add(("track", reading, law), scenario="track10", reading=reading, law=law,
                a=1.0, record=True, task_seeds=None)
    if sweep:
        w = base_scenario("paper_s56").layout.width
        for pi in PI_GRID:
            if pi == PI_SI:  # g = 9.81 m/s^2: the main SI run
                continue
            for law in LAWS:
                add(("pi", pi, law), gravity=pi * B_F**2 * w, law=law)
        for reading in READINGS:
            for period in PERIOD_GRID:
                if period != PERIOD:  # the main run is that point
                    for law in LAWS:
                        add(("period", reading, period, law), reading=reading, period=period,
                            law=law)
            for a in SPLIT_GRID:
                if a != SPLIT:
                    for law in LAWS:
                        add(("split", reading, a, law), reading=reading, a=a, law=law)
    # Longest first (short periods cost most), so two workers finish together.
    tasks.sort(key=lambda t: -(t["duration"] / t["period"]) * (len(t["seeds"] or (1,))))
    return tasks


# --------------------------------------------------------------------------------------
# Statistics


def stats(values) -> dict:
    """median, min, max over seeds (s) and how many converged within the run."""
    v = np.array([np.nan if x is None else x for x in values], float)
    ok = v[np.isfinite(v)]
    if ok.size == 0:
        return {"median": None, "min": None, "max": None, "converged": 0, "runs": v.size}
    # A run that never converged counts as slower than any that did (median over all).
    med = float(np.median(np.where(np.isfinite(v), v, np.inf)))
    return {"median": med if math.isfinite(med) else None, "min": float(ok.min()),
            "max": float(ok.max()), "converged": int(ok.size), "runs": int(v.size)}


def law_table(results: dict, prefix: tuple) -> dict:
    """Per-law stats of ``results[prefix + (law,)]``, ratios to the funnel, paired wins."""
    conv = {law: np.array([np.nan if x is None else x
                           for x in results[prefix + (law,)]["converged_at"]], float)
            for law in LAWS}
    table = {}
    funnel = conv["funnel"]
    for law in LAWS:
        s = stats(conv[law])
        fm = stats(funnel)["median"]
        s["ratio_to_funnel"] = (s["median"] / fm) if (s["median"] and fm) else None
        # Paired comparison on identical initial positions; a non-converged run is slowest.
        c = np.where(np.isfinite(conv[law]), conv[law], np.inf)
        f = np.where(np.isfinite(funnel), funnel, np.inf)
        s["faster_than_funnel"] = int((c < f).sum())
        s["seed0"] = None if not np.isfinite(conv[law][0]) else float(conv[law][0])
        table[law] = s
    return table



# --------------------------------------------------------------------------------------


def summarize(results: dict, seeds, sweep: bool, jobs: int) -> dict:
    summary: dict = {"seeds": list(seeds), "jobs": jobs, "paper": PAPER,
                     "parameters": {"b_f": B_F, "duration": DURATION, "period": PERIOD,
                                    "a": SPLIT, "readings": {k: {"length_scale": v[0],
                                                                 "gravity": v[1],
                                                                 "label": v[2]}
                                                             for k, v in READINGS.items()}},
                     "s56": {}, "track": {}}
    for reading in READINGS:
        summary["s56"][reading] = law_table(results, ("s56", reading))
        summary["s56"][reading]["runs"] = {
            law: {"converged_at": results[("s56", reading, law)]["converged_at"],
                  "first_all_inside": results[("s56", reading, law)]["first_all_inside"]}
            for law in LAWS}
        tr = {"speeds": track_speeds(reading)}
        f_conv = results[("track", reading, "funnel")]["converged_at"][0]
        for law in LAWS:
            r = results[("track", reading, law)]
            conv = r["converged_at"][0]
            arr = [a for a in r["arrival_times"][0] if a is not None and a > 0]
            tr[law] = {"converged_at": conv,
                       "ratio_to_funnel": conv / f_conv if conv and f_conv else None,
                       "arrival_times": r["arrival_times"][0],
                       "arrival_spread": (max(arr) - min(arr)) if arr else None,
                       "peak_speed": max(r["peak_speed"]),
                       "peak_speed_per_object": r["peak_speed"]}
        summary["track"][reading] = tr
    # Strip the per-run lists out of the law tables used for formatting.
    for reading in READINGS:
        runs = summary["s56"][reading].pop("runs")
        summary["s56"][reading + "_runs"] = runs
    if sweep:
        w = base_scenario("paper_s56").layout.width
        summary["pi"] = [{"pi": pi, "gravity": pi * B_F**2 * w,
                          "table": law_table(results, ("s56", "si") if pi == PI_SI
                                             else ("pi", pi))} for pi in PI_GRID]
        # The cm reading and Pi = 4.905 in metres are the same experiment (scaling).
        a = np.array([results[("pi", 4.905, law)]["converged_at"] for law in LAWS], float)
        b = np.array([results[("s56", "cm", law)]["converged_at"] for law in LAWS], float)
        summary["cm_equivalence"] = float(np.nanmax(np.abs(a - b)))
        for key, grid, default in (("period", PERIOD_GRID, PERIOD), ("split", SPLIT_GRID, SPLIT)):
            summary[key] = {}
            for reading in READINGS:
                rows = []
                for x in grid:
                    prefix = ("s56", reading) if x == default else (key, reading, x)
                    rows.append({"x": x, "table": law_table(results, prefix)})
                summary[key][reading] = rows
        # The main cm run first, so that equal distances name it rather than a sweep copy.
        candidates = [(f"cm reading, a = {SPLIT:g}, T = {PERIOD:g} s", summary["s56"]["cm"])]
        candidates += [(f"Pi = {r['pi']:g} (a = 0.5, T = 0.05 s)", r["table"])
                       for r in summary["pi"]]
        for key, name in (("period", "T = {x:g} s, a = 0.5"), ("split", "a = {x:g}, T = 0.05 s")):
            for reading in READINGS:
                for r in summary[key][reading]:
                    candidates.append((f"{READINGS[reading][2].split(':')[0]}, "
                                       + name.format(x=r["x"]), r["table"]))
        scored = [(paper_distance(t), w, t) for w, t in candidates if paper_distance(t) is not None]
        d, where, table = min(scored, key=lambda s: round(s[0], 3))
        summary["closest"] = {"where": where, "distance": d, "table": table}
    return summary


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        description="Reproduce the paper's simulation study (S(5,6) with 20 objects and the "
                    "10-cell track) on the analytic engine, with the damping-regime, "
                    "control-period and split sweeps; writes docs/reproduction.md, "
                    "docs/reproduction.json and the figures.")
    ap.add_argument("--out", type=Path, default=Path(__file__).resolve().parent.parent / "docs",
                    help="output folder (default: the repository's docs/)")
    ap.add_argument("--seeds", type=int, default=20,
                    help="number of random initial configurations, seeds 0..N-1 (default 20)")
    ap.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1),
                    help="worker processes (default: min(2, CPUs))")
    ap.add_argument("--no-sweep", dest="sweep", action="store_false",
                    help="skip the damping / period / split sweeps (under a minute instead of "
                         "about four on 2 cores)")
    args = ap.parse_args(argv)
    if args.seeds < 1:
        ap.error(f"--seeds must be at least 1, got {args.seeds}")
    if args.jobs < 1:
        ap.error(f"--jobs must be at least 1, got {args.jobs}")
    seeds = tuple(range(args.seeds))
    tasks = build_tasks(seeds, args.sweep)
    start = time.perf_counter()
    results = {}
    with tqdm(total=len(tasks), unit="run", desc="simulate", file=sys.stderr) as bar:
        if args.jobs == 1:
            for t in tasks:
                r = run_task(t)
                results[r["key"]] = r
                bar.update()
        else:
            with ProcessPoolExecutor(args.jobs) as pool:
                for fut in as_completed([pool.submit(run_task, t) for t in tasks]):
                    r = fut.result()
                    results[r["key"]] = r
                    bar.update()
    sim_wall = time.perf_counter() - start
    overflows = sum(r["event_overflows"] for r in results.values())
    summary = summarize(results, seeds, args.sweep, args.jobs)
    summary["event_overflows"] = overflows
    summary["simulated_object_seconds"] = float(sum(
        DURATION * len(t["seeds"] or (1,)) * (20 if t["scenario"] == "paper_s56" else 10)
        for t in tasks))
    out = args.out
    fig_s56(results, "si", seeds[0], out / "fig_s56_positions.png")
    fig_s56(results, "cm", seeds[0], out / "fig_s56_positions_cm.png")
    fig_track(results, "si", out / "fig_track.png")
    fig_track(results, "cm", out / "fig_track_cm.png")
    if args.sweep:
        fig_sweep(summary, out / "fig_sweep.png")
    wall = time.perf_counter() - start
    summary["wall_time"] = wall
    summary["simulation_wall_time"] = sim_wall
    summary["platform"] = {"python": platform.python_version(), "numpy": np.__version__,
                           "cpus": os.cpu_count()}
    write_json(out / "reproduction.json", summary)
    write_report(summary, out, args, wall)
    print(f"wrote {out / 'reproduction.md'} ({wall:.0f} s, {len(tasks)} simulate calls, "
          f"{overflows} event overflows)")
    for reading in READINGS:
        t = summary["s56"][reading]
        print(f"S(5,6) {reading}: " + ", ".join(
            f"{law} {fmt(t[law]['median'])} s" for law in ("wave", "distributed", "funnel")))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
