"""A zero-velocity baseline for segmentation benchmarks (not used by the pipeline).

Boundaries are the local minima of the smoothed speed that fall below 20 % of its 95th
percentile, at least 5 samples apart. The smoothing (a 7-sample cubic Savitzky-Golay filter) and
both thresholds are hand-set, which is exactly what the framework's own segmenters avoid.
"""
from __future__ import annotations

import numpy as np
from scipy.signal import argrelmin, savgol_filter


def zero_velocity_boundaries(t: np.ndarray, X: np.ndarray, fraction: float = 0.2, window: int = 7,
                             separation: int = 5) -> np.ndarray:
    """Sample indices of speed minima below ``fraction`` of the 95th-percentile speed."""
    dt = float(np.median(np.diff(t)))
    V = savgol_filter(X, window, 3, deriv=1, delta=dt, axis=0)
    speed = np.linalg.norm(V, axis=1)
    level = fraction * np.percentile(speed, 95)
    minima = [int(i) for i in argrelmin(speed, order=2)[0] if speed[i] < level]
    kept: list[int] = []
    for i in minima:
        if kept and i - kept[-1] < separation:
            if speed[i] < speed[kept[-1]]:
                kept[-1] = i
        else:
            kept.append(i)
    return np.array([i for i in kept if 0 < i < len(t) - 1], dtype=int)
