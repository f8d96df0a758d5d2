"""Walls along every boundary edge of the mask (outer margins and holes), with the
restitution the scenario asks for.
"""

from __future__ import annotations

import mujoco

from lsan_mj.layout import boundary_edges
from lsan_mj.scenario import Scenario
from lsan_mj.twin.model.params import WALL_SOLIMP, wall_height, wall_solref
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
    for k, (x0, y0, x1, y1, out) in enumerate(boundary_edges(layout)):
        sign = 1.0 if out[0] == "+" else -1.0
        if out[1] == "x":
            pos = [x0 + sign * thick / 2, (y0 + y1) / 2, zc]
            size = [thick / 2, (y1 - y0) / 2 + thick, hz]
        else:
            pos = [(x0 + x1) / 2, y0 + sign * thick / 2, zc]
            size = [(x1 - x0) / 2 + thick, thick / 2, hz]
        g = spec.worldbody.add_geom(name=_name("wall", k), default=wall_def,
                                    type=mujoco.mjtGeom.mjGEOM_BOX, pos=pos, size=size)
        g.solref = solref
        g.solimp = list(WALL_SOLIMP) + [0.5, 2.0]
        spec.worldbody.add_geom(default=vis, type=mujoco.mjtGeom.mjGEOM_BOX, pos=pos,
                                size=size, material="wall")
