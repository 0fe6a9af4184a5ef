"""Configurations of the tea service: where the teabag, cup, kettle and the person's hand start.

The layout a person would set up (teabag left, cup in the middle, kettle right, the person in
front), each position drawn within a few centimetres to a dozen.
"""
from __future__ import annotations

import numpy as np

from sim.world import Placement


def random_placement(rng: np.random.Generator) -> Placement:
    return Placement(
        teabag=(float(rng.uniform(0.38, 0.50)), float(rng.uniform(-0.32, -0.20))),
        cup=(float(rng.uniform(0.48, 0.58)), float(rng.uniform(-0.06, 0.06))),
        kettle=(float(rng.uniform(0.40, 0.52)), float(rng.uniform(0.20, 0.30))),
        hand=(float(rng.uniform(0.70, 0.74)), float(rng.uniform(-0.10, 0.10)), float(rng.uniform(0.16, 0.24))),
    )


def make_placements(n: int, seed: int) -> list[Placement]:
    """``n`` configurations, the same for the same seed."""
    rng = np.random.default_rng([seed, 7919])
    return [random_placement(rng) for _ in range(n)]


def placement_from_dict(data: dict) -> Placement:
    return Placement(tuple(data["teabag"]), tuple(data["cup"]), tuple(data["kettle"]), tuple(data["hand"]))
