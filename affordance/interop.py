"""Exports to other tools: pgmpy networks, XMLBIF, DOT (pgmpy and pydot are imported lazily).

* :func:`to_pgmpy_discrete` - the discrete view of an affordance (the action node and every
  discrete variable's Z -> S -> Y chain) as a pgmpy ``DiscreteBayesianNetwork``.
* :func:`write_xmlbif` - that network as an XMLBIF file (pgmpy's reliable format; its UAI writer
  cannot reread its own files).
* :func:`to_pgmpy_linear_gaussian` - the continuous chains with the action fixed, as a pgmpy
  ``LinearGaussianBayesianNetwork`` (used to check exactness against pgmpy).
* :func:`to_dot` - the whole structure as DOT text via pydot, hidden sensor nodes dashed.
"""
from __future__ import annotations

import os
import warnings

import numpy as np

from affordance.model import Affordance
from affordance.structure import ACTION, node_name
from modelio import atomic_write_text


def _quiet_pgmpy():
    warnings.filterwarnings("ignore", category=FutureWarning, module="pgmpy")


def to_pgmpy_discrete(aff: Affordance):
    """The discrete part of ``aff`` as a pgmpy DiscreteBayesianNetwork with TabularCPDs."""
    _quiet_pgmpy()
    from pgmpy.factors.discrete import TabularCPD
    from pgmpy.models import DiscreteBayesianNetwork

    edges, cpds = [], []
    n_a = len(aff.actions)
    cpds.append(TabularCPD(ACTION, n_a, aff.action_prior.values.reshape(n_a, 1),
                           state_names={ACTION: list(aff.actions)}))
    for v in aff.variables:
        if not v.discrete:
            continue
        c = aff.cpds[v.name]
        z, s, y = (node_name(r, v.name) for r in ("pre", "sensor", "post"))
        k = len(v.states)
        names = {n: list(v.states) for n in (z, s, y)}
        edges += [(z, s), (s, y), (ACTION, y)]
        if c.pre_given_action:  # P(Z | a): columns run over the action's states
            edges.append((ACTION, z))
            cpds.append(TabularCPD(z, k, c.pre.values.T, evidence=[ACTION], evidence_card=[n_a],
                                   state_names={z: names[z], ACTION: list(aff.actions)}))
        else:
            cpds.append(TabularCPD(z, k, c.pre.values.reshape(k, 1), state_names={z: names[z]}))
        # pgmpy columns run over parent states; our rows are the conditioning states.
        cpds.append(TabularCPD(s, k, c.sensor.values.T, evidence=[z], evidence_card=[k],
                               state_names={s: names[s], z: names[z]}))
        # values[y, (s, a)] with the last evidence varying fastest: evidence order [s, a].
        table = np.transpose(c.post.values, (2, 1, 0)).reshape(k, k * n_a)
        cpds.append(TabularCPD(y, k, table, evidence=[s, ACTION], evidence_card=[k, n_a],
                               state_names={y: names[y], s: names[s], ACTION: list(aff.actions)}))
    model = DiscreteBayesianNetwork(edges)
    model.add_node(ACTION)
    model.add_cpds(*cpds)
    model.check_model()
    return model


def write_xmlbif(path: str | os.PathLike, aff: Affordance) -> None:
    """Write the discrete view as XMLBIF, atomically."""
    _quiet_pgmpy()
    from pgmpy.readwrite import XMLBIFWriter

    text = str(XMLBIFWriter(to_pgmpy_discrete(aff)))
    atomic_write_text(path, text)


def to_pgmpy_linear_gaussian(aff: Affordance, action: str | None = None):
    """The continuous chains Z -> S -> Y for one action as a pgmpy LinearGaussianBayesianNetwork."""
    _quiet_pgmpy()
    from pgmpy.factors.continuous import LinearGaussianCPD
    from pgmpy.models import LinearGaussianBayesianNetwork

    a = aff.actions.index(aff.action if action is None else action)
    edges, cpds = [], []
    for v in aff.variables:
        if v.discrete:
            continue
        c = aff.cpds[v.name]
        z, s, y = (node_name(r, v.name) for r in ("pre", "sensor", "post"))
        edges += [(z, s), (s, y)]
        mean, std = c.prior(a)
        cpds.append(LinearGaussianCPD(z, [mean], std))
        cpds.append(LinearGaussianCPD(s, [c.sensor.bias, c.sensor.weight], c.sensor.std, [z]))
        cpds.append(LinearGaussianCPD(y, [c.post.bias[a], c.post.weight[a]], c.post.std[a], [s]))
    model = LinearGaussianBayesianNetwork(edges)
    model.add_cpds(*cpds)
    return model


def to_dot(aff: Affordance) -> str:
    """The structure as DOT text (pydot); hidden sensor nodes are dashed, continuous ones boxes."""
    import pydot

    g = pydot.Dot(aff.name, graph_type="digraph", rankdir="LR")
    structure = aff.structure()
    for node, data in structure.nodes(data=True):
        attrs = {"shape": "box" if data["kind"] == "continuous" else "ellipse"}
        if data["hidden"]:
            attrs["style"] = "dashed"
        g.add_node(pydot.Node(f'"{node}"', **attrs))
    for u, v in structure.edges():
        g.add_edge(pydot.Edge(f'"{u}"', f'"{v}"'))
    return g.to_string()
