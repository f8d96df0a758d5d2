"""The kinematic surface (``[twin] surface = "kinematic"``): panels posed from the actuator
model every physics step, only the objects solved.

The model holds no actuator: each tip's slide and position servo (the mechanism's
``tip_*``, ``slide_*``, ``act_*``: first-order lag, speed and force limits,
`actuator_params`; each tip moving its share of the panels' and shoes' inertia, weight
compensated) is integrated outside MuJoCo (`lsan_mj.twin.model.tip_servos`: MuJoCo's own
step of those tips, to 1e-9 m; compiled with the posing, `kinematic_jit`, where numba
imports), its state in ``data.userdata`` (`KinematicSurface`: commands,
heights, velocities, filter states, forces), so it is reset, copied and saved with the
``MjData``. Each cell is one mocap body ``cell_{i}_{j}`` at its SW tip instead of hinges,
shoes and corner equalities, holding the full model's plates (geoms ``cell_{i}_{j}`` and,
for the corner seam designs, ``shoe_{i}_{j}_{c}`` at its other three corners); with
``visual`` each tip is a mocap body ``tip_{ia}_{ja}`` holding its rod (the videos' copy).
The twin's own model (not ``visual``) holds, where fewer than the cells, a pool of ``4 N``
such bodies instead (`pool_size`: ``plates_{p}``, plates ``plates_{p}_{c}``), bound every
step to the cells near the objects, the only ones that collide (the same trajectory bit
for bit; 15-20 % less of MuJoCo's step on S(32,32) with 100 objects, measured).
`KinematicSurface` poses them before every step from the tips' heights with the paper's
kinematics (a cell is the plane through P1, P2, P4, rotated by ``R = Ry(theta) Rx(phi)``,
eqs. ``kinematic_1``, ``kinematic_2``, ``rotation_matrix_euler``:
`lsan_mj.kinematics.drops`, ``tilt``, ``rotation``), the corner plates moved to the
tilted cell's corners.

A mocap body moves by teleport: MuJoCo's contact sees it at rest. `KinematicSurface.step`
therefore gives the contact solver the plates' motion too: between ``mj_step1`` and
``mj_step2`` it shifts the reference acceleration of every plate contact row by
``-(B dv + da)``, the plate's velocity and acceleration along the row (MuJoCo's
``aref = -B v - K I (r - margin)``, MuJoCo docs, "Constraint model"; ``B`` is
``efc_KBIP[:, 1]``), so the constraint sees the object's motion relative to the moving
plate: a rising panel lifts its objects, a moving tilted one carries them as the
mechanism does.

Nothing pushes back on the tips: the load of the objects never reaches the
servos (the force limits act on the tips alone), and the plates have infinite inertia
(objects sink the same depth into every plate). Deviation from the full mechanism:
docs/twin.md "Kinematic surface".
"""

from __future__ import annotations

import mujoco
import numpy as np

from lsan_mj import kernel as _kernel
from lsan_mj import kinematics
from lsan_mj.layout import CORNERS
from lsan_mj.scenario import Scenario
from lsan_mj.twin.model import tip_servos
from lsan_mj.twin.model.params import PanelParams
from lsan_mj.twin.model.surface import _plates, _rod
from lsan_mj.twin.names import PROXY, Addresses
from lsan_mj.twin.names import name as _name

__all__ = ["KinematicSurface", "is_kinematic", "pool_size"]


def is_kinematic(scenario: Scenario) -> bool:
    """Whether the scenario's twin runs the kinematic surface (``[twin] surface``)."""
    return scenario.twin.surface == "kinematic"


TIP_STATE = ("ctrl", "height", "velocity", "act", "force")
"""The tips' state in ``data.userdata``, one ``(A,)`` block each in this order (layout.actuators
order): commands (m), heights (m), velocities (m/s), command filter states (m), the servo
forces of the last step (N)."""


