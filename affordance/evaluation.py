"""Held-out evaluation of affordances (tests and benchmarks; learning never calls it)."""
from __future__ import annotations

from typing import Sequence

import numpy as np

from affordance.effects import effect_signs, pattern_string
from affordance.inference import AffordanceEvaluator
from affordance.learning import AffordanceLearner
from affordance.tuples import TupleSet


def evidence_for(tuples: TupleSet, i: int, missing: Sequence[str] = ()) -> dict:
    """The pre-configuration of tuple ``i`` as evidence, with the ``missing`` variables left out."""
    return {v.name: (None if v.name in missing else tuples.Z[i, j]) for j, v in enumerate(tuples.variables)}


def held_out_top1(tuples: TupleSet, indices, learner: AffordanceLearner, missing: Sequence[str] = (),
                  evaluator: AffordanceEvaluator | None = None) -> dict:
    """How often the best affordance for a held-out tuple's pre-configuration is its own cluster
    (``own_cluster``, among tuples whose effect pattern was seen in training) and executes its
    primitive (``primitive``)."""
    # The query the agent asks: postcondition and effect (see affordance/inference.py).
    evaluator = evaluator or AffordanceEvaluator(learner.affordances_, effects=True)
    patterns = {p: k for k, p in enumerate(learner.clustering_.patterns_)}
    own = prim = seen = 0
    for i in indices:
        best, acts = evaluator.per_affordance(evaluator.log_evaluate(evidence_for(tuples, i, missing)))
        k = int(np.argmax(best))
        prim += acts[k] == tuples.labels[i]
        p = pattern_string(effect_signs(tuples.Z[i:i + 1], tuples.Y[i:i + 1], learner.clustering_.bands_)[0])
        if p in patterns:
            seen += 1
            own += k == learner.affordance_of_cluster(patterns[p])
    return {"own_cluster": own / max(seen, 1), "primitive": prim / max(len(indices), 1),
            "unseen_patterns": len(indices) - seen}
