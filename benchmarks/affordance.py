"""Affordance benchmark: latency of one batched evaluation of every affordance of the task with 4 of
12 variables missing, beside pgmpy VariableElimination and pyAgrum LazyPropagation on one
affordance's discretised network (bench extra), the held-out top-1 accuracies beside the
ceiling of any rule that sees only the pre-configuration (a random forest on the same tuples), and
the affordances' quality on the held-out tuples (affordance/quality.py: calibration of the action
probability, hidden sensor nodes with contact and weight removed, effect prediction).

Tuples: the synthetic tea service of affordance/synthetic.py (10 placements x 5 demos, trained on
7 placements, tested on 3), or with ``--demos DIR`` the simulator's demonstrations through the
learning pipeline (placements 0-6 learn, 7-9 are held out). The discretised network gives every
distance 5 bins, so pgmpy/pyAgrum answer P(a | Z observed, Y = postcondition) by general exact
inference on 37 discrete nodes. Prints one JSON object as its last line.

    python benchmarks/affordance.py [--calls 2000] [--demos DIR] [--dead-band-factor 3]
"""
from __future__ import annotations

import argparse
import json
import time
import warnings

import _path  # noqa: F401,E402  (keeps this folder off the import path)

import numpy as np  # noqa: E402

from affordance.evaluation import (evidence_for, held_out_recognition, held_out_top1,  # noqa: E402
                                   precondition_ceiling)
from affordance.inference import AffordanceEvaluator  # noqa: E402
from affordance.learning import AffordanceLearner  # noqa: E402
from affordance.structure import ACTION, node_name  # noqa: E402
from affordance.synthetic import PRIMITIVES, tea_service_tuples  # noqa: E402
from skilligent.held_out import affordance_quality, first_held_out, held_out_tuples  # noqa: E402

warnings.filterwarnings("ignore", category=FutureWarning)
BINS = 5


def discretised_tables(aff):
    """Per node: (parents, cardinality, table[child, parent states...]) of a discretised affordance."""
    n_a = len(aff.actions)
    nodes = {ACTION: ((), n_a, aff.action_prior.values)}
    post_states = {}
    for v in aff.variables:
        c = aff.cpds[v.name]
        z, s, y = (node_name(r, v.name) for r in ("pre", "sensor", "post"))
        if v.discrete:
            k = len(v.states)
            nodes[z] = ((ACTION,), k, c.pre.values.T) if c.pre_given_action else ((), k, c.pre.values)
            nodes[s] = ((z,), k, c.sensor.values.T)
            nodes[y] = ((s, ACTION), k, np.transpose(c.post.values, (2, 1, 0)))
            post_states[y] = v.states.index(c.postcondition[aff.action_index])
        else:
            mean, std = c.prior(aff.action_index)  # the affordance's own action's precondition
            lo, hi = mean - 3 * std, mean + 3 * std
            centres = np.linspace(lo, hi, BINS)

            def gauss_rows(means, std):
                w = np.exp(-0.5 * ((centres[None, :] - np.asarray(means)[:, None]) / std) ** 2) + 1e-12
                return w / w.sum(axis=1, keepdims=True)

            nodes[z] = ((), BINS, gauss_rows([mean], std)[0])
            nodes[s] = ((z,), BINS, gauss_rows(centres, max(c.sensor.std, (hi - lo) / BINS)).T)
            table = np.stack([gauss_rows(centres + c.post.bias[a], max(c.post.std[a], (hi - lo) / BINS))
                              for a in range(n_a)])
            nodes[y] = ((s, ACTION), BINS, np.transpose(table, (2, 1, 0)))
            post_states[y] = BINS // 2
    return nodes, post_states


def bench_pgmpy(aff, tuples, rows, missing, calls):
    from pgmpy.factors.discrete import TabularCPD
    from pgmpy.inference import VariableElimination
    from pgmpy.models import DiscreteBayesianNetwork

    nodes, post = discretised_tables(aff)
    edges = [(p, n) for n, (parents, _, _) in nodes.items() for p in parents]
    model = DiscreteBayesianNetwork(edges)
    for n, (parents, card, table) in nodes.items():
        cards = [nodes[p][1] for p in parents]
        model.add_cpds(TabularCPD(n, card, np.asarray(table).reshape(card, -1), evidence=list(parents) or None,
                                  evidence_card=cards or None))
    ve = VariableElimination(model)
    evidences = [_discrete_evidence(aff, tuples, i, missing, post) for i in rows]
    start = time.perf_counter()
    for k in range(calls):
        ve.query([ACTION], evidence=evidences[k % len(evidences)], show_progress=False)
    return (time.perf_counter() - start) / calls * 1e6


