"""Autonomous segmentation of a demonstration into motion primitives (paper section II-A).

``Segmenter(method="piecewise")`` (default) and ``Segmenter(method="gmm")`` (the paper's method)
share the adaptive PCA of :mod:`motion.reduction`; neither has a window, threshold or count to tune.
"""
from __future__ import annotations

import warnings

import numpy as np
from scipy.interpolate import splev, splrep
from scipy.signal import argrelmin

from motion.gmm_segmentation import crossing_times, fit_gmm_by_bic, time_marginals, time_responsibilities
from motion.piecewise import (DEGREE, SEGMENT_MODELS, n_params, optimal_partition, select_models, window_basis,
                              window_costs)
from motion.reduction import AdaptivePCA, noise_std
from motion.rhythm import rhythmic_runs
from motion.validation import check_trajectory

METHODS = ("piecewise", "gmm")
SPEED_NOISE = ("pooled", "per_coordinate")


class Segmenter:
    """Split a multi-dimensional trajectory into motion segments.

    Parameters
    ----------
    method : {"piecewise", "gmm"}
        ``"piecewise"``: exact BIC-optimal partition into minimum-jerk-family quintic pieces
        (:mod:`motion.piecewise`). ``"gmm"``: the paper's GMM over [t, PCA scores] with the number
        of Gaussians chosen by BIC and boundaries at crossings of the time responsibilities.
    n_init : int
        EM restarts per GMM size (``"gmm"`` only). The paper uses one; 5 is markedly better.
    covariance_type : {"full", "diag"}
        GMM covariances (``"gmm"`` only); the paper's are full.
    random_state : int or None
        Seed of k-means/EM (``"gmm"`` only); the piecewise method is deterministic.
    rhythmic : bool
        ``"piecewise"`` only: merge runs of pieces that repeat (a stir's strokes) into one rhythmic
        segment (:mod:`motion.rhythm`). The kinematic pieces stay in ``pieces_``.
    speed_noise : {"pooled", "per_coordinate"}
        ``"piecewise"`` only: the noise each coordinate's speed spline is smoothed by. ``"pooled"``
        (default) is the median over the channels, right when they are alike (joints); with
        channels of unlike noise (a noisy position beside a noiseless orientation) it is that of the
        quietest, and the spline chases the others' noise (31 s instead of 0.5 s for a 3400-sample
        pose with motion-capture noise). ``"per_coordinate"`` takes each coordinate's own, never
        below the pooled one (docs/design.md, decisions).

    Attributes
    ----------
    boundaries_ : array of int, shape (n_segments - 1,)
        Index of the first sample of each segment after the first.
    segments_ : array of int, shape (n_segments, 2)
        First and last sample of every segment; neighbours share their boundary sample.
    n_components_ : int
        Gaussians of the selected GMM (``"gmm"``) or pieces of the partition (``"piecewise"``).
    n_pca_dims_ : int
        Principal components kept; ``pca_share_`` is their eigenvalue mass in [0.9, 1].
    noise_std_ : float
        Estimated sensor noise (pooled, in the units of X).
    residual_std_ : float
        ``"piecewise"`` only: the noise level the partition was chosen with, the larger of the
        sensor noise and the pieces' residual (a fixed point, see ``_fit_piecewise``).
    segment_models_ : list of str
        ``"piecewise"`` only: the model BIC chose for each kinematic piece ("rest" or "stop").
    pieces_ : array of int
        ``"piecewise"`` only: the kinematic pieces' boundaries, before rhythmic runs are merged.
    segment_kinds_ : list of str
        ``"piecewise"`` only: ``"discrete"`` or ``"rhythmic"`` for every segment.
    gmm_, bic_ : GaussianMixture, dict
        ``"gmm"`` only: the selected mixture and the BIC of every size tried.
    time_weights_, time_means_, time_vars_ : arrays, shape (n_components_,)
        ``"gmm"`` only: the time marginals sorted by mean, what :meth:`responsibilities` uses.
    t_ : array, shape (n_samples,)
        The sample times the segmentation refers to.
    """

    def __init__(self, method: str = "piecewise", n_init: int = 1, covariance_type: str = "full",
                 random_state: int | None = 0, rhythmic: bool = True, speed_noise: str = "pooled"):
        self.method = method
        self.n_init = n_init
        self.covariance_type = covariance_type
        self.random_state = random_state
        self.rhythmic = rhythmic
        self.speed_noise = speed_noise

    def get_params(self) -> dict:
        """The constructor's parameters (scikit-learn style), e.g. to build an unfitted copy."""
        return {k: getattr(self, k) for k in ("method", "n_init", "covariance_type", "random_state", "rhythmic",
                                              "speed_noise")}

    def fit(self, t: np.ndarray, X: np.ndarray) -> "Segmenter":
        """Segment one trajectory.

        Parameters
        ----------
        t : array, shape (n_samples,)
            Sample times, uniformly spaced (a recording's jitter of a few percent is fine).
        X : array, shape (n_samples, n_dims)
            Joint positions (and any other channel in commensurate units, e.g. a scaled gripper).

        Returns
        -------
        self
        """
        if self.method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {self.method!r}")
        if self.speed_noise not in SPEED_NOISE:
            raise ValueError(f"speed_noise must be one of {SPEED_NOISE}, got {self.speed_noise!r}")
        t, X = _check(t, X)
        self.t_ = t
        # The GMM's parameter count grows with the square of the dimension: at 100 % of the mass BIC
        # cannot afford one Gaussian per motion, so the paper's method keeps the fewest components
        # reaching 90 %; the piecewise method keeps every component that stands above the noise.
        reduction = AdaptivePCA(above_noise=self.method == "piecewise").fit(X)
        Z = reduction.transform(X)
        self.pca_ = reduction
        self.n_pca_dims_ = reduction.n_components_
        self.pca_share_ = reduction.share_
        # A numerical floor only, for noise-free synthetic data; real sensors are far above it.
        self.noise_std_ = max(np.sqrt(reduction.noise_var_), 1e-9 * float(np.std(Z)) + 1e-300)
        if self.method == "piecewise":
            cuts = self._merge_rhythmic(Z, self._still_ends(Z, self._fit_piecewise(Z)))
        else:
            cuts = self._fit_gmm(t, Z)
        self.boundaries_ = np.asarray(cuts, dtype=int)
        edges = np.concatenate([[0], self.boundaries_, [len(t) - 1]])
        self.segments_ = np.stack([edges[:-1], edges[1:]], axis=1)
        return self

    def _fit_piecewise(self, Z: np.ndarray) -> np.ndarray:
        """BIC partition; the noise level is the larger of the sensor noise and what the chosen
        pieces leave unexplained, found as a fixed point (real motions are not exact quintics, and
        a sensor noise far below the model's misfit makes every wiggle a boundary)."""
        n, d = Z.shape
        names = list(SEGMENT_MODELS)
        params = np.array([n_params(DEGREE, v) for v in SEGMENT_MODELS.values()]) * d
        # Only windows between candidate boundaries can be segments: their costs alone are computed,
        # and the partition runs over the candidates (index u is sample P[u]).
        noise = self.noise_std_
        if self.speed_noise == "per_coordinate":
            noise = np.maximum(noise, noise_std(Z))
        P = np.flatnonzero(slowdown_candidates(self.t_, Z, noise))
        sigma, cuts = self.noise_std_, None
        sse = window_costs(Z, candidates=P)  # of the data as it is; each noise level rescales them
        for _ in range(20):
            C, choice = select_models(sse, Z.shape, scale=sigma)
            new_cuts, _ = optimal_partition(C, np.log(n))
            ends = np.concatenate([[0], new_cuts, [len(P) - 1]])
            k = params[[choice[a, b] for a, b in zip(ends[:-1], ends[1:])]]
            rss = sum(C[a, b] for a, b in zip(ends[:-1], ends[1:])) - float(k.sum()) * np.log(n)
            residual = sigma * np.sqrt(max(rss, 0.0) / max(n * d - k.sum(), 1))
            if cuts is not None and np.array_equal(cuts, P[new_cuts]):
                break
            cuts = P[new_cuts]
            sigma = max(sigma, residual)
        self.residual_std_ = float(sigma)
        self.segment_models_ = [names[choice[a, b]] for a, b in zip(ends[:-1], ends[1:])]
        return cuts

    def _still_ends(self, Z: np.ndarray, cuts: np.ndarray) -> np.ndarray:
        """``cuts`` without the boundary of a first or last piece in which nothing moves: the
        recording's own standing still before the motion begins or after it ends, no phase of it
        (the stirring recordings start 80 ms before the arm does, and that onset was a cut). Still
        means that standing at one point explains the piece at least as well, by the partition's
        own BIC and noise level, as any of its motion models."""
        cuts = np.asarray(cuts, dtype=int)
        models = list(self.segment_models_)
        if len(cuts) and _is_still(Z[:cuts[0] + 1], self.residual_std_, len(Z)):
            cuts, models = cuts[1:], models[1:]
        if len(cuts) and _is_still(Z[cuts[-1]:], self.residual_std_, len(Z)):
            cuts, models = cuts[:-1], models[:-1]
        self.segment_models_ = models
        return cuts

    def _merge_rhythmic(self, Z: np.ndarray, cuts: np.ndarray) -> np.ndarray:
        """The pieces' boundaries with every rhythmic run's inner boundaries removed."""
        self.pieces_ = np.asarray(cuts, dtype=int)
        edges = np.concatenate([[0], self.pieces_, [len(Z) - 1]])
        runs = rhythmic_runs(Z, edges) if self.rhythmic else []
        inner = {k for first, end in runs for k in range(first + 1, end)}
        kinds, k = [], 0
        for first, end in sorted(runs) + [(len(edges) - 1, len(edges) - 1)]:
            kinds += ["discrete"] * (first - k) + (["rhythmic"] if end > first else [])
            k = end
        self.segment_kinds_ = kinds
        self.n_components_ = len(kinds)
        return np.array([c for i, c in enumerate(self.pieces_, start=1) if i not in inner], dtype=int)

    def _fit_gmm(self, t: np.ndarray, Z: np.ndarray) -> np.ndarray:
        F = np.column_stack([t, Z])
        self.gmm_, self.bic_ = fit_gmm_by_bic(F, self.n_init, self.covariance_type, self.random_state)
        self.n_components_ = self.gmm_.n_components
        self.time_weights_, self.time_means_, self.time_vars_ = time_marginals(self.gmm_)
        crossings = crossing_times(self.time_weights_, self.time_means_, self.time_vars_)
        idx = np.unique(np.searchsorted(t, crossings))
        return idx[(idx > 0) & (idx < len(t) - 1)]

    def responsibilities(self, t: np.ndarray) -> np.ndarray:
        """h_i(t) of eq. 4, shape (n_times, n_components_) (``"gmm"`` only)."""
        if not hasattr(self, "gmm_"):
            raise RuntimeError("responsibilities exist for a fitted method='gmm' segmenter only")
        return time_responsibilities(t, self.time_weights_, self.time_means_, self.time_vars_)

    def __repr__(self) -> str:
        return f"Segmenter(method={self.method!r})"


