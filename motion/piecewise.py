"""Optimal partitioning of a trajectory into polynomial pieces, the number chosen by BIC.

Model: every segment is, in each coordinate, a quintic in time (minimum-jerk motion is quintic) plus
white noise of known variance (after whitening, unit variance). An unconstrained quintic is so
flexible that at 25 Hz it swallows one and a half human motions, so each segment is one of two
nested models chosen by BIC: a rest-to-rest minimum-jerk movement (2 coefficients per coordinate)
or a quintic whose velocity vanishes at both ends (4). The best partition minimises

    sum_segments [SSE(segment) + k(segment) d ln n + ln n],

the Bayesian information criterion of the piecewise model (k d coefficients and one boundary per
segment). Dynamic programming finds the exact minimum over all partitions and models (the
segmenter restricts the boundaries to where the motion slows down, see
``motion.segmentation.slowdown_candidates``).

The segmenter needs the costs of the windows between candidate boundaries only
(:func:`candidate_costs`): per candidate start, cumulative power moments of the data give every
window's projection onto its orthonormal basis, O(m n p d) for m candidates. :func:`segment_costs`
computes every window of the whole matrix by FFT (O(n^2 p d log n)); it is the reference the tests
compare with.
"""
from __future__ import annotations

import functools
from math import comb

import numpy as np
from scipy.fft import irfft, next_fast_len, rfft
from scipy.linalg import null_space


# Nested models of one segment, each a linear space of quintics on the window (r in [-1, 1]) whose
# listed derivatives vanish at both ends. "rest" is a minimum-jerk movement between two rest points
# (2 coefficients per coordinate); "stop" only asks the velocity to vanish at the ends and leaves the
# acceleration free (4), which also fits motions that merely slow down at a via point. Models that
# leave the end velocity free fit two blended motions with one piece and lose boundaries
# (benchmarks/segmentation.py; docs/design.md).
SEGMENT_MODELS: dict[str, tuple[int, ...]] = {"rest": (1, 2), "stop": (1,)}
DEGREE = 5


def _end_constraints(degree: int, derivatives: tuple[int, ...]) -> np.ndarray:
    rows = []
    for end in (-1.0, 1.0):
        for der in derivatives:
            row = np.zeros(degree + 1)
            for k in range(der, degree + 1):
                row[k] = np.prod(np.arange(k - der + 1, k + 1)) * end ** (k - der)
            rows.append(row)
    return np.array(rows).reshape(-1, degree + 1)


def window_basis(length: int, degree: int = DEGREE, vanishing: tuple[int, ...] = ()) -> np.ndarray:
    """Orthonormal basis, shape (length, n_params), of the polynomials of ``degree`` on ``length``
    equally spaced samples whose derivatives of the orders in ``vanishing`` are zero at both ends.
    The array is shared (read-only): every cost matrix needs the bases of all its window lengths."""
    return _window_basis(int(length), int(degree), tuple(vanishing))


@functools.lru_cache(maxsize=8192)
def _window_basis(length: int, degree: int, vanishing: tuple[int, ...]) -> np.ndarray:
    r = np.linspace(-1.0, 1.0, length)
    V = np.vander(r, degree + 1, increasing=True)
    if vanishing:
        V = V @ _constrained_space(degree, vanishing)
    Q, _ = np.linalg.qr(V)
    Q.setflags(write=False)
    return Q


@functools.lru_cache(maxsize=None)
def _constrained_space(degree: int, vanishing: tuple[int, ...]) -> np.ndarray:
    """Coefficient vectors (degree + 1, n_params) of the window's constrained polynomials; the
    constraints are on r in [-1, 1], the same for every window length."""
    return null_space(_end_constraints(degree, vanishing))


@functools.lru_cache(maxsize=8192)
def _moment_map(length: int, degree: int, vanishing: tuple[int, ...]) -> np.ndarray:
    """``T``, shape (degree + 1, n_params), with ``window_basis = W T`` for the power basis
    ``W[m, e] = m^e`` (m = 0 .. length - 1): the window's projection is ``T^T`` times its power
    moments. Built from the well-conditioned basis in r = 2 m / (length - 1) - 1 and the binomial
    expansion of r^k in m."""
    Q = _window_basis(length, degree, vanishing)
    r = np.linspace(-1.0, 1.0, length)
    G = np.linalg.lstsq(np.vander(r, degree + 1, increasing=True), Q, rcond=None)[0]
    alpha = 2.0 / (length - 1)
    A = np.zeros((degree + 1, degree + 1))
    for k in range(degree + 1):
        for e in range(k + 1):
            A[e, k] = comb(k, e) * alpha**e * (-1.0) ** (k - e)
    T = A @ G
    T.setflags(write=False)
    return T


