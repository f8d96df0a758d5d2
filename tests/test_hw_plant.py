"""The plants behind an emulated device follow the engines' physics."""

import dataclasses
from pathlib import Path

import numpy as np

from lsan_mj import scenario as sc
from lsan_mj.hw.plant import AnalyticPlant

SCENARIO = sc.load(Path(__file__).parent / "data" / "hw_prototype.toml")
# Column 1 of the T raised by the full stroke (actuators (1,2), (1,3) are indices 0, 1):
# cell C[1,2] tilts down to the east at tan = 0.1 / 0.3.
TILT = np.zeros(10)
TILT[[0, 1]] = 0.1


def _x_after(scenario, seconds: float) -> float:
    plant = AnalyticPlant(scenario)
    plant.advance(seconds, lambda t: TILT)
    return float(plant.positions[0, 0])


def test_analytic_plant_matches_the_closed_form():
    """Viscous model on a held slope (eq. eom): x(t) = x0 + a (t - E1(t)) / b, with
    E1 = (1 - e^{-bt}) / b and a = g cos(th) sin(th), while the object stays in its cell."""
    b, g, t = SCENARIO.objects.viscous_friction, SCENARIO.gravity, 0.3
    th = np.arctan(0.1 / 0.3)
    a = g * np.cos(th) * np.sin(th)
    e1 = (1 - np.exp(-b * t)) / b
    want = 0.15 + a * (t - e1) / b
    np.testing.assert_allclose(_x_after(SCENARIO, t), want, rtol=1e-9)


def test_coulomb_option_holds_below_the_friction_angle():
    """[analytic] friction_model = "coulomb": mu above tan(theta) = 1/3 holds the object;
    below it, it slides, less far than without Coulomb friction."""
    def coulomb(mu):
        return SCENARIO.replace(
            analytic=dataclasses.replace(SCENARIO.analytic, friction_model="coulomb",
                                         friction=mu, static_friction=mu))

    assert _x_after(coulomb(0.5), 1.0) == 0.15
    slid = _x_after(coulomb(0.2), 1.0)
    assert 0.15 < slid < _x_after(SCENARIO, 1.0)
