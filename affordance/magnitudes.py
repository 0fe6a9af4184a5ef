"""Small and large magnitudes: the groups a set of spreads falls into.

Learned thresholds that read "small against large" from values spanning orders of magnitude: a
two-component Gaussian mixture on their logarithms, if it fits better than one (BIC), or the lower
edge of the largest values' group with as many groups as BIC finds (:func:`largest_group_edge`).
Nothing is set by hand: with no second group there is no threshold.
"""
from __future__ import annotations

import numpy as np
from sklearn.mixture import GaussianMixture


def two_log_groups(values: np.ndarray, floor: float = 0.0, seed: int = 0) -> GaussianMixture | None:
    """A two-component Gaussian mixture on log10 of the ``values`` above ``floor`` (their absolute
    values), or None when fewer than ten are left or BIC prefers one component: the reading of
    "small values and large ones" that ``skilligent.clearance`` and
    ``skilligent.pipeline.incidental_noise`` share."""
    x = np.abs(np.asarray(values, dtype=float))
    x = np.log10(x[x > floor]).reshape(-1, 1)
    if len(x) < 10:
        return None
    two = GaussianMixture(2, random_state=seed).fit(x)
    if two.bic(x) >= GaussianMixture(1, random_state=seed).fit(x).bic(x):
        return None
    return two


MAX_GROUPS = 6  # a bound on the search, not a choice: BIC picks 3-4 groups on the tea-service spreads


def largest_group_edge(values: np.ndarray, floor: float = 0.0, seed: int = 0) -> float | None:
    """The lower edge of the group of largest ``values`` above ``floor``: Gaussian mixtures of 1 to
    ``MAX_GROUPS`` components on the logs (at most one per five values), the one of lowest BIC, and
    the highest point below the top component's mean where another component is more probable (on
    a grid of 2000 points). None when fewer than ten values are left or BIC prefers one component.

    A long tail of tiny values gets components of its own instead of widening the group next to the
    largest one, so the edge stays where the large group begins (an exact two-means split of the
    logs fell into the middle group instead, on four of five demonstration sets)."""
    x = np.abs(np.asarray(values, dtype=float))
    x = np.log10(x[x > floor]).reshape(-1, 1)
    if len(x) < 10:
        return None
    fits = [GaussianMixture(k, random_state=seed).fit(x) for k in range(1, min(MAX_GROUPS, len(x) // 5) + 1)]
    best = min(fits, key=lambda g: g.bic(x))
    if best.n_components == 1:
        return None
    top = int(np.argmax(best.means_.ravel()))
    grid = np.linspace(float(x.min()), float(best.means_[top, 0]), 2000).reshape(-1, 1)
    other = np.flatnonzero(best.predict_proba(grid).argmax(axis=1) != top)
    if len(other) == 0:
        return None
    return float(10 ** ((grid[other[-1], 0] + grid[min(other[-1] + 1, len(grid) - 1), 0]) / 2))
