"""Tolerance intervals: postconditions widened for having been learned from few tuples.

A postcondition interval is the centre +- z s of an option's post-values (affordance/learning.py),
with the mean and s estimated from its n tuples: it covers its share of *new* situations less
often than it covers the training tuples, and the fewer the tuples the less. A two-sided tolerance
interval widens it by Howe's factor (Howe 1969; NIST/SEMATECH e-Handbook 7.2.6.3),

    k(n, gamma) = sqrt((n - 1) (1 + 1/n) / chi2_{1-gamma, n-1}),

so that with confidence gamma it covers its share of the population: 1.27 for 35 tuples, 1.91 for
8, 5.1 for 3. The agent uses these lenient intervals where it asks whether the demonstrated next
step is still plausible (skilligent/agent.py, "Order"), not for the action probabilities it
propagates.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.stats import chi2

from affordance.model import Affordance


def tolerance_factor(n: int, confidence: float = 0.95) -> float:
    """Howe's factor for an interval estimated from ``n`` samples (1 when n < 2: nothing to widen by)."""
    if not 0.0 < confidence < 1.0:
        raise ValueError(f"confidence must be in (0, 1), got {confidence}")
    if n < 2:
        return 1.0
    return float(np.sqrt((n - 1) * (1.0 + 1.0 / n) / chi2.ppf(1.0 - confidence, n - 1)))


def with_tolerance_intervals(aff: Affordance, confidence: float = 0.95) -> Affordance:
    """A copy of ``aff`` whose distance postconditions are tolerance intervals: same centre, half
    width times :func:`tolerance_factor` of the number of the cluster's tuples with that action
    (``cluster["primitives"]``). Discrete postconditions and every CPD are shared, unchanged."""
    counts = aff.cluster.get("primitives", {})
    factors = [tolerance_factor(int(counts.get(a, 0)), confidence) for a in aff.actions]
    cpds = dict(aff.cpds)
    for v in aff.variables:
        if not v.discrete:
            c = cpds[v.name]
            cpds[v.name] = replace(c, postcondition=[
                ((lo + hi) / 2 - k * (hi - lo) / 2, (lo + hi) / 2 + k * (hi - lo) / 2)
                for (lo, hi), k in zip(c.postcondition, factors)])
    return replace(aff, cpds=cpds)
