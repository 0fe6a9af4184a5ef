import numpy as np
import pytest

from affordance.effects import EffectClustering, cluster_count_curve, dead_bands, effect_signs, fits_patterns, pattern_signs
from affordance.tuples import TupleSet
from affordance.variables import Variable, parse_evidence

VARS = [Variable("d", "continuous", noise=0.01), Variable("c", "discrete", (0, 1), noise=0.01)]


def test_evidence_missing_and_kinds():
    values, observed = parse_evidence(VARS, {"d": 0.5, "c": None})
    assert observed.tolist() == [True, False] and values[0] == 0.5
    values, observed = parse_evidence(VARS, {"d": float("nan"), "c": True})
    assert observed.tolist() == [False, True] and values[1] == 1
    assert parse_evidence(VARS, {})[1].tolist() == [False, False]


@pytest.mark.parametrize("evidence, match", [
    ({"x": 1.0}, "unknown variable"),
    ({"c": 2}, "takes one of"),
    ({"c": 0.5}, "takes one of"),
    ({"d": "far"}, "continuous"),
    ({"d": float("inf")}, "infinite"),
])
def test_bad_evidence_is_a_clear_error(evidence, match):
    with pytest.raises(ValueError, match=match):
        parse_evidence(VARS, evidence)


def test_bad_variables():
    with pytest.raises(ValueError, match="kind"):
        Variable("x", "fuzzy")
    with pytest.raises(ValueError, match="two states"):
        Variable("x", "discrete", (0,))
    with pytest.raises(ValueError, match="no information"):
        Variable("x", "discrete", (0, 1), noise=0.5)


def test_dead_band_follows_noise():
    bands = dead_bands(VARS)
    assert bands[0] == pytest.approx(3 * np.sqrt(2) * 0.01) and bands[1] == 0.5
    signs = effect_signs(np.array([[0.0, 0], [0.0, 1]]), np.array([[0.03, 1], [0.05, 0]]), bands)
    assert signs.tolist() == [[0, 1], [1, -1]]


def test_clustering_by_pattern_and_table():
    Z = np.array([[0.0, 0], [0.0, 0], [0.5, 1], [0.5, 0]])
    Y = np.array([[0.5, 1], [0.6, 1], [0.0, 0], [0.5, 0]])
    tuples = TupleSet(VARS, Z, Y, ["reach", "reach", "back", "idle"])
    c = EffectClustering().fit(tuples)
    assert c.patterns_ == ["++", "--", "00"]
    assert c.labels_.tolist() == [0, 0, 1, 2]
    assert c.purity_ == 1.0
    assert "reach x2" in c.table() and "3 clusters" in c.table()


def test_tuples_validate():
    with pytest.raises(ValueError, match="shape"):
        TupleSet(VARS, np.zeros((2, 2)), np.zeros((3, 2)), ["a", "b"])
    with pytest.raises(ValueError, match="takes"):
        TupleSet(VARS, np.array([[0.0, 3]]), np.array([[0.0, 0]]), ["a"])
    with pytest.raises(ValueError, match="NaN"):
        TupleSet(VARS, np.array([[np.nan, 0]]), np.array([[0.0, 0]]), ["a"])


def test_cluster_count_shrinks_with_a_wider_dead_band(tea):
    tuples, train, _, _ = tea
    curve = cluster_count_curve(tuples.subset(train), [0.5, 3.0, 10.0])
    counts = [n for _, n, _ in curve]
    assert counts[0] > counts[1] > counts[2] >= 14 - 2


def test_a_context_variable_never_forms_part_of_an_effect():
    context = Variable("ab", "continuous", noise=0.001, effect=False)
    bands = dead_bands([VARS[0], context])
    assert np.isfinite(bands[0]) and np.isinf(bands[1])
    Z = np.array([[0.0, 0.0], [0.0, 0.0]])
    Y = np.array([[0.5, 0.3], [0.5, -0.4]])
    assert effect_signs(Z, Y, bands).tolist() == [[1, 0], [1, 0]]
    tuples = TupleSet([VARS[0], context], Z, Y, ["a", "a"])
    # The two tuples moved the context variable in opposite directions: still one cluster.
    assert len(EffectClustering().fit(tuples).patterns_) == 1


def test_an_observed_transition_fits_the_patterns_its_signs_show_with_missing_readings_fitting_any():
    bands = np.tile(dead_bands(VARS), (3, 1))
    patterns = np.array([pattern_signs(p) for p in ("+0", "++", "-+")])
    # 0.05 is past the distance's band (0.042), 0.03 inside it: the clustering's own reading.
    assert fits_patterns(patterns, bands, np.array([0.0, 0]), np.array([0.05, 1])).tolist() == [False, True, False]
    assert fits_patterns(patterns, bands, np.array([0.0, 0]), np.array([0.03, 0])).tolist() == [False, False, False]
    assert fits_patterns(patterns, bands, np.array([0.0, 1]), np.array([0.05, 1])).tolist() == [True, False, False]
    # The contact unread after the move: every pattern with the distance's sign fits.
    assert fits_patterns(patterns, bands, np.array([0.0, 0]), np.array([0.05, np.nan])).tolist() == [True, True, False]


def test_a_discrete_sensor_can_err_at_its_own_rate_in_each_state():
    v = Variable("w", "discrete", (0, 1), noise=0.01, state_noise=(0.01, 0.2))
    assert v.error_rates == (0.01, 0.2)
    assert Variable("c", "discrete", (0, 1, 2), noise=0.02).error_rates == (0.02, 0.02, 0.02)
    with pytest.raises(ValueError, match="one error rate per state"):
        Variable("w", "discrete", (0, 1), noise=0.01, state_noise=(0.01,))
    with pytest.raises(ValueError, match="one error rate per state"):
        Variable("d", "continuous", noise=0.01, state_noise=(0.01,))
    with pytest.raises(ValueError, match="must lie in"):
        Variable("w", "discrete", (0, 1), noise=0.01, state_noise=(0.01, 0.5))
