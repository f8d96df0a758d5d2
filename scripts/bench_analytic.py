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


def _best_of(fns: dict, repeat: int, cpu: dict | None = None) -> dict:
    """Best wall time of each of ``fns`` (name -> callable), the calls interleaved; the
    best CPU time (`time.process_time`) of each into ``cpu`` when given."""
    best = dict.fromkeys(fns, np.inf)
    for _ in range(repeat):
        for name, fn in fns.items():
            c, t = time.process_time(), time.perf_counter()
            fn()
            best[name] = min(best[name], time.perf_counter() - t)
            if cpu is not None:
                cpu[name] = min(cpu.get(name, np.inf), time.process_time() - c)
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


def _cases(batch: int, law: str, quick: bool):
    """The runs measured: ``(sim, x0, xb, (long, short, batch) durations, nobj, period)``;
    ``sim(x, duration, kernel, **kw)`` is a callable doing one."""
    sc = load("paper_s56").with_controller(name=law)
    lay, period = sc.layout, sc.controller.period
    ctl = controllers.make(sc)
    x0 = sc.objects.positions[None]
    nobj = x0.shape[1]
    rng = np.random.default_rng(0)
    xb = np.stack([random_positions(lay, nobj, rng) for _ in range(batch)])

    def sim(x, duration, k, **kw):
        return lambda: analytic.simulate(lay, ctl, x, reference=sc.reference,
                                         duration=duration, period=period, record=False,
                                         kernel=k, **kw)

    durations = (60.0, 10.0, 5.0) if quick else (600.0, 60.0, 30.0)
    return sim, x0, xb, durations, nobj, period


def _compiled_once(batch: int, law: str, quick: bool) -> dict:
    """Seconds of ``long``, ``short`` (best of 5: it is short) and ``batch`` on the compiled
    path, wall clock, and under ``"cpu"`` the same on the CPU clock (what `_baseline` asks
    of the baseline's tree, in its own process)."""
    sim, x0, xb, durations, _, _ = _cases(batch, law, quick)
    kernel.warm_up()
    out, cpu = {}, {}
    for key, x, d, rep in zip(("long", "short", "batch"), (x0, x0, xb), durations, (1, 5, 1),
                              strict=True):
        one = {}
        out[key] = _best_of({"t": sim(x, d, "numba")}, rep, one)["t"]
        cpu[key] = one["t"]
    return dict(out, cpu=cpu)


_BASELINE = """
import json, sys
sys.path.insert(0, {scripts!r})
import bench_analytic, lsan_mj
out = bench_analytic._compiled_once({batch}, {law!r}, {quick})
print(json.dumps(dict(out, source=lsan_mj.__file__)))
"""


def _baseline(tree: str, *, batch: int, law: str, quick: bool) -> dict:
    """The compiled path's speeds of the code in ``tree`` (another checkout, e.g. main's)
    against this one's, interleaved: each round one run of each case in a fresh process
    on ``tree``'s ``lsan_mj`` (its own numba cache, filled once), then here; the best of
    the rounds. Returns ``{"source", "long", "short", "batch"}`` of the baseline and
    ``"here"`` (the same keys), in steps/s (object-steps/s for the batch), and
    ``"cpu_ratio"``: this tree's CPU time over the baseline's, inverted (the speed-up on
    the CPU clock, which a shared machine's load moves less than the wall clock)."""
    _, x0, xb, durations, _, period = _cases(batch, law, quick)
    cache = os.path.join(tempfile.gettempdir(), "lsan_mj-bench-baseline-cache")
    env = dict(os.environ, PYTHONPATH=os.path.abspath(tree), NUMBA_CACHE_DIR=cache)
    code = _BASELINE.format(scripts=str(Path(__file__).resolve().parent), batch=batch,
                            law=law, quick=quick)
    best = {"there": {}, "here": {}, "cpu_there": {}, "cpu_here": {}}
    for _ in range(1 if quick else 2):
        p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           env=env, check=True, cwd=tree)  # cwd: `-c` puts it on sys.path
        there = json.loads(p.stdout.strip().splitlines()[-1])
        best["source"] = there.pop("source")
        for side, times in (("there", there), ("here", _compiled_once(batch, law, quick))):
            for key, t in times.pop("cpu").items():
                best["cpu_" + side][key] = min(best["cpu_" + side].get(key, np.inf), t)
            for key, t in times.items():
                best[side][key] = min(best[side].get(key, np.inf), t)
    per = {"long": 1, "short": 1, "batch": xb.shape[0] * xb.shape[1]}
    steps = dict(zip(("long", "short", "batch"),
                     (round(d / period) for d in durations), strict=True))
    speed = {side: {k: steps[k] * per[k] / t for k, t in best[side].items()}
             for side in ("there", "here")}
    cpu_ratio = {k: best["cpu_there"][k] / t for k, t in best["cpu_here"].items()
                 if k in best["cpu_there"]}
    return {"source": best["source"], **speed["there"], "here": speed["here"],
            "cpu_ratio": cpu_ratio}


