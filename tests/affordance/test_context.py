"""Which distances an action's demonstrations fix (affordance/context.py)."""
import numpy as np
import pytest

from affordance.context import fixed_distances
from affordance.files import affordance_from_dict, affordance_to_dict
from affordance.learning import AffordanceLearner
from affordance.magnitudes import log_two_means_split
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


def test_the_two_means_split_ignores_a_tail_of_tiny_spreads():
    rng = np.random.default_rng(3)
    small, large = 10 ** rng.normal(-1.3, 0.15, 60), 10 ** rng.normal(-0.4, 0.2, 200)
    tail = 10 ** rng.uniform(-4, -2, 12)  # one-placement actions
    split = log_two_means_split(np.concatenate([small, large, tail]))
    assert small.max() * 0.5 < split < large.min() * 2 and split > 0.03
    assert log_two_means_split(10 ** rng.normal(-1, 0.2, 100)) is None  # one group
    assert log_two_means_split([0.1, 0.5]) is None  # too few


def test_fixed_is_validated_on_load():
    aff = AffordanceLearner().fit(_tuples()).affordances_[0]
    data = affordance_to_dict(aff)
    assert affordance_from_dict(data).cluster["fixed"] == aff.cluster["fixed"]
    for bad in ({"nope": []}, {aff.action: ["contact"]}, {aff.action: "r0_distance"}):
        with pytest.raises(ModelFileError, match="cluster.fixed"):
            affordance_from_dict({**data, "cluster": {**data["cluster"], "fixed": bad}})
