"""The MuJoCo twin as a dm_env environment, and its closed-loop run (issue 3, item 3)."""

from __future__ import annotations

import dataclasses

import dm_env
import numpy as np
import pytest

from lsan_mj import analytic, controllers, twin
from lsan_mj.errors import TwinDivergence
from lsan_mj.laws import Law
from lsan_mj.scenario import ScenarioError, load, parse

# A small surface for the contract tests: S(2,2) of 1 m cells, 0.1 m stroke.
SMALL = """
[surface]
columns = 2
rows = 2
cell = [1.0, 1.0]
stroke = 0.1
[reference]
cell = [1, 1]
[controller]
name = "wave"
period = 0.05
[objects]
positions = [[1.5, 1.5], [1.4, 0.6]]
shape = "box"
size = 0.05
viscous_friction = 1.0
[run]
duration = 0.5
"""

# A track S(4,1) of 1 m cells with the reference at its west end, C[1,1], and one object
# in each other cell, for the closed-loop cases (the three laws then differ: the funnel
# spreads the stroke over three columns, the distributed law over the occupied ones, the
# wave puts all of it under the farthest object). A 0.1 m stroke (a = 1: all of it along
# x) gives slopes of at most 0.1, and a viscous friction b = 1 /s keeps the sliding speed
# near (g / b) sin(theta) <= 1 m/s, so an object entering the flat reference cell stops
# within v / b <= 1 m, inside it. The actuators lag their commands by tau = 0.2 s (both
# engines model it): a tip stepping the full stroke then decelerates at most
# 0.1 m / tau^2 = 2.5 m/s^2 < g, so no object is thrown off its panel (an instant step
# would launch them, which the point-mass model cannot show).
TRACK = """
[surface]
columns = 4
rows = 1
cell = [1.0, 1.0]
stroke = 0.1
[reference]
cell = [1, 1]
[controller]
name = "{law}"
a = 1.0
period = 0.05
[objects]
positions = [[1.5, 0.5], [2.4, 0.3], [3.7, 0.6]]
shape = "box"
size = 0.05
viscous_friction = 1.0
friction = 0.0
[actuators]
time_constant = 0.2
[run]
duration = 12.0
"""
TRACK_TAU = 0.2  # s, [actuators] time_constant above


def _small(**tracker):
    sc = parse(SMALL)
    if tracker:
        sc = sc.replace(tracker=dataclasses.replace(sc.tracker, **tracker))
    return sc


def _tilt(sc) -> np.ndarray:
    """``(A,)`` a held plane falling from west to east: objects slide east (+x)."""
    lay = sc.layout
    ia = lay.actuators[:, 0]
    return lay.stroke * (1.0 - ia / lay.n)


def _open_loop(sc, steps):
    """Hold `_tilt`; returns control times, observations, and (t, xy) of every physics step."""
    env = twin.make_environment(sc.replace(duration=(steps + 1) * sc.controller.period))
    ts = env.reset()
    subs = [(env.physics.data.time, env.task.object_xyz(env.physics)[:, :2].copy())]
    env.task.on_steps = lambda log: subs.extend(zip(log.time, log.xy.copy(), strict=True))
    times, obs = [env.physics.data.time], [ts.observation["positions"]]
    action = _tilt(sc)
    for _ in range(steps):
        ts = env.step(action)
        times.append(env.physics.data.time)
        obs.append(ts.observation["positions"])
    return np.array(times), np.array(obs), subs


# -- dm_env contract --------------------------------------------------------------------


