"""Noise estimation and adaptive PCA for segmentation (paper section II-A.1).

The paper keeps the principal components that carry "90-100 %" of the eigenvalue mass. Here the
share is not a knob: it is the mass of every component whose eigenvalue stands above what sensor
noise alone would produce (the Marchenko-Pastur edge sigma^2 (1 + sqrt(d/n))^2 of an n x d white
noise sample, raised by the uncertainty of the noise estimate), clipped into [0.9, 1.0] as the paper
prescribes.
"""
from __future__ import annotations

import numpy as np
from sklearn.decomposition import PCA

# Var of the third difference of unit white noise: 1 + 9 + 9 + 1.
_THIRD_DIFF_VAR = 20.0
_MAD_TO_STD = 1.4826


def noise_std(X: np.ndarray) -> np.ndarray:
    """Per-column standard deviation of white sensor noise, from the data alone.

    The third difference of a smooth motion sampled at tens of hertz is tiny, that of white noise has
    variance 20 sigma^2; the median absolute deviation keeps the few samples where the motion's jerk
    changes (the boundaries we look for) from inflating the estimate.

    Parameters
    ----------
    X : array, shape (n_samples, n_dims)

    Returns
    -------
    sigma : array, shape (n_dims,)
    """
    d3 = np.diff(X, n=3, axis=0)
    mad = np.median(np.abs(d3 - np.median(d3, axis=0)), axis=0)
    return _MAD_TO_STD * mad / np.sqrt(_THIRD_DIFF_VAR)


class AdaptivePCA:
    """PCA that keeps the components standing above the noise, between 90 % and 100 % of the mass.

    Parameters
    ----------
    min_share : float
        Lower end of the kept eigenvalue mass (the paper's 90 %).
    above_noise : bool
        Keep every component above the noise edge (default); ``False`` keeps the fewest components
        that reach ``min_share``.

    Attributes
    ----------
    pca_ : sklearn.decomposition.PCA
        Fitted on all components.
    n_components_ : int
        Components kept.
    share_ : float
        Eigenvalue mass they carry, in [0.9, 1.0].
    noise_var_ : float
        Pooled noise variance (median over columns of :func:`noise_std` squared).
    """

    def __init__(self, min_share: float = 0.9, above_noise: bool = True):
        self.min_share = min_share
        self.above_noise = above_noise

    def fit(self, X: np.ndarray) -> "AdaptivePCA":
        X = np.asarray(X, dtype=float)
        n, d = X.shape
        self.pca_ = PCA(n_components=min(n, d), svd_solver="full").fit(X)
        eig = self.pca_.explained_variance_
        self.noise_var_ = float(np.median(noise_std(X)) ** 2)
        # The edge, raised by three standard errors of the noise estimate itself (a MAD-based variance
        # from n - 3 differences in d columns has a relative standard error of about 2.3/sqrt(n d)).
        edge = self.noise_var_ * (1.0 + np.sqrt(d / n)) ** 2 * (1.0 + 3 * 2.33 / np.sqrt(max(n - 3, 1) * d))
        above = int(np.sum(eig > edge)) if self.above_noise else 0
        mass = np.cumsum(eig) / max(eig.sum(), 1e-300)
        needed = int(np.searchsorted(mass, self.min_share - 1e-12) + 1)
        self.n_components_ = int(np.clip(max(above, needed), 1, len(eig)))
        self.share_ = float(mass[self.n_components_ - 1])
        return self

    def transform(self, X: np.ndarray) -> np.ndarray:
        """Scores on the kept components, shape (n_samples, n_components_)."""
        return self.pca_.transform(np.asarray(X, dtype=float))[:, : self.n_components_]

    def fit_transform(self, X: np.ndarray) -> np.ndarray:
        return self.fit(X).transform(X)
