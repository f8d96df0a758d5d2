"""``[twin] sleep``: the task's side of MuJoCo's sleeping islands (docs/twin.md, "Sleeping
islands"; the model's side is `lsan_mj.twin.model.build`, which sets the flag and lets the
tips sleep).

MuJoCo wakes a tree with a non-zero velocity or applied force, not on a new ctrl, and
leaves a sleeping tree's contacts and equality rows out of the step; `Sleep` wakes the
trees whose command changes, keeps what a sleeping object touches, and lets
`lsan_mj.twin.environment.ConveyorTask` skip the physics while every tree sleeps.
"""

from __future__ import annotations

import mujoco
import numpy as np

from lsan_mj.twin.names import Addresses
from lsan_mj.twin.steplog import StepLog

__all__ = ["Sleep", "equality_rows"]

_EQ_ROWS = {mujoco.mjtEq.mjEQ_CONNECT: 3, mujoco.mjtEq.mjEQ_WELD: 6,
            mujoco.mjtEq.mjEQ_JOINT: 1, mujoco.mjtEq.mjEQ_TENDON: 1}


def equality_rows(m: mujoco.MjModel) -> int:
    """The equality rows (``d.ne``) of ``m`` with every tree awake: fewer while trees
    sleep, whose equalities MuJoCo leaves out of the solve."""
    m = getattr(m, "ptr", m)
    return sum(_EQ_ROWS.get(mujoco.mjtEq(t), 0)
               for t, on in zip(m.eq_type, m.eq_active0, strict=True) if on)


class Sleep:
    """The sleep state of one run: the actuators' slide DOFs a new command wakes, whether
    a wake is pending, and what each object touched when it fell asleep.

    Args:
      model: the run's compiled model (the sleep flag on).
      addresses: its `Addresses`.
      object_geoms: ``(N,)`` the objects' geom ids.
    """

    def __init__(self, model: mujoco.MjModel, addresses: Addresses,
                 object_geoms: np.ndarray):
        m = getattr(model, "ptr", model)
        self._ntree = m.ntree
        self.wake_dof = addresses.slide_dofs if m.nu else np.zeros(0, int)
        self.waking = False
        """A wake's force is on the slides until the next physics step (`woken`)."""
        self._trees = m.body_treeid[m.geom_bodyid[object_geoms]]
        self._touching = np.zeros(len(object_geoms), bool)

    def reset(self) -> None:
        self.waking = False
        self._touching[:] = False

    def command(self, d: mujoco.MjData, changed: np.ndarray) -> None:
        """Wake the sleeping trees whose command changed (``(A,)`` bool): -0.0 N on their
        slides, a force whose bytes are not zero (the test MuJoCo makes) and which adds
        nothing, so the woken step is the physics of a tree that never slept; `woken`
        clears it after that step."""
        if d.ntree_awake < self._ntree and changed.any():
            d.qfrc_applied[self.wake_dof[changed]] = -0.0
            self.waking = True

    def woken(self, d: mujoco.MjData) -> None:
        """After the first physics step since `command`: the wake's force off."""
        d.qfrc_applied[self.wake_dof] = 0.0
        self.waking = False

    def skip(self, log: StepLog, m: mujoco.MjModel, d: mujoco.MjData, nstep: int,
             force: np.ndarray) -> bool:
        """With every tree asleep and no wake pending, ``nstep`` steps only advance the
        time, one timestep at a time as ``mj_step`` does (a sleeping model still costs
        130 us a step, measured): ``log`` filled with the still state and True; else
        False, nothing done."""
        if not nstep or self.waking or d.ntree_awake:
            return False
        t = log._time
        t[:nstep] = np.add.accumulate(np.r_[d.time, np.full(nstep, m.opt.timestep)])[1:]
        d.time = t[nstep - 1]
        log._qpos[:nstep], log._force[:nstep], log._efc[:nstep] = d.qpos, force, 0.0
        log.k = nstep
        return True

    def touching(self, d: mujoco.MjData, touching: np.ndarray) -> np.ndarray:
        """``touching`` (``(N,)`` bool, from the contact list) with each sleeping object's
        as when it fell asleep: a sleeping tree's contacts are not made, and it has not
        moved since."""
        asleep = ~d.tree_awake[self._trees].astype(bool)
        touching[asleep] = self._touching[asleep]
        self._touching = touching
        return touching
