"""Which distances an action's demonstrations fix, and which the placement sets.

After "release the teabag", and every step after it, the teabag-to-cup distance is the same few
centimetres in every demonstration ("the teabag is in the cup"); after "approach the teabag" the
hand is a few centimetres from it. After "grasp the teabag", though, the hand-to-cup and
teabag-to-cup distances are wherever the person had set the two down: their postcondition
intervals are the demonstrated placement range. A reading outside an interval of the first kind
means the action's outcome is not there (a teabag knocked out of the cup); outside one of the
second kind, only that the placement is new (``AffordanceEvaluator``'s ``outlier`` forgives
those alone).

Per cluster, action and distance: the spread of the post-values relative to the spread of that
distance in the situations before the actions (every tuple's pre-configuration: what placements
and earlier steps give it). A distance the action fixes has a spread of a few percent, one the
placement sets of tens of percent; the split is the lower edge of the group of largest spreads,
read from the data (:func:`affordance.magnitudes.largest_group_edge`: as many groups as BIC finds,
so the spreads of a hand holding an object, thousandths, form a group of their own and do not drag
the split into the fixed relations, as a two-means split did on four of five demonstration sets).
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from affordance.magnitudes import largest_group_edge, log_std_resolution
from affordance.tuples import TupleSet


def spread_ratios(tuples: TupleSet, members: Sequence[np.ndarray], min_support: int = 3
                  ) -> list[dict[str, np.ndarray]]:
    """Per cluster, per action of at least ``min_support`` tuples: the std of its post-values over
    the std of every tuple's pre-value, per continuous variable, shape (n_continuous,)."""
    cont = [j for j, v in enumerate(tuples.variables) if not v.discrete]
    # The pre-values only: with the post-values in, the fixed values of one action (the teabag in
    # the cup) widen the spread another action leaves as the placement had it, and its ratio falls
    # from about 1 towards the fixed ones.
    overall = np.array([np.std(tuples.Z[:, j]) for j in cont])
    return [{a: np.std(tuples.Y[rows][:, cont], axis=0, ddof=1) / np.maximum(overall, 1e-12) for a, rows in per.items()}
            for per in action_rows(tuples, members, min_support)]


def action_rows(tuples: TupleSet, members: Sequence[np.ndarray], min_support: int = 3) -> list[dict[str, np.ndarray]]:
    """Per cluster, action -> the rows of its tuples, for the actions with at least ``min_support``."""
    labels = np.asarray(tuples.labels)
    out = []
    for m in members:
        m = np.asarray(m, dtype=int)
        rows = {str(a): m[labels[m] == a] for a in dict.fromkeys(labels[m])}
        out.append({a: r for a, r in rows.items() if len(r) >= min_support})
    return out


def fixed_split(ratios: list[dict[str, np.ndarray]], seed: int = 0, sizes: Sequence[int] = ()) -> float | None:
    """The spread ratio below which a distance is fixed, from :func:`spread_ratios`: the lower
    edge of the largest ratios' group, or None when the ratios form no two groups. ``sizes``, the
    tuple count of every action the ratios were measured on, set how finely two ratios can be
    told apart (the median count's :func:`log_std_resolution`); none given, no floor."""
    every = np.concatenate([r for per in ratios for r in per.values()] or [np.zeros(0)])
    resolution = log_std_resolution(float(np.median(sizes))) if len(sizes) else 0.0
    return largest_group_edge(every, 0.0, seed, resolution)


def action_sizes(tuples: TupleSet, members: Sequence[np.ndarray], min_support: int = 3) -> list[int]:
    """The tuple count of every action :func:`spread_ratios` measures, in its order."""
    return [len(rows) for per in action_rows(tuples, members, min_support) for rows in per.values()]


def fixed_distances(tuples: TupleSet, members: Sequence[np.ndarray], min_support: int = 3,
                    seed: int = 0) -> list[dict[str, list[str]]]:
    """Per cluster, action -> the continuous variables its demonstrations fix (in the group of
    small spreads), in variable order; every list is empty when the spreads form no two groups."""
    ratios = spread_ratios(tuples, members, min_support)
    return distances_below(tuples, ratios, fixed_split(ratios, seed, action_sizes(tuples, members, min_support)))


def distances_below(tuples: TupleSet, ratios: list[dict[str, np.ndarray]], split: float | None
                    ) -> list[dict[str, list[str]]]:
    """:func:`fixed_distances` for ratios and a split already found."""
    cont = [v.name for v in tuples.variables if not v.discrete]
    return [{a: [n for n, r in zip(cont, row) if split is not None and r < split] for a, row in per.items()}
            for per in ratios]


def anchored_relations(tuples: TupleSet, members: Sequence[np.ndarray], split: float | None,
                       min_support: int = 3) -> list[dict[str, dict[str, float]]]:
    """Per cluster, action -> relation (entity-pair distance) -> its anchored regression weight.

    A relation the action *keeps* (its change, root mean square over the action's tuples, is
    within ``split`` of the distance's spread over all pre-values, the scale on which
    :func:`fixed_distances` calls a post-value fixed) is anchored at w = 1: the action leaves it
    where it was. One the action *sets* (fixed, and not kept) is anchored at w = 0: it ends there
    wherever it began. Why: the data fit w only over the starts they show. A teabag released into
    the cup settles by a few millimetres, the deeper ones less, so approaching the kettle fits
    w = 0.38 over 6 mm of in-cup starts; a teabag knocked 8.9 cm from the cup then extrapolates to
    a post-value at the edge of "in the cup" (P = 0.17) and the robot goes on to the kettle. The
    anchors are what the action does to the two entities, which the fit cannot tell apart inside
    so narrow a range. Relations that are neither (the placement moves them and the action moves
    them too) keep the fitted weight. Empty when ``split`` is None."""
    if split is None:
        return [{} for _ in members]
    rel = [j for j, v in enumerate(tuples.variables) if not v.discrete and not v.effect]
    scale = np.maximum([np.std(tuples.Z[:, j]) for j in rel], 1e-12)
    out = []
    for per in action_rows(tuples, members, min_support):
        anchored = {}
        for action, rows in per.items():
            Z, Y = tuples.Z[np.ix_(rows, rel)], tuples.Y[np.ix_(rows, rel)]
            kept = np.sqrt(np.mean((Y - Z) ** 2, axis=0)) / scale < split
            fixed = np.std(Y, axis=0, ddof=1) / scale < split
            anchored[action] = {tuples.variables[j].name: 1.0 if k else 0.0
                                for j, k, f in zip(rel, kept, fixed) if k or f}
        out.append(anchored)
    return out
