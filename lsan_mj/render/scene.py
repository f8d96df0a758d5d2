"""The visual-only copy of a scenario's scene, posed from the twin's qpos or from the
paper's kinematics; the colours of everything drawn.
"""

from __future__ import annotations

from typing import NamedTuple

import mujoco
import numpy as np

from lsan_mj import kinematics
from lsan_mj.layout import CORNERS
from lsan_mj.scenario import Scenario
from lsan_mj.twin.model.params import OBJECT_RGBA  # noqa: F401  (re-exported: one colour)
from lsan_mj.twin.names import Addresses

# Overlay colours (RGBA, 0..1). Chosen apart from each other and from the panels' greys,
# so a test can find each by its hue.
REFERENCE_RGBA = (0.05, 0.85, 0.25, 0.55)  # green patch
GHOST_RGBA = (0.15, 0.45, 1.0, 0.6)  # blue discs on the surface, under the objects
TRAIL_RGBA = (0.75, 0.15, 0.55, 0.9)  # magenta polylines (alpha at their newest end)
EXIT_RGBA = (1.0, 0.55, 0.0, 1.0)  # the exit chute: orange, apart from the green cell
PARKED_RGBA = (0.45, 0.35, 0.65, 1.0)  # delivered objects, parked beyond the chute: violet
PANEL_SHADES = ((0.86, 0.86, 0.82), (0.76, 0.78, 0.80))  # checkerboard of the cells
# The fast quality's flat sky (RGB, 0..1): the mean of the gradient skybox (`_decorate`)
# over the background of the three-quarter view's frames (sampled, S(5,6), 640x480).
SKY_RGB = (0.72, 0.78, 0.855)
GHOST_SCALE = 1.6  # ghost disc radius / object radius: a blue ring where both coincide
PARK_SPACING = 2.5  # parked objects' spacing, object sizes


class Pose(NamedTuple):
    """What a frame shows, computed apart from the scene it is shown in (`Scene.show`)."""

    qpos: np.ndarray
    """The visual copy's ``(nq,)`` joint positions (objects lifted and parked)."""
    parked: np.ndarray
    """``(N,)`` bool: object delivered, shown parked beyond the exit chute."""
    heights: np.ndarray | None = None
    """``(A,)`` tip heights, m, of a kinematic surface (its qpos holds no tips); None: in
    ``qpos``."""


