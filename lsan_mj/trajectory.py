"""Time series of one run, in a format shared by the engines and logged hardware runs.

Saved as ``.npz`` (numpy's zip of arrays) with these arrays; ``T`` samples at the
control instants, ``N`` objects, actuator grid ``(n+1, m+1)``:

=================  ==================  =====  ==========================================
key                shape               unit   meaning
=================  ==================  =====  ==========================================
``time``           ``(T,)``            s      sample times, from 0
``positions``      ``(T, N, 2)``       m      true object positions (x, y)
``velocities``     ``(T, N, 2)``       m/s    true object velocities; NaN where unknown
``observed``       ``(T, N, 2)``       m      positions the controller was given
``commands``       ``(T, n+1, m+1)``   m      actuator height commands, held until the
                                              next sample
``heights``        ``(T, n+1, m+1)``   m      actuator heights at the sample
``meta``           ``()`` str                 JSON: engine, scenario TOML text, layout
                                              mask, cell size, stroke, reference, ...
=================  ==================  =====  ==========================================

A hardware log writes the same keys (``positions = observed`` from the tracker,
``velocities`` NaN, ``heights`` from the actuators' feedback or the commands).
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path
from typing import Any

import numpy as np

from lsan_mj.io import atomic_open

__all__ = ["Trajectory", "RunResult"]

_ARRAYS = ("time", "positions", "velocities", "observed", "commands", "heights")


@dataclasses.dataclass(frozen=True)
class Trajectory:
    time: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray
    observed: np.ndarray
    commands: np.ndarray
    heights: np.ndarray
    meta: dict[str, Any] = dataclasses.field(default_factory=dict)

    def __post_init__(self):
        t = len(self.time)
        for key in _ARRAYS:
            if len(getattr(self, key)) != t:
                raise ValueError(f"trajectory {key} has {len(getattr(self, key))} samples, "
                                 f"time has {t}")

    def __len__(self) -> int:
        return len(self.time)

    def save(self, path: str | Path) -> None:
        """Write the trajectory as ``.npz``, atomically."""
        with atomic_open(path, "wb") as f:
            np.savez_compressed(f, meta=np.array(json.dumps(self.meta)),
                                **{k: getattr(self, k) for k in _ARRAYS})

    @classmethod
    def load(cls, path: str | Path) -> Trajectory:
        """Read a trajectory written by `save` (or by a hardware logger)."""
        with np.load(path, allow_pickle=False) as z:
            missing = [k for k in (*_ARRAYS, "meta") if k not in z.files]
            if missing:
                raise ValueError(f"{path}: not a trajectory file, missing {', '.join(missing)}")
            return cls(**{k: z[k] for k in _ARRAYS}, meta=json.loads(str(z["meta"])))


@dataclasses.dataclass
class RunResult:
    """One run of any engine: its sampled trajectory and the result-file fields."""

    trajectory: Trajectory
    summary: dict
