"""Command line: thin verbs over the pipeline."""
from __future__ import annotations

import argparse
import sys

from skilligent.rules import DEFAULT_RULES, RULES  # no heavy imports: the parser names them


PLACEMENTS = ("random", "file", "wide")  # skilligent.evaluation.PLACEMENTS (not imported here: it loads pybullet)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="skilligent", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    demo = sub.add_parser("demo", help="segment synthetic demonstrations, learn DMPs, write files and plots")
    demo.add_argument("--out", default="out", help="output folder")
    demo.add_argument("--seed", type=int, default=0)
    demo.add_argument("--demos", type=int, default=5, help="number of demonstrations")
    demo.add_argument("--noise", type=float, default=0.005, help="sensor noise, rad")
    demos = sub.add_parser("demos", help="generate demonstrations of the tea service in pybullet")
    demos.add_argument("--out", required=True, help="output folder")
    demos.add_argument("--configs", type=_positive, default=10, help="placements of the entities")
    demos.add_argument("--per-config", type=_positive, default=5, help="demonstrations per placement")
    demos.add_argument("--seed", type=int, default=0)
    _campaign_options(demos)
    demos.add_argument("--coupled-fingers", action="store_true",
                       help="couple the fingers by a gear, as the real Panda hand (sim.world.TeaWorld)")
    demos.add_argument("--box-finger-pads", action="store_true",
                       help="fingers that collide as boxes over their pads (sim.robot_model)")
    demos.add_argument("--orders", nargs="+", choices=["teabag_first", "water_first"], default=["teabag_first"],
                       help="the orders the teacher serves in, one drawn per demo (default: teabag first; sim.teacher)")
    demos.add_argument("--style", choices=["classic", "varied"], default="classic",
                       help="varied: approaches from varied sides and heights, pauses, corrected attempts; "
                            "classic (default): the single-direction teacher")
    demos.add_argument("--sensors", choices=["perfect", "default"], default="perfect",
                       help="what the robot's sensors record: perfect (default) or the default noisy ones "
                            "(sim.noise: motion-capture noise and occlusions, contact flicker, a load cell)")
    learn = sub.add_parser("learn", help="learn primitives, affordances and the motivation graph from demos")
    learn.add_argument("demos", help="a folder of demonstrations (docs/data-format.md)")
    learn.add_argument("--out", required=True, help="the model folder to write")
    learn.add_argument("--seed", type=int, default=0)
    learn.add_argument("--relations", nargs="+", metavar="RELATION",
                       help="the entity-pair relations that are variables: distance (always) and horizontal "
                            "(the pair's distance seen from above as well); default: both")
    learn.add_argument("--precondition", choices=["pooled", "per_action"], default="pooled",
                       help="an affordance of several primitives: one precondition P(Z) over them all "
                            "(default, the paper's) or one per primitive, P(Z | a) (affordance.learning)")
    learn.add_argument("--gripper-acts", choices=["inside", "bound"], default="inside",
                       help="inside (default): no boundary splits an opening or closing of the gripper; "
                            "bound: each also starts and ends its primitive (motion.ramps)")
    run = sub.add_parser("run", help="one episode of a scenario with learned models")
    run.add_argument("--models", default="models/tea_service", help="a model folder")
    run.add_argument("--scenario", required=True, help="a scenario file (sim/scenarios/*.yaml)")
    run.add_argument("--record", help="render the episode to this GIF")
    run.add_argument("--trace", help="write the trace (mhat, m, skills, events per tick) to this CSV")
    run.add_argument("--plot", help="plot motivation over time to this PNG")
    run.add_argument("--explain", nargs="+", type=float, default=[], metavar="T",
                     help="at the first decision tick at or after each time T (s): the running, the "
                          "demonstrated next and the most motivated options, each with the variables "
                          "that keep it from being afforded and their readings (skilligent.explain)")
    run.add_argument("--trial", type=int, default=-1, help="use trial N's randomised placement (default: the file's)")
    run.add_argument("--seed", type=int, default=0, help="the placement seed of --trial (as in eval --seed)")
    run.add_argument("--placements", choices=PLACEMENTS, default="random",
                     help="how --trial places the entities (as in eval --placements)")
    ev = sub.add_parser("eval", help="many episodes of scenarios, in parallel, with a success table")
    ev.add_argument("--models", default="models/tea_service", help="a model folder")
    ev.add_argument("--scenarios", default="sim/scenarios", help="a folder of scenario files, or one file")
    ev.add_argument("--trials", type=_positive, default=50, help="randomised trials per scenario")
    ev.add_argument("--seed", type=int, nargs="+", default=[0],
                    help="seed of the trials' placements; several pool independent sets (N trials each)")
    _campaign_options(ev)
    ev.add_argument("--json", help="write every episode's result and the summary to this JSON file")
    ev.add_argument("--decay", type=float, default=0.5, help="MVP decay d")
    ev.add_argument("--rules", nargs="*", default=None, metavar="RULE",
                    help=f"the decision rules on top of the highest-m choice (default: {' '.join(DEFAULT_RULES)}; "
                         f"known: {' '.join(RULES)})")
    ev.add_argument("--without", nargs="+", default=[], metavar="RULE", help="rules to switch off (ablation)")
    ev.add_argument("--sensors", choices=["models", "default", "perfect"], default="models",
                    help="the sensors the scenarios' conditions apply to: the models' demos' own (default), "
                         "the default noisy ones, or perfect ones")
    ev.add_argument("--placements", choices=PLACEMENTS, default="random",
                    help="trials' placements: drawn from the demonstrated ranges (random), the scenario file's own "
                         "(file), or drawn from ranges widened by half their width past each end (wide)")
    ev.add_argument("--teacher", action="store_true",
                    help="also run the scripted teacher at every trial's placement and report the robot's success "
                         "on the placements the teacher serves (evaluation only)")
    ev.add_argument("--graph", default="", help="a motivation graph file to use instead of the models' own "
                                                "(GraphML, YAML, or a letter graph: models/tea_service/graphs/)")
    ev.add_argument("--mvp", choices=["recursion", "source"], default="recursion",
                    help="motivation from the active option: the paper's recursion (default) or the source variant")
    ev.add_argument("--outliers", choices=["placement", "successors", "reading"], default=None,
                    help="distances outside an option's learned range: one surprise per placement whose probability "
                         "the demonstrated next steps give (successors, the default), one of fixed probability "
                         "(placement), or one per reading")
    tea = sub.add_parser("tea-service", help="the main job: demos, learning and evaluation, end to end")
    tea.add_argument("--demos", default="data/demos", help="demo folder (generated if it has no demos)")
    tea.add_argument("--models", default="data/models", help="model folder to learn into")
    tea.add_argument("--trials", type=_positive, default=50, help="randomised trials per scenario")
    tea.add_argument("--seed", type=int, default=0)
    _campaign_options(tea)
    tea.add_argument("--json", default="data/tea_service.json", help="where the results go")
    paper = sub.add_parser("paper", help="the paper's experiments, from demonstrations to report.md and figures")
    paper.add_argument("--out", required=True, help="the campaign folder (finished steps and episodes are kept)")
    paper.add_argument("--campaign", default=None, help="a campaign file (default: experiments/paper.yaml)")
    paper.add_argument("--quick", action="store_true", help="the campaign's reduced quick block (a smoke run)")
    paper.add_argument("--plot-only", action="store_true", help="rebuild report.md and the figures from results.json")
    _campaign_options(paper)
    render = sub.add_parser("render", help="replay a recorded demo and render it to a GIF or PNG frames")
    render.add_argument("demo", help="a demo manifest (.yaml)")
    render.add_argument("--out", required=True, help="a .gif file, or a folder for PNG frames")
    render.add_argument("--every", type=int, default=2, help="render every n-th 25 Hz sample")
    args = parser.parse_args(argv)
    verbs = {"demo": _motion_demo, "demos": _demos, "render": _render, "learn": _learn, "run": _run, "eval": _eval,
             "tea-service": _tea_service, "paper": _paper}
    from modelio import ModelFileError

    try:
        return verbs[args.command](args)
    except (ModelFileError, UsageError, FileNotFoundError, IsADirectoryError, NotADirectoryError) as err:
        # A user's mistake (a bad or missing file) is one line; anything else is a bug and shows its traceback.
        print(f"skilligent {args.command}: error: {err}", file=sys.stderr)
        return 2


