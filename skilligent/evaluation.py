"""Episodes and their evaluation: one scenario run by the agent, and many, in parallel.

The judge reads the task predicates (sim/predicates.py) after the episode; the agent never does.
Trials vary a scenario file's placement with a seeded stream of its own (placements the training
demos, drawn from another stream, did not use); the person's interventions move with the entity
they act on, so "put the teabag 10 cm nearer the robot" stays that in every trial.
"""
from __future__ import annotations

import time
from copy import deepcopy
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Sequence

import numpy as np

from modelio.bundle import forget, pack, unpack
from sim.bodies import FOOTPRINTS, QUARTER_TURN_GRASPS
from sim.noise import SensorModel
from sim.placements import WIDE, make_placements
from sim.predicates import predicates, teabag_graspable
from sim.robot_model import HAND_HALF_EXTENT
from sim.scenario import TARGET_FRAME, Scenario, load_scenario
from skilligent.agent import Agent
from skilligent.episode import run_episode
from skilligent.executor import Executor, Failed, Interrupted, make_executor
from skilligent.feasibility import teacher_serves
from skilligent.grasp_yaw import HandGeometry
from skilligent.model_folder import ModelFolder, load_model_folder
from skilligent.rules import DEFAULT_OUTLIERS, DEFAULT_RULES, rule_set
from skilligent.trace import Trace

# Trials draw placements from (EVAL_STREAM, seed): a stream the demonstrations (seed, 7919) never use.
EVAL_STREAM = 4241


@dataclass
class EpisodeResult:
    scenario: str
    trial: int
    success: bool
    cause: str  # "" on success, else the first failed check
    predicates: dict
    done: bool  # the agent said it was done
    sim_time: float
    wall_time: float
    skills: int  # skills started
    touched_teabag: bool

    def as_dict(self) -> dict:
        return dict(self.__dict__)


PLACEMENTS = ("random", "file", "wide")
REACHABLE = ("teabag",)  # the entities a plan's approach is judged on (:func:`run_scenario`)


def trial_scenario(scenario: Scenario, trial: int, seed: int = 0, placements: str = "random") -> Scenario:
    """``scenario`` as trial ``trial`` runs it: with that trial's placement (``random``: drawn from
    the demonstrated ranges; ``wide``: from ranges widened by :data:`sim.placements.WIDE` past each
    end; ``file``: the file's own), its ``fixed`` entities left where the
    file puts them, and every event's destination moved along with its frame's entity
    (:mod:`sim.scenario`). The trial's random moments and sensor noise are seeded by (seed, trial)."""
    _one_of("placements", placements, PLACEMENTS)
    out = deepcopy(scenario)
    out.seed = (int(seed), int(trial))  # the trial's random moments (``time_between`` triggers)
    if placements == "file":
        return out
    old = scenario.placement
    drawn = make_placements(trial + 1, seed * 7 + EVAL_STREAM, WIDE if placements == "wide" else 0.0)[trial].as_dict()
    out.placement = {e: (old[e] if e in scenario.fixed else drawn[e]) for e in old}
    for ev in out.events:
        for key, entity in TARGET_FRAME.items():  # destinations relative to their frame's entity
            frame = ev.params.get("frame", entity)
            if key in ev.params and frame != "table":
                ev.params[key] = (np.add(out.placement[frame], ev.params[key]) - np.asarray(old[frame])).tolist()
    return out


def judge(pred: dict, scenario: Scenario, touched_teabag: bool, done: bool) -> tuple[bool, str]:
    """Whether the episode served the tea, and if not, the first reason."""
    if any(ev.type == "insert_teabag" for ev in scenario.events) and touched_teabag:
        return False, "handled the teabag the person had put in"
    checks = [("teabag_in_cup", "teabag not in the cup"), ("cup_delivered", "cup not delivered"),
              ("kettle_upright", "kettle not upright")]
    for key, cause in checks:
        if not pred[key]:
            return False, cause
    if pred["water_in_cup_ml"] < 100.0:
        return False, "less than 100 mL poured"
    if pred["spilled_ml"] >= 10.0:
        return False, "spilled"
    if pred.get("poured_at_hand_ml", 0.0) >= 10.0:
        return False, "poured while the person's hand was at the cup"
    if not done:
        return False, "served, but did not stop"
    return True, ""


def hand_geometry() -> HandGeometry:
    """The simulated Panda hand's and the task entities' sizes (:mod:`skilligent.grasp_yaw`)."""
    return HandGeometry(*HAND_HALF_EXTENT, footprints=dict(FOOTPRINTS), turnable=QUARTER_TURN_GRASPS)


