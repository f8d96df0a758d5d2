"""The surface in the spec: actuator slides and servos, hinged panels, their corners tied
to the tips (shoes and connect equalities, or one-row rods), the seam plates; or
open-chain panels for the benchmark.
"""

from __future__ import annotations

import math

import mujoco

from lsan_mj.layout import CORNERS
from lsan_mj.scenario import Scenario
from lsan_mj.twin.model.params import (
    CORNER_PLATE_OVERHANG_RATIO,
    DEFAULT_CORNERS,
    EQ_SOLIMP,
    HIDDEN_GROUP,
    SHOE_MASS,
    TIP_MASS,
    ActuatorParams,
    PanelParams,
    actuator_params,
    corner_rod,
    eq_timeconst,
)
from lsan_mj.twin.names import name as _name


def _actuated_panels(spec: mujoco.MjSpec, scenario: Scenario, pp: PanelParams, *,
                     corners: str = DEFAULT_CORNERS) -> None:
    """Panels hung on their SW tips by pitch and roll hinges, each other corner tied to its
    actuator tip (`CORNER_DESIGNS`): ``"shoe"`` a shoe on two in-plane slides and a
    connect equality (3 rows), which carries the corner seam designs' plate on the tip;
    ``"rod"`` one row, `_corner_rod`, the plates riding on the panel."""
    layout, dt = scenario.layout, scenario.twin.timestep
    w, l_ = layout.cell_size
    tips = _tips(spec, scenario, pp)
    vis, col = spec.find_default("visual"), spec.find_default("panel")
    eq_solref = [eq_timeconst(dt), 1.0]
    eq_solimp = list(EQ_SOLIMP) + [0.5, 2.0]
    if corners == "rod":
        for (ia, ja), tip in tips.items():
            tip.add_site(name=_name("tip", ia, ja), group=HIDDEN_GROUP)
    for i, j in layout.cells:
        parent = tips[(i, j)]
        panel = parent.add_body(name=_name("cell", i, j))
        panel.add_joint(name=_name("pitch", i, j), type=mujoco.mjtJoint.mjJNT_HINGE,
                        axis=[0, 1, 0])
        panel.add_joint(name=_name("roll", i, j), type=mujoco.mjtJoint.mjJNT_HINGE,
                        axis=[1, 0, 0])
        _plates(panel, pp, w, l_, i, j, vis, col, all_corners=corners == "rod")
        for c in (1, 2, 3):
            if corners == "rod":
                eq = _corner_rod(spec, panel, layout, i, j, c)
            else:
                eq = _shoe(spec, panel, pp, w, l_, i, j, c, vis, col)
            eq.solref = eq_solref
            eq.solimp = eq_solimp


def _shoe(spec, panel, pp, w, l_, i, j, c, vis, col):
    """Corner ``c``'s shoe: a body on two slides in the panel plane, its origin held on the
    corner's tip by a connect equality; returns the equality."""
    di, dj = CORNERS[c]
    shoe = panel.add_body(name=_name("shoe", i, j, c), pos=[di * w, dj * l_, 0.0])
    shoe.mass = SHOE_MASS
    shoe.explicitinertial = True
    shoe.ipos = [0.0, 0.0, 0.0]
    shoe.inertia = [1e-6, 1e-6, 1e-6]
    shoe.add_joint(name=_name("shoe", i, j, c, "x"), type=mujoco.mjtJoint.mjJNT_SLIDE,
                   axis=[1, 0, 0])
    shoe.add_joint(name=_name("shoe", i, j, c, "y"), type=mujoco.mjtJoint.mjJNT_SLIDE,
                   axis=[0, 1, 0])
    eq = spec.add_equality(name=_name("corner", i, j, c), type=mujoco.mjtEq.mjEQ_CONNECT,
                           objtype=mujoco.mjtObj.mjOBJ_BODY, name1=_name("shoe", i, j, c),
                           name2=_name("tip", i + di, j + dj))
    eq.data[:3] = [0.0, 0.0, 0.0]  # anchor: the shoe's origin, in the shoe frame
    if pp.seam in ("corner", "bevel"):
        # The shoe sits on the cell's true corner (on the panel plane) at every
        # tilt: its plate's outer edges lie on the cell's edges.
        _corner_plate(shoe, pp, c, _name("shoe", i, j, c), vis, col)
    return eq


