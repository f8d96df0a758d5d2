"""The analytic engine's per-object state, packed: the column of each quantity in the
arrays `lsan_mj.stepper.Stepper` keeps (``_f``, ``_i``, ``_c``) and the constants ``P`` it
hands to the compiled kernel (`lsan_mj.kernel`). One home for the layout, so the numpy
views and the compiled code (`lsan_mj.kernel_jit`) read the same columns."""

# Columns of F (K, NF): state, anchor, region (lo, hi), per-object constants.
X, V, XA, VA, AA, LO, HI = 0, 2, 4, 6, 8, 10, 12  # each two columns (axis 0, 1)
B, TA, T_ENTRY, EXIT_TIME, MU, MU_S = 14, 15, 16, 17, 18, 19
NF = 20
# Columns of N (K, NI): the cell (i, j), the Coulomb footprint zone per axis, the run's
# first cell in the per-cell arrays, the run.
IJ, ZONE, CELL_OFFSET, RUN = 0, 2, 4, 5
NI = 6
# Columns of C (cells, 4): gravity's horizontal acceleration, the slope (DZ1/W, DZ2/L).
ACCEL, SLOPE = 0, 2
NC = 4
# P (NP,): constants of a stepper.
(P_PERIOD, P_SIZE0, P_SIZE1, P_REF0, P_REF1, P_M, P_HAS_EXIT, P_EXIT_AXIS, P_EXIT_SIDE,
 P_SPAN0, P_SPAN1, P_G, P_R, P_REST, P_MAX_EVENTS) = range(15)
NP = 15
