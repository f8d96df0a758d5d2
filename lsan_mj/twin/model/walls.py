"""Walls along every boundary edge of the mask (outer margins and holes), with the
restitution the scenario asks for; with ``[reference] exit``, an opening in the wall there
(`lsan_mj.exits`) and a chute beyond it.
"""

from __future__ import annotations

import math

import mujoco

from lsan_mj.layout import boundary_edges
from lsan_mj.scenario import Scenario
from lsan_mj.twin.model.params import (
    CHUTE_LENGTH,
    CHUTE_SLOPE,
    WALL_SOLIMP,
    wall_height,
    wall_solref,
)
from lsan_mj.twin.names import name as _name


def _walls(spec: mujoco.MjSpec, scenario: Scenario) -> None:
    layout = scenario.layout
    w, l_ = layout.cell_size
    thick = 0.05 * min(w, l_)
    top = wall_height(scenario)
    bottom = -0.2 * layout.stroke - 0.05 * min(w, l_)
    hz = (top - bottom) / 2
    zc = (top + bottom) / 2
    wall_def, vis = spec.find_default("wall"), spec.find_default("visual")
    solref = list(wall_solref(scenario))
    ex = scenario.exit_opening()
    pieces = []
    for x0, y0, x1, y1, out in boundary_edges(layout):
        axis = 0 if out[1] == "x" else 1
        other = 1 - axis
        a0, a1 = (y0, y1) if axis == 0 else (x0, x1)  # the edge's extent along `other`
        edge = x0 if axis == 0 else y0
        side = 1 if out[0] == "+" else 0
        if ex is not None and (ex.axis, ex.side) == (axis, side) and abs(edge - ex.edge) < 1e-9 \
                and a0 - 1e-9 <= ex.span[0] and ex.span[1] <= a1 + 1e-9:
            # The exit: the wall stops either side of the opening.
            spans = [(a0, ex.span[0], True, False), (ex.span[1], a1, False, True)]
        else:
            spans = [(a0, a1, True, True)]
        for s0, s1, pad0, pad1 in spans:
            if s1 - s0 <= 1e-9:
                continue
            lo_, hi_ = s0 - thick * pad0, s1 + thick * pad1  # overlap the corners
            centre = [0.0, 0.0, zc]
            size = [0.0, 0.0, hz]
            centre[axis] = edge + (1.0 if side else -1.0) * thick / 2
            centre[other] = (lo_ + hi_) / 2
            size[axis], size[other] = thick / 2, (hi_ - lo_) / 2
            pieces.append((centre, size))
    for k, (pos, size) in enumerate(pieces):
        g = spec.worldbody.add_geom(name=_name("wall", k), default=wall_def,
                                    type=mujoco.mjtGeom.mjGEOM_BOX, pos=pos, size=size)
        g.solref = solref
        g.solimp = list(WALL_SOLIMP) + [0.5, 2.0]
        spec.worldbody.add_geom(default=vis, type=mujoco.mjtGeom.mjGEOM_BOX, pos=pos,
                                size=size, material="wall")
    if ex is not None:
        _chute(spec, scenario, ex, thick)


def _chute(spec: mujoco.MjSpec, scenario: Scenario, ex, thick: float) -> None:
    """A frictionless ramp outside the opening, falling away from the exit at
    `CHUTE_SLOPE`: an object that leaves the reference cell drops onto it and slides off
    the surface (the twin parks it once it is `PARK_DISTANCE` past the side)."""
    layout = scenario.layout
    side_len = layout.cell_size[1 - ex.axis]
    length = CHUTE_LENGTH * side_len
    width = ex.span[1] - ex.span[0]
    angle = math.atan(CHUTE_SLOPE)
    out = 1.0 if ex.side else -1.0
    centre = [0.0, 0.0, 0.0]
    centre[ex.axis] = ex.edge + out * (length / 2) * math.cos(angle)
    centre[1 - ex.axis] = (ex.span[0] + ex.span[1]) / 2
    # Its top surface starts at z = 0 (the lowest a panel's edge can be) at the side.
    centre[2] = -(length / 2) * math.sin(angle) - (thick / 2) * math.cos(angle)
    size = [0.0, 0.0, thick / 2]
    size[ex.axis], size[1 - ex.axis] = length / 2, width / 2
    # Rotated about the side's direction so that it falls away from the exit.
    tilt = out * angle if ex.axis == 0 else -out * angle
    axis = [0.0, 1.0, 0.0] if ex.axis == 0 else [1.0, 0.0, 0.0]
    quat = [math.cos(tilt / 2)] + [math.sin(tilt / 2) * a for a in axis]
    wall_def, vis = spec.find_default("wall"), spec.find_default("visual")
    spec.add_material(name="chute", rgba=[0.2, 0.7, 0.3, 0.8])
    spec.worldbody.add_geom(name="chute", default=wall_def, type=mujoco.mjtGeom.mjGEOM_BOX,
                            pos=centre, size=size, quat=quat)
    spec.worldbody.add_geom(default=vis, type=mujoco.mjtGeom.mjGEOM_BOX, pos=centre,
                            size=size, quat=quat, material="chute")
