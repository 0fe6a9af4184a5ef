"""Task predicates, for evaluation only: the learning pipeline and the agent never read them."""
from __future__ import annotations

import numpy as np
import pybullet as p

from sim import bodies
from sim.teacher import TEABAG_GRIP_ABOVE
from sim.world import FINGER_LINKS, SAMPLE_HZ


def _upright(world, entity: str) -> bool:
    return bool(np.array(p.getMatrixFromQuaternion(world.pose(entity)[1]))[8] > 0.9)


def teabag_in_cup(world) -> bool:
    tb, _ = world.pose("teabag")
    cup, _ = world.pose("cup")
    return bool(np.linalg.norm(tb[:2] - cup[:2]) < bodies.CUP_RADIUS and cup[2] - 0.01 < tb[2] < cup[2] + bodies.CUP_HEIGHT)


def cup_delivered(world) -> bool:
    """The cup stands upright on the person's palm and the gripper has let go."""
    cup, _ = world.pose("cup")
    palm = world.grasp_point("hand")
    on_palm = np.linalg.norm(cup[:2] - palm[:2]) < bodies.HAND_HALF[0] and abs(cup[2] - palm[2]) < 0.02
    held = bool(p.getContactPoints(bodyA=world.robot, bodyB=world.bodies["cup"], physicsClientId=world.cid))
    return bool(on_palm and not held and _upright(world, "cup"))


def teabag_graspable(world, descend: float = 0.9, close: float = 1.0) -> bool:
    """Whether the teacher's grasp, begun where the hand is now, takes hold of the teabag: the grasp
    point straight down to the teacher's grasp height over ``descend`` seconds, the fingers closed
    for ``close`` seconds, and both then touch it. A judge's test of an approach (it moves the arm),
    run after the episode: an approach that ended off the mark, or knocked the teabag, fails it."""
    start, orn = world.grasp_pose()
    goal = start.copy()
    goal[2] = world.grasp_point("teabag")[2] + TEABAG_GRIP_ABOVE
    q = world.read().q
    n = max(1, int(round(descend * SAMPLE_HZ)))
    for k in range(1, n + 1):
        q = world.ik(start + (goal - start) * k / n, orn, q)
        world.command(q)
        world.step()
    world.command(q, 0.0)
    for _ in range(int(round(close * SAMPLE_HZ))):
        world.step()
    return world.fingers_touching("teabag") == set(FINGER_LINKS)


def predicates(world) -> dict:
    """Every predicate of the tea service and whether the task is complete."""
    out = {
        "teabag_in_cup": teabag_in_cup(world),
        "water_in_cup_ml": float(world.water.cup_ml),
        "spilled_ml": float(world.water.spilled_ml),
        "poured_at_hand_ml": float(world.water.at_hand_ml),
        "cup_delivered": cup_delivered(world),
        "kettle_upright": _upright(world, "kettle"),
        "teabag_in_cup_at_delivery": teabag_in_cup(world),
    }
    out["complete"] = bool(out["teabag_in_cup"] and out["water_in_cup_ml"] >= 100.0 and out["spilled_ml"] < 10.0
                           and out["cup_delivered"] and out["kettle_upright"])
    return out
