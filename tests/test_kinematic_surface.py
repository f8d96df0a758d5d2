"""The kinematic surface (``[twin] surface = "kinematic"``, `lsan_mj.twin.model.kinematic`)
against the paper's kinematics, textbook mechanics and the full mechanism.

* pose: every plate on the plane through its cell's tips, rotated by ``Ry(theta) Rx(phi)``;
* lift: an object on a rising panel rides it (and sinks into it without the plates'
  velocity: the control that shows the check can fail);
* slide on a fixed tilt: s(t) = g (sin - mu cos) t^2 / 2 (boxes), (5/7) g sin t^2 / 2
  (rolling spheres), as tests/test_contact_physics.py asks of the mechanism;
* cross-engine: arrival times against the full twin on track10 and paper_s56_twin
  (docs/twin.md "Kinematic surface" states the figures these bounds come from).
"""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np
import pytest
from tilted_cell import place_on_tilt, tilt_commands

from lsan_mj import kinematics, twin
from lsan_mj import scenario as sc
from lsan_mj.twin import model as mdl
from lsan_mj.twin.environment import make_physics
from lsan_mj.twin.names import Addresses

G = 9.81


def _one_cell(surface: str, *, cell: float, stroke: float, objects: str, extra: str = ""):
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
    surf = mdl.KinematicSurface(m, s.layout) if surface == "kinematic" else None

    def step():
        if surf is None:
            mujoco.mj_step(m, d)
        else:
            surf.step(m, d)

    return s, m, d, surf, step


_TWO = "[surface]\ncolumns = 2\nrows = 2\n[reference]\ncell = [1, 1]\n"


def test_bad_surface_is_one_clear_error():
    with pytest.raises(sc.ScenarioError, match=r"\[twin\] surface = 'rigid': must be one of "
                                                r"'full', 'kinematic'"):
        sc.parse(_TWO + "[twin]\nsurface = \"rigid\"\n")
    assert sc.parse(_TWO).twin.surface == "full"


def test_scenario_round_trips_the_surface():
    s = sc.parse(_TWO + "[twin]\nsurface = \"kinematic\"\n")
    assert sc.parse(s.to_toml()).twin.surface == "kinematic"


def test_tilt_quaternion_is_the_papers_rotation():
    rng = np.random.default_rng(0)
    theta, phi = rng.uniform(-0.5, 0.5, (2, 20))
    quat = mdl.kinematic.tilt_quaternion(theta, phi)
    rot = kinematics.rotation(theta, phi)
    for q, r in zip(quat, rot, strict=True):
        mat = np.zeros(9)
        mujoco.mju_quat2Mat(mat, q)
        np.testing.assert_allclose(mat.reshape(3, 3), r, atol=1e-12)


def test_model_solves_only_tips_and_objects():
    s = sc.load("paper_s56_twin")
    full = mdl.build_model(s)
    kin = mdl.build_model(s.replace(twin=dataclasses.replace(s.twin, surface="kinematic")))
    lay = s.layout
    assert kin.nmocap == len(lay.cells) and kin.neq == 0
    assert kin.nv == len(lay.actuators) + 9 * s.n_objects  # free joint + spin ball each
    assert full.nv == kin.nv + 8 * len(lay.cells)  # two hinges and three shoes' slides


