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

ENGINES = ("analytic", "mujoco")


def main(argv: list[str] | None = None) -> int:
    # Off-screen rendering default for everything this process renders; set before mujoco
    # is imported. The library itself never sets it.
    os.environ.setdefault("MUJOCO_GL", "egl")
    parser = _build_parser()
    args = parser.parse_args(argv)
    from lsan_mj.errors import UserError
    from lsan_mj.layout import LayoutError
    from lsan_mj.scenario import ScenarioError

    try:
        return args.func(args)
    except (UserError, ScenarioError, LayoutError) as e:
        print(f"lsan: error: {e}", file=sys.stderr)
        return EXIT_USAGE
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
                       "(models/README.md: lsan model scenarios/X.toml -o models/X.xml).")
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


def _scenario_arg(p: argparse.ArgumentParser) -> None:
    from lsan_mj.scenario import builtin_names

    p.add_argument("scenario", help="scenario TOML file, or a built-in name: "
                   + ", ".join(builtin_names()))


# -- subcommands -------------------------------------------------------------------------


def _cmd_demo(args) -> int:
    from lsan_mj import scenario as sc

    scenario = sc.load("paper_s56")
    if args.duration is not None:
        scenario = scenario.replace(duration=_positive("--duration", args.duration))
    out = args.out_dir
    print(f"lsan demo: {_describe(scenario)}; results in {out}/")
    result = _run_engine(scenario, "analytic", progress=True)
    result.trajectory.save(out / "analytic.npz")
    _write_json(out / "analytic.json", result.summary)
    print(_summary_table([result.summary], scenario))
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
    result = _run_engine(scenario, args.engine, progress=not (args.quiet or args.json))
    if args.trajectory is not None:
        result.trajectory.save(args.trajectory)
    if args.out is not None:
        _write_json(args.out, result.summary)
    if args.plot is not None:
        _plot(result.trajectory, scenario, args.plot)
    if args.json:
        print(json.dumps(result.summary, indent=2))
    else:
        print(_summary_table([result.summary], scenario))
    return 0


def _cmd_analyze(args) -> int:
    from lsan_mj import scenario as sc

    scenario = sc.load(args.scenario)
    lay = scenario.layout
    info = {
        "surface": f"S({lay.n},{lay.m})" if lay.is_full else "mask",
        "mask": lay.to_text(),
        "cell_size": list(lay.cell_size),
        "stroke": lay.stroke,
        "cells": len(lay.cells),
        "actuators": len(lay.actuators),
        "constraints_rank": len(lay.actuators) - lay.dof,
        "dof": lay.dof,
        "orientation_dof": lay.dof - 1,
        "inputs": {
            "columns": [{"I": i + 1, "J": [j0 + 1, j1 + 1], "input": f"DZ1 of column {i + 1}"}
                        for i, j0, j1 in lay.column_runs],
            "rows": [{"J": j + 1, "I": [i0 + 1, i1 + 1], "input": f"DZ2 of row {j + 1}"}
                     for j, i0, i1 in lay.row_runs],
        },
        "reference": [scenario.reference[0] + 1, scenario.reference[1] + 1],
    }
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
    from lsan_mj import model, scenario as sc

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
    from lsan_mj import checks, scenario as sc
    from lsan_mj.errors import UserError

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


def _summary_table(summaries: list[dict], scenario) -> str:
    def fmt(v):
        return "never" if v is None else f"{v:8.2f} s"

    lines = [f"{'engine':<10}{'law':<13}{'converged_at':>14}{'first_all_in':>14}"
             f"{'median_arr':>12}{'sim_time':>10}{'wall':>9}"]
    for s in summaries:
        arr = [a for a in s["arrival_times"] if a is not None]
        med = f"{sorted(arr)[len(arr) // 2]:8.2f} s" if arr else "never"
        lines.append(f"{s['engine']:<10}{s['controller']:<13}{fmt(s['converged_at']):>14}"
                     f"{fmt(s['first_all_inside']):>14}{med:>12}{s['sim_time']:>8.0f} s"
                     f"{s['wall_time']:>7.1f} s")
    n_in = [sum(a is not None for a in s["arrival_times"]) for s in summaries]
    lines.append(f"objects inside the reference cell at the end: "
                 + ", ".join(f"{k}/{scenario.n_objects}" for k in n_in))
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
