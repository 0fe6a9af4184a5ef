"""Canonical system and Gaussian basis of a DMP, both functions of the phase s.

The phase decays as ``tau s' = -alpha s``, so ``s(t) = exp(-alpha t / tau)`` in closed form;
nothing here integrates it numerically (a step-late phase is how RK4 loses its order).
"""
from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix


def phase(t: np.ndarray, tau: float, alpha: float) -> np.ndarray:
    """Phase ``s(t) = exp(-alpha t / tau)``.

    Parameters
    ----------
    t : array, shape (n_samples,)
        Time since the start of the motion, seconds.
    tau : float
        Temporal scaling (the nominal duration), seconds.
    alpha : float
        Decay rate of the canonical system.

    Returns
    -------
    s : array, shape (n_samples,)
    """
    return np.exp(-alpha * np.asarray(t, dtype=float) / tau)


def basis_centers_widths(n_basis: int, alpha: float) -> tuple[np.ndarray, np.ndarray]:
    """Centres spread evenly in *time* over the nominal duration and widths from their spacing.

    Centre ``i`` sits at phase ``c_i = exp(-a i)`` with ``a = alpha / (n-1)``; its width makes it
    cross its neighbour at half height, ``h_i = ln 2 / (c_i - c_(i+1))**2`` with
    ``c_i - c_(i+1) = c_i (1 - exp(-a))`` (the last centre uses the same rule towards a virtual next
    one). In time-index coordinates every Gaussian then has the same shape, which
    :func:`forcing_values` exploits.

    Returns
    -------
    centers, widths : arrays, shape (n_basis,)
    """
    if n_basis < 2:
        raise ValueError(f"n_basis must be at least 2, got {n_basis}")
    a = alpha / (n_basis - 1)
    centers = np.exp(-a * np.arange(n_basis))
    return centers, np.log(2.0) / (centers * (1.0 - np.exp(-a))) ** 2


def forcing_features(s: np.ndarray, centers: np.ndarray, widths: np.ndarray) -> np.ndarray:
    """Normalised, phase-gated basis ``Phi[t, i] = s psi_i(s) / sum_j psi_j(s)``.

    With these features the forcing term is ``f(s) = Phi @ w``.

    Parameters
    ----------
    s : array, shape (n_samples,)
    centers, widths : arrays, shape (n_basis,)

    Returns
    -------
    Phi : array, shape (n_samples, n_basis)
    """
    s = np.atleast_1d(np.asarray(s, dtype=float))
    return gated_features(s[:, None], centers[None, :], widths[None, :])


def gated_features(s: np.ndarray | float, centers: np.ndarray, widths: np.ndarray) -> np.ndarray:
    """:func:`forcing_features` on arrays already shaped for broadcasting, without conversions
    (a DMP stepper evaluates one phase four times a step).

    Parameters
    ----------
    s : array, shape (n_samples, 1), or float
    centers, widths : arrays, shape (1, n_basis)

    Returns
    -------
    Phi : array, shape (n_samples, n_basis) (1 row for a float ``s``)
    """
    # Subtracting the row maximum of the exponent keeps the normalisation finite far from
    # every centre (s -> 0 after the nominal duration), where plain exp() underflows to 0/0.
    log_psi = -widths * (s - centers) ** 2
    log_psi -= log_psi.max(axis=1, keepdims=True)
    psi = np.exp(log_psi)
    return s * psi / psi.sum(axis=1, keepdims=True)


# Neighbours on each side that a banded evaluation keeps. Neighbouring Gaussians cross at half height,
# so the k-th neighbour weighs about 2**(-k^2) of the nearest: at 8 that is 5e-20, below rounding.
BAND = 8


def forcing_values(s: np.ndarray, centers: np.ndarray, widths: np.ndarray, weights: np.ndarray,
                   alpha: float) -> np.ndarray:
    """Forcing term ``f(s) = Phi(s) @ weights.T`` without forming the full feature matrix.

    Each phase only sees the ``2 BAND + 1`` basis functions around its nearest centre (the centres
    are evenly spaced in time, so the nearest one is found in closed form); the others contribute
    less than 1e-19 relative. Requires the centres and widths of :func:`basis_centers_widths`. This
    makes a 10 000-step rollout with hundreds of basis functions cost
    O(n_steps * BAND) instead of O(n_steps * n_basis).

    Parameters
    ----------
    s : array, shape (n_samples,)
    centers, widths : arrays, shape (n_basis,)
    weights : array, shape (n_dims, n_basis)
    alpha : float
        The canonical system's decay, which places the centres.

    Returns
    -------
    f : array, shape (n_samples, n_dims)
    """
    s = np.atleast_1d(np.asarray(s, dtype=float))
    n = len(centers)
    if n <= 4 * BAND + 1:  # few Gaussians: the full matrix is exact and cheap
        return forcing_features(s, centers, widths) @ weights.T
    a = alpha / (n - 1)
    # Time-index coordinate u = -ln(s) / a puts centre i at u = i. With the widths of
    # basis_centers_widths, h_i (s - c_i)^2 = kappa (exp(-a (u - i)) - 1)^2: one shape for all i,
    # so the band needs an outer product, not a gather.
    u = -np.log(np.maximum(s, 1e-300)) / a
    # Past the last centre (after the nominal duration) every Gaussian tends to the same floor
    # exp(-kappa), so far-away ones matter again relative to each other: the full basis serves there.
    late = u > n - 1
    f = np.empty((len(s), weights.shape[0]))
    if np.any(late):
        f[late] = forcing_features(s[late], centers, widths) @ weights.T
    near = ~late
    s, u = s[near], u[near]
    first = np.clip(np.rint(u).astype(int) - BAND, 0, n - 1 - 2 * BAND)
    offsets = np.arange(2 * BAND + 1)
    kappa = np.log(2.0) / (1.0 - np.exp(-a)) ** 2
    psi = np.exp(-a * (u - first))[:, None] * np.exp(a * offsets)[None, :]  # s / c_(first + b)
    psi -= 1.0
    np.square(psi, out=psi)
    psi *= -kappa  # >= -kappa (1 - exp(-a/2))^2 ~ -0.17 at the nearest centre: no underflow
    np.exp(psi, out=psi)
    idx = first[:, None] + offsets[None, :]
    rows = csr_matrix((psi.ravel(), idx.ravel(), np.arange(0, psi.size + 1, psi.shape[1])), shape=(len(s), n))
    f[near] = (rows @ np.ascontiguousarray(weights.T)) * (s / psi.sum(axis=1))[:, None]
    return f


def gaussian_activations(s: np.ndarray, centers: np.ndarray, widths: np.ndarray) -> np.ndarray:
    """Unnormalised basis activations ``psi_i(s)``, shape (n_samples, n_basis)."""
    s = np.atleast_1d(np.asarray(s, dtype=float))
    return np.exp(-widths[None, :] * (s[:, None] - centers[None, :]) ** 2)
