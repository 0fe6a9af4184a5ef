"""Robust readings: each observed distance's answer mixed with the missing-reading answer."""
import numpy as np
import pytest

from affordance.inference import AffordanceEvaluator


def _evidence(tuples, i, shift=0.0):
    return {v.name: (tuples.Z[i, j] if v.discrete else tuples.Z[i, j] + shift) for j, v in enumerate(tuples.variables)}


@pytest.mark.parametrize("effects", [False, True])
def test_the_mixture_is_exact_per_variable(tea, effects):
    tuples, _, test, learner = tea
    ev = AffordanceEvaluator(learner.affordances_, effects=effects)
    cont = [j for j, v in enumerate(tuples.variables) if not v.discrete]
    disc = [j for j, v in enumerate(tuples.variables) if v.discrete]
    for i in test[:5]:
        evidence = _evidence(tuples, i)
        plain = ev.variable_probabilities(evidence)
        assert np.array_equal(ev.variable_probabilities(evidence, 0.0), plain)
        missing = ev.variable_probabilities({n: (None if not tuples.variables[j].discrete else x)
                                             for j, (n, x) in enumerate(evidence.items())})
        robust = ev.variable_probabilities(evidence, 0.01)
        # Only distances the option's demonstrations did not fix are forgiven (affordance.context).
        mixed = np.where(ev._forgive, 0.99 * plain[:, cont] + 0.01 * missing[:, cont], plain[:, cont])
        assert np.allclose(robust[:, cont], mixed, rtol=0, atol=1e-15)
        assert np.array_equal(robust[:, disc], plain[:, disc])  # discrete sensors have their own error rate


def test_a_reading_far_outside_bounds_the_answer_below(tea):
    tuples, _, test, learner = tea
    ev = AffordanceEvaluator(learner.affordances_, effects=True)
    evidence = _evidence(tuples, test[0], shift=5.0)  # every distance 5 m away from anything learned
    plain = ev.variable_probabilities(evidence)
    robust = ev.variable_probabilities(evidence, 1e-3)
    cont = [j for j, v in enumerate(tuples.variables) if not v.discrete]
    zeroed = plain[:, cont] < 1e-12  # most options (an option that goes to a place does not care)
    assert zeroed.mean() > 0.5
    missing = ev.variable_probabilities({v.name: None for v in tuples.variables})
    forgiven = ev._forgive
    assert forgiven.any() and not forgiven.all()  # the synthetic demos fix some distances, not all
    assert np.all(robust[:, cont][forgiven] >= 1e-3 * missing[:, cont][forgiven] * (1 - 1e-12))
    assert np.all(robust[:, cont][zeroed & forgiven] > 1e-6)
    # A distance the option fixes, read far outside its interval: the outcome is not there.
    assert np.array_equal(robust[:, cont][~forgiven], plain[:, cont][~forgiven])
    assert np.all((robust >= 0) & (robust <= 1))


@pytest.mark.parametrize("bad", [-0.1, 1.0, 2.0])
def test_an_outlier_rate_outside_0_1_is_an_error(tea, bad):
    tuples, _, test, learner = tea
    with pytest.raises(ValueError, match="outlier"):
        AffordanceEvaluator(learner.affordances_).variable_probabilities(_evidence(tuples, test[0]), bad)
