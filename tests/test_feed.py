"""Continuous feed: the [feed] keys and their bad values, exact spawn instants in the
analytic engine, the twin's pool of parked bodies (one model, no rebuild), the count
conservation spawned = delivered + on surface + lost, and the feed's result keys."""

import dataclasses
import subprocess
import sys

import numpy as np
import pytest
from feed_scenario import FEED

from lsan_mj import analytic, kinematics
from lsan_mj import scenario as sc
from lsan_mj.closed_form import kernels as _kernels
from lsan_mj.feed import feed_summary, on_surface_counts, schedule
from lsan_mj.layout import Layout


def _scenario(rate=1.0, inlets="[[0.15, 0.75], [0.75, 0.75]]", until=4.0, duration=8.0):
    return sc.parse(FEED.format(rate=rate, inlets=inlets, until=until, duration=duration))


class _Tilt:
    """A held command: every column drops ``dz`` along x (a constant plane)."""

    def __init__(self, layout, dz):
        self.h = np.zeros((1, layout.n + 1, layout.m + 1))
        self.h[0] = dz * np.arange(layout.n + 1)[::-1, None]

    def __call__(self, positions):
        class C:
            heights = np.broadcast_to(self.h, (len(positions),) + self.h.shape[1:])
        return C


def test_the_analytic_engine_puts_a_fed_object_in_at_its_exact_time():
    # One tilted plane, no walls reached: x(t) = x0 + a E2(t - t_s) from the spawn time
    # t_s = 0.123 s, between two control instants (0.05 s), to rounding.
    lay = Layout.grid(3, 1, cell_size=(1.0, 1.0), stroke=0.1)
    law = _Tilt(lay, 0.01)
    ts, b = 0.123, 0.1
    out = analytic.simulate(lay, law, np.array([[[0.3, 0.5], [0.3, 0.5]]]), reference=(2, 0),
                            duration=0.5, period=0.05, viscous_friction=b,
                            spawn_times=np.array([0.0, ts]))
    theta, phi = kinematics.tilt(np.full((1, 3), 0.01), np.zeros((1, 1)), lay.cell_size)
    a = kinematics.eom(theta, phi, gravity=9.81).reshape(-1, 2)[0]
    t = out.time
    p = out.positions[0]
    assert np.isnan(p[t < ts - 1e-12, 1]).all() and np.isfinite(p[t > ts, 1]).all()
    for tau, obj in ((t, 0), (t - ts, 1)):
        live = tau > 0
        _, e2, _ = _kernels(np.full(live.sum(), b), tau[live])
        np.testing.assert_allclose(p[live, obj, 0], 0.3 + a[0] * e2, rtol=0, atol=1e-12)
        np.testing.assert_allclose(p[live, obj, 1], 0.5, atol=1e-12)


def test_the_schedule_and_the_analytic_run_keep_the_count():
    s = _scenario()
    times, pos = schedule(s)
    np.testing.assert_array_equal(times, [0.0, 1.0, 2.0, 3.0])  # k / R for t < until
    np.testing.assert_array_equal(pos[[0, 2]], [[0.15, 0.75]] * 2)  # inlets in turn
    r = analytic.run(s).summary
    assert r["spawn_times"] == [0.0, 1.0, 2.0, 3.0]
    assert r["spawned"] == 4 == r["delivered"] + r["on_surface"] + r["lost"]
    assert r["delivered"] >= 1 and r["max_on_surface"] >= 2
    stay = [e - t for e, t in zip(r["exit_times"], r["spawn_times"], strict=True) if e]
    assert r["time_on_surface"]["median"] == pytest.approx(np.median(stay), abs=1e-12)


def test_the_twin_feeds_from_its_pool_without_rebuilding(monkeypatch):
    from lsan_mj.twin import closed_loop
    from lsan_mj.twin import model as model_builder

    built = []
    real = model_builder.build_model
    monkeypatch.setattr(model_builder, "build_model", lambda s, **k: built.append(
        s.n_objects) or real(s, **k))
    s = _scenario(until=3.0, duration=4.0)
    res = closed_loop.run(s)
    r = res.summary
    # One model holds the whole pool: the fed bodies were in it from the start, parked
    # (the only other build is the creep floor's one-object probe, `lsan_mj.twin.creep`).
    assert built[0] == 3 and built.count(3) == 1 and set(built) <= {1, 3}
    assert r["spawned"] == 3 == r["delivered"] + r["on_surface"] + r["lost"]
    # Each went on at its time (or later, one physics step at a time, if its inlet was
    # taken) and was out of play (NaN) before.
    for k, t in enumerate(r["spawn_times"]):
        assert k * 1.0 - 1e-9 <= t < k * 1.0 + 0.5
        before = res.trajectory.time < t - 1e-9
        assert np.isnan(res.trajectory.positions[before, k]).all()
    assert r["lost"] == 0 and r["max_on_surface"] >= 2
    # The saved scenario is the one with the feed (a rerun feeds again).
    assert "[feed]" in res.trajectory.meta["scenario"]


