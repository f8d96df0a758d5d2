"""Off-screen rendering of a run: a camera rig, overlays, and MP4 videos.

Everything is drawn through a **visual-only copy** of the scenario's scene
(`lsan_mj.model.build_spec` plus a sky, a floor and a checkerboard of panel shades; no
physics is stepped in it). Its joints are the twin's, so a frame of the MuJoCo twin is
the twin's ``qpos`` copied in (`Scene.set_qpos`), and a frame of the analytic engine is
a pose set from the paper's kinematics (`Scene.set_state`: actuator heights ->
eqs. ``kinematic_1``/``kinematic_2`` -> tip slides, pitch/roll hinges and corner shoes;
objects on the surface at `kinematics.height_at`), followed by ``mj_kinematics``.

Overlays, in the frame (`Renderer.render`):

* the reference cell: a translucent green patch on its panel (`REFERENCE_RGBA`);
* object trails: polylines of line geoms on the current surface (`TRAIL_RGBA`);
* ghost markers: translucent blue spheres where the analytic model puts each object at
  the same sim time (`GHOST_RGBA`), so one sees where contact physics and the paper part;
* text burnt in with PIL: the sim time, the engine, a legend.

The library never sets ``MUJOCO_GL`` (the CLI does, before mujoco is imported); `gl_info`
says which backend and GL renderer the process got (``software`` for llvmpipe/softpipe/
swrast). Videos are written with mediapy through the ffmpeg binary `imageio_ffmpeg`
ships (`VideoSink`), frames streamed, and the file is closed (playable) on any exit.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import math
import os
import signal
from collections.abc import Callable, Iterator
from pathlib import Path

import mujoco
import numpy as np

from lsan_mj import kinematics
from lsan_mj.layout import CORNERS
from lsan_mj.scenario import Scenario

__all__ = [
    "CAMERAS",
    "REFERENCE_RGBA",
    "GHOST_RGBA",
    "OBJECT_RGBA",
    "TRAIL_RGBA",
    "VideoConfig",
    "GLInfo",
    "gl_info",
    "rig_camera",
    "Scene",
    "Renderer",
    "VideoSink",
    "frame_times",
    "interpolate_positions",
    "project",
    "render_trajectory",
    "TwinVideo",
]

CAMERAS = ("top", "three-quarter", "side")
"""Camera rig: ``top`` looks straight down (x to the right, y up in the image);
``three-quarter`` from beyond the SW corner, 35 degrees down; ``side`` a low view along
the rows (line of sight +x, 12 degrees down), showing the rows' profile."""

# Overlay colours (RGBA, 0..1). Chosen apart from each other and from the panels' greys,
# so a test can find each by its hue.
REFERENCE_RGBA = (0.05, 0.85, 0.25, 0.55)  # green patch
GHOST_RGBA = (0.15, 0.45, 1.0, 0.45)  # translucent blue spheres
OBJECT_RGBA = (0.95, 0.35, 0.05, 1.0)  # the objects (orange), as in lsan_mj.model
TRAIL_RGBA = (0.75, 0.15, 0.55, 0.9)  # magenta polylines
PANEL_SHADES = ((0.86, 0.86, 0.82), (0.76, 0.78, 0.80))  # checkerboard of the cells
GHOST_SCALE = 1.25  # ghost radius / object radius: a blue halo where both coincide
# Trail vertex spacing: this many object sizes, and at least TRAIL_MIN_SPACING of the
# surface's largest extent. Line geoms are cheap to add but not to rasterize in software
# (measured on llvmpipe: 1700 segments a frame tripled mjr_render's time).
TRAIL_SPACING = 2.0
TRAIL_MIN_SPACING = 0.01
TRAIL_MAX_POINTS = 120  # per object (bounds the user geoms drawn per frame)
SOFTWARE_RENDERERS = ("llvmpipe", "softpipe", "swrast", "software")
_FONT = "DejaVuSans.ttf"  # ships with matplotlib (matplotlib/mpl-data/fonts/ttf)


