"""One home for every default: a scenario that names nothing gets the dataclasses' defaults."""

import dataclasses

from lsan_mj.layout import Layout
from lsan_mj.scenario import (
    ActuatorConfig,
    AnalyticConfig,
    ControllerConfig,
    ObjectsConfig,
    Scenario,
    TrackerConfig,
    TwinConfig,
    parse,
)


def test_an_empty_scenario_takes_the_dataclass_defaults():
    sc = parse("[surface]\ncolumns = 2\nrows = 2\n[reference]\ncell = [1, 1]\n")
    assert sc.actuators == ActuatorConfig()
    assert sc.tracker == TrackerConfig()
    assert sc.analytic == AnalyticConfig()
    assert (sc.twin.contact, sc.twin.timestep, sc.twin.wall_restitution,
            sc.twin.wall_height) == (TwinConfig().contact, TwinConfig().timestep,
                                     TwinConfig().wall_restitution, TwinConfig().wall_height)
    c = ControllerConfig()
    assert (sc.controller.name, sc.controller.period) == (c.name, c.period)
    for f in dataclasses.fields(ObjectsConfig):
        if f.name != "positions":
            assert getattr(sc.objects, f.name) == f.default, f.name
    fields = {f.name: f.default for f in dataclasses.fields(Scenario)}
    assert (sc.gravity, sc.duration, sc.max_step) == (
        fields["gravity"], fields["duration"], fields["max_step"])
    defaults = {f.name: f.default for f in dataclasses.fields(Layout)}
    assert (sc.layout.cell_size, sc.layout.stroke) == (defaults["cell_size"], defaults["stroke"])
