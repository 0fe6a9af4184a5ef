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
"""
from __future__ import annotations

from typing import Hashable, Mapping

import networkx as nx
import numpy as np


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
    if not 0.0 <= decay < 1.0:
        raise ValueError(f"decay must be in [0, 1), got {decay}")
    unknown = [n for n in mhat if n not in G]
    if unknown:
        raise ValueError(f"action probabilities for nodes not in the graph: {unknown[:5]}")
    nodes = list(G.nodes)
    if not nodes:
        return {}
    p = np.array([float(mhat.get(n, 0.0)) for n in nodes])
    if not np.all(np.isfinite(p)) or np.any((p < 0) | (p > 1)):
        raise ValueError("action probabilities must be finite and in [0, 1]")
    W = nx.to_numpy_array(G, nodelist=nodes, weight=weight, nonedge=0.0)
    if np.any(W < 0):
        raise ValueError("edge weights must be non-negative")
    out = W.sum(axis=1)
    if np.any(out > 1.0 + 1e-9) and decay * out.max() >= 1.0:
        raise ValueError("decay times the largest out-weight must stay below 1 for the values to exist")
    w = np.linalg.solve(np.eye(len(nodes)) - decay * W.T, p)
    return {n: float(w[k] * p[k]) for k, n in enumerate(nodes)}
