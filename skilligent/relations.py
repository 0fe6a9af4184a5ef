"""Entity-to-entity distances from the tracked positions (motion capture).

The recorded entity variables are the robot's view of each entity: the distance from its grasp
point, its contact with the fingers, the load on the wrist. None of them says where an entity is
relative to *another* one: "the teabag is in the cup" reads the same as "the person holds the
teabag near the cup's height" from the robot's hand. The paper's configuration is the relative
distances of the task's entities, so every pair of tracked entities adds one distance,
``<a>_<b>_distance``, computed from the positions the robot tracks (in the demos and live alike).
"""
from __future__ import annotations

from itertools import combinations
from typing import Mapping, Sequence

import numpy as np

SUFFIX = "_distance"


def pair_name(a: str, b: str) -> str:
    """Variable name of the distance between entities ``a`` and ``b`` (in the given order)."""
    return f"{a}_{b}{SUFFIX}"


def entity_pairs(entities: Sequence[str]) -> list[tuple[str, str]]:
    """Every unordered pair of ``entities``, in their order."""
    return list(combinations(entities, 2))


def pair_distances(positions: Mapping[str, np.ndarray], pairs: Sequence[tuple[str, str]]) -> dict[str, float]:
    """The distance of every pair whose two positions are known, m (a pair with an unknown
    position is left out: missing)."""
    out = {}
    for a, b in pairs:
        pa, pb = positions.get(a), positions.get(b)
        if pa is not None and pb is not None:
            out[pair_name(a, b)] = float(distance(pa, pb))
    return out


def distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Euclidean distance between positions, shape (..., 3) -> (...): one pair (3,) or a track (n, 3)."""
    return np.linalg.norm(np.asarray(a, dtype=float) - np.asarray(b, dtype=float), axis=-1)
