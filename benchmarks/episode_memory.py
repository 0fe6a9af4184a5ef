"""Memory of one worker over many episodes: resident memory after the first, the middle and the
last of N episodes run in one process (as a campaign's worker runs them), and its growth over the
second half, which is flat unless something leaks per episode (a world, a client, a trace).

Episodes are the snatch scenario cut to ``--seconds`` of simulated time (world creation, sensing,
the agent's decisions and the person's intervention, many times over), each with its own trial's
placement. Prints one JSON object as its last line.

    python benchmarks/episode_memory.py [--episodes 1000] [--seconds 2]
"""
from __future__ import annotations

import argparse
import json
import os
import time

from _memory import rss_mb  # noqa: E402  (from this folder, before _path takes it off the import path)
import _path  # noqa: F401,E402  (keeps this folder off the import path)

from sim.scenario import load_scenario  # noqa: E402
from skilligent.evaluation import run_scenario, trial_scenario  # noqa: E402
from skilligent.model_folder import load_model_folder  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--episodes", type=int, default=1000)
    parser.add_argument("--seconds", type=float, default=2.0, help="simulated seconds per episode")
    parser.add_argument("--models", default=os.path.join(ROOT, "models", "tea_service"))
    args = parser.parse_args()
    models = load_model_folder(args.models)
    base = load_scenario(os.path.join(ROOT, "sim", "scenarios", "snatch_teabag.yaml"))
    base.time_limit = args.seconds
    marks = {1, args.episodes // 2, args.episodes}
    rss = {}
    start = time.perf_counter()
    for k in range(1, args.episodes + 1):
        run_scenario(models, trial_scenario(base, k, 1000))
        if k in marks:
            rss[k] = round(rss_mb(), 2)
    half, last = rss[args.episodes // 2], rss[args.episodes]
    per_1000 = (last - half) / max(args.episodes - args.episodes // 2, 1) * 1000
    print(json.dumps({"benchmark": "episode_memory", "episodes": args.episodes, "seconds_each": args.seconds,
                      "wall_s": round(time.perf_counter() - start, 1), "rss_mb": {str(k): v for k, v in rss.items()},
                      "growth_second_half_mb": round(last - half, 2),
                      "growth_per_1000_episodes_second_half_mb": round(per_1000, 2)}))


if __name__ == "__main__":
    main()
