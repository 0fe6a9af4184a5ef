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
from graphs import MotivationOperator, nominal_sequence


def option_id(affordance: str, primitive: str) -> str:
    """The graph's name for one option: ``aff05/m12``."""
    return f"{affordance}/{primitive}"


@dataclass
class Decision:
    affordance: str
    primitive: str
    mhat: dict[str, float]  # keyed by option id
    motivation: dict[str, float]

    @property
    def option(self) -> str:
        return option_id(self.affordance, self.primitive)


class Decider:
    """Chooses the next skill from the entity readings.

    The graph's nodes are *options*, ``affordance/primitive`` (a node named by an affordance
    alone stands for its own, most common, primitive): what follows an affordance depends on which
    of its primitives ran (Table I puts approach_teabag and approach_cup in one cluster; after the
    first comes grasp_teabag, after the second grasp_cup).

    Parameters
    ----------
    affordances : list of Affordance
    graph : networkx.DiGraph
        The motivation graph over option ids.
    weight_levels : mapping name -> thresholds (kg)
        How a load reading becomes a weight level (the model folder's ``weight_levels_kg``).
    decay : float
        MVP decay d.
    unavailable : iterable of str
        Sensors that are missing (limited perception).
    mvp : {"recursion", "source"}
        How motivation flows from the active option (:class:`graphs.MotivationOperator`): the
        paper's recursion started there, or the source variant.

    Attributes
    ----------
    options : list of str
        Option ids in the evaluator's row order.
    option_of_node : dict
        Graph node -> the option id it stands for.
    start : int
        Row of the task's first step (the start of the graph's most frequent path), chosen when
        no option is motivated at all.
    """

    def __init__(self, affordances, graph, weight_levels: Mapping[str, list[float]], decay: float = 0.5,
                 unavailable: Iterable[str] = (), mvp: str = "recursion"):
        # The agent asks for the effect too: an affordance whose effect already happened is not afforded.
        self.evaluator = AffordanceEvaluator(affordances, effects=True)
        self.operator = MotivationOperator(graph, decay, active_form=mvp)
        names = self.evaluator.names
        self.options = [option_id(names[i], act) for i, act in self.evaluator.options]
        self.primitives = [act for _, act in self.evaluator.options]
        self.affordance_of = [names[i] for i, _ in self.evaluator.options]
        own = {a.name: option_id(a.name, a.action) for a in affordances}
        self.option_of_node = {node: own.get(node, node) for node in self.operator.nodes}
        self._node_of = {self.option_of_node[node]: k for node, k in self.operator.index.items()}
        self._in_graph = np.array([self._node_of.get(o, -1) for o in self.options])
        self.levels = {k: np.asarray(v, dtype=float) for k, v in weight_levels.items()}
        self.unavailable = set(unavailable)
        # The task's first step, the start of the graph's most frequent path: the choice when no
        # option is motivated at all (every m exactly zero), rather than whatever row 0 is.
        first = nominal_sequence(graph)[:1]
        start = self.option_of_node.get(first[0]) if first else None
        self.start = self.options.index(start) if start in self.options else 0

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
        """Motivation of every option (in ``options`` order) from their action probabilities;
        ``active`` is the option just executed (see :class:`graphs.MotivationOperator`)."""
        p_graph = np.zeros(len(self.operator.nodes))
        inside = self._in_graph >= 0
        # Several rows may map to one node only through a plain affordance name; keep the best.
        np.maximum.at(p_graph, self._in_graph[inside], mhat[inside])
        m_graph = self.operator(p_graph, self._node_of.get(active) if active is not None else None)
        # An option the graph does not know is motivated by its own probability alone (w = mhat).
        return np.where(inside, m_graph[np.maximum(self._in_graph, 0)], mhat * mhat)

    def most_motivated(self, m: np.ndarray) -> int:
        """Row of the highest motivation; with nothing motivated at all (every m exactly zero),
        the task's first step (``start``)."""
        return int(np.argmax(m)) if np.max(m) > 0 else self.start

    def decide(self, readings: Mapping[str, float]) -> Decision:
        options = self.evaluator.evaluate(self.evidence(readings))
        m = self.motivation(options)
        k = self.most_motivated(m)
        return Decision(self.affordance_of[k], self.primitives[k], dict(zip(self.options, options.tolist())),
                        dict(zip(self.options, m.tolist())))
