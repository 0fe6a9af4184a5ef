"""Evaluation metrics for segmentation; evaluation only, never used while learning."""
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
