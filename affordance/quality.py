"""How good the learned affordances are on tuples they were not learned from: three criteria.

- **Calibration** of the action probability P(effect | Z, a) (what the agent asks,
  :class:`affordance.inference.AffordanceEvaluator` with ``effects=True``): for every held-out
  tuple and every option of the tuple's primitive, the predicted probability against whether the
  tuple's post-configuration met that option's postcondition and effect; a reliability diagram
  and the expected calibration error (the bins' gaps weighted by their counts). Beside it, the
  same after the isotonic map the learning pipeline fits out of fold on the training tuples
  (:mod:`affordance.calibration`, :func:`recalibrated`).
- **Hidden sensor nodes**: with every discrete reading (contact, weight) removed from the
  pre-configuration, the option that best explains the transition is found from the rest
  (:class:`affordance.recognition.TransitionLikelihood`), and each removed reading's hidden node is
  inferred from what the action left, P(S | Y, a) ∝ P(S | a) P(Y | S, a) with P(S | a) = sum_z P(z | a) P(S | z);
  its most probable state against the state the sensor actually read.
- **Effect prediction**: the effect pattern of the most probable option of the tuple's primitive
  given Z, against the observed pattern; beside a baseline that predicts, for every tuple of a
  primitive, that primitive's most common training pattern.
"""
from __future__ import annotations

from collections import Counter
from typing import Sequence

import numpy as np

from affordance.calibration import ProbabilityCalibration, recording_folds
from affordance.effects import effect_signs, pattern_signs, pattern_string
from affordance.evaluation import evidence_for
from affordance.inference import AffordanceEvaluator
from affordance.model import Affordance
from affordance.recognition import TransitionLikelihood
from affordance.tuples import TupleSet


def meets(aff: Affordance, action: str, z: np.ndarray, y: np.ndarray) -> bool:
    """Whether a transition z -> y, shape (n_variables,) each, ended in ``action``'s postcondition
    with the affordance's effect (the event whose probability the agent's query gives)."""
    a = aff.actions.index(action)
    pattern = aff.cluster.get("pattern")
    signs = pattern_signs(pattern) if pattern else None
    bands = np.asarray(aff.cluster.get("bands", [0.0] * len(aff.variables)), dtype=float)
    observed = effect_signs(z[None], y[None], bands)[0]
    for j, v in enumerate(aff.variables):
        post = aff.cpds[v.name].postcondition[a]
        if v.discrete:
            if int(y[j]) != int(post):
                return False
        elif not post[0] <= y[j] <= post[1]:
            return False
        if signs is not None and np.isfinite(bands[j]) and observed[j] != signs[j]:
            return False
    return True


def _rows_of(options, action: str) -> list[int]:
    """The rows of the options (affordance, action) whose action is ``action``: a tuple's siblings."""
    return [row for row, (_, a) in enumerate(options) if a == action]


def precondition_log_density(aff: Affordance, z: np.ndarray, action: str | None = None) -> float:
    """log P(Z = z | cluster, a) under the affordance's precondition priors (every variable's
    P(Z | a), or its P(Z) where that does not depend on the action; a: the affordance's own by default)."""
    a = aff.actions.index(aff.action if action is None else action)
    out = 0.0
    for j, v in enumerate(aff.variables):
        prior = aff.cpds[v.name].prior(a)
        if v.discrete:
            out += float(np.log(max(prior[v.states.index(int(z[j]))], np.finfo(float).tiny)))
        else:
            mean, std = prior
            out += float(-0.5 * ((z[j] - mean) / std) ** 2 - np.log(std) - 0.5 * np.log(2 * np.pi))
    return out


