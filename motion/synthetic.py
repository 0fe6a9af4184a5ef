"""Synthetic multi-motion trajectories with known boundaries, for tests and benchmarks.

Each motion is a quintic in time between random via points (a minimum-jerk movement when it starts
and ends at rest). ``blend=True`` passes through the via points without stopping: the velocity at a
via point is the mean of the two neighbouring motions' average velocities, the acceleration zero,
so the trajectory is C2 and never pauses.
"""
from __future__ import annotations

import numpy as np


def quintic(p0, v0, a0, p1, v1, a1, T: float, r: np.ndarray) -> np.ndarray:
    """Quintic through (p, v, a) at both ends, evaluated at local times ``r`` in [0, T].

    p0..a1 are arrays of shape (n_dims,); returns shape (len(r), n_dims).
    """
    h = p1 - p0
    c0, c1, c2 = p0, v0, a0 / 2
    c3 = (20 * h - (8 * v1 + 12 * v0) * T - (3 * a0 - a1) * T**2) / (2 * T**3)
    c4 = (-30 * h + (14 * v1 + 16 * v0) * T + (3 * a0 - 2 * a1) * T**2) / (2 * T**4)
    c5 = (12 * h - 6 * (v1 + v0) * T - (a0 - a1) * T**2) / (2 * T**5)
    r = r[:, None]
    return c0 + c1 * r + c2 * r**2 + c3 * r**3 + c4 * r**4 + c5 * r**5


def motion_sequence(n_motions: int = 14, n_dims: int = 7, rate: float = 25.0, noise: float = 0.005,
                    blend: bool = False, step: float = 0.25, seed: int | None = 0,
                    via_points: np.ndarray | None = None, durations: np.ndarray | None = None):
    """A trajectory of ``n_motions`` consecutive motions, sampled at ``rate`` Hz with white noise.

    Durations vary in [0.6, 1.4] s around 1 s each (so 14 motions at 25 Hz give 350 samples);
    displacements are Gaussian with standard deviation ``step`` per dimension.

    Returns
    -------
    t : array, shape (n_samples,)
    X : array, shape (n_samples, n_dims)
    boundaries : array of int, shape (n_motions - 1,)
        Index of the first sample of every motion after the first.
    """
    rng = np.random.default_rng(seed)
    if via_points is None:
        via_points = np.cumsum(np.vstack([rng.uniform(-1, 1, (1, n_dims)),
                                          rng.normal(0, step, (n_motions, n_dims))]), axis=0)
    if durations is None:
        durations = rng.uniform(0.6, 1.4, n_motions)
        durations *= n_motions / durations.sum()
    n_motions = len(durations)
    n_dims = via_points.shape[1]
    edges = np.round(np.concatenate([[0.0], np.cumsum(durations)]) * rate).astype(int)
    n_samples = edges[-1] + 1
    t = np.arange(n_samples) / rate
    vel = np.zeros_like(via_points)
    if blend:
        mean_v = np.diff(via_points, axis=0) / durations[:, None]
        vel[1:-1] = 0.5 * (mean_v[:-1] + mean_v[1:])
    zero = np.zeros(n_dims)
    X = np.empty((n_samples, n_dims))
    for k in range(n_motions):
        t0, t1 = edges[k] / rate, edges[k + 1] / rate
        idx = np.arange(edges[k], edges[k + 1] + 1)
        X[idx] = quintic(via_points[k], vel[k], zero, via_points[k + 1], vel[k + 1], zero, t1 - t0, t[idx] - t0)
    X += rng.normal(0, noise, X.shape)
    return t, X, edges[1:-1].copy()


def task_demonstrations(n_demos: int = 5, n_motions: int = 14, n_dims: int = 7, rate: float = 25.0,
                        noise: float = 0.005, variation: float = 0.03, blend: bool = False, seed: int = 0):
    """Several demonstrations of one task: the same via points and timing, varied as a person would.

    Each demo perturbs every via point by ``variation`` rad (Gaussian) and every duration by up to
    20 %.

    Returns
    -------
    demos : list of (t, X)
    truths : list of arrays of int
        Ground-truth boundaries of every demo (evaluation only).
    """
    rng = np.random.default_rng(seed)
    base = np.cumsum(np.vstack([rng.uniform(-1, 1, (1, n_dims)), rng.normal(0, 0.25, (n_motions, n_dims))]), axis=0)
    base_dur = rng.uniform(0.6, 1.4, n_motions)
    demos, truths = [], []
    for k in range(n_demos):
        via = base + rng.normal(0, variation, base.shape)
        dur = base_dur * rng.uniform(0.8, 1.2, n_motions)
        t, X, b = motion_sequence(rate=rate, noise=noise, blend=blend, seed=int(rng.integers(2**31)),
                                  via_points=via, durations=dur)
        demos.append((t, X))
        truths.append(b)
    return demos, truths


def true_labels(segments: np.ndarray, truth: np.ndarray, n_samples: int) -> np.ndarray:
    """Ground-truth motion index of each segment: the motion it overlaps most (evaluation only)."""
    edges = np.concatenate([[0], truth, [n_samples - 1]])
    labels = []
    for a, b in segments:
        overlap = [max(0, min(b, e1) - max(a, e0)) for e0, e1 in zip(edges[:-1], edges[1:])]
        labels.append(int(np.argmax(overlap)))
    return np.array(labels, dtype=int)
