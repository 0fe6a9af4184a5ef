"""Synthetic tea-service training tuples with a known geometry, for tests and benchmarks.

A symbolic stand-in for the simulator: a gripper visits waypoints, carried entities move with it,
and the twelve entity variables are computed from positions and grasps (distance from the gripper
with sensor noise, contact and weight levels with a small read-error rate). It lets the affordance
stage be developed and measured before the physics exists; the pipeline uses real demonstrations.
"""
from __future__ import annotations

import numpy as np

from affordance.tuples import TupleSet
from affordance.variables import Variable

ENTITIES = ("teabag", "cup", "kettle", "hand")
PRIMITIVES = (
    "approach_teabag", "grasp_teabag", "deliver_teabag", "release_teabag",
    "approach_kettle", "grasp_kettle", "deliver_kettle", "tilt_kettle", "place_kettle", "release_kettle",
    "approach_cup", "grasp_cup", "deliver_cup", "release_cup",
)
WEIGHT_STATES = {"teabag": (0, 1), "cup": (0, 1, 2), "kettle": (0, 1, 2), "hand": (0, 1)}


def tea_variables(distance_noise: float = 0.003, error_rate: float = 0.01) -> list[Variable]:
    """The twelve entity variables: distance, contact and weight level of each entity."""
    out = []
    for e in ENTITIES:
        out.append(Variable(f"{e}_distance", "continuous", noise=distance_noise))
        out.append(Variable(f"{e}_contact", "discrete", (0, 1), noise=error_rate))
        out.append(Variable(f"{e}_weight", "discrete", WEIGHT_STATES[e], noise=error_rate))
    return out


def _placement(rng: np.random.Generator) -> dict[str, np.ndarray]:
    # The task's layout: teabag left, cup in the middle, kettle right, the person in front.
    return {
        "teabag": np.array([rng.uniform(0.4, 0.5), rng.uniform(-0.3, -0.2), 0.02]),
        "cup": np.array([rng.uniform(0.5, 0.6), rng.uniform(-0.05, 0.05), 0.05]),
        "kettle": np.array([rng.uniform(0.4, 0.5), rng.uniform(0.2, 0.3), 0.12]),
        "hand": np.array([rng.uniform(0.75, 0.8), rng.uniform(-0.05, 0.05), 0.15]),
    }


def tea_service_tuples(n_configs: int = 10, per_config: int = 5, seed: int = 0,
                       distance_noise: float = 0.003, error_rate: float = 0.01,
                       flip_rate: float = 0.0) -> tuple[TupleSet, np.ndarray]:
    """Tuples of ``n_configs * per_config`` tea services of 14 primitives each.

    ``error_rate`` is what the variables declare to the model; ``flip_rate`` is how often a contact
    reading is actually wrong (0: contact from physics is exact).

    Returns
    -------
    tuples : TupleSet
    config : array of int, shape (n_tuples,)
        The placement each tuple came from (for held-out splits).
    """
    rng = np.random.default_rng(seed)
    variables = tea_variables(distance_noise, error_rate)
    Z, Y, labels, config = [], [], [], []
    for c in range(n_configs):
        base = _placement(rng)
        for _ in range(per_config):
            pos = {e: p + rng.normal(0, 0.005, 3) * np.array([1, 1, 0]) for e, p in base.items()}
            state = _State(pos, rng, distance_noise, flip_rate)
            for name in PRIMITIVES:
                before = state.read()
                state.apply(name)
                Z.append(before)
                Y.append(state.read())
                labels.append(name)
                config.append(c)
    return TupleSet(variables, np.array(Z), np.array(Y), labels), np.array(config)


class _State:
    def __init__(self, pos, rng, noise, error_rate):
        self.pos = pos
        self.rng = rng
        self.noise = noise
        self.error_rate = error_rate
        self.gripper = np.array([0.3, 0.0, 0.4])
        self.held: str | None = None
        self.loads = {"teabag": 1, "cup": 1, "kettle": 2, "hand": 1}  # weight level when carried
        self.lifted = False
        self.home_kettle = pos["kettle"].copy()

    def _move(self, target):
        target = target + self.rng.normal(0, 0.002, 3)
        if self.held:
            self.pos[self.held] = self.pos[self.held] + (target - self.gripper)
        self.gripper = target

    def apply(self, name: str) -> None:
        verb, entity = name.split("_")
        p = self.pos
        above = np.array([0, 0, 0.03])
        if verb == "approach":
            self._move(p[entity] + above)
        elif verb == "grasp":
            self._move(p[entity] + np.array([0, 0, 0.005]))
            self.held, self.lifted = entity, False
        elif verb == "deliver":
            dest = {"teabag": p["cup"] + np.array([0, 0, 0.1]), "kettle": p["cup"] + np.array([-0.1, 0, 0.2]),
                    "cup": p["hand"] + np.array([0, 0, 0.02])}[entity]
            self._move(dest)
            self.lifted = True
        elif verb == "tilt":
            self._move(self.gripper + np.array([0.04, 0, -0.06]))
            self.loads["kettle"] = 1  # the water went into the cup
            self.loads["cup"] = 2
        elif verb == "place":
            self._move(p["cup"] + np.array([0, 0.15, 0.08]))  # set down beside the cup
            self.lifted = False
        elif verb == "release":
            held = self.held
            self.held, self.lifted = None, False
            if held == "teabag":
                p["teabag"] = p["cup"].copy()
            if held == "cup":
                p["cup"] = p["hand"].copy()
            self._move(self.gripper + above)

    def read(self) -> np.ndarray:
        out = []
        for e in ("teabag", "cup", "kettle", "hand"):
            out.append(float(np.linalg.norm(self.gripper - self.pos[e]) + self.rng.normal(0, self.noise)))
            contact = int(self.held == e)
            weight = self.loads[e] if (self.held == e and self.lifted) else 0
            if self.rng.random() < self.error_rate:
                contact = 1 - contact
            out += [contact, weight]
        return np.array(out, dtype=float)
