"""Benchmark of the analytic engine (not a test: timings live here, never in tests/).

Measures, in one run, on the compiled kernel (`lsan_mj.kernel`, numba) and on the numpy
engine (its oracle), the two interleaved (best of N repeats each, so a burst of load on the
shared machine hits both):
  * steps per second for one paper S(5,6) scenario of 20 objects at the control period,
    over the whole 600 s run and over its first 60 s (where most events happen);
  * object-steps per second for a batch of 1000 such scenarios (different seeds), 30 s;
  * the cost of one integration piece: a run cut into ``max_step = 1e-6`` pieces, its wall
    time over its pieces;
  * the kernel's first-call compile time (a fresh process, an empty numba cache) and its
    load time from the cache (a second fresh process);
  * beside the engine, a single numpy multiply on arrays of the same size (the scale of
    one numpy call on this machine, measured in the same run).

Goals (issue 15, item 3): >= 25,000 steps/s for one scenario, its first 60 s included;
>= 20 M object-steps/s batched; a piece <= 5 us. `figures` gives them to scripts/bench.py.

    python scripts/bench_analytic.py [--batch 1000] [--law wave] [--quick]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import benchlib  # noqa: E402  (scripts/benchlib.py, beside this file)

from lsan_mj import analytic, controllers, kernel  # noqa: E402
from lsan_mj.scenario import load, random_positions  # noqa: E402

KERNELS = ("numba", "numpy")
PIECE = 1e-6  # s, max_step of the piece measurement (the case)


def _best_of(fns: dict, repeat: int) -> dict:
    """Best wall time of each of ``fns`` (name -> callable), the calls interleaved."""
    best = dict.fromkeys(fns, np.inf)
    for _ in range(repeat):
        for name, fn in fns.items():
            t = time.perf_counter()
            fn()
            best[name] = min(best[name], time.perf_counter() - t)
    return best


def _multiply_time(shape: tuple[int, ...], number: int) -> float:
    """Seconds per ``a * b`` on float64 arrays of ``shape`` (best of 5 batches)."""
    a, b = np.random.default_rng(0).random((2, *shape))
    out = np.empty(shape)

    def loop():
        for _ in range(number):
            np.multiply(a, b, out=out)

    return _best_of({"m": loop}, 5)["m"] / number


_COMPILE = """
import json, time
t = time.perf_counter()
from lsan_mj import kernel
seconds = kernel.warm_up()
print(json.dumps({"warm_up": seconds, "with_import": time.perf_counter() - t}))
"""


def _compile_times() -> tuple[float, float]:
    """``(cold, cached)``: `kernel.warm_up` seconds in a fresh process on an empty numba
    cache, then in a second fresh process on the cache the first wrote."""
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        out = []
        for _ in range(2):
            p = subprocess.run([sys.executable, "-c", _COMPILE], capture_output=True,
                               text=True, env=env, check=True)
            out.append(json.loads(p.stdout)["warm_up"])
    return out[0], out[1]


def measure(*, batch: int = 1000, law: str = "wave", quick: bool = False) -> dict:
    """Every measurement of this benchmark, in one run (see the module doc)."""
    sc = load("paper_s56").with_controller(name=law)
    lay, period = sc.layout, sc.controller.period
    ctl = controllers.make(sc)
    x0 = sc.objects.positions[None]
    nobj = x0.shape[1]
    rng = np.random.default_rng(0)
    xb = np.stack([random_positions(lay, nobj, rng) for _ in range(batch)])
    long_run, short_run, batch_run = (60.0, 10.0, 5.0) if quick else (600.0, 60.0, 30.0)
    repeat = 1 if quick else 3

    def sim(x, duration, k, **kw):
        return lambda: analytic.simulate(lay, ctl, x, reference=sc.reference,
                                         duration=duration, period=period, record=False,
                                         kernel=k, **kw)

    cold, cached = _compile_times()
    kernel.warm_up()  # this process: from the cache, before any timing
    out = {"law": law, "nobj": nobj, "period": period, "batch_size": batch, "compile_s": cold,
           "cache_load_s": cached, "load": benchlib.load()}
    for key, duration, x, rep in (("long", long_run, x0, repeat),
                                  ("short", short_run, x0, repeat + 2),
                                  ("batch", batch_run, xb, max(1, repeat - 1))):
        best = _best_of({k: sim(x, duration, k) for k in KERNELS}, rep)
        steps = round(duration / period)
        per = x.shape[0] * x.shape[1] if key == "batch" else 1  # object-steps, or steps
        out[key] = {"duration": duration, "steps": steps, "repeat": rep,
                    **{k: steps * per / best[k] for k in KERNELS}}  # per second
    # One piece: the numba path over 0.1 s (100,000 pieces), numpy over 0.01 s (it takes
    # some 270 us a piece, docs/benchmarks.md).
    piece = {}
    for k, duration in (("numba", 0.01 if quick else 0.1), ("numpy", 0.002 if quick else 0.01)):
        t = _best_of({k: sim(x0, duration, k, max_step=PIECE)}, 1 if quick else 2)[k]
        piece[k] = t / round(duration / PIECE)
    out["piece"] = piece
    out["multiply_single"] = _multiply_time((nobj, 2), 20000)
    out["multiply_batch"] = _multiply_time(xb.shape, 200 if quick else 2000)
    out["load_after"] = benchlib.load()
    return out


def figures(quick: bool = False) -> list[benchlib.Figure]:
    """The item's goals as figures (scripts/bench.py), from one `measure` run."""
    return _figures(measure(quick=quick))


