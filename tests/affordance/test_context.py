"""Which distances an action's demonstrations fix (affordance/context.py)."""
import numpy as np
import pytest

from affordance.context import fixed_distances
from affordance.files import affordance_from_dict, affordance_to_dict
from affordance.learning import AffordanceLearner
from affordance.magnitudes import largest_group_edge
from affordance.tuples import TupleSet
from affordance.variables import Variable
from modelio import ModelFileError

NAMES = [f"r{k}_distance" for k in range(8)]


def _tuples(seed=0, n=40):
    """'grasp' leaves every distance where the placement had it; 'put' sets the first four to 2 cm."""
    rng = np.random.default_rng(seed)
    variables = [Variable("contact", "discrete", (0, 1), noise=0.01)] + [
        Variable(name, "continuous", noise=1e-3, effect=False) for name in NAMES]
    place = rng.uniform(0.1, 0.4, (n, 8))
    Z = np.vstack([np.column_stack([np.zeros(n), place]), np.column_stack([np.ones(n), place])])
    put = place.copy()
    put[:, :4] = 0.02 + rng.normal(0, 2e-3, (n, 4))
    Y = np.vstack([np.column_stack([np.ones(n), place + rng.normal(0, 1e-3, (n, 8))]),
                   np.column_stack([np.zeros(n), put])])
    return TupleSet(variables, Z, Y, ["grasp"] * n + ["put"] * n)


def test_an_action_fixes_the_distances_it_sets_the_same_way_every_time():
    tuples = _tuples()
    learner = AffordanceLearner().fit(tuples)
    by_action = {aff.action: aff for aff in learner.affordances_}
    assert by_action["grasp"].cluster["fixed"] == {"grasp": []}
    assert by_action["put"].cluster["fixed"] == {"put": NAMES[:4]}
    # One cluster alone gives no second group of spreads: nothing is fixed.
    grasp = np.arange(40)
    assert fixed_distances(tuples.subset(grasp), [grasp]) == [{"grasp": []}]


def test_the_large_groups_edge_is_not_dragged_by_a_tail_of_tiny_spreads():
    # Like the tea-service spreads: a fifth of them a hand holding an object (thousandths), the fixed
    # relations at a few percent, the placement-set ones at tens of percent, the two overlapping.
    rng = np.random.default_rng(3)
    small, large = 10 ** rng.normal(-1.25, 0.12, 150), 10 ** rng.normal(-0.45, 0.2, 300)
    tail = 10 ** rng.normal(-2.4, 0.3, 120)
    edge = largest_group_edge(np.concatenate([small, large, tail]))
    assert np.mean(small < edge) > 0.9 and np.mean(large > edge) > 0.9 and np.all(tail < edge)
    assert largest_group_edge(10 ** rng.normal(-1, 0.2, 100)) is None  # one group
    assert largest_group_edge([0.1, 0.5]) is None  # too few


def test_fixed_is_validated_on_load():
    aff = AffordanceLearner().fit(_tuples()).affordances_[0]
    data = affordance_to_dict(aff)
    assert affordance_from_dict(data).cluster["fixed"] == aff.cluster["fixed"]
    for bad in ({"nope": []}, {aff.action: ["contact"]}, {aff.action: "r0_distance"}):
        with pytest.raises(ModelFileError, match="cluster.fixed"):
            affordance_from_dict({**data, "cluster": {**data["cluster"], "fixed": bad}})