class UsageError(Exception):
    """A value the user gave that the command cannot use (printed as one line, exit 2)."""


def _campaign_options(p: argparse.ArgumentParser) -> None:
    """Where a campaign runs and what it says while it does (skilligent.executor, skilligent.progress)."""
    p.add_argument("--workers", type=_positive, default=None,
                   help="local processes (default: every core); with --cluster auto, the CPUs of the local Ray")
    p.add_argument("--cluster", default=None, metavar="ADDRESS",
                   help="run on Ray: 'auto' (RAY_ADDRESS if set, else a local Ray started here) or ray://HOST:PORT "
                        "(needs the optional extra: pip install -e '.[cluster]')")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")


def _executor(args):
    """The executor ``args`` ask for; a missing Ray or an unreachable cluster is a usage error."""
    from skilligent.executor import ClusterUnavailable, make_executor

    try:
        return make_executor(args.workers, args.cluster)
    except ClusterUnavailable as err:
        raise UsageError(str(err)) from None


def _progress(args, what: str = "episodes"):
    from skilligent.progress import Progress

    return Progress(what, quiet=args.quiet)


def _render_target(path: str) -> None:
    """A GIF or a folder of frames, or UsageError before anything runs (sim.render)."""
    from sim.render import Recorder

    try:
        Recorder.check_target(path)
    except ValueError as err:
        raise UsageError(str(err)) from None


