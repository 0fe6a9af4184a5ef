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
from affordance.context import action_sizes, anchored_relations, distances_below, fixed_split, spread_ratios
from affordance.effects import EffectClustering
from affordance.model import Affordance
from affordance.tuples import TupleSet
from affordance.variables import Variable

# Standard deviations below this are rounded up: a variable that never changed in a cluster still
# gets a proper density, never a zero variance.
_STD_FLOOR = 1e-9
PRECONDITIONS = ("pooled", "per_action")


def regression_weight(z: np.ndarray, y: np.ndarray, noise: float) -> float:
    """Weight w of Y = w S + b + e, least squares, clipped to [0, 1]: between an action that goes
    to a place (0) and one that adds a displacement (1, the paper's eq. 13). Where the starts do
    not vary beyond three times the sensor noise, or with fewer than three tuples, the data cannot
    tell the two apart and the paper's w = 1 stands."""
    if len(z) < 3 or np.std(z) <= 3 * noise:
        return 1.0
    w = float(np.cov(z, y, ddof=1)[0, 1] / np.var(z, ddof=1))
    return float(np.clip(w, 0.0, 1.0))


def _z_std(z: np.ndarray, noise: float) -> float:
    """The precondition's spread: the readings' sample deviation, never below the sensor noise."""
    return max(float(np.std(z, ddof=1)) if len(z) > 1 else 0.0, noise)


