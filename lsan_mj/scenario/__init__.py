"""Scenario files: a human-written TOML description of one run.

Every key, its unit, default and source is listed in `SCHEMA` (`schema`) and documented in
the README ("Scenario format"). `parse` validates everything up front and raises
`ScenarioError` with one line naming the key, the value and what is allowed.

Modules: `config` (the frozen dataclasses of each section, their defaults and sources),
`schema` (keys, bounds, checkers, validation), `load` (`load`, `parse`, `override`,
`builtin_names`), `placement` (`random_positions`), `write` (`to_dict`, `to_toml`). The
built-in scenarios are TOML files in `lsan_mj/scenarios/`.
"""

from lsan_mj.scenario.config import (
    CONTACT_MODES,
    CONTROLLERS,
    FRICTION_MODELS,
    OBJECT_SHAPES,
    START_STATES,
    SURFACES,
    ActuatorConfig,
    AnalyticConfig,
    ControllerConfig,
    FeedConfig,
    ObjectsConfig,
    Scenario,
    ScenarioError,
    TrackerConfig,
    TwinConfig,
)
from lsan_mj.scenario.load import BUILTIN, builtin_names, load, override, parse
from lsan_mj.scenario.placement import PLACEMENT_DENSITY, PLACEMENT_TRIES, random_positions
from lsan_mj.scenario.schema import SCHEMA

__all__ = [
    "ScenarioError",
    "Scenario",
    "ControllerConfig",
    "FeedConfig",
    "ObjectsConfig",
    "ActuatorConfig",
    "TwinConfig",
    "CONTACT_MODES",
    "SURFACES",
    "TrackerConfig",
    "AnalyticConfig",
    "FRICTION_MODELS",
    "CONTROLLERS",
    "OBJECT_SHAPES",
    "START_STATES",
    "load",
    "parse",
    "override",
    "builtin_names",
    "random_positions",
    "BUILTIN",
    "SCHEMA",
    "PLACEMENT_TRIES",
    "PLACEMENT_DENSITY",
]