def test_specs_reset_step_and_time_limit():
    sc = _small()
    env = twin.make_environment(sc)
    lay = sc.layout
    a_spec = env.action_spec()
    assert a_spec.shape == (len(lay.actuators),)
    np.testing.assert_array_equal(a_spec.minimum, 0.0)
    np.testing.assert_array_equal(a_spec.maximum, lay.stroke)
    o_spec = env.observation_spec()
    assert set(o_spec) == {"positions", "heights"}
    assert o_spec["positions"].shape == (sc.n_objects, 2)
    assert o_spec["heights"].shape == (len(lay.actuators),)
    assert env.control_timestep() == pytest.approx(sc.controller.period, rel=1e-12)

    ts = env.reset()
    assert ts.step_type == dm_env.StepType.FIRST and ts.reward is None and ts.discount is None
    np.testing.assert_allclose(ts.observation["positions"], sc.objects.positions, atol=1e-9)
    steps = round(sc.duration / sc.controller.period)
    for k in range(steps):
        ts = env.step(a_spec.generate_value())
        for key, spec in o_spec.items():
            spec.validate(ts.observation[key])
        assert 0.0 <= ts.reward <= 1.0
        assert ts.discount == 1.0
        assert ts.last() == (k == steps - 1)  # truncated at the duration, discount 1
    assert env.physics.data.time == pytest.approx(sc.duration, abs=1e-9)
    assert env.step(a_spec.generate_value()).first()  # dm_env: the step after LAST resets


def test_wrong_action_shape_is_refused():
    env = twin.make_environment(_small())
    env.reset()
    with pytest.raises(ValueError, match="one height per layout.actuators"):
        env.step(np.zeros(3))
    # The (n+1, m+1) grid of a controllers.Command is accepted and masked.
    grid = np.full((3, 3), 0.05)
    env.step(grid)
    np.testing.assert_array_equal(env.physics.data.ctrl[env.task.addresses.actuators], 0.05)


def test_timestep_must_divide_the_period():
    sc = _small()
    sc = sc.replace(twin=dataclasses.replace(sc.twin, timestep=0.003))
    with pytest.raises(ScenarioError, match="whole multiple"):
        twin.make_environment(sc)


def test_reward_counts_objects_in_reference_and_all_lost_terminates():
    sc = _small()
    env = twin.make_environment(sc)
    env.reset()
    phys, task = env.physics, env.task
    ts = env.step(np.zeros(len(sc.layout.actuators)))
    assert ts.reward == 0.0  # both start outside C[1,1]
    # Put object 0 in the reference cell and object 1 far below and outside the surface.
    q = phys.data.qpos
    q[task._obj_q[0]] = [0.5, 0.5, task._z0[0] + 0.01]
    q[task._obj_q[1]] = [-3.0, 0.5, -5.0]
    phys.forward()
    ts = env.step(np.zeros(len(sc.layout.actuators)))
    assert ts.reward == 0.5 and ts.mid()
    q[task._obj_q[0]] = [-3.0, -3.0, -5.0]
    phys.forward()
    ts = env.step(np.zeros(len(sc.layout.actuators)))
    assert ts.last() and ts.discount == 0.0


# -- tracker ----------------------------------------------------------------------------


def _change_instants(times, obs):
    changed = np.any(obs[1:] != obs[:-1], axis=(1, 2))
    return times[1:][changed]


def test_tracker_rate_and_delay():
    rate, delay, steps = 7.0, 0.1, 30  # the prototype's 7 Hz camera; 1.5 s
    period, dt = _small().controller.period, _small().twin.timestep
    eps = 1e-9
    times, obs, subs = _open_loop(_small(rate=rate), steps)
    sub_t = np.array([t for t, _ in subs])
    # Frames are captured at the first physics step at or after k / rate ...
    captures = np.array([sub_t[np.argmax(sub_t >= k / rate - eps)]
                         for k in range(1, int(times[-1] * rate) + 1)])
    # ... and reach the controller at the first control instant after capture (+ delay).
    expected = np.ceil((captures - eps) / period) * period
    np.testing.assert_allclose(_change_instants(times, obs), expected, atol=eps)
    # What it sees is the true position at the capture instant, exactly.
    frames = {round(t / dt): xy for t, xy in subs}
    for t_c in captures:
        k = np.argmax(times >= t_c - eps)
        np.testing.assert_array_equal(obs[k], frames[round(t_c / dt)])

    times_d, obs_d, _ = _open_loop(_small(rate=rate, delay=delay), steps)
    expected_d = np.ceil((captures + delay - eps) / period) * period
    expected_d = expected_d[expected_d <= times_d[-1] + eps]
    np.testing.assert_allclose(_change_instants(times_d, obs_d), expected_d, atol=eps)
    # The same frames, later: the delayed view at t + delay is the prompt view's frame.
    lag = round(delay / period)
    pick = np.flatnonzero(np.isin(np.round(times / period), np.round(expected / period)))
    pick = pick[pick + lag < len(times_d)]
    shifted = np.searchsorted(np.round(times_d / period), np.round(expected_d / period))
    np.testing.assert_array_equal(obs_d[shifted[: len(pick)]], obs[pick])


