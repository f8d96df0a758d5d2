"""One-cell cases with closed forms, on either surface (``[twin] surface``): an object set
at rest on a fixed tilt (`slide`: against ``g (sin - mu cos) t^2 / 2`` for a box, ``(5/7)
g sin t^2 / 2`` for a rolling sphere) and a box on a rising panel (`lift`: how deep it
sinks below its resting height). tests/test_kinematic_surface.py and
tests/test_contact_physics.py assert bounds on them; scripts/bench_large.py reports them.
"""

from __future__ import annotations

from collections.abc import Callable

import mujoco
import numpy as np

from lsan_mj import scenario as sc
from lsan_mj.layout import Layout
from lsan_mj.twin import model as mdl
from lsan_mj.twin.names import Addresses

__all__ = ["CELL", "one_cell", "tilt_commands", "place_on_tilt", "slide", "lift"]

CELL = 4.0
"""The side of `slide`'s cell, m (`tilt_commands`, `place_on_tilt`)."""
_ONE = Layout.grid(1, 1, cell_size=(CELL, CELL), stroke=1.0)
"""S(1,1)'s layout, for its element names (`tilt_commands`, `place_on_tilt`: one cell, one
object, whatever its size)."""


def one_cell(surface: str, *, cell: float, stroke: float, objects: str, extra: str = ""
             ) -> tuple[sc.Scenario, mujoco.MjModel, mujoco.MjData,
                        mdl.KinematicSurface | None, Callable[[], None]]:
    """S(1,1) of ``cell`` m and ``stroke`` m on ``surface`` (``"full"`` or
    ``"kinematic"``), 2.5 ms timestep; ``objects``: its ``[objects]`` keys, ``extra``: more
    ``[twin]`` keys and sections. Its ``(scenario, model, data at the home keyframe,
    KinematicSurface or None, step)``; ``step()`` advances one physics step."""
    s = sc.parse(f"""
[surface]
columns = 1
rows = 1
cell = [{cell}, {cell}]
stroke = {stroke}
[reference]
cell = [1, 1]
[objects]
{objects}
[twin]
surface = "{surface}"
timestep = 0.0025
{extra}
""")
    m = mdl.build_model(s)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    surf = mdl.KinematicSurface(m, s) if surface == "kinematic" else None

    def step() -> None:
        if surf is None:
            mujoco.mj_step(m, d)
        else:
            surf.step(m, d)

    return s, m, d, surf, step


def tilt_commands(m: mujoco.MjModel, d: mujoco.MjData, tan_theta: float,
                  surface: mdl.KinematicSurface | None = None) -> None:
    """Command a `CELL` m cell's west actuators to ``CELL tan_theta`` and the east ones to
    0 (the kinematic ``surface``'s commands in ``d.userdata``)."""
    h = CELL * tan_theta
    tips = [tuple(a) for a in _ONE.actuators]
    adr = surface.ctrl_adr if surface is not None else Addresses(m, _ONE).actuators
    for tip, z in (((0, 0), h), ((0, 1), h), ((1, 0), 0.0), ((1, 1), 0.0)):
        (d.ctrl if surface is None else d.userdata)[adr[tips.index(tip)]] = z


def place_on_tilt(m: mujoco.MjModel, d: mujoco.MjData, shape: str, size: float,
                  tan_theta: float, y: float) -> tuple[np.ndarray, np.ndarray, float]:
    """Object 0 at rest, aligned with the tilted plate, 1 m downhill of the high west edge
    at ``y`` (m): its ``(start, downhill, theta)``."""
    theta = np.arctan(tan_theta)
    rest, _ = mdl.object_geometry(shape, size)
    normal = np.array([np.sin(theta), 0.0, np.cos(theta)])
    downhill = np.array([np.cos(theta), 0.0, -np.sin(theta)])
    start = np.array([0.0, y, CELL * tan_theta]) + downhill + rest * normal
    names = Addresses(m, _ONE, 1)
    adr = names.object_qpos[0]
    d.qpos[adr : adr + 3] = start
    quat = np.zeros(4)
    mujoco.mju_axisAngle2Quat(quat, [0.0, 1.0, 0.0], theta)
    d.qpos[adr + 3 : adr + 7] = quat
    sp = names.object_spin_qpos[0]
    d.qpos[sp : sp + 4] = [1, 0, 0, 0]
    d.qvel[names.object_qvel[0] :] = 0.0
    return start, downhill, theta


def slide(surface: str, shape: str, mu: float, tan_theta: float, y: float = 2.0
          ) -> tuple[float, float]:
    """Downhill distance (m) after 0.8 s of a 0.1 m ``shape`` set at rest on a `CELL` m
    cell tilted about y (west high, held 0.75 s first), and the textbook's."""
    h = CELL * tan_theta
    s, m, d, surf, step = one_cell(
        surface, cell=CELL, stroke=max(h, 0.1), objects=f"""
positions = [[3.5, 2.0]]
shape = "{shape}"
size = 0.1
friction = {mu}
viscous_friction = 0.0""")
    tilt_commands(m, d, tan_theta, surf)
    for _ in range(300):
        step()
    start, downhill, theta = place_on_tilt(m, d, shape, 0.1, tan_theta, y)
    adr = Addresses(m, s.layout, 1).object_qpos[0]
    n = round(0.8 / m.opt.timestep)
    for _ in range(n):
        step()
    if d.warning.number.sum():
        raise RuntimeError(f"MuJoCo warnings on the tilt: {d.warning.number}")
    t, g = n * m.opt.timestep, -m.opt.gravity[2]  # m/s^2, the model's (the scenario's)
    dist = float(np.dot(d.qpos[adr : adr + 3] - start, downhill))
    if shape == "sphere":
        return dist, (5.0 / 7.0) * g * np.sin(theta) * t * t / 2
    return dist, g * (np.sin(theta) - mu * np.cos(theta)) * t * t / 2


def lift(surface: str, carry: bool = True, cone: str = "elliptic") -> np.ndarray:
    """A 0.1 m box resting on a 1 m cell whose four tips rise 0.4 m through a 0.5 s lag
    (their deceleration stays below g: nothing is thrown); its height above the SW tip
    during the first 0.5 s of the rise, less the resting one, m. ``carry`` False: the
    kinematic plates posed without their motion given to the contacts (the control)."""
    s, m, d, surf, step = one_cell(surface, cell=1.0, stroke=0.5, objects="""
positions = [[0.5, 0.5]]
shape = "box"
size = 0.1""", extra=f"cone = \"{cone}\"\n[actuators]\ntime_constant = 0.5")
    if not carry:
        surf.carry = lambda data: None
    for _ in range(200):  # settle
        step()
    names = Addresses(m, s.layout, 1)
    obj = names.object_qpos[0] + 2  # its height
    if surf is None:  # the SW tip is layout.actuators[0]
        tip, state, ctrl = names.slide_qpos[0], d.qpos, names.actuators
    else:
        tip, state, ctrl = surf.height_adr[0], d.userdata, surf.ctrl_adr
    rest = d.qpos[obj] - state[tip]
    (d.ctrl if surf is None else d.userdata)[ctrl] = 0.4
    gap = []
    for _ in range(200):
        step()
        gap.append(d.qpos[obj] - state[tip] - rest)
    if state[tip] <= 0.25:
        raise RuntimeError(f"the panel rose only {state[tip]:.3f} m of 0.4")
    return np.array(gap)
