"""The person's interventions, executed physically through the hand body.

The hand is kinematic (it goes where the person wants) and takes hold of an object with a fixed
constraint of limited force, a human grip: pulling the teabag out of the robot's fingers works
because 200 N beats the friction of a 40 N grasp, not because anything is teleported.

Each intervention is a list of phases; a phase moves the palm with minimum-jerk timing to a target
that may be re-evaluated every step (to catch a teabag the robot is carrying), then grabs or
releases. After the last phase the hand returns to where it rests.

The person gives way (``Intervention.gives_way``, the default): a kinematic palm would shove
whatever is in its path with unbounded force, so each physics step the palm's move is shortened
to keep ``CLEARANCE`` from the arm and from the objects it is not acting on (pybullet's closest
points), it steps back from one that comes at it (the kettle swung past a hand waiting at the
cup), what it holds keeps clear the same way (but not of what rests in it, the teabag in the cup), and a
phase ends only when the palm is at its target: a person slows and stops at an obstacle instead
of pushing through it. Moving around an obstacle comes from the same rule: the part of a move
towards the obstacle is taken away and the rest, along its surface, is kept, while the path
moves on. A person held up for ``PATIENCE`` goes on through for the rest of that move: the robot
yields to a near hand, so a hand that waited for the arm forever would wait for a robot that
waits for it. The arm is no obstacle while the person takes something out of its grip (the
snatch and the knock, until the release).
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Callable

import numpy as np
import pybullet as p

from sim import bodies
from sim.paths import min_jerk

GRIP_FORCE = 200.0  # N, the person's grip
CLEARANCE = 0.005  # m, how near the giving-way palm comes to what it must not touch
LAG = 0.01  # m, how near the palm must be to a phase's target for the phase to end
PATIENCE = 1.0  # s a person waits, held up, before going on through (the robot may be waiting too)
MAX_SPEED = 2.0  # m/s, the palm's speed back to its path after giving way (above any scripted move)
APPROACH_DISTANCE = 0.12  # m, how far out along a chosen approach the palm comes from (a forearm's reach round)
APPROACH_TIME = 0.4  # s, the last straight move in along it


@dataclass
class Phase:
    """Move the palm for ``duration`` seconds to ``target(world, start)``, where ``start`` is the
    palm's position when the phase began; then grab or release."""

    duration: float
    target: Callable[[object, np.ndarray], np.ndarray]
    then: str | None = None  # "grab" or "release"
    hold: bool = False  # the person waits there (a stay), rather than moves: no speed scales it
    at_grip: bool = False  # the palm works at the robot's grip: the arm is no obstacle


@dataclass
class Intervention:
    """A scheduled sequence of hand phases acting on one entity."""

    kind: str
    entity: str
    phases: list[Phase]
    started_at: float | None = None
    done: bool = False
    log: list[dict] = field(default_factory=list)
    gives_way: bool = True  # slow and stop at obstacles (module docstring), or push through
    _phase: int = 0
    _phase_t: float = 0.0
    _start_pos: np.ndarray | None = None
    _constraint: int | None = None
    _waited: float = 0.0  # s held up in this phase (see PATIENCE)
    _gave_way_in: int = -1
    _resting_on_held: set = field(default_factory=set)

    def start(self, world) -> None:
        self.started_at = world.t
        self._phase, self._phase_t = 0, 0.0
        self._start_pos = world.pose("hand")[0]
        self.log.append({"event": f"{self.kind} started", "t": round(world.t, 3)})

    def step(self, world) -> None:
        if self.started_at is None or self.done:
            return
        phase = self.phases[self._phase]
        self._phase_t = min(self._phase_t + 1.0 / world.physics_hz, phase.duration)
        s = float(min_jerk(np.array([self._phase_t / phase.duration]))[0])
        pos = path = self._start_pos + (phase.target(world, self._start_pos) - self._start_pos) * s
        if self.gives_way:
            here = world.pose("hand")[0]
            move = intended = _limit(path - here, MAX_SPEED / world.physics_hz)  # no jumps back to a path left behind
            pos = here + move
            if self._waited <= PATIENCE:
                obstacles = self._obstacles(world, phase)
                if self._constraint is not None:  # what rests on the held object moves with it
                    obstacles = [uid for uid in obstacles if uid not in self._resting_on_held]
                move = give_way(world, move, obstacles)
                if self._constraint is not None:  # what the palm holds keeps clear too
                    move = give_way(world, move, obstacles, mover=world.bodies[self.entity])
                # Never faster than the person moves: a step back is no leap.
                pos = here + _limit(move, MAX_SPEED / world.physics_hz)
                held_up = np.linalg.norm(pos - (here + intended)) > 1e-6
                if held_up and self._gave_way_in != self._phase:
                    self._gave_way_in = self._phase  # logged once a phase: a held-up palm is held up for many steps
                    self.log.append({"event": "hand gives way", "t": round(world.t, 3)})
                # Waiting is the time held up away from the path; past PATIENCE the person goes on.
                lagging = held_up and np.linalg.norm(pos - path) > LAG
                self._waited = self._waited + 1.0 / world.physics_hz if lagging else 0.0
                if self._waited > PATIENCE:
                    self.log.append({"event": "hand pushes through", "t": round(world.t, 3)})
        p.resetBasePositionAndOrientation(world.bodies["hand"], pos.tolist(), [0, 0, 0, 1], physicsClientId=world.cid)
        # A held-up palm lags its path and catches up, around the obstacle where it can; a phase ends
        # only where it was going (the grab is where the person meant to take hold).
        if self._phase_t >= phase.duration and np.linalg.norm(pos - path) <= LAG:
            if phase.then == "grab":
                self._grab(world)
            elif phase.then == "release":
                self._release(world)
            self._phase += 1
            self._phase_t, self._waited = 0.0, 0.0
            self._start_pos = pos
            if self._phase == len(self.phases):
                self.done = True
                self.log.append({"event": f"{self.kind} finished", "t": round(world.t, 3)})

    def _obstacles(self, world, phase: Phase) -> list[int]:
        """What the palm keeps clear of: the arm, and every object but the one it acts on."""
        skip = {"hand", self.entity}
        uids = [uid for name, uid in world.bodies.items() if name not in skip]
        return uids if phase.at_grip else [world.robot, *uids]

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
        # What touches it as it is taken (the teabag in the cup) goes with it, not in its way.
        self._resting_on_held = {pt[2] for pt in p.getContactPoints(bodyA=obj, physicsClientId=world.cid)}
        self.log.append({"event": f"hand grabs {self.entity}", "t": round(world.t, 3)})

    def _release(self, world) -> None:
        if self._constraint is not None:
            p.removeConstraint(self._constraint, physicsClientId=world.cid)
            self._constraint = None
        self.log.append({"event": f"hand releases {self.entity}", "t": round(world.t, 3)})