def _positive(text: str) -> int:
    """argparse type: an integer of at least 1."""
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def _motion_demo(args) -> int:
    from skilligent.motion_demo import run_motion_demo

    run_motion_demo(args.out, seed=args.seed, n_demos=args.demos, noise=args.noise)
    return 0


def _stage(start: float):
    """A progress callback for learning: each stage on stderr with the seconds since ``start``."""
    import time

    def say(stage: str) -> None:
        print(f"[{time.perf_counter() - start:6.1f} s] {stage}", file=sys.stderr, flush=True)

    return say


def _demos(args) -> int:
    import time

    from sim.generate import generate_demos
    from sim.noise import SensorModel
    from sim.physics import PHYSICS_DEFAULTS

    from skilligent.executor import Interrupted

    start = time.perf_counter()
    try:
        with _executor(args) as executor:
            # One flag per physics setting, named after it.
            summary = generate_demos(args.out, args.configs, args.per_config, args.seed, executor, _progress(args, "demos"),
                                     physics={name: getattr(args, name) for name in PHYSICS_DEFAULTS},
                                     orders=args.orders, style=args.style,
                                     sensors=SensorModel() if args.sensors == "default" else None)
    except Interrupted as stop:
        print(f"\ninterrupted: {len(stop.results)} demonstrations written to {args.out} (no index.yaml)", file=sys.stderr)
        return 130
    for demo_id, cause in summary["lost"].items():
        print(f"{demo_id}: not recorded: {cause}", file=sys.stderr)
    print(f"{summary['complete']}/{summary['demos']} demonstrations complete the task, "
          f"written to {summary['out']} in {time.perf_counter() - start:.1f} s")
    return 0 if summary["complete"] == summary["demos"] else 1


def _learn(args) -> int:
    import time

    from sim.demo_format import load_demo_folder
    from skilligent.model_folder import write_model_folder
    from skilligent.pipeline import learn_models
    from skilligent.relations import DEFAULT_RELATIONS, relation_set

    try:
        relations = relation_set(args.relations or DEFAULT_RELATIONS)
    except ValueError as err:
        raise UsageError(str(err)) from None
    start = time.perf_counter()
    demos = load_demo_folder(args.demos)
    models = learn_models(demos, seed=args.seed, progress=_stage(start), relations=relations,
                          precondition=args.precondition, ramp_bounds=args.gripper_acts == "bound")
    manifest = write_model_folder(args.out, models, demos, args.seed)
    print(models.learner.clustering_.table())
    print(f"{len(models.library.primitives_)} primitives, {len(models.learner.affordances_)} affordances from "
          f"{len(demos)} demos in {time.perf_counter() - start:.1f} s; manifest {manifest}")
    return 0


