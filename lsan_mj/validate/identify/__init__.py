"""Identification of the twin's physical parameters from a run log, with `mujoco.sysid`.

``lsan identify LOG.csv SCENARIO``: the log (`lsan_mj.runlog`: time, commanded and
measured actuator heights, tracked object positions) is replayed open loop through the
twin's model of ``SCENARIO`` (its logged commands, held between rows, drive
``mujoco.rollout`` through `mujoco.sysid`'s residual functions), and `mujoco.sysid.optimize`
(MuJoCo's Levenberg-Marquardt: its finite differences one batch of rollouts in parallel;
a column already rolled out is taken from a cache) fits the parameters by nonlinear least
squares on the difference between the simulated and the logged signals, in stages:

1. ``time_constant`` (s, the actuators' first-order lag ``tau``) from the measured heights,
   on the model without its objects (6x cheaper; their weight on the actuators is
   taken into account at the end, stage 3: one Gauss-Newton step from the heights of
   stage 2's last rollout, no rollout of its own);
2. ``friction`` (the objects' Coulomb coefficient mu) and ``viscous_friction`` (the
   paper's ``b_f``, 1/s) from the tracked positions, with ``tau`` fixed at stage 1's value.
   A global stage comes first, one batch of rollouts: the scenario's values, those times
   each of `START_FACTORS`, and a direct estimate (`direct_estimate`: the paper's
   equation of motion with Coulomb friction, linear in mu and b_f, regressed on the
   log's own accelerations and slopes, no rollout); the least squares starts from the
   one that fits the log best. A parameter the log does not determine there (its
   interval wider than `HOLD_RATIO` times its value: boxes that mostly rest say little
   about b_f) is held at that start. The least squares stops at a step worth less than
   `STOP_CHI2`.

The replay runs at `REPLAY_TIMESTEP` (or the scenario's timestep if coarser): the cost is
the objects' contacts at every physics step (docs/identify.md, measured). The positions
are predicted as the tracker saw them: an engine's log (``step`` rows) through the
scenario's ``[tracker]`` (rate and delay, `lsan_mj.tracker.Tracker`), a bridge log
shifted by the tracker's delay.

Intervals (95 %) account for model mismatch: each is the larger of the residual-scaled
one (the noise level from the stage's own residuals, widened by Newey-West's factor for
residuals correlated in time) and a delete-one-segment
jackknife over `SEGMENTS` consecutive pieces of the log, linearized at the optimum (the
spread of the estimate when a piece of the log is left out; correlated residuals, the
signature of a model that does not fit the log, widen it), plus the Gauss-Newton step
still left where the least squares stopped. For mu and b_f the Jacobian is a central
difference over +/- the interval, and the replay's jitter is added (`_Fit.probe`: in the
default contact mode a box's contacts come and go with the parameters, so a rollout
jumps by 0.5-3 mm where b_f changes by 2 %; the second differences, moved through the
least squares), and the shift a rollout at the scenario's own timestep and solver
causes. A parameter the log does not
determine (a log without motion) has no interval: `Estimate.unidentifiable` says why.

Needs the ``mujoco[sysid]`` extra (scipy and friends); without it ``import mujoco.sysid``
succeeds but the module is empty, which `require_sysid` turns into one line.
"""

from __future__ import annotations

from lsan_mj.validate.identify.fit import (
    HOLD_RATIO,
    START_FACTORS,
    TAU_START,
    Estimate,
    Identification,
    identify,
    require_sysid,
)
from lsan_mj.validate.identify.intervals import SEGMENTS
from lsan_mj.validate.identify.log import (
    MAX_LOG_SECONDS,
    PARAMETERS,
    LogData,
    direct_estimate,
    read_log,
    synthetic_log,
    with_parameters,
)
from lsan_mj.validate.identify.replay import REPLAY_TIMESTEP

__all__ = ["LogData", "Estimate", "Identification", "read_log", "require_sysid", "identify",
           "direct_estimate", "with_parameters", "synthetic_log", "PARAMETERS", "TAU_START",
           "REPLAY_TIMESTEP", "SEGMENTS", "MAX_LOG_SECONDS", "HOLD_RATIO",
           "START_FACTORS"]
