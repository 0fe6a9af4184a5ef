"""Task entities built from primitive shapes (no mesh files): cup, kettle, teabag, hand.

Every body is built with ``physicsClientId`` passed explicitly. Compound shapes stay well under
``createCollisionShapeArray``'s 16 parts. Dimensions are in metres, masses in kilograms.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pybullet as p

CUP_RADIUS = 0.022          # inner radius of the cup's walls
CUP_HEIGHT = 0.085
CUP_MASS = 0.15
KETTLE_MASS = 0.35          # empty
KETTLE_BODY = (0.05, 0.06, 0.05)     # half extents of the kettle's body box
KETTLE_HANDLE_HEIGHT = 0.125         # height of the top handle bar's centre above the kettle's base
SPOUT_OFFSET = np.array([0.0, -0.11, 0.08])  # spout tip in the kettle's frame (towards -y)
TEABAG_HALF = (0.015, 0.012, 0.014)  # a tea pyramid bag: small, light and tall enough to pinch
TEABAG_MASS = 0.03  # weighted: at 12 g pybullet's solver squeezes it out of a 40 N grasp (4 of 8)
HAND_HALF = (0.05, 0.04, 0.012)      # a flat palm, facing up
# Each entity's horizontal radius around the point motion capture tracks (its grasp point), m:
# the cup's wall, the kettle's body (its spout reaches 5 cm further, on one side), the teabag's
# and the palm's half diagonals.
FOOTPRINTS = {"teabag": 0.02, "cup": CUP_RADIUS + 0.004, "kettle": 0.08, "hand": 0.065}
# Entities whose grasp is the same with the hand turned a quarter about the vertical: the teabag,
# a near-square box whose both widths fit well inside the open fingers.
QUARTER_TURN_GRASPS = ("teabag",)


@dataclass
class Body:
    uid: int
    name: str


def _compound(cid: int, parts: list[tuple], mass: float, position, color, friction: float = 1.0) -> int:
    """A rigid body made of boxes: parts are (half_extents, offset) or (half_extents, offset, yaw)."""
    shapes = [p.GEOM_BOX] * len(parts)
    halfs = [list(part[0]) for part in parts]
    offsets = [list(part[1]) for part in parts]
    orns = [list(p.getQuaternionFromEuler([0.0, 0.0, part[2] if len(part) > 2 else 0.0])) for part in parts]
    col = p.createCollisionShapeArray(shapes, halfExtents=halfs, collisionFramePositions=offsets,
                                      collisionFrameOrientations=orns, physicsClientId=cid)
    vis = p.createVisualShapeArray(shapes, halfExtents=halfs, visualFramePositions=offsets,
                                   visualFrameOrientations=orns, rgbaColors=[color] * len(parts),
                                   physicsClientId=cid)
    uid = p.createMultiBody(mass, col, vis, basePosition=list(position), physicsClientId=cid)
    p.changeDynamics(uid, -1, lateralFriction=friction, spinningFriction=0.001, rollingFriction=0.0001,
                     physicsClientId=cid)
    return uid


def make_cup(cid: int, position) -> Body:
    """A cup: a base plate and eight wall plates around a vertical axis (9 parts)."""
    wall, base = 0.004, 0.005
    n = 8
    r = CUP_RADIUS + wall / 2
    half_width = r * math.tan(math.pi / n) + wall / 2
    parts = [((CUP_RADIUS + wall, CUP_RADIUS + wall, base / 2), (0.0, 0.0, base / 2))]
    for k in range(n):
        a = 2 * math.pi * k / n
        parts.append(((wall / 2, half_width, CUP_HEIGHT / 2), (r * math.cos(a), r * math.sin(a), base + CUP_HEIGHT / 2), a))
    pos = np.asarray(position, dtype=float)
    return Body(_compound(cid, parts, CUP_MASS, (pos[0], pos[1], 0.0005), [0.9, 0.9, 0.95, 1]), "cup")


def make_kettle(cid: int, position) -> Body:
    """A kettle: body, spout towards -y and a handle bar across the top along x (grasped from
    above). Pouring rotates it about the bar's own axis, which the fingers hold by its faces."""
    bx, by, bz = KETTLE_BODY
    parts = [
        ((bx, by, bz), (0.0, 0.0, bz)),                                   # body
        ((0.008, 0.03, 0.008), (0.0, -(by + 0.02), 0.075)),               # spout
        ((0.008, 0.008, 0.0125), (-0.045, 0.0, 2 * bz + 0.0125)),         # rear post
        ((0.008, 0.008, 0.0125), (0.045, 0.0, 2 * bz + 0.0125)),          # front post
        # A tall bar: the fingertips close on its middle and can never hook under it.
        ((0.053, 0.009, 0.015), (0.0, 0.0, KETTLE_HANDLE_HEIGHT)),        # handle bar
    ]
    pos = np.asarray(position, dtype=float)
    return Body(_compound(cid, parts, KETTLE_MASS, (pos[0], pos[1], 0.0005), [0.8, 0.3, 0.2, 1]), "kettle")


def make_teabag(cid: int, position) -> Body:
    pos = np.asarray(position, dtype=float)
    return Body(_compound(cid, [(TEABAG_HALF, (0.0, 0.0, 0.0))], TEABAG_MASS,
                          (pos[0], pos[1], TEABAG_HALF[2] + 0.0005), [0.95, 0.85, 0.6, 1]), "teabag")


def make_hand(cid: int, position) -> Body:
    """The person's hand: a palm that the scenario moves kinematically (mass 0)."""
    pos = np.asarray(position, dtype=float)
    return Body(_compound(cid, [(HAND_HALF, (0.0, 0.0, 0.0))], 0.0, pos, [0.9, 0.7, 0.6, 1]), "hand")
