"""Which runs of kinematic pieces are one rhythmic phase: strokes that repeat.

A person marks a stir of forty strokes as one phase, not eighty pieces. What makes a stretch of
motion rhythmic is that it occurs again: every window of two consecutive pieces (a forth and a back)
has a near twin elsewhere in the demonstration. For each such window the distance to its nearest
non-overlapping twin (the windows resampled to the same number of points, in the reduced space) is
compared with the window's own spread (its distance from standing still at its mean): a ratio under
1 means the twin is closer than staying put would be, and the window repeats. A piece belongs to a
repeating stretch when a window containing it repeats, and a maximal stretch of such pieces with
at least two periods of repeating windows (four) is one rhythmic phase. The numbers are
definitions, not knobs: the twin must beat standing still, a rhythm repeats at least twice, and the
ten points of a window only need to resolve one stroke's shape.
"""
from __future__ import annotations

import numpy as np
from scipy.spatial.distance import cdist

SPAN = 2  # pieces per window: a stroke there and back
POINTS = 10  # samples per resampled window
MIN_WINDOWS = 2 * SPAN  # two periods


def window_descriptors(Z: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Every window of ``SPAN`` consecutive pieces resampled to ``POINTS`` samples, shape
    (n_windows, POINTS, n_dims)."""
    out = []
    for i in range(len(edges) - SPAN):
        idx = np.linspace(edges[i], edges[i + SPAN], POINTS).round().astype(int)
        out.append(Z[idx])
    return np.array(out).reshape(-1, POINTS, Z.shape[1])


def twin_ratios(W: np.ndarray) -> np.ndarray:
    """log(distance to the nearest non-overlapping window / the window's own spread), shape (n,)."""
    flat = W.reshape(len(W), -1)
    D = cdist(flat, flat)  # (n, n), without an (n, n, points x dims) intermediate
    for i in range(len(W)):
        D[i, max(0, i - SPAN + 1):i + SPAN] = np.inf  # a window overlaps its neighbours
    spread = np.linalg.norm(W - W.mean(axis=1, keepdims=True), axis=(1, 2))
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.log(D.min(axis=1) / spread)
    # A window that does not move is no stroke, however alike two stillnesses are.
    return np.where(spread > 0, ratio, np.inf)


def rhythmic_runs(Z: np.ndarray, edges: np.ndarray) -> list[tuple[int, int]]:
    """Runs of pieces that form rhythmic phases.

    Parameters
    ----------
    Z : array, shape (n_samples, n_dims)
        The reduced trajectory.
    edges : array of int, shape (n_pieces + 1,)
        First sample of every kinematic piece and the last sample.

    Returns
    -------
    list of (first_piece, end_piece)
        Piece index ranges ``[first, end)`` of each rhythmic phase.
    """
    n_pieces = len(edges) - 1
    if n_pieces < MIN_WINDOWS + SPAN - 1:
        return []
    repeats = twin_ratios(window_descriptors(Z, edges)) < 0.0
    # A piece belongs to a repeating stretch when a window that contains it repeats.
    piece = np.zeros(n_pieces, dtype=bool)
    for i in np.flatnonzero(repeats):
        piece[i:i + SPAN] = True
    runs, start = [], None
    for j, flag in enumerate(np.append(piece, False)):
        if flag and start is None:
            start = j
        elif not flag and start is not None:
            if repeats[start:j].sum() >= MIN_WINDOWS:
                runs.append((start, j))
            start = None
    return runs