def _kinematic_panels(spec: mujoco.MjSpec, scenario: Scenario, pp: PanelParams, *,
                      visual: bool = True) -> None:
    """Room for the tips' state (`TIP_STATE`, in ``userdata``) and one mocap body per cell
    holding its plates, at the level pose; ``visual``: with the plates' visual copies and
    the tips as mocap bodies holding their rods (the twin's own model leaves them out:
    nothing renders it, and the visual plates' kinematics cost a quarter of a step on
    S(32,32), measured with MuJoCo tips)."""
    layout = scenario.layout
    w, l_ = layout.cell_size
    spec.nuserdata = len(TIP_STATE) * len(layout.actuators)
    world = spec.worldbody
    for ia, ja in layout.actuators if visual else ():
        tip = world.add_body(name=_name("tip", ia, ja), pos=[ia * w, ja * l_, 0.0], mocap=True)
        _rod(spec, tip, scenario, pp)
    vis = spec.find_default("visual") if visual else None
    col = spec.find_default("panel")
    pool = pool_size(scenario, visual=visual)
    for p, (i, j) in enumerate(layout.cells[:pool]):
        # A cell's body, or (a pool) a proxy, first at the level pose of the cell of its
        # number; `KinematicSurface` moves it to the cells near the objects every step.
        panel = world.add_body(name=_name("cell", i, j), pos=[i * w, j * l_, 0.0], mocap=True)
        # The corner plates at the level cell's corners; `KinematicSurface.pose` moves
        # them to the tilted cell's corners every step.
        _plates(panel, pp, w, l_, i, j, vis, col, all_corners=True)
        if pool is not None:  # a proxy serves every cell: its own names
            panel.name = _name(PROXY, p)
            for c, geom in enumerate(panel.geoms):
                geom.name = _name(PROXY, p, c)


def pool_size(scenario: Scenario, *, visual: bool) -> int | None:
    """How many collision proxies the kinematic twin's model holds instead of one body per
    cell: ``4 N`` (each object's bounding square, `NEAR_REACH`, touches at most 2 x 2
    cells, and only those collide), where that is fewer than the cells and the model is
    the twin's own (not ``visual``: the videos' copy shows every cell). None: one body per
    cell. On S(32,32) with 100 objects the 400 proxies save 15-20 % of MuJoCo's step
    (kinematics, broad phase; docs/benchmarks.md, "Kinematic surface")."""
    count = 4 * scenario.n_objects
    return None if visual or not 0 < count < len(scenario.layout.cells) else count


def tilt_quaternion(theta: np.ndarray, phi: np.ndarray, out: np.ndarray | None = None
                    ) -> np.ndarray:
    """``(..., 4)`` unit quaternion (w, x, y, z) of ``R = Ry(theta) Rx(phi)``
    (`kinematics.rotation`): the product of the half-angle quaternions about y and x
    (into ``out`` where given)."""
    ct, st = np.cos(0.5 * theta), np.sin(0.5 * theta)
    cp, sp = np.cos(0.5 * phi), np.sin(0.5 * phi)
    q = np.empty(np.shape(theta) + (4,)) if out is None else out
    np.multiply(ct, cp, out=q[..., 0])
    np.multiply(ct, sp, out=q[..., 1])
    np.multiply(st, cp, out=q[..., 2])
    np.multiply(-st, sp, out=q[..., 3])
    return q


