"""Reading scenarios: `load` (a file or a built-in by name), `parse` (TOML text, validated
as a whole), `override` (some keys set, validated again), `builtin_names`."""

from __future__ import annotations

import math
import tomllib
from pathlib import Path
from typing import Any

import numpy as np

from lsan_mj import limits
from lsan_mj.layout import Layout, LayoutError
from lsan_mj.scenario.config import (
    CONTACT_MODES,
    ActuatorConfig,
    AnalyticConfig,
    ControllerConfig,
    FeedConfig,
    ObjectsConfig,
    Scenario,
    ScenarioError,
    TrackerConfig,
    TwinConfig,
)
from lsan_mj.scenario.placement import random_positions
from lsan_mj.scenario.schema import _COORD, _Bad, _show, _validate

BUILTIN = Path(__file__).parent.parent / "scenarios"
"""Folder of the built-in scenarios (``lsan run paper_s56`` finds ``paper_s56.toml`` here)."""


def builtin_names() -> list[str]:
    """Names of the built-in scenarios."""
    return sorted(p.stem for p in BUILTIN.glob("*.toml"))


def load(path: str | Path) -> Scenario:
    """Read and validate a scenario file, or a built-in scenario by name."""
    import os
    import stat

    from lsan_mj.io import exists

    path = Path(path)
    if not exists(path) and exists(BUILTIN / f"{path.name}.toml"):
        path = BUILTIN / f"{path.name}.toml"
    try:
        if not stat.S_ISREG(os.stat(path).st_mode):  # a FIFO or a device would block or flood
            raise ScenarioError(f"{path}: not a regular file; a scenario is a TOML file or "
                                "one of " + ", ".join(builtin_names()))
        with open(path, "rb") as f:
            data = f.read(limits.MAX_SCENARIO_BYTES + 1)
    except OSError as e:
        hint = "" if path.suffix else "; built-in scenarios: " + ", ".join(builtin_names())
        raise ScenarioError(f"{path}: cannot read scenario file ({e.strerror}){hint}") from None
    if len(data) > limits.MAX_SCENARIO_BYTES:
        raise ScenarioError(f"{path}: larger than {limits.MAX_SCENARIO_BYTES // 2**20} MiB; a "
                            "scenario is a TOML file of a few kB")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise ScenarioError(f"{path}: not UTF-8 text (byte 0x{data[e.start]:02x} at offset "
                            f"{e.start}); TOML files are UTF-8") from None
    return parse(text, source=str(path), name=path.stem)


def override(scenario: Scenario, changes: dict[str, dict[str, Any]], *,
             source: str = "<override>") -> Scenario:
    """The scenario with some keys set (``{"controller": {"name": "funnel"}}``), validated
    again as a whole by `parse` (a law that does not fit the surface is refused)."""
    import tomli_w

    raw = scenario.to_dict()
    for section, keys in changes.items():
        raw.setdefault(section, {}).update(keys)
    return parse(tomli_w.dumps(raw, multiline_strings=True), source=source)


