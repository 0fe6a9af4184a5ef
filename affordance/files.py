"""Affordance files: YAML (or JSON) a person can read and edit, validated on load.

Layout (``format: skilligent.affordance/1``)::

    format: skilligent.affordance/1
    name: aff03
    action: release_teabag               # the cluster's most common primitive
    actions: [release_teabag]            # states of the action node a
    action_prior: [1.0]
    cluster: {pattern: "+--+00000000", count: 34, primitives: {release_teabag: 34},
              fixed: {release_teabag: [teabag_distance]}}   # distances the demos fixed (affordance/context.py)
    variables:
      - {name: teabag_distance, kind: continuous, noise: 0.003}
      - {name: teabag_contact, kind: discrete, states: [0, 1], noise: 0.01}
      - {name: teabag_weight, kind: discrete, states: [0, 1], noise: 0.01,
         state_noise: [0.01, 0.15]}      # optional: the error rate in each state (a noisy load cell)
    structure: [[Z_teabag_distance, S_teabag_distance], ...]    # Z_j -> S_j -> Y_j <- a
    cpds:
      teabag_distance:
        pre: {mean: 0.11, std: 0.02}                       # P(Z)
        sensor: {weight: 1.0, bias: 0.0, std: 0.003}       # P(S | Z) = N(w Z + b, std^2)
        post: {release_teabag: {weight: 1.0, bias: 0.03, std: 0.004}}   # N(weight_a S + bias_a, std_a^2);
                                                           # weight may be left out (1, eq. 13)
        postcondition: {release_teabag: [0.02, 0.05]}      # interval the action leaves Y in
      teabag_contact:
        pre: [0.02, 0.98]                                  # P(Z = state)
        sensor: [[0.99, 0.01], [0.01, 0.99]]               # row z: P(S | Z = z)
        post: {release_teabag: [[0.97, 0.03], [0.95, 0.05]]}   # row s: P(Y | S = s, a)
        postcondition: {release_teabag: 0}

A cluster of several actions learned with one precondition per action, P(Z | a)
(``AffordanceLearner(precondition="per_action")``), writes it as a mapping from action to
distribution, with the edge ``[a, Z_j]`` in the structure (affordance.cpds)::

        pre: {lower_holding: [0.1, 0.9], lower_empty: [0.9, 0.1]}           # discrete
        pre: {lower_holding: {mean: 0.02, std: 0.01}, lower_empty: {mean: 0.3, std: 0.1}}   # distance

Loading checks every field and names the file and the field of the first problem; tables that do
not sum to one, non-positive standard deviations, missing nodes and unknown actions are errors.
"""
from __future__ import annotations

import os
from typing import Any

import numpy as np

from affordance.cpds import (ConditionalLinearGaussianCPD, GaussianCPD, LinearGaussianCPD, TableCPD,
                             VariableCPDs)
from affordance.model import Affordance
from affordance.structure import structure_edges
from affordance.variables import KINDS, Variable
from modelio import Fields, ModelFileError, read_mapping, write_mapping

FORMAT = "skilligent.affordance/1"


def variable_to_dict(v: Variable) -> dict[str, Any]:
    out: dict[str, Any] = {"name": v.name, "kind": v.kind}
    if v.discrete:
        out["states"] = list(v.states)
    out["noise"] = float(v.noise)
    if v.state_noise:
        out["state_noise"] = [float(r) for r in v.state_noise]
    if not v.effect:
        out["effect"] = False
    return out


def variable_from_fields(f: Fields) -> Variable:
    kind = f.string("kind", choices=KINDS)
    states = tuple(int(s) for s in f.array("states", (None,))) if kind == "discrete" else ()
    name, effect = f.string("name"), f.boolean("effect", default=True)
    noise = f.number("noise", default=0.0, nonnegative=True)
    state_noise = tuple(float(r) for r in f.array("state_noise", (None,), default=()))
    try:
        return Variable(name, kind, states, noise, effect, state_noise)
    except ValueError as exc:
        raise f.error(str(exc), None) from None


