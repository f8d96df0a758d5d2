"""The one name -> address map of the twin's model (`lsan_mj.twin.names.Addresses`)."""

import mujoco
import numpy as np
import pytest

from lsan_mj.scenario import load
from lsan_mj.twin import model as mdl
from lsan_mj.twin.names import Addresses


def test_addresses_follow_the_layouts_order_and_the_naming_scheme():
    sc = load("prototype_t")  # a mask: actuators and cells are not a full grid
    m = mdl.build_model(sc)
    lay, n = sc.layout, sc.n_objects
    adr = Addresses(m, lay, n)
    for k, (ia, ja) in enumerate(lay.actuators):
        assert m.actuator(adr.actuators[k]).name == f"act_{ia}_{ja}"
        assert m.body(adr.tip_bodies[k]).name == f"tip_{ia}_{ja}"
        assert adr.slide_qpos[k] == m.jnt_qposadr[m.joint(f"slide_{ia}_{ja}").id]
    for k, (i, j) in enumerate(lay.cells):
        assert m.body(adr.panel_bodies[k]).name == f"cell_{i}_{j}"
        assert adr.pitch_qpos[k] == m.jnt_qposadr[m.joint(f"pitch_{i}_{j}").id]
        assert adr.roll_qpos[k] == m.jnt_qposadr[m.joint(f"roll_{i}_{j}").id]
        for c in (1, 2, 3):
            assert adr.shoe_qpos[k, c - 1] == m.jnt_qposadr[m.joint(f"shoe_{i}_{j}_{c}_x").id]
            assert m.body(adr.shoe_bodies[k, c - 1]).name == f"shoe_{i}_{j}_{c}"
    assert {m.geom(g).name for g in adr.plate_geoms} >= {f"cell_{i}_{j}" for i, j in lay.cells}
    # The objects' addresses read back their start positions from the home keyframe.
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, m.key("home").id)
    np.testing.assert_allclose(d.qpos[adr.object_xyz][:, :2], sc.objects.positions)
    assert [m.geom(g).name for g in adr.object_geoms] == [f"obj_{k}" for k in range(n)]
    assert adr.reference_body(sc.reference) == m.body("cell_{}_{}".format(*sc.reference)).id


def test_a_missing_element_is_named():
    sc = load("prototype_t")
    bare = Addresses(mdl.build_model(sc, with_objects=False), sc.layout, 2)
    assert len(bare.actuators) == len(sc.layout.actuators)  # the surface resolves
    with pytest.raises(ValueError, match="no joint named 'obj_0'"):
        _ = bare.object_qpos


def test_no_module_resolves_model_names_by_hand():
    # One home for the name -> address map: only names.py (and the generator) look up a
    # compiled model's joints, actuators, bodies and geoms by their names.
    import re
    from pathlib import Path

    root = Path(__file__).resolve().parents[1] / "lsan_mj"
    pattern = re.compile(r"""\.(joint|actuator|body|geom)\(f?["']|jnt_qposadr\[|jnt_dofadr\[""")
    home = {root / "twin" / "names.py"} | set((root / "twin" / "model").glob("*.py"))
    offenders = [f"{p.relative_to(root)}:{k + 1}" for p in root.rglob("*.py") if p not in home
                 for k, line in enumerate(p.read_text().splitlines()) if pattern.search(line)]
    assert not offenders, offenders
