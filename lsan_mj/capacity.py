"""``lsan capacity``: how many objects per minute a surface and a law can take.

Each point of the sweep is one run of a scenario with a ``[feed]`` (`lsan_mj.feed`) at one
feed rate under one law, on the sweep runner every sweep command shares
(`lsan_mj.validate.sweep`: joblib or Dask, resumable ``results.jsonl``, progress bar).

Definitions (every record and the README use these):

* the *feed window* is ``[0, T]``, ``T = min([feed] until, [run] duration)``;
* ``n(t)``: objects in the system at the control instants: due by the feed's schedule
  (``k / R``) and not yet out through the exit or lost (`lsan_mj.feed.on_surface_counts`);
  that is those on the surface plus those the twin holds back at a taken inlet;
* a run is *bounded* when the mean of ``n`` over the last third of the feed window,
  ``[2T/3, T]``, exceeds its mean ``n_mid`` over the middle third, ``[T/3, 2T/3]``, by at
  most ``max(BOUND_SLACK, BOUND_SHARE * n_mid)`` objects. A queue that grows at ``R - C``
  objects/s (feed rate R above the law's capacity C) from empty has ``n_mid = (R - C) T / 2``
  and raises the mean by ``(R - C) T / 3``, two thirds of it: it fails whenever that is
  more than two objects (with T = 90 s, a surplus of 0.067 objects/s); a stationary load,
  however large, passes, and so does one whose count wanders by a quarter;
* ``throughput``: objects out through the exit per minute over the last two thirds of the
  feed window (the first third fills the surface), ``[T/3, T]``;
* the verdict needs the surface filled by the middle third: ``filled`` says that the 95th
  percentile of the time on the surface is at most T/3 (choose ``until`` at least three
  times the longest transit; a stationary load still filling up reads as growth);
* a law's *saturation throughput*: the throughput of its highest swept feed rate whose run
  is bounded, with every lower swept rate bounded too (``None`` if its lowest rate is
  already unbounded).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from lsan_mj import limits
from lsan_mj import scenario as sc
from lsan_mj.errors import UserError
from lsan_mj.laws import is_spec, prepare

__all__ = ["BOUND_SLACK", "ENGINES", "capacity_task", "record_of", "run_command",
           "saturation", "throughput_figure"]

BOUND_SLACK = 2.0
"""Objects: how much the mean count may rise from the middle to the last third of the feed
window for a run to count as bounded (two objects: the count is an integer that steps up
at every spawn and down at every exit, and a law whose transit time varies makes it
wander; the path law on feed_s33 wandered by 1.02 objects at 30 objects/min under an
earlier, narrower exit opening)."""
BOUND_SHARE = 0.25
"""Share of the middle third's mean count it may also rise by (a law whose transit time
varies with the load makes the count wander; a queue from empty rises by 2/3)."""
ENGINES = ("analytic", "mujoco")


def record_of(summary: dict, time: np.ndarray, window: float, scheduled=None) -> dict:
    """A sweep record from a run's summary (`lsan_mj.feed.feed_summary` keys) and its
    control instants ``time``; ``window`` is the feed window T, s; ``scheduled`` the
    feed's planned spawn times (`lsan_mj.feed.pool`; default the actual ones)."""
    from lsan_mj.feed import on_surface_counts

    actual = np.array([np.nan if v is None else v for v in summary["spawn_times"]], float)
    s = actual if scheduled is None else np.asarray(scheduled, float)
    e = np.array([np.nan if v is None else v for v in summary["exit_times"]], float)
    lost = np.full(len(s), np.nan)
    for item in summary.get("lost_objects", []):
        lost[item["object"]] = item["time"]
    t = np.asarray(time, float)
    n = on_surface_counts(t, s, e, lost)
    third = window / 3

    def mean(a, b):
        sel = (t >= a) & (t <= b)
        return float(n[sel].mean()) if sel.any() else float("nan")

    middle, last = mean(third, 2 * third), mean(2 * third, window)
    out = ((e > third) & (e <= window)).sum()
    tos = summary["time_on_surface"]
    return {
        "spawned": summary["spawned"], "delivered": summary["delivered"],
        "lost": summary["lost"], "stalled": summary["stalled"],
        "max_on_surface": summary["max_on_surface"],
        "mean_on_surface_middle": middle, "mean_on_surface_last": last,
        "bounded": bool(last <= middle + max(BOUND_SLACK, BOUND_SHARE * middle)),
        "max_spawn_delay": float(np.nanmax(actual - s, initial=0.0)),
        # The verdict needs the surface filled by the middle third: every delivered object
        # spent at most T/3 on it (else a stationary load still rising reads as growth).
        "filled": bool(tos is not None and tos["p95"] <= third),
        "throughput": float(out / (2 * third / 60.0)),
        "time_on_surface_median": None if tos is None else tos["median"],
        "time_on_surface_p95": None if tos is None else tos["p95"],
    }


