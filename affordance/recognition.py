"""Which affordance explains an observed transition: the likelihood p(Y = y | Z = z, a).

The agent asks "what is afforded now" (:mod:`affordance.inference`: Z observed, Y fixed to each
affordance's postcondition). Labelling a recorded segment asks the other question the same
network answers: given the configuration before *and* after, which affordance's action most
likely produced it. Per option, exactly, with the hidden sensor node summed or integrated out:

* discrete:   P(y | z, a) = sum_s P(s | z) P(y | s, a);   Z missing: sum_z P(z) P(y | z, a)
* continuous: N(y; v (w z + c) + b_a, v^2 sigma_S^2 + sigma_a^2);   Z missing: z ~ N(mu_Z, sigma_Z^2)

A missing post-reading y contributes nothing (its factor integrates to one). The effect pattern
that defines a cluster is deliberately *not* part of the query: with y and z known it would
decide the cluster by construction, so the likelihood alone is what tests the learned CPDs.
Continuous factors are densities, so values compare options of one transition, not transitions.
"""
from __future__ import annotations

from typing import Any, Mapping, Sequence

import numpy as np

from affordance.inference import options_of, predictive_gaussian, shared_variables
from affordance.model import Affordance
from affordance.variables import Variable, parse_evidence

_LOG_2PI = np.log(2.0 * np.pi)


class TransitionLikelihood:
    """Every option (affordance, action) of a task compiled for one batched likelihood.

    Parameters
    ----------
    affordances : sequence of Affordance
        All over the same variables.

    Attributes
    ----------
    options : list of (int, str)
        Affordance index and action of every row, as in :class:`affordance.inference.AffordanceEvaluator`.
    variables : list of Variable
    """

    def __init__(self, affordances: Sequence[Affordance]):
        self.variables: list[Variable] = shared_variables(affordances, "compare")
        self._index = {v.name: k for k, v in enumerate(self.variables)}
        self.options = options_of(affordances)
        self._disc = [j for j, v in enumerate(self.variables) if v.discrete]
        self._cont = [j for j, v in enumerate(self.variables) if not v.discrete]
        n, kmax = len(self.options), max([len(self.variables[j].states) for j in self._disc], default=1)
        # L[row, col, z, y] = P(y | z, a); L_miss[row, col, y] = P(y | a) with Z summed out.
        self._L = np.ones((n, len(self._disc), kmax, kmax))
        self._L_miss = np.ones((n, len(self._disc), kmax))
        shape = (n, len(self._cont))
        self._w, self._c, self._s = np.zeros(shape), np.zeros(shape), np.ones(shape)
        self._m_miss, self._s_miss = np.zeros(shape), np.ones(shape)
        for row, (i, action) in enumerate(self.options):
            aff = affordances[i]
            a = aff.actions.index(action)
            for col, j in enumerate(self._disc):
                c = aff.cpds[self.variables[j].name]
                L = c.sensor.values @ c.post.values[a]  # (z, s) @ (s, y)
                k = L.shape[0]
                self._L[row, col, :k, :k] = L
                self._L_miss[row, col, :k] = c.prior(a) @ L
            for col, j in enumerate(self._cont):
                c = aff.cpds[self.variables[j].name]
                (self._w[row, col], self._c[row, col], self._s[row, col],
                 self._m_miss[row, col], self._s_miss[row, col]) = predictive_gaussian(c, a)
        self._rows = np.arange(len(self._disc))

    def log_likelihood(self, pre: Mapping[str, Any], post: Mapping[str, Any]) -> np.ndarray:
        """log p(post | pre, a) of every option, shape (n_options,).

        ``pre`` and ``post`` map variable names to readings (None, NaN or absent: missing), as
        evidence for the agent's query does.
        """
        z, z_obs = parse_evidence(self.variables, pre, self._index)
        y, y_obs = parse_evidence(self.variables, post, self._index)
        out = np.zeros(len(self.options))
        if self._disc:
            zi, yi = z[self._disc].astype(int), y[self._disc].astype(int)
            p = np.where(z_obs[self._disc], self._L[:, self._rows, zi, yi], self._L_miss[:, self._rows, yi])
            p = np.where(y_obs[self._disc], p, 1.0)
            out += np.sum(np.log(np.maximum(p, np.finfo(float).tiny)), axis=1)
        if self._cont:
            zo, yc = z_obs[self._cont], y[self._cont]
            mean = np.where(zo, self._w * z[self._cont] + self._c, self._m_miss)
            std = np.where(zo, self._s, self._s_miss)
            logpdf = -0.5 * (((yc - mean) / std) ** 2 + _LOG_2PI) - np.log(std)
            out += np.sum(np.where(y_obs[self._cont], logpdf, 0.0), axis=1)
        return out
