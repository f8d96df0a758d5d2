"""One frame with its overlays: reference patch, trails, ghost markers, burnt-in text.
"""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np

from lsan_mj.render.camera import rig_camera
from lsan_mj.render.config import VideoConfig
from lsan_mj.render.gl import gl_info
from lsan_mj.render.scene import (
    EXIT_RGBA,
    GHOST_RGBA,
    GHOST_SCALE,
    OBJECT_RGBA,
    PARKED_RGBA,
    REFERENCE_RGBA,
    SKY_RGB,
    TRAIL_RGBA,
    Scene,
)

# Trail vertex spacing: this many object sizes, and at least TRAIL_MIN_SPACING of the
# surface's largest extent. Each segment is a draw call with its own GL state (line width,
# lighting off and on again): measured on llvmpipe (S(5,6) at 640x480, trails filled at
# 30 fps as a film fills them, one process), 4 sizes instead of 2 halved the segments
# (t = 3 s: 146 against 265; t = 20 s: 262 against 551) and the draw's thread CPU at
# t = 20 s (32.7 ms against 45.6), the paths the same to the eye (docs/videos.md).
TRAIL_SPACING = 4.0
TRAIL_MIN_SPACING = 0.01
TRAIL_MAX_POINTS = 120  # per object (bounds the user geoms drawn per frame)


