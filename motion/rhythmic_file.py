"""Rhythmic DMP files: YAML a person can read and edit, validated on load, round trip exact.

Layout (``format: skilligent.rhythmic_dmp/1``)::

    format: skilligent.rhythmic_dmp/1
    name: stir                     # optional label
    dimensions: [x, y, z]          # optional names of the n_dims coordinates
    parameters: {n_basis, stiffness, damping, regularization}
    learned: {period, duration, anchor, start, start_velocity, harmonics, centers, width, weights}
    segment: {...}                 # optional provenance

The period is stored (tau = period / 2 pi follows). Floats are written with Python's shortest
round-trip repr, so load(save(dmp)) is bit-exact.
"""
from __future__ import annotations

import os
from typing import Any

import numpy as np

from modelio import Fields, ModelFileError, read_mapping, write_mapping
from motion.dmp import DMP
from motion.dmp_file import (dmp_from_dict, dmp_to_dict, optional_float, primitive_head, read_meta,
                            read_shared_parameters, read_weights)
from motion.rhythmic import RhythmicDMP

FORMAT = "skilligent.rhythmic_dmp/1"


def rhythmic_to_dict(dmp: RhythmicDMP, name: str | None = None, dimensions: list[str] | None = None,
                     segment: dict[str, Any] | None = None) -> dict[str, Any]:
    """Plain mapping of a fitted rhythmic DMP (lists and Python scalars only)."""
    data = primitive_head(FORMAT, dmp, name, dimensions)
    data["parameters"]["regularization"] = optional_float(dmp.regularization)
    data["learned"] = {
        "period": float(dmp.period_),
        "duration": float(dmp.duration_),
        "anchor": dmp.anchor_.tolist(),
        "start": dmp.start_.tolist(),
        "start_velocity": dmp.start_velocity_.tolist(),
        "harmonics": int(dmp.harmonics_),
        "centers": dmp.centers_.tolist(),
        "width": float(dmp.width_),
        "weights": dmp.weights_.tolist(),
    }
    if segment is not None:
        data["segment"] = segment
    return data


def rhythmic_from_dict(data: Any, path: str | None = None) -> tuple[RhythmicDMP, dict[str, Any]]:
    """Rebuild a rhythmic DMP from :func:`rhythmic_to_dict` output; returns it and its metadata.

    Raises
    ------
    ModelFileError
        Naming ``path`` and the field, for anything missing, mistyped or inconsistent.
    """
    top = Fields(data, path).require_format(FORMAT)
    p = top.sub("parameters")
    dmp = RhythmicDMP(**read_shared_parameters(p))
    learned = top.sub("learned")
    dmp.weights_ = weights = read_weights(learned)
    n_dims, nb = weights.shape
    dmp.centers_ = learned.array("centers", (nb,))
    dmp.width_ = learned.number("width", positive=True)
    dmp.period_ = learned.number("period", positive=True)
    dmp.tau_ = dmp.period_ / (2 * np.pi)
    dmp.duration_ = learned.number("duration", positive=True)
    dmp.anchor_ = learned.array("anchor", (n_dims,))
    dmp.start_ = learned.array("start", (n_dims,))
    dmp.start_velocity_ = learned.array("start_velocity", (n_dims,))
    dmp.harmonics_ = learned.integer("harmonics", minimum=1)
    dmp.damping_ = dmp._damping()
    dmp.n_dims_, dmp.n_basis_ = n_dims, nb
    return dmp, read_meta(top, n_dims)


def save_rhythmic_dmp(path: str | os.PathLike, dmp: RhythmicDMP, **meta: Any) -> None:
    """Write a rhythmic DMP atomically to a YAML (or ``.json``) file."""
    write_mapping(path, rhythmic_to_dict(dmp, **meta))


def load_rhythmic_dmp(path: str | os.PathLike) -> RhythmicDMP:
    """Read a rhythmic DMP file; raises :class:`modelio.ModelFileError` naming the file and field."""
    return rhythmic_from_dict(read_mapping(path), str(path))[0]


def primitive_to_dict(dmp: DMP | RhythmicDMP, **meta: Any) -> dict[str, Any]:
    """The file mapping of either kind of primitive."""
    return rhythmic_to_dict(dmp, **meta) if isinstance(dmp, RhythmicDMP) else dmp_to_dict(dmp, **meta)


def load_primitive_with_meta(path: str | os.PathLike) -> tuple[DMP | RhythmicDMP, dict[str, Any]]:
    """Read a discrete or rhythmic primitive file, by its ``format``, and its metadata."""
    data = read_mapping(path)
    if isinstance(data, dict) and data.get("format") == FORMAT:
        return rhythmic_from_dict(data, str(path))
    return dmp_from_dict(data, str(path))


__all__ = ["FORMAT", "rhythmic_to_dict", "rhythmic_from_dict", "save_rhythmic_dmp", "load_rhythmic_dmp",
           "primitive_to_dict", "load_primitive_with_meta", "ModelFileError"]
