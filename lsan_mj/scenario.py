"""Scenario files: a human-written TOML description of one run.

Every key, its unit, default and source is listed in `SCHEMA` below and documented in
the README ("Scenario format"). `parse` validates everything up front and raises
`ScenarioError` with one line naming the key, the value and what is allowed.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from pathlib import Path
from typing import Any

import numpy as np

from lsan_mj import limits
from lsan_mj.layout import Layout, LayoutError

__all__ = [
    "ScenarioError",
    "Scenario",
    "ControllerConfig",
    "ObjectsConfig",
    "ActuatorConfig",
    "TwinConfig",
    "CONTACT_MODES",
    "TrackerConfig",
    "AnalyticConfig",
    "FRICTION_MODELS",
    "CONTROLLERS",
    "OBJECT_SHAPES",
    "START_STATES",
    "load",
    "parse",
    "override",
]

CONTROLLERS = ("funnel", "distributed", "wave", "single-cell", "path")
CONTACT_MODES: dict[str, dict[str, Any]] = {
    # Today's settings: MuJoCo's defaults (elliptic cone, impratio 1, no noslip, solref
    # (0.02 s, 1)). Creep below the friction angle up to ~1.4 mm/s (issue 7, measured).
    "default": {"cone": "elliptic", "impratio": 1.0, "noslip_iterations": 0,
                "solref": (0.02, 1.0)},
    # Friction studies: the noslip post-solver removes the soft contacts' tangential
    # drift (MuJoCo docs, "Solver parameters": noslip_iterations); values chosen by
    # scripts/creep_study.py (README "The MuJoCo twin": creep and slide accuracy).
    "friction": {"cone": "elliptic", "impratio": 1.0, "noslip_iterations": 10,
                 "solref": (0.02, 1.0)},
}
"""Named contact presets of ``[twin] contact``: the values of cone, impratio,
noslip_iterations and solref it stands for."""
OBJECT_SHAPES = ("sphere", "box", "cylinder", "half-sphere")
START_STATES = ("level", "settled")
FRICTION_MODELS = ("viscous", "coulomb")
_REQUIRED = object()


class ScenarioError(ValueError):
    """A scenario that cannot be run; the message names the key, the value and the rule."""


@dataclasses.dataclass(frozen=True, kw_only=True)
class ControllerConfig:
    """The control law and its parameters (paper, Section "Multi-Cell Control")."""

    name: str = "wave"
    """One of `CONTROLLERS`."""
    a: float = 0.5
    """Share of the stroke spent along x; ``a + b = 1`` (paper: "a and b are positive
    percentiles"). The paper does not state its split; 0.5 is our default."""
    b: float = 0.5
    """Share of the stroke spent along y."""
    period: float = 0.05
    """Control period, seconds, zero-order hold. Not stated in the paper; 0.05 s is our
    default (the prototype ran its law at 11 Hz, paper "Experimental Prototype")."""
    target: tuple[float, float] | None = None
    """Single-cell law: reference point ``(x_r, y_r)``, metres; default the cell centre."""
    gain: tuple[float, float] | None = None
    """Single-cell law: ``(K_x, K_y)``, m/m; default ``(l/2W, l/2L)``, the paper's bound."""
    saturation: tuple[float, float] | None = None
    """Single-cell law: ``(M_x, M_y)``, metres; default ``(W, L)`` (the paper's sat_W, sat_L)."""
    static_friction: float | None = None
    """funnel, distributed, wave: mu_s to break. Where the split's slope on an occupied cell
    is below ``mu_s (1 + 5 %)``, the law switches to a, b in {0, 1} (the prototype's
    full inclination; `controllers.command.MultiCellLaw.break_away`). None: off."""


@dataclasses.dataclass(frozen=True, kw_only=True)
class ObjectsConfig:
    """The conveyed objects."""

    positions: np.ndarray
    """``(N, 2)`` initial positions, metres; objects start at rest."""
    viscous_friction: float = 0.1
    """``b_f``, viscous friction per unit mass, 1/s (paper, "Numerical Simulations")."""
    mass: float = 1.0
    """Mass of each object, kg (paper, "Numerical Simulations")."""
    shape: str = "sphere"
    """Twin only: one of `OBJECT_SHAPES`."""
    size: float = 0.1
    """Twin only: radius (sphere, cylinder, half-sphere) or half side (box), metres."""
    friction: float = 0.02
    """Twin only: Coulomb friction coefficient of the object-panel pair, exactly as
    configured. Default 0.02, below the shallowest slope the laws make on the paper's
    S(5,6) (funnel along y: tan = 0.5 m / 5 / 2 m = 0.05)."""


@dataclasses.dataclass(frozen=True, kw_only=True)
class ActuatorConfig:
    """Actuator dynamics. The paper's model takes ``Z = Z_com`` (all zeros here)."""

    time_constant: float = 0.0
    """First-order lag ``tau``, seconds (paper, "Overview": tau dZ/dt + Z = Z_com); 0: none."""
    speed_limit: float = 0.0
    """Largest tip speed, m/s; 0: none. Firgelli L12-I: 0.023 m/s (paper, "Prototype")."""
    force_limit: float = 0.0
    """Twin only: largest actuator force, N; 0: none. Firgelli L12-I: 43 N."""
    start: str = "level"
    """The surface at t = 0, the same for both engines (one of `START_STATES`): ``level``,
    every tip at height 0 (a surface switched on under objects placed on it), or
    ``settled``, lagging actuators already at the first command (analytic engine only)."""


@dataclasses.dataclass(frozen=True, kw_only=True)
class TwinConfig:
    """MuJoCo twin settings (ignored by the analytic engine).

    ``contact`` names a preset of the four contact settings below (`CONTACT_MODES`);
    a key given explicitly in ``[twin]`` overrides its preset value.
    """

    contact: str = "default"
    """Contact preset, one of `CONTACT_MODES`: "default" (fast; soft contacts creep up to
    ~1 mm/s below the friction angle) or "friction" (noslip solver: creep-free statics for
    friction studies, costlier; README "The MuJoCo twin")."""
    timestep: float = 0.002
    """Physics timestep, seconds."""
    cone: str = "elliptic"
    """Friction cone, "pyramidal" or "elliptic" (MuJoCo option ``cone``)."""
    impratio: float = 1.0
    """Frictional-to-normal impedance ratio (MuJoCo option ``impratio``)."""
    noslip_iterations: int = 0
    """Noslip solver iterations (MuJoCo option ``noslip_iterations``); 0: off."""
    solref: tuple[float, float] = (0.02, 1.0)
    """Contact ``(timeconst s, dampratio)`` (MuJoCo ``solref``; MuJoCo's default)."""
    wall_restitution: float = 1.0
    """Restitution of the walls at the margins, 0..1; 1 = elastic as in the paper."""
    wall_height: float = 0.0
    """Height of the walls above the highest actuator tip, metres; 0: automatic."""


@dataclasses.dataclass(frozen=True, kw_only=True)
class AnalyticConfig:
    """The analytic engine's friction model (ignored by the twin)."""

    friction_model: str = "viscous"
    """One of `FRICTION_MODELS`: "viscous", the paper's (eq. ``eom``), or "coulomb", the
    paper's plus Coulomb friction with a static threshold (`lsan_mj.coulomb`)."""
    friction: float | None = None
    """coulomb: sliding coefficient mu; None: ``[objects] friction`` (the twin's)."""
    static_friction: float | None = None
    """coulomb: static coefficient mu_s >= mu (at rest while tan(inclination) <= mu_s);
    None: equal to the sliding one."""
    viscous_friction: float | None = None
    """The analytic engine's b_f, 1/s; None: ``[objects] viscous_friction`` (a calibration,
    scripts/calibrate_coulomb.py, fits its own)."""
    footprint: float = 0.0
    """coulomb: half length of the objects' flat face, m (a box's half side, a puck's or a
    half-sphere's radius); within it of a valley fold an object rests on both planes and
    feels their mean (`lsan_mj.coulomb`). 0: point masses, the paper's."""

    def coefficients(self, objects: ObjectsConfig) -> tuple[float | None, float | None, float]:
        """``(mu, mu_s, b_f)`` the engine runs with; mu and mu_s None for "viscous"."""
        b = objects.viscous_friction if self.viscous_friction is None else self.viscous_friction
        if self.friction_model != "coulomb":
            return None, None, b
        mu = objects.friction if self.friction is None else self.friction
        return mu, mu if self.static_friction is None else self.static_friction, b


@dataclasses.dataclass(frozen=True, kw_only=True)
class TrackerConfig:
    """How the controller sees the objects (the prototype: overhead webcam, 7 Hz)."""

    rate: float = 0.0
    """Samples per second; 0: a fresh sample at every control step."""
    delay: float = 0.0
    """Latency from capture to the controller, seconds."""
    noise: float = 0.0
    """Standard deviation of Gaussian position noise per axis, metres."""
    seed: int = 0
    """Seed of the noise."""


@dataclasses.dataclass(frozen=True, kw_only=True, eq=False)
class Scenario:
    """One validated run description. Build with `load` or `parse`; `to_toml` writes it
    back (``parse(s.to_toml()) == s``: every setting that runs, defaults spelled out)."""

    layout: Layout
    reference: tuple[int, int]
    """0-based ``(i, j)`` of the reference cell (the file holds the paper's 1-based (I, J))."""
    controller: ControllerConfig
    exit: tuple[float, float] | None = None
    """``[reference] exit``: a point on a wall side of the reference cell, metres, where
    objects leave the surface (`lsan_mj.exits`); None: no exit (objects stay)."""
    objects: ObjectsConfig
    feed: Any = None
    """``[feed]``: a `lsan_mj.feed.FeedConfig` (objects put on the surface during the run),
    or None."""
    actuators: ActuatorConfig = ActuatorConfig()
    twin: TwinConfig = TwinConfig()
    tracker: TrackerConfig = TrackerConfig()
    analytic: AnalyticConfig = AnalyticConfig()
    gravity: float = 9.81
    """m/s^2."""
    duration: float = 600.0
    """Simulated time, seconds."""
    max_step: float | None = None
    """Analytic engine: longest integration piece, seconds; default the control period
    (exact without actuator lag)."""
    name: str = "scenario"
    """Label in outputs: ``[scenario] name``, else the file's name."""
    text: str = dataclasses.field(default="", compare=False)
    """The TOML source this scenario was parsed from, as read (provenance only: what runs
    is `to_toml`, which results save)."""

    @property
    def n_objects(self) -> int:
        return len(self.objects.positions)

    def replace(self, **changes: Any) -> Scenario:
        """A copy with whole fields replaced (``scenario.replace(duration=10.0)``)."""
        return dataclasses.replace(self, **changes)

    def with_controller(self, **changes: Any) -> Scenario:
        """A copy with some controller settings replaced (``with_controller(name="funnel")``)."""
        return self.replace(controller=dataclasses.replace(self.controller, **changes))

    def with_objects(self, **changes: Any) -> Scenario:
        """A copy with some object settings replaced."""
        return self.replace(objects=dataclasses.replace(self.objects, **changes))

    def __eq__(self, other: object) -> bool:
        """Same settings (the layout and positions compared by value; `text` ignored)."""
        if not isinstance(other, Scenario):
            return NotImplemented
        return self.to_dict() == other.to_dict()

    __hash__ = None  # mutable-by-value arrays inside: not hashable

    def to_dict(self) -> dict[str, dict[str, Any]]:
        """The scenario as TOML tables (plain lists, floats and strings), every key given:
        the positions that run (not ``count``/``seed``), the surface as columns and rows or
        as a mask. `parse` of it rebuilds an equal scenario."""
        lay = self.layout
        surface: dict[str, Any] = ({"columns": lay.n, "rows": lay.m} if lay.is_full
                                   else {"mask": lay.to_text()})
        surface.update(cell=list(lay.cell_size), stroke=lay.stroke)

        def table(cfg) -> dict[str, Any]:
            out = {}
            for f in dataclasses.fields(cfg):
                v = getattr(cfg, f.name)
                if v is None:
                    continue
                out[f.name] = list(v) if isinstance(v, tuple) else v
            return out

        objects = table(self.objects)
        objects["positions"] = np.asarray(self.objects.positions, float).tolist()
        run: dict[str, Any] = {"duration": self.duration}
        if self.max_step is not None:
            run["max_step"] = self.max_step
        return {
            "scenario": {"name": self.name},
            "surface": surface,
            "reference": {"cell": [self.reference[0] + 1, self.reference[1] + 1],
                          **({} if self.exit is None else {"exit": list(self.exit)})},
            "controller": table(self.controller),
            "objects": objects,
            **({} if self.feed is None else {"feed": self.feed.to_dict()}),
            "actuators": table(self.actuators),
            "physics": {"gravity": self.gravity},
            "run": run,
            "twin": table(self.twin),
            "tracker": table(self.tracker),
            "analytic": table(self.analytic),
        }

    def to_toml(self) -> str:
        """The scenario as TOML text (`to_dict`; written with tomli-w)."""
        import tomli_w

        return tomli_w.dumps(self.to_dict(), multiline_strings=True)

    def exit_opening(self):
        """The `lsan_mj.exits.Exit` of ``[reference] exit``, or None."""
        if self.exit is None:
            return None
        from lsan_mj.exits import resolve

        return resolve(self.layout, self.reference, self.exit)

    def with_contact(self, mode: str) -> Scenario:
        """A copy whose twin runs the contact preset ``mode`` (`CONTACT_MODES`), all four
        of its settings (explicit keys of the file are replaced too)."""
        if mode not in CONTACT_MODES:
            raise ScenarioError(f"contact mode {mode!r}: must be one of "
                                + ", ".join(repr(m) for m in CONTACT_MODES))
        return self.replace(twin=dataclasses.replace(self.twin, contact=mode,
                                                     **CONTACT_MODES[mode]))


# ---------------------------------------------------------------------------------------
# Schema: section -> key -> (default, checker). Checkers raise _Bad(allowed) on a bad value.


class _Bad(Exception):
    pass


def _num(lo=-math.inf, hi=math.inf, *, lo_open=False, integer=False, unit="", why="",
         or_zero=False):
    """A checker of one number against explicit bounds (`limits.check_number`)."""
    def check(v):
        try:
            return limits.check_number(v, lo=lo, hi=hi, lo_open=lo_open, integer=integer,
                                       unit=unit, why=why, or_zero=or_zero)
        except limits.OutOfBounds as e:
            raise _Bad(str(e)) from None

    return check


def _choice(options):
    def check(v):
        if v not in options:
            raise _Bad("one of " + ", ".join(repr(o) for o in options))
        return v

    return check


def _pair(item):
    def check(v):
        if not isinstance(v, list) or len(v) != 2:
            raise _Bad("a list of two values")
        return tuple(item(x) for x in v)

    return check


def _string(v):
    if not isinstance(v, str):
        raise _Bad("a string")
    return v


def _mask(v):
    _string(v)
    lines = [ln.strip() for ln in v.splitlines() if ln.strip()]
    if len(lines) > limits.MAX_GRID or any(len(ln) > limits.MAX_GRID for ln in lines):
        raise _Bad(f"a text of at most {limits.MAX_GRID} lines of at most {limits.MAX_GRID} "
                   f"cells (at most {limits.MAX_CELLS:,} cells)")
    return v


# Bounds: physical numbers within a few decades of anything the paper, the prototype or
# our studies use, so that no float overflows, underflows or loses its digits on the way
# (cell = 1e-320 m gave NaN; gravity = 1e300 overflowed); run sizes in `lsan_mj.limits`.
_LEN = _num(1e-3, 1e3, unit="m", why="1 mm to 1 km: the paper's cells are 2 m, the "
            "prototype's 0.3 m")
_COORD = _num(-1e6, 1e6, unit="m")
_TIME = _num(0.0, 1e4, unit="s")
_INT_SEED = _num(0, limits.MAX_SEED, integer=True)
_GRID = _num(1, limits.MAX_GRID, integer=True, why=f"at most {limits.MAX_CELLS:,} cells")

def _default(cls, field: str) -> Any:
    """The default of a dataclass field: the one place each default is written (the
    dataclasses above, with their sources); `SCHEMA` reads them from there."""
    return cls.__dataclass_fields__[field].default


SCHEMA: dict[str, dict[str, tuple[Any, Any]]] = {
    "scenario": {"name": (_default(Scenario, "name"), _string)},
    "surface": {
        "columns": (None, _GRID),
        "rows": (None, _GRID),
        "mask": (None, _mask),
        "preset": (None, _choice(("prototype-t",))),
        # W, L m (paper: 200 cm x 200 cm)
        "cell": (list(_default(Layout, "cell_size")), _pair(_LEN)),
        # l m (paper: 100 cm; the prototype's Firgelli L12-I: 0.1 m)
        "stroke": (_default(Layout, "stroke"),
                   _num(1e-4, 1e3, unit="m", why="0.1 mm to 1 km")),
    },
    "reference": {"cell": (_REQUIRED, _pair(_num(1, limits.MAX_GRID, integer=True))),
                  "exit": (None, None)},  # checked in parse (lsan_mj.exits.resolve)
    "controller": {
        "name": (_default(ControllerConfig, "name"), _choice(CONTROLLERS)),
        "a": (None, _num(0.0, 1.0)),
        "b": (None, _num(0.0, 1.0)),
        # 0.1 ms (10 kHz) to 1000 s; the paper's prototype ran at 11 Hz.
        "period": (_default(ControllerConfig, "period"),
                   _num(1e-4, 1e3, unit="s", why="10 kHz down to one step in 1000 s")),
        "target": (None, _pair(_COORD)),
        "gain": (None, _pair(_num(0.0, 1e6, unit="m/m"))),
        "saturation": (None, _pair(_num(0.0, 1e6, lo_open=True, unit="m"))),
        # mu_s, or "objects": [objects] friction; checked in parse
        "static_friction": (None, None),
    },
    "objects": {
        "positions": (None, None),  # checked in _positions
        "count": (None, _num(0, limits.MAX_OBJECTS, integer=True)),
        "seed": (0, _INT_SEED),
        # b_f 1/s (paper: 0.1); 1000/s stops an object within a millisecond.
        "viscous_friction": (_default(ObjectsConfig, "viscous_friction"),
                             _num(0.0, 1e3, unit="1/s")),
        "mass": (_default(ObjectsConfig, "mass"),  # kg (paper: 1)
                 _num(1e-6, 1e6, unit="kg", why="1 mg to 1000 t")),
        "shape": (_default(ObjectsConfig, "shape"), _choice(OBJECT_SHAPES)),
        "size": (_default(ObjectsConfig, "size"),
                 _num(1e-4, 1e2, unit="m", why="0.1 mm to 100 m")),
        "friction": (_default(ObjectsConfig, "friction"),
                     _num(0.0, 10.0, why="Coulomb coefficients of real pairs are below about 1.5")),
    },
    "actuators": {
        # 0 (none) or 1 us (the shortest timestep) to 10^4 s.
        "time_constant": (_default(ActuatorConfig, "time_constant"),
                          _num(1e-6, 1e4, unit="s", or_zero=True)),
        "speed_limit": (_default(ActuatorConfig, "speed_limit"),  # Firgelli L12-I: 0.023
                        _num(1e-6, 1e3, unit="m/s", or_zero=True)),
        "force_limit": (_default(ActuatorConfig, "force_limit"),  # Firgelli L12-I: 43
                        _num(1e-6, 1e9, unit="N", or_zero=True)),
        "start": (_default(ActuatorConfig, "start"), _choice(START_STATES)),
    },
    # Continuous feed (lsan_mj.feed); inlets checked in parse.
    "feed": {
        "rate": (None, _num(0.0, 1e3, lo_open=True, unit="objects/s")),
        "inlets": (None, None),
        "until": (None, _num(0.0, limits.MAX_DURATION, lo_open=True, unit="s")),
        "seed": (0, _INT_SEED),
    },
    # 0 to 1000 m/s^2: Jupiter's surface gravity is 24.8 m/s^2.
    "physics": {"gravity": (_default(Scenario, "gravity"),
                            _num(1e-4, 1e3, unit="m/s^2", or_zero=True))},
    "run": {
        # The run's steps and memory are bounded in `lsan_mj.limits`.
        "duration": (_default(Scenario, "duration"),
                     _num(0.0, limits.MAX_DURATION, lo_open=True, unit="s")),
        "max_step": (_default(Scenario, "max_step"), _num(1e-6, 1e3, unit="s")),
    },
    "twin": {
        "contact": (_default(TwinConfig, "contact"), _choice(tuple(CONTACT_MODES))),
        # 1 us to 0.1 s; MuJoCo's default is 2 ms.
        "timestep": (_default(TwinConfig, "timestep"), _num(1e-6, 0.1, unit="s")),
        # None: the value of the [twin] contact preset (CONTACT_MODES).
        "cone": (None, _choice(("pyramidal", "elliptic"))),
        "impratio": (None, _num(1.0, 1e3)),
        "noslip_iterations": (None, _num(0, 1000, integer=True)),
        "solref": (None, _pair(_num(0.0, 1e3, lo_open=True))),
        "wall_restitution": (_default(TwinConfig, "wall_restitution"), _num(0.0, 1.0)),
        "wall_height": (_default(TwinConfig, "wall_height"),
                        _num(1e-4, 1e3, unit="m", or_zero=True)),
    },
    "analytic": {
        "friction_model": (_default(AnalyticConfig, "friction_model"), _choice(FRICTION_MODELS)),
        "friction": (None, _num(0.0, 10.0)),
        "static_friction": (None, _num(0.0, 10.0)),
        "viscous_friction": (None, _num(0.0, 1e3, unit="1/s")),
        "footprint": (0.0, _num(0.0, 1e2, unit="m")),
    },
    "tracker": {
        # 0 (every control step) or one frame in 1000 s to 1 MHz.
        "rate": (_default(TrackerConfig, "rate"), _num(1e-3, 1e6, unit="Hz", or_zero=True)),
        "delay": (_default(TrackerConfig, "delay"), _TIME),
        "noise": (_default(TrackerConfig, "noise"), _num(0.0, 1e3, unit="m")),
        "seed": (_default(TrackerConfig, "seed"), _INT_SEED),
    },
}


BUILTIN = Path(__file__).parent / "scenarios"
"""Folder of the built-in scenarios (``lsan run paper_s56`` finds ``paper_s56.toml`` here)."""


def builtin_names() -> list[str]:
    """Names of the built-in scenarios."""
    return sorted(p.stem for p in BUILTIN.glob("*.toml"))


def load(path: str | Path) -> Scenario:
    """Read and validate a scenario file, or a built-in scenario by name."""
    import os
    import stat

    path = Path(path)
    if not path.exists() and (BUILTIN / f"{path.name}.toml").exists():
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

    feed = _feed(cfg["feed"], "feed" in raw, layout, fail)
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
        twin=_twin(cfg["twin"]),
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


def _twin(values: dict[str, Any]) -> TwinConfig:
    """`TwinConfig` from validated ``[twin]`` values: the contact preset, then explicit keys."""
    preset = CONTACT_MODES[values["contact"]]
    return TwinConfig(**{k: preset[k] if v is None and k in preset else v
                         for k, v in values.items()})


def _validate(raw: dict, source: str) -> dict[str, dict[str, Any]]:
    out = {}
    for section in raw:
        if section not in SCHEMA:
            raise ScenarioError(f"{source}: unknown section [{section}]; allowed: "
                                + ", ".join(f"[{s}]" for s in SCHEMA))
        if not isinstance(raw[section], dict):
            raise ScenarioError(f"{source}: [{section}] must be a table")
    for section, keys in SCHEMA.items():
        given = raw.get(section, {})
        for key in given:
            if key not in keys:
                raise ScenarioError(f"{source}: unknown key [{section}] {key}; allowed: "
                                    + ", ".join(keys))
        values = {}
        for key, (default, check) in keys.items():
            if key not in given:
                if default is _REQUIRED:
                    raise ScenarioError(f"{source}: [{section}] {key} is required")
                values[key] = tuple(default) if isinstance(default, list) else default
                continue
            if check is None:
                values[key] = given[key]
                continue
            try:
                values[key] = check(given[key])
            except _Bad as e:
                raise ScenarioError(f"{source}: [{section}] {key} = {_show(given[key])}: "
                                    f"must be {e}") from None
        out[section] = values
    return out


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


def _feed(f, given: bool, layout, fail):
    """The `lsan_mj.feed.FeedConfig` of ``[feed]``, or None when the table is absent."""
    if not given:
        return None
    from lsan_mj.feed import FeedConfig

    for key in ("rate", "inlets", "until"):
        if f[key] is None:
            raise fail(f"[feed] {key}", "missing", "a [feed] needs rate (objects/s), inlets "
                       "([[x, y], ...] m or \"random\") and until (s)")
    inlets = f["inlets"]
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


PLACEMENT_TRIES = 1000
"""Draws per object before `random_positions` gives up on a crowded surface."""
PLACEMENT_DENSITY = 0.4
"""Largest share of the surface the objects' footprints may cover for `random_positions`
(random sequential placement of discs jams near 0.55; beyond 0.4 it slows down sharply)."""


def random_positions(layout: Layout, count: int, rng: np.random.Generator, *,
                     size: float = 0.0, box: bool = False) -> np.ndarray:
    """``(count, 2)`` positions uniform over the cells of a layout, metres.

    With ``size`` r > 0 (the twin's objects: radius, or half side when ``box``), every
    position keeps r from every wall (each closed side of its cell, and each corner whose
    diagonal neighbour is missing) and from the other objects (centres 2 r apart:
    Euclidean, or along one axis at least for boxes, the twin's overlap rule in
    `lsan_mj.twin.model.start_positions`). The first draw is the plain uniform one (the
    same numbers as with r = 0); objects that break the rule are drawn again, in order,
    up to `PLACEMENT_TRIES` times each (`ValueError` if the surface is too crowded).
    """
    cell_size = np.array(layout.cell_size)
    cells = layout.cells[rng.integers(len(layout.cells), size=count)]
    pos = (cells + rng.uniform(size=(count, 2))) * cell_size
    if size <= 0:
        return pos
    if 2 * size >= cell_size.min():
        raise ValueError(f"objects of size {size:g} m do not fit a cell of "
                         f"{cell_size.min():g} m with clearance from its walls")
    footprint = (4.0 if box else math.pi) * size * size
    area = len(layout.cells) * float(np.prod(cell_size))
    if count * footprint > PLACEMENT_DENSITY * area:
        raise ValueError(f"{count} objects of size {size:g} m would cover "
                         f"{count * footprint / area:.0%} of the surface; random placement "
                         f"stops at {PLACEMENT_DENSITY:.0%} (fewer or smaller objects)")
    mask = np.pad(layout.mask, 1)

    def clear(k: int) -> bool:
        i, j = (int(v) for v in cells[k])
        u, v = pos[k] - cells[k] * cell_size  # in the cell, from its SW corner
        du, dv = (u, cell_size[0] - u), (v, cell_size[1] - v)
        for side in (0, 1):
            if not mask[i + 1 + (2 * side - 1), j + 1] and du[side] < size:
                return False
            if not mask[i + 1, j + 1 + (2 * side - 1)] and dv[side] < size:
                return False
        for sx in (0, 1):
            for sy in (0, 1):
                if (not mask[i + 1 + (2 * sx - 1), j + 1 + (2 * sy - 1)]
                        and math.hypot(du[sx], dv[sy]) < size):
                    return False
        d = np.abs(pos[:k] - pos[k])
        apart = (d >= 2 * size).any(-1) if box else np.hypot(d[:, 0], d[:, 1]) >= 2 * size
        return bool(apart.all())

    for k in range(count):
        for _ in range(PLACEMENT_TRIES):
            if clear(k):
                break
            cells[k] = layout.cells[rng.integers(len(layout.cells))]
            pos[k] = (cells[k] + rng.uniform(size=2)) * cell_size
        else:
            raise ValueError(f"cannot place {count} objects of size {size:g} m "
                             f"in {PLACEMENT_TRIES} draws each: the surface is too crowded "
                             "(fewer objects, smaller ones or another seed)")
    return pos


def _show(v) -> str:
    """A value as the error line shows it: one line, at most about 60 characters."""
    try:
        text = repr(v) if isinstance(v, str) else str(v)
    except RecursionError:
        text = "[[[..."
    text = text.replace("\n", "\\n")
    return text if len(text) <= 60 else text[:57] + "..."
