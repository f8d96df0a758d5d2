"""Headless rendering: MP4s of short rollouts, read back frame by frame, and what is in them.

Videos are read back with imageio-ffmpeg's frame reader (mediapy's reader passes
``-vsync``, which the bundled ffmpeg 9 no longer accepts).
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")  # before mujoco is imported

import ctypes.util  # noqa: E402
import json  # noqa: E402
import signal  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import threading  # noqa: E402

import imageio_ffmpeg  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from small_surface import THREE, small  # noqa: E402

from lsan_mj import analytic, render, twin  # noqa: E402
from lsan_mj import scenario as sc  # noqa: E402
from lsan_mj.cli import main  # noqa: E402
from lsan_mj.errors import TwinDivergence  # noqa: E402
from lsan_mj.trajectory import Trajectory  # noqa: E402

SCENARIO = small(THREE + '\nshape = "sphere"\nsize = 0.08\nfriction = 0.02', 2.0)
W, H, FPS, DURATION = 320, 240, 10.0, 2.0


def read_video(path):
    """``(frames (F, H, W, 3) uint8, meta)`` read with imageio-ffmpeg directly (the oracle
    of `lsan_mj.render.read_video`)."""
    gen = imageio_ffmpeg.read_frames(str(path))
    meta = next(gen)
    w, h = meta["size"]
    frames = [np.frombuffer(f, np.uint8).reshape(h, w, 3) for f in gen]
    return np.array(frames), meta


def hue_mask(img, rgba, tol=60):
    """Pixels near an overlay colour blended at its alpha over the panels' light grey."""
    a = rgba[3]
    target = np.array([255 * (a * c + (1 - a) * 0.8) for c in rgba[:3]])
    return np.abs(img.astype(float) - target).max(-1) < tol


def is_blue(img):
    """The ghosts' blue, over a panel, an object or the green reference patch (teal)."""
    i = img.astype(int)
    return i[..., 2] - i[..., 0] > 60


def is_green(img):
    i = img.astype(int)
    return (i[..., 1] - i[..., 0] > 60) & (i[..., 1] - i[..., 2] > 60)


@pytest.fixture(scope="module")
def scenario():
    return sc.parse(SCENARIO, source="test_render")


@pytest.fixture(scope="module")
def config():
    return render.VideoConfig(width=W, height=H, fps=FPS, camera="top")


@pytest.fixture(scope="module")
def twin_video(tmp_path_factory, scenario, config):
    """The twin filmed with analytic ghosts: (path, analytic trajectory, twin result)."""
    path = tmp_path_factory.mktemp("render") / "twin.mp4"
    ghosts = analytic.run(scenario).trajectory
    with render.TwinVideo(scenario, path, config=config, ghosts=ghosts) as video:
        result = twin.run(scenario, observer=video.observe)
    return path, ghosts, result, video


def camera_projection(scenario, config):
    """A renderer of the same rig, to project world points to pixels."""
    scene = render.Scene(scenario, width=config.width, height=config.height)
    r = render.Renderer(scene, config)
    r.render(0.0)
    return scene, r


def test_gl_info_names_backend_and_renderer():
    info = render.gl_info()
    assert info.backend in ("egl", "osmesa", "glfw")
    assert info.renderer and info.renderer != "?"
    assert isinstance(info.software, bool)
    assert info.renderer in info.describe()


def test_video_has_duration_times_fps_frames_of_the_size(twin_video):
    path, _, _, video = twin_video
    frames, meta = read_video(path)
    assert len(frames) == round(DURATION * FPS) == video.frames
    assert frames.shape[1:] == (H, W, 3)
    assert meta["fps"] == pytest.approx(FPS)
    # Not blank: every frame has contrast, and the sky, panels and overlays differ.
    assert (frames.reshape(len(frames), -1, 3).std(1).mean(-1) > 20).all()


def test_reference_marker_colour_is_present(twin_video, scenario, config):
    path, *_ = twin_video
    frames, _ = read_video(path)
    assert is_green(frames[0]).sum() > 200
    # ... and where the reference cell projects.
    scene, r = camera_projection(scenario, config)
    ir, jr = scenario.reference
    centre = np.array([ir + 0.5, jr + 0.5, 0.0])  # 1 m cells, level reference
    u, v = render.project(r.mjv_scene, centre, W, H).round().astype(int)
    r.close()
    assert is_green(frames[0][v - 3:v + 4, u - 3:u + 4]).mean() > 0.8