def capacity_task(scenario_text: str, engine: str, points: list[dict], nthread: int
                  ) -> list[dict]:
    """Task function of `run_command` (module level: pickled to the workers): one run per
    point ``{"law", "rate"}``; the twin's runs as one batched closed loop on ``nthread``
    threads (`lsan_mj.twin.batch_loop`: the points of one feed rate, whose pools have
    the same number of objects, share a batch)."""
    from lsan_mj.errors import TwinDivergence
    from lsan_mj.feed import pool

    base = sc.parse(scenario_text, source="capacity")
    runs = [_point(base, p) for p in points]
    if engine == "analytic":
        from lsan_mj import analytic

        results = [analytic.run(s, controller=ctl) for s, ctl in runs]
    else:
        from lsan_mj.twin.batch_loop import run_batch

        results = run_batch([s for s, _ in runs], controllers=[c for _, c in runs],
                            nthread=nthread)
    records = []
    for (s, _), res in zip(runs, results, strict=True):
        if isinstance(res, TwinDivergence):
            records.append({"status": "diverged", "error": str(res)})
            continue
        if isinstance(res, Exception):
            records.append({"status": "error", "error": f"{type(res).__name__}: {res}"})
            continue
        records.append(record_of(res.summary, res.trajectory.time,
                                 min(s.feed.until, s.duration), scheduled=pool(s)[0]))
    return records


def saturation(records: Sequence[dict]) -> dict[str, dict]:
    """Per law: ``{"rate": objects/s, "throughput": objects/min}`` at its saturation (module
    doc), or None values when even its lowest swept rate is unbounded."""
    out: dict[str, dict] = {}
    for law in dict.fromkeys(r["law"] for r in records):
        best = None
        for r in sorted((r for r in records if r["law"] == law and r["status"] == "ok"),
                        key=lambda r: r["rate"]):
            if not r["bounded"]:
                break
            best = r
        out[law] = {"rate": None if best is None else best["rate"],
                    "throughput": None if best is None else best["throughput"]}
    return out


def throughput_figure(records: Sequence[dict], sat: dict[str, dict], title: str):
    """Throughput against feed rate per law (objects/min both), the line y = x (every fed
    object leaves) and each law's saturation point."""
    from lsan_mj import plots

    fig, ax = plots.subplots(figsize=(6.4, 4.4))
    rates = [r["rate"] * 60 for r in records]
    top = max(rates, default=1.0)
    ax.plot([0, top], [0, top], color="0.6", ls="--", lw=1, label="throughput = feed rate")
    for law, s in sat.items():
        rs = sorted((r for r in records if r["law"] == law and r["status"] == "ok"),
                    key=lambda r: r["rate"])
        x = [r["rate"] * 60 for r in rs]
        line, = ax.plot(x, [r["throughput"] for r in rs], marker="o", label=law)
        unb = [r for r in rs if not r["bounded"]]
        ax.plot([r["rate"] * 60 for r in unb], [r["throughput"] for r in unb], "x",
                color=line.get_color(), ms=9)
        if s["rate"] is not None:
            ax.plot([s["rate"] * 60], [s["throughput"]], "*", ms=14, color=line.get_color())
    ax.set_xlabel("feed rate (objects/min)")
    ax.set_ylabel("throughput (objects/min)")
    ax.set_title(title + "\n(x: surface count grows; *: saturation throughput)", fontsize=9)
    ax.set_xlim(0, top * 1.05)
    ax.set_ylim(0, None)
    ax.grid(alpha=0.3)
    plots.legend(ax, fontsize=8)
    return fig


