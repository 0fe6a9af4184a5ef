"""The paper's experiments, from demonstrations to one JSON of every number (``skilligent paper``).

Steps, each resumable (its output in the campaign folder is reused, never redone):

1. demonstrations per demo seed (``DIR/demos/seed_K``, kept once its index is written);
2. models per demo seed (``DIR/models/seed_K``) and that seed's Table I (``DIR/table1_seed_K.json``):
   tuples, clusters with their effect patterns, counts and primitives, and the clusters' purity
   against the teacher's labels, which only this evaluation reads (the truth files);
3. the perturbation table: every scenario of the campaign on every seed's models;
4. the sensitivity of MVP's decay d, on the first seed's models;
5. Fig. 9(b): the paper's four motivation-graph types (:mod:`skilligent.graph_types`, written into
   the first seed's model folder, ``graphs/``), in a normal and an abnormal situation;
6. Fig. 9(a): models from subsets of the first seed's demos (``DIR/models/train_nNN_sK``, learned in
   step 2's jobs), the whole task and the approach to the teabag alone (:mod:`skilligent.training_curve`);
7. affordance quality per demo seed on its held-out placements (``DIR/quality_seed_K.json``,
   :mod:`skilligent.held_out`): calibration, hidden sensor nodes, effect prediction.

Episodes are appended to ``DIR/episodes.jsonl`` as they finish, keyed by everything that defines
them, so an interrupted campaign reruns only what did not finish. :mod:`skilligent.paper_report`
turns ``DIR/results.json`` into the report and its figures.
"""
from __future__ import annotations

import json
from collections import Counter
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from modelio import atomic_write_text, replace_folder
from modelio.bundle import pack, read_tree, unpack, write_tree
from skilligent import training_curve
from skilligent.campaign import Campaign
from skilligent.evaluation import Job, campaign_episodes, run_jobs, summarise
from skilligent.executor import Executor, Failed

# The paper's figures: Table I's tuples and clusters; Fig. 9(b), "above 75 % on average even with
# the abnormal graphs".
PAPER = {"tuples": 700, "clusters": 31, "graphs_average": 0.75}


def job_key(job: Job) -> str:
    """Everything that defines an episode, as one string (files by their names, so that a campaign
    folder that moved still knows its episodes)."""
    d = asdict(job)
    for key in ("scenario_path", "models_dir", "graph"):
        d[key] = Path(d[key]).name
    return json.dumps(d, sort_keys=True)


