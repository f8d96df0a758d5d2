"""The path law against the paper's laws on masks with turns and holes (issue 9).

Runs the built-in scenarios ``u_turn``, ``ring`` and ``t_far`` under every multi-cell law
on both engines (the scenario's own duration, 60 s) and prints a markdown table of
``converged_at`` and how many objects end inside the reference cell. One run; about five
minutes on 2 cores.

    python scripts/path_study.py [--engines analytic mujoco] [--out docs/path_study.json]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from lsan_mj import analytic
from lsan_mj import scenario as sc
from lsan_mj.io import write_json

SCENARIOS = ("u_turn", "ring", "t_far")
LAWS = ("path", "wave", "distributed", "funnel")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--engines", nargs="+", default=["analytic", "mujoco"],
                        choices=["analytic", "mujoco"])
    parser.add_argument("--out", type=Path, default=None, help="write the results as JSON")
    args = parser.parse_args()
    results = {}
    for name in SCENARIOS:
        for law in LAWS:
            s = sc.load(name).with_controller(name=law)
            for engine in args.engines:
                if engine == "analytic":
                    out = analytic.run(s).summary
                else:
                    from lsan_mj.twin import closed_loop

                    out = closed_loop.run(s).summary
                inside = sum(a is not None for a in out["arrival_times"])
                results[f"{name}/{law}/{engine}"] = {
                    "converged_at": out["converged_at"], "inside": inside,
                    "objects": s.n_objects, "wall_time": out["wall_time"]}
                print(f"{name:<8}{law:<13}{engine:<10}{out['converged_at']!s:<22}"
                      f"{inside}/{s.n_objects}", flush=True)
    print()
    head = "| mask | law | " + " | ".join(f"{e}: converged_at (s), inside at end"
                                             for e in args.engines) + " |"
    print(head)
    print("|" + " --- |" * (2 + len(args.engines)))
    for name in SCENARIOS:
        for law in LAWS:
            cells = []
            for e in args.engines:
                r = results[f"{name}/{law}/{e}"]
                c = "never" if r["converged_at"] is None else f"{r['converged_at']:.1f}"
                cells.append(f"{c}, {r['inside']}/{r['objects']}")
            print(f"| `{name}` | {law} | " + " | ".join(cells) + " |")
    if args.out is not None:
        write_json(args.out, results)


if __name__ == "__main__":
    main()
