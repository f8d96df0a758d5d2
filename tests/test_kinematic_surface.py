"""The kinematic surface (``[twin] surface = "kinematic"``, `lsan_mj.twin.model.kinematic`)
against the paper's kinematics, textbook mechanics and the full mechanism.

* servos: the numpy tips (`lsan_mj.twin.model.tip_servos`) against MuJoCo's own tip
  slides and position servos (`lsan_mj.twin.model.surface._tips`), to 1e-9 m;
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

from lsan_mj import kinematics, twin
from lsan_mj import scenario as sc
from lsan_mj.twin import model as mdl
from lsan_mj.twin.environment import make_environment, make_physics
from lsan_mj.twin.model import tip_servos
from lsan_mj.twin.model.params import panel_params
from lsan_mj.twin.model.surface import _tips
from lsan_mj.twin.names import Addresses
from lsan_mj.twin.one_cell import lift, one_cell, slide


def _kinematic(columns: int, rows: int, cell: tuple[float, float], sections: str = "",
               twin: str = "") -> sc.Scenario:
    """A kinematic S(columns, rows) of a 0.5 m stroke, reference C[1,1]; ``sections``: more
    TOML sections (objects, actuators), ``twin``: more ``[twin]`` keys."""
    return sc.parse(f"""
[surface]
columns = {columns}
rows = {rows}
cell = [{cell[0]}, {cell[1]}]
stroke = 0.5
[reference]
cell = [1, 1]
{sections}
[twin]
surface = "kinematic"
{twin}
""")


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


def test_model_solves_only_the_objects():
    s = sc.load("paper_s56_twin")
    full = mdl.build_model(s)
    kin = mdl.build_model(s.replace(twin=dataclasses.replace(s.twin, surface="kinematic")),
                          visual=False)
    lay = s.layout
    assert kin.nmocap == len(lay.cells) and kin.neq == 0 and kin.nu == 0
    assert kin.nv == 9 * s.n_objects  # free joint + spin ball each
    # The tips' slides, two hinges and three shoes' slides per cell.
    assert full.nv == kin.nv + len(lay.actuators) + 8 * len(lay.cells)
    assert kin.nuserdata == len(mdl.kinematic.TIP_STATE) * len(lay.actuators)


def _servo_oracle(s: sc.Scenario) -> mujoco.MjModel:
    """MuJoCo's tips of ``s``: the mechanism's slides and servos (`surface._tips`), each
    with the kinematic surface's moving mass, weight compensated, nothing else."""
    spec = mujoco.MjSpec()
    spec.compiler.autolimits = True
    spec.option.timestep = s.twin.timestep
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.option.solver = mujoco.mjtSolver.mjSOL_CG  # the twin's (`build_spec`)
    spec.option.gravity = [0.0, 0.0, -s.gravity]
    spec.add_default("visual", spec.default)
    tips = _tips(spec, s, panel_params(s.layout), rods=False)
    for tip, mass in zip(tips.values(), tip_servos.tip_masses(s), strict=True):
        tip.mass, tip.gravcomp = mass, 1.0
    return spec.compile()