def bench_pyagrum(aff, tuples, rows, missing, calls):
    import pyagrum as gum

    nodes, post = discretised_tables(aff)
    bn = gum.BayesNet(aff.name)
    for n, (_, card, _) in nodes.items():
        bn.add(gum.RangeVariable(n, n, 0, card - 1))
    for n, (parents, _, _) in nodes.items():
        for p in parents:
            bn.addArc(p, n)
    for n, (parents, card, table) in nodes.items():
        # pyAgrum's CPT variable order is (child, parents...) with the first varying fastest.
        arr = np.asarray(table).reshape(card, *[nodes[p][1] for p in parents])
        bn.cpt(n).fillWith(np.transpose(arr, list(range(arr.ndim))[::-1]).ravel().tolist())
    engine = gum.LazyPropagation(bn)
    evidences = [_discrete_evidence(aff, tuples, i, missing, post) for i in rows]
    start = time.perf_counter()
    for k in range(calls):
        engine.setEvidence(evidences[k % len(evidences)])
        engine.makeInference()
        engine.posterior(ACTION)
    return (time.perf_counter() - start) / calls * 1e6


def _discrete_evidence(aff, tuples, i, missing, post):
    ev = dict(post)
    for j, v in enumerate(aff.variables):
        if v.name in missing:
            continue
        z = node_name("pre", v.name)
        if v.discrete:
            ev[z] = v.states.index(int(tuples.Z[i, j]))
        else:
            mean, std = aff.cpds[v.name].prior(aff.action_index)
            ev[z] = int(np.clip(np.rint((tuples.Z[i, j] - (mean - 3 * std)) / (6 * std) * (BINS - 1)), 0, BINS - 1))
    return ev


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--calls", type=int, default=2000)
    parser.add_argument("--demos", default=None,
                        help="a folder of simulator demos: tuples from the learning pipeline instead of the synthetic ones")
    parser.add_argument("--dead-band-factor", type=float, default=3.0,
                        help="effect dead band in sensor sigmas (how finely tuples cluster)")
    args = parser.parse_args()
    if args.demos:
        tuples, config, recording = held_out_tuples(args.demos)
        source = f"simulator demos in {args.demos} through the learning pipeline"
    else:
        tuples, config = tea_service_tuples(10, 5, seed=0)
        recording = np.arange(len(tuples)) // len(PRIMITIVES)  # 14 tuples per tea service, in order
        source = "synthetic tea service (affordance/synthetic.py)"
    first = first_held_out(config)
    train, test = np.flatnonzero(config < first), np.flatnonzero(config >= first)
    learner = AffordanceLearner(dead_band_factor=args.dead_band_factor).fit(tuples.subset(train))
    evaluator = AffordanceEvaluator(learner.affordances_, effects=True)  # the query the agent asks
    missing = ("teabag_contact", "cup_contact", "kettle_contact", "hand_contact")
    contact_weight = [v.name for v in tuples.variables if v.discrete]
    evidences = [evidence_for(tuples, i, missing) for i in test]
    for e in evidences[:50]:
        evaluator.evaluate(e)
    times = []
    for k in range(args.calls):
        start = time.perf_counter()
        evaluator.evaluate(evidences[k % len(evidences)])
        times.append(time.perf_counter() - start)
    batch_us = float(np.median(times) * 1e6)
    n_aff = len(learner.affordances_)
    result = {
        "benchmark": "affordance",
        "tuples": source,
        "n_tuples": len(tuples),
        "dead_band_factor": args.dead_band_factor,
        "affordances": n_aff,
        "options": len(evaluator.options),
        "batch_us_median": batch_us,
        "batch_us_p95": float(np.percentile(times, 95) * 1e6),
        "per_affordance_us": batch_us / n_aff,
        "top1_full": held_out_top1(tuples, test, learner, evaluator=evaluator),
        "top1_contact_weight_missing": held_out_top1(
            tuples, test, learner, contact_weight, evaluator=evaluator),
        # What any rule that sees only the pre-configuration reaches (a random forest on the same
        # tuples): the ceiling of the two figures above.
        "ceiling_full": precondition_ceiling(tuples, train, test, learner),
        "ceiling_contact_weight_missing": precondition_ceiling(
            tuples, train, test, learner, contact_weight),
        # Labelling recorded segments: Z and Y both observed, likelihood p(Y | Z, a).
        "recognition_full": held_out_recognition(tuples, test, learner),
        "recognition_contact_weight_missing": held_out_recognition(
            tuples, test, learner, contact_weight),
    }
    # Affordance quality on the held-out tuples (affordance/quality.py), with the floors of the
    # paper's experiments: calibration error at most 0.05, hidden nodes at least 0.95 per variable.
    result["quality"] = affordance_quality(tuples, config, recording, args.dead_band_factor)
    aff = max(learner.affordances_, key=lambda a: a.cluster["count"])
    rows = list(test[:20])
    try:
        result["pgmpy_ve_us_per_affordance"] = bench_pgmpy(aff, tuples, rows, missing, max(20, args.calls // 20))
    except ImportError:
        result["pgmpy_ve_us_per_affordance"] = None
    try:
        result["pyagrum_lazy_us_per_affordance"] = bench_pyagrum(aff, tuples, rows, missing, args.calls)
        result["speedup_per_affordance_vs_pyagrum"] = result["pyagrum_lazy_us_per_affordance"] / result["per_affordance_us"]
    except ImportError:
        result["pyagrum_lazy_us_per_affordance"] = None
    print(f"{n_aff} affordances, batch {batch_us:.1f} us (median), pgmpy VE {result['pgmpy_ve_us_per_affordance']} us, "
          f"pyAgrum {result['pyagrum_lazy_us_per_affordance']} us per affordance")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
