"""The ``lsan`` command line: one function ``_cmd_<name>`` per subcommand.

User errors (a bad scenario, a bad value) end in one line ``lsan: error: ...`` on stderr
and exit status 2; nothing already written is lost (every result is written atomically).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import sys
from collections.abc import Callable, Iterator
from pathlib import Path

EXIT_USAGE = 2
EXIT_DIVERGED = 3

ENGINES = ("analytic", "mujoco")
CAMERAS = ("top", "three-quarter", "side")  # lsan_mj.render.CAMERAS (not imported: mujoco)
# Whether MUJOCO_GL was chosen by this CLI (then EGL may fall back to OSMesa).
_GL_DEFAULTED = False


def main(argv: list[str] | None = None) -> int:
    # Off-screen rendering default for everything this process renders; set before mujoco
    # is imported. The library itself never sets it.
    global _GL_DEFAULTED
    if "MUJOCO_GL" not in os.environ:
        os.environ["MUJOCO_GL"] = "egl"
        _GL_DEFAULTED = True
    parser = _build_parser()
    args = parser.parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)
    from lsan_mj.errors import TwinDivergence, UserError
    from lsan_mj.layout import LayoutError
    from lsan_mj.scenario import ScenarioError

    try:
        return args.func(args)
    except (UserError, ScenarioError, LayoutError) as e:
        print(f"lsan: error: {e}", file=sys.stderr)
        return EXIT_USAGE
    except TwinDivergence as e:
        # What was computed up to the divergence is kept (--out, --trajectory).
        saved = []
        traj_path, out_path = getattr(args, "trajectory", None), getattr(args, "out", None)
        if traj_path is not None and e.trajectory is not None:
            e.trajectory.save(traj_path)
            saved.append(str(traj_path))
        if out_path is not None and e.summary is not None:
            _write_json(out_path, e.summary)
            saved.append(str(out_path))
        where = f"; kept what was computed in {', '.join(saved)}" if saved else ""
        print(f"lsan: error: the simulation diverged: {e}{where}", file=sys.stderr)
        return EXIT_DIVERGED
    except KeyboardInterrupt:
        print("lsan: interrupted", file=sys.stderr)
        return 130


def _build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="lsan",
        description="Digital twin of a morphing conveyor surface (Large-Scale Actuator Network): "
        "the paper's point-mass model and a MuJoCo contact-physics twin, driven by the same "
        "control laws.",
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("demo", help="run the paper's S(5,6) study case on built-in defaults",
                       description="Run the paper's S(5,6) scenario (20 objects, reference "
                       "C[3,1], wave law) and print a summary table. Writes the result JSON and "
                       "the trajectory under --out-dir.")
    p.add_argument("--out-dir", type=Path, default=Path("lsan-demo"),
                   help="folder for the results (default: %(default)s)")
    p.add_argument("--duration", type=float, default=None,
                   help="simulated seconds (default: the scenario's, 600)")
    p.add_argument("--video-duration", type=float, default=60.0,
                   help="simulated seconds of the MuJoCo twin filmed into demo.mp4, with the "
                   "analytic model as ghost markers (default: %(default)s; 0: no video)")
    _video_args(p, video_flag=False, fps=30.0)
    p.set_defaults(func=_cmd_demo)

    p = sub.add_parser("run", help="run a scenario on an engine",
                       description="Run a scenario file (or a built-in scenario by name) "
                       "closed-loop and print a summary.")
    _scenario_arg(p)
    p.add_argument("--engine", choices=ENGINES, default="analytic",
                   help="analytic: the paper's point-mass model, exact; mujoco: the contact "
                   "physics twin (default: %(default)s)")
    p.add_argument("--controller", default=None,
                   help="override [controller] name: funnel, distributed, wave, single-cell")
    p.add_argument("--duration", type=float, default=None, help="override [run] duration, s")
    p.add_argument("--out", type=Path, default=None, help="write the result as JSON here")
    p.add_argument("--trajectory", type=Path, default=None,
                   help="write the time series here (.npz, format in lsan_mj/trajectory.py)")
    p.add_argument("--plot", type=Path, default=None,
                   help="write a PNG: object x and y against time, surface snapshots")
    p.add_argument("--json", action="store_true", help="print the result JSON, not a table")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    _video_args(p, video_flag=True, fps=30.0)
    p.set_defaults(func=_cmd_run)

    p = sub.add_parser("plot", help="plot a saved trajectory (.npz)",
                       description="Draw object x and y against time (reference cell shaded) "
                       "and snapshots of the surface from a trajectory written by "
                       "`lsan run --trajectory` (or a hardware log in the same format).")
    p.add_argument("trajectory", type=Path, help="trajectory .npz")
    p.add_argument("-o", "--out", type=Path, default=None,
                   help="PNG to write (default: the trajectory's name with .png)")
    p.set_defaults(func=_cmd_plot)

    p = sub.add_parser("analyze", help="kinematic facts of a surface: actuators, DOF, inputs",
                       description="Print the actuators, cells, degrees of freedom (rank of the "
                       "planarity constraints) and independent control inputs of a scenario's "
                       "surface.")
    _scenario_arg(p)
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=_cmd_analyze)

    p = sub.add_parser("model", help="write the MuJoCo model (MJCF) of a scenario",
                       description="Generate the twin's MJCF with mujoco.MjSpec and write it "
                       "(models/README.md: lsan model NAME -o models/NAME.xml).")
    _scenario_arg(p)
    p.add_argument("-o", "--out", type=Path, default=None,
                   help="write the XML here (default: print it)")
    p.set_defaults(func=_cmd_model)

    p = sub.add_parser("check-kinematics",
                       help="compare the twin's panels with eqs. kinematic_1/kinematic_2",
                       description="Drive random legal configurations (length update law), "
                       "let the twin settle, and print the largest pitch/roll differences "
                       "from the paper's kinematics and the constraint residuals.")
    _scenario_arg(p)
    p.add_argument("--configs", type=int, default=20, help="configurations (default: 20)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default: 0)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=_cmd_check_kinematics)
    return parser


def _video_args(p: argparse.ArgumentParser, *, video_flag: bool, fps: float) -> None:
    if video_flag:
        p.add_argument("--video", type=Path, default=None, metavar="OUT.mp4",
                       help="film the run (off-screen; the analytic model's prediction "
                       "drawn as ghost markers on a MuJoCo run)")
    p.add_argument("--camera", choices=CAMERAS, default="three-quarter",
                   help="video camera (default: %(default)s)")
    p.add_argument("--fps", type=float, default=fps, help="video frames per second "
                   "(default: %(default)s)")
    p.add_argument("--size", default="640x480", metavar="WxH",
                   help="video size in pixels (default: %(default)s)")
    p.add_argument("--speed", type=float, default=1.0,
                   help="simulated seconds per video second (default: %(default)s)")
    p.add_argument("--object-scale", type=float, default=None,
                   help="draw objects this many times their size (default: enlarged to "
                   "a radius of 1.2%% of the surface's extent where they are smaller)")


def _scenario_arg(p: argparse.ArgumentParser) -> None:
    from lsan_mj.scenario import builtin_names

    p.add_argument("scenario", help="scenario TOML file, or a built-in name: "
                   + ", ".join(builtin_names()))


# -- subcommands -------------------------------------------------------------------------


def _cmd_demo(args) -> int:
    from lsan_mj import scenario as sc
    from lsan_mj.errors import UserError

    scenario = sc.load("paper_s56")
    if args.duration is not None:
        scenario = scenario.replace(duration=_positive("--duration", args.duration))
    out = args.out_dir
    video_s = args.video_duration
    if video_s < 0:
        raise UserError(f"--video-duration {video_s:g}: must be >= 0 (0: no video)")
    config = _video_config(args, scenario) if video_s > 0 else None
    if config is not None:
        code = _start_gl(args)
        if code is not None:
            return code
        from lsan_mj.render import VideoConfig

        config = VideoConfig(**config)
    print(f"lsan demo: {_describe(scenario)}; results in {out}/")
    result = _run_engine(scenario, "analytic", progress=True)
    result.trajectory.save(out / "analytic.npz")
    _write_json(out / "analytic.json", result.summary)
    _plot(result.trajectory, scenario, out / "analytic.png")
    rows = [(result.summary, scenario)]
    if config is not None:
        # The twin needs physical actuators (paper_s56_twin: the same study with a 0.5 s
        # actuator lag); the ghosts are the analytic model of that same scenario.
        twin_sc = sc.load("paper_s56_twin")
        twin_sc = twin_sc.replace(duration=min(video_s, twin_sc.duration))
        print(f"lsan demo: filming {twin_sc.duration:g} s of the MuJoCo twin on "
              f"{twin_sc.name} at {config.width}x{config.height}, {config.fps:g} fps, the "
              f"analytic model of the same scenario as ghost markers -> {out / 'demo.mp4'}")
        twin_result = _film(twin_sc, "mujoco", out / "demo.mp4", config, progress=True)
        twin_result.trajectory.save(out / "twin.npz")
        _write_json(out / "twin.json", twin_result.summary)
        rows.append((twin_result.summary, twin_sc))
    print(_summary_table(rows))
    return 0


def _cmd_run(args) -> int:
    from lsan_mj import scenario as sc
    from lsan_mj.errors import UserError

    scenario = sc.load(args.scenario)
    if args.controller is not None:
        if args.controller not in sc.CONTROLLERS:
            raise UserError(f"--controller {args.controller!r}: must be one of "
                            + ", ".join(sc.CONTROLLERS))
        scenario = sc.parse(_override(scenario.text, "controller", "name", args.controller),
                            source=args.scenario, name=scenario.name)
    if args.duration is not None:
        scenario = scenario.replace(duration=_positive("--duration", args.duration))
    progress = not (args.quiet or args.json)
    if args.video is not None:
        config = _video_config(args, scenario)
        code = _start_gl(args)
        if code is not None:
            return code
        from lsan_mj.render import VideoConfig

        result = _film(scenario, args.engine, args.video, VideoConfig(**config),
                       progress=progress)
    else:
        result = _run_engine(scenario, args.engine, progress=progress)
    if args.trajectory is not None:
        result.trajectory.save(args.trajectory)
    if args.out is not None:
        _write_json(args.out, result.summary)
    if args.plot is not None:
        _plot(result.trajectory, scenario, args.plot)
    if args.json:
        print(json.dumps(result.summary, indent=2))
    else:
        print(_summary_table([(result.summary, scenario)]))
    return 0


def _cmd_analyze(args) -> int:
    from lsan_mj import scenario as sc

    scenario = sc.load(args.scenario)
    lay = scenario.layout
    info = lay.facts(reference=scenario.reference)
    if args.json:
        print(json.dumps(info, indent=2))
        return 0
    runs = len(lay.column_runs) + len(lay.row_runs)
    print(f"surface      {info['surface']}, cells {info['cells']}, actuators {info['actuators']}")
    print("\n".join("             " + line for line in lay.to_text().splitlines()))
    print(f"constraints  {len(lay.cells)} planarity equations (eq. 4-1), rank "
          f"{info['constraints_rank']}")
    print(f"DOF          {lay.dof} = actuators - rank ({lay.dof - 1} orientation + 1 height)")
    print(f"inputs       {len(lay.column_runs)} column runs (DZ1) + {len(lay.row_runs)} row "
          f"runs (DZ2) = {runs}" + ("" if runs == lay.dof - 1 else
                                    f"; holes couple them down to {lay.dof - 1}"))
    return 0


def _cmd_model(args) -> int:
    from lsan_mj import scenario as sc
    from lsan_mj.twin import model

    xml = model.to_xml(sc.load(args.scenario))
    if args.out is None:
        sys.stdout.write(xml)
        return 0
    tmp = args.out.with_name(args.out.name + ".tmp")
    tmp.write_text(xml)
    tmp.replace(args.out)
    print(f"wrote {args.out}")
    return 0


def _cmd_check_kinematics(args) -> int:
    from lsan_mj import scenario as sc
    from lsan_mj.errors import UserError
    from lsan_mj.twin import checks

    if args.configs < 1:
        raise UserError(f"--configs {args.configs}: must be at least 1")
    r = checks.check_kinematics(sc.load(args.scenario), configs=args.configs, seed=args.seed)
    if args.json:
        print(json.dumps(r, indent=2))
        return 0
    print(f"configurations   {r['configs']} (seed {r['seed']}, settle {r['settle_time']:.2f} s)")
    print(f"pitch error      max {r['max_pitch_error_deg']:.4f} deg (eq. kinematic_1)")
    print(f"roll error       max {r['max_roll_error_deg']:.4f} deg (eq. kinematic_2)")
    print(f"corner residual  rms {r['residual_rms_mm']:.3f} mm, max {r['residual_max_mm']:.3f} mm")
    print(f"height error     max {r['height_error_max_mm']:.3f} mm")
    print(f"MuJoCo warnings  {r['warnings']}")
    return 0


def _cmd_plot(args) -> int:
    from lsan_mj import scenario as sc
    from lsan_mj.errors import UserError
    from lsan_mj.trajectory import Trajectory

    try:
        traj = Trajectory.load(args.trajectory)
    except (OSError, ValueError) as e:
        raise UserError(f"{args.trajectory}: cannot read a trajectory ({e})") from None
    if "scenario" not in traj.meta:
        raise UserError(f"{args.trajectory}: its meta has no 'scenario' (the TOML text the "
                        "run came from), so the surface is unknown")
    scenario = sc.parse(traj.meta["scenario"], source=str(args.trajectory))
    out = args.out or args.trajectory.with_suffix(".png")
    _plot(traj, scenario, out)
    return 0


# -- helpers -----------------------------------------------------------------------------


def _plot(traj, scenario, path: Path) -> None:
    from lsan_mj import plots

    engine = traj.meta.get("engine", "?")
    fig = plots.run_figure(traj, scenario.layout, scenario.reference,
                           title=f"{_describe(scenario)} ({engine} engine)")
    plots.save(fig, path)
    print(f"wrote {path}")



def _video_config(args, scenario):
    """`lsan_mj.render.VideoConfig` keywords from --size, --fps, --camera, --speed and
    --object-scale, validated (one-line `UserError`s)."""
    import re

    from lsan_mj.errors import UserError

    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", args.size)
    if not m:
        raise UserError(f"--size {args.size!r}: must be WIDTHxHEIGHT in pixels, e.g. 640x480")
    width, height = int(m[1]), int(m[2])
    if not (16 <= width <= 8192 and 16 <= height <= 8192) or width % 2 or height % 2:
        raise UserError(f"--size {args.size}: width and height must be even and in "
                        "[16, 8192] pixels (H.264 needs even sizes)")
    if not 0 < args.fps <= 240:
        raise UserError(f"--fps {args.fps:g}: must be in (0, 240]")
    speed = _positive("--speed", args.speed)
    scale = args.object_scale
    if scale is None:
        # Legible objects: a radius of at least 1.2 % of the largest extent.
        scale = max(1.0, 0.012 * max(scenario.layout.extent) / scenario.objects.size)
    elif not scale >= 1:
        raise UserError(f"--object-scale {scale:g}: must be >= 1")
    # A VideoConfig, made once the GL backend is known to start (importing mujoco with a
    # backend that cannot load fails at import).
    return dict(width=width, height=height, fps=float(args.fps), camera=args.camera,
                speed=speed, object_scale=round(scale, 2))


def _start_gl(args) -> int | None:
    """Start an off-screen GL context and say which one it is.

    EGL that cannot start (and MUJOCO_GL not chosen by the user) falls back to OSMesa: the
    command re-runs in a child process with ``MUJOCO_GL=osmesa`` (the GL backend is fixed
    at import), and its exit status is returned. None: go on in this process.
    """
    import subprocess

    from lsan_mj.errors import UserError

    backend = os.environ.get("MUJOCO_GL", "")
    try:
        from lsan_mj import render

        info = render.gl_info()
    except Exception as e:  # noqa: BLE001 (any GL start-up failure)
        reason = (str(e).strip().splitlines() or [type(e).__name__])[0]
        if backend == "egl" and _GL_DEFAULTED and not os.environ.get("LSAN_GL_FALLBACK"):
            print(f"lsan: EGL could not start ({reason}); falling back to OSMesa "
                  "(MUJOCO_GL=osmesa, software rendering)", file=sys.stderr)
            env = dict(os.environ, MUJOCO_GL="osmesa", PYOPENGL_PLATFORM="osmesa",
                       LSAN_GL_FALLBACK="egl")
            return subprocess.run([sys.executable, "-m", "lsan_mj.cli", *args.argv],
                                  env=env, check=False).returncode
        raise UserError(f"cannot start off-screen OpenGL with MUJOCO_GL={backend or '(unset)'}"
                        f": {reason}") from None
    print(f"lsan: rendering with {info.describe()}", file=sys.stderr)
    if info.software:
        print("lsan: software rendering: shadows and anti-aliasing off for speed",
              file=sys.stderr)
    return None


def _film(scenario, engine: str, path: Path, config, *, progress: bool,
          analytic_traj=None):
    """Run ``engine`` on ``scenario`` and film it to ``path`` (RunResult back).

    mujoco: the twin's state filmed as it runs, the analytic model's prediction (run
    first, or ``analytic_traj``) as ghost markers. analytic: the run, then its trajectory
    filmed through the visual-only scene (panels posed from the paper's kinematics).
    Ctrl-C or an error midway leaves a playable video of the frames written.
    """
    from lsan_mj import analytic, render

    frames = len(render.frame_times(scenario.duration, config))
    lay = scenario.layout
    where = (f"S({lay.n},{lay.m})" if lay.is_full else f"{len(lay.cells)} cells") + \
        f", {scenario.controller.name} law"
    done = [0]
    with _progress_frames(frames, "   video", enabled=progress) as bar:
        def on_frame(k: int, n: int, t: float) -> None:
            done[0] = k
            if bar is not None:
                bar(k, n, t)

        try:
            if engine == "mujoco":
                from lsan_mj import twin

                if analytic_traj is None:
                    analytic_traj = analytic.run(scenario).trajectory
                video = render.TwinVideo(scenario, path, config=config,
                                         ghosts=analytic_traj, on_frame=on_frame,
                                         label=f"MuJoCo twin (contact physics) | {where}")
                with video:
                    result = twin.run(scenario, observer=video.observe)
                info = video.summary()
            else:
                result = analytic.run(scenario)
                info = render.render_trajectory(
                    scenario, result.trajectory, path, config=config, on_frame=on_frame,
                    label=f"analytic model (paper's kinematics) | {where}")
        except BaseException:
            if path.exists():
                print(f"\nlsan: stopped; {path} holds the {done[0]} frames written "
                      f"({done[0] / config.fps:.1f} s of video)", file=sys.stderr)
            raise
    print(f"wrote {path}: {info['frames']} frames, {info['duration']:.1f} s at "
          f"{config.fps:g} fps, {config.width}x{config.height}, {config.camera} camera "
          f"({engine} engine)", file=sys.stderr)
    return result


@contextlib.contextmanager
def _progress_frames(total: int, label: str, *, enabled: bool) -> Iterator[Callable | None]:
    if not enabled:
        yield None
        return
    from tqdm import tqdm

    with tqdm(total=total, desc=label, unit="frame", file=sys.stderr, leave=False,
              bar_format="{desc}: {percentage:3.0f}%|{bar}| {n}/{total} frames, "
              "sim {postfix} [{elapsed}<{remaining}, {rate_fmt}]") as bar:
        def update(done: int, _total: int, t: float) -> None:
            bar.set_postfix_str(f"{t:.1f} s", refresh=False)
            bar.update(done - bar.n)

        yield update


def _run_engine(scenario, engine: str, *, progress: bool):
    if engine == "analytic":
        from lsan_mj.analytic import run
    else:
        from lsan_mj.twin import run
    with _progress_bar(scenario.duration, f"{engine:>8}", enabled=progress) as update:
        return run(scenario, progress=update)


@contextlib.contextmanager
def _progress_bar(total: float, label: str, *, enabled: bool) -> Iterator[Callable | None]:
    if not enabled:
        yield None
        return
    from tqdm import tqdm

    with tqdm(total=round(total, 3), desc=label, unit="sim s", file=sys.stderr,
              bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.0f}/{total:.0f} sim s "
              "[{elapsed}<{remaining}]", leave=False) as bar:
        def update(t: float) -> None:
            bar.update(min(t, total) - bar.n)

        yield update


def _describe(scenario) -> str:
    lay = scenario.layout
    surface = f"S({lay.n},{lay.m})" if lay.is_full else f"mask of {len(lay.cells)} cells"
    i, j = scenario.reference
    return (f"{scenario.name}: {surface}, {scenario.n_objects} objects, reference C[{i + 1},"
            f"{j + 1}], {scenario.controller.name} law")


def _summary_table(rows: list[tuple[dict, object]]) -> str:
    """One line per (result summary, scenario) pair, then the twin's own figures."""

    def fmt(v):
        return "never" if v is None else f"{v:8.2f} s"

    lines = [f"{'engine':<10}{'scenario':<19}{'law':<13}{'converged_at':>13}"
             f"{'first_all_in':>14}{'median_arr':>12}{'inside':>8}{'sim_time':>10}{'wall':>9}"]
    for s, scenario in rows:
        arr = sorted(a for a in s["arrival_times"] if a is not None)
        med = f"{arr[len(arr) // 2]:8.2f} s" if arr else "never"
        inside = f"{len(arr)}/{len(s['arrival_times'])}"
        lines.append(f"{s['engine']:<10}{scenario.name:<19}{s['controller']:<13}"
                     f"{fmt(s['converged_at']):>13}{fmt(s['first_all_inside']):>14}{med:>12}"
                     f"{inside:>8}{s['sim_time']:>8.1f} s{s['wall_time']:>7.1f} s")
    for s, _ in rows:
        if s["engine"] == "mujoco":
            warnings = ", ".join(f"{k} {v}" for k, v in s["warnings"].items()) or "none"
            lines.append(f"twin: peak actuator force {s['peak_actuator_force']:.0f} N, largest "
                         f"constraint residual {1e3 * s['max_constraint_residual']:.2f} mm, "
                         f"objects lost {s['objects_lost']}, MuJoCo warnings {warnings}")
            if s["objects_lost"] == len(s["arrival_times"]):
                lines.append(f"twin: every object was lost by t = {s['sim_time']:.2f} s; the "
                             "run stopped there")
    lines.append("inside: objects inside the reference cell at the end")
    return "\n".join(lines)


def _write_json(path: Path, obj) -> None:
    from lsan_mj.io import write_json

    write_json(path, obj)


def _positive(flag: str, value: float) -> float:
    from lsan_mj.errors import UserError

    if not value > 0:
        raise UserError(f"{flag} {value:g}: must be > 0")
    return value


def _override(text: str, section: str, key: str, value) -> str:
    """The TOML text with ``[section] key`` set to ``value`` (re-validated by the caller)."""
    import tomllib

    raw = tomllib.loads(text)
    raw.setdefault(section, {})[key] = value
    return _dump_toml(raw)


def _dump_toml(raw: dict) -> str:
    out = []
    for section, table in raw.items():
        out.append(f"[{section}]")
        for k, v in table.items():
            out.append(f"{k} = {json.dumps(v)}")
        out.append("")
    return "\n".join(out)


if __name__ == "__main__":
    sys.exit(main())
