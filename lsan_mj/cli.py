"""The ``lsan`` command line: one function ``_cmd_<name>`` per subcommand.

User errors (a bad scenario, a bad value) end in one line ``lsan: error: ...`` on stderr
and exit status 2; nothing already written is lost (every result is written atomically).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import signal
import sys
from collections.abc import Iterator
from pathlib import Path

EXIT_USAGE = 2
EXIT_DIVERGED = 3
EXIT_DIFFERS = 1  # lsan rerun: the new run's summary differs from the saved one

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
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:  # --help (0) or a bad argument (2, one line printed)
        return e.code if isinstance(e.code, int) else 0
    args.argv = list(sys.argv[1:] if argv is None else argv)
    from lsan_mj.errors import Interrupted, TwinDivergence, UserError
    from lsan_mj.layout import LayoutError
    from lsan_mj.scenario import ScenarioError

    with _sigterm_as_interrupt() as got:
        try:
            return args.func(args)
        except (UserError, ScenarioError, LayoutError) as e:
            print("lsan: error: " + " ".join(str(e).splitlines()), file=sys.stderr)
            return EXIT_USAGE
        except TwinDivergence as e:
            # What was computed up to the divergence is kept (--out, --trajectory).
            where = _keep_partial(args, e)
            print(f"lsan: error: the simulation diverged: {e}{where}", file=sys.stderr)
            return EXIT_DIVERGED
        except KeyboardInterrupt as e:
            where = _keep_partial(args, e) if isinstance(e, Interrupted) else ""
            name = "terminated (SIGTERM)" if got else "interrupted"
            at = f" at t = {e.time:.2f} s" if isinstance(e, Interrupted) else ""
            print(f"lsan: {name}{at}{where}", file=sys.stderr)
            return 128 + (signal.SIGTERM if got else signal.SIGINT)


def _keep_partial(args, e) -> str:
    """Write what a stopped run computed to --trajectory and --out; say where."""
    saved = []
    traj_path, out_path = getattr(args, "trajectory", None), getattr(args, "out", None)
    if traj_path is not None and e.trajectory is not None:
        e.trajectory.save(traj_path)
        saved.append(str(traj_path))
    if out_path is not None and e.summary is not None:
        _write_json(out_path, e.summary)
        saved.append(str(out_path))
    return f"; kept what was computed in {', '.join(saved)}" if saved else ""


@contextlib.contextmanager
def _sigterm_as_interrupt() -> Iterator[list]:
    """SIGTERM handled as Ctrl-C (KeyboardInterrupt: videos closed playable, temporary
    files removed, nothing half-written); yields a list that is non-empty once it came."""
    got: list = []

    def handler(signum, frame):
        got.append(signum)
        raise KeyboardInterrupt

    try:
        old = signal.signal(signal.SIGTERM, handler)
    except ValueError:  # not the main thread: leave signals alone
        yield got
        return
    try:
        yield got
    finally:
        signal.signal(signal.SIGTERM, old)


class _Parser(argparse.ArgumentParser):
    """argparse with bad arguments reported like every other bad input: one line."""

    def error(self, message: str):
        message = message.removeprefix("argument ")  # "--size: '640by480': must be ..."
        print(f"lsan: error: {message} (see {self.prog} --help)", file=sys.stderr)
        raise SystemExit(EXIT_USAGE)


def _number(lo: float, hi: float, *, lo_open: bool = False, integer: bool = False,
            unit: str = "", why: str = ""):
    """An argparse ``type`` for a number within explicit bounds (`lsan_mj.limits`): every
    numeric option is checked here, when the command line is read."""

    def convert(text: str):
        from lsan_mj import limits

        try:
            value = int(text) if integer else float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"{text!r}: must be {'an integer' if integer else 'a number'}") from None
        try:
            return limits.check_number(value, lo=lo, hi=hi, lo_open=lo_open,
                                       integer=integer, unit=unit, why=why)
        except limits.OutOfBounds as e:
            raise argparse.ArgumentTypeError(f"{text}: must be {e}") from None

    convert.__name__ = "integer" if integer else "number"
    return convert


def _size(text: str) -> tuple[int, int]:
    """--size WxH: even widths and heights in [16, 8192] pixels (H.264 needs even sizes)."""
    import re

    m = re.fullmatch(r"\s*(\d{1,5})\s*[xX]\s*(\d{1,5})\s*", text)
    if not m:
        raise argparse.ArgumentTypeError(f"{text!r}: must be WIDTHxHEIGHT in pixels, e.g. "
                                         "640x480")
    width, height = int(m[1]), int(m[2])
    if not (16 <= width <= 8192 and 16 <= height <= 8192) or width % 2 or height % 2:
        raise argparse.ArgumentTypeError(f"{text}: width and height must be even and in "
                                         "[16, 8192] pixels (H.264 needs even sizes)")
    return width, height


def _output(text: str) -> Path:
    """An output file name (the rest is checked by `lsan_mj.io.check_outputs`); a name
    ending in a folder separator is refused here, before `Path` drops the separator."""
    if text == "" or text.endswith(("/", os.sep)):
        raise argparse.ArgumentTypeError(f"{text!r}: names a folder; give a file name")
    return Path(text)


_DURATION = dict(lo=0.0, hi=1e6, lo_open=True, unit="s")  # limits.MAX_DURATION


def _build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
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
    p.add_argument("--duration", type=_number(**_DURATION), default=None,
                   help="simulated seconds (default: the scenario's, 600)")
    p.add_argument("--video-duration", type=_number(0.0, 1e6, unit="s"), default=60.0,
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
                   help="override [controller] name: funnel, distributed, wave, single-cell, "
                   "path")
    p.add_argument("--duration", type=_number(**_DURATION), default=None,
                   help="override [run] duration, s")
    p.add_argument("--out", type=_output, default=None, help="write the result as JSON here")
    p.add_argument("--trajectory", type=_output, default=None,
                   help="write the time series here (.npz, format in lsan_mj/trajectory.py)")
    p.add_argument("--log", type=_output, default=None, metavar="FILE.csv",
                   help="write the run log here (CSV, one row per control step: commands, "
                   "measured heights, tracked positions; format in lsan_mj/runlog.py), the "
                   "input of `lsan identify`")
    p.add_argument("--plot", type=_output, default=None,
                   help="write a PNG: object x and y against time, surface snapshots")
    p.add_argument("--json", action="store_true", help="print the result JSON, not a table")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    _video_args(p, video_flag=True, fps=30.0)
    p.set_defaults(func=_cmd_run)

    p = sub.add_parser("rerun", help="run a saved run again and compare",
                       description="Run the scenario a trajectory file holds (the one that "
                       "ran, every setting) on the engine that ran it, print the summary and "
                       "compare it with the saved one: exit 0 when every key but wall_time is "
                       "identical, 1 when some differ (listed on stderr).")
    p.add_argument("saved", type=Path, metavar="T.npz",
                   help="trajectory written by lsan run --trajectory")
    p.add_argument("--out", type=_output, default=None, help="write the new result as JSON here")
    p.add_argument("--trajectory", type=_output, default=None,
                   help="write the new time series here (not the file read)")
    p.add_argument("--plot", type=_output, default=None, help="write a PNG of the new run")
    p.add_argument("--json", action="store_true", help="print the result JSON, not a table")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_rerun)

    p = sub.add_parser("plot", help="plot a saved trajectory (.npz)",
                       description="Draw object x and y against time (reference cell shaded) "
                       "and snapshots of the surface from a trajectory written by "
                       "`lsan run --trajectory` (or a hardware log in the same format).")
    p.add_argument("trajectory", type=Path, help="trajectory .npz")
    p.add_argument("-o", "--out", type=_output, default=None,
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
    p.add_argument("-o", "--out", type=_output, default=None,
                   help="write the XML here (default: print it)")
    p.set_defaults(func=_cmd_model)

    p = sub.add_parser("check-kinematics",
                       help="compare the twin's panels with eqs. kinematic_1/kinematic_2",
                       description="Drive random legal configurations (length update law), "
                       "let the twin settle, and print the largest pitch/roll differences "
                       "from the paper's kinematics and the constraint residuals.")
    _scenario_arg(p)
    p.add_argument("--configs", type=_number(1, 1000, integer=True), default=20,
                   help="configurations, 1 to 1000 (default: 20)")  # limits.MAX_CONFIGS
    p.add_argument("--seed", type=_number(0, 2**63 - 1, integer=True), default=0,
                   help="random seed, >= 0 (default: 0)")  # limits.MAX_SEED
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=_cmd_check_kinematics)

    p = sub.add_parser("crosscheck", help="run the analytic engine and the twin on one "
                       "scenario and report where and why they part",
                       description="Run the analytic engine (the scenario's [analytic] "
                       "friction model) and the MuJoCo twin on SCENARIO and write report.md "
                       "with plots into DIR: arrival times and converged_at in each engine, "
                       "the distance between the trajectories, stalls, and the reasons they "
                       "part (static friction, rolling, seams, actuator lag, tracker delay, "
                       "stalls), each with its number. Exit status 1 when a deviation "
                       "passes a threshold given, 0 otherwise.")
    _scenario_arg(p)
    p.add_argument("--report", type=Path, required=True, metavar="DIR",
                   help="folder for report.md, report.json and the PNG plots")
    p.add_argument("--duration", type=_number(**_DURATION), default=None,
                   help="override [run] duration, s")
    p.add_argument("--max-arrival-error", type=_number(0.0, 1e6, unit="s"), default=None,
                   metavar="S", help="exit 1 when an object's arrival times differ by more "
                   "than S seconds (or it arrives in one engine only)")
    p.add_argument("--max-rms", type=_number(0.0, 1e6, unit="m"), default=None, metavar="M",
                   help="exit 1 when the RMS distance between the trajectories exceeds M m")
    p.add_argument("--stall-time", type=_number(0.0, 1e6, lo_open=True, unit="s"),
                   default=None, metavar="S", help="an object at rest outside the reference "
                   "cell this long is a stall (default: 10 s)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=_cmd_crosscheck)

    p = sub.add_parser("identify", help="estimate friction, viscous term and actuator lag "
                       "from a run log (mujoco.sysid)",
                       description="Replay a run log (lsan run --log, or the hardware "
                       "bridge's) through the twin's model of SCENARIO and fit the objects' "
                       "Coulomb friction, the viscous term b_f and the actuators' time "
                       "constant with mujoco.sysid; prints each estimate with its 95%% "
                       "confidence interval. Needs the mujoco[sysid] extra.")
    p.add_argument("log", type=Path, help="run log, CSV (format in lsan_mj/runlog.py)")
    _scenario_arg(p)
    p.add_argument("--out", type=_output, default=None, help="write the estimates as JSON here")
    p.add_argument("--json", action="store_true", help="print JSON, not a table")
    p.set_defaults(func=_cmd_identify)
    _sweep_commands(sub)
    _capacity_command(sub)

    _hw_parsers(sub)
    return parser


def _hw_parsers(sub) -> None:
    """``lsan hw run`` and ``lsan hw emulate`` (the work lives in lsan_mj/hw)."""
    hw = sub.add_parser("hw", help="drive a real surface over a serial line, or emulate one",
                        description="The hardware bridge (docs/protocol.md).")
    hsub = hw.add_subparsers(dest="hw_command", required=True, metavar="HW_COMMAND")
    p = hsub.add_parser("run", help="run a scenario's law against a device",
                        description="Run the scenario's control law closed-loop against the "
                        "device at --port (a board, its firmware's host build, or `lsan hw "
                        "emulate`) and print the same summary as `lsan run`.")
    _scenario_arg(p)
    p.add_argument("--port", required=True, help="pyserial URL: /dev/ttyUSB0, /dev/pts/N, "
                   "socket://HOST:PORT, rfc2217://HOST:PORT, loop://")
    p.add_argument("--rate", type=_number(0.0, 1000.0, lo_open=True, unit="Hz"), default=11.0,
                   help="control rate, Hz (default: %(default)s, the prototype's)")
    p.add_argument("--positions-rate", type=_number(0.016, 1000.0, unit="Hz",
                   why="a period of at most 65.5 s fits the HELLO frame"), default=7.0,
                   help="tracker rate asked of the device, Hz (default: %(default)s)")
    p.add_argument("--positions", default="device",
                   help="where positions come from: device (its POSITIONS frames), sim (a "
                   "stand-in camera simulating the objects on the heights the device "
                   "reports) or the pyserial URL of a tracker feed (default: %(default)s)")
    p.add_argument("--controller", default=None, help="override [controller] name")
    p.add_argument("--duration", type=_number(**_DURATION), default=None,
                   help="override [run] duration, s")
    p.add_argument("--timeout", type=_number(0.0, 3600.0, lo_open=True, unit="s"), default=1.0,
                   help="s of device silence before the link counts as lost (default: "
                   "%(default)s)")
    p.add_argument("--connect-timeout", type=_number(0.0, 3600.0, lo_open=True, unit="s"),
                   default=5.0,
                   help="s to wait for the device at the start (default: %(default)s)")
    p.add_argument("--time-scale", type=_number(0.0, 1000.0, lo_open=True), default=1.0,
                   help="run-clock seconds per wall second; match the emulator's "
                   "(default: %(default)s)")
    p.add_argument("--stop-when-converged", type=_number(0.0, 1e6, unit="s"), default=None,
                   metavar="S",
                   help="end once every object has stayed inside the reference cell S s")
    p.add_argument("--log", type=_output, default=None, metavar="FILE.csv",
                   help="log every frame sent and received (lsan_mj/runlog.py)")
    p.add_argument("--out", type=_output, default=None, help="write the result as JSON here")
    p.add_argument("--trajectory", type=_output, default=None, help="write the time series "
                   "here (.npz)")
    p.add_argument("--json", action="store_true", help="print the result JSON, not a table")
    p.set_defaults(func=_cmd_hw_run)

    p = hsub.add_parser("emulate", help="serve a simulated surface behind the protocol",
                        description="Put the analytic engine or the MuJoCo twin behind the "
                        "wire protocol, on a local socket or a pseudo-terminal, so `lsan hw "
                        "run` drives it as it drives the board.")
    _scenario_arg(p)
    where = p.add_mutually_exclusive_group(required=True)
    where.add_argument("--listen", metavar="socket://HOST:PORT",
                       help="serve on a TCP socket (PORT 0: any free one, printed)")
    where.add_argument("--pty", action="store_true",
                       help="serve on a pseudo-terminal (its /dev/pts/N is printed)")
    p.add_argument("--engine", choices=ENGINES, default="analytic",
                   help="the plant (default: %(default)s)")
    p.add_argument("--time-scale", type=_number(0.0, 1000.0, lo_open=True), default=1.0,
                   help="device seconds per wall second (default: %(default)s)")
    p.add_argument("--watchdog", type=_number(0.001, 65.535, unit="s",
                   why="whole ms in the INFO frame's u16"), default=1.0,
                   help="s of host silence before the surface is levelled (default: "
                   "%(default)s)")
    p.add_argument("--for", dest="serve_for", type=_number(0.0, 1e6, lo_open=True, unit="s"),
                   default=None, metavar="S",
                   help="stop after S wall seconds (default: until Ctrl-C)")
    p.set_defaults(func=_cmd_hw_emulate)


def _video_args(p: argparse.ArgumentParser, *, video_flag: bool, fps: float) -> None:
    if video_flag:
        p.add_argument("--video", type=_output, default=None, metavar="OUT.mp4",
                       help="film the run (off-screen; the analytic model's prediction "
                       "drawn as ghost markers on a MuJoCo run)")
    p.add_argument("--camera", choices=CAMERAS, default="three-quarter",
                   help="video camera (default: %(default)s)")
    p.add_argument("--fps", type=_number(0.0, 240.0, lo_open=True), default=fps,
                   help="video frames per second, up to 240 (default: %(default)s)")
    p.add_argument("--size", type=_size, default=(640, 480), metavar="WxH",
                   help="video size in pixels, even, 16 to 8192 (default: 640x480)")
    p.add_argument("--speed", type=_number(0.0, 1e6, lo_open=True), default=1.0,
                   help="simulated seconds per video second (default: %(default)s)")
    p.add_argument("--object-scale", type=_number(1.0, 100.0), default=None,
                   help="draw objects this many times their size, 1 to 100 (default: "
                   "enlarged to a radius of 1.2%% of the surface's extent where they are "
                   "smaller)")


def _scenario_arg(p: argparse.ArgumentParser) -> None:
    from lsan_mj.scenario import builtin_names

    p.add_argument("scenario", help="scenario TOML file, or a built-in name: "
                   + ", ".join(builtin_names()))


# -- subcommands -------------------------------------------------------------------------


def _cmd_demo(args) -> int:
    from lsan_mj import io
    from lsan_mj import scenario as sc

    scenario = sc.load("paper_s56")
    if args.duration is not None:
        scenario = scenario.replace(duration=args.duration)
    out = args.out_dir
    video_s = args.video_duration
    # The twin needs physical actuators (paper_s56_twin: the same study with a 0.5 s
    # actuator lag); the ghosts are the analytic model of that same scenario.
    twin_sc = None
    if video_s > 0:
        twin_sc = sc.load("paper_s56_twin")
        twin_sc = twin_sc.replace(duration=min(video_s, twin_sc.duration))
    config = _video_config(args, twin_sc) if twin_sc is not None else None
    _check_run(scenario, "analytic")
    if twin_sc is not None:
        _check_run(twin_sc, "mujoco", config)
    io.check_output_dir(out, "--out-dir", ["analytic.json", "analytic.npz", "analytic.png"]
                        + (["twin.json", "twin.npz", "demo.mp4"] if twin_sc else []))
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
        from lsan_mj.render.film import film

        print(f"lsan demo: filming {twin_sc.duration:g} s of the MuJoCo twin on "
              f"{twin_sc.name} at {config.width}x{config.height}, {config.fps:g} fps, the "
              f"analytic model of the same scenario as ghost markers -> {out / 'demo.mp4'}")
        twin_result = film(twin_sc, "mujoco", out / "demo.mp4", config, progress=True,
                           log=_say)
        twin_result.trajectory.save(out / "twin.npz")
        _write_json(out / "twin.json", twin_result.summary)
        rows.append((twin_result.summary, twin_sc))
    print(_summary_table(rows))
    return 0


def _cmd_run(args) -> int:
    from lsan_mj import scenario as sc
    from lsan_mj.errors import UserError

    scenario = sc.load(args.scenario)
    changes = {}
    if args.controller is not None:
        if args.controller not in sc.CONTROLLERS:
            raise UserError(f"--controller {args.controller!r}: must be one of "
                            + ", ".join(sc.CONTROLLERS))
        changes["controller"] = {"name": args.controller}
    if args.duration is not None:
        changes["run"] = {"duration": args.duration}
    if changes:
        scenario = sc.override(scenario, changes, source=f"{args.scenario} with --controller/"
                               "--duration")
    return _run_and_report(scenario, args.engine, args)


def _cmd_rerun(args) -> int:
    from lsan_mj import replay
    from lsan_mj.errors import UserError

    if args.trajectory is not None and args.trajectory.resolve() == args.saved.resolve():
        raise UserError(f"--trajectory {args.trajectory}: is the file being rerun; write the "
                        "new run elsewhere")
    saved = replay.load(args.saved)
    print(f"lsan rerun: {saved.engine} engine, {_describe(saved.scenario)}, "
          f"{saved.scenario.duration:g} s, from {args.saved}", file=sys.stderr)
    code = _run_and_report(saved.scenario, saved.engine, args)
    if saved.summary is None:
        print("lsan rerun: the file holds no summary to compare with", file=sys.stderr)
        return code
    diff = replay.differences(saved.summary, args.result.summary)
    if diff:
        print("lsan rerun: differs from the saved run: " + "; ".join(diff), file=sys.stderr)
        return EXIT_DIFFERS
    print("lsan rerun: identical to the saved run (every summary key but wall_time)",
          file=sys.stderr)
    return code


def _run_and_report(scenario, engine: str, args) -> int:
    """Check, run, write --trajectory/--out/--plot/--video, print the table or the JSON."""
    from lsan_mj import io

    progress = not (args.quiet or args.json)
    video = getattr(args, "video", None)
    log = getattr(args, "log", None)
    config = _video_config(args, scenario) if video is not None else None
    _check_run(scenario, engine, config)
    io.check_outputs([("--out", args.out, ()), ("--trajectory", args.trajectory, ()),
                      ("--log", log, (".csv",)),
                      ("--plot", args.plot, (".png",)), ("--video", video, (".mp4",))])
    if engine == "mujoco":
        from lsan_mj.twin import model

        print(f"lsan: twin actuators: {model.describe_actuators(scenario)}", file=sys.stderr)
        launch = model.launch_warning(model.twin_actuators(scenario)[0])
        if launch is not None:
            print(f"lsan: warning: {launch}", file=sys.stderr)
    if config is not None:
        code = _start_gl(args)
        if code is not None:
            return code
        from lsan_mj.render import VideoConfig
        from lsan_mj.render.film import film

        result = film(scenario, engine, video, VideoConfig(**config), progress=progress,
                      log=_say)
    else:
        result = _run_engine(scenario, engine, progress=progress)
    if args.trajectory is not None:
        result.trajectory.save(args.trajectory)
    if log is not None:
        _write_log(log, result.trajectory, scenario.layout)
    if args.out is not None:
        _write_json(args.out, result.summary)
    if args.plot is not None:
        _plot(result.trajectory, scenario, args.plot)
    if args.json:
        print(json.dumps(result.summary, indent=2))
    else:
        print(_summary_table([(result.summary, scenario)]))
    for alert in result.summary.get("alerts", []):  # in every output mode
        print(f"lsan: warning: {alert}", file=sys.stderr)
    args.result = result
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
    from lsan_mj import io
    from lsan_mj import scenario as sc

    scenario = sc.load(args.scenario)
    _check_twin_size(scenario)
    io.check_outputs([("-o", args.out, ())])
    from lsan_mj.twin import model

    xml = model.to_xml(model.twin_actuators(scenario)[0])  # the model the twin runs
    if args.out is None:
        sys.stdout.write(xml)
        return 0
    io.write_text(args.out, xml)
    print(f"wrote {args.out}")
    return 0


def _cmd_check_kinematics(args) -> int:
    from lsan_mj import scenario as sc

    scenario = sc.load(args.scenario)
    _check_twin_size(scenario)
    from lsan_mj.twin import checks

    r = checks.check_kinematics(scenario, configs=args.configs, seed=args.seed)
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


def _cmd_crosscheck(args) -> int:
    from lsan_mj import io
    from lsan_mj import scenario as sc
    from lsan_mj.validate import crosscheck, stall

    scenario = sc.load(args.scenario)
    if args.duration is not None:
        scenario = scenario.replace(duration=args.duration)
    _check_run(scenario, "analytic")
    _check_run(scenario, "mujoco")
    files = ("report.md", "report.json", "arrivals.png", "distance.png", "positions.png")
    io.check_output_dir(args.report, "--report", files)
    progress = not args.quiet
    a = _run_engine(scenario, "analytic", progress=progress)
    t = _run_engine(scenario, "mujoco", progress=progress)
    stall_time = stall.DEFAULT_STALL_TIME if args.stall_time is None else args.stall_time
    cc = crosscheck.compare(scenario, a, t, stall_time=stall_time)
    crosscheck.write_report(cc, args.report, max_arrival_error=args.max_arrival_error,
                            max_rms=args.max_rms)
    print(_summary_table([(a.summary, scenario), (t.summary, scenario)]))
    for eng, name in (("mujoco", "twin"), ("analytic", "analytic")):
        for st in cc.stalls[eng]:
            print(f"stall ({name}): object {st.object + 1} at ({st.position[0]:.3f}, "
                  f"{st.position[1]:.3f}) m from {st.start:.2f} s"
                  + (" to the end" if st.ongoing else f" to {st.end:.2f} s"))
    print(f"RMS distance between the engines {cc.rms:.4g} m; reasons that apply: "
          + (", ".join(r.name for r in cc.reasons if r.applies) or "none"))
    print(f"wrote {args.report}/ (report.md, report.json, arrivals.png, distance.png, "
          "positions.png)")
    failed = crosscheck.deviations(cc, max_arrival_error=args.max_arrival_error,
                                   max_rms=args.max_rms)
    for line in failed:
        print(f"lsan crosscheck: deviation: {line}", file=sys.stderr)
    return 1 if failed else 0


def _cmd_identify(args) -> int:
    from lsan_mj import io
    from lsan_mj import scenario as sc
    from lsan_mj.validate import identify

    scenario = sc.load(args.scenario)
    identify.require_sysid()
    io.check_outputs([("--out", args.out, ())])
    log = identify.read_log(args.log, scenario)
    result = identify.identify(scenario, log)
    out = {"log": str(args.log), "scenario": scenario.to_toml(), **result.to_dict()}
    if args.out is not None:
        _write_json(args.out, out)
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    print(f"{'parameter':<18}{'start':>10}{'estimate':>12}{'95% interval':>16}  unit")
    for e in result.estimates.values():
        ci = f"+/- {e.interval:.2g}"
        print(f"{e.name:<18}{e.start:>10.4g}{e.value:>12.5g}{ci:>16}  {e.unit or '-'}")
    print(f"{result.rows} log rows over {result.duration:.2f} s, {result.rollouts} rollouts; "
          f"residual rms: heights {1e3 * result.rms_height:.3f} mm, positions "
          f"{1e3 * result.rms_position:.3f} mm")
    return 0


def _cmd_plot(args) -> int:
    from lsan_mj import io
    from lsan_mj import scenario as sc
    from lsan_mj.errors import UserError
    from lsan_mj.trajectory import Trajectory

    out = args.out or args.trajectory.with_suffix(".png")
    io.check_outputs([("-o", out, (".png",))])
    try:
        traj = Trajectory.load(args.trajectory)
    except (OSError, ValueError) as e:
        raise UserError(f"{args.trajectory}: cannot read a trajectory ({e})") from None
    if not isinstance(traj.meta.get("scenario"), str):
        raise UserError(f"{args.trajectory}: its meta has no 'scenario' (the TOML text the "
                        "run came from), so the surface is unknown")
    scenario = sc.parse(traj.meta["scenario"], source=f"{args.trajectory} (its scenario)")
    try:
        traj.check_layout(scenario.layout)
    except ValueError as e:
        raise UserError(f"{args.trajectory}: {e}") from None
    _plot(traj, scenario, out)
    return 0


def _cmd_hw_run(args) -> int:
    from lsan_mj import io
    from lsan_mj import scenario as sc
    from lsan_mj.errors import UserError
    from lsan_mj.hw import host

    scenario = sc.load(args.scenario)
    if args.controller is not None:
        if args.controller not in sc.CONTROLLERS:
            raise UserError(f"--controller {args.controller!r}: must be one of "
                            + ", ".join(sc.CONTROLLERS))
        scenario = sc.override(scenario, {"controller": {"name": args.controller}},
                               source=f"{args.scenario} with --controller")
    io.check_outputs([("--out", args.out, ()), ("--trajectory", args.trajectory, ()),
                      ("--log", args.log, (".csv",))])
    config = host.HostConfig(
        port=args.port, rate=args.rate, positions_rate=args.positions_rate,
        positions=args.positions,
        duration=args.duration if args.duration is not None else scenario.duration,
        timeout=args.timeout, connect_timeout=args.connect_timeout,
        time_scale=args.time_scale, stop_when_converged=args.stop_when_converged,
        log=str(args.log) if args.log is not None else None)
    result = host.run(scenario, config, report=lambda line: print(line, file=sys.stderr,
                                                                  flush=True))
    if args.trajectory is not None:
        result.trajectory.save(args.trajectory)
    if args.out is not None:
        _write_json(args.out, result.summary)
    if args.json:
        print(json.dumps(result.summary, indent=2))
    else:
        print(_summary_table([(result.summary, scenario)]))
    return 0


def _cmd_hw_emulate(args) -> int:
    import time

    from lsan_mj import scenario as sc
    from lsan_mj.hw import endpoint
    from lsan_mj.hw.emulator import Emulator

    scenario = sc.load(args.scenario)
    if args.listen is not None:
        ep = endpoint.SocketEndpoint(*endpoint.parse_listen(args.listen))
    else:
        ep = endpoint.PtyEndpoint()
    try:
        emu = Emulator(scenario, ep, engine=args.engine, time_scale=args.time_scale,
                       watchdog=args.watchdog)
        print(f"lsan hw emulate: {_describe(scenario)} ({args.engine} engine) on "
              f"{ep.address}", flush=True)
        end = None if args.serve_for is None else time.monotonic() + args.serve_for
        emu.serve(until=None if end is None else lambda: time.monotonic() >= end)
    finally:
        ep.close()
    return 0


# -- helpers -----------------------------------------------------------------------------


def _plot(traj, scenario, path: Path) -> None:
    from lsan_mj import plots

    engine = traj.meta.get("engine", "?")
    fig = plots.run_figure(traj, scenario.layout, scenario.reference,
                           title=f"{_describe(scenario)} ({engine} engine)",
                           exit=scenario.exit_opening())
    plots.save(fig, path)
    print(f"wrote {path}")



def _video_config(args, scenario) -> dict:
    """`lsan_mj.render.VideoConfig` keywords from --size, --fps, --camera, --speed and
    --object-scale (each checked when the command line was read). A dict: the VideoConfig
    is made once the GL backend is known to start (importing mujoco with a backend that
    cannot load fails at import)."""
    width, height = args.size
    scale = args.object_scale
    if scale is None:
        # Legible objects: a radius of at least 1.2 % of the largest extent (at most 100x).
        scale = min(100.0, max(1.0, 0.012 * max(scenario.layout.extent)
                               / scenario.objects.size))
    return dict(width=width, height=height, fps=float(args.fps), camera=args.camera,
                speed=args.speed, object_scale=round(scale, 2))


def _check_run(scenario, engine: str, video: dict | None = None) -> None:
    """The run's size against `lsan_mj.limits` (one `UserError`), before any work."""
    from lsan_mj import limits
    from lsan_mj.errors import UserError

    try:
        limits.check_run(scenario, engine, speed=video and video["speed"],
                         fps=video["fps"] if video else 30.0)
    except limits.OutOfBounds as e:
        raise UserError(f"{scenario.name}: {e}") from None
    if engine == "mujoco":
        from lsan_mj import twin

        twin.check_scenario(scenario)  # one ScenarioError line, before any header


