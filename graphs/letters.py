"""Motivation graphs written over the paper's letters (Fig. 9b), expanded onto learned options.

The paper draws its four graph types over the task's steps, a) to o). A learned model's options
are finer (one step, "grasp the teabag", is several primitives), so such a file says which
options each letter stands for, how that mapping was made, and the transitions between letters::

    format: skilligent.letter-graph/1
    name: type 2, steps reordered
    letters: {b: approach teabag, c: grasp teabag, ...}
    mapping: {b: [aff00/m00], c: [aff34/m01, aff02/m02], ...}   # letter -> its options, in order
    mapping_method: "..."                                        # how the mapping was made
    sequence: [b, c, d, e, j, k, l, m, f, g, h, i, o]            # the transitions; [] : none

Expanded (:func:`letter_graph_from_dict`): each letter's options follow each other, the last
option of a letter leads to the first of the next letter in ``sequence``, every edge once (count
1, weight 1); the first letter's first option starts the task and the last option of the goal
letter (``goal``, default the last letter of ``letters``) ends it. With no sequence the graph
has no edge at all, not even inside a letter: only the action probabilities decide.
"""
from __future__ import annotations

import networkx as nx

from modelio import Fields

FORMAT = "skilligent.letter-graph/1"


KEYS = ("format", "name", "letters", "mapping", "mapping_method", "goal", "sequence", "unmapped")


def letter_graph_from_dict(data, path: str | None = None) -> nx.DiGraph:
    top = Fields(data, path).require_format(FORMAT).only(KEYS)
    letters = top.sub("letters").data
    mapping = top.sub("mapping")
    options: dict[str, list[str]] = {}
    for letter in mapping.data:
        if letter not in letters:
            raise mapping.error(f"is not one of the letters {list(letters)}", letter)
        opts = mapping.raw(letter)
        if not (isinstance(opts, list) and all(isinstance(o, str) for o in opts)):
            raise mapping.error("expected a list of option ids (affNN/mKK)", letter)
        options[letter] = opts
    sequence = top.raw("sequence", []) or []
    if not isinstance(sequence, list) or any(s not in options for s in sequence):
        raise top.error(f"must list mapped letters among {list(options)}", "sequence")
    goal = top.string("goal", list(letters)[-1])
    if goal not in options or not options[goal]:
        raise top.error(f"the goal letter {goal!r} maps to no option", "goal")
    G = nx.DiGraph(name=top.string("name"))
    for letter, opts in options.items():
        for o in opts:
            G.add_node(o, letter=letter, starts=0, ends=0)
    chain = [o for letter in sequence for o in options[letter]]
    for u, v in zip(chain, chain[1:]):
        if u != v:
            G.add_edge(u, v, count=1, weight=1.0)
    if chain:
        G.nodes[chain[0]]["starts"] = 1
    G.nodes[options[goal][-1]]["ends"] = 1
    G.graph["nominal"] = list(dict.fromkeys(chain))
    return G