class AffordanceLearner:
    """Cluster tuples by effect and learn one hybrid BN per cluster.

    Parameters
    ----------
    smoothing : float
        Pseudo-count for every discrete table (an unseen value never has probability zero): uniform
        (Laplace) for the pre-condition P(Z); for P(Y | S, a) a persistence prior, ``smoothing`` on
        Y = S and ``smoothing`` times the sensor error rate on every change.
    coverage : float
        Probability that a typical post-configuration lies inside the postcondition intervals of
        all continuous variables together (each interval covers coverage^(1/n_variables)).
    dead_band_factor : float
        Passed to :class:`EffectClustering`.
    seed : int
        Seeds the mixture that says whether the spreads form two groups (:mod:`affordance.context`).
    precondition : {"pooled", "per_action"}
        The precondition of a cluster of several actions: the paper's P(Z), one root prior over all
        the cluster's tuples (default), or P(Z | a), each action's own (an edge a -> Z_j,
        :mod:`affordance.cpds`), so that a missing reading is priced by the situations that action
        started from (docs/design.md, "Decisions": measured, not the default).
    min_support : int
        Fewest tuples a cluster, and an action within it, needs to be learned. Three is the fewest
        from which a mean and a spread mean anything; below it a cluster is a one-off (a segment
        cut in an odd place, a mislabelled primitive), and its postcondition, estimated from one
        tuple or the cluster's pooled spread, would be so wide that the option looks likely
        everywhere. Such clusters stay in the table, marked, but get no affordance.

    Attributes
    ----------
    clustering_ : EffectClustering
    affordances_ : list of Affordance
        One per supported cluster, named ``affNN`` after its cluster number.
    clusters_ : list of int
        The cluster of each affordance.
    fixed_ : list of dict
        Per cluster, action -> the distances its demonstrations fix (:mod:`affordance.context`),
        also in each affordance's ``cluster["fixed"]``.
    anchors_ : list of dict
        Per cluster, action -> relation -> its anchored regression weight, 1 (kept) or 0 (set)
        (:func:`affordance.context.anchored_relations`); the others are fitted.
    """

    def __init__(self, smoothing: float = 1.0, coverage: float = 0.95, dead_band_factor: float = 3.0,
                 min_support: int = 3, seed: int = 0, precondition: str = "pooled"):
        self.smoothing = smoothing
        self.precondition = precondition
        self.coverage = coverage
        self.dead_band_factor = dead_band_factor
        self.min_support = min_support
        self.seed = seed

    def fit(self, tuples: TupleSet) -> "AffordanceLearner":
        if len(tuples) == 0:
            raise ValueError("no training tuples")
        if not (self.smoothing > 0 and 0 < self.coverage < 1):
            raise ValueError("smoothing must be positive and coverage in (0, 1)")
        if self.precondition not in PRECONDITIONS:
            raise ValueError(f"precondition must be one of {PRECONDITIONS}, got {self.precondition!r}")
        self.clustering_ = EffectClustering(self.dead_band_factor).fit(tuples)
        members = self.clustering_.members_
        ratios = spread_ratios(tuples, members, self.min_support)
        split = fixed_split(ratios, self.seed, action_sizes(tuples, members, self.min_support))
        self.fixed_ = distances_below(tuples, ratios, split)
        self.anchors_ = anchored_relations(tuples, members, split, self.min_support)
        self.affordances_, self.clusters_ = [], []
        for k, members in enumerate(self.clustering_.members_):
            counts = Counter(tuples.labels[i] for i in members)
            keep = [i for i in members if counts[tuples.labels[i]] >= self.min_support]
            if len(keep) < self.min_support:
                continue
            self.affordances_.append(self.learn_cluster(
                tuples.subset(np.asarray(keep)), f"aff{k:02d}",
                {"pattern": self.clustering_.patterns_[k], "bands": [float(b) for b in self.clustering_.bands_],
                 "count": int(len(members)),
                 "primitives": dict(self.clustering_.label_counts_[k].most_common()),
                 "fixed": self.fixed_[k]}, self.anchors_[k]))
            self.clusters_.append(k)
        if not self.affordances_:
            raise ValueError(f"no effect cluster has {self.min_support} tuples of one primitive")
        return self

    def affordance_of_cluster(self, k: int) -> int | None:
        """Index in ``affordances_`` of cluster ``k``'s affordance (None if it has none)."""
        try:
            return self.clusters_.index(k)
        except ValueError:
            return None

    def learn_cluster(self, tuples: TupleSet, name: str, cluster: dict,
                      anchors: dict[str, dict[str, float]] | None = None) -> Affordance:
        """One affordance from the tuples of one cluster; ``anchors``: action -> variable -> the
        regression weight it is anchored at (:func:`affordance.context.anchored_relations`)."""
        counts = Counter(tuples.labels)
        actions = tuple(sorted(counts))
        action = counts.most_common(1)[0][0]
        a_index = np.array([actions.index(lab) for lab in tuples.labels])
        prior = np.array([counts[a] for a in actions], dtype=float) + self.smoothing
        cpds = {}
        # ``coverage`` is for the whole postcondition: per variable c = coverage^(1/n), so a typical
        # post-configuration lies inside all n intervals with probability ``coverage``. 95 % per
        # variable would leave only 0.95^12 = 54 % of typical configurations inside all twelve.
        per_variable = self.coverage ** (1.0 / len(tuples.variables))
        quantile = float(ndtri(0.5 + per_variable / 2))
        for j, var in enumerate(tuples.variables):
            z, y = tuples.Z[:, j], tuples.Y[:, j]
            if var.discrete:
                cpds[var.name] = self._discrete(var, z, y, a_index, len(actions))
            else:
                fixed_w = [(anchors or {}).get(a, {}).get(var.name) for a in actions]
                cpds[var.name] = self._continuous(var, z, y, a_index, len(actions), quantile, fixed_w)
        return Affordance(name, list(tuples.variables), actions, TableCPD(prior / prior.sum()), action, cpds, cluster)

    def _discrete(self, var: Variable, z, y, a_index, n_actions) -> VariableCPDs:
        k = len(var.states)
        zi = np.array([var.state_index(v) for v in z])
        yi = np.array([var.state_index(v) for v in y])
        # P(Z), or P(Z | a) for a cluster of several actions (``precondition``, affordance.cpds).
        if n_actions > 1 and self.precondition == "per_action":
            pre = np.stack([np.bincount(zi[a_index == a], minlength=k) for a in range(n_actions)]) + self.smoothing
        else:
            pre = np.bincount(zi, minlength=k) + self.smoothing
        # Row z of P(S | Z): right with 1 - e_z, the rest spread over the other states; e_z is the
        # sensor's error rate in state z (Variable.error_rates).
        eps = np.asarray(var.error_rates, dtype=float)[:, None]
        sensor = np.broadcast_to(eps / (k - 1), (k, k)).copy()
        np.fill_diagonal(sensor, 1.0 - eps[:, 0])
        # Persistence prior: the pseudo-counts say a discrete variable keeps its value, and changes
        # only at the sensor's error rate, unless the data show the action changing it. A uniform
        # prior would give a parent state no tuple had (contact 0 for "lift what you hold") a
        # post-probability of 1/k, and an action whose precondition fails would look half likely.
        persistence = np.broadcast_to(self.smoothing * eps, (k, k)).copy()
        np.fill_diagonal(persistence, self.smoothing)
        post = np.broadcast_to(persistence, (n_actions, k, k)).copy()
        np.add.at(post, (a_index, zi, yi), 1.0)
        post /= post.sum(axis=-1, keepdims=True)
        targets = [int(var.states[np.bincount(yi[a_index == a], minlength=k).argmax()]) for a in range(n_actions)]
        return VariableCPDs(TableCPD(pre / pre.sum(axis=-1, keepdims=True)), TableCPD(sensor), TableCPD(post), targets)

    def _continuous(self, var: Variable, z, y, a_index, n_actions, quantile: float,
                    anchors: list[float | None] | None = None) -> VariableCPDs:
        noise = max(var.noise, _STD_FLOOR)
        d = y - z
        pooled = float(np.var(d, ddof=1)) if len(d) > 1 else 0.0
        bias, std, weight = np.empty(n_actions), np.empty(n_actions), np.ones(n_actions)
        for a in range(n_actions):
            za, ya = z[a_index == a], y[a_index == a]
            anchor = None if anchors is None else anchors[a]
            weight[a] = regression_weight(za, ya, noise) if anchor is None else anchor
            res = ya - weight[a] * za
            bias[a] = res.mean()
            var_a = float(np.var(res, ddof=1)) if len(res) > 1 else pooled
            # Observed change = true change + two readings' noise; eq. 14's "sigma" is this variance,
            # kept here as a standard deviation and never below the sensor's own noise.
            std[a] = np.sqrt(max(var_a - noise**2, noise**2))
        if n_actions > 1 and self.precondition == "per_action":  # P(Z | a); each action has min_support tuples
            pre = GaussianCPD(np.array([float(np.mean(z[a_index == a])) for a in range(n_actions)]),
                              np.array([_z_std(z[a_index == a], noise) for a in range(n_actions)]))
        else:
            pre = GaussianCPD(float(np.mean(z)), _z_std(z, noise))
        pooled_y = float(np.var(y, ddof=1)) if len(y) > 1 else 0.0
        intervals = []
        for a in range(n_actions):
            ya = y[a_index == a]
            spread = np.sqrt((float(np.var(ya, ddof=1)) if len(ya) > 1 else pooled_y) + noise**2)
            centre = float(np.mean(ya))
            intervals.append((centre - quantile * spread, centre + quantile * spread))
        return VariableCPDs(pre, LinearGaussianCPD(1.0, 0.0, noise),
                            ConditionalLinearGaussianCPD(bias, std, weight), intervals)
