"""The controller validation matrix: every law x friction level x seed on the twin and on
the analytic engine, from the same starting positions (``lsan validate``).

Points run through the sweep runner (`lsan_mj.validate.sweep`: tasks on a joblib pool or a
Dask cluster, ``results.jsonl``, ``--resume``). The twin points of a task (up to the
runner's ``batch``) run as one batched closed loop (`lsan_mj.twin.batch_loop.run_batch`:
one `mujoco.batch.Batch`, results equal to `lsan_mj.twin.run`'s bit for bit); each
analytic point is its own task.

Seed ``s`` places the scenario's number of objects uniformly at random over the cells
other than the reference cell (`numpy.random.default_rng(s)`), each at least its size
from its cell's edges, drawn again while two objects would overlap; both engines start
from these positions. Friction levels set the twin's Coulomb coefficient, and the analytic
engine's when the scenario's ``[analytic] friction_model`` is ``"coulomb"``; its viscous
model (the paper's) has none: one analytic run per law and seed then serves every level,
and the table says so.

Per run: ``delivered`` (every object inside the reference cell to the end:
``converged_at`` not None), ``stalled`` (some object at rest outside the reference cell at
the end for at least ``stall_time``: `lsan_mj.stall`, rest speed above the twin's
creep floor), the stalls with where they happened and why (`recommend.stall_reason`:
the break-away or crease test with its number), ``converged_at``. Medians count every run:
a run that does not deliver every object is "never" (the median is "never" when half the
runs or more never deliver). Per law, the largest mu up to which every twin run delivers
every object (`largest_mu`).
"""

from __future__ import annotations

import functools
from collections.abc import Sequence

import numpy as np

from lsan_mj import scenario as sc
from lsan_mj.laws import is_spec, prepare
from lsan_mj.stall import DEFAULT_STALL_TIME, stalls_of
from lsan_mj.validate.recommend import stall_reason

__all__ = ["LAWS", "seed_positions", "grid", "matrix_task", "table", "largest_mu",
           "largest_mu_lines", "run_command"]

LAWS = ("funnel", "distributed", "wave")
_MAX_DRAWS = 1000  # redraws of a seed's positions before giving up (crowded surface)
_OVERLAP = 2.2  # objects closer than this many sizes (centre to centre) are redrawn
_MAX_EXPECTED_OVERLAPS = 20.0  # mean overlapping pairs of a draw beyond which none is tried


def seed_positions(scenario: sc.Scenario, seed: int) -> np.ndarray:
    """``(N, 2)`` starting positions of seed ``seed``, m (module docstring).

    Each draw is checked for overlaps with a k-d tree (O(N log N), not the N x N distance
    matrix); a surface so crowded that a draw has more than `_MAX_EXPECTED_OVERLAPS`
    overlapping pairs on average (then a draw succeeds with probability below e^-20) is
    refused at once instead of after `_MAX_DRAWS` draws."""
    from scipy.spatial import cKDTree

    layout, o = scenario.layout, scenario.objects
    cells = np.array([c for c in layout.cells if tuple(c) != tuple(scenario.reference)])
    if not len(cells):
        raise sc.ScenarioError("the surface has no cell besides the reference cell")
    size = np.array(layout.cell_size)
    margin = np.minimum(o.size * 1.05, 0.45 * size)
    n = scenario.n_objects
    # Poisson estimate: pairs x the chance that two uniform points lie closer than r.
    area = len(cells) * float(np.prod(size - 2 * margin))
    expected = n * (n - 1) / 2 * np.pi * (_OVERLAP * o.size) ** 2 / area
    if expected > _MAX_EXPECTED_OVERLAPS:
        raise sc.ScenarioError(f"seed {seed}: {n} objects of size {o.size:g} m do not fit "
                               "apart on the cells outside the reference cell (a random "
                               f"placement would have {expected:.3g} overlapping pairs)")
    rng = np.random.default_rng(seed)
    for _ in range(_MAX_DRAWS):
        c = cells[rng.integers(len(cells), size=n)]
        p = c * size + margin + rng.uniform(size=(n, 2)) * (size - 2 * margin)
        if n < 2 or not len(cKDTree(p).query_pairs(_OVERLAP * o.size * (1 - 1e-12),
                                                   output_type="ndarray")):
            return p
    raise sc.ScenarioError(f"seed {seed}: {n} objects of size {o.size:g} m do not fit "
                           "apart on the cells outside the reference cell")


