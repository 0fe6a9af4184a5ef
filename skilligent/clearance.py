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
from sklearn.mixture import GaussianMixture

from skilligent.relations import distance, pair_name

RESOLUTION = 1e-4  # m: the noise floor of a tracked distance (skilligent.pipeline), below it no change is read
STILL_TICKS = 5  # a fifth of a second at 25 Hz without motion: the person has stopped
KEPT_SHARE = 0.9  # a pair is kept if at least this share of a skill's segments kept it (one in ten may jostle it)


def still_threshold(changes: np.ndarray, seed: int = 0) -> float | None:
    """The change, m, between "kept" and "moved".

    Changes at or below ``RESOLUTION`` are no change at all; the rest form two groups, jitter and
    motion, and a two-component Gaussian mixture on their log10 finds them; the threshold is where
    the larger component's posterior passes one half. None when fewer than ten changes are left
    or BIC prefers one component (no threshold can be read from them).
    """
    x = np.abs(np.asarray(changes, dtype=float))
    x = np.log10(x[x > RESOLUTION]).reshape(-1, 1)
    if len(x) < 10:
        return None
    two = GaussianMixture(2, random_state=seed).fit(x)
    if two.bic(x) >= GaussianMixture(1, random_state=seed).fit(x).bic(x):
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
    """

    keeps: Mapping[str, float]
    pairs: Mapping[str, tuple[str, str]]
    positions: Mapping[str, np.ndarray]
    ee: np.ndarray
    intruders: list[str] = field(default_factory=list)
    _last: dict | None = None  # positions when the world was last seen moving
    _still: int = 0

    def __post_init__(self):
        self.positions = {e: np.asarray(p, dtype=float).copy() for e, p in self.positions.items()}
        self.ee = np.asarray(self.ee, dtype=float).copy()
        self._start = {n: self._distance(self.positions, n) for n in self.keeps}

    def _distance(self, positions, name: str) -> float | None:
        a, b = self.pairs[name]
        if positions.get(a) is None or positions.get(b) is None:
            return None
        return float(distance(positions[a], positions[b]))

    def carried(self, positions: Mapping[str, np.ndarray], ee: np.ndarray) -> set[str]:
        """The robot's own load: entities at the grasp point (within the allowed change of it) or
        that moved with it since the start (their offset from it changed by less than the allowed
        change while they moved by more; a kettle turning in the grip may do either)."""
        threshold = min(self.keeps.values(), default=0.0)
        ee = np.asarray(ee, dtype=float)
        out = set()
        for e, p0 in self.positions.items():
            p = positions.get(e)
            if p is None:
                continue
            if float(distance(p, ee)) < threshold:
                out.add(e)
            elif float(distance(p, p0)) > threshold and float(distance(np.asarray(p) - ee, p0 - self.ee)) < threshold:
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

    def blame(self, positions: Mapping[str, np.ndarray], ee: np.ndarray, broken: Sequence[str]) -> None:
        """Remember who intervened: the entities of the ``broken`` pairs that moved from where they
        were at the start (not the robot's load)."""
        carried = self.carried(positions, ee)
        threshold = min(self.keeps.values(), default=0.0)
        entities = {e for n in broken for e in self.pairs[n]} - carried
        self.intruders = sorted(e for e in entities if positions.get(e) is not None
                                and float(distance(positions[e], self.positions[e])) > threshold)

    def clear(self, positions: Mapping[str, np.ndarray]) -> bool:
        """Whether the intervention is over: nothing has moved by more than the allowed change for
        ``STILL_TICKS`` calls in a row, and every intruder is back where it was at the start or
        withdrawn (no closer to any watched entity than it was then)."""
        threshold = min(self.keeps.values(), default=0.0)
        now = {e: np.asarray(p, dtype=float).copy() for e, p in positions.items() if p is not None}
        anchor = self._last
        if anchor is None or any(float(distance(p, anchor[e])) > threshold for e, p in now.items() if e in anchor):
            self._last, self._still = now, 0
            return False
        self._still += 1
        if self._still < STILL_TICKS:
            return False
        watched = {e for n in self.keeps for e in self.pairs[n]}
        for e in self.intruders:
            p = now.get(e)
            if p is None:
                return False
            if float(distance(p, self.positions[e])) <= threshold:
                continue
            for o in watched - {e}:
                if o in now and distance(p, now[o]) < distance(self.positions[e], self.positions[o]) - threshold:
                    return False
        return True
