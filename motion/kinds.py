"""Kinds of demonstration: demos that do the task's steps in another order, found from the data.

Carrying one representative's segments onto every demo by DTW (``labelling="align"``) assumes one
order of the steps. A demo that serves the water before the teabag aligns badly to a teabag-first
template: its mean DTW cost per sample stands apart from the others'. :func:`misfits` finds such a
group without a threshold (a two-component mixture on the log costs, kept only if BIC prefers it
and the group stands apart), :func:`same_motion` decides whether a primitive of one kind is the
same motion as one of another (so that the same primitive can occur at different places in
different demos), and :func:`same_order` whether a candidate kind is only an existing one again.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np
from sklearn.mixture import GaussianMixture

from motion.dtw import dtw_distance

MIN_KIND = 3  # demos a kind needs: as many as an affordance needs


def misfits(costs: np.ndarray, seed: int = 0) -> np.ndarray:
    """Demos whose alignment cost stands apart, shape (n,) bool.

    A two-component Gaussian mixture on log costs; if BIC prefers it to one component, the
    component of the higher mean holds the misfits, if they stand apart: the gap between the two
    groups (in log cost) is wider than the fitting group's own spread. With fewer than six demos,
    none. A split this still finds among demos of one order (ten synthetic costs of 0.24-0.34 split
    in two) is undone later: its kind's primitives merge into the first kind's in the same order
    (:func:`same_order`), and such a kind is no kind (:meth:`motion.library.MotionLibrary.fit`).
    """
    costs = np.asarray(costs, dtype=float)
    out = np.zeros(len(costs), dtype=bool)
    if len(costs) < 6 or np.ptp(costs) <= 0:
        return out
    x = np.log(np.maximum(costs, 1e-12)).reshape(-1, 1)
    one = GaussianMixture(1, random_state=seed).fit(x)
    two = GaussianMixture(2, random_state=seed, n_init=3).fit(x)
    if two.bic(x) >= one.bic(x):
        return out
    high = int(np.argmax(two.means_.ravel()))
    mis = two.predict(x) == high
    if mis.all() or not mis.any():
        return out
    # BIC alone splits a continuum: the costs of one order spread with the placement (0.16-0.39
    # on the default demos, split 12 / 38). Misfits must stand apart: the gap to them (in log
    # cost) wider than the fitting demos' own spread (another order: 0.60 against 0.47).
    fit = x[~mis, 0]
    return mis if x[mis, 0].min() - fit.max() > np.ptp(fit) else out


def same_motion(instances_a: Sequence[np.ndarray], ref_a: np.ndarray, instances_b: Sequence[np.ndarray],
                ref_b: np.ndarray) -> bool:
    """Whether two primitives are one motion: one's instances are, at the median, as close by DTW
    to the other's reproduction as the farthest of the other's own instances (either way round:
    a kind with few demos has a narrow spread of its own).

    Parameters
    ----------
    instances_a, instances_b : sequences of arrays, shape (n_k, n_dims)
        The segments labelled with each primitive, in commensurate channels.
    ref_a, ref_b : arrays, shape (m, n_dims)
        Each primitive's nominal reproduction, in the same channels.
    """
    own_a = [dtw_distance(x, ref_a) for x in instances_a]
    own_b = [dtw_distance(x, ref_b) for x in instances_b]
    b_to_a = [dtw_distance(x, ref_a) for x in instances_b]
    a_to_b = [dtw_distance(x, ref_b) for x in instances_a]
    return bool(np.median(b_to_a) <= np.max(own_a) or np.median(a_to_b) <= np.max(own_b))


def same_order(candidate: Sequence[int], kind: Sequence[int]) -> bool:
    """Whether a candidate kind's primitive sequence is ``kind``'s own order: at least half of its
    primitives are ``kind``'s, and those come in ``kind``'s order. Another order of the task's
    steps shares the primitives but not their order."""
    shared = [kind.index(p) for p in candidate if p in kind]
    return 2 * len(shared) >= len(candidate) and all(a < b for a, b in zip(shared, shared[1:]))


def nearest_reference(ref: np.ndarray, candidates: Sequence[np.ndarray]) -> int:
    """Index of the candidate reproduction nearest ``ref`` by DTW."""
    return int(np.argmin([dtw_distance(ref, c) for c in candidates]))