def grid(laws: Sequence[str], mus: Sequence[float], seeds: int, *, coulomb: bool = False
         ) -> list[dict]:
    """Twin points law x mu x seed, then analytic points law x seed (law x mu x seed with
    ``coulomb``: the analytic engine's Coulomb model takes each mu)."""
    twin = [{"engine": "mujoco", "law": law, "mu": float(mu), "seed": s}
            for law in laws for mu in mus for s in range(seeds)]
    if coulomb:
        return twin + [{"engine": "analytic", "law": law, "mu": float(mu), "seed": s}
                       for law in laws for mu in mus for s in range(seeds)]
    return twin + [{"engine": "analytic", "law": law, "seed": s}
                   for law in laws for s in range(seeds)]


def _point_scenario(scenario: sc.Scenario, p: dict) -> sc.Scenario:
    s = scenario.with_objects(positions=seed_positions(scenario, p["seed"]))
    if not is_spec(p["law"]):  # a spec (module:ATTR, file.py:ATTR) runs as controller=
        s = s.with_controller(name=p["law"])
    if "mu" in p:
        s = s.with_objects(friction=p["mu"])
    return s


MATRIX_FIELDS = ("converged_at", "delivered", "stalled", "stalled_objects", "stalls",
                 "median_arrival", "objects_lost", "sim_time", "wall_time")
"""What every ``ok`` record of `matrix_task` holds (a resume refuses a record without them)."""


def _check_point(scenario: sc.Scenario, contact: str, p: dict) -> None:
    """Point ``p``'s run within `lsan_mj.limits` and its seed placeable, else one
    `UserError` or `ScenarioError` (the sweep is checked whole before its first task)."""
    from lsan_mj import limits
    from lsan_mj.errors import UserError

    s = _point_scenario(scenario.with_contact(contact), p)
    try:
        limits.check_run(s, p["engine"])
    except limits.OutOfBounds as e:
        raise UserError(f"{p['engine']} run of seed {p['seed']}: {e}") from None
    if p["engine"] == "mujoco":
        from lsan_mj import twin

        twin.check_scenario(s)


def matrix_task(scenario_toml: str, contact: str, stall_time: float, points: list[dict],
                nthread: int) -> list[dict]:
    """Run matrix points (the sweep runner's task): the twin's as one batched closed loop
    on ``nthread`` threads (`lsan_mj.twin.batch_loop`), the analytic engine's one after
    the other."""
    from lsan_mj import analytic
    from lsan_mj.errors import TwinDivergence
    from lsan_mj.twin.batch_loop import run_batch

    base = sc.parse(scenario_toml).with_contact(contact)
    scenarios = [_point_scenario(base, p) for p in points]
    controllers = [p["law"] if is_spec(p["law"]) else None for p in points]
    twin_at = [k for k, p in enumerate(points) if p["engine"] == "mujoco"]
    results = dict(zip(twin_at, run_batch([scenarios[k] for k in twin_at],
                                          controllers=[controllers[k] for k in twin_at],
                                          nthread=nthread), strict=True))
    out = []
    for k, (p, s, ctl) in enumerate(zip(points, scenarios, controllers, strict=True)):
        result = results[k] if k in results else analytic.run(s, controller=ctl)
        if isinstance(result, TwinDivergence):
            out.append({"status": "diverged", "error": str(result), "time": result.time})
            continue
        if isinstance(result, Exception):
            out.append({"status": "error", "error": f"{type(result).__name__}: {result}"})
            continue
        stalls = stalls_of(result, s, stall_time=stall_time)
        summary = result.summary
        arrivals = [a for a in summary["arrival_times"] if a is not None]
        heights = result.trajectory.heights
        coulomb = p["engine"] == "mujoco" or s.analytic.friction_model == "coulomb"
        reasons = sorted({stall_reason(s, heights[-1], st.position, s.objects.friction)
                          for st in stalls if st.ongoing}) if coulomb and len(heights) else []
        out.append({
            "converged_at": summary["converged_at"],
            "delivered": summary["converged_at"] is not None,
            "stalled": any(st.ongoing for st in stalls),
            "stalled_objects": sorted({st.object for st in stalls if st.ongoing}),
            "stalls": [st.to_dict() for st in stalls],
            "stall_reasons": reasons,
            "median_arrival": float(np.median(arrivals)) if arrivals else None,
            "objects_lost": summary.get("objects_lost", 0),
            "creep_floor": summary.get("creep_floor"),
            "sim_time": summary["sim_time"], "wall_time": summary["wall_time"],
        })
    return out


