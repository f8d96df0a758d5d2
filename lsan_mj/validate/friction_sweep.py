"""Break-away sweep: which slopes start an object sliding from rest, measured on the twin.

One rig model per object shape (`rig_scenario`): a single level panel of the twin
(the scenario's contact settings, timestep and object), one object at rest on the
panel's own plate. Every simulation of a `mujoco.batch.Batch` gets its own

* friction coefficient: ``geom_friction`` of the object (per-simulation model field);
* inclination: the gravity vector tilted by theta towards the downhill direction
  ``u ~ (a / W, b / L)`` (per-simulation ``opt.gravity``): on a level panel this is
  exactly an incline of slope ``tan theta`` whose per-axis slopes are
  ``tan theta * u`` (per-axis drops across the cell ``tan theta * u_x W``, ``u_y L``),
  the split ``a``/``b`` of a law setting the direction.

Tilting gravity rather than the panel keeps one compiled model, the object exactly at
rest on the plate at the start and no tilt transient; for a rigid, held panel the two
are the same mechanics. The rig has no viscous friction (b_f = 0: break-away is Coulomb's).

Each simulation runs `duration` seconds (1 s at g = 9.81, scaled by sqrt(9.81 / g)) and
records the downhill displacement s(t). It *moves* when it slides away (`slides`): its
mean speed over the last half is above `MOVE_SPEED` (1 mm/s at g = 9.81, scaled by
sqrt(g / 9.81) like the speeds a slide reaches in the scaled duration) and its downhill
acceleration, fitted over the last 80 % of the run, is above `MOVE_ACCEL` (5e-4 m/s^2 at
g = 9.81, scaled by g / 9.81): Coulomb's slide accelerates at g cos theta (tan theta -
mu), a resting object creeps at a steady speed. A slide 1 % above its friction angle
accelerates at 0.01 g mu cos theta (2e-3 m/s^2 at mu = 0.02, measured 2.7e-3; every
slide at 1.01-1.03 mu up to mu 1.0 measured at >= 0.99 of Coulomb's); resting objects
(0.9-0.99 mu, mu 0.02-1.0, box, cylinder, half-sphere, both contact modes) fit at most
8e-5 m/s^2 (docs/twin.md "Contact modes").
Recorded: ``moves``, the final-half ``speed`` (the creep speed of a resting object),
the fitted acceleration and, for flat shapes, the effective friction coefficient
``mu_eff = tan theta - a / (g cos theta)``. An object leaving the plate's safe radius
before the end moves (its speed is then measured up to there).

The recommendation from the measured boundaries is `lsan_mj.validate.recommend`'s.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence

import numpy as np

from lsan_mj import scenario as sc
from lsan_mj.validate.recommend import largest_mu_line, recommend, recommendation_markdown

__all__ = ["DEFAULT_RATIOS", "DEFAULT_SPLITS", "grid", "RIG_BASE", "rig_scenario",
           "break_away_task", "boundaries", "slides", "G_REF", "T_REF"]

DEFAULT_RATIOS = (0.5, 0.8, 0.9, 0.95, 0.98, 1.02, 1.05, 1.1, 1.25, 1.5)
"""Default slopes as multiples of each mu: dense within 5 % of tan theta = mu."""
DEFAULT_SPLITS = (1.0, 0.75, 0.5)
"""Default shares a of the drop along x (b = 1 - a): along x, and two diagonals."""
G_REF = 9.81
T_REF = 1.0
"""s, simulated per point at g = G_REF (scaled by sqrt(G_REF / g))."""
_SAMPLE_STEPS = 10  # physics steps between recorded samples
MOVE_SPEED = 1e-3
"""m/s at g = G_REF: slower than this over the last half of a point is rest (creep)."""
MOVE_ACCEL = 5e-4
"""m/s^2 at g = G_REF: a point whose fitted downhill acceleration is below this is at rest
(measured: resting points fit <= 8e-5, slides at 1.01 mu >= 2.7e-3; module docstring)."""
_SAFE_FRACTION = 0.3  # of the rig's side: travel allowed on the plate


def grid(mus: Sequence[float], shapes: Sequence[str], splits: Sequence[float],
         slopes: Sequence[float] | None = None) -> list[dict]:
    """The sweep's points: every mu x shape x split x slope (``slopes`` absolute tan theta;
    default `DEFAULT_RATIOS` times each mu)."""
    points = []
    for shape in shapes:
        for mu in mus:
            tans = slopes if slopes is not None else [round(r * mu, 12) for r in DEFAULT_RATIOS]
            for a in splits:
                for t in tans:
                    points.append({"shape": shape, "mu": float(mu), "a": float(a),
                                   "slope": float(t)})
    return points


def rig_side(scenario: sc.Scenario) -> float:
    """Side of the rig's square panel, m: 40 object sizes, at least 1 m."""
    return max(40.0 * scenario.objects.size, 1.0)


