import warnings

import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from affordance.evaluation import evidence_for, held_out_top1, precondition_ceiling
from affordance.inference import AffordanceEvaluator, action_probability, interval_probability
from affordance.interop import to_pgmpy_discrete, to_pgmpy_linear_gaussian
from affordance.structure import node_name

warnings.filterwarnings("ignore", category=FutureWarning)


def test_smoothing_leaves_no_zero_probability(tea):
    for aff in tea[3].affordances_:
        for v in aff.variables:
            c = aff.cpds[v.name]
            if v.discrete:
                assert np.all(c.pre.values > 0) and np.all(c.post.values > 0)
            else:
                assert np.all(np.asarray(c.pre.std) > 0) and np.all(c.post.std > 0)
        assert aff.problems() == []


def test_structure_is_an_explicit_dag(tea):
    aff = tea[3].affordances_[0]
    g = aff.structure()
    assert g.number_of_nodes() == 3 * 12 + 1
    for v in aff.variables:
        z, s, y = (node_name(r, v.name) for r in ("pre", "sensor", "post"))
        assert g.has_edge(z, s) and g.has_edge(s, y) and g.has_edge("a", y)
        assert g.nodes[s]["hidden"]


def test_answers_depend_on_the_situation(tea):
    tuples, train, _, learner = tea
    ev = AffordanceEvaluator(learner.affordances_)
    grasp = tuples.labels.index("grasp_teabag")
    approach = tuples.labels.index("approach_teabag")
    best_grasp, act_grasp = ev.per_affordance(ev.evaluate(evidence_for(tuples, grasp)))
    best_appr, act_appr = ev.per_affordance(ev.evaluate(evidence_for(tuples, approach)))
    assert act_grasp[int(np.argmax(best_grasp))] == "grasp_teabag"
    assert act_appr[int(np.argmax(best_appr))] == "approach_teabag"
    assert not np.allclose(best_grasp, best_appr)


def test_probabilities_finite_in_unit_interval_with_any_missing(tea):
    tuples, _, test, learner = tea
    ev = AffordanceEvaluator(learner.affordances_)
    rng = np.random.default_rng(0)
    names = [v.name for v in tuples.variables]
    for i in test[:40]:
        missing = [n for n in names if rng.random() < 0.4]
        p = ev.evaluate(evidence_for(tuples, i, missing))
        assert np.all(np.isfinite(p)) and np.all((p >= 0) & (p <= 1))
        assert np.all(np.isfinite(ev.log_evaluate(evidence_for(tuples, i, missing))))
    p = ev.evaluate({})
    assert np.all((p >= 0) & (p <= 1))


def test_held_out_tuples_pick_their_own_primitive(tea):
    tuples, _, test, learner = tea
    cw = [v.name for v in tuples.variables if v.discrete]
    full, missing = held_out_top1(tuples, test, learner), held_out_top1(tuples, test, learner, cw)
    own_full, prim_full = full["own_cluster"], full["primitive"]
    own_missing, prim_missing = missing["own_cluster"], missing["primitive"]
    assert prim_full >= 0.95 and prim_missing >= 0.90
    # siblings of one primitive are hard to tell apart (measured 0.82 / 0.81 with the effect query)
    assert own_full >= 0.78 and own_missing >= 0.78
    # ... and they are what caps the figure: an affordance with no sibling is its tuples' top-1
    # at the floors (measured 0.99 / 1.00), one with siblings is not (0.66 / 0.64).
    for r in (full, missing):
        assert 0.3 < r["with_sibling"] < 0.7
        assert r["own_cluster_alone"] >= 0.95 > r["own_cluster_sibling"]



def test_no_rule_of_the_pre_configuration_separates_siblings(tea):
    # The ceiling of any query on Z alone: a random forest trained on the same tuples names the
    # own cluster of sibling-free tuples (measured 1.00 / 0.99) but not of siblings (0.60 / 0.62),
    # where the action probability is as good or better (0.66 / 0.64, test above).
    tuples, train, test, learner = tea
    cw = [v.name for v in tuples.variables if v.discrete]
    for miss in ((), cw):
        ceiling, query = precondition_ceiling(tuples, train, test, learner, miss), held_out_top1(tuples, test, learner, miss)
        assert ceiling["own_cluster_alone"] >= 0.95
        assert ceiling["own_cluster_sibling"] < 0.75
        assert query["own_cluster_sibling"] >= ceiling["own_cluster_sibling"] - 0.05


def test_interval_probability_tails():
    p = interval_probability(np.array([10.0]), np.array([11.0]), np.array([0.0]), np.array([1.0]))
    assert 0 < p[0] < 1e-20  # accurate deep in the tail, not 0 - 0
    one_sigma = interval_probability(np.array([-1.0]), np.array([1.0]), np.array([0.0]), np.array([1.0]))[0]
    assert one_sigma == pytest.approx(0.682689492)