@dataclasses.dataclass(frozen=True, kw_only=True)
class VideoConfig:
    """How a run is filmed."""

    width: int = 640
    """Frame width, pixels (the offscreen buffer is sized to it)."""
    height: int = 480
    """Frame height, pixels."""
    fps: float = 30.0
    """Video frames per second."""
    camera: str = "three-quarter"
    """One of `CAMERAS`."""
    speed: float = 1.0
    """Playback speed: simulated seconds per video second."""
    trail: float = 20.0
    """Trail length, simulated seconds (0: no trails)."""
    ghosts: bool = True
    """Draw the analytic model's prediction (where one is given)."""
    quality: str = "auto"
    """``high`` (shadows, 4x MSAA), ``fast`` (neither), ``auto``: fast on a software
    renderer, high on a GPU."""
    crf: float = 23.0
    """H.264 constant rate factor (lower = better, larger files)."""
    object_scale: float = 1.0
    """Objects (and ghosts) drawn this many times their size (legibility on big surfaces;
    the legend says so)."""

    def __post_init__(self):
        for name, lo, hi in (("width", 16, 8192), ("height", 16, 8192)):
            v = getattr(self, name)
            if not (isinstance(v, int) and lo <= v <= hi and v % 2 == 0):
                raise ValueError(f"video {name} {v!r}: must be an even integer in "
                                 f"[{lo}, {hi}] (H.264 with yuv420p needs even sizes)")
        if not (0 < self.fps <= 240):
            raise ValueError(f"fps {self.fps!r}: must be in (0, 240]")
        if self.camera not in CAMERAS:
            raise ValueError(f"camera {self.camera!r}: must be one of {', '.join(CAMERAS)}")
        if not self.speed > 0:
            raise ValueError(f"speed {self.speed!r}: must be > 0")
        if self.trail < 0:
            raise ValueError(f"trail {self.trail!r}: must be >= 0 s")
        if not self.object_scale >= 1.0:
            raise ValueError(f"object_scale {self.object_scale!r}: must be >= 1")
        if self.quality not in ("auto", "fast", "high"):
            raise ValueError(f"quality {self.quality!r}: must be auto, fast or high")


# -- GL backend ---------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class GLInfo:
    """The OpenGL context this process renders with."""

    backend: str
    """``MUJOCO_GL`` as mujoco read it (egl, osmesa, glfw, ...)."""
    renderer: str
    """``GL_RENDERER``, e.g. ``llvmpipe (LLVM 15.0.6, 256 bits)`` or a GPU's name."""
    version: str
    """``GL_VERSION``."""
    vendor: str
    """``GL_VENDOR``."""

    @property
    def software(self) -> bool:
        """True for a CPU rasterizer (Mesa llvmpipe/softpipe/swrast)."""
        r = self.renderer.lower()
        return any(s in r for s in SOFTWARE_RENDERERS)

    def describe(self) -> str:
        kind = "software, on the CPU" if self.software else "hardware"
        return f"{self.backend.upper()}: {self.renderer}, OpenGL {self.version} ({kind})"


def _query_gl(backend: str) -> GLInfo:
    """GL strings of the context current on this thread."""
    from OpenGL import GL  # PyOpenGL, a mujoco dependency

    def s(name) -> str:
        v = GL.glGetString(name)
        return v.decode(errors="replace") if v else "?"

    return GLInfo(backend=backend, renderer=s(GL.GL_RENDERER), version=s(GL.GL_VERSION),
                  vendor=s(GL.GL_VENDOR))


def _backend_name() -> str:
    from mujoco.rendering.classic import gl_context

    name = os.environ.get("MUJOCO_GL", "") or "default"
    cls = getattr(gl_context, "GLContext", None)
    mod = getattr(cls, "__module__", "") or ""
    for b in ("egl", "osmesa", "glfw", "cgl", "wgl"):
        if b in mod:
            return b
    return name


@functools.cache
def gl_info() -> GLInfo:
    """Start a small off-screen context and report its backend and renderer.

    Raises whatever the GL backend raises when it cannot start (the CLI falls back from
    EGL to OSMesa on that). Cached: one probe per process.
    """
    m = mujoco.MjModel.from_xml_string("<mujoco><worldbody/></mujoco>")
    r = mujoco.Renderer(m, 16, 16)
    try:
        ctx = r._gl_context  # noqa: SLF001 (mujoco.Renderer exposes no accessor)
        if ctx is not None:
            ctx.make_current()
        return _query_gl(_backend_name())
    finally:
        r.close()


# -- camera rig ------------------------------------------------------------------------------


def _camera_frame(azimuth: float, elevation: float) -> tuple[np.ndarray, ...]:
    """Forward, up, right of a free camera (mjv_cameraFrame), azimuth/elevation in degrees."""
    a, e = math.radians(azimuth), math.radians(elevation)
    fwd = np.array([math.cos(a) * math.cos(e), math.sin(a) * math.cos(e), math.sin(e)])
    up = np.array([-math.cos(a) * math.sin(e), -math.sin(a) * math.sin(e), math.cos(e)])
    return fwd, up, np.cross(fwd, up)


_RIG = {  # name: (azimuth, elevation) degrees, MuJoCo free-camera convention
    "top": (90.0, -90.0),
    "three-quarter": (55.0, -35.0),
    "side": (0.0, -12.0),
}


