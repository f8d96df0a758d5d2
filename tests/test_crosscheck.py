"""lsan crosscheck: the analytic engine and the twin side by side (report.md, plots, JSON),
stalls named with where they happened, reasons backed by numbers, exit status 1 past a
threshold, bad input one line."""

import dataclasses
import json
import re

import numpy as np
import pytest

from lsan_mj import analytic
from lsan_mj import scenario as sc
from lsan_mj.cli import main
from lsan_mj.trajectory import RunResult
from lsan_mj.validate import crosscheck

# Boxes with mu 0.3 on a 2-cell track under the funnel: the outer cell tilts to tan 0.334 >
# mu and the outer box slides, but it stops in the crease at the fold into the level
# reference cell (a flat box straddling it slides on only while tan(theta/2) = 0.162 > mu),
# its centre within its half side (3 cm) of the fold: a stall. The paper's point mass
# crosses the fold and is delivered.
STUCK = """
[scenario]
name = "stuck_track"
[surface]
columns = 2
rows = 1
cell = [0.3, 0.3]
stroke = 0.1
[reference]
cell = [1, 1]
[controller]
name = "funnel"
a = 1.0
b = 0.0
[objects]
positions = [[0.45, 0.15], [0.15, 0.15]]
shape = "box"
size = 0.03
mass = 0.2
friction = 0.3
viscous_friction = 1.0
[actuators]
time_constant = 0.2
[twin]
contact = "friction"
timestep = 0.005
[run]
duration = 3.0
"""


@pytest.fixture(scope="module")
def stuck(tmp_path_factory):
    path = tmp_path_factory.mktemp("cc") / "stuck.toml"
    path.write_text(STUCK)
    return path


def test_identical_runs_have_no_deviation_and_a_shift_has_its_rms():
    s = sc.load("prototype_t").replace(duration=2.0)
    a = analytic.run(s)
    cc = crosscheck.compare(s, a, a, stall_time=1.0)
    assert cc.rms == 0.0 and (cc.arrival_errors() == 0).all()
    assert crosscheck.deviations(cc, max_arrival_error=0.0, max_rms=0.0) == []
    # The "twin" 3 mm east and 4 mm north of the analytic run: distance 5 mm throughout.
    tr = a.trajectory
    shifted = RunResult(dataclasses.replace(tr, positions=tr.positions + [0.003, 0.004]),
                        a.summary)
    cc = crosscheck.compare(s, a, shifted, stall_time=1.0)
    np.testing.assert_allclose(cc.distance, 0.005, rtol=1e-9)
    assert cc.rms == pytest.approx(0.005, rel=1e-9)
    assert crosscheck.deviations(cc, max_arrival_error=None, max_rms=0.0049) == [
        "RMS distance 0.005 m > --max-rms 0.0049 m"]


def test_report_names_the_twins_stall_and_backs_every_reason(stuck, tmp_path, capsys):
    out = tmp_path / "report"
    assert main(["crosscheck", str(stuck), "--report", str(out), "--stall-time", "1",
                 "--quiet"]) == 0
    printed = capsys.readouterr().out
    assert re.search(r"stall \(twin\): object 1 at \(0\.3[0-2]\d, 0\.15\d\) m from \d\.\d\d s "
                     "to the end", printed), printed
    for name in ("arrivals.png", "distance.png", "positions.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    md = (out / "report.md").read_text()
    assert re.search(r"- \*\*stall\*\* \(twin\): object 1 at rest at \(0\.3[0-2]\d, 0\.15\d\) m, "
                     r"cell C\[2,1\], from \d\.\d\d s to the end of the run", md), md
    data = json.loads((out / "report.json").read_text())
    twin, paper = data["twin"], data["analytic"]
    # The twin's object 1 stalls in the crease; the viscous model delivers both.
    assert twin["arrival_times"][0] is None and twin["arrival_times"][1] == 0.0
    assert all(t is not None for t in paper["arrival_times"])
    assert [st["object"] for st in twin["stalls"]] == [0] and paper["stalls"] == []
    (st,) = twin["stalls"]
    assert st["ongoing"] and st["cell"] == [2, 1] and 0.3 < st["position"][0] < 0.3 + 0.03
    assert data["max_arrival_error"] is None  # object 1 arrives in one engine only
    reasons = {r["name"]: r for r in data["reasons"]}
    assert set(reasons) == {"static friction", "rolling", "seams", "actuator lag",
                            "tracker delay", "stalls"}
    assert reasons["static friction"]["applies"] and "mu = 0.3" in reasons["static friction"][
        "value"] and "tan 0.334" in reasons["static friction"]["value"]
    assert reasons["seams"]["applies"] and "tan(theta/2) = 0.162" in reasons["seams"]["value"]
    assert not reasons["rolling"]["applies"]
    assert reasons["stalls"]["applies"] and "cell C[2,1]" in reasons["stalls"]["value"]
    assert reasons["actuator lag"]["applies"]
    assert not reasons["tracker delay"]["applies"]
    # Every setting that ran is in the JSON.
    assert sc.parse(data["scenario"]) == sc.load(stuck)
    assert data["stall_time"] == 1.0


def test_exit_status_1_past_a_threshold_0_within(stuck, tmp_path, capsys):
    args = ["crosscheck", str(stuck), "--report", str(tmp_path / "r"), "--quiet",
            "--duration", "1"]
    assert main(args + ["--max-rms", "10"]) == 0
    capsys.readouterr()
    assert main(args + ["--max-arrival-error", "100"]) == 1  # delivered by one engine only
    err = capsys.readouterr().err
    assert "deviation: arrival error inf (one engine only) (object 1) > --max-arrival-error" \
        in err
    assert main(args + ["--max-rms", "1e-6"]) == 1
    data = json.loads((tmp_path / "r" / "report.json").read_text())
    assert data["thresholds"] == {"max_arrival_error": None, "max_rms": 1e-6}
    assert len(data["deviations"]) == 1 and data["rms_distance"] > 1e-6


@pytest.mark.parametrize("extra,message", [
    (["--max-rms", "-1"], "--max-rms"),
    (["--stall-time", "0"], "--stall-time"),
])
def test_bad_thresholds_are_one_line(stuck, tmp_path, capsys, extra, message):
    assert main(["crosscheck", str(stuck), "--report", str(tmp_path / "r"), *extra]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err


def test_a_report_folder_that_is_a_file_is_refused_before_running(stuck, tmp_path, capsys):
    f = tmp_path / "taken"
    f.write_text("keep me")
    assert main(["crosscheck", str(stuck), "--report", str(f)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--report" in err and "not a folder" in err
    assert f.read_text() == "keep me"
