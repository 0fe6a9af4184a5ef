"""Generating the data set: configurations x demonstrations, on any executor.

Each demonstration is recorded where the executor runs it (a worker process, or a machine of a
cluster) and comes back as its files' bytes; only this process writes into the data set's folder.
"""
from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np

from modelio import replace_folder, write_mapping
from modelio.bundle import read_tree, write_tree
from sim.demo_format import save_demo
from sim.physics import physics_settings
from sim.placements import make_placements, placement_from_dict
from sim.noise import SensorModel
from sim.recording import record_demo
from sim.teacher import ORDERS, STYLES


ORDER_STREAM = 2  # a demo's order is drawn from (its seed, ORDER_STREAM), apart from the teacher's own draws


def demo_order(seed: int, orders: Sequence[str]) -> str:
    """The order demo ``seed`` is served in: uniform over ``orders``, from the demo's seed alone."""
    if len(orders) == 1:
        return orders[0]
    return orders[int(np.random.default_rng([seed, ORDER_STREAM]).integers(len(orders)))]


def record_job(context, job: tuple[str, dict, int, dict, str, str, dict | None]) -> tuple[str, dict, dict[str, bytes]]:
    """One demonstration, recorded into a private folder and returned as (id, its predicates, its
    files by relative path); ``context`` is unused (an executor's shared value)."""
    demo_id, placement, seed, physics, order, style, sensors = job
    demo, truth = record_demo(demo_id, placement_from_dict(placement), seed, physics=physics, order=order, style=style,
                              sensors=SensorModel.from_dict(sensors))
    where = tempfile.mkdtemp(prefix="skilligent-demo-")
    try:
        save_demo(where, demo, truth)
        return demo_id, truth["predicates"], read_tree(where)
    finally:
        shutil.rmtree(where, ignore_errors=True)


def generate_demos(out: str | os.PathLike, configs: int = 10, per_config: int = 5, seed: int = 0,
                   executor=None, progress: Callable[[int, int], None] | None = None,
                   physics: Mapping[str, bool] | None = None, orders: Sequence[str] = ("teabag_first",),
                   style: str = "classic", sensors: SensorModel | None = None) -> dict:
    """Write ``configs * per_config`` demos into ``out``; returns a summary.

    ``physics`` are the world's settings (:mod:`sim.physics`; the defaults if None). Each demo is
    served in one of ``orders``, drawn from its seed (:func:`demo_order`), by a teacher of
    ``style`` (:class:`sim.teacher.Teacher`); the index states the mix. ``sensors`` is what the
    robot's sensors record (:mod:`sim.noise`; None: perfect). ``executor`` runs the recordings: any
    object with ``map(fn, items, context, on_result)`` in the items' order (the application's
    :mod:`skilligent.executor`); None records them here, one after the other.

    Demo ``k`` of configuration ``c`` is seeded by (seed, c, k) alone, so the files do not depend on
    the number of workers or the order they finish in. The folder is written whole or not at all:
    an earlier folder at ``out`` is replaced at the end, and an interruption leaves it as it was.
    """
    orders = list(orders)
    if not orders or any(o not in ORDERS for o in orders) or style not in STYLES:
        raise ValueError(f"orders must be among {ORDERS} and style one of {STYLES}, got {orders}, {style!r}")
    out = Path(out)
    placements = make_placements(configs, seed)
    settings = physics_settings(physics)
    noisy = None if sensors is None or sensors.is_perfect else sensors.as_dict()
    jobs = []
    for c, placement in enumerate(placements):
        for k in range(per_config):
            demo_seed = int(seed * 1_000_003 + c * 1000 + k)
            jobs.append((f"demo_c{c:02d}_{k:02d}", placement.as_dict(), demo_seed, settings,
                         demo_order(demo_seed, orders), style, noisy))
    results, lost = {}, {}

    def record_into(folder: Path) -> None:
        def keep(job, result) -> None:
            if not isinstance(result, tuple):  # the executor's record of a recording it could not run
                lost[job[0]] = getattr(result, "cause", str(result))
                return
            demo_id, pred, files = result
            write_tree(folder, files)
            results[demo_id] = pred
            if progress:
                progress(len(results) + len(lost), len(jobs))

        if executor is None:
            for job in jobs:
                keep(job, record_job(None, job))
        else:
            executor.map(record_job, jobs, None, keep)
        index = {
            "format": "skilligent.demo-index/1",
            "seed": seed,
            "teacher": {"orders": orders, "style": style},
            **({"sensors": noisy} if noisy else {}),
            "configs": [{"id": f"c{c:02d}", "placement": p.as_dict()} for c, p in enumerate(placements)],
            "demos": [{"id": j[0], "config": f"c{int(j[0][6:8]):02d}"} for j in jobs if j[0] in results],
            **({"lost": lost} if lost else {}),
        }
        write_mapping(folder / "index.yaml", index)

    # Whole or not at all (an interruption leaves an earlier folder as it was, never old and new
    # demos mixed under the old index).
    replace_folder(out, record_into)
    complete = sum(1 for p in results.values() if p["complete"])
    return {"demos": len(jobs), "complete": complete, "lost": lost, "out": str(out)}