_MAPS: dict[tuple[int, tuple[int, ...]], np.ndarray] = {}


def _moment_maps(top: int, degree: int, vanishing: tuple[int, ...]) -> np.ndarray:
    """:func:`_moment_map` of every length up to ``top``, shape (>= top + 1, degree + 1, n_params),
    NaN below the shortest window the model has (index = length). Grown as longer data come."""
    have = _MAPS.get((degree, vanishing))
    if have is None or len(have) <= top:
        p = n_params(degree, vanishing)
        size = max(top + 1, 2 * (0 if have is None else len(have)))
        out = np.full((size, degree + 1, p), np.nan)
        for L in range(max(degree + 2, p + 1), size):
            out[L] = _moment_map(L, degree, vanishing)
        out.setflags(write=False)
        _MAPS[(degree, vanishing)] = have = out
    return have


def candidate_costs(Y: np.ndarray, candidates: np.ndarray, min_length: int, degree: int = DEGREE,
                    models: tuple[tuple[int, ...], ...] = ((),)) -> np.ndarray:
    """Residual sum of squares of the best fit of each segment model on every window between two
    candidate boundaries: :func:`segment_costs` at those windows only.

    Parameters
    ----------
    Y : array, shape (n_samples, n_dims)
        Uniformly sampled, whitened data.
    candidates : array of int, shape (m,)
        Increasing partition points in [0, n_samples] (a window ``[a, b)`` runs from one to a later one).
    min_length : int
        Shortest window considered.
    models : tuple of tuples
        The ``vanishing`` derivatives of each segment model (:func:`window_basis`).

    Returns
    -------
    C : array, shape (n_models, m, m)
        ``C[k, u, v]`` is the cost of samples ``candidates[u] .. candidates[v] - 1`` under model k;
        ``inf`` where ``v <= u`` or the window is shorter than ``min_length``.
    """
    n, d = Y.shape
    P = np.asarray(candidates, dtype=int)
    Y = Y - Y.mean(axis=0)  # as in segment_costs: the constant is in every model
    sq = np.concatenate([[0.0], np.cumsum(np.sum(Y**2, axis=1))])
    e = np.arange(degree + 1)
    powers = np.arange(n + 1, dtype=float)[:, None] ** e  # (n + 1, degree + 1)
    maps = [_moment_maps(n, degree, v) for v in models]
    C = np.full((len(models), len(P), len(P)), np.inf)
    # Candidates come in runs of neighbours (a slow-down and the samples beside it): one cumulative
    # sum of power moments per run's first sample, M_e(j) = sum_{i < j} (i - c)^e Y[c + i]. A window
    # [a, b) starting delta = a - c later has moments sum_e' binom(e, e') (-delta)^(e - e') of the
    # difference M(b - c) - M(delta); local coordinates keep the sums free of the cancellation a
    # global prefix sum would have.
    binom = np.array([[comb(i, j) for j in e] for i in e], dtype=float)
    u = 0
    while u < len(P) - 1:
        c = P[u]
        run = u + 1
        while run < len(P) - 1 and P[run] - c <= degree:
            run += 1
        top = int(P[-1] - c)
        M = np.zeros((top + 1, degree + 1, d))
        np.cumsum(powers[:top, :, None] * Y[c:c + top, None, :], axis=0, out=M[1:])
        for a_idx in range(u, run):
            a = P[a_idx]
            later = np.flatnonzero(P[a_idx + 1:] - a >= min_length) + a_idx + 1
            if len(later) == 0:
                continue
            lengths = P[later] - a
            delta = a - c
            moments = M[lengths + delta] - M[delta]
            if delta:
                shift = binom * (-float(delta)) ** np.subtract.outer(e, e).clip(0)
                shift = np.tril(shift)  # row e, column e': binom(e, e') (-delta)^(e - e')
                moments = np.einsum("fe,ked->kfd", shift, moments)
            energy = sq[a + lengths] - sq[a]
            for k in range(len(models)):
                proj = np.einsum("kep,ked->kpd", maps[k][lengths], moments)
                C[k, a_idx, later] = np.maximum(energy - np.sum(proj**2, axis=(1, 2)), 0.0)
        u = run
    return C


def n_params(degree: int, vanishing: tuple[int, ...]) -> int:
    """Free coefficients per dimension of a segment model."""
    return degree + 1 - 2 * len(vanishing)


