"""Exact action probabilities of affordances, with any evidence missing.

Semantics (docs/design.md). The action probability of action a of affordance i in situation z is
the probability that executing a now leaves every entity variable in the postcondition that a's
training tuples of this cluster ended in (a state, or an interval covering 95 % of the post-values):

    mhat_i(a) = P(Y in post_i(a) | Z = z, a) = prod_j P(Y_j in post_i^j(a) | Z_j = z_j, a)

and the affordance's mhat_i is the largest over its actions (usually one).

The product is exact, not an approximation: given a and Z the chains Z_j -> S_j -> Y_j are
independent in the network. Fixing Y to the postcondition is what makes the answer depend on the
situation (with evidence on Z alone, a is d-separated from Z). Per variable, in closed form:

* discrete:   sum_s P(s | z) P(y* | s, a);   Z missing: sum_z P(z) sum_s P(s | z) P(y* | s, a)
* continuous: with S | z ~ N(w z + c, sigma_S^2) and Y | S, a ~ N(v_a S + b_a, sigma_a^2) (v_a = 1 is
  the paper's eq. 13), Y | z, a ~ N(v_a (w z + c) + b_a, v_a^2 sigma_S^2 + sigma_a^2), so the interval
  probability is a difference of normal CDFs; Z missing: the same with z ~ N(mu_Z, sigma_Z^2).

The hidden S is summed or integrated out exactly; missing readings are marginalised with the
affordance's own precondition prior, never imputed: P(Z), or P(Z | a) where a cluster of several
actions was learned with one per action (affordance.cpds).

With ``effects=True`` (what the agent asks) the query also requires the affordance's *effect*, the
sign pattern of eq. 11 that defines its cluster: P(Y_j in post, sign(Y_j - Z_j) = e_j | z, a). An
affordance whose effect has already happened (contact is 1, its effect is "contact becomes 1")
is then not afforded, where the postcondition alone would call it achieved. Per variable:

* discrete: the indicator sits on the hidden true value, sum_s P(s | z) P(y* | s, a) [sign(y* - s) = e]
  (so a misread contact still leaves the sensor's error rate, not zero); Z missing: summed as above.
* continuous, Z observed: the interval intersected with Y > z + beta ("+"), Y < z - beta ("-") or
  |Y - z| <= beta ("0"), beta the cluster's dead band; still one difference of CDFs. Z missing: the
  reading the sign is taken against is unknown, so the postcondition alone counts.
"""
from __future__ import annotations

from typing import Any, Mapping, Sequence

import numpy as np
from scipy.special import ndtr

from affordance.effects import pattern_signs
from affordance.model import Affordance
from affordance.variables import Variable, parse_evidence


def interval_probability(lo: np.ndarray, hi: np.ndarray, mean: np.ndarray, std: np.ndarray) -> np.ndarray:
    """P(lo < X < hi) for X ~ N(mean, std^2), accurate in both tails."""
    a = (lo - mean) / std
    b = (hi - mean) / std
    # Both ends in the upper tail: mirror to the lower one, where ndtr keeps its precision
    # (1 - 1e-17 is 1). Two CDF evaluations per element, not four.
    upper = a > 0
    p = ndtr(np.where(upper, -a, b)) - ndtr(np.where(upper, -b, a))
    return np.clip(p, 0.0, 1.0)


def shared_variables(affordances: Sequence[Affordance], what: str = "evaluate") -> list[Variable]:
    """The variables every affordance of a task shares (same names, kinds and states, in order)."""
    if not affordances:
        raise ValueError(f"no affordances to {what}")
    variables = list(affordances[0].variables)
    for aff in affordances:
        if aff.variables != variables:
            raise ValueError(f"affordance {aff.name!r} has different variables from {affordances[0].name!r}")
    return variables


def options_of(affordances: Sequence[Affordance]) -> list[tuple[int, str]]:
    """Affordance index and action of every option, in the order every batched array uses."""
    return [(i, act) for i, aff in enumerate(affordances) for act in aff.actions]


