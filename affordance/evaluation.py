"""Held-out evaluation of affordances (tests and benchmarks; learning never calls it)."""
from __future__ import annotations

from typing import Sequence

import numpy as np

from affordance.effects import effect_signs, pattern_string
from affordance.inference import AffordanceEvaluator
from affordance.learning import AffordanceLearner
from affordance.recognition import TransitionLikelihood
from affordance.tuples import TupleSet


def evidence_for(tuples: TupleSet, i: int, missing: Sequence[str] = (), post: bool = False) -> dict:
    """The pre-configuration (``post``: the post-configuration) of tuple ``i`` as evidence, with
    the ``missing`` variables left out."""
    X = tuples.Y if post else tuples.Z
    return {v.name: (None if v.name in missing else X[i, j]) for j, v in enumerate(tuples.variables)}


def _score(tuples: TupleSet, indices, learner: AffordanceLearner, pick) -> dict:
    """How often ``pick(i)`` -> (affordance index, action) is tuple ``i``'s own cluster (among the
    tuples whose effect pattern training saw) and its primitive.

    ``own_cluster_sibling`` and ``own_cluster_alone`` split the first figure by whether the own
    affordance has *siblings*, other affordances of the same (most common) primitive, which differ
    from it only in the sign of some variable's change (``with_sibling``: their share of the
    tuples whose cluster has an affordance).
    """
    patterns = {p: k for k, p in enumerate(learner.clustering_.patterns_)}
    actions = [a.action for a in learner.affordances_]
    has_sibling = [actions.count(a) > 1 for a in actions]
    own = prim = seen = 0
    split = {True: [0, 0], False: [0, 0]}  # has siblings -> [hits, count]
    for i in indices:
        aff, action = pick(i)
        prim += action == tuples.labels[i]
        p = pattern_string(effect_signs(tuples.Z[i:i + 1], tuples.Y[i:i + 1], learner.clustering_.bands_)[0])
        if p in patterns:
            seen += 1
            k = learner.affordance_of_cluster(patterns[p])
            own += aff == k
            if k is not None:  # a cluster too small for an affordance is a miss in neither split
                cell = split[has_sibling[k]]
                cell[0] += aff == k
                cell[1] += 1
    return {"own_cluster": own / max(seen, 1), "primitive": prim / max(len(indices), 1),
            "unseen_patterns": len(indices) - seen,
            "own_cluster_sibling": split[True][0] / max(split[True][1], 1),
            "own_cluster_alone": split[False][0] / max(split[False][1], 1),
            "with_sibling": split[True][1] / max(split[True][1] + split[False][1], 1)}


def held_out_top1(tuples: TupleSet, indices, learner: AffordanceLearner, missing: Sequence[str] = (),
                  evaluator: AffordanceEvaluator | None = None) -> dict:
    """How often the best affordance for a held-out tuple's pre-configuration is its own cluster
    (``own_cluster``, among tuples whose effect pattern was seen in training) and executes its
    primitive (``primitive``)."""
    # The query the agent asks: postcondition and effect (see affordance/inference.py).
    evaluator = evaluator or AffordanceEvaluator(learner.affordances_, effects=True)

    def pick(i):
        best, acts = evaluator.per_affordance(evaluator.log_evaluate(evidence_for(tuples, i, missing)))
        k = int(np.argmax(best))
        return k, acts[k]

    return _score(tuples, indices, learner, pick)


def held_out_recognition(tuples: TupleSet, indices, learner: AffordanceLearner, missing: Sequence[str] = (),
                         likelihood: TransitionLikelihood | None = None) -> dict:
    """How often the option of highest likelihood p(Y | Z, a) for a held-out tuple's observed
    pre- and post-configuration (both with the ``missing`` variables left out) is its own cluster
    (``own_cluster``, among tuples whose pattern training saw) and its primitive (``primitive``):
    labelling recorded segments, the question :mod:`affordance.recognition` answers."""
    likelihood = likelihood or TransitionLikelihood(learner.affordances_)

    def pick(i):
        ll = likelihood.log_likelihood(evidence_for(tuples, i, missing), evidence_for(tuples, i, missing, post=True))
        return likelihood.options[int(np.argmax(ll))]

    return _score(tuples, indices, learner, pick)


def precondition_ceiling(tuples: TupleSet, train, test, learner: AffordanceLearner, missing: Sequence[str] = (),
                         seed: int = 0) -> dict:
    """How well *any* rule that sees only a held-out tuple's pre-configuration can name its own
    cluster: a random forest trained on the training tuples' readings (the ``missing`` variables
    left out) to predict their affordance, scored like :func:`held_out_top1`.

    An estimate of the ceiling of every query on Z alone, the action probability included: where
    two clusters start from the same situations (siblings of one primitive, or steps whose
    preconditions overlap), no function of Z separates them, and the forest is a strong learner of
    whatever does separate them. ``learner`` must be fitted on ``tuples.subset(train)``.
    """
    from sklearn.ensemble import RandomForestClassifier

    cols = [j for j, v in enumerate(tuples.variables) if v.name not in missing]
    target = np.array([learner.affordance_of_cluster(k) for k in learner.clustering_.labels_], dtype=object)
    fit = np.flatnonzero(target != None)  # noqa: E711  (tuples of clusters with an affordance)
    forest = RandomForestClassifier(n_estimators=300, random_state=seed, n_jobs=1)
    forest.fit(tuples.Z[np.asarray(train)[fit]][:, cols], target[fit].astype(int))
    predicted = dict(zip(test, forest.predict(tuples.Z[np.asarray(test)][:, cols])))

    def pick(i):
        k = int(predicted[i])
        return k, learner.affordances_[k].action

    return _score(tuples, test, learner, pick)