def slowdown_candidates(t: np.ndarray, Z: np.ndarray, noise) -> np.ndarray:
    """Where a boundary may lie: the local minima of the speed, and the samples next to them.

    A person's motions meet where the hand slows down most, at a stop or at a via point; inside a
    motion the speed has one bell and no minimum. The speed comes from a cubic smoothing spline per
    coordinate with FITPACK's smoothing condition s = n sigma^2 for the known noise sigma (the
    residual the noise alone would leave). The smoothing shifts a minimum by a sample or two, so the
    two samples on either side are allowed too. Returns a mask over the n + 1 partition points (both
    ends always allowed).
    """
    n = len(t)
    with warnings.catch_warnings():
        # FITPACK warns when its knot iterations stop short of the smoothing condition (a coordinate
        # noisier than the pooled estimate); the spline it returns is still the smoothest it found.
        warnings.filterwarnings("ignore", message="The maximal number of iterations", category=RuntimeWarning)
        sigma = np.broadcast_to(np.asarray(noise, dtype=float), (Z.shape[1],))  # one, or one per coordinate
        V = np.column_stack([splev(t, splrep(t, Z[:, j], k=3, s=n * sigma[j] ** 2), der=1) for j in range(Z.shape[1])])
    speed = np.linalg.norm(V, axis=1)
    minima = argrelmin(speed, order=1)[0]
    allowed = np.zeros(n + 1, dtype=bool)
    allowed[[0, n]] = True
    for offset in (-2, -1, 0, 1, 2):
        allowed[np.clip(minima + offset, 0, n)] = True
    return allowed


def _check(t: np.ndarray, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    t, X = check_trajectory(t, X, 16, "a trajectory to segment")
    dt = np.diff(t)
    if np.max(np.abs(dt - np.median(dt))) > 0.1 * np.median(dt):
        raise ValueError("sample times must be uniformly spaced (resample first); jitter over 10 % found")
    return t, X


def _is_still(Y: np.ndarray, sigma: float, n: int) -> bool:
    """Whether one point explains the piece ``Y`` (m, d) at least as well by BIC (noise ``sigma``,
    penalty log ``n`` per coefficient, as the partition) as every segment model."""
    m, d = Y.shape
    if m < 2:
        return False

    def bic(rss: float, k: int) -> float:
        return rss / sigma**2 + k * d * np.log(n)

    still = bic(float(np.sum((Y - Y.mean(axis=0)) ** 2)), 1)
    total = float(np.sum(Y ** 2))
    for vanishing in SEGMENT_MODELS.values():
        Q = window_basis(m, DEGREE, vanishing)
        if bic(total - float(np.sum((Q.T @ Y) ** 2)), n_params(DEGREE, vanishing)) < still:
            return False
    return True
