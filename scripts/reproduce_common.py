"""Constants and helpers shared by ``reproduce_paper.py`` (the study), ``reproduce_figures.py``
and ``reproduce_report.py``: one place the three import, so none imports another in a cycle.
"""

from __future__ import annotations

import math

import numpy as np

from lsan_mj import controllers
from lsan_mj import scenario as scenario_mod

LAWS = ("funnel", "distributed", "wave")
LAW_CLASSES = {"funnel": controllers.Funnel, "distributed": controllers.Distributed,
               "wave": controllers.Wave}
LAW_COLORS = {"funnel": "tab:gray", "distributed": "tab:blue", "wave": "tab:red"}
# Paper, Section "Numerical Simulations": "The wave algorithm takes approximately 70 sec,
# the distributed algorithm 130 sec, and the baseline funnel takes 200 sec to converge."
PAPER = {"wave": 70.0, "distributed": 130.0, "funnel": 200.0}

# Paper, Section "Numerical Simulations" (S(5,6)) and docs/paper.md.
B_F = 0.1  # 1/s, viscous friction b_f
G_SI = 9.81  # m/s^2
CM = 100.0  # length units per metre in the cm reading
DURATION = 600.0  # s
PERIOD = 0.05  # s, ours (not in the paper)
SPLIT = 0.5  # a, ours (not in the paper); b = 1 - a on S(5,6)

READINGS = {
    # name: (length scale, gravity in that length unit per s^2, label)
    "si": (1.0, G_SI, "as stated, SI: W = L = 2 m, l = 1 m, g = 9.81 m/s^2"),
    "cm": (CM, G_SI, "cm reading: W = L = 200, l = 100, g = 9.81 (i.e. 9.81 cm/s^2)"),
}

# Sweeps (S(5,6), 20 seeds). Pi = g / (b^2 W) with b = 0.1 1/s, W = 2 m: g = Pi b^2 W.
# Pi = 490.5 is the SI main run, reused; Pi = 4.905 is the cm reading in metres, rerun
# as a check of the scaling argument.
PI_SI = 490.5
PI_GRID = (2.4525, 3.5, 4.905, 7.0, 9.81, 24.525, 49.05, 98.1, 245.25, PI_SI)
PERIOD_GRID = (0.02, 0.05, 0.1, 0.2, 0.5, 1.0)
SPLIT_GRID = (0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8)

NC_Y = 580.0  # s, where the sweep plot marks a median that never converged
CLOSE = 0.15  # paper_distance below which we call the medians "close" to 70 / 130 / 200 s
FIG_STRIDE = 5  # plot every 5th control sample of the S(5,6) runs (0.25 s)


def base_scenario(name: str) -> scenario_mod.Scenario:
    return scenario_mod.load(name)



def ordered_like_paper(table: dict) -> bool:
    """wave < distributed < funnel in median converged_at (the paper's ordering)."""
    m = [table[law]["median"] for law in ("wave", "distributed", "funnel")]
    if any(x is None for x in m):
        return False
    return m[0] < m[1] < m[2]


def paper_distance(table: dict) -> float | None:
    """RMS of log(median / paper) over the three laws (0 = the paper's numbers)."""
    m = [table[law]["median"] for law in LAWS]
    if any(x is None for x in m):
        return None
    return float(np.sqrt(np.mean([math.log(table[law]["median"] / PAPER[law]) ** 2
                                  for law in LAWS])))


# --------------------------------------------------------------------------------------
