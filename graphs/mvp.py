"""Motivation value propagation (paper eqs. 15-16) as an operator over a DiGraph.

The paper, along a chain of affordances:

    w_i = mhat_i + w_(i-1)i d w_(i-1)        m_i = w_i mhat_i

An affordance is motivated by its own action probability and by the motivation flowing from the
affordance before it, weighted by the transition weight and a decay d. On a general graph each
node collects from all its predecessors,

    w = mhat + d W^T w   =>   w = (I - d W^T)^(-1) mhat,

with W the matrix of edge weights. This one linear solve is the paper's recursion on a chain,
sums several predecessors, and handles branches and cycles exactly: a cycle is the geometric
series of its loops, convergent because the weights out of a node sum to at most one and d < 1.

With a running (or last executed) affordance k the recursion starts there, w_k = 1: the same
system with node k's equation replaced by w_k = 1 (``active_form="recursion"``, the default). On a
chain started at k this is the paper's recursion exactly. ``active_form="source"`` is a named
variant: motivation flows from the active node alone, w = mhat + (M e_k - e_k), i.e. a node two
steps ahead gets mhat + d^2 w w and nothing of the motivation of the node between.
"""
from __future__ import annotations

from typing import Hashable, Mapping

import networkx as nx
import numpy as np


ACTIVE_FORMS = ("recursion", "source")


class MotivationOperator:
    """MVP over a fixed graph, compiled once: ``M = (I - d W^T)^-1``, so each call is a
    matrix-vector product (what a 25 Hz control loop wants).

    Attributes
    ----------
    nodes : list
        Node order of the arrays.
    """

    def __init__(self, G: nx.DiGraph, decay: float = 0.5, weight: str = "weight", active_form: str = "recursion"):
        if active_form not in ACTIVE_FORMS:
            raise ValueError(f"active_form must be one of {ACTIVE_FORMS}, got {active_form!r}")
        self.active_form = active_form
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"decay must be in [0, 1), got {decay}")
        self.nodes = list(G.nodes)
        self.index = {n: k for k, n in enumerate(self.nodes)}
        W = nx.to_numpy_array(G, nodelist=self.nodes, weight=weight, nonedge=0.0)
        if np.any(W < 0):
            raise ValueError("edge weights must be non-negative")
        out = W.sum(axis=1) if len(self.nodes) else np.zeros(0)
        if len(out) and decay * out.max() >= 1.0:
            raise ValueError("decay times the largest out-weight must stay below 1 for the values to exist")
        self.M = np.linalg.inv(np.eye(len(self.nodes)) - decay * W.T)

    def _clamped(self, q: np.ndarray, k: int) -> np.ndarray:
        """Solution of A w = q with row k of A = I - d W^T replaced by e_k (so w_k = q_k).

        The replacement is a rank-one change of A, so by Sherman-Morrison, with v = M q and
        A M = I: w = v - M e_k (v_k - q_k) / M_kk. Two matrix-vector products, no solve per tick
        (M_kk >= 1: the diagonal of (I - d W^T)^-1 is one plus the node's cycles).
        """
        v = self.M @ q
        return v - self.M[:, k] * ((v[k] - q[k]) / self.M[k, k])

    def __call__(self, p: np.ndarray, active: int | None = None) -> np.ndarray:
        """Motivation of every node, shape (n_nodes,), from action probabilities in node order.

        ``active``: index of the node whose skill is running or was just executed; it is fully
        active, w_active = 1. With ``active_form="recursion"`` every other node follows the paper's
        recursion, w = mhat + d W^T w: on a chain its successor gets mhat + d w_(i-1)i, the one
        after that mhat + d w (mhat + d w), and so on. With ``"source"`` (a variant) motivation
        flows from the active node alone, w = mhat + (M e_active - e_active), and the active node
        keeps w = mhat. Without ``active`` every node is a source (w = M mhat), the recursion over
        the whole graph.
        """
        p = np.asarray(p, dtype=float)
        if p.shape != (len(self.nodes),) or not np.all(np.isfinite(p)) or np.any((p < 0) | (p > 1)):
            raise ValueError(f"expected {len(self.nodes)} action probabilities, finite and in [0, 1]")
        if active is None:
            return (self.M @ p) * p
        if self.active_form == "recursion":
            q = p.copy()
            q[active] = 1.0
            return self._clamped(q, active) * p
        flow = self.M[:, active].copy()
        flow[active] -= 1.0
        return (p + flow) * p


def motivation_values(G: nx.DiGraph, mhat: Mapping[Hashable, float], decay: float = 0.5,
                      weight: str = "weight") -> dict[Hashable, float]:
    """Motivation m_i of every node given each node's action probability.

    Parameters
    ----------
    G : networkx.DiGraph
        Edge attribute ``weight`` (w_ij, non-negative; default 1 where missing).
    mhat : mapping node -> float in [0, 1]
        Action probability of every node (absent nodes count as 0).
    decay : float in [0, 1)
        d, how much motivation survives one transition.

    Returns
    -------
    dict node -> m_i
    """
    unknown = [n for n in mhat if n not in G]
    if unknown:
        raise ValueError(f"action probabilities for nodes not in the graph: {unknown[:5]}")
    op = MotivationOperator(G, decay, weight)
    if not op.nodes:
        return {}
    try:
        m = op(np.array([float(mhat.get(n, 0.0)) for n in op.nodes]))
    except ValueError:
        raise ValueError("action probabilities must be finite and in [0, 1]") from None
    return {n: float(v) for n, v in zip(op.nodes, m)}
