"""The MuJoCo model of a surface, generated with `mujoco.MjSpec`: parameters (pure numpy,
`params`), the actuated surface (`surface`), walls (`walls`), objects (`objects`), the
kinematic surface (`kinematic`, its tips' servos in numpy: `tip_servos`) and the assembly
(`build`, which documents every element's name)."""

from lsan_mj.twin.model.build import build_model, build_spec, to_xml
from lsan_mj.twin.model.kinematic import KinematicSurface, is_kinematic
from lsan_mj.twin.model.params import *  # noqa: F403

__all__ = ["build_spec", "build_model", "to_xml", "KinematicSurface", "is_kinematic"]
