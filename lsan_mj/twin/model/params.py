"""Parameters of the twin's model, pure numpy (no MuJoCo): physical constants with
their sources, servo, panel and wall parameters derived from a scenario, where objects start.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from lsan_mj import kinematics
from lsan_mj.layout import Layout, boundary_edges
from lsan_mj.scenario import Scenario

CORNER_NAMES = ("SW", "SE", "NE", "NW")

# Colours (RGBA, 0..1), not physics. The objects' orange is one constant: the model's
# "object" material and the video legend's swatch (lsan_mj.render.scene) both use it.
OBJECT_RGBA = (0.9, 0.3, 0.1, 1.0)

# -- physical constants (unit, source) ------------------------------------------------------

# Panel areal density, kg/m^2: 4 mm corrugated polypropylene sheet ("Coroplast"), about
# 0.7 kg/m^2 (the prototype's panels are corrugated plastic, paper "Experimental Prototype";
# manufacturer sheets list 4 mm sheet at 650-800 g/m^2). Used for every surface.
PANEL_AREAL_DENSITY = 0.7
# Panel thickness as a fraction of the shorter cell side (geometry only; 2 cm on the
# paper's 2 m cells, 3 mm on the prototype's 0.3 m cells, close to the 4 mm sheet).
PANEL_THICKNESS_RATIO = 0.01
# Moving mass of one actuator rod, kg: the Firgelli L12 100 mm model weighs 56 g in all
# (datasheet "L12 Series Miniature Linear Motion", mass); we put 30 g on the moving rod.
TIP_MASS = 0.03
# Mass of a corner shoe (the slider under the panel that rides on a tip), kg. 0.3 kg (a
# small linear-bearing carriage; ours): MuJoCo's soft contact gives more on a light body,
# and with 30 g shoes a 1 kg object sank 2.3-2.7 mm into a shoe's plate against 0.6 mm
# into the panel's own, a step at every plate edge (box valley -13.6 %, rolling sphere
# -5.5 %); at 0.3 kg: box valley -4.7 %, rolling sphere -1.2 % (docs/seams.md).
SHOE_MASS = 0.3
# Time-based parameters are physical (seconds), independent of the timestep, so that
# halving [twin] timestep changes the integration, not the model. A floor of a few
# timesteps applies only where the explicit integration needs it for stability; at every
# timestep up to 5 ms (the twin scenarios' 0.005 s and finer) no floor is active.
#
# Servo lag of the actuator's inner position loop, s: the slide is an overdamped servo
# (joint damping d, stiffness kp = d / tau_s). 4 ms: fast against every commanded lag
# (>= 0.2 s in our scenarios; the L12-I's 100 mm stroke takes 4.3 s at 23 mm/s), and the
# cascade's step response then stays within 2 % of the first-order lag for tau >= 0.2 s
# (its error is first order in tau_s / tau; tests/test_contact_physics.py). Floor
# SERVO_LAG_MIN_STEPS timesteps: with the armature kp tau_s^2 below, the explicit kp and
# implicit damping of one slide are stable for dt < (1 + sqrt 5) tau_s (linear analysis
# of MuJoCo's implicitfast step); the floor keeps dt <= 2 tau_s (inactive up to 8 ms).
SERVO_LAG = 0.004
SERVO_LAG_MIN_STEPS = 0.5
# Static sag the servo may show under its mean load when no speed limit sets kp, metres.
SERVO_SAG = 1e-4
# Equality (corner connect) solref timeconst, s: 4 ms, near-rigid (residuals < 0.5 mm in
# tests/test_check_kinematics.py). Floor 2 dt: MuJoCo clamps any smaller timeconst to 2 dt
# itself (MuJoCo docs, "Solver parameters": timeconst >= 2 dt, the refsafe flag), so above
# dt = 2 ms the connects are as stiff as the timestep allows (10 ms at 5 ms).
EQ_TIMECONST = 0.004
EQ_MIN_STEPS = 2.0
EQ_SOLIMP = (0.95, 0.99, 0.001)  # near-rigid connects (MuJoCo docs, "solimp")
# The one-row corner ("rod", `corner_rod`): the tendon's length as a multiple of the larger
# cell side (ours). The tip then sits d^2 / (2 rod) off the panel's plane at an in-plane
# offset d from the level corner, d <= W (1 / cos theta - 1) = 0.24 m on the paper's 2 m
# cells at full tilt (tan theta = l / W = 0.5): 0.014 mm at 1000 x 2 m, far below the
# 0.5 mm residual bound of tests/test_check_kinematics.py; double precision leaves
# ~1e-16 x 2 km = 2e-13 m of round-off on the length.
CORNER_ROD_RATIO = 1000.0
# Visibility group of the rods' sites and tendons: 5, hidden (MuJoCo's viewer and
# mjvOption show groups 0-2 by default).
HIDDEN_GROUP = 5
# Wall contact: the period of the contact's unit-mass spring, s (solref given as
# -stiffness, -damping; MuJoCo docs "Solver parameters", negative solref). 0.1 s: a 1 m/s
# object sinks v T / (2 pi) = 16 mm into the wall. Floor 20 timesteps: resolved by fewer
# steps the bounce's restitution drifts (measured: within 0.02 of the setting for e >= 0.5
# at 40 steps, 0.04 at 20 steps); the floor acts only at timesteps above 5 ms.
WALL_PERIOD = 0.1
WALL_PERIOD_MIN_STEPS = 20.0
WALL_SOLIMP = (0.99, 0.99, 0.001)
# Exit chute (ours, `lsan_mj.twin.model.walls._chute`): a frictionless ramp half a cell side
# long, as wide as the opening, falling away at tan = 0.5 from z = 0 at the side; an object
# that has left is parked (out of play) once its centre is PARK_DISTANCE past the side.
CHUTE_LENGTH = 0.5  # share of the cell side
CHUTE_SLOPE = 0.5  # tan of the ramp's fall
PARK_DISTANCE = 2.0  # object sizes past the side
# Puck (cylinder) half-height as a fraction of its radius: a puck 2 r wide, r/2 tall.
PUCK_HALF_HEIGHT = 0.25
# Share of an object's mass on its spinning shell; the rest sits on the damped carrier.
SHELL_MASS_FRACTION = 1e-3
# Carrier's rotational inertia relative to the object's (it only has to be non-zero).
CARRIER_INERTIA_FRACTION = 1e-3


@dataclasses.dataclass(frozen=True, kw_only=True)
class ActuatorParams:
    """Servo parameters of every surface actuator (derived by `actuator_params`)."""

    kp: float
    """Servo stiffness, N/m."""
    damping: float
    """Slide joint damping d, N s/m; the no-load speed at the force limit is F / d."""
    force_limit: float
    """Largest actuator force F, N."""
    time_constant: float
    """First-order lag of the command (`position` actuator ``timeconst``), s; 0 = none."""
    servo_lag: float
    """Lag of the inner loop, d / kp, s."""
    armature: float = 0.0
    """Reflected inertia on the slide, kg."""


DEFAULT_CORNERS = "shoe"
"""How a panel's three other corners are tied to their tips (`CORNER_DESIGNS`)."""
CORNER_DESIGNS = ("shoe", "rod")
"""``shoe``: a shoe on two in-plane slides at each corner held on the tip by a connect
equality (2 DOF, 3 rows), carrying the corner seam designs' plate at the tip; ``rod``: one
tendon-equality row per corner (`corner_rod`), no shoe: exact for the one-plate seams
(``overlap``, ``exact``); the corner designs' plates ride on the panel at the level
corners, short of the tips by the cell's stretch when tilted (docs/twin.md#speed)."""


