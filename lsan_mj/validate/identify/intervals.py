"""The fit's 95 % intervals: residual-scaled (Newey-West) or a delete-one-segment
jackknife, whichever is wider, plus the step the optimizer left (`lsan_mj.validate.identify`)."""

from __future__ import annotations

import numpy as np

SEGMENTS = 8
"""Consecutive pieces of the log the jackknife leaves out one at a time."""
_Z95 = 1.959963984540054  # two-sided 95 % normal quantile


def _intervals(res: np.ndarray, jac: np.ndarray, rows: int, segments: int
               ) -> tuple[np.ndarray, list[str | None]]:
    """95 % half widths (in the fit's variables) of each parameter: the larger of the
    residual-scaled interval and the delete-one-segment jackknife (module docstring);
    NaN with a reason where the residuals do not depend on the parameter."""
    n, p = jac.shape
    reasons: list[str | None] = [None] * p
    norms = np.linalg.norm(jac, axis=0)
    scale = float(np.linalg.norm(res)) / max(np.sqrt(n), 1.0) + 1e-30
    for c in range(p):
        if not np.isfinite(norms[c]) or norms[c] < 1e-9 * np.sqrt(n) * max(scale, 1e-3):
            reasons[c] = "the logged signal does not change with it (no motion it affects)"
    if any(reasons):
        return np.full(p, np.nan), reasons
    hess = jac.T @ jac
    if np.linalg.cond(hess) > 1e14:
        return np.full(p, np.nan), ["the log determines only a combination of the "
                                    "parameters (their effects cannot be told apart)"] * p
    cov = np.linalg.inv(hess) * float(res @ res) / max(n - p, 1)
    # Residuals correlated in time (a model that misses a smooth part of the motion)
    # carry fewer independent samples: Newey-West's factor 1 + 2 sum_k w_k rho_k over
    # lags up to a quarter of the log (Bartlett weights), from the columns' mean
    # autocorrelation.
    r2 = res.reshape(rows, -1) - res.reshape(rows, -1).mean(0)
    var = float((r2 * r2).sum())
    lags = max(1, rows // 4)
    factor = 1.0
    if var > 0:
        for k in range(1, lags + 1):
            rho = float((r2[k:] * r2[:-k]).sum()) / var
            factor += 2 * (1 - k / (lags + 1)) * rho
    classic = _Z95 * np.sqrt(np.diag(cov) * max(factor, 1.0))
    seg = np.repeat(np.minimum(np.arange(rows) * segments // rows, segments - 1), n // rows)
    grad = jac.T @ res
    shifts = []
    for k in range(segments):
        jk, rk = jac[seg == k], res[seg == k]
        h = hess - jk.T @ jk
        if np.linalg.cond(h) > 1e14:
            return np.full(p, np.nan), ["one piece of the log holds all the information "
                                        "about it (too short a motion to check)"] * p
        shifts.append(-np.linalg.solve(h, grad - jk.T @ rk))
    shifts = np.array(shifts)
    jack = np.sqrt((segments - 1) / segments * ((shifts - shifts.mean(0)) ** 2).sum(0))
    from scipy import stats

    jack *= stats.t.ppf(0.975, segments - 1)
    # Where the optimizer stopped short of the linearized optimum: that step too.
    rest = np.abs(np.linalg.solve(hess, grad))
    return np.maximum(classic, jack) + rest, reasons
