"""Which distances an action's demonstrations fix (affordance/context.py)."""
import numpy as np
import pytest

from affordance.context import fixed_distances
from affordance.files import affordance_from_dict, affordance_to_dict
from affordance.learning import AffordanceLearner, regression_weight
from affordance.magnitudes import largest_group_edge, log_std_resolution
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


def test_spreads_that_agree_within_their_sampling_noise_do_not_split_the_large_group():
    # Similar actions give the same spread up to sampling noise: two spikes of 30 values inside the
    # placement-set group. Without the measurement's resolution BIC pays for them as groups of
    # their own and the edge falls into the large group, as it did on a tea-service demo set.
    rng = np.random.default_rng(3)
    small, tail = 10 ** rng.normal(-1.25, 0.12, 150), 10 ** rng.normal(-2.4, 0.3, 120)
    large = 10 ** rng.normal(-0.45, 0.2, 260)
    low, high = 10 ** rng.normal(-0.9, 0.01, 30), 10 ** rng.normal(-0.62, 0.01, 30)
    values = np.concatenate([small, tail, large, low, high])
    assert largest_group_edge(values, seed=0) > 0.3  # the failure this guards against
    for seed in range(4):
        edge = largest_group_edge(values, seed=seed, resolution=log_std_resolution(30))
        assert np.mean(small < edge) > 0.9 and np.mean(large > edge) > 0.9 and np.all(high > edge)


def test_the_resolution_of_a_log_spread_is_its_sampling_spread():
    rng = np.random.default_rng(0)
    for n in (15, 30):
        s = np.std(rng.normal(size=(20000, n)), axis=1, ddof=1)
        assert np.std(np.log10(s)) == pytest.approx(log_std_resolution(n), rel=0.1)
    with pytest.raises(ValueError, match="two values"):
        log_std_resolution(1)


def test_fixed_is_validated_on_load():
    aff = AffordanceLearner().fit(_tuples()).affordances_[0]
    data = affordance_to_dict(aff)
    assert affordance_from_dict(data).cluster["fixed"] == aff.cluster["fixed"]
    for bad in ({"nope": []}, {aff.action: ["contact"]}, {aff.action: "r0_distance"}):
        with pytest.raises(ModelFileError, match="cluster.fixed"):
            affordance_from_dict({**data, "cluster": {**data["cluster"], "fixed": bad}})


def test_relations_an_action_keeps_or_sets_are_anchored_and_the_others_fitted():
    """'settle' leaves r0 where it was but pulls it a little towards the middle over a narrow range
    of starts (a teabag settling in the cup): the fit says w = 0.38, the anchor says kept (1), so
    that a start far outside that range stays far outside. 'put' sets r0-r3 (0) and moves r4 to
    a new random place (neither: fitted)."""
    rng = np.random.default_rng(1)
    base = _tuples()
    n = 40
    Z = rng.uniform(0.1, 0.4, (n, 8))
    Z[:, 0] = rng.uniform(0.025, 0.045, n)
    Y = Z + rng.normal(0, 1e-3, (n, 8))
    Y[:, 0] = 0.035 + 0.38 * (Z[:, 0] - 0.035) + rng.normal(0, 2e-4, n)
    put = np.flatnonzero(np.asarray(base.labels) == "put")
    base.Y[put, 1 + 4] = rng.uniform(0.1, 0.4, len(put))  # r4 (column 0 is the contact)
    tuples = TupleSet(base.variables, np.vstack([base.Z, np.column_stack([np.zeros(n), Z])]),
                      np.vstack([base.Y, np.column_stack([np.zeros(n), Y])]), list(base.labels) + ["settle"] * n)
    learner = AffordanceLearner().fit(tuples)
    by_action = {aff.action: (aff, anchors) for aff, anchors in
                 zip(learner.affordances_, [learner.anchors_[k] for k in learner.clusters_])}
    settle, anchors = by_action["settle"]
    assert anchors["settle"] == dict.fromkeys(NAMES, 1.0)
    assert settle.cpds["r0_distance"].post.weight[0] == 1.0
    assert regression_weight(Z[:, 0], Y[:, 0], 1e-3) == pytest.approx(0.38, abs=0.05)  # what the fit alone gives
    assert abs(settle.cpds["r0_distance"].post.bias[0]) < 2e-3  # a start of 0.09 predicts about 0.09, not 0.056
    put_aff, put_anchors = by_action["put"]
    assert put_anchors["put"] == {**dict.fromkeys(NAMES[:4], 0.0), **dict.fromkeys(NAMES[5:], 1.0)}
    assert NAMES[4] not in put_anchors["put"]  # moved somewhere new: fitted
    assert put_aff.cpds["r0_distance"].post.weight[0] == 0.0
    assert by_action["grasp"][1]["grasp"] == dict.fromkeys(NAMES, 1.0)