def _run(args) -> int:
    from sim.render import Recorder
    from sim.scenario import load_scenario
    from skilligent.evaluation import run_scenario, trial_scenario
    from skilligent.model_folder import load_model_folder

    if args.record:
        _render_target(args.record)
    models = load_model_folder(args.models)
    scenario = load_scenario(args.scenario)
    if args.trial >= 0:
        scenario = trial_scenario(scenario, args.trial, args.seed, args.placements)
    recorder = Recorder(every=2) if args.record else None
    result, trace = run_scenario(models, scenario, trace_path=args.trace, recorder=recorder, explain_at=args.explain)
    # Skills, the person's interventions and the robot's yields, in the order they happened.
    for t, e, running in zip(trace.t, trace.events, trace.running):
        for tag in e.split("; ") if e else ():
            if tag.startswith(("start ", "preempt ")):
                print(f"{t:6.2f} s  {running}")
            elif not tag.startswith("complete "):
                print(f"{t:6.2f} s  {tag}")
    for explanation in trace.explanations:
        print("\n".join(explanation.lines()))
    if recorder is not None:
        print(f"recorded {len(recorder.frames)} frames to {recorder.save(args.record)}")
    outcome = f"{'served' if result.success else 'FAILED: ' + result.cause} in {result.sim_time:.1f} s of simulated time"
    if args.plot:
        from skilligent.trace_plot import plot_trace

        trial = f", trial {args.trial} (seed {args.seed})" if args.trial >= 0 else ""
        print(f"motivation plot: {plot_trace(trace, args.plot, title=f'{scenario.name}{trial}: {outcome}')}")
    print(f"{outcome} ({result.wall_time:.1f} s wall), {result.skills} skills; predicates {result.predicates}")
    return 0 if result.success else 1


def _scenario_paths(where: str) -> list:
    from pathlib import Path

    p = Path(where)
    return sorted(p.glob("*.yaml")) if p.is_dir() else [p]


def _checked_scenarios(paths) -> list:
    """``paths``, each loaded once: a bad or missing scenario is reported before any executor
    starts or any model loads."""
    from sim.scenario import load_scenario

    if not paths:
        raise FileNotFoundError("no scenario files (*.yaml) found")
    for path in paths:
        load_scenario(path)
    return list(paths)


def _evaluate(models: str, paths, trials: int, seed: int | list[int], executor, progress, json_path, decay: float = 0.5,
              rules=None, mvp: str = "recursion", sensors: str = "models", placements: str = "random",
              graph: str = "", outliers: str | None = None, teacher: bool = False) -> dict:
    """Run and report an evaluation on ``executor``. The JSON at ``json_path`` holds only what the
    seeds fix (the same bytes on any executor and number of workers); the wall-clock times go beside
    it, into ``<name>.timing.json``."""
    import json
    import time
    from pathlib import Path

    from modelio import atomic_write_text
    from skilligent.rules import DEFAULT_OUTLIERS, rule_set
    from skilligent.evaluation import Interrupted, evaluate, split_timing, summarise, table

    rules = list(rule_set(DEFAULT_RULES if rules is None else rules))
    outliers = DEFAULT_OUTLIERS if outliers is None else outliers
    start = time.perf_counter()
    interrupted = False
    try:
        results = evaluate(models, paths, trials, seed, progress=progress, decay=decay, rules=rules, mvp=mvp,
                           sensors=sensors, placements=placements, graph=graph, executor=executor,
                           outliers=outliers, teacher=teacher)
    except Interrupted as stop:  # keep what finished: the summary and JSON of those episodes
        results, interrupted = stop.results, True
        print(f"\ninterrupted: {len(results)} episodes finished", file=sys.stderr)
    where = executor.describe()
    wall = time.perf_counter() - start
    summary = summarise(results)
    print(table(summary))
    episodes, wall_times = split_timing(results)
    report = {"models": str(models), "trials_per_scenario": trials, "seed": seed, "decay": decay, "rules": rules,
              "mvp": mvp, "sensors": sensors, "placements": placements, "graph": graph, "outliers": outliers,
              **({"teacher": True} if teacher else {}), "interrupted": interrupted,
              "summary": summary, "episodes": episodes}
    timing = {"executor": where, "wall_s": round(wall, 1), "episodes_per_min": round(60 * len(results) / wall, 2),
              "episode_wall_s": [round(t, 3) for t in wall_times]}
    print(f"{len(results)} episodes in {wall:.0f} s ({timing['episodes_per_min']} per minute, {where})")
    if json_path:
        atomic_write_text(json_path, json.dumps(report, indent=1) + "\n")
        atomic_write_text(Path(json_path).with_suffix(".timing.json"), json.dumps(timing, indent=1) + "\n")
    print(json.dumps({"summary": {k: {"trials": v["trials"], "rate": v["rate"]} for k, v in summary.items()},
                      "episodes_per_min": timing["episodes_per_min"]}))
    return report


