"""Every benchmark figure beside its goal, from one run (issue 15, item 5).

Imports each benchmark script of ``scripts/`` that reports figures, calls its
``figures(quick)`` (`scripts/benchlib.py`), and prints one Markdown table (the form of
docs/benchmarks.md) with the machine's load before and after. Timings are noisy on a
shared machine: the goals are mostly ratios measured within the same run.

    python scripts/bench.py                 # every benchmark (about 10 min on 2 cores)
    python scripts/bench.py twin render     # only these (names below)
    python scripts/bench.py --quick         # shorter measurements, a smoke run
"""
from __future__ import annotations

import argparse
import importlib
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")  # scripts may set it; the library never does
sys.path.insert(0, str(Path(__file__).resolve().parent))

import benchlib  # noqa: E402

BENCHMARKS = {  # name -> the script's module under scripts/
    "twin": "bench_twin",
    "large": "bench_large",
    "batch": "bench_sweep",
    "analytic": "bench_analytic",
    "render": "bench_render",
}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("names", nargs="*", metavar="NAME",
                    help=f"benchmarks to run (default all): {', '.join(BENCHMARKS)}")
    ap.add_argument("--quick", action="store_true", help="shorter measurements (smoke run)")
    args = ap.parse_args()
    unknown = [n for n in args.names if n not in BENCHMARKS]
    if unknown:
        ap.error(f"unknown benchmark {unknown[0]!r}; allowed: {', '.join(BENCHMARKS)}")
    figures: list[benchlib.Figure] = []
    print(f"start: {benchlib.load()}", flush=True)
    for name in args.names or list(BENCHMARKS):
        t0 = time.perf_counter()
        module = importlib.import_module(BENCHMARKS[name])
        got = module.figures(quick=args.quick)
        print(f"[{name}] {len(got)} figures in {time.perf_counter() - t0:.0f} s; "
              f"{benchlib.load()}", file=sys.stderr, flush=True)
        figures += got
    print(benchlib.table(figures))
    print(f"end: {benchlib.load()}")
    goals = [f for f in figures if f.goal is not None]
    missed = [f.what for f in goals if not f.met]
    print(f"{len(goals) - len(missed)} of {len(goals)} goals met"
          + (f"; not met: {'; '.join(missed)}" if missed else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