def _check_twin_size(scenario) -> None:
    from lsan_mj import limits
    from lsan_mj.errors import UserError

    try:
        limits.check_twin_size(scenario.layout)
    except limits.OutOfBounds as e:
        raise UserError(f"{scenario.name}: {e}") from None


def _start_gl(args) -> int | None:
    from lsan_mj import offscreen

    return offscreen.start(args.argv, may_fall_back=_GL_DEFAULTED, log=_say)


def _say(line: str) -> None:
    """A line for the user on stderr (what the library reports through ``log=``)."""
    print(line, file=sys.stderr)


def _run_engine(scenario, engine: str, *, progress: bool):
    from lsan_mj import progress as bars

    if engine == "analytic":
        from lsan_mj.analytic import run
    else:
        from lsan_mj.twin import run
    with bars.seconds(scenario.duration, f"{engine:>8}", enabled=progress) as update:
        return run(scenario, progress=update)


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
    for s, scenario in rows:
        if scenario.exit is not None and "delivered" in s:
            times = [t for t in s["exit_times"] if t is not None]
            last = f", last at {max(times):.2f} s" if times else ""
            lines.append(f"exit: {s['delivered']}/{len(s['exit_times'])} objects delivered "
                         f"through the exit{last}, {s['throughput']:.2f} objects/min")
    for s, scenario in rows:
        if scenario.feed is not None and "spawned" in s:
            tos = s["time_on_surface"]
            lines.append(
                f"feed: {s['spawned']} objects fed, {s['delivered']} delivered, "
                f"{s['on_surface']} on the surface, {s['lost']} lost, {s['stalled']} stalled "
                f"at the end; at most {s['max_on_surface']} at once; time on the surface "
                + ("n/a" if tos is None else f"median {tos['median']:.2f} s, "
                   f"95th percentile {tos['p95']:.2f} s"))
    lines.append("inside: objects inside the reference cell at the end (delivered ones "
                 "count as inside)" if any(sc.exit is not None for _, sc in rows)
                 else "inside: objects inside the reference cell at the end")
    return "\n".join(lines)