_FONT = "DejaVuSans.ttf"  # ships with matplotlib (matplotlib/mpl-data/fonts/ttf)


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
        # Fast: no shadow map at all (a 4096^2 depth texture, unused without shadows, took
        # 0.15 of the renderer's 0.6 s start on llvmpipe).
        m.vis.quality.shadowsize = 4096 if high else 0
        if not high:
            # Coarser cylinders and spheres (MuJoCo's default 28 slices x 16 stacks): the
            # 2 (n+1)(m+1) rods under the panels cost half a frame on llvmpipe.
            m.vis.quality.numslices = 12
            m.vis.quality.numstacks = 8
        self.gl = info
        self._r = mujoco.Renderer(m, config.height, config.width, max_geom=20000)
        # Fast: a flat sky, one opaque box behind the scene (`_backdrop`), for the skybox,
        # whose cube-map texturing of the background cost about a third of the GL draw on
        # llvmpipe (S(5,6), 640x480, one run: 29.7 ms with it, 20.8 with the backdrop).
        self._flat_sky = not high
        self._sky: tuple | None = None  # the backdrop geom's (size, pos, mat, rgba)
        if self._flat_sky:
            self._r.scene.flags[mujoco.mjtRndFlag.mjRND_SKYBOX] = 0
        self.camera = rig_camera(scene.scenario, config.camera,
                                 aspect=config.width / config.height, fovy=m.vis.global_.fovy,
                                 bounds=scene.bounds())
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
        """The frame of the scene's current pose at sim time ``t`` (seconds): `draw`,
        then `caption`.

        Args:
          ghosts: ``(N, 2)`` analytic positions at ``t``, metres (None: none drawn).
        Returns:
          ``(height, width, 3)`` uint8 RGB.
        """
        frame = self.draw(t, ghosts=ghosts)
        return self.caption(frame, t, ghosts_shown=self.has_ghosts)

    def draw(self, t: float, *, ghosts: np.ndarray | None = None) -> np.ndarray:
        """The scene and its overlays drawn by OpenGL, without the text: a new
        ``(height, width, 3)`` uint8 array. On the thread that built this renderer (its
        GL context is current there)."""
        sc = self.scene
        r = self._r
        r.update_scene(sc.data, camera=self.camera, scene_option=self._option)
        mscene = r.scene
        if self._flat_sky:
            self._backdrop(mscene)
        self._reference_patch(mscene)
        xyz = sc.object_positions()
        if self.config.trail > 0:
            self._trails(mscene, t, xyz[:, :2])
        if ghosts is not None and self.config.ghosts:
            self.has_ghosts = True
            self._ghosts(mscene, np.asarray(ghosts, float))
        return r.render()

    def caption(self, frame: np.ndarray, t: float, *, ghosts_shown: bool) -> np.ndarray:
        """``frame`` with the sim time, the label and the legend burnt in (the ghosts'
        entry when ``ghosts_shown``: `has_ghosts` after the frame's `draw`). Reads only
        what is fixed at construction, so it may run on another thread than `draw`, one
        thread at a time."""
        return self._text.burn(frame, t, self, ghosts_shown)

    # -- overlays ------------------------------------------------------------------------

    def _add(self, mscene) -> mujoco.MjvGeom | None:
        if mscene.ngeom >= mscene.maxgeom:
            return None
        g = mscene.geoms[mscene.ngeom]
        mscene.ngeom += 1
        return g

    def _backdrop(self, mscene) -> None:
        """The flat sky: a box across the whole view at half the far plane's distance,
        facing the camera, drawn opaque (once, behind everything). Lit as any geom: its
        colour is ``rgba (emission + light)``, ``light`` the scene's lights on its face
        (fixed-function GL: each light's ambient plus diffuse times the cosine; specular
        off), so ``rgba = SKY_RGB / (1 + light)`` with emission 1 shows `SKY_RGB`."""
        if self._sky is None:  # the camera and the lights are fixed for a renderer
            cam = mscene.camera[0]
            pos, fwd, up = (np.asarray(v, float) for v in (cam.pos, cam.forward, cam.up))
            dist = 0.5 * cam.frustum_far
            half_h = dist * max(abs(cam.frustum_top), abs(cam.frustum_bottom)) / cam.frustum_near
            half_w = half_h * self.config.width / self.config.height + dist * abs(
                cam.frustum_center) / cam.frustum_near
            light = np.zeros(3)
            for k in range(mscene.nlight):
                li = mscene.lights[k]
                # The face's normal is -fwd; a light shines along its dir.
                light += np.asarray(li.ambient) + np.asarray(li.diffuse) * max(
                    0.0, float(fwd @ np.asarray(li.dir)))
            rgba = np.array([*(np.array(SKY_RGB) / (1.0 + light)), 1.0], np.float32)
            # A right-handed frame whose +z face looks back at the camera.
            mat = np.column_stack([np.cross(fwd, up), up, -fwd]).ravel()
            self._sky = (np.array([1.2 * half_w, 1.2 * half_h, 1e-3 * dist]),
                         pos + dist * fwd, mat, rgba)
        g = self._add(mscene)
        if g is None:
            return
        mujoco.mjv_initGeom(g, mujoco.mjtGeom.mjGEOM_BOX, *self._sky)
        g.emission = 1.0
        g.specular = 0.0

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
        """Each object's path over the last ``config.trail`` seconds: translucent lines
        lifted over the surface, `TRAIL_RGBA` at the newest end, clear at the oldest.

        Kept as MuJoCo's translucent lines (drawn over the reference patch): measured on
        llvmpipe, opaque boxes in colours blended in advance (as the ghosts') drew no
        faster, and showed under the reference patch's green."""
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
        # Each path's points (time, x, y), the object's place now last: segments between
        # consecutive points of one path, faded by their older end's age.
        paths = [pts + ([(t, float(xy[k][0]), float(xy[k][1]))] if on[k] else [])
                 for k, pts in enumerate(self._trail)]
        segments = [(p[i], p[i + 1]) for p in paths for i in range(len(p) - 1)]
        if not segments:
            return
        ends = np.array(segments)  # (S, 2, 3): (time, x, y) of both ends
        fade = np.maximum(0.0, 1.0 - (t - ends[:, 0, 0]) / cfg.trail)
        flat = ends[:, :, 1:].reshape(-1, 2)
        z, _, _ = sc.surface_height(flat)
        pts3 = np.column_stack([flat, z + lift]).reshape(-1, 2, 3)
        rgba = np.zeros((len(ends), 4), np.float32)
        rgba[:] = TRAIL_RGBA
        rgba[:, 3] *= fade
        # A zero-length segment has no direction.
        keep = np.abs(pts3[:, 1, :2] - pts3[:, 0, :2]).sum(1) >= 1e-9
        start, rgba = pts3[keep, 0], rgba[keep]
        size, mat = _line_frames(pts3[keep, 1] - start, width)
        first = mscene.ngeom
        count = min(len(start), mscene.maxgeom - first)
        geoms, line = mscene.geoms, mujoco.mjtGeom.mjGEOM_LINE
        for k in range(count):  # one MuJoCo call a segment, every field set
            mujoco.mjv_initGeom(geoms[first + k], line, size[k], start[k], mat[k], rgba[k])
        mscene.ngeom = first + count

    def _ghosts(self, mscene, xy: np.ndarray) -> None:
        """Discs flat on the surface, under the objects: an object on its prediction
        shows as the object in a blue ring; the object is never hidden.

        `GHOST_RGBA` over the panel, blended in advance: each disc is drawn opaque in
        the colour that MuJoCo's translucent disc made over its panel (translucent geoms
        are drawn twice, so alpha a covers 1 - (1 - a)^2; the disc lies flat on the panel,
        so both are lit alike and blending before or after the lighting is the same).
        One opaque draw instead of two blended ones (llvmpipe, S(5,6) at 640x480, one
        process: 25.6 ms a frame against 27.9 with the 20 translucent discs)."""
        sc = self.scene
        live = np.isfinite(xy).all(-1)  # delivered through the exit: no ghost
        pts, rot, shade = sc.surface_frame(np.nan_to_num(xy))
        r = GHOST_SCALE * self._size
        h = 0.02 * self._size
        size = np.array([r, h, 0.0])  # a cylinder's radius, half-height
        cover = 1.0 - (1.0 - GHOST_RGBA[3]) ** 2
        rgb = cover * np.array(GHOST_RGBA[:3]) + (1.0 - cover) * shade
        rgba = np.column_stack([rgb, np.ones(len(rgb))]).astype(np.float32)
        for p, rk, c in zip(pts[live], rot[live], rgba[live], strict=True):
            g = self._add(mscene)
            if g is None:
                return
            mujoco.mjv_initGeom(g, mujoco.mjtGeom.mjGEOM_CYLINDER, size,
                                p + rk[:, 2] * (2 * h), rk.ravel(), c)