def affordance_to_dict(aff: Affordance) -> dict[str, Any]:
    cpds: dict[str, Any] = {}
    for v in aff.variables:
        c = aff.cpds[v.name]
        if v.discrete:
            pre = c.pre.values.tolist()
            cpds[v.name] = {
                "pre": dict(zip(aff.actions, pre)) if c.pre_given_action else pre,
                "sensor": c.sensor.values.tolist(),
                "post": {a: c.post.values[k].tolist() for k, a in enumerate(aff.actions)},
                "postcondition": {a: int(c.postcondition[k]) for k, a in enumerate(aff.actions)},
            }
        else:
            priors = [c.prior(k) for k in range(len(aff.actions))]
            pre = ({a: {"mean": m, "std": sd} for a, (m, sd) in zip(aff.actions, priors)} if c.pre_given_action
                   else {"mean": priors[0][0], "std": priors[0][1]})
            cpds[v.name] = {
                "pre": pre,
                "sensor": {"weight": float(c.sensor.weight), "bias": float(c.sensor.bias), "std": float(c.sensor.std)},
                "post": {a: {"weight": float(c.post.weight[k]), "bias": float(c.post.bias[k]), "std": float(c.post.std[k])}
                         for k, a in enumerate(aff.actions)},
                "postcondition": {a: [float(lo), float(hi)] for a, (lo, hi) in zip(aff.actions, c.postcondition)},
            }
    return {
        "format": FORMAT,
        "name": aff.name,
        "action": aff.action,
        "actions": list(aff.actions),
        "action_prior": aff.action_prior.values.tolist(),
        "cluster": aff.cluster,
        "variables": [variable_to_dict(v) for v in aff.variables],
        "structure": structure_edges(aff.variables, aff.given_action()),
        "cpds": cpds,
    }


def affordance_from_dict(data: Any, path: str | None = None) -> Affordance:
    top = Fields(data, path).require_format(FORMAT)
    raw_vars = top.raw("variables")
    if not isinstance(raw_vars, list) or not raw_vars:
        raise top.error("expected a non-empty list of variables", "variables")
    variables = [variable_from_fields(Fields(v, path, f"variables[{k}]")) for k, v in enumerate(raw_vars)]
    if len({v.name for v in variables}) != len(variables):
        raise top.error("variable names must be unique", "variables")
    actions_raw = top.raw("actions")
    if not (isinstance(actions_raw, list) and actions_raw and all(isinstance(a, str) for a in actions_raw)):
        raise top.error("expected a non-empty list of primitive names", "actions")
    actions = tuple(actions_raw)
    cpd_fields = top.sub("cpds")
    cpds = {}
    for v in variables:
        if not cpd_fields.has(v.name):
            raise cpd_fields.error("missing: every variable needs its CPDs (a node is missing)", v.name)
        f = cpd_fields.sub(v.name)
        cpds[v.name] = _discrete_cpds(f, v, actions) if v.discrete else _continuous_cpds(f, actions)
    expected = sorted(map(tuple, structure_edges(variables, [n for n, c in cpds.items() if c.pre_given_action])))
    given = top.raw("structure")
    edges = isinstance(given, list) and all(isinstance(e, list) and len(e) == 2 and all(isinstance(n, str) for n in e)
                                            for e in given)
    if not edges:
        raise top.error("expected a list of edges, each [parent, child]", "structure")
    if sorted(map(tuple, given)) != expected:
        have = {tuple(e) for e in given}
        missing = sorted(set(expected) - have)
        raise top.error(f"must be the edges Z_j -> S_j -> Y_j <- a of every variable (and a -> Z_j where "
                        f"pre is per action); missing {missing[:3]}"
                        if missing else "has edges the affordance structure does not allow", "structure")
    cluster = top.raw("cluster", {}) or {}
    _check_fixed(top, cluster, actions, variables)
    aff = Affordance(top.string("name"), variables, actions, TableCPD(top.array("action_prior", (len(actions),))),
                     top.string("action"), cpds, cluster)
    problems = aff.problems()
    if problems:
        field, message = problems[0]
        raise ModelFileError(message, path, field)
    return aff


