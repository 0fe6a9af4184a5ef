"""The person's interventions, executed physically through the hand body.

The hand is kinematic (it goes where the person wants) and takes hold of an object with a fixed
constraint of limited force, a human grip: pulling the teabag out of the robot's fingers works
because 200 N beats the friction of a 40 N grasp, not because anything is teleported.

Each intervention is a list of phases; a phase moves the palm with minimum-jerk timing to a target
that may be re-evaluated every step (to catch a teabag the robot is carrying), then grabs or
releases. After the last phase the hand returns to where it rests.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import pybullet as p

from sim import bodies
from sim.paths import min_jerk

GRIP_FORCE = 200.0  # N, the person's grip


@dataclass
class Phase:
    """Move the palm for ``duration`` seconds to ``target(world, start)``, where ``start`` is the
    palm's position when the phase began; then grab or release."""

    duration: float
    target: Callable[[object, np.ndarray], np.ndarray]
    then: str | None = None  # "grab" or "release"
    hold: bool = False  # the person waits there (a stay), rather than moves: no speed scales it


@dataclass
class Intervention:
    """A scheduled sequence of hand phases acting on one entity."""

    kind: str
    entity: str
    phases: list[Phase]
    started_at: float | None = None
    done: bool = False
    log: list[dict] = field(default_factory=list)
    _phase: int = 0
    _phase_t: float = 0.0
    _start_pos: np.ndarray | None = None
    _constraint: int | None = None

    def start(self, world) -> None:
        self.started_at = world.t
        self._phase, self._phase_t = 0, 0.0
        self._start_pos = world.pose("hand")[0]
        self.log.append({"event": f"{self.kind} started", "t": round(world.t, 3)})

    def step(self, world) -> None:
        if self.started_at is None or self.done:
            return
        phase = self.phases[self._phase]
        self._phase_t += 1.0 / world.physics_hz
        s = float(min_jerk(np.array([self._phase_t / phase.duration]))[0])
        pos = self._start_pos + (phase.target(world, self._start_pos) - self._start_pos) * s
        p.resetBasePositionAndOrientation(world.bodies["hand"], pos.tolist(), [0, 0, 0, 1], physicsClientId=world.cid)
        if self._phase_t >= phase.duration:
            if phase.then == "grab":
                self._grab(world)
            elif phase.then == "release":
                self._release(world)
            self._phase += 1
            self._phase_t = 0.0
            self._start_pos = pos
            if self._phase == len(self.phases):
                self.done = True
                self.log.append({"event": f"{self.kind} finished", "t": round(world.t, 3)})

    def _grab(self, world) -> None:
        hand_pos, _ = world.pose("hand")
        obj = world.bodies[self.entity]
        obj_pos, obj_orn = world.pose(self.entity)
        inv_pos, inv_orn = p.invertTransform(obj_pos, obj_orn)
        rel = p.multiplyTransforms(inv_pos, inv_orn, hand_pos.tolist(), [0, 0, 0, 1])
        self._constraint = p.createConstraint(world.bodies["hand"], -1, obj, -1, p.JOINT_FIXED, [0, 0, 0],
                                              [0, 0, 0], rel[0], childFrameOrientation=rel[1],
                                              physicsClientId=world.cid)
        p.changeConstraint(self._constraint, maxForce=GRIP_FORCE, physicsClientId=world.cid)
        self.log.append({"event": f"hand grabs {self.entity}", "t": round(world.t, 3)})

    def _release(self, world) -> None:
        if self._constraint is not None:
            p.removeConstraint(self._constraint, physicsClientId=world.cid)
            self._constraint = None
        self.log.append({"event": f"hand releases {self.entity}", "t": round(world.t, 3)})


def _above(entity: str, height: float) -> Callable:
    def target(world, start):
        pos, _ = world.pose(entity)
        return pos + np.array([0.0, 0.0, height])
    return target


def _fixed(xyz) -> Callable:
    xyz = np.asarray(xyz, dtype=float)
    return lambda world, start: xyz


def _by(offset) -> Callable:
    """Relative to where the phase starts (a pull), not to an object that moves with the hand."""
    offset = np.asarray(offset, dtype=float)
    return lambda world, start: start + offset


def _beside(entity: str, dx: float) -> Callable:
    def target(world, start):
        pos, _ = world.pose(entity)
        return pos + np.array([dx, 0.0, 0.0])
    return target


# The palm's centre beside the teabag on the person's side (+x), its edge 3 mm off the bag.
TEABAG_SIDE = bodies.TEABAG_HALF[0] + bodies.HAND_HALF[0] + 0.003


def _take_teabag(approach: float, grab: float, away: float) -> list[Phase]:
    """The palm to ``away`` in front of the teabag (which may be moving), then to its side, and grab."""
    return [Phase(approach, _beside("teabag", TEABAG_SIDE + away)), Phase(grab, _beside("teabag", TEABAG_SIDE), then="grab")]


