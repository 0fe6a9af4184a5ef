"""A cluster that pools several actions can keep one precondition per action, P(Z | a)
(``AffordanceLearner(precondition="per_action")``, affordance.cpds).

The small lowering of the hand is one effect whether it holds the kettle or nothing; the two
primitives start from different situations. With the contact reading missing, each action's answer
must be priced by the situations that action started from, not by the mixture of both.
"""
import numpy as np
import pytest
import yaml

from affordance.files import affordance_from_dict, affordance_to_dict
from affordance.inference import AffordanceEvaluator
from affordance.learning import AffordanceLearner
from affordance.recognition import TransitionLikelihood
from affordance.tuples import TupleSet
from affordance.variables import Variable
from modelio import ModelFileError

VARIABLES = [Variable("kettle_contact", "discrete", (0, 1), noise=0.01),
             Variable("kettle_distance", "continuous", noise=1e-3)]


def _pooled(n_held: int = 30, n_empty: int = 10, seed: int = 0) -> TupleSet:
    """'lower_held' keeps the kettle in the hand (contact 1, 2 cm); 'lower_empty' keeps it away
    (contact 0, 30 cm); both lower the hand 1 cm: one effect, '00' on both variables."""
    rng = np.random.default_rng(seed)
    held = np.column_stack([np.ones(n_held), 0.02 + rng.normal(0, 2e-3, n_held)])
    empty = np.column_stack([np.zeros(n_empty), 0.30 + rng.normal(0, 2e-2, n_empty)])
    Z = np.vstack([held, empty])
    Y = Z + np.column_stack([np.zeros(len(Z)), rng.normal(0, 5e-4, len(Z))])
    return TupleSet(VARIABLES, Z, Y, ["lower_held"] * n_held + ["lower_empty"] * n_empty)


@pytest.fixture(scope="module")
def pooled():
    tuples = _pooled()
    return tuples, AffordanceLearner(precondition="per_action").learn_cluster(tuples, "aff00", {"pattern": "00"})


def test_each_action_has_the_precondition_of_its_own_starts(pooled):
    tuples, aff = pooled
    assert aff.actions == ("lower_empty", "lower_held")
    c = aff.cpds["kettle_contact"]
    assert c.pre_given_action and c.pre.values.shape == (2, 2)
    # Laplace-smoothed counts of each action's own tuples: 10 empty starts, 30 held ones.
    assert np.allclose(c.prior(0), [11 / 12, 1 / 12]) and np.allclose(c.prior(1), [1 / 32, 31 / 32])
    d = aff.cpds["kettle_distance"]
    held = tuples.Z[np.array(tuples.labels) == "lower_held", 1]
    assert d.prior(1) == pytest.approx((held.mean(), held.std(ddof=1)))
    assert d.prior(0)[0] == pytest.approx(0.30, abs=0.02)
    assert ("a", "Z_kettle_contact") in aff.structure().edges()


def test_a_missing_reading_is_priced_by_the_actions_own_starts(pooled):
    _, aff = pooled
    P = AffordanceEvaluator([aff]).variable_probabilities({"kettle_distance": 0.02, "kettle_contact": None})
    held = aff.actions.index("lower_held")
    # The pooled prior would give P(contact = 1) = 31/42 = 0.74 for keeping the kettle held.
    assert P[held, 0] > 0.9
    # The same with the cluster's pooled prior: the answer the per-action prior replaces.
    pooled_prior = aff.action_prior.values @ aff.cpds["kettle_contact"].pre.values
    assert pooled_prior[1] < 0.8
    # Observed, the answer does not depend on the prior at all.
    seen = AffordanceEvaluator([aff]).variable_probabilities({"kettle_distance": 0.02, "kettle_contact": 1})
    assert seen[held, 0] > 0.95


def test_the_default_and_a_single_action_cluster_keep_the_papers_root_prior():
    tuples = _pooled()
    held = TupleSet(VARIABLES, tuples.Z[:30], tuples.Y[:30], tuples.labels[:30])
    for aff in (AffordanceLearner(precondition="per_action").learn_cluster(held, "aff01", {"pattern": "00"}),
                AffordanceLearner().learn_cluster(tuples, "aff00", {"pattern": "00"})):
        assert not any(c.pre_given_action for c in aff.cpds.values())
        assert ("a", "Z_kettle_contact") not in aff.structure().edges()
        assert isinstance(affordance_to_dict(aff)["cpds"]["kettle_contact"]["pre"], list)
    with pytest.raises(ValueError, match="precondition"):
        AffordanceLearner(precondition="mixed").fit(tuples)


def test_the_file_round_trips_and_names_a_bad_per_action_precondition(pooled, tmp_path):
    tuples, aff = pooled
    data = affordance_to_dict(aff)
    assert set(data["cpds"]["kettle_contact"]["pre"]) == set(aff.actions)
    assert ["a", "Z_kettle_distance"] in data["structure"]
    back = affordance_from_dict(yaml.safe_load(yaml.safe_dump(data)))
    ev = {"kettle_distance": None, "kettle_contact": None}
    assert np.array_equal(AffordanceEvaluator([back]).variable_probabilities(ev),
                          AffordanceEvaluator([aff]).variable_probabilities(ev))
    assert np.array_equal(TransitionLikelihood([back]).log_likelihood(ev, {"kettle_distance": 0.02, "kettle_contact": 1}),
                          TransitionLikelihood([aff]).log_likelihood(ev, {"kettle_distance": 0.02, "kettle_contact": 1}))
    missing = yaml.safe_load(yaml.safe_dump(data))
    del missing["cpds"]["kettle_contact"]["pre"]["lower_held"]
    with pytest.raises(ModelFileError, match="lower_held") as info:
        affordance_from_dict(missing, "aff00.yaml")
    assert info.value.field == "cpds.kettle_contact.pre.lower_held"
    bad = yaml.safe_load(yaml.safe_dump(data))
    bad["cpds"]["kettle_distance"]["pre"]["lower_empty"]["std"] = 0.0
    with pytest.raises(ModelFileError) as info:
        affordance_from_dict(bad, "aff00.yaml")
    assert info.value.field == "cpds.kettle_distance.pre.lower_empty.std"
    # Per-action preconditions without the a -> Z edges are a structure error.
    flat = yaml.safe_load(yaml.safe_dump(data))
    flat["structure"] = [e for e in flat["structure"] if e[1] != "Z_kettle_contact"]
    with pytest.raises(ModelFileError) as info:
        affordance_from_dict(flat, "aff00.yaml")
    assert info.value.field == "structure"
