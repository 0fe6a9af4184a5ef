"""Segment boundaries that never split a ramp of a command channel.

A gripper command is one act: the demonstrator closes the hand, then lifts. The segmenter sees
the command as one more channel and may put a boundary anywhere inside its ramp, and the DTW
transfer of boundaries to other demos lands at a different phase of it in each. A primitive that
ends half-way through closing then learns a half-closed goal, and the next one closes while it
lifts. Moving such a boundary to the nearer end of the ramp keeps every opening and closing
inside one primitive.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np


def ramp_around(signal: np.ndarray, k: int) -> tuple[int, int] | None:
    """The ramp sample ``k`` lies strictly inside, as (first, last) sample, or None.

    A ramp is a run of samples over which ``signal`` changes at every step in one direction;
    ``k`` is inside when it changes in that direction both into and out of ``k``.

    Parameters
    ----------
    signal : array, shape (n,)
    k : int
    """
    c = np.asarray(signal, dtype=float)
    if k <= 0 or k >= len(c) - 1:
        return None
    direction = np.sign(c[k] - c[k - 1])
    if direction == 0 or np.sign(c[k + 1] - c[k]) != direction:
        return None
    first, last = k - 1, k + 1
    while first > 0 and np.sign(c[first] - c[first - 1]) == direction:
        first -= 1
    while last < len(c) - 1 and np.sign(c[last + 1] - c[last]) == direction:
        last += 1
    return first, last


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
    for i in range(1, len(bounds) - 1):
        for ch in channels:
            ramp = ramp_around(X[:, ch], bounds[i])
            if ramp is None:
                continue
            b = bounds[i]
            ends = sorted(ramp, key=lambda e: (abs(e - b), -e))
            feasible = [e for e in ends if bounds[i - 1] < e < bounds[i + 1]]
            if feasible:
                bounds[i] = feasible[0]
                break
    return np.array([[a, b] for a, b in zip(bounds[:-1], bounds[1:])], dtype=int)