def corner_rod(layout: Layout) -> float:
    """Length of the ``rod`` corners' tendons, m: `CORNER_ROD_RATIO` x the larger cell side."""
    return CORNER_ROD_RATIO * max(layout.cell_size)


DEFAULT_SEAM = "corner"
"""The seam design of the twin (docs/seams.md): crosses every ridge and valley the laws make
within 5 % of the paper's model, spheres and boxes."""
SEAMS = ("overlap", "bevel", "corner", "exact")
"""Seam designs of `panel_params` (docs/seams.md). ``corner``: exact footprint from four
plates; ``overlap``: one oversized plate (snags at ridges); ``exact``: one nominal plate
(gaps at valleys); ``bevel``: ``corner`` with chamfered convex-mesh plates (no better)."""
# Chamfer of the ``bevel`` design's plates: every top edge drops BEVEL_DROP (m; at most
# half the plate thickness) at the slope BEVEL_SLOPE (2 mm over 2 cm on the paper's 2 m
# cells, 1.5 mm over 15 mm on the prototype's 3 mm plates). Measured (docs/seams.md): a
# 1 kg sphere sinks 0.6 mm into a P1 plate but 2.3-2.7 mm into a shoe plate (MuJoCo's
# soft contact scales with the light shoe's inverse inertia), so the catch is a load step,
# not an edge; deeper chamfers (4 mm) only turn each seam into a groove.
BEVEL_DROP = 0.002
BEVEL_SLOPE = 0.1


