"""Simulator benchmark: physics steps per second, seconds per demo, demos per minute on one core,
memory after many episodes, and the framework's own overhead beside pybullet's stepping and IK.

The overhead is measured by timing every call of ``stepSimulation`` and
``calculateInverseKinematics`` in the process (wrappers cost well under a microsecond a call);
everything else in an episode (sensing, recording, the teacher, scenario logic, other pybullet
queries) is the framework's. Prints one JSON object as its last line.

    python benchmarks/sim.py [--episodes 50] [--parallel-demos 50]
"""
from __future__ import annotations

import argparse
import json
import os
import tempfile
import time

if __name__ == "__main__":  # a spawned demo worker runs this file again as __mp_main__, its path already clean
    from _memory import rss_mb  # noqa: E402  (from this folder, before _path takes it off the import path)
    import _path  # noqa: F401,E402  (keeps this folder off the import path)

import pybullet  # noqa: E402

_timers = {"stepSimulation": 0.0, "calculateInverseKinematics": 0.0}
_calls = {"stepSimulation": 0, "calculateInverseKinematics": 0}


def _wrap(name):
    original = getattr(pybullet, name)

    def timed(*args, **kwargs):
        start = time.perf_counter()
        try:
            return original(*args, **kwargs)
        finally:
            _timers[name] += time.perf_counter() - start
            _calls[name] += 1

    setattr(pybullet, name, timed)


for _name in _timers:
    _wrap(_name)

from sim.generate import generate_demos  # noqa: E402
from sim.placements import make_placements  # noqa: E402
from sim.recording import record_demo  # noqa: E402
from skilligent.executor import make_executor  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--episodes", type=int, default=50, help="sequential episodes on one core")
    parser.add_argument("--parallel-demos", type=int, default=50, help="demos generated on every core")
    args = parser.parse_args()
    placements = make_placements(10, seed=0)
    memory = []
    start = time.perf_counter()
    samples = 0
    complete = 0
    for k in range(args.episodes):
        demo, truth = record_demo(f"bench_{k}", placements[k % 10], seed=k)
        samples += len(demo.data)
        complete += truth["predicates"]["complete"]
        memory.append(rss_mb())
    one_core = time.perf_counter() - start
    step_ik = _timers["stepSimulation"] + _timers["calculateInverseKinematics"]
    result = {
        "benchmark": "sim",
        "episodes": args.episodes,
        "complete": complete,
        "seconds_per_demo_one_core": one_core / args.episodes,
        "demos_per_minute_one_core": 60.0 * args.episodes / one_core,
        "physics_steps_per_second": _calls["stepSimulation"] / one_core,
        "sim_seconds_per_wall_second": samples / 25.0 / one_core,
        "stepping_s": _timers["stepSimulation"],
        "ik_s": _timers["calculateInverseKinematics"],
        "overhead_share_of_step_and_ik": (one_core - step_ik) / step_ik,
        "rss_mb_after_first": memory[0],
        "rss_mb_after_last": memory[-1],
        "rss_growth_mb_second_half": memory[-1] - memory[len(memory) // 2],
    }
    if args.parallel_demos:
        with tempfile.TemporaryDirectory() as out, make_executor() as every_core:
            start = time.perf_counter()
            summary = generate_demos(out, configs=10, per_config=max(1, args.parallel_demos // 10), seed=0,
                                     executor=every_core)
            result["parallel_demos"] = summary["demos"]
            result["parallel_complete"] = summary["complete"]
            result["parallel_seconds"] = time.perf_counter() - start
            result["cores"] = os.cpu_count()
    print(f"{args.episodes} episodes: {result['seconds_per_demo_one_core']:.2f} s each on one core, "
          f"overhead {100 * result['overhead_share_of_step_and_ik']:.0f} % of stepping + IK")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