def rig_camera(scenario: Scenario, name: str, *, aspect: float, fovy: float = 45.0,
               margin: float | None = None) -> mujoco.MjvCamera:
    """A free camera of the rig (`CAMERAS`) that frames the whole surface.

    The distance is the smallest at which the footprint's box (walls and strokes
    included) fits the view of vertical field of view ``fovy`` (degrees) and
    ``aspect`` = width / height, times ``margin`` (default 1.16 for ``top``, which keeps
    the surface clear of the text strips at the top and bottom, else 1.04).
    """
    if margin is None:
        margin = 1.16 if name == "top" else 1.04
    if name not in _RIG:
        raise ValueError(f"camera {name!r}: must be one of {', '.join(CAMERAS)}")
    lay = scenario.layout
    lx, ly = lay.extent
    top = lay.stroke * 1.1
    az, el = _RIG[name]
    fwd, up, right = _camera_frame(az, el)
    look = np.array([lx / 2, ly / 2, 0.25 * lay.stroke])
    corners = np.array([[x, y, z] for x in (0, lx) for y in (0, ly) for z in (0, top)]) - look
    ty = math.tan(math.radians(fovy) / 2)
    tx = ty * aspect
    # Camera at look - d fwd; a corner p has depth p.fwd + d, must satisfy |p.r| <= depth tx.
    need = np.maximum(np.abs(corners @ right) / tx, np.abs(corners @ up) / ty) - corners @ fwd
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = look
    cam.azimuth, cam.elevation = az, el
    cam.distance = float(need.max() * margin)
    return cam


def project(scene: mujoco.MjvScene, points: np.ndarray, width: int, height: int
            ) -> np.ndarray:
    """Pixel coordinates ``(..., 2)`` (column, row from the top-left) of world points
    ``(..., 3)`` in the camera of ``scene`` (after ``mjv_updateScene``; perspective)."""
    cams = scene.camera
    pos = np.mean([c.pos for c in cams], axis=0)
    fwd = np.mean([c.forward for c in cams], axis=0)
    up = np.mean([c.up for c in cams], axis=0)
    right = np.cross(fwd, up)
    c = cams[0]
    q = np.asarray(points, float) - pos
    z = q @ fwd
    # The frustum at the near plane: [left, right] x [bottom, top] (mjvGLCamera).
    x = (q @ right) / z * c.frustum_near
    y = (q @ up) / z * c.frustum_near
    # frustum_width 0: the renderer derives it from the viewport's aspect (mjvGLCamera).
    half_w = c.frustum_width or 0.5 * (c.frustum_top - c.frustum_bottom) * width / height
    u = (x - c.frustum_center + half_w) / (2 * half_w)
    v = (y - c.frustum_bottom) / (c.frustum_top - c.frustum_bottom)
    return np.stack([u * width, (1 - v) * height], -1)


# -- the visual-only scene -------------------------------------------------------------------