def bevel_chamfer(layout: Layout) -> tuple[float, float]:
    """``(drop, width)`` of the ``bevel`` plates' chamfer, m."""
    drop = min(BEVEL_DROP, 0.5 * PANEL_THICKNESS_RATIO * min(layout.cell_size))
    return drop, drop / BEVEL_SLOPE


# Corner plates reach this far (as a fraction of the plate thickness) past the middle of
# the largest in-plane cell size the stroke allows, so that the two plates of an edge
# still overlap by one thickness at full tilt (docs/seams.md).
CORNER_PLATE_MARGIN = 0.5
# How far each corner plate reaches past the cell's true edges, as a fraction of its
# thickness. 0: exactly to them. Measured (docs/seams.md): any overhang, even 1 mm, stands
# above the neighbour at a ridge and stops a slow object there (0.3 m/s); without one a
# box object catches the neighbour's exposed plate edge on its front face at a valley
# (-13.6 % speed; spheres -1.3 %). A snag is worse than a speed loss: 0.
CORNER_PLATE_OVERHANG_RATIO = 0.0


@dataclasses.dataclass(frozen=True, kw_only=True)
class PanelParams:
    """Geometry and mass of every panel (derived by `panel_params`)."""

    mass: float
    """kg."""
    thickness: float
    """m."""
    lo: tuple[float, float]
    """Lower corner of the collision plate in the panel frame (x, y), m. For the
    ``corner`` design: of the SW corner plate (on the panel body, at P1)."""
    hi: tuple[float, float]
    """Upper corner of the collision plate in the panel frame (x, y), m. For the
    ``corner`` design: of the SW corner plate; the plates at P2, P3, P4 (on the shoes) are
    its mirror images about their corners."""
    seam: str = DEFAULT_SEAM
    """The seam design (one of `SEAMS`)."""