def parse(text: str, *, source: str = "<string>", name: str | None = None) -> Scenario:
    """Validate a scenario given as TOML text."""
    if len(text) > limits.MAX_SCENARIO_BYTES:
        raise ScenarioError(f"{source}: longer than {limits.MAX_SCENARIO_BYTES // 2**20} MiB; "
                            "a scenario is a TOML text of a few kB")
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise ScenarioError(f"{source}: not valid TOML ({e})") from None
    except RecursionError:
        raise ScenarioError(f"{source}: not valid TOML (arrays or tables nested too deep "
                            "to parse; no key takes more than two levels)") from None
    cfg = _validate(raw, source)

    def fail(key, value, allowed):
        return ScenarioError(f"{source}: {key} = {_show(value)}: {allowed}")

    s, obj, ctl = cfg["surface"], cfg["objects"], cfg["controller"]
    layout = _layout(s, source, fail)

    ref = cfg["reference"]["cell"]
    ref0 = (ref[0] - 1, ref[1] - 1)
    if not (ref0[0] < layout.n and ref0[1] < layout.m):
        raise fail("[reference] cell", list(ref), f"must lie on the surface: I in 1..{layout.n}, "
                   f"J in 1..{layout.m}")
    if not layout.mask[ref0]:
        raise fail("[reference] cell", list(ref), "is a hole in the mask; pick a cell marked '#'")

    exit_point = None
    if cfg["reference"]["exit"] is not None:
        from lsan_mj.exits import resolve

        value = cfg["reference"]["exit"]
        ok = isinstance(value, str) or (isinstance(value, list) and len(value) == 2 and all(
            isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
            for v in value))
        if not ok:
            raise fail("[reference] exit", value, "must be \"south\", \"east\", \"north\", "
                       "\"west\" or a point [x, y] in metres")
        try:
            exit_point = resolve(layout, ref0, value).point
        except ValueError as e:
            raise fail("[reference] exit", value, str(e)) from None
        if ctl["name"] == "single-cell":
            raise fail("[reference] exit", value, "the single-cell law holds its object at a "
                       "point; exits need a multi-cell law (funnel, distributed, wave, path)")

    a, b = ctl["a"], ctl["b"]
    if a is None and b is None:
        a = b = 0.5
    elif a is None:
        a = 1.0 - b
    elif b is None:
        b = 1.0 - a
    if abs(a + b - 1.0) > 1e-9:
        raise fail("[controller] a + b", a + b, f"must equal 1 (a = {a:g}, b = {b:g})")
    if ctl["name"] == "single-cell" and (layout.n, layout.m) != (1, 1):
        raise fail("[controller] name", "single-cell",
                   f"needs a surface of one cell, this one is S({layout.n},{layout.m})")
    if ctl["name"] == "path":
        dist = layout.cell_distances(ref0, along_x=a > 0, along_y=b > 0)
        if (layout.mask & (dist < 0)).any():
            i, j = np.argwhere(layout.mask & (dist < 0))[0]
            raise fail("[controller] name", "path", f"cannot reach the reference cell "
                       f"C[{ref[0]},{ref[1]}] from C[{i + 1},{j + 1}] (a = {a:g}, b = {b:g}: "
                       "a share of 0 forbids moves along that axis)")
    static = ctl["static_friction"]
    if static == "objects":
        static = obj["friction"]
    elif static is not None and (isinstance(static, bool) or not isinstance(static, int | float)
                                 or not 0.0 <= static <= 10.0):
        raise fail("[controller] static_friction", static,
                   'must be a number in [0, 10] or "objects" (the [objects] friction)')
    if static is not None and ctl["name"] in ("single-cell", "path"):
        raise fail("[controller] static_friction", static,
                   "applies to funnel, distributed and wave (the laws with a split a, b)")
    controller = ControllerConfig(
        name=ctl["name"], a=a, b=b, period=ctl["period"], target=ctl["target"],
        gain=ctl["gain"], saturation=ctl["saturation"],
        static_friction=None if static is None else float(static),
    )
    if controller.target is not None and not layout.contains(np.array(controller.target)):
        raise fail("[controller] target", list(controller.target), "must lie on the cell")

    feed = _feed(cfg["feed"], "feed" in raw, layout, fail, size=cfg["objects"]["size"])
    positions = _positions(obj, layout, fail, feed=feed is not None)
    if ctl["name"] == "single-cell" and len(positions) != 1:
        raise fail("[objects] count", len(positions), "single-cell drives exactly one object")
    objects = ObjectsConfig(
        positions=positions, viscous_friction=obj["viscous_friction"], mass=obj["mass"],
        shape=obj["shape"], size=obj["size"], friction=obj["friction"],
    )
    # A duration that is not whole control periods ends with a shorter last period
    # (`lsan_mj.analytic.control_steps`, the same in both engines).
    duration = cfg["run"]["duration"]
    scenario = Scenario(
        layout=layout, reference=ref0, controller=controller, exit=exit_point,
        objects=objects, feed=feed, actuators=ActuatorConfig(**cfg["actuators"]),
        twin=_twin(cfg["twin"], fail),
        tracker=TrackerConfig(**cfg["tracker"]),
        analytic=_analytic(cfg["analytic"], cfg["objects"], fail),
        gravity=cfg["physics"]["gravity"], duration=duration, max_step=cfg["run"]["max_step"],
        name=cfg["scenario"]["name"] if "name" in raw.get("scenario", {}) else (name or
                                                                               "scenario"),
        text=text,
    )
    # The size of a run (steps, memory) is checked where a run starts (the CLI before any
    # work, `lsan_mj.analytic.run`, `lsan_mj.twin.run`), not here: a surface too large to
    # run for 600 s is still one to analyze (`lsan analyze`).
    return scenario


def _analytic(values: dict[str, Any], objects: dict[str, Any], fail) -> AnalyticConfig:
    """`AnalyticConfig`; mu_s below mu is refused."""
    cfg = AnalyticConfig(**values)
    mu = objects["friction"] if cfg.friction is None else cfg.friction
    if cfg.static_friction is not None and cfg.static_friction < mu:
        raise fail("[analytic] static_friction", cfg.static_friction,
                   f"must be >= the sliding friction {mu:g} (static friction is never "
                   "below sliding friction)")
    return cfg


def _twin(values: dict[str, Any], fail) -> TwinConfig:
    """`TwinConfig` from validated ``[twin]`` values: the contact preset, then explicit keys."""
    if values["sleep"] and values["surface"] != "full":
        # Objects touching the kinematic surface's mocap panels are always woken (MuJoCo).
        raise fail("[twin] sleep", True, f"false with surface = {values['surface']!r} "
                   "(its mocap panels wake every object they touch; sleep needs \"full\")")
    preset = CONTACT_MODES[values["contact"]]
    return TwinConfig(**{k: preset[k] if v is None and k in preset else v
                         for k, v in values.items()})


