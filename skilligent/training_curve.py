"""The paper's Fig. 9(a): success against the number of demonstrations learned from.

Models are learned from random subsets of the first demo seed's demonstrations (``sizes`` x
``subsets``; the subsets of a size are drawn from a stream of their own, so adding a size changes
no other). Each set of models is measured twice, on report placements:

- **the whole task**: the training scenarios with the usual agent;
- **the approach to the teabag executed alone**: the options that stand for the paper's b)
  (:func:`skilligent.graph_types.mapping`, made from the teacher's labels: evaluation only) run in
  order with no inference from a new placement, and the approach succeeded if the teacher's grasp
  begun where it ended takes hold of the teabag (:func:`sim.predicates.teabag_graspable`).

Models that cannot be learned (too few demonstrations), or that have no option for b), fail every
trial of their point, with that cause.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from skilligent.campaign import Campaign
from skilligent.evaluation import Job, campaign_episodes, summarise

SUBSET_STREAM = 9173  # subsets are drawn from (SUBSET_STREAM, size, index)


def subsets(ids: list[str], sizes, count: int) -> dict[str, tuple[str, ...]]:
    """``count`` random subsets of ``ids`` per size, by name (``n05_s0``); a subset drawn twice
    (every demo, at the largest size) is kept once."""
    out: dict[str, tuple[str, ...]] = {}
    for n in sizes:
        for k in range(count):
            rng = np.random.default_rng([SUBSET_STREAM, n, k])
            chosen = tuple(sorted(rng.choice(sorted(ids), size=n, replace=False).tolist()))
            if chosen not in out.values():
                out[f"n{n:02d}_s{k}"] = chosen
    return out


def plans(campaign: Campaign, out: Path, every):
    """The learning plans of the curve (:class:`skilligent.paper.LearnPlan`), by subset name;
    ``every`` is the plan of the first seed's own models, which the subset of all its demos is."""
    from skilligent.paper import LearnPlan

    ids = [p.stem for p in sorted(every.demos.glob("*.yaml")) if p.name != "index.yaml"]
    return {name: every if len(chosen) == len(ids) else
            LearnPlan(out / "models" / f"train_{name}", out / f"table1_train_{name}.json", every.seed, every.demos,
                      chosen)
            for name, chosen in subsets(ids, campaign.training_sizes, campaign.training_subsets).items()}


def jobs(campaign: Campaign, plans_by_name) -> tuple[dict[str, list[Job]], dict[str, list[Job]], dict[str, str]]:
    """The episodes of every subset's models: the whole task's, the approach's, and for subsets
    without them the reason (no models, no option for b))."""
    from skilligent.graph_types import mapping

    task, approach, missing = {}, {}, {}
    nominal = campaign.training_scenarios[0]
    for name, plan in plans_by_name.items():
        table = json.loads(plan.table.read_text())
        if "error" in table:
            missing[name] = f"not learnable: {table['error']}"
            continue
        b = mapping(plan.folder, plan.demos).get("b")
        task[name] = campaign_episodes(plan.folder, campaign.training_scenarios, campaign.training_placement_seeds,
                                       campaign.training_trials)
        if b:
            approach[name] = campaign_episodes(plan.folder, [nominal], campaign.training_placement_seeds,
                                               campaign.training_trials, plan=b, reach="teabag")
        else:
            missing[name] = "no option stands for the approach to the teabag"
    return task, approach, missing


def curve(campaign: Campaign, plans_by_name, task, approach, missing, result_of) -> dict:
    """Per size: the whole task's and the approach's successes and trials pooled over its subsets,
    with 95 % intervals, and each subset's own figures. ``result_of(job)`` gives an episode's record."""
    from skilligent.evaluation import wilson_interval

    n_task = len(campaign.training_scenarios) * len(campaign.training_placement_seeds) * campaign.training_trials
    n_approach = len(campaign.training_placement_seeds) * campaign.training_trials
    out = {}
    for n in campaign.training_sizes:
        names = [name for name in plans_by_name if name.startswith(f"n{n:02d}_")]
        point = {"subsets": {}}
        for what, episodes, trials in (("task", task, n_task), ("approach", approach, n_approach)):
            wins = total = 0
            for name in names:
                if name in episodes:  # every scenario's episodes as one
                    s = summarise([{**result_of(j), "scenario": what} for j in episodes[name]])[what]
                else:
                    s = {"trials": trials, "successes": 0, "failures": {missing.get(name, "?"): trials}}
                point["subsets"].setdefault(name, {})[what] = s
                wins, total = wins + s["successes"], total + s["trials"]
            point[what] = {"successes": wins, "trials": total, "rate": wins / total if total else 0.0,
                           "interval_95": [round(v, 4) for v in wilson_interval(wins, total)]}
        point["demos"] = {name: list(plans_by_name[name].keep) or "all" for name in names}
        out[str(n)] = point
    return out