def panel_params(layout: Layout, *, seam: str = DEFAULT_SEAM) -> PanelParams:
    """Panel plate size for a seam design (docs/seams.md).

    ``seam = "corner"``: four coplanar plates per cell, one at each true
    corner (the panel's P1 and its three shoes, which the corner equalities hold on the
    actuator tips), each reaching from its corner a bit more than half-way across the
    largest in-plane size the stroke allows, ``sqrt(W^2 + l^2) / 2`` along x (likewise
    y). Their union ends on the cell's true edges at every pure pitch or pure roll, so
    neighbours meet at the shared tips: no gap, no overhang (with pitch and roll both
    non-zero the cell is a parallelogram in its own frame and the plate edges step by up
    to ``DZ2 sin(theta)`` along a seam). The default (`DEFAULT_SEAM`). ``"overlap"``: one
    plate covering the footprint at every tilt (snags at ridges). ``"exact"``: one nominal
    ``W x L`` plate (gaps at valleys). ``"bevel"``: ``corner`` with chamfered convex-mesh
    plates, reaching one chamfer width further inwards (`bevel_chamfer`; measured in
    docs/seams.md: the catch comes from the shoe plates' deeper contact sink, which a
    chamfer does not remove).
    """
    if seam not in SEAMS:
        raise ValueError(f"seam must be one of {SEAMS}, got {seam!r}")
    w, l_ = layout.cell_size
    thickness = PANEL_THICKNESS_RATIO * min(w, l_)
    mass = PANEL_AREAL_DENSITY * w * l_
    if seam == "exact":
        return PanelParams(mass=mass, thickness=thickness, lo=(0.0, 0.0), hi=(w, l_),
                           seam=seam)
    if seam in ("corner", "bevel"):
        # In the panel frame P2 = (W / cos(theta), 0) and P4 = (DZ2 sin(theta),
        # sqrt(L^2 + DZ2^2 cos(theta)^2)): the in-plane sizes peak at |DZ| = l.
        margin = CORNER_PLATE_MARGIN * thickness
        if seam == "bevel":
            # The two plates of an edge overlap by both chamfers at full tilt: no dip.
            margin += bevel_chamfer(layout)[1]
        ex = math.hypot(w, layout.stroke) / 2 + margin
        ey = math.hypot(l_, layout.stroke) / 2 + margin
        return PanelParams(mass=mass, thickness=thickness, lo=(0.0, 0.0), hi=(ex, ey),
                           seam=seam)
    # The footprint's corners in the panel frame over every drop pair the stroke allows.
    d = np.linspace(-layout.stroke, layout.stroke, 41)
    dz1, dz2 = np.meshgrid(d, d, indexing="ij")
    rot = kinematics.rotation(*kinematics.tilt(dz1, dz2, (w, l_)))
    corners = []
    for cx, cy in ((0, 0), (w, 0), (w, l_), (0, l_)):
        # Point of the cell's plane above (cx, cy): z = -DZ1 x / W - DZ2 y / L.
        p = np.stack(np.broadcast_arrays(cx, cy, -dz1 * cx / w - dz2 * cy / l_), -1)
        corners.append(np.einsum("...ji,...j->...i", rot, p))
    c = np.stack(corners)
    lo = (float(c[..., 0].min()), float(c[..., 1].min()))
    hi = (float(c[..., 0].max()), float(c[..., 1].max()))
    return PanelParams(mass=mass, thickness=thickness, lo=lo, hi=hi, seam=seam)


def object_geometry(shape: str, size: float) -> tuple[float, float]:
    """``(rest height of the centre of mass above the surface, shell inertia scale)``.

    Rest height in metres for a shape resting on its flat face (box, puck, half-sphere
    dome up) or on its pole (sphere). Second value: the body's largest principal moment
    of inertia per unit mass, m^2 (textbook solids).
    """
    r = size
    if shape == "sphere":
        return r, 0.4 * r * r
    if shape == "box":
        return r, (2.0 / 3.0) * r * r  # cube of half side r: I = m (2r)^2 / 6
    if shape == "cylinder":
        h = PUCK_HALF_HEIGHT * r
        return h, 0.25 * r * r + (2 * h) ** 2 / 12.0
    if shape == "half-sphere":
        return 3.0 * r / 8.0, 0.4 * r * r  # centroid 3r/8 above the flat face
    raise ValueError(f"unknown object shape {shape!r}")


def servo_lag(timestep: float) -> float:
    """The servo's inner-loop lag tau_s, s: `SERVO_LAG`, floored at
    `SERVO_LAG_MIN_STEPS` timesteps (stability of the explicit servo stiffness)."""
    return max(SERVO_LAG, SERVO_LAG_MIN_STEPS * timestep)


