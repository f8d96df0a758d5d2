"""The numba-compiled kinematic surface (imported only where numba is installed; picked as
`lsan_mj.kernel` picks its kernel, ``kernel=`` and env ``LSAN_KERNEL``): `prepare` (the
tips' `servos`, the cells `near` the objects, their `pose`, the collision mask, the tips'
new state: all of `KinematicSurface.prepare` in one call) and `carry`. The same numbers,
tip by tip, cell by cell and contact by contact, in loops instead of some hundred numpy
calls a step; the numpy ones are the oracle (tests/test_kinematic_surface.py: equal to
1e-12)."""

from __future__ import annotations

import math

import numba
import numpy as np

from lsan_mj.twin.model.tip_servos import _MINVAL as MINVAL
from lsan_mj.twin.model.tip_servos import LIMIT_SOLIMP, LIMIT_SOLREF


@numba.njit(cache=True, nogil=True)
def carry(geom, efc_address, pos, frame, dim, friction, slot_of_geom, origin, wa, vaz, k,
          elliptic, kbip, aref):
    """`KinematicSurface.carry` on the contact arrays (``data.contact``'s fields, the
    surface's per-step plate motion); ``aref`` (``data.efc_aref``) changed in place."""
    for c in range(geom.shape[0]):
        g1, g2 = slot_of_geom[geom[c, 0]], slot_of_geom[geom[c, 1]]
        s = max(g1, g2)
        first = efc_address[c]
        if s < 0 or first < 0:
            continue
        cell = s // k
        sign = -1.0 if g1 >= 0 else 1.0  # the plate's motion: -1 as geom1, +1 as geom2
        r0, r1, r2 = pos[c, 0] - origin[s, 0], pos[c, 1] - origin[s, 1], pos[c, 2] - origin[s, 2]
        w0, w1, w2 = wa[0, cell, 0], wa[0, cell, 1], wa[0, cell, 2]
        a0, a1, a2 = wa[1, cell, 0], wa[1, cell, 1], wa[1, cell, 2]
        v0, v1, v2 = w1 * r2 - w2 * r1, w2 * r0 - w0 * r2, w0 * r1 - w1 * r0  # w x r
        # alpha x r + w x (w x r)
        c0 = (a1 * r2 - a2 * r1) + (w1 * v2 - w2 * v1)
        c1 = (a2 * r0 - a0 * r2) + (w2 * v0 - w0 * v2)
        c2 = (a0 * r1 - a1 * r0) + (w0 * v1 - w1 * v0)
        v2 += vaz[0, s]
        c2 += vaz[1, s]
        dv = [0.0, 0.0, 0.0]
        da = [0.0, 0.0, 0.0]
        for t in range(3):  # frame rows: normal, tangent 1, tangent 2
            f0, f1, f2 = frame[c, 3 * t], frame[c, 3 * t + 1], frame[c, 3 * t + 2]
            dv[t] = (f0 * v0 + f1 * v1 + f2 * v2) * sign
            da[t] = (f0 * c0 + f1 * c1 + f2 * c2) * sign
        n = dim[c]
        if elliptic:
            for t in range(min(n, 3)):
                aref[first + t] -= kbip[first + t, 1] * dv[t] + da[t]
        elif n == 1:
            aref[first] -= kbip[first, 1] * dv[0] + da[0]
        else:
            # Pyramidal rows n + mu_t t_t, n - mu_t t_t (t = 1, 2), those of the condim.
            for e in range(4):
                t = e // 2
                if n <= 1 + t:
                    continue
                sgn = 1.0 if e % 2 == 0 else -1.0
                mu = friction[c, t]
                row = first + e
                aref[row] -= kbip[row, 1] * (dv[0] + sgn * mu * dv[1 + t]) + (
                    da[0] + sgn * mu * da[1 + t])