def _check_fixed(top: Fields, cluster: Any, actions: tuple[str, ...], variables: list[Variable]) -> None:
    """``cluster.fixed`` (optional): action -> the distances its demonstrations fix."""
    if not isinstance(cluster, dict):
        raise top.error("expected a mapping", "cluster")
    fixed = cluster.get("fixed")
    if fixed is None:
        return
    distances = {v.name for v in variables if not v.discrete}
    ok = isinstance(fixed, dict) and all(a in actions and isinstance(names, list) and set(names) <= distances
                                         for a, names in fixed.items())
    if not ok:
        raise top.error(f"must map actions {list(actions)} to lists of distance variables", "cluster.fixed")


def _per_action(f: Fields, key: str, actions: tuple[str, ...]) -> Fields:
    sub = f.sub(key)
    for a in actions:
        if not sub.has(a):
            raise sub.error(f"missing the entry for action {a!r}", a)
    extra = [k for k in sub.data if k not in actions]
    if extra:
        raise sub.error(f"unknown action(s) {extra}; actions are {list(actions)}", None)
    return sub


def _discrete_cpds(f: Fields, v: Variable, actions: tuple[str, ...]) -> VariableCPDs:
    k = len(v.states)
    post = _per_action(f, "post", actions)
    post_values = np.stack([post.array(a, (k, k)) for a in actions])
    cond = _per_action(f, "postcondition", actions)
    targets = []
    for a in actions:
        target = cond.integer(a)
        if target not in v.states:
            raise cond.error(f"must be one of {list(v.states)}, got {target}", a)
        targets.append(target)
    if _per_action_pre(f, discrete=True):
        pre_sub = _per_action(f, "pre", actions)
        pre = np.stack([pre_sub.array(a, (k,)) for a in actions])
    else:
        pre = f.array("pre", (k,))
    return VariableCPDs(TableCPD(pre), TableCPD(f.array("sensor", (k, k))), TableCPD(post_values), targets)


def _per_action_pre(f: Fields, discrete: bool) -> bool:
    """Whether ``pre`` is given per action, P(Z | a): a mapping for a discrete variable (whose
    single P(Z) is a list), a mapping without the single Gaussian's ``mean`` for a distance (an
    action of that name is then read as the single form)."""
    raw = f.raw("pre", None)
    return isinstance(raw, dict) and (discrete or "mean" not in raw)


def _continuous_cpds(f: Fields, actions: tuple[str, ...]) -> VariableCPDs:
    sensor = f.sub("sensor")
    if _per_action_pre(f, discrete=False):
        pre_sub = _per_action(f, "pre", actions)
        prior = GaussianCPD(np.array([pre_sub.sub(a).number("mean") for a in actions]),
                            np.array([pre_sub.sub(a).number("std", positive=True) for a in actions]))
    else:
        pre = f.sub("pre")
        prior = GaussianCPD(pre.number("mean"), pre.number("std", positive=True))
    post = _per_action(f, "post", actions)
    bias = [post.sub(a).number("bias") for a in actions]
    weight = [post.sub(a).number("weight", default=1.0) for a in actions]
    std = [post.sub(a).number("std", positive=True) for a in actions]
    cond = _per_action(f, "postcondition", actions)
    intervals = []
    for a in actions:
        lo, hi = cond.array(a, (2,))
        if not lo < hi:
            raise cond.error(f"an interval needs lo < hi, got [{lo}, {hi}]", a)
        intervals.append((float(lo), float(hi)))
    return VariableCPDs(prior,
                        LinearGaussianCPD(sensor.number("weight"), sensor.number("bias"),
                                          sensor.number("std", positive=True)),
                        ConditionalLinearGaussianCPD(bias, std, weight), intervals)


def save_affordance(path: str | os.PathLike, aff: Affordance) -> None:
    """Write an affordance atomically (YAML, or JSON for a ``.json`` path)."""
    problems = aff.problems()
    if problems:
        raise ValueError(f"refusing to save an inconsistent affordance: {problems[0][0]}: {problems[0][1]}")
    write_mapping(path, affordance_to_dict(aff))


def load_affordance(path: str | os.PathLike) -> Affordance:
    """Read and validate an affordance file; errors name the file and the field."""
    return affordance_from_dict(read_mapping(path), str(path))