def eq_timeconst(timestep: float) -> float:
    """Corner-connect solref timeconst, s: `EQ_TIMECONST`, floored at `EQ_MIN_STEPS` dt."""
    return max(EQ_TIMECONST, EQ_MIN_STEPS * timestep)


def wall_period(timestep: float) -> float:
    """Wall contact spring period, s: `WALL_PERIOD`, floored at `WALL_PERIOD_MIN_STEPS` dt."""
    return max(WALL_PERIOD, WALL_PERIOD_MIN_STEPS * timestep)


def start_positions(scenario: Scenario) -> tuple[np.ndarray, np.ndarray]:
    """``(positions (N, 2) m, shift (N,) m)``: where the twin starts the objects.

    A scenario's positions are points (the paper's objects are point masses); the twin's
    objects have a size r (``[objects] size``: radius, or half side of a box). An object
    whose centre lies closer than r to a wall (every boundary edge of the mask, holes
    included) would start inside it and be expelled by the wall contact at a speed set by
    the contact stiffness. The twin moves it straight away from each such wall until its
    side touches it: a shift of at most r per wall (``shift``, reported by `lsan_mj.twin.run`
    as ``start_shift``). Objects that still overlap each other are refused with a
    `ScenarioError` naming both (there is no small shift that is right for both).
    """
    from lsan_mj.scenario import ScenarioError

    r = scenario.objects.size
    pos = np.array(scenario.objects.positions, float).copy()
    for x0, y0, x1, y1, out in boundary_edges(scenario.layout):
        axis = 0 if out[1] == "x" else 1
        along = 1 - axis
        lo, hi = sorted(((x0, y0)[along], (x1, y1)[along]))
        line = (x0, y0)[axis]
        inward = -1.0 if out[0] == "+" else 1.0
        # Objects beside this wall segment, within r of its line on the cell side.
        near = ((pos[:, along] >= lo) & (pos[:, along] <= hi)
                & (inward * (pos[:, axis] - line) < r))
        pos[near, axis] = line + inward * r
    shift = np.linalg.norm(pos - scenario.objects.positions, axis=-1)
    d = np.abs(pos[:, None, :] - pos[None, :, :])
    if scenario.objects.shape == "box":
        overlap = (d < 2 * r).all(-1)
    else:
        overlap = np.hypot(d[..., 0], d[..., 1]) < 2 * r
    np.fill_diagonal(overlap, False)
    if overlap.any():
        a, b = (int(v) for v in np.argwhere(overlap)[0])
        raise ScenarioError(
            f"[objects] positions[{a}] = {pos[a].round(4).tolist()} and positions[{b}] = "
            f"{pos[b].round(4).tolist()}: the twin's objects (size {r:g} m) would start "
            f"overlapping; place them at least {2 * r:g} m apart (or another seed)")
    return pos, shift


# -- the default actuator and the launch criterion --------------------------------------

# Margin of the default actuator's lag: a tip that stops rising decelerates the panel at
# most l / tau^2 (a first-order lag tau dZ/dt + Z = Z_com after a full-stroke step; the
# servo's 4 ms inner loop adds nothing at the end of a move). An object resting on it
# stays on when that is below g (it is held down by gravity alone); the default keeps
# half of g in hand: l / tau^2 = g / 2.
DEFAULT_LAG_MARGIN = 0.5


def default_time_constant(scenario: Scenario) -> float:
    """The twin's default actuator lag, s: ``sqrt(l / (DEFAULT_LAG_MARGIN g))``.

    Applied when a scenario names no actuator dynamics (``[actuators] time_constant`` and
    ``speed_limit`` both 0, the paper's ideal actuators, which rigid panels cannot follow:
    they would step a full stroke in milliseconds and throw the objects). It is the
    paper's own actuator model (section "Overview", tau dZ/dt + Z = Z_com) at the
    slowest-to-launch scale of the surface: 0.45 s on the paper's 1 m stroke at
    9.81 m/s^2 (paper_s56_twin, measured delivering, uses 0.5 s), 0.14 s on the
    prototype's 0.1 m (Firgelli L12-I, 100 mm), 4.5 s in the cm reading (g = 0.0981).
    """
    g = max(scenario.gravity, 1e-9)
    return math.sqrt(scenario.layout.stroke / (DEFAULT_LAG_MARGIN * g))