@numba.njit(cache=True, nogil=True)
def pose(cells, h, vel, acc, corner_tips, xy, plane, offset, geoms, corner_of, mocap, dt, w,
         l_, mocap_pos, mocap_quat, geom_pos, origin, wa, vz, az):
    """`KinematicSurface.pose` of ``cells`` (``acc``: the tips' accelerations, zeros for
    none): the mocap poses, the plates' ``geom_pos`` and the plates' motion, in place."""
    k = plane.shape[1]
    zva = np.empty((3, 3))
    theta = np.empty(3)
    phi = np.empty(3)
    z = np.empty(3)
    # Scratch allocated once: allocated per cell they were three quarters of the time
    # (150 against 37 us for 122 cells, measured).
    rot = np.empty((3, 3))
    for c in cells:
        for j in range(3):
            t = corner_tips[c, j]
            zva[0, j], zva[1, j], zva[2, j] = h[t], vel[t], acc[t]
        # The tilt now, after dt at v, after a further dt at v + dt acc (`kinematics.tilt`).
        for lvl in range(3):
            for j in range(3):
                z1 = zva[0, j] + dt * zva[1, j]
                z[j] = zva[0, j] if lvl == 0 else (z1 if lvl == 1 else
                                                   z1 + dt * (zva[1, j] + dt * zva[2, j]))
            theta[lvl] = np.arctan((z[0] - z[1]) / w)
            phi[lvl] = np.arctan(-((z[0] - z[2]) / l_) * np.cos(theta[lvl]))
        for kk in range(k):
            for q in range(3):
                s = 0.0
                for j in range(3):
                    s += zva[q, j] * plane[j, kk]
                if q == 0:
                    origin[c, kk, 0], origin[c, kk, 1], origin[c, kk, 2] = (
                        xy[c, kk, 0], xy[c, kk, 1], s)
                elif q == 1:
                    vz[c, kk] = s
                else:
                    az[c, kk] = s
        mocap_pos[mocap[c], 0] = origin[c, 0, 0]
        mocap_pos[mocap[c], 1] = origin[c, 0, 1]
        mocap_pos[mocap[c], 2] = origin[c, 0, 2]
        ct, st = np.cos(0.5 * theta[0]), np.sin(0.5 * theta[0])
        cp, sp = np.cos(0.5 * phi[0]), np.sin(0.5 * phi[0])
        mocap_quat[mocap[c], 0] = ct * cp
        mocap_quat[mocap[c], 1] = ct * sp
        mocap_quat[mocap[c], 2] = st * cp
        mocap_quat[mocap[c], 3] = -st * sp
        if k > 1:  # R = Ry(theta) Rx(phi), `kinematics.rotation`; local = R^T d
            ct, st, cp, sp = np.cos(theta[0]), np.sin(theta[0]), np.cos(phi[0]), np.sin(phi[0])
            rot[0, 0], rot[0, 1], rot[0, 2] = ct, st * sp, cp * st
            rot[1, 0], rot[1, 1], rot[1, 2] = 0.0, cp, -sp
            rot[2, 0], rot[2, 1], rot[2, 2] = -st, ct * sp, ct * cp
            for g in range(geoms.shape[1]):
                kk = corner_of[g]
                for col in range(3):
                    s = 0.0
                    for row in range(3):
                        s += (origin[c, kk, row] - origin[c, 0, row]) * rot[row, col]
                    geom_pos[geoms[c, g], col] = offset[c, g, col] + s
        # Angular velocity over this step and the next; its change, the acceleration.
        for lvl in range(2):
            td = (theta[lvl + 1] - theta[lvl]) / dt
            pd = (phi[lvl + 1] - phi[lvl]) / dt
            wx, wy, wz = pd * np.cos(theta[lvl]), td, -pd * np.sin(theta[lvl])
            if lvl == 0:
                wa[0, c, 0], wa[0, c, 1], wa[0, c, 2] = wx, wy, wz
            else:
                wa[1, c, 0] = (wx - wa[0, c, 0]) / dt
                wa[1, c, 1] = (wy - wa[0, c, 1]) / dt
                wa[1, c, 2] = (wz - wa[0, c, 2]) / dt


@numba.njit(cache=True, nogil=True)
def servos(state, dt, kp, damping, force_limit, filter_time, mass, armature, stroke, out):
    """`tip_servos.step` of every tip: ``state`` ``(5, A)`` the tips' state in
    `kinematic.TIP_STATE` order (commands, heights, velocities, filter states, forces);
    ``out`` ``(5, A)`` gets the heights, velocities and filter states after the step, the
    servo forces and the accelerations, in that order."""
    dmin, dmax, width, mid, power = LIMIT_SOLIMP
    timeconst = max(LIMIT_SOLREF[0], 2.0 * dt)  # MuJoCo's refsafe: >= 2 dt
    b = 2.0 / (dmax * timeconst)
    k = 1.0 / (dmax * dmax * timeconst * timeconst * LIMIT_SOLREF[1] ** 2)
    decay = 1.0 - math.exp(-dt / filter_time) if filter_time > 0 else 1.0
    for t in range(state.shape[1]):
        u = min(max(state[0, t], 0.0), stroke)
        q, v, act = state[1, t], state[2, t], state[3, t]
        act1 = act + (u - act) / filter_time * filter_time * decay if filter_time > 0 else u
        force = min(max(kp * act1 - kp * q, -force_limit), force_limit)
        smooth = force - damping * v
        inertia = mass[t] + armature
        if q < 0.0 or q > stroke:  # past an end of the stroke: `tip_servos.limit_force`
            jac = 1.0 if q < 0.0 else -1.0
            r = q if jac > 0 else stroke - q
            x = min(abs(r) / width, 1.0)
            y = (x**power / mid ** (power - 1) if x <= mid
                 else 1.0 - (1.0 - x) ** power / (1.0 - mid) ** (power - 1))
            imp = dmax if x >= 1.0 else dmin + y * (dmax - dmin)
            aref = -b * (jac * v) - k * imp * r
            reg = max(MINVAL, (1.0 - imp) / imp / mass[t])
            smooth = smooth + jac * max(0.0, (aref - jac * (smooth / inertia))
                                        / (1.0 / inertia + reg))
        acc = smooth / (inertia + dt * damping)
        v1 = v + dt * acc
        out[0, t], out[1, t], out[2, t], out[3, t], out[4, t] = q + dt * v1, v1, act1, force, acc


