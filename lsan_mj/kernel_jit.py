"""The numba-compiled body of `lsan_mj.kernel` (imported only where numba is installed):
`advance`, one `lsan_mj.stepper.Stepper.advance`, object by object, built from one scalar
function per numpy step of the oracle (`lsan_mj.closed_form`, `lsan_mj.stepper`,
`lsan_mj.coulomb`), each named after it; `advance_pieces` and `advance_periods` (the
pieces of a period, and whole periods while the law need not look, with
`metrics.ArrivalTracker.update`'s bookkeeping, `arrivals_update`); `set_surface` (eq.
``eom`` and the slopes from numpy's drops and tilt). Module-level functions, so
``cache=True`` finds them again in a fresh process."""

from __future__ import annotations

import math

import numba
import numpy as np

from lsan_mj.closed_form import BT_SERIES, NEWTON_ITERATIONS
from lsan_mj.packed import (
    AA,
    ACCEL,
    CELL_OFFSET,
    EXIT_TIME,
    HI,
    IJ,
    LO,
    MU,
    MU_S,
    P_EXIT_AXIS,
    P_EXIT_SIDE,
    P_G,
    P_HAS_EXIT,
    P_M,
    P_MAX_EVENTS,
    P_PERIOD,
    P_R,
    P_REF0,
    P_REF1,
    P_REST,
    P_SIZE0,
    P_SPAN0,
    P_SPAN1,
    RUN,
    SLOPE,
    T_ENTRY,
    TA,
    VA,
    XA,
    ZONE,
    B,
    V,
    X,
)

# error_model="numpy": a division by zero gives inf / nan, as in the numpy oracle.
_jit = numba.njit(cache=True, nogil=True, error_model="numpy")  # the entry points
_njit = numba.njit(cache=True, error_model="numpy")  # the steps, called from the entry points



@_njit
def kern(b, t):
    # closed_form.kernels, one element.
    bt = b * t
    decay = math.exp(-bt)
    if bt < BT_SERIES:
        e1 = t * (1 - bt * (1 / 2 - bt * (1 / 6 - bt / 24)))
        e2 = t * t * (1 / 2 - bt * (1 / 6 - bt * (1 / 24 - bt / 120)))
    else:
        e1 = -math.expm1(-bt) / b
        e2 = (t - e1) / b
    return e1, e2, decay


@_njit
def cell(N, P, k):
    return N[k, CELL_OFFSET] + N[k, IJ] * int(P[P_M]) + N[k, IJ + 1]


@_njit
def state(F, k, t, out_x, out_v):
    e1, e2, decay = kern(F[k, B], t - F[k, TA])
    for a in range(2):
        xa, va, aa = F[k, XA + a], F[k, VA + a], F[k, AA + a]
        out_x[a] = xa + va * e1 + aa * e2
        out_v[a] = va * decay + aa * e1


@_njit
def forcing(F, N, C, P, k, coulomb, out):
    c = cell(N, P, k)
    if not coulomb:
        out[0], out[1] = C[c, ACCEL], C[c, ACCEL + 1]
        return
    # CoulombStepper._forcing, one object.
    vx, vy = F[k, V], F[k, V + 1]
    speed = math.sqrt(vx * vx + vy * vy)
    moving = speed > 0
    m = int(P[P_M])
    zx, zy = N[k, ZONE], N[k, ZONE + 1]
    wx = 0.5 if zx != 0 else 1.0
    wy = 0.5 if zy != 0 else 1.0
    cells = (c, c + zx * m, c + zy, c + zx * m + zy)
    weights = (wx * wy, (1 - wx) * wy, wx * (1 - wy), (1 - wx) * (1 - wy))
    a0 = 0.0
    a1 = 0.0
    for q in range(4):
        a0 = a0 + weights[q] * C[cells[q], ACCEL]
        a1 = a1 + weights[q] * C[cells[q], ACCEL + 1]
    norm_a = math.sqrt(a0 * a0 + a1 * a1)
    if moving:
        d0, d1 = vx / speed, vy / speed
    else:
        d0, d1 = a0 / norm_a, a1 / norm_a
    if not math.isfinite(d0):
        d0 = 0.0
    if not math.isfinite(d1):
        d1 = 0.0
    cap = 0.0
    for q in range(4):
        s0, s1 = C[cells[q], SLOPE], C[cells[q], SLOPE + 1]
        nz = 1.0 / math.sqrt(1.0 + (s0 * s0 + s1 * s1))
        sd = s0 * d0 + s1 * d1
        cap += weights[q] * nz / math.sqrt(1.0 + sd * sd)
    cap *= P[P_G]
    f = F[k, MU] * cap
    if not moving and norm_a <= F[k, MU_S] * cap * (1 + 1e-12):
        out[0], out[1] = 0.0, 0.0
    else:
        out[0], out[1] = a0 - f * d0, a1 - f * d1