def twin_actuators(scenario: Scenario) -> tuple[Scenario, bool]:
    """``(scenario the twin runs, whether the default actuator was applied)``.

    The returned scenario names the lag the twin uses (`default_time_constant` when the
    scenario names none), so that its results, its saved scenario and an analytic run of
    that saved scenario all describe the same actuators.
    """
    act = scenario.actuators
    if act.time_constant > 0 or act.speed_limit > 0:
        return scenario, False
    tau = default_time_constant(scenario)
    return scenario.replace(actuators=dataclasses.replace(act, time_constant=tau)), True


def surface_deceleration(scenario: Scenario) -> float:
    """The largest downward acceleration, m/s^2, of a tip that stops rising (the moment
    an object on its panel is thrown if it exceeds g): a lag tau after a full-stroke step
    gives ``l / tau^2``; a speed limit v caps it at ``v / tau`` (a tip at v approaching
    its command through the lag), or ``v / tau_s`` without a lag (the servo's inner loop,
    `servo_lag`); ideal actuators stop within the servo lag, ``l / tau_s^2``."""
    act, stroke = scenario.actuators, scenario.layout.stroke
    tau_s = servo_lag(scenario.twin.timestep)
    tau = act.time_constant if act.time_constant > 0 else tau_s
    decel = stroke / tau ** 2
    if act.speed_limit > 0:
        decel = min(decel, act.speed_limit / tau)
    return decel


def describe_actuators(resolved: Scenario, default: bool) -> str:
    """One line for a twin run's header: the actuator it runs and where that comes from;
    ``(resolved, default)`` as `twin_actuators` returns them."""
    act, scenario = resolved.actuators, resolved
    parts = []
    if act.time_constant > 0:
        parts.append(f"first-order lag {act.time_constant:.3g} s")
    if act.speed_limit > 0:
        parts.append(f"speed limit {act.speed_limit:g} m/s")
    what = " and ".join(parts)
    if default:
        what += (f" (the default: the scenario names no actuator dynamics; sqrt(l / (g/2)) "
                 f"for stroke l = {scenario.layout.stroke:g} m, so a tip that stops "
                 f"rising decelerates at most g/2; give [actuators] time_constant to choose)")
    return what


def launch_warning(scenario: Scenario) -> str | None:
    """One line when the surface can out-decelerate gravity (`surface_deceleration` > g):
    objects resting on a panel that stops rising are then thrown. None otherwise."""
    decel, g = surface_deceleration(scenario), scenario.gravity
    if decel <= g:
        return None
    if g <= 0:
        return ("the actuators can launch objects: with gravity 0 nothing holds them on "
                "the panels, any motion of the surface throws them")
    tau_min = math.sqrt(scenario.layout.stroke / g)
    return (f"the actuators can launch objects: a tip that stops rising decelerates at up to "
            f"{decel:.3g} m/s^2 > g = {g:.3g} m/s^2 ([actuators] time_constant >= "
            f"{tau_min:.3g} s keeps it below g)")


