"""``[twin] sleep``: MuJoCo's sleeping islands in the twin (docs/twin.md "Sleeping islands").

The surface's trees may sleep with the objects once everything is still; a new command
wakes them (`lsan_mj.twin.sleep.Sleep.command`), and while every tree sleeps the twin only
advances the time. Checked here: nothing changes while anything moves (bit for bit), a step of a
sleeping model only advances the time, a woken surface continues the same physics, the
closed loop and the stall detector give the same answers, and bad settings are refused.
"""

from __future__ import annotations

import copy
import dataclasses

import mujoco
import numpy as np
import pytest

from lsan_mj import stall, twin
from lsan_mj.scenario import ScenarioError, parse
from lsan_mj.twin import model as mdl

# Three 1 m cells, the reference at the west end, three spheres (r 5 cm, mu 0.1) rolling in
# under the wave law. rolling_friction 0.01 stops them on the cells the servos' sag tilts
# (by up to 0.1 mm over a cell): measured, all still from 7.2 s (at 0.001 they creep on at
# 4.4 mm/s, the default contact's soft rolling constraint; docs/twin.md).
TRACK = """
[surface]
columns = 3
rows = 1
cell = [1.0, 1.0]
stroke = 0.1
[reference]
cell = [1, 1]
[controller]
name = "wave"
a = 1.0
period = 0.05
[objects]
positions = [[1.5, 0.5], [2.4, 0.3], [2.6, 0.7]]
shape = "sphere"
size = 0.05
friction = 0.1
viscous_friction = 1.0
[actuators]
time_constant = 0.2
[twin]
timestep = 0.0025
rolling_friction = 0.01
sleep = {sleep}
[run]
duration = {duration}
"""


def _track(sleep: bool, duration: float):
    return parse(TRACK.format(sleep=str(sleep).lower(), duration=duration))


def _held(sc, steps: int, action: np.ndarray):
    """The environment of ``sc`` after ``steps`` control steps holding ``action``."""
    env = twin.make_environment(sc)
    env.reset()
    for _ in range(steps):
        env.step(action)
    return env


def _tilt(sc) -> np.ndarray:
    """``(A,)``: the surface falling from east to west, the stroke at the east edge."""
    ia = sc.layout.actuators[:, 0]
    return sc.layout.stroke * ia / sc.layout.n


def test_sleep_changes_nothing_while_anything_moves():
    # 4 s: the spheres roll until 7 s; every tree is awake, so no step differs.
    a, b = (twin.run(_track(s, 4.0)) for s in (True, False))
    for key in ("positions", "velocities", "heights", "commands"):
        np.testing.assert_array_equal(getattr(a.trajectory, key), getattr(b.trajectory, key))
    for key in ("arrival_times", "converged_at", "peak_actuator_force",
                "max_constraint_residual"):
        assert a.summary[key] == b.summary[key], key


def test_a_step_of_a_sleeping_model_only_advances_the_time():
    sc = _track(True, 10.0)
    level = np.zeros(len(sc.layout.actuators))
    env = _held(sc, 40, level)  # 2 s on the level surface: every tree asleep
    m, d = env.physics.model.ptr, env.physics.data.ptr
    assert m.ntree > 0 and d.ntree_awake == 0
    ref = copy.copy(d)
    mujoco.mj_step(m, ref, twin.n_sub_steps(sc))  # what MuJoCo itself makes of it
    env.step(level)  # the twin's: no mj_step while all sleep
    assert d.ntree_awake == 0
    assert d.time == ref.time  # the same sum of timesteps, bit for bit
    for field in ("qpos", "qvel", "act", "ctrl", "actuator_force", "qfrc_applied"):
        np.testing.assert_array_equal(getattr(d, field), getattr(ref, field), err_msg=field)


def test_a_new_command_wakes_the_surface_and_continues_the_same_physics():
    # Level for 2 s (asleep with sleep), then tilted for 2 s: the spheres roll west.
    runs = {}
    for sleep in (True, False):
        sc = _track(sleep, 10.0)
        env = _held(sc, 40, np.zeros(len(sc.layout.actuators)))
        d = env.physics.data.ptr
        assert (d.ntree_awake == 0) == sleep
        start = env.task.object_xyz(env.physics)[:, :2].copy()
        env.step(_tilt(sc))
        assert d.ntree_awake == env.physics.model.ptr.ntree  # the command woke them
        # The wake's -0.0 N is cleared (-0.0 == 0, so its sign bit is what tells).
        assert not np.signbit(d.qfrc_applied).any()
        for _ in range(39):
            env.step(_tilt(sc))
        runs[sleep] = start, env.task.object_xyz(env.physics)[:, :2].copy()
    (start_s, end_s), (start_a, end_a) = runs[True], runs[False]
    assert (np.linalg.norm(end_a - start_a, axis=1) > 0.1).all()  # they rolled
    # Sleep zeroes velocities under MuJoCo's sleep_tolerance (1 mm/s): during the level
    # hold the awake run's spheres creep on, so the two part by the creep's distance
    # (measured 0.71 mm at the switch), and no more as they roll 0.17 m (0.85 mm after).
    np.testing.assert_allclose(start_s, start_a, atol=1e-3)
    np.testing.assert_allclose(end_s, end_a, atol=1e-3)


