"""The batched closed loop (issue 15, item 2): runs of one model stepped as one
`mujoco.batch.Batch` give what the per-run loop gives, bit for bit (but the wall time), on
the paths the sweeps take: seeds and friction levels, several laws and a user's law, a
feed with an exit, a run that diverges."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from feed_scenario import FEED

from lsan_mj import scenario as sc
from lsan_mj import twin
from lsan_mj.errors import TwinDivergence
from lsan_mj.scenario import TrackerConfig
from lsan_mj.twin.batch_loop import run_batch
from lsan_mj.validate import matrix

_FIELDS = ("time", "positions", "velocities", "observed", "commands", "heights")
OWN = str(Path(__file__).resolve().parents[1] / "examples" / "own_controller.py") + ":Incline"


def _same(a, b, path="summary"):
    """Equal JSON-like values, NaN equal to NaN, floats bit for bit."""
    if isinstance(a, dict):
        assert a.keys() == b.keys(), path
        for k in a:
            if k != "wall_time":
                _same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list | tuple):
        assert len(a) == len(b), path
        for x, y in zip(a, b, strict=True):
            _same(x, y, path)
    elif isinstance(a, float) and a != a:
        assert b != b, (path, a, b)
    else:
        assert a == b, (path, a, b)


def _assert_equal(single, batched):
    _same(single.summary, batched.summary)
    for f in _FIELDS:
        np.testing.assert_array_equal(getattr(single.trajectory, f),
                                      getattr(batched.trajectory, f), err_msg=f)
    meta = [{k: v for k, v in r.trajectory.meta.items() if k != "summary"}  # compared above
            for r in (single, batched)]
    assert meta[0] == meta[1]


def test_a_patched_model_is_the_model_built_for_its_scenario():
    # One compilation serves the runs that differ in start positions, friction and the
    # control law (batch_loop.patch): field for field the model build_model compiles for
    # each.
    import copy

    from lsan_mj.twin.batch_loop import patch
    from lsan_mj.twin.model import build_model

    s0 = sc.load("prototype_t").with_contact("friction")
    first = matrix._point_scenario(s0, {"engine": "mujoco", "law": "wave", "mu": 0.1, "seed": 0})
    base = build_model(first)
    for p in ({"law": "funnel", "mu": 0.3, "seed": 3}, {"law": "wave", "mu": 0.1, "seed": 1},
              {"law": "wave", "mu": 0.3, "seed": 2, "period": 0.18, "a": 0.3, "b": 0.7}):
        s = matrix._point_scenario(s0, {"engine": "mujoco", "law": p["law"], "mu": p["mu"],
                                        "seed": p["seed"]})
        s = s.with_controller(**{k: p[k] for k in ("period", "a", "b") if k in p})
        built, patched = build_model(s), patch(copy.copy(base), s)
        assert not np.array_equal(built.key_qpos, base.key_qpos)  # a change to patch
        for f in dir(built):
            a = getattr(built, f)
            if isinstance(a, np.ndarray) and f != "light_poscom0":  # rendering only
                np.testing.assert_array_equal(getattr(patched, f), a, err_msg=f)
        for group in ("opt", "stat"):
            for f in dir(getattr(built, group)):
                a = getattr(getattr(built, group), f)
                if not f.startswith("_") and not callable(a):
                    np.testing.assert_array_equal(getattr(getattr(patched, group), f), a)


def test_seeds_mus_and_laws_in_one_batch_equal_the_per_run_loop():
    s0 = sc.load("prototype_t").with_contact("friction").replace(duration=1.0)
    points = [{"engine": "mujoco", "law": law, "mu": mu, "seed": seed}
              for law, mu, seed in (("wave", 0.1, 0), ("wave", 0.3, 1), ("funnel", 0.1, 1),
                                    ("funnel", 0.3, 0), ("wave", 0.1, 2))]
    runs = [matrix._point_scenario(s0, p) for p in points]
    controllers = [None] * len(runs) + [OWN, None]
    runs.append(runs[0])
    # A camera between the control instants (7 Hz against 11.1 Hz control), late, noisy.
    runs.append(runs[1].replace(tracker=TrackerConfig(rate=7.0, delay=0.05, noise=1e-3,
                                                      seed=3)))
    batched = run_batch(runs, controllers=controllers, nthread=2)
    for s, c, r in zip(runs, controllers, batched, strict=True):
        _assert_equal(twin.run(s, controller=c), r)


def test_a_feed_with_an_exit_in_one_batch_equals_the_per_run_loop():
    # Objects go on at the inlets, leave through the exit and are parked: the task edits
    # each run's own model (contacts off), which the batch steps it on.
    s = sc.parse(FEED.format(rate=2.0, inlets="[[0.45, 0.2], [0.45, 0.4]]", until=2.0,
                             duration=2.0))  # inlets in the reference cell, before its exit
    runs = [s, s.with_controller(name="funnel")]
    batched = run_batch(runs)
    delivered = 0
    for run, r in zip(runs, batched, strict=True):
        single = twin.run(run)
        _assert_equal(single, r)
        delivered += single.summary["delivered"]
    assert delivered > 0  # the exit path ran


def test_a_divergence_ends_its_run_only(monkeypatch):
    # The twin's own scenarios do not diverge, so one is made to: from t = 0.2 s the task
    # writes NaN into an object's qvel with each action in the runs at mu 0.25 (the same
    # code in both loops); MuJoCo warns at the next step and resets that run's state. The
    # batch's block in which it warns is one `Batch.rollout`, put back and stepped again
    # one step at a time (batch_loop._BatchLoop._rollout) to find that step.
    from lsan_mj.twin.environment import ConveyorTask

    before_step = ConveyorTask.before_step

    def poisoned(self, action, physics):
        before_step(self, action, physics)
        if self.scenario.objects.friction == 0.25 and physics.data.time >= 0.2:
            physics.data.qvel[self._obj_v[0, 0]] = np.nan

    monkeypatch.setattr(ConveyorTask, "before_step", poisoned)
    s = sc.load("prototype_t").with_contact("friction").replace(duration=0.5)
    bad = s.with_objects(friction=0.25)
    with pytest.raises(TwinDivergence) as single:
        twin.run(bad)
    assert "MuJoCo warning mjWARN_BADQVEL" in str(single.value)
    diverged, good = run_batch([bad, s])
    assert isinstance(diverged, TwinDivergence)
    assert str(diverged) == str(single.value) and diverged.time == single.value.time
    _same(single.value.summary, diverged.summary)
    for f in _FIELDS:
        np.testing.assert_array_equal(getattr(single.value.trajectory, f),
                                      getattr(diverged.trajectory, f), err_msg=f)
    _assert_equal(twin.run(s), good)  # the run beside it went on to its end