def actuator_params(scenario: Scenario) -> ActuatorParams:
    """Servo parameters from ``scenario.actuators`` (see models/README.md).

    * speed limit v > 0: the slide is a DC-motor-like overdamped servo; damping
      ``d = F / v`` so the no-load speed at the force limit is exactly v (a datasheet's
      speed is the no-load speed), ``kp = d / tau_s``;
    * no speed limit: ``kp`` from a static sag of `SERVO_SAG` under the mean load,
      ``d = kp tau_s``;
    * force limit 0: ``F = max(4 x the weight one actuator can carry, kp l)``, i.e. the
      servo never saturates inside the stroke and the actuator is a linear lag.
    """
    layout, act, obj = scenario.layout, scenario.actuators, scenario.objects
    # Loads sized at standard gravity (9.81 m/s^2) even when a test turns gravity off.
    g = max(scenario.gravity, 9.81)
    dt = scenario.twin.timestep
    tau_s = servo_lag(dt)
    pp = panel_params(layout)
    n_obj = scenario.n_objects
    mean_load = g * (TIP_MASS + pp.mass + obj.mass * n_obj / len(layout.cells))
    carry = g * (TIP_MASS + 3 * SHOE_MASS + 4 * pp.mass + obj.mass * n_obj)
    if act.speed_limit > 0:
        force = act.force_limit if act.force_limit > 0 else 4.0 * carry
        damping = force / act.speed_limit
        kp = damping / tau_s
    else:
        kp = mean_load / SERVO_SAG
        damping = kp * tau_s
        force = act.force_limit if act.force_limit > 0 else max(4.0 * carry, kp * layout.stroke)
    # Reflected inertia of the drive (gear and lead screw; a geared lead-screw actuator's
    # reflected rotor inertia is large, thousands of kg for the L12's 100:1 gear): we give
    # the slide kp tau_s^2 (= d tau_s, a mechanical pole at 1 / tau_s), so the servo's
    # natural frequency is 1 / tau_s whatever hangs on the tip: omega dt <= 0.5 with the
    # floor on tau_s, stable with the explicit kp. Physical: it does not depend on dt.
    armature = kp * tau_s * tau_s
    return ActuatorParams(kp=kp, damping=damping, force_limit=force,
                          time_constant=act.time_constant, servo_lag=damping / kp,
                          armature=armature)


# -- spec construction ----------------------------------------------------------------------




def wall_height(scenario: Scenario) -> float:
    """Height of the walls' top above z = 0, metres (the stroke plus the margin)."""
    extra = scenario.twin.wall_height
    if extra <= 0:
        # Automatic: four object sizes, at least a fifth of the stroke.
        extra = max(4.0 * scenario.objects.size, 0.2 * scenario.layout.stroke)
    return scenario.layout.stroke + extra


def _kelvin_voigt_restitution(zeta: float) -> float:
    """Restitution of a unilateral linear spring-dashpot (unit frequency, damping ratio
    zeta) that lets go when its force reaches zero (Schwager & Poeschel, Phys. Rev. E 75,
    2007: the dashpot pulls before the spring returns to its rest length)."""
    if zeta >= 1.0:
        return 0.0
    wd = math.sqrt(1.0 - zeta * zeta)
    t = np.linspace(1e-6, math.pi / wd, 4001)
    decay = np.exp(-zeta * t)
    x = decay * np.sin(wd * t) / wd  # penetration, impact speed 1
    v = decay * (np.cos(wd * t) - zeta / wd * np.sin(wd * t))
    force = x + 2.0 * zeta * v  # k x + b v, k = 1, b = 2 zeta
    end = int(np.argmax(force <= 0.0)) if (force <= 0.0).any() else len(t) - 1
    return float(-v[end])


def wall_solref(scenario: Scenario) -> tuple[float, float]:
    """``(-stiffness, -damping)`` of the wall contacts for ``twin.wall_restitution``.

    A unit-mass spring-dashpot with period `wall_period` (`WALL_PERIOD` s; MuJoCo's
    negative solref: direct stiffness and damping of the reference acceleration), its
    damping ratio solved so that the contact, letting go when its force reaches zero,
    returns the impact speed times ``e`` (`_kelvin_voigt_restitution`, bisection).
    """
    e = scenario.twin.wall_restitution
    omega = 2 * math.pi / wall_period(scenario.twin.timestep)
    lo, hi = 0.0, 1.0
    for _ in range(40):
        mid = (lo + hi) / 2
        if _kelvin_voigt_restitution(mid) > e:
            lo = mid
        else:
            hi = mid
    zeta = (lo + hi) / 2
    return -omega * omega, -2 * zeta * omega