class Scene:
    """The visual-only copy of a scenario's scene: model, data and pose setters."""

    def __init__(self, scenario: Scenario, *, width: int, height: int,
                 object_scale: float = 1.0):
        from lsan_mj import model as model_builder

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
        _shade_panels(m, lay)
        w, l_ = lay.cell_size
        self.cell_size = (w, l_)
        jnt = lambda name: m.joint(name)  # noqa: E731
        acts = lay.actuators
        self._tip_q = np.array([m.jnt_qposadr[jnt(f"slide_{ia}_{ja}").id] for ia, ja in acts])
        self._tip_body = np.array([m.body(f"tip_{ia}_{ja}").id for ia, ja in acts])
        self._acts = acts
        cells = lay.cells
        self._cells = cells
        self._pitch_q = np.array([m.jnt_qposadr[jnt(f"pitch_{i}_{j}").id] for i, j in cells])
        self._roll_q = np.array([m.jnt_qposadr[jnt(f"roll_{i}_{j}").id] for i, j in cells])
        self._shoe_q = np.array([[m.jnt_qposadr[jnt(f"shoe_{i}_{j}_{c}_x").id]
                                  for c in (1, 2, 3)] for i, j in cells])
        n = scenario.n_objects
        self._obj_q = np.array([m.jnt_qposadr[jnt(f"obj_{k}").id] for k in range(n)])
        self._spin_q = np.array([m.jnt_qposadr[jnt(f"obj_{k}_spin").id] for k in range(n)])
        ir, jr = scenario.reference
        self.reference_body = m.body(f"cell_{ir}_{jr}").id
        self.rest = model_builder.object_geometry(scenario.objects.shape,
                                                  scenario.objects.size)[0]
        self._joint_names = [m.joint(k).name for k in range(m.njnt)]
        # Objects drawn object_scale times their size, lifted to rest on the surface.
        self.object_scale = object_scale
        self._lift = (object_scale - 1.0) * self.rest
        for k in range(n):
            g = m.geom(f"obj_{k}").id
            m.geom_size[g] *= object_scale
            m.geom_pos[g] *= object_scale
        self._update()

    # -- poses ---------------------------------------------------------------------------

    def check_compatible(self, model: mujoco.MjModel) -> None:
        """Raise `ValueError` unless ``model`` (the twin's) has this scene's joints."""
        names = [model.joint(k).name for k in range(model.njnt)]
        if model.nq != self.model.nq or names != self._joint_names:
            raise ValueError("the twin's model and the visual copy have different joints "
                             f"(nq {model.nq} vs {self.model.nq}); cannot copy its state")

    def set_qpos(self, qpos: np.ndarray) -> None:
        """Pose the scene from the twin's ``qpos`` (same model joints; `check_compatible`)."""
        self.data.qpos[:] = qpos
        if self._lift:
            self.data.qpos[self._obj_q + 2] += self._lift
        self._update()

    def set_state(self, heights: np.ndarray, positions: np.ndarray) -> None:
        """Pose the scene from the paper's kinematics.

        Args:
          heights: ``(n+1, m+1)`` actuator heights, metres.
          positions: ``(N, 2)`` object positions, metres; placed on the surface
            (`kinematics.height_at`) at their rest height, tilted with their cell.
        """
        q = self.data.qpos
        w, l_ = self.cell_size
        h = np.asarray(heights, float)
        q[self._tip_q] = h[self._acts[:, 0], self._acts[:, 1]]
        dz1, dz2 = kinematics.drops(h)
        ci, cj = self._cells[:, 0], self._cells[:, 1]
        theta = kinematics.pitch(dz1[ci, cj], w)
        phi = kinematics.roll(dz2[ci, cj], l_, theta)
        q[self._pitch_q] = theta
        q[self._roll_q] = phi
        rot = kinematics.rotation(theta, phi)  # (C, 3, 3) cell -> world
        corners = kinematics.corner_heights(h)[ci, cj]  # (C, 4)
        for c in (1, 2, 3):
            di, dj = CORNERS[c]
            d = np.stack([np.full_like(theta, di * w), np.full_like(theta, dj * l_),
                          corners[:, c] - corners[:, 0]], -1)
            local = np.einsum("cji,cj->ci", rot, d)  # R^T d: the corner in the panel frame
            q[self._shoe_q[:, c - 1]] = local[:, 0] - di * w
            q[self._shoe_q[:, c - 1] + 1] = local[:, 1] - dj * l_
        xy = np.asarray(positions, float)
        if len(xy):
            z, ij, ok = self.surface_height(xy, heights=h)
            adr = self._obj_q
            q[adr] = xy[:, 0]
            q[adr + 1] = xy[:, 1]
            q[adr + 2] = z + self.rest + self._lift
            quat = np.tile([1.0, 0.0, 0.0, 0.0], (len(xy), 1))
            cell_index = {tuple(c): k for k, c in enumerate(self._cells)}
            for k in np.flatnonzero(ok):
                mujoco.mju_mat2Quat(quat[k], rot[cell_index[tuple(ij[k])]].ravel())
            q[adr[:, None] + np.arange(3, 7)] = quat
            q[self._spin_q[:, None] + np.arange(4)] = [1.0, 0.0, 0.0, 0.0]
        self._update()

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

    def object_positions(self) -> np.ndarray:
        """``(N, 3)`` object centres, metres (without the display lift)."""
        p = self.data.qpos[self._obj_q[:, None] + np.arange(3)].copy()
        p[:, 2] -= self._lift
        return p


def _decorate(spec: mujoco.MjSpec, scenario: Scenario) -> None:
    """A sky for the visual copy (a texture only: bodies, joints and qpos unchanged).

    No floor: on a software rasterizer a screen-filling plane costs about as much as the
    whole surface (measured on llvmpipe, 640x480: 14.6 ms a frame without, 22.7 with).
    """
    spec.add_texture(name="lsan_sky", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT, rgb1=[0.98, 0.99, 1.0],
                     rgb2=[0.62, 0.70, 0.80], width=64, height=384)


def _shade_panels(m: mujoco.MjModel, layout) -> None:
    """Checkerboard the panels' visual plates so the cells read apart."""
    for i, j in layout.cells:
        b = m.body(f"cell_{i}_{j}").id
        shade = PANEL_SHADES[(i + j) % 2]
        for g in range(m.body_geomadr[b], m.body_geomadr[b] + m.body_geomnum[b]):
            if m.geom_group[g] == 2:
                m.geom_rgba[g] = (*shade, 1.0)
                m.geom_matid[g] = -1
    # Shoes (corner plates of the "corner" seam) carry their cell's shade too.
    for b in range(m.nbody):
        name = m.body(b).name
        if name.startswith("shoe_"):
            i, j = (int(s) for s in name.split("_")[1:3])
            for g in range(m.body_geomadr[b], m.body_geomadr[b] + m.body_geomnum[b]):
                if m.geom_group[g] == 2:
                    m.geom_rgba[g] = (*PANEL_SHADES[(i + j) % 2], 1.0)
                    m.geom_matid[g] = -1