def _median_time(times: Sequence[float | None]) -> float | str | None:
    """Median over every run, a run that never delivers counting as "never" (None: no
    runs)."""
    if not times:
        return None
    m = float(np.median([np.inf if t is None else t for t in times]))
    return "never" if m == np.inf else m


def table(records: Sequence[dict], laws: Sequence[str], mus: Sequence[float]) -> list[dict]:
    """One row per law x mu: the twin's shares and median beside the analytic engine's."""

    def stats(rs):
        ok = [r for r in rs if r["status"] == "ok"]
        return {"runs": len(rs), "delivered": (sum(r["delivered"] for r in ok) / len(ok))
                if ok else None,
                "stalled": (sum(r["stalled"] for r in ok) / len(ok)) if ok else None,
                "median_converged_at": _median_time([r["converged_at"] for r in ok]),
                "diverged": sum(r["status"] == "diverged" for r in rs),
                "reasons": sorted({x for r in ok for x in r.get("stall_reasons", [])})}

    rows = []
    for law in laws:
        for mu in mus:
            tw = stats([r for r in records if r["engine"] == "mujoco" and r["law"] == law
                        and r["mu"] == mu])
            an = stats([r for r in records if r["engine"] == "analytic" and r["law"] == law
                        and r.get("mu", mu) == mu])
            rows.append({"law": law, "mu": mu, "seeds": tw["runs"],
                         "twin_delivered": tw["delivered"], "twin_stalled": tw["stalled"],
                         "twin_median_converged_at": tw["median_converged_at"],
                         "twin_diverged": tw["diverged"],
                         "analytic_delivered": an["delivered"],
                         "analytic_stalled": an["stalled"],
                         "analytic_median_converged_at": an["median_converged_at"],
                         "twin_stall_reasons": tw["reasons"]})
    return rows


def largest_mu(rows: Sequence[dict], laws: Sequence[str]) -> list[dict]:
    """Per law: the largest mu of the matrix up to which every twin run delivers every
    object (None: not even the smallest), and the first mu that does not with its stall
    reasons."""
    out = []
    for law in laws:
        best, fails = None, None
        for r in sorted((r for r in rows if r["law"] == law), key=lambda r: r["mu"]):
            if r["twin_delivered"] != 1.0:
                fails = {"mu": r["mu"], "delivered": r["twin_delivered"],
                         "reasons": r["twin_stall_reasons"]}
                break
            best = r["mu"]
        out.append({"law": law, "mu": best, "fails_at": fails})
    return out


def largest_mu_lines(entries: Sequence[dict], split: str) -> list[str]:
    """``<law> <split>: largest mu that delivers every object: ...``, one per law."""
    lines = []
    for e in entries:
        f = e["fails_at"]
        why = "" if f is None else (
            f" (at mu {f['mu']:g}: " + ("no run finished" if f["delivered"] is None else
                                        f"{100 * f['delivered']:.0f} % of the runs deliver")
            + ("; " + "; ".join(f["reasons"]) if f["reasons"] else "") + ")")
        lines.append(f"{e['law']} {split}: largest mu that delivers every object: "
                     + ("none of the mus" if e["mu"] is None else f"{e['mu']:g}")
                     + (why or " (every mu of the matrix)"))
    return lines


COLUMNS = ("law", "mu", "seeds", "twin_delivered", "twin_stalled", "twin_median_converged_at",
           "twin_diverged", "analytic_delivered", "analytic_stalled",
           "analytic_median_converged_at")
HEADERS = ("law", "mu", "seeds", "twin: share delivering all", "twin: share stalling",
           "twin: median converged_at (s)", "twin: diverged", "analytic: share delivering",
           "analytic: share stalling", "analytic: median converged_at (s)")