def test_pixels_change_where_objects_move(twin_video, scenario, config):
    path, _, result, _ = twin_video
    frames, _ = read_video(path)
    traj = result.trajectory
    scene, r = camera_projection(scenario, config)
    start = np.column_stack([traj.positions[0], np.full(3, scene.rest)])
    moved = np.linalg.norm(traj.positions[-1] - traj.positions[0], axis=1) > 0.3
    assert moved.any(), "the wave law should move some object 0.3 m in 2 s"
    px0 = render.project(r.mjv_scene, start, W, H).round().astype(int)
    r.close()
    diff = np.abs(frames[-1].astype(int) - frames[0].astype(int)).max(-1)
    for k in np.flatnonzero(moved):
        u, v = px0[k]
        assert diff[v - 1:v + 2, u - 1:u + 2].max() > 60, f"object {k} left no change"
    # Elsewhere the picture stays put (up to the encoder's noise).
    assert np.median(diff) < 6


def test_ghost_markers_follow_the_analytic_trajectory(twin_video, scenario, config):
    path, ghosts, _, _ = twin_video
    frames, _ = read_video(path)
    scene, r = camera_projection(scenario, config)
    times = render.frame_times(scenario.duration, config)
    found = total = 0
    for k in (0, len(frames) // 2, len(frames) - 1):
        xy = render.interpolate_positions(ghosts, times[k])
        z, _, _ = scene.surface_height(xy, heights=render.interpolate_heights(ghosts, times[k]))
        px = render.project(r.mjv_scene, np.column_stack([xy, z + scene.rest]), W, H)
        for u, v in px.round().astype(int):
            total += 1
            found += is_blue(frames[k][v - 4:v + 5, u - 4:u + 5]).sum() >= 3
    r.close()
    assert found == total
    # Blue appears only near ghosts: none in the sky corner.
    assert not is_blue(frames[-1][:10, :10]).any()


def test_read_video_gives_the_frames_and_rate_back(twin_video, tmp_path):
    path, _, _, video = twin_video
    frames, fps = render.read_video(path)
    oracle, meta = read_video(path)
    assert fps == pytest.approx(FPS) and frames.dtype == np.uint8
    assert frames.shape == (video.frames, H, W, 3)
    np.testing.assert_array_equal(frames, oracle)
    (tmp_path / "junk.mp4").write_bytes(b"not a video")
    with pytest.raises(OSError, match="junk.mp4"):
        render.read_video(tmp_path / "junk.mp4")


def is_orange(img):
    i = img.astype(int)
    return (i[..., 0] > 150) & (i[..., 0] - i[..., 2] > 90) & (i[..., 1] - i[..., 2] > 20)


def test_an_object_on_its_ghost_stays_visible(scenario, config):
    """The ghost is a disc under the object: where both coincide the object's own
    colour is at its centre and the ghost's blue rings it."""
    scene = render.Scene(scenario, width=W, height=H)
    r = render.Renderer(scene, config)
    h = np.zeros((4, 3))
    xy = np.array([[0.5, 1.5], [2.5, 0.5], [1.5, 1.5]])
    scene.set_state(h, xy)
    frame = r.render(0.0, ghosts=xy)
    px = render.project(r.mjv_scene, np.column_stack([xy, np.full(3, scene.rest)]), W, H)
    ring = render.project(r.mjv_scene, np.column_stack([xy + [0.11, 0.0], np.zeros(3)]), W, H)
    r.close()
    for (u, v), (ur, vr) in zip(px.round().astype(int), ring.round().astype(int),
                                strict=True):
        assert is_orange(frame[v - 1:v + 2, u - 1:u + 2]).all(), "object hidden by its ghost"
        assert is_blue(frame[vr - 1:vr + 2, ur - 1:ur + 2]).any(), "no ring around it"


def test_the_fast_sky_is_flat_sky_rgb_and_high_keeps_the_skybox(scenario):
    """Fast quality: the background is the backdrop's `SKY_RGB`, exactly up to 8-bit
    rounding (its lighting is undone in its colour); high: the gradient skybox."""
    from lsan_mj.render.scene import SKY_RGB

    corners = []
    for quality in ("fast", "high"):
        for camera in render.CAMERAS:
            cfg = render.VideoConfig(width=160, height=120, camera=camera, quality=quality)
            scene = render.Scene(scenario, width=160, height=120)
            r = render.Renderer(scene, cfg)
            frame = r.draw(0.0)  # no text: the corners are background
            r.close()
            corners.append(frame[[0, 0, -1, -1], [0, -1, 0, -1]].astype(int))
    sky = np.round(255 * np.array(SKY_RGB))
    for c in corners[:len(render.CAMERAS)]:
        assert np.abs(c - sky).max() <= 1, c
    # The skybox's gradient, seen from the three-quarter camera: lighter at the top.
    high = corners[len(render.CAMERAS) + render.CAMERAS.index("three-quarter")]
    top, bottom = high[:2], high[2:]
    assert (top.sum(1) > bottom.sum(1)).all()


def test_a_ghost_shows_its_colour_blended_twice_over_its_panel(scenario):
    """The ghost disc, drawn opaque, shows what MuJoCo's translucent disc showed: alpha a
    drawn twice over the panel covers 1 - (1 - a)^2 of it. The disc and the panel lie in
    one plane, so the lighting scales both alike: ghost / panel = blend / panel shade."""
    from lsan_mj.render.scene import GHOST_RGBA, PANEL_SHADES

    cfg = render.VideoConfig(width=320, height=240, camera="three-quarter", quality="fast")
    scene = render.Scene(scenario, width=320, height=240)
    r = render.Renderer(scene, cfg)
    scene.set_state(np.zeros((4, 3)), np.array([[0.2, 0.2], [2.8, 0.2], [2.8, 1.8]]))
    ghost = np.array([[2.5, 1.5]])  # the middle of cell (2, 1), no object there
    frame = r.draw(0.0, ghosts=np.vstack([ghost, np.full((2, 2), np.nan)]))
    at = np.array([[2.5, 1.5, 0.0], [2.5, 1.15, 0.0]])  # the disc's centre; bare panel
    (u, v), (up, vp) = render.project(r.mjv_scene, at, 320, 240).round().astype(int)
    r.close()
    disc, panel = frame[v, u].astype(float), frame[vp, up].astype(float)
    a = GHOST_RGBA[3]
    cover = 1 - (1 - a) ** 2
    shade = np.array(PANEL_SHADES[(2 + 1) % 2])
    expected = panel * (cover * np.array(GHOST_RGBA[:3]) + (1 - cover) * shade) / shade
    # 8-bit rounding of both pixels and the panel's specular glint (a few levels at most).
    assert np.abs(disc - np.minimum(expected, 255)).max() <= 4, (disc, expected)


EXIT_SCENARIO = SCENARIO.replace("cell = [2, 1]\n", 'cell = [2, 1]\nexit = "south"\n')


@pytest.mark.parametrize("size", [(1280, 720), (480, 640)])
def test_the_camera_frames_the_chute_and_the_parked_objects(size):
    """At any aspect the three-quarter camera holds the whole scene box (walls, chute,
    the delivered objects' places); the chute is orange, a delivered object violet."""
    scenario = sc.parse(EXIT_SCENARIO, source="test_render exit")
    w, h = size
    cfg = render.VideoConfig(width=w, height=h, camera="three-quarter", quality="fast")
    scene = render.Scene(scenario, width=w, height=h)
    r = render.Renderer(scene, cfg)
    xy = np.array([[np.nan, np.nan], [2.5, 0.5], [1.5, 1.5]])  # object 0 delivered
    scene.set_state(np.zeros((4, 3)), xy)
    frame = r.render(5.0)
    lo, hi = scene.bounds()
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])])
    px = render.project(r.mjv_scene, corners, w, h)
    parked = scene.object_positions()[0]
    u, v = render.project(r.mjv_scene, parked, w, h).round().astype(int)
    r.close()
    assert (px >= 0).all() and (px[:, 0] <= w).all() and (px[:, 1] <= h).all()
    assert lo[1] < -0.25, "the box reaches past the south chute"
    assert parked[1] < 0 and parked[2] > -1.0, "parked beyond the chute, in view"
    i = frame[v - 1:v + 2, u - 1:u + 2].astype(int)
    assert ((i[..., 2] - i[..., 1] > 40) & (i[..., 0] - i[..., 1] > 20)).all(), "not violet"
    i = frame.astype(int)
    chute = (i[..., 0] > 180) & (i[..., 1] > 110) & (i[..., 1] - i[..., 2] > 80)  # not the objects
    assert chute.sum() > 100, "no orange chute"


