"""A library of labelled motion primitives learned from demonstrations of one task.

Primitives are learned from one representative demonstration: the one whose number of segments is
the most common (the first such demo, so the choice is deterministic). The other demonstrations
are then segmented and labelled in one of four ways (``labelling``):

* ``"kinds"`` (default): as ``"align"`` below, for every *kind* of demonstration the data holds.
  Demos that do the steps in another order align badly to the representative's template; when
  their DTW costs stand apart (:func:`motion.kinds.misfits`: BIC on a two-component mixture and a
  gap wider than the fitting group's spread, no threshold), the modal demo among them becomes
  the representative of a new kind, with primitives of its own, and every demo is aligned to the
  kind whose template it fits best. A primitive of a
  later kind that is the same motion as one of an earlier kind (:func:`motion.kinds.same_motion`:
  one's segments lie within the other's own spread by DTW) is merged into it, so the same
  primitive occurs at different places in demos of different kinds. When demos of one order give
  one kind, this is ``"align"`` exactly (they may still split: docs/design.md). A caller that
  knows the orders (``fit(..., groups=...)``: the application reads them from the contact sensor)
  has each group of three demos or more made a kind first, its demos kept in it.
* ``"align"``: the representative's boundaries are carried to each demo along the DTW
  path between the demo and the task template (the primitives reproduced back to back), and each
  lands on the demo's own nearest boundary if one is close. Every demo then has the same segments
  in the same order, labelled by construction. Segmenting each demo on its own cuts at slow-downs
  that come and go (a via point taken a little faster), so the pieces of different demos do not
  correspond and their labels are noise.
* ``"task"``: each demo keeps its own segments, labelled by the best *order-preserving*
  assignment of DTW distances to the primitives (a demo may split a motion or leave one out).
* ``"free"``: each own segment gets its nearest primitive by DTW. "Descend over the cup" with the
  teabag and with the kettle look alike joint by joint, and labelled one by one they swap.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from motion.dmp import DMP
from motion.dtw import dtw_distance, dtw_path
from motion.kinds import MIN_KIND, misfits, nearest_reference, same_motion, same_order
from motion.ramps import bound_by_ramps, keep_ramps_whole
from motion.rhythmic import RhythmicDMP
from motion.segmentation import Segmenter


@dataclass
class Primitive:
    """A named DMP and where it came from.

    Attributes
    ----------
    name : str
    dmp : DMP or RhythmicDMP
        Over the motion channels (joints and gripper); a rhythmic segment (a stir) gives a
        :class:`motion.rhythmic.RhythmicDMP`.
    source : dict
        Provenance: ``demo`` (index or id), ``start`` and ``end`` sample of the segment.
    path : DMP or None
        Over the same segment's task-space path (the grasp point), when the library was given one.
    """

    name: str
    dmp: DMP | RhythmicDMP
    source: dict[str, Any] = field(default_factory=dict)
    path: DMP | RhythmicDMP | None = None

    def reproduction(self, dt: float) -> np.ndarray:
        """Nominal reproduction sampled every ``dt`` seconds, shape (n_steps + 1, n_dims)."""
        return self.dmp.rollout(dt)[1]


class MotionLibrary:
    """Segment demonstrations, learn one DMP per segment of a representative, label the rest.

    Parameters
    ----------
    segmenter : Segmenter, optional
        Prototype whose parameters segment every demo (default ``Segmenter()``).
    dmp : DMP, optional
        Prototype whose parameters every primitive is fitted with (default ``DMP()``).
    names : sequence of str, optional
        Names for the primitives in order; ``m00``, ``m01``, ... by default.
    labelling : {"kinds", "align", "task", "free"}
        How the other demos are segmented and labelled (module docstring).
    whole_ramps : sequence of int
        Channels whose ramps no boundary may split (a gripper command: closing the hand is one
        act); boundaries inside one move to its nearer end (:func:`motion.ramps.keep_ramps_whole`).
    ramp_bounds : bool
        Whether the ramps of ``whole_ramps`` also bound segments: the boundary before a ramp moves
        to where it starts and the one after it to where it ends (:func:`motion.ramps.bound_by_ramps`),
        so in every demo the motion before the act ends where the act began, and the act ends
        where the command comes to rest.
    path_dmp : DMP, optional
        Prototype for the primitives' task-space paths when ``fit`` is given them (default ``DMP()``).

    Attributes
    ----------
    primitives_ : list of Primitive
    representative_ : int
        Index of the demo the primitives were learned from.
    segments_ : list of arrays, shape (n_segments, 2)
        Segments of every demo (first and last sample).
    segment_kinds_ : list of lists of str
        ``"discrete"`` or ``"rhythmic"`` for every segment the segmenter found in every demo; a
        representative's rhythmic segment is learned as a :class:`motion.rhythmic.RhythmicDMP`.
    labels_ : list of arrays of int
        Primitive index of every segment of every demo.
    distances_ : list of arrays of float
        DTW distance of every segment to its primitive.
    kinds_ : list of lists of int
        With ``labelling="kinds"``: every kind's primitive sequence (indices into ``primitives_``).
    kind_of_demo_ : array of int
        With ``labelling="kinds"``: the kind of every demo.
    """

    def __init__(self, segmenter: Segmenter | None = None, dmp: DMP | None = None,
                 names: Sequence[str] | None = None, labelling: str = "kinds", whole_ramps: Sequence[int] = (),
                 path_dmp: DMP | None = None, ramp_bounds: bool = False):
        self.segmenter = segmenter
        self.dmp = dmp
        self.names = names
        self.labelling = labelling
        self.whole_ramps = whole_ramps
        self.path_dmp = path_dmp
        self.ramp_bounds = ramp_bounds

    def fit(self, demos: Sequence[tuple[np.ndarray, np.ndarray]],
            paths: Sequence[np.ndarray] | None = None, groups: Sequence[int] | None = None) -> "MotionLibrary":
        """Learn the library.

        Parameters
        ----------
        demos : sequence of (t, X)
            ``t`` of shape (n_samples,), ``X`` of shape (n_samples, n_dims); all with the same n_dims.
        paths : sequence of arrays, shape (n_samples, n_path_dims), optional
            The task-space path of every demo (the grasp point, x y z), sample by sample with its
            ``X``. Segmentation never sees it; each primitive also learns its segment's path
            (``Primitive.path``), which an arm can follow in task space while the joint DMP gives
            the posture: a joint-space motion to a new goal takes a path of its own between the
            objects on the table.
        groups : sequence of int, shape (n_demos,), optional
            With ``labelling="kinds"``: a known grouping of the demos by the order of their steps
            (for example by what they touch first, which the caller reads from its sensors); -1
            for a demo of no known group. Each group of three demos or more becomes a kind, its
            demos keep that kind, and the alignment costs look for no more: they tell a corrected
            approach from a smooth one, and one placement from the others, as readily as one order
            from another (docs/design.md, "Kinds from the order the entities are touched"). A
            demo of no group goes to the kind it fits best. Without ``groups``, or with no group of
            three, the costs search.

        Returns
        -------
        self
        """
        if len(demos) == 0:
            raise ValueError("a motion library needs at least one demonstration")
        if paths is not None:
            if len(paths) != len(demos) or any(np.shape(P)[0] != len(t) for P, (t, _) in zip(paths, demos)):
                raise ValueError("paths must give one array per demo, one row per sample")
        fits = [_unfitted(self.segmenter, Segmenter).fit(t, X) for t, X in demos]
        self.segments_ = [self._whole(f.segments_, X) for f, (_, X) in zip(fits, demos)]
        # What the segmenter found each segment to be; a rhythmic one becomes a rhythmic primitive.
        self.segment_kinds_ = [list(getattr(f, "segment_kinds_", ["discrete"] * len(f.segments_))) for f in fits]
        self._stirs = [_rhythmic_spans(f) for f in fits]
        if self.labelling == "kinds":
            return self._fit_kinds(demos, paths, groups)
        counts = np.array([len(s) for s in self.segments_])
        values, freq = np.unique(counts, return_counts=True)
        modal = values[np.argmax(freq)]
        self.representative_ = int(np.flatnonzero(counts == modal)[0])
        if self.labelling not in LABELLINGS:
            raise ValueError(f"labelling must be one of {LABELLINGS}, got {self.labelling!r}")
        self._check_names(modal)
        self.primitives_ = []
        self._learn_primitives(demos, paths, self.representative_, self.segments_[self.representative_])
        self._apply_names()
        self.labels_, self.distances_ = [], []
        for k, ((t, X), segs) in enumerate(zip(demos, self.segments_)):
            if self.labelling == "align":
                if k != self.representative_:
                    self.segments_[k] = self._whole(self._transfer(t, X, segs, stirs=self._stirs[k]), X)
                labels, dists = self._aligned_labels(t, X, self.segments_[k])
            else:
                labels, dists = self.assign(t, X, segs)
            self.labels_.append(labels)
            self.distances_.append(dists)
        return self

    def segment_like(self, t: np.ndarray, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Segment and label a new demonstration as the training demos were.

        Returns
        -------
        segments : array, shape (n_segments, 2)
        labels : array of int, shape (n_segments,)
        """
        fit = _unfitted(self.segmenter, Segmenter).fit(t, X)
        own, stirs = self._whole(fit.segments_, X), _rhythmic_spans(fit)
        if self.labelling == "kinds":
            seq = self.kinds_[int(np.argmin(self._kind_costs(t, X)))]
            return self._whole(self._transfer(t, X, own, seq, stirs), X), np.asarray(seq)
        if self.labelling == "align":
            segs = self._whole(self._transfer(t, X, own, stirs=stirs), X)
            return segs, self._aligned_labels(t, X, segs)[0]
        return own, self.assign(t, X, own)[0]

    # ------------------------------------------------------------------ kinds
    def _fit_kinds(self, demos, paths, groups=None) -> "MotionLibrary":
        """``labelling="kinds"`` (module docstring): find the kinds and their primitives, merge
        the primitives that are one motion, then align every demo to its kind's template. Given
        ``groups`` (see :meth:`fit`), each group of three or more is a kind, and no other is sought."""
        n = len(demos)
        own = list(self.segments_)
        counts = np.array([len(s) for s in own])
        self.primitives_, self.kinds_, reps = [], [], []
        costs = np.zeros((n, 0))
        given = _group_pools(groups, n)
        known = bool(given)  # orders the caller knows: they are the kinds, the costs seek no others
        member = np.full(n, -1)  # the kind of a demo whose given group made one; -1: by alignment cost
        group = given.pop(0) if given else None  # the given group the pool is, if it is one
        pool = np.arange(n) if group is None else group
        # A representative's every segment must be long enough for a primitive (a DMP needs 4 samples).
        fittable = np.array([np.all(s[:, 1] - s[:, 0] >= 3) for s in own])
        while True:
            pool = pool[fittable[pool]] if fittable[pool].any() else pool
            values, freq = np.unique(counts[pool], return_counts=True)
            rep = int(pool[np.flatnonzero(counts[pool] == values[np.argmax(freq)])[0]])
            if rep in reps:
                break
            reps.append(rep)
            self.kinds_.append(self._learn_primitives(demos, paths, rep, own[rep]))
            if group is not None:
                member[group] = len(self.kinds_) - 1
            costs = np.column_stack([costs, [self._kind_cost(t, X, self.kinds_[-1]) for t, X in demos]])
            if len(self.kinds_) > 1:
                # The candidate kind holds the misfits, the others keep their demos; a candidate
                # whose primitives mostly merge into an earlier kind's, in that kind's order, is
                # that kind (a few costs that BIC split off), not another order of the steps.
                kind_of_demo = np.where(member >= 0, member, np.argmin(costs[:, :-1], axis=1))
                kind_of_demo[pool] = len(self.kinds_) - 1
                self._align_to_kinds(demos, own, reps, kind_of_demo)
                self._merge_kinds(demos)
                if any(same_order(self.kinds_[-1], seq) for seq in self.kinds_[:-1]):
                    reps.pop()
                    self.kinds_.pop()
                    member[member == len(self.kinds_)] = -1
                    self.labels_ = []  # realigned below
                    self._drop_unused_primitives()
                    if not given:
                        break
            if given:
                pool = group = given.pop(0)
                continue
            if known:
                # The costs would split one order by placement (a representative's own placement
                # fits its template best, docs/design.md).
                break
            # Demos that fit no kind's template: a kind of their own if enough of them (three, as
            # an affordance needs) and BIC says they stand apart. The representatives fit their
            # own templates by construction and are left out of the comparison.
            others = np.setdiff1d(np.arange(n), reps)
            mis = misfits(costs[others].min(axis=1))
            if mis.sum() < MIN_KIND or mis.all() or len(self.kinds_) >= n // MIN_KIND:
                break
            pool, group = others[mis], None  # found by the costs: its demos go where they fit best
        self.representative_ = reps[0]
        # The final alignment is the one a loaded library repeats (``segment_like``): every demo to
        # the kind it fits best with the merged primitives, each representative to its own, and
        # every demo of a given group to its group's kind.
        final = np.argmin(np.array([self._kind_costs(t, X) for t, X in demos]), axis=1)
        final = np.where(member >= 0, member, final)
        final[reps] = np.arange(len(reps))
        self._align_to_kinds(demos, own, reps, final)
        refs = self.reproductions(float(np.median(np.diff(demos[0][0]))))
        self.distances_ = [_segment_distances(X, segs, labels, refs)
                           for (t, X), segs, labels in zip(demos, self.segments_, self.labels_)]
        self._check_names(len(self.primitives_))
        self._apply_names()
        return self

    def _check_names(self, n: int) -> None:
        if self.names is not None and len(self.names) != n:
            raise ValueError(f"{len(self.names)} names given for {n} primitives")

    def _apply_names(self) -> None:
        """The given ``names`` on the primitives (they are ``m00``, ``m01``, ... otherwise)."""
        if self.names is not None:
            for prim, name in zip(self.primitives_, self.names):
                prim.name = name

    def _drop_unused_primitives(self) -> None:
        """Keep only primitives some kind uses, renumbered in order of first use."""
        used = sorted({p for seq in self.kinds_ for p in seq})
        new = {p: k for k, p in enumerate(used)}
        self.primitives_ = [self.primitives_[p] for p in used]
        for k, prim in enumerate(self.primitives_):
            prim.name = f"m{k:02d}"
        self.kinds_ = [[new[p] for p in seq] for seq in self.kinds_]
        self.labels_ = [np.array([new[p] for p in labs]) for labs in self.labels_]

    def _align_to_kinds(self, demos, own, reps, kind_of_demo) -> None:
        """Segments and labels of every demo from its kind's template (a representative keeps its own)."""
        self.kind_of_demo_ = np.asarray(kind_of_demo, dtype=int)
        self.segments_ = []
        for k, (t, X) in enumerate(demos):
            seq = self.kinds_[self.kind_of_demo_[k]]
            self.segments_.append(own[k] if k in reps else
                                  self._whole(self._transfer(t, X, own[k], seq, self._stirs[k]), X))
        self.labels_ = [np.asarray(self.kinds_[j]) for j in self.kind_of_demo_]

    def _learn_primitives(self, demos, paths, rep: int, segments: np.ndarray) -> list[int]:
        """Fit one primitive per segment of demo ``rep``; returns their indices in ``primitives_``."""
        t, X = demos[rep]
        first = len(self.primitives_)
        # ``segments`` are the representative's own (keep_ramps_whole keeps their number), so the
        # segmenter's kinds line up with them; a rhythmic one is a periodic primitive.
        for (a, b), kind in zip(segments, self.segment_kinds_[rep]):
            proto, path_proto = (RhythmicDMP(), RhythmicDMP()) if kind == "rhythmic" else (self.dmp, self.path_dmp)
            seg_t = t[a:b + 1] - t[a]
            dmp = _unfitted(proto, DMP).fit(seg_t, X[a:b + 1])
            path = None if paths is None else _unfitted(path_proto, DMP).fit(seg_t, np.asarray(paths[rep])[a:b + 1])
            self.primitives_.append(Primitive(f"m{len(self.primitives_):02d}", dmp,
                                              {"demo": rep, "start": int(a), "end": int(b)}, path))
        return list(range(first, len(self.primitives_)))

    def _scale(self, dt: float) -> np.ndarray:
        """Channel scales that make the channels' sample-to-sample changes commensurate: their
        spread in the primitives' reproductions (the library's own, so a loaded library scales as
        the trained one did)."""
        return np.maximum(np.std(np.vstack([np.diff(r, axis=0) for r in self.reproductions(dt)]), axis=0), 1e-12)

    def _kind_cost(self, t, X, seq, scale=None) -> float:
        """Mean DTW cost per sample of aligning a demo's velocity profile to the template's of
        primitive sequence ``seq``. Velocities, not positions: where the objects stand shifts
        every joint angle (positions put demos of one placement together, whatever their order:
        costs 0.0-0.76 for one order against 0.79-1.5 for the other on the simulator's demos),
        while the order of the motions is in the profile (0.23-0.41 against 0.65-0.94)."""
        dt = float(np.median(np.diff(t)))
        scale = self._scale(dt) if scale is None else scale
        R, _ = self.template(dt, seq)
        return dtw_distance(np.diff(R, axis=0) / scale, np.diff(np.asarray(X), axis=0) / scale)

    def _kind_costs(self, t, X) -> np.ndarray:
        """Alignment cost of a demo to every kind's template, shape (n_kinds,)."""
        if len(self.kinds_) == 1:
            return np.zeros(1)  # one kind: nothing to compare
        scale = self._scale(float(np.median(np.diff(t))))
        return np.array([self._kind_cost(t, X, seq, scale) for seq in self.kinds_])

    def _merge_kinds(self, demos) -> None:
        """Merge each later kind's primitive into an earlier kind's when they are one motion, then
        renumber the primitives (the first kind's keep m00, m01, ...)."""
        dt = float(np.median(np.diff(demos[0][0])))
        scale = self._scale(dt)
        refs = [r / scale for r in self.reproductions(dt)]

        def instances(p):
            return [np.asarray(X)[a:b + 1] / scale for (t, X), segs, labs in zip(demos, self.segments_, self.labels_)
                    for (a, b), lab in zip(segs, labs) if lab == p]

        into = {}
        for j in range(1, len(self.kinds_)):
            earlier = sorted({into.get(p, p) for seq in self.kinds_[:j] for p in seq})
            taken = {b for b in self.kinds_[j] if b in earlier}  # merged already
            for b in self.kinds_[j]:
                if b in earlier:
                    continue
                free = [a for a in earlier if a not in taken]
                if not free:
                    break
                a = free[nearest_reference(refs[b], [refs[a] for a in free])]
                if same_motion(instances(a), refs[a], instances(b), refs[b]):
                    into[b] = a
                    taken.add(a)
        self.kinds_ = [[into.get(p, p) for p in seq] for seq in self.kinds_]
        self.labels_ = [np.array([into.get(p, p) for p in labs]) for labs in self.labels_]
        self._drop_unused_primitives()

    def _whole(self, segments: np.ndarray, X: np.ndarray) -> np.ndarray:
        whole = keep_ramps_whole(segments, X, self.whole_ramps)
        return bound_by_ramps(whole, X, self.whole_ramps) if self.ramp_bounds else whole

    def _aligned_labels(self, t, X, segments) -> tuple[np.ndarray, np.ndarray]:
        labels = np.arange(len(segments))
        return labels, _segment_distances(X, segments, labels, self.reproductions(float(np.median(np.diff(t)))))

    def reproductions(self, dt: float) -> list[np.ndarray]:
        """Every primitive's nominal reproduction sampled every ``dt`` seconds."""
        return [p.reproduction(dt) for p in self.primitives_]

    def template(self, dt: float, sequence: Sequence[int] | None = None) -> tuple[np.ndarray, np.ndarray]:
        """The task as the primitives reproduce it back to back: samples, shape (n, n_dims), and
        the first sample of each primitive, shape (n_primitives,). Needs no stored demo, so a
        library loaded from files segments new demos too. ``sequence``: the primitives (indices)
        in a kind's order; all of them in library order by default."""
        reps = self.reproductions(dt)
        parts, starts, n = [], [], 0
        for k, x in enumerate(reps if sequence is None else [reps[p] for p in sequence]):
            x = x if k == 0 else x[1:]  # consecutive primitives share their boundary sample
            starts.append(max(n - 1, 0))
            parts.append(x)
            n += len(x)
        return np.vstack(parts), np.array(starts)

    def _transfer(self, t: np.ndarray, X: np.ndarray, own: np.ndarray, sequence: Sequence[int] | None = None,
                  stirs: Sequence[tuple[int, int]] = ()) -> np.ndarray:
        """The representative's segments carried onto ``X`` along the DTW path between ``X`` and the
        task template (of the kind whose primitive ``sequence`` it is; see the module docstring); a
        carried boundary moves to the demo's own nearest boundary when that is within a quarter of
        the shorter neighbouring segment (at least two samples). A rhythmic primitive's segment is
        the demo's own rhythmic segment (``stirs``, (first, last) samples) that overlaps it most:
        strokes are not aligned one to one (a stir of 14 strokes against a template of 8 ended
        after 10)."""
        R, starts = self.template(float(np.median(np.diff(t))), sequence)
        scale = np.maximum(np.std(R, axis=0), 1e-12)  # channels commensurate, as for the segmenter
        path = dtw_path(R / scale, np.asarray(X) / scale)
        lengths = np.diff(np.r_[starts, len(R) - 1])
        own_b = np.asarray(own)[1:, 0]
        n = len(X)
        bounds = [0]
        for k in range(1, len(starts)):
            b = int(np.round(np.median(path[path[:, 0] == starts[k], 1])))
            window = max(2, int(0.25 * min(lengths[k - 1], lengths[k])))
            if len(own_b):
                nearest = int(own_b[np.argmin(np.abs(own_b - b))])
                if abs(nearest - b) <= window:
                    b = nearest
            bounds.append(int(np.clip(b, bounds[-1] + 1, n - 1 - (len(starts) - k))))
        bounds.append(n - 1)
        if stirs:
            self._take_stirs_whole(bounds, sequence, stirs)
        return np.array([[a, b] for a, b in zip(bounds[:-1], bounds[1:])], dtype=int)

    def _take_stirs_whole(self, bounds: list[int], sequence: Sequence[int] | None,
                          stirs: Sequence[tuple[int, int]]) -> None:
        """Set, in place, the ``bounds`` of every rhythmic primitive's segment to the demo's own
        rhythmic segment that overlaps it most (see :meth:`_transfer`), where the neighbours' bounds
        leave room; the first bound stays at the first sample and the last at the last."""
        order = range(len(self.primitives_)) if sequence is None else sequence
        last = len(bounds) - 1
        for k, p in enumerate(order):
            if not isinstance(self.primitives_[p].dmp, RhythmicDMP):
                continue
            overlap = [min(b, bounds[k + 1]) - max(a, bounds[k]) for a, b in stirs]
            if max(overlap) <= 0:
                continue
            a, b = stirs[int(np.argmax(overlap))]
            start_fits = a == bounds[0] if k == 0 else a > bounds[k - 1]
            end_fits = b == bounds[last] if k + 1 == last else b < bounds[k + 2]
            if start_fits:
                bounds[k] = a
            if end_fits:
                bounds[k + 1] = b

    def assign(self, t: np.ndarray, X: np.ndarray, segments: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Label segments with the nearest primitive by DTW to its nominal reproduction.

        Returns
        -------
        labels : array of int, shape (n_segments,)
        distances : array of float, shape (n_segments,)
        """
        dt = float(np.median(np.diff(t)))
        refs = self.reproductions(dt)
        C = np.array([[dtw_distance(X[a:b + 1], ref) for ref in refs] for a, b in segments]).reshape(len(segments), -1)
        labels = np.argmin(C, axis=1) if self.labelling == "free" else monotone_assignment(C)
        return labels.astype(int), C[np.arange(len(C)), labels]

    def segment_names(self, demo: int) -> list[str]:
        """Primitive names of the segments of demo number ``demo``."""
        return [self.primitives_[k].name for k in self.labels_[demo]]


LABELLINGS = ("kinds", "align", "task", "free")


def monotone_assignment(C: np.ndarray) -> np.ndarray:
    """Labels, shape (n,), non-decreasing, minimising the summed cost ``C[k, label_k]``.

    Parameters
    ----------
    C : array, shape (n_segments, n_primitives)

    Notes
    -----
    D[k, j] = C[k, j] + min over j' <= j of D[k-1, j'] (a running minimum), then backtrack; O(n m).
    """
    n, m = C.shape
    if n == 0:
        return np.zeros(0, dtype=int)
    D = np.empty((n, m))
    D[0] = C[0]
    for k in range(1, n):
        D[k] = C[k] + np.minimum.accumulate(D[k - 1])
    labels = np.empty(n, dtype=int)
    labels[-1] = int(np.argmin(D[-1]))
    for k in range(n - 1, 0, -1):
        labels[k - 1] = int(np.argmin(D[k - 1, : labels[k] + 1]))
    return labels


def _segment_distances(X: np.ndarray, segments, labels, refs: list[np.ndarray]) -> np.ndarray:
    """DTW distance of every segment of ``X`` to the reproduction of its label, shape (n_segments,)."""
    return np.array([dtw_distance(X[a:b + 1], refs[lab]) for (a, b), lab in zip(segments, labels)])


def _unfitted(proto, default):
    """A fresh estimator with the prototype's parameters (or the default one)."""
    return default() if proto is None else type(proto)(**proto.get_params())


def _rhythmic_spans(fit) -> list[tuple[int, int]]:
    """(first, last) sample of every segment the fitted segmenter found rhythmic."""
    kinds = getattr(fit, "segment_kinds_", None) or ["discrete"] * len(fit.segments_)
    return [(int(a), int(b)) for (a, b), kind in zip(fit.segments_, kinds) if kind == "rhythmic"]


def _group_pools(groups: Sequence[int] | None, n: int) -> list[np.ndarray]:
    """The demos of every given group of ``MIN_KIND`` or more, in order of the groups' first demo;
    none without ``groups``."""
    if groups is None:
        return []
    groups = np.asarray(groups, dtype=int)
    if groups.shape != (n,):
        raise ValueError(f"groups must give one group per demo ({n}), got shape {groups.shape}")
    labels, first, size = np.unique(groups, return_index=True, return_counts=True)
    keep = [g for g, _, c in sorted(zip(labels, first, size), key=lambda x: x[1]) if g >= 0 and c >= MIN_KIND]
    return [np.flatnonzero(groups == g) for g in keep]