def run_command(scenario: sc.Scenario, out, *, seeds: int, mus: Sequence[float] | None = None,
                laws: Sequence[str] = LAWS, contact: str = "friction",
                stall_time: float = DEFAULT_STALL_TIME, duration: float | None = None,
                **runner) -> dict:
    """``lsan validate``: run the matrix, write ``matrix.md``, ``matrix.csv``,
    ``runs.csv`` and ``summary.json`` (plus ``results.jsonl``) into ``out``."""
    from pathlib import Path

    from lsan_mj import limits
    from lsan_mj.errors import UserError
    from lsan_mj.io import write_json
    from lsan_mj.validate import checks, tables
    from lsan_mj.validate.sweep import check_size, run_sweep

    if seeds < 1:
        raise UserError(f"--seeds {seeds}: must be >= 1 (the grid would be empty)")
    mus = list(mus) if mus is not None else [scenario.objects.friction]
    check_size(seeds * len(laws) * (len(mus) + 1), "--laws x (--mu + analytic) x --seeds")
    checks.numbers("--mu", mus, **checks.MU)
    checks.nonempty("--laws", laws)
    named = [law for law in laws if not is_spec(law)]
    if named:
        checks.choices("--laws", named, LAWS)
    for law in laws:
        if is_spec(law):
            prepare(scenario, law)  # a controller that cannot load: before any work
    checks.choices("--contact", [contact], tuple(sc.CONTACT_MODES))
    checks.numbers("--stall-time", [stall_time], lo=0.0, hi=limits.MAX_DURATION,
                   lo_open=True, unit="s")
    if duration is not None:
        checks.numbers("--duration", [duration], lo=0.0, hi=limits.MAX_DURATION,
                       lo_open=True, unit="s")
        scenario = scenario.replace(duration=duration)
    out = Path(out)
    coulomb = scenario.analytic.friction_model == "coulomb"
    toml = scenario.to_toml()
    settings = {"command": "validate", "scenario": toml, "contact": contact,
                "stall_time": stall_time}
    records = run_sweep(functools.partial(matrix_task, toml, contact, stall_time),
                        grid(laws, mus, seeds, coulomb=coulomb), out, settings=settings,
                        # Twin runs of one task share a batch; analytic runs one a task.
                        group=lambda p: "mujoco" if p["engine"] == "mujoco" else p,
                        desc="validate", check=functools.partial(_check_point, scenario,
                                                                 contact),
                        fields=MATRIX_FIELDS, **runner)
    rows = table(records, laws, mus)
    tables.write_csv(out / "matrix.csv", rows, COLUMNS)
    tables.write_csv(out / "runs.csv", records, (
        "engine", "law", "mu", "seed", "status", "delivered", "stalled", "converged_at",
        "median_arrival", "stalled_objects", "stall_reasons", "objects_lost", "creep_floor",
        "wall_time", "error"))
    c = scenario.controller
    split = f"a = {c.a:g}" + (f", static_friction {c.static_friction:g}"
                              if c.static_friction is not None else "")
    best = largest_mu(rows, laws)
    lines = largest_mu_lines(best, split)
    analytic_note = (
        "Analytic engine: its Coulomb model ([analytic] friction_model = \"coulomb\") at "
        "each mu." if coulomb else "Analytic engine: the paper's viscous model "
        f"(b_f {scenario.objects.viscous_friction:g} 1/s), no Coulomb friction: the same "
        "runs serve every mu (set [analytic] friction_model = \"coulomb\" to apply --mu "
        "to it).")
    reasons = [f"- {r['law']} mu {r['mu']:g}: " + "; ".join(r["twin_stall_reasons"])
               for r in rows if r["twin_stall_reasons"]]
    text = (f"# Validation matrix: {scenario.name}\n\n{seeds} seeds, contact {contact!r}, "
            f"split {split}, {scenario.duration:g} s per run, stall = at rest outside the "
            f"reference cell for >= {stall_time:g} s at the end. Medians over every run "
            f"(a run that does not deliver every object: never). {analytic_note}\n\n"
            + tables.markdown(rows, COLUMNS, HEADERS)
            + ("\nWhy twin runs stall (at the end of the run):\n\n" + "\n".join(reasons) + "\n"
               if reasons else "")
            + "\n" + "\n".join(f"- {x}" for x in lines) + "\n")
    tables.write_markdown(out / "matrix.md", text)
    summary = {"scenario": scenario.name, "seeds": seeds, "mus": mus, "laws": list(laws),
               "contact": contact, "stall_time": stall_time, "duration": scenario.duration,
               "analytic_friction_model": scenario.analytic.friction_model,
               "rows": rows, "largest_mu": best, "largest_mu_lines": lines}
    write_json(out / "summary.json", summary)
    return summary
