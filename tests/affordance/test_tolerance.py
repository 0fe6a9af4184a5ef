"""Tolerance intervals (affordance/tolerance.py)."""
import numpy as np
import pytest

from affordance.inference import AffordanceEvaluator
from affordance.tolerance import tolerance_factor, with_tolerance_intervals


def test_howe_factor_known_values_and_limits():
    # NIST/SEMATECH e-Handbook 7.2.6.3: k2 / z for n = 35 (1.27) and for small samples.
    assert tolerance_factor(35) == pytest.approx(1.2705, abs=1e-4)
    assert tolerance_factor(8) == pytest.approx(1.9062, abs=1e-4)
    factors = [tolerance_factor(n) for n in (2, 3, 5, 10, 100, 10_000)]
    assert all(a > b for a, b in zip(factors, factors[1:])) and factors[-1] == pytest.approx(1.0, abs=0.03)
    assert tolerance_factor(1) == tolerance_factor(0) == 1.0
    assert tolerance_factor(35, 0.99) > tolerance_factor(35, 0.95)
    with pytest.raises(ValueError, match="confidence"):
        tolerance_factor(10, 1.0)


def test_intervals_widen_about_their_centre_and_nothing_else_changes(tea):
    _, _, _, learner = tea
    aff = learner.affordances_[0]
    wide = with_tolerance_intervals(aff)
    counts = aff.cluster["primitives"]
    for v in aff.variables:
        old, new = aff.cpds[v.name], wide.cpds[v.name]
        if v.discrete:
            assert new.postcondition == old.postcondition
            continue
        for a, (lo, hi), (lo2, hi2) in zip(aff.actions, old.postcondition, new.postcondition):
            assert (lo2 + hi2) / 2 == pytest.approx((lo + hi) / 2)
            assert hi2 - lo2 == pytest.approx(tolerance_factor(counts[a]) * (hi - lo))
        assert new.post.bias.tolist() == old.post.bias.tolist()
    assert aff.cpds[aff.variables[0].name].postcondition != wide.cpds[aff.variables[0].name].postcondition


def test_the_lenient_view_never_says_less(tea):
    tuples, _, test, learner = tea
    strict = AffordanceEvaluator(learner.affordances_, effects=True)
    lenient = AffordanceEvaluator([with_tolerance_intervals(a) for a in learner.affordances_], effects=True)
    for i in test[:20]:
        evidence = {v.name: tuples.Z[i, j] for j, v in enumerate(tuples.variables)}
        assert np.all(lenient.evaluate(evidence) >= strict.evaluate(evidence) - 1e-15)
