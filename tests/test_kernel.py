"""The compiled kernel (`lsan_mj.kernel`, numba) against its oracle, the numpy engine: the
same runs on both paths agree to 1e-12 m on every law, the Coulomb option (footprint bands
included), exits, a feed and a lagging surface; the numpy path still runs without numba;
a joblib pool started on a cold cache compiles the kernel once."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap

import numba  # noqa: F401  (the [fast] extra, in [test]: both paths run here)
import numpy as np
import pytest

from lsan_mj import analytic, controllers
from lsan_mj import scenario as sc
from lsan_mj.layout import Layout
from lsan_mj.scenario import random_positions

AGREE = 1e-12  # m, the bound between the two paths
# The paper's model is chaotic on S(5,6) (a 1e-14 m perturbation grows about 0.4/s,
# docs/analytic.md): a rounding difference of the two paths' exp grows too, so the runs
# compared are a few seconds long (the event-heavy start, where the objects cross cells).


def _both(run):
    """``run(kernel)`` on the compiled path and on the numpy oracle."""
    return run("numba"), run("numpy")


def _assert_agree(fast, slow):
    assert fast.events == slow.events > 0
    assert fast.event_overflows == slow.event_overflows
    for a, b in ((fast.positions, slow.positions), (fast.velocities, slow.velocities),
                 (fast.final_positions, slow.final_positions)):
        assert _gap(a, b) <= AGREE
    assert _gap(fast.exit_times, slow.exit_times) <= 1e-12  # s
    np.testing.assert_allclose(fast.converged_at(), slow.converged_at(), atol=1e-12)
    # The arrivals the compiled path books itself (kernel_jit.arrivals_update) as the
    # tracker's own update books them on the numpy path.
    np.testing.assert_array_equal(fast.arrivals.inside, slow.arrivals.inside)
    for a, b in ((fast.arrivals.last_entry, slow.arrivals.last_entry),
                 (fast.arrivals.first_all_inside, slow.arrivals.first_all_inside)):
        assert _gap(a, b) <= 1e-12  # s


def _gap(a, b):
    """Largest ``|a - b|`` where both are numbers; NaN (out of play) in the same places."""
    np.testing.assert_array_equal(np.isnan(a), np.isnan(b))
    return np.abs(np.nan_to_num(a - b)).max(initial=0.0)


def _simulate(scn, kernel, **kw):
    """`analytic.simulate` of scenario ``scn`` as `analytic.run` calls it."""
    mu, mu_s, b = scn.analytic.coefficients(scn.objects)
    act = scn.actuators
    args = dict(reference=scn.reference, duration=scn.duration, period=scn.controller.period,
                gravity=scn.gravity, viscous_friction=b, time_constant=act.time_constant,
                speed_limit=act.speed_limit, max_step=scn.max_step, start=act.start,
                friction=mu, static_friction=mu_s, footprint=scn.analytic.footprint,
                exit=scn.exit_opening(), kernel=kernel)
    args.update(kw)
    positions = args.pop("positions", scn.objects.positions[None])
    return analytic.simulate(scn.layout, controllers.make(scn), positions, **args)


@pytest.mark.parametrize("law", ["funnel", "distributed", "wave"])
def test_the_paper_laws_agree_on_a_batch(law):
    """paper_s56, its objects and three random batches, the first 4 s (~200 events)."""
    scn = sc.load("paper_s56").with_controller(name=law).replace(duration=4.0)
    rng = np.random.default_rng(3)
    x = np.stack([scn.objects.positions]
                 + [random_positions(scn.layout, scn.n_objects, rng) for _ in range(3)])
    _assert_agree(*_both(lambda k: _simulate(scn, k, positions=x)))


def test_the_single_cell_law_agrees_with_wall_hits():
    lay = Layout.grid(1, 1)
    law = controllers.SingleCell.from_layout(lay, target=(0.8, 1.3))
    corners = np.array([[[0.02, 0.02]], [[1.98, 0.02]], [[1.98, 1.98]], [[0.02, 1.98]]])
    _assert_agree(*_both(lambda k: analytic.simulate(
        lay, law, corners, reference=(0, 0), duration=20.0, period=0.05,
        viscous_friction=0.1, kernel=k)))


def test_the_path_law_agrees_through_the_exit_with_a_lagging_surface():
    """u_turn with its exit north: the path law, a 0.5 s actuator lag (5 ms pieces) and
    every object leaving through the exit."""
    text = sc.load("u_turn").text.replace("cell = [3, 3]", 'cell = [3, 3]\nexit = "north"')
    scn = sc.parse(text).replace(duration=14.0)
    fast, slow = _both(lambda k: _simulate(scn, k))
    assert np.isfinite(fast.exit_times).all()  # all five out
    _assert_agree(fast, slow)


def test_the_coulomb_option_agrees_with_footprint_bands_and_an_exit():
    """prototype_t_coulomb (mu 0.3, footprint 4 cm, rate-limited actuators) with an exit
    and one object at home,
    and paper_s56 under Coulomb friction with stick-slip (mu_s > mu) and footprint bands."""
    text = sc.load("prototype_t_coulomb").text.replace(
        "cell = [2, 2]         # the bar's middle cell", 'cell = [2, 2]\nexit = "north"')
    text = text.replace("positions = [[0.15, 0.45], [0.75, 0.45]]",
                        "positions = [[0.45, 0.45]]")  # as tests/test_exits.py
    scn = sc.parse(text).replace(duration=8.0)
    fast, slow = _both(lambda k: _simulate(scn, k))
    assert np.isfinite(fast.exit_times).any()
    _assert_agree(fast, slow)
    s56 = sc.load("paper_s56").replace(duration=3.0)
    _assert_agree(*_both(lambda k: _simulate(s56, k, friction=0.02, static_friction=0.05,
                                             footprint=0.1)))


def test_a_feed_agrees():
    """feed_s33: objects spawned at their instants (integration cut there) and exits."""
    scn = sc.load("feed_s33").replace(duration=12.0)
    fast, slow = (analytic.run(scn, kernel=k) for k in ("numba", "numpy"))
    assert _gap(fast.trajectory.positions, slow.trajectory.positions) <= AGREE
    assert fast.summary["events"] == slow.summary["events"] > 0
    assert fast.summary["delivered"] == slow.summary["delivered"] > 0


def test_auto_picks_the_compiled_kernel_and_a_bad_kernel_is_refused(monkeypatch):
    lay = Layout.grid(1, 1)
    x = np.array([[[0.5, 0.5]]])

    def compiled(**kw):
        return analytic.make_stepper(lay, 9.81, np.ones(1), x, (0, 0), 0.05, **kw).compiled

    assert compiled() and compiled(kernel="numba") and not compiled(kernel="numpy")
    with pytest.raises(ValueError, match=r"kernel must be one of \('auto', 'numba', "
                                         r"'numpy'\), got 'cuda'"):
        compiled(kernel="cuda")
    monkeypatch.setenv("LSAN_KERNEL", "numpy")  # the oracle for any command
    assert not compiled() and compiled(kernel="numba")
    monkeypatch.setenv("LSAN_KERNEL", "fast")
    with pytest.raises(ValueError, match=r"LSAN_KERNEL='fast': must be one of \('auto', "):
        compiled()


_BLOCKED = """
import json, sys
sys.modules["numba"] = None  # import numba raises ImportError, as where it is not installed
import numpy as np
from lsan_mj import analytic, controllers, scenario as sc
scn = sc.load("paper_s56").replace(duration=2.0)
st = analytic.make_stepper(scn.layout, 9.81, np.ones(1), scn.objects.positions[None],
                           scn.reference, 0.05)
