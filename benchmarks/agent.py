"""Agent benchmark: the latency of one decision tick, sense to selection, and episodes per minute.

A tick is what the 25 Hz loop does besides physics (``Agent.act``): read the world's sensors, build
the evidence, evaluate every affordance (batched), run MVP, choose, step the running skill's DMPs,
and put the grasp point on its path (inverse and forward kinematics, pybullet's). The decision
tick, sense to selection, is the tick without the kinematics (``decision_tick_ms_*``; the DMP
steps stay in it); the whole tick is ``tick_ms_*`` and the kinematics alone ``kinematics_ms_*``.
Episodes per minute: nominal episodes of the committed models, one process, wall clock, physics
included; an episode that does not finish runs to its time limit, so this is also a floor.
Prints one JSON object as its last line.

    python benchmarks/agent.py [--models models/tea_service] [--ticks 2000] [--episodes 4]
"""
from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import _path  # noqa: F401  (keeps this folder off the import path)
import numpy as np

from sim.scenario import load_scenario
from skilligent.agent import Agent
from skilligent.evaluation import run_scenario, trial_scenario
from skilligent.model_folder import load_model_folder

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--models", default=str(ROOT / "models" / "tea_service"))
    parser.add_argument("--ticks", type=int, default=2000)
    parser.add_argument("--episodes", type=int, default=4)
    args = parser.parse_args()
    models = load_model_folder(args.models)
    scenario = load_scenario(ROOT / "sim" / "scenarios" / "nominal.yaml")
    spent = [0.0]  # seconds in the kinematics this tick

    def timed(f):
        def call(*a):
            start = time.perf_counter()
            try:
                return f(*a)
            finally:
                spent[0] += time.perf_counter() - start
        return call

    # Ticks of the task only: nominal trials one after another until enough ticks (an agent that
    # is done no longer selects anything, and the world's remaining time would dilute the figure).
    times, kinematics = [], []
    trial = 0
    while len(times) < args.ticks:
        episode = trial_scenario(scenario, trial)
        world = episode.world(**models.physics)
        try:
            agent = Agent(models, timed(world.ik), fk=timed(world.fk))
            while len(times) < args.ticks and not agent.done and world.t < episode.time_limit:
                spent[0] = 0.0
                start = time.perf_counter()
                r = world.read()  # sensing is part of the tick
                q, grip = agent.act(r.t, r.q, r.ee_pos, r.positions, episode.mask(r.entities))
                times.append(time.perf_counter() - start)
                kinematics.append(spent[0])
                world.command(q, grip / 2.0)
                world.step()
        finally:
            world.close()
        trial += 1
    decision = np.subtract(times, kinematics)
    start = time.perf_counter()
    results = [run_scenario(models, trial_scenario(scenario, k))[0] for k in range(args.episodes)]
    wall = time.perf_counter() - start
    result = {
        "benchmark": "agent",
        "affordances": len(models.affordances),
        "decision_tick_ms_median": float(np.median(decision) * 1e3),
        "decision_tick_ms_p95": float(np.percentile(decision, 95) * 1e3),
        "tick_ms_median": float(np.median(times) * 1e3),
        "tick_ms_p95": float(np.percentile(times, 95) * 1e3),
        "kinematics_ms_median": float(np.median(kinematics) * 1e3),
        "kinematics_ms_p95": float(np.percentile(kinematics, 95) * 1e3),
        "episodes": args.episodes,
        "episodes_per_minute_one_core": round(60 * args.episodes / wall, 2),
        "mean_sim_s_per_episode": round(float(np.mean([r.sim_time for r in results])), 1),
        "nominal_successes": int(sum(r.success for r in results)),
    }
    print(f"decision tick {result['decision_tick_ms_median']:.3f} ms median ({result['tick_ms_median']:.3f} ms "
          f"with the kinematics) over {args.ticks} ticks, "
          f"{result['affordances']} affordances; {result['episodes_per_minute_one_core']} episodes/min on one core")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