def _corner_rod(spec, panel, layout, i, j, c):
    """Corner ``c`` as one constraint row: a spatial tendon ``corner_{i}_{j}_{c}`` from the
    corner's tip (site ``tip_*``) to a site `corner_rod` below the panel's level corner
    along its normal, held at that length by a tendon equality. The tip then lies on the
    sphere of that radius about the site: on the panel's plane but for ``d^2 / 2 rod`` at
    an in-plane offset ``d`` from the level corner (the cell's stretch, ``W (1 / cos theta
    - 1)`` along x; 0.014 mm on the paper's 2 m cells at full tilt), and the row's force
    acts along the panel's normal, as the shoe's sliding does. Returns the equality."""
    di, dj = CORNERS[c]
    w, l_ = layout.cell_size
    corner = _name("corner", i, j, c)
    panel.add_site(name=corner, pos=[di * w, dj * l_, -corner_rod(layout)],
                   group=HIDDEN_GROUP)
    tendon = spec.add_tendon(name=corner, group=HIDDEN_GROUP)
    tendon.wrap_site(_name("tip", i + di, j + dj))
    tendon.wrap_site(corner)
    eq = spec.add_equality(name=corner, type=mujoco.mjtEq.mjEQ_TENDON,
                           objtype=mujoco.mjtObj.mjOBJ_TENDON, name1=corner)
    eq.data[:5] = [0.0] * 5  # no tendon2: held at its length at qpos0 (level, the rod)
    return eq


def _tips(spec: mujoco.MjSpec, scenario: Scenario, pp: PanelParams, *,
          rods: bool = True) -> dict:
    """Every actuator: its tip on a vertical slide and its position servo (the actuator
    model, `actuator_params`; the kinematic surface integrates the same in numpy,
    `lsan_mj.twin.model.tip_servos`, tested against this); ``rods``: with the visual rods.
    Returns ``{(ia, ja): tip body}``."""
    layout = scenario.layout
    w, l_ = layout.cell_size
    stroke = layout.stroke
    ap = actuator_params(scenario)
    world = spec.worldbody
    tips = {}
    for ia, ja in layout.actuators:
        tip = _slide_body(world, _name("tip", ia, ja), _name("slide", ia, ja),
                          [ia * w, ja * l_, 0.0], stroke, ap)
        if rods:
            _rod(spec, tip, scenario, pp)
        tips[(ia, ja)] = tip
        act = spec.add_actuator(name=_name("act", ia, ja), target=_name("slide", ia, ja),
                                trntype=mujoco.mjtTrn.mjTRN_JOINT)
        # The command filter gets tau - tau_s: the servo's own lag tau_s in series makes
        # the cascade's mean lag exactly tau (first moments add), so the step response is
        # the configured first-order lag to second order in tau_s / tau.
        filt = ap.time_constant - ap.servo_lag
        act.set_to_position(kp=ap.kp, kv=0.0, timeconst=filt if filt > 0 else -1)
        act.actearly = True  # force from the updated filter state: no extra step of delay
        act.ctrlrange = [0.0, stroke]
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.forcerange = [-ap.force_limit, ap.force_limit]
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
    return tips


def _rod(spec: mujoco.MjSpec, tip, scenario: Scenario, pp: PanelParams) -> None:
    """Visual rod on ``tip``: the actuator's body below it (the mechanism's and the
    kinematic surface's)."""
    w, l_ = scenario.layout.cell_size
    stroke = scenario.layout.stroke
    tip.add_geom(default=spec.find_default("visual"), type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                 fromto=[0, 0, -stroke - 0.1 * stroke, 0, 0, -pp.thickness],
                 size=[0.01 * min(w, l_), 0, 0], material="rod")


def _plates(panel, pp, w, l_, i, j, vis, col, *, all_corners: bool = False) -> None:
    """The panel's plates and inertia. With ``all_corners`` (a panel without shoes: the
    open chain, the kinematic surface), the "corner" and "bevel" seams' other three corner
    plates too, named as the mechanism's shoe plates, at the level cell's corners."""
    t = pp.thickness
    if pp.seam in ("corner", "bevel"):
        # The SW corner plate, from P1 (the panel origin) towards the cell's interior.
        _corner_plate(panel, pp, 0, _name("cell", i, j), vis, col)
        for c in (1, 2, 3) if all_corners else ():
            di, dj = CORNERS[c]
            _corner_plate(panel, pp, c, _name("shoe", i, j, c), vis, col,
                          origin=(di * w, dj * l_))
    else:
        cx, cy = (pp.lo[0] + pp.hi[0]) / 2, (pp.lo[1] + pp.hi[1]) / 2
        hx, hy = (pp.hi[0] - pp.lo[0]) / 2, (pp.hi[1] - pp.lo[1]) / 2
        # Collision plate: top face in the plane of the actuator tips (panel z = 0).
        panel.add_geom(name=_name("cell", i, j), default=col, type=mujoco.mjtGeom.mjGEOM_BOX,
                       size=[hx, hy, t / 2], pos=[cx, cy, -t / 2])
        if vis is not None:
            panel.add_geom(default=vis, type=mujoco.mjtGeom.mjGEOM_BOX,
                           size=[hx, hy, t / 2 * 0.99], pos=[cx, cy, -t / 2],
                           material="panel")
    panel.mass = pp.mass
    panel.explicitinertial = True
    panel.ipos = [w / 2, l_ / 2, -t / 2]
    panel.inertia = [pp.mass * (l_ * l_ + t * t) / 12, pp.mass * (w * w + t * t) / 12,
                     pp.mass * (w * w + l_ * l_) / 12]