@pytest.mark.parametrize("actuators", [
    "time_constant = 0.1",  # the twin's default cascade: filter and servo
    "time_constant = 0.1\nspeed_limit = 0.3\nforce_limit = 200",  # force-limited
    "time_constant = 0.002",  # no filter (below the servo's own lag): the stroke's ends
])
def test_numpy_tips_follow_mujocos_tips(actuators):
    # Random commands (some outside the stroke: clamped) held 0.1 s, and at 2.5 s every
    # tip thrown down at 3 m/s: the numpy servos against MuJoCo's slides and position
    # servos, 2000 steps. Measured: equal to 1e-16 m while no tip is past an end of the
    # stroke (the same floating-point steps); past one, the joint-limit force is MuJoCo's
    # CG solution (tolerance 1e-8) against the exact one: 5e-10 m.
    s = _kinematic(3, 2, (1.0, 1.0), f"[objects]\ncount = 1\n[actuators]\n{actuators}",
                   "timestep = 0.0025")
    m = _servo_oracle(s)
    d = mujoco.MjData(m)
    p = tip_servos.tip_servo_params(s)
    slides = [m.joint(f"slide_{ia}_{ja}").id for ia, ja in s.layout.actuators]
    dofs, qadr = m.jnt_dofadr[slides], m.jnt_qposadr[slides]
    acts = [m.actuator(f"act_{ia}_{ja}").id for ia, ja in s.layout.actuators]
    q, v, act = np.zeros((3, len(dofs)))
    rng = np.random.default_rng(1)
    past_end = 0
    for k in range(2000):
        if k % 40 == 0:
            ctrl = rng.uniform(-0.1, 0.6, len(dofs))  # m; the stroke is [0, 0.5]
        if k == 1000:
            d.qvel[dofs] = v[:] = -3.0  # m/s
        d.ctrl[acts] = ctrl
        mujoco.mj_step(m, d)
        q, v, act, force, _ = tip_servos.step(p, m.opt.timestep, q, v, act, ctrl)
        past_end += d.nefc > 0
        np.testing.assert_allclose(d.qpos[qadr], q, rtol=0, atol=1e-9)
        np.testing.assert_allclose(d.qvel[dofs], v, rtol=0, atol=1e-6)
        np.testing.assert_allclose(d.actuator_force[acts], force, rtol=1e-6, atol=1e-3)
    if "0.002" in actuators:
        assert past_end > 10  # the limit rows were exercised
    else:
        np.testing.assert_allclose(d.act[[m.actuator_actadr[a] for a in acts]], act,
                                   rtol=0, atol=1e-12)


def test_a_reset_data_is_the_level_surface_at_rest():
    s = sc.parse(_TWO + "[objects]\ncount = 1\n[twin]\nsurface = \"kinematic\"\n")
    m = mdl.build_model(s)
    d = mujoco.MjData(m)
    surf = mdl.KinematicSurface(m, s)
    d.userdata[surf.ctrl_adr] = 0.3
    for _ in range(50):
        surf.step(m, d)
    assert (d.userdata[surf.height_adr] > 0.01).all()
    mujoco.mj_resetDataKeyframe(m, d, 0)
    assert not d.userdata.any()  # commands, heights, velocities, filters, forces: 0
    with pytest.raises(ValueError, match="userdata holds"):
        mdl.KinematicSurface(mdl.build_model(sc.parse(_TWO + "[objects]\ncount = 1\n")), s)


def test_plates_lie_on_the_plane_through_the_tips():
    # S(2,2) with a random planar command: every plate's corner on its cell's plane.
    s = _kinematic(2, 2, (1.0, 1.5))
    m = mdl.build_model(s)
    d = mujoco.MjData(m)
    surf = mdl.KinematicSurface(m, s)
    h = kinematics.length_update([0.2, -0.15], [0.1, -0.25], (0, 0)) + 0.25
    adr = Addresses(m, s.layout)
    d.userdata[surf.height_adr] = h[s.layout.actuator_mask]
    surf.pose(d)
    mujoco.mj_kinematics(m, d)
    w, l_ = s.layout.cell_size
    theta, phi = kinematics.cell_angles(h, (w, l_))
    from lsan_mj.layout import CORNERS

    for (i, j), body in zip(s.layout.cells, adr.panel_bodies, strict=True):
        np.testing.assert_allclose(d.xmat[body].reshape(3, 3),
                                   kinematics.rotation(theta[i, j], phi[i, j]), atol=1e-12)
        np.testing.assert_allclose(d.xpos[body], [i * w, j * l_, h[i, j]], atol=1e-12)
        np.testing.assert_allclose(d.xpos[m.body(f"tip_{i}_{j}").id], [i * w, j * l_, h[i, j]],
                                   atol=1e-12)  # the rods' tips
        for c in (1, 2, 3):
            g = m.geom(f"shoe_{i}_{j}_{c}").id
            # The plate's corner: its centre less its offset from the corner, in the cell.
            k = np.flatnonzero(surf._geoms.ravel() == g)[0]
            corner = d.geom_xpos[g] - d.xmat[body].reshape(3, 3) @ surf._offset.reshape(-1, 3)[k]
            di, dj = CORNERS[c]
            xy = np.array([[(i + di) * w, (j + dj) * l_]])
            z = kinematics.height_at(h, np.array([[i, j]]), xy, (w, l_))[0]
            np.testing.assert_allclose(corner, [xy[0, 0], xy[0, 1], z], atol=1e-12)