CAPACITY_FIELDS = ("spawned", "delivered", "throughput", "bounded", "filled",
                   "mean_on_surface_middle", "mean_on_surface_last", "max_on_surface",
                   "time_on_surface_median", "time_on_surface_p95")
"""What every ``ok`` capacity record holds (a resume refuses a record without them)."""


def _point(scenario: sc.Scenario, p: dict) -> tuple[sc.Scenario, str | None]:
    """``(scenario, controller)`` of point ``p``: its feed rate set; a registry law as the
    scenario's ``[controller] name`` (controller None), a spec (module:ATTR, file.py:ATTR)
    as the controller."""
    own = is_spec(p["law"])
    changes = {"feed": {"rate": p["rate"]}} | ({} if own else
                                               {"controller": {"name": p["law"]}})
    return sc.override(scenario, changes, source="capacity"), p["law"] if own else None


def _check_point(scenario: sc.Scenario, engine: str, p: dict) -> None:
    """The run of point ``p`` within `lsan_mj.limits`, else one `UserError` (the sweep is
    checked whole before its first task)."""
    s, _ = _point(scenario, p)
    try:
        limits.check_run(s, engine)
    except limits.OutOfBounds as e:
        raise UserError(f"{p['law']} at {p['rate']:g} objects/s: {e}") from None
    if engine == "mujoco":
        from lsan_mj import twin

        twin.check_scenario(s)  # a ScenarioError line