@_njit
def reanchor(F, N, C, opn, P, k, t, coulomb, a, vv):
    # Stepper._reanchor, one object: a (2,) and vv (2,) are scratch.
    forcing(F, N, C, P, k, coulomb, a)
    rest_speed = P[P_REST]
    i, j = N[k, IJ], N[k, IJ + 1]
    moved = False
    for ax in range(2):
        x, v = F[k, X + ax], F[k, V + ax]
        if math.isnan(x):  # out of play (not yet fed, or gone): no motion
            a[ax] = 0.0
        size = P[P_SIZE0 + ax]
        lo, hi = N[k, IJ + ax] * size, (N[k, IJ + ax] + 1) * size
        if ((x <= lo and not opn[i, j, ax, 0] and v <= rest_speed and a[ax] < 0)
                or (x >= hi and not opn[i, j, ax, 1] and v >= -rest_speed
                    and a[ax] > 0)):
            a[ax] = 0.0
            v = 0.0
        vv[ax] = v
        if a[ax] != F[k, AA + ax] or v != F[k, V + ax]:
            moved = True
    if moved:
        for ax in range(2):
            F[k, V + ax] = vv[ax]
            F[k, XA + ax], F[k, VA + ax], F[k, AA + ax] = F[k, X + ax], vv[ax], a[ax]
        F[k, TA] = t


@_njit
def set_bounds(F, N, C, valley, P, k, coulomb):
    # Stepper._set_bounds and CoulombStepper's, one object.
    r = P[P_R]
    c = cell(N, P, k)
    for ax in range(2):
        size = P[P_SIZE0 + ax]
        lo, hi = N[k, IJ + ax] * size, (N[k, IJ + ax] + 1) * size
        if not coulomb or r <= 0:
            F[k, LO + ax], F[k, HI + ax] = lo, hi
            continue
        b1 = lo + r if valley[c, ax, 0] else lo
        b2 = hi - r if valley[c, ax, 1] else hi
        x, v = F[k, X + ax], F[k, V + ax]
        up = v > 0 if v != 0 else C[c, ACCEL + ax] >= 0
        low = b1 > lo and (x < b1 or (x == b1 and not up))
        high = not low and b2 < hi and (x > b2 or (x == b2 and up))
        if low:
            F[k, LO + ax], F[k, HI + ax], N[k, ZONE + ax] = lo, b1, -1
        elif high:
            F[k, LO + ax], F[k, HI + ax], N[k, ZONE + ax] = b2, hi, 1
        else:
            F[k, LO + ax], F[k, HI + ax], N[k, ZONE + ax] = b1, b2, 0


@_njit
def stop_time(F, k):
    # CoulombStepper._stop_time, one object: absolute time, inf if it does not stop.
    va0, va1, aa0, aa1, b = F[k, VA], F[k, VA + 1], F[k, AA], F[k, AA + 1], F[k, B]
    sp = math.sqrt(va0 * va0 + va1 * va1)
    if not sp > 0:
        return np.inf
    ad = (aa0 * va0 + aa1 * va1) / sp
    if not ad < 0:
        return np.inf
    r = sp / -ad
    bt = b * r
    if bt < BT_SERIES:
        s = r * (1 - bt / 2 + bt * bt / 3)
    else:
        s = math.log1p(bt) / (b if b > 0 else 1.0)
    return F[k, TA] + s if math.isfinite(s) else np.inf


