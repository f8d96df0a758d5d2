"""The validated scenario: a frozen dataclass per section, each field's default and
source written once here (`lsan_mj.scenario.schema.SCHEMA` reads the defaults from them),
and the names the sections allow."""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from lsan_mj.controllers import LAWS
from lsan_mj.layout import Layout

CONTROLLERS = tuple(LAWS)
"""The laws ``[controller] name`` may name: the registry `lsan_mj.controllers.LAWS`."""
CONTACT_MODES: dict[str, dict[str, Any]] = {
    # Today's settings: MuJoCo's defaults (elliptic cone, impratio 1, no noslip, solref
    # (0.02 s, 1), solimp (0.9, 0.95, 1 mm)). Creep below the friction angle up to ~1.4 mm/s
    # (issue 7, measured).
    "default": {"cone": "elliptic", "impratio": 1.0, "noslip_iterations": 0,
                "solref": (0.02, 1.0), "solimp": (0.9, 0.95, 0.001)},
    # Friction studies: elliptic cone with impratio 10, the remedy MuJoCo's docs give for
    # slip ("Preventing slip": friction impedance above the normal one makes the soft
    # friction constraint stiffer without changing mu), plus the noslip post-solver
    # (MuJoCo docs, "Solver parameters": noslip_iterations) for what drift remains. With
    # impratio 1 a box resting along a cell axis at tan 0.95 mu crept 1.55 mm/s (mu 0.6;
    # issue 14), with 10: 0.0013 mm/s (scripts/friction_study.py, docs/twin.md). solimp
    # (0.01, 0.99, 0.5 mm): a contact's impedance ramps from 0.01 at first touch to 0.99 at
    # 0.5 mm depth (MuJoCo docs, "Solver parameters": solimp), so a corner coming down
    # takes its load gradually. With MuJoCo's (0.9, 0.95, 1 mm) a box sliding on the
    # diagonal had no contact in 74 of 300 steps, rocked at 0.35 rad/s rms and slid 1.7-2.4
    # % below mu off a cell axis (half-spheres up to -1.7 %); with this ramp it keeps its 4
    # contacts every step (0.0001 rad/s) and every shape slides within 0.7 % of mu up to mu
    # 1.0 (issue 14, scripts/friction_study.py). Objects rest 0.34 mm deep (0.11 mm).
    "friction": {"cone": "elliptic", "impratio": 10.0, "noslip_iterations": 10,
                 "solref": (0.02, 1.0), "solimp": (0.01, 0.99, 0.0005)},
}
"""Named contact presets of ``[twin] contact``: the values of cone, impratio,
noslip_iterations, solref and solimp it stands for."""
SURFACES = ("full", "kinematic")
"""What ``[twin] surface`` may name: "full", the panel mechanism (hinged panels on corner
shoes tied to the actuator tips, every part solved), or "kinematic", panels posed each step
from the actuator tips as mocap bodies, only the objects solved (`lsan_mj.twin.model.kinematic`,
docs/twin.md "Kinematic surface")."""
OBJECT_SHAPES = ("sphere", "box", "cylinder", "half-sphere")
START_STATES = ("level", "settled")
FRICTION_MODELS = ("viscous", "coulomb")


class ScenarioError(ValueError):
    """A scenario that cannot be run; the message names the key, the value and the rule."""


@dataclasses.dataclass(frozen=True, kw_only=True)
class FeedConfig:
    """``[feed]``: objects put on the surface during the run."""

    rate: float
    """Objects per second, > 0."""
    inlets: tuple[tuple[float, float], ...] | str
    """Points ``(x, y)`` (metres) used in turn, or ``"random"``."""
    until: float
    """s: no object is fed at or after this time (> 0)."""
    seed: int = 0
    """Random inlets: the seed of the draws."""

    def to_dict(self) -> dict:
        return {"rate": self.rate, "until": self.until, "seed": self.seed,
                "inlets": self.inlets if isinstance(self.inlets, str)
                else [list(p) for p in self.inlets]}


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
    full inclination; `lsan_mj.controllers.command.MultiCellLaw.break_away`). None: off."""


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

    ``contact`` names a preset of the five contact settings below (`CONTACT_MODES`);
    a key given explicitly in ``[twin]`` overrides its preset value.
    """

    contact: str = "default"
    """Contact preset, one of `CONTACT_MODES`: "default" (fast; soft contacts creep below the
    friction angle: a box at tan 0.95 mu 0.9-9 mm/s, mu 0.3-1.0) or "friction" (impratio 10
    and the noslip solver: creep-free statics for friction studies, costlier; docs/twin.md
    "Contact modes")."""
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
    solimp: tuple[float, float, float] = (0.9, 0.95, 0.001)
    """Contact impedance ``(dmin, dmax, width m)`` of the objects (MuJoCo ``solimp``,
    midpoint 0.5 and power 2; MuJoCo's default); the friction preset's is (0.01, 0.99,
    0.0005)."""
    wall_restitution: float = 1.0
    """Restitution of the walls at the margins, 0..1; 1 = elastic as in the paper."""
    wall_height: float = 0.0
    """Height of the walls above the highest actuator tip, metres; 0: automatic."""
    surface: str = "full"
    """How the panels are simulated, one of `SURFACES`: "full" (the mechanism) or
    "kinematic" (posed from the actuator tips, only the objects solved; for large
    surfaces, docs/twin.md "Kinematic surface")."""
    sleep: bool = False
    """MuJoCo's sleeping islands (docs/twin.md "Sleeping islands"): trees still within
    MuJoCo's ``sleep_tolerance`` (1 mm/s) for 10 steps are not solved, the surface's
    actuated ones included; the twin wakes a tree whose command changes and skips the
    physics steps while every tree sleeps. The "full" surface only."""
    rolling_friction: float = 0.0
    """Torsional and rolling resistance of the objects' contacts, dimensionless: MuJoCo's
    ``condim`` 6 with ``friction[1] = friction[2]`` = this x ``[objects] size`` (m), where
    ``[objects] friction`` > 0 (a frictionless contact has none); 0: ``condim`` 3, sliding
    friction only (spheres then never stop rolling on a cell the
    servos' sag tilts, nor spinning: docs/twin.md "Sleeping islands")."""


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
    feed: FeedConfig | None = None
    """``[feed]``: a `FeedConfig` (objects put on the surface during the run),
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
        """The scenario as TOML tables (`lsan_mj.scenario.write.to_dict`)."""
        from lsan_mj.scenario.write import to_dict

        return to_dict(self)

    def to_toml(self) -> str:
        """The scenario as TOML text (`lsan_mj.scenario.write.to_toml`)."""
        from lsan_mj.scenario.write import to_toml

        return to_toml(self)

    def exit_opening(self):
        """The `lsan_mj.exits.Exit` of ``[reference] exit``, or None."""
        if self.exit is None:
            return None
        from lsan_mj.exits import resolve

        return resolve(self.layout, self.reference, self.exit)

    def with_contact(self, mode: str) -> Scenario:
        """A copy whose twin runs the contact preset ``mode`` (`CONTACT_MODES`), all five
        of its settings (explicit keys of the file are replaced too)."""
        if mode not in CONTACT_MODES:
            raise ScenarioError(f"contact mode {mode!r}: must be one of "
                                + ", ".join(repr(m) for m in CONTACT_MODES))
        return self.replace(twin=dataclasses.replace(self.twin, contact=mode,
                                                     **CONTACT_MODES[mode]))