def _write_log(path: Path, traj, layout) -> None:
    from lsan_mj import runlog

    runlog.write_trajectory(path, traj, layout)


def _write_json(path: Path, obj) -> None:
    from lsan_mj.io import write_json

    write_json(path, obj)






# -- sweep commands (lsan_mj/validate/) --------------------------------------------------


def _sweep_commands(sub) -> None:
    p = sub.add_parser(
        "friction-sweep", help="break-away map: which slopes start objects sliding (twin)",
        description="Run many twins at once (mujoco.batch: per-simulation friction and "
        "gravity tilt) over friction coefficient x object shape x split a/b x slope; write "
        "points.csv, boundary.csv (the break-away boundary against tan(theta) = mu), "
        "break_away.png, recommendation.md (which laws and splits break static friction on "
        "every cell, smallest stroke, largest cell) and results.jsonl into --out.")
    _scenario_arg(p)
    p.add_argument("--mu", type=float, nargs="+", default=None,
                   help="friction coefficients (default: the scenario's)")
    p.add_argument("--shapes", nargs="+", default=None,
                   help="object shapes: sphere, box, cylinder, half-sphere (default: the "
                   "scenario's)")
    p.add_argument("--splits", type=float, nargs="+", default=None,
                   help="shares a of the drop along x, b = 1 - a (default: 1 0.75 0.5)")
    p.add_argument("--slopes", type=float, nargs="+", default=None,
                   help="tan(theta) values (default: 0.5-1.5 x each mu, dense near mu)")
    p.add_argument("--laws", nargs="+", default=["funnel", "distributed", "wave"],
                   help="laws the recommendation covers (default: all three)")
    p.add_argument("--contact", default="friction",
                   help="[twin] contact mode of the sweep (default: %(default)s)")
    _runner_args(p)
    p.set_defaults(func=_cmd_friction_sweep)

    p = sub.add_parser(
        "validate", help="validation matrix: every law x friction x seed, twin and analytic",
        description="Run every law x friction level x seed on the twin and on the analytic "
        "engine from the same starting positions; write matrix.md and matrix.csv (share of "
        "runs delivering all objects, share stalling, median converged_at), runs.csv and "
        "results.jsonl into --out.")
    _scenario_arg(p)
    p.add_argument("--seeds", type=int, required=True,
                   help="seeds 0..N-1 (random starting positions off the reference cell)")
    p.add_argument("--mu", type=float, nargs="+", default=None,
                   help="twin friction coefficients (default: the scenario's)")
    p.add_argument("--laws", nargs="+", default=["funnel", "distributed", "wave"],
                   help="laws (default: all three)")
    p.add_argument("--contact", default="friction",
                   help="[twin] contact mode (default: %(default)s)")
    p.add_argument("--stall-time", type=float, default=10.0,
                   help="an object at rest outside the reference cell this long is a stall, "
                   "s (default: %(default)s)")
    p.add_argument("--duration", type=_number(**_DURATION), default=None,
                   help="override [run] duration, s")
    _runner_args(p)
    p.set_defaults(func=_cmd_validate)