def test_tracker_noise_has_configured_deviation():
    sigma, steps = 0.01, 40  # metres
    times, obs, subs = _open_loop(_small(noise=sigma, seed=3), steps)
    dt = _small().twin.timestep
    frames = {round(t / dt): xy for t, xy in subs}
    truth = np.array([frames[round(t / dt)] for t in times])
    err = (obs - truth).ravel()  # 41 samples x 2 objects x 2 axes = 164 draws
    # Sample std of 164 normal draws: relative standard error 1/sqrt(2*163) ~ 5.5%;
    # 20% is 3.6 standard errors.
    assert np.std(err) == pytest.approx(sigma, rel=0.2)
    assert abs(np.mean(err)) < 4 * sigma / np.sqrt(err.size)
    _, obs2, _ = _open_loop(_small(noise=sigma, seed=4), steps)
    assert not np.array_equal(obs, obs2)  # the noise has its own seed


# -- closed loop ------------------------------------------------------------------------


def test_same_seed_same_trajectory():
    sc = _small(rate=7.0, delay=0.05, noise=0.005, seed=1).replace(duration=1.0)
    a, b = twin.run(sc), twin.run(sc)
    for key in ("time", "positions", "velocities", "observed", "commands", "heights"):
        np.testing.assert_array_equal(getattr(a.trajectory, key), getattr(b.trajectory, key))
    assert a.summary["arrival_times"] == b.summary["arrival_times"]


@pytest.mark.parametrize("rate", [0.0, 7.0, 130.0])
def test_tracker_capture_steps_equals_capture_at_each_step(rate):
    # The twin hands the tracker a control step's physics steps at once (several frames
    # per block at 130 Hz, one every few blocks at 7 Hz): the same frames, times and noise
    # as one capture per step.
    from lsan_mj.scenario import TrackerConfig
    from lsan_mj.tracker import Tracker

    config = TrackerConfig(rate=rate, delay=0.02, noise=0.01, seed=3)
    one, block = (Tracker(config, period=0.05) for _ in range(2))
    xy = np.random.default_rng(2).normal(size=(400, 4, 2))
    times = 0.0025 * np.arange(1, 401)
    for t, p in zip(times, xy, strict=True):
        one.capture(t, p)
    for lo in range(0, 400, 20):
        block.capture_steps(times[lo:lo + 20], xy[lo:lo + 20])
    assert len(one._frames) == len(block._frames) >= 7  # 1 s: 7 frames at 7 Hz
    for (ta, fa), (tb, fb) in zip(one._frames, block._frames, strict=True):
        assert ta == tb
        np.testing.assert_array_equal(fa, fb)