@pytest.mark.parametrize("cone", ["elliptic", "pyramidal"])
def test_compiled_pose_and_carry_give_the_numpy_numbers(cone):
    # A box on a cell tilting as it rises (angular velocity and acceleration nonzero):
    # the numba carry (kernel=, as lsan_mj.kernel picks) changes efc_aref as the numpy
    # oracle does, and the numba pose sets what the numpy one does.
    s, m, d, _, _ = one_cell("kinematic", cell=1.0, stroke=0.5, objects="""
positions = [[0.5, 0.5]]
shape = "box"
size = 0.1""", extra=f"cone = \"{cone}\"\n[actuators]\ntime_constant = 0.5")
    ref = mdl.KinematicSurface(m, s, kernel="numpy")
    jit = mdl.KinematicSurface(m, s, kernel="numba")
    oracle, diff, moved = ref.carry, [], []

    def both(data):
        jit._origin[:], jit._wa[:], jit._vaz[:] = ref._origin, ref._wa, ref._vaz
        before = data.efc_aref.copy()
        jit.carry(data)
        got = data.efc_aref.copy()
        data.efc_aref[:] = before
        oracle(data)
        diff.append(np.abs(got - data.efc_aref).max(initial=0.0))
        moved.append(np.abs(data.efc_aref - before).max(initial=0.0))

    ref.carry = both
    for _ in range(100):  # settle
        ref.step(m, d)
    d.userdata[ref.ctrl_adr] = [0.4, 0.1, 0.3, 0.2]
    for _ in range(100):
        ref.step(m, d)
    assert max(diff) <= 1e-12, max(diff)
    assert max(moved) > 1e-3, max(moved)  # the rows did change: the check can fail
    # pose, mid-tilt, every cell: the mocap poses, the plates and their motion.
    acc = tip_servos.step(ref.servos, m.opt.timestep, d.userdata[ref.height_adr],
                          d.userdata[ref._vel_adr], d.userdata[ref._act_adr],
                          d.userdata[ref.ctrl_adr])[-1]
    out = []
    for surf in (ref, jit):
        surf.pose(d, None, acc)
        out.append([d.mocap_pos.copy(), d.mocap_quat.copy(), m.geom_pos.copy(),
                    surf._origin.copy(), surf._w.copy(), surf._vaz.copy(), surf._alpha.copy()])
    # 1e-12 on each, the angular acceleration's over dt: it is the change of the angular
    # velocity over one step (numba's arctan and numpy's differ in the last bit).
    tols = [1e-12] * 6 + [1e-12 / m.opt.timestep]
    for a, b, tol in zip(*out, tols, strict=True):
        np.testing.assert_allclose(b, a, rtol=0, atol=tol)
    assert np.abs(ref._wa).max() > 1e-3  # the cell turns: the check can fail


@pytest.mark.parametrize("actuators", ["time_constant = 0.1", "time_constant = 0.002",
                                       "time_constant = 0.1\nforce_limit = 200"])
def test_compiled_servos_give_the_numpy_numbers(actuators):
    # The numba servos (kinematic_jit.servos) against tip_servos.step on random states:
    # commands outside the stroke, tips past both ends (the limit rows), fast ones.
    from lsan_mj.twin.model import kinematic_jit

    s = _kinematic(4, 3, (1.0, 1.0), f"[objects]\ncount = 1\n[actuators]\n{actuators}")
    p = tip_servos.tip_servo_params(s)
    rng = np.random.default_rng(2)
    n = len(s.layout.actuators)
    past = 0
    for _ in range(20):
        state = np.stack([rng.uniform(-0.1, 0.6, n), rng.uniform(-0.05, 0.55, n),
                          rng.uniform(-3.0, 3.0, n), rng.uniform(0.0, 0.5, n), np.zeros(n)])
        past += ((state[1] < 0) | (state[1] > p.stroke)).sum()
        want = tip_servos.step(p, 0.0025, *state[[1, 2, 3, 0]])
        out = np.zeros((5, n))
        kinematic_jit.servos(state, 0.0025, p.kp, p.damping, p.force_limit, p.filter_time,
                             p.mass, p.armature, p.stroke, out)
        for got, ref in zip(out, want, strict=True):
            np.testing.assert_allclose(got, ref, rtol=0, atol=1e-12 * max(1.0, abs(ref).max()))
    assert past > 20  # the stroke's end stops were exercised


