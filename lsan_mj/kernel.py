"""The analytic engine's hot loop compiled with numba: `lsan_mj.stepper.Stepper.advance`
(and the Coulomb option's, `lsan_mj.coulomb.CoulombStepper.advance`) one object at a time.

The numpy engine (`lsan_mj.stepper`, `lsan_mj.closed_form`, `lsan_mj.coulomb`) is the
oracle: this module repeats its arithmetic per object, in the same order, so the two agree
to rounding (tests/test_kernel.py holds every law, the Coulomb option and exits to 1e-12 m).
What the profile of ``scripts/bench_analytic.py``'s first 60 s showed on numpy:
`Stepper.advance` 80 % of the run, `Stepper._events` with `closed_form.first_exit` and
`closed_form.root` 69 % of it (numpy calls on a handful of objects), the law 14 %; the laws
are not compiled (``controllers/`` stays pure numpy).

The stepper's per-object state lives in a few packed arrays (one numba call per advance
costs ~0.2 us per argument): ``F (K, NF)`` floats, ``N (K, NI)`` ints, ``C (cells, 4)``
per cell of every run, the columns named in `lsan_mj.packed`; `lsan_mj.stepper.Stepper`
keeps its named views (``x``, ``v``, ...) into them, so both paths share one state.

`compiles(kernel)` says which path a stepper takes; compiled code is cached on disk (``cache=True``,
numba's ``__pycache__`` or ``NUMBA_CACHE_DIR``): `warm_up` fills the cache before a pool
fans out (docs/analytic.md#the-compiled-kernel).
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import tempfile

import numpy as np

from lsan_mj.packed import HI, NC, NF, NI, NP, P_M, P_MAX_EVENTS, P_PERIOD, P_SIZE0, P_SIZE1

__all__ = ["available", "compiles", "warm_up", "advance", "advance_pieces", "advance_periods",
           "set_surface", "FORCE_NUMPY_ENV", "ENGINES"]

ENGINES = ("auto", "numba", "numpy")
"""``kernel=`` of `lsan_mj.analytic.simulate`: numba when it imports (auto), or one path."""
FORCE_NUMPY_ENV = "LSAN_KERNEL"
"""Environment variable: what ``kernel="auto"`` means (``numpy``: the oracle, for any
command); unset or ``auto``: numba when it imports."""

_compiled = _pieces = _periods = _surface = None  # the compiled functions (`_compile`)


def available() -> bool:
    """Whether numba imports here."""
    try:
        import numba  # noqa: F401
    except ImportError:
        return False
    return True


def compiles(kernel: str) -> bool:
    """Whether ``kernel`` (one of `ENGINES`) runs compiled: ``"auto"`` does where numba
    imports, unless the environment variable `FORCE_NUMPY_ENV` says ``numpy``. Raises
    `ValueError` for another value, or for ``"numba"`` without numba."""
    if kernel == "auto":
        kernel = os.environ.get(FORCE_NUMPY_ENV) or "auto"
        if kernel not in ENGINES:
            raise ValueError(f"{FORCE_NUMPY_ENV}={kernel!r}: must be one of {ENGINES}")
    elif kernel not in ENGINES:
        raise ValueError(f"kernel must be one of {ENGINES}, got {kernel!r}")
    if kernel == "numba" and not available():
        raise ValueError("kernel='numba' needs numba (pip install 'lsan-mj[fast]')")
    return kernel == "numba" or (kernel == "auto" and available())


def advance(F, N, C, stale, crossed, opn, valley, P, counts, t0, t1, t_end, coulomb):
    """One `Stepper.advance` from ``t0`` to ``t1`` in the period ending at ``t_end``, in
    place on the packed state. ``counts (2 + 2K,)`` int: += events, overflows; then, when
    it returns True (some object crossed the reference cell's edge), the masks entered
    ``(K,)`` and inside ``(K,)`` as 0/1 (`lsan_mj.stepper.Stepper.advance`'s)."""
    if _compiled is None:
        _compile()
    return _compiled(F, N, C, stale, crossed, opn, valley, P, counts, t0, t1, t_end, coulomb)


def advance_pieces(F, N, C, stale, crossed, opn, valley, P, counts, t0, dt, p0, pieces, t_stop,
                   t_end, time_eps, coulomb):
    """`advance` over pieces ``p0..`` of a control period from ``t0`` (piece ``p`` from
    ``t0 + p dt`` to the next, the last ending at ``t_end``, none past ``t_stop``: the cuts
    of `lsan_mj.analytic`), in one call; it stops after the first piece in which an object
    crossed the reference cell's edge (masks in ``counts`` as `advance`'s). Returns
    ``(next piece, crossed)``."""
    if _compiled is None:
        _compile()
    return _pieces(F, N, C, stale, crossed, opn, valley, P, counts, t0, dt, p0, pieces,
                   t_stop, t_end, time_eps, coulomb)


def advance_periods(F, N, C, stale, crossed, opn, valley, P, counts, k0, k1, period, dt,
                    pieces, time_eps, rec_x, rec_v, record, inside, last_entry,
                    first_all_inside, coulomb):
    """`advance_pieces` over whole control periods ``k0..`` (period ``k`` from ``k period``
    to ``(k + 1) period``) in one call, while the law need not look: up to the first control
    instant after a period in which some run's object changed cell (``crossed``), or instant
    ``k1``; returns the instant reached. It books the entries into the reference cell in
    the arrays of a `lsan_mj.metrics.ArrivalTracker` (``inside``, ``last_entry (B, N)``,
    ``first_all_inside (B,)``, in place, as its ``update`` after each such piece) and
    records positions and velocities at each instant it passes (``rec_x``, ``rec_v (B, T,
    N, 2)``, when ``record``)."""
    if _compiled is None:
        _compile()
    return _periods(F, N, C, stale, crossed, opn, valley, P, counts, k0, k1, period, dt,
                    pieces, time_eps, rec_x, rec_v, record, inside, last_entry,
                    first_all_inside, coulomb)


def set_surface(C, dz1, dz2, theta, phi, rows, stale, P, nobj):
    """`lsan_mj.stepper.Stepper.set_surface` from its drops and tilt ``dz1, dz2, theta,
    phi (len(rows), n, m)`` (numpy's): gravity on each cell's plane (eq. ``eom``) and its
    slopes into ``C`` for runs ``rows``, their ``nobj`` objects each marked ``stale``."""
    if _compiled is None:
        _compile()
    _surface(C, dz1, dz2, theta, phi, rows, stale, P, nobj)


def warm_up() -> float:
    """Compile the kernel now, or load it from numba's cache; returns the seconds it took
    (0 when already done in this process). Safe in many processes at once (joblib, Dask
    workers): one compiles under a file lock while the others wait, then load its cache."""
    import time

    start = time.perf_counter()
    if _compiled is None:
        _compile()
    return time.perf_counter() - start


def _compile() -> None:
    global _compiled, _pieces, _periods, _surface
    from lsan_mj import kernel_jit

    with _compile_lock(kernel_jit.__file__):
        _first_call(kernel_jit)  # compiles, or loads
    _compiled, _pieces, _periods, _surface = (
        kernel_jit.advance, kernel_jit.advance_pieces, kernel_jit.advance_periods,
        kernel_jit.set_surface)


def _first_call(kj) -> None:
    """Call every entry point of ``kj`` (`lsan_mj.kernel_jit`) once on a one-object,
    one-cell stepper (arrays of the types `lsan_mj.stepper.Stepper` passes), so numba
    compiles the one signature each uses."""
    F = np.zeros((1, NF))
    F[:, HI:HI + 2] = 1.0
    N = np.zeros((1, NI), np.int64)
    P = np.zeros(NP)
    P[[P_PERIOD, P_SIZE0, P_SIZE1, P_M, P_MAX_EVENTS]] = 1.0
    arrays = (F, N, np.zeros((1, NC)), np.ones(1, np.bool_), np.zeros(1, np.bool_),
              np.zeros((1, 1, 2, 2), np.bool_), np.zeros((1, 2, 2), np.bool_), P,
              np.zeros(4, np.int64))
    rec, cells = np.zeros((1, 3, 1, 2)), np.zeros((1, 1, 1))
    kj.set_surface(arrays[2], cells, cells, cells, cells, np.zeros(1, np.int64), arrays[3], P,
                   1)
    for coulomb in (False, True):
        kj.advance(*arrays, 0.0, 1.0, 1.0, coulomb)
        kj.advance_pieces(*arrays, 1.0, 0.5, 0, 2, 2.0, 2.0, 1e-9, coulomb)
        kj.advance_periods(*arrays, 0, 2, 1.0, 0.5, 2, 1e-9, rec, rec, True,
                           np.zeros((1, 1), np.bool_), np.zeros((1, 1)), np.zeros(1), coulomb)


@contextlib.contextmanager
def _compile_lock(source: str):
    """An exclusive lock on this machine for compiling ``source``'s kernel (a file in the
    temporary folder; no lock where ``fcntl`` is missing: numba's cache writes are atomic
    anyway, the workers would only compile twice)."""
    try:
        import fcntl
    except ImportError:
        yield
        return
    tag = hashlib.sha1(os.path.abspath(source).encode()).hexdigest()[:12]
    path = os.path.join(tempfile.gettempdir(), f"lsan_mj-kernel-{tag}.lock")
    with open(path, "a") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(f, fcntl.LOCK_UN)
