"""Affordance quality on held-out tuples: calibration, hidden sensor nodes, effect prediction."""
import numpy as np

from affordance.effects import effect_signs, pattern_string
from affordance.quality import (calibration, effect_prediction, hidden_nodes, meets, out_of_fold_predictions,
                               recalibrated)


def test_a_training_tuple_meets_its_own_clusters_effect_and_not_a_siblings(tea):
    tuples, train, _, learner = tea
    sub = tuples.subset(train)
    met = own = 0
    for k, members in enumerate(learner.clustering_.members_):
        a = learner.affordance_of_cluster(k)
        if a is None:
            continue
        aff = learner.affordances_[a]
        for i in members:
            if sub.labels[i] in aff.actions:
                own += 1
                met += meets(aff, sub.labels[i], sub.Z[i], sub.Y[i])
    assert own and met / own >= 0.9  # postconditions cover 95 % of each variable's post-values
    # The effect is part of the event: a tuple whose pattern differs from the cluster's never meets it.
    aff = learner.affordances_[0]
    i = next(i for i in range(len(sub.labels)) if pattern_string(effect_signs(sub.Z[i:i + 1], sub.Y[i:i + 1],
             learner.clustering_.bands_)[0]) != aff.cluster["pattern"] and sub.labels[i] in aff.actions)
    assert not meets(aff, sub.labels[i], sub.Z[i], sub.Y[i])


def test_calibration_bins_every_pair_once_and_its_error_is_the_weighted_gap(tea):
    tuples, _, test, learner = tea
    cal = calibration(learner.affordances_, tuples, test)
    assert sum(b["count"] for b in cal["diagram"]) == cal["pairs"] > len(test)  # sibling options too
    gap = sum(b["count"] * abs(b["predicted"] - b["observed"]) for b in cal["diagram"]) / cal["pairs"]
    assert abs(gap - cal["ece"]) < 1e-3 and 0 <= cal["ece"] <= 1
    mixed = calibration(learner.affordances_, tuples, test, mixture=True)
    assert mixed["pairs"] == cal["pairs"]  # the same pairs, each option's probability weighed among its siblings
    assert sum(b["count"] * b["predicted"] for b in mixed["diagram"]) < sum(b["count"] * b["predicted"]
                                                                           for b in cal["diagram"])


def test_an_isotonic_map_fitted_out_of_fold_calibrates_the_held_out_tuples(tea):
    from affordance.calibration import ProbabilityCalibration
    from affordance.learning import AffordanceLearner
    from affordance.synthetic import tea_service_tuples

    tuples, train, test, learner = tea
    _, config = tea_service_tuples(10, 5, seed=0)
    raw = calibration(learner.affordances_, tuples, test)
    p, hit = out_of_fold_predictions(lambda ts: AffordanceLearner().fit(ts).affordances_, tuples, train, config[train])
    assert len(p) == len(hit) > len(train)  # every option of each tuple's primitive, each tuple once
    cal = ProbabilityCalibration().fit(p, hit)
    assert not cal.identity and np.all(np.diff(cal.transform(np.linspace(0, 1, 101))) >= 0)
    iso = recalibrated(learner.affordances_, cal, tuples, test)
    assert iso["pairs"] == raw["pairs"] and iso["fold_pairs"] == len(p)
    assert iso["ece"] < 0.6 * raw["ece"]  # 0.057 against 0.133 on these tuples
    # One group alone has nothing to be predicted out of fold from.
    assert len(out_of_fold_predictions(None, tuples, train, np.zeros(len(train)))[0]) == 0


def test_a_calibration_with_too_few_pairs_or_one_outcome_is_the_identity():
    from affordance.calibration import ProbabilityCalibration

    assert ProbabilityCalibration().fit(np.full(50, 0.7), np.ones(50)).identity
    assert ProbabilityCalibration().fit([0.2, 0.9], [0, 1]).identity
    cal = ProbabilityCalibration(min_pairs=2).fit([0.2, 0.4, 0.9, 0.95], [0, 1, 0, 1])
    # The middle pair breaks the order and is pooled; linear between knots, the end values outside.
    assert np.allclose(cal.transform([0.0, 0.3, 0.6, 1.0]), [0.0, 0.25, 0.5, 1.0])


def test_hidden_nodes_name_the_removed_readings_and_effects_beat_nothing(tea):
    tuples, train, test, learner = tea
    hidden = hidden_nodes(learner.affordances_, tuples, test)
    assert set(hidden) == {v.name for v in tuples.variables if v.discrete}
    assert all(h["tuples"] == len(test) and h["accuracy"] >= 0.95 for h in hidden.values())
    effects = effect_prediction(learner.affordances_, tuples, test, train, learner.clustering_.bands_)
    assert effects["tuples"] == len(test) and 0.5 < effects["accuracy"] <= 1
    assert np.isfinite(effects["majority_baseline"])
