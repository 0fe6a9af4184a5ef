"""Effects and effect-based clustering (paper eqs. 11-12, Table I).

The effect of a tuple on variable j is the sign of Y_j - Z_j. The paper compares with zero; sensors
are noisy, so a change counts only beyond a dead band of three standard deviations of the
difference of two readings, 3 sqrt(2) sigma_j, with sigma_j the variable's sensor noise (from the
data): noise alone crosses it 0.27 % of the time. Discrete states are compared exactly.
"""
from __future__ import annotations

from collections import Counter
from typing import Sequence

import numpy as np

from affordance.tuples import TupleSet
from affordance.variables import Variable

SIGNS = {-1: "-", 0: "0", 1: "+"}


def dead_bands(variables: Sequence[Variable], factor: float = 3.0) -> np.ndarray:
    """Per-variable dead band: ``factor sqrt(2) noise`` (continuous), 0.5 (discrete: any change),
    infinite for a variable that is not part of effects (its sign is always 0)."""
    return np.array([np.inf if not v.effect else 0.5 if v.discrete else factor * np.sqrt(2.0) * v.noise
                     for v in variables])


def effect_signs(Z: np.ndarray, Y: np.ndarray, bands: np.ndarray) -> np.ndarray:
    """Sign of Y - Z per tuple and variable, zero inside the dead band; shape (n_tuples, n_variables)."""
    d = np.asarray(Y, dtype=float) - np.asarray(Z, dtype=float)
    return (np.sign(d) * (np.abs(d) > bands)).astype(int)


def fits_patterns(patterns: np.ndarray, bands: np.ndarray, Z: np.ndarray, Y: np.ndarray) -> np.ndarray:
    """Which effect patterns one observed transition shows, readings possibly missing.

    The transition's signs are taken as :func:`effect_signs` takes a training tuple's; a variable
    missing before or after (NaN) fits every sign, since nothing says how it changed.

    Parameters
    ----------
    patterns : array of int, shape (n_patterns, n_variables)
        Signs -1, 0, +1 (:func:`pattern_signs`).
    bands : array, shape (n_patterns, n_variables)
        Each pattern's dead bands (those of the clustering it came from).
    Z, Y : arrays, shape (n_variables,)
        The readings before and after.

    Returns
    -------
    fits : array of bool, shape (n_patterns,)
    """
    Z, Y = np.asarray(Z, dtype=float), np.asarray(Y, dtype=float)
    known = np.isfinite(Y - Z)
    signs = effect_signs(np.where(known, Z, 0.0), np.where(known, Y, 0.0), bands)
    return np.all((signs == patterns) | ~known, axis=1)


def pattern_string(signs: Sequence[int]) -> str:
    """An effect pattern as text, one of '-', '0', '+' per variable."""
    return "".join(SIGNS[int(s)] for s in signs)


def pattern_signs(pattern: str) -> np.ndarray:
    """The inverse of :func:`pattern_string`: signs -1, 0, +1 per variable, shape (n_variables,)."""
    codes = {ch: s for s, ch in SIGNS.items()}
    return np.array([codes[ch] for ch in pattern], dtype=int)


class EffectClustering:
    """Cluster tuples by exact equality of their effect patterns.

    Parameters
    ----------
    dead_band_factor : float
        Dead band in standard deviations of a difference of two readings (see module docstring).

    Attributes
    ----------
    bands_ : array, shape (n_variables,)
    signs_ : array of int, shape (n_tuples, n_variables)
    patterns_ : list of str
        The distinct patterns, ordered by first appearance.
    labels_ : array of int, shape (n_tuples,)
        Cluster of each tuple.
    members_ : list of arrays of int
        Tuple indices of each cluster.
    label_counts_ : list of Counter
        Primitive labels of each cluster's members.
    purity_ : float
        Share of tuples whose primitive label is their cluster's most common one.
    """

    def __init__(self, dead_band_factor: float = 3.0):
        self.dead_band_factor = dead_band_factor

    def fit(self, tuples: TupleSet) -> "EffectClustering":
        self.variables_ = tuples.variables
        self.bands_ = dead_bands(tuples.variables, self.dead_band_factor)
        self.signs_ = effect_signs(tuples.Z, tuples.Y, self.bands_)
        keys = [pattern_string(row) for row in self.signs_]
        self.patterns_ = list(dict.fromkeys(keys))
        lookup = {p: k for k, p in enumerate(self.patterns_)}
        self.labels_ = np.array([lookup[k] for k in keys], dtype=int)
        self.members_ = [np.flatnonzero(self.labels_ == k) for k in range(len(self.patterns_))]
        self.label_counts_ = [Counter(tuples.labels[i] for i in m) for m in self.members_]
        self.purity_ = sum(c.most_common(1)[0][1] for c in self.label_counts_) / max(len(tuples), 1)
        return self

    def table(self) -> str:
        """A table like the paper's Table I: cluster, count, pattern and member labels."""
        names = ", ".join(v.name for v in self.variables_)
        width = len(self.variables_)
        lines = [f"effect pattern order: {names}"]
        context = [v.name for v in self.variables_ if not v.effect]
        if context:
            lines.append(f"context only, never part of an effect (always 0): {', '.join(context)}")
        lines.append(f"{'cluster':>7} {'count':>5}  {'pattern':<{width}}  primitives")
        for k, (pattern, counts) in enumerate(zip(self.patterns_, self.label_counts_)):
            labels = ", ".join(f"{lab} x{n}" for lab, n in counts.most_common())
            lines.append(f"{k:>7} {sum(counts.values()):>5}  {pattern}  {labels}")
        lines.append(f"{len(self.patterns_)} clusters, label purity {self.purity_:.3f}")
        return "\n".join(lines)

    def rows(self) -> list[dict]:
        """The table as plain rows, for files."""
        return [{"cluster": k, "count": int(sum(c.values())), "pattern": p, "primitives": dict(c.most_common())}
                for k, (p, c) in enumerate(zip(self.patterns_, self.label_counts_))]


def cluster_count_curve(tuples: TupleSet, factors: Sequence[float]) -> list[tuple[float, int, float]]:
    """How many clusters, and with what purity, each dead-band factor gives."""
    out = []
    for factor in factors:
        c = EffectClustering(factor).fit(tuples)
        out.append((float(factor), len(c.patterns_), float(c.purity_)))
    return out
