"""Evaluation metrics for segmentation and goal changes; evaluation only, never used while learning."""
from __future__ import annotations

import numpy as np


def boundary_f1(found, truth, tolerance: int = 2) -> tuple[float, float]:
    """F1 of found boundaries against the truth within +-tolerance samples (one-to-one matching),
    and the mean absolute error of the matched ones (NaN if none match)."""
    found = sorted(int(b) for b in found)
    truth = sorted(int(b) for b in truth)
    used, errors = set(), []
    for b in found:
        best = None
        for j, g in enumerate(truth):
            if j not in used and abs(g - b) <= tolerance and (best is None or abs(g - b) < abs(truth[best] - b)):
                best = j
        if best is not None:
            used.add(best)
            errors.append(abs(truth[best] - b))
    tp = len(used)
    if not found and not truth:
        return 1.0, 0.0
    precision = tp / len(found) if found else 0.0
    recall = tp / len(truth) if truth else 0.0
    f1 = 0.0 if tp == 0 else 2 * precision * recall / (precision + recall)
    return f1, float(np.mean(errors)) if errors else float("nan")


def goal_offset_deviation(t: np.ndarray, X: np.ndarray, change: np.ndarray, tt: np.ndarray,
                          xx: np.ndarray) -> float:
    """Worst distance of a motion to a moved goal from the demonstration with the goal's offset
    blended in (the minimum-jerk ramp over the demonstration's duration), as a fraction of the
    demonstration's range (the larger side of its bounding box).

    Parameters
    ----------
    t : array, shape (n_samples,)
    X : array, shape (n_samples, n_dims)
        The demonstration.
    change : array, shape (n_dims,)
        Goal offset.
    tt : array, shape (n_steps,)
        Times of the motion, from 0, over the demonstration's duration.
    xx : array, shape (n_steps, n_dims)
        The motion towards ``X[-1] + change``.
    """
    from motion.dmp import min_jerk_blend

    tau = float(t[-1] - t[0])
    ramp = min_jerk_blend(np.asarray(tt, dtype=float) / tau)
    demo = np.stack([np.interp(tt, t - t[0], X[:, j]) for j in range(X.shape[1])], axis=1)
    reference = demo + ramp[:, None] * change
    extent = float(np.max(X.max(axis=0) - X.min(axis=0)))
    return float(np.max(np.linalg.norm(xx - reference, axis=1)) / extent)
