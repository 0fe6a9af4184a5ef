"""What a running skill must keep clear: the relations between entities that it leaves alone.

During a pour the demonstrations never moved the cup relative to the person's hand, nor the teabag
relative to the cup; a person reaching to the cup, or taking it away, changes exactly such a
relation. So each skill learns which entity-pair distances its demonstrations *kept* (every pair's
largest change over a segment, from the distance when the segment began), and while the skill runs
the robot watches those relations: one that changes by more than the demonstrations' jitter means
something the skill does not expect is happening, and the skill yields (skilligent/agent.py,
"Yield"): it goes back to where it started, waits until the one who intervened is done, and the
robot decides again.

"Jitter" is learned, not set: over all segments and pairs, the largest changes above the tracking
resolution form two groups, millimetres where nothing acted on the pair (a teabag settling in a
cup, a kettle set down) and centimetres where the motion moved one of its entities (on the
default demos, 1.8 and 66 mm at the groups' centres). A two-component Gaussian mixture on their
logarithm separates them (the reading of ``skilligent.pipeline.incidental_noise``); the change
at which the two are equally likely is the threshold (17 mm on the default demos).

Pairs with an entity the robot carries are not watched live: what moves with the grasp point is
the robot's own doing (a carried kettle tilts towards everything).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np

from affordance.magnitudes import two_log_groups
from skilligent.relations import distance, entity_pairs, pair_name

RESOLUTION = 1e-4  # m: the noise floor of a tracked distance (skilligent.pipeline), below it no change is read
STILL_TICKS = 12  # half a second at 25 Hz without motion: the person has stopped (not a pause between two moves)
KEPT_SHARE = 0.9  # a pair is kept if at least this share of a skill's segments kept it (one in ten may jostle it)


def still_threshold(changes: np.ndarray, seed: int = 0) -> float | None:
    """The change, m, between "kept" and "moved".

    Changes at or below ``RESOLUTION`` are no change at all; the rest form two groups, jitter and
    motion (:func:`affordance.magnitudes.two_log_groups`); the threshold is where the larger component's posterior
    passes one half. None when no two groups can be read from them.
    """
    two = two_log_groups(changes, RESOLUTION, seed)
    if two is None:
        return None
    means = two.means_.ravel()
    grid = np.linspace(means.min(), means.max(), 2001).reshape(-1, 1)
    post = two.predict_proba(grid)[:, int(np.argmax(means))]
    return float(10 ** grid[int(np.argmax(post > 0.5)), 0])


def largest_changes(tracks: Mapping[str, np.ndarray], pairs: Sequence[tuple[str, str]], first: int, last: int
                    ) -> dict[str, float]:
    """Each pair's largest |distance - distance at ``first``| over samples ``first..last``, m.

    Parameters
    ----------
    tracks : mapping entity -> array, shape (n, 3)
        Tracked positions over a demo.
    pairs : sequence of (entity, entity)
    """
    out = {}
    for a, b in pairs:
        d = distance(tracks[a][first:last + 1], tracks[b][first:last + 1])
        out[pair_name(a, b)] = float(np.max(np.abs(d - d[0])))
    return out


def kept_pairs(changes: Sequence[Mapping[str, float]], threshold: float | None) -> dict[str, float]:
    """The pairs a skill keeps, each with the change it may make, m: those whose largest change is
    below ``threshold`` in at least ``KEPT_SHARE`` of its segments (``changes``, one mapping per
    segment). Nothing is kept without a threshold."""
    if threshold is None or not changes:
        return {}
    names = list(changes[0])
    share = {n: np.mean([c[n] < threshold for c in changes]) for n in names}
    return {n: threshold for n in names if share[n] >= KEPT_SHARE}


def learn_clearance(tracks: Sequence[Mapping[str, np.ndarray]], groups: Mapping[str, Sequence[tuple[int, int, int]]],
                    seed: int = 0) -> tuple[dict[str, dict[str, float]], list[str]]:
    """What every skill keeps, and who moves of their own accord.

    Parameters
    ----------
    tracks : sequence of mapping entity -> array, shape (n, 3)
        Each demo's tracked positions (the same entities in every demo).
    groups : mapping key -> list of (demo index, first sample, last sample)
        The segments of every skill (``skilligent.skills.learn_skills``' groups).

    Returns
    -------
    keeps : mapping key -> (pair name -> change allowed, m)
        :func:`kept_pairs` of each group, with one :func:`still_threshold` over all segments.
    agents : list of str
        Entities that no segment of any demonstration moved by more than the threshold: in the
        demonstrations only the robot acted, so one of these that moves is someone else (the
        person's hand), and only such a move makes a skill yield.
    """
    segments = sorted({seg for members in groups.values() for seg in members})
    changes, threshold = _changes(tracks, segments, seed)
    keeps = {key: kept_pairs([changes[seg] for seg in members], threshold) for key, members in groups.items()}
    return keeps, _still(tracks, segments, threshold)


def agents_of(tracks: Sequence[Mapping[str, np.ndarray]], segments: Sequence[tuple[int, int, int]],
              seed: int = 0) -> list[str]:
    """:func:`learn_clearance`'s agents from the segments alone, (demo index, first sample, last
    sample) each: the entities no segment moved by more than the still threshold."""
    segments = sorted(set(segments))
    return _still(tracks, segments, _changes(tracks, segments, seed)[1])


def _changes(tracks, segments, seed: int) -> tuple[dict, float | None]:
    """Each segment's largest pair changes, and the still threshold over all of them."""
    pairs = entity_pairs(list(tracks[0]) if tracks else [])
    changes = {seg: largest_changes(tracks[seg[0]], pairs, seg[1], seg[2]) for seg in segments}
    return changes, still_threshold([v for c in changes.values() for v in c.values()], seed)


def _still(tracks, segments, threshold: float | None) -> list[str]:
    """The entities no segment moved by ``threshold`` or more (none without a threshold)."""
    if threshold is None:
        return []
    entities = list(tracks[0]) if tracks else []
    moved = {e: max((float(np.max(distance(tracks[k][e][a:b + 1], tracks[k][e][a]))) for k, a, b in segments),
                    default=0.0) for e in entities}
    return [e for e in entities if moved[e] < threshold]


@dataclass
class Watch:
    """The kept relations of one running skill, watched from the positions at its start.

    Parameters
    ----------
    keeps : mapping pair name -> allowed change, m
    pairs : mapping pair name -> (entity, entity)
    positions : mapping entity -> array, shape (3,)
        Tracked positions when the skill started.
    ee : array, shape (3,)
        The grasp point when the skill started.
    agents : sequence of str
        Entities that move of their own accord (:func:`learn_clearance`): only their moves are an
        intervention.
    """

    keeps: Mapping[str, float]
    pairs: Mapping[str, tuple[str, str]]
    positions: Mapping[str, np.ndarray]
    ee: np.ndarray
    agents: Sequence[str] = ()
    intruders: list[str] = field(default_factory=list)
    _last: dict | None = None  # positions when the world was last seen moving
    _still: int = 0
    _closest: dict = field(default_factory=dict)  # (intruder, watched entity) -> closest distance seen

    def __post_init__(self):
        self.positions = {e: np.asarray(p, dtype=float).copy() for e, p in self.positions.items()}
        self.ee = np.asarray(self.ee, dtype=float).copy()
        self._start = {n: self._distance(self.positions, n) for n in self.keeps}
        # The change below which nothing moved: the least any kept pair may change.
        self.threshold = min(self.keeps.values(), default=0.0)

    def _distance(self, positions, name: str) -> float | None:
        a, b = self.pairs[name]
        if positions.get(a) is None or positions.get(b) is None:
            return None
        return float(distance(positions[a], positions[b]))

    def carried(self, positions: Mapping[str, np.ndarray], ee: np.ndarray) -> set[str]:
        """The robot's own load: entities at the grasp point (within the allowed change of it) or
        that moved with it since the start (their distance from it changed by less than the allowed
        change while both moved by more). The distance, not the world-frame offset: the hand turns
        as it carries, and the offset turns with it (by 2 cm in a carry of 18 cm, development seed
        5: the kettle was not the robot's load, and the carry's retreat ran after it). An agent
        (the person's hand) moves of its own accord and is never taken for the load by that test:
        its distance may stay while it comes to the cup under a pouring kettle."""
        threshold = self.threshold
        ee = np.asarray(ee, dtype=float)
        moved = float(distance(ee, self.ee)) > threshold
        out = set()
        for e, p0 in self.positions.items():
            p = positions.get(e)
            if p is None:
                continue
            if float(distance(p, ee)) < threshold:
                out.add(e)
            elif (moved and e not in self.agents and float(distance(p, p0)) > threshold
                  and abs(float(distance(p, ee)) - float(distance(p0, self.ee))) < threshold):
                out.add(e)
        return out

    def broken(self, positions: Mapping[str, np.ndarray], ee: np.ndarray) -> list[str]:
        """Kept pairs that changed by more than they may, neither of their entities carried (a
        pair with a missing position is not judged)."""
        carried = self.carried(positions, ee)
        out = []
        for n, allowed in self.keeps.items():
            if set(self.pairs[n]) & carried or self._start[n] is None:
                continue
            d = self._distance(positions, n)
            if d is not None and abs(d - self._start[n]) > allowed:
                out.append(n)
        return out

    def blame(self, positions: Mapping[str, np.ndarray], ee: np.ndarray) -> list[str]:
        """Who intervened: the agents that moved from where they were at the start (remembered
        for :meth:`clear`). None when the robot broke the relation itself (a teabag pushed by a
        finger on the way in)."""
        threshold = self.threshold
        self.intruders = sorted(e for e in self.agents if positions.get(e) is not None and e in self.positions
                                and float(distance(positions[e], self.positions[e])) > threshold)
        return self.intruders

    def clear(self, positions: Mapping[str, np.ndarray]) -> bool:
        """Whether the intervention is over (call it every tick while waiting): nothing has moved by
        more than the allowed change for ``STILL_TICKS`` calls in a row, and every intruder is back
        where it was at the start, or has withdrawn from what it came for: it is further than the
        allowed change from its closest approach to the watched entity it came closest to (a hand
        that stays at the cup has not; one that rests elsewhere may be nearer another entity)."""
        threshold = self.threshold
        now = {e: np.asarray(p, dtype=float).copy() for e, p in positions.items() if p is not None}
        watched = {e for n in self.keeps for e in self.pairs[n]}
        for e in self.intruders:
            for o in watched - {e}:
                if e in now and o in now:
                    d = float(distance(now[e], now[o]))
                    self._closest[(e, o)] = min(self._closest.get((e, o), d), d)
        anchor = self._last
        if anchor is None or any(float(distance(p, anchor[e])) > threshold for e, p in now.items() if e in anchor):
            self._last, self._still = now, 0
            return False
        self._still += 1
        if self._still < STILL_TICKS:
            return False
        for e in self.intruders:
            p = now.get(e)
            if p is None:
                return False
            if float(distance(p, self.positions[e])) <= threshold:
                continue
            # What it came for: the watched entity it came closest to.
            seen = {o: d for (i, o), d in self._closest.items() if i == e and o in now}
            target = min(seen, key=seen.get, default=None)
            if target is None or float(distance(p, now[target])) <= seen[target] + threshold:
                return False
        return True
