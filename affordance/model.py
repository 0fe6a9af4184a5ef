"""An affordance: a hybrid Bayesian network learned from one effect cluster."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import networkx as nx
import numpy as np

from affordance.cpds import TableCPD, VariableCPDs
from affordance.structure import affordance_structure
from affordance.variables import Variable


@dataclass
class Affordance:
    """The parameters of one affordance's hybrid BN, and where it came from.

    Attributes
    ----------
    name : str
    variables : list of Variable
    actions : tuple of str
        States of the action node a: the primitives of the cluster's members.
    action_prior : TableCPD, shape (n_actions,)
    action : str
        The cluster's most common primitive (the affordance's name for people; every action state
        can be evaluated and executed).
    cpds : dict of str -> VariableCPDs
        Keyed by variable name.
    cluster : dict
        Provenance: effect ``pattern``, member ``count`` and ``primitives`` (label counts).
    """

    name: str
    variables: list[Variable]
    actions: tuple[str, ...]
    action_prior: TableCPD
    action: str
    cpds: dict[str, VariableCPDs]
    cluster: dict[str, Any] = field(default_factory=dict)

    @property
    def action_index(self) -> int:
        return self.actions.index(self.action)

    def given_action(self) -> list[str]:
        """The variables whose precondition is P(Z | a) (edge a -> Z_j)."""
        return [v.name for v in self.variables if v.name in self.cpds and self.cpds[v.name].pre_given_action]

    def structure(self) -> nx.DiGraph:
        """The network's DAG (Z_j -> S_j -> Y_j <- a for every variable j; a -> Z_j where the
        precondition depends on the action)."""
        return affordance_structure(self.variables, self.given_action())

    def problems(self) -> list[tuple[str, str]]:
        """(field, message) for every inconsistency; empty when the model is sound."""
        out: list[tuple[str, str]] = []
        if self.action not in self.actions:
            out.append(("action", f"{self.action!r} is not among the actions {list(self.actions)}"))
        if self.action_prior.values.shape != (len(self.actions),):
            out.append(("action_prior", f"expected {len(self.actions)} probabilities"))
        out += [("action_prior", p) for p in self.action_prior.problems()]
        names = [v.name for v in self.variables]
        for name in names:
            if name not in self.cpds:
                out.append((f"cpds.{name}", "missing: every variable needs its pre, sensor and post CPDs"))
        for name in self.cpds:
            if name not in names:
                out.append((f"cpds.{name}", "no such variable"))
        for var in self.variables:
            c = self.cpds.get(var.name)
            if c is None:
                continue
            for role in ("pre", "sensor", "post"):
                out += [(f"cpds.{var.name}.{role}", p) for p in getattr(c, role).problems()]
            out += [(f"cpds.{var.name}.{f}", m) for f, m in _shape_problems(var, c, len(self.actions))]
        return out


def _shape_problems(var: Variable, c: VariableCPDs, n_actions: int) -> list[tuple[str, str]]:
    out = []
    if var.discrete:
        k = len(var.states)
        pre = (n_actions, k) if c.pre_given_action else (k,)
        for role, shape in (("pre", pre), ("sensor", (k, k)), ("post", (n_actions, k, k))):
            values = getattr(c, role).values
            if values.shape != shape:
                out.append((role, f"expected shape {shape}, got {values.shape}"))
        if len(c.postcondition) != n_actions or any(p not in var.states for p in c.postcondition):
            out.append(("postcondition", f"needs one of {list(var.states)} per action, got {c.postcondition!r}"))
    else:
        if c.pre_given_action and np.shape(c.pre.mean) != (n_actions,):
            out.append(("pre", f"expected one mean and std per action ({n_actions})"))
        if c.post.bias.shape != (n_actions,) or c.post.std.shape != (n_actions,):
            out.append(("post", f"expected one bias and one std per action ({n_actions})"))
        if len(c.postcondition) != n_actions:
            out.append(("postcondition", f"needs one interval per action ({n_actions})"))
        for lo, hi in c.postcondition:
            if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
                out.append(("postcondition", f"must be intervals lo < hi, got {[lo, hi]!r}"))
                break
    return out