_NEXT, _PREV = np.array([1, 2, 0]), np.array([2, 0, 1])  # cyclic axes of a cross product


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a x b`` over the last axis (``(..., 3)``, broadcast): `np.cross` without its
    axis handling (2.8x faster on a hundred contacts, measured)."""
    return a[..., _NEXT] * b[..., _PREV] - a[..., _PREV] * b[..., _NEXT]


def _rotation(theta: np.ndarray, phi: np.ndarray) -> np.ndarray:
    """`kinematics.rotation` of ``(a,)`` angles, filled in place of its nested
    ``np.stack`` (the same products, bit-identical; a tenth of `pose`'s numpy calls)."""
    ct, st, cp, sp = np.cos(theta), np.sin(theta), np.cos(phi), np.sin(phi)
    rot = np.empty(theta.shape + (3, 3))
    rot[:, 0, 0], rot[:, 0, 1], rot[:, 0, 2] = ct, st * sp, cp * st
    rot[:, 1, 0], rot[:, 1, 1], rot[:, 1, 2] = 0.0, cp, -sp
    rot[:, 2, 0], rot[:, 2, 1], rot[:, 2, 2] = -st, ct * sp, ct * cp
    return rot


_ELLIPTIC = np.arange(3)  # an elliptic contact's rows: normal, tangent 1, tangent 2
_PYRAMID_T = np.array([0, 0, 1, 1])  # a pyramidal contact's rows: tangent of each edge
_PYRAMID_SIGN = np.array([1.0, -1.0, 1.0, -1.0])  # and its sign
NEAR_REACH = 2.0
"""Object sizes (bounding radii) around an object's centre within which `KinematicSurface`
poses the plates every step (ours: twice what the object can touch)."""


class KinematicSurface:
    """Steps a kinematic-surface model: the tips' servos (`tip_servos`), the plates posed
    from them (`prepare`), the objects (MuJoCo).

    Every cell's mocap body sits at its SW tip (P1) with the cell's rotation; for the
    corner seam designs its plates at P2, P3, P4 move (``model.geom_pos``, in the body
    frame) to those corners of the tilted cell, as the mechanism's shoes do. The tips'
    state lives in ``data.userdata`` (`TIP_STATE`): ``data.userdata[surface.ctrl_adr]``
    are the commands (m; the mechanism's ``data.ctrl``), ``height_adr`` the heights (m;
    its slides' ``qpos``), ``force_adr`` the servo forces (N; its ``actuator_force``),
    each ``(A,)`` in ``layout.actuators`` order; a reset ``MjData`` (zeros) is the level
    surface at rest.

    Args:
      model: a compiled model of `lsan_mj.twin.model.build_spec` for a scenario with
        ``[twin] surface = "kinematic"`` (or dm_control's wrapper around one); its
        ``geom_pos`` is changed by `pose`.
      scenario: the scenario it was built for (its layout and actuators).
      kernel: `prepare` and `carry` compiled (`lsan_mj.twin.model.kinematic_jit`) or numpy, as
        `lsan_mj.kernel.compiles` picks (one of `lsan_mj.kernel.ENGINES`; ``"auto"``:
        numba where it imports, unless env ``LSAN_KERNEL=numpy``).
    """

    def __init__(self, model: mujoco.MjModel, scenario: Scenario, kernel: str = "auto"):
        m = self.model = getattr(model, "ptr", model)
        self._jit = None  # the compiled prepare and carry (kinematic_jit), where picked
        if _kernel.compiles(kernel):
            from lsan_mj.twin.model import kinematic_jit

            self._jit = kinematic_jit
        self.layout = layout = scenario.layout
        self.servos = tip_servos.tip_servo_params(scenario)
        adr = Addresses(m, layout)
        n_act = len(layout.actuators)
        if m.nuserdata != len(TIP_STATE) * n_act:
            raise ValueError(f"the model's userdata holds {m.nuserdata} numbers, the tips' "
                             f"state {len(TIP_STATE)} x {n_act}: it was not built with "
                             "[twin] surface = \"kinematic\" for this layout")
        (self.ctrl_adr, self.height_adr, self._vel_adr, self._act_adr,
         self.force_adr) = np.arange(len(TIP_STATE) * n_act).reshape(len(TIP_STATE), n_act)
        self._grid = np.zeros(layout.actuator_mask.shape)
        self._no_acc = np.zeros(n_act)  # `pose` without accelerations, compiled
        self._ia, self._ja = layout.actuators[:, 0], layout.actuators[:, 1]
        self._ci, self._cj = layout.cells[:, 0], layout.cells[:, 1]
        # A pool of collision proxies (`pool_size`), where the model has one, else the
        # cells' bodies: `prepare` binds the cells near the objects to the proxies.
        pool = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, _name(PROXY, p))
                for p in range(len(layout.cells))]
        pool = np.array(pool[:pool.index(-1)] if -1 in pool else pool, int)
        self._pooled = len(pool) > 0
        self._proxy_mocap = np.zeros(0, np.int32)  # (P,) and (P, per K) where pooled
        self._proxy_geoms = np.zeros((0, 1), np.int64)
        body = pool if self._pooled else adr.panel_bodies
        self._mocap = m.body_mocapid[body]
        if (self._mocap < 0).any():
            raise ValueError("the model's panels are not mocap bodies: it was not built "
                             "with [twin] surface = \"kinematic\"")
        # The tips' mocap bodies (their rods), where the model has them (videos' copy).
        tips = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, _name("tip", ia, ja))
                for ia, ja in layout.actuators]
        self._tip_mocap = m.body_mocapid[tips] if min(tips) >= 0 else None
        # Each cell's geoms: a collision plate per corner for the corner designs (in
        # corner order SW, SE, NE, NW), one otherwise, each followed by its visual copy
        # when the model has them.
        first = _name(PROXY, 0, 1) if self._pooled else _name("shoe", *layout.cells[0], 1)
        k = self._k = 4 if mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, first) >= 0 else 1
        n_geom = m.body_geomnum[body]
        if not (n_geom == n_geom[0]).all() or n_geom[0] not in (k, 2 * k):
            raise ValueError(f"the kinematic surface's cells must hold {k} plates (and "
                             f"their visual copies), got {n_geom[0]} geoms")
        per = n_geom[0] // k
        geoms = m.body_geomadr[body][:, None] + np.arange(per * k)  # (C, per K)
        self._corner_of = np.arange(per * k) // per  # corner of each of a cell's geoms
        w, l_ = layout.cell_size
        di = np.array([CORNERS[c][0] for c in range(k)])
        dj = np.array([CORNERS[c][1] for c in range(k)])
        self._level = np.stack([di * w, dj * l_, np.zeros(k)], -1)  # (K, 3) in the cell
        # Body-frame offset of each geom from its corner (the plate's shape, fixed).
        offset = m.geom_pos[geoms] - self._level[self._corner_of]
        c = len(layout.cells)
        if self._pooled:
            # The proxies' mocap ids and geoms; each cell's (C,), (C, per K), where
            # `prepare` binds it to a proxy (the proxies start at the first cells).
            self._proxy_mocap, self._proxy_geoms = self._mocap, geoms
            self._mocap = np.full(c, self._mocap[0])
            self._mocap[:len(pool)] = self._proxy_mocap
            geoms = np.tile(geoms[:1], (c, 1))
            geoms[:len(pool)] = self._proxy_geoms
            offset = np.tile(offset[:1], (c, 1, 1))  # the proxies' plates are the same
        self._geoms, self._offset = geoms, offset
        self._xy = np.stack([(self._ci[:, None] + di) * w,
                             (self._cj[:, None] + dj) * l_], -1)  # (C, K, 2) corners, m
        # Geom -> plate slot (cell * K + corner) for the contact velocities; -1 elsewhere.
        self._slot_of_geom = np.full(m.ngeom, -1)
        bound = self._proxy_geoms if self._pooled else geoms
        self._slot_of_geom[bound] = np.arange(len(bound))[:, None] * k + self._corner_of
        # Per step (`pose`), per plate (C, K): its corner (m, world), vertical velocity
        # (m/s) and acceleration (m/s^2); the cell's angular velocity (rad/s) and
        # acceleration (rad/s^2), world frame.
        self._origin = np.zeros((c, k, 3))
        self._wa = np.zeros((2, c, 3))
        self._w, self._alpha = self._wa  # views
        self._vaz = np.zeros((2, c * k))
        self._vz, self._az = self._vaz.reshape(2, c, k)  # views
        # Which cells to pose (`near`): the cell index of every (i, j), -1 off the mask;
        # the objects' free joints (their x, y).
        self._bounds = np.array([[layout.n + 1], [layout.m + 1]])  # (2, 1): i, j
        self._cell_wl = np.array(layout.cell_size)[:, None]  # (2, 1): W, L, m
        self._cell_index = np.full((layout.n + 2, layout.m + 2), -1)
        self._cell_index[self._ci + 1, self._cj + 1] = np.arange(c)
        free = np.flatnonzero(m.jnt_type == mujoco.mjtJoint.mjJNT_FREE)
        self._obj_xy = m.jnt_qposadr[free][:, None] + np.arange(2)
        # The objects' size: the largest bounding radius of their geoms, m.
        obj_geoms = np.isin(m.geom_bodyid, m.jnt_bodyid[free]) | np.isin(
            m.body_parentid[m.geom_bodyid], m.jnt_bodyid[free])
        self._size = float(m.geom_rbound[obj_geoms].max(initial=0.0))
        self._reach = NEAR_REACH * self._size * np.array([-1.0, 1.0])  # m
        # Each cell's P1, P2, P4 tips (indices into layout.actuators), and the plate
        # corners on their plane: P1, P2, P3 = P2 + P4 - P1 (eq. ``four-actuators``), P4.
        tip_index = np.full(layout.actuator_mask.shape, -1)
        tip_index[self._ia, self._ja] = np.arange(n_act)
        self._corner_tips = np.stack([tip_index[self._ci, self._cj],
                                      tip_index[self._ci + 1, self._cj],
                                      tip_index[self._ci, self._cj + 1]], -1)  # (C, 3)
        self._plane = np.array([[1.0, 0.0, -1.0, 0.0], [0.0, 1.0, 1.0, 0.0],
                                [0.0, 0.0, 1.0, 1.0]])[:, :k]  # (3, K): P1, P2, P4 -> corners
        # `step` lets only the cells `near` an object collide (the others are not posed):
        # their bodies' (or proxies') conaffinity, the rest 0, so the broadphase skips
        # them (a third of the collision time on S(32,32) with 100 objects).
        self._panel_bodies = body
        self._affinity = m.body_conaffinity[body].copy()
        self._posed = False
        self._out = np.zeros((len(TIP_STATE), n_act))  # `kinematic_jit.prepare`'s scratch

    def near(self, data: mujoco.MjData) -> np.ndarray:
        """Indices (into ``layout.cells``) of the cells an object can touch this step:
        those under its bounding square, `NEAR_REACH` object sizes around its centre
        (plates do not reach past their cell's edges, docs/seams.md, and an object moves
        far less than its size in a step)."""
        # (N, 2, 2): each object's lowest and highest i, then j, in _cell_index.
        ij = np.floor((data.qpos[self._obj_xy][..., None] + self._reach) / self._cell_wl
                      ).astype(int)
        ij += 1
        np.minimum(np.maximum(ij, 0, out=ij), self._bounds, out=ij)
        mark = np.zeros(len(self._ci) + 1, bool)  # the last: off the mask (index -1)
        mark[self._cell_index[ij[:, 0, [0, 0, 1, 1]], ij[:, 1, [0, 1, 0, 1]]]] = True
        return np.flatnonzero(mark[:-1])

    def pose(self, data: mujoco.MjData, cells: np.ndarray | None = None,
             acc: np.ndarray | None = None) -> None:
        """Set the mocap poses and plates of ``cells`` (indices into ``layout.cells``;
        None: every cell, not with a pool of proxies) from the tips' heights
        (``data.userdata``), and the plates' motion over the coming step for `carry`.

        The plates move with the tips: at their velocity at the step's start, with their
        acceleration ``acc`` ``(A,)`` m/s^2 over the step (`step` passes the servos'; None:
        at rest), as the semi-implicit Euler step moves them, ``dt (v + dt acc)``.
        """
        if cells is None and self._pooled:
            raise ValueError("a pool of collision proxies holds only the cells near the "
                             "objects: `prepare` binds and poses them")
        a = np.arange(len(self._ci)) if cells is None else np.asarray(cells, int)
        dt = self.model.opt.timestep
        u = data.userdata
        h = u[self.height_adr]
        if self._tip_mocap is not None:
            data.mocap_pos[self._tip_mocap, 2] = h
        if self._jit is not None:
            self._jit.pose(a, h, u[self._vel_adr], self._no_acc if acc is None else acc,
                           self._corner_tips, self._xy, self._plane, self._offset, self._geoms,
                           self._corner_of, self._mocap, dt, *self.layout.cell_size,
                           data.mocap_pos, data.mocap_quat, self.model.geom_pos, self._origin,
                           self._wa, self._vz, self._az)
            return
        # Heights, velocities, accelerations of each cell's P1, P2, P4 (3, a, 3).
        tips = self._corner_tips[a]
        # One buffer (5, a, 3): heights, velocities, accelerations of the tips; then the
        # tips' heights after dt at v and after a further dt at v + dt acc.
        buf = np.zeros((5,) + tips.shape)
        zva = buf[:3]
        np.take(h, tips, out=buf[0])
        np.take(u[self._vel_adr], tips, out=buf[1])
        if acc is not None:
            np.take(acc, tips, out=buf[2])
        z1 = np.add(buf[0], dt * buf[1], out=buf[3])
        np.add(z1, dt * (buf[1] + dt * buf[2]), out=buf[4])
        zs = buf[[0, 3, 4]]
        # The cells' tilt now, after dt, after 2 dt (`kinematics.tilt`): their angular
        # velocity and its change.
        theta, phi = kinematics.tilt(zs[..., 0] - zs[..., 1], zs[..., 0] - zs[..., 2],
                                     self.layout.cell_size)  # (3, a) each
        z = zva @ self._plane  # (3, a, K): the plate corners' heights, velocities, accelerations
        corners = self._origin[a]  # (a, K, 3), a copy, stored back below
        corners[..., :2] = self._xy[a]
        corners[..., 2] = z[0]
        mocap = self._mocap[a]
        data.mocap_pos[mocap] = corners[:, 0]
        data.mocap_quat[mocap] = tilt_quaternion(theta[0], phi[0])
        if self._k > 1:
            rot = _rotation(theta[0], phi[0])  # (a, 3, 3) cell -> world
            local = np.matmul(corners - corners[:, :1], rot)  # R^T d, as rows
            self.model.geom_pos[self._geoms[a]] = self._offset[a] + local[:, self._corner_of]
        # Angular velocity over this step and the next, theta' y + phi' x' (x' = Ry(theta)
        # x, the roll axis of R = Ry(theta) Rx(phi)); its change, the acceleration.
        td, pd = (theta[1:] - theta[:2]) / dt, (phi[1:] - phi[:2]) / dt
        omega = np.empty(td.shape + (3,))  # (2, a, 3)
        np.multiply(pd, np.cos(theta[:2]), out=omega[..., 0])
        omega[..., 1] = td
        np.multiply(-pd, np.sin(theta[:2]), out=omega[..., 2])
        self._w[a] = omega[0]
        self._alpha[a] = (omega[1] - omega[0]) / dt
        self._origin[a] = corners
        self._vz[a] = z[1]
        self._az[a] = z[2]

    def carry(self, data: mujoco.MjData) -> None:
        """Give every plate contact's rows the plate's motion (after ``mj_step1``: this
        step's contacts, ``efc_vel`` and ``efc_aref``): the row then targets the object's
        velocity and acceleration relative to the plate, ``J qacc = aref - B dv - da``
        with ``dv``, ``da`` the plate's velocity and acceleration along the row as the
        row measures them (geom2's relative to geom1's)."""
        ncon = data.ncon
        if not ncon:
            return
        con = data.contact
        if self._jit is not None:
            self._jit.carry(con.geom, con.efc_address, con.pos, con.frame, con.dim, con.friction,
                      self._slot_of_geom, self._origin.reshape(-1, 3), self._wa, self._vaz,
                      self._k, self.model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC,
                      data.efc_KBIP, data.efc_aref)
            return
        slot = self._slot_of_geom[con.geom]  # (ncon, 2); objects never touch two plates
        s = slot.max(1)
        # Contacts in the solver only (efc_address -1: no rows).
        idx = np.flatnonzero((s >= 0) & (con.efc_address >= 0))
        if not idx.size:
            return
        s = s[idx]
        cell = s // self._k
        # The plate's own motion enters a row with -1 as geom1, +1 as geom2.
        sign = np.where(slot[idx, 0] >= 0, -1.0, 1.0)[:, None]
        r = con.pos[idx] - self._origin.reshape(-1, 3)[s]
        wa = self._wa[:, cell]  # (2, n, 3): the cells' angular velocity, acceleration
        motion = _cross(wa, r)  # (2, n, 3): velocity, acceleration
        motion[1] += _cross(wa[0], motion[0])
        motion[..., 2] += self._vaz[:, s]
        frame = con.frame[idx].reshape(-1, 3, 3)  # rows: normal, tangent 1, tangent 2
        dv, da = np.matmul(frame, motion[..., None])[..., 0] * sign  # (n, 3) each
        dim, first = con.dim[idx][:, None], con.efc_address[idx][:, None]
        if self.model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC:
            # Rows: normal, tangent 1, tangent 2 (condim 1: the normal only).
            use = dim > _ELLIPTIC
            rows = (first + _ELLIPTIC)[use]
            data.efc_aref[rows] -= data.efc_KBIP[rows, 1] * dv[use] + da[use]
            return
        # Pyramidal: rows n + mu_t t_t, n - mu_t t_t (t = 1, 2; MuJoCo docs, "Contact");
        # condim 1: the normal only.
        mu = np.where(dim > 1, con.friction[idx][:, _PYRAMID_T], 0.0)  # (n, 4)
        dv_edge = dv[:, :1] + _PYRAMID_SIGN * mu * dv[:, 1 + _PYRAMID_T]
        da_edge = da[:, :1] + _PYRAMID_SIGN * mu * da[:, 1 + _PYRAMID_T]
        use = (dim > 1 + _PYRAMID_T) | ((dim == 1) & (np.arange(4) == 0))
        rows = (first + np.arange(4))[use]
        data.efc_aref[rows] -= data.efc_KBIP[rows, 1] * dv_edge[use] + da_edge[use]

    def prepare(self, model: mujoco.MjModel, data: mujoco.MjData) -> np.ndarray:
        """Everything of `step` before ``mj_step1``: the tips' servos (`tip_servos.step`),
        `pose` from them (every cell on the first step, then the cells `near` the objects,
        the only ones left to collide: the others' ``body_conaffinity`` 0; with a pool of
        proxies, `pool_size`, those cells from the first step, bound to the proxies in
        order), then the tips'
        new state into ``data.userdata`` (nothing in MuJoCo's step reads it; `carry` reads
        the plates' motion `pose` stored). Compiled in one call where the kernel is
        (`kinematic_jit.prepare`). Returns the posed cells (indices into
        ``layout.cells``)."""
        u = data.userdata
        first, self._posed = not self._posed, True
        if self._jit is not None:
            if self._tip_mocap is not None:
                data.mocap_pos[self._tip_mocap, 2] = u[self.height_adr]
            p, w, l_ = self.servos, *self.layout.cell_size
            return self._jit.prepare(
                first, u.reshape(self._out.shape), self._out, model.opt.timestep, p.kp,
                p.damping, p.force_limit, p.filter_time, p.mass, p.armature, p.stroke,
                data.qpos, self._obj_xy, self._reach, self._cell_wl, self._bounds,
                self._cell_index, self._corner_tips, self._xy, self._plane, self._offset,
                self._geoms, self._corner_of, self._mocap, w, l_, data.mocap_pos,
                data.mocap_quat, self.model.geom_pos, self._origin, self._wa, self._vz,
                self._az, model.body_conaffinity, self._panel_bodies, self._affinity,
                self._pooled, self._proxy_mocap, self._proxy_geoms, self._slot_of_geom,
                self._k)
        q1, v1, act1, force, acc = tip_servos.step(
            self.servos, model.opt.timestep, u[self.height_adr], u[self._vel_adr],
            u[self._act_adr], u[self.ctrl_adr])
        cells = None if first and not self._pooled else self.near(data)
        if self._pooled:  # the cells near the objects onto the first proxies, in order
            n = len(cells)
            self._mocap[cells] = self._proxy_mocap[:n]
            self._geoms[cells] = self._proxy_geoms[:n]
            self._slot_of_geom[self._proxy_geoms[:n]] = (cells[:, None] * self._k
                                                         + self._corner_of)
        self.pose(data, cells, acc)
        if cells is None:
            cells = np.arange(len(self._ci))
        else:
            affinity = model.body_conaffinity
            affinity[self._panel_bodies] = 0
            on = np.arange(len(cells)) if self._pooled else cells
            affinity[self._panel_bodies[on]] = self._affinity[on]
        u[self.height_adr], u[self._vel_adr], u[self._act_adr] = q1, v1, act1
        u[self.force_adr] = force
        return cells

    def step(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """One physics step: `prepare` (the tips' servos, the plates posed from them),
        ``mj_step1``, `carry`, ``mj_step2``."""
        self.prepare(model, data)
        mujoco.mj_step1(model, data)
        self.carry(data)
        mujoco.mj_step2(model, data)
