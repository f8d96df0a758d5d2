"""The analytic engine against closed forms, an independent integrator and itself."""

import numpy as np
import pytest

from lsan_mj import analytic, controllers, kinematics
from lsan_mj.layout import Layout
from lsan_mj.scenario import load, random_positions

G = 9.81


class Held:
    """A 'law' that holds fixed actuator heights (B, n+1, m+1)."""

    def __init__(self, heights):
        self.heights = np.asarray(heights, float)

    def __call__(self, positions):
        return controllers.Command(None, None, np.broadcast_to(
            self.heights, (positions.shape[0],) + self.heights.shape[-2:]))


def test_single_object_on_a_tilted_cell_follows_the_viscous_closed_form():
    # One 100 m cell, tilted 0.6 m along x and 0.3 m along y: no wall within 20 s.
    lay = Layout.grid(1, 1, cell_size=(100.0, 100.0), stroke=1.0)
    h = np.array([[0.9, 0.6], [0.3, 0.0]])  # Z1 = 0.9, Z2 = 0.3, Z4 = 0.6, Z3 = 0.0
    b = 0.1
    out = analytic.simulate(lay, Held(h), np.array([[[10.0, 10.0]]]), reference=(0, 0),
                            duration=20.0, period=0.05, gravity=G, viscous_friction=b)
    th = np.arctan(0.6 / 100.0)
    ph = np.arctan(-(0.3 / 100.0) * np.cos(th))
    acc = G * np.cos(th) * np.cos(ph) * np.array([np.cos(ph) * np.sin(th), -np.sin(ph)])
    t = out.time[:, None]
    # Textbook: xdd = a - b xd from rest -> x = x0 + (a/b) (t - (1 - e^{-bt}) / b).
    x = 10.0 + acc / b * (t - (1 - np.exp(-b * t)) / b)
    v = acc / b * (1 - np.exp(-b * t))
    np.testing.assert_allclose(out.positions[0, :, 0], x, rtol=0, atol=1e-9)
    np.testing.assert_allclose(out.velocities[0, :, 0], v, rtol=0, atol=1e-11)


def _rk4_oracle(lay, heights, x0, b, duration, dt=2e-4):
    """Brute-force RK4 of eq. eom with the cell looked up at every stage (no walls)."""
    dz1, dz2 = kinematics.drops(heights)
    th = kinematics.pitch(dz1, lay.width)
    acc = kinematics.eom(th, kinematics.roll(dz2, lay.length, th), gravity=G)

    def f(s):
        ij = lay.cell_of(s[:, :2])
        return np.concatenate([s[:, 2:], acc[ij[:, 0], ij[:, 1]] - b * s[:, 2:]], -1)

    s = np.concatenate([x0, np.zeros_like(x0)], -1)
    for _ in range(round(duration / dt)):
        k1 = f(s)
        k2 = f(s + dt / 2 * k1)
        k3 = f(s + dt / 2 * k2)
        k4 = f(s + dt * k3)
        s = s + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return s


def test_cell_crossings_agree_with_a_brute_force_integrator():
    lay = Layout.grid(4, 4, cell_size=(2.0, 2.0), stroke=1.0)
    rng = np.random.default_rng(4)
    h = kinematics.length_update(rng.uniform(-0.25, 0.25, 4), rng.uniform(-0.25, 0.25, 4),
                                 (3, 3))
    h = h - h.min()
    x0 = np.array([[1.0, 1.0], [3.0, 1.2], [1.5, 4.5]])
    exact = analytic.simulate(lay, Held(h), x0[None], reference=(3, 3), duration=2.0,
                              period=0.05, gravity=G, viscous_friction=0.3)
    assert exact.events >= 2  # the test must cross cells to mean anything
    oracle = _rk4_oracle(lay, h, x0, 0.3, 2.0)
    np.testing.assert_allclose(exact.final_positions[0], oracle[:, :2], atol=2e-3)
    np.testing.assert_allclose(exact.final_velocities[0], oracle[:, 2:], atol=5e-3)


