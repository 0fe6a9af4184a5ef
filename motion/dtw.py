"""Dynamic time warping distance between two multi-dimensional trajectories."""
from __future__ import annotations

import numpy as np


def _accumulated(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    A = np.asarray(A, dtype=float).reshape(len(A), -1)
    B = np.asarray(B, dtype=float).reshape(len(B), -1)
    if A.shape[1] != B.shape[1]:
        raise ValueError(f"trajectories differ in dimension: {A.shape[1]} and {B.shape[1]}")
    n, m = len(A), len(B)
    if n == 0 or m == 0:
        raise ValueError("cannot warp an empty trajectory")
    cost = np.sqrt(((A[:, None, :] - B[None, :, :]) ** 2).sum(axis=2))
    D = np.full((n + 1, m + 1), np.inf)
    D[0, 0] = 0.0
    for k in range(2, n + m + 1):  # k = i + j over the padded (1-based) indices
        i = np.arange(max(1, k - m), min(n, k - 1) + 1)
        j = k - i
        best = np.minimum(np.minimum(D[i - 1, j], D[i, j - 1]), D[i - 1, j - 1])
        D[i, j] = cost[i - 1, j - 1] + best
    return D


def dtw_path(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """The optimal warping path between ``A`` (n, d) and ``B`` (m, d): index pairs, shape (L, 2),
    from (0, 0) to (n - 1, m - 1), both columns non-decreasing."""
    D = _accumulated(A, B)
    i, j = D.shape[0] - 1, D.shape[1] - 1
    path = [(i - 1, j - 1)]
    while (i, j) != (1, 1):
        steps = ((i - 1, j - 1), (i - 1, j), (i, j - 1))
        i, j = min(steps, key=lambda ij: D[ij])
        path.append((i - 1, j - 1))
    return np.array(path[::-1], dtype=int)


def dtw_distance(A: np.ndarray, B: np.ndarray) -> float:
    """Mean Euclidean distance along the optimal warping path between ``A`` and ``B``.

    The classic recurrence D[i, j] = c[i, j] + min(D[i-1, j], D[i, j-1], D[i-1, j-1]) is filled one
    anti-diagonal at a time: every cell of a diagonal depends only on the two before it, so each
    diagonal is one vectorised step. The total cost is divided by n + m, which keeps distances of
    segments of different lengths comparable.

    Parameters
    ----------
    A : array, shape (n, n_dims)
    B : array, shape (m, n_dims)

    Returns
    -------
    distance : float
    """
    D = _accumulated(A, B)
    n, m = D.shape[0] - 1, D.shape[1] - 1
    return float(D[n, m] / (n + m))
