"""Element names of the twin's model and their ids and addresses, resolved once.

The naming scheme is `lsan_mj.twin.model.build`'s (0-based indices as in `lsan_mj.layout`).
`Addresses` turns the names into index arrays once per model, in the layout's order
(actuators as ``layout.actuators``, panels as ``layout.cells``, objects ``0..N-1``), so the
environment, the renderer's scene, the kinematic check and the seam harness all read the
model through one map and never through raw slices.
"""

from __future__ import annotations

from functools import cached_property

import mujoco
import numpy as np

from lsan_mj.layout import Layout

__all__ = ["name", "Addresses"]

PROXY = "plates"
"""The kinematic twin's collision proxies (`lsan_mj.twin.model.kinematic.pool_size`): bodies
``plates_{p}``, their plates ``plates_{p}_{c}`` (c = 0 SW, 1 SE, 2 NE, 3 NW; one plate
``plates_{p}_0`` for the seam designs without corner plates)."""


def name(*parts) -> str:
    """``name("tip", 1, 2) == "tip_1_2"``: the model's element names join their parts."""
    return "_".join(str(p) for p in parts)


class Addresses:
    """Ids and qpos/qvel addresses of a twin model's named elements, resolved once.

    Each group is looked up on first use (a bare-surface model has no objects; it is never
    asked for them). A missing element raises `ValueError` naming it.

    Args:
      model: a compiled model of `lsan_mj.twin.model.build_spec` (a `mujoco.MjModel`, or
        dm_control's wrapper around one).
      layout: the surface it was built for.
      n_objects: how many objects it holds.
    """

    def __init__(self, model: mujoco.MjModel, layout: Layout, n_objects: int = 0):
        self.model = getattr(model, "ptr", model)  # dm_control's wrapper holds it in .ptr
        self.layout, self.n_objects = layout, int(n_objects)

    def _ids(self, kind: mujoco.mjtObj, names: list[str]) -> np.ndarray:
        ids = np.array([mujoco.mj_name2id(self.model, kind, s) for s in names], int)
        if (ids < 0).any():
            missing = names[int(np.flatnonzero(ids < 0)[0])]
            raise ValueError(f"the twin's model has no {kind.name[6:].lower()} named "
                             f"{missing!r} (names: lsan_mj.twin.model.build)")
        return ids

    def _joint_qpos(self, names: list[str]) -> np.ndarray:
        return self.model.jnt_qposadr[self._ids(mujoco.mjtObj.mjOBJ_JOINT, names)].copy()

    # -- actuators: (A,), in layout.actuators order --------------------------------------

    @cached_property
    def actuators(self) -> np.ndarray:
        """``(A,)`` ids of the position actuators ``act_{ia}_{ja}``."""
        return self._ids(mujoco.mjtObj.mjOBJ_ACTUATOR,
                         [name("act", ia, ja) for ia, ja in self.layout.actuators])

    @cached_property
    def slide_qpos(self) -> np.ndarray:
        """``(A,)`` qpos addresses of the tips' slide joints ``slide_{ia}_{ja}`` (height, m)."""
        return self._joint_qpos([name("slide", ia, ja) for ia, ja in self.layout.actuators])

    @cached_property
    def slide_dofs(self) -> np.ndarray:
        """``(A,)`` DOF addresses of the tips' slide joints ``slide_{ia}_{ja}``."""
        return self.model.jnt_dofadr[self._ids(
            mujoco.mjtObj.mjOBJ_JOINT, [name("slide", ia, ja) for ia, ja in self.layout.actuators])]

    @cached_property
    def tip_bodies(self) -> np.ndarray:
        """``(A,)`` ids of the tip bodies ``tip_{ia}_{ja}``."""
        return self._ids(mujoco.mjtObj.mjOBJ_BODY,
                         [name("tip", ia, ja) for ia, ja in self.layout.actuators])

    # -- panels: (C,), in layout.cells order -----------------------------------------------

    @cached_property
    def panel_bodies(self) -> np.ndarray:
        """``(C,)`` ids of the panel bodies ``cell_{i}_{j}``."""
        return self._ids(mujoco.mjtObj.mjOBJ_BODY,
                         [name("cell", i, j) for i, j in self.layout.cells])

    @cached_property
    def pitch_qpos(self) -> np.ndarray:
        """``(C,)`` qpos addresses of the hinges ``pitch_{i}_{j}`` (theta, rad)."""
        return self._joint_qpos([name("pitch", i, j) for i, j in self.layout.cells])

    @cached_property
    def roll_qpos(self) -> np.ndarray:
        """``(C,)`` qpos addresses of the hinges ``roll_{i}_{j}`` (phi, rad)."""
        return self._joint_qpos([name("roll", i, j) for i, j in self.layout.cells])

    @cached_property
    def shoe_qpos(self) -> np.ndarray:
        """``(C, 3)`` qpos addresses of the shoes' ``shoe_{i}_{j}_{c}_x`` slides (c = 1 SE,
        2 NE, 3 NW; the ``_y`` slide follows at +1), metres in the panel frame."""
        cells = self.layout.cells
        return self._joint_qpos([name("shoe", i, j, c, "x") for i, j in cells
                                 for c in (1, 2, 3)]).reshape(len(cells), 3)

    @cached_property
    def shoe_bodies(self) -> np.ndarray:
        """``(C, 3)`` ids of the shoe bodies ``shoe_{i}_{j}_{c}``."""
        cells = self.layout.cells
        return self._ids(mujoco.mjtObj.mjOBJ_BODY, [name("shoe", i, j, c) for i, j in cells
                                                    for c in (1, 2, 3)]).reshape(len(cells), 3)

    @cached_property
    def plate_geoms(self) -> np.ndarray:
        """Ids of the panels' collision plates: geoms ``cell_{i}_{j}`` and, where the seam
        design has them, ``shoe_{i}_{j}_{c}`` (`lsan_mj.twin.model.params.panel_params`);
        in a kinematic twin's model with a pool of collision proxies, theirs."""
        geom = mujoco.mjtObj.mjOBJ_GEOM
        # The kinematic twin's pool of collision proxies (`lsan_mj.twin.model.kinematic.
        # pool_size`), where the model has one: their plates ``plates_{p}_{c}``.
        if mujoco.mj_name2id(self.model, geom, name(PROXY, 0, 0)) >= 0:
            return np.array([g for g in range(self.model.ngeom)
                             if self.model.geom(g).name.startswith(PROXY + "_")], int)
        panels = self._ids(geom, [name("cell", i, j) for i, j in self.layout.cells])
        shoes = [mujoco.mj_name2id(self.model, geom, name("shoe", i, j, c))
                 for i, j in self.layout.cells for c in (1, 2, 3)]
        return np.concatenate([panels, [g for g in shoes if g >= 0]]).astype(int)

    # -- objects: (N,) -----------------------------------------------------------------------

    @cached_property
    def _object_joints(self) -> np.ndarray:
        return self._ids(mujoco.mjtObj.mjOBJ_JOINT,
                         [name("obj", k) for k in range(self.n_objects)])

    @cached_property
    def object_qpos(self) -> np.ndarray:
        """``(N,)`` qpos addresses of the objects' free joints ``obj_{k}``: ``+0..2`` the
        position (m), ``+3..6`` the quaternion (MuJoCo docs, "Floating objects")."""
        return self.model.jnt_qposadr[self._object_joints].copy()

    @cached_property
    def object_qvel(self) -> np.ndarray:
        """``(N,)`` qvel addresses of the free joints: ``+0..2`` the linear velocity in the
        world frame (m/s)."""
        return self.model.jnt_dofadr[self._object_joints].copy()

    @cached_property
    def object_xyz(self) -> np.ndarray:
        """``(N, 3)`` qpos addresses of the objects' x, y, z (m)."""
        return self.object_qpos[:, None] + np.arange(3)

    @cached_property
    def object_spin_qpos(self) -> np.ndarray:
        """``(N,)`` qpos addresses of the shells' ball joints ``obj_{k}_spin`` (quaternion)."""
        return self._joint_qpos([name("obj", k, "spin") for k in range(self.n_objects)])

    @cached_property
    def object_geoms(self) -> np.ndarray:
        """``(N,)`` ids of the objects' geoms ``obj_{k}``."""
        return self._ids(mujoco.mjtObj.mjOBJ_GEOM,
                         [name("obj", k) for k in range(self.n_objects)])

    def reference_body(self, reference: tuple[int, int]) -> int:
        """Id of the panel body of cell ``reference`` (0-based)."""
        return int(self._ids(mujoco.mjtObj.mjOBJ_BODY, [name("cell", *reference)])[0])