def test_compiled_near_gives_the_numpy_cells():
    # Objects over the surface, on its edges and off it (negative, past the far side):
    # the same cells from the numba near as from the numpy one.
    from lsan_mj.twin.model import kinematic_jit

    s = _kinematic(5, 4, (1.0, 1.5), "[objects]\ncount = 6")
    m = mdl.build_model(s, visual=False)
    d = mujoco.MjData(m)
    surf = mdl.KinematicSurface(m, s, kernel="numpy")
    xy = surf._obj_xy
    rng = np.random.default_rng(3)
    sizes = []
    for _ in range(50):
        d.qpos[xy] = rng.uniform([-1.0, -1.0], [6.0, 7.0], xy.shape)
        want = surf.near(d)
        got = kinematic_jit.near(d.qpos, xy, surf._reach, surf._cell_wl, surf._bounds,
                                 surf._cell_index, len(s.layout.cells))
        np.testing.assert_array_equal(got, want)
        sizes.append(len(want))
    assert 0 < min(sizes) and max(sizes) < len(s.layout.cells)  # neither empty nor all


def test_compiled_step_follows_the_numpy_step():
    # S(3,3) with four boxes under random commands, 300 steps (0.75 s), the numba
    # prepare and carry against the numpy ones: the tips' state and the collision mask
    # equal (the servos are the same floating-point steps), the objects within 1e-10 m
    # (numba's arctan differs from numpy's in the last bit, as in the pose above, and the
    # contacts amplify it over the steps; measured 2.0e-12 m).
    s = _kinematic(3, 3, (1.0, 1.0), "[objects]\npositions = [[0.5, 0.5], [1.4, 1.6], "
                   "[2.5, 0.7], [1.0, 2.4]]\nshape = \"box\"\nsize = 0.1")
    out = []
    for kernel in ("numpy", "numba"):
        m = mdl.build_model(s, visual=False)
        d = mujoco.MjData(m)
        mujoco.mj_resetDataKeyframe(m, d, 0)
        surf = mdl.KinematicSurface(m, s, kernel=kernel)
        rng = np.random.default_rng(4)
        for k in range(300):
            if k % 40 == 0:
                d.userdata[surf.ctrl_adr] = rng.uniform(0.0, 0.3, len(surf.ctrl_adr))
            surf.step(m, d)
        out.append((d.qpos.copy(), d.userdata.copy(), m.body_conaffinity.copy()))
    (q0, u0, a0), (q1, u1, a1) = out
    np.testing.assert_array_equal(u1, u0)
    np.testing.assert_array_equal(a1, a0)
    np.testing.assert_allclose(q1, q0, rtol=0, atol=1e-10)
    moved = np.hypot(*(q0 - m.key_qpos[0])[surf._obj_xy].T)
    assert moved.min() > 0.05, moved  # every box slid on the tilting panels


@pytest.mark.parametrize("kernel", ["numpy", "numba"])
def test_a_pool_of_proxies_steps_as_one_body_per_cell(kernel):
    # S(8,8) of 0.5 m cells, three balls rolling east down a tilt: the twin's model holds
    # 4 N = 12 collision proxies (`pool_size`) bound to the cells near the balls each
    # step, the videos' copy one body per cell. Measured: the same trajectory bit for bit
    # (the contacts come in the same order: the near cells take the proxies in order).
    s = _kinematic(8, 8, (0.5, 0.5), "[objects]\npositions = [[0.74, 0.5], [2.0, 2.26], "
                   "[3.2, 1.1]]\nshape = \"sphere\"\nsize = 0.1")
    assert mdl.kinematic.pool_size(s, visual=False) == 12
    assert mdl.kinematic.pool_size(s, visual=True) is None
    out, bound = [], set()
    for visual in (True, False):
        m = mdl.build_model(s, visual=visual)
        d = mujoco.MjData(m)
        mujoco.mj_resetDataKeyframe(m, d, 0)
        surf = mdl.KinematicSurface(m, s, kernel=kernel)
        assert surf._pooled == (not visual)
        d.userdata[surf.ctrl_adr] = 0.05 * (8 - s.layout.actuators[:, 0])  # m: tan 0.1
        for _ in range(400):
            if not visual:
                bound.add(tuple(surf.near(d)))
            surf.step(m, d)
        out.append(d.qpos.copy())
    assert m.nmocap == 12  # the pooled model's mocap bodies: the proxies
    with pytest.raises(ValueError, match="pool of collision proxies"):
        surf.pose(d)  # every cell: more than the proxies
    np.testing.assert_array_equal(out[1], out[0])
    assert len(bound) > 3  # the balls rolled onto other cells: the proxies were rebound
    # The environment finds the proxies' plates: every ball is on the surface.
    env = make_environment(s.replace(duration=1.0))
    env.reset()
    for _ in range(5):
        env.step(np.zeros(len(s.layout.actuators)))
    assert env.physics.surface._pooled
    assert env.task.on_surface(env.physics).all()