def test_quality_high_turns_on_shadows_and_msaa_on_any_renderer(scenario):
    scene = render.Scene(scenario, width=64, height=48)
    high = render.Renderer(scene, render.VideoConfig(width=64, height=48, quality="high"))
    assert scene.model.vis.quality.offsamples == 4 and scene.model.light_castshadow.all()
    high.close()
    fast = render.Renderer(scene, render.VideoConfig(width=64, height=48, quality="fast"))
    assert scene.model.vis.quality.offsamples == 0 and not scene.model.light_castshadow.any()
    assert scene.model.vis.quality.shadowsize == 0  # no shadow map to allocate
    fast.close()


def _on_a_fresh_thread(fn) -> None:
    """Run ``fn`` on a new thread; re-raise its error here."""
    errors = []

    def run():
        try:
            fn()
        except BaseException as e:  # noqa: BLE001 (re-raised below)
            errors.append(e)

    t = threading.Thread(target=run)
    t.start()
    t.join()
    if errors:
        raise errors[0]


def _film_threads():
    return [t.name for t in threading.enumerate() if t.name.startswith("lsan-")]


def test_staged_frames_equal_the_sequential_ones_bit_for_bit(twin_video, scenario, config,
                                                             tmp_path):
    """The pipeline's threads film the very frames of one thread doing each stage in turn
    (the fixture's video is the staged one), twin and analytic alike.

    The one thread is a fresh one, as the render stage's is: on pytest's main thread,
    after the other tests' renderers, llvmpipe drew the ghosts over the reference patch
    differently (the same film on a fresh thread, or in a fresh process, matches)."""
    path, ghosts, _, _ = twin_video
    one = tmp_path / "sequential.mp4"

    def film_on_one_thread():
        with render.TwinVideo(scenario, one, config=config, ghosts=ghosts,
                              threads=False) as v:
            twin.run(scenario, observer=v.observe)

    _on_a_fresh_thread(film_on_one_thread)
    staged, _ = read_video(path)
    sequential, _ = read_video(one)
    assert staged.shape == sequential.shape == (round(DURATION * FPS), H, W, 3)
    np.testing.assert_array_equal(staged, sequential)
    times = {}

    def film_analytic(threads):
        times[threads] = render.render_trajectory(
            scenario, ghosts, tmp_path / f"a{threads}.mp4", config=config, ghosts=ghosts,
            threads=threads)["stages"]

    for threads in (True, False):
        _on_a_fresh_thread(lambda threads=threads: film_analytic(threads))
    np.testing.assert_array_equal(read_video(tmp_path / "aTrue.mp4")[0],
                                  read_video(tmp_path / "aFalse.mp4")[0])
    # Each stage's CPU is counted, on its thread or all on the caller's; only the staged
    # film waits on queues (the caller for room, the render and encode stages for work).
    staged, alone = times[True], times[False]
    for st in (staged, alone):
        assert set(st.cpu) == {"render", "encode"} and all(v > 0 for v in st.cpu.values())
    assert set(staged.waiting) == {"pose", "render", "encode"}
    assert all(v >= 0 for v in staged.waiting.values())
    assert alone.waiting == {}


