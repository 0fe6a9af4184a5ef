"""Skills: how to execute each primitive in a new situation, learned from the demonstrations.

A primitive's DMP knows the shape of its motion; a skill adds where the motion must end: the
grasp point's goal in the frame where the demonstrations agree (an entity, the start, the world;
see :mod:`motion.goal_frames`), the end orientation, the commanded gripper opening, the posture
the demonstrator ended in (the null-space target of inverse kinematics), and the duration.

``skills.yaml`` (``format: skilligent.skills/1``)::

    format: skilligent.skills/1
    skills:                  # keyed by primitive, and by affordance/primitive for an option's own
      m00: {primitive: m00, frame: teabag, offset: [0.0, 0.0, 0.02], orientation: [1, 0, 0, 0],
            gripper_command: 0.08, rest: [7 joint angles], duration: 1.6, spread: 0.004,
            instances: 50, spreads: {world: 0.05, start: 0.06, teabag: 0.004},
            keeps: {cup_hand_distance: 0.002},   # relations it leaves alone, with the change allowed (m)
            holds: {kettle: [0.0, 0.0, 0.03]}}   # what it starts holding: grasp point minus entity then (m)
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from modelio import ModelFileError, read_fields, write_mapping
from motion.goal_frames import GoalFrame, choose_goal_frame

FORMAT = "skilligent.skills/1"
EE = ["ee_x", "ee_y", "ee_z"]
EE_ORN = ["ee_qx", "ee_qy", "ee_qz", "ee_qw"]
JOINTS = [f"q{k}" for k in range(1, 8)]


@dataclass
class Skill:
    """Where and how one primitive ends (see the module docstring)."""

    primitive: str
    goal: GoalFrame
    orientation: np.ndarray  # (4,) quaternion x, y, z, w, world frame
    gripper_command: float  # m, opening
    rest: np.ndarray  # (7,)
    duration: float  # s
    instances: int
    keeps: dict[str, float] = field(default_factory=dict)  # pair distance -> change allowed, m (skilligent.clearance)
    # Entity -> grasp point minus the entity at the skill's start, shape (3,), m: what the fingers
    # held as the demonstrations began it, and how it sat in the hand (see "Held frame").
    holds: dict[str, np.ndarray] = field(default_factory=dict)
    extra: dict = field(default_factory=dict)


def tracked_entities(demo) -> list[str]:
    """Entities whose positions the demo tracked (columns marked ``tracked``)."""
    seen: list[str] = []
    for c in demo.columns:
        if c.get("tracked") and c["tracked"] not in seen:
            seen.append(c["tracked"])
    return seen


def tracked_positions(demo, entity: str) -> np.ndarray:
    """An entity's tracked positions over a demo, shape (n, 3)."""
    return demo.block([f"{entity}_{a}" for a in "xyz"])


def mean_quaternion(Q: np.ndarray) -> np.ndarray:
    """Robust average orientation, shape (4,), of quaternions, shape (n, 4): signs aligned to the
    first (q and -q are one rotation), component-wise median, normalised."""
    Q = np.asarray(Q, dtype=float)
    Q = Q * np.where(Q @ Q[0] < 0, -1.0, 1.0)[:, None]
    q = np.median(Q, axis=0)
    return q / np.linalg.norm(q)


def segment_groups(segments, labels) -> dict[str, list[tuple[int, int, int]]]:
    """Segments grouped by primitive name: name -> [(demo, first, last sample), ...]."""
    groups: dict[str, list[tuple[int, int, int]]] = {}
    for k, (segs, labs) in enumerate(zip(segments, labels)):
        for (a, b), name in zip(segs, labs):
            groups.setdefault(name, []).append((k, int(a), int(b)))
    return groups


