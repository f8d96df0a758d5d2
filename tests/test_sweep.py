"""The sweep runner (lsan_mj/validate/sweep.py): records on disk as points finish, resume
after SIGKILL without redoing or losing points, divergence recorded, a Dask cluster."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import pytest

from lsan_mj.errors import UserError
from lsan_mj.validate import sweep


def _square(points, nthread):
    out = []
    for p in points:
        if p["x"] < 0:
            out.append({"status": "diverged", "error": "negative x"})
        else:
            out.append({"y": p["x"] ** 2, "nthread": nthread})
    return out


def _boom(points, nthread):
    raise RuntimeError("worker bug")


POINTS = [{"x": x} for x in (3, 1, -2, 5, 4)]


def test_records_every_point_once_with_its_status(tmp_path):
    recs = sweep.run_sweep(_square, POINTS, tmp_path, settings={"k": 1}, batch=2,
                           progress=False)
    assert [r["x"] for r in recs] == [3, 1, -2, 5, 4]
    assert [r["status"] for r in recs] == ["ok", "ok", "diverged", "ok", "ok"]
    assert recs[2]["error"] == "negative x"
    on_disk = sweep.read_results(tmp_path)
    assert sorted(r["key"] for r in on_disk) == sorted(sweep.point_key(p) for p in POINTS)
    assert json.loads((tmp_path / "sweep.json").read_text())["settings"] == {"k": 1}


def test_refuses_a_used_folder_without_resume_and_another_sweep_with_it(tmp_path):
    sweep.run_sweep(_square, POINTS, tmp_path, settings={"k": 1}, progress=False)
    with pytest.raises(UserError, match="pass --resume"):
        sweep.run_sweep(_square, POINTS, tmp_path, settings={"k": 1}, progress=False)
    with pytest.raises(UserError, match="different sweep"):
        sweep.run_sweep(_square, POINTS, tmp_path, settings={"k": 2}, resume=True,
                        progress=False)
    with pytest.raises(UserError, match="grid is empty"):
        sweep.run_sweep(_square, [], tmp_path / "e", settings={}, progress=False)


def test_resume_redoes_only_missing_and_failed_points_and_drops_a_cut_line(tmp_path):
    recs = sweep.run_sweep(_boom, POINTS[:2], tmp_path, settings={}, progress=False)
    assert {r["status"] for r in recs} == {"error"}
    with open(tmp_path / sweep.RESULTS, "a") as f:
        f.write('{"key": "cut sho')  # a kill mid-write
    recs = sweep.run_sweep(_square, POINTS, tmp_path, settings={}, resume=True,
                           progress=False)
    assert [r.get("y") for r in recs] == [9, 1, None, 25, 16]
    lines = (tmp_path / sweep.RESULTS).read_text().splitlines()
    assert all(json.loads(x) for x in lines)  # the cut line is gone
    assert len(lines) == 2 + 5  # two error records, then every point once


def test_joblib_pool_gives_the_same_records(tmp_path):
    a = sweep.run_sweep(_square, POINTS, tmp_path / "a", settings={}, batch=1, n_jobs=2,
                        progress=False)
    b = sweep.run_sweep(_square, POINTS, tmp_path / "b", settings={}, batch=5,
                        progress=False)
    assert a == b


def test_dask_local_cluster_runs_the_same_friction_sweep(tmp_path):
    import distributed  # the test extra installs it

    from lsan_mj import scenario as sc
    from lsan_mj.validate import friction_sweep

    s = sc.load("prototype_t")
    grid = dict(mus=[0.3], shapes=["box"], splits=[1.0], slopes=[0.25, 0.35])
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  protocol="tcp", host="127.0.0.1",
                                  dashboard_address=None) as cluster:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        friction_sweep.run_command(s, tmp_path / "dask", **grid, batch=1,
                                   scheduler=cluster.scheduler_address, progress=False)
    friction_sweep.run_command(s, tmp_path / "local", **grid, progress=False)
    a = {r["key"]: r for r in sweep.read_results(tmp_path / "dask")}
    b = {r["key"]: r for r in sweep.read_results(tmp_path / "local")}
    assert a == b and [r["moves"] for r in a.values()] == [False, True]


def test_bad_scheduler_is_one_user_error(tmp_path, monkeypatch):
    monkeypatch.setattr(sweep, "CONNECT_TIMEOUT", "1s")
    with pytest.raises(UserError, match="cannot reach the Dask scheduler"):
        sweep.run_sweep(_square, POINTS, tmp_path, settings={}, progress=False,
                        scheduler="tcp://127.0.0.1:9")


SWEEP = ["friction-sweep", "prototype_t", "--mu", "0.3", "--shapes", "box", "--splits", "1",
         "0.5", "--slopes", "0.2", "0.29", "0.31", "0.4", "--batch", "1", "--quiet"]


def _lsan(*args, **kw):
    return subprocess.Popen([sys.executable, "-m", "lsan_mj.cli", *args], **kw)


def test_sigkill_midway_then_resume_equals_an_uninterrupted_run(tmp_path):
    env = {**os.environ, "MUJOCO_GL": "disabled"}
    full, cut = tmp_path / "full", tmp_path / "cut"
    assert _lsan(*SWEEP, "--out", str(full), env=env).wait(timeout=300) == 0
    proc = _lsan(*SWEEP, "--out", str(cut), env=env, start_new_session=True)
    results = cut / sweep.RESULTS
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and proc.poll() is None:
        if results.exists() and len(results.read_text().splitlines()) >= 2:
            break
        time.sleep(0.01)
    assert proc.poll() is None, "the sweep finished before it could be killed"
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    n_before = len(sweep.read_results(cut))
    assert 2 <= n_before < 8
    assert _lsan(*SWEEP, "--out", str(cut), env=env).wait(timeout=60) == 2  # no --resume
    assert _lsan(*SWEEP, "--out", str(cut), "--resume", env=env).wait(timeout=300) == 0
    a = {r["key"]: r for r in sweep.read_results(full)}
    b = {r["key"]: r for r in sweep.read_results(cut)}
    assert len(b) == len(sweep.read_results(cut)) == 8  # nothing redone, nothing lost
    assert a == b  # bit-identical physics (mujoco.batch is deterministic)
    assert (full / "boundary.csv").read_text() == (cut / "boundary.csv").read_text()
