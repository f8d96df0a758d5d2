"""Run logs from both engines (`lsan run --log`) and identification from them (`lsan
identify`, mujoco.sysid): known parameters recovered from a twin log with tracker noise."""

import dataclasses
import json

import mujoco.sysid
import numpy as np
import pytest

from lsan_mj import runlog
from lsan_mj import scenario as sc
from lsan_mj.cli import main
from lsan_mj.validate import identify

# A box sliding down one long cell (funnel law on S(2,1)): tan 0.1 > mu 0.05, so it slides
# all the way, from rest, behind actuators with a 0.3 s lag, tracked with 1 mm of noise.
# No seam is crossed within the log (a box on a fold makes the cost rugged; README).
SLIDE = """
[scenario]
name = "ident_slide"
[surface]
columns = 2
rows = 1
cell = [1.0, 0.3]
stroke = 0.1
[reference]
cell = [1, 1]
[controller]
name = "funnel"
a = 1.0
period = 0.05
[objects]
positions = [[1.85, 0.15]]
shape = "box"
size = 0.03
mass = 0.2
friction = 0.05
viscous_friction = 1.0
[actuators]
time_constant = 0.3
[tracker]
noise = 0.001
[twin]
timestep = 0.005
[run]
duration = 1.5
"""
TRUE = {"friction": 0.05, "viscous_friction": 1.0, "time_constant": 0.3}


@pytest.fixture(scope="module")
def slide_log(tmp_path_factory):
    scenario = sc.parse(SLIDE)
    path = tmp_path_factory.mktemp("ident") / "slide.csv"
    return scenario, path, identify.synthetic_log(scenario, path)


@pytest.mark.parametrize("engine", ["analytic", "mujoco"])
def test_run_log_holds_every_control_step_of_either_engine(tmp_path, engine):
    path = tmp_path / "run.csv"
    traj_path = tmp_path / "run.npz"
    assert main(["run", "prototype_t", "--engine", engine, "--duration", "0.5", "--quiet",
                 "--log", str(path), "--trajectory", str(traj_path)]) == 0
    from lsan_mj.trajectory import Trajectory

    traj = Trajectory.load(traj_path)
    scenario = sc.load("prototype_t")
    header, events, values = runlog.read(path)
    assert header == runlog.columns(scenario.layout, 2)
    assert events == ["step"] * len(traj)
    mask = scenario.layout.actuator_mask
    a = int(mask.sum())
    np.testing.assert_array_equal(values[:, 0], traj.time)
    np.testing.assert_array_equal(values[:, 1:1 + a], traj.commands[:, mask])
    np.testing.assert_array_equal(values[:, 1 + a:1 + 2 * a], traj.heights[:, mask])
    np.testing.assert_array_equal(values[:, 1 + 2 * a:], traj.observed.reshape(len(traj), -1))


@pytest.mark.parametrize("factor", [1.4, 0.7])
def test_identify_from_above_and_below_recovers_the_truth_inside_its_intervals(
        slide_log, factor):
    scenario, path, traj = slide_log
    # The log's positions carry the tracker's noise (1 mm), the commands are the loop's.
    noise = traj.observed - traj.positions
    assert 0.7e-3 < noise[1:].std() < 1.3e-3
    start = identify.with_parameters(scenario, {k: v * factor for k, v in TRUE.items()})
    result = identify.identify(start, identify.read_log(path, start))
    for name, true in TRUE.items():
        e = result.estimates[name]
        assert e.start == pytest.approx(true * factor)
        assert abs(e.value - true) <= 0.05 * true, (name, e)
        # The 95 % interval: finite, informative, and it holds the truth. b_f's carries
        # most of the replay's jitter (docs/identify.md: +/- 28 % median in the study).
        width = 0.3 if name == "viscous_friction" else 0.1
        assert e.unidentifiable is None and 0 < e.interval < width * true, (name, e)
        assert abs(e.value - true) <= e.interval, (name, e)
    # The fit explains the positions down to the tracker's noise.
    assert result.rms_position < 1.2e-3
    starts = ["direct estimate", "scenario"] + [f"scenario x {f:g}" for f in identify.START_FACTORS]
    assert result.timestep == 0.005 and result.start_from in starts


