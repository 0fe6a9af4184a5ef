"""One decision tick of the skill-inference loop (paper section II-B.3, Fig. 4):

readings -> evidence (unavailable sensors missing, loads as weight levels) -> every affordance's
action probability in one batched call -> motivation value propagation over the graph -> the
affordance and primitive of highest motivation.

The robot's own view only: entity readings, never task predicates or hidden simulator state.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Mapping

import numpy as np

from affordance.inference import AffordanceEvaluator
from graphs import MotivationOperator


@dataclass
class Decision:
    affordance: str
    primitive: str
    mhat: dict[str, float]
    motivation: dict[str, float]


class Decider:
    """Chooses the next skill from the entity readings.

    Parameters
    ----------
    affordances : list of Affordance
    graph : networkx.DiGraph
        The motivation graph over affordance names.
    weight_levels : mapping name -> thresholds (kg)
        How a load reading becomes a weight level (the model folder's ``weight_levels_kg``).
    decay : float
        MVP decay d.
    unavailable : iterable of str
        Sensors that are missing (limited perception).
    """

    def __init__(self, affordances, graph, weight_levels: Mapping[str, list[float]], decay: float = 0.5,
                 unavailable: Iterable[str] = ()):
        # The agent asks for the effect too: an affordance whose effect already happened is not afforded.
        self.evaluator = AffordanceEvaluator(affordances, effects=True)
        self.operator = MotivationOperator(graph, decay)
        self.names = self.evaluator.names
        self.levels = {k: np.asarray(v, dtype=float) for k, v in weight_levels.items()}
        self.unavailable = set(unavailable)
        self._in_graph = np.array([self.operator.index.get(n, -1) for n in self.names])

    def evidence(self, readings: Mapping[str, float]) -> dict:
        out = {}
        for name, value in readings.items():
            if name in self.unavailable or value is None or (isinstance(value, float) and math.isnan(value)):
                out[name] = None
            elif name in self.levels:
                out[name] = int(np.searchsorted(self.levels[name], value, side="right"))
            else:
                out[name] = value
        return out

    def motivation(self, mhat: np.ndarray, active: str | None = None) -> np.ndarray:
        """Motivation of every affordance (in ``names`` order) from their action probabilities;
        ``active`` is the affordance just executed (see :class:`graphs.MotivationOperator`)."""
        p_graph = np.zeros(len(self.operator.nodes))
        inside = self._in_graph >= 0
        p_graph[self._in_graph[inside]] = mhat[inside]
        m_graph = self.operator(p_graph, self.operator.index.get(active) if active is not None else None)
        # An affordance the graph does not know is motivated by its own probability alone (w = mhat).
        return np.where(inside, m_graph[np.maximum(self._in_graph, 0)], mhat * mhat)

    def decide(self, readings: Mapping[str, float]) -> Decision:
        options = self.evaluator.evaluate(self.evidence(readings))
        best, actions = self.evaluator.per_affordance(options)
        m = self.motivation(best)
        k = int(np.argmax(m))
        return Decision(self.names[k], actions[k], dict(zip(self.names, best.tolist())), dict(zip(self.names, m.tolist())))
