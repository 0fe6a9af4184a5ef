"""A monotone map that makes the action probability P(effect | Z, a) say how often the effect occurs.

Each cluster's network gives its own effect a high probability, also where sibling clusters of
the same primitive start from the same configuration and only one of their effects can happen, so
the raw probabilities of 0.7-0.9 are met less often than they say (docs/design.md, "The calibration map").
One isotonic map over all options, fitted to predictions the affordances make on recordings they
were not learned from, corrects that without changing their order: a probability that was higher
stays at least as high.

The map is piecewise linear between knots (scikit-learn's ``IsotonicRegression`` predicts the same
way), so it is a short list of numbers a person can read in the model folder's
``calibration.yaml`` (:mod:`affordance.calibration_file`).
"""
from __future__ import annotations

import numpy as np


class ProbabilityCalibration:
    """Isotonic calibration of probabilities, fitted to (predicted, met) pairs.

    Parameters
    ----------
    min_pairs : int
        Fewer pairs than this leave the map the identity (nothing to learn a correction from).

    Attributes
    ----------
    knots_ : ndarray, shape (n_knots,)
        Predicted probabilities at the map's knots, increasing, within [0, 1].
    values_ : ndarray, shape (n_knots,)
        The calibrated probability at each knot, non-decreasing, within [0, 1].
    pairs_ : int
        How many (predicted, met) pairs the map was fitted to.
    folds_ : int
        Into how many folds those pairs' predictions were split (1 unless the caller says, as
        :func:`affordance.quality.fitted_calibration` does).
    """

    def __init__(self, min_pairs: int = 20):
        self.min_pairs = min_pairs

    def fit(self, predicted: np.ndarray, met: np.ndarray, folds: int = 1) -> "ProbabilityCalibration":
        """Fit the map.

        Parameters
        ----------
        predicted : array, shape (n_pairs,)
            Probabilities in [0, 1].
        met : array, shape (n_pairs,)
            1 where the predicted event happened, 0 where not.
        folds : int
            Into how many folds the predictions were split (recorded, not used).
        """
        from sklearn.isotonic import IsotonicRegression

        p = np.asarray(predicted, dtype=float).ravel()
        y = np.asarray(met, dtype=float).ravel()
        if p.shape != y.shape:
            raise ValueError(f"predicted and met differ in length: {len(p)} and {len(y)}")
        if not (np.all(np.isfinite(p)) and np.all((p >= 0) & (p <= 1))):
            raise ValueError("predicted probabilities must be finite and within [0, 1]")
        self.pairs_, self.folds_ = int(len(p)), int(folds)
        if len(p) < self.min_pairs or len(np.unique(y)) < 2:
            self.knots_, self.values_ = np.array([0.0, 1.0]), np.array([0.0, 1.0])
            return self
        iso = IsotonicRegression(y_min=0.0, y_max=1.0, out_of_bounds="clip").fit(p, y)
        self.knots_ = np.asarray(iso.X_thresholds_, dtype=float)
        self.values_ = np.asarray(iso.y_thresholds_, dtype=float)
        return self

    def transform(self, p: np.ndarray) -> np.ndarray:
        """Calibrated probabilities, same shape as ``p``; outside the knots, the end values."""
        return np.interp(np.asarray(p, dtype=float), self.knots_, self.values_)

    @property
    def identity(self) -> bool:
        return bool(np.array_equal(self.knots_, self.values_))


def recording_folds(recording: np.ndarray, folds: int = 5) -> np.ndarray:
    """The fold of each tuple, shape (n_tuples,), from its recording's index ``recording`` (n_tuples,):
    consecutive recordings together, ``folds`` blocks (fewer if there are fewer recordings).

    Recordings made one after another tend to share a scene (the teacher sets it up once and
    demonstrates a few times), so consecutive blocks keep a scene out of the fold it would leak into,
    as far as the recordings' order tells; nothing else about them is read."""
    ids, rank = np.unique(np.asarray(recording), return_inverse=True)
    k = max(1, min(folds, len(ids)))
    return rank * k // max(len(ids), 1)
