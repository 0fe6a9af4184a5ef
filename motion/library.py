"""A library of labelled motion primitives learned from demonstrations of one task.

Primitives are learned from one representative demonstration: the one whose number of segments is
the most common (the first such demo, so the choice is deterministic). Every other demonstration's
segments are labelled by DTW to the primitives' nominal reproductions: by default (``order="task"``)
as the best *order-preserving* assignment (demonstrations of one task do its motions in the same
order; a demo may split a motion in two or leave one out), else each segment to its nearest.
Order matters: "descend over the cup" with the teabag and with the kettle look alike joint by
joint, and labelled one by one they swap.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from motion.dmp import DMP
from motion.dtw import dtw_distance
from motion.segmentation import Segmenter


@dataclass
class Primitive:
    """A named DMP and where it came from.

    Attributes
    ----------
    name : str
    dmp : DMP
    source : dict
        Provenance: ``demo`` (index or id), ``start`` and ``end`` sample of the segment.
    """

    name: str
    dmp: DMP
    source: dict[str, Any] = field(default_factory=dict)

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
    order : {"task", "free"}
        "task": labels are non-decreasing along each demo (a minimum-cost monotone assignment by
        dynamic programming over the DTW cost matrix); "free": each segment's nearest primitive.

    Attributes
    ----------
    primitives_ : list of Primitive
    representative_ : int
        Index of the demo the primitives were learned from.
    segments_ : list of arrays, shape (n_segments, 2)
        Segments of every demo (first and last sample).
    labels_ : list of arrays of int
        Primitive index of every segment of every demo.
    distances_ : list of arrays of float
        DTW distance of every segment to its primitive.
    """

    def __init__(self, segmenter: Segmenter | None = None, dmp: DMP | None = None,
                 names: Sequence[str] | None = None, order: str = "task"):
        self.segmenter = segmenter
        self.dmp = dmp
        self.names = names
        self.order = order

    def fit(self, demos: Sequence[tuple[np.ndarray, np.ndarray]]) -> "MotionLibrary":
        """Learn the library.

        Parameters
        ----------
        demos : sequence of (t, X)
            ``t`` of shape (n_samples,), ``X`` of shape (n_samples, n_dims); all with the same n_dims.

        Returns
        -------
        self
        """
        if len(demos) == 0:
            raise ValueError("a motion library needs at least one demonstration")
        self.segments_ = [_unfitted(self.segmenter, Segmenter).fit(t, X).segments_ for t, X in demos]
        counts = np.array([len(s) for s in self.segments_])
        values, freq = np.unique(counts, return_counts=True)
        modal = values[np.argmax(freq)]
        self.representative_ = int(np.flatnonzero(counts == modal)[0])
        t, X = demos[self.representative_]
        names = list(self.names) if self.names is not None else [f"m{k:02d}" for k in range(modal)]
        if self.order not in ("task", "free"):
            raise ValueError(f"order must be 'task' or 'free', got {self.order!r}")
        if len(names) != modal:
            raise ValueError(f"{len(names)} names given for {modal} primitives")
        self.primitives_ = []
        for name, (a, b) in zip(names, self.segments_[self.representative_]):
            dmp = _unfitted(self.dmp, DMP).fit(t[a:b + 1] - t[a], X[a:b + 1])
            self.primitives_.append(Primitive(name, dmp, {"demo": self.representative_, "start": int(a), "end": int(b)}))
        self.labels_, self.distances_ = [], []
        for (t, X), segs in zip(demos, self.segments_):
            labels, dists = self.assign(t, X, segs)
            self.labels_.append(labels)
            self.distances_.append(dists)
        return self

    def assign(self, t: np.ndarray, X: np.ndarray, segments: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Label segments with the nearest primitive by DTW to its nominal reproduction.

        Returns
        -------
        labels : array of int, shape (n_segments,)
        distances : array of float, shape (n_segments,)
        """
        if self.order not in ("task", "free"):
            raise ValueError(f"order must be 'task' or 'free', got {self.order!r}")
        dt = float(np.median(np.diff(t)))
        refs = [p.reproduction(dt) for p in self.primitives_]
        C = np.array([[dtw_distance(X[a:b + 1], ref) for ref in refs] for a, b in segments]).reshape(len(segments), -1)
        labels = monotone_assignment(C) if self.order == "task" else np.argmin(C, axis=1)
        return labels.astype(int), C[np.arange(len(C)), labels]

    def segment_names(self, demo: int) -> list[str]:
        """Primitive names of the segments of demo number ``demo``."""
        return [self.primitives_[k].name for k in self.labels_[demo]]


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


def _unfitted(proto, default):
    """A fresh estimator with the prototype's parameters (or the default one)."""
    return default() if proto is None else type(proto)(**proto.get_params())
