"""The paper's kinematics and object dynamics, one function per equation, pure numpy.

Every function broadcasts over leading batch axes. Heights are actuator tip heights on
the full ``(n+1, m+1)`` actuator grid (see `lsan_mj.layout` for the index conventions);
equation labels are those of the paper's LaTeX source, corrected as
``docs/paper.md`` says.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "corner_heights",
    "planarity_residual",
    "drops",
    "pitch",
    "roll",
    "tilt",
    "cell_angles",
    "rotation",
    "rotation_angles",
    "normal",
    "eom",
    "height_at",
    "length_update",
    "single_cell_heights",
]


def corner_heights(heights: np.ndarray) -> np.ndarray:
    """Heights ``Z1..Z4`` (SW, SE, NE, NW) of every cell's corners, eq. ``four-actuators``.

    Args:
      heights: ``(..., n+1, m+1)`` actuator heights, metres.
    Returns:
      ``(..., n, m, 4)`` corner heights, metres.
    """
    h = np.asarray(heights)
    return np.stack(
        [h[..., :-1, :-1], h[..., 1:, :-1], h[..., 1:, 1:], h[..., :-1, 1:]], axis=-1
    )


def planarity_residual(heights: np.ndarray) -> np.ndarray:
    """``Z3 - (Z2 + Z4 - Z1)`` of every cell, zero when it is flat, eq. ``4-1``.

    Returns ``(..., n, m)`` metres.
    """
    h = np.asarray(heights)
    return h[..., 1:, 1:] - (h[..., 1:, :-1] + h[..., :-1, 1:] - h[..., :-1, :-1])


def drops(heights: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``DZ1 = Z1 - Z2`` (west to east) and ``DZ2 = Z1 - Z4`` (south to north) of every cell.

    Defined below eq. ``kinematic_2``. Returns two ``(..., n, m)`` arrays, metres.
    """
    h = np.asarray(heights)
    z1 = h[..., :-1, :-1]
    return z1 - h[..., 1:, :-1], z1 - h[..., :-1, 1:]


def pitch(dz1: np.ndarray, width: float) -> np.ndarray:
    """Pitch ``theta`` from ``S_theta = (DZ1 / W) C_theta``, eq. ``kinematic_1``. Radians."""
    return np.arctan(np.asarray(dz1) / width)


def roll(dz2: np.ndarray, length: float, theta: np.ndarray) -> np.ndarray:
    """Roll ``phi`` from ``-S_phi = (DZ2 / L) C_theta C_phi``, eq. ``kinematic_2``. Radians."""
    return np.arctan(-(np.asarray(dz2) / length) * np.cos(theta))


def tilt(dz1: np.ndarray, dz2: np.ndarray, cell_size: tuple[float, float]
         ) -> tuple[np.ndarray, np.ndarray]:
    """Pitch and roll of cells from their drops, eqs. ``kinematic_1`` then ``kinematic_2``.

    ``tan(theta) = DZ1 / W``, ``tan(phi) = -(DZ2 / L) cos(theta)`` (docs/paper.md,
    "Cell kinematics"): the one place the chain drops -> pitch -> roll is written.

    Args:
      dz1, dz2: ``(...)`` drops ``Z1 - Z2`` and ``Z1 - Z4``, metres.
      cell_size: ``(W, L)``, metres.
    Returns:
      ``(theta, phi)``, two ``(...)`` arrays, radians.
    """
    theta = pitch(dz1, cell_size[0])
    return theta, roll(dz2, cell_size[1], theta)


def cell_angles(heights: np.ndarray, cell_size: tuple[float, float]
                ) -> tuple[np.ndarray, np.ndarray]:
    """Pitch and roll of every cell of a surface: `drops`, then `tilt`.

    Args:
      heights: ``(..., n+1, m+1)`` actuator heights, metres.
      cell_size: ``(W, L)``, metres.
    Returns:
      ``(theta, phi)``, two ``(..., n, m)`` arrays, radians.
    """
    return tilt(*drops(heights), cell_size)


def rotation(theta: np.ndarray, phi: np.ndarray) -> np.ndarray:
    """Cell-to-inertial rotation ``R = Ry(theta) Rx(phi)``, eq. ``rotation_matrix_euler``.

    Returns ``(..., 3, 3)``; its columns are the cell frame's axes in the inertial frame.
    """
    ct, st, cp, sp = np.cos(theta), np.sin(theta), np.cos(phi), np.sin(phi)
    zero = np.zeros_like(ct)
    return np.stack(
        [
            np.stack([ct, st * sp, cp * st], -1),
            np.stack([zero, cp, -sp], -1),
            np.stack([-st, ct * sp, ct * cp], -1),
        ],
        -2,
    )