@_njit
def position(xa, va, aa, b, s):
    e1, e2, _ = kern(b, s)
    return xa + va * e1 + aa * e2


@_njit
def root(xa, va, aa, b, bound, up, lo_s, hi_s, word):
    # closed_form.root, one element. word (1,) scratch: np.spacing(a) of a >= 0 (or NaN)
    # as the float whose bits follow a's (nextafter(a, inf) - a exactly, a tenth the cost
    # of np.nextafter here).
    bits = word.view(np.int64)
    sign = 1.0 if up else -1.0
    s = 0.5 * (lo_s + hi_s)
    for _ in range(NEWTON_ITERATIONS):
        e1, e2, decay = kern(b, s)
        f = sign * (xa + va * e1 + aa * e2 - bound)
        df = sign * (va * decay + aa * e1)
        if f <= 0:
            lo_s = s
        if f > 0:
            hi_s = s
        newton = s - f / df
        ok = newton > lo_s and newton < hi_s
        new = newton if ok else 0.5 * (lo_s + hi_s)
        a = abs(s)
        word[0] = a
        bits[0] += 1
        if not (f != 0 and abs(new - s) > 2 * (word[0] - a)):
            break
        s = new
    return s


@_njit
def first_exit(F, k, s0, s1, w0, w1, word):
    # closed_form.first_exit, one object: (s, axis, side), s inf if it stays; word (1,)
    # scratch of `root`.
    b = F[k, B]
    best, best_ax, best_side = np.inf, 0, 0
    f1, f2, _ = kern(b, s1)  # the kernels at s1, both axes' (the same numbers once)
    for ax in range(2):
        xa, va, aa = F[k, XA + ax], F[k, VA + ax], F[k, AA + ax]
        lo, hi = F[k, LO + ax], F[k, HI + ax]
        r = -va / aa
        s_turn = np.inf  # unless r > 0: then the closed form's, if finite
        if r > 0:
            s_turn = math.log1p(b * r) / b if b > 0 else r
            if not math.isfinite(s_turn):
                s_turn = np.inf
        ahead = s_turn > s0
        sm = min(s_turn, s1) if ahead else s1
        x2 = xa + va * f1 + aa * f2  # position(xa, va, aa, b, s1)
        x1 = x2 if sm == s1 else position(xa, va, aa, b, sm)
        out1 = x1 > hi or x1 < lo
        out2 = x2 > hi or x2 < lo
        s_hit, sd = np.inf, 0
        if out1 or out2:
            xe = x1 if out1 else x2
            sd = 1 if xe > hi else 0
            bound = hi if sd == 1 else lo
            before = ahead and out1
            piece_lo = max(0.0 if (before or not math.isfinite(s_turn)) else s_turn, w0)
            piece_hi = min(s_turn if before else np.inf, w1)
            s_hit = root(xa, va, aa, b, bound, sd == 1, piece_lo, piece_hi, word)
        if ax == 0 or s_hit < best:  # argmin: the first axis on a tie
            best, best_ax, best_side = s_hit, ax, sd
    return best, best_ax, best_side


@_njit
def reflect(C, c, ax, v):
    # closed_form.reflect, one object on cell c, in place on v (2,).
    s0, s1 = C[c, SLOPE], C[c, SLOPE + 1]
    nn = math.sqrt(s0 * s0 + s1 * s1 + 1.0)
    n0, n1, n2 = s0 / nn, s1 / nn, 1.0 / nn
    w0, w1, w2 = v[0], v[1], -(s0 * v[0] + s1 * v[1])
    en = n0 if ax == 0 else n1
    u0 = (1.0 if ax == 0 else 0.0) - en * n0
    u1 = (1.0 if ax == 1 else 0.0) - en * n1
    u2 = 0.0 - en * n2
    un = math.sqrt(u0 * u0 + u1 * u1 + u2 * u2)
    u0, u1, u2 = u0 / un, u1 / un, u2 / un
    dot = w0 * u0 + w1 * u1 + w2 * u2
    v[0] = w0 - 2 * dot * u0
    v[1] = w1 - 2 * dot * u1