def _capacity_command(sub) -> None:
    p = sub.add_parser(
        "capacity", help="throughput against feed rate: each law's saturation throughput",
        description="Run a scenario with a [feed] and a [reference] exit at every feed rate "
        "(objects/s) under every law; a run is bounded when the mean number of objects in "
        "the system (on the surface or held at an inlet) over the last third of the feed "
        "window exceeds that over the middle third by at most max(2, a quarter of it); a "
        "law's saturation throughput is its throughput "
        "(objects out per minute over the last two thirds of the window) at its highest "
        "bounded rate (README \"Continuous feed\"). Writes results.jsonl, capacity.csv, "
        "capacity.md, capacity.png and summary.json into --out.")
    _scenario_arg(p)
    p.add_argument("--rates", type=float, nargs="+", required=True,
                   help="feed rates, objects/s ([feed] rate)")
    p.add_argument("--laws", nargs="+", default=None,
                   help="laws: funnel, distributed, wave, path (default: the scenario's)")
    p.add_argument("--engine", default="analytic",
                   help="analytic or mujoco (default: %(default)s)")
    p.add_argument("--window", type=float, default=None, metavar="S",
                   help="feed window, s: sets [feed] until and [run] duration (default: "
                   "the scenario's)")
    _runner_args(p)
    p.set_defaults(func=_cmd_capacity)