def _limit(move: np.ndarray, longest: float) -> np.ndarray:
    norm = float(np.linalg.norm(move))
    return move if norm <= longest else move * (longest / norm)


def give_way(world, move: np.ndarray, obstacles: list[int], mover: int | None = None) -> np.ndarray:
    """The palm's move, changed so that ``mover`` (the palm, or what it holds) ends ``CLEARANCE``
    or more from every obstacle.

    Parameters
    ----------
    world : sim.world.TeaWorld
    move : ndarray, shape (3,)
        The move the person intends this physics step (world frame, m).
    obstacles : list of int
        pybullet body ids to keep clear of.
    mover : int, optional
        The body that moves with the palm and must keep clear (default: the palm).

    Returns
    -------
    ndarray, shape (3,)
        The move with its part towards each near obstacle cut to the gap that is left, or turned
        into a step back where the obstacle is already nearer than ``CLEARANCE``. One pass over the
        closest points, linearised at the palm's present pose: at 240 Hz a step is millimetres.
    """
    mover = world.bodies["hand"] if mover is None else mover
    reach = CLEARANCE + float(np.linalg.norm(move)) + 0.002
    for uid in obstacles:
        for point in p.getClosestPoints(mover, uid, reach, physicsClientId=world.cid):
            away = np.asarray(point[7], dtype=float)  # normal on the obstacle, towards the palm
            gap = point[8] - CLEARANCE
            along = float(move @ away)
            if along < -gap:
                move = move + (-gap - along) * away
    return move


def approach_from(iv: Intervention, direction) -> Intervention:
    """``iv`` with the palm coming to its first target from ``direction``, shape (3,), in the table
    frame (``[0, 0, 1]``: from above; ``[0, -1, 0]``: from the robot's right): it goes first to the
    point ``APPROACH_DISTANCE`` out from the target along that direction, keeping clear of the arm
    on the way (a person reaches round the robot, not through it), and then moves straight in, in
    ``APPROACH_TIME``. The target may move (the teabag the robot carries), and the point out from
    it moves along. Every intervention's first move is to a place on an entity."""
    unit = np.asarray(direction, dtype=float)
    unit = unit / np.linalg.norm(unit)
    first = iv.phases[0]
    out = Phase(first.duration, lambda world, start: first.target(world, start) + APPROACH_DISTANCE * unit)
    iv.phases = [out, replace(first, duration=APPROACH_TIME), *iv.phases[1:]]
    return iv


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
    return [Phase(approach, _beside("teabag", TEABAG_SIDE + away), at_grip=True),
            Phase(grab, _beside("teabag", TEABAG_SIDE), then="grab", at_grip=True)]


def snatch_teabag(world, put_xy) -> Intervention:
    """Take the teabag out of the gripper from the front and put it down at ``put_xy``."""
    rest = np.asarray(world.placement.hand, dtype=float)
    put = np.array([put_xy[0] + TEABAG_SIDE, put_xy[1], bodies.TEABAG_HALF[2] + 0.012])
    return Intervention("snatch_teabag", "teabag", [
        *_take_teabag(0.8, 0.3, 0.04),
        Phase(0.5, _by([0.12, 0.0, 0.03]), at_grip=True),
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
        Phase(0.4, _fixed(drop), then="release", at_grip=True),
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
