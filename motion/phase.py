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

    Centre ``i`` sits at phase ``exp(-alpha i / (n-1))``; its width ``h_i`` makes neighbouring
    Gaussians cross at half height, ``h_i = ln 2 / (c_i - c_(i+1))**2``.

    Returns
    -------
    centers, widths : arrays, shape (n_basis,)
    """
    if n_basis < 2:
        raise ValueError(f"n_basis must be at least 2, got {n_basis}")
    centers = np.exp(-alpha * np.linspace(0.0, 1.0, n_basis))
    gaps = np.abs(np.diff(centers))
    gaps = np.append(gaps, gaps[-1])
    return centers, np.log(2.0) / gaps**2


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
    # Subtracting the row maximum of the exponent keeps the normalisation finite far from
    # every centre (s -> 0 after the nominal duration), where plain exp() underflows to 0/0.
    log_psi = -widths[None, :] * (s[:, None] - centers[None, :]) ** 2
    log_psi -= log_psi.max(axis=1, keepdims=True)
    psi = np.exp(log_psi)
    return s[:, None] * psi / psi.sum(axis=1, keepdims=True)


# Neighbours on each side that a banded evaluation keeps. Neighbouring Gaussians cross at half height,
# so the k-th neighbour weighs about 2**(-k^2) of the nearest: at 12 that is below 1e-40.
BAND = 12


def forcing_values(s: np.ndarray, centers: np.ndarray, widths: np.ndarray, weights: np.ndarray,
                   alpha: float) -> np.ndarray:
    """Forcing term ``f(s) = Phi(s) @ weights.T`` without forming the full feature matrix.

    Each phase only sees the ``2 BAND + 1`` basis functions around its nearest centre (the centres
    are evenly spaced in time, so the nearest one is found in closed form); the others contribute
    less than 1e-40 relative. This makes a 10 000-step rollout with hundreds of basis functions cost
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
    # Few Gaussians, or gaps that change fast from centre to centre: the full matrix is exact and cheap.
    if n <= 4 * BAND + 1 or alpha / (n - 1) > 0.05:
        return forcing_features(s, centers, widths) @ weights.T
    pos = -np.log(np.maximum(s, 1e-300)) * (n - 1) / alpha
    first = np.clip(np.rint(pos).astype(int) - BAND, 0, n - 1 - 2 * BAND)
    idx = first[:, None] + np.arange(2 * BAND + 1)[None, :]
    log_psi = -widths[idx] * (s[:, None] - centers[idx]) ** 2
    log_psi -= log_psi.max(axis=1, keepdims=True)
    psi = np.exp(log_psi)
    psi *= (s / psi.sum(axis=1))[:, None]
    rows = csr_matrix((psi.ravel(), idx.ravel(), np.arange(0, psi.size + 1, psi.shape[1])), shape=(len(s), n))
    return rows @ weights.T


def gaussian_activations(s: np.ndarray, centers: np.ndarray, widths: np.ndarray) -> np.ndarray:
    """Unnormalised basis activations ``psi_i(s)``, shape (n_samples, n_basis)."""
    s = np.atleast_1d(np.asarray(s, dtype=float))
    return np.exp(-widths[None, :] * (s[:, None] - centers[None, :]) ** 2)
