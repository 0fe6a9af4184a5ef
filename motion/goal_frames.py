"""In which frame a primitive's goal lies, learned from where its demonstrations ended.

A primitive that grasps the teabag ends at the teabag wherever it stood; one that lifts the hand
ends a few centimetres above where it started; one that goes home ends at the same place in the
room. Given, for every demonstrated instance, the end point and the origin of each candidate frame
(the world, the segment's start, every entity that stood still), the frame is the one in which
the end points agree best: the smallest robust spread of end point minus origin.

A few instances can agree in a wrong frame by chance: deliveries to a palm that stood at the
same place in each of them make a goal fixed in the room look as good as one on the palm. A
caller that knows the frame a larger sample of the same motion chose passes it as ``prior``.
Where these instances favour the room over it, the prior stands unless they tell the two apart:
their ends fit it worse than that sample did, and its origin moved, across these instances, by
more than that misfit. A prior on an entity stands, too, over the start or another entity these
instances favour, when they fit it as well as that sample did: a goal relative to the start adds
onto wherever the motion before it ended, which these instances do not choose (a descent over the
cup of 8 mm after an approach that had come low in three demos puts the pour 20 mm high after the
usual approach), while the entity's frame holds however the motion before went. Over a prior of
the start, or one they fit worse, these instances' own choice stands.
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


def choose_goal_frame(ends: np.ndarray, origins: Mapping[str, np.ndarray],
                      prior: tuple[str, float] | None = None) -> GoalFrame:
    """The frame in which the demonstrated end points agree best.

    Parameters
    ----------
    ends : array, shape (n_instances, 3)
        Where each instance ended.
    origins : mapping name -> array, shape (n_instances, 3)
        Each candidate frame's origin in each instance. Ties go to the first candidate, so list
        the simplest first (world, then start).
    prior : (frame, spread), optional
        The frame chosen on a larger sample that contains these instances, and its spread there.
        It is kept over the world frame when it is a candidate here and these instances do not
        tell the two apart, and a prior on an entity over any frame when these instances fit it
        as well as that sample did (see the module docstring).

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
    if prior is not None and prior[0] in spreads and best != prior[0]:
        if best == "world":
            if not _separates(ends, origins, prior, best, spreads):
                best = prior[0]
        elif prior[0] not in ("world", "start") and spreads[prior[0]] <= prior[1]:
            best = prior[0]
    return GoalFrame(best, offsets[best], spreads[best], spreads)


def _separates(ends: np.ndarray, origins: Mapping[str, np.ndarray], prior: tuple[str, float], best: str,
               spreads: Mapping[str, float]) -> bool:
    """Whether these instances tell the frame ``best`` from the prior's (see the module docstring).
    Meant for ``best`` the world: the misfit then bounds how far the prior's origin must have
    moved for the fixed ends to tell against it (between two moving frames a large misfit can
    come with origins that moved less, and their own choice is left alone)."""
    misfit = spreads[prior[0]]
    if misfit <= prior[1]:
        return False
    apart = np.asarray(origins[prior[0]], dtype=float).reshape(ends.shape) - \
        np.asarray(origins[best], dtype=float).reshape(ends.shape)
    moved = float(np.median(np.linalg.norm(apart - np.median(apart, axis=0), axis=1)))
    return moved > misfit
