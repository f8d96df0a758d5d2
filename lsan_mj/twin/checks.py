"""Cross-checks of the MuJoCo twin against the paper's kinematics.

`check_kinematics` drives the twin's actuators through random legal configurations (the
length update law, eqs. ``Z_IA_A``/``Z_JA_A``), lets the mechanism settle, and compares
every panel's pitch and roll with eqs. ``kinematic_1``/``kinematic_2`` on the commanded
drops; it also reports the corner constraints' residuals.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from lsan_mj import kinematics
from lsan_mj.scenario import Scenario
from lsan_mj.twin.model import actuator_params, build_model
from lsan_mj.twin.names import Addresses

__all__ = ["random_legal_heights", "panel_angles", "equality_residuals", "settle_time",
           "check_kinematics"]


def random_legal_heights(scenario: Scenario, rng: np.random.Generator) -> np.ndarray:
    """``(n+1, m+1)`` heights of a random legal configuration, metres.

    Random drops per column and row (uniform in ``[-l, l]``) through
    `kinematics.length_update`, then shifted by a common offset and, if needed, scaled
    so that every actuator height lies in the stroke ``[0, l]``. Every cell is flat.
    """
    layout = scenario.layout
    stroke = layout.stroke
    dz1 = rng.uniform(-stroke, stroke, layout.n)
    dz2 = rng.uniform(-stroke, stroke, layout.m)
    h = kinematics.length_update(dz1, dz2, scenario.reference)
    used = h[layout.actuator_mask]
    span = used.max() - used.min()
    scale = min(1.0, stroke / span) if span > 0 else 1.0
    h = (h - used.min()) * scale
    h *= rng.uniform(0.5, 1.0) if span > 0 else 1.0  # not always the full stroke
    h[~layout.actuator_mask] = 0.0
    return h


def panel_angles(data: mujoco.MjData, addresses: Addresses) -> tuple[np.ndarray, np.ndarray]:
    """Pitch and roll ``(C,)`` of the panels (``layout.cells`` order) from their world
    rotation, ``R = Ry(theta) Rx(phi)`` (eq. ``rotation_matrix_euler``), radians."""
    return kinematics.rotation_angles(data.xmat[addresses.panel_bodies].reshape(-1, 3, 3))


def equality_residuals(model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
    """Corner-constraint violations, metres, one per equality: the norm of its rows' gaps
    (a ``connect``'s 3-D gap, a ``rod`` corner's tendon length change)."""
    rows = data.efc_type[: data.nefc] == mujoco.mjtConstraint.mjCNSTR_EQUALITY
    pos, eq = data.efc_pos[: data.nefc][rows], data.efc_id[: data.nefc][rows]
    if not pos.size:
        return np.zeros(0)
    return np.sqrt(np.bincount(eq, pos * pos)[np.unique(eq)])


def settle_time(scenario: Scenario) -> float:
    """How long the twin is given to reach a new configuration, seconds.

    Ten servo lags plus five command lags, plus 1.2 x the slowest full-stroke move at
    the speed limit, plus 0.2 s for the panels' own motion to die out.
    """
    ap = actuator_params(scenario)
    t = 10 * ap.servo_lag + 5 * ap.time_constant + 0.2
    if scenario.actuators.speed_limit > 0:
        t += 1.2 * scenario.layout.stroke / scenario.actuators.speed_limit
    return t


def check_kinematics(scenario: Scenario, *, configs: int = 20, seed: int = 0,
                     corners: str = "shoe") -> dict:
    """Drive random legal configurations and compare the twin's panels with the paper.

    The bare surface (no objects) starts level at height 0; each configuration is
    commanded, held for `settle_time`, and measured. ``corners``: the model's corner
    design (`lsan_mj.twin.model.CORNER_DESIGNS`).

    Returns a JSON-ready dict: ``configs``, ``seed``, ``settle_time`` (s),
    ``max_pitch_error_deg``, ``max_roll_error_deg`` (largest over panels and
    configurations), ``per_cell`` (``[{"cell": [i, j], "pitch_deg", "roll_deg"}]``, the
    largest error of each panel), ``residual_rms_mm``, ``residual_max_mm`` (corner
    constraints, over all configurations), ``height_error_max_mm`` (tips against
    commands), ``warnings`` (MuJoCo warning count).
    """
    layout = scenario.layout
    model = build_model(scenario, with_objects=False, corners=corners)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    rng = np.random.default_rng(seed)
    adr = Addresses(model, layout)
    act_ids, tip_adr = adr.actuators, adr.slide_qpos
    steps = max(1, math.ceil(settle_time(scenario) / model.opt.timestep))
    cells = layout.cells
    worst = np.zeros((len(cells), 2))
    residuals, height_err = [], 0.0
    for _ in range(configs):
        h = random_legal_heights(scenario, rng)
        data.ctrl[act_ids] = h[tuple(layout.actuators.T)]
        for _ in range(steps):
            mujoco.mj_step(model, data)
        theta, phi = (a[tuple(cells.T)] for a in kinematics.cell_angles(h, layout.cell_size))
        t_twin, p_twin = panel_angles(data, adr)
        err = np.abs(np.stack([t_twin - theta, p_twin - phi], -1))
        worst = np.maximum(worst, err)
        residuals.append(equality_residuals(model, data))
        height_err = max(height_err, float(np.abs(data.qpos[tip_adr]
                                                  - h[tuple(layout.actuators.T)]).max()))
    res = np.concatenate(residuals)
    deg = np.degrees(worst)
    return {
        "scenario": scenario.name,
        "configs": configs,
        "seed": seed,
        "settle_time": settle_time(scenario),
        "max_pitch_error_deg": float(deg[:, 0].max()),
        "max_roll_error_deg": float(deg[:, 1].max()),
        "per_cell": [{"cell": [int(i), int(j)], "pitch_deg": float(a), "roll_deg": float(b)}
                     for (i, j), (a, b) in zip(cells, deg, strict=True)],
        "residual_rms_mm": float(1e3 * np.sqrt(np.mean(res ** 2))) if res.size else 0.0,
        "residual_max_mm": float(1e3 * res.max()) if res.size else 0.0,
        "height_error_max_mm": 1e3 * height_err,
        "warnings": int(data.warning.number.sum()),
    }
