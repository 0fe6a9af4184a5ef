"""Small and large magnitudes: the two groups a set of spreads falls into.

A learned threshold that reads "small against large" from values spanning orders of magnitude:
the exact two-means split of their logarithms (Otsu's threshold), provided a two-component
Gaussian mixture fits them better than one (BIC). Nothing is set by hand: with no second group
there is no threshold.
"""
from __future__ import annotations

import numpy as np
from sklearn.mixture import GaussianMixture


def two_log_groups(values: np.ndarray, floor: float = 0.0, seed: int = 0) -> GaussianMixture | None:
    """A two-component Gaussian mixture on log10 of the ``values`` above ``floor`` (their absolute
    values), or None when fewer than ten are left or BIC prefers one component: the reading of
    "small values and large ones" that :func:`log_two_means_split`, ``skilligent.clearance`` and
    ``skilligent.pipeline.incidental_noise`` share."""
    x = np.abs(np.asarray(values, dtype=float))
    x = np.log10(x[x > floor]).reshape(-1, 1)
    if len(x) < 10:
        return None
    two = GaussianMixture(2, random_state=seed).fit(x)
    if two.bic(x) >= GaussianMixture(1, random_state=seed).fit(x).bic(x):
        return None
    return two


def log_two_means_split(values: np.ndarray, floor: float = 0.0, seed: int = 0) -> float | None:
    """The split of the ``values`` above ``floor`` into two groups that minimises the squared
    spread of their logs within the groups (exact two-means in one dimension), at the geometric
    mean of the two values it falls between; None when fewer than ten are left or BIC prefers one
    Gaussian to two for their logs.

    Unlike a mixture's posterior crossing it does not fit each group's width, so a long tail of
    tiny values in the small group does not drag the split into it."""
    if two_log_groups(values, floor, seed) is None:
        return None
    x = np.abs(np.asarray(values, dtype=float))
    x = np.sort(np.log10(x[x > floor]))
    n = len(x)
    csum, csq = np.cumsum(x), np.cumsum(x * x)
    k = np.arange(1, n)  # the first k values form the small group
    within = (csq[k - 1] - csum[k - 1] ** 2 / k) + (csq[-1] - csq[k - 1] - (csum[-1] - csum[k - 1]) ** 2 / (n - k))
    i = int(np.argmin(within)) + 1
    return float(10 ** ((x[i - 1] + x[i]) / 2))
