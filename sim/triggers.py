"""When the person intervenes: triggers of a scenario's events.

A trigger is one of

* ``{time: 12.0}``: seconds since the start;
* ``{time_between: [2.0, 9.0]}``: a moment drawn uniformly in that range for each trial, from the
  trial's seed (the same trial always gets the same moment);
* ``{while: pouring}``: the first sample at which a condition on the physics holds;
* ``{after: carrying_teabag}``: the first sample at which a condition that held stops holding
  (the teabag was let go of);

and ``while`` and ``after`` take an optional ``delay`` in seconds (``{after: carrying_teabag,
delay: 0.5}``). Conditions read simulator state: they belong to the scenario (the person), never to
the robot.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pybullet as p

from modelio import Fields
from sim import bodies
from sim.predicates import teabag_in_cup

LIFTED = 0.005  # m above where an entity rests: it is off the table


def _tilt_deg(world, entity: str) -> float:
    R = np.array(p.getMatrixFromQuaternion(world.pose(entity)[1]))
    return math.degrees(math.acos(float(np.clip(R[8], -1, 1))))


def _height(world, entity: str) -> float:
    return float(world.pose(entity)[0][2])


def _near(world, entity: str, radius: float) -> bool:
    ee, _ = world.grasp_pose()
    return float(np.linalg.norm(ee - world.grasp_point(entity))) < radius


CONDITIONS = {
    # Gripper within 15 cm of the teabag, not touching it.
    "approaching_teabag": lambda w: _near(w, "teabag", 0.15) and not w.fingers_touch("teabag"),
    # Fingers on the teabag, which has just left the table (below carrying height).
    "lifting_teabag": lambda w: w.fingers_touch("teabag") and bodies.TEABAG_HALF[2] + LIFTED < _height(w, "teabag") <= 0.04,
    "carrying_teabag": lambda w: w.fingers_touch("teabag") and _height(w, "teabag") > 0.04,
    "teabag_in_cup": teabag_in_cup,
    "approaching_kettle": lambda w: _near(w, "kettle", 0.15) and not w.fingers_touch("kettle"),
    "carrying_kettle": lambda w: w.fingers_touch("kettle") and _height(w, "kettle") > 0.03,
    # Kettle tilted past 20 degrees.
    "pouring": lambda w: _tilt_deg(w, "kettle") > 20.0,
    "carrying_cup": lambda w: w.fingers_touch("cup") and _height(w, "cup") > 0.01,
}


def condition(world, name: str) -> bool:
    """Whether the named condition holds in ``world`` now."""
    try:
        return bool(CONDITIONS[name](world))
    except KeyError:
        raise ValueError(f"unknown condition {name!r}; known: {sorted(CONDITIONS)}") from None


@dataclass
class Trigger:
    """One event's trigger; ``kind`` is ``time``, ``time_between``, ``while`` or ``after``."""

    kind: str
    time: float | None = None  # time: the moment; time_between: drawn by :meth:`resolve`
    between: tuple[float, float] | None = None
    condition: str | None = None
    delay: float = 0.0

    def as_dict(self) -> dict:
        if self.kind == "time":
            return {"time": self.time}
        if self.kind == "time_between":
            return {"time_between": list(self.between)}
        out = {self.kind: self.condition}
        return {**out, "delay": self.delay} if self.delay else out

    def resolve(self, rng: np.random.Generator) -> "Trigger":
        """A trigger with every random moment drawn (``time_between`` becomes a time)."""
        if self.kind != "time_between":
            return self
        return Trigger("time", time=float(rng.uniform(*self.between)), between=self.between)


class TriggerWatch:
    """Follows one trigger sample by sample; ``due(world)`` says whether its event should fire."""

    def __init__(self, trigger: Trigger):
        if trigger.kind == "time_between":
            raise ValueError("resolve a time_between trigger before watching it")
        self.trigger = trigger
        self._held = False
        self._since: float | None = None  # when the condition started (while) or stopped (after) holding

    def due(self, world) -> bool:
        trig = self.trigger
        if trig.kind == "time":
            return world.t >= trig.time
        if self._since is None:
            now = condition(world, trig.condition)
            if trig.kind == "while" and now:
                self._since = world.t
            elif trig.kind == "after" and self._held and not now:
                self._since = world.t
            self._held = self._held or now
        # A nanosecond's slack: 0.04 s + 0.2 s must be due at the sample of 0.24 s.
        return self._since is not None and world.t >= self._since + trig.delay - 1e-9


def trigger_from_fields(f: Fields) -> Trigger:
    """Read and validate a trigger mapping (see the module docstring); errors name the field."""
    kinds = [k for k in ("time", "time_between", "while", "after") if f.has(k)]
    if len(kinds) != 1:
        raise f.error("needs exactly one of time, time_between, while, after", None)
    kind = kinds[0]
    unknown = set(f.data) - {kind, "delay"}
    if unknown or (kind.startswith("time") and f.has("delay")):
        raise f.error(f"unexpected keys {sorted(unknown | ({'delay'} if kind.startswith('time') else set()))}", None)
    if kind == "time":
        return Trigger("time", time=f.number("time", nonnegative=True))
    if kind == "time_between":
        a, b = f.array("time_between", (2,)).tolist()
        if not 0.0 <= a <= b:
            raise f.error(f"must be [a, b] with 0 <= a <= b, got {[a, b]}", "time_between")
        return Trigger("time_between", between=(a, b))
    return Trigger(kind, condition=f.string(kind, choices=tuple(CONDITIONS)), delay=f.number("delay", 0.0, nonnegative=True))
