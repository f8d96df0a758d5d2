"""The MuJoCo twin: the model generator (`model`), the `dm_env` runtime (`environment`),
the closed-loop run (`closed_loop`), the kinematic cross-check (`checks`) and the
seam-crossing harness (`seams`)."""

from lsan_mj.twin.closed_loop import run
from lsan_mj.twin.environment import (
    ConveyorTask,
    Tracker,
    TwinPhysics,
    check_scenario,
    make_environment,
    make_physics,
    n_sub_steps,
)

__all__ = ["ConveyorTask", "Tracker", "TwinPhysics", "check_scenario", "make_environment",
           "make_physics", "n_sub_steps", "run"]
