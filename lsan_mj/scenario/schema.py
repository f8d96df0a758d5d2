"""The schema of scenario files: section -> key -> (default, checker), the bounds of every
number, and `validate` of a TOML document against it (one line naming the key, the value
and what is allowed)."""

from __future__ import annotations

import math
from typing import Any

from lsan_mj import limits
from lsan_mj.layout import Layout
from lsan_mj.scenario.config import (
    CONTACT_MODES,
    CONTROLLERS,
    FRICTION_MODELS,
    OBJECT_SHAPES,
    START_STATES,
    SURFACES,
    ActuatorConfig,
    AnalyticConfig,
    ControllerConfig,
    ObjectsConfig,
    Scenario,
    ScenarioError,
    TrackerConfig,
    TwinConfig,
)

_REQUIRED = object()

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


def _flag(v):
    """A checker of a TOML boolean (true or false, not a number)."""
    if not isinstance(v, bool):
        raise _Bad("true or false")
    return v


def _pair(item, second=None):
    """Two values, each through ``item`` (the second through ``second`` when given)."""
    def check(v):
        if not isinstance(v, list) or len(v) != 2:
            raise _Bad("a list of two values")
        return (item(v[0]), (second or item)(v[1]))

    return check


def _items(*items):
    """A checker of a list of ``len(items)`` values, each by its own checker."""
    def check(v):
        if not isinstance(v, list) or len(v) != len(items):
            raise _Bad(f"a list of {len(items)} values")
        return tuple(item(x) for item, x in zip(items, v, strict=True))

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
    dataclasses of `lsan_mj.scenario.config`, with their sources);
    `SCHEMA` reads them from there."""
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
        # (timeconst s, dampratio): a dampratio below 0.1 leaves contacts all but undamped
        # (the creep-floor rest test read 6.2 m/s at 0.01, 0.73 mm/s at 0.1 as at MuJoCo's
        # default 1; prototype_t, measured, issue 17).
        "solref": (None, _pair(_num(0.0, 1e3, lo_open=True, unit="s"),
                               _num(0.1, 1e3, why="dampratio; below 0.1 contacts do not "
                                    "settle"))),
        # MuJoCo clamps an impedance to [0.0001, 0.9999] (mjMINIMP, mjMAXIMP).
        "solimp": (None, _items(_num(1e-4, 0.9999), _num(1e-4, 0.9999),
                                _num(0.0, 1.0, lo_open=True, unit="m"))),
        "wall_restitution": (_default(TwinConfig, "wall_restitution"), _num(0.0, 1.0)),
        "wall_height": (_default(TwinConfig, "wall_height"),
                        _num(1e-4, 1e3, unit="m", or_zero=True)),
        "surface": (_default(TwinConfig, "surface"), _choice(SURFACES)),
        "sleep": (_default(TwinConfig, "sleep"), _flag),
        # Rolling resistance coefficients: 0.001-0.0015 hardened steel balls on steel,
        # 0.01-0.015 car tyres on concrete (Wikipedia, "Rolling resistance", table of
        # coefficients); 0.1 holds a ball on a 6 degree slope: the bound.
        "rolling_friction": (_default(TwinConfig, "rolling_friction"), _num(0.0, 0.1)),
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


def _show(v) -> str:
    """A value as the error line shows it: one line, at most about 60 characters."""
    try:
        text = (repr(v) if isinstance(v, str) else str(v).lower() if isinstance(v, bool)
                else str(v))
    except RecursionError:
        text = "[[[..."
    text = text.replace("\n", "\\n")
    return text if len(text) <= 60 else text[:57] + "..."
