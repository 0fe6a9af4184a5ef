"""Input checks shared by the motion layer's estimators."""
from __future__ import annotations

import numpy as np


def check_trajectory(t, X, min_samples: int, what: str = "a trajectory") -> tuple[np.ndarray, np.ndarray]:
    """``t`` (n,) strictly increasing and finite, ``X`` (n, n_dims) finite, n >= ``min_samples``;
    a 1-D ``X`` is one dimension. Raises ValueError saying what is wrong."""
    t = np.asarray(t, dtype=float)
    X = np.asarray(X, dtype=float)
    if X.ndim == 1:
        X = X[:, None]
    if t.ndim != 1 or X.ndim != 2 or len(t) != len(X):
        raise ValueError(f"expected t of shape (n,) and X of shape (n, n_dims), got {t.shape} and {X.shape}")
    if len(t) < min_samples:
        raise ValueError(f"{what} needs at least {min_samples} samples, got {len(t)}")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(X))):
        raise ValueError(f"{what} contains NaN or infinite values")
    if np.any(np.diff(t) <= 0):
        raise ValueError("sample times must be strictly increasing")
    return t, X
