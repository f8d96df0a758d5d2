"""The numba-compiled `KinematicSurface.carry` (imported only where numba is installed;
picked as `lsan_mj.kernel` picks its kernel, ``kernel=`` and env ``LSAN_KERNEL``): the
same rows, contact by contact, in one loop instead of some forty numpy calls; the numpy
``carry`` is the oracle (tests/test_kinematic_surface.py: equal to 1e-12)."""

from __future__ import annotations

import numba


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