@numba.njit(cache=True, nogil=True)
def near(qpos, obj_xy, reach, cell_wl, bounds, cell_index, n_cells):
    """`KinematicSurface.near`: the ascending indices of the cells under each object's
    bounding square (``cell_index`` ``(n + 2, m + 2)``, -1 off the mask)."""
    mark = np.zeros(n_cells + 1, np.bool_)  # the last: off the mask (index -1)
    lo = np.empty(2, np.int64)
    hi = np.empty(2, np.int64)
    for o in range(obj_xy.shape[0]):
        for a in range(2):
            x = qpos[obj_xy[o, a]]
            lo[a] = min(max(int(np.floor((x + reach[0]) / cell_wl[a, 0])) + 1, 0), bounds[a, 0])
            hi[a] = min(max(int(np.floor((x + reach[1]) / cell_wl[a, 0])) + 1, 0), bounds[a, 0])
        mark[cell_index[lo[0], lo[1]]] = True
        mark[cell_index[lo[0], hi[1]]] = True
        mark[cell_index[hi[0], lo[1]]] = True
        mark[cell_index[hi[0], hi[1]]] = True
    return np.flatnonzero(mark[:n_cells])


@numba.njit(cache=True, nogil=True)
def prepare(first, state, out, dt, kp, damping, force_limit, filter_time, mass, armature,
            stroke, qpos, obj_xy, reach, cell_wl, bounds, cell_index, corner_tips, xy, plane,
            offset, geoms, corner_of, mocap, w, l_, mocap_pos, mocap_quat, geom_pos, origin,
            wa, vz, az, affinity, panel_bodies, affinity0, pooled, proxy_mocap, proxy_geoms,
            slot_of_geom, k):
    """`KinematicSurface.prepare`: the tips' `servos` (``state`` ``(5, A)``, ``out`` its
    scratch), `pose` of every cell (``first``, without a pool) or of those `near` the
    objects (``pooled``: bound in order to the proxies, ``proxy_mocap`` ``(P,)``,
    ``proxy_geoms`` ``(P, per K)``, into each cell's ``mocap``, ``geoms`` and the plates'
    ``slot_of_geom``), whose ``panel_bodies`` (cells' or proxies') alone keep their
    conaffinity ``affinity0`` (the others 0, in ``affinity``, the model's
    ``body_conaffinity``), then the tips' new state into ``state``. Returns the posed cells."""
    servos(state, dt, kp, damping, force_limit, filter_time, mass, armature, stroke, out)
    n_cells = corner_tips.shape[0]
    if first and not pooled:
        cells = np.arange(n_cells)
    else:
        cells = near(qpos, obj_xy, reach, cell_wl, bounds, cell_index, n_cells)
    if pooled:  # the cells near the objects onto the first proxies, in order
        for r in range(cells.shape[0]):
            c = cells[r]
            mocap[c] = proxy_mocap[r]
            for g in range(geoms.shape[1]):
                geoms[c, g] = proxy_geoms[r, g]
                slot_of_geom[proxy_geoms[r, g]] = c * k + corner_of[g]
    pose(cells, state[1], state[2], out[4], corner_tips, xy, plane, offset, geoms, corner_of,
         mocap, dt, w, l_, mocap_pos, mocap_quat, geom_pos, origin, wa, vz, az)
    if pooled or not first:  # only the posed plates collide
        for b in range(panel_bodies.shape[0]):
            affinity[panel_bodies[b]] = 0
        for r in range(cells.shape[0]):
            b = r if pooled else cells[r]
            affinity[panel_bodies[b]] = affinity0[b]
    for t in range(state.shape[1]):  # heights, velocities, filter states, forces
        for row in range(4):
            state[row + 1, t] = out[row, t]
    return cells
