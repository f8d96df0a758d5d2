"""Benchmark of off-screen rendering (issue 4, item 6). Not a test: it prints figures.

All figures come from one run, on one machine, so compare the ratios, not the absolute
times across machines. Sections:

1. ``backend``: the GL backend and renderer string (software = Mesa llvmpipe on the CPU).
2. ``render``: frames per second of `lsan_mj.render.Renderer` alone (scene update,
   overlays, readback, text) at ``--size``, the paper's S(5,6) mid-run, with the
   quality the renderer picks (``auto``) and with ``high`` (shadows + 4x MSAA).
3. ``encode``: frames per second of the H.264 encoder (imageio-ffmpeg's ffmpeg through
   mediapy) on the rendered frames.
4. ``pipeline``: wall seconds per video second of simulate + render + encode, end to
   end, for the MuJoCo twin (`TwinVideo`, analytic ghosts included) and the analytic
   engine (`render_trajectory`), at ``--fps``; and the share of each part. Goal
   (issue 4): at most 1 s of wall time per video second at 640x480, 30 fps, on the CPU.

Usage: ``python scripts/bench_render.py [--size 640x480] [--fps 30] [--seconds 10]``.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time

os.environ.setdefault("MUJOCO_GL", "egl")  # scripts may set it; the library never does

from lsan_mj import analytic, render, twin  # noqa: E402
from lsan_mj import scenario as scenario_mod  # noqa: E402


def _timed(fn, n: int) -> float:
    t = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t) / n


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", default="640x480")
    ap.add_argument("--fps", type=float, default=30.0)
    ap.add_argument("--seconds", type=float, default=10.0, help="simulated (= video) s")
    ap.add_argument("--frames", type=int, default=60, help="frames for the render timing")
    args = ap.parse_args()
    width, height = (int(v) for v in args.size.lower().split("x"))
    base = scenario_mod.load("paper_s56")
    sc = base.replace(duration=args.seconds)
    cfg = render.VideoConfig(width=width, height=height, fps=args.fps, object_scale=1.44)

    info = render.gl_info()
    print(f"backend   {info.describe()}")
    print(f"cpu       {os.cpu_count()} cores; LP_NUM_THREADS="
          f"{os.environ.get('LP_NUM_THREADS', '(default)')}")

    # -- render alone -------------------------------------------------------------------
    traj = analytic.run(base.replace(duration=40.0)).trajectory
    h, p = render.interpolate_heights(traj, 20.0), render.interpolate_positions(traj, 20.0)
    ghosts = render.interpolate_positions(traj, 19.0)
    per_frame = {}
    frame = None
    for quality in ("auto", "high"):
        c = render.VideoConfig(width=width, height=height, fps=args.fps, quality=quality,
                               object_scale=1.44)
        scene = render.Scene(sc, width=width, height=height, object_scale=1.44)
        r = render.Renderer(scene, c, label="bench")
        scene.set_state(h, p)
        for k in range(10):  # warm up; fill the trails along the run
            tk = 2.0 * k
            scene.set_state(render.interpolate_heights(traj, tk),
                            render.interpolate_positions(traj, tk))
            r.render(tk, ghosts=ghosts)
        scene.set_state(h, p)
        per_frame[quality] = _timed(lambda r=r: r.render(20.0, ghosts=ghosts), args.frames)
        if quality == "auto":
            frame = r.render(20.0, ghosts=ghosts)
            setstate = _timed(lambda scene=scene: scene.set_state(h, p), 200)
            ngeom = r.mjv_scene.ngeom
        r.close()
    print(f"render    {1 / per_frame['auto']:7.1f} frames/s ({per_frame['auto'] * 1e3:.1f} ms) "
          f"at {width}x{height}, quality auto, {ngeom} geoms in the scene; "
          f"high (shadows, 4x MSAA): {1 / per_frame['high']:.1f} frames/s "
          f"({per_frame['high'] / per_frame['auto']:.2f}x the time)")
    print(f"pose      set_state (kinematics -> qpos -> mj_kinematics) {setstate * 1e3:.2f} ms")

    # -- encode alone ---------------------------------------------------------------------
    with tempfile.TemporaryDirectory(prefix="render_bench_") as tmp:
        n = max(args.frames, 90)
        t0 = time.perf_counter()
        with render.VideoSink(os.path.join(tmp, "enc.mp4"), width=width, height=height,
                              fps=args.fps) as sink:
            for _ in range(n):
                sink.add(frame)
        enc = (time.perf_counter() - t0) / n
        print(f"encode    {1 / enc:7.1f} frames/s ({enc * 1e3:.1f} ms a frame, H.264, "
              f"crf {cfg.crf:g}; a separate process)")

        # -- pipeline -----------------------------------------------------------------------
        video_s = args.seconds / cfg.speed
        t0 = time.perf_counter()
        twin.run(sc)
        sim = time.perf_counter() - t0
        t0 = time.perf_counter()
        ref = analytic.run(sc).trajectory
        ana = time.perf_counter() - t0
        t0 = time.perf_counter()
        with render.TwinVideo(sc, os.path.join(tmp, "twin.mp4"), config=cfg,
                              ghosts=ref) as video:
            twin.run(sc, observer=video.observe)
        total = time.perf_counter() - t0 + ana
        frames = video.frames
        print(f"pipeline  mujoco twin + ghosts: {total / video_s:.3f} s wall per video "
              f"second ({frames} frames, {args.seconds:g} sim s, {args.fps:g} fps); "
              f"of which simulate {sim / video_s:.3f}, analytic ghosts {ana / video_s:.3f}, "
              f"render + encode + overhead {(total - sim - ana) / video_s:.3f}")
        t0 = time.perf_counter()
        res = analytic.run(sc)
        render.render_trajectory(sc, res.trajectory, os.path.join(tmp, "ana.mp4"), config=cfg)
        total_a = time.perf_counter() - t0
        print(f"pipeline  analytic engine:      {total_a / video_s:.3f} s wall per video "
              f"second (simulate {ana / video_s:.3f})")
        goal = "met" if total / video_s <= 1.0 else "NOT met"
        print(f"goal      <= 1 s wall per video second at 640x480, 30 fps: {goal} for the "
              f"twin ({total / video_s:.2f}), "
              f"{'met' if total_a / video_s <= 1.0 else 'NOT met'} for the analytic engine "
              f"({total_a / video_s:.2f})")
        print(f"ratios    render/encode per frame {per_frame['auto'] / enc:.2f}; "
              f"render share of the twin pipeline "
              f"{frames * per_frame['auto'] / total:.2f}")


if __name__ == "__main__":
    main()
