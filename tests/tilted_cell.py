"""An object set at rest on one 4 m cell tilted about y (west high), as
tests/test_contact_physics.py and tests/test_kinematic_surface.py use it."""

import mujoco
import numpy as np

from lsan_mj.twin import model as mdl

CELL = 4.0  # m, the cell's side in both tests' one-cell scenarios


def tilt_commands(m: mujoco.MjModel, d: mujoco.MjData, tan_theta: float,
                  surface: mdl.KinematicSurface | None = None) -> None:
    """Command the cell's west actuators to CELL tan_theta and the east ones to 0 (the
    kinematic ``surface``'s commands in ``d.userdata``)."""
    h = CELL * tan_theta
    for (ia, ja), z in (((0, 0), h), ((0, 1), h), ((1, 0), 0.0), ((1, 1), 0.0)):
        if surface is None:
            d.ctrl[m.actuator(f"act_{ia}_{ja}").id] = z
        else:
            k = [tuple(a) for a in surface.layout.actuators].index((ia, ja))
            d.userdata[surface.ctrl_adr[k]] = z


def place_on_tilt(m: mujoco.MjModel, d: mujoco.MjData, shape: str, size: float,
                  tan_theta: float, y: float):
    """Object 0 at rest, aligned with the tilted plate, 1 m downhill of the high west edge
    at ``y``: its ``(start, downhill, theta)``."""
    theta = np.arctan(tan_theta)
    rest, _ = mdl.object_geometry(shape, size)
    normal = np.array([np.sin(theta), 0.0, np.cos(theta)])
    downhill = np.array([np.cos(theta), 0.0, -np.sin(theta)])
    start = np.array([0.0, y, CELL * tan_theta]) + downhill + rest * normal
    adr = m.jnt_qposadr[m.joint("obj_0").id]
    d.qpos[adr : adr + 3] = start
    quat = np.zeros(4)
    mujoco.mju_axisAngle2Quat(quat, [0.0, 1.0, 0.0], theta)
    d.qpos[adr + 3 : adr + 7] = quat
    sp = m.jnt_qposadr[m.joint("obj_0_spin").id]
    d.qpos[sp : sp + 4] = [1, 0, 0, 0]
    d.qvel[m.jnt_dofadr[m.joint("obj_0").id] :] = 0.0
    return start, downhill, theta
