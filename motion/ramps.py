"""Segment boundaries that never split a ramp of a command channel.

A gripper command is one act: the demonstrator closes the hand, then lifts. The segmenter sees
the command as one more channel and may put a boundary anywhere inside its ramp, and the DTW
transfer of boundaries to other demos lands at a different phase of it in each. A primitive that
ends half-way through closing then learns a half-closed goal, and the next one closes while it
lifts. Moving such a boundary to the nearer end of the ramp keeps every opening and closing
inside one primitive.

The act can also bound its primitive (:func:`bound_by_ramps`). Transferred boundaries land a
few samples before a ramp in one demo and on it in the next, so the motion before the act ends at
a different point of its approach in each, and its goal, their mean, lies short of where the act
happened: the kettle's release, whose boundary fell 0-9 samples before the opening (median 4),
let the robot's copy open the hand 3 mm higher than the teacher had, before the kettle reached
the table. After the act, the boundary wandered far into the rise in some demos. Bounding the acts
mends both and is an option (``skilligent learn --gripper-acts bound``), not the default: on
development trials it served as many episodes, no more (docs/design.md, "Decisions").
"""
from __future__ import annotations

from typing import Sequence

import numpy as np


def ramp_around(signal: np.ndarray, k: int) -> tuple[int, int] | None:
    """The ramp sample ``k`` lies strictly inside, as (first, last) sample, or None.

    A ramp is a run of samples over which ``signal`` changes at every step in one direction
    (:func:`ramps`); ``k`` is inside when it changes in that direction both into and out of ``k``.

    Parameters
    ----------
    signal : array, shape (n,)
    k : int
    """
    return _holding(ramps(signal), k)


def _holding(runs: Sequence[tuple[int, int]], k: int) -> tuple[int, int] | None:
    """The ramp of ``runs`` (:func:`ramps`) that sample ``k`` lies strictly inside, or None."""
    return next(((first, last) for first, last in runs if first < k < last), None)


def keep_ramps_whole(segments: np.ndarray, X: np.ndarray, channels: Sequence[int]) -> np.ndarray:
    """Segments whose boundaries lie outside every ramp of the given channels.

    Parameters
    ----------
    segments : array of int, shape (n_segments, 2)
        First and last sample of each segment; neighbours share their boundary sample.
    X : array, shape (n_samples, n_dims)
    channels : sequence of int
        Columns of ``X`` whose ramps a boundary must not split (a gripper command).

    Returns
    -------
    segments : array of int, shape (n_segments, 2)
        The same number of segments. A boundary inside a ramp moves to the ramp's nearer end (the
        later one on a tie); to the other end if the nearer would leave a neighbour shorter than
        one step; and stays if neither end can take it.
    """
    segs = np.asarray(segments, dtype=int)
    if not len(channels) or len(segs) < 2:
        return segs.copy()
    bounds = [int(a) for a in segs[:, 0]] + [int(segs[-1, 1])]
    X = np.asarray(X, dtype=float)
    runs = {ch: ramps(X[:, ch]) for ch in channels}  # the signal does not change, the bounds do
    for i in range(1, len(bounds) - 1):
        for ch in channels:
            ramp = _holding(runs[ch], bounds[i])
            if ramp is None:
                continue
            b = bounds[i]
            ends = sorted(ramp, key=lambda e: (abs(e - b), -e))
            feasible = [e for e in ends if bounds[i - 1] < e < bounds[i + 1]]
            if feasible:
                bounds[i] = feasible[0]
                break
    return np.array([[a, b] for a, b in zip(bounds[:-1], bounds[1:])], dtype=int)


def ramps(signal: np.ndarray) -> list[tuple[int, int]]:
    """Every ramp of ``signal``: maximal runs of change in one direction, as (first, last) sample
    (the last sample at rest before it and the first at rest after it).

    Parameters
    ----------
    signal : array, shape (n,)
    """
    step = np.sign(np.diff(np.asarray(signal, dtype=float)))
    if not len(step):
        return []
    # Runs of equal steps: [starts[j], ends[j]) in step indices, sample ends[j] the run's last.
    change = np.flatnonzero(step[1:] != step[:-1]) + 1
    starts, ends = np.r_[0, change], np.r_[change, len(step)]
    return [(int(a), int(b)) for a, b in zip(starts, ends) if step[a] != 0]


def bound_by_ramps(segments: np.ndarray, X: np.ndarray, channels: Sequence[int]) -> np.ndarray:
    """Segments that each ramp of the given channels starts (:func:`start_at_ramps`) and then ends
    (:func:`end_at_ramps`) where the boundaries allow: one boundary between two acts serves the
    first act it was given to, the later act's start.

    Takes and returns what :func:`start_at_ramps` does.
    """
    return end_at_ramps(start_at_ramps(segments, X, channels), X, channels)


def start_at_ramps(segments: np.ndarray, X: np.ndarray, channels: Sequence[int]) -> np.ndarray:
    """Segments each of whose ramps in the given channels starts a segment.

    Takes what :func:`keep_ramps_whole` takes; the channels are commands that rest between acts (a
    gripper command), not measurements, whose noise is a ramp at every sample. Returns the same
    number of segments: where a ramp lies inside a segment but does not start it, that segment's
    first boundary moves forward to the ramp's start, and the motion before the act joins the
    segment before. The first segment's start (the demo's first sample) stays, and so does a
    boundary whose segment ends before its ramp does.
    """
    return _move_to_ramps(segments, X, channels, to_end=False)


def end_at_ramps(segments: np.ndarray, X: np.ndarray, channels: Sequence[int]) -> np.ndarray:
    """Segments each of whose ramps in the given channels ends a segment: the mirror of
    :func:`start_at_ramps`. Where a ramp lies inside a segment but does not end it, that segment's
    last boundary moves back to the ramp's end (the last ramp's, if it holds several): the motion
    after the act joins the segment after. The last segment's end (the demo's last sample) stays.
    Takes and returns what :func:`start_at_ramps` does.
    """
    return _move_to_ramps(segments, X, channels, to_end=True)


def _move_to_ramps(segments: np.ndarray, X: np.ndarray, channels: Sequence[int], to_end: bool) -> np.ndarray:
    segs = np.asarray(segments, dtype=int)
    if not len(channels) or len(segs) < 2:
        return segs.copy()
    bounds = [int(a) for a in segs[:, 0]] + [int(segs[-1, 1])]
    X = np.asarray(X, dtype=float)
    for ch in channels:
        runs = ramps(X[:, ch])
        # A boundary that already starts (ends) another act stays where it is.
        taken = {first for first, _ in runs} if to_end else {last for _, last in runs}
        for first, last in runs:
            if to_end:  # the segment holding the ramp's end: bounds[i] < last <= bounds[i + 1]
                i = int(np.searchsorted(bounds, last, side="left")) - 1
                k, target = i + 1, last
                inside = 0 <= i < len(bounds) - 2 and bounds[i] <= first and last < bounds[k]
            else:  # the segment holding the ramp's start: bounds[i] <= first < bounds[i + 1]
                i = int(np.searchsorted(bounds, first, side="right")) - 1
                k, target = i, first
                inside = 1 <= i < len(bounds) - 1 and bounds[i] < first and last <= bounds[i + 1]
            if inside and bounds[k] not in taken:
                bounds[k] = target
    return np.array([[a, b] for a, b in zip(bounds[:-1], bounds[1:])], dtype=int)