def predictive_gaussian(cpds, a: int) -> tuple[float, float, float, float, float]:
    """Y | Z = z, a of one distance with the hidden S integrated out: N(w z + b, s^2), and with Z
    missing N(m, s_miss^2) (z ~ the precondition prior). Returns (w, b, s, m, s_miss)."""
    v = cpds.post.weight[a]
    w, b = v * cpds.sensor.weight, v * cpds.sensor.bias + cpds.post.bias[a]
    var = (v * cpds.sensor.std) ** 2 + cpds.post.std[a] ** 2
    mu_z, sigma_z = cpds.prior(a)
    return w, b, float(np.sqrt(var)), w * mu_z + b, float(np.sqrt(w**2 * sigma_z**2 + var))


class AffordanceEvaluator:
    """Every affordance of a task compiled into arrays: one call evaluates them all.

    Each row is an *option*: one action of one affordance (a cluster whose members used several
    primitives has several). ``evaluate`` returns every option's action probability;
    ``per_affordance`` reduces them to each affordance's best.

    Parameters
    ----------
    affordances : sequence of Affordance
        All over the same variables (same names, kinds and states, in the same order).

    Attributes
    ----------
    names : list of str
        Affordance names.
    options : list of (int, str)
        Affordance index and action of every row.
    variables : list of Variable
    """

    def __init__(self, affordances: Sequence[Affordance], effects: bool = False):
        self.variables: list[Variable] = shared_variables(affordances)
        self._index = {v.name: k for k, v in enumerate(self.variables)}
        self.names = [a.name for a in affordances]
        self.options = options_of(affordances)
        n = len(self.options)
        self._owner = np.array([i for i, _ in self.options])
        self._disc = [j for j, v in enumerate(self.variables) if v.discrete]
        self._cont = [j for j, v in enumerate(self.variables) if not v.discrete]
        kmax = max([len(self.variables[j].states) for j in self._disc], default=1)
        self._g_obs = np.zeros((n, len(self._disc), kmax))
        self._g_miss = np.zeros((n, len(self._disc)))
        shape = (n, len(self._cont))
        self._w, self._c = np.zeros(shape), np.zeros(shape)
        self._s_obs, self._m_miss, self._s_miss = np.ones(shape), np.zeros(shape), np.ones(shape)
        self._lo, self._hi = np.zeros(shape), np.zeros(shape)
        # Effect condition per continuous option and variable: sign (+1, -1, 0) and dead band;
        # NaN sign = no condition.
        e, band = np.full(shape, np.nan), np.zeros(shape)
        # Where a reading outside the postcondition may be a new placement (``outlier``): every
        # distance the option's demonstrations did not fix (affordance.context).
        self._forgive = np.ones(shape, dtype=bool)
        for row, (i, action) in enumerate(self.options):
            aff = affordances[i]
            a = aff.actions.index(action)
            fixed = set((aff.cluster.get("fixed") or {}).get(action, ()))
            signs = cluster_effect(aff) if effects else None
            for col, j in enumerate(self._disc):
                c = aff.cpds[self.variables[j].name]
                y = self.variables[j].states.index(c.postcondition[a])
                post_y = c.post.values[a][:, y]
                if signs is not None:
                    k = len(self.variables[j].states)
                    post_y = post_y * (np.sign(y - np.arange(k)) == signs[0][j])
                g = c.sensor.values @ post_y  # g[z] = sum_s P(s|z) P(y*|s,a) [effect]
                self._g_obs[row, col, : len(g)] = g
                self._g_miss[row, col] = c.prior(a) @ g
            for col, j in enumerate(self._cont):
                c = aff.cpds[self.variables[j].name]
                # Y = v S + b_a + e with S = w Z + c + noise: mean v (w z + c) + b_a.
                (self._w[row, col], self._c[row, col], self._s_obs[row, col],
                 self._m_miss[row, col], self._s_miss[row, col]) = predictive_gaussian(c, a)
                self._lo[row, col], self._hi[row, col] = c.postcondition[a]
                self._forgive[row, col] = self.variables[j].name not in fixed
                if signs is not None:
                    e[row, col], band[row, col] = signs[0][j], signs[1][j]
        self._disc_rows = np.arange(len(self._disc))
        self._effects = effects
        # The effect condition as offsets of the interval's ends from the reading z: Y > z + beta
        # ("+"), Y < z - beta ("-"), |Y - z| <= beta ("0"); no condition (NaN) or an infinite band
        # leaves that end where it is.
        with np.errstate(invalid="ignore"):
            self._off_lo = np.where(e > 0, band, np.where(e == 0, -band, -np.inf))
            self._off_hi = np.where(e < 0, -band, np.where(e == 0, band, np.inf))
        # The missing-reading answer does not depend on the evidence (the ``outlier`` share).
        self._p_miss = interval_probability(self._lo, self._hi, self._m_miss, self._s_miss)

    def variable_probabilities(self, evidence: Mapping[str, Any], outlier: float = 0.0) -> np.ndarray:
        """mhat^j of every option and variable, shape (n_options, n_variables).

        ``outlier`` is the probability that a distance reading does not represent the situation
        the affordance was learned in (a placement outside the demonstrated range): that share of
        each observed distance's answer is the missing-reading answer, so one reading outside the
        training range bounds an option's probability from below instead of zeroing it. Distances
        the option's demonstrations fixed (``cluster["fixed"]``, :mod:`affordance.context`) are
        not forgiven: outside their interval the action's outcome is not there.
        """
        _check_outlier(outlier)
        values, observed = parse_evidence(self.variables, evidence, self._index)
        return self._per_variable(values, observed, outlier)

    def placement_robust(self, evidence: Mapping[str, Any], outlier: float) -> np.ndarray:
        """Action probability of every option, shape (n_options,), robust to a new placement.

        With probability ``outlier`` the placement is one the affordance was not learned on; then
        every observed distance the option's demonstrations did not fix says nothing at once (its
        missing-reading answer), while the fixed distances and the discrete readings count as
        always. One event for the whole placement, not one per reading: a teabag knocked to a new
        spot moves four distances out of range together, and the per-reading mixture of
        :meth:`variable_probabilities` would price that as four independent surprises (1e-12).
        """
        _check_outlier(outlier)
        return mix_placement(*self.placement_terms(evidence), outlier)

    def placement_terms(self, evidence: Mapping[str, Any]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The three factors of :meth:`placement_robust`, each shape (n_options,): ``held``, what
        counts whatever the placement (discrete readings, fixed distances); ``learned``, the
        forgivable distances' answer on a placement the option knows; ``novel``, their answer on one
        it does not (the missing-reading answer)."""
        values, observed = parse_evidence(self.variables, evidence, self._index)
        P = self._per_variable(values, observed)
        cont = P[:, self._cont]
        forgiven = observed[self._cont] & self._forgive
        held = np.prod(P[:, self._disc], axis=1) * np.prod(np.where(forgiven, 1.0, cont), axis=1)
        learned = np.prod(np.where(forgiven, cont, 1.0), axis=1)
        novel = np.prod(np.where(forgiven, self._p_miss, 1.0), axis=1)
        return held, learned, novel

    def _per_variable(self, values: np.ndarray, observed: np.ndarray, outlier: float = 0.0) -> np.ndarray:
        out = np.empty((len(self.options), len(self.variables)))
        if self._disc:
            z = values[self._disc].astype(int)
            out[:, self._disc] = np.where(observed[self._disc], self._g_obs[:, self._disc_rows, z], self._g_miss)
        if self._cont:
            z = values[self._cont]
            obs = observed[self._cont]
            mean = np.where(obs, self._w * z + self._c, self._m_miss)
            std = np.where(obs, self._s_obs, self._s_miss)
            lo, hi = self._lo, self._hi
            if self._effects:
                lo = np.where(obs, np.maximum(lo, z + self._off_lo), lo)
                hi = np.where(obs, np.minimum(hi, z + self._off_hi), hi)
            p = interval_probability(lo, hi, mean, std)
            if outlier > 0:
                p = np.where(obs & self._forgive, (1.0 - outlier) * p + outlier * self._p_miss, p)
            out[:, self._cont] = p
        return out

    def evaluate(self, evidence: Mapping[str, Any]) -> np.ndarray:
        """Action probability of every option, shape (n_options,), each in [0, 1].

        ``evidence`` maps variable names to readings; None, NaN or an absent name is missing.
        """
        return np.prod(self.variable_probabilities(evidence), axis=1)

    def log_evaluate(self, evidence: Mapping[str, Any]) -> np.ndarray:
        """log of :meth:`evaluate`, finite even where the probability underflows (for ranking)."""
        p = self.variable_probabilities(evidence)
        return np.sum(np.log(np.maximum(p, np.finfo(float).tiny)), axis=1)

    def per_affordance(self, option_values: np.ndarray) -> tuple[np.ndarray, list[str]]:
        """Each affordance's best option value and the action that achieves it."""
        values = np.asarray(option_values, dtype=float)
        # Rows sorted by affordance, best value first (stable: the first of equal options wins);
        # every affordance owns at least one option, so each group's first row is its best.
        order = np.lexsort((-values, self._owner))
        first = order[np.r_[True, np.diff(self._owner[order]) != 0]]
        return values[first], [self.options[r][1] for r in first]


def cluster_effect(aff: Affordance) -> tuple[np.ndarray, np.ndarray] | None:
    """The cluster's effect pattern as signs (+1, -1, 0) and dead bands, or None if unknown."""
    pattern, bands = aff.cluster.get("pattern"), aff.cluster.get("bands")
    if not pattern or bands is None or len(pattern) != len(aff.variables) or len(bands) != len(aff.variables):
        return None
    return pattern_signs(pattern).astype(float), np.asarray(bands, dtype=float)


def action_probability(affordance: Affordance, evidence: Mapping[str, Any], action: str | None = None) -> float:
    """mhat of one affordance's action (its most common one by default)."""
    evaluator = AffordanceEvaluator([affordance])
    act = affordance.action if action is None else action
    if act not in affordance.actions:
        raise ValueError(f"affordance {affordance.name!r} has no action {act!r}; it has {list(affordance.actions)}")
    return float(evaluator.evaluate(evidence)[affordance.actions.index(act)])


def _check_outlier(outlier: float) -> None:
    if not 0.0 <= outlier < 1.0:
        raise ValueError(f"outlier must be in [0, 1), got {outlier}")


def mix_placement(held: np.ndarray, learned: np.ndarray, novel: np.ndarray, new: float) -> np.ndarray:
    """The action probabilities, shape (n_options,), when the placement is new with probability
    ``new``: ``held`` always counts, the forgivable distances answer ``learned`` on a known
    placement and ``novel`` on a new one (:meth:`AffordanceEvaluator.placement_terms`)."""
    return held * ((1.0 - new) * learned + new * novel)


def novelty_posterior(held: np.ndarray, learned: np.ndarray, novel: np.ndarray, prior: float,
                      weights: np.ndarray) -> float:
    """P(the placement is new | the readings), from the ``prior`` and the options weighted by
    ``weights`` (shape (n_options,), e.g. the transition counts of the steps that may come next):
    the placement is one situation, new or known for every option at once, so the options' own
    answers are evidence about it. ``prior`` when the weighted options say nothing (all zero)."""
    w = np.asarray(weights, dtype=float)
    known, new = float(np.sum(w * held * learned)), float(np.sum(w * held * novel))
    if known + new <= 0.0:
        return float(prior)
    return prior * new / (prior * new + (1.0 - prior) * known)
