"""Agent benchmark: the latency of one decision tick, sense to selection (reading the world's
sensors, evidence, every affordance's action probability, MVP, the choice).

Episodes per minute need the closed-loop agent, which is not built yet: that figure is reported as
null ("not measured"), never invented. Prints one JSON object as its last line.

    python benchmarks/agent.py [--models MODELS] [--ticks 2000]

Without ``--models`` it records two demonstrations and learns from them first (about a minute).
"""
from __future__ import annotations

import argparse
import json
import tempfile
import time

import _path  # noqa: F401  (keeps this folder off the import path)
import numpy as np

from sim.placements import make_placements
from sim.recording import record_demo
from sim.world import TeaWorld
from skilligent.decision import Decider
from skilligent.model_folder import load_model_folder, write_model_folder
from skilligent.pipeline import learn_models


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--models", default=None)
    parser.add_argument("--ticks", type=int, default=2000)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = args.models
        if folder is None:
            placement = make_placements(1, seed=5)[0]
            demos = [record_demo(f"d{k}", placement, seed=20 + k)[0] for k in range(2)]
            write_model_folder(tmp, learn_models(demos), demos, seed=0)
            folder = tmp
        models = load_model_folder(folder)
        decider = Decider(models.affordances, models.graph, models.manifest["weight_levels_kg"])
        world = TeaWorld(make_placements(1, seed=9)[0])
        try:
            for _ in range(20):
                world.step()
            times = []
            for _ in range(args.ticks):
                start = time.perf_counter()
                decider.decide(world.read().entities)
                times.append(time.perf_counter() - start)
        finally:
            world.close()
    result = {
        "benchmark": "agent",
        "affordances": len(models.affordances),
        "decision_tick_ms_median": float(np.median(times) * 1e3),
        "decision_tick_ms_p95": float(np.percentile(times, 95) * 1e3),
        "episodes_per_minute": None,
        "note": "episodes per minute: not measured, the closed-loop agent is not built yet",
    }
    print(f"decision tick {result['decision_tick_ms_median']:.3f} ms median over {args.ticks} ticks, "
          f"{result['affordances']} affordances")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