def duration(scenario: sc.Scenario) -> float:
    """Simulated seconds per point."""
    return T_REF * math.sqrt(G_REF / scenario.gravity)


RIG_BASE = """
[surface]
columns = 2
rows = 2
cell = [0.3, 0.3]
[reference]
cell = [1, 1]
[objects]
positions = [[0.15, 0.15]]
size = 0.1
mass = 1.0
"""
"""A scenario (TOML text) for studies and tests of the rig (`break_away_task`): a 0.1 m,
1 kg object on square cells; the rig takes its object, gravity and twin settings from it
(scripts/friction_study.py, tests/test_contact_physics.py)."""


def rig_scenario(scenario: sc.Scenario, shape: str) -> sc.Scenario:
    """The one-cell rig: the scenario's object (as ``shape``), twin settings and gravity,
    no viscous friction, the object a tenth of the side from the SW corner."""
    side = rig_side(scenario)
    o, t = scenario.objects, scenario.twin
    solref = ", ".join(repr(v) for v in t.solref)
    return sc.parse(f"""
[scenario]
name = "break_away_rig"
[surface]
columns = 1
rows = 1
cell = [{side!r}, {side!r}]
stroke = {0.1 * side!r}
[reference]
cell = [1, 1]
[objects]
positions = [[{0.1 * side!r}, {0.1 * side!r}]]
shape = "{shape}"
size = {o.size!r}
mass = {o.mass!r}
friction = {o.friction!r}
viscous_friction = 0.0
[physics]
gravity = {scenario.gravity!r}
[twin]
contact = "{t.contact}"
timestep = {t.timestep!r}
cone = "{t.cone}"
impratio = {t.impratio!r}
noslip_iterations = {t.noslip_iterations}
solref = [{solref}]
solimp = [{", ".join(repr(v) for v in t.solimp)}]
""")


def _direction(a: float, w: float, l_: float) -> np.ndarray:
    v = np.array([a / w, (1.0 - a) / l_])
    return v / np.linalg.norm(v)


@functools.lru_cache(maxsize=8)
def _rig_model(scenario_text: str, contact: str, shape: str):
    """``(compiled rig, its layout)``, once per process and settings (`mujoco.batch.Batch`
    copies the model)."""
    from lsan_mj.twin.model import build_model

    rig = rig_scenario(sc.parse(scenario_text).with_contact(contact), shape)
    return build_model(rig), rig.layout


