"""The friction mode at every shape, slope direction and mu up to 1.0 (issue 14, item 1).

Small MuJoCo runs on the model the generator writes (`lsan_mj.twin.model`):

* creep: `lsan_mj.twin.creep.rest_test` (a 0.1 m, 1 kg object at rest on a held 4 m panel
  at tan = 0.95 mu, its slip over 0.5 s after 0.3 s of loading, mm/s);
* mu_eff: `lsan_mj.twin.creep.slide_test` (the same object sliding at tan = 1.05 mu, the
  effective friction coefficient from its fitted acceleration, % off mu);
* break-away: `lsan friction-sweep`'s rig (`lsan_mj.validate.friction_sweep`, gravity
  tilted on a level panel) at tan = 0.97, 0.99, 1.01, 1.03 mu: the largest slope that
  rests and the smallest that moves, as multiples of mu.

Directions: along a cell axis (0), 17 degrees off it (0.3 rad) and the diagonal (45). The
friction mode against itself with MuJoCo's default contact impedance (solimp (0.9, 0.95,
0.001), the mode before issue 14's) for creep and mu_eff. About 3 min of CPU.

    python scripts/friction_study.py
"""

from __future__ import annotations

import math

from lsan_mj import scenario as sc
from lsan_mj.twin import creep
from lsan_mj.validate import friction_sweep as fs

SHAPES = ("box", "cylinder", "half-sphere")
MUS = (0.3, 0.6, 1.0)
DIRECTIONS = {"axis": 0.0, "17 deg": 0.3, "diagonal": math.pi / 4}
FRICTION = sc.TwinConfig(**sc.CONTACT_MODES["friction"])
# The friction mode before issue 14's contact impedance: MuJoCo's default solimp.
MUJOCO_SOLIMP = sc.TwinConfig(**{**sc.CONTACT_MODES["friction"],
                                 "solimp": sc.CONTACT_MODES["default"]["solimp"]})
BREAK_RATIOS = (0.97, 0.99, 1.01, 1.03)


def table(title: str, cell) -> None:
    cols = [f"mu {mu:g} {d}" for mu in MUS for d in DIRECTIONS]
    print(f"\n{title}\n\n| shape | " + " | ".join(cols) + " |")
    print("| --- " * (len(cols) + 1) + "|")
    for shape in SHAPES:
        row = [cell(shape, mu, a) for mu in MUS for a in DIRECTIONS.values()]
        print(f"| {shape} | " + " | ".join(row) + " |", flush=True)


def break_away() -> None:
    # The sweep's split a (share of the drop along x) of each direction on square cells.
    split = {d: 1.0 / (1.0 + math.tan(d)) for d in DIRECTIONS.values()}
    records = []
    for shape in SHAPES:
        points = [{"shape": shape, "mu": mu, "a": a, "slope": r * mu}
                  for mu in MUS for a in split.values() for r in BREAK_RATIOS]
        out = fs.break_away_task(fs.RIG_BASE, "friction", points, 1)
        records += [{**p, **r} for p, r in zip(points, out, strict=True)]
    bounds = {(b["shape"], b["mu"], b["a"]): b for b in fs.boundaries(records)}

    def cell(shape, mu, d):
        b = bounds[(shape, mu, split[d])]
        lo = "-" if b["resting_max"] is None else f"{b['resting_max'] / mu:.2f}"
        hi = "-" if b["moving_min"] is None else f"{b['moving_min'] / mu:.2f}"
        return f"{lo} / {hi}"

    table("break-away (friction-sweep's rig, friction mode): largest resting / smallest "
          "moving tan, x mu", cell)


def main() -> None:
    for name, twin in (("friction mode", FRICTION), ("with MuJoCo's solimp", MUJOCO_SOLIMP)):
        def creep_cell(shape, mu, d, tw=twin):
            v = creep.rest_test(shape, 0.1, 1.0, mu, 0.95 * mu, direction=d, twin=tw)
            return f"{1e3 * v:.4f}"

        def slide_cell(shape, mu, d, tw=twin):
            e = creep.slide_test(shape, 0.1, 1.0, mu, 1.05 * mu, direction=d, twin=tw)
            return f"{100 * (e / mu - 1):+.2f}"

        table(f"creep at tan = 0.95 mu, mm/s ({name}: solimp {twin.solimp})", creep_cell)
        table(f"mu_eff at tan = 1.05 mu, % off mu ({name})", slide_cell)
    break_away()


if __name__ == "__main__":
    main()
