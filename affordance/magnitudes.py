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


MAX_GROUPS = 6  # a bound on the search, not a choice: BIC picks 3 groups on the tea-service spreads


def log_std_resolution(n: float) -> float:
    """Standard deviation of log10 of a sample standard deviation of ``n`` normal values, the
    delta method's log10(e) / sqrt(2 (n - 1)): how finely spreads measured from ``n`` values can
    be told apart on a log scale (0.06 for 30 values)."""
    if n < 2:
        raise ValueError(f"a spread needs at least two values, got {n}")
    return float(np.log10(np.e) / np.sqrt(2.0 * (n - 1.0)))


def largest_group_edge(values: np.ndarray, floor: float = 0.0, seed: int = 0,
                       resolution: float = 0.0) -> float | None:
    """The lower edge of the group of largest ``values`` above ``floor``: Gaussian mixtures of 1 to
    ``MAX_GROUPS`` components on the logs (at most one per five values), the one of lowest BIC, and
    the highest point below the top component's mean where another component is more probable (on
    a grid of 2000 points). None when fewer than ten values are left or BIC prefers one component.

    A long tail of tiny values gets components of its own instead of widening the group next to the
    largest one, so the edge stays where the large group begins (an exact two-means split of the
    logs fell into the middle group instead, on four of five demonstration sets).

    ``resolution`` (log10 units, :func:`log_std_resolution` for spreads) is how finely the values
    are measured: no group is narrower. Without it, values that agree by construction (similar
    actions' spreads, within their sampling noise) formed spikes of a few hundredths that BIC paid
    for, the large group split in two, and the edge fell into its middle depending on EM's start
    (on demo seed 2: six groups and an edge of 0.34 against three and 0.15)."""
    x = np.abs(np.asarray(values, dtype=float))
    x = np.log10(x[x > floor]).reshape(-1, 1)
    if len(x) < 10:
        return None
    reg = max(float(resolution) ** 2, 1e-6)  # 1e-6: scikit-learn's own default
    fits = [GaussianMixture(k, random_state=seed, reg_covar=reg).fit(x)
            for k in range(1, min(MAX_GROUPS, len(x) // 5) + 1)]
    best = min(fits, key=lambda g: g.bic(x))
    if best.n_components == 1:
        return None
    top = int(np.argmax(best.means_.ravel()))
    grid = np.linspace(float(x.min()), float(best.means_[top, 0]), 2000).reshape(-1, 1)
    other = np.flatnonzero(best.predict_proba(grid).argmax(axis=1) != top)
    if len(other) == 0:
        return None
    return float(10 ** ((grid[other[-1], 0] + grid[min(other[-1] + 1, len(grid) - 1), 0]) / 2))
