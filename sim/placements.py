"""Configurations of the tea service: where the teabag, cup, kettle and the person's hand start.

The layout a person would set up (teabag left, cup in the middle, kettle right, the person in
front), each position drawn within a few centimetres to a dozen (``RANGES``). A widened
distribution (``widen``: the share of each range's width added past both of its ends) tries the
models beyond the placements they were demonstrated in; objects drawn too close to each other
to stand on the table are drawn again.
"""
from __future__ import annotations

from itertools import combinations

import numpy as np

from sim import bodies
from sim.world import Placement

# Per entity, the (low, high) range of each coordinate, m: x, y (and the hand's height).
RANGES = {
    "teabag": ((0.38, 0.50), (-0.32, -0.20)),
    "cup": ((0.48, 0.58), (-0.06, 0.06)),
    "kettle": ((0.40, 0.52), (0.20, 0.30)),
    "hand": ((0.70, 0.74), (-0.10, 0.10), (0.16, 0.24)),
}
WIDE = 0.5  # ``--placements wide``: half of each range's width past each end
# Footprint radii on the table, m (half diagonals of the teabag and the kettle's body, the cup's rim).
FOOTPRINT = {"teabag": float(np.hypot(*bodies.TEABAG_HALF[:2])), "cup": bodies.CUP_RADIUS + 0.004,
             "kettle": float(np.hypot(*bodies.KETTLE_BODY[:2]))}
GAP = 0.03  # free table between two objects, m


def random_placement(rng: np.random.Generator, widen: float = 0.0) -> Placement:
    """One configuration; ``widen`` stretches every range by that share of its width past each end."""
    while True:
        pos = {}
        for entity, ranges in RANGES.items():
            pos[entity] = tuple(float(lo - widen * (hi - lo) + (1 + 2 * widen) * (hi - lo) * rng.uniform())
                                for lo, hi in ranges)
        if apart(pos):
            return Placement(pos["teabag"], pos["cup"], pos["kettle"], pos["hand"])


def apart(pos: dict) -> bool:
    """Whether no two objects' footprints come within ``GAP`` of each other."""
    return all(np.hypot(*np.subtract(pos[a][:2], pos[b][:2])) >= FOOTPRINT[a] + FOOTPRINT[b] + GAP
               for a, b in combinations(FOOTPRINT, 2))


def make_placements(n: int, seed: int, widen: float = 0.0) -> list[Placement]:
    """``n`` configurations, the same for the same seed."""
    rng = np.random.default_rng([seed, 7919])
    return [random_placement(rng, widen) for _ in range(n)]


def placement_from_dict(data: dict) -> Placement:
    return Placement(tuple(data["teabag"]), tuple(data["cup"]), tuple(data["kettle"]), tuple(data["hand"]))
