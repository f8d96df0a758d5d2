"""The twin's panels against eqs. kinematic_1/kinematic_2 at steady state."""

from __future__ import annotations

from pathlib import Path

import pytest

from lsan_mj import scenario as sc
from lsan_mj.twin import checks

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("name,configs", [("paper_s56", 8), ("track10", 8), ("prototype_t", 4)])
def test_panels_match_paper_kinematics(name, configs):
    r = checks.check_kinematics(sc.load(name), configs=configs,
                                seed=3)
    assert r["warnings"] == 0
    assert r["max_pitch_error_deg"] < 0.1
    assert r["max_roll_error_deg"] < 0.1
    assert r["residual_rms_mm"] < 0.5
    assert len(r["per_cell"]) == len(sc.load(name).layout.cells)


def test_rod_corners_match_paper_kinematics_as_the_shoes_do():
    """The one-row corners (`corner_rod`) against eqs. kinematic_1/kinematic_2, same bounds;
    their residual is the tendon's length change (the tip sits off the panel's plane by
    that plus the sphere's d^2 / 2 rod, 0.014 mm at full tilt on these 2 m cells)."""
    r = checks.check_kinematics(sc.load("paper_s56"), configs=8, seed=3, corners="rod")
    assert r["warnings"] == 0
    assert r["max_pitch_error_deg"] < 0.1
    assert r["max_roll_error_deg"] < 0.1
    assert r["residual_rms_mm"] < 0.5


def test_random_legal_heights_are_legal_and_flat():
    import numpy as np

    from lsan_mj import kinematics
    s = sc.load("paper_s56")
    rng = np.random.default_rng(0)
    for _ in range(50):
        h = checks.random_legal_heights(s, rng)
        s.layout.check_heights(h)
        assert np.abs(kinematics.planarity_residual(h)).max() < 1e-12


def test_check_is_deterministic():
    s = sc.load("track10")
    assert checks.check_kinematics(s, configs=2, seed=5) == checks.check_kinematics(
        s, configs=2, seed=5)