@_njit
def leaving(N, P, k, ax, sd, xq):
    if P[P_HAS_EXIT] == 0:
        return False
    other = xq[1 - ax]
    return (N[k, IJ] == int(P[P_REF0]) and N[k, IJ + 1] == int(P[P_REF1])
            and ax == int(P[P_EXIT_AXIS]) and sd == int(P[P_EXIT_SIDE])
            and other >= P[P_SPAN0] and other <= P[P_SPAN1])


@_njit
def is_in(N, P, k):
    return N[k, IJ] == int(P[P_REF0]) and N[k, IJ + 1] == int(P[P_REF1])


@_njit
def events(F, N, C, crossed, opn, valley, P, counts, entered, k, t0, t1, t_end,
           coulomb, a, vv, xq, vq, word):
    # Stepper._events, one object. Returns whether it crossed the reference cell's edge.
    # word (1,): `root`'s scratch.
    tc = t0
    period = P[P_PERIOD]
    transition = False
    for _ in range(int(P[P_MAX_EVENTS])):
        reanchor(F, N, C, opn, P, k, tc, coulomb, a, vv)
        ta = F[k, TA]
        s_hit, ax, sd = first_exit(F, k, tc - ta, t1 - ta, (t_end - period) - ta,
                                   t_end - ta, word)
        rests = False
        if coulomb:  # coming to rest is an event too
            s_stop = stop_time(F, k) - ta
            rests = s_stop <= min(s_hit, t1 - ta)
            if rests:
                s_hit = s_stop
        if not math.isfinite(s_hit):
            state(F, k, t1, xq, vq)
            F[k, X], F[k, X + 1], F[k, V], F[k, V + 1] = xq[0], xq[1], vq[0], vq[1]
            return transition
        t_ev = ta + s_hit
        state(F, k, t_ev, xq, vq)
        wall = not rests
        bound = F[k, HI + ax] if sd == 1 else F[k, LO + ax]
        if wall:
            xq[ax] = bound
        i, j = N[k, IJ], N[k, IJ + 1]
        edge = bound == (N[k, IJ + ax] + sd) * P[P_SIZE0 + ax]
        crossing = opn[i, j, ax, sd] and wall and edge
        if wall and edge and not crossing and leaving(N, P, k, ax, sd, xq):
            F[k, EXIT_TIME] = t_ev
            for q in range(2):
                F[k, X + q], F[k, V + q] = np.nan, 0.0
                F[k, XA + q], F[k, VA + q], F[k, AA + q] = np.nan, 0.0, 0.0
            crossed[N[k, RUN]] = True
            counts[0] += 1
            return transition
        was_in = is_in(N, P, k)
        if wall and not crossing and edge:
            reflect(C, cell(N, P, k), ax, vq)
        if not wall:
            for q in range(2):
                xq[q] = min(max(xq[q], F[k, LO + q]), F[k, HI + q])
                vq[q] = 0.0
        if crossing:
            N[k, IJ + ax] += 2 * sd - 1
        now_in = is_in(N, P, k)
        if was_in != now_in:
            transition = True
            entered[k] = now_in
            if now_in:
                F[k, T_ENTRY] = t_ev
        F[k, X], F[k, X + 1], F[k, V], F[k, V + 1] = xq[0], xq[1], vq[0], vq[1]
        set_bounds(F, N, C, valley, P, k, coulomb)
        if crossing:
            crossed[N[k, RUN]] = True
        F[k, AA], F[k, AA + 1] = np.nan, np.nan  # re-anchor at the event
        counts[0] += 1
        tc = t_ev
    # Out of events: keep the rest of the interval inside the cell.
    counts[1] += 1
    reanchor(F, N, C, opn, P, k, tc, coulomb, a, vv)
    state(F, k, t1, xq, vq)
    for q in range(2):
        size = P[P_SIZE0 + q]
        F[k, X + q] = min(max(xq[q], N[k, IJ + q] * size), (N[k, IJ + q] + 1) * size)
        F[k, V + q] = vq[q]
    return transition


