"""Rhythmic (periodic) dynamic movement primitive, Ijspeert et al. (2013), section 2.2.

    tau v' = K (g - x) - D v + K r f(phi)
    tau x' = v
    tau phi' = 1                       (phi in [0, 2 pi): one period lasts 2 pi tau)
    f(phi) = sum_i w_i psi_i(phi) / sum_i psi_i(phi),   psi_i(phi) = exp(h (cos(phi - c_i) - 1))

``g`` is the anchor the oscillation is centred on and ``r`` scales its amplitude: a moved anchor
shifts the whole cycle, ``r = 2`` doubles it, ``tau`` sets the tempo. The written form matches
:class:`motion.dmp.DMP` (the same K and critical damping), so the two kinds of primitive read alike.
A stir, a wipe or a shake is learned from a demonstration of a few cycles: the period comes from
the data's autocorrelation (refined by the best-fitting Fourier series), the demonstrated cycle is
that Fourier series (its harmonics chosen by BIC, so cycles that vary average out), and the forcing
term is fitted to it by ridge regression with its penalty chosen by generalised cross-validation:
nothing is tuned.
"""
from __future__ import annotations

import numpy as np

from motion.integrate import input_times, linear_rollout
from motion.regression import ridge_solve
from motion.validation import check_trajectory


def estimate_period(t: np.ndarray, X: np.ndarray) -> float:
    """The fundamental period of a multi-dimensional oscillation, seconds.

    The autocorrelation summed over the (mean-removed) coordinates peaks again after one period: the
    highest peak after its first zero crossing, refined by a parabola through the peak's neighbours
    and then by the best-fitting Fourier series (:func:`refine_period`).
    Raises ValueError when the data hold less than about one and a half cycles.
    """
    Y = X - X.mean(axis=0)
    n = len(Y)
    nfft = 1 << (2 * n - 1).bit_length()
    F = np.fft.rfft(Y, nfft, axis=0)
    ac = np.fft.irfft(np.sum(np.abs(F) ** 2, axis=1), nfft)[:n]
    ac = ac / (n - np.arange(n))  # unbiased: long lags average fewer products
    below = np.flatnonzero(ac < 0)
    if len(below) == 0:
        raise ValueError("no oscillation found: the autocorrelation never turns negative")
    first = below[0]
    usable = ac[first:int(n / 1.5)]  # one and a half cycles at least: longer lags rest on too few products
    k = int(np.argmax(usable)) + first if len(usable) >= 3 else -1
    if not (0 < k < first + len(usable) - 1 and ac[k] > 0):
        raise ValueError("no whole cycle found: a rhythmic demonstration needs about one and a half cycles or more")
    if 0 < k < n - 1:
        a, b, c = ac[k - 1], ac[k], ac[k + 1]
        den = a - 2 * b + c
        k = k + (0.5 * (a - c) / den if den < 0 else 0.0)
    dt = (t[-1] - t[0]) / (n - 1)
    period = refine_period(t, X, float(k * dt))
    if not 2 * dt < period <= (t[-1] - t[0]) / 1.5:
        raise ValueError("no whole cycle found: a rhythmic demonstration needs about one and a half cycles or more")
    return period


def fourier_design(t: np.ndarray, period: float, harmonics: int, derivative: int = 0) -> np.ndarray:
    """Columns [1, cos(k w t), sin(k w t)] for k = 1..harmonics (or their ``derivative``-th
    derivatives), shape (n_samples, 2 harmonics + 1)."""
    w = 2 * np.pi * np.arange(1, harmonics + 1) / period
    arg = np.outer(t, w)
    scale = w**derivative
    cos_d = [np.cos, lambda a: -np.sin(a), lambda a: -np.cos(a)][derivative](arg) * scale
    sin_d = [np.sin, np.cos, lambda a: -np.sin(a)][derivative](arg) * scale
    const = np.full((len(t), 1), 1.0 if derivative == 0 else 0.0)
    return np.hstack([const, cos_d, sin_d])