def _line_frames(d: np.ndarray, width: float) -> tuple[np.ndarray, np.ndarray]:
    """Line geoms from their starts along ``d`` ``(S, 3)`` (non-zero), as
    `mujoco.mjv_connector` makes them: ``size (S, 3)`` (width, width, length) and ``mat
    (S, 9)``, a right-handed frame whose z axis is along ``d`` (MuJoCo draws a line from
    the geom's origin to ``size[2]`` along its z; the x and y axes are any pair normal to
    it). All segments at once: `mjv_connector` is a call a segment, as many again as
    `mjv_initGeom`'s."""
    length = np.linalg.norm(d, axis=1)
    z = d / length[:, None]
    # x normal to z: the world's x crossed in where z is near the world's z, else z's.
    helper = np.where(np.abs(z[:, 2:3]) < 0.9, [0.0, 0.0, 1.0], [1.0, 0.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x, axis=1)[:, None]
    y = np.cross(z, x)
    mat = np.stack([x, y, z], axis=-1).reshape(-1, 9)  # columns: the geom's axes
    size = np.column_stack([np.full(len(d), width), np.full(len(d), width), length])
    return size, mat


def _box(draw, xy, *, radius: int, fill) -> None:
    """A rounded rectangle that stays well formed on the smallest frames (16x16)."""
    x0, y0, x1, y1 = xy
    x1, y1 = max(x0, x1), max(y0, y1)
    radius = max(0, min(radius, (x1 - x0) // 2, (y1 - y0) // 2))
    draw.rounded_rectangle((x0, y0, x1, y1), radius=radius, fill=fill)


class _TextLayer:
    """Burns the sim time, the engine and a legend into frames (PIL, fonts of matplotlib)."""

    def __init__(self, width: int, height: int):
        import matplotlib
        from PIL import Image, ImageDraw, ImageFont

        font_dir = Path(matplotlib.get_data_path()) / "fonts" / "ttf"
        self.scale = s = height / 480.0
        self.big = ImageFont.truetype(str(font_dir / "DejaVuSans-Bold.ttf"), max(9, round(20 * s)))
        self.small = ImageFont.truetype(str(font_dir / _FONT), max(8, round(13 * s)))
        self.width, self.height = width, height
        self._measure = ImageDraw.Draw(Image.new("RGB", (1, 1)))  # text sizes only
        self._boxes: dict[int, tuple] = {}  # the time's box, by the text's length

    def burn(self, frame: np.ndarray, t: float, renderer: Renderer, ghosts_shown: bool
             ) -> np.ndarray:
        """A copy of ``frame`` with the text in; only the pieces' rectangles are touched
        (each drawn on its crop: the same pixels as drawn on the whole frame, without
        converting the whole frame to an image and back)."""
        from PIL import Image, ImageDraw

        out = np.array(frame)
        # The label and the legend, drawn once; pasted where they are only (elsewhere the
        # layer is clear: the frame's pixels unchanged).
        for piece, (x, y) in self._static(renderer, ghosts_shown):
            region = out[y:y + piece.height, x:x + piece.width]
            img = Image.fromarray(region)
            img.paste(piece, (0, 0), piece)
            region[:] = np.asarray(img)
        pad = round(8 * self.scale)
        text = f"t = {t:7.2f} s"
        if renderer.config.speed != 1:
            text += f"   (x{renderer.config.speed:g})"
        # The box of the widest text of this length (every digit an 8): one size for the
        # whole film, measured once (measuring each frame's text cost as much as drawing it).
        box = self._boxes.get(len(text))
        if box is None:
            widest = "".join("8" if c.isdigit() else c for c in text)
            box = self._boxes[len(text)] = self._measure.textbbox((pad, pad), widest,
                                                                   font=self.big)
        x0, y0 = max(0, box[0] - pad // 2), max(0, box[1] - pad // 2)
        x1, y1 = min(self.width, box[2] + pad // 2 + 1), min(self.height, box[3] + pad // 2 + 1)
        if x1 <= x0 or y1 <= y0:
            return out
        region = out[y0:y1, x0:x1]
        img = Image.fromarray(region)
        draw = ImageDraw.Draw(img, "RGBA")
        _box(draw, (box[0] - pad // 2 - x0, box[1] - pad // 2 - y0, box[2] + pad // 2 - x0,
                    box[3] + pad // 2 - y0), radius=pad // 2, fill=(255, 255, 255, 200))
        draw.text((pad - x0, pad - y0), text, font=self.big, fill=(20, 20, 30, 255))
        region[:] = np.asarray(img)
        return out

    def _static(self, renderer: Renderer, ghosts_shown: bool) -> list:
        """The engine label (top right) and the legend (bottom left): ``[(RGBA image,
        its top-left corner)]``, the parts of the frame-sized layer that are not clear."""
        from PIL import Image, ImageDraw

        scale = renderer.scene.object_scale
        items = [(OBJECT_RGBA, "objects" if scale == 1 else f"objects (drawn x{scale:g})"),
                 (REFERENCE_RGBA, "reference cell")]
        if renderer.config.trail > 0:
            items.append((TRAIL_RGBA, "trails"))
        if ghosts_shown:
            items.append((GHOST_RGBA, renderer.ghost_label))
        if renderer.scene.scenario.exit is not None:
            items += [(EXIT_RGBA, "exit chute"), (PARKED_RGBA, "delivered")]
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
            _box(draw, (x - pad // 2, pad - pad // 2, self.width - pad // 2,
                                    pad + (lbox[3] - lbox[1]) + pad), radius=pad // 2,
                                   fill=(255, 255, 255, 200))
            draw.text((x, pad), renderer.label, font=self.small, fill=(20, 20, 30, 255))
        x, y = pad, self.height - pad - round(16 * s)
        sw = round(12 * s)
        widths = [draw.textbbox((0, 0), label, font=self.small)[2] for _, label in items]
        total = sum(widths) + len(items) * (sw + round(18 * s))
        _box(draw, (x - pad // 2, y - pad // 2, x + total, y + round(16 * s)
                                + pad // 2 - 2), radius=pad // 2, fill=(255, 255, 255, 200))
        for (rgba, label), tw in zip(items, widths, strict=True):
            col = tuple(round(255 * c) for c in rgba[:3]) + (255,)
            draw.ellipse((x, y + round(2 * s), x + sw, y + round(2 * s) + sw), fill=col)
            draw.text((x + sw + round(5 * s), y), label, font=self.small, fill=(20, 20, 30, 255))
            x += sw + round(18 * s) + tw
        pieces = []
        half = self.height // 2
        for top, bottom in ((0, half), (half, self.height)):  # the label's, the legend's
            box = img.crop((0, top, self.width, bottom)).getbbox()
            if box is not None:
                box = (box[0], box[1] + top, box[2], box[3] + top)
                pieces.append((img.crop(box), box[:2]))
        self._key, self._layer = key, pieces
        return pieces


# -- timing and interpolation ----------------------------------------------------------------
