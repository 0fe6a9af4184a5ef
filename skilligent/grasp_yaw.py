"""Which way the open hand faces as it goes down to a small object that lies beside another one.

The demonstrations take the teabag with one yaw of the hand, the one the teacher used, and the
skills learned from them repeat it. The Panda hand is 21 cm long along its fingers' travel and
7 cm across: a teabag knocked onto the table 8 cm from the cup, on the cup's side along that
length, cannot be reached without the hand striking the cup (docs/results.md, "Beyond the
demonstrated placements"). An object whose grasp is the same a quarter turn later (the teabag is
a near-square box, 30 x 24 mm, either side well inside the fingers' 8 cm) can be taken with the
hand turned by 90 degrees about the vertical; the hand turns when that clears its neighbours and
the demonstrated yaw does not (docs/design.md, "Grasp yaw").
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

QUARTER = np.pi / 2


@dataclass(frozen=True)
class HandGeometry:
    """What the hand-turning needs to know about the hand and the entities.

    Attributes
    ----------
    half_length, half_width : float
        Half the hand's horizontal extent along its fingers' travel and across it, m.
    footprints : mapping entity -> float
        Each entity's horizontal radius around its tracked point, m.
    turnable : tuple of str
        Entities whose grasp is the same with the hand turned a quarter about the vertical.
    margin : float
        Clearance wanted between the hand and a neighbour's footprint, m.
    """

    half_length: float
    half_width: float
    footprints: Mapping[str, float] = field(default_factory=dict)
    turnable: tuple[str, ...] = ()
    margin: float = 0.01


def quaternion_matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrix (3, 3) of a quaternion x y z w (4,)."""
    x, y, z, w = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def turned(q: np.ndarray, yaw: float) -> np.ndarray:
    """The orientation ``q`` (x y z w, (4,)) turned by ``yaw`` about the world's vertical."""
    x, y, z, w = np.asarray(q, dtype=float)
    s, c = np.sin(yaw / 2.0), np.cos(yaw / 2.0)  # the turn (0, 0, s, c), applied first on the left
    return np.array([c * x - s * y, c * y + s * x, c * z + s * w, c * w - s * z])


def finger_axis(orientation: np.ndarray) -> np.ndarray:
    """The horizontal direction (2,) of the fingers' travel (the grasp frame's y axis)."""
    axis = quaternion_matrix(orientation)[:2, 1]
    norm = float(np.linalg.norm(axis))
    return axis / norm if norm > 1e-9 else np.array([0.0, 1.0])


def clearance(point: np.ndarray, axis: np.ndarray, others: Mapping[str, np.ndarray], geometry: HandGeometry) -> float:
    """The least horizontal gap, m, between the hand's footprint (a rectangle about ``point``,
    its length along ``axis``) and the footprint of any entity in ``others`` (name -> position);
    infinite with no others, negative where they overlap."""
    across = np.array([-axis[1], axis[0]])
    gap = np.inf
    for name, where in others.items():
        d = np.asarray(where, dtype=float)[:2] - np.asarray(point, dtype=float)[:2]
        outside = np.maximum(np.abs([d @ axis, d @ across]) - [geometry.half_length, geometry.half_width], 0.0)
        gap = min(gap, float(np.linalg.norm(outside)) - geometry.footprints.get(name, 0.0))
    return gap


def clearing_yaw(entity: str, point: np.ndarray, orientation: np.ndarray, positions: Mapping[str, np.ndarray | None],
                 geometry: HandGeometry) -> float:
    """The yaw, 0 or a quarter turn, to give the open hand going down to ``entity`` at ``point``:
    a quarter turn when ``entity`` is turnable, the demonstrated yaw (``orientation``) leaves less
    than the margin to a neighbour, and the turn leaves more."""
    if entity not in geometry.turnable:
        return 0.0
    others = {e: x for e, x in positions.items() if e != entity and x is not None}
    axis = finger_axis(orientation)
    as_shown = clearance(point, axis, others, geometry)
    if as_shown >= geometry.margin:
        return 0.0
    turned_axis = np.array([-axis[1], axis[0]])
    return QUARTER if clearance(point, turned_axis, others, geometry) > as_shown else 0.0