def run_scenario(models: ModelFolder, scenario: Scenario, name: str = "", trial: int = -1, recorder=None,
                 trace_path: str | Path | None = None, decay: float = 0.5, rules: Sequence[str] = DEFAULT_RULES,
                 mvp: str = "recursion", sensors: str = "models", plan: Sequence[str] = (),
                 reach: str = "", outliers: str = DEFAULT_OUTLIERS,
                 explain_at: Sequence[float] = ()) -> tuple[EpisodeResult, Trace]:
    """One episode; returns its result and trace (written to ``trace_path`` as CSV if given).
    ``decay``, ``rules``, ``mvp`` and ``outliers`` are the agent's (:class:`skilligent.agent.Agent`);
    ``sensors`` the base sensors the scenario's conditions apply to (:func:`base_sensors`). With a ``plan``
    (option ids), those skills run alone, in order, with no inference, and the episode succeeds if
    the teacher's grasp begun where the last one ended takes hold of ``reach``
    (:func:`sim.predicates.teabag_graspable`; the teabag is the one entity judged so). The ticks
    at or after the times ``explain_at`` are explained in ``trace.explanations`` (:mod:`skilligent.explain`)."""
    start = time.perf_counter()
    world = scenario.world(sensors=base_sensors(models, sensors), **models.physics)
    touched = {"teabag": False}

    def watch(w):  # the judge's eye, not the robot's
        touched["teabag"] = touched["teabag"] or w.fingers_touch("teabag")

    if any(ev.type == "insert_teabag" for ev in scenario.events):
        world.sample_hooks.append(watch)
    try:
        agent = Agent(models, world.ik, decay=decay, unavailable=scenario.unavailable_sensors, fk=world.fk, rules=rules,
                      mvp=mvp, plan=list(plan) if plan else None, hand=hand_geometry(), outliers=outliers,
                      explain_at=explain_at)
        trace = run_episode(agent, world, scenario, recorder)
        pred = predicates(world)
        if plan:
            _one_of("reach", reach, REACHABLE)
            pred["graspable"] = teabag_graspable(world)
    finally:
        world.close()
    if plan:
        ok = pred["graspable"] and agent.done
        cause = "" if ok else (f"closing the hand does not take hold of the {reach}" if agent.done else "plan not done")
    else:
        ok, cause = judge(pred, scenario, touched["teabag"], agent.done)
        if agent.gave_up and not ok:  # it stopped in a loop of its own (rule break_loops)
            cause = f"gave up in a loop: {cause}"
    result = EpisodeResult(name or scenario.name, trial, ok, cause, pred, agent.done, float(trace.t[-1]) if trace.t else 0.0,
                           time.perf_counter() - start, len(trace.skills()), touched["teabag"])
    if trace_path is not None:
        trace.to_csv(trace_path)
    return result, trace


SENSOR_BASES = ("models", "default", "perfect")


def _one_of(what: str, value: str, choices: tuple[str, ...]) -> None:
    if value not in choices:
        raise ValueError(f"{what} must be one of {choices}, got {value!r}")


def base_sensors(models: ModelFolder, which: str = "models") -> SensorModel:
    """The sensors a scenario's conditions apply to: those of the models' demonstrations
    (``models``), the default noisy ones (``default``) or perfect ones (``perfect``)."""
    _one_of("sensors", which, SENSOR_BASES)
    return {"models": models.sensors, "default": SensorModel(), "perfect": SensorModel.perfect()}[which]


_MODELS: dict = {}  # per worker: model folders by path, and by (path, graph file)
_FILES: dict[str, dict[str, str]] = {}  # per worker: where each bundle's files were unpacked, by digest


@dataclass(frozen=True)
class Job:
    """One episode of a campaign, as plain values a worker process can take: the models, the
    scenario and the graph are named by path and travel as their files' bytes
    (:mod:`modelio.bundle`), to be read and validated in the worker."""

    models_dir: str
    scenario_path: str
    trial: int
    seed: int
    decay: float
    rules: tuple[str, ...]
    mvp: str
    sensors: str
    placements: str
    graph: str = ""  # another motivation graph file for the models ("": their own)
    plan: tuple[str, ...] = ()  # options to execute alone, with no inference (:func:`run_scenario`)
    reach: str = ""  # the entity the plan must reach
    outliers: str = DEFAULT_OUTLIERS  # the agent's view of readings outside the learned ranges
    teacher: bool = False  # also ask whether the teacher serves at the placement (skilligent.feasibility)

    def files(self) -> list[str]:
        return [self.models_dir, self.scenario_path, *([self.graph] if self.graph else [])]