@pytest.mark.parametrize("cone", ["elliptic", "pyramidal"])
def test_rising_panel_lifts_its_object(cone):
    # Measured (docs/twin.md "Kinematic surface"): the box sinks 0.85 mm (elliptic) and
    # 1.13 mm (pyramidal) below its resting height as the panel sets off, the full
    # mechanism 0.97 and 0.78 mm; without the plates' motion it sinks 27 mm. (Both
    # surfaces then throw it a few mm where the servo's speed overshoots and the tips
    # decelerate faster than g.)
    sink = -lift("kinematic", cone=cone).min()
    assert sink < 2.5e-3, sink
    assert -lift("kinematic", carry=False).min() > 0.01  # the control: the check can fail


@pytest.mark.parametrize("shape,mu,tan_theta", [("box", 0.3, 0.5), ("box", 0.0, 0.25),
                                                ("sphere", 0.5, 0.3)])
def test_slide_on_a_fixed_tilt_as_on_the_full_twin(shape, mu, tan_theta):
    kin, expected = slide("kinematic", shape, mu, tan_theta)
    full, _ = slide("full", shape, mu, tan_theta)
    # Textbook within 2 % (the mechanism's own bound), and within 1 % of the mechanism.
    assert kin == pytest.approx(expected, rel=0.02)
    assert kin == pytest.approx(full, rel=0.01)


def test_twin_run_and_environment_step_the_kinematic_surface():
    s = sc.load("track10").replace(duration=0.5)
    s = s.replace(twin=dataclasses.replace(s.twin, surface="kinematic"))
    physics = make_physics(s)
    assert isinstance(physics.surface, mdl.KinematicSurface)
    res = twin.run(s)
    assert res.summary["max_constraint_residual"] == 0.0  # no equalities to violate
    assert res.summary["warnings"] == {}
    # The numpy servos' forces (data.userdata) reach the summary: the law moves the tips.
    assert res.summary["peak_actuator_force"] > 0.0


def test_video_scene_poses_the_kinematic_panels_from_the_tips():
    from lsan_mj.render.scene import Scene

    s = _kinematic(2, 2, (1.0, 1.0), "[objects]\npositions = [[0.5, 0.5]]")
    scene = Scene(s, width=32, height=24)
    h = kinematics.length_update([0.2, -0.1], [0.15, 0.05], (0, 0)) + 0.2
    theta, phi = kinematics.cell_angles(h, s.layout.cell_size)
    adr = scene.addresses
    qpos = scene.data.qpos.copy()
    for pose in (lambda: scene.set_state(h, np.array([[0.5, 0.5]])),  # the analytic replay
                 lambda: scene.set_qpos(qpos, h[s.layout.actuator_mask])):  # the twin's
        scene.data.mocap_quat[:] = [1.0, 0.0, 0.0, 0.0]
        pose()
        for (i, j), body in zip(s.layout.cells, adr.panel_bodies, strict=True):
            np.testing.assert_allclose(scene.data.xmat[body].reshape(3, 3),
                                       kinematics.rotation(theta[i, j], phi[i, j]), atol=1e-12)
        np.testing.assert_allclose(scene.heights(), h, atol=1e-12)


def test_track10_object_follows_the_full_twin_until_its_first_hop():
    # One object from x = 19 m on track10: both surfaces carry it west; the first
    # airborne span (the servos' speed overshoot throws it) starts at 1.1 s on both.
    # Measured (docs/twin.md "Kinematic surface"): positions within 14 mm over the first
    # second (later the hops part the trajectories: arrival 31.6 s full, 35.5 s kinematic).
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