@_jit
def advance(F, N, C, stale, crossed, opn, valley, P, counts, t0, t1, t_end, coulomb):
    # counts (2 + 2K,): events, overflows, then entered (K,) and inside (K,) as 0/1, set
    # when the return value is True (some object crossed the reference cell's edge).
    K = F.shape[0]
    scratch = np.empty((5, 2))
    a, vv, xq, vq, word = scratch[0], scratch[1], scratch[2], scratch[3], scratch[4, :1]
    if coulomb:
        # CoulombStepper.advance: bands moved under a changed surface; sliding objects
        # re-freeze their friction's direction at every piece.
        if P[P_R] > 0:
            for k in range(K):
                if stale[k]:
                    set_bounds(F, N, C, valley, P, k, coulomb)
                    F[k, AA], F[k, AA + 1] = np.nan, np.nan
        for k in range(K):
            if F[k, V] != 0 or F[k, V + 1] != 0:
                stale[k] = True
    for k in range(K):
        if stale[k]:
            c = cell(N, P, k)
            if C[c, ACCEL] != F[k, AA] or C[c, ACCEL + 1] != F[k, AA + 1]:
                reanchor(F, N, C, opn, P, k, t0, coulomb, a, vv)
            stale[k] = False
    transition = False
    entered = counts[2:2 + K]
    cleared = False
    last_b, last_s, e1, e2, decay = np.nan, np.nan, 0.0, 0.0, 0.0
    for k in range(K):
        # Objects anchored together (a run's, after its surface changed) share b and the
        # time since the anchor: their kernels once (the same numbers, not recomputed).
        s = t1 - F[k, TA]
        if F[k, B] != last_b or s != last_s:
            last_b, last_s = F[k, B], s
            e1, e2, decay = kern(last_b, s)
        suspect = False
        for ax in range(2):
            xa, va, aa = F[k, XA + ax], F[k, VA + ax], F[k, AA + ax]
            xq[ax] = xa + va * e1 + aa * e2
            vq[ax] = va * decay + aa * e1
            if xq[ax] < F[k, LO + ax] or xq[ax] > F[k, HI + ax] \
                    or F[k, V + ax] * vq[ax] < 0:
                suspect = True
        if coulomb and not suspect:
            suspect = stop_time(F, k) <= t1
        if not suspect:
            F[k, X], F[k, X + 1], F[k, V], F[k, V + 1] = xq[0], xq[1], vq[0], vq[1]
            continue
        if not cleared:
            entered[:] = 0
            cleared = True
        if events(F, N, C, crossed, opn, valley, P, counts, entered, k, t0, t1, t_end,
                  coulomb, a, vv, xq, vq, word):
            transition = True
    if transition:
        inside = counts[2 + K:2 + 2 * K]
        for k in range(K):
            inside[k] = is_in(N, P, k)
    return transition



@_jit
def advance_pieces(F, N, C, stale, crossed, opn, valley, P, counts, t0, dt, p0, pieces,
                   t_stop, t_end, time_eps, coulomb):
    # Pieces p0.. of a control period from t0 under a held surface, cut as
    # analytic._Rollout.period_from cuts them (piece p: [t0 + p dt, min(nominal, t_stop)],
    # the last one's nominal end t_end), each one `advance`. Stops after the first piece
    # in which an object crossed the reference cell's edge (its masks then in counts).
    # Returns (the next piece, pieces when done; whether it stopped on a crossing).
    for p in range(p0, pieces):
        ts = t0 + p * dt
        if ts >= t_stop - time_eps:
            break
        nominal = t_end if p == pieces - 1 else t0 + (p + 1) * dt
        t1 = min(nominal, t_stop)
        if t1 <= ts:
            continue
        if advance(F, N, C, stale, crossed, opn, valley, P, counts, ts, t1, t_end, coulomb):
            return p + 1, True
    return pieces, False