def snatch_teabag(world, put_xy) -> Intervention:
    """Take the teabag out of the gripper from the front and put it down at ``put_xy``."""
    rest = np.asarray(world.placement.hand, dtype=float)
    put = np.array([put_xy[0] + TEABAG_SIDE, put_xy[1], bodies.TEABAG_HALF[2] + 0.012])
    return Intervention("snatch_teabag", "teabag", [
        *_take_teabag(0.8, 0.3, 0.04),
        Phase(0.5, _by([0.12, 0.0, 0.03])),
        Phase(0.7, _fixed(put + np.array([0, 0, 0.08]))),
        Phase(0.4, _fixed(put), then="release"),
        Phase(0.4, _fixed(put + np.array([0.05, 0, 0.08]))),
        Phase(0.8, _fixed(rest)),
    ])


def knock_teabag(world, put_xy) -> Intervention:
    """Knock the teabag out of the gripper: a quick swipe from the front takes it and lets it drop
    onto the table at ``put_xy`` from a few centimetres up (a teabag lost on the way, not handed over)."""
    rest = np.asarray(world.placement.hand, dtype=float)
    drop = np.array([put_xy[0] + TEABAG_SIDE, put_xy[1], bodies.TEABAG_HALF[2] + 0.03])
    return Intervention("knock_teabag", "teabag", [
        *_take_teabag(0.5, 0.15, 0.03),
        Phase(0.4, _fixed(drop), then="release"),
        Phase(0.3, _by([0.06, 0.0, 0.06])),
        Phase(0.8, _fixed(rest)),
    ])


# The palm beside the cup, on the person's side (+x), its edge 3 mm off the wall, below the rim.
CUP_SIDE = np.array([bodies.CUP_RADIUS + 0.004 + bodies.HAND_HALF[0] + 0.003, 0.0, 0.6 * bodies.CUP_HEIGHT])
GRIPS = ("rim", "side")


def move_cup(world, to_xy, grip: str = "rim") -> Intervention:
    """Pick the cup up and set it down at ``to_xy``: by its rim from above, or (``grip="side"``)
    from the person's side below the rim, which reaches a cup under a pouring spout."""
    rest = np.asarray(world.placement.hand, dtype=float)
    if grip == "side":
        dest = np.array([to_xy[0], to_xy[1], 0.002]) + CUP_SIDE
        return Intervention("move_cup", "cup", [
            Phase(0.7, _at_cup(CUP_SIDE, 0.05)),
            Phase(0.3, _at_cup(CUP_SIDE, 0.0), then="grab"),
            Phase(0.3, _by([0.0, 0.0, 0.02])),
            Phase(0.7, _fixed(dest + np.array([0, 0, 0.02]))),
            Phase(0.3, _fixed(dest), then="release"),
            Phase(0.4, _by([0.06, 0.0, 0.0])),
            Phase(0.8, _fixed(rest)),
        ])
    if grip != "rim":
        raise ValueError(f"grip must be one of {GRIPS}, got {grip!r}")
    top = bodies.CUP_HEIGHT + bodies.HAND_HALF[2] + 0.01
    dest = np.array([to_xy[0], to_xy[1], top + 0.004])
    return Intervention("move_cup", "cup", [
        Phase(0.9, _above("cup", top + 0.05)),
        Phase(0.3, _above("cup", top), then="grab"),
        Phase(0.6, _fixed(dest + np.array([0, 0, 0.06]))),
        Phase(0.6, _fixed(dest), then="release"),
        Phase(0.5, _fixed(dest + np.array([0, 0, 0.08]))),
        Phase(0.8, _fixed(rest)),
    ])


def _at_cup(offset, away: float) -> Callable:
    """The palm at ``offset`` from the cup (which may be moving), ``away`` further out towards the
    person (+x)."""
    offset, shift = np.asarray(offset, dtype=float), np.array([away, 0.0, 0.0])
    return lambda world, start: world.pose("cup")[0] + offset + shift


def reach_cup(world, stay: float = 1.0) -> Intervention:
    """The person's hand goes to the cup, its edge over the rim on the person's side, stays
    ``stay`` seconds and withdraws (the paper's Fig. 10a: a hand at the cup while the robot pours;
    water poured meanwhile is counted, :mod:`sim.water`)."""
    rest = np.asarray(world.placement.hand, dtype=float)
    over = np.array([bodies.CUP_RADIUS + bodies.HAND_HALF[0] - 0.008, 0.0,
                     bodies.CUP_HEIGHT + bodies.HAND_HALF[2] + 0.004])
    return Intervention("reach_cup", "cup", [
        Phase(0.8, _at_cup(over, 0.06)),
        Phase(0.4, _at_cup(over, 0.0)),
        Phase(stay, _at_cup(over, 0.0), hold=True),
        Phase(0.4, _at_cup(over, 0.08)),
        Phase(0.8, _fixed(rest)),
    ])


def insert_teabag(world) -> Intervention:
    """Do the robot's first step for it: put the teabag into the cup."""
    rest = np.asarray(world.placement.hand, dtype=float)
    top = bodies.TEABAG_HALF[2] + bodies.HAND_HALF[2] + 0.004
    def over_cup(world, start):
        return world.pose("cup")[0] + np.array([0.0, 0.0, bodies.CUP_HEIGHT + top + 0.03])

    return Intervention("insert_teabag", "teabag", [
        Phase(0.7, _above("teabag", top + 0.03)),
        Phase(0.2, _above("teabag", top), then="grab"),
        Phase(0.5, lambda w, start: over_cup(w, start) + np.array([0, 0, 0.05])),
        Phase(0.5, over_cup, then="release"),
        Phase(0.8, _fixed(rest)),
    ])
