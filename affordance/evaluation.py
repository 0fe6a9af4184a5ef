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
    tuples whose effect pattern training saw) and its primitive."""
    patterns = {p: k for k, p in enumerate(learner.clustering_.patterns_)}
    own = prim = seen = 0
    for i in indices:
        aff, action = pick(i)
        prim += action == tuples.labels[i]
        p = pattern_string(effect_signs(tuples.Z[i:i + 1], tuples.Y[i:i + 1], learner.clustering_.bands_)[0])
        if p in patterns:
            seen += 1
            own += aff == learner.affordance_of_cluster(patterns[p])
    return {"own_cluster": own / max(seen, 1), "primitive": prim / max(len(indices), 1),
            "unseen_patterns": len(indices) - seen}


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
