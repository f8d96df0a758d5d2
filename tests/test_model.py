"""The generated MuJoCo models: golden files, structure, DOF, contacts, walls, stepping."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest

from lsan_mj import kinematics
from lsan_mj import scenario as sc
from lsan_mj.layout import Layout
from lsan_mj.twin import model as mdl

ROOT = Path(__file__).resolve().parents[1]
MODELS = ("paper_s56", "track10", "prototype_t")


def _scenario(surface: str, objects: str = "positions = [[0.5, 0.5]]", extra: str = "",
              ref: str = "[1, 1]") -> sc.Scenario:
    return sc.parse(f"[surface]\n{surface}\n[reference]\ncell = {ref}\n[objects]\n{objects}\n"
                    + extra)


@pytest.mark.parametrize("name", MODELS)
def test_checked_in_model_equals_generator(name):
    # Regenerate with: lsan model NAME -o models/NAME.xml (the model the twin runs: the
    # default actuator where the scenario names none, `twin_actuators`).
    s, _ = mdl.twin_actuators(sc.load(name))
    assert (ROOT / "models" / f"{name}.xml").read_text() == mdl.to_xml(s)


@pytest.mark.parametrize("name", MODELS)
def test_model_steps_one_second_without_warnings(name):
    """Menagerie-style: compile the checked-in file, 1 s of quasi-random legal commands."""
    s = sc.load(name)
    m = mujoco.MjModel.from_xml_path(str(ROOT / "models" / f"{name}.xml"))
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, m.key("home").id)
    rng = np.random.default_rng(1)
    layout = s.layout
    ids = [m.actuator(f"act_{ia}_{ja}").id for ia, ja in layout.actuators]
    hold = max(1, round(0.1 / m.opt.timestep))
    for k in range(round(1.0 / m.opt.timestep)):
        if k % hold == 0:
            dz1 = rng.uniform(-1, 1, layout.n) * layout.stroke / layout.n
            dz2 = rng.uniform(-1, 1, layout.m) * layout.stroke / layout.m
            h = kinematics.length_update(dz1, dz2, s.reference)
            h = h - h[layout.actuator_mask].min()
            d.ctrl[ids] = np.clip(h[tuple(layout.actuators.T)], 0, layout.stroke)
        mujoco.mj_step(m, d)
    assert d.warning.number.sum() == 0, d.warning.number
    assert np.isfinite(d.qpos).all()
    # The mechanism moved: the tips are no longer all at the home height.
    tips = [d.joint(f"slide_{ia}_{ja}").qpos[0] for ia, ja in layout.actuators]
    assert np.ptp(tips) > 0.1 * layout.stroke / max(layout.n, layout.m)


@pytest.mark.parametrize("layout_kw", [
    dict(surface="columns = 1\nrows = 1"),
    dict(surface="columns = 3\nrows = 2"),
    dict(surface='preset = "prototype-t"', ref="[2, 2]", objects="positions = [[0.5, 2.5]]"),
    dict(surface='mask = "###\\n#.#\\n###"'),
])
@pytest.mark.parametrize("corners", mdl.CORNER_DESIGNS)
def test_names_and_dof_match_layout(layout_kw, corners):
    s = _scenario(**layout_kw)
    layout = s.layout
    m = mdl.build_model(s, corners=corners)
    for ia, ja in layout.actuators:
        assert m.joint(f"slide_{ia}_{ja}").type == mujoco.mjtJoint.mjJNT_SLIDE
        np.testing.assert_allclose(m.joint(f"slide_{ia}_{ja}").range, [0, layout.stroke])
        assert m.actuator(f"act_{ia}_{ja}").trnid[0] == m.joint(f"slide_{ia}_{ja}").id
    for i, j in layout.cells:
        assert m.body(f"cell_{i}_{j}").mocapid[0] == -1
    assert m.nu == len(layout.actuators) and m.nmocap == 0
    # DOF of the mechanism = its joints' DOF minus the rank of the corner constraints.
    m.opt.jacobian = mujoco.mjtJacobian.mjJAC_DENSE
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    obj_dofs = {int(m.jnt_dofadr[m.joint(f"obj_{k}").id]) + q for k in range(s.n_objects)
                for q in range(6)}
    obj_dofs |= {int(m.jnt_dofadr[m.joint(f"obj_{k}_spin").id]) + q
                 for k in range(s.n_objects) for q in range(3)}
    mech = [v for v in range(m.nv) if v not in obj_dofs]
    rows = d.efc_type[: d.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY
    jac = d.efc_J.reshape(d.nefc, m.nv)[rows][:, mech]
    assert len(mech) - np.linalg.matrix_rank(jac) == layout.dof == len(layout.actuators) - len(
        layout.cells)
    # A shoe corner: 2 slides and 3 connect rows; a rod corner: no DOF and 1 tendon row.
    per_corner = {"shoe": (2, 3), "rod": (0, 1)}[corners]
    assert len(mech) == len(layout.actuators) + (2 + 3 * per_corner[0]) * len(layout.cells)
    assert d.ne == 3 * per_corner[1] * len(layout.cells)


def test_unknown_corner_design_is_refused_with_the_choices():
    with pytest.raises(ValueError, match=r"corners must be one of \('shoe', 'rod'\), got 'pin'"):
        mdl.build_model(_scenario("columns = 1\nrows = 1"), corners="pin")


def test_walls_line_every_boundary_edge_including_holes():
    s = _scenario('mask = "###\\n#.#\\n###"')
    m = mdl.build_model(s)
    walls = [m.geom(g).name for g in range(m.ngeom) if m.geom(g).name.startswith("wall_")]
    # 8 cells around a hole: 12 outer edges + 4 edges around the hole.
    assert len(walls) == 16


def _tilt_and_settle(m, d, layout, heights, seconds=0.5):
    ids = [m.actuator(f"act_{ia}_{ja}").id for ia, ja in layout.actuators]
    d.ctrl[ids] = heights[tuple(layout.actuators.T)]
    for _ in range(round(seconds / m.opt.timestep)):
        mujoco.mj_step(m, d)


def test_panels_never_collide_with_each_other_or_walls():
    s = _scenario("columns = 3\nrows = 3", objects="positions = [[0.5, 0.5]]")
    m = mdl.build_model(s)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    h = kinematics.length_update([0.3, -0.3, 0.4], [0.2, -0.3, 0.3], (1, 1))
    _tilt_and_settle(m, d, s.layout, h - h.min())
    obj = {m.geom(f"obj_{k}").id for k in range(s.n_objects)}
    for k in range(d.ncon):
        assert {int(d.contact.geom1[k]), int(d.contact.geom2[k])} & obj


@pytest.mark.parametrize("shape", ["sphere", "box", "cylinder", "half-sphere"])
@pytest.mark.parametrize("mu", [0.0, 0.37])
def test_object_panel_friction_is_exactly_the_configured_value(shape, mu):
    s = _scenario("columns = 2\nrows = 1", objects=f'positions = [[1.9, 1.0]]\nshape = "{shape}"'
                  f"\nfriction = {mu}\nmass = 2.5")
    m = mdl.build_model(s)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    for _ in range(100):
        mujoco.mj_step(m, d)
    g = m.geom("obj_0").id
    pairs = [k for k in range(d.ncon) if g in (d.contact.geom1[k], d.contact.geom2[k])]
    assert pairs, "the object must rest on the panels"
    for k in pairs:  # on the seam: two panels, both pairs exact
        # MuJoCo floors every friction coefficient at mjMINMU (1e-5).
        assert d.contact.friction[k][0] == max(mu, mujoco.mjMINMU)
    assert m.body_subtreemass[m.body("obj_0").id] == pytest.approx(2.5, rel=1e-12)


def test_object_rest_height_puts_it_on_the_surface():
    for shape in ("sphere", "box", "cylinder", "half-sphere"):
        objs = f"positions = [[1.0, 1.0]]\nshape = \"{shape}\""
        s = _scenario("columns = 1\nrows = 1", objects=objs)
        m = mdl.build_model(s)
        d = mujoco.MjData(m)
        mujoco.mj_resetDataKeyframe(m, d, 0)
        mujoco.mj_forward(m, d)
        z0 = d.body("obj_0").xpos[2]
        for _ in range(250):
            mujoco.mj_step(m, d)
        assert abs(d.body("obj_0").xpos[2] - z0) < 2e-3, shape  # no drop, no jump at start


@pytest.mark.parametrize("e", [1.0, 0.8, 0.5])
def test_wall_hit_returns_restitution_times_speed(e):
    s = _scenario("columns = 2\nrows = 1", objects='positions = [[3.0, 1.0]]\nshape = "box"\n'
                  "friction = 0.0\nviscous_friction = 0.0",
                  extra=f"[twin]\nwall_restitution = {e}\n")
    m = mdl.build_model(s)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    for _ in range(50):
        mujoco.mj_step(m, d)
    adr = m.jnt_dofadr[m.joint("obj_0").id]
    d.qvel[adr] = 1.0  # m/s towards the east wall, 0.9 m away
    for _ in range(round(2.0 / m.opt.timestep)):
        mujoco.mj_step(m, d)
    assert -d.qvel[adr] == pytest.approx(e, abs=0.025)


def test_viscous_friction_damps_translation_not_rolling():
    """A sphere rolling on a level panel: v(t) = v0 exp(-b t / (1 + 2/5)), textbook rolling
    with a translational drag -b m v (the drag decelerates m + I/r^2 = 7/5 m)."""
    b = 0.5
    s = _scenario("columns = 3\nrows = 1", objects="positions = [[1.0, 1.0]]\nfriction = 0.5\n"
                  f"viscous_friction = {b}")
    m = mdl.build_model(s)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    for _ in range(20):
        mujoco.mj_step(m, d)
    adr = m.jnt_dofadr[m.joint("obj_0").id]
    d.qvel[adr] = 1.0
    d.joint("obj_0_spin").qvel[:] = [0.0, 1.0 / 0.1, 0.0]  # rolling: omega_y = v / r
    t = 2.0
    for _ in range(round(t / m.opt.timestep)):
        mujoco.mj_step(m, d)
    assert d.qvel[adr] == pytest.approx(np.exp(-b * t / 1.4), rel=0.02)


@pytest.mark.parametrize("corners", mdl.CORNER_DESIGNS)
def test_planarity_breaking_command_shows_up_as_residual_and_force(corners):
    from lsan_mj.twin.checks import equality_residuals
    s = _scenario("columns = 1\nrows = 1")
    m = mdl.build_model(s, with_objects=False, corners=corners)
    d = mujoco.MjData(m)
    flat = np.zeros((2, 2))
    _tilt_and_settle(m, d, s.layout, flat)
    base = equality_residuals(m, d).max()
    bent = np.array([[0.0, 0.0], [0.0, 0.3]])  # Z3 = 0.3 m, eq. 4-1 wants 0
    _tilt_and_settle(m, d, s.layout, bent)
    assert equality_residuals(m, d).max() > 100 * max(base, 1e-5)
    assert abs(d.actuator("act_1_1").force[0]) > 100 * abs(m.body_subtreemass[0] * 9.81)


def test_open_chain_has_no_shared_actuators_or_equalities():
    s = _scenario("columns = 3\nrows = 2")
    m = mdl.build_model(s, open_chain=True)
    assert m.neq == 0
    assert m.nu == 3 * len(s.layout.cells)
    for i, j in s.layout.cells:
        for a in ("oc_z", "oc_pitch", "oc_roll"):
            m.actuator(f"{a}_{i}_{j}")
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    d.ctrl[m.actuator("oc_pitch_1_1").id] = 0.2
    for _ in range(250):
        mujoco.mj_step(m, d)
    assert d.joint("pitch_1_1").qpos[0] == pytest.approx(0.2, abs=1e-3)
    assert d.warning.number.sum() == 0


def test_panel_plate_covers_the_footprint_at_every_tilt():
    layout = Layout.grid(1, 1)
    w, l_ = layout.cell_size
    # In-plane size of the cell at the steepest tilt the stroke allows.
    reach = np.array([w / np.cos(np.arctan(layout.stroke / w)),
                      l_ / np.cos(np.arctan(layout.stroke / l_))])
    pp = mdl.panel_params(layout, seam="overlap")  # one plate covers it all
    assert (np.array(pp.hi) >= reach - 1e-9).all()
    # corner (the default): four plates, each mirrored about its own corner, so the SW
    # plate must reach at least half-way: the union then covers the cell at every tilt.
    pp = mdl.panel_params(layout)
    assert pp.seam == "corner"
    assert np.allclose(pp.lo, 0.0)
    assert (np.array(pp.hi) >= reach / 2).all()


def test_the_objects_colour_is_one_constant_in_model_and_video_legend():
    from lsan_mj import render
    from lsan_mj.twin.model.params import OBJECT_RGBA

    m = mdl.build_model(sc.load("prototype_t"))
    np.testing.assert_allclose(m.mat("object").rgba, OBJECT_RGBA, rtol=1e-6)
    assert render.OBJECT_RGBA is OBJECT_RGBA
    assert all(m.geom_matid[m.geom(f"obj_{k}").id] == m.mat("object").id for k in range(2))