def test_a_simulation_error_midway_leaves_no_file_and_no_thread(tmp_path, scenario, config):
    from lsan_mj.render.pipeline import SWITCH_INTERVAL_S

    path = tmp_path / "broken.mp4"
    before, during = sys.getswitchinterval(), []
    with pytest.raises(RuntimeError, match="diverged here"):
        with render.TwinVideo(scenario, path, config=config) as video:
            def observe(physics, t):
                video.observe(physics, t)
                during.append(sys.getswitchinterval())
                if t >= 0.7:
                    raise RuntimeError("diverged here")

            twin.run(scenario, observer=observe)
    assert video.frames >= 1  # it failed mid-video, after frames were written
    assert list(tmp_path.iterdir()) == []  # no video, no temporary file
    assert _film_threads() == []
    # The GIL's switch interval short while the stages ran, the process's own after.
    assert set(during) == {min(before, SWITCH_INTERVAL_S)}
    assert sys.getswitchinterval() == before


def test_a_render_error_is_raised_in_the_caller_with_no_file_left(tmp_path, scenario, config,
                                                                  monkeypatch):
    path = tmp_path / "broken.mp4"
    draw = render.Renderer.draw
    calls = []

    def failing(self, t, **kw):
        calls.append(t)
        if len(calls) == 4:
            raise ValueError("no GL today")
        return draw(self, t, **kw)

    monkeypatch.setattr(render.Renderer, "draw", failing)
    traj = analytic.run(scenario).trajectory
    with pytest.raises(ValueError, match="no GL today"):
        render.render_trajectory(scenario, traj, path, config=config)
    assert list(tmp_path.iterdir()) == []
    assert _film_threads() == []


