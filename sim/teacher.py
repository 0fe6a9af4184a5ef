"""The scripted teacher: performs the tea service the way a person guiding the arm would.

Fourteen sub-motions (approach, grasp, deliver, release the teabag; approach, grasp, deliver, tilt,
place, release the kettle; approach, grasp, deliver, release the cup). Each moves the grasp point
along a smooth curve with minimum-jerk timing; via points, speeds and holds vary from demo to demo,
and a millimetre of tremor rides on top. The arm follows by inverse kinematics and position control,
the fingers by force-limited position control, so contacts, loads and the water are the physics'.

The teacher serves in one of ``ORDERS``: the teabag first (``teabag_first``, the sub-motions
above) or the water first (``water_first``: the kettle's six, then the teabag's four, then the
cup's). With ``style="varied"`` it also varies as people do: the hover point of every approach
lies 2-5 cm to a random side and 6-18 cm high, one sub-motion in seven is followed by a pause of
0.4-1.2 s, and one approach in ten first aims 2-4 cm off and is corrected. ``style="classic"``
is the earlier teacher (one direction, short holds), draw for draw.

The labels it writes (which sub-motion each sample belongs to) are ground truth for evaluation.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pybullet as p

from sim import bodies
from sim.paths import Tremor, min_jerk, through
from sim.world import DOWN, SAMPLE_HZ, Reading, TeaWorld

MOTIONS = (
    "approach_teabag", "grasp_teabag", "deliver_teabag", "release_teabag",
    "approach_kettle", "grasp_kettle", "deliver_kettle", "tilt_kettle", "place_kettle", "release_kettle",
    "approach_cup", "grasp_cup", "deliver_cup", "release_cup",
)
ORDERS = ("teabag_first", "water_first")
STYLES = ("classic", "varied")
OPEN, CLOSED = 0.04, 0.0
POUR_ANGLE = np.radians(75.0)
# The grasp point above the kettle bar's centre: the fingertips, 11 mm below it, close on the
# bar's middle. (Deeper grasps were measured, docs/results.md: they halve the kettle hook, not end it.)
KETTLE_GRIP_ABOVE = 0.011
TEABAG_GRIP_ABOVE = 0.006  # the grasp point's height above the teabag's when the fingers close on it
# The spout tip relative to the handle's grasp point, in the kettle's frame.
SPOUT_FROM_HANDLE = bodies.SPOUT_OFFSET - np.array([0.0, 0.0, bodies.KETTLE_HANDLE_HEIGHT])


def tilt_orientation(angle: float) -> tuple:
    """Gripper orientation with the kettle rolled by ``angle`` about the world x axis, the axis of
    its handle bar (spout, towards -y, goes down)."""
    roll = p.getQuaternionFromEuler([angle, 0.0, 0.0])
    return p.multiplyTransforms([0, 0, 0], roll, [0, 0, 0], DOWN)[1]


def _rot_x(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


@dataclass
class Demonstration:
    """What one demonstration recorded, and its ground truth (kept apart)."""

    readings: list[Reading] = field(default_factory=list)
    labels: list[str] = field(default_factory=list)  # ground truth, evaluation only


class Teacher:
    """A person's demonstrations, varied by ``rng``.

    Parameters
    ----------
    rng : numpy Generator
    speed : float
        Mean speed factor (1 = nominal durations).
    order : str
        One of ``ORDERS``.
    style : str
        One of ``STYLES``.
    """

    def __init__(self, rng: np.random.Generator, speed: float = 1.0, order: str = "teabag_first",
                 style: str = "classic"):
        if order not in ORDERS or style not in STYLES:
            raise ValueError(f"order must be one of {ORDERS} and style one of {STYLES}, got {order!r}, {style!r}")
        self.rng = rng
        self.speed = speed
        self.order = order
        self.style = style

    def _hover(self, target: np.ndarray, low: float, high: float, jitter: float) -> np.ndarray:
        """The via point an approach passes above its ``target``: straight above in the classic
        style, off to a random side and at a varied height in the varied one."""
        up = np.array([0.0, 0.0, 1.0])
        if self.style == "classic":
            return target + up * self.rng.uniform(low, high) + self._jitter(jitter)
        return target + self._to_side(0.02, 0.05) + up * self.rng.uniform(0.06, 0.18)

    def _pause(self) -> float:
        """Extra seconds the varied teacher rests after a sub-motion (mostly none)."""
        if self.style == "classic" or self.rng.uniform() >= 1 / 7:
            return 0.0
        return float(self.rng.uniform(0.4, 1.2))

    def _miss(self) -> np.ndarray | None:
        """Where a corrected approach aims first, relative to its target (varied style, one in ten)."""
        if self.style == "classic" or self.rng.uniform() >= 0.1:
            return None
        return self._to_side(0.02, 0.04) + np.array([0.0, 0.0, 0.03])

    def _to_side(self, near: float, far: float) -> np.ndarray:
        """A horizontal offset, shape (3,), in a random direction, ``near`` to ``far`` metres long."""
        angle, r = self.rng.uniform(0, 2 * np.pi), self.rng.uniform(near, far)
        return np.array([r * np.cos(angle), r * np.sin(angle), 0.0])

    def _duration(self, nominal: float) -> float:
        return nominal * self.rng.uniform(0.8, 1.25) / self.speed

    def _jitter(self, scale: float = 0.008) -> np.ndarray:
        return self.rng.normal(0.0, scale, 3)

    def demonstrate(self, world: TeaWorld) -> Demonstration:
        demo = Demonstration()
        tremor = Tremor(self.rng)
        self._state = {"orn": DOWN, "grip": OPEN}
        w = world
        cup = w.grasp_point("cup") - np.array([0, 0, 0.06])  # cup base centre
        rim = bodies.CUP_HEIGHT + 0.01
        side = 1.0 if w.placement.kettle[1] > w.placement.cup[1] else -1.0
        place_spot = cup + np.array([0.0, side * 0.22, 0.0])  # clear of the cup, spout included

        def move(label, points, nominal, orn_from=None, orn_to=None, grip=None, hold=0.0, spout_fixed=None,
                 upright=False, arm=(0.0, 1.0), fingers=(0.0, 0.6)):
            """One sub-motion; ``arm`` and ``fingers`` are the parts of its duration in which the
            arm moves and the fingers close or open (a person closes the hand once it is there)."""
            T = self._duration(nominal)
            n = max(2, int(round(T * SAMPLE_HZ)))
            frac = np.arange(1, n + 1) / n
            s = min_jerk((frac - arm[0]) / (arm[1] - arm[0]))
            g_s = np.clip((frac - fingers[0]) / (fingers[1] - fingers[0]), 0.0, 1.0)
            path = through(np.asarray(points), s)
            for k in range(n):
                if spout_fixed is not None:
                    angle = orn_from + (orn_to - orn_from) * s[k]
                    orn = tilt_orientation(angle)
                    target = spout_fixed - _rot_x(angle) @ SPOUT_FROM_HANDLE
                elif upright:
                    orn = p.getQuaternionSlerp(self._state["orn"], DOWN, float(s[k]))
                    target = path[k]
                else:
                    orn, target = self._state["orn"], path[k]
                target = target + tremor(w.t)
                # While pouring, stay close to the current posture: a pure rotation must not drift.
                rest = w.joint_positions() if spout_fixed is not None else None
                g = None
                if grip is not None:
                    g = self._state["grip"] + (grip - self._state["grip"]) * g_s[k]
                w.command(w.ik(target, orn, rest), g)
                demo.readings.append(w.step())
                demo.labels.append(label)
            if spout_fixed is not None:
                self._state["orn"] = tilt_orientation(orn_to)
            if upright:
                self._state["orn"] = DOWN
            if grip is not None:
                self._state["grip"] = grip
            for _ in range(int(round(hold * SAMPLE_HZ))):
                w.command(w.ik(target, self._state["orn"]))
                demo.readings.append(w.step())
                demo.labels.append(label)
            return target

        def here():
            return w.grasp_pose()[0]

        def hold_time():
            return float(self.rng.uniform(0.0, 0.25)) + self._pause()

        def approach(label, target, low, high, jitter, final, nominal):
            """An approach through a hover point to ``final`` (points above ``target``), first to a
            point off the mark when the varied teacher misses and corrects."""
            hover = self._hover(target, low, high, jitter)
            miss = self._miss()
            if miss is None:
                return move(label, [here(), hover, *final], nominal, hold=hold_time())
            move(label, [here(), hover, target + miss], nominal, hold=0.2)
            return move(label, [here(), *final], 0.6 * nominal, hold=hold_time())

        up = np.array([0.0, 0.0, 1.0])
        # Grasp heights: the fingertips reach 11 mm below the grasp point.
        def teabag():
            tb = w.grasp_point("teabag") + self._jitter(0.002) * [1, 1, 0] + up * TEABAG_GRIP_ABOVE
            approach("approach_teabag", tb, 0.08, 0.14, 0.006, [tb + up * 0.02], 1.6)
            move("grasp_teabag", [here(), tb], 0.9, grip=CLOSED, hold=0.1, arm=(0.0, 0.55), fingers=(0.5, 1.0))
            over_cup = cup + up * (rim + self.rng.uniform(0.04, 0.06)) + self._jitter(0.003) * [1, 1, 0]
            move("deliver_teabag", [here(), here() + up * self.rng.uniform(0.1, 0.15), over_cup + up * 0.03, over_cup],
                 1.8, hold=hold_time())
            move("release_teabag", [here(), here() + up * 0.03], 0.8, grip=OPEN, hold=0.1 + self._pause(), arm=(0.5, 1.0),
                 fingers=(0.0, 0.45))

        def kettle():
            """The kettle's six sub-motions: approach, grasp, deliver to the cup, pour, place, release."""
            kh = w.grasp_point("kettle") + self._jitter(0.002) * [1, 1, 0] + up * KETTLE_GRIP_ABOVE
            approach("approach_kettle", kh, 0.1, 0.15, 0.006, [kh + up * 0.02], 1.8)
            move("grasp_kettle", [here(), kh], 0.9, grip=CLOSED, hold=0.1, arm=(0.0, 0.55), fingers=(0.5, 1.0))
            spout_target = cup + up * (rim + 0.035) + self._jitter(0.003) * [1, 1, 0]
            pour_start = spout_target - SPOUT_FROM_HANDLE + up * KETTLE_GRIP_ABOVE
            move("deliver_kettle", [here(), here() + up * self.rng.uniform(0.1, 0.15), pour_start + up * 0.04,
                                    pour_start], 2.2, hold=hold_time())
            move("tilt_kettle", [here()], 2.4, orn_from=0.0, orn_to=POUR_ANGLE * self.rng.uniform(0.95, 1.05),
                 spout_fixed=spout_target + up * KETTLE_GRIP_ABOVE, hold=self.rng.uniform(0.6, 0.9))
            set_down = place_spot + up * (bodies.KETTLE_HANDLE_HEIGHT + KETTLE_GRIP_ABOVE + 0.008)
            end = move("place_kettle", [here(), here() + up * 0.1, set_down + up * 0.08, set_down], 2.2, upright=True)
            # Lower the hand a little while the fingers open, as a person does: lifting straight away
            # lets the opening finger drag the handle bar and tip the released kettle.
            move("release_kettle", [end, end - up * 0.01, end + up * 0.05], 0.8, grip=OPEN, hold=0.1 + self._pause(),
                 fingers=(0.0, 0.45))

        if self.order == "teabag_first":
            teabag()
        kettle()
        if self.order == "water_first":
            teabag()
        # --- cup
        cg = w.grasp_point("cup")
        approach("approach_cup", cg, 0.1, 0.15, 0.004, [cg + up * 0.03, cg], 1.8)
        move("grasp_cup", [here(), cg], 0.9, grip=CLOSED, hold=0.1, arm=(0.0, 0.55), fingers=(0.5, 1.0))
        hand_target = w.grasp_point("hand") + up * (0.06 + 0.008)
        move("deliver_cup", [here(), here() + up * 0.1, hand_target + up * 0.06, hand_target], 2.2, hold=hold_time())
        move("release_cup", [here(), here() + up * 0.04], 0.9, grip=OPEN, hold=0.2, arm=(0.5, 1.0), fingers=(0.0, 0.45))
        return demo
