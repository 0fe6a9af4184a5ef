"""Entity-to-entity distances from the tracked positions (motion capture).

The recorded entity variables are the robot's view of each entity: the distance from its grasp
point, its contact with the fingers, the load on the wrist. None of them says where an entity is
relative to *another* one: "the teabag is in the cup" reads the same as "the person holds the
teabag near the cup's height" from the robot's hand. The paper's configuration is the relative
distances of the task's entities, so every pair of tracked entities adds one distance,
``<a>_<b>_distance``, computed from the positions the robot tracks (in the demos and live alike).

A relation may also be the pair's *horizontal* distance, ``<a>_<b>_horizontal_distance``: one
scalar distance cannot tell a teabag held 10 cm straight above the cup from one held 8 cm beside
it and a little lower, and only the first is lowered into the cup. Which relations the models have
is a learning option (``RELATIONS``; by default both, ``DEFAULT_RELATIONS``; docs/design.md, Stage 4).
"""
from __future__ import annotations

from itertools import combinations
from typing import Mapping, Sequence

import numpy as np

SUFFIX = "_distance"
# The relations a pair of entities can have, by name: the distance between them (3-D), and the
# distance between them seen from above (the vertical left out).
RELATIONS = ("distance", "horizontal")
# Both by default: chosen on development seeds 5 and 6, every scenario (docs/design.md, Stage 4).
DEFAULT_RELATIONS = ("distance", "horizontal")
_INFIX = {"distance": "", "horizontal": "_horizontal"}


def pair_name(a: str, b: str, relation: str = "distance") -> str:
    """Variable name of relation ``relation`` between entities ``a`` and ``b`` (in the given order)."""
    return f"{a}_{b}{_INFIX[relation]}{SUFFIX}"


def relation_set(relations) -> tuple[str, ...]:
    """``relations`` checked against ``RELATIONS`` and in its order; the 3-D distance is always
    among them (the agent's watch and the skills' kept relations read it)."""
    unknown = sorted(set(relations) - set(RELATIONS))
    if unknown:
        raise ValueError(f"unknown relations {unknown}; known: {' '.join(RELATIONS)}")
    if "distance" not in relations:
        raise ValueError("the relations must include 'distance'")
    return tuple(r for r in RELATIONS if r in set(relations))


def named_relations(pairs: Sequence[tuple[str, str]], relations: Sequence[str]) -> dict[str, tuple[str, str, str]]:
    """Variable name -> (a, b, relation) for every pair and relation."""
    return {pair_name(a, b, r): (a, b, r) for a, b in pairs for r in relations}


def relation_value(a: np.ndarray, b: np.ndarray, relation: str) -> np.ndarray:
    """Relation ``relation`` between positions, shape (..., 3) -> (...)."""
    if relation == "horizontal":
        return horizontal_distance(a, b)
    return distance(a, b)


def pair_values(positions: Mapping[str, np.ndarray], named: Mapping[str, tuple[str, str, str]]) -> dict[str, float]:
    """The value of every named relation (see :func:`named_relations`) whose two positions are
    known, m (a relation with an unknown position is left out: missing)."""
    out = {}
    for name, (a, b, relation) in named.items():
        pa, pb = positions.get(a), positions.get(b)
        if pa is not None and pb is not None:
            out[name] = float(relation_value(pa, pb, relation))
    return out


def entity_pairs(entities: Sequence[str]) -> list[tuple[str, str]]:
    """Every unordered pair of ``entities``, in their order."""
    return list(combinations(entities, 2))


def distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Euclidean distance between positions, shape (..., 3) -> (...): one pair (3,) or a track (n, 3)."""
    return np.linalg.norm(np.asarray(a, dtype=float) - np.asarray(b, dtype=float), axis=-1)


def horizontal_distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance between positions in the horizontal plane (x, y), shape (..., 3) -> (...)."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    return np.linalg.norm(d[..., :2], axis=-1)