def test_plates_lie_on_the_plane_through_the_tips():
    # S(2,2) with a random planar command: every plate's corner on its cell's plane.
    s = sc.parse("""
[surface]
columns = 2
rows = 2
cell = [1.0, 1.5]
stroke = 0.5
[reference]
cell = [1, 1]
[twin]
surface = "kinematic"
""")
    m = mdl.build_model(s)
    d = mujoco.MjData(m)
    surf = mdl.KinematicSurface(m, s.layout)
    h = kinematics.length_update([0.2, -0.15], [0.1, -0.25], (0, 0)) + 0.25
    adr = Addresses(m, s.layout)
    d.qpos[adr.slide_qpos] = h[s.layout.actuator_mask]
    surf.pose(d)
    mujoco.mj_kinematics(m, d)
    w, l_ = s.layout.cell_size
    theta, phi = kinematics.cell_angles(h, (w, l_))
    from lsan_mj.layout import CORNERS

    for (i, j), body in zip(s.layout.cells, adr.panel_bodies, strict=True):
        np.testing.assert_allclose(d.xmat[body].reshape(3, 3),
                                   kinematics.rotation(theta[i, j], phi[i, j]), atol=1e-12)
        np.testing.assert_allclose(d.xpos[body], [i * w, j * l_, h[i, j]], atol=1e-12)
        for c in (1, 2, 3):
            g = m.geom(f"shoe_{i}_{j}_{c}").id
            # The plate's corner: its centre less its offset from the corner, in the cell.
            k = np.flatnonzero(surf._geoms.ravel() == g)[0]
            corner = d.geom_xpos[g] - d.xmat[body].reshape(3, 3) @ surf._offset.reshape(-1, 3)[k]
            di, dj = CORNERS[c]
            xy = np.array([[(i + di) * w, (j + dj) * l_]])
            z = kinematics.height_at(h, np.array([[i, j]]), xy, (w, l_))[0]
            np.testing.assert_allclose(corner, [xy[0, 0], xy[0, 1], z], atol=1e-12)


def _lift(surface: str, carry: bool = True, cone: str = "elliptic") -> np.ndarray:
    """A box resting on one cell whose four tips rise 0.4 m through a 0.5 s lag (their
    deceleration stays below g: nothing is thrown); its height above the SW tip during the
    first 0.5 s of the rise, less the resting one, m."""
    s, m, d, surf, step = _one_cell(surface, cell=1.0, stroke=0.5, objects="""
positions = [[0.5, 0.5]]
shape = "box"
size = 0.1""", extra=f"cone = \"{cone}\"\n[actuators]\ntime_constant = 0.5")
    if not carry:
        def step():
            surf.pose(d)
            mujoco.mj_step(m, d)
    for _ in range(200):  # settle
        step()
    obj = m.jnt_qposadr[m.joint("obj_0").id] + 2
    tip = m.jnt_qposadr[m.joint("slide_0_0").id]
    rest = d.qpos[obj] - d.qpos[tip]
    d.ctrl[:] = 0.4
    gap = []
    for _ in range(200):
        step()
        gap.append(d.qpos[obj] - d.qpos[tip] - rest)
    assert d.qpos[tip] > 0.25  # it did rise
    return np.array(gap)


@pytest.mark.parametrize("cone", ["elliptic", "pyramidal"])
def test_rising_panel_lifts_its_object(cone):
    # Measured (docs/twin.md "Kinematic surface"): the box sinks 1.45 mm (elliptic) and
    # 1.84 mm (pyramidal) below its resting height as the panel sets off, the full
    # mechanism 0.97 and 0.78 mm; without the plates' motion it sinks 27 mm. (Both
    # surfaces then throw it a few mm where the servo's speed overshoots and the tips
    # decelerate faster than g.)
    sink = -_lift("kinematic", cone=cone).min()
    assert sink < 2.5e-3, sink
    assert -_lift("kinematic", carry=False).min() > 0.01  # the control: the check can fail


def _slide(surface: str, shape: str, mu: float, tan_theta: float, y: float = 2.0):
    """Downhill distance after 0.8 s of an object set at rest on a 4 m cell tilted about y
    (west high), and the textbook's."""
    h = 4.0 * tan_theta
    s, m, d, surf, step = _one_cell(
        surface, cell=4.0, stroke=max(h, 0.1), objects=f"""
positions = [[3.5, 2.0]]
shape = "{shape}"
size = 0.1
friction = {mu}
viscous_friction = 0.0""")
    tilt_commands(m, d, tan_theta)
    for _ in range(300):
        step()
    start, downhill, theta = place_on_tilt(m, d, shape, 0.1, tan_theta, y)
    adr = m.jnt_qposadr[m.joint("obj_0").id]
    n = round(0.8 / m.opt.timestep)
    for _ in range(n):
        step()
    assert d.warning.number.sum() == 0
    t = n * m.opt.timestep
    dist = float(np.dot(d.qpos[adr : adr + 3] - start, downhill))
    if shape == "sphere":
        return dist, (5.0 / 7.0) * G * np.sin(theta) * t * t / 2
    return dist, G * (np.sin(theta) - mu * np.cos(theta)) * t * t / 2


