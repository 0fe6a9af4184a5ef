"""A skill being executed: its DMP steppers, when it has finished, and the DMP helpers the agent's
moves are made of (a spring without forcing, the rise before a descent)."""
from __future__ import annotations

import copy

import numpy as np

from motion.dmp import DMPStepper
from skilligent.clearance import Watch
from skilligent.decision import option_id
from skilligent.skills import Skill

RISE_MIN = 0.01  # m: a rise smaller than this is left out (Agent, "Rise first")


class RunningSkill:
    """A skill being executed: its DMP stepper and how its goal is recomputed."""

    def __init__(self, affordance: str, primitive: str, option: int, skill: Skill, dmp, x0, xd0, goal, start_ee,
                 path=None, path_v0=None, path_goal=None, duration: float | None = None):
        self.affordance, self.primitive, self.option, self.skill = affordance, primitive, option, skill
        self.option_id = option_id(affordance, primitive)
        self.duration = skill.duration if duration is None else duration
        self.stepper = DMPStepper(dmp, x0, goal, self.duration, xd0)
        # The grasp point's path in task space (see "Motion"), from where it is now.
        self.path = None if path is None else DMPStepper(path, np.asarray(start_ee, dtype=float), path_goal,
                                                         self.duration, path_v0)
        self.start_ee = start_ee
        self.origin: np.ndarray | None = None
        self.keep_at_start: float | None = None
        self.preempting = False  # started by a pre-emption: no chain flows from it until it completes
        self.lets_go = False  # commands the fingers wider than they were when it started
        self.again = False  # a let-go run once more (Agent, "Let go again"): no third time
        self.robot_still = False
        self._last: np.ndarray | None = None
        self.watch: Watch | None = None  # its kept relations (see "Yield")
        self.previous: RunningSkill | None = None  # the skill that ended where this one started
        self.retreat = False  # going back to where a yielded skill started
        self.fixed = False  # its goal does not follow an entity
        self.carried: set[str] = set()  # what the robot held when it yielded (a retreat does not follow it)
        self.floor = 0.0  # the grasp point's height when it yielded (a retreat does not go lower)
        self.rising = False  # the rise before its skill (see "Rise first"): the skill starts when it ends
        self.pre: dict | None = None  # the evidence when it started (see "Recognise")
        self.shift = np.zeros(3)  # its goal's shift for how the object held sits in the hand (see "Held frame")

    @property
    def finished(self) -> bool:
        st = self.stepper
        settled = np.max(np.abs(st.x - st.goal_target)) < 0.01 and np.max(np.abs(st.xd)) < 0.05
        return st.t >= self.duration and ((settled and self.robot_still) or st.t >= 2.0 * self.duration)

    def observe(self, q: np.ndarray, gripper: float | None) -> None:
        """The measured state after a tick: the skill is done only once the arm and fingers have
        come to rest too (fingers lag their command; opening on a kettle handle takes a while)."""
        state = np.concatenate([q, [gripper if gripper is not None else 0.0]])
        if self._last is not None:
            step = np.abs(state - self._last)
            self.robot_still = bool(np.max(step[:7]) < 0.002 and step[7] < 0.0005)
        self._last = state


def spring(dmp):
    """A copy of ``dmp`` without its forcing term: the transformation system alone, a critically
    damped approach to a goal that may move, started smoothly (Hoffmann et al.'s -K (g - x0) s term)."""
    out = copy.copy(dmp)
    out.weights_ = np.zeros_like(dmp.weights_)
    return out


def rise_point(start: np.ndarray, goal: np.ndarray, ee: np.ndarray, point: np.ndarray) -> np.ndarray | None:
    """Where the hand at ``ee`` (3,) rises to before a path demonstrated from ``start`` to ``goal``
    (3,) runs to ``point`` (3,) (Agent, "Rise first"): straight up until ``point`` lies below at the
    demonstrated angle of descent, at most as high above it as the demonstration began. None when
    the demonstration did not come down, or the rise would be under ``RISE_MIN``."""
    shown = np.asarray(goal, dtype=float) - np.asarray(start, dtype=float)
    drop = -float(shown[2])
    if drop <= 0.0:
        return None
    across = float(np.linalg.norm(point[:2] - ee[:2]))
    slope = drop / max(float(np.linalg.norm(shown[:2])), 1e-9)
    height = float(point[2]) + min(across * slope, drop)
    if height < float(ee[2]) + RISE_MIN:
        return None
    return np.array([ee[0], ee[1], height])
