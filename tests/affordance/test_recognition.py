"""The transition likelihood p(Y | Z, a): exact against an independent computation, and useful."""
import numpy as np
import pytest
from scipy.stats import multivariate_normal

from affordance.evaluation import evidence_for, held_out_recognition, held_out_top1
from affordance.recognition import TransitionLikelihood


def _discrete(c, a, z, y):
    """P(y | z, a) by the sum over the hidden sensor state, written out; z None: over P(z | a) too
    (a cluster of several actions has one precondition row per action)."""
    prior = c.pre.values[a] if c.pre.values.ndim == 2 else c.pre.values
    zs = range(len(prior)) if z is None else [z]
    total = 0.0
    for zz in zs:
        pz = prior[zz] if z is None else 1.0
        total += pz * sum(c.sensor.values[zz, s] * c.post.values[a][s, y] for s in range(c.sensor.values.shape[1]))
    return total


def _log_continuous(c, a, z, y):
    """log p(y | z, a) from the joint Gaussian of (Z, S, Y) built from the three CPDs."""
    v, w, b0 = c.post.weight[a], c.sensor.weight, c.sensor.bias
    mu_z, sd_z = (c.pre.mean[a], c.pre.std[a]) if np.ndim(c.pre.mean) else (c.pre.mean, c.pre.std)
    var_z, var_s, var_y = sd_z**2, c.sensor.std**2, c.post.std[a] ** 2
    mean = np.array([mu_z, w * mu_z + b0, v * (w * mu_z + b0) + c.post.bias[a]])
    czs = w * var_z
    css = w * w * var_z + var_s
    cov = np.array([[var_z, czs, v * czs],
                    [czs, css, v * css],
                    [v * czs, v * css, v * v * css + var_y]])
    if z is None:
        return multivariate_normal(mean[2], cov[2, 2]).logpdf(y)
    keep = [0, 2]
    joint = multivariate_normal(mean[keep], cov[np.ix_(keep, keep)]).logpdf([z, y])
    return joint - multivariate_normal(mean[0], cov[0, 0]).logpdf(z)


def test_the_likelihood_is_exact_with_any_reading_missing(tea):
    tuples, _, test, learner = tea
    lik = TransitionLikelihood(learner.affordances_)
    rng = np.random.default_rng(0)
    names = [v.name for v in tuples.variables]
    for i in test[:6]:
        missing_pre = set(rng.choice(names, size=4, replace=False))
        missing_post = set(rng.choice(names, size=3, replace=False))
        pre, post = evidence_for(tuples, i, missing_pre), evidence_for(tuples, i, missing_post, post=True)
        got = lik.log_likelihood(pre, post)
        for row, (k, action) in enumerate(lik.options):
            aff = learner.affordances_[k]
            a = aff.actions.index(action)
            expected = 0.0
            for v in tuples.variables:
                if post[v.name] is None:
                    continue
                c = aff.cpds[v.name]
                if v.discrete:
                    z = None if pre[v.name] is None else v.states.index(pre[v.name])
                    expected += np.log(_discrete(c, a, z, v.states.index(post[v.name])))
                else:
                    expected += _log_continuous(c, a, pre[v.name], post[v.name])
            assert got[row] == pytest.approx(expected, rel=1e-9, abs=1e-9)


def test_with_no_post_reading_every_option_is_equally_likely(tea):
    tuples, _, test, learner = tea
    lik = TransitionLikelihood(learner.affordances_)
    ll = lik.log_likelihood(evidence_for(tuples, test[0]), {})
    assert np.all(ll == 0.0)


def test_an_unknown_variable_is_an_error(tea):
    tuples, _, test, learner = tea
    with pytest.raises(ValueError, match="unknown variable"):
        TransitionLikelihood(learner.affordances_).log_likelihood(evidence_for(tuples, test[0]), {"teapot": 1.0})


def test_knowing_the_outcome_recognises_the_cluster_better_than_the_situation_alone(tea):
    tuples, _, test, learner = tea
    missing = [v.name for v in tuples.variables if v.discrete]
    for miss in ((), missing):
        rec = held_out_recognition(tuples, test, learner, miss)
        agent = held_out_top1(tuples, test, learner, miss)
        assert rec["own_cluster"] > agent["own_cluster"]
        assert rec["own_cluster"] >= 0.9 and rec["primitive"] >= 0.95
