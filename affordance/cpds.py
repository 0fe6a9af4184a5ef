"""Conditional probability distributions of an affordance, one small class per kind.

Per discrete variable (contact, weight level) with K states and the action node with A states:
    pre     P(Z)        TableCPD, shape (K,), or P(Z | a), shape (A, K) (a cluster of several actions)
    sensor  P(S | Z)    TableCPD, shape (K, K): row z is the distribution of S given Z = z
    post    P(Y | S, a) TableCPD, shape (A, K, K): [a, s] is the distribution of Y
Per continuous variable (a distance):
    pre     P(Z)        GaussianCPD N(mean, std^2), or P(Z | a) with one mean and std per action
    sensor  P(S | Z)    LinearGaussianCPD N(weight Z + bias, std^2)
    post    P(Y | S, a) ConditionalLinearGaussianCPD N(S + bias_a, std_a^2)   (paper eq. 13)
Every distribution is a row that sums to one (tables) or has a positive standard deviation.

Where a cluster pools several actions, each started from its own situations (the small lowering of
the hand holding the teabag, the kettle or nothing), the precondition can be per action
(``AffordanceLearner(precondition="per_action")``): the pooled P(Z) answers a missing reading for
one action with the mixture of every action's situations (docs/design.md, "Decisions").
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SUM_TOLERANCE = 1e-6


@dataclass
class TableCPD:
    """A discrete distribution or a stack of them along the last axis."""

    values: np.ndarray

    def __post_init__(self) -> None:
        self.values = np.asarray(self.values, dtype=float)

    def problems(self) -> list[str]:
        v = self.values
        out = []
        if not np.all(np.isfinite(v)):
            out.append("contains a non-finite probability")
        elif np.any(v < 0):
            out.append("contains a negative probability")
        else:
            sums = v.sum(axis=-1)
            if np.any(np.abs(sums - 1.0) > SUM_TOLERANCE):
                out.append(f"a distribution sums to {sums.ravel()[np.argmax(np.abs(sums.ravel() - 1.0))]:.9g}, not 1")
        return out


@dataclass
class GaussianCPD:
    """N(mean, std^2); ``mean`` and ``std`` are floats, or arrays of one per action state (P(Z | a))."""

    mean: float | np.ndarray
    std: float | np.ndarray

    def problems(self) -> list[str]:
        mean, std = np.atleast_1d(self.mean), np.atleast_1d(self.std)
        bad = [] if np.all(np.isfinite(mean)) else ["mean is not finite"]
        if mean.shape != std.shape:
            bad.append("one mean per std expected")
        return bad + [p for s in std for p in _std_problems(float(s))][:1]


@dataclass
class LinearGaussianCPD:
    weight: float
    bias: float
    std: float

    def problems(self) -> list[str]:
        bad = [] if np.isfinite(self.weight) and np.isfinite(self.bias) else ["weight and bias must be finite"]
        return bad + _std_problems(self.std)


@dataclass
class ConditionalLinearGaussianCPD:
    """N(weight[a] S + bias[a], std[a]^2) for every action state a.

    The paper's eq. 13 is weight 1 (the action adds a displacement); weight 0 is an action that
    goes to a place whatever the start (a reach to the cup ends at the cup). ``weight`` defaults
    to ones.
    """

    bias: np.ndarray
    std: np.ndarray
    weight: np.ndarray | None = None

    def __post_init__(self) -> None:
        self.bias = np.asarray(self.bias, dtype=float)
        self.std = np.asarray(self.std, dtype=float)
        self.weight = np.ones_like(self.bias) if self.weight is None else np.asarray(self.weight, dtype=float)

    def problems(self) -> list[str]:
        bad = [] if np.all(np.isfinite(self.bias)) and np.all(np.isfinite(self.weight)) else [
            "weight and bias must be finite"]
        if self.weight.shape != self.bias.shape:
            bad.append("one weight per action expected")
        return bad + [p for s in self.std for p in _std_problems(float(s))][:1]


def _std_problems(std: float) -> list[str]:
    if not np.isfinite(std):
        return ["standard deviation is not finite"]
    if std <= 0:
        return [f"standard deviation must be positive (a variance cannot be negative), got {std}"]
    return []


@dataclass
class VariableCPDs:
    """The three CPDs of one entity variable and its postconditions.

    ``postcondition[a]`` is, for action state a, the state value the action left a discrete variable
    in (the most common), or the interval (lo, hi) it left a continuous one in.
    """

    pre: TableCPD | GaussianCPD
    sensor: TableCPD | LinearGaussianCPD
    post: TableCPD | ConditionalLinearGaussianCPD
    postcondition: list

    @property
    def pre_given_action(self) -> bool:
        """Whether the precondition is P(Z | a), one distribution per action (an edge a -> Z)."""
        if isinstance(self.pre, TableCPD):
            return self.pre.values.ndim == 2
        return np.ndim(self.pre.mean) == 1

    def prior(self, a: int):
        """The precondition given action state ``a``: P(Z | a) as a row, shape (K,), for a discrete
        variable, (mean, std) for a distance; the one P(Z) where it does not depend on a."""
        if isinstance(self.pre, TableCPD):
            return self.pre.values[a] if self.pre_given_action else self.pre.values
        if self.pre_given_action:
            return float(self.pre.mean[a]), float(self.pre.std[a])
        return float(self.pre.mean), float(self.pre.std)
