import networkx as nx
import numpy as np
import pytest

from affordance.learning import AffordanceLearner
from affordance.synthetic import tea_service_tuples
from graphs import learn_motivation_graph
from skilligent.decision import Decider


@pytest.fixture(scope="module")
def setup():
    tuples, config = tea_service_tuples(4, 3, seed=1)
    learner = AffordanceLearner().fit(tuples)
    of = {k: learner.affordances_[i].name for i, k in enumerate(learner.clusters_)}
    ids = [of.get(int(c)) for c in learner.clustering_.labels_]
    sequences = [[i for i in ids[k:k + 14] if i is not None] for k in range(0, len(ids), 14)]
    graph = learn_motivation_graph(sequences)
    return tuples, learner, graph


def readings(tuples, i):
    return {v.name: float(tuples.Z[i, j]) for j, v in enumerate(tuples.variables)}


def test_first_step_is_chosen_at_the_start(setup):
    tuples, learner, graph = setup
    decider = Decider(learner.affordances_, graph, {})
    decision = decider.decide(readings(tuples, 0))  # the first tuple is the start of a service
    assert decision.primitive == "approach_teabag"
    assert 0 <= decision.mhat[decision.option] <= 1


def test_cutting_an_edge_changes_the_motivation(setup):
    tuples, learner, graph = setup
    i = tuples.labels.index("grasp_teabag")
    before = Decider(learner.affordances_, graph, {}).decide(readings(tuples, i))
    cut = nx.DiGraph(graph)
    node = before.affordance if before.affordance in cut else before.option
    cut.remove_edges_from(list(cut.in_edges(node)))
    after = Decider(learner.affordances_, cut, {}).decide(readings(tuples, i))
    assert after.motivation[before.option] < before.motivation[before.option]


def test_unavailable_sensors_become_missing_and_weights_levels(setup):
    tuples, learner, graph = setup
    decider = Decider(learner.affordances_, graph, {"kettle_weight": [0.1, 0.45]}, unavailable=["cup_contact"])
    ev = decider.evidence({"cup_contact": 1, "kettle_weight": 0.6, "teabag_distance": float("nan")})
    assert ev == {"cup_contact": None, "kettle_weight": 2, "teabag_distance": None}
    assert np.isfinite(list(decider.decide({}).motivation.values())).all()


def test_with_nothing_motivated_the_choice_is_the_task_s_first_step(setup, monkeypatch):
    tuples, learner, graph = setup
    decider = Decider(learner.affordances_, graph, {})
    first = graph.graph["nominal"][0]
    assert decider.options[decider.start] == decider.option_of_node[first]
    # Move the first step off row 0, so that argmax over zeros would pick something else.
    reordered = Decider(learner.affordances_[::-1], graph, {})
    assert reordered.start != 0
    monkeypatch.setattr(reordered, "motivation", lambda mhat, active=None: np.zeros(len(mhat)))
    assert reordered.decide(readings(tuples, 5)).option == reordered.options[reordered.start]