def measure(*, batch: int = 1000, law: str = "wave", quick: bool = False,
            baseline: str | None = None) -> dict:
    """Every measurement of this benchmark, in one run (see the module doc); with
    ``baseline`` (a checkout's folder) also `_baseline`'s speeds of that code."""
    sim, x0, xb, (long_run, short_run, batch_run), nobj, period = _cases(batch, law, quick)
    repeat = 1 if quick else 3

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
    if baseline:
        out["baseline"] = _baseline(baseline, batch=batch, law=law, quick=quick)
    out["load_after"] = benchlib.load()
    return out


BASELINE_ENV = "LSAN_BENCH_BASELINE"
"""Environment variable: a checkout (e.g. main's) whose compiled-path speeds `figures`
also measures against this tree's (`_baseline`), as ``--baseline`` does."""


def figures(quick: bool = False) -> list[benchlib.Figure]:
    """The item's goals as figures (scripts/bench.py), from one `measure` run."""
    return _figures(measure(quick=quick, baseline=os.environ.get(BASELINE_ENV)))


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
    ] + _baseline_figures(m, head)


def _baseline_figures(m: dict, head: str) -> list[benchlib.Figure]:
    """This tree's compiled speeds over the baseline's (`_baseline`), when measured."""
    bl = m.get("baseline")
    if not bl:
        return []
    src = str(Path(bl["source"]).parent.parent)
    cases = (("long", f"one scenario, {m['long']['duration']:.0f} s", "steps/s"),
             ("short", f"one scenario, first {m['short']['duration']:.0f} s", "steps/s"),
             ("batch", f"batch of {m['batch_size']}", "object-steps/s"))
    cpu = bl.get("cpu_ratio", {})
    return [benchlib.Figure(
        f"{head}, {what}: this tree over the baseline ({src})", bl["here"][key] / bl[key],
        "x", None, True, f"{bl['here'][key]:,.0f} against {bl[key]:,.0f} {unit}, best of "
        "rounds interleaved, each in its own process"
        + (f"; on the CPU clock {cpu[key]:.3f} x" if key in cpu else ""))
        for key, what, unit in cases]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--batch", type=int, default=1000, help="scenarios in the batch")
    parser.add_argument("--law", default="wave", choices=["funnel", "distributed", "wave"])
    parser.add_argument("--quick", action="store_true", help="shorter runs, fewer repeats")
    parser.add_argument("--baseline", metavar="DIR", default=os.environ.get(BASELINE_ENV),
                        help="also time the compiled path of the lsan_mj in DIR (another "
                        f"checkout, e.g. main's) against this one's (env {BASELINE_ENV})")
    args = parser.parse_args()
    m = measure(batch=args.batch, law=args.law, quick=args.quick, baseline=args.baseline)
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
