"""A simple pouring model: water leaves the kettle while its spout is tilted past a threshold.

The kettle holds ``kettle_ml`` (1 mL = 1 g). While the kettle is tilted more than ``threshold``
(the angle between its up axis and the world's) water flows out at a rate proportional to the
excess tilt, ``rate_ml_s * (tilt - threshold) / (pi/2 - threshold)``. It lands in the cup when the
spout tip is over the cup's opening (horizontally within its radius, above its rim), and is spilled
otherwise. The masses of kettle and cup follow the water, so the weight sensor sees it.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pybullet as p

from sim import bodies


@dataclass
class WaterModel:
    kettle_ml: float = 250.0
    cup_ml: float = 0.0
    spilled_ml: float = 0.0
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
        self.kettle_ml -= flow
        return True
