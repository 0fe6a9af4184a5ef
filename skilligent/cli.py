"""Command line: thin verbs over the pipeline."""
from __future__ import annotations

import argparse
import sys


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
    demos.add_argument("--configs", type=int, default=10, help="placements of the entities")
    demos.add_argument("--per-config", type=int, default=5, help="demonstrations per placement")
    demos.add_argument("--seed", type=int, default=0)
    demos.add_argument("--workers", type=int, default=None, help="processes (default: every core)")
    learn = sub.add_parser("learn", help="learn primitives, affordances and the motivation graph from demos")
    learn.add_argument("demos", help="a folder of demonstrations (docs/data-format.md)")
    learn.add_argument("--out", required=True, help="the model folder to write")
    learn.add_argument("--seed", type=int, default=0)
    render = sub.add_parser("render", help="replay a recorded demo and render it to a GIF or PNG frames")
    render.add_argument("demo", help="a demo manifest (.yaml)")
    render.add_argument("--out", required=True, help="a .gif file, or a folder for PNG frames")
    render.add_argument("--every", type=int, default=2, help="render every n-th 25 Hz sample")
    args = parser.parse_args(argv)
    if args.command == "demos":
        return _demos(args)
    if args.command == "render":
        return _render(args)
    if args.command == "learn":
        return _learn(args)
    if args.command == "demo":
        from skilligent.motion_demo import run_motion_demo

        run_motion_demo(args.out, seed=args.seed, n_demos=args.demos, noise=args.noise)
    return 0


def _progress(done: int, total: int) -> None:
    width = 30
    filled = int(width * done / total)
    sys.stderr.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} demos")
    if done == total:
        sys.stderr.write("\n")
    sys.stderr.flush()


def _demos(args) -> int:
    import time

    from sim.generate import generate_demos

    start = time.perf_counter()
    summary = generate_demos(args.out, args.configs, args.per_config, args.seed, args.workers, _progress)
    print(f"{summary['complete']}/{summary['demos']} demonstrations complete the task, "
          f"written to {summary['out']} in {time.perf_counter() - start:.1f} s")
    return 0 if summary["complete"] == summary["demos"] else 1


def _learn(args) -> int:
    import time

    from sim.demo_format import load_demo_folder
    from skilligent.model_folder import write_model_folder
    from skilligent.pipeline import learn_models

    start = time.perf_counter()
    demos = load_demo_folder(args.demos)
    models = learn_models(demos, seed=args.seed)
    manifest = write_model_folder(args.out, models, demos, args.seed)
    print(models.learner.clustering_.table())
    print(f"{len(models.library.primitives_)} primitives, {len(models.learner.affordances_)} affordances from "
          f"{len(demos)} demos in {time.perf_counter() - start:.1f} s; manifest {manifest}")
    return 0


def _render(args) -> int:
    from sim.demo_format import load_demo
    from sim.placements import placement_from_dict
    from sim.recording import replay
    from sim.render import Recorder

    demo = load_demo(args.demo)
    recorder = Recorder(every=args.every)
    result = replay(demo, placement_from_dict(demo.meta["placement"]), recorder)
    path = recorder.save(args.out)
    print(f"rendered {len(recorder.frames)} frames of {demo.id} to {path}; task complete: {result['complete']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