def test_action_probability_of_one_affordance(tea):
    tuples, _, _, learner = tea
    aff = learner.affordances_[1]
    i = tuples.labels.index(aff.action)
    assert 0 <= action_probability(aff, evidence_for(tuples, i)) <= 1
    with pytest.raises(ValueError, match="no action"):
        action_probability(aff, {}, action="dance")


@pytest.fixture(scope="module")
def pgmpy_views(tea, tea_per_action):
    from pgmpy.inference import VariableElimination

    views = []
    # The first six, and every affordance of several actions learned both ways (with P(Z | a), an
    # edge a -> Z in pgmpy).
    chosen = (tea[3].affordances_[:6] + [a for a in tea[3].affordances_[6:] if len(a.actions) > 1]
              + [a for a in tea_per_action[3].affordances_ if len(a.actions) > 1])
    assert any(c.pre_given_action for a in chosen for c in a.cpds.values())
    for aff in chosen:
        gaussians = {}
        for action in aff.actions:
            lg = to_pgmpy_linear_gaussian(aff, action)
            gaussians[action] = (unrounded_joint_gaussian(lg), list(nx.topological_sort(lg)))
        views.append((aff, VariableElimination(to_pgmpy_discrete(aff)), gaussians))
    return views


def unrounded_joint_gaussian(lg):
    """pgmpy's LinearGaussianBayesianNetwork.to_joint_gaussian, without its final rounding to
    8 decimals (which alone would cap agreement at 1e-8), from the same pgmpy CPD objects."""
    order = list(nx.topological_sort(lg))
    index = {v: k for k, v in enumerate(order)}
    n = len(order)
    mean, B, omega = {}, np.zeros((n, n)), np.zeros((n, n))
    for var in order:
        cpd = lg.get_cpds(node=var)
        mean[var] = float((cpd.beta * np.array([1.0] + [mean[u] for u in cpd.evidence])).sum())
        for k, parent in enumerate(cpd.evidence):
            B[index[parent], index[var]] = cpd.beta[k + 1]
        omega[index[var], index[var]] = cpd.std**2
    inv = np.linalg.inv(np.eye(n) - B)
    joint = (np.array([mean[v] for v in order]), inv.T @ omega @ inv)
    rounded = lg.to_joint_gaussian()
    assert np.allclose(joint[0], rounded[0], atol=1e-8) and np.allclose(joint[1], rounded[1], atol=1e-8)
    return joint


@settings(max_examples=40, deadline=None)
@given(data=st.data())
def test_exact_against_pgmpy(tea, pgmpy_views, data):
    tuples = tea[0]
    k = data.draw(st.integers(0, len(pgmpy_views) - 1))
    aff, ve, gaussians = pgmpy_views[k]
    a = data.draw(st.integers(0, len(aff.actions) - 1))
    action = aff.actions[a]
    (mu, cov), lg_nodes = gaussians[action]
    i = data.draw(st.integers(0, len(tuples) - 1))
    mask = data.draw(st.lists(st.booleans(), min_size=12, max_size=12))
    evidence = {v.name: (tuples.Z[i, j] if mask[j] else None) for j, v in enumerate(aff.variables)}
    ours = AffordanceEvaluator([aff]).variable_probabilities(evidence)[a]
    # Discrete part: one joint query of every postcondition against the product of ours.
    disc = [(j, v) for j, v in enumerate(aff.variables) if v.discrete]
    query = [node_name("post", v.name) for _, v in disc]
    ev = {"a": action}
    ev.update({node_name("pre", v.name): int(tuples.Z[i, j]) for j, v in disc if mask[j]})
    joint = ve.query(query, evidence=ev, show_progress=False)
    target = {node_name("post", v.name): aff.cpds[v.name].postcondition[a] for _, v in disc}
    assert joint.get_value(**target) == pytest.approx(np.prod([ours[j] for j, _ in disc]), abs=1e-9, rel=1e-9)
    # Continuous part: condition pgmpy's joint Gaussian on the observed Z and compare each Y.
    idx = {n: t for t, n in enumerate(lg_nodes)}
    obs = [idx[node_name("pre", v.name)] for j, v in enumerate(aff.variables) if not v.discrete and mask[j]]
    zval = np.array([tuples.Z[i, j] for j, v in enumerate(aff.variables) if not v.discrete and mask[j]])
    for j, v in enumerate(aff.variables):
        if v.discrete:
            continue
        y = idx[node_name("post", v.name)]
        m, var = mu[y], cov[y, y]
        if obs:
            gain = np.linalg.solve(cov[np.ix_(obs, obs)], cov[obs, y])
            m, var = m + gain @ (zval - mu[obs]), var - cov[y, obs] @ gain
        lo, hi = aff.cpds[v.name].postcondition[a]
        expected = interval_probability(np.array([lo]), np.array([hi]), np.array([m]), np.array([np.sqrt(var)]))[0]
        assert ours[j] == pytest.approx(expected, abs=1e-9, rel=1e-9)
