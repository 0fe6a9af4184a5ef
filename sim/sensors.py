"""The twelve entity variables, computed from the physics at every 25 Hz sample.

* ``<entity>_distance`` (m): from the gripper's grasp point to the entity's grasp point.
* ``<entity>_contact`` (0/1): a finger touches the entity (pybullet contact points) at the sample.
* ``<entity>_weight`` (kg): the entity's load carried by the arm: the vertical force that the hand
  and fingers exert on it, summed over contact points over the sample's ten physics steps, divided
  by the same sum of g + a_z, the hand's own vertical acceleration (from the arm's kinematics,
  which the robot knows). The wrist's joint force-torque sensor is wrong whenever the fingers are
  loaded; contacts read at the sample instant alone ring by +-0.4 kg; and without the acceleration
  term a carried load reads 25 % heavy or light while the arm speeds up or slows down.
"""
from __future__ import annotations

import numpy as np
import pybullet as p

G = 9.81


def variable_specs(entities) -> list[dict]:
    """Names, kinds and units of the twelve variables, as written into every demo file."""
    out = []
    for e in entities:
        out.append({"name": f"{e}_distance", "kind": "continuous", "unit": "m"})
        out.append({"name": f"{e}_contact", "kind": "discrete", "unit": "1", "states": [0, 1]})
        out.append({"name": f"{e}_weight", "kind": "continuous", "unit": "kg"})
    return out


def _vertical(c) -> float:
    """Vertical force the robot exerts on body B at one contact point.

    contactNormalOnB points from B to A; A (the robot) pushes B along minus that normal, and the
    two friction forces act along their directions with the same sign convention.
    """
    return -(c[9] * c[7][2] + c[10] * c[11][2] + c[12] * c[13][2])


class SensorAccumulator:
    """Accumulates contact forces over the physics steps of one sample."""

    def __init__(self, world, carrying_links=(8, 9, 10), grasp_link: int = 11, finger_links=(9, 10)):
        self.world = world
        self.carrying_links = carrying_links
        self.finger_links = finger_links
        self.grasp_link = grasp_link
        self._force = {e: 0.0 for e in world.bodies}
        self._grip = {e: 0.0 for e in world.bodies}
        self._support = 0.0
        self._steps = 0
        self._vz = None

    def start_sample(self) -> None:
        self._force = {e: 0.0 for e in self._force}
        self._grip = {e: 0.0 for e in self._grip}
        self._support = 0.0
        self._steps = 0

    def accumulate(self) -> None:
        w = self.world
        # One query for every contact of the robot, bucketed by body (four queries cost 4x).
        by_body: dict[int, float] = {}
        grip: dict[int, float] = {}
        for c in p.getContactPoints(bodyA=w.robot, physicsClientId=w.cid):
            if c[3] in self.carrying_links:
                by_body[c[2]] = by_body.get(c[2], 0.0) + _vertical(c)
            if c[3] in self.finger_links:
                grip[c[2]] = grip.get(c[2], 0.0) + c[9]
        for e, uid in w.bodies.items():
            self._force[e] += by_body.get(uid, 0.0)
            self._grip[e] += grip.get(uid, 0.0)
        self._steps += 1
        state = p.getLinkState(w.robot, self.grasp_link, computeLinkVelocity=1, physicsClientId=w.cid)
        vz = state[6][2]
        az = 0.0 if self._vz is None else (vz - self._vz) * w.physics_hz
        self._vz = vz
        self._support += G + az

    def values(self) -> dict[str, float]:
        w = self.world
        ee, _ = w.grasp_pose()
        out = {}
        for e in w.bodies:
            out[f"{e}_distance"] = float(np.linalg.norm(ee - w.grasp_point(e)))
            out[f"{e}_contact"] = int(w.fingers_touch(e))
            out[f"{e}_weight"] = float(self._compensated(e))
        return out

    def _compensated(self, e: str) -> float:
        """The entity's load on the hand over the sample divided by g + a_z, kg (see the module docstring)."""
        return self._force[e] / self._support if self._support > 0 else 0.0

    def forces(self) -> tuple[dict[str, float], dict[str, float], dict[str, float]]:
        """Over the sample: the fingers' mean normal force on each entity (N), and its load on the
        hand divided by g and by g + a_z (kg): what a contact sensor and a load cell would feel
        (sim.noise)."""
        n = max(self._steps, 1)
        grip = {e: f / n for e, f in self._grip.items()}
        load = {e: f / (G * n) for e, f in self._force.items()}
        compensated = {e: self._compensated(e) for e in self._force}
        return grip, load, compensated
