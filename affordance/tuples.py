"""Training tuples T_i = <Z_i, a_i, Y_i> (paper eq. 10)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from affordance.variables import Variable


@dataclass
class TupleSet:
    """Pre-configurations, primitive labels and post-configurations of many segments.

    Attributes
    ----------
    variables : list of Variable
    Z, Y : arrays, shape (n_tuples, n_variables)
        Values at the start and end of each segment (discrete variables hold their state values).
    labels : list of str
        Primitive label of each segment.
    """

    variables: list[Variable]
    Z: np.ndarray
    Y: np.ndarray
    labels: list[str]

    def __post_init__(self) -> None:
        self.Z = np.asarray(self.Z, dtype=float)
        self.Y = np.asarray(self.Y, dtype=float)
        n, m = len(self.labels), len(self.variables)
        if self.Z.shape != (n, m) or self.Y.shape != (n, m):
            raise ValueError(f"Z and Y must have shape ({n}, {m}), got {self.Z.shape} and {self.Y.shape}")
        if not (np.all(np.isfinite(self.Z)) and np.all(np.isfinite(self.Y))):
            raise ValueError("training tuples must be complete: NaN or infinite value found")
        for j, var in enumerate(self.variables):
            if var.discrete:
                bad = set(np.unique(np.concatenate([self.Z[:, j], self.Y[:, j]]))) - set(map(float, var.states))
                if bad:
                    raise ValueError(f"variable {var.name!r} takes {list(var.states)}, found {sorted(bad)}")

    def __len__(self) -> int:
        return len(self.labels)

    def subset(self, index: Sequence[int] | np.ndarray) -> "TupleSet":
        index = np.asarray(index, dtype=int)
        return TupleSet(self.variables, self.Z[index], self.Y[index], [self.labels[i] for i in index])

    @classmethod
    def from_segments(cls, variables: Sequence[Variable], values: np.ndarray, segments: np.ndarray,
                      labels: Sequence[str]) -> "TupleSet":
        """Tuples of one demonstration.

        Parameters
        ----------
        values : array, shape (n_samples, n_variables)
            The entity variables over time.
        segments : array of int, shape (n_segments, 2)
            First and last sample of each segment.
        labels : sequence of str, length n_segments
        """
        segments = np.asarray(segments, dtype=int)
        if len(segments) != len(labels):
            raise ValueError(f"{len(segments)} segments but {len(labels)} labels")
        values = np.asarray(values, dtype=float)
        return cls(list(variables), values[segments[:, 0]], values[segments[:, 1]], list(labels))

    @classmethod
    def concatenate(cls, sets: Sequence["TupleSet"]) -> "TupleSet":
        if not sets:
            raise ValueError("nothing to concatenate")
        names = [v.name for v in sets[0].variables]
        if any([v.name for v in s.variables] != names for s in sets):
            raise ValueError("tuple sets have different variables")
        return cls(sets[0].variables, np.vstack([s.Z for s in sets]), np.vstack([s.Y for s in sets]),
                   [lab for s in sets for lab in s.labels])