def _corner_plate(body, pp, c, name, vis, col, origin=(0.0, 0.0)) -> None:
    """Corner plate ``c`` (0..3 = SW, SE, NE, NW) of the ``corner`` seam design: a thin box,
    top face on the cell's plane (z = 0 in ``body``'s frame), reaching ``pp.hi`` from the
    corner ``origin`` towards the cell's interior and `CORNER_PLATE_OVERHANG_RATIO` times
    its thickness past the corner outwards."""
    t = pp.thickness
    di, dj = CORNERS[c]
    e = CORNER_PLATE_OVERHANG_RATIO * t
    hx, hy = pp.hi[0] / 2 + e / 2, pp.hi[1] / 2 + e / 2
    pos = [origin[0] + (1 - 2 * di) * (hx - e), origin[1] + (1 - 2 * dj) * (hy - e), -t / 2]
    if pp.seam == "bevel":
        body.add_geom(name=name, default=col, type=mujoco.mjtGeom.mjGEOM_MESH,
                      meshname="bevel_plate", pos=pos)
    else:
        body.add_geom(name=name, default=col, type=mujoco.mjtGeom.mjGEOM_BOX,
                      size=[hx, hy, t / 2], pos=pos)
    # Visual copy just below the collision top; a different depth per corner keeps the
    # overlapping plates from z-fighting in the viewer. None: no visual copy.
    if vis is None:
        return
    vpos = list(pos)
    vpos[2] -= (c + 1) * 1e-3 * t
    body.add_geom(default=vis, type=mujoco.mjtGeom.mjGEOM_BOX,
                  size=[hx, hy, t / 2 * 0.99], pos=vpos, material="panel")


def _bevel_plate_vertices(pp: PanelParams, drop: float, width: float) -> list[float]:
    """Vertices of a ``bevel`` corner plate (convex hull, centred like `_corner_plate`'s
    box): the top face (z = t/2) is the plate rectangle inset by ``width`` on every side,
    a chamfer drops ``drop`` to the full rectangle, vertical sides below. Symmetric, so one
    mesh serves all four corners."""
    t = pp.thickness
    hx, hy = pp.hi[0] / 2, pp.hi[1] / 2
    verts = []
    for ax, ay, z in ((hx - width, hy - width, t / 2), (hx, hy, t / 2 - drop),
                      (hx, hy, -t / 2)):
        for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            verts += [sx * ax, sy * ay, z]
    return verts


def _slide_body(parent, name: str, joint: str, pos, stroke: float, ap: ActuatorParams):
    """A body of an actuator rod's moving mass on a vertical slide over the stroke, with the
    servo's damping and armature (`actuator_params`)."""
    body = parent.add_body(name=name, pos=pos)
    body.mass = TIP_MASS
    body.explicitinertial = True
    body.ipos = [0.0, 0.0, 0.0]
    body.inertia = [1e-6, 1e-6, 1e-6]
    j = body.add_joint(name=joint, type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1],
                       range=[0.0, stroke])
    j.damping = [ap.damping, 0.0, 0.0]
    j.armature = ap.armature
    return body


def _open_chain_panels(spec: mujoco.MjSpec, scenario: Scenario, pp: PanelParams) -> None:
    layout = scenario.layout
    w, l_ = layout.cell_size
    stroke = layout.stroke
    ap = actuator_params(scenario)
    vis, col = spec.find_default("visual"), spec.find_default("panel")
    for i, j in layout.cells:
        base = _slide_body(spec.worldbody, _name("oc", i, j), _name("oc_z", i, j),
                           [i * w, j * l_, 0.0], stroke, ap)
        panel = base.add_body(name=_name("cell", i, j))
        amax = math.atan(stroke / min(w, l_))
        for jname, axis in (("pitch", [0, 1, 0]), ("roll", [1, 0, 0])):
            jh = panel.add_joint(name=_name(jname, i, j), type=mujoco.mjtJoint.mjJNT_HINGE,
                                 axis=axis)
            # Angular servo damping: the panel's inertia about the hinge times 1/tau_s.
            jh.damping = [pp.mass * max(w, l_) ** 2 / 3 / ap.servo_lag, 0.0, 0.0]
            a = spec.add_actuator(name=_name("oc", jname, i, j), target=_name(jname, i, j),
                                  trntype=mujoco.mjtTrn.mjTRN_JOINT)
            a.set_to_position(kp=jh.damping[0] / ap.servo_lag, kv=0.0)
            a.ctrlrange = [-amax, amax]
            a.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        # No shoes on an open chain: the other three corner plates ride on the panel
        # (same geoms and contacts as the actuated surface).
        _plates(panel, pp, w, l_, i, j, vis, col, all_corners=True)
        a = spec.add_actuator(name=_name("oc_z", i, j), target=_name("oc_z", i, j),
                              trntype=mujoco.mjtTrn.mjTRN_JOINT)
        a.set_to_position(kp=ap.kp, kv=0.0)
        a.ctrlrange = [0.0, stroke]
        a.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
