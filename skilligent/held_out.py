"""Affordance quality on demonstrations held out of learning: new placements, labelled as a robot
would label new recordings (``benchmarks/affordance.py --demos DIR`` and ``skilligent paper``).

The demos of the first 70 % of the placements (0-6 of 10) learn the primitives and the affordances;
those of later placements are held out, their segments labelled by that library. The placement of
a demo is read from its id (``demo_cNN_...``) for this split alone: it is the evaluation's protocol,
learning never reads it.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from affordance.learning import AffordanceLearner
from affordance.quality import calibration, effect_prediction, hidden_nodes, recalibrated
from affordance.tuples import TupleSet
from skilligent.pipeline import entity_values, fit_calibration, learn_models, motion_channels

LEARNED_SHARE = 0.7  # of the placements: 0-6 of 10 learn, 7-9 are held out
FLOORS = {"ece": 0.05, "hidden_nodes": 0.95}


def placement_of(demo_id: str) -> int:
    """The placement index in a demo id ``demo_cNN_...`` (the generator's naming)."""
    try:
        return int(demo_id.split("_c")[1][:2])
    except (IndexError, ValueError):
        raise ValueError(f"demo id {demo_id!r} does not name its placement (expected demo_cNN_...)") from None


def first_held_out(placements) -> int:
    """The first held-out placement: the placements below it (70 % of them, at least one) learn."""
    n = int(np.max(placements)) + 1
    return int(min(max(np.ceil(LEARNED_SHARE * n), 1), n - 1)) if n > 1 else 1


def held_out_tuples(folder: str | Path) -> tuple[TupleSet, np.ndarray, np.ndarray]:
    """Tuples of every demo in ``folder``, with the placement and the recording of each.

    Returns
    -------
    tuples : TupleSet
        Training demos' tuples as learning segments them; held-out demos' as the library labels them.
    placement : array of int, shape (n_tuples,)
    recording : array of int, shape (n_tuples,)
        The demo's index in the folder's order.
    """
    from sim.demo_format import load_demo_folder

    demos = load_demo_folder(folder)
    config = [placement_of(d.id) for d in demos]
    first = first_held_out(config)
    train = [d for d, c in zip(demos, config) if c < first]
    if not train or len(train) == len(demos):
        raise ValueError(f"{folder}: the demos show one placement only, none to hold out")
    models = learn_models(train)
    sets, placement, recording = [], [], []
    for k, (d, c) in enumerate(zip(demos, config)):
        if c < first:
            i = train.index(d)
            segs, names = models.library.segments_[i], models.library.segment_names(i)
        else:
            segs, labels = models.library.segment_like(d.t, motion_channels(d))
            names = [models.library.primitives_[i].name for i in labels]
        values = entity_values(d, models.variables, models.levels)
        sets.append(TupleSet.from_segments(models.variables, values, segs, names))
        placement += [c] * len(segs)
        recording += [k] * len(segs)
    return TupleSet.concatenate(sets), np.array(placement), np.array(recording)


def affordance_quality(tuples: TupleSet, placement: np.ndarray, recording: np.ndarray,
                       dead_band_factor: float = 3.0) -> dict:
    """The three criteria of :mod:`affordance.quality` on the held-out tuples, with the floors:
    the action probability's calibration, raw and through the map learning writes (fitted on the
    training tuples as the pipeline fits it), the hidden nodes, and effect prediction."""
    first = first_held_out(placement)
    train, test = np.flatnonzero(placement < first), np.flatnonzero(placement >= first)

    learner = AffordanceLearner(dead_band_factor=dead_band_factor).fit(tuples.subset(train))
    affs = learner.affordances_
    raw = calibration(affs, tuples, test)
    calibrated = recalibrated(affs, fit_calibration(learner, tuples, train, recording[train]), tuples, test)
    hidden = hidden_nodes(affs, tuples, test)
    return {
        "train_tuples": int(len(train)), "held_out_tuples": int(len(test)), "first_held_out_placement": first,
        "calibration": raw, "calibration_isotonic": calibrated,
        "calibration_mixture_candidate": calibration(affs, tuples, test, mixture=True),
        "hidden_nodes": hidden,
        "effect_prediction": effect_prediction(affs, tuples, test, train, learner.clustering_.bands_),
        "floor_values": dict(FLOORS),
        "floors": {"ece_at_most_0.05": raw["ece"] <= FLOORS["ece"],
                   "calibrated_ece_at_most_0.05": calibrated["ece"] <= FLOORS["ece"],
                   "hidden_nodes_at_least_0.95": all(h["accuracy"] >= FLOORS["hidden_nodes"] for h in hidden.values())},
    }
