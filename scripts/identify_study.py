"""Coverage, starts and speed of `lsan identify` (docs/identify.md, "Measured").

    python scripts/identify_study.py coverage [--logs 20]   # seeded twin logs, two starts each
    python scripts/identify_study.py folds                  # a box crossing a fold
    python scripts/identify_study.py timing                 # a 20 s log of 3 boxes

``coverage``: each log is a twin run of one box sliding down a long cell (tan 0.1) with
its own true mu, b_f, tau, start point and tracker noise seed (1 mm), fitted from a start
above the truth (x 1.4) and one below (x 0.7); a row per fit: the estimates, their 95 %
intervals, and whether each holds the truth. ``folds``: the same across a fold between two
cells. ``timing``: the CPU and wall time of one fit of a 20 s log of 3 boxes on S(3,2).
Prints markdown; with ``--json FILE`` writes the rows too.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from lsan_mj import scenario as sc
from lsan_mj.validate import identify

SLIDE = """
[scenario]
name = "study_slide"
[surface]
columns = {columns}
rows = 1
cell = [{cell}, 0.3]
stroke = 0.1
[reference]
cell = [1, 1]
[controller]
name = "funnel"
a = 1.0
period = 0.05
[objects]
positions = [[{x0}, 0.15]]
shape = "box"
size = 0.03
mass = 0.2
friction = {mu}
viscous_friction = {b}
[actuators]
time_constant = {tau}
[tracker]
noise = 0.001
seed = {seed}
[twin]
timestep = 0.005
[run]
duration = {duration}
"""
THREE = """
[scenario]
name = "study_three"
[surface]
columns = 3
rows = 2
cell = [0.4, 0.4]
stroke = 0.1
[reference]
cell = [2, 1]
[controller]
name = "wave"
period = 0.05
[objects]
positions = [[0.2, 0.6], [1.0, 0.6], [0.6, 0.2]]
shape = "box"
size = 0.03
mass = 0.2
friction = 0.23
viscous_friction = 0.1
[actuators]
time_constant = 0.37
[tracker]
noise = 0.001
[run]
duration = 20.0
"""
NAMES = ("friction", "viscous_friction", "time_constant")


def _log(scenario, path):
    identify.synthetic_log(scenario, path)
    return path


def _fit(scenario, path, truth, factor):
    start = identify.with_parameters(scenario, {k: v * factor for k, v in truth.items()})
    t0, w0 = time.process_time(), time.perf_counter()
    res = identify.identify(start, identify.read_log(path, start))
    row = {"start": factor, "cpu_s": time.process_time() - t0,
           "wall_s": time.perf_counter() - w0, "rollouts": res.rollouts,
           "start_from": res.start_from, "rms_position": res.rms_position}
    for k in NAMES:
        e = res.estimates[k]
        row[k] = {"true": truth[k], "value": e.value, "interval": e.interval,
                  "covered": e.interval is not None and abs(e.value - truth[k]) <= e.interval,
                  "unidentifiable": e.unidentifiable}
    return row


def _table(rows):
    lines = ["| log | start | mu (true) | mu | b_f (true) | b_f | tau (true) | tau | rollouts "
             "| cpu s |", "|" + " --- |" * 10]
    for r in rows:
        cells = [str(r["log"]), f"x {r['start']:g}"]
        for k in NAMES:
            e = r[k]
            ci = "unidentifiable" if e["interval"] is None else f"+/- {e['interval']:.2g}"
            mark = "" if e["covered"] or e["interval"] is None else " **miss**"
            cells += [f"{e['true']:.4g}", f"{e['value']:.4g} {ci}{mark}"]
        cells += [str(r["rollouts"]), f"{r['cpu_s']:.1f}"]
        lines.append("| " + " | ".join(cells) + " |")
    n = len(rows)
    cover = {k: sum(r[k]["covered"] for r in rows) for k in NAMES}
    shown = {k: sum(r[k]["interval"] is not None for r in rows) for k in NAMES}  # reported
    within = sum(abs(r["friction"]["value"] / r["friction"]["true"] - 1) <= 0.05 for r in rows)
    lines.append("")
    lines.append(f"coverage of the reported 95 % intervals over {n} fits: mu "
                 f"{cover['friction']}/{shown['friction']}, b_f {cover['viscous_friction']}/"
                 f"{shown['viscous_friction']}, tau {cover['time_constant']}/"
                 f"{shown['time_constant']}; mu within 5 %: {within}/{n}")
    return "\n".join(lines)


def coverage(n_logs: int, tmp: str) -> list[dict]:
    rng = np.random.default_rng(2026)
    rows = []
    for i in range(n_logs):
        truth = {"friction": float(rng.uniform(0.03, 0.07)),
                 "viscous_friction": float(rng.uniform(0.4, 1.5)),
                 "time_constant": float(rng.uniform(0.2, 0.45))}
        s = sc.parse(SLIDE.format(columns=2, cell=1.0, x0=float(rng.uniform(1.7, 1.9)),
                                  mu=truth["friction"], b=truth["viscous_friction"],
                                  tau=truth["time_constant"], seed=i, duration=1.5))
        path = _log(s, f"{tmp}/cov{i}.csv")
        for factor in (1.4, 0.7):
            rows.append({"log": i, **_fit(s, path, truth, factor)})
            print(_table(rows[-1:]).splitlines()[-3], flush=True)
    return rows


def folds(tmp: str) -> list[dict]:
    # Two 0.5 m cells, the box starts on the far one and slides across the fold.
    truth = {"friction": 0.05, "viscous_friction": 1.0, "time_constant": 0.3}
    s = sc.parse(SLIDE.format(columns=3, cell=0.5, x0=1.35, mu=0.05, b=1.0, tau=0.3, seed=0,
                              duration=3.0))
    path = _log(s, f"{tmp}/folds.csv")
    return [{"log": "folds", **_fit(s, path, truth, f)} for f in (1.4, 0.7)]


def timing(tmp: str) -> list[dict]:
    s = sc.parse(THREE)
    path = _log(s, f"{tmp}/three.csv")
    truth = {"friction": 0.23, "viscous_friction": 0.1, "time_constant": 0.37}
    return [{"log": "three", **_fit(s, path, truth, f)} for f in (1.4, 0.7)]


def main() -> None:
    import tempfile

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("what", choices=["coverage", "folds", "timing"])
    ap.add_argument("--logs", type=int, default=20)
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        rows = (coverage(args.logs, tmp) if args.what == "coverage"
                else folds(tmp) if args.what == "folds" else timing(tmp))
    print(_table(rows))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=2)


if __name__ == "__main__":
    main()
