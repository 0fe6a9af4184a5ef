"""Robust readings: each observed distance's answer mixed with the missing-reading answer."""
import numpy as np
import pytest

from affordance.inference import AffordanceEvaluator, novelty_posterior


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


def test_a_new_placement_is_one_surprise_not_one_per_reading(tea):
    tuples, _, test, learner = tea
    ev = AffordanceEvaluator(learner.affordances_, effects=True)
    cont = [j for j, v in enumerate(tuples.variables) if not v.discrete]
    disc = [j for j, v in enumerate(tuples.variables) if v.discrete]
    for shift in (0.0, 5.0):
        evidence = _evidence(tuples, test[0], shift=shift)
        plain = ev.variable_probabilities(evidence)
        assert np.allclose(ev.placement_robust(evidence, 0.0), np.prod(plain, axis=1), rtol=1e-12, atol=0)
        missing = ev.variable_probabilities({v.name: None for v in tuples.variables})
        f = ev._forgive
        kept = np.prod(plain[:, disc], axis=1) * np.prod(np.where(f, 1.0, plain[:, cont]), axis=1)
        expected = kept * (0.999 * np.prod(np.where(f, plain[:, cont], 1.0), axis=1)
                           + 1e-3 * np.prod(np.where(f, missing[:, cont], 1.0), axis=1))
        robust = ev.placement_robust(evidence, 1e-3)
        assert np.allclose(robust, expected, rtol=1e-12, atol=0)
        assert np.all((robust >= 0) & (robust <= 1))
    # Every distance 5 m off: an option whose forgiven distances are all out is bounded below by
    # one outlier's share (per reading it would be 1e-3 to the power of their number).
    out = f.sum(axis=1) >= 2
    assert out.any()
    per_reading = np.prod(ev.variable_probabilities(evidence, 1e-3), axis=1)
    floor = 1e-3 * kept * np.prod(np.where(f, missing[:, cont], 1.0), axis=1)
    assert np.all(robust >= floor * (1 - 1e-12))
    assert np.any(robust[out] > 10 * per_reading[out])


@pytest.mark.parametrize("bad", [-0.1, 1.0])
def test_a_placement_outlier_rate_outside_0_1_is_an_error(tea, bad):
    tuples, _, test, learner = tea
    with pytest.raises(ValueError, match="outlier"):
        AffordanceEvaluator(learner.affordances_).placement_robust(_evidence(tuples, test[0]), bad)


def test_whether_the_placement_is_new_is_read_from_the_weighted_options():
    held, prior = np.array([1.0, 1.0, 0.5]), 1e-3
    learned, novel = np.array([0.0, 0.8, 0.0]), np.array([0.9, 0.9, 0.9])
    # The likely next step knows the placement: it is known, nearly surely.
    known = novelty_posterior(held, learned, novel, prior, np.array([0.0, 10.0, 0.0]))
    assert known == pytest.approx(prior * 0.9 / (prior * 0.9 + (1 - prior) * 0.8))
    # No next step knows it: it is new, whatever the prior.
    assert novelty_posterior(held, learned, novel, prior, np.array([48.0, 0.0, 1.0])) == 1.0
    # The knocked teabag: the main step (48 transitions) needs a new placement, a rare sibling
    # (1 transition, 3 tuples, wide tolerance intervals) knows it. The rare sibling's knowledge is
    # weighed by its transition share: the placement is new with probability ~ 0.1, not 1e-3.
    post = novelty_posterior(np.array([1.0, 1.0]), np.array([0.0, 0.4]), np.array([0.9, 1.0]), prior,
                             np.array([48.0, 1.0]))
    assert 0.05 < post < 0.2
    # Nothing weighed, or every weighed option ruled out by what counts regardless: the prior.
    assert novelty_posterior(held, learned, novel, prior, np.zeros(3)) == prior
    assert novelty_posterior(np.zeros(3), learned, novel, prior, np.ones(3)) == prior


def test_the_placement_terms_make_the_robust_answer(tea):
    tuples, _, test, learner = tea
    ev = AffordanceEvaluator(learner.affordances_, effects=True)
    for shift in (0.0, 5.0):
        evidence = _evidence(tuples, test[0], shift=shift)
        held, learned, novel = ev.placement_terms(evidence)
        for eps in (0.0, 1e-3, 0.5):
            assert np.allclose(ev.placement_robust(evidence, eps), held * ((1 - eps) * learned + eps * novel),
                               rtol=1e-12, atol=0)