@pytest.mark.parametrize("shape,mu,tan_theta", [("box", 0.3, 0.5), ("box", 0.0, 0.25),
                                                ("sphere", 0.5, 0.3)])
def test_slide_on_a_fixed_tilt_as_on_the_full_twin(shape, mu, tan_theta):
    kin, expected = _slide("kinematic", shape, mu, tan_theta)
    full, _ = _slide("full", shape, mu, tan_theta)
    # Textbook within 2 % (the mechanism's own bound), and within 1 % of the mechanism.
    assert kin == pytest.approx(expected, rel=0.02)
    assert kin == pytest.approx(full, rel=0.01)


def test_twin_run_and_environment_step_the_kinematic_surface():
    s = sc.load("track10").replace(duration=0.5)
    s = s.replace(twin=dataclasses.replace(s.twin, surface="kinematic"))
    physics = make_physics(s)
    assert physics.advance.__self__.__class__ is mdl.KinematicSurface
    res = twin.run(s)
    assert res.summary["max_constraint_residual"] == 0.0  # no equalities to violate
    assert res.summary["warnings"] == {}


def test_video_scene_poses_the_kinematic_panels_from_the_tips():
    from lsan_mj.render.scene import Scene

    s = sc.parse("""
[surface]
columns = 2
rows = 2
cell = [1.0, 1.0]
stroke = 0.5
[reference]
cell = [1, 1]
[objects]
positions = [[0.5, 0.5]]
[twin]
surface = "kinematic"
""")
    scene = Scene(s, width=32, height=24)
    h = kinematics.length_update([0.2, -0.1], [0.15, 0.05], (0, 0)) + 0.2
    theta, phi = kinematics.cell_angles(h, s.layout.cell_size)
    adr = scene.addresses
    qpos = scene.data.qpos.copy()
    qpos[adr.slide_qpos] = h[s.layout.actuator_mask]
    for pose in (lambda: scene.set_state(h, np.array([[0.5, 0.5]])),
                 lambda: scene.set_qpos(qpos)):  # the analytic replay; the twin's state
        scene.data.mocap_quat[:] = [1.0, 0.0, 0.0, 0.0]
        pose()
        for (i, j), body in zip(s.layout.cells, adr.panel_bodies, strict=True):
            np.testing.assert_allclose(scene.data.xmat[body].reshape(3, 3),
                                       kinematics.rotation(theta[i, j], phi[i, j]), atol=1e-12)
        np.testing.assert_allclose(scene.heights(), h, atol=1e-12)


def test_track10_object_follows_the_full_twin_until_its_first_hop():
    # One object from x = 19 m on track10: both surfaces carry it west; the first
    # airborne span (the servos' speed overshoot throws it) starts at 1.1 s on both.
    # Measured (docs/twin.md "Kinematic surface"): positions within 13 mm over the first
    # second (later the hops part the trajectories: arrival 31.6 s full, 35.7 s kinematic).
    s = sc.load("track10").replace(duration=1.0).with_objects(positions=[[19.0, 1.0]])
    xy = {surface: twin.run(s.replace(twin=dataclasses.replace(s.twin, surface=surface)))
          .trajectory.positions[:, 0] for surface in ("full", "kinematic")}
    moved = np.abs(xy["full"][-1, 0] - 19.0)
    assert moved > 0.5  # it was carried
    assert np.abs(xy["kinematic"] - xy["full"]).max() < 0.02


def test_batched_closed_loop_runs_the_kinematic_surface_as_twin_run():
    # validate and capacity batch their twin runs (`lsan_mj.twin.batch_loop`); a kinematic
    # surface cannot step in a `mujoco.batch` (its panels are posed in Python), so it runs
    # on its own: the same result as `twin.run`.
    from lsan_mj.twin.batch_loop import run_batch

    s = sc.load("track10").replace(duration=0.3)
    s = s.replace(twin=dataclasses.replace(s.twin, surface="kinematic"))
    (batched,) = run_batch([s])
    np.testing.assert_array_equal(batched.trajectory.positions,
                                  twin.run(s).trajectory.positions)