def test_intervals_hold_the_truth_on_seeded_logs_of_other_parameters(tmp_path):
    # The smaller sibling of scripts/identify_study.py coverage (docs/identify.md): three
    # logs with their own mu, b_f, tau and noise seed, fitted from 30 % off.
    rng = np.random.default_rng(7)
    for i in range(3):
        true = {"friction": rng.uniform(0.03, 0.07), "viscous_friction": rng.uniform(0.4, 1.5),
                "time_constant": rng.uniform(0.2, 0.45)}
        scenario = identify.with_parameters(
            sc.parse(SLIDE.replace("noise = 0.001", f"noise = 0.001\nseed = {i}")), true)
        path = tmp_path / f"log{i}.csv"
        identify.synthetic_log(scenario, path)
        f = 1.3 if i % 2 else 0.7
        start = identify.with_parameters(scenario, {k: v * f for k, v in true.items()})
        result = identify.identify(start, identify.read_log(path, start))
        for name, v in true.items():
            e = result.estimates[name]
            assert e.interval is not None and abs(e.value - v) <= e.interval, (i, name, e, v)


def test_a_log_without_motion_reports_friction_unidentifiable_in_plain_json(
        tmp_path, capsys):
    # mu 0.2 on tan 0.1: the box never slides, the log says nothing about mu or b_f.
    scenario = sc.parse(SLIDE.replace("friction = 0.05", "friction = 0.2"))
    log, scen, out = tmp_path / "still.csv", tmp_path / "still.toml", tmp_path / "o.json"
    scen.write_text(scenario.to_toml())
    identify.synthetic_log(scenario, log)
    assert main(["identify", str(log), str(scen), "--json", "--out", str(out)]) == 0
    cap = capsys.readouterr()
    assert cap.err == ""  # no sysid/numpy warning, no log line
    for text in (cap.out, out.read_text()):
        assert "Infinity" not in text and "NaN" not in text
        got = json.loads(text)["estimates"]
        for name in ("friction", "viscous_friction"):
            assert got[name]["interval"] is None
            assert ("does not change" in got[name]["unidentifiable"]
                    or "does not determine" in got[name]["unidentifiable"])
        assert got["time_constant"]["interval"] > 0


def test_identify_cli_prints_estimates_and_rejects_a_log_of_another_surface(
        slide_log, capsys):
    _, path, _ = slide_log
    assert main(["identify", str(path), "-"]) == 2  # no such scenario
    capsys.readouterr()
    assert main(["identify", str(path), "prototype_t"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert "columns do not match prototype_t" in err and "10 actuators" in err


def test_identify_says_when_the_sysid_extra_is_missing(slide_log, monkeypatch, capsys):
    _, path, _ = slide_log
    # Without the extra, `import mujoco.sysid` succeeds and the module is empty.
    monkeypatch.delattr(mujoco.sysid, "optimize")
    assert main(["identify", str(path), "prototype_t"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and 'pip install "mujoco[sysid]"' in err


def test_identify_refuses_the_kinematic_surface(slide_log, tmp_path, capsys):
    # Its tips are stepped in numpy: there is no MuJoCo actuator lag to replay.
    _, path, _ = slide_log
    scen = tmp_path / "kinematic.toml"
    scen.write_text(SLIDE.replace("[twin]\n", '[twin]\nsurface = "kinematic"\n'))
    assert main(["identify", str(path), str(scen)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert 'surface = "kinematic"' in err and 'allowed: "full"' in err


def test_a_bridge_style_log_with_one_signal_per_row_reads_the_same(slide_log, tmp_path):
    # The hardware bridge logs commands on tx rows and heights and positions on their own
    # rx rows; identification takes each signal from the rows that carry it.
    scenario, path, traj = slide_log
    split = tmp_path / "bridge.csv"
    mask = scenario.layout.actuator_mask
    with runlog.RunLog(split, scenario.layout, scenario.n_objects) as log:
        for k, t in enumerate(traj.time):
            log.row(t, "tx:SET", commands=traj.commands[k])
            log.row(t, "rx:STATE", heights=traj.heights[k])
            log.row(t, "rx:POSITIONS", positions=traj.observed[k])
            log.row(t, "rx:HEARTBEAT")
    a, b = identify.read_log(path, scenario), identify.read_log(split, scenario)
    for f in dataclasses.fields(a):
        if f.name != "engine":
            np.testing.assert_array_equal(getattr(a, f.name), getattr(b, f.name),
                                          err_msg=f.name)
    # Only the engine's positions went through its tracker model (`_Replay._seen_times`).
    assert a.engine and not b.engine
    np.testing.assert_array_equal(b.commands, traj.commands[:, mask])
    np.testing.assert_array_equal(b.position_time, traj.time)


def test_with_parameters_sets_the_three_and_refuses_others():
    s = identify.with_parameters(sc.parse(SLIDE), {"friction": 0.2, "time_constant": 0.5})
    assert (s.objects.friction, s.objects.viscous_friction, s.actuators.time_constant) == (
        0.2, 1.0, 0.5)
    with pytest.raises(ValueError, match=r"unknown parameters \['mass'\]"):
        identify.with_parameters(s, {"mass": 1.0})