# -- frames -----------------------------------------------------------------------------------


class Renderer:
    """Frames of a `Scene` with the overlays (module docstring) and burnt-in text."""

    def __init__(self, scene: Scene, config: VideoConfig, *, label: str = "",
                 ghost_label: str = "analytic model (paper)"):
        self.scene = scene
        self.config = config
        m = scene.model
        info = gl_info()
        high = config.quality == "high" or (config.quality == "auto" and not info.software)
        m.vis.quality.offsamples = 4 if high else 0
        m.light_castshadow[:] = 1 if high else 0
        m.vis.quality.shadowsize = 4096
        if not high:
            # Coarser cylinders and spheres (MuJoCo's default 28 slices x 16 stacks): the
            # 2 (n+1)(m+1) rods under the panels cost half a frame on llvmpipe.
            m.vis.quality.numslices = 12
            m.vis.quality.numstacks = 8
        self.gl = info
        self._r = mujoco.Renderer(m, config.height, config.width, max_geom=20000)
        self.camera = rig_camera(scene.scenario, config.camera,
                                 aspect=config.width / config.height, fovy=m.vis.global_.fovy)
        self._option = mujoco.MjvOption()
        n = scene.scenario.n_objects
        self._trail: list[list[tuple[float, float, float]]] = [[] for _ in range(n)]
        self.label = label
        self.ghost_label = ghost_label
        self._text = _TextLayer(config.width, config.height)
        self._size = scene.scenario.objects.size * scene.object_scale
        self.has_ghosts = False

    def close(self) -> None:
        self._r.close()

    @property
    def mjv_scene(self) -> mujoco.MjvScene:
        """The abstract scene of the last frame (its camera: `project`)."""
        return self._r.scene

    def render(self, t: float, *, ghosts: np.ndarray | None = None) -> np.ndarray:
        """The frame of the scene's current pose at sim time ``t`` (seconds).

        Args:
          ghosts: ``(N, 2)`` analytic positions at ``t``, metres (None: none drawn).
        Returns:
          ``(height, width, 3)`` uint8 RGB.
        """
        sc = self.scene
        r = self._r
        r.update_scene(sc.data, camera=self.camera, scene_option=self._option)
        mscene = r.scene
        self._reference_patch(mscene)
        xyz = sc.object_positions()
        if self.config.trail > 0:
            self._trails(mscene, t, xyz[:, :2])
        if ghosts is not None and self.config.ghosts:
            self.has_ghosts = True
            self._ghosts(mscene, np.asarray(ghosts, float))
        frame = r.render()
        return self._text.burn(frame, t, self)

    # -- overlays ------------------------------------------------------------------------

    def _add(self, mscene) -> mujoco.MjvGeom | None:
        if mscene.ngeom >= mscene.maxgeom:
            return None
        g = mscene.geoms[mscene.ngeom]
        mscene.ngeom += 1
        return g

    def _reference_patch(self, mscene) -> None:
        sc = self.scene
        d = sc.data
        b = sc.reference_body
        w, l_ = sc.cell_size
        rot = d.xmat[b].reshape(3, 3)
        lift = 0.004 * max(sc.layout.extent) + 1e-3
        centre = d.xpos[b] + rot @ np.array([w / 2, l_ / 2, lift])
        g = self._add(mscene)
        if g is None:
            return
        mujoco.mjv_initGeom(g, mujoco.mjtGeom.mjGEOM_BOX,
                            np.array([0.47 * w, 0.47 * l_, 1e-3 * min(w, l_)]), centre,
                            rot.ravel(), np.array(REFERENCE_RGBA, np.float32))
        g.emission = 0.4

    def _trails(self, mscene, t: float, xy: np.ndarray) -> None:
        sc, cfg = self.scene, self.config
        spacing = max(TRAIL_SPACING * self._size, TRAIL_MIN_SPACING * max(sc.layout.extent))
        width = max(1.5, cfg.height / 240.0)
        lift = 0.15 * self._size
        # Trails are drawn on the surface only: an object that leaves the footprint (lost
        # over a wall) leaves its trail at the edge, where it fades out.
        on = sc.layout.contains(np.asarray(xy, float))
        for k, p in enumerate(xy):
            pts = self._trail[k]
            if on[k] and (not pts or math.hypot(p[0] - pts[-1][1], p[1] - pts[-1][2])
                          >= spacing):
                pts.append((t, float(p[0]), float(p[1])))
            while pts and (len(pts) > TRAIL_MAX_POINTS or pts[0][0] < t - cfg.trail):
                pts.pop(0)
        all_pts = [np.array([(x, y) for _, x, y in pts] + ([tuple(xy[k])] if on[k] else []))
                   for k, pts in enumerate(self._trail)]
        all_pts = [a for a in all_pts if len(a) > 1]
        if not all_pts:
            return
        counts = [len(a) for a in all_pts]
        flat = np.concatenate(all_pts)
        z, _, _ = sc.surface_height(flat)
        flat3 = np.column_stack([flat, z + lift])
        rgba = np.array(TRAIL_RGBA, np.float32)
        line = mujoco.mjtGeom.mjGEOM_LINE
        zero3, eye = np.zeros(3), np.eye(3).ravel()
        start = 0
        for c in counts:
            seg = flat3[start:start + c]
            start += c
            for a, b in zip(seg[:-1], seg[1:], strict=True):
                if abs(b[0] - a[0]) + abs(b[1] - a[1]) < 1e-9:
                    continue  # a zero-length connector has no frame (NaNs)
                g = self._add(mscene)
                if g is None:
                    return
                # mjv_connector sets type, size, pos and mat only: initialise the rest
                # (a geom slot left from an earlier frame holds stale material ids).
                mujoco.mjv_initGeom(g, line, zero3, zero3, eye, rgba)
                mujoco.mjv_connector(g, line, width, a, b)

    def _ghosts(self, mscene, xy: np.ndarray) -> None:
        sc = self.scene
        z, _, _ = sc.surface_height(xy)
        r = GHOST_SCALE * self._size
        size = np.array([r, r, r])
        eye = np.eye(3).ravel()
        rgba = np.array(GHOST_RGBA, np.float32)
        for p, zk in zip(xy, z, strict=True):
            g = self._add(mscene)
            if g is None:
                return
            mujoco.mjv_initGeom(g, mujoco.mjtGeom.mjGEOM_SPHERE, size,
                                np.array([p[0], p[1], zk + sc.rest * sc.object_scale]), eye, rgba)