@_njit
def arrivals_update(F, counts, inside, last_entry, first_all_inside):
    # metrics.ArrivalTracker.update(t_entry, inside, entered) in place on its arrays (B, N),
    # (B,), from the masks of the last `advance` (counts, as lsan_mj.analytic.arrive books
    # them).
    K = F.shape[0]
    bsz, nobj = inside.shape
    for q in range(K):
        b, n = q // nobj, q % nobj
        if counts[2 + q] != 0:
            last_entry[b, n] = F[q, T_ENTRY]
        inside[b, n] = counts[2 + K + q] != 0
    for b in range(bsz):
        if not math.isnan(first_all_inside[b]):
            continue
        every = True
        for n in range(nobj):
            every = every and inside[b, n]
        if every:  # the last object in completes the set: nanmax of the entries
            best = np.nan
            for n in range(nobj):
                e = last_entry[b, n]
                if not math.isnan(e) and not e <= best:
                    best = e
            first_all_inside[b] = best


@_jit
def advance_periods(F, N, C, stale, crossed, opn, valley, P, counts, k0, k1, period, dt,
                    pieces, time_eps, rec_x, rec_v, record, inside, last_entry,
                    first_all_inside, coulomb):
    # Whole control periods k0.. under a held surface, each cut into pieces as
    # `advance_pieces` cuts them (from k period to (k + 1) period), while the law need not
    # look: it stops at the first control instant after a period in which some run's
    # object changed cell (`crossed`), or at instant k1. After each piece in which an
    # object crossed the reference cell's edge it books the arrivals (`arrivals_update`);
    # at each instant it passes it records the objects' positions and velocities (rec_x,
    # rec_v (B, T, N, 2), when record), as analytic._Rollout.control does. Returns the
    # control instant reached.
    nobj = rec_x.shape[2]
    k = k0
    while True:
        t0, t_end = k * period, (k + 1) * period
        for p in range(pieces):
            ts = t0 + p * dt
            if ts >= t_end - time_eps:
                break
            t1 = t_end if p == pieces - 1 else min(t0 + (p + 1) * dt, t_end)
            if t1 <= ts:
                continue
            if advance(F, N, C, stale, crossed, opn, valley, P, counts, ts, t1, t_end,
                       coulomb):
                arrivals_update(F, counts, inside, last_entry, first_all_inside)
        k += 1
        if k >= k1:
            return k
        for b in range(crossed.shape[0]):
            if crossed[b]:
                return k
        if record:
            for q in range(F.shape[0]):
                b, n = q // nobj, q % nobj
                for a in range(2):
                    rec_x[b, k, n, a] = F[q, X + a]
                    rec_v[b, k, n, a] = F[q, V + a]


@_jit
def set_surface(C, dz1, dz2, theta, phi, rows, stale, P, nobj):
    # Stepper.set_surface after its drops and tilt (numpy's, kinematics.drops and .tilt, so
    # the angles are numpy's arctan): eq. `eom`'s gravity (kinematics.eom, velocity 0)
    # and the slopes into the cells of runs rows, and their objects' anchors marked stale.
    # dz1, dz2, theta, phi (len(rows), n, m).
    g, w, l_ = P[P_G], P[P_SIZE0], P[P_SIZE0 + 1]
    n, m = dz1.shape[1], dz1.shape[2]
    for r in range(len(rows)):
        run = rows[r]
        for i in range(n):
            for j in range(m):
                th, ph = theta[r, i, j], phi[r, i, j]
                ct, st, cp, sp = math.cos(th), math.sin(th), math.cos(ph), math.sin(ph)
                f = g * ct * cp
                c = run * n * m + i * m + j
                C[c, ACCEL], C[c, ACCEL + 1] = f * (cp * st), f * -sp
                C[c, SLOPE], C[c, SLOPE + 1] = dz1[r, i, j] / w, dz2[r, i, j] / l_
        for q in range(run * nobj, (run + 1) * nobj):
            stale[q] = True