def predictions(affordances: Sequence[Affordance], tuples: TupleSet, indices,
                mixture: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """P(effect | Z, a) of every option of each tuple's primitive, and whether the tuple met it.
    ``mixture``: the candidate that weighs each option by P(cluster | Z, a) among the options of
    its primitive, proportional to the cluster's count times P(Z | cluster) (docs/design.md)."""
    ev = AffordanceEvaluator(affordances, effects=True)
    p, hit = [], []
    for i in indices:
        mhat = ev.evaluate(evidence_for(tuples, i))
        rows = _rows_of(ev.options, tuples.labels[i])
        weight = np.ones(len(rows))
        if mixture and rows:
            log_w = np.array([np.log(affordances[ev.options[r][0]].cluster.get("count", 1)) +
                              precondition_log_density(affordances[ev.options[r][0]], tuples.Z[i], ev.options[r][1])
                              for r in rows])
            weight = np.exp(log_w - log_w.max())
            weight /= weight.sum()
        for row, w in zip(rows, weight):
            k, action = ev.options[row]
            p.append(w * mhat[row])
            hit.append(meets(affordances[k], action, tuples.Z[i], tuples.Y[i]))
    return np.asarray(p, dtype=float), np.asarray(hit, dtype=float)


def reliability(p: np.ndarray, hit: np.ndarray, bins: int = 10) -> dict:
    """Reliability diagram and expected calibration error of probabilities ``p`` against outcomes."""
    edges = np.linspace(0.0, 1.0, bins + 1)
    which = np.clip(np.digitize(p, edges[1:-1]), 0, bins - 1)
    diagram, ece = [], 0.0
    for b in range(bins):
        inside = which == b
        if inside.any():
            mean_p, freq = float(p[inside].mean()), float(hit[inside].mean())
            ece += inside.sum() / len(p) * abs(mean_p - freq)
            diagram.append({"bin": [round(edges[b], 2), round(edges[b + 1], 2)], "count": int(inside.sum()),
                            "predicted": round(mean_p, 4), "observed": round(freq, 4)})
    return {"pairs": int(len(p)), "ece": round(float(ece), 4), "diagram": diagram,
            "base_rate": round(float(hit.mean()), 4) if len(hit) else 0.0}


def calibration(affordances: Sequence[Affordance], tuples: TupleSet, indices, bins: int = 10,
                mixture: bool = False) -> dict:
    """Reliability diagram and expected calibration error of P(effect | Z, a) on ``indices``."""
    return reliability(*predictions(affordances, tuples, indices, mixture), bins)


def out_of_fold_predictions(learn, tuples: TupleSet, indices, groups) -> tuple[np.ndarray, np.ndarray]:
    """P(effect | Z, a) of every option of each tuple's primitive, each group of ``indices``
    predicted by affordances learned from the other groups, and whether the tuple met it.
    ``learn(TupleSet) -> affordances`` (none: that group is left out); ``groups`` gives each of
    ``indices`` its group."""
    indices, groups = np.asarray(indices), np.asarray(groups)
    p, hit = [np.zeros(0)], [np.zeros(0)]
    if len(np.unique(groups)) < 2:
        return p[0], hit[0]
    for g in np.unique(groups):
        affordances = learn(tuples.subset(indices[groups != g]))
        if not affordances:
            continue
        pg, hg = predictions(affordances, tuples, indices[groups == g])
        p.append(pg)
        hit.append(hg)
    return np.concatenate(p), np.concatenate(hit)


def fitted_calibration(learn, tuples: TupleSet, indices, recording, folds: int = 5) -> ProbabilityCalibration:
    """The calibration map fitted as the learning pipeline fits it: the tuples ``indices`` in folds of
    consecutive recordings (``recording`` gives each its recording's index), each fold predicted by
    affordances learned from the others."""
    groups = recording_folds(recording, folds)
    p, met = out_of_fold_predictions(learn, tuples, indices, groups)
    return ProbabilityCalibration().fit(p, met, folds=len(np.unique(groups)))


def recalibrated(affordances: Sequence[Affordance], calibration: ProbabilityCalibration, tuples: TupleSet,
                 test, bins: int = 10) -> dict:
    """The calibration of P(effect | Z, a) on ``test`` after ``calibration``'s map (fitted, as the
    learning pipeline fits it, to out-of-fold predictions on the training tuples)."""
    p, hit = predictions(affordances, tuples, test)
    out = reliability(calibration.transform(p), hit, bins)
    out["fold_pairs"] = int(calibration.pairs_)
    return out


def hidden_nodes(affordances: Sequence[Affordance], tuples: TupleSet, indices) -> dict:
    """Per discrete variable: how often the most probable state of its hidden node, inferred with
    every discrete pre-reading removed, is the state the sensor read."""
    lik = TransitionLikelihood(affordances)
    removed = [j for j, v in enumerate(tuples.variables) if v.discrete]
    right = Counter()
    total = Counter()
    for i in indices:
        pre = evidence_for(tuples, i, [tuples.variables[j].name for j in removed])
        ll = lik.log_likelihood(pre, evidence_for(tuples, i, post=True))
        rows = _rows_of(lik.options, tuples.labels[i])
        if not rows:
            continue
        k, action = lik.options[max(rows, key=lambda r: ll[r])]
        aff = affordances[k]
        a = aff.actions.index(action)
        for j in removed:
            v = tuples.variables[j]
            c = aff.cpds[v.name]
            y = v.states.index(int(tuples.Y[i, j]))
            posterior = (c.prior(a) @ c.sensor.values) * c.post.values[a][:, y]
            right[v.name] += int(v.states[int(np.argmax(posterior))] == int(tuples.Z[i, j]))
            total[v.name] += 1
    return {n: {"tuples": total[n], "accuracy": round(right[n] / total[n], 4)} for n in total}


def effect_prediction(affordances: Sequence[Affordance], tuples: TupleSet, indices, train, bands) -> dict:
    """Accuracy of the most probable option's effect pattern given Z, beside the per-primitive
    majority pattern of the training tuples ``train``; ``bands`` are the clustering's dead bands."""
    ev = AffordanceEvaluator(affordances, effects=True)
    observed = [pattern_string(s) for s in effect_signs(tuples.Z, tuples.Y, np.asarray(bands, dtype=float))]
    majority = {}
    for label in set(tuples.labels[t] for t in train):
        majority[label] = Counter(observed[t] for t in train if tuples.labels[t] == label).most_common(1)[0][0]
    right = base = n = 0
    for i in indices:
        rows = _rows_of(ev.options, tuples.labels[i])
        if not rows:
            continue
        mhat = ev.evaluate(evidence_for(tuples, i))
        best = max(rows, key=lambda r: mhat[r])
        right += int(affordances[ev.options[best][0]].cluster.get("pattern") == observed[i])
        base += int(majority.get(tuples.labels[i]) == observed[i])
        n += 1
    return {"tuples": n, "accuracy": round(right / max(n, 1), 4), "majority_baseline": round(base / max(n, 1), 4)}