def _models(job: Job) -> ModelFolder:
    key = (job.models_dir, job.graph)
    if key not in _MODELS:
        if job.models_dir not in _MODELS:
            _MODELS[job.models_dir] = load_model_folder(job.models_dir)
        _MODELS[key] = _MODELS[job.models_dir].with_graph(job.graph) if job.graph else _MODELS[job.models_dir]
    return _MODELS[key]


def _job(bundle: dict, job: Job) -> dict:
    """A worker's episode: ``job``'s files taken from ``bundle`` (unpacked once per worker)."""
    where = _FILES.get(bundle["digest"])
    # A long-lived worker may outlive a copy, and bundles of the same bytes may name their files
    # differently (the digest is of the contents): unpack again unless this copy has the job's names.
    if where is None or any(f not in where for f in job.files()) or not Path(where[job.models_dir]).exists():
        where = _FILES[bundle["digest"]] = unpack(bundle)
    local = replace(job, models_dir=where[job.models_dir], scenario_path=where[job.scenario_path],
                    graph=where[job.graph] if job.graph else "")
    scenario = trial_scenario(load_scenario(local.scenario_path), job.trial, job.seed, job.placements)
    models = _models(local)
    result, _ = run_scenario(models, scenario, Path(job.scenario_path).stem, job.trial,
                             decay=job.decay, rules=job.rules, mvp=job.mvp, sensors=job.sensors, plan=job.plan,
                             reach=job.reach, outliers=job.outliers)
    out = {**result.as_dict(), "seed": job.seed}
    if job.teacher:
        out["teacher_served"] = teacher_serves(scenario.placement, job.seed, job.trial, models.physics)
    return out


def evaluate(models_dir: str | Path, scenario_paths: list[str | Path], trials: int, seed: int | Sequence[int] = 0,
             workers: int | None = None, progress=None, decay: float = 0.5, rules: Sequence[str] = DEFAULT_RULES,
             mvp: str = "recursion", sensors: str = "models", placements: str = "random", graph: str = "",
             executor: Executor | None = None, outliers: str = DEFAULT_OUTLIERS, teacher: bool = False) -> list[dict]:
    """``trials`` episodes of every scenario for every placement seed in ``seed`` (one or several
    independent sets of placements), on ``executor`` (:mod:`skilligent.executor`; by default a
    local pool of ``workers`` processes, every core if None); ``decay``, ``rules``, ``mvp`` and
    ``outliers`` are the agent's, ``sensors`` the base of the scenarios' sensor conditions (:func:`base_sensors`),
    ``placements`` how trials place the entities (:func:`trial_scenario`), ``graph`` a motivation
    graph file used instead of the models' own (:meth:`ModelFolder.with_graph`). With ``teacher``
    every result also says whether the scripted teacher serves at its placement
    (``teacher_served``, :mod:`skilligent.feasibility`)."""
    seeds = [seed] if isinstance(seed, (int, np.integer)) else list(seed)
    rules = rule_set(rules)
    _one_of("sensors", sensors, SENSOR_BASES)  # before any worker starts
    _one_of("placements", placements, PLACEMENTS)
    if graph:  # a bad graph file is reported before any worker starts
        load_model_folder(models_dir).with_graph(graph)
    jobs = [Job(str(models_dir), str(p), k, int(s), decay, rules, mvp, sensors, placements, str(graph),
                outliers=outliers, teacher=teacher) for s in seeds
            for p in scenario_paths for k in range(trials)]
    if executor is not None:
        return run_jobs(jobs, executor, progress)
    with make_executor(workers) as own:
        return run_jobs(jobs, own, progress)


def campaign_episodes(models_dir: str | Path, scenarios, placement_seeds, trials: int, decay: float = 0.5,
                      graph: str = "", plan: Sequence[str] = (), reach: str = "") -> list[Job]:
    """Every trial of every scenario on every placement seed, with the default decision (the
    paper's campaigns), on the models in ``models_dir``; ``graph``, ``plan`` and ``reach`` as in :class:`Job`."""
    return [Job(str(models_dir), str(sc), k, p, decay, tuple(DEFAULT_RULES), "recursion", "models", "random",
                str(graph), tuple(plan), reach) for sc in scenarios for p in placement_seeds for k in range(trials)]


