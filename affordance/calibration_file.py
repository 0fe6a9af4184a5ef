"""The calibration file: the monotone map of :mod:`affordance.calibration`, readable and editable.

Layout (``format: skilligent.calibration/1``)::

    format: skilligent.calibration/1
    method: isotonic
    fitted_on: {pairs: 2140, folds: 5}     # out-of-fold (predicted, met) pairs of the demos
    knots: [0.0, 0.0012, 0.35, 0.81, 1.0]  # predicted probability, increasing, within [0, 1]
    values: [0.0, 0.0, 0.3, 0.62, 0.9]     # calibrated probability there, non-decreasing, within [0, 1]

Between knots the map is linear; outside them, the end values. Loading checks every field and
names the file and the field of the first problem.
"""
from __future__ import annotations

import os
from typing import Any

import numpy as np

from affordance.calibration import ProbabilityCalibration
from modelio import Fields, read_mapping, write_mapping

FORMAT = "skilligent.calibration/1"
KEYS = ("format", "method", "fitted_on", "knots", "values")


def calibration_to_dict(cal: ProbabilityCalibration) -> dict[str, Any]:
    return {"format": FORMAT, "method": "isotonic", "fitted_on": {"pairs": int(cal.pairs_), "folds": int(cal.folds_)},
            "knots": [float(x) for x in cal.knots_], "values": [float(x) for x in cal.values_]}


def calibration_from_dict(data: Any, path: str | None = None) -> ProbabilityCalibration:
    top = Fields(data, path).only(KEYS).require_format(FORMAT)
    top.string("method", choices=("isotonic",))
    fitted = top.sub("fitted_on").only(("pairs", "folds"))
    knots, values = top.array("knots", (None,)), top.array("values", (None,))
    if len(knots) < 2:
        raise top.error("expected at least two knots", "knots")
    if len(values) != len(knots):
        raise top.error(f"expected {len(knots)} values, one per knot, got {len(values)}", "values")
    for key, arr in (("knots", knots), ("values", values)):
        if np.any(arr < 0) or np.any(arr > 1):
            raise top.error("expected probabilities within [0, 1]", key)
    if np.any(np.diff(knots) <= 0):
        raise top.error("expected strictly increasing knots", "knots")
    if np.any(np.diff(values) < 0):
        raise top.error("expected non-decreasing values (the map keeps the probabilities' order)", "values")
    cal = ProbabilityCalibration()
    cal.knots_, cal.values_ = knots, values
    cal.pairs_, cal.folds_ = fitted.integer("pairs", minimum=0), fitted.integer("folds", minimum=1)
    return cal


def save_calibration(path: str | os.PathLike, cal: ProbabilityCalibration) -> None:
    """Write a calibration file atomically (YAML, or JSON for a ``.json`` path)."""
    write_mapping(path, calibration_to_dict(cal))


def load_calibration(path: str | os.PathLike) -> ProbabilityCalibration:
    """Read and validate a calibration file; errors name the file and the field."""
    return calibration_from_dict(read_mapping(path), str(path))