def _cmd_capacity(args) -> int:
    from lsan_mj import capacity
    from lsan_mj import scenario as sc
    from lsan_mj.validate.sweep import SweepInterrupted

    scenario = sc.load(args.scenario)
    try:
        summary = capacity.run_command(scenario, args.out, rates=args.rates, laws=args.laws,
                                       engine=args.engine, window=args.window,
                                       **_runner_kwargs(args))
    except SweepInterrupted as e:
        print(f"lsan: {e}", file=sys.stderr)
        return 130
    print((args.out / "capacity.md").read_text(), end="")
    print(f"\n{summary['points']} points ({summary['diverged']} diverged, "
          f"{summary['errors']} failed)")
    print(f"wrote {args.out}/ (results.jsonl, capacity.csv, capacity.md, capacity.png, "
          "summary.json)")
    return 0 if not summary["errors"] else 1


def _cmd_validate(args) -> int:
    from lsan_mj import scenario as sc
    from lsan_mj.validate import matrix
    from lsan_mj.validate.sweep import SweepInterrupted

    scenario = sc.load(args.scenario)
    try:
        matrix.run_command(scenario, args.out, seeds=args.seeds, mus=args.mu, laws=args.laws,
                           contact=args.contact, stall_time=args.stall_time,
                           duration=args.duration, **_runner_kwargs(args))
    except SweepInterrupted as e:
        print(f"lsan: {e}", file=sys.stderr)
        return 130
    print((args.out / "matrix.md").read_text(), end="")
    print(f"wrote {args.out}/ (results.jsonl, matrix.md, matrix.csv, runs.csv)")
    return 0