def learn_skills(demos, groups: dict[str, list[tuple[int, int, int]]], primitives: dict[str, str] | None = None
                 ) -> dict[str, Skill]:
    """One skill per group of segments.

    Parameters
    ----------
    demos : list of Demo
    groups : mapping key -> list of (demo index, first sample, last sample)
        The segments a skill is learned from: all segments of one primitive (key = its name, see
        :func:`segment_groups`), or the members of one affordance option (key ``aff/primitive``).
    primitives : mapping key -> primitive name, optional
        The primitive each key executes (default: the key itself).

    Notes
    -----
    An entity is a candidate frame only if it stood still during the segments: it moved less
    than half as far as the grasp point (median over instances). A carried teabag ends exactly
    where the hand ends, and a goal relative to it would follow the hand forever.
    """
    entities = [e for e in tracked_entities(demos[0]) if all(e in tracked_entities(d) for d in demos)]
    cache: dict[int, dict] = {}

    def arrays(k):
        if k not in cache:
            d = demos[k]
            cache[k] = {"ee": d.block(EE), "orn": d.block(EE_ORN), "q": d.block(JOINTS),
                        "grip": d.column("gripper_command"), "t": d.t, **{e: tracked_positions(d, e) for e in entities},
                        **{f"{e}_contact": d.column(f"{e}_contact") for e in entities if f"{e}_contact" in d.names}}
        return cache[k]

    skills = {}
    # Primitives first: an option whose few members favour a goal fixed in the room keeps its
    # primitive's frame unless they tell the two apart, and one whose members favour their start
    # keeps its primitive's entity if they fit it as well (motion.goal_frames, "prior").
    for key in sorted(groups, key=lambda k: (primitives or {}).get(k, k) != k):
        members = groups[key]
        A = [arrays(k) for k, _, _ in members]
        first = np.array([a for _, a, _ in members])
        last = np.array([b for _, _, b in members])
        starts = np.array([x["ee"][a] for x, a in zip(A, first)])
        ends = np.array([x["ee"][b] for x, b in zip(A, last)])
        moved = np.median(np.linalg.norm(ends - starts, axis=1))
        origins = {"world": np.zeros_like(ends), "start": starts}
        for e in entities:
            e_end = np.array([x[e][b] for x, b in zip(A, last)])
            e_moved = np.median(np.linalg.norm(e_end - np.array([x[e][a] for x, a in zip(A, first)]), axis=1))
            if e_moved < 0.5 * moved or moved == 0:
                origins[e] = e_end
        holds = {}
        for e in entities:
            touched = [k for k, (x, a) in enumerate(zip(A, first)) if f"{e}_contact" in x and x[f"{e}_contact"][a] > 0.5]
            if 2 * len(touched) > len(members):
                holds[e] = np.median(np.array([A[k]["ee"][first[k]] - A[k][e][first[k]] for k in touched]), axis=0)
        primitive = (primitives or {}).get(key, key)
        parent = skills.get(primitive) if primitive != key else None
        prior = None if parent is None else (parent.goal.frame, parent.goal.spread)
        skills[key] = Skill(
            primitive, choose_goal_frame(ends, origins, prior),
            mean_quaternion(np.array([x["orn"][b] for x, b in zip(A, last)])),
            float(np.median([x["grip"][b] for x, b in zip(A, last)])),
            np.median(np.array([x["q"][b] for x, b in zip(A, last)]), axis=0),
            float(np.median([x["t"][b] - x["t"][a] for x, a, b in zip(A, first, last)])), len(members), holds=holds)
    return {key: skills[key] for key in groups}


def save_skills(path: str | os.PathLike, skills: dict[str, Skill]) -> None:
    data = {"format": FORMAT, "skills": {}}
    for name, s in skills.items():
        data["skills"][name] = {
            "primitive": s.primitive, "frame": s.goal.frame, "offset": [round(float(v), 6) for v in s.goal.offset],
            "orientation": [round(float(v), 6) for v in s.orientation], "gripper_command": round(s.gripper_command, 6),
            "rest": [round(float(v), 6) for v in s.rest], "duration": round(s.duration, 4),
            "spread": round(s.goal.spread, 6), "instances": int(s.instances),
            "spreads": {k: round(float(v), 6) for k, v in s.goal.spreads.items()},
            "keeps": {k: round(float(v), 6) for k, v in s.keeps.items()},
            "holds": {k: [round(float(x), 6) for x in v] for k, v in s.holds.items()}}
    write_mapping(path, data)


def load_skills(path: str | os.PathLike, frames: list[str] | None = None, pairs: list[str] | None = None
                ) -> dict[str, Skill]:
    """Read ``skills.yaml``; ``frames`` (if given) lists the frame names that may appear, ``pairs``
    the pair distances a skill may keep."""
    path = Path(path)
    top = read_fields(path, FORMAT)
    entries = top.sub("skills")
    out = {}
    for name in entries.data:
        f = entries.sub(name)
        frame = f.string("frame", choices=tuple(frames) if frames is not None else None)
        orn = f.array("orientation", (4,))
        if not 0.9 < np.linalg.norm(orn) < 1.1:
            raise f.error(f"not a unit quaternion (norm {np.linalg.norm(orn):.3f})", "orientation")
        goal = GoalFrame(frame, f.array("offset", (3,)), f.number("spread", default=0.0, nonnegative=True),
                         _distances(f, "spreads", None))
        out[name] = Skill(f.string("primitive", default=name), goal, orn / np.linalg.norm(orn),
                          f.number("gripper_command", nonnegative=True),
                          f.array("rest", (7,)), f.number("duration", positive=True),
                          f.integer("instances", default=1, minimum=1), _distances(f, "keeps", pairs),
                          holds=_offsets(f, "holds", None if frames is None else
                                         [n for n in frames if n not in ("world", "start")]))
    if not out:
        raise ModelFileError("no skills", str(path), "skills")
    return out


def _distances(f, key: str, names: list[str] | None) -> dict[str, float]:
    """An optional mapping name -> non-negative distance (m), its names among ``names`` if given."""
    raw = f.raw(key, {})
    if not isinstance(raw, dict):
        raise f.error("must be a mapping of name -> distance (m)", key)
    sub = f.sub(key)
    out = {}
    for name in raw:
        if names is not None and name not in names:
            raise sub.error(f"not a pair distance of the models (known: {', '.join(names)})", str(name))
        out[str(name)] = sub.number(name, nonnegative=True)
    return out


def _offsets(f, key: str, names: list[str] | None) -> dict[str, np.ndarray]:
    """An optional mapping entity -> offset (3,) in metres, its entities among ``names`` if given."""
    raw = f.raw(key, {})
    if not isinstance(raw, dict):
        raise f.error("must be a mapping of entity -> [x, y, z] (m)", key)
    if not raw:  # models learned before skills said what they hold
        return {}
    sub = f.sub(key)
    out = {}
    for name in raw:
        if names is not None and name not in names:
            raise sub.error(f"not a tracked entity of the models (known: {', '.join(names)})", str(name))
        out[str(name)] = sub.array(name, (3,))
    return out