def break_away_task(scenario_text: str, contact: str, points: list[dict], nthread: int
                    ) -> list[dict]:
    """Run points of one shape as one `mujoco.batch.Batch` (the sweep runner's task), the
    scenario (TOML text) with the contact preset ``contact``."""
    import mujoco.batch

    from lsan_mj.twin.names import Addresses

    scenario = sc.parse(scenario_text).with_contact(contact)
    shapes = {p["shape"] for p in points}
    if len(shapes) != 1:
        raise ValueError(f"a task runs one shape, got {sorted(shapes)}")
    model, rig_layout = _rig_model(scenario_text, contact, shapes.pop())
    w, l_ = scenario.layout.cell_size
    g = scenario.gravity
    n = len(points)
    batch = mujoco.batch.Batch(model, nsim=n, nthread=nthread)
    friction = batch.expand("geom_friction")
    names = Addresses(model, rig_layout, 1)
    gid = int(names.object_geoms[0])
    grav = batch.expand("opt.gravity")
    u = np.array([_direction(p["a"], w, l_) for p in points])
    theta = np.arctan([p["slope"] for p in points])
    for k, p in enumerate(points):
        friction[k, gid] = [p["mu"], 0.0, 0.0]
    grav[:] = np.column_stack([g * np.sin(theta) * u[:, 0], g * np.sin(theta) * u[:, 1],
                               -g * np.cos(theta)])
    batch.set_const()
    batch.reset(keyframe=np.zeros(n, int))
    qpos, time_ = batch.bind("qpos"), batch.bind("time")
    adr = int(names.object_qpos[0])
    p0 = qpos[:, adr : adr + 2].copy()
    dt = model.opt.timestep
    T = duration(scenario)
    n_samples = max(8, round(T / (dt * _SAMPLE_STEPS)))
    safe = _SAFE_FRACTION * rig_side(scenario)
    s = np.full((n, n_samples + 1), np.nan)
    s[:, 0] = 0.0
    t = np.arange(n_samples + 1) * dt * _SAMPLE_STEPS
    exit_at = np.full(n, n_samples, int)
    alive = np.ones(n, bool)
    status = ["ok"] * n
    for i in range(1, n_samples + 1):
        running = alive & (exit_at == n_samples)
        ids = np.flatnonzero(running)
        if not len(ids):
            break
        try:
            batch.step(ids=None if running.all() else ids, nstep=_SAMPLE_STEPS)
        except mujoco.batch.SimulationError as e:
            for k in e.ids:
                alive[k] = False
                status[k] = f"diverged: {batch.error(int(k))}".strip()
            ids = ids[alive[ids]]
        d = qpos[ids, adr : adr + 2] - p0[ids]
        bad = ~np.isfinite(d).all(-1) | (np.abs(time_[ids] - t[i]) > 0.5 * dt)
        for k in ids[bad]:
            alive[k] = False
            status[k] = (f"diverged: non-finite state or a MuJoCo reset at "
                         f"t = {t[i]:.3f} s")
        ids, d = ids[~bad], d[~bad]
        s[ids, i] = (d * u[ids]).sum(-1)
        far = np.linalg.norm(d, axis=-1) > safe
        exit_at[ids[far]] = i
    records = []
    for k, p in enumerate(points):
        if not alive[k]:
            records.append({"status": "diverged", "error": status[k][len("diverged: "):]})
            continue
        e = exit_at[k]
        half = e // 2
        # An object gone within a sample (a coarse timestep) has no such span.
        v_end = (s[k, e] - s[k, half]) / (t[e] - t[half]) if e > half else 0.0
        exited = bool(e < n_samples)
        late = slice(max(1, e // 5), e + 1)
        # A parabola needs 3 samples (an object gone within 2 samples has no acceleration).
        accel = (float(2.0 * np.polyfit(t[late], s[k, late], 2)[0])
                 if e + 1 - late.start >= 3 else None)
        moves = exited or (accel is not None and slides(v_end, accel, g))
        th = float(theta[k])
        flat = p["shape"] != "sphere"
        records.append({
            "status": "ok", "moves": moves, "speed": float(v_end),
            "creep": None if moves else float(v_end), "accel": accel,
            "mu_eff": float(math.tan(th) - accel / (g * math.cos(th)))
            if moves and flat and accel is not None else None,
            "distance": float(s[k, e]), "left_plate": exited,
            "slope_x": float(p["slope"] * u[k, 0]), "slope_y": float(p["slope"] * u[k, 1]),
            "drop_x": float(p["slope"] * u[k, 0] * w), "drop_y": float(p["slope"] * u[k, 1] * l_),
            "threshold": p["mu"] if flat else 0.0,
        })
    return records


def slides(speed: float, accel: float, g: float) -> bool:
    """The rig's move/rest decision for a point still on the plate: its final-half mean
    downhill ``speed`` m/s above `MOVE_SPEED` and its fitted downhill ``accel`` m/s^2 above
    `MOVE_ACCEL` (both scaled from g = G_REF to ``g`` m/s^2): it accelerates away, where a
    resting object creeps at a steady speed."""
    return bool(speed > MOVE_SPEED * math.sqrt(g / G_REF)
                and accel > MOVE_ACCEL * g / G_REF)


def task_for(scenario: sc.Scenario, contact: str):
    """The picklable task function of a scenario's sweep in contact mode ``contact``."""
    return functools.partial(break_away_task, scenario.to_toml(), contact)


# -- analysis ------------------------------------------------------------------------------


def boundaries(records: Sequence[dict]) -> list[dict]:
    """Per shape x mu x split: the break-away boundary against tan theta = mu.

    ``resting_max`` (largest slope that stayed), ``moving_min`` (smallest that moved:
    the grid's break-away boundary), ``analytic`` (mu; 0 for a sphere, which rolls),
    ``bracketed`` (resting_max < analytic <= moving_min within the grid), ``fit`` (median
    mu_eff of the moving points up to 1.5 mu: the boundary from the slides'
    accelerations), their relative errors, and the largest ``creep`` speed below it.
    """
    groups: dict[tuple, list[dict]] = {}
    for r in records:
        groups.setdefault((r["shape"], r["mu"], r["a"]), []).append(r)
    out = []
    for (shape, mu, a), rs in sorted(groups.items()):
        ok = [r for r in rs if r["status"] == "ok"]
        rest = [r["slope"] for r in ok if not r["moves"]]
        move = [r["slope"] for r in ok if r["moves"]]
        analytic = mu if shape != "sphere" else 0.0
        fits = [r["mu_eff"] for r in ok if r["moves"] and r["mu_eff"] is not None
                and r["slope"] <= 1.5 * mu + 1e-12]
        fit = float(np.median(fits)) if fits else None
        rest_max, move_min = (max(rest) if rest else None), (min(move) if move else None)
        creep = [abs(r["creep"]) for r in ok if not r["moves"]]
        out.append({
            "shape": shape, "mu": mu, "a": a, "analytic": analytic,
            "resting_max": rest_max, "moving_min": move_min,
            "bracketed": (rest_max is None or rest_max < analytic) and (
                move_min is not None and move_min >= analytic - 1e-12),
            "grid_rel_error": None if move_min is None or analytic == 0 else
            move_min / analytic - 1.0,
            "fit": fit, "fit_rel_error": None if fit is None or analytic == 0 else
            fit / analytic - 1.0,
            "max_creep": max(creep) if creep else None,
            "diverged": sum(r["status"] == "diverged" for r in rs),
        })
    return out


POINT_COLUMNS = ("shape", "mu", "a", "slope", "status", "moves", "speed", "creep", "accel",
                 "mu_eff", "threshold", "slope_x", "slope_y", "drop_x", "drop_y",
                 "distance", "left_plate", "error")
BOUNDARY_COLUMNS = ("shape", "mu", "a", "analytic", "resting_max", "moving_min", "bracketed",
                    "grid_rel_error", "fit", "fit_rel_error", "max_creep", "diverged")


def heat_map(path, records: Sequence[dict], bounds: Sequence[dict]) -> None:
    """PNG: per shape, the downhill speed over (mu, tan theta / mu), moving points ringed,
    the measured boundary (smallest moving slope) beside the analytic tan theta = mu."""
    from matplotlib.colors import LogNorm

    from lsan_mj import plots
    from lsan_mj.plots import save

    ok = [r for r in records if r["status"] == "ok"]
    shapes = sorted({r["shape"] for r in records})
    splits = sorted({r["a"] for r in records}, reverse=True)
    fig, axes = plots.subplots(len(splits), len(shapes), squeeze=False, sharey=True,
                             figsize=(3.6 * len(shapes) + 1.2, 2.9 * len(splits) + 0.4),
                             layout="constrained")
    speeds = [abs(r["speed"]) for r in ok if abs(r["speed"]) > 0]
    norm = LogNorm(vmin=max(min(speeds, default=1e-9), 1e-9), vmax=max(speeds, default=1.0))
    mus = sorted({r["mu"] for r in records})
    sc_ = None
    for row, a in enumerate(splits):
        for col, shape in enumerate(shapes):
            ax = axes[row, col]
            rs = [r for r in ok if r["shape"] == shape and r["a"] == a]
            x = [mus.index(r["mu"]) for r in rs]
            y = [r["slope"] / r["mu"] for r in rs]
            c = [max(abs(r["speed"]), norm.vmin) for r in rs]
            sc_ = ax.scatter(x, y, c=c, norm=norm, cmap="viridis", marker="s", s=90)
            mv = [r for r in rs if r["moves"]]
            ax.scatter([mus.index(r["mu"]) for r in mv], [r["slope"] / r["mu"] for r in mv],
                       facecolors="none", edgecolors="red", marker="s", s=130, lw=0.8,
                       label="moves")
            bs = [b for b in bounds if b["shape"] == shape and b["a"] == a]
            thr = 0.0 if shape == "sphere" else 1.0
            ax.axhline(thr, color="k", lw=1, ls="--", label="tan θ = μ" if thr else "rolls: 0")
            bx = [mus.index(b["mu"]) for b in bs if b["moving_min"] is not None]
            by = [b["moving_min"] / b["mu"] for b in bs if b["moving_min"] is not None]
            ax.plot(bx, by, "r_", ms=22, mew=2, label="measured break-away")
            ax.set_xticks(range(len(mus)), [f"{m:g}" for m in mus])
            ax.set_title(f"{shape}, a = {a:g}", fontsize=9)
            if row == len(splits) - 1:
                ax.set_xlabel("μ")
            if col == 0:
                ax.set_ylabel("tan θ / μ")
            ax.grid(alpha=0.3)
    plots.legend(axes[0, -1], fontsize=7, loc="upper left")
    if sc_ is not None:
        fig.colorbar(sc_, ax=axes, label="downhill speed over the last half (m/s)")
    save(fig, path)


def run_command(scenario: sc.Scenario, out, *, mus: Sequence[float] | None = None,
                shapes: Sequence[str] | None = None, splits: Sequence[float] | None = None,
                slopes: Sequence[float] | None = None, laws: Sequence[str] = (
                    "funnel", "distributed", "wave"), contact: str = "friction",
                **runner) -> dict:
    """``lsan friction-sweep``: run the grid through `lsan_mj.validate.sweep.run_sweep`,
    write ``points.csv``, ``boundary.csv``, ``recommendation.{md,json}`` and
    ``break_away.png`` into ``out``; return the summary (also ``summary.json``)."""
    from pathlib import Path

    from lsan_mj.errors import UserError
    from lsan_mj.io import write_json
    from lsan_mj.validate import checks, tables
    from lsan_mj.validate.sweep import check_size, run_sweep

    mus = list(mus) if mus is not None else [scenario.objects.friction]
    shapes = list(shapes) if shapes is not None else [scenario.objects.shape]
    splits = list(splits) if splits is not None else list(DEFAULT_SPLITS)
    checks.numbers("--mu", mus, **checks.MU)
    checks.choices("--shapes", shapes, sc.OBJECT_SHAPES)
    checks.numbers("--splits", splits, lo=0.0, hi=1.0)
    if slopes is not None:
        checks.numbers("--slopes", slopes, **checks.SLOPE)
    if scenario.gravity == 0:  # the rig slides under gravity; its duration scales with 1/sqrt(g)
        raise UserError(f"{scenario.name}: [physics] gravity = 0: the break-away sweep tilts "
                        "gravity, so it needs gravity > 0")
    checks.choices("--laws", laws, ("funnel", "distributed", "wave"))
    checks.choices("--contact", [contact], tuple(sc.CONTACT_MODES))
    check_size(len(mus) * len(shapes) * len(splits) * len(slopes or DEFAULT_RATIOS),
               "--mu x --shapes x --splits x --slopes")
    out = Path(out)
    points = grid(mus, shapes, splits, slopes)
    settings = {"command": "friction-sweep", "scenario": scenario.to_toml(), "contact": contact,
                "duration": duration(scenario), "rig_side": rig_side(scenario),
                "sample_steps": _SAMPLE_STEPS}
    records = run_sweep(task_for(scenario, contact), points, out, settings=settings,
                        group=lambda p: p["shape"], desc="friction-sweep", **runner)
    records.sort(key=lambda r: (r["shape"], r["mu"], -r["a"], r["slope"]))
    bounds = boundaries(records)
    tables.write_csv(out / "points.csv", records, POINT_COLUMNS)
    tables.write_csv(out / "boundary.csv", bounds, BOUNDARY_COLUMNS)
    heat_map(out / "break_away.png", records, bounds)
    rec = recommend(scenario, bounds, laws=laws, splits=sorted(set(splits) | {0.0, 1.0}),
                    mus=mus)
    flat = [b for b in bounds if b["analytic"] > 0]
    errs = [abs(b["fit_rel_error"]) for b in flat if b["fit_rel_error"] is not None]
    summary = {
        "scenario": scenario.name, "contact": contact, "points": len(records),
        "diverged": sum(r["status"] == "diverged" for r in records),
        "worst_fit_rel_error": max(errs) if errs else None,
        "all_bracketed": all(b["bracketed"] for b in bounds),
        "worst_grid_rel_error": max((abs(b["grid_rel_error"]) for b in flat
                                     if b["grid_rel_error"] is not None), default=None),
        "max_creep": max((b["max_creep"] for b in bounds if b["max_creep"] is not None),
                         default=None),
        "largest_mu": rec["largest_mu"],
        "largest_mu_lines": [largest_mu_line(e) for e in rec["largest_mu"]],
        "recommendation": rec,
    }
    write_json(out / "recommendation.json", rec)
    tables.write_markdown(out / "recommendation.md", recommendation_markdown(scenario, rec))
    write_json(out / "summary.json", summary)
    return summary
