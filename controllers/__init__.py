"""Control laws of the paper, pure numpy, vectorized over a leading batch axis.

Every law maps object positions ``(B, N, 2)`` (metres) to a `Command`: the per-column
drops ``DZ1`` ``(B, n)``, the per-row drops ``DZ2`` ``(B, m)`` and the actuator heights
``(B, n+1, m+1)`` (metres) from the length update law: the `Controller` protocol. The
same code drives the analytic engine, the MuJoCo twin and the hardware.
"""

from controllers.command import Command
from controllers.controller import Controller
from controllers.distributed import Distributed
from controllers.funnel import Funnel
from controllers.single_cell import SingleCell
from controllers.wave import Wave

__all__ = ["Command", "Controller", "Distributed", "Funnel", "SingleCell", "Wave", "make", "LAWS"]

LAWS = {"funnel": Funnel, "distributed": Distributed, "wave": Wave, "single-cell": SingleCell}


def make(scenario) -> Controller:
    """The controller a scenario asks for (`lsan_mj.scenario.Scenario`)."""
    c = scenario.controller
    if c.name == "single-cell":
        return SingleCell.from_layout(
            scenario.layout, target=c.target, gain=c.gain, saturation=c.saturation
        )
    return LAWS[c.name](layout=scenario.layout, reference=scenario.reference, a=c.a, b=c.b)