def _runner_args(p) -> None:
    p.add_argument("--out", type=Path, required=True, metavar="DIR",
                   help="folder for results.jsonl, tables and plots")
    p.add_argument("--resume", action="store_true",
                   help="continue the sweep in --out (finished points are not redone)")
    p.add_argument("--threads", type=int, default=1,
                   help="mujoco.batch threads inside one task (default: %(default)s)")
    p.add_argument("--jobs", type=int, default=1,
                   help="joblib processes across tasks, -1: every core (default: %(default)s)")
    p.add_argument("--batch", type=int, default=128,
                   help="simulations per task, one mujoco.batch (default: %(default)s)")
    p.add_argument("--scheduler", default=None, metavar="tcp://HOST:PORT",
                   help="run the tasks on this Dask cluster instead of joblib")
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def _runner_kwargs(args) -> dict:
    from lsan_mj.errors import UserError

    for flag, v in (("--threads", args.threads), ("--batch", args.batch)):
        if v < 1:
            raise UserError(f"{flag} {v}: must be >= 1")
    if args.jobs == 0 or args.jobs < -1:
        raise UserError(f"--jobs {args.jobs}: must be >= 1, or -1 for every core")
    from lsan_mj import io

    io.check_output_dir(args.out, "--out")  # before any work
    return dict(nthread=args.threads, n_jobs=args.jobs, batch=args.batch,
                scheduler=args.scheduler, resume=args.resume, progress=not args.quiet)