def _figures(m: dict) -> list[benchlib.Figure]:
    F = benchlib.Figure
    lg, sh, bt, pc = m["long"], m["short"], m["batch"], m["piece"]
    head = f"analytic, paper S(5,6), {m['nobj']} objects, {m['law']} law"
    how = "best of {} interleaved with the numpy path ({:,.0f}/s there: {:.1f}x)"
    return [
        F(f"{head}, one scenario, {lg['duration']:.0f} s", lg["numba"], "steps/s", 25_000,
          True, how.format(lg["repeat"], lg["numpy"], lg["numba"] / lg["numpy"])),
        F(f"{head}, one scenario, first {sh['duration']:.0f} s (event-heavy)", sh["numba"],
          "steps/s", 25_000, True,
          how.format(sh["repeat"], sh["numpy"], sh["numba"] / sh["numpy"])),
        F(f"{head}, batch of {m['batch_size']}, {bt['duration']:.0f} s", bt["numba"] / 1e6,
          "M object-steps/s", 20, True,
          f"best of {bt['repeat']} interleaved with the numpy path ({bt['numpy'] / 1e6:.2f} "
          f"M/s there: {bt['numba'] / bt['numpy']:.1f}x)"),
        F(f"{head}, one integration piece (max_step 1e-6 s)", pc["numba"] * 1e6, "us", 5,
          False, f"numpy path {pc['numpy'] * 1e6:.1f} us: {pc['numpy'] / pc['numba']:.1f}x"),
        F("analytic kernel, first-call compile (fresh process, empty numba cache)",
          m["compile_s"], "s", None, False,
          f"then {m['cache_load_s']:.2f} s from the cache in a fresh process"),
    ]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--batch", type=int, default=1000, help="scenarios in the batch")
    parser.add_argument("--law", default="wave", choices=["funnel", "distributed", "wave"])
    parser.add_argument("--quick", action="store_true", help="shorter runs, fewer repeats")
    args = parser.parse_args()
    m = measure(batch=args.batch, law=args.law, quick=args.quick)
    nobj, period = m["nobj"], m["period"]
    print(f"analytic engine, paper S(5,6), {nobj} objects, {args.law} law, period {period} s"
          f" ({m['load']})")
    ms = m["multiply_single"]
    for key in ("long", "short"):
        r = m[key]
        for k in KERNELS:
            per_step = 1 / r[k]
            print(f"  one scenario, {r['duration']:5.0f} s, {k:5}: {r[k]:10,.0f} steps/s   "
                  f"({per_step * 1e6:6.1f} us/step = {per_step / ms:5.0f} x one multiply of "
                  f"({nobj}, 2), {ms * 1e9:.0f} ns)")
    r, mb = m["batch"], m["multiply_batch"]
    for k in KERNELS:
        per_step = args.batch * nobj / r[k]
        print(f"  batch of {args.batch} x {nobj} objects, {r['duration']:.0f} s, {k:5}: "
              f"{r[k] / 1e6:8.2f} M object-steps/s ({per_step * 1e3:.2f} ms/step = "
              f"{per_step / mb:5.0f} x one multiply of ({args.batch}, {nobj}, 2), "
              f"{mb * 1e6:.1f} us)")
    for k in KERNELS:
        print(f"  one integration piece (max_step {PIECE:g} s), {k:5}: "
              f"{m['piece'][k] * 1e6:8.2f} us")
    print(f"  kernel compile: {m['compile_s']:.1f} s on an empty cache, "
          f"{m['cache_load_s']:.2f} s from the cache (fresh processes)")
    print(benchlib.table(_figures(m)))
    print(f"load before / after: {m['load']} / {m['load_after']}")


if __name__ == "__main__":
    main()
