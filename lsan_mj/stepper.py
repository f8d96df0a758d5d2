"""The exact propagation of point masses over held cell planes, with events: the stepper
the analytic engine (`lsan_mj.analytic.simulate`), its Coulomb option
(`lsan_mj.coulomb.CoulombStepper`, a subclass) and the hardware plant
(`lsan_mj.hw.plant.AnalyticPlant`) share; `lsan_mj.analytic.make_stepper` picks one.

Objects that meet a wall slower than `REST_SPEED` while gravity presses them into it rest
against it instead of bouncing forever (see `lsan_mj.analytic`'s module doc for the closed
form and the events).
"""

from __future__ import annotations

import numpy as np

from lsan_mj import kernel as _kernel
from lsan_mj import kinematics, packed
from lsan_mj.closed_form import first_exit, kernels, reflect
from lsan_mj.exits import Exit
from lsan_mj.layout import Layout
from lsan_mj.metrics import ArrivalTracker

__all__ = ["Stepper", "REST_SPEED", "MAX_EVENTS", "SURFACES_KEPT"]

REST_SPEED = 1e-4
"""m/s. Below this normal speed a wall hit ends in resting contact (see module doc)."""
SURFACES_KEPT = 64
"""Surfaces of one run `Stepper.set_surface` keeps the cells' planes of (a law's surfaces
repeat: the wave law's 148 changes over the first 60 s of paper_s56 are 20 surfaces)."""
MAX_EVENTS = 200
"""Events per object and period before the engine gives up locating them (then counted
in ``event_overflows`` and the object is clamped to its cell for the rest of the period)."""