def test_the_closed_loop_and_the_stall_detector_agree_with_and_without_sleep():
    a, b = (twin.run(_track(s, 12.0)) for s in (True, False))
    assert a.summary["arrival_times"] == b.summary["arrival_times"]  # all in before rest
    # A sleeping object's contacts are not made: it still counts on the surface.
    assert a.summary["airborne"] == b.summary["airborne"] == []
    assert a.summary["alerts"] == b.summary["alerts"]
    assert a.summary["converged_at"] == b.summary["converged_at"] is not None
    # With sleep every object is exactly still once the model sleeps (7.2 s, measured).
    t = a.trajectory.time
    moving = np.linalg.norm(a.trajectory.velocities, axis=-1).max(1) > 0
    asleep = t[np.flatnonzero(moving)[-1] + 1]
    assert asleep < 9.0
    # Awake, they creep on below MuJoCo's sleep_tolerance (1 mm/s; measured 0.7 mm/s):
    # at most that times the time asleep apart.
    tol = mdl.build_model(_track(True, 1.0)).opt.sleep_tolerance * (t[-1] - asleep)
    np.testing.assert_allclose(a.trajectory.positions[-1], b.trajectory.positions[-1],
                               atol=tol)


def test_the_stall_detector_finds_the_same_stalls_with_and_without_sleep():
    # Boxes at mu 0.5 on the wave's slopes of at most 0.1 stay put outside the reference
    # cell: with sleep the model sleeps from 1.25 s (measured); awake, the boxes creep at
    # 0.8 mm/s, under the detector's rest speed (twice the creep floor, 1.7 mm/s).
    text = (TRACK.replace('shape = "sphere"', 'shape = "box"')
            .replace("friction = 0.1", "friction = 0.5"))
    found = {}
    for sleep in (True, False):
        sc = parse(text.format(sleep=str(sleep).lower(), duration=8.0))
        found[sleep] = stall.stalls_of(twin.run(sc), sc, stall_time=3.0)
    assert [s.object for s in found[True]] == [s.object for s in found[False]] == [0, 1, 2]
    for a, b in zip(found[True], found[False], strict=True):
        assert a.cell == b.cell and a.start == pytest.approx(b.start, abs=0.1)


def test_sleep_on_the_kinematic_surface_is_one_clear_line():
    with pytest.raises(ScenarioError, match=r"\[twin\] sleep = true: false with surface = "
                       "'kinematic'"):
        parse(TRACK.format(sleep="true", duration=1.0).replace(
            "[twin]", "[twin]\nsurface = \"kinematic\""))
    with pytest.raises(ScenarioError, match=r"\[twin\] sleep = 1: must be true or false"):
        parse(TRACK.format(sleep="1", duration=1.0))


def test_sleep_needs_the_shoe_corners():
    with pytest.raises(ValueError, match="corners='rod' cannot sleep"):
        mdl.build_spec(_track(True, 1.0), corners="rod")


def test_rolling_friction_sets_condim_6_and_the_lengths():
    sc = _track(False, 1.0)
    m = mdl.build_model(sc)
    g = m.geom("obj_0")
    assert g.condim[0] == 6
    np.testing.assert_allclose(g.friction, [0.1, 0.01 * 0.05, 0.01 * 0.05])
    off = sc.replace(twin=dataclasses.replace(sc.twin, rolling_friction=0.0))
    assert mdl.build_model(off).geom("obj_0").condim[0] == 3
    # A frictionless contact transmits no torque: no rolling friction either.
    smooth = sc.replace(objects=dataclasses.replace(sc.objects, friction=0.0))
    assert mdl.build_model(smooth).geom("obj_0").condim[0] == 3


def test_a_fed_object_wakes_the_sleeping_surface():
    # One sphere fed at 0 s and one at 8 s: the first is in at 3.3 s and the model asleep
    # before the second lands; its contact wakes the panel it lands on, the new command
    # the rest, and it arrives as on a twin that never slept.
    text = TRACK.replace("positions = [[1.5, 0.5], [2.4, 0.3], [2.6, 0.7]]", "count = 0")
    text = text.replace("[actuators]", "[feed]\nrate = 0.125\ninlets = [[2.5, 0.5]]\n"
                        "until = 9.0\n[actuators]")
    a, b = (twin.run(parse(text.format(sleep=str(s).lower(), duration=16.0)))
            for s in (True, False))
    tr = a.trajectory
    v = np.linalg.norm(tr.velocities[:, 0], axis=-1)
    assert (v[(tr.time > 7.5) & (tr.time < 8.0)] == 0).all()  # asleep before the feed
    assert a.summary["spawn_times"] == b.summary["spawn_times"]
    # Measured: the same arrival times; one control period for the creep the awake run
    # keeps below 1 mm/s.
    np.testing.assert_allclose(a.summary["arrival_times"], b.summary["arrival_times"],
                               atol=0.05)


def test_a_sleeping_run_in_a_batch_is_one_clear_error():
    from lsan_mj.twin.batch_loop import run_batch

    with pytest.raises(ScenarioError, match=r"\[twin\] sleep = true .*batched closed loop"):
        run_batch([_track(True, 1.0), _track(True, 1.0)])