def rotation_angles(rot: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pitch and roll of ``R = Ry(theta) Rx(phi)`` (the inverse of `rotation`), radians.

    The bottom row of eq. ``rotation_matrix_euler`` is ``(-S_theta, C_theta S_phi,
    C_theta C_phi)``. Args: ``rot (..., 3, 3)``. Returns two ``(...)`` arrays.
    """
    r = np.asarray(rot)
    theta = -np.arcsin(np.clip(r[..., 2, 0], -1.0, 1.0))
    return theta, np.arctan2(r[..., 2, 1], r[..., 2, 2])


def normal(dz1: np.ndarray, dz2: np.ndarray, width: float, length: float) -> np.ndarray:
    """Unit normal ``kappa / |kappa|``, ``kappa = [DZ1/W, DZ2/L, 1]`` (the paper's ``kappa``,
    Section "Cell Kinematics"). Returns ``(..., 3)``."""
    kappa = np.stack(np.broadcast_arrays(np.asarray(dz1) / width, np.asarray(dz2) / length,
                                         1.0), -1)
    return kappa / np.linalg.norm(kappa, axis=-1, keepdims=True)


def eom(
    theta: np.ndarray,
    phi: np.ndarray,
    velocity: np.ndarray | float = 0.0,
    *,
    gravity: float,
    viscous_friction: float | np.ndarray = 0.0,
) -> np.ndarray:
    """Horizontal acceleration of a point mass on a cell, eq. ``eom`` (rows x and y).

    ``xdd = g C_th C_ph^2 S_th - b xd``, ``ydd = -g C_th C_ph S_ph - b yd``. The z row of
    eq. ``eom`` follows from the object staying on the plane.

    Args:
      theta, phi: ``(...)`` pitch and roll of the cell under the object, radians.
      velocity: ``(..., 2)`` horizontal velocity, m/s.
      gravity: ``g``, m/s^2.
      viscous_friction: ``b``, viscous friction per unit mass, 1/s.
    Returns:
      ``(..., 2)`` acceleration, m/s^2.
    """
    ct, st, cp, sp = np.cos(theta), np.sin(theta), np.cos(phi), np.sin(phi)
    forcing = (gravity * ct * cp)[..., None] * np.stack([cp * st, -sp], -1)
    return forcing - np.asarray(viscous_friction)[..., None] * np.asarray(velocity)


def height_at(
    heights: np.ndarray, ij: np.ndarray, xy: np.ndarray, cell_size: tuple[float, float]
) -> np.ndarray:
    """Height of the surface at points ``xy`` lying on cells ``ij``, metres.

    The plane of cell ``(i, j)`` through its corners P1, P2, P4 (eq. ``four-actuators``):
    ``z = Z1 - DZ1 (x - i W) / W - DZ2 (y - j L) / L``.

    Args:
      heights: ``(n+1, m+1)`` actuator heights, metres.
      ij: ``(..., 2)`` int cell of each point (`Layout.cell_of`).
      xy: ``(..., 2)`` points, metres.
    """
    w, l_ = cell_size
    i, j = ij[..., 0], ij[..., 1]
    z1 = heights[i, j]
    u = xy[..., 0] / w - i
    v = xy[..., 1] / l_ - j
    return z1 - (z1 - heights[i + 1, j]) * u - (z1 - heights[i, j + 1]) * v


def length_update(
    dz1: np.ndarray, dz2: np.ndarray, reference: tuple[int, int]
) -> np.ndarray:
    """Actuator heights from per-column and per-row drops, eqs. ``Z_IA_A`` and ``Z_JA_A``
    (the sums' limits as docs/paper.md, correction 5, reads them).

    ``z[ia, ja] = zc[ia] + zr[ja]`` with ``zc[ia] = sum_{k=ia}^{ir-1} DZ1[k]`` for
    ``ia <= ir`` and ``zc[ia] = -sum_{k=ir+1}^{ia-1} DZ1[k]`` for ``ia >= ir+1`` (0-based);
    rows likewise. The reference cell sits level at height 0 and its own column's and
    row's drops are ignored. Every cell of the result is flat (eq. ``4-1``).

    Args:
      dz1: ``(..., n)`` drop ``Z1 - Z2`` of every column, metres.
      dz2: ``(..., m)`` drop ``Z1 - Z4`` of every row, metres.
      reference: ``(ir, jr)``, 0-based reference cell.
    Returns:
      ``(..., n+1, m+1)`` actuator heights, metres.
    """
    ir, jr = reference
    return (_edge_heights(np.asarray(dz1, float), ir)[..., :, None]
            + _edge_heights(np.asarray(dz2, float), jr)[..., None, :])


def _edge_heights(drop: np.ndarray, r: int) -> np.ndarray:
    """One axis of eqs. ``Z_IA_A`` / ``Z_JA_A``: ``(..., k)`` drops to ``(..., k+1)`` heights."""
    s = np.zeros(drop.shape[:-1] + (drop.shape[-1] + 1,))
    np.cumsum(drop, axis=-1, out=s[..., 1:])  # s[a] = sum_{k < a} drop[k]
    a = np.arange(drop.shape[-1] + 1)
    return np.where(a <= r, s[..., r : r + 1], s[..., r + 1 : r + 2]) - s


def single_cell_heights(dz1: np.ndarray, dz2: np.ndarray, stroke: float) -> np.ndarray:
    """Corner heights that tilt one cell about its mid-axes (Section "Elementary Reference
    Point Control"; the paper's ``Z4`` line corrected, docs/paper.md, correction 2).

    ``Z1 = l/2 + DZ1/2 + DZ2/2``, ``Z2 = l/2 - DZ1/2 + DZ2/2``, ``Z4 = l/2 + DZ1/2 - DZ2/2``,
    ``Z3 = Z2 + Z4 - Z1``.

    Returns ``(..., 2, 2)`` actuator heights on the cell's own 2 x 2 actuator grid, metres.
    """
    dz1, dz2 = np.broadcast_arrays(np.asarray(dz1, float), np.asarray(dz2, float))
    h = np.empty(dz1.shape + (2, 2))
    h[..., 0, 0] = stroke / 2 + dz1 / 2 + dz2 / 2
    h[..., 1, 0] = stroke / 2 - dz1 / 2 + dz2 / 2
    h[..., 0, 1] = stroke / 2 + dz1 / 2 - dz2 / 2
    h[..., 1, 1] = h[..., 1, 0] + h[..., 0, 1] - h[..., 0, 0]
    return h
