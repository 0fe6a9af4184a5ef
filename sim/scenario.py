"""Scenario files: a placement, a time limit, unavailable sensors and the person's interventions.

``format: skilligent.scenario/1``::

    name: snatch while carrying
    placement: {teabag: [0.44, -0.26], cup: [0.53, 0.0], kettle: [0.46, 0.25], hand: [0.72, 0.0, 0.2]}
    time_limit: 60.0                        # seconds
    unavailable_sensors: [teabag_contact]   # these read as missing (NaN)
    events:
      - {type: snatch_teabag, trigger: {while: carrying_teabag}, put: [0.42, -0.18]}
      - {type: move_cup, trigger: {time: 12.0}, to: [0.52, 0.06]}
      - {type: insert_teabag, trigger: {while: approaching_teabag}}

Triggers are a time (seconds since the start) or a condition on the physics: ``carrying_teabag``
(fingers on the lifted teabag), ``approaching_teabag`` (gripper within 15 cm of it, not touching),
``carrying_kettle``, ``pouring`` (kettle tilted past 20 degrees). Each event fires once. The
conditions read simulator state: they belong to the scenario (the person), never to the robot.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

import numpy as np
import pybullet as p

from modelio import Fields, read_mapping
from sim import perturbations
from sim.placements import placement_from_dict
from sim.world import ENTITIES, TeaWorld

FORMAT = "skilligent.scenario/1"
EVENT_TYPES = ("snatch_teabag", "move_cup", "insert_teabag")
CONDITIONS = ("carrying_teabag", "approaching_teabag", "carrying_kettle", "pouring")
SENSOR_NAMES = tuple(f"{e}_{k}" for e in ENTITIES for k in ("distance", "contact", "weight"))


def condition(world, name: str) -> bool:
    if name == "carrying_teabag":
        return world.fingers_touch("teabag") and world.pose("teabag")[0][2] > 0.04
    if name == "approaching_teabag":
        ee, _ = world.grasp_pose()
        return float(np.linalg.norm(ee - world.grasp_point("teabag"))) < 0.15 and not world.fingers_touch("teabag")
    if name == "carrying_kettle":
        return world.fingers_touch("kettle") and world.pose("kettle")[0][2] > 0.03
    if name == "pouring":
        R = np.array(p.getMatrixFromQuaternion(world.pose("kettle")[1]))
        return math.degrees(math.acos(float(np.clip(R[8], -1, 1)))) > 20.0
    raise ValueError(f"unknown condition {name!r}")


@dataclass
class Event:
    type: str
    trigger: dict
    params: dict = field(default_factory=dict)


@dataclass
class Scenario:
    name: str
    placement: dict
    time_limit: float
    unavailable_sensors: list[str]
    events: list[Event]

    def world(self, gui: bool = False, **physics) -> TeaWorld:
        """A world set up for this scenario, its events armed (see :class:`ScenarioDriver`);
        ``physics`` are :class:`TeaWorld`'s settings (those the models were learned in)."""
        world = TeaWorld(placement_from_dict(self.placement), gui=gui, **physics)
        driver = ScenarioDriver(self, world)
        world.step_hooks.append(driver.physics_step)
        world.sample_hooks.append(driver.sample)
        world.scenario_driver = driver
        return world

    def mask(self, entities: dict[str, float]) -> dict[str, float]:
        """The robot's view of the entity variables: unavailable sensors read NaN."""
        return {k: (float("nan") if k in self.unavailable_sensors else v) for k, v in entities.items()}


class ScenarioDriver:
    """Fires the scenario's events when their triggers hold, and runs the hand's interventions."""

    def __init__(self, scenario: Scenario, world: TeaWorld):
        self.scenario = scenario
        self.pending = list(scenario.events)
        self.active: list[perturbations.Intervention] = []
        self.finished: list[perturbations.Intervention] = []

    def sample(self, world) -> None:
        busy = any(not iv.done for iv in self.active)
        for event in list(self.pending):
            if busy:
                break  # one hand: one intervention at a time
            trig = event.trigger
            due = world.t >= trig["time"] if "time" in trig else condition(world, trig["while"])
            if due:
                self.pending.remove(event)
                iv = self._make(world, event)
                iv.start(world)
                self.active.append(iv)
                busy = True
        for iv in list(self.active):
            if iv.done:
                self.active.remove(iv)
                self.finished.append(iv)

    def physics_step(self, world) -> None:
        for iv in self.active:
            iv.step(world)

    def _make(self, world, event: Event) -> perturbations.Intervention:
        if event.type == "snatch_teabag":
            return perturbations.snatch_teabag(world, event.params["put"])
        if event.type == "move_cup":
            return perturbations.move_cup(world, event.params["to"])
        return perturbations.insert_teabag(world)

    @property
    def log(self) -> list[dict]:
        return [entry for iv in self.finished + self.active for entry in iv.log]


def scenario_from_dict(data, path: str | None = None) -> Scenario:
    top = Fields(data, path).require_format(FORMAT)
    pl = top.sub("placement")
    placement = {}
    for e, n in (("teabag", 2), ("cup", 2), ("kettle", 2), ("hand", 3)):
        placement[e] = pl.array(e, (n,)).tolist()
    unavailable = top.raw("unavailable_sensors", []) or []
    if not isinstance(unavailable, list) or any(s not in SENSOR_NAMES for s in unavailable):
        raise top.error(f"must list sensors among {list(SENSOR_NAMES)}", "unavailable_sensors")
    events = []
    for k, raw in enumerate(top.raw("events", []) or []):
        f = Fields(raw, path, f"events[{k}]")
        kind = f.string("type", choices=EVENT_TYPES)
        trig = f.sub("trigger")
        if trig.has("time"):
            trigger = {"time": trig.number("time", nonnegative=True)}
        else:
            trigger = {"while": trig.string("while", choices=CONDITIONS)}
        params = {}
        if kind == "snatch_teabag":
            params["put"] = f.array("put", (2,)).tolist()
        if kind == "move_cup":
            params["to"] = f.array("to", (2,)).tolist()
        events.append(Event(kind, trigger, params))
    return Scenario(top.string("name"), placement, top.number("time_limit", positive=True), list(unavailable), events)


def load_scenario(path: str | os.PathLike) -> Scenario:
    """Read and validate a scenario file; errors name the file and the field."""
    return scenario_from_dict(read_mapping(path), str(path))