def _layout(s, source, fail) -> Layout:
    kwargs = dict(cell_size=s["cell"], stroke=s["stroke"])
    shape_keys = [k for k in ("mask", "preset") if s[k] is not None]
    grid_keys = [k for k in ("columns", "rows") if s[k] is not None]
    if len(shape_keys) > 1 or (shape_keys and grid_keys):
        raise fail("[surface] " + " and ".join(shape_keys + grid_keys), "both given",
                   "give either columns and rows, or mask, or preset")
    try:
        if s["mask"] is not None:
            return Layout.from_text(s["mask"], **kwargs)
        if s["preset"] is not None:
            return Layout.prototype(**kwargs)
        if len(grid_keys) != 2:
            raise fail("[surface] columns/rows", "missing",
                       "give both columns and rows, or a mask, or preset = \"prototype-t\"")
        return Layout.grid(s["columns"], s["rows"], **kwargs)
    except LayoutError as e:
        raise ScenarioError(f"{source}: [surface]: {e}") from None


def _feed(f, given: bool, layout, fail, *, size: float):
    """The `FeedConfig` of ``[feed]``, or None when the table is absent."""
    if not given:
        return None

    for key in ("rate", "inlets", "until"):
        if f[key] is None:
            raise fail(f"[feed] {key}", "missing", "a [feed] needs rate (objects/s), inlets "
                       "([[x, y], ...] m or \"random\") and until (s)")
    inlets = f["inlets"]
    side = min(layout.cell_size)
    if inlets == "random" and 2 * size >= side:  # random_positions keeps size from walls
        raise fail("[feed] inlets", inlets, f"places objects clear of the cell walls: "
                   f"[objects] size {size:g} m must be below half the smaller cell side "
                   f"({side / 2:g} m)")
    if inlets != "random":
        ok = (isinstance(inlets, list) and 0 < len(inlets) <= limits.MAX_OBJECTS and all(
            isinstance(q, list) and len(q) == 2 and all(
                isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
                for v in q) for q in inlets))
        if not ok:
            raise fail("[feed] inlets", inlets, "must be \"random\" or a list of [x, y] "
                       "points in metres")
        pos = np.array(inlets, float)
        off = ~layout.contains(pos)
        if off.any():
            k = int(np.argmax(off))
            ex, ey = layout.extent
            raise fail(f"[feed] inlets[{k}]", inlets[k], f"lies off the surface or in a hole "
                       f"(cells cover x in [0, {ex:g}], y in [0, {ey:g}] m, holes excluded)")
        inlets = tuple((float(x), float(y)) for x, y in pos)
    spawns = math.ceil(min(f["until"], limits.MAX_DURATION) * f["rate"])
    if spawns > limits.MAX_OBJECTS:
        raise fail("[feed] rate * until", spawns, f"objects fed; at most "
                   f"{limits.MAX_OBJECTS:,} per run")
    return FeedConfig(rate=f["rate"], inlets=inlets, until=f["until"], seed=f["seed"])


def _positions(obj, layout, fail, *, feed: bool = False) -> np.ndarray:
    if obj["positions"] is not None and obj["count"] is not None:
        raise fail("[objects] positions and count", "both given", "give one of them")
    if obj["count"] == 0 or (feed and obj["positions"] == []):
        if not feed:
            raise fail("[objects] count", 0, "must be at least 1 (0 only with a [feed])")
        return np.zeros((0, 2))
    if obj["positions"] is not None:
        p = obj["positions"]
        if not (isinstance(p, list) and 0 < len(p) <= limits.MAX_OBJECTS and all(
                isinstance(q, list) and len(q) == 2 for q in p)):
            raise fail("[objects] positions", p, f"must be a list of 1 to "
                       f"{limits.MAX_OBJECTS:,} [x, y] pairs in metres")
        for k, q in enumerate(p):
            try:
                [_COORD(v) for v in q]
            except _Bad as e:
                raise fail(f"[objects] positions[{k}]", q, f"must be [x, y] with x, y {e}") \
                    from None
        pos = np.array(p, float)
        outside = ~layout.contains(pos)
        if outside.any():
            k = int(np.argmax(outside))
            ex, ey = layout.extent
            raise fail(f"[objects] positions[{k}]", p[k], f"lies off the surface (cells cover "
                       f"x in [0, {ex:g}], y in [0, {ey:g}] m, holes excluded)")
        return pos
    count = obj["count"] if obj["count"] is not None else 20
    try:
        # The twin's objects have a size: drawn clear of the walls and of each other, so
        # that both engines start from the same positions and the twin shifts none.
        return random_positions(layout, count, np.random.default_rng(obj["seed"]),
                                size=obj["size"], box=obj["shape"] == "box")
    except ValueError as e:
        raise fail("[objects] count", count, str(e)) from None