def segment_costs(Y: np.ndarray, min_length: int, degree: int = DEGREE, vanishing: tuple[int, ...] = (),
                  chunk: int = 32) -> np.ndarray:
    """Residual sum of squares of the best polynomial fit on every window.

    Parameters
    ----------
    Y : array, shape (n_samples, n_dims)
        Uniformly sampled, whitened data.
    min_length : int
        Shortest window considered (must exceed the model's parameter count).
    degree, vanishing :
        The segment model (see :func:`window_basis`).

    Returns
    -------
    C : array, shape (n_samples + 1, n_samples + 1)
        ``C[i, j]`` is the cost of samples ``i .. j-1``; ``inf`` for windows shorter than
        ``min_length``.
    """
    n, d = Y.shape
    Y = Y - Y.mean(axis=0)  # the constant is in every window's model; centring keeps sums small
    nfft = next_fast_len(n, real=True)
    FY = rfft(Y, nfft, axis=0)  # (nf, d)
    sq = np.concatenate([[0.0], np.cumsum(np.sum(Y**2, axis=1))])
    C = np.full((n + 1, n + 1), np.inf)
    lengths = np.arange(min_length, n + 1)
    for start in range(0, len(lengths), chunk):
        Ls = lengths[start:start + chunk]
        # Reversed bases turn the sliding correlation into a convolution: c[i] = sum_m Q[m] Y[i + m].
        bases = [window_basis(int(L), degree, vanishing) for L in Ls]
        Q = np.zeros((len(Ls), nfft, bases[0].shape[1]))
        for k, L in enumerate(Ls):
            Q[k, :L] = bases[k][::-1]
        FQ = rfft(Q, nfft, axis=1)  # (nL, nf, p+1)
        conv = irfft(FQ[:, :, :, None] * FY[None, :, None, :], nfft, axis=1)  # (nL, nfft, p+1, d)
        proj = np.sum(conv**2, axis=(2, 3))  # conv[k, i + L - 1] is window i
        for k, L in enumerate(Ls):
            i = np.arange(0, n - L + 1)
            C[i, i + L] = np.maximum(sq[i + L] - sq[i] - proj[k, i + L - 1], 0.0)
    return C


def optimal_partition(C: np.ndarray, penalty: float) -> tuple[np.ndarray, float]:
    """Exact minimiser of ``sum C[segment] + penalty * n_segments`` by dynamic programming.

    Returns
    -------
    boundaries : array of int
        First sample index of every segment after the first.
    value : float
        The minimum.
    """
    n = C.shape[0] - 1
    F = np.full(n + 1, np.inf)
    F[0] = 0.0
    back = np.zeros(n + 1, dtype=int)
    for j in range(1, n + 1):
        cand = F[:j] + C[:j, j]
        i = int(np.argmin(cand))
        F[j] = cand[i] + penalty
        back[j] = i
    cuts = []
    j = n
    while j > 0:
        j = back[j]
        if j > 0:
            cuts.append(j)
    return np.array(sorted(cuts), dtype=int), float(F[n])


def model_selected_costs(Y: np.ndarray, models: dict[str, tuple[int, ...]] | None = None,
                         degree: int = DEGREE) -> tuple[np.ndarray, np.ndarray]:
    """Per window, the BIC-best segment model: cost ``SSE + n_params d ln n`` and the model index.

    Every window pays ``ln n`` more for its boundary in :func:`optimal_partition`'s penalty.

    Returns
    -------
    C : array, shape (n + 1, n + 1)
    choice : array of int, shape (n + 1, n + 1)
        Index into ``list(models)`` of the model chosen for each window.
    """
    return select_models(window_costs(Y, models, degree), Y.shape, models, degree)


def window_costs(Y: np.ndarray, models: dict[str, tuple[int, ...]] | None = None,
                 degree: int = DEGREE, candidates: np.ndarray | None = None) -> np.ndarray:
    """:func:`segment_costs` of every segment model, shape (n_models, n + 1, n + 1); with
    ``candidates`` (m partition points), :func:`candidate_costs`, shape (n_models, m, m)."""
    models = SEGMENT_MODELS if models is None else models
    if candidates is not None:
        return candidate_costs(Y, candidates, degree + 2, degree, tuple(models.values()))
    return np.stack([segment_costs(Y, degree + 2, degree, vanishing) for vanishing in models.values()])


def select_models(sse: np.ndarray, shape: tuple[int, int], models: dict[str, tuple[int, ...]] | None = None,
                  degree: int = DEGREE, scale: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """:func:`model_selected_costs` from the models' :func:`window_costs` of data of ``shape``
    (n, d), the data divided by ``scale`` (a residual scales with the data's square, so a new
    noise level needs no new costs)."""
    models = SEGMENT_MODELS if models is None else models
    n, d = shape
    penalties = np.array([n_params(degree, v) * d * np.log(n) for v in models.values()])
    stack = (sse / scale**2 if scale != 1.0 else sse) + penalties[:, None, None]
    choice = np.argmin(stack, axis=0)
    return np.take_along_axis(stack, choice[None], axis=0)[0], choice
