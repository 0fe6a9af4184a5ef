"""The agent's query also requires the affordance's effect (affordance/inference.py, effects=True)."""
import numpy as np

from affordance.inference import AffordanceEvaluator
from affordance.learning import AffordanceLearner
from affordance.synthetic import tea_service_tuples


def _grasp():
    tuples, _ = tea_service_tuples(4, 3, seed=1)
    learner = AffordanceLearner().fit(tuples)
    j = [v.name for v in tuples.variables].index("teabag_contact")
    for aff in learner.affordances_:
        if aff.cluster["pattern"][j] == "+" and aff.action == "grasp_teabag":
            members = [i for i, lab in enumerate(tuples.labels) if lab == "grasp_teabag"]
            return tuples, aff, members[0], j
    raise AssertionError("no grasp affordance")


def test_an_effect_already_done_is_not_afforded():
    tuples, aff, i, j = _grasp()
    evidence = {v.name: float(tuples.Z[i, k]) for k, v in enumerate(tuples.variables)}
    plain, effect = AffordanceEvaluator([aff]), AffordanceEvaluator([aff], effects=True)
    before = effect.evaluate(evidence)[aff.action_index]
    assert before > 0.05
    evidence["teabag_contact"] = 1  # already holding it: "contact becomes 1" cannot happen
    assert effect.evaluate(evidence)[aff.action_index] < 0.05 * before
    # the postcondition alone (the plain query) cannot tell
    assert plain.evaluate(evidence)[aff.action_index] > effect.evaluate(evidence)[aff.action_index]


def test_effect_condition_matches_enumeration_on_a_discrete_variable():
    tuples, aff, i, j = _grasp()
    var = aff.variables[j]
    c = aff.cpds[var.name]
    a = aff.action_index
    y = var.states.index(c.postcondition[a])
    ev = AffordanceEvaluator([aff], effects=True)
    for z in range(len(var.states)):
        P = ev.variable_probabilities({var.name: var.states[z]})[a, j]
        want = sum(c.sensor.values[z, s] * c.post.values[a][s, y] * (y > s) for s in range(len(var.states)))
        assert np.isclose(P, want, atol=1e-12)
