"""Seam study (issue 3, item 1): one frictionless object (box or sphere, 0.1 m, b_f = 0.1 1/s)
crosses the seam of a 2-cell track (W = L = 2 m, l = 1 m, dt = 2 ms) along x and along y,
at every seam type the stroke allows at its largest slope difference, for every seam design
of `lsan_mj.twin.model.panel_params`. Printed per case: the paper's model (closed form of eq.
eom), a rigid point mass on the same folded surface (what rigid panels can at best give),
and the twin's horizontal speed 1 m past the seam, with fell through / snagged / launched.

Cases (heights of the three actuator lines along the track, m):

* ``ridge``  level -> tan 0.5 downhill, [1, 1, 0], start 1 m before the seam at 1 m/s;
* ``valley`` tan 0.5 downhill -> level, [1, 0, 0], start 1 m before the seam at rest;
* ``crest``  tan 0.5 uphill -> tan 0.5 downhill, [0, 1, 0], start 1 m before at 3.2 m/s
  (stroke-legal, but no control law makes it: opposite slopes only meet across the level
  reference cell);
* ``vee``    tan 0.5 downhill -> tan 0.5 uphill, [1, 0, 1], start 1.8 m before at rest
  (likewise not made by the laws);
* ``skew-ridge`` / ``skew-valley`` (x only): as ridge/valley with DZ1 = 0.5 m and a roll
  DZ2 = 0.5 m on both cells, where each cell is a parallelogram in its own frame and the
  corner plates step by up to DZ2 sin(theta) = 0.12 m along the seam.

Launched: the object left the plates by more than the rigid point mass's free flight off
the same fold plus 3 mm. Run: python scripts/seam_study.py [--quick]
"""

from __future__ import annotations

import argparse
import math

from lsan_mj.twin import model as mdl
from lsan_mj.twin import seams

CASES = {
    # name: (line heights, start along track, v0, end, cross heights)
    "ridge": ([1.0, 1.0, 0.0], 1.0, 1.0, 3.0, (0.0, 0.0)),
    "valley": ([1.0, 0.0, 0.0], 1.0, 0.0, 3.0, (0.0, 0.0)),
    "crest": ([0.0, 1.0, 0.0], 1.0, 3.2, 3.0, (0.0, 0.0)),
    "vee": ([1.0, 0.0, 1.0], 0.2, 0.0, 3.0, (0.0, 0.0)),
    "skew-ridge": ([0.5, 0.5, 0.0], 1.0, 1.0, 3.0, (0.5, 0.0)),
    "skew-valley": ([0.5, 0.0, 0.0], 1.0, 0.0, 3.0, (0.5, 0.0)),
}


def verdict(c: seams.Crossing, allowance: float) -> str:
    if c.fell:
        return "FELL THROUGH"
    if c.snagged:
        return "SNAGGED"
    if c.flight > allowance + seams.LAUNCH_MARGIN:
        return f"LAUNCHED ({1e3 * c.flight:.0f} mm)"
    return "ok"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="corner design only")
    args = ap.parse_args()
    designs = ("corner",) if args.quick else mdl.SEAMS
    print("| case | axis | object | paper model | rigid point mass | "
          + " | ".join(designs) + " |")
    print("| --- " * (5 + len(designs)) + "|")
    for name, (line, start, v0, end, cross) in CASES.items():
        axes = ("x",) if name.startswith("skew") else ("x", "y")
        for axis in axes:
            h = seams.track_heights(axis, line, cross)
            # Start mid-cell across the track; the skewed cases start low on the roll so
            # that the roll-driven drift stays on the row.
            c0 = 0.3 if name.startswith("skew") else 1.0
            paper = seams.paper_crossing(axis, h, start, v0, end, cross=c0)
            rigid = (seams.rigid_crossing(line, start, v0, end) if cross == (0.0, 0.0)
                     else None)
            allowance = rigid.flight if rigid is not None else 0.02
            for shape in ("box", "sphere"):
                cells = []
                for seam in designs:
                    c = seams.twin_crossing(axis, line, start, v0, end, cross_heights=cross,
                                            cross=c0, seam=seam, shape=shape)
                    if math.isnan(c.speed):
                        cells.append(verdict(c, allowance))
                    else:
                        err = 100 * (c.speed / paper.speed - 1)
                        cells.append(f"{c.speed:.3f} ({err:+.1f} %) {verdict(c, allowance)}")
                rig = (f"{rigid.speed:.3f} ({100 * (rigid.speed / paper.speed - 1):+.1f} %)"
                       if rigid is not None and not math.isnan(rigid.speed)
                       else ("stops" if rigid is not None else "-"))
                ps = f"{paper.speed:.3f}" if not math.isnan(paper.speed) else "stops"
                print(f"| {name} | {axis} | {shape} | {ps} | {rig} | " + " | ".join(cells)
                      + " |", flush=True)
    # The ridge against the arrival speed (corner design, box and sphere, along x).
    print("\nridge (level -> tan 0.5) against the start speed, corner design, along x:")
    print("| v0 m/s | paper | rigid point mass | box | sphere |")
    print("| --- | --- | --- | --- | --- |")
    line = [1.0, 1.0, 0.0]
    h = seams.track_heights("x", line)
    for v0 in (0.3, 1.0, 2.0, 3.0):
        paper = seams.paper_crossing("x", h, 1.0, v0, 3.0)
        rigid = seams.rigid_crossing(line, 1.0, v0, 3.0)
        row = [f"{rigid.speed:.3f} ({100 * (rigid.speed / paper.speed - 1):+.1f} %)"]
        for shape in ("box", "sphere"):
            c = seams.twin_crossing("x", line, 1.0, v0, 3.0, shape=shape)
            row.append(f"{c.speed:.3f} ({100 * (c.speed / paper.speed - 1):+.1f} %) "
                       f"{verdict(c, rigid.flight)}")
        print(f"| {v0} | {paper.speed:.3f} | " + " | ".join(row) + " |", flush=True)


if __name__ == "__main__":
    main()
