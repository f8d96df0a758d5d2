"""The paper's kinematics against geometry and textbook mechanics."""

import numpy as np
import pytest

from lsan_mj import kinematics as k

G = 9.81


def test_length_update_is_planar_and_matches_the_drops():
    rng = np.random.default_rng(0)
    for n, m in [(1, 1), (3, 4), (5, 6), (10, 1)]:
        dz1, dz2 = rng.uniform(-1, 1, (8, n)), rng.uniform(-1, 1, (8, m))
        ref = (rng.integers(n), rng.integers(m))
        h = k.length_update(dz1, dz2, ref)
        assert h.shape == (8, n + 1, m + 1)
        np.testing.assert_allclose(k.planarity_residual(h), 0.0, atol=1e-12)
        d1, d2 = k.drops(h)
        cols = np.arange(n) != ref[0]
        rows = np.arange(m) != ref[1]
        np.testing.assert_allclose(d1[:, cols, :], np.broadcast_to(
            dz1[:, cols, None], d1[:, cols, :].shape), atol=1e-12)
        np.testing.assert_allclose(d2[:, :, rows], np.broadcast_to(
            dz2[:, None, rows], d2[:, :, rows].shape), atol=1e-12)
        # The reference cell is level at height 0.
        np.testing.assert_allclose(h[:, ref[0]:ref[0] + 2, ref[1]:ref[1] + 2], 0.0, atol=1e-12)


def test_pitch_roll_rotation_normal_agree_with_the_cell_plane():
    rng = np.random.default_rng(2)
    w, l_ = 2.0, 1.5
    z = rng.uniform(0, 1, (50, 3))  # Z1, Z2, Z4; Z3 from planarity
    dz1, dz2 = z[:, 0] - z[:, 1], z[:, 0] - z[:, 2]
    th, ph = k.tilt(dz1, dz2, (w, l_))
    np.testing.assert_array_equal(th, k.pitch(dz1, w))
    np.testing.assert_array_equal(ph, k.roll(dz2, l_, th))
    r = k.rotation(th, ph)
    # rotation_angles inverts rotation.
    np.testing.assert_allclose(np.stack(k.rotation_angles(r)), np.stack([th, ph]), atol=1e-12)
    np.testing.assert_allclose(r @ np.swapaxes(r, -1, -2), np.broadcast_to(np.eye(3), r.shape),
                               atol=1e-12)
    # The cell's edges P1->P2 and P1->P4 are perpendicular to the frame's k axis (eq. kappa).
    p12 = np.stack([np.full(50, w), np.zeros(50), -dz1], -1)
    p14 = np.stack([np.zeros(50), np.full(50, l_), -dz2], -1)
    normal = r[..., 2]
    np.testing.assert_allclose((normal * p12).sum(-1), 0.0, atol=1e-12)
    np.testing.assert_allclose((normal * p14).sum(-1), 0.0, atol=1e-12)
    np.testing.assert_allclose(normal, k.normal(dz1, dz2, w, l_), atol=1e-12)
    # The frame's i axis lies along P1->P2 (paper: i_C = iota / |iota|).
    np.testing.assert_allclose(r[..., 0], p12 / np.linalg.norm(p12, axis=-1, keepdims=True),
                               atol=1e-12)


def test_cell_angles_are_the_tilt_of_every_cells_drops():
    h = np.random.default_rng(3).uniform(0, 1, (2, 4, 3))
    th, ph = k.cell_angles(h, (2.0, 1.5))
    assert th.shape == ph.shape == (2, 3, 2)
    for b, i, j in np.ndindex(2, 3, 2):
        z1, z2, z4 = h[b, i, j], h[b, i + 1, j], h[b, i, j + 1]
        t = np.arctan((z1 - z2) / 2.0)  # eq. kinematic_1
        np.testing.assert_allclose(th[b, i, j], t, rtol=1e-14)
        np.testing.assert_allclose(np.tan(ph[b, i, j]), -(z1 - z4) / 1.5 * np.cos(t),
                                   rtol=1e-12, atol=1e-15)  # eq. kinematic_2


def test_eom_is_gravity_projected_on_the_plane():
    rng = np.random.default_rng(3)
    dz1, dz2 = rng.uniform(-1, 1, 100), rng.uniform(-1, 1, 100)
    th = k.pitch(dz1, 2.0)
    ph = k.roll(dz2, 2.0, th)
    n = k.normal(dz1, dz2, 2.0, 2.0)
    g = np.array([0.0, 0.0, -G])
    projected = g - (n @ g)[:, None] * n  # textbook: the weight's component in the plane
    np.testing.assert_allclose(k.eom(th, ph, gravity=G), projected[:, :2], atol=1e-12)


def test_eom_signs():
    # West higher (Z1 > Z2, DZ1 > 0): accelerate east. South higher (DZ2 > 0): north.
    th = k.pitch(0.5, 2.0)
    assert k.eom(th, k.roll(0.0, 2.0, th), gravity=G)[0] > 0
    th0 = k.pitch(0.0, 2.0)
    acc = k.eom(th0, k.roll(0.5, 2.0, th0), gravity=G)
    assert acc[1] > 0 and acc[0] == pytest.approx(0.0)
    # Size on a pure x slope: g sin(theta) cos(theta) (incline along x, no roll).
    assert k.eom(th, 0.0, gravity=G)[0] == pytest.approx(G * np.sin(th) * np.cos(th))
    # Viscous friction: -b v.
    np.testing.assert_allclose(k.eom(0.0, 0.0, np.array([2.0, -1.0]), gravity=G,
                                     viscous_friction=0.1), [-0.2, 0.1])


def test_height_at_interpolates_the_corners():
    h = np.array([[0.3, 0.5], [0.1, 0.3]])  # planar: Z3 = Z2 + Z4 - Z1
    ij = np.zeros((4, 2), int)
    xy = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]])
    np.testing.assert_allclose(k.height_at(h, ij, xy, (2.0, 1.0)), [0.3, 0.1, 0.3, 0.5])


def test_single_cell_heights_tilt_about_the_mid_axes():
    h = k.single_cell_heights(np.array([0.2, -0.4]), np.array([0.1, 0.5]), 1.0)
    d1, d2 = k.drops(h)
    np.testing.assert_allclose(d1[:, 0, 0], [0.2, -0.4])
    np.testing.assert_allclose(d2[:, 0, 0], [0.1, 0.5])
    np.testing.assert_allclose(h.mean(axis=(-1, -2)), 0.5)  # the centre stays at l/2
    np.testing.assert_allclose(k.planarity_residual(h), 0.0, atol=1e-15)