def run_command(scenario: sc.Scenario, out, *, rates: Sequence[float],
                laws: Sequence[str] | None = None, engine: str = "analytic",
                window: float | None = None, **runner) -> dict:
    """``lsan capacity``: sweep ``rates`` (objects/s) x ``laws`` through
    `lsan_mj.validate.sweep.run_sweep`; write ``capacity.csv``, ``capacity.md``,
    ``capacity.png`` and ``summary.json`` into ``out``; return the summary. ``window``
    (s) sets both ``[feed] until`` and ``[run] duration``."""
    from lsan_mj import plots
    from lsan_mj.io import write_json
    from lsan_mj.validate import checks, tables
    from lsan_mj.validate.sweep import run_sweep

    if scenario.feed is None:
        raise UserError(f"{scenario.name}: has no [feed]; lsan capacity sweeps the feed "
                        "rate of a scenario with one ([feed] rate, inlets, until)")
    if scenario.exit is None:
        raise UserError(f"{scenario.name}: has no [reference] exit; throughput counts "
                        "objects out through an exit")
    if window is not None:
        checks.numbers("--window", [window], lo=0.0, hi=limits.MAX_DURATION, lo_open=True,
                       unit="s")
        try:
            scenario = sc.override(scenario, {"feed": {"until": window},
                                              "run": {"duration": window}},
                                   source="--window")
        except sc.ScenarioError as e:
            raise UserError(str(e)) from None
    checks.numbers("--rates", rates, lo=0.0, hi=1e3, lo_open=True, unit="objects/s")
    laws = list(laws) if laws is not None else [scenario.controller.name]
    checks.nonempty("--laws", laws)
    named = [law for law in laws if not is_spec(law)]
    if named:
        checks.choices("--laws", named, tuple(c for c in sc.CONTROLLERS if c != "single-cell"))
    for law in laws:
        if is_spec(law):
            prepare(scenario, law)  # a controller that cannot load: before any work
    checks.choices("--engine", [engine], ENGINES)
    window = min(scenario.feed.until, scenario.duration)
    if window < 3 * scenario.controller.period:  # each third needs a control instant
        raise UserError(f"feed window {window:g} s: at least 3 control periods "
                        f"({3 * scenario.controller.period:g} s), a control instant in each "
                        "third it is judged by")
    for r in rates:
        if math.ceil(window * r) > limits.MAX_OBJECTS:
            raise UserError(f"--rates {r:g}: feeds {math.ceil(window * r)} objects in "
                            f"{window:g} s; at most {limits.MAX_OBJECTS:,} per run")
    out = Path(out)
    points = [{"law": law, "rate": float(r)} for law in laws for r in rates]
    settings = {"command": "capacity", "scenario": scenario.to_toml(), "engine": engine,
                "bound_slack": BOUND_SLACK, "bound_share": BOUND_SHARE}
    records = run_sweep(functools.partial(capacity_task, scenario.to_toml(), engine), points,
                        # The twin batches a rate's runs (one pool size); analytic: a law's.
                        out, settings=settings, desc="capacity",
                        group=(lambda p: p["rate"]) if engine == "mujoco" else (
                            lambda p: p["law"]),
                        check=functools.partial(_check_point, scenario, engine),
                        fields=CAPACITY_FIELDS, **runner)
    records.sort(key=lambda r: (laws.index(r["law"]), r["rate"]))
    sat = saturation(records)
    columns = ["law", "rate", "status", "spawned", "delivered", "throughput", "bounded", "filled",
               "mean_on_surface_middle", "mean_on_surface_last", "max_on_surface", "lost",
               "stalled", "time_on_surface_median", "time_on_surface_p95", "max_spawn_delay"]
    tables.write_csv(out / "capacity.csv", records, columns)
    md = [f"Capacity of {scenario.name} ({engine} engine, feed window {window:g} s)", "",
          "| law | saturation feed rate (objects/min) | saturation throughput (objects/min) |",
          "| --- | --- | --- |"]
    for law, s in sat.items():
        md.append(f"| {law} | " + ("below the lowest rate swept" if s["rate"] is None else
                                   f"{s['rate'] * 60:.1f} | {s['throughput']:.1f}") + " |")
    md += ["", "| law | feed (objects/min) | throughput (objects/min) | bounded | mean in "
           "system, middle / last third | most at once | time on surface median / p95 (s) |",
           "| --- | --- | --- | --- | --- | --- | --- |"]
    unfilled = [r for r in records if r["status"] == "ok" and not r["filled"]]
    for r in records:
        if r["status"] != "ok":
            md.append(f"| {r['law']} | {r['rate'] * 60:.1f} | {r['status']} | | | | |")
            continue
        tos = ("n/a" if r["time_on_surface_median"] is None else
               f"{r['time_on_surface_median']:.2f} / {r['time_on_surface_p95']:.2f}")
        md.append(f"| {r['law']} | {r['rate'] * 60:.1f} | {r['throughput']:.1f} | "
                  f"{'yes' if r['bounded'] else 'no'} | {r['mean_on_surface_middle']:.2f} / "
                  f"{r['mean_on_surface_last']:.2f} | {r['max_on_surface']} | {tos} |")
    if unfilled:
        md += ["", f"{len(unfilled)} run(s) kept objects on the surface longer than a third "
               f"of the feed window ({window / 3:g} s, 95th percentile): their verdict may "
               "read filling as growth; a longer [feed] until settles it"]
    tables.write_markdown(out / "capacity.md", "\n".join(md) + "\n")
    plots.save(throughput_figure(records, sat, f"{scenario.name}, {engine} engine"),
               out / "capacity.png")
    summary = {"scenario": scenario.name, "engine": engine, "feed_window": window,
               "bound_slack": BOUND_SLACK, "bound_share": BOUND_SHARE, "points": len(records),
               "diverged": sum(r["status"] == "diverged" for r in records),
               "errors": sum(r["status"] == "error" for r in records),
               "unfilled": len(unfilled), "saturation": sat}
    write_json(out / "summary.json", summary)
    return summary