def _energy(lay, h, pos, vel):
    dz1, dz2 = kinematics.drops(h)
    ij = lay.cell_of(pos)
    sx, sy = dz1[ij[..., 0], ij[..., 1]] / lay.width, dz2[ij[..., 0], ij[..., 1]] / lay.length
    vz = -(sx * vel[..., 0] + sy * vel[..., 1])
    z = kinematics.height_at(h, ij, pos, lay.cell_size)
    return 0.5 * ((vel ** 2).sum(-1) + vz ** 2) + G * z


def test_energy_is_conserved_at_an_elastic_wall():
    # No friction, one cell tilted along both axes; the object runs into the east wall.
    lay = Layout.grid(1, 1, cell_size=(4.0, 40.0), stroke=1.0)
    h = np.array([[1.0, 0.2], [0.8, 0.0]])  # falls towards +x and +y
    out = analytic.simulate(lay, Held(h), np.array([[[1.0, 2.0]]]), reference=(0, 0),
                            duration=4.0, period=0.05, gravity=G, viscous_friction=0.0)
    vx = out.velocities[0, :, 0, 0]
    assert (vx > 0).any() and (vx < 0).any()  # it did bounce
    e = _energy(lay, h, out.positions[0, :, 0], out.velocities[0, :, 0])
    np.testing.assert_allclose(e, e[0], rtol=0, atol=1e-9)


CASES = [("###\n###\n###", (1, 1)), ("####\n####", (0, 0)), ("###\n.#.", (0, 1)),
         ("#####", (4, 0))]


@pytest.mark.parametrize("law", [controllers.Funnel, controllers.Distributed,
                                 controllers.Wave])
@pytest.mark.parametrize("text,ref", CASES)
def test_every_law_delivers_every_object_on_small_surfaces(law, text, ref):
    lay = Layout.from_text(text, cell_size=(1.0, 1.0), stroke=0.5)
    rng = np.random.default_rng(7)
    pos = np.stack([random_positions(lay, 5, rng) for _ in range(4)])
    out = analytic.simulate(lay, law(layout=lay, reference=ref), pos, reference=ref,
                            duration=300.0, period=0.05, gravity=G, viscous_friction=0.5,
                            record=False)
    assert np.isfinite(out.converged_at()).all(), out.converged_at()
    assert out.event_overflows == 0


def test_single_cell_law_converges_from_each_corner():
    lay = Layout.grid(1, 1)
    law = controllers.SingleCell.from_layout(lay, target=(0.8, 1.3))
    corners = np.array([[[0.02, 0.02]], [[1.98, 0.02]], [[1.98, 1.98]], [[0.02, 1.98]]])
    out = analytic.simulate(lay, law, corners, reference=(0, 0), duration=300.0, period=0.05,
                            gravity=G, viscous_friction=0.1, record=False)
    np.testing.assert_allclose(out.final_positions[:, 0], np.broadcast_to([0.8, 1.3], (4, 2)),
                               atol=1e-3)
    assert np.abs(out.final_velocities).max() < 1e-3


def test_the_paper_sign_would_push_the_object_away():
    # The law as printed (DZ = +K sat(e)) is the negative gain: it ends pinned to a wall.
    lay = Layout.grid(1, 1)
    law = controllers.SingleCell.from_layout(lay, gain=(-0.25, -0.25))
    out = analytic.simulate(lay, law, np.array([[[1.1, 1.1]]]), reference=(0, 0),
                            duration=60.0, period=0.05, gravity=G, viscous_friction=0.1,
                            record=False)
    assert np.abs(out.final_positions[0, 0] - 1.0).min() > 0.9  # at a wall


@pytest.mark.parametrize("name", ["paper_s56", "track10"])
@pytest.mark.parametrize("law", ["funnel", "distributed", "wave"])
def test_halving_the_step_moves_no_arrival_by_a_millisecond(name, law):
    sc = load(name).with_controller(name=law)
    full = analytic.run(sc).summary
    half = analytic.run(sc.replace(max_step=sc.controller.period / 2)).summary
    a, b = np.array(full["arrival_times"], float), np.array(half["arrival_times"], float)
    assert np.isfinite(a).all() and np.isfinite(b).all()
    np.testing.assert_allclose(a, b, rtol=0, atol=1e-3)


