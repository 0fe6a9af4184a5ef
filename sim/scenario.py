"""Scenario files: a placement, a time limit, unavailable sensors and the person's interventions.

``format: skilligent.scenario/1``::

    name: snatch while carrying
    placement: {teabag: [0.44, -0.26], cup: [0.53, 0.0], kettle: [0.46, 0.25], hand: [0.72, 0.0, 0.2]}
    fixed: [cup]                            # optional: entities every trial leaves where the file puts them
    time_limit: 60.0                        # seconds
    unavailable_sensors: [teabag_contact]   # these read as missing (NaN)
    sensors: {noise: 2.0, dropout: 0.1, latency: 2}   # optional: the sensors' conditions (below)
    events:
      - {type: snatch_teabag, trigger: {while: carrying_teabag}, put: [0.42, -0.18]}
      - {type: move_cup, trigger: {after: carrying_teabag, delay: 0.5}, to: [0.52, 0.06]}
      - {type: insert_teabag, trigger: {time_between: [0.2, 2.0]}}
      - {type: move_cup, trigger: {while: pouring}, to: [0.55, 0.05], grip: side}   # reaches under the spout
      - {type: reach_cup, trigger: {while: pouring, delay: 0.3}, stay: 1.0}        # a hand at the cup
      - {type: knock_teabag, trigger: {while: carrying_teabag, delay: 0.6}, put: [0.60, 0.0], frame: cup}
      - {type: move_cup, trigger: {time: 1.0}, to: [0.52, 0.06], approach: [0, -1, 0.3], speed: 1.5}

Trials (:func:`skilligent.evaluation.trial_scenario`) draw new placements; an event's
destination (``put``, ``to``) moves with the entity it acts on unless ``frame`` says otherwise:
another entity (``frame: cup``: "7 cm in front of the cup") or ``table`` (an absolute position).
Entities listed in ``fixed`` keep the file's position in every trial. Every event may set the
person's ``speed`` (default 1: each of the hand's moves takes 1/speed as long) and whether the
person ``gives_way`` (default true: the hand slows and stops short of the arm and of the objects
it does not act on, :mod:`sim.perturbations`; false: it moves in straight lines through them), and
the direction the hand comes from, ``approach: [x, y, z]`` in the table frame (default: straight
from where it rests; with it, first to a point 12 cm out from its target that way, then in:
:func:`sim.perturbations.approach_from`).

Triggers (:mod:`sim.triggers`) are a time, a moment drawn per trial (``{time_between: [a, b]}``),
or a condition on the physics, when it first holds (``{while: pouring}``) or first stops holding
(``{after: carrying_teabag}``), with an optional ``delay``. Each event fires once, in file order
when several are due; the person has one hand, so an event due while another intervention runs
waits for it. The conditions read simulator state: they belong to the scenario (the person),
never to the robot.

``sensors`` (:mod:`sim.noise`) sets the sensors' conditions relative to those the models were
learned with (their demos' sensor model; ``skilligent eval --sensors`` may set another):
``noise`` multiplies every noise spread and bias, ``dropout`` is the share of ticks a motion-capture
marker is hidden, ``latency`` the ticks every reading arrives late. Without the key the sensors
are the models' own.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field

import numpy as np

from modelio import Fields, read_mapping
from sim import perturbations
from sim.noise import SensorModel
from sim.placements import placement_from_dict
from sim.triggers import Trigger, TriggerWatch, trigger_from_fields
from sim.world import ENTITIES, TeaWorld

FORMAT = "skilligent.scenario/1"
EVENT_TYPES = ("snatch_teabag", "knock_teabag", "move_cup", "insert_teabag", "reach_cup")
EVENT_STREAM = 6007  # the random moments' stream, apart from placements and demonstrations
SENSOR_NAMES = tuple(f"{e}_{k}" for e in ENTITIES for k in ("distance", "contact", "weight"))


@dataclass
class Event:
    type: str
    trigger: Trigger
    params: dict = field(default_factory=dict)


@dataclass
class Scenario:
    name: str
    placement: dict
    time_limit: float
    unavailable_sensors: list[str]
    events: list[Event]
    # Seeds the random moments of ``time_between`` triggers (a trial sets its own, see
    # skilligent.evaluation.trial_scenario); the file's own run draws from (EVENT_STREAM,).
    seed: tuple[int, ...] = ()
    sensors: dict = field(default_factory=dict)  # {noise, dropout, latency}, relative to the models' sensors
    fixed: list[str] = field(default_factory=list)  # entities trials do not move

    def sensor_model(self, base: SensorModel | None) -> SensorModel:
        """The sensors of this scenario: ``base`` (the models' own; None: perfect) under its conditions."""
        base = SensorModel.perfect() if base is None else base
        if not self.sensors:
            return base
        if base.is_perfect and self.sensors.get("noise", 1.0) != 0:
            base = SensorModel()  # conditions on perfect sensors scale the default ones
        return base.scaled(self.sensors.get("noise", 1.0), self.sensors.get("dropout"), self.sensors.get("latency"))

    def world(self, gui: bool = False, sensors: SensorModel | None = None, **physics) -> TeaWorld:
        """A world set up for this scenario, its events armed (see :class:`ScenarioDriver`);
        ``sensors`` the models' sensor model (this scenario's conditions apply on top), ``physics``
        :class:`TeaWorld`'s settings (those the models were learned in)."""
        world = TeaWorld(placement_from_dict(self.placement), gui=gui, **physics)
        world.use_sensors(self.sensor_model(sensors), self.seed)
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
        rng = np.random.default_rng([EVENT_STREAM, *scenario.seed])
        # Every event's moment is drawn up front, in file order: the same trial, the same moments.
        self.pending = [(event, TriggerWatch(event.trigger.resolve(rng))) for event in scenario.events]
        self.active: list[perturbations.Intervention] = []
        self.finished: list[perturbations.Intervention] = []

    def sample(self, world) -> None:
        busy = any(not iv.done for iv in self.active)
        # Every trigger watches every sample (an "after" must see its condition end even while the
        # hand is busy); the due events then fire one at a time.
        due = [(event, watch) for event, watch in self.pending if watch.due(world)]
        for event, watch in due:
            if busy:
                break  # one hand: one intervention at a time
            self.pending.remove((event, watch))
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
        iv = self._intervention(world, event)
        if "approach" in event.params:
            perturbations.approach_from(iv, event.params["approach"])
        speed = event.params.get("speed", 1.0)
        for phase in iv.phases:  # a quicker or slower person: every move takes 1/speed as long
            if not phase.hold:
                phase.duration /= speed
        iv.gives_way = event.params.get("gives_way", True)
        return iv

    def _intervention(self, world, event: Event) -> perturbations.Intervention:
        if event.type == "snatch_teabag":
            return perturbations.snatch_teabag(world, event.params["put"])
        if event.type == "knock_teabag":
            return perturbations.knock_teabag(world, event.params["put"])
        if event.type == "move_cup":
            return perturbations.move_cup(world, event.params["to"], event.params["grip"])
        if event.type == "reach_cup":
            return perturbations.reach_cup(world, event.params["stay"])
        return perturbations.insert_teabag(world)

    @property
    def log(self) -> list[dict]:
        return [entry for iv in self.finished + self.active for entry in iv.log]


KEYS = ("format", "name", "placement", "fixed", "time_limit", "unavailable_sensors", "sensors", "events")
EVENT_KEYS = ("type", "trigger", "put", "to", "grip", "stay", "frame", "speed", "gives_way", "approach")
# The entity an event's destination moves with by default, and the frames it may name instead.
TARGET_FRAME = {"put": "teabag", "to": "cup"}
FRAMES = ("teabag", "cup", "kettle", "table")


def scenario_from_dict(data, path: str | None = None) -> Scenario:
    top = Fields(data, path).require_format(FORMAT).only(KEYS)
    pl = top.sub("placement")
    placement = {}
    for e, n in (("teabag", 2), ("cup", 2), ("kettle", 2), ("hand", 3)):
        placement[e] = pl.array(e, (n,)).tolist()
    unavailable = top.raw("unavailable_sensors", []) or []
    if not isinstance(unavailable, list) or any(s not in SENSOR_NAMES for s in unavailable):
        raise top.error(f"must list sensors among {list(SENSOR_NAMES)}", "unavailable_sensors")
    events = []
    raw_events = top.raw("events", []) or []
    if not isinstance(raw_events, list):
        raise top.error("expected a list of events", "events")
    for k, raw in enumerate(raw_events):
        f = Fields(raw, path, f"events[{k}]").only(EVENT_KEYS)
        kind = f.string("type", choices=EVENT_TYPES)
        trigger = trigger_from_fields(f.sub("trigger"))
        params = {}
        if kind in ("snatch_teabag", "knock_teabag"):
            params["put"] = f.array("put", (2,)).tolist()
        if kind == "move_cup":
            params["to"] = f.array("to", (2,)).tolist()
            params["grip"] = f.string("grip", "rim", choices=perturbations.GRIPS)
        if kind == "reach_cup":
            params["stay"] = f.number("stay", 1.0, positive=True)
        if f.has("speed"):
            params["speed"] = f.number("speed", positive=True)
        if f.has("gives_way"):
            params["gives_way"] = f.boolean("gives_way")
        if f.has("approach"):
            params["approach"] = f.array("approach", (3,)).tolist()
            if not np.any(params["approach"]):
                raise f.error("must be a direction, not [0, 0, 0]", "approach")
        if f.has("frame"):
            if not any(key in params for key in TARGET_FRAME):
                raise f.error("only an event with a destination (put, to) has a frame", "frame")
            params["frame"] = f.string("frame", choices=FRAMES)
        events.append(Event(kind, trigger, params))
    fixed = top.raw("fixed", []) or []
    if not isinstance(fixed, list) or any(e not in placement for e in fixed):
        raise top.error(f"must list entities among {list(placement)}", "fixed")
    return Scenario(top.string("name"), placement, top.number("time_limit", positive=True), list(unavailable), events,
                    sensors=_sensor_conditions(top), fixed=list(fixed))


def _sensor_conditions(top: Fields) -> dict:
    if not top.has("sensors"):
        return {}
    raw = top.raw("sensors")
    if not isinstance(raw, dict):
        raise top.error("expected a mapping {noise, dropout, latency}", "sensors")
    f = top.sub("sensors").only(("noise", "dropout", "latency"))
    out = {}
    if "noise" in raw:
        out["noise"] = f.number("noise", nonnegative=True)
    if "dropout" in raw:
        out["dropout"] = f.number("dropout", nonnegative=True)
        if out["dropout"] >= 1.0:
            raise f.error("must be a share of ticks below 1", "dropout")
    if "latency" in raw:
        out["latency"] = f.integer("latency", minimum=0)
    return out


def load_scenario(path: str | os.PathLike) -> Scenario:
    """Read and validate a scenario file; errors name the file and the field."""
    return scenario_from_dict(read_mapping(path), str(path))