def run_campaign(campaign: Campaign, out: str | Path, executor: Executor,
                 say: Callable[[str], None] = lambda s: None, progress_for: Callable[[str], Callable] | None = None) -> dict:
    """Run every step of ``campaign`` into ``out`` on ``executor`` (:mod:`skilligent.executor`);
    returns (and writes) ``out/results.json``. ``progress_for(what)`` gives each step's
    ``progress(done, total)`` callback."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    progress_for = progress_for or (lambda what: None)
    for seed in campaign.demo_seeds:
        _demos(campaign, out, seed, executor, say, progress_for("demos"))
    seed_plans = [LearnPlan(out / "models" / f"seed_{s}", out / f"table1_seed_{s}.json", s, out / "demos" / f"seed_{s}")
                  for s in campaign.demo_seeds]
    train_plans = training_curve.plans(campaign, out, seed_plans[0])
    learn_into([*seed_plans, *train_plans.values()], executor, say, progress_for("model sets"))
    tables = _tables(seed_plans)
    quality = _quality(campaign, out, executor, say, progress_for("quality"))
    cache = EpisodeCache(out / "episodes.jsonl")
    models = {seed: str(out / "models" / f"seed_{seed}") for seed in campaign.demo_seeds}
    first = models[campaign.demo_seeds[0]]
    graph_files = _graph_types(out, campaign)
    pert = [job for s in campaign.demo_seeds
            for job in campaign_episodes(models[s], campaign.scenarios, campaign.placement_seeds, campaign.trials)]
    dec = [job for d in campaign.decays for job in campaign_episodes(first, campaign.decay_scenarios,
                                                             campaign.decay_placement_seeds, campaign.decay_trials, d)]
    gra = [job for t in campaign.graph_types for job in campaign_episodes(first, campaign.graph_scenarios,
                                                                  campaign.graph_placement_seeds, campaign.graph_trials,
                                                                  graph=graph_files[t])]
    task, approach, missing = training_curve.jobs(campaign, train_plans)
    curve = [job for jobs in (*task.values(), *approach.values()) for job in jobs]
    every = pert + dec + gra + curve
    say(f"{len(pert)} perturbation, {len(dec)} decay, {len(gra)} graph-type and {len(curve)} training-curve "
        f"episodes ({cache.count(every)} already done)")
    cache.run(every, executor, progress_for("episodes"))
    results = {
        "campaign": campaign.as_dict(),
        "table1": tables,
        "paper": PAPER,
        "perturbations": {str(s): summarise([cache.get(j) for j in pert if j.models_dir == models[s]])
                          for s in campaign.demo_seeds},
        "perturbations_pooled": summarise([cache.get(j) for j in pert]),
        "decay": {str(d): summarise([cache.get(j) for j in dec if j.decay == d]) for d in campaign.decays},
        "graphs": {t: summarise([cache.get(j) for j in gra if j.graph == graph_files[t]]) for t in campaign.graph_types},
        "training": training_curve.curve(campaign, train_plans, task, approach, missing, cache.get),
        "quality": quality,
    }
    atomic_write_text(out / "results.json", json.dumps(results, indent=1) + "\n")
    return results


def _quality(campaign: Campaign, out: Path, executor: Executor, say, progress) -> dict[str, dict]:
    """Every demo seed's affordance quality on its held-out placements (computed once, kept in
    ``DIR/quality_seed_K.json``); demos that cannot give it record why."""
    path = {s: out / f"quality_seed_{s}.json" for s in campaign.demo_seeds}
    todo = [s for s in campaign.demo_seeds if not path[s].exists()]
    if todo:
        say(f"affordance quality on held-out placements, {len(todo)} demo seed{'s' if len(todo) > 1 else ''}")
        done = []

        def keep(job, result) -> None:
            if isinstance(result, Failed):
                raise RuntimeError(f"affordance quality of demo seed {job[0]}: {result.cause}")
            atomic_write_text(path[job[0]], json.dumps(result, indent=1) + "\n")
            done.append(job[0])
            if progress:
                progress(len(done), len(todo))

        executor.map(quality_job, [(s, pack([out / "demos" / f"seed_{s}"])) for s in todo], None, keep)
    return {str(s): json.loads(path[s].read_text()) for s in campaign.demo_seeds}


def quality_job(context, job: tuple[int, dict]) -> dict:
    """A worker's affordance quality: ``job`` is (demo seed, its demo folder as a bundle)."""
    import tempfile

    from skilligent.held_out import affordance_quality, held_out_tuples

    with tempfile.TemporaryDirectory(prefix="skilligent-quality-") as tmp:
        folder = Path(next(iter(unpack(job[1], Path(tmp) / "demos").values())))
        try:
            return affordance_quality(*held_out_tuples(folder))
        except ValueError as err:  # one placement only, or too few demos to learn from
            return {"error": str(err)}


class EpisodeCache:
    """Finished episodes, one JSON line each ({key, result}); appended as they finish."""

    def __init__(self, path: Path):
        self.path = path
        self.done: dict[str, dict] = {}
        if path.exists():
            for line in path.read_text().splitlines():
                try:
                    entry = json.loads(line)
                    self.done[entry["key"]] = entry["result"]
                except (ValueError, KeyError, TypeError):
                    continue  # a line cut short by an interruption: that episode runs again

    def count(self, jobs) -> int:
        return sum(job_key(j) in self.done for j in jobs)

    def get(self, job: Job) -> dict:
        return self.done[job_key(job)]

    def run(self, jobs, executor: Executor, progress) -> None:
        todo = [j for j in jobs if job_key(j) not in self.done]
        if not todo:
            return
        with self.path.open("a") as f:
            def keep(job, result):
                self.done[job_key(job)] = result
                f.write(json.dumps({"key": job_key(job), "result": result}) + "\n")
                f.flush()

            run_jobs(todo, executor, progress, keep)


def _graph_types(out: Path, campaign: Campaign) -> dict[str, str]:
    """The graph-type files over the first seed's options (written once)."""
    from skilligent.graph_types import write_graph_types

    seed = campaign.demo_seeds[0]
    folder = out / "models" / f"seed_{seed}"
    files = {t: folder / "graphs" / f"{t}.yaml" for t in campaign.graph_types}
    if not all(f.exists() for f in files.values()):
        write_graph_types(folder, out / "demos" / f"seed_{seed}")
    return {t: str(f) for t, f in files.items()}


def _demos(campaign: Campaign, out: Path, seed: int, executor: Executor, say, progress) -> Path:
    from sim.generate import generate_demos

    where = out / "demos" / f"seed_{seed}"
    if not (where / "index.yaml").exists():
        say(f"demonstrations, seed {seed}: {campaign.configs} x {campaign.per_config}")
        generate_demos(where, campaign.configs, campaign.per_config, seed, executor, progress)
    return where


def _tables(plans) -> dict[str, dict]:
    """Every demo seed's Table I; demos of a seed that cannot be learned from stop the campaign."""
    tables = {str(p.seed): json.loads(p.table.read_text()) for p in plans}
    for seed, table in tables.items():
        if "error" in table:
            raise RuntimeError(f"learning from demo seed {seed}'s demonstrations: {table['error']}")
    return tables


