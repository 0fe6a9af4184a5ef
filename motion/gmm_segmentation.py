"""The paper's segmentation (section II-A, eq. 1-4): a GMM over [time, PCA scores], its size chosen
by BIC, boundaries where the time responsibilities of temporally adjacent Gaussians cross.

    h_i(t) = pi_i N(t; mu_i^t, Sigma_i^tt) / sum_j pi_j N(t; mu_j^t, Sigma_j^tt)        (eq. 4)

Two adjacent Gaussians i, i+1 (sorted by mu^t) cross where pi_i N_i(t) = pi_(i+1) N_(i+1)(t): the
denominator cancels, so the crossing is the root of a quadratic, taken between the two means.
"""
from __future__ import annotations

import numpy as np
from sklearn.mixture import GaussianMixture


def fit_gmm_by_bic(F: np.ndarray, n_init: int, covariance_type: str, random_state: int | None,
                   patience: int = 3) -> tuple[GaussianMixture, dict[int, float]]:
    """GMMs of growing size, fitted by EM from k-means, until BIC has not improved ``patience``
    times in a row, or until a Gaussian would average fewer than D + 1 samples (below that a full
    covariance is singular). Returns the best and the BIC of every size tried.
    """
    n, D = F.shape
    k_max = max(1, n // (D + 1))
    best, scores, worse = None, {}, 0
    for k in range(1, k_max + 1):
        gmm = GaussianMixture(k, covariance_type=covariance_type, init_params="kmeans", n_init=n_init,
                              random_state=random_state, reg_covar=1e-6).fit(F)
        scores[k] = float(gmm.bic(F))
        if best is None or scores[k] < scores[best.n_components]:
            best, worse = gmm, 0
        else:
            worse += 1
            if worse >= patience:
                break
    return best, scores


def time_marginals(gmm: GaussianMixture) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Weights, time means and time variances of the Gaussians, sorted by time mean."""
    means = gmm.means_[:, 0]
    if gmm.covariance_type == "full":
        var = gmm.covariances_[:, 0, 0]
    elif gmm.covariance_type == "diag":
        var = gmm.covariances_[:, 0]
    else:
        raise ValueError(f"unsupported covariance type {gmm.covariance_type!r}")
    order = np.argsort(means)
    return gmm.weights_[order], means[order], var[order]


def time_responsibilities(t: np.ndarray, weights: np.ndarray, means: np.ndarray, var: np.ndarray) -> np.ndarray:
    """h_i(t) of eq. 4 for every time and Gaussian, shape (n_times, n_gaussians)."""
    t = np.asarray(t, dtype=float)[:, None]
    log_p = np.log(weights) - 0.5 * np.log(2 * np.pi * var) - 0.5 * (t - means) ** 2 / var
    log_p -= log_p.max(axis=1, keepdims=True)
    p = np.exp(log_p)
    return p / p.sum(axis=1, keepdims=True)


def crossing_times(weights: np.ndarray, means: np.ndarray, var: np.ndarray) -> list[float]:
    """Times where h_i and h_(i+1) of temporally adjacent Gaussians cross (between their means).

    A pair whose curves do not cross between the means (one dominates the other there) yields no
    boundary: the paper defines boundaries by crossings only.
    """
    out = []
    for i in range(len(means) - 1):
        (w1, m1, v1), (w2, m2, v2) = (weights[i], means[i], var[i]), (weights[i + 1], means[i + 1], var[i + 1])
        # log w1 - log v1 / 2 - (t - m1)^2 / (2 v1) = same for 2, as a t^2 + b t + c = 0
        a = 0.5 / v2 - 0.5 / v1
        b = m1 / v1 - m2 / v2
        c = (np.log(w1) - 0.5 * np.log(v1) - 0.5 * m1**2 / v1) - (np.log(w2) - 0.5 * np.log(v2) - 0.5 * m2**2 / v2)
        roots = np.roots([a, b, c]) if abs(a) > 1e-15 * (abs(b) + abs(c)) else np.array([-c / b])
        roots = [float(r.real) for r in np.atleast_1d(roots) if abs(r.imag) < 1e-12 and m1 <= r.real <= m2]
        if roots:
            out.append(min(roots, key=lambda r: abs(r - 0.5 * (m1 + m2))))
    return out