@pytest.mark.parametrize("stop", [KeyboardInterrupt, TwinDivergence],
                         ids=["interrupted", "diverged"])
def test_a_stop_midway_leaves_a_playable_video(tmp_path, scenario, config, stop):
    """Ctrl-C (or SIGTERM as the CLI raises it) and a diverged twin keep the frames
    written, as the CLI keeps what was computed."""
    path = tmp_path / "cut.mp4"

    def stop_at_7(k, n, t):
        if k == 7:
            raise stop() if stop is KeyboardInterrupt else stop("nan in qacc", time=t)

    with pytest.raises(stop):
        with render.TwinVideo(scenario, path, config=config, on_frame=stop_at_7) as video:
            twin.run(scenario, observer=video.observe)
    frames, _ = read_video(path)
    assert 7 <= len(frames) == video.frames < round(DURATION * FPS)
    assert [p.name for p in tmp_path.iterdir()] == ["cut.mp4"]
    assert _film_threads() == []


def test_cli_analytic_video_and_size_fps_validation(tmp_path, capsys):
    toml = tmp_path / "s.toml"
    toml.write_text(SCENARIO)
    out = tmp_path / "ana.mp4"
    assert main(["run", str(toml), "--engine", "analytic", "--video", str(out), "--fps", "5",
                 "--size", "160x120", "--camera", "three-quarter", "--quiet"]) == 0
    frames, _ = read_video(out)
    assert frames.shape == (10, 120, 160, 3)
    err = capsys.readouterr().err
    assert "rendering with" in err and ("software" in err or "hardware" in err)
    for bad in (["--size", "640by480"], ["--size", "641x480"], ["--fps", "0"]):
        assert main(["run", str(toml), "--video", str(out), "--quiet", *bad]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and err[0].startswith("lsan: error: --")


@pytest.mark.parametrize("camera", render.CAMERAS)
def test_every_rig_camera_shows_the_reference_cell(scenario, camera):
    cfg = render.VideoConfig(width=160, height=120, camera=camera)
    scene = render.Scene(scenario, width=160, height=120)
    r = render.Renderer(scene, cfg)
    img = r.render(0.0)
    r.close()
    assert img.shape == (120, 160, 3)
    assert is_green(img).sum() > 20


def _cli(*args, env=None, **kw):
    return subprocess.Popen([sys.executable, "-m", "lsan_mj.cli", *args], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


def _wait_for_frames(p, frames: int = 5, quiet_s: float = 120.0) -> str:
    """Read the child's stderr until its progress bar shows ``frames`` frames written (the
    child's own signal that the run is under way); the text read back. ``quiet_s`` only
    bounds a wait for the next output (a hung child fails instead of hanging the suite)."""
    import re
    import select

    seen = ""
    fd = p.stderr.fileno()
    while not any(int(n) >= frames for n in re.findall(r"\| (\d+)/\d+ frames", seen)):
        ready, _, _ = select.select([fd], [], [], quiet_s)
        assert ready, f"the CLI wrote nothing for {quiet_s} s: {seen}"
        chunk = os.read(fd, 4096).decode(errors="replace")
        assert chunk, f"the CLI ended before a frame: {seen}"
        seen += chunk
    return seen


def _as_in_a_terminal():
    # A foreground command's signals: a background job of a non-interactive shell (a CI
    # step, `cmd &`) inherits SIGINT ignored, which the CLI keeps, as Python does.
    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.mark.parametrize("sig,code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)],
                         ids=["SIGINT", "SIGTERM"])
def test_a_signal_midway_leaves_a_playable_video(tmp_path, sig, code):
    toml = tmp_path / "s.toml"
    toml.write_text(SCENARIO.replace("duration = 2.0", "duration = 30.0"))
    out, result, traj = tmp_path / "cut.mp4", tmp_path / "r.json", tmp_path / "t.npz"
    # A new session: a signal to its process group is what a terminal's Ctrl-C (or a
    # supervisor's SIGTERM) sends, to the CLI and to its ffmpeg child alike.
    p = subprocess.Popen([sys.executable, "-m", "lsan_mj.cli", "run", str(toml), "--engine",
                          "mujoco", "--video", str(out), "--fps", "10", "--size", "160x120",
                          "--out", str(result), "--trajectory", str(traj)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         start_new_session=True, preexec_fn=_as_in_a_terminal)
    seen = _wait_for_frames(p)
    os.killpg(p.pid, sig)
    _, rest = p.communicate(timeout=60)
    err = seen + rest.decode(errors="replace")
    assert p.returncode == code, err
    assert "frames written" in err and "Traceback" not in err
    assert "kept what was computed in" in err
    frames, _ = read_video(out)
    assert 5 <= len(frames) < 300
    assert frames.shape[1:] == (120, 160, 3)
    # What was computed is kept, whole: the summary and the trajectory up to the stop.
    summary = json.loads(result.read_text())
    t = Trajectory.load(traj)
    assert summary["interrupted"].startswith("interrupted at t = ")
    assert summary["sim_time"] == pytest.approx(t.time[-1]) and 0 < t.time[-1] < 30
    assert len(frames) <= round(t.time[-1] * 10) + 1 + 10  # frames up to about that time
    assert sorted(f.name for f in tmp_path.iterdir()) == ["cut.mp4", "r.json", "s.toml",
                                                          "t.npz"]


def test_egl_failure_falls_back_to_osmesa(tmp_path):
    toml = tmp_path / "s.toml"
    toml.write_text(SCENARIO)
    env = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "PYOPENGL_PLATFORM")}
    env["__EGL_VENDOR_LIBRARY_FILENAMES"] = str(tmp_path / "no-such-vendor.json")
    p = _cli("run", str(toml), "--video", str(tmp_path / "v.mp4"), "--fps", "5", "--size",
             "160x120", "--quiet", env=env)
    _, err = p.communicate(timeout=120)
    assert "EGL could not start" in err and "OSMesa" in err
    # Which outcome is right depends on this machine, and is known before the run.
    if ctypes.util.find_library("OSMesa"):  # OSMesa installed: it renders
        assert p.returncode == 0, err
        assert "rendering with OSMESA" in err
    else:  # no libOSMesa (the CI machine): one line, exit 2
        assert p.returncode == 2, err
        assert err.strip().splitlines()[-1].startswith("lsan: error: cannot start off-screen")


@pytest.mark.parametrize("text", [SCENARIO, EXIT_SCENARIO], ids=["walls", "exit opening"])
def test_merged_walls_cover_what_the_wall_pieces_cover(text):
    """The visual copy draws each straight run of wall pieces as one box: the same
    volume (a point is in a merged box exactly when it is in a piece), fewer boxes, and
    the exit's opening still open."""
    from lsan_mj.twin import model as model_builder

    scenario = sc.parse(text, source="test_render walls")
    m = model_builder.build_spec(scenario, with_objects=True, seam="exact").compile()
    wall = m.material("wall").id

    def boxes(model):
        k = (model.geom_bodyid == 0) & (model.geom_matid == wall) & (model.geom_group == 2)
        return model.geom_pos[k], model.geom_size[k]

    pieces, merged = boxes(m), boxes(render.Scene(scenario, width=64, height=48).model)
    assert 0 < len(merged[0]) < len(pieces[0])
    # Points in and around every box of either set (each box grown by a fifth).
    rng = np.random.default_rng(0)
    pos, size = (np.concatenate(a) for a in zip(pieces, merged, strict=True))
    pts = (pos[:, None] + 1.2 * size[:, None] * rng.uniform(-1, 1, (len(pos), 400, 3)))
    pts = pts.reshape(-1, 3)

    def inside(p, pos, size):
        return (np.abs(p[:, None, :] - pos[None]) <= size[None] + 1e-9).all(-1).any(-1)

    np.testing.assert_array_equal(inside(pts, *merged), inside(pts, *pieces))