class Scene:
    """The visual-only copy of a scenario's scene: model, data and pose setters."""

    def __init__(self, scenario: Scenario, *, width: int, height: int,
                 object_scale: float = 1.0):
        from lsan_mj.twin import model as model_builder

        self.scenario = scenario
        self.layout = lay = scenario.layout
        # Nominal W x L plates ("exact" seam): a clean checkerboard. The joints (and so
        # qpos) are the same for every seam design, so the twin's state copies in.
        spec = model_builder.build_spec(scenario, with_objects=True, seam="exact")
        _decorate(spec, scenario)
        m = spec.compile()
        # The offscreen buffer is sized to the video before any context exists.
        m.vis.global_.offwidth = max(width, m.vis.global_.offwidth)
        m.vis.global_.offheight = max(height, m.vis.global_.offheight)
        m.vis.global_.fovy = 45.0
        m.vis.map.znear = 0.01
        m.vis.headlight.ambient[:] = 0.3
        m.vis.headlight.diffuse[:] = 0.3
        m.vis.headlight.specular[:] = 0.05
        # The model's sun, slanted (from the south-west) and dimmed, so that tilted
        # panels show as different shades and level ones do not saturate.
        sun = m.light("sun").id
        m.light_dir[sun] = np.array([0.35, 0.5, -1.0]) / np.linalg.norm([0.35, 0.5, -1.0])
        m.light_diffuse[sun] = 0.5
        m.light_specular[sun] = 0.1
        self.model = m
        self.data = mujoco.MjData(m)
        key = m.key("home").id
        mujoco.mj_resetDataKeyframe(m, self.data, key)
        self._home = self.data.qpos.copy()
        w, l_ = lay.cell_size
        self.cell_size = (w, l_)
        # Named access, resolved once (lsan_mj.twin.names): the twin's map of this model.
        n = scenario.n_objects
        self.addresses = adr = Addresses(m, lay, n)
        self._acts = lay.actuators
        self._cells = lay.cells
        self._tip_body = adr.tip_bodies
        # The kinematic surface's tips and panels are mocap bodies posed from the tips'
        # heights (`lsan_mj.twin.model.KinematicSurface`); the mechanism's tips sit on
        # slides, its panels on hinges and shoes.
        self._surface = (model_builder.KinematicSurface(m, scenario)
                         if model_builder.is_kinematic(scenario) else None)
        if self._surface is None:
            self._tip_q = adr.slide_qpos
            self._pitch_q, self._roll_q = adr.pitch_qpos, adr.roll_qpos
            self._shoe_q = adr.shoe_qpos
        self._obj_q, self._spin_q = adr.object_qpos, adr.object_spin_qpos
        self.reference_body = adr.reference_body(scenario.reference)
        _shade_panels(m, adr)
        self.rest = model_builder.object_geometry(scenario.objects.shape,
                                                  scenario.objects.size)[0]
        self._joint_names = [m.joint(k).name for k in range(m.njnt)]
        # Objects drawn object_scale times their size, lifted to rest on the surface.
        self.object_scale = object_scale
        self._lift = (object_scale - 1.0) * self.rest
        for g in adr.object_geoms:
            m.geom_size[g] *= object_scale
            m.geom_pos[g] *= object_scale
        # Objects coloured one by one (on the surface or parked), the chute orange.
        self._obj_geoms = adr.object_geoms
        m.geom_matid[self._obj_geoms] = -1
        m.geom_rgba[self._obj_geoms] = OBJECT_RGBA
        chute = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_MATERIAL, "chute")
        if chute >= 0:
            m.mat_rgba[chute] = EXIT_RGBA
        self._tray = _tray(scenario, scenario.objects.size * object_scale, self.rest * object_scale)
        # Each cell's panel body, by (i, j) (-1: no cell there).
        self._panel_of = np.full((lay.n, lay.m), -1)
        self._panel_of[lay.cells[:, 0], lay.cells[:, 1]] = adr.panel_bodies
        self._update()

    # -- poses ---------------------------------------------------------------------------

    def check_compatible(self, model: mujoco.MjModel) -> None:
        """Raise `ValueError` unless ``model`` (the twin's) has this scene's joints."""
        names = [model.joint(k).name for k in range(model.njnt)]
        if model.nq != self.model.nq or names != self._joint_names:
            raise ValueError("the twin's model and the visual copy have different joints "
                             f"(nq {model.nq} vs {self.model.nq}); cannot copy its state")

    def set_qpos(self, qpos: np.ndarray, heights: np.ndarray | None = None) -> None:
        """Pose the scene from the twin's ``qpos`` (same model joints; `check_compatible`)
        and, for a kinematic surface, its tips' ``heights`` (`pose_from_qpos`)."""
        self.show(self.pose_from_qpos(qpos, heights))

    def set_state(self, heights: np.ndarray, positions: np.ndarray) -> None:
        """Pose the scene from the paper's kinematics (`pose_from_state`)."""
        self.show(self.pose_from_state(heights, positions))

    def pose_from_qpos(self, qpos: np.ndarray, heights: np.ndarray | None = None) -> Pose:
        """The pose of the twin's ``qpos``: objects lifted by the display scale, the parked
        ones (the twin parks them under the surface) in their places beyond the chute.
        ``heights``: ``(A,)`` the tips' heights (m) of a kinematic surface, whose qpos
        holds none (`lsan_mj.twin.environment.TwinPhysics.surface`); unused otherwise.

        Reads nothing the scene shows (only what is fixed at construction), so another
        thread may compute poses while frames are drawn (`lsan_mj.render.pipeline`).
        """
        q = np.array(qpos, float)
        if self._lift:
            q[self._obj_q + 2] += self._lift
        parked = q[self._obj_q + 2] < -1.5 * self.layout.stroke
        self._park(q, parked)
        if self._surface is None:
            return Pose(q, parked)
        if heights is None:
            raise ValueError("a kinematic surface's qpos holds no tips: pass their heights")
        return Pose(q, parked, np.array(heights, float))

    def pose_from_state(self, heights: np.ndarray, positions: np.ndarray) -> Pose:
        """The pose of the paper's kinematics (thread-safe as `pose_from_qpos`).

        Args:
          heights: ``(n+1, m+1)`` actuator heights, metres.
          positions: ``(N, 2)`` object positions, metres; placed on the surface
            (`kinematics.height_at`) at their rest height, tilted with their cell; not
            finite: delivered through an exit, parked.
        """
        q = self._home.copy()
        w, l_ = self.cell_size
        h = np.asarray(heights, float)
        tips = h[self._acts[:, 0], self._acts[:, 1]]
        if self._surface is None:
            q[self._tip_q] = tips
        ci, cj = self._cells[:, 0], self._cells[:, 1]
        theta, phi = (a[ci, cj] for a in kinematics.cell_angles(h, self.cell_size))
        rot = kinematics.rotation(theta, phi)  # (C, 3, 3) cell -> world
        corners = kinematics.corner_heights(h)[ci, cj]  # (C, 4)
        if self._surface is None:  # the kinematic surface's panels: posed in `show`
            q[self._pitch_q] = theta
            q[self._roll_q] = phi
        for c in (1, 2, 3) if self._surface is None else ():
            di, dj = CORNERS[c]
            d = np.stack([np.full_like(theta, di * w), np.full_like(theta, dj * l_),
                          corners[:, c] - corners[:, 0]], -1)
            local = np.einsum("cji,cj->ci", rot, d)  # R^T d: the corner in the panel frame
            q[self._shoe_q[:, c - 1]] = local[:, 0] - di * w
            q[self._shoe_q[:, c - 1] + 1] = local[:, 1] - dj * l_
        xy = np.asarray(positions, float)
        gone = np.zeros(len(xy), bool)
        if len(xy):
            gone = ~np.isfinite(xy).all(-1)  # delivered through an exit: parked as the twin
            from lsan_mj.twin.environment import park_spot

            spot = park_spot(self.layout)
            xy = np.where(gone[:, None], spot[:2], xy)
            z, ij, ok = self.surface_height(xy, heights=h)
            adr = self._obj_q
            q[adr] = xy[:, 0]
            q[adr + 1] = xy[:, 1]
            q[adr + 2] = np.where(gone, spot[2], z + self.rest + self._lift)
            quat = np.tile([1.0, 0.0, 0.0, 0.0], (len(xy), 1))
            cell_index = {tuple(c): k for k, c in enumerate(self._cells)}
            for k in np.flatnonzero(ok):
                mujoco.mju_mat2Quat(quat[k], rot[cell_index[tuple(ij[k])]].ravel())
            q[adr[:, None] + np.arange(3, 7)] = quat
            q[self._spin_q[:, None] + np.arange(4)] = [1.0, 0.0, 0.0, 0.0]
            self._park(q, gone)
        return Pose(q, gone, None if self._surface is None else tips)

    def show(self, pose: Pose) -> None:
        """Pose the scene: its ``qpos``, the parked objects coloured `PARKED_RGBA`, the
        others `OBJECT_RGBA`."""
        m = self.model
        self.data.qpos[:] = pose.qpos
        if self._surface is not None:  # mocap tips and panels (kinematic surface)
            self.data.userdata[self._surface.height_adr] = pose.heights
            self._surface.pose(self.data)
        m.geom_rgba[self._obj_geoms] = OBJECT_RGBA
        if self._tray is not None and pose.parked.any():
            m.geom_rgba[self._obj_geoms[pose.parked]] = PARKED_RGBA
        self._update()

    def _park(self, q: np.ndarray, parked: np.ndarray) -> None:
        """Delivered objects moved, in ``q``, to their places beyond the exit chute."""
        if self._tray is None or not parked.any():
            return
        adr = self._obj_q[parked]
        spot = self._tray[: parked.sum()]
        q[adr], q[adr + 1], q[adr + 2] = spot[:, 0], spot[:, 1], spot[:, 2]
        q[adr[:, None] + np.arange(3, 7)] = [1.0, 0.0, 0.0, 0.0]

    def _update(self) -> None:
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_camlight(self.model, self.data)

    # -- what is shown -------------------------------------------------------------------

    def heights(self) -> np.ndarray:
        """``(n+1, m+1)`` actuator tip heights now shown, metres (0 off the actuators)."""
        h = np.zeros(self.layout.actuator_mask.shape)
        h[self._acts[:, 0], self._acts[:, 1]] = self.data.xpos[self._tip_body, 2]
        return h

    def surface_height(self, xy: np.ndarray, *, heights: np.ndarray | None = None
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(z (P,), cell (P, 2), on_surface (P,))`` of points ``xy`` ``(P, 2)``; points
        off the cells are clamped to the nearest footprint point for their height."""
        h = self.heights() if heights is None else heights
        lay = self.layout
        xy = np.clip(np.asarray(xy, float), 0.0, lay.extent)
        ij = lay.cell_of(xy)
        ok = (ij >= 0).all(-1)
        z = np.zeros(len(xy))
        if ok.any():
            z[ok] = kinematics.height_at(h, ij[ok], xy[ok], lay.cell_size)
        return z, ij, ok

    def surface_frame(self, xy: np.ndarray
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(points (P, 3), rotations (P, 3, 3), shades (P, 3))``: the surface point under
        each of ``xy`` ``(P, 2)``, its cell's orientation and its panel's RGB
        (`PANEL_SHADES` by ``(i + j) % 2``; identity and the shades' mean off the cells)."""
        z, ij, ok = self.surface_height(xy)
        rot = np.tile(np.eye(3), (len(z), 1, 1))
        shade = np.tile(np.mean(PANEL_SHADES, axis=0), (len(z), 1))
        i, j = ij[ok, 0], ij[ok, 1]
        rot[ok] = self.data.xmat[self._panel_of[i, j]].reshape(-1, 3, 3)
        shade[ok] = np.asarray(PANEL_SHADES)[(i + j) % 2]
        return np.column_stack([np.asarray(xy, float), z]), rot, shade

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """World box ``(lo (3,), hi (3,))`` around everything but the objects on the
        surface: panels at full stroke, walls, the exit chute and the parked objects'
        places beyond it, metres."""
        m, d = self.model, self.data
        keep = np.ones(m.ngeom, bool)
        keep[self._obj_geoms] = False
        keep &= m.geom_group <= 2
        centre = np.einsum("gij,gj->gi", d.geom_xmat.reshape(-1, 3, 3),
                           m.geom_aabb[:, :3]) + d.geom_xpos
        half = np.einsum("gij,gj->gi", np.abs(d.geom_xmat.reshape(-1, 3, 3)),
                         m.geom_aabb[:, 3:])
        lo = (centre - half)[keep].min(0)
        hi = (centre + half)[keep].max(0)
        hi[2] = max(hi[2], 1.1 * self.layout.stroke)
        if self._tray is not None:
            r = self.scenario.objects.size * self.object_scale
            lo = np.minimum(lo, self._tray.min(0) - r)
            hi = np.maximum(hi, self._tray.max(0) + r)
        return lo, hi

    def object_positions(self) -> np.ndarray:
        """``(N, 3)`` object centres, metres (without the display lift)."""
        p = self.data.qpos[self._obj_q[:, None] + np.arange(3)].copy()
        p[:, 2] -= self._lift
        return p


def _tray(scenario: Scenario, size: float, rest: float) -> np.ndarray | None:
    """``(N, 3)`` places of delivered objects (``size`` their drawn size, ``rest`` their
    centre's height at rest, m): a square grid beyond the exit chute's end, centred on the
    opening, `PARK_SPACING` sizes apart (None without an exit)."""
    import math

    from lsan_mj.twin.model.params import CHUTE_LENGTH, CHUTE_SLOPE

    ex = scenario.exit_opening()
    if ex is None:
        return None
    n = scenario.n_objects
    cols = math.ceil(math.sqrt(n))
    side = scenario.layout.cell_size[1 - ex.axis]
    length = CHUTE_LENGTH * side
    angle = math.atan(CHUTE_SLOPE)
    out = 1.0 if ex.side else -1.0
    gap = PARK_SPACING * size
    k = np.arange(n)
    along, across = k // cols, k % cols - (cols - 1) / 2
    p = np.zeros((n, 3))
    p[:, ex.axis] = ex.edge + out * (length * math.cos(angle) + gap * (along + 1))
    p[:, 1 - ex.axis] = 0.5 * (ex.span[0] + ex.span[1]) + gap * across
    p[:, 2] = -length * math.sin(angle) + rest
    return p


def _decorate(spec: mujoco.MjSpec, scenario: Scenario) -> None:
    """A sky for the visual copy, the walls' boxes merged (textures and geoms only:
    bodies, joints and qpos unchanged).

    No floor: on a software rasterizer a screen-filling plane costs about as much as the
    whole surface (measured on llvmpipe, 640x480: 14.6 ms a frame without, 22.7 with).
    """
    spec.add_texture(name="lsan_sky", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT, rgb1=[0.98, 0.99, 1.0],
                     rgb2=[0.62, 0.70, 0.80], width=64, height=384)
    _merge_walls(spec)


def _merge_walls(spec: mujoco.MjSpec) -> None:
    """The walls' visual boxes, one per boundary edge, merged into one box per straight
    run of abutting or overlapping pieces (S(5,6): 22 boxes -> 4). The same volume in
    fewer draw calls, transparent ones, which llvmpipe draws slowly (measured at 640x480,
    S(5,6) mid-run: without the 22 boxes the GL draw took 19.6 ms instead of 25.5); and
    without the darker seams where the padded pieces overlapped.
    """
    runs: dict[tuple, list] = {}
    for g in list(spec.worldbody.geoms):
        if (g.material != "wall" or g.type != mujoco.mjtGeom.mjGEOM_BOX
                or not np.allclose(g.quat, [1.0, 0.0, 0.0, 0.0])):
            continue
        pos, size = np.array(g.pos), np.array(g.size)
        thin = int(np.argmin(size[:2]))  # the wall's thickness axis; it runs along 1 - thin
        key = (thin, *np.round([pos[thin], pos[2], size[thin], size[2]], 9), g.group)
        runs.setdefault(key, []).append((pos[1 - thin] - size[1 - thin],
                                         pos[1 - thin] + size[1 - thin], g))
    for (thin, *_), pieces in runs.items():
        pieces.sort(key=lambda p: p[0])
        merged = [list(pieces[0])]
        for lo, hi, g in pieces[1:]:
            if lo <= merged[-1][1] + 1e-9:
                merged[-1][1] = max(merged[-1][1], hi)
                spec.delete(g)
            else:
                merged.append([lo, hi, g])
        for lo, hi, g in merged:
            pos, size = np.array(g.pos), np.array(g.size)
            pos[1 - thin], size[1 - thin] = (lo + hi) / 2, (hi - lo) / 2
            g.pos, g.size = pos, size


def _shade_panels(m: mujoco.MjModel, adr: Addresses) -> None:
    """Checkerboard the panels' visual plates (and their shoes': the corner plates of the
    "corner" seam) so the cells read apart."""
    first = "_".join(str(v) for v in ("shoe", *adr.layout.cells[0], 1))
    mechanism = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, first) >= 0
    shoes = adr.shoe_bodies if mechanism else np.zeros((len(adr.layout.cells), 0), int)
    for (i, j), panel, corners in zip(adr.layout.cells, adr.panel_bodies, shoes, strict=True):
        shade = (*PANEL_SHADES[(i + j) % 2], 1.0)  # as `Scene.surface_frame`
        for b in (panel, *corners):
            for g in range(m.body_geomadr[b], m.body_geomadr[b] + m.body_geomnum[b]):
                if m.geom_group[g] == 2:
                    m.geom_rgba[g] = shade
                    m.geom_matid[g] = -1


# -- frames -----------------------------------------------------------------------------------