def _eval(args) -> int:
    from skilligent.rules import rule_set

    try:
        rule_set([*args.without, *(args.rules or ())])
    except ValueError as err:
        raise UsageError(str(err)) from None
    rules = [r for r in (DEFAULT_RULES if args.rules is None else args.rules) if r not in args.without]
    seed = args.seed[0] if len(args.seed) == 1 else args.seed
    paths = _checked_scenarios(_scenario_paths(args.scenarios))
    with _executor(args) as executor:
        report = _evaluate(args.models, paths, args.trials, seed, executor, _progress(args), args.json, args.decay, rules,
                           args.mvp, args.sensors, args.placements, args.graph, args.outliers, args.teacher)
    return 130 if report["interrupted"] else 0


def _tea_service(args) -> int:
    import time
    from pathlib import Path

    from sim.demo_format import load_demo_folder
    from sim.generate import generate_demos
    from skilligent.model_folder import write_model_folder
    from skilligent.pipeline import learn_models

    demos_dir = Path(args.demos)
    scenarios = _checked_scenarios(sorted((Path(__file__).resolve().parent.parent / "sim" / "scenarios").glob("*.yaml")))
    with _executor(args) as executor:  # one for the command: a Ray it starts serves demos and episodes
        if not list(demos_dir.glob("*.yaml")):
            print(f"generating 50 demonstrations into {demos_dir}")
            generate_demos(demos_dir, 10, 5, args.seed, executor, _progress(args, "demos"))
        else:
            print(f"reusing the demonstrations in {demos_dir}")
        demos = load_demo_folder(demos_dir)
        print(f"learning from {len(demos)} demos")
        models = learn_models(demos, seed=args.seed, progress=_stage(time.perf_counter()))
        write_model_folder(args.models, models, demos, args.seed)
        print(f"{len(models.library.primitives_)} primitives, {len(models.learner.affordances_)} affordances -> "
              f"{args.models}")
        _evaluate(args.models, scenarios, args.trials, args.seed, executor, _progress(args), args.json)
    return 0


def _paper(args) -> int:
    import time
    from pathlib import Path

    from skilligent.campaign import load_campaign
    from skilligent.evaluation import Interrupted
    from skilligent.paper import run_campaign
    from skilligent.paper_report import write_report

    if args.plot_only:
        if not (Path(args.out) / "results.json").exists():
            raise FileNotFoundError(f"{args.out}/results.json: run the campaign first")
        print(f"report: {write_report(args.out)}")
        return 0
    campaign_file = args.campaign or Path(__file__).resolve().parents[1] / "experiments" / "paper.yaml"
    campaign = load_campaign(campaign_file, quick=args.quick)
    start = time.perf_counter()
    try:
        with _executor(args) as executor:
            run_campaign(campaign, args.out, executor, _stage(start), lambda what: _progress(args, what))
    except Interrupted as stop:  # finished episodes are in the campaign folder: run again to go on
        print(f"\ninterrupted: {len(stop.results)} more episodes kept in {args.out}; run again to resume",
              file=sys.stderr)
        return 130
    print(f"report: {write_report(args.out)} ({time.perf_counter() - start:.0f} s)")
    return 0


def _render(args) -> int:
    from sim.demo_format import load_demo
    from sim.placements import placement_from_dict
    from sim.recording import replay
    from sim.render import Recorder

    _render_target(args.out)
    demo = load_demo(args.demo)
    recorder = Recorder(every=args.every)
    result = replay(demo, placement_from_dict(demo.meta["placement"]), recorder)
    path = recorder.save(args.out)
    print(f"rendered {len(recorder.frames)} frames of {demo.id} to {path}; task complete: {result['complete']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
