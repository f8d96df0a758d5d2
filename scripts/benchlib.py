"""The figures every benchmark reports, and how `scripts/bench.py` prints them.

A benchmark script under ``scripts/`` exposes ``figures(quick: bool = False) ->
list[Figure]``: each figure one measured number beside its goal, taken in one run (the
machines are noisy and shared, so the goals are mostly ratios measured in the same run).
``quick`` shortens the measurement (fewer repeats, shorter runs) for a smoke run.
"""
from __future__ import annotations

import dataclasses
import os


@dataclasses.dataclass(frozen=True)
class Figure:
    """One measured figure and its goal.

    Attributes:
      what: what was measured, in words (the surface, the engine, the setting).
      value: the measured number.
      unit: its unit ("x" for a ratio, "steps/s", "us", "s per video s", ...).
      goal: the number it must reach, or None where there is none (context figures).
      higher_is_better: True when ``value >= goal`` meets it, False when ``value <= goal``.
      note: how it was measured (repeats, the baseline of a ratio), shown after the figure.
    """

    what: str
    value: float
    unit: str
    goal: float | None = None
    higher_is_better: bool = True
    note: str = ""

    @property
    def met(self) -> bool | None:
        if self.goal is None:
            return None
        met = self.value >= self.goal if self.higher_is_better else self.value <= self.goal
        return bool(met)  # a numpy bool is not `False` to bench.py's count

    def row(self) -> str:
        sign = ">=" if self.higher_is_better else "<="
        goal = "" if self.goal is None else f"{sign} {self.goal:g}"
        verdict = {None: "", True: "met", False: "NOT met"}[self.met]
        ratio = ""
        if self.goal:
            r = self.value / self.goal if self.higher_is_better else self.goal / self.value
            ratio = f"{r:.2f} of goal"
        cells = [self.what, f"{self.value:,.4g} {self.unit}", goal, ratio, verdict, self.note]
        return "| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |"


def load() -> str:
    """The machine's load average over 1, 5 and 15 minutes and its core count, in words."""
    one, five, fifteen = os.getloadavg()
    return f"load average {one:.2f} / {five:.2f} / {fifteen:.2f} on {os.cpu_count()} cores"


def table(figures: list[Figure]) -> str:
    """The figures as a Markdown table (the README's and docs/benchmarks.md's form)."""
    head = "| what | measured | goal | ratio | | how |\n| --- | --- | --- | --- | --- | --- |"
    return "\n".join([head, *(f.row() for f in figures)])