def test_per_control_step_bookkeeping_equals_per_physics_step():
    # twin.run checks and samples once per control step (ConveyorTask.on_steps, a
    # StepLog); with an observer it does so at every physics step (on_substep). Same run,
    # bit for bit: arrivals, peaks, samples, the tracker's noisy frames.
    sc = parse(TRACK.format(law="wave")).replace(duration=5.0)  # all in at 4.58 s
    sc = sc.replace(tracker=dataclasses.replace(sc.tracker, rate=7.0, noise=0.005, seed=1))
    seen = []
    block, each = twin.run(sc), twin.run(sc, observer=lambda physics, t: seen.append(t))
    assert len(seen) == round(sc.duration / sc.twin.timestep) + 1
    for key in ("time", "positions", "velocities", "observed", "commands", "heights"):
        np.testing.assert_array_equal(getattr(block.trajectory, key),
                                      getattr(each.trajectory, key))
    for key in ("arrival_times", "converged_at", "first_all_inside", "peak_actuator_force",
                "max_constraint_residual"):
        assert block.summary[key] == each.summary[key], key
    assert block.summary["first_all_inside"] is not None


@pytest.mark.parametrize("law", ["funnel", "distributed", "wave"])
def test_closed_loop_delivers_and_agrees_with_analytic(law):
    sc = parse(TRACK.format(law=law))
    res = twin.run(sc)
    s = res.summary
    assert s["engine"] == "mujoco" and s["controller"] == law
    assert s["converged_at"] is not None, s["arrival_times"]
    assert s["objects_lost"] == 0 and s["warnings"] == {}
    ref = analytic.run(sc).summary["converged_at"]
    # The twin starts from its flat home pose and its actuators reach the first command
    # through the lag tau, while the analytic engine starts its lagging actuators at the
    # first command; a first-order lag delays the time integral of the tilt by exactly tau,
    # so the twin arrives tau later. The rest, 0.1 s (two control periods) plus 1% of the
    # run, covers the servo's inner loop (5 timesteps), contact settling and the
    # seams (measured: 0.05-0.06 s on all three laws).
    assert s["converged_at"] == pytest.approx(ref + TRACK_TAU, abs=0.1 + 0.01 * ref)
    # Every sample recorded, at the control instants.
    assert len(res.trajectory) == round(sc.duration / sc.controller.period) + 1
    np.testing.assert_allclose(np.diff(res.trajectory.time), sc.controller.period, atol=1e-9)


@pytest.mark.parametrize("law", ["funnel", "distributed", "wave"])
def test_halving_the_timestep_moves_arrivals_by_under_2_percent(law):
    # The accuracy criterion of issue 3, item 6, at the timestep the benchmark and the
    # paper_s56_twin scenario use.
    sc = parse(TRACK.format(law=law))
    dt = load("paper_s56_twin").twin.timestep
    sc = sc.replace(twin=dataclasses.replace(sc.twin, timestep=dt))
    fine = sc.replace(twin=dataclasses.replace(sc.twin, timestep=dt / 2))
    a = np.array(twin.run(sc).summary["arrival_times"], float)
    b = np.array(twin.run(fine).summary["arrival_times"], float)
    np.testing.assert_allclose(a, b, rtol=0.02)


def test_divergence_raises_with_partial_data():
    sc = _small().replace(duration=1.0)
    law, calls = controllers.make(sc), []

    def command(positions):
        calls.append(1)
        out = law(positions)
        if len(calls) > 10:  # from the 11th control instant on: NaN heights
            return dataclasses.replace(out, heights=np.full_like(out.heights, np.nan))
        return out

    # A prepared Law goes to the engine unchecked (lsan_mj.laws.Checked would stop the NaN
    # first, see tests/test_api.py): here the twin's own divergence check is under test.
    with pytest.raises(TwinDivergence) as info:
        twin.run(sc, controller=Law(command, "poisoned"))
    e = info.value
    assert "\n" not in str(e) and "mjWARN_BADCTRL" in str(e)
    assert len(e.trajectory) == 11  # the samples before the bad command
    assert e.time == pytest.approx(0.5 + sc.twin.timestep, abs=1e-9)
    assert e.summary["diverged"] == str(e)
    assert len(e.summary["arrival_times"]) == sc.n_objects