def run_jobs(jobs: Sequence[Job], executor: Executor, progress=None, on_result=None) -> list[dict]:
    """Run episodes on ``executor``; results in the jobs' order. Every file the jobs name is packed
    once and sent to the workers as bytes. ``progress(done, total)`` and ``on_result(job, result)``
    are told as each one finishes (a campaign keeps finished episodes even when interrupted:
    :class:`Interrupted`). An episode whose worker died twice is an error record
    (:func:`error_record`), counted apart from the trials."""
    bundle = pack(path for job in jobs for path in job.files())
    done = 0

    def record(job: Job, res) -> dict:
        return error_record(job, res) if isinstance(res, Failed) else res

    def finished(job: Job, res) -> None:
        nonlocal done
        done += 1
        if on_result:
            on_result(job, record(job, res))
        if progress:
            progress(done, len(jobs))

    try:
        results = executor.map(_job, jobs, bundle, finished)
    except Interrupted as stop:
        raise Interrupted([record(jobs[i], r) for i, r in zip(stop.indices, stop.results)], stop.indices) from None
    finally:
        forget(bundle)  # this machine's copy (a cluster's nodes keep theirs in their temporary folder)
    return [record(job, r) for job, r in zip(jobs, results)]


def error_record(job: Job, failed: Failed) -> dict:
    """An episode that could not run (its worker died twice), as a record the summaries count apart."""
    return {"scenario": Path(job.scenario_path).stem, "trial": job.trial, "seed": job.seed, "error": failed.cause}


def summarise(results: list[dict]) -> dict:
    """Per scenario: trials, successes, rate, its 95 % interval, failures by cause, mean simulated
    time, and the episodes that could not run (``errors``: not trials, neither success nor failure);
    with the teacher's check, how many placements it serves and the robot's successes on those.
    Nothing here depends on the machine, so the same episodes summarise to the same bytes anywhere."""
    out = {}
    for r in results:
        s = out.setdefault(r["scenario"], {"trials": 0, "successes": 0, "failures": {}, "sim_time": 0.0, "errors": 0})
        if "error" in r:
            s["errors"] += 1
            continue
        s["trials"] += 1
        s["successes"] += int(r["success"])
        if not r["success"]:
            s["failures"][r["cause"]] = s["failures"].get(r["cause"], 0) + 1
        s["sim_time"] += r["sim_time"]
        if "teacher_served" in r:  # the placements the teacher serves, and the robot's success there
            s["teacher_served"] = s.get("teacher_served", 0) + int(r["teacher_served"])
            s["successes_where_teacher_served"] = (s.get("successes_where_teacher_served", 0)
                                                   + int(r["teacher_served"] and r["success"]))
    for s in out.values():
        s["rate"] = s["successes"] / s["trials"] if s["trials"] else 0.0
        s["interval_95"] = [round(v, 4) for v in wilson_interval(s["successes"], s["trials"])]
        s["sim_time"] = round(s["sim_time"] / max(s["trials"], 1), 2)
    return out


def split_timing(results: list[dict]) -> tuple[list[dict], list[float]]:
    """Episode records without their wall-clock time (which no seed fixes), and those times."""
    return [{k: v for k, v in r.items() if k != "wall_time"} for r in results], [r.get("wall_time", 0.0) for r in results]


def wilson_interval(successes: int, trials: int, z: float = 1.959964) -> tuple[float, float]:
    """Wilson score interval of a success rate (95 % for the default z). Unlike the normal
    approximation it stays inside [0, 1] and is not empty at 0 or n successes, where a closed loop
    that serves every trial lives."""
    if trials <= 0:
        return 0.0, 1.0
    p = successes / trials
    d = 1.0 + z * z / trials
    centre = (p + z * z / (2 * trials)) / d
    half = z * np.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / d
    # The ends are exact at 0 and n successes (rounding would leave 1 - 1e-16).
    lo = 0.0 if successes == 0 else max(0.0, float(centre - half))
    hi = 1.0 if successes == trials else min(1.0, float(centre + half))
    return lo, hi


def table(summary: dict) -> str:
    """The success table of a :func:`summarise` summary, one row per scenario."""
    w = max([20] + [len(name) for name in summary])
    lines = [f"{'scenario':<{w}} {'trials':>6} {'success':>8} {'rate':>6} {'95% interval':>13}  failures by cause"]
    for name, s in summary.items():
        causes = ", ".join(f"{c} x{n}" for c, n in sorted(s["failures"].items(), key=lambda cn: -cn[1])) or "-"
        lo, hi = s["interval_95"]
        interval = f"{lo:.0%}-{hi:.0%}"
        errors = f" ({s['errors']} could not run)" if s.get("errors") else ""
        lines.append(f"{name:<{w}} {s['trials']:>6} {s['successes']:>8} {s['rate']:>6.0%} {interval:>13}  {causes}{errors}")
    for name, s in summary.items():
        if "teacher_served" in s:
            n, k = s["teacher_served"], s["successes_where_teacher_served"]
            lo, hi = wilson_interval(k, n)
            lines.append(f"{name}: the teacher serves {n} of {s['trials']} placements; the robot {k} of those "
                         f"({k / max(n, 1):.0%}, {lo:.0%}-{hi:.0%})")
    return "\n".join(lines)
