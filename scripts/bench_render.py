"""Benchmark of off-screen rendering and filming (issue 15, item 4). Not a test: it prints
figures.

All figures come from one run, on one machine: each is the best of ``--repeats``
interleaved repeats (the machine is shared), and the ratios are taken within the run.
Sections:

1. ``backend``: the GL backend and renderer string (software = Mesa llvmpipe on the CPU).
2. ``render``: frames per second of `lsan_mj.render.Renderer.render` alone (scene update,
   overlays, GL draw and readback, text) at ``--size``, the paper's S(5,6) mid-run, with
   the quality the renderer picks (``auto``: on llvmpipe the fast one, its flat sky) and
   with ``high`` (shadows, 4x MSAA, the skybox); where a frame's time goes; what the scene
   holds, by geom group; the GL time with the skybox instead of the flat sky.
3. ``encode``: frames per second of the H.264 encoder (imageio-ffmpeg's ffmpeg through
   mediapy) on the rendered frames.
4. ``pipeline``: wall seconds per video second of filming ``--seconds`` of paper_s56 at
   ``--fps``, end to end, for the MuJoCo twin (`TwinVideo`: analytic ghosts, simulation,
   rendering, encoding) and the analytic engine (the run, then `render_trajectory`), with
   the stages on their threads (`lsan_mj.render.pipeline`) and, once, on one thread; and
   the same frames rendered alone (``render-only``: poses computed in advance, no
   simulation, no encoding), the baseline of the ratios. Goals (issue 15): render >= 60
   frames/s at 640x480, pipeline <= 1.1 x render-only, <= 0.5 s per video second.

Usage: ``python scripts/bench_render.py [--size 640x480] [--fps 30] [--seconds 3]
[--repeats 5]``. `figures` gives the goals' figures to ``scripts/bench.py``.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time

os.environ.setdefault("MUJOCO_GL", "egl")  # scripts may set it; the library never does

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from lsan_mj import analytic, render, twin  # noqa: E402
from lsan_mj import scenario as scenario_mod  # noqa: E402

try:  # as a script (scripts/ on sys.path) or imported by scripts/bench.py
    from benchlib import Figure, load, table
except ImportError:  # pragma: no cover
    from scripts.benchlib import Figure, load, table

OBJECT_SCALE = 1.44  # the demo's drawn size on S(5,6) (lsan demo)


def _timed(fn, n: int) -> float:
    t = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t) / n


def _frame_costs(sc, traj, cfg: render.VideoConfig, frames: int) -> dict:
    """Seconds per frame of `Renderer.render` and of its parts, mid-run, each the best
    of batches of 10 over about ``frames`` frames; the scene's geoms by group."""
    h, p = render.interpolate_heights(traj, 20.0), render.interpolate_positions(traj, 20.0)
    ghosts = render.interpolate_positions(traj, 19.0)
    out: dict = {}
    for quality in ("auto", "high"):
        c = render.VideoConfig(width=cfg.width, height=cfg.height, fps=cfg.fps,
                               quality=quality, object_scale=OBJECT_SCALE)
        scene = render.Scene(sc, width=c.width, height=c.height, object_scale=OBJECT_SCALE)
        r = render.Renderer(scene, c, label="bench")
        # Warm up, the trails filled as a film fills them: every frame of the trails' last
        # seconds before t = 20 s (10 frames 2 s apart, as before, left 73 segments where
        # a film has 551: a frame far cheaper than a film's).
        for tk in np.arange(20.0 - c.trail, 20.0, 1.0 / c.fps):
            scene.set_state(render.interpolate_heights(traj, tk),
                            render.interpolate_positions(traj, tk))
            r.draw(float(tk), ghosts=ghosts)
        scene.set_state(h, p)
        # Short batches, best of many: on a shared machine the best batch is the one the
        # other jobs left alone.
        n, batches = (10, 2 * frames // 10) if quality == "auto" else (3, frames // 10)
        def best(k: int, r=r, n=n) -> float:
            return min(_timed(lambda: r.render(20.0, ghosts=ghosts), n) for _ in range(k))

        out[quality] = best(batches)
        if quality == "auto":
            out.update(_breakdown(r, h, p, ghosts, n, batches))
            # As many batches again after the breakdown: the best of them all, spread
            # over a minute, is less at the mercy of another job's burst.
            out[quality] = min(out[quality], best(batches))
        r.close()
    return out


def _breakdown(r: render.Renderer, h, p, ghosts, n: int, batches: int) -> dict:
    """Where a frame of ``r`` goes (seconds, the best batch of ``n``), the scene's geoms
    by group and the GL time without each lever's draws."""
    scene = r.scene
    out: dict = {}
    frame = r.draw(20.0, ghosts=ghosts)
    out["frame"] = r.caption(frame, 20.0, ghosts_shown=True)
    rr = r._r  # noqa: SLF001 (the mujoco.Renderer inside: its GL calls timed alone)
    buf = np.empty((r.config.height, r.config.width, 3), np.uint8)

    def gl():
        mujoco.mjr_render(rr._rect, rr._scene, rr._mjr_context)  # noqa: SLF001
        mujoco.mjr_readPixels(buf, None, rr._rect, rr._mjr_context)  # noqa: SLF001

    def best(f, k=n):
        return min(_timed(f, k) for _ in range(batches))

    out["gl draw"] = best(gl)
    out["scene geoms"] = rr.scene.ngeom
    out["draw"] = best(lambda: r.draw(20.0, ghosts=ghosts))
    out["caption"] = best(lambda: r.caption(frame, 20.0, ghosts_shown=True))
    out["pose"] = best(lambda: scene.pose_from_state(h, p), 200)
    m = scene.model
    shown = np.asarray(r._option.geomgroup, bool)  # noqa: SLF001
    out["groups"] = {int(g): (int(k), bool(shown[g]))
                     for g, k in zip(*np.unique(m.geom_group, return_counts=True),
                                     strict=True)}
    # Levers measured on this frame: the GL time of the old sky (the skybox, as quality
    # high draws it, instead of the flat backdrop), then without each kind of draw.
    sky = mujoco.mjtRndFlag.mjRND_SKYBOX
    r._flat_sky, rr.scene.flags[sky] = False, 1  # noqa: SLF001 (the lever, by hand)
    r.draw(20.0, ghosts=ghosts)
    out["gl skybox"] = best(gl)
    r._flat_sky, rr.scene.flags[sky] = True, 0  # noqa: SLF001
    r.draw(20.0, ghosts=ghosts)
    out["gl flat sky"] = best(gl)
    lines = [k for k in range(rr.scene.ngeom)
             if rr.scene.geoms[k].type == mujoco.mjtGeom.mjGEOM_LINE]
    alpha = [rr.scene.geoms[k].rgba[3] for k in lines]
    for k in lines:
        rr.scene.geoms[k].rgba[3] = 1.0
    out["gl opaque trails"] = best(gl)
    for k, a in zip(lines, alpha, strict=True):
        rr.scene.geoms[k].rgba[3] = a
    out["trail segments"] = len(lines)
    return out


def _encode(frame: np.ndarray, cfg: render.VideoConfig, n: int, tmp: str) -> float:
    t0 = time.perf_counter()
    with render.VideoSink(os.path.join(tmp, "enc.mp4"), width=cfg.width, height=cfg.height,
                          fps=cfg.fps) as sink:
        for _ in range(n):
            sink.add(frame)
    return (time.perf_counter() - t0) / n


def _render_only(sc, traj, cfg: render.VideoConfig) -> float:
    """Seconds to render the frames of the analytic film with nothing else: the poses
    computed first, then posed and rendered one after another (no encoding)."""
    times = render.frame_times(sc.duration, cfg)
    scene = render.Scene(sc, width=cfg.width, height=cfg.height, object_scale=OBJECT_SCALE)
    poses = [scene.pose_from_state(render.interpolate_heights(traj, t),
                                   render.interpolate_positions(traj, t)) for t in times]
    ghosts = [render.interpolate_positions(traj, t) for t in times]
    r = render.Renderer(scene, cfg, label="bench")
    t0 = time.perf_counter()
    for t, pose, g in zip(times, poses, ghosts, strict=True):
        scene.show(pose)
        r.render(float(t), ghosts=g)
    wall = time.perf_counter() - t0
    r.close()
    return wall


def _start_up(sc, cfg: render.VideoConfig) -> float:
    """Seconds a film spends before its frames: the visual scene built, the renderer
    (its GL context) and its first frame (llvmpipe compiles its shaders there)."""
    t0 = time.perf_counter()
    scene = render.Scene(sc, width=cfg.width, height=cfg.height, object_scale=OBJECT_SCALE)
    r = render.Renderer(scene, cfg, label="bench")
    r.render(0.0)
    wall = time.perf_counter() - t0
    r.close()
    return wall


def _twin_film(sc, cfg, path: str, *, threads: bool, stages: list | None = None) -> float:
    """Wall seconds of a twin film; ``stages``: (wall, `StageTimes`, the caller's CPU in
    the run) appended."""
    t0 = time.perf_counter()
    ghosts = analytic.run(sc).trajectory
    with render.TwinVideo(sc, path, config=cfg, ghosts=ghosts, threads=threads) as video:
        t1, c1 = time.perf_counter(), time.thread_time()
        twin.run(sc, observer=video.observe)
        caller = time.thread_time() - c1
    if stages is not None:
        stages.append((time.perf_counter() - t1, video.stage_times, caller))
    return time.perf_counter() - t0


def _analytic_film(sc, cfg, path: str, *, threads: bool, stages: list | None = None
                   ) -> float:
    t0 = time.perf_counter()
    res = analytic.run(sc)
    t1, c1 = time.perf_counter(), time.thread_time()
    out = render.render_trajectory(sc, res.trajectory, path, config=cfg, threads=threads)
    if stages is not None:
        stages.append((time.perf_counter() - t1, out["stages"], time.thread_time() - c1))
    return time.perf_counter() - t0


def measure(*, width: int = 640, height: int = 480, fps: float = 30.0, seconds: float = 3.0,
            frames: int = 60, repeats: int = 5) -> dict:
    """Every figure of the benchmark (seconds; module docstring), from one run."""
    base = scenario_mod.load("paper_s56")
    sc = base.replace(duration=seconds)
    cfg = render.VideoConfig(width=width, height=height, fps=fps, object_scale=OBJECT_SCALE)
    out: dict = {"gl": render.gl_info().describe(), "seconds": seconds, "fps": fps,
                 "size": f"{width}x{height}", "repeats": repeats}
    traj40 = analytic.run(base.replace(duration=40.0)).trajectory
    out.update(_frame_costs(sc, traj40, cfg, frames))
    traj = analytic.run(sc).trajectory
    runs: dict[str, list[float]] = {k: [] for k in ("render-only", "twin", "analytic",
                                                    "twin simulation", "start-up")}
    stages: dict[str, list] = {"twin": [], "analytic": []}
    with tempfile.TemporaryDirectory(prefix="render_bench_") as tmp:
        out["encode"] = _encode(out["frame"], cfg, max(frames, 90), tmp)
        mp4 = os.path.join(tmp, "v.mp4")
        for rep in range(repeats):  # interleaved: each repeat measures every figure
            runs["render-only"].append(_render_only(sc, traj, cfg))
            runs["start-up"].append(_start_up(sc, cfg))
            runs["twin"].append(_twin_film(sc, cfg, mp4, threads=True, stages=stages["twin"]))
            runs["analytic"].append(_analytic_film(sc, cfg, mp4, threads=True,
                                                   stages=stages["analytic"]))
            t0 = time.perf_counter()
            twin.run(sc)
            runs["twin simulation"].append(time.perf_counter() - t0)
            if rep == 0:  # the stages one after another, once (the old pipeline)
                out["twin one thread"] = _twin_film(sc, cfg, mp4, threads=False)
                out["analytic one thread"] = _analytic_film(sc, cfg, mp4, threads=False)
        out["frames"] = len(render.frame_times(seconds, cfg))
    out.update({k: min(v) for k, v in runs.items()})
    # The stage times of each kind's fastest film (`pipeline.StageTimes`).
    out["stages"] = {k: min(v, key=lambda s: s[0]) for k, v in stages.items()}
    out["load"] = load()
    return out


def figures(quick: bool = False) -> list[Figure]:
    """The goals of issue 15, item 4, as figures (``quick``: a 2 s film, one repeat)."""
    return figures_from(measure(seconds=2.0, frames=20, repeats=1) if quick else measure())


def figures_from(m: dict) -> list[Figure]:
    """The figures of a measurement (`measure`)."""
    video_s = m["seconds"]
    how = f"paper_s56, {m['size']}, {m['fps']:g} fps, {video_s:g} s, best of {m['repeats']}"
    # All the twin film's CPU work (render, simulation, encoder) spread over two cores:
    # the least its ratio can be on this 2-core machine, however the stages overlap.
    bound = (m["render-only"] + m["twin simulation"] + m["frames"] * m["encode"]) / (
        2 * m["render-only"])
    return [
        Figure(f"render at {m['size']} (Renderer.render, llvmpipe)", 1 / m["auto"],
               "frames/s", 60.0, True,
               f"{m['auto'] * 1e3:.1f} ms a frame; GL {m['gl flat sky'] * 1e3:.1f} ms with "
               f"the flat sky, {m['gl skybox'] * 1e3:.1f} with the skybox"),
        Figure("twin film / render-only", m["twin"] / m["render-only"], "x", 1.1, False,
               f"{how}; 2-core bound {bound:.2f}"),
        Figure("analytic film / render-only", m["analytic"] / m["render-only"], "x", 1.1,
               False, f"{how}; of it the start-up (scene, renderer, first frame) "
               f"{m['start-up'] / m['render-only']:.2f}"),
        Figure("twin film", m["twin"] / video_s, "s per video s", 0.5, False,
               f"twin simulation alone {m['twin simulation'] / video_s:.2f}"),
        Figure("analytic film", m["analytic"] / video_s, "s per video s", 0.5, False,
               f"one thread {m['analytic one thread'] / video_s:.2f}"),
    ]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", default="640x480")
    ap.add_argument("--fps", type=float, default=30.0)
    ap.add_argument("--seconds", type=float, default=3.0, help="simulated (= video) s")
    ap.add_argument("--frames", type=int, default=60,
                    help="frames for the render timing (best of batches of 10)")
    ap.add_argument("--repeats", type=int, default=5, help="films: best of this many, "
                    "interleaved")
    args = ap.parse_args()
    width, height = (int(v) for v in args.size.lower().split("x"))
    print(f"cpu       {os.cpu_count()} cores; LP_NUM_THREADS="
          f"{os.environ.get('LP_NUM_THREADS', '(default)')}; {load()} at the start")
    m = measure(width=width, height=height, fps=args.fps, seconds=args.seconds,
                frames=args.frames, repeats=args.repeats)
    ms = {k: v * 1e3 for k, v in m.items() if isinstance(v, float)}
    print(f"backend   {m['gl']}")
    print(f"render    {1 / m['auto']:7.1f} frames/s ({ms['auto']:.1f} ms) at {m['size']}, "
          f"quality auto, {m['scene geoms']} geoms in the scene; high (shadows, 4x MSAA): "
          f"{1 / m['high']:.1f} frames/s ({m['high'] / m['auto']:.2f}x the time)")
    print(f"frame     draw {ms['draw']:.1f} ms (of which GL draw + readback {ms['gl draw']:.1f}, "
          f"scene update + overlays {ms['draw'] - ms['gl draw']:.1f}), text {ms['caption']:.1f} ms "
          f"(on the encoder thread when filming), pose {ms['pose']:.2f} ms (on the "
          f"simulation's thread)")
    groups = ", ".join(f"group {g}: {n} ({'shown' if on else 'hidden'})"
                       for g, (n, on) in m["groups"].items())
    print(f"geoms     model {groups}")
    print(f"levers    GL time with the skybox {ms['gl skybox']:.1f} ms, with the flat sky "
          f"{ms['gl flat sky']:.1f} ms; with the {m['trail segments']} trail segments opaque "
          f"{ms['gl opaque trails']:.1f} ms (as drawn: {ms['gl draw']:.1f})")
    print(f"encode    {1 / m['encode']:7.1f} frames/s ({ms['encode']:.1f} ms a frame, H.264, "
          "a separate process)")
    v = m["seconds"]
    print(f"pipeline  {m['frames']} frames ({v:g} s at {m['fps']:g} fps), s per video s, best "
          f"of {m['repeats']}: render-only {m['render-only'] / v:.3f}; twin film "
          f"{m['twin'] / v:.3f} (one thread {m['twin one thread'] / v:.3f}; the twin's "
          f"simulation alone {m['twin simulation'] / v:.3f}); analytic film "
          f"{m['analytic'] / v:.3f} (one thread {m['analytic one thread'] / v:.3f})")
    for kind, (wall, st, caller) in m["stages"].items():
        print(f"stages    {kind} film (its fastest, {wall:.2f} s from the first pose): CPU "
              f"caller {caller:.2f} s ({'simulation and ' if kind == 'twin' else ''}poses), "
              + ", ".join(f"{k} {v:.2f}" for k, v in st.cpu.items())
              + " (Mesa's rasterizer threads and ffmpeg not in them); waiting "
              + ", ".join(f"{k} {v:.2f}" for k, v in st.waiting.items()))
    print(f"start-up  {m['start-up']:.2f} s a film before its first frame (scene, renderer, "
          "first frame), not in render-only")
    print(f"ratios    film / render-only: twin {m['twin'] / m['render-only']:.2f}, analytic "
          f"{m['analytic'] / m['render-only']:.2f} (goal <= 1.1); threads against one "
          f"thread: twin {m['twin one thread'] / m['twin']:.2f}x, analytic "
          f"{m['analytic one thread'] / m['analytic']:.2f}x")
    print(f"load      {m['load']} at the end")
    print(table(figures_from(m)))


if __name__ == "__main__":
    main()
