"""The twin against textbook mechanics (closed forms, not our own code).

* block on a static incline: stays iff tan(theta) <= mu, else s(t) = g (sin - mu cos) t^2 / 2;
* solid sphere rolling without slipping: a = (5/7) g sin(theta);
* actuator: first-order lag z(t) = dz (1 - exp(-t / tau)); a long move at the speed limit.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest
from tilted_cell import place_on_tilt, tilt_commands

from lsan_mj import scenario as sc
from lsan_mj.twin import creep
from lsan_mj.twin import model as mdl

G = 9.81


def _incline(shape: str, mu: float, tan_theta: float, size: float = 0.1,
             contact: str = "default", twin: str = "", y: float = 2.0):
    """A 1-cell surface tilted about y (west high) and held there by its actuators; the
    object set at rest on the plane, 1 m from the west edge, at ``y`` (2 m: on the seam
    of the panel's plate and the NW shoe's, 1 m: on the panel's plate), aligned with the
    panel. ``contact``: the ``[twin] contact`` mode; ``twin``: further ``[twin]`` lines."""
    s = sc.parse(f"""
[surface]
columns = 1
rows = 1
cell = [4.0, 4.0]
stroke = {max(4.0 * tan_theta, 0.1)}
[reference]
cell = [1, 1]
[objects]
positions = [[3.5, 2.0]]
shape = "{shape}"
size = {size}
friction = {mu}
viscous_friction = 0.0
[twin]
contact = "{contact}"
{twin}
""")
    m = mdl.build_model(s)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    tilt_commands(m, d, tan_theta)
    for _ in range(300):  # the object waits at the low east end while the panel tilts
        mujoco.mj_step(m, d)
    start, downhill, theta = place_on_tilt(m, d, shape, size, tan_theta, y)
    mujoco.mj_forward(m, d)
    return m, d, downhill, start, theta


def _run(m, d, seconds, start, downhill, adr):
    times, dist = [], []
    for _ in range(round(seconds / m.opt.timestep)):
        mujoco.mj_step(m, d)
        times.append(d.time)
        dist.append(float(np.dot(d.qpos[adr : adr + 3] - start, downhill)))
    return np.array(times), np.array(dist)


CONTACT = pytest.mark.parametrize("contact", ["default", "friction"])


@CONTACT
@pytest.mark.parametrize("mu,tan_theta", [(0.3, 0.5), (0.1, 0.4), (0.0, 0.25)])
def test_block_slides_with_textbook_acceleration(mu, tan_theta, contact):
    m, d, downhill, start, theta = _incline("box", mu, tan_theta, contact=contact)
    adr = m.jnt_qposadr[m.joint("obj_0").id]
    t0 = d.time
    t, s = _run(m, d, 0.8, start, downhill, adr)
    expected = G * (np.sin(theta) - mu * np.cos(theta)) * (t - t0) ** 2 / 2
    np.testing.assert_allclose(s[-1], expected[-1], rtol=0.02)
    assert d.warning.number.sum() == 0


def test_effective_friction_above_the_angle_within_one_percent_in_friction_mode():
    # mu_eff from the fitted acceleration g (sin - mu_eff cos) after a 0.2 s transient.
    for mu, tan_theta in [(0.3, 0.5), (0.1, 0.4), (0.3, 0.32)]:
        m, d, downhill, start, theta = _incline("box", mu, tan_theta, contact="friction")
        adr = m.jnt_qposadr[m.joint("obj_0").id]
        t0 = d.time
        t, s = _run(m, d, 0.8, start, downhill, adr)
        late = t - t0 > 0.2
        acc = 2 * np.polyfit(t[late] - t0, s[late], 2)[0]
        mu_eff = (np.sin(theta) - acc / G) / np.cos(theta)
        assert mu_eff == pytest.approx(mu, rel=0.01), (mu, tan_theta, mu_eff)


# Largest creep allowed, m/s: "default" (MuJoCo's soft contacts, measured 0.1-0.9 mm/s,
# scripts/creep_study.py) against "friction" (the noslip mode, issue 7: <= 0.02 mm/s). The
# friction mode's case sits on the panel's own plate (on the seam with a shoe's plate,
# objects with mu <= 0.05 creep 0.1-0.3 mm/s: README "The MuJoCo twin").
CREEP_LIMIT = {"default": 1e-3, "friction": 2e-5}


@CONTACT
@pytest.mark.parametrize("mu,tan_theta", [(0.3, 0.29), (0.5, 0.25), (0.02, 0.01)])
def test_block_stays_put_below_the_friction_angle(mu, tan_theta, contact):
    y = 2.0 if contact == "default" else 1.0
    m, d, downhill, start, theta = _incline("box", mu, tan_theta, contact=contact, y=y)
    adr = m.jnt_qposadr[m.joint("obj_0").id]
    _run(m, d, 0.2, start, downhill, adr)  # let the contact load up
    p0 = d.qpos[adr : adr + 3].copy()
    _run(m, d, 1.0, start, downhill, adr)
    creep = float(np.dot(d.qpos[adr : adr + 3] - p0, downhill)) / 1.0
    # Soft contacts creep (MuJoCo docs, "Contact"); scripts/creep_study.py measures it
    # (models/README.md). A sliding block would have moved g (sin - mu cos) / 2 >= 0.1 m.
    assert abs(creep) < CREEP_LIMIT[contact], f"creep {creep * 1e3:.4f} mm/s"


@CONTACT
@pytest.mark.parametrize("tan_theta", [0.1, 0.3, 0.5])
def test_sphere_rolls_without_slipping_at_five_sevenths_g_sin(tan_theta, contact):
    m, d, downhill, start, theta = _incline("sphere", 0.5, tan_theta, contact=contact)
    adr = m.jnt_qposadr[m.joint("obj_0").id]
    t0 = d.time
    t, s = _run(m, d, 0.8, start, downhill, adr)
    expected = (5.0 / 7.0) * G * np.sin(theta) * (t - t0) ** 2 / 2
    np.testing.assert_allclose(s[-1], expected[-1], rtol=0.02)


@pytest.mark.parametrize("contact,c", [("friction", 0.01), ("default", 0.001)])
@pytest.mark.parametrize("tan_theta", [0.1, 0.5])
def test_rolling_friction_slows_the_sphere_to_its_closed_form(tan_theta, contact, c):
    # [twin] rolling_friction c: a torque c r N against rolling, so m a = m g sin - F and
    # I a / r = F r - c r m g cos with I = 2/5 m r^2: a = (5/7) g (sin - c cos).
    # Measured: the friction mode within 0.5 % up to c = 0.01; the default contact's soft
    # rolling constraint gives part of the torque way (+1.2 % at c = 0.001, tan 0.1;
    # +3.4 % at c = 0.01), docs/twin.md "Sleeping islands".
    m, d, downhill, start, theta = _incline("sphere", 0.5, tan_theta, contact=contact,
                                            twin=f"rolling_friction = {c}")
    adr = m.jnt_qposadr[m.joint("obj_0").id]
    t0 = d.time
    t, s = _run(m, d, 0.8, start, downhill, adr)
    a = (5.0 / 7.0) * G * (np.sin(theta) - c * np.cos(theta))
    np.testing.assert_allclose(s[-1], a * (t[-1] - t0) ** 2 / 2, rtol=0.02)


def test_rolling_friction_holds_the_sphere_below_its_slope():
    # tan 0.005 < c = 0.01 in the friction mode: held (measured 6 um in 2 s; without it the
    # sphere rolls (5/7) g sin t^2 / 2 = 7 cm).
    m, d, downhill, start, theta = _incline("sphere", 0.5, 0.005, contact="friction",
                                            twin="rolling_friction = 0.01")
    adr = m.jnt_qposadr[m.joint("obj_0").id]
    t, s = _run(m, d, 2.0, start, downhill, adr)
    assert abs(s[-1]) < 1e-4


def _lift(time_constant: float, speed: float, force: float, gravity: float, step: float):
    s = sc.parse(f"""
[surface]
columns = 1
rows = 1
cell = [0.3, 0.3]
stroke = 0.1
[reference]
cell = [1, 1]
[objects]
positions = [[0.15, 0.15]]
[actuators]
time_constant = {time_constant}
speed_limit = {speed}
force_limit = {force}
[physics]
gravity = {gravity}
""")
    m = mdl.build_model(s, with_objects=False)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    d.ctrl[:] = step  # all four corners: a level lift, planarity kept
    adr = m.jnt_qposadr[m.joint("slide_0_0").id]
    t, z = [], []
    for _ in range(round(3.0 / m.opt.timestep)):
        mujoco.mj_step(m, d)
        t.append(d.time)
        z.append(d.qpos[adr])
    return np.array(t), np.array(z)


@pytest.mark.parametrize("tau", [0.2, 0.5])
def test_actuator_step_follows_first_order_lag(tau):
    step = 0.05
    t, z = _lift(tau, 0.0, 0.0, 9.81, step)
    expected = step * (1 - np.exp(-t / tau))
    assert np.abs(z - expected).max() < 0.02 * step


def test_long_move_runs_at_the_speed_limit():
    v = 0.023  # m/s, Firgelli L12-I (paper)
    t, z = _lift(0.0, v, 43.0, 0.0, 0.09)  # no gravity: no load on the motor
    mid = (z > 0.02) & (z < 0.07)
    speed = np.polyfit(t[mid], z[mid], 1)[0]
    assert speed == pytest.approx(v, rel=0.02)
    # With the panel's weight the climb is slower than the no-load speed, as on a DC motor.
    t, z = _lift(0.0, v, 43.0, 9.81, 0.09)
    mid = (z > 0.02) & (z < 0.07)
    assert np.polyfit(t[mid], z[mid], 1)[0] < v


# Issue 14: the friction mode at steep slopes (`lsan_mj.twin.creep.Incline`, any direction);
# scripts/friction_study.py measures every shape and direction up to mu 1.0 (docs/twin.md).
FRICTION = sc.TwinConfig(**sc.CONTACT_MODES["friction"])


@pytest.mark.parametrize("shape,mu,direction", [("box", 0.6, 0.0), ("box", 0.6, np.pi / 4),
                                                ("cylinder", 1.0, 0.3)])
def test_friction_mode_holds_below_the_angle_at_steep_slopes(shape, mu, direction):
    # Issue 14: a box along a cell axis at tan 0.95 mu = 0.57 crept 1.55 mm/s (impratio 1).
    v = creep.rest_test(shape, 0.1, 1.0, mu, 0.95 * mu, direction=direction, twin=FRICTION)
    assert abs(v) < 2e-5, f"creep {v * 1e3:.4f} mm/s"


@pytest.mark.parametrize("shape,direction", [("box", 0.0), ("box", 0.3), ("box", np.pi / 4),
                                             ("cylinder", np.pi / 4), ("half-sphere", 0.3)])
def test_friction_mode_slides_at_mu_just_above_the_angle(shape, direction):
    # Issue 14: a box along a cell axis at tan 1.05 mu read mu_eff -3.7 % (impratio 1); off
    # the axis -2.1 / -2.4 % (17 degrees, diagonal) and a half-sphere -1.0 % with MuJoCo's
    # solimp, the friction preset's (0.01, 0.99, 0.5 mm) impedance within 0.01 / 0.07 %.
    mu = 0.6
    mu_eff = creep.slide_test(shape, 0.1, 1.0, mu, 1.05 * mu, direction=direction,
                              twin=FRICTION)
    assert mu_eff == pytest.approx(mu, rel=0.01)


def test_friction_mode_box_slides_without_hopping():
    # Issue 14: with MuJoCo's solimp a box sliding on the diagonal had no contact in 74 of
    # 300 steps and rocked at 0.35 rad/s rms. Coulomb sliding on a plane: the normal force is
    # m g cos(theta) at every instant and the box does not turn.
    mu, tan = 0.6, 0.63
    inc = creep.Incline("box", 0.1, 1.0, mu, tan, direction=np.pi / 4, twin=FRICTION)
    m, d = inc.model, inc.data
    shell = m.body("obj_0_shell").id
    inc.record(0.2)
    normal, spin, f = [], [], np.zeros(6)
    for _ in range(150):
        mujoco.mj_step(m, d)
        total = 0.0
        for i in range(d.ncon):
            mujoco.mj_contactForce(m, d, i, f)
            total += abs(f[0])
        normal.append(total)
        spin.append(np.linalg.norm(d.cvel[shell][:3]))
    assert min(normal) == pytest.approx(9.81 / np.hypot(1.0, tan), rel=0.01)
    assert max(normal) == pytest.approx(9.81 / np.hypot(1.0, tan), rel=0.01)
    assert max(spin) < 1e-3, f"rocks at {max(spin):.4f} rad/s"


def test_contact_impedance_is_a_twin_key_with_a_clear_error():
    # [twin] solimp = [dmin, dmax, width m]: the friction preset's, overridable, checked.
    base = ('[surface]\ncolumns = 1\nrows = 1\n[reference]\ncell = [1, 1]\n'
            '[objects]\npositions = [[0.1, 0.1]]\n[twin]\ncontact = "friction"\n')
    assert sc.parse(base).twin.solimp == sc.CONTACT_MODES["friction"]["solimp"]
    assert sc.parse(base + "solimp = [0.5, 0.9, 0.002]\n").twin.solimp == (0.5, 0.9, 0.002)
    with pytest.raises(sc.ScenarioError, match=r"solimp.*1\.5"):
        sc.parse(base + "solimp = [0.01, 1.5, 0.001]\n")
    with pytest.raises(sc.ScenarioError, match=r"solimp.*3 values"):
        sc.parse(base + "solimp = [0.01, 0.99]\n")


def test_friction_sweep_breaks_away_within_one_percent_of_the_angle():
    # Issue 14: friction-sweep's rig (lsan_mj.validate.friction_sweep) in the friction mode,
    # a 0.1 m, 1 kg object at rest at 0.99 mu and moving at 1.01 mu: a box at mu 0.6 along
    # a cell axis, a half-sphere on the diagonal, and the two cells whose slide runs ahead
    # in its first 0.3 s (a box at mu 0.6 on the diagonal, a cylinder at mu 1.0 17 degrees
    # off the axis: split a = 1 / (1 + tan 0.3)), which the earlier speed-ratio test missed.
    from lsan_mj.validate import friction_sweep as fs

    for shape, mu, a in (("box", 0.6, 1.0), ("half-sphere", 0.6, 0.5), ("box", 0.6, 0.5),
                         ("cylinder", 1.0, 1.0 / (1.0 + np.tan(0.3)))):
        points = [{"shape": shape, "mu": mu, "a": a, "slope": r * mu} for r in (0.99, 1.01)]
        rest, slide = fs.break_away_task(fs.RIG_BASE, "friction", points, 1)
        assert (rest["moves"], slide["moves"]) == (False, True), (shape, rest, slide)
