"""Whether a trial's placement admits the task: the scripted teacher serves the tea there.

Evaluation only (the learning and the agent never see it). Widened placements
(``--placements wide``) stretch every coordinate's range on its own, so the person's waiting palm
can be drawn beside the cup, where the kettle swings as it pours; there the teacher, who knows
every pose exactly, spills too. A trial's success is then a property of the placement as much as
of the robot, so an evaluation can say, per trial, whether the teacher serves at its placement
(one classic, teabag-first demonstration, perfect sensors, one attempt) and report the robot's
success on those placements beside the whole figure.
"""
from __future__ import annotations

from functools import lru_cache
from typing import Mapping

import numpy as np

from sim.placements import placement_from_dict
from sim.recording import record_demo

# The teacher's variation for a trial: SeedSequence([seed, trial, TEACHER_STREAM]). The number is
# sim.scenario.EVENT_STREAM's, but the events seed [EVENT_STREAM, seed, trial], so the two streams differ;
# it stays, since every teacher figure measured so far was drawn from it.
TEACHER_STREAM = 6007


def teacher_seed(seed: int, trial: int) -> int:
    """The teacher's seed for trial ``trial`` of placement seed ``seed`` (a stream of its own)."""
    return int(np.random.SeedSequence([int(seed), int(trial), TEACHER_STREAM]).generate_state(1)[0])


def teacher_serves(placement: Mapping[str, list[float]], seed: int, trial: int,
                   physics: Mapping[str, bool] | None = None) -> bool:
    """Whether the scripted teacher completes the tea service at ``placement`` (a scenario's
    placement mapping) in the world ``physics`` describes, at its first attempt. A worker asked
    again about the same trial (another scenario of the same placement) answers from its memory."""
    key = tuple(sorted((e, tuple(float(x) for x in v)) for e, v in placement.items()))
    return _served(key, int(seed), int(trial), tuple(sorted((physics or {}).items())))


@lru_cache(maxsize=1024)
def _served(placement: tuple, seed: int, trial: int, physics: tuple) -> bool:
    _, truth = record_demo("feasibility", placement_from_dict({e: list(v) for e, v in placement}),
                           teacher_seed(seed, trial), attempts=1, physics=dict(physics))
    return bool(truth["predicates"]["complete"])
