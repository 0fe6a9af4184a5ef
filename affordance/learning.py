"""Learning affordances from effect-clustered tuples (paper eqs. 13-14).

Choices (docs/design.md): the hidden sensor node is set from the sensor model, not fitted by EM:
P(S | Z) = N(Z, noise^2) for distances, and for discrete variables the reading is right with
probability 1 - error rate, the rest spread over the other states. The tuples' readings stand in for
S when counting (maximum likelihood with the sensor's own noise removed from the variance).
"""
from __future__ import annotations

from collections import Counter

import numpy as np
from scipy.special import ndtri

from affordance.cpds import (ConditionalLinearGaussianCPD, GaussianCPD, LinearGaussianCPD, TableCPD,
                             VariableCPDs)
from affordance.effects import EffectClustering
from affordance.model import Affordance
from affordance.tuples import TupleSet
from affordance.variables import Variable

# Standard deviations below this are rounded up: a variable that never changed in a cluster still
# gets a proper density, never a zero variance.
_STD_FLOOR = 1e-9


class AffordanceLearner:
    """Cluster tuples by effect and learn one hybrid BN per cluster.

    Parameters
    ----------
    smoothing : float
        Laplace pseudo-count for every discrete table (an unseen value never has probability zero).
    coverage : float
        Probability mass of the post-values a continuous postcondition interval covers.
    dead_band_factor : float
        Passed to :class:`EffectClustering`.

    Attributes
    ----------
    clustering_ : EffectClustering
    affordances_ : list of Affordance
        One per cluster, named ``aff00``, ``aff01``, ... in cluster order.
    """

    def __init__(self, smoothing: float = 1.0, coverage: float = 0.95, dead_band_factor: float = 3.0):
        self.smoothing = smoothing
        self.coverage = coverage
        self.dead_band_factor = dead_band_factor

    def fit(self, tuples: TupleSet) -> "AffordanceLearner":
        if len(tuples) == 0:
            raise ValueError("no training tuples")
        if not (self.smoothing > 0 and 0 < self.coverage < 1):
            raise ValueError("smoothing must be positive and coverage in (0, 1)")
        self.clustering_ = EffectClustering(self.dead_band_factor).fit(tuples)
        self.affordances_ = [
            self.learn_cluster(tuples.subset(members), f"aff{k:02d}",
                               {"pattern": self.clustering_.patterns_[k], "count": int(len(members)),
                                "primitives": dict(self.clustering_.label_counts_[k].most_common())})
            for k, members in enumerate(self.clustering_.members_)
        ]
        return self

    def learn_cluster(self, tuples: TupleSet, name: str, cluster: dict) -> Affordance:
        """One affordance from the tuples of one cluster."""
        counts = Counter(tuples.labels)
        actions = tuple(sorted(counts))
        action = counts.most_common(1)[0][0]
        a_index = np.array([actions.index(lab) for lab in tuples.labels])
        prior = np.array([counts[a] for a in actions], dtype=float) + self.smoothing
        cpds = {}
        for j, var in enumerate(tuples.variables):
            z, y = tuples.Z[:, j], tuples.Y[:, j]
            if var.discrete:
                cpds[var.name] = self._discrete(var, z, y, a_index, len(actions))
            else:
                cpds[var.name] = self._continuous(var, z, y, a_index, len(actions))
        return Affordance(name, list(tuples.variables), actions, TableCPD(prior / prior.sum()), action, cpds, cluster)

    def _discrete(self, var: Variable, z, y, a_index, n_actions) -> VariableCPDs:
        k = len(var.states)
        zi = np.array([var.state_index(v) for v in z])
        yi = np.array([var.state_index(v) for v in y])
        pre = np.bincount(zi, minlength=k) + self.smoothing
        eps = var.noise
        sensor = np.full((k, k), eps / (k - 1))
        np.fill_diagonal(sensor, 1.0 - eps)
        post = np.full((n_actions, k, k), self.smoothing)
        np.add.at(post, (a_index, zi, yi), 1.0)
        post /= post.sum(axis=-1, keepdims=True)
        targets = [int(var.states[np.bincount(yi[a_index == a], minlength=k).argmax()]) for a in range(n_actions)]
        return VariableCPDs(TableCPD(pre / pre.sum()), TableCPD(sensor), TableCPD(post), targets)

    def _continuous(self, var: Variable, z, y, a_index, n_actions) -> VariableCPDs:
        noise = max(var.noise, _STD_FLOOR)
        d = y - z
        pooled = float(np.var(d, ddof=1)) if len(d) > 1 else 0.0
        bias, std = np.empty(n_actions), np.empty(n_actions)
        for a in range(n_actions):
            da = d[a_index == a]
            bias[a] = da.mean()
            var_a = float(np.var(da, ddof=1)) if len(da) > 1 else pooled
            # Observed change = true change + two readings' noise; eq. 14's "sigma" is this variance,
            # kept here as a standard deviation and never below the sensor's own noise.
            std[a] = np.sqrt(max(var_a - noise**2, noise**2))
        z_std = max(float(np.std(z, ddof=1)) if len(z) > 1 else 0.0, noise)
        quantile = float(ndtri(0.5 + self.coverage / 2))
        pooled_y = float(np.var(y, ddof=1)) if len(y) > 1 else 0.0
        intervals = []
        for a in range(n_actions):
            ya = y[a_index == a]
            spread = np.sqrt((float(np.var(ya, ddof=1)) if len(ya) > 1 else pooled_y) + noise**2)
            centre = float(np.mean(ya))
            intervals.append((centre - quantile * spread, centre + quantile * spread))
        return VariableCPDs(GaussianCPD(float(np.mean(z)), z_std), LinearGaussianCPD(1.0, 0.0, noise),
                            ConditionalLinearGaussianCPD(bias, std), intervals)
