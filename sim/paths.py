"""Hand-guided paths: minimum-jerk timing along smooth curves, with a person's tremor."""
from __future__ import annotations

import numpy as np


def min_jerk(s: np.ndarray) -> np.ndarray:
    """Minimum-jerk time law on [0, 1]."""
    s = np.clip(s, 0.0, 1.0)
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def bezier(points: np.ndarray, s: np.ndarray) -> np.ndarray:
    """A Bezier curve through its end points with the middle ones as controls; shape (len(s), 3)."""
    s = np.asarray(s, dtype=float)
    # de Casteljau, vectorised over s
    layer = np.repeat(np.asarray(points, dtype=float)[None], len(s), axis=0)
    while layer.shape[1] > 1:
        layer = layer[:, :-1] * (1 - s)[:, None, None] + layer[:, 1:] * s[:, None, None]
    return layer[:, 0]


class Tremor:
    """Physiological tremor: a few sinusoids between 6 and 11 Hz, about a millimetre."""

    def __init__(self, rng: np.random.Generator, amplitude: float = 0.001):
        self.freqs = rng.uniform(6.0, 11.0, (3, 3))
        self.phases = rng.uniform(0, 2 * np.pi, (3, 3))
        self.amps = amplitude * rng.uniform(0.3, 1.0, (3, 3)) / 3

    def __call__(self, t: float) -> np.ndarray:
        return np.sum(self.amps * np.sin(2 * np.pi * self.freqs * t + self.phases), axis=1)


def through(points: np.ndarray, s: np.ndarray) -> np.ndarray:
    """A smooth curve through every point, at fractions ``s`` of its chord length; shape (len(s), 3).

    It passes through its via points (a hover point above an object really is hovered over) and,
    being a shape-preserving (PCHIP) interpolant per coordinate, never overshoots them: a cubic
    spline dips below the hover height on a long first leg and sweeps through what stands there.
    """
    from scipy.interpolate import PchipInterpolator

    pts = np.asarray(points, dtype=float)
    if len(pts) == 1:
        return np.repeat(pts, len(s), axis=0)
    chord = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    if chord[-1] <= 1e-12:
        return np.repeat(pts[:1], len(s), axis=0)
    keep = np.concatenate([[True], np.diff(chord) > 1e-9])
    pts, chord = pts[keep], chord[keep]
    if len(pts) == 2:
        return pts[0] + (pts[1] - pts[0]) * np.asarray(s)[:, None]
    spline = PchipInterpolator(chord / chord[-1], pts, axis=0)
    return spline(np.clip(s, 0.0, 1.0))
