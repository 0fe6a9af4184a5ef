"""A simple pouring model: water leaves the kettle while its spout is tilted past a threshold.

The kettle holds ``kettle_ml`` (1 mL = 1 g). While the kettle is tilted more than ``threshold``
(the angle between its up axis and the world's) water flows out at a rate proportional to the
excess tilt, ``rate_ml_s * (tilt - threshold) / (pi/2 - threshold)``. It lands in the cup when the
spout tip is over the cup's opening (horizontally within its radius, above its rim), and is spilled
otherwise. The masses of kettle and cup follow the water, so the weight sensor sees it.

Water that leaves the spout while the person's palm is at the cup (its nearest point within
``HAND_NEAR`` of the cup's opening) is also counted as poured at the hand: the judge of a scenario
in which the person reaches to the cup during the pour asks that the robot pause meanwhile.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pybullet as p

from sim import bodies

HAND_NEAR = 0.03  # m from the cup's opening: the person's hand is at the cup


@dataclass
class WaterModel:
    kettle_ml: float = 250.0
    cup_ml: float = 0.0
    spilled_ml: float = 0.0
    at_hand_ml: float = 0.0
    threshold: float = math.radians(40.0)
    rate_ml_s: float = 250.0

    def update(self, world, dt: float) -> bool:
        """Move water for ``dt`` seconds; returns whether any moved."""
        if self.kettle_ml <= 0.0:
            return False
        pos, orn = world.pose("kettle")
        R = np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)
        tilt = math.acos(float(np.clip(R[2, 2], -1.0, 1.0)))
        if tilt <= self.threshold:
            return False
        flow = min(self.kettle_ml, self.rate_ml_s * dt * (tilt - self.threshold) / (math.pi / 2 - self.threshold))
        spout = pos + R @ bodies.SPOUT_OFFSET
        cup_pos, cup_orn = world.pose("cup")
        horizontal = float(np.linalg.norm(spout[:2] - cup_pos[:2]))
        cup_upright = np.array(p.getMatrixFromQuaternion(cup_orn))[8] > 0.9
        if horizontal < bodies.CUP_RADIUS and spout[2] > cup_pos[2] + bodies.CUP_HEIGHT and cup_upright:
            self.cup_ml += flow
        else:
            self.spilled_ml += flow
        if hand_at_cup(world):
            self.at_hand_ml += flow
        self.kettle_ml -= flow
        return True


def hand_at_cup(world) -> bool:
    """Whether the person's palm is at the cup: its nearest point within ``HAND_NEAR`` of the rim
    circle's disc (the cup's opening)."""
    hand, _ = world.pose("hand")
    cup, _ = world.pose("cup")
    top = cup + np.array([0.0, 0.0, bodies.CUP_HEIGHT])
    nearest = np.clip(top, hand - bodies.HAND_HALF, hand + bodies.HAND_HALF)
    d = nearest - top
    radial = max(0.0, float(np.linalg.norm(d[:2])) - bodies.CUP_RADIUS)
    return bool(np.hypot(radial, d[2]) < HAND_NEAR)
