"""The structure of an affordance's hybrid Bayesian network (paper Fig. 2(b), Fig. 6).

For every entity variable j: Z_j -> S_j -> Y_j <- a. Z_j is the reading before the primitive,
S_j the hidden true state it senses, Y_j the value after, a the primitive executed. Where a
cluster pools several primitives, each started from its own situations, Z_j has a as a parent too
(a -> Z_j: the precondition P(Z_j | a), affordance.cpds).
"""
from __future__ import annotations

from typing import Collection, Sequence

import networkx as nx

from affordance.variables import Variable

ACTION = "a"
ROLES = ("pre", "sensor", "post")
_PREFIX = {"pre": "Z", "sensor": "S", "post": "Y"}


def node_name(role: str, variable: str) -> str:
    """Node of ``variable`` in ``role`` ('pre', 'sensor', 'post'), e.g. ``Z_teabag_contact``."""
    return f"{_PREFIX[role]}_{variable}"


def affordance_structure(variables: Sequence[Variable], given_action: Collection[str] = ()) -> nx.DiGraph:
    """The DAG, a networkx DiGraph whose nodes carry ``role``, ``variable``, ``kind`` and ``hidden``;
    ``given_action``: the variables whose precondition depends on the action (edge a -> Z_j)."""
    g = nx.DiGraph()
    g.add_node(ACTION, role="action", variable=None, kind="discrete", hidden=False)
    for v in variables:
        for role in ROLES:
            g.add_node(node_name(role, v.name), role=role, variable=v.name, kind=v.kind, hidden=role == "sensor")
        g.add_edge(node_name("pre", v.name), node_name("sensor", v.name))
        g.add_edge(node_name("sensor", v.name), node_name("post", v.name))
        g.add_edge(ACTION, node_name("post", v.name))
        if v.name in given_action:
            g.add_edge(ACTION, node_name("pre", v.name))
    return g


def structure_edges(variables: Sequence[Variable], given_action: Collection[str] = ()) -> list[list[str]]:
    """Edges of :func:`affordance_structure` as plain lists, for files."""
    return [list(e) for e in affordance_structure(variables, given_action).edges()]
