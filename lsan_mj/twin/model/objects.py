"""The objects in the spec: a damped carrier on a free joint (the paper's viscous
friction) with the shape on an undamped ball joint, and its Coulomb friction.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from lsan_mj.scenario import Scenario
from lsan_mj.twin.model.params import (
    CARRIER_INERTIA_FRACTION,
    PUCK_HALF_HEIGHT,
    SHELL_MASS_FRACTION,
    object_geometry,
)
from lsan_mj.twin.names import name as _name


def _half_sphere_vertices(radius: float, rings: int = 6, segments: int = 16) -> list[float]:
    verts = [0.0, 0.0, radius]
    for r in range(rings):
        lat = (math.pi / 2) * r / rings  # 0 at the equator (flat face rim)
        for s in range(segments):
            lon = 2 * math.pi * s / segments
            verts += [radius * math.cos(lat) * math.cos(lon),
                      radius * math.cos(lat) * math.sin(lon), radius * math.sin(lat)]
    return verts


def _objects(spec: mujoco.MjSpec, scenario: Scenario, start: np.ndarray) -> None:
    """Add the objects at ``start`` ``(N, 2)`` m (`start_positions`, computed by the caller)."""
    objects = scenario.objects
    r, shape, m = objects.size, objects.shape, objects.mass
    rest, inertia_per_mass = object_geometry(shape, r)
    obj_def = spec.find_default("object")
    mu = objects.friction
    # [twin] rolling_friction c: torque c r N against spin about the normal and against
    # rolling (MuJoCo condim 6; friction[1], friction[2] are lengths, m). A sphere on a
    # cell then stops on slopes below c (a viscous b_f alone never stops it) and its spin
    # about the vertical, which sliding friction cannot reach, dies out. A frictionless
    # contact transmits no torque either (measured: c = 0.001 on tests/test_twin.py's
    # frictionless boxes moved the halving check to 2.21 %).
    c = scenario.twin.rolling_friction if mu > 0 else 0.0
    friction, condim = ([mu, c * r, c * r], 6) if c > 0 else ([mu, 0.0, 0.0], 3)
    if shape == "half-sphere":
        mesh = spec.add_mesh(name="half_sphere", uservert=_half_sphere_vertices(r))
        del mesh
    for k, (x, y) in enumerate(start):
        body = spec.worldbody.add_body(name=_name("obj", k), pos=[float(x), float(y), rest])
        body.mass = m * (1 - SHELL_MASS_FRACTION)
        body.explicitinertial = True
        body.ipos = [0.0, 0.0, 0.0]
        ic = CARRIER_INERTIA_FRACTION * m * inertia_per_mass
        body.inertia = [ic, ic, ic]
        free = body.add_freejoint(name=_name("obj", k))
        # The paper's viscous friction b_f (force -b_f m v on the translation, eq. eom) as
        # free-joint damping b_f m, N s/m. It also damps the carrier's rotation, which is
        # decoupled from the shell (ball joint at the centre of mass), so rolling is free.
        free.damping = [objects.viscous_friction * m, 0.0, 0.0]
        shell = body.add_body(name=_name("obj", k, "shell"))
        shell.mass = m * SHELL_MASS_FRACTION
        shell.explicitinertial = True
        shell.ipos = [0.0, 0.0, 0.0]
        shell.inertia = [m * inertia_per_mass] * 3
        shell.add_joint(name=_name("obj", k, "spin"), type=mujoco.mjtJoint.mjJNT_BALL)
        geom_kw = dict(name=_name("obj", k), default=obj_def, material="object",
                       friction=friction, condim=condim, solref=list(scenario.twin.solref),
                       # MuJoCo's midpoint 0.5 and power 2 (docs, "Solver parameters").
                       solimp=[*scenario.twin.solimp, 0.5, 2.0])
        if shape == "sphere":
            shell.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[r, 0, 0], **geom_kw)
        elif shape == "box":
            shell.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[r, r, r], **geom_kw)
        elif shape == "cylinder":
            shell.add_geom(type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                           size=[r, PUCK_HALF_HEIGHT * r, 0], **geom_kw)
        else:
            shell.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname="half_sphere",
                           pos=[0, 0, -rest], **geom_kw)
