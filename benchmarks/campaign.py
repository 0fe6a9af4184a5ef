"""Campaign scaling: episodes per minute on 1 and 2 workers with the local pool and with a local Ray,
the same episodes each time (and the same results: checked, not assumed).

Ray's overhead per episode is its extra wall time per episode over the pool with the same number of
workers, as a fraction of an episode's own time (the mean time an episode takes inside its worker);
starting Ray is timed apart, since a campaign pays it once. Prints one JSON object as its last line.

    python benchmarks/campaign.py [--episodes 16] [--models models/tea_service]
"""
from __future__ import annotations

import argparse
import json
import os
import time

if __name__ == "__main__":  # a spawned worker runs this file again as __mp_main__, its path already clean
    import _path  # noqa: F401  (keeps this folder off the import path)

from skilligent.evaluation import evaluate, split_timing  # noqa: E402
from skilligent.executor import PoolExecutor, RayExecutor  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(executor, models: str, scenario: str, episodes: int) -> dict:
    start = time.perf_counter()
    results = evaluate(models, [scenario], episodes, seed=1000, executor=executor)
    wall = time.perf_counter() - start
    records, inside = split_timing(results)
    return {"wall_s": round(wall, 2), "episodes_per_min": round(60 * episodes / wall, 2),
            "episode_s": round(sum(inside) / len(inside), 3), "records": records}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--episodes", type=int, default=16, help="episodes per configuration")
    parser.add_argument("--models", default=os.path.join(ROOT, "models", "tea_service"))
    parser.add_argument("--scenario", default=os.path.join(ROOT, "sim", "scenarios", "nominal.yaml"))
    parser.add_argument("--no-ray", action="store_true", help="the pool only")
    args = parser.parse_args()
    out: dict = {"episodes": args.episodes, "cpus": os.cpu_count(), "scenario": os.path.basename(args.scenario)}
    runs = {}
    for workers in (1, 2):
        with PoolExecutor(workers) as pool:
            runs[f"pool_{workers}"] = run(pool, args.models, args.scenario, args.episodes)
    if not args.no_ray:
        for workers in (1, 2):
            start = time.perf_counter()
            with RayExecutor("auto", workers) as ray:
                started = time.perf_counter() - start
                runs[f"ray_{workers}"] = run(ray, args.models, args.scenario, args.episodes)
            runs[f"ray_{workers}"]["ray_start_s"] = round(started, 2)
    reference = runs["pool_1"].pop("records")
    for name, r in runs.items():
        if name != "pool_1":
            r["same_results_as_pool_1"] = r.pop("records") == reference
    out["runs"] = runs
    out["speedup_pool_2_over_1"] = round(runs["pool_1"]["wall_s"] / runs["pool_2"]["wall_s"], 3)
    if not args.no_ray:
        for workers in (1, 2):
            pool, ray = runs[f"pool_{workers}"], runs[f"ray_{workers}"]
            extra = (ray["wall_s"] - pool["wall_s"]) / args.episodes * workers  # per episode, per worker
            out[f"ray_overhead_per_episode_{workers}"] = round(extra / pool["episode_s"], 4)
        out["speedup_ray_2_over_1"] = round(runs["ray_1"]["wall_s"] / runs["ray_2"]["wall_s"], 3)
    out["floors"] = {"pool_2_over_1_at_least_1.8": out["speedup_pool_2_over_1"] >= 1.8}
    if not args.no_ray:
        out["floors"]["ray_overhead_at_most_5_percent"] = max(out["ray_overhead_per_episode_1"],
                                                               out["ray_overhead_per_episode_2"]) <= 0.05
    print(json.dumps(out))


if __name__ == "__main__":
    main()