out = analytic.run(scn)
try:
    analytic.make_stepper(scn.layout, 9.81, np.ones(1), scn.objects.positions[None],
                          scn.reference, 0.05, kernel="numba")
    error = None
except ValueError as e:
    error = str(e)
print(json.dumps({"compiled": st.compiled, "events": out.summary["events"],
                  "numba_loaded": "lsan_mj.kernel_jit" in sys.modules, "error": error}))
"""


def test_without_numba_the_engine_runs_on_numpy():
    p = subprocess.run([sys.executable, "-c", _BLOCKED],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    r = json.loads(p.stdout)
    assert r["compiled"] is False and r["numba_loaded"] is False
    expect = analytic.run(sc.load("paper_s56").replace(duration=2.0), kernel="numpy")
    assert r["events"] == expect.summary["events"] > 0
    assert r["error"] == "kernel='numba' needs numba (pip install 'lsan-mj[fast]')"


_POOL = """
import json, os, sys
import joblib

def task(seed):
    import numpy as np
    from lsan_mj import analytic, controllers, kernel_jit, scenario as sc
    from lsan_mj.scenario import random_positions
    scn = sc.load("paper_s56").replace(duration=2.0)
    x = random_positions(scn.layout, 20, np.random.default_rng(seed))[None]
    out = [analytic.simulate(scn.layout, controllers.make(scn), x, reference=scn.reference,
                             duration=2.0, period=0.05, kernel=k).final_positions
           for k in ("numba", "numpy")]
    stats = kernel_jit.advance.stats
    return {"pid": os.getpid(), "diff": float(abs(out[0] - out[1]).max()),
            "misses": sum(stats.cache_misses.values()), "hits": sum(stats.cache_hits.values())}

if __name__ == "__main__":
    if sys.argv[1] == "pool":
        runs = joblib.Parallel(n_jobs=2)(joblib.delayed(task)(s) for s in range(4))
    else:
        runs = [task(0)]
    print(json.dumps(runs))
"""


def test_a_joblib_pool_on_a_cold_cache_compiles_once(tmp_path):
    """Two joblib workers, an empty NUMBA_CACHE_DIR: the first to need the kernel compiles
    it under the file lock, the other loads its cache (no second compile, no broken
    cache); every run agrees with the numpy oracle; a fresh process then loads it."""
    script = tmp_path / "pool.py"
    script.write_text(textwrap.dedent(_POOL))
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"))
    p = subprocess.run([sys.executable, str(script), "pool"], capture_output=True, text=True,
                       env=env, timeout=600)
    assert p.returncode == 0, p.stderr
    runs = json.loads(p.stdout)
    assert all(r["diff"] <= AGREE for r in runs)
    first = {}  # per worker process: its first task's counts (compile or cache load)
    for r in runs:
        first.setdefault(r["pid"], r)
    assert sum(r["misses"] for r in first.values()) == 1  # compiled once in the pool
    assert all(r["misses"] + r["hits"] == 1 for r in first.values())
    p = subprocess.run([sys.executable, str(script), "one"], capture_output=True, text=True,
                       env=env, timeout=600)
    assert p.returncode == 0, p.stderr
    (again,) = json.loads(p.stdout)
    assert (again["misses"], again["hits"]) == (0, 1)
