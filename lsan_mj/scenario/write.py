"""A scenario written back: TOML tables (`to_dict`) and text (`to_toml`), every setting
that runs, defaults spelled out (``parse(to_toml(s)) == s``)."""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from lsan_mj.scenario.config import Scenario


def to_dict(scenario: Scenario) -> dict[str, dict[str, Any]]:
    """The scenario as TOML tables (plain lists, floats and strings), every key given:
    the positions that run (not ``count``/``seed``), the surface as columns and rows or
    as a mask. `parse` of it rebuilds an equal scenario."""
    lay = scenario.layout
    surface: dict[str, Any] = ({"columns": lay.n, "rows": lay.m} if lay.is_full
                               else {"mask": lay.to_text()})
    surface.update(cell=list(lay.cell_size), stroke=lay.stroke)

    def table(cfg) -> dict[str, Any]:
        out = {}
        for f in dataclasses.fields(cfg):
            v = getattr(cfg, f.name)
            if v is None:
                continue
            out[f.name] = list(v) if isinstance(v, tuple) else v
        return out

    objects = table(scenario.objects)
    objects["positions"] = np.asarray(scenario.objects.positions, float).tolist()
    run: dict[str, Any] = {"duration": scenario.duration}
    if scenario.max_step is not None:
        run["max_step"] = scenario.max_step
    return {
        "scenario": {"name": scenario.name},
        "surface": surface,
        "reference": {"cell": [scenario.reference[0] + 1, scenario.reference[1] + 1],
                      **({} if scenario.exit is None else {"exit": list(scenario.exit)})},
        "controller": table(scenario.controller),
        "objects": objects,
        **({} if scenario.feed is None else {"feed": scenario.feed.to_dict()}),
        "actuators": table(scenario.actuators),
        "physics": {"gravity": scenario.gravity},
        "run": run,
        "twin": table(scenario.twin),
        "tracker": table(scenario.tracker),
        "analytic": table(scenario.analytic),
    }

def to_toml(scenario: Scenario) -> str:
    """The scenario as TOML text (`to_dict`; written with tomli-w)."""
    import tomli_w

    return tomli_w.dumps(to_dict(scenario), multiline_strings=True)