def _cmd_friction_sweep(args) -> int:
    from lsan_mj import scenario as sc
    from lsan_mj.validate import friction_sweep
    from lsan_mj.validate.sweep import SweepInterrupted

    scenario = sc.load(args.scenario)
    try:
        summary = friction_sweep.run_command(
            scenario, args.out, mus=args.mu, shapes=args.shapes, splits=args.splits,
            slopes=args.slopes, laws=args.laws, contact=args.contact, **_runner_kwargs(args))
    except SweepInterrupted as e:
        print(f"lsan: {e}", file=sys.stderr)
        return 130
    print((args.out / "recommendation.md").read_text(), end="")
    err, creep = summary["worst_fit_rel_error"], summary["max_creep"]
    print(f"\n{summary['points']} points ({summary['diverged']} diverged), contact "
          f"{summary['contact']!r}. Break-away boundary against tan(theta) = mu: analytic "
          f"value inside the grid's bracket everywhere: {summary['all_bracketed']}; worst "
          "relative error of the boundary fitted from the slides: "
          + ("n/a" if err is None else f"{err * 100:.2f} %")
          + "; largest creep below it: " + ("n/a" if creep is None else f"{creep:.3g} m/s"))
    print(f"wrote {args.out}/ (results.jsonl, points.csv, boundary.csv, break_away.png, "
          "recommendation.md)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
