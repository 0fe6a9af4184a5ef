"""Regression helpers for fitting primitives: ridge with GCV, smoothed derivatives."""
from __future__ import annotations

import numpy as np
from scipy.interpolate import make_smoothing_spline


def ridge_solve(A: np.ndarray, Y: np.ndarray, regularization: float | None) -> np.ndarray:
    """Ridge solution ``W`` (n_targets, n_features) of ``A W.T ~ Y`` for every column of Y.

    ``regularization=None`` picks the penalty by generalised cross-validation (summed over the
    columns), so noisy demonstrations are smoothed as much as their noise asks and clean ones not.
    A number is a fixed penalty relative to the mean squared singular value.
    """
    U, sv, Vt = np.linalg.svd(A, full_matrices=False)
    UtY = U.T @ Y
    scale = float(np.mean(sv**2)) or 1.0
    if regularization is None:
        lams = scale * np.logspace(-12, 1, 40)
        resid0 = float(np.sum(Y**2) - np.sum(UtY**2))
        best, lam = np.inf, lams[0]
        for cand in lams:
            shrink = sv**2 / (sv**2 + cand)
            rss = resid0 + float(np.sum(((1.0 - shrink)[:, None] * UtY) ** 2))
            dof = len(A) - float(shrink.sum())
            gcv = rss / max(dof, 1e-12) ** 2
            if gcv < best:
                best, lam = gcv, cand
    else:
        lam = regularization * scale
    return (Vt.T @ ((sv / (sv**2 + lam))[:, None] * UtY)).T


def smoothed_derivatives(t: np.ndarray, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """First and second derivatives from a cubic smoothing spline per dimension (GCV-chosen).

    Finite differences at 25 Hz cost a factor 30 in accuracy on clean data and amplify noise; the
    smoothing spline picks its own smoothing from the data, nothing to tune.
    """
    xd = np.empty_like(X)
    xdd = np.empty_like(X)
    for j in range(X.shape[1]):
        spline = make_smoothing_spline(t, X[:, j])
        xd[:, j] = spline.derivative(1)(t)
        xdd[:, j] = spline.derivative(2)(t)
    return xd, xdd


def interp_columns(t: np.ndarray, grid: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Linear interpolation of every column of ``values`` (n_grid, n_cols) at times ``t``."""
    return np.stack([np.interp(t, grid, values[:, j]) for j in range(values.shape[1])], axis=1)
