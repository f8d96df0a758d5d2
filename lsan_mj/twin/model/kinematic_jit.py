"""The numba-compiled `KinematicSurface.pose` and ``carry`` (imported only where numba is
installed; picked as `lsan_mj.kernel` picks its kernel, ``kernel=`` and env
``LSAN_KERNEL``): the same numbers, cell by cell and contact by contact, in one loop
instead of some forty numpy calls each; the numpy ones are the oracle
(tests/test_kinematic_surface.py: equal to 1e-12)."""

from __future__ import annotations

import numba
import numpy as np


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
    for c in cells:
        for j in range(3):
            t = corner_tips[c, j]
            zva[0, j], zva[1, j], zva[2, j] = h[t], vel[t], acc[t]
        # The tilt now, after dt at v, after a further dt at v + dt acc (`kinematics.tilt`).
        for lvl in range(3):
            z = np.empty(3)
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
            rot = np.array([[ct, st * sp, cp * st], [0.0, cp, -sp], [-st, ct * sp, ct * cp]])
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