class Stepper:
    """Exact propagation of every object over held surfaces, with events.

    Each object carries an *anchor*: its state ``(xa, va)`` at time ``ta`` and the
    acceleration ``aa`` it has felt since. Its state at any later time is the closed form
    from the anchor, never an accumulation of steps, so cutting a period into pieces
    changes nothing. The anchor moves only at events and when the surface under the
    object changes.
    """

    _coulomb = False  # the compiled kernel's Coulomb option (`CoulombStepper`: True)

    def __init__(self, layout: Layout, gravity: float, b: np.ndarray, x: np.ndarray,
                 reference: tuple[int, int], period: float, *, kernel: str = "auto"):
        """``b (B,)`` viscous friction of each run, ``x (B, N, 2)`` initial positions;
        ``kernel``: ``"auto"`` (numba when it imports, `lsan_mj.kernel`), ``"numba"`` or
        ``"numpy"`` (this module's code, the oracle)."""
        self.compiled = _kernel.compiles(kernel)  # ValueError for a bad kernel
        self.layout = layout
        self.g = gravity
        bsz, nobj, _ = x.shape
        self.nobj = nobj
        k = bsz * nobj
        # Per-object state in packed arrays (`lsan_mj.kernel`'s columns); the names below
        # are views into them, shared by the numpy path and the compiled one.
        self._f = np.zeros((k, packed.NF))
        self._i = np.zeros((k, packed.NI), np.int64)
        f, i = self._f, self._i
        self.x, self.v = f[:, packed.X:packed.X + 2], f[:, packed.V:packed.V + 2]
        self.xa, self.va = f[:, packed.XA:packed.XA + 2], f[:, packed.VA:packed.VA + 2]
        self.aa = f[:, packed.AA:packed.AA + 2]
        self.lo, self.hi = f[:, packed.LO:packed.LO + 2], f[:, packed.HI:packed.HI + 2]
        self.b, self.ta = f[:, packed.B], f[:, packed.TA]  # (K,) 1/s; s
        self.t_entry = f[:, packed.T_ENTRY]  # time of the last entry into the reference cell
        self.exit_time = f[:, packed.EXIT_TIME]  # s, when each object left; NaN: not
        self.ij = i[:, packed.IJ:packed.IJ + 2]
        self.b[:] = np.repeat(b, nobj)  # per object
        self.size = np.array(layout.cell_size)
        self.x[:] = x.reshape(-1, 2)  # (K, 2) state at the current time
        self.ij[:] = layout.cell_of(self.x)
        self.lo[:], self.hi[:] = self.ij * self.size, (self.ij + 1) * self.size  # cell bounds
        self.crossed = np.ones(bsz, bool)  # a run's object changed cell since last cleared
        self.xa[:] = self.x
        self.aa[:] = np.nan  # NaN: anchor at the first advance
        self.exit_time[:] = np.nan
        self.ref = np.array(reference)
        self.events = self.overflows = 0
        n, m = layout.n, layout.m
        mask = np.pad(layout.mask, 1)
        # open[i, j, axis, side]: can an object leave cell (i, j) along axis to side (0: -, 1: +)?
        self.open = np.zeros((n, m, 2, 2), bool)
        self.open[..., 0, 0] = mask[:-2, 1:-1]
        self.open[..., 0, 1] = mask[2:, 1:-1]
        self.open[..., 1, 0] = mask[1:-1, :-2]
        self.open[..., 1, 1] = mask[1:-1, 2:]
        self.run_of = i[:, packed.RUN]
        self.run_of[:] = np.arange(k) // nobj
        self.cell_offset = i[:, packed.CELL_OFFSET]
        self.cell_offset[:] = self.run_of * (n * m)
        self._c = np.zeros((bsz * n * m, packed.NC))  # per cell of every run
        self.accel = self._c[:, packed.ACCEL:packed.ACCEL + 2]  # m/s^2
        self.slope = self._c[:, packed.SLOPE:packed.SLOPE + 2]  # (DZ1/W, DZ2/L)
        self.stale = np.zeros(k, bool)  # anchor may not match the surface
        self._surfaces: dict[bytes, np.ndarray] = {}  # one run's heights -> its rows of _c
        self.period = period
        self.exit: Exit | None = None  # the reference cell's exit (`simulate` sets it)
        # The compiled path's events, overflows, entered (K,), inside (K,).
        self._counts = np.zeros(2 + 2 * k, np.int64)
        self._p = self._p_exit = None  # its constants (`_params`), for this exit
        self.r = 0.0  # m, the objects' footprint (`lsan_mj.coulomb`): point masses
        self.valley = _NO_VALLEY  # the footprint's folds (`lsan_mj.coulomb`): none

    def hold_out(self, idx: np.ndarray) -> None:
        """Take objects ``idx`` out of play (not yet fed): NaN position, no motion, as
        after an exit; the laws ignore them."""
        self.x[idx], self.v[idx] = np.nan, 0.0
        self.xa[idx], self.va[idx], self.aa[idx] = np.nan, 0.0, 0.0

    def spawn(self, idx: np.ndarray, xy: np.ndarray, t: float) -> None:
        """Put objects ``idx`` in play at rest at ``xy (len(idx), 2)`` at time ``t``; they
        are anchored on the surface under them at their first advance (from ``t``)."""
        self.x[idx], self.v[idx] = xy, 0.0
        self.ij[idx] = self.layout.cell_of(xy)
        self.xa[idx], self.va[idx], self.aa[idx] = xy, 0.0, np.nan
        self.ta[idx] = t
        self._set_bounds(idx)
        self.stale[idx] = True
        self.crossed[self.run_of[idx]] = True  # the laws look again

    def set_surface(self, heights: np.ndarray, rows: np.ndarray | None = None) -> None:
        """Hold the surface ``heights (B, n+1, m+1)`` (only runs ``rows`` if given)."""
        lay = self.layout
        heights = np.asarray(heights, float)
        rows = np.arange(heights.shape[0]) if rows is None else np.asarray(rows, np.int64)
        cells = lay.n * lay.m
        one = None  # one run's surface: the cells' planes of the surfaces seen (they repeat)
        if len(rows) == 1:
            r = int(rows[0])
            one = (slice(r * cells, (r + 1) * cells), heights[r].tobytes())
            seen = self._surfaces.get(one[1])
            if seen is not None:
                self._c[one[0]] = seen
                self.stale[r * self.nobj:(r + 1) * self.nobj] = True
                return
        dz1, dz2 = kinematics.drops(heights[rows])
        theta, phi = kinematics.tilt(dz1, dz2, lay.cell_size)
        if self.compiled:  # the rest (eq. eom, the slopes, stale) in one call
            _kernel.set_surface(self._c, dz1, dz2, theta, phi, rows, self.stale,
                                self._constants(), self.nobj)
        else:
            self._planes(dz1, dz2, theta, phi, rows)
        if one is not None:
            if len(self._surfaces) >= SURFACES_KEPT:
                del self._surfaces[next(iter(self._surfaces))]  # the oldest
            self._surfaces[one[1]] = self._c[one[0]].copy()

    def _planes(self, dz1, dz2, theta, phi, rows):
        """`set_surface`'s numpy path from the drops and tilt ``(len(rows), n, m)``."""
        lay = self.layout
        cells = lay.n * lay.m
        per_run = self._c.reshape(-1, cells, packed.NC)  # a view: the runs' cells
        per_run[rows, :, packed.ACCEL:packed.ACCEL + 2] = kinematics.eom(
            theta, phi, gravity=self.g).reshape(-1, cells, 2)
        per_run[rows, :, packed.SLOPE:packed.SLOPE + 2] = np.stack(
            [dz1 / lay.width, dz2 / lay.length], -1).reshape(-1, cells, 2)
        self.stale.reshape(-1, self.nobj)[rows] = True

    def _cell(self, idx):
        ij = self.ij[idx]
        return self.cell_offset[idx] + ij[:, 0] * self.layout.m + ij[:, 1]

    def _state(self, idx, t):
        """Closed-form state of objects ``idx`` at absolute time(s) ``t``."""
        e1, e2, decay = kernels(self.b[idx], t - self.ta[idx])
        e1, e2, decay = e1[:, None], e2[:, None], decay[:, None]
        xa, va, aa = self.xa[idx], self.va[idx], self.aa[idx]
        return xa + va * e1 + aa * e2, va * decay + aa * e1

    def _reanchor(self, idx, t):
        """Anchor objects ``idx`` (all at time ``t``) on the surface now under them.

        Objects at rest against a wall that gravity presses them into keep no normal
        velocity or acceleration there (resting contact).
        """
        a = self._forcing(idx)
        x, v, ij = self.x[idx], self.v[idx], self.ij[idx]
        a = np.where(np.isnan(x), 0.0, a)  # out of play (not yet fed, or gone): no motion
        lo, hi = ij * self.size, (ij + 1) * self.size
        open_ = self.open[ij[:, 0], ij[:, 1]]
        rest = (((x <= lo) & ~open_[..., 0] & (v <= REST_SPEED) & (a < 0))
                | ((x >= hi) & ~open_[..., 1] & (v >= -REST_SPEED) & (a > 0)))
        a = np.where(rest, 0.0, a)
        v = np.where(rest, 0.0, v)
        moved = (a != self.aa[idx]).any(-1) | (v != self.v[idx]).any(-1)
        if moved.any():
            mi = idx[moved]
            self.v[mi] = v[moved]
            self.xa[mi], self.va[mi], self.aa[mi] = self.x[mi], self.v[mi], a[moved]
            self.ta[mi] = t if np.ndim(t) == 0 else t[moved]

    def _forcing(self, idx):
        """``(len(idx), 2)`` acceleration of objects ``idx`` from now to their next event,
        less the viscous term: gravity on the cell's plane (eq. ``eom``). The Coulomb
        engine (`lsan_mj.coulomb`) adds its friction here."""
        return self.accel[self._cell(idx)]

    def _leaving(self, ij, axis, side, xy):
        """Wall hits ``(ij, axis, side)`` at points ``xy`` that pass through the exit."""
        ex = self.exit
        other = xy[np.arange(len(xy)), 1 - axis]
        return ((ij == self.ref).all(-1) & (axis == ex.axis) & (side == ex.side)
                & (other >= ex.span[0]) & (other <= ex.span[1]))

    def _set_bounds(self, idx):
        """Set the region objects ``idx`` move in, ``self.lo``/``self.hi``: their cell (the
        Coulomb engine's footprint splits a cell's edges off). Events happen at its sides."""
        ij = self.ij[idx]
        self.lo[idx], self.hi[idx] = ij * self.size, (ij + 1) * self.size

    def _stop_time(self, idx):
        """Absolute time at which each object ``idx`` (all when None) comes to rest under
        its anchor, ``inf`` if it does not; None: objects never stop (the paper's model)."""
        return None

    def advance(self, t0: float, t1: float, t_end: float):
        """Advance every object from time ``t0`` to ``t1``, within the control period that
        ends at ``t_end`` (event roots are bracketed by the whole period, so they do not
        depend on how it is cut).

        Returns ``(entered, inside)``: masks of objects whose last entry into the reference
        cell happened in this interval (time in ``t_entry``) and of objects inside it now;
        ``(None, None)`` when no object crossed the reference cell's edge.
        """
        if self.compiled:
            return self._advance_compiled(t0, t1, t_end)
        # Fast path: re-anchor where the surface changed, jump to t1; objects whose jump
        # may leave the cell (end outside, or a turning point in between) take `_events`.
        if _any(self.stale):
            idx = np.flatnonzero(self.stale)
            changed = (self.accel[self._cell(idx)] != self.aa[idx]).any(-1)
            if changed.any():
                self._reanchor(idx[changed], t0)
            self.stale[:] = False
        # One kernel for every path: accurate for every b >= 0 (series below BT_SERIES).
        e1, e2, decay = (k[:, None] for k in kernels(self.b, t1 - self.ta))
        xn = self.xa + self.va * e1 + self.aa * e2
        vn = self.va * decay + self.aa * e1
        suspect = ((xn < self.lo) | (xn > self.hi) | (self.v * vn < 0)).any(-1)
        stops = self._stop_time(None)
        if stops is not None:
            suspect |= stops <= t1
        if not _any(suspect):
            self.x[:], self.v[:] = xn, vn
            return None, None
        calm = ~suspect
        self.x[calm], self.v[calm] = xn[calm], vn[calm]
        return self._events(np.flatnonzero(suspect), t0, t1, t_end)

    def _params(self) -> np.ndarray:
        """The constants `lsan_mj.kernel` reads (``P``), from this stepper's settings."""
        p = np.zeros(packed.NP)
        ex = self.exit
        p[packed.P_PERIOD] = self.period
        p[packed.P_SIZE0], p[packed.P_SIZE1] = self.size
        p[packed.P_REF0], p[packed.P_REF1] = self.ref
        p[packed.P_M] = self.layout.m
        if ex is not None:
            p[packed.P_HAS_EXIT], p[packed.P_EXIT_AXIS], p[packed.P_EXIT_SIDE] = \
                1, ex.axis, ex.side
            p[packed.P_SPAN0], p[packed.P_SPAN1] = ex.span
        p[packed.P_G] = self.g
        p[packed.P_R] = self.r
        p[packed.P_REST] = REST_SPEED
        p[packed.P_MAX_EVENTS] = MAX_EVENTS
        return p

    def _constants(self) -> np.ndarray:
        """`_params`, made once per exit setting."""
        if self._p is None or self._p_exit is not self.exit:
            self._p, self._p_exit = self._params(), self.exit
        return self._p

    def _advance_compiled(self, t0, t1, t_end):
        """`advance` by `lsan_mj.kernel` (the same arithmetic, one object at a time)."""
        crossed = self._call(_kernel.advance, float(t0), float(t1), float(t_end))
        return self._masks() if crossed else (None, None)

    def advance_pieces(self, t0: float, dt: float, p0: int, pieces: int, t_stop: float,
                       t_end: float, time_eps: float):
        """The compiled path only (``compiled``): `advance` over pieces ``p0..`` of the
        period ending at ``t_end`` under a held surface, cut as `lsan_mj.analytic` cuts
        them (`lsan_mj.kernel.advance_pieces`), up to the first piece in which an object
        crossed the reference cell's edge. Returns ``(next piece, entered, inside)``,
        the masks as `advance`'s."""
        p, crossed = self._call(_kernel.advance_pieces, float(t0), float(dt), p0, pieces,
                                float(t_stop), float(t_end), time_eps)
        return (p, *self._masks()) if crossed else (p, None, None)

    def advance_periods(self, k0: int, k1: int, period: float, dt: float, pieces: int,
                        time_eps: float, arrivals: ArrivalTracker,
                        rec_x: np.ndarray | None, rec_v: np.ndarray | None) -> int:
        """The compiled path only: `advance_pieces` over whole control periods ``k0..`` in
        one call, up to the first control instant after a period in which some run's
        object changed cell (``crossed``: the law looks again), or instant ``k1``
        (`lsan_mj.kernel.advance_periods`); returns the instant reached. Entries into the
        reference cell are booked in ``arrivals`` (as `lsan_mj.analytic` books those of
        `advance`), positions and velocities at the instants passed go to ``rec_x``,
        ``rec_v (B, T, N, 2)`` unless None."""
        record = rec_x is not None
        if not record:
            rec_x = rec_v = _NO_RECORD
        return self._call(_kernel.advance_periods, k0, k1, float(period), float(dt), pieces,
                          time_eps, rec_x, rec_v, record, arrivals.inside,
                          arrivals.last_entry, arrivals.first_all_inside)

    def _call(self, fn, *times):
        """``fn`` (`lsan_mj.kernel`) on the packed state; counts its events."""
        counts = self._counts
        counts[:2] = 0
        out = fn(self._f, self._i, self._c, self.stale, self.crossed, self.open,
                 self.valley, self._constants(), counts, *times, self._coulomb)
        self.events += int(counts[0])
        self.overflows += int(counts[1])
        return out

    def _masks(self):
        """The kernel's entered and inside masks ``(K,)`` of its last call."""
        k, counts = len(self.x), self._counts
        return counts[2:2 + k] != 0, counts[2 + k:] != 0

    def _events(self, idx, t0, t1, t_end):
        """Objects ``idx`` from ``t0`` to ``t1`` event by event: cross or bounce, repeat."""
        tc = np.full(len(idx), t0)  # each object's current time
        entered = inside = None
        for _ in range(MAX_EVENTS):
            self._reanchor(idx, tc)
            ij = self.ij[idx]
            lo, hi = self.lo[idx], self.hi[idx]  # the region: its cell (`_set_bounds`)
            ta = self.ta[idx]
            s_hit, axis, side = first_exit(
                self.x[idx], self.va[idx], self.aa[idx], self.xa[idx], self.b[idx], lo, hi,
                tc - ta, t1 - ta, (t_end - self.period) - ta, t_end - ta)
            stop_at = self._stop_time(idx)
            rests = None
            if stop_at is not None:  # coming to rest (Coulomb) is an event too
                s_stop = stop_at - ta
                rests = s_stop <= np.minimum(s_hit, t1 - ta)
                s_hit = np.where(rests, s_stop, s_hit)
            hit = np.isfinite(s_hit)
            if not hit.all():
                q = idx[~hit]
                self.x[q], self.v[q] = self._state(q, t1)
            if not hit.any():
                return entered, inside
            h = np.flatnonzero(hit)
            q, ax, sd = idx[h], axis[h], side[h]
            t_ev = self.ta[q] + s_hit[h]
            xq, vq = self._state(q, t_ev)
            wall = np.ones(len(q), bool) if rests is None else ~rests[h]
            rows = np.flatnonzero(wall)
            bound = np.where(sd == 1, hi[h, ax], lo[h, ax])
            xq[rows, ax[rows]] = bound[rows]  # exactly on the boundary
            # A region's side that is not a cell edge (the Coulomb footprint) is passed.
            edge = bound == (ij[h, ax] + sd) * self.size[ax]
            crossing = self.open[ij[h, 0], ij[h, 1], ax, sd] & wall & edge
            if self.exit is not None:
                gone = wall & edge & ~crossing & self._leaving(ij[h], ax, sd, xq)
                if gone.any():
                    # Out through the exit: delivered at the event, then out of play.
                    out = q[gone]
                    self.exit_time[out] = t_ev[gone]
                    self.x[out], self.v[out] = np.nan, 0.0
                    self.xa[out], self.va[out], self.aa[out] = np.nan, 0.0, 0.0
                    self.crossed[self.run_of[out]] = True
                    self.events += len(out)
                    keep = ~gone
                    h, q, ax, sd, t_ev = h[keep], q[keep], ax[keep], sd[keep], t_ev[keep]
                    xq, vq, crossing = xq[keep], vq[keep], crossing[keep]
                    wall, edge = wall[keep], edge[keep]
                    if not len(q):
                        return entered, inside
            new_ij = ij[h].copy()
            new_ij[crossing, ax[crossing]] += 2 * sd[crossing] - 1
            bounce = wall & ~crossing & edge
            if bounce.any():
                vq[bounce] = reflect(vq[bounce], ax[bounce], self.slope[self._cell(q[bounce])])
            if not wall.all():  # at rest where it stopped, on its cell
                xq[~wall] = np.clip(xq[~wall], lo[h][~wall], hi[h][~wall])
                vq[~wall] = 0.0
            was_in = (ij[h] == self.ref).all(-1)
            now_in = (new_ij == self.ref).all(-1)
            if (was_in != now_in).any():
                if entered is None:
                    entered = np.zeros(len(self.x), bool)
                    inside = np.zeros(len(self.x), bool)
                    inside[:] = (self.ij == self.ref).all(-1)
                entered[q[now_in & ~was_in]] = True
                entered[q[was_in & ~now_in]] = False
                inside[q] = now_in
                self.t_entry[q[now_in & ~was_in]] = t_ev[now_in & ~was_in]
            self.x[q], self.v[q], self.ij[q] = xq, vq, new_ij
            self._set_bounds(q)
            self.crossed[self.run_of[q[crossing]]] = True
            self.aa[q] = np.nan  # re-anchor at the event
            self.events += len(q)
            idx, tc = q, t_ev
        # Out of events: keep the rest of the interval inside the cell.
        self.overflows += len(idx)
        self._reanchor(idx, tc)
        xq, vq = self._state(idx, t1)
        ij = self.ij[idx]
        self.x[idx] = np.clip(xq, ij * self.size, (ij + 1) * self.size)
        self.v[idx] = vq
        return entered, inside


_NO_VALLEY = np.zeros((1, 2, 2), bool)  # the viscous model has no footprint bands
_NO_RECORD = np.zeros((1, 1, 1, 2))  # `advance_periods` without a record
_any = np.logical_or.reduce  # ndarray.any without its Python-level wrapper (hot loop)
