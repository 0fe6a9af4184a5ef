"""A library of labelled motion primitives learned from demonstrations of one task.

Primitives are learned from one representative demonstration: the one whose number of segments is
the most common (the first such demo, so the choice is deterministic). Every other demonstration's
segments are labelled with the primitive whose nominal reproduction is nearest by DTW.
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
                 names: Sequence[str] | None = None):
        self.segmenter = segmenter
        self.dmp = dmp
        self.names = names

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
        dt = float(np.median(np.diff(t)))
        refs = [p.reproduction(dt) for p in self.primitives_]
        labels, dists = [], []
        for a, b in segments:
            d = [dtw_distance(X[a:b + 1], ref) for ref in refs]
            labels.append(int(np.argmin(d)))
            dists.append(float(np.min(d)))
        return np.array(labels, dtype=int), np.array(dists)

    def segment_names(self, demo: int) -> list[str]:
        """Primitive names of the segments of demo number ``demo``."""
        return [self.primitives_[k].name for k in self.labels_[demo]]


def _unfitted(proto, default):
    """A fresh estimator with the prototype's parameters (or the default one)."""
    return default() if proto is None else type(proto)(**proto.get_params())