def test_feed_summary_counts():
    s = [0.0, 1.0, 2.0, 9.0]
    e = [3.0, np.nan, 4.0, np.nan]
    lost = [np.nan, 2.5, np.nan, np.nan]
    np.testing.assert_array_equal(on_surface_counts([0.0, 1.0, 2.0, 2.5, 3.0, 5.0], s, e, lost),
                                  [1, 2, 3, 2, 1, 0])
    r = feed_summary(s, e, 5.0, np.arange(6.0), lost_times=lost)
    assert (r["spawned"], r["on_surface"], r["lost"], r["max_on_surface"]) == (3, 0, 1, 3)
    assert r["spawn_times"] == [0.0, 1.0, 2.0, None]
    assert r["time_on_surface"] == {"median": 2.5, "p95": pytest.approx(2.95)}


def test_the_scenario_round_trips_with_its_feed():
    import dataclasses

    s = _scenario(inlets='"random"')
    assert sc.parse(s.to_toml()) == s
    # Every [feed] setting, changed alone, changes the saved TOML.
    for change in ({"rate": 2.0}, {"until": 5.0}, {"seed": 3}, {"inlets": ((0.1, 0.1),)}):
        other = s.replace(feed=dataclasses.replace(s.feed, **change))
        assert other.to_toml() != s.to_toml() and sc.parse(other.to_toml()) == other
    times, pos = schedule(s)
    assert s.layout.contains(pos).all() and len(times) == 4


@pytest.mark.parametrize("change, message", [
    ({"inlets": "[[1.5, 0.1]]"}, "[feed] inlets[0] = [1.5, 0.1]: lies off the surface"),
    ({"rate": -1.0}, "[feed] rate = -1.0: must be"),
    ({"until": 0.0}, "[feed] until = 0.0: must be"),
    ({"inlets": "3"}, "[feed] inlets = 3: must be \"random\" or a list"),
])
def test_bad_feeds_are_one_line_and_exit_2(tmp_path, change, message):
    kw = dict(rate=1.0, inlets="[[0.15, 0.75]]", until=4.0, duration=8.0) | change
    path = tmp_path / "s.toml"
    path.write_text(FEED.format(**kw))
    p = subprocess.run([sys.executable, "-m", "lsan_mj.cli", "run", str(path)],
                       capture_output=True, text=True)
    assert p.returncode == 2, p.stderr
    assert p.stderr.count("\n") == 1 and message in p.stderr, p.stderr
    assert "Traceback" not in p.stderr


def test_an_inlet_in_a_hole_and_no_objects_without_a_feed_are_refused():
    text = FEED.format(rate=1.0, inlets="[[0.45, 0.45]]", until=1.0, duration=2.0).replace(
        "columns = 3\nrows = 3", 'mask = """\n###\n#.#\n###\n"""')
    with pytest.raises(sc.ScenarioError, match=r"inlets\[0\].*in a hole"):
        sc.parse(text)
    no_feed = FEED.split("[feed]")[0] + "[run]\nduration = 1.0\n"
    with pytest.raises(sc.ScenarioError, match=r"count = 0: must be at least 1 \(0 only with"):
        sc.parse(no_feed)


def test_the_run_size_check_counts_the_fed_objects():
    from lsan_mj import limits

    s = _scenario(rate=100.0, until=100.0, duration=1000.0).with_controller(period=0.001)
    with pytest.raises(limits.OutOfBounds, match="x 10000 objects x"):
        limits.check_run(s, "analytic")


def test_the_feed_and_the_exit_in_blocks_equal_them_step_by_step():
    # The twin samples a control step's physics steps as one block (the exit's deliveries
    # and the feed's spawns kept as step indices, `StepLog`); with an observer it steps in
    # blocks of one. The same run, bit for bit, with objects fed, delivered and parked
    # within blocks (inlets in the reference cell, before its exit).
    from lsan_mj import twin

    s = _scenario(rate=3.0, inlets="[[0.45, 0.2], [0.45, 0.4]]", until=2.0, duration=2.5)
    # A camera at 50 Hz, 20 ms late, captures between control instants too and the
    # controller sees those frames (at 0.35 s the one of 0.32 s, before the fed object
    # of 0.334 s went on; at 0.70 s the one of 0.68 s, after that of 0.668 s), with noise.
    s = s.replace(tracker=dataclasses.replace(s.tracker, rate=50.0, delay=0.02, noise=0.002,
                                              seed=4))
    seen = []
    block = twin.run(s)
    each = twin.run(s, observer=lambda physics, t: seen.append(t))
    assert len(seen) == round(s.duration / s.twin.timestep) + 1
    for key in ("time", "positions", "velocities", "observed", "commands", "heights"):
        np.testing.assert_array_equal(getattr(block.trajectory, key),
                                      getattr(each.trajectory, key), err_msg=key)
    a, b = block.summary, each.summary
    for key in ("arrival_times", "converged_at", "first_all_inside", "exit_times",
                "spawn_times", "peak_actuator_force", "max_constraint_residual",
                "delivered", "spawned", "lost_objects", "airborne", "warnings"):
        assert a[key] == b[key], key
    # Fed within blocks (not on a control instant) and delivered.
    period = s.controller.period
    assert a["spawned"] == 6 and a["delivered"] >= 2
    within = [t for t in a["exit_times"] + a["spawn_times"]
              if t is not None and abs(t / period - round(t / period)) > 1e-6]
    assert within, (a["exit_times"], a["spawn_times"])
