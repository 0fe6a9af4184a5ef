"""Learning the motivation graph from transition counts (paper section II-B.3).

Nodes are affordances (attributes given by the caller, e.g. ``primitive`` and ``model``); an edge
i -> j carries ``count``, how often affordance j followed i in the demonstrations, and ``weight``,
w_ij = count_ij / sum_k count_ik, the share of i's successors that were j. Node attributes
``starts`` and ``ends`` count the demonstrations that began and ended with the node.
"""
from __future__ import annotations

from collections import Counter
from typing import Hashable, Iterable, Mapping, Sequence

import networkx as nx


def learn_motivation_graph(sequences: Iterable[Sequence[Hashable]],
                           node_attributes: Mapping[Hashable, Mapping] | None = None) -> nx.DiGraph:
    """A DiGraph from sequences of affordance ids (one sequence per demonstration).

    Consecutive repeats of one id are one visit (a segment split in two is not a transition).
    The graph's ``nominal`` attribute holds its most frequent path (:func:`nominal_sequence`).
    """
    G = nx.DiGraph()
    counts: Counter = Counter()
    starts: Counter = Counter()
    ends: Counter = Counter()
    for seq in sequences:
        visits = [s for k, s in enumerate(seq) if k == 0 or s != seq[k - 1]]
        if not visits:
            continue
        starts[visits[0]] += 1
        ends[visits[-1]] += 1
        G.add_nodes_from(visits)
        counts.update(zip(visits[:-1], visits[1:]))
    for (u, v), c in counts.items():
        G.add_edge(u, v, count=int(c))
    for u in G.nodes:
        total = sum(d["count"] for _, _, d in G.out_edges(u, data=True))
        for _, v, d in G.out_edges(u, data=True):
            d["weight"] = d["count"] / total
        G.nodes[u]["starts"] = int(starts.get(u, 0))
        G.nodes[u]["ends"] = int(ends.get(u, 0))
    for node, attrs in (node_attributes or {}).items():
        if node in G:
            G.nodes[node].update(attrs)
    G.graph["nominal"] = nominal_sequence(G)
    return G


def nominal_sequence(G: nx.DiGraph) -> list:
    """The most frequent path: from the most frequent start, follow the most frequent transition
    to a node not yet visited, until there is none."""
    if G.number_of_nodes() == 0:
        return []
    start = max(G.nodes, key=lambda n: (G.nodes[n].get("starts", 0), -list(G.nodes).index(n)))
    path, seen = [start], {start}
    while True:
        nxt = [(d.get("count", 0), v) for _, v, d in G.out_edges(path[-1], data=True) if v not in seen]
        if not nxt:
            return path
        _, v = max(nxt, key=lambda cv: (cv[0], -list(G.nodes).index(cv[1])))
        path.append(v)
        seen.add(v)