def test_runs_are_deterministic():
    sc = load("paper_s56").replace(duration=60.0)
    r1, r2 = analytic.run(sc), analytic.run(sc)
    np.testing.assert_array_equal(r1.trajectory.positions, r2.trajectory.positions)
    assert r1.summary["arrival_times"] == r2.summary["arrival_times"]


def test_a_batch_matches_its_members_run_alone():
    sc = load("paper_s56").replace(duration=100.0)
    lay = sc.layout
    rng = np.random.default_rng(11)
    pos = np.stack([random_positions(lay, 20, rng) for _ in range(3)])
    law = controllers.make(sc)
    kw = dict(reference=sc.reference, duration=100.0, period=0.05, record=False)
    batch = analytic.simulate(lay, law, pos, **kw)
    for b in range(3):
        alone = analytic.simulate(lay, law, pos[b:b + 1], **kw)
        # Bit for bit: the wave law's feedback would amplify any difference.
        np.testing.assert_array_equal(batch.final_positions[b], alone.final_positions[0])


def test_actuator_lag_follows_the_first_order_response():
    lay = Layout.grid(1, 1)
    h = np.array([[1.0, 0.5], [0.5, 0.0]])
    tau = 0.4

    class Step(Held):
        def __call__(self, positions):
            return controllers.Command(None, None, np.broadcast_to(
                self.heights * self.on, (positions.shape[0], 2, 2)))

    law = Step(h)
    law.on = 0.0
    out = analytic.simulate(lay, law, np.array([[[1.0, 1.0]]]), reference=(0, 0),
                            duration=0.05, period=0.05, time_constant=tau)
    law.on = 1.0  # the command steps up after the first sample
    out = analytic.simulate(lay, _StepAfter(h), np.array([[[1.0, 1.0]]]), reference=(0, 0),
                            duration=2.0, period=0.05, time_constant=tau)
    t = out.time[1:] - out.time[1]
    np.testing.assert_allclose(out.heights[0, 1:, 0, 0], 1.0 - np.exp(-t / tau), atol=1e-12)


class _StepAfter(Held):
    """Zero at the first call, then the heights."""

    calls = 0

    def __call__(self, positions):
        self.calls += 1
        scale = 0.0 if self.calls <= 1 else 1.0  # call 1: t = 0 (a level start)
        return controllers.Command(None, None, np.broadcast_to(
            self.heights * scale, (positions.shape[0], 2, 2)))


@pytest.mark.parametrize("kernel", ["numba", "numpy"])
def test_a_surface_seen_again_gets_the_same_cell_planes(kernel):
    """`Stepper.set_surface` keeps the planes of one run's surfaces (`SURFACES_KEPT`): a
    surface set again, from the cache, gives every cell the numbers a fresh stepper
    computes for it, and marks the run's anchors stale."""
    from lsan_mj.stepper import SURFACES_KEPT

    sc = load("paper_s56")
    lay, x = sc.layout, sc.objects.positions[None]
    rng = np.random.default_rng(5)
    surfaces = [kinematics.length_update(rng.uniform(-0.1, 0.1, (1, lay.n)),
                                         rng.uniform(-0.1, 0.1, (1, lay.m)), sc.reference)
                for _ in range(3)]

    def stepper():
        return analytic.make_stepper(lay, G, np.array([0.1]), x, sc.reference, 0.05,
                                     kernel=kernel)

    st = stepper()
    for h in surfaces + surfaces[:1]:  # the first one again: from the cache
        st.stale[:] = False
        st.set_surface(h)
        assert st.stale.all()
    fresh = stepper()
    fresh.set_surface(surfaces[0])
    assert len(st._surfaces) == 3 <= SURFACES_KEPT
    assert st._c.tobytes() == fresh._c.tobytes()  # every bit