@dataclass(frozen=True)
class LearnPlan:
    """A model folder to learn (with its Table I) from a demo folder's demos (``keep``: their ids,
    all by default)."""

    folder: Path
    table: Path
    seed: int
    demos: Path
    keep: tuple[str, ...] = ()

    def done(self) -> bool:
        return self.table.exists() and ((self.folder / "manifest.yaml").exists() or
                                        "error" in json.loads(self.table.read_text()))

    def bundle(self) -> dict:
        ids = set(self.keep)
        return pack([self.demos], None if not ids else lambda rel: Path(rel).stem in ids and rel.count("/") <= 1)


def learn_into(plans: list[LearnPlan], executor: Executor, say, progress) -> None:
    """Learn every plan not done yet, as parallel jobs: each takes its demos as bytes and returns
    its model folder as bytes, written here whole or not at all, and its Table I. Demos that
    cannot be learned from (too few, say) leave a Table I holding only the error."""
    todo = list({p.folder: p for p in plans if not p.done()}.values())  # a folder planned twice is learned once
    if not todo:
        return
    say(f"learning {len(todo)} model set{'s' if len(todo) > 1 else ''}")
    learned = []

    def keep(job, result) -> None:
        plan = todo[job[0]]
        if isinstance(result, Failed):
            raise RuntimeError(f"learning {plan.folder.name}: {result.cause}")
        if "models" in result:
            replace_folder(plan.folder, lambda tmp: write_tree(tmp, result["models"]))
        atomic_write_text(plan.table, json.dumps(result["table"], indent=1) + "\n")
        learned.append(plan)
        if progress:
            progress(len(learned), len(todo))

    executor.map(learn_job, [(k, p.seed, p.bundle()) for k, p in enumerate(todo)], None, keep)


def learn_job(context, job: tuple[int, int, dict]) -> dict:
    """A worker's learning: ``job`` is (index, learning seed, a demo folder as a bundle); returns
    the model folder's files as bytes and its Table I, or only ``{"table": {"error": why}}`` when
    the demos cannot be learned from."""
    import tempfile

    from sim.demo_format import load_demo_folder
    from skilligent.model_folder import write_model_folder
    from skilligent.pipeline import learn_models

    _, seed, bundle = job
    with tempfile.TemporaryDirectory(prefix="skilligent-learn-") as tmp:
        demo_folder = Path(next(iter(unpack(bundle, Path(tmp) / "demos").values())))
        demos = load_demo_folder(demo_folder)
        try:
            models = learn_models(demos, seed=seed)
        except ValueError as err:  # e.g. too few demonstrations for a primitive or a cluster
            return {"table": {"error": str(err), "demos": len(demos)}}
        write_model_folder(Path(tmp) / "models", models, demos, seed)
        return {"models": read_tree(Path(tmp) / "models"), "table": table_one(models, demos, demo_folder)}

def table_one(models, demos, demo_folder: Path) -> dict:
    """Table I: tuples and clusters (pattern, count, primitives), with each cluster's teacher
    labels and the purity against them (each tuple's label: the teacher's segment holding the
    learned segment's middle sample; evaluation only)."""
    from sim.demo_format import load_truth

    teacher = []
    for k, d in enumerate(demos):
        truth = load_truth(demo_folder, d.id)["segments"]
        for a, b in models.library.segments_[k]:
            mid = (int(a) + int(b)) // 2
            teacher.append(next((s["label"] for s in truth if s["start"] <= mid < s["end"]), truth[-1]["label"]))
    clustering = models.learner.clustering_
    rows = []
    for k, (pattern, members) in enumerate(zip(clustering.patterns_, clustering.members_)):
        labels = Counter(teacher[i] for i in members)
        rows.append({"cluster": k, "count": int(len(members)), "pattern": pattern,
                     "primitives": dict(clustering.label_counts_[k].most_common()),
                     "teacher_labels": dict(labels.most_common()),
                     "affordance": models.learner.affordance_of_cluster(k) is not None})
    purity = sum(max(r["teacher_labels"].values()) for r in rows) / max(len(teacher), 1)
    return {"tuples": len(models.tuples), "clusters": len(rows),
            "affordances": len(models.learner.affordances_),
            "variables": [v.name for v in models.variables],
            "purity_teacher": round(float(purity), 4),
            "purity_primitives": round(float(clustering.purity_), 4),
            "teacher_labels": sorted(set(teacher)), "rows": rows,
            "demos": len(demos), "primitives": len(models.library.primitives_),
            "mean_tuples_per_demo": round(float(np.mean([len(s) for s in models.library.segments_])), 2)}
