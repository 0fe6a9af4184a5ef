"""In which frame a primitive's goal lies, learned from where its demonstrations ended.

A primitive that grasps the teabag ends at the teabag wherever it stood; one that lifts the hand
ends a few centimetres above where it started; one that goes home ends at the same place in the
room. Given, for every demonstrated instance, the end point and the origin of each candidate frame
(the world, the segment's start, every entity that stood still), the frame is the one in which
the end points agree best: the smallest robust spread of end point minus origin.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np


@dataclass
class GoalFrame:
    """A goal expressed in a frame.

    Attributes
    ----------
    frame : str
        Name of the frame (``world``, ``start``, or what the caller called an origin).
    offset : array, shape (3,)
        Goal minus the frame's origin (the median over instances).
    spread : float
        Median distance of the instances' goals from origin + offset, same unit as the points.
    spreads : dict
        That spread for every candidate, for the record.
    """

    frame: str
    offset: np.ndarray
    spread: float
    spreads: dict[str, float]

    def goal(self, origin: np.ndarray) -> np.ndarray:
        """The goal point, shape (3,), for the frame's origin now, shape (3,)."""
        return np.asarray(origin, dtype=float) + self.offset


def choose_goal_frame(ends: np.ndarray, origins: Mapping[str, np.ndarray]) -> GoalFrame:
    """The frame in which the demonstrated end points agree best.

    Parameters
    ----------
    ends : array, shape (n_instances, 3)
        Where each instance ended.
    origins : mapping name -> array, shape (n_instances, 3)
        Each candidate frame's origin in each instance. Ties go to the first candidate, so list
        the simplest first (world, then start).

    Returns
    -------
    GoalFrame
    """
    ends = np.asarray(ends, dtype=float)
    if ends.ndim != 2 or ends.shape[1] != 3 or len(ends) == 0:
        raise ValueError(f"expected end points of shape (n, 3) with n >= 1, got {ends.shape}")
    if not origins:
        raise ValueError("no candidate frames")
    spreads, offsets = {}, {}
    for name, origin in origins.items():
        rel = ends - np.asarray(origin, dtype=float).reshape(ends.shape)
        # Median, not mean: a mislabelled instance must not pull the goal or hide the right frame.
        offsets[name] = np.median(rel, axis=0)
        spreads[name] = float(np.median(np.linalg.norm(rel - offsets[name], axis=1)))
    best = min(spreads, key=lambda n: spreads[n])
    return GoalFrame(best, offsets[best], spreads[best], spreads)