def mean_cycle(t: np.ndarray, X: np.ndarray, period: float) -> tuple[np.ndarray, int]:
    """Fourier coefficients, shape (2 H + 1, n_dims), of the cycle that fits the data best, H by
    BIC (the noise variance estimated from each fit's residual), at most a quarter of the samples
    per period and 20."""
    n, d = X.shape
    per_period = period / ((t[-1] - t[0]) / (n - 1))
    best = None
    for H in range(1, int(max(1, min(20, per_period // 4))) + 1):
        A = fourier_design(t, period, H)
        coef, *_ = np.linalg.lstsq(A, X, rcond=None)
        rss = float(np.sum((X - A @ coef) ** 2))
        bic = n * d * np.log(max(rss, 1e-300) / (n * d)) + (2 * H + 1) * d * np.log(n)
        if best is None or bic < best[0]:
            best = (bic, coef, H)
    return best[1], best[2]


def refine_period(t: np.ndarray, X: np.ndarray, guess: float, harmonics: int = 8) -> float:
    """The period near ``guess`` (within a sample of the autocorrelation's lag either way) that
    minimises the residual of a Fourier series of ``harmonics`` harmonics fitted to the data: a
    lag on the sample grid is off by up to half a sample, and that error accumulates every cycle."""
    from scipy.optimize import minimize_scalar

    tt = t - t[0]
    dt = tt[-1] / (len(tt) - 1)

    def residual(T: float) -> float:
        A = fourier_design(tt, T, harmonics)
        coef, *_ = np.linalg.lstsq(A, X, rcond=None)
        return float(np.sum((X - A @ coef) ** 2))

    span = max(dt, 0.02 * guess)
    return float(minimize_scalar(residual, bounds=(guess - span, guess + span), method="bounded",
                                 options={"xatol": 1e-6 * guess}).x)


def periodic_features(phi: np.ndarray, centers: np.ndarray, width: float) -> np.ndarray:
    """Normalised von Mises activations, shape (n_samples, n_basis)."""
    psi = np.exp(width * (np.cos(phi[:, None] - centers[None, :]) - 1.0))
    return psi / psi.sum(axis=1, keepdims=True)


class RhythmicDMP:
    """A periodic DMP for any number of dimensions.

    Parameters
    ----------
    n_basis : int or None
        Von Mises basis functions over one period. ``None`` chooses 25 per period (GCV-chosen ridge
        keeps the surplus from fitting noise), at most half the samples of one period, at least 6.
    stiffness : float
        K, as in :class:`motion.dmp.DMP`.
    damping : float or None
        D; ``None`` gives critical damping ``2 sqrt(K)``.
    regularization : float or None
        Ridge penalty relative to the mean squared singular value; ``None``: by GCV.

    Attributes
    ----------
    weights_ : array, shape (n_dims, n_basis)
    centers_ : array, shape (n_basis,)
        Basis centres in [0, 2 pi).
    width_ : float
        h of every basis function (neighbours cross at half height).
    tau_ : float
        Period / (2 pi), seconds.
    period_ : float
        The demonstrated period, seconds.
    anchor_ : array, shape (n_dims,)
        Centre of the oscillation (the mean cycle's constant term).
    harmonics_ : int
        Harmonics of the mean cycle (BIC).
    start_, start_velocity_ : arrays, shape (n_dims,)
        Where and how fast the demonstration began (the default start of a rollout).
    duration_ : float
        Length of the demonstration, seconds (the default length of a rollout).
    damping_ : float
    n_dims_, n_basis_ : int
    """

    def __init__(self, n_basis: int | None = None, stiffness: float = 150.0, damping: float | None = None,
                 regularization: float | None = None):
        self.n_basis = n_basis
        self.stiffness = stiffness
        self.damping = damping
        self.regularization = regularization

    def get_params(self) -> dict:
        """The constructor's parameters (scikit-learn style)."""
        return {k: getattr(self, k) for k in ("n_basis", "stiffness", "damping", "regularization")}

    def fit(self, t: np.ndarray, X: np.ndarray) -> "RhythmicDMP":
        """Learn the period, the anchor and the forcing term from a demonstration of some cycles.

        Parameters
        ----------
        t : array, shape (n_samples,)
            Uniformly spaced sample times.
        X : array, shape (n_samples, n_dims) or (n_samples,)

        Returns
        -------
        self
        """
        t, X = check_trajectory(t, X, 8, "a rhythmic demonstration")
        if not (self.stiffness > 0 and self._damping() > 0):
            raise ValueError("stiffness and damping must be positive")
        t = t - t[0]
        period = estimate_period(t, X)
        tau = period / (2 * np.pi)
        per_period = period / (t[-1] / (len(t) - 1))
        n_basis = self.n_basis or int(np.clip(25, 6, max(6, per_period // 2)))
        if n_basis < 2:
            raise ValueError(f"n_basis must be at least 2, got {n_basis}")
        centers = 2 * np.pi * np.arange(n_basis) / n_basis
        width = float(np.log(2.0) / (1.0 - np.cos(np.pi / n_basis)))
        # The cycle the demonstration repeats: its Fourier series (harmonics by BIC) gives the
        # anchor and exact derivatives, so cycles that vary average out and no spline is needed.
        coef, harmonics = mean_cycle(t, X, period)
        grid = np.linspace(0.0, period, 8 * n_basis, endpoint=False)
        x, xd, xdd = (fourier_design(grid, period, harmonics, k) @ coef for k in range(3))
        anchor = coef[0]
        K, D = float(self.stiffness), self._damping()
        # Invert the transformation system: the forcing that makes the cycle one of its solutions.
        f_target = (tau**2 * xdd + D * tau * xd) / K - (anchor - x)
        phi = grid / tau
        # Contiguous, as a loaded file's are: the same memory layout gives the same bits.
        self.weights_ = np.ascontiguousarray(ridge_solve(periodic_features(phi, centers, width), f_target,
                                                         self.regularization))
        self.centers_, self.width_ = centers, width
        self.tau_, self.period_ = float(tau), float(period)
        self.duration_ = float(t[-1])
        self.anchor_ = anchor
        self.harmonics_ = harmonics
        self.start_ = X[0].copy()
        self.start_velocity_ = (fourier_design(t[:1], period, harmonics, 1) @ coef)[0]
        self.damping_ = D
        self.n_dims_, self.n_basis_ = X.shape[1], n_basis
        return self

    def forcing(self, phi: np.ndarray) -> np.ndarray:
        """Forcing term at phases ``phi``, shape (n_samples, n_dims)."""
        return periodic_features(np.asarray(phi, dtype=float), self.centers_, self.width_) @ self.weights_.T

    def rollout(self, dt: float, duration: float | None = None, tau: float | None = None, x0: np.ndarray | None = None,
                xd0: np.ndarray | None = None, anchor: np.ndarray | None = None,
                amplitude: float = 1.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Open-loop reproduction.

        Parameters
        ----------
        dt : float
            Step, seconds.
        duration : float, optional
            Length, seconds; the demonstration's by default.
        tau : float, optional
            Tempo: one period lasts ``2 pi tau``; the demonstration's by default.
        x0, xd0 : arrays, shape (n_dims,), optional
            Start and its velocity; by default the demonstration's, moved with the anchor and
            scaled with the amplitude and tempo (the modulated cycle's own start).
        anchor : array, shape (n_dims,), optional
            Centre of the oscillation; the demonstration's by default.
        amplitude : float
            r: 1 is the demonstrated amplitude.

        Returns
        -------
        t : array, shape (n_steps + 1,)
        x, xd : arrays, shape (n_steps + 1, n_dims)
        """
        self._check_fitted()
        tau = self.tau_ if tau is None else float(tau)
        duration = self.duration_ if duration is None else float(duration)
        if not (dt > 0 and tau > 0 and duration > 0):
            raise ValueError(f"dt, tau and duration must be positive, got {dt}, {tau}, {duration}")
        g = self.anchor_ if anchor is None else self._vector(anchor, "anchor")
        r = float(amplitude)
        # By default the motion starts where the modulated cycle starts: the demonstrated start
        # moved with the anchor and scaled about it, at the demonstrated velocity scaled by the
        # amplitude and the tempo, so no transient precedes the cycle.
        x0 = g + r * (self.start_ - self.anchor_) if x0 is None else self._vector(x0, "x0")
        xd0 = r * (self.tau_ / tau) * self.start_velocity_ if xd0 is None else self._vector(xd0, "xd0")
        n_steps = max(1, int(round(duration / dt)))
        K = float(self.stiffness)
        phi = input_times(n_steps, dt) / tau
        u = K * g + K * r * self.forcing(phi)
        x, v = linear_rollout(u, x0, tau * xd0, K, self.damping_, tau, dt)
        return np.arange(n_steps + 1) * dt, x, v / tau

    def _damping(self) -> float:
        return 2.0 * np.sqrt(self.stiffness) if self.damping is None else float(self.damping)

    def _check_fitted(self) -> None:
        if not hasattr(self, "weights_"):
            raise RuntimeError("this rhythmic DMP is not fitted yet: call fit(t, X) or load it from a file")

    def _vector(self, value, name: str) -> np.ndarray:
        arr = np.asarray(value, dtype=float).reshape(-1)
        if arr.shape != (self.n_dims_,) or not np.all(np.isfinite(arr)):
            raise ValueError(f"{name} must be {self.n_dims_} finite numbers, got {np.shape(value)}")
        return arr

    def __repr__(self) -> str:
        fitted = f", n_dims={self.n_dims_}, period={self.period_:.3g}" if hasattr(self, "weights_") else ""
        return f"RhythmicDMP(n_basis={self.n_basis}{fitted})"