class _TextLayer:
    """Burns the sim time, the engine and a legend into frames (PIL, fonts of matplotlib)."""

    def __init__(self, width: int, height: int):
        import matplotlib
        from PIL import ImageFont

        font_dir = Path(matplotlib.get_data_path()) / "fonts" / "ttf"
        self.scale = s = height / 480.0
        self.big = ImageFont.truetype(str(font_dir / "DejaVuSans-Bold.ttf"), max(9, round(20 * s)))
        self.small = ImageFont.truetype(str(font_dir / _FONT), max(8, round(13 * s)))
        self.width, self.height = width, height

    def burn(self, frame: np.ndarray, t: float, renderer: Renderer) -> np.ndarray:
        from PIL import Image, ImageDraw

        img = Image.fromarray(frame)
        layer = self._static(renderer)
        img.paste(layer, (0, 0), layer)  # the label and legend, drawn once
        draw = ImageDraw.Draw(img, "RGBA")
        pad = round(8 * self.scale)
        text = f"t = {t:7.2f} s"
        if renderer.config.speed != 1:
            text += f"   (x{renderer.config.speed:g})"
        box = draw.textbbox((pad, pad), text, font=self.big)
        draw.rounded_rectangle((box[0] - pad // 2, box[1] - pad // 2, box[2] + pad // 2,
                                box[3] + pad // 2), radius=pad // 2, fill=(255, 255, 255, 200))
        draw.text((pad, pad), text, font=self.big, fill=(20, 20, 30, 255))
        return np.asarray(img)

    def _static(self, renderer: Renderer):
        """The engine label (top right) and the legend (bottom left), an RGBA image."""
        from PIL import Image, ImageDraw

        scale = renderer.scene.object_scale
        items = [(OBJECT_RGBA, "objects" if scale == 1 else f"objects (drawn x{scale:g})"),
                 (REFERENCE_RGBA, "reference cell")]
        if renderer.config.trail > 0:
            items.append((TRAIL_RGBA, "trails"))
        if renderer.has_ghosts:
            items.append((GHOST_RGBA, renderer.ghost_label))
        key = (renderer.label, tuple(label for _, label in items))
        if getattr(self, "_key", None) == key:
            return self._layer
        img = Image.new("RGBA", (self.width, self.height), (0, 0, 0, 0))
        draw = ImageDraw.Draw(img)
        s = self.scale
        pad = round(8 * s)
        if renderer.label:
            lbox = draw.textbbox((0, 0), renderer.label, font=self.small)
            x = self.width - pad - (lbox[2] - lbox[0])
            draw.rounded_rectangle((x - pad // 2, pad - pad // 2, self.width - pad // 2,
                                    pad + (lbox[3] - lbox[1]) + pad), radius=pad // 2,
                                   fill=(255, 255, 255, 200))
            draw.text((x, pad), renderer.label, font=self.small, fill=(20, 20, 30, 255))
        x, y = pad, self.height - pad - round(16 * s)
        sw = round(12 * s)
        widths = [draw.textbbox((0, 0), label, font=self.small)[2] for _, label in items]
        total = sum(widths) + len(items) * (sw + round(18 * s))
        draw.rounded_rectangle((x - pad // 2, y - pad // 2, x + total, y + round(16 * s)
                                + pad // 2 - 2), radius=pad // 2, fill=(255, 255, 255, 200))
        for (rgba, label), tw in zip(items, widths, strict=True):
            col = tuple(round(255 * c) for c in rgba[:3]) + (255,)
            draw.ellipse((x, y + round(2 * s), x + sw, y + round(2 * s) + sw), fill=col)
            draw.text((x + sw + round(5 * s), y), label, font=self.small, fill=(20, 20, 30, 255))
            x += sw + round(18 * s) + tw
        self._key, self._layer = key, img
        return img


# -- timing and interpolation ----------------------------------------------------------------


def frame_times(duration: float, config: VideoConfig) -> np.ndarray:
    """Sim times of the frames of a ``duration``-second run: ``round(duration / speed *
    fps)`` frames, ``k speed / fps`` apart from 0 (the video lasts ``duration / speed``)."""
    n = max(1, round(duration / config.speed * config.fps + 1e-9))
    return np.arange(n) * (config.speed / config.fps)


def interpolate_positions(traj, t: float) -> np.ndarray:
    """``(N, 2)`` positions of a `Trajectory` at time ``t`` (linear between samples)."""
    time = traj.time
    k = int(np.clip(np.searchsorted(time, t, side="right") - 1, 0, len(time) - 1))
    if k + 1 >= len(time) or time[k + 1] <= time[k]:
        return traj.positions[k].copy()
    a = (t - time[k]) / (time[k + 1] - time[k])
    a = min(max(a, 0.0), 1.0)
    return (1 - a) * traj.positions[k] + a * traj.positions[k + 1]


def interpolate_heights(traj, t: float) -> np.ndarray:
    """``(n+1, m+1)`` actuator heights of a `Trajectory` at time ``t`` (linear)."""
    time = traj.time
    k = int(np.clip(np.searchsorted(time, t, side="right") - 1, 0, len(time) - 1))
    if k + 1 >= len(time) or time[k + 1] <= time[k]:
        return traj.heights[k].copy()
    a = min(max((t - time[k]) / (time[k + 1] - time[k]), 0.0), 1.0)
    return (1 - a) * traj.heights[k] + a * traj.heights[k + 1]


# -- video files ------------------------------------------------------------------------------


class VideoSink:
    """An MP4 written frame by frame with mediapy and imageio-ffmpeg's ffmpeg binary.

    Use as a context manager: the encoder is closed on every exit (an error, Ctrl-C), so
    the file holds a playable video of the frames written. The encoder is started with
    SIGINT blocked, so a terminal's Ctrl-C reaches only this process, which then closes
    the encoder itself instead of racing it.
    """

    def __init__(self, path: str | Path, *, width: int, height: int, fps: float,
                 crf: float = 23.0):
        import imageio_ffmpeg
        import mediapy

        mediapy.set_ffmpeg(imageio_ffmpeg.get_ffmpeg_exe())
        self.path = Path(path)
        self.frames = 0
        # x264 "superfast": a fraction of the CPU of its default ("medium") at the same
        # crf, for larger files; the encoder shares the CPU with the renderer.
        self._writer = mediapy.VideoWriter(self.path, shape=(height, width), fps=fps,
                                           crf=crf, codec="h264",
                                           ffmpeg_args=["-preset", "superfast"])
        self._open = False

    def __enter__(self) -> VideoSink:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        with _sigint_blocked():
            self._writer.__enter__()
        self._open = True
        return self

    def add(self, frame: np.ndarray) -> None:
        """Append one ``(height, width, 3)`` uint8 frame."""
        self._writer.add_image(frame)
        self.frames += 1

    def close(self) -> None:
        if self._open:
            self._open = False
            self._writer.close()

    def __exit__(self, *exc) -> None:
        self.close()


@contextlib.contextmanager
def _sigint_blocked() -> Iterator[None]:
    """Block SIGINT in this thread while children are spawned (they inherit the mask)."""
    if not hasattr(signal, "pthread_sigmask"):
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


# -- whole runs -------------------------------------------------------------------------------


def _ghost_source(ghosts):
    return None if ghosts is None else (lambda t: interpolate_positions(ghosts, t))


def render_trajectory(scenario: Scenario, traj, path: str | Path, *,
                      config: VideoConfig = VideoConfig(), ghosts=None,
                      label: str = "analytic model (paper's kinematics)",
                      on_frame: Callable[[int, int, float], None] | None = None) -> dict:
    """Film a recorded `Trajectory` through the visual-only scene (no physics).

    Panels are posed from the trajectory's ``heights`` and objects placed at its
    ``positions`` (both interpolated to the frame times).

    Args:
      ghosts: another `Trajectory` drawn as ghost markers (e.g. the analytic one under a
        hardware log); None: none.
      on_frame: called ``(frames done, frames in all, sim time)`` after every frame.
    Returns:
      ``{"frames", "fps", "duration", "path", "gl"}`` (video seconds in ``duration``).
    """
    times = frame_times(float(traj.time[-1]) if len(traj.time) else 0.0, config)
    scene = Scene(scenario, width=config.width, height=config.height,
                  object_scale=config.object_scale)
    rend = Renderer(scene, config, label=label)
    ghost = _ghost_source(ghosts)
    try:
        with VideoSink(path, width=config.width, height=config.height, fps=config.fps,
                       crf=config.crf) as sink:
            for k, t in enumerate(times):
                scene.set_state(interpolate_heights(traj, t), interpolate_positions(traj, t))
                sink.add(rend.render(float(t), ghosts=None if ghost is None else ghost(t)))
                if on_frame is not None:
                    on_frame(k + 1, len(times), float(t))
    finally:
        rend.close()
    return {"frames": sink.frames, "fps": config.fps, "duration": sink.frames / config.fps,
            "path": str(path), "gl": rend.gl.describe()}


class TwinVideo:
    """Films the MuJoCo twin while it runs: pass `observe` as ``twin.run``'s observer.

    ``observe(physics, t)`` is called after physics steps; at the first step at or past
    each frame time it copies the twin's ``qpos`` into the visual scene and writes a
    frame. Use as a context manager around the run (the video is closed on any exit)::

        with TwinVideo(scenario, "out.mp4", ghosts=analytic_traj) as video:
            twin.run(scenario, observer=video.observe)
    """

    def __init__(self, scenario: Scenario, path: str | Path, *,
                 config: VideoConfig = VideoConfig(), ghosts=None,
                 label: str = "MuJoCo twin (contact physics)",
                 on_frame: Callable[[int, int, float], None] | None = None):
        self.config = config
        self.times = frame_times(scenario.duration, config)
        self.scene = Scene(scenario, width=config.width, height=config.height,
                  object_scale=config.object_scale)
        self.renderer = Renderer(self.scene, config, label=label)
        self._ghost = _ghost_source(ghosts)
        self._sink = VideoSink(path, width=config.width, height=config.height,
                               fps=config.fps, crf=config.crf)
        self._next = 0
        self._checked = False
        self.on_frame = on_frame
        self.path = Path(path)

    @property
    def gl(self) -> GLInfo:
        return self.renderer.gl

    @property
    def frames(self) -> int:
        return self._sink.frames

    def __enter__(self) -> TwinVideo:
        self._sink.__enter__()
        return self

    def __exit__(self, *exc) -> None:
        try:
            self._sink.close()
        finally:
            self.renderer.close()

    def observe(self, physics, t: float) -> None:
        """Write every frame whose time has come (``t`` the sim time now, seconds)."""
        times = self.times
        # Half a physics step of slack: a step that lands on a frame time films it.
        eps = 0.5 * float(physics.model.opt.timestep)
        if self._next >= len(times) or t + eps < times[self._next]:
            return
        if not self._checked:
            self.scene.check_compatible(physics.model.ptr if hasattr(physics.model, "ptr")
                                        else physics.model)
            self._checked = True
        self.scene.set_qpos(np.asarray(physics.data.qpos))
        while self._next < len(times) and t + eps >= times[self._next]:
            tf = float(times[self._next])
            ghosts = None if self._ghost is None else self._ghost(tf)
            self._sink.add(self.renderer.render(tf, ghosts=ghosts))
            self._next += 1
            if self.on_frame is not None:
                self.on_frame(self._next, len(times), tf)

    def summary(self) -> dict:
        return {"frames": self.frames, "fps": self.config.fps,
                "duration": self.frames / self.config.fps, "path": str(self.path),
                "gl": self.gl.describe()}
