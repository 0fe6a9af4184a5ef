"""Recording demonstrations: the teacher's run in the world, as a :class:`Demo` and its truth."""
from __future__ import annotations

from typing import Mapping

import numpy as np

from sim.demo_format import ROBOT_COLUMNS, Demo
from sim.noise import SensorModel
from sim.physics import physics_settings
from sim.predicates import predicates
from sim.sensors import variable_specs
from sim.teacher import Teacher
from sim.world import ENTITIES, SAMPLE_HZ, Placement, Reading, TeaWorld


def columns() -> list[dict]:
    """Every column of a recorded demo: robot state, the twelve entity variables, then the tracked
    entity positions (motion capture; ``tracked`` names the entity)."""
    out = [{"name": n, "unit": u, "kind": "continuous"} for n, u in ROBOT_COLUMNS]
    for spec in variable_specs(ENTITIES):
        out.append({**spec, "entity": spec["name"].rsplit("_", 1)[0]})
    for e in ENTITIES:
        out += [{"name": f"{e}_{a}", "unit": "m", "kind": "continuous", "tracked": e} for a in "xyz"]
    return out


def reading_row(r: Reading, command: float) -> list[float]:
    """One CSV row; a hidden marker's position and distance are NaN (see :func:`fill_gaps`)."""
    row = [r.t, *r.q, r.gripper, 2.0 * command, *r.ee_pos, *r.ee_orn]
    row += [r.entities[spec["name"]] for spec in variable_specs(ENTITIES)]
    for e in ENTITIES:
        row += [np.nan] * 3 if r.positions[e] is None else [float(v) for v in r.positions[e]]
    return row


def fill_gaps(data: np.ndarray, names: list[str]) -> int:
    """Fill, in place, the samples of hidden markers as a motion-capture session's post-processing
    does: each tracked coordinate linearly interpolated over time between the samples it was seen
    in (held at the ends), and the entity's distance from the (exactly known) grasp point recomputed
    from the filled position. Returns the number of samples filled."""
    col = {n: k for k, n in enumerate(names)}
    ee = data[:, [col["ee_x"], col["ee_y"], col["ee_z"]]]
    filled = 0
    t = np.arange(len(data))
    for e in ENTITIES:
        xyz = [col[f"{e}_{a}"] for a in "xyz"]
        hidden = np.isnan(data[:, xyz[0]])
        if not hidden.any():
            continue
        if hidden.all():
            raise ValueError(f"the {e}'s marker was never seen")
        for k in xyz:
            data[hidden, k] = np.interp(t[hidden], t[~hidden], data[~hidden, k])
        data[hidden, col[f"{e}_distance"]] = np.linalg.norm(ee[hidden] - data[np.ix_(hidden, xyz)], axis=1)
        filled += int(hidden.sum())
    return filled


def truth_from(labels: list[str], world: TeaWorld) -> dict:
    """Ground-truth segments (first and last sample of each sub-motion) and the task predicates."""
    segments = []
    start = 0
    for k in range(1, len(labels) + 1):
        if k == len(labels) or labels[k] != labels[start]:
            segments.append({"label": labels[start], "start": start, "end": k - 1 if k == len(labels) else k})
            start = k
    return {"segments": segments, "predicates": predicates(world)}


def record_demo(demo_id: str, placement: Placement, seed: int, attempts: int = 3,
                physics: Mapping[str, bool] | None = None, order: str = "teabag_first",
                style: str = "classic", sensors: SensorModel | None = None) -> tuple[Demo, dict]:
    """Demonstrate the tea service in ``placement``; a failed attempt is redone, as a person would.

    Returns the demo and its ground truth (which says how many attempts it took, and in which
    order the teacher served: ground truth, the learning never reads it). The world's physics
    settings are part of the demo's metadata (``world``), so learning and evaluation can use the
    same physics. ``order`` and ``style`` are the teacher's (:class:`sim.teacher.Teacher`).
    ``sensors`` (:mod:`sim.noise`; None: perfect) is what the robot's sensors record; the demo's
    metadata says which model made them, and hidden markers are filled (:func:`fill_gaps`).
    """
    settings = physics_settings(physics)
    for attempt in range(attempts):
        world = TeaWorld(placement, **settings)
        world.use_sensors(sensors, (seed, attempt))
        commands: list[float] = []
        original = world.command

        def command(q, gripper=None, _orig=original):
            _orig(q, gripper)
            commands.append(world._finger_target)

        world.command = command
        try:
            demo = Teacher(np.random.default_rng([seed, attempt]), order=order, style=style).demonstrate(world)
            truth = truth_from(demo.labels, world)
        finally:
            world.close()
        if truth["predicates"]["complete"] or attempt == attempts - 1:
            break
    data = np.array([reading_row(r, c) for r, c in zip(demo.readings, commands)])
    filled = fill_gaps(data, [c["name"] for c in columns()])
    meta = {"rate_hz": SAMPLE_HZ, "placement": placement.as_dict(), "seed": int(seed), "attempts": attempt + 1,
            "world": settings}
    if sensors is not None and not sensors.is_perfect:  # perfect sensors: the files as before noise existed
        meta["sensors"] = sensors.as_dict()
        meta["gaps_filled"] = filled
    truth["attempts"] = attempt + 1
    truth["order"] = order
    return Demo(demo_id, data, columns(), meta), truth


def replay(demo: Demo, placement: Placement, recorder=None) -> dict:
    """Replay a demo's joint and gripper commands open loop in a fresh world; returns the predicates.

    ``recorder`` (e.g. :class:`sim.render.Recorder`) is called with the world after every sample.
    """
    world = TeaWorld(placement, **physics_settings(demo.meta.get("world")))
    if recorder is not None:
        world.sample_hooks.append(recorder)
    try:
        q = demo.block([f"q{k}" for k in range(1, 8)])
        grip = demo.column("gripper_command") / 2.0
        for k in range(len(q)):
            world.command(q[k], float(grip[k]))
            world.step()
        for _ in range(10):
            world.command(q[-1], float(grip[-1]))
            world.step()
        return predicates(world)
    finally:
        world.close()
