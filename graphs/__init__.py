"""Motivation graphs over affordances and motivation value propagation (paper stages 5-6).

Plain functions over networkx DiGraphs, data in node and edge attributes:
``learn_motivation_graph`` builds the graph from sequences of affordance ids, ``motivation_values``
propagates action probabilities along it, and ``graphs.files`` reads and writes GraphML, YAML and DOT.
"""
from graphs.motivation import learn_motivation_graph, nominal_sequence
from graphs.mvp import MotivationOperator, motivation_values

__all__ = ["learn_motivation_graph", "nominal_sequence", "motivation_values", "MotivationOperator"]
