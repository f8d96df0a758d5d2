"""``lsan analyze``, ``lsan model`` and ``lsan check-kinematics``: facts of a scenario's
surface, its MuJoCo model, and the twin's panels against the paper's kinematics."""

from __future__ import annotations

import json
import sys

from lsan_mj.cli.args import number, output, scenario_arg
from lsan_mj.cli.engines import check_twin_size


def add_parsers(sub) -> None:
    p = sub.add_parser("analyze", help="kinematic facts of a surface: actuators, DOF, inputs",
                       description="Print the actuators, cells, degrees of freedom (rank of the "
                       "planarity constraints) and independent control inputs of a scenario's "
                       "surface.")
    scenario_arg(p)
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=_cmd_analyze)

    p = sub.add_parser("model", help="write the MuJoCo model (MJCF) of a scenario",
                       description="Generate the twin's MJCF with mujoco.MjSpec and write it "
                       "(models/README.md: lsan model NAME -o models/NAME.xml).")
    scenario_arg(p)
    p.add_argument("-o", "--out", type=output, default=None,
                   help="write the XML here (default: print it)")
    p.set_defaults(func=_cmd_model)

    p = sub.add_parser("check-kinematics",
                       help="compare the twin's panels with eqs. kinematic_1/kinematic_2",
                       description="Drive random legal configurations (length update law), "
                       "let the twin settle, and print the largest pitch/roll differences "
                       "from the paper's kinematics and the constraint residuals.")
    scenario_arg(p)
    p.add_argument("--configs", type=number(1, 1000, integer=True), default=20,
                   help="configurations, 1 to 1000 (default: 20)")  # limits.MAX_CONFIGS
    p.add_argument("--seed", type=number(0, 2**63 - 1, integer=True), default=0,
                   help="random seed, >= 0 (default: 0)")  # limits.MAX_SEED
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=_cmd_check_kinematics)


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
    check_twin_size(scenario)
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
    check_twin_size(scenario)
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
