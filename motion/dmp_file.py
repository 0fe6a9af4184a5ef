"""DMP files: YAML a person can read and edit, validated on load, round trip exact.

Layout (``format: skilligent.dmp/1``)::

    format: skilligent.dmp/1
    name: approach_teabag          # optional label
    dimensions: [j1, j2, ...]      # optional names of the n_dims coordinates
    parameters: {n_basis, stiffness, damping, alpha, fit_method, regularization, goal_scaling, alpha_goal}
    learned: {tau, start, goal, extent, centers, widths, weights}
    segment: {...}                 # optional provenance: demo id, sample range, times

Floats are written with Python's shortest round-trip repr, so load(save(dmp)) is bit-exact.
"""
from __future__ import annotations

import os
from typing import Any

import numpy as np

from modelio import Fields, ModelFileError, read_mapping, write_mapping
from motion.dmp import DMP, FIT_METHODS, GOAL_SCALINGS

FORMAT = "skilligent.dmp/1"


def dmp_to_dict(dmp: DMP, name: str | None = None, dimensions: list[str] | None = None,
                segment: dict[str, Any] | None = None) -> dict[str, Any]:
    """Plain mapping of a fitted DMP (lists and Python scalars only)."""
    data = primitive_head(FORMAT, dmp, name, dimensions)
    data["parameters"].update(alpha=float(dmp.alpha), fit_method=dmp.fit_method,
                              regularization=optional_float(dmp.regularization), goal_scaling=dmp.goal_scaling,
                              alpha_goal=optional_float(dmp.alpha_goal))
    data["learned"] = {
        "tau": float(dmp.tau_),
        "start": dmp.start_.tolist(),
        "goal": dmp.goal_.tolist(),
        "extent": float(dmp.extent_),
        "centers": dmp.centers_.tolist(),
        "widths": dmp.widths_.tolist(),
        "weights": dmp.weights_.tolist(),
    }
    if segment is not None:
        data["segment"] = segment
    return data


def dmp_from_dict(data: Any, path: str | None = None, prefix: str = "") -> tuple[DMP, dict[str, Any]]:
    """Rebuild a DMP from :func:`dmp_to_dict` output; returns the DMP and its metadata.

    Raises
    ------
    ModelFileError
        Naming ``path`` and the field, for anything missing, mistyped or inconsistent.
    """
    top = Fields(data, path, prefix).require_format(FORMAT)
    p = top.sub("parameters")
    alpha_goal = None if p.raw("alpha_goal", None) is None else p.number("alpha_goal", positive=True)
    dmp = DMP(**read_shared_parameters(p), alpha=p.number("alpha", positive=True),
              fit_method=p.string("fit_method", choices=FIT_METHODS),
              goal_scaling=p.string("goal_scaling", choices=GOAL_SCALINGS), alpha_goal=alpha_goal)
    learned = top.sub("learned")
    dmp.weights_ = weights = read_weights(learned)
    n_dims, nb = weights.shape
    if dmp.goal_scaling == "upright" and n_dims != 3:
        raise p.error(f"'upright' is for paths in x y z, the weights have {n_dims} dimensions", "goal_scaling")
    dmp.centers_ = learned.array("centers", (nb,))
    dmp.widths_ = learned.array("widths", (nb,))
    if np.any(dmp.widths_ <= 0):
        raise learned.error("widths must be positive", "widths")
    dmp.start_ = learned.array("start", (n_dims,))
    dmp.goal_ = learned.array("goal", (n_dims,))
    dmp.tau_ = learned.number("tau", positive=True)
    dmp.extent_ = learned.number("extent", nonnegative=True)
    dmp.damping_ = dmp._damping()
    dmp.n_dims_, dmp.n_basis_ = n_dims, nb
    return dmp, read_meta(top, n_dims)


def read_meta(top: Fields, n_dims: int) -> dict[str, Any]:
    """The optional ``name``, ``dimensions`` and ``segment`` of a primitive file, validated."""
    meta: dict[str, Any] = {"name": top.string("name") if top.has("name") else None}
    if top.has("dimensions"):
        dims = top.raw("dimensions")
        if not (isinstance(dims, list) and len(dims) == n_dims and all(isinstance(d, str) for d in dims)):
            raise top.error(f"expected a list of {n_dims} names", "dimensions")
        meta["dimensions"] = dims
    if top.has("segment"):
        if not isinstance(top.raw("segment"), dict):
            raise top.error("expected a mapping", "segment")
        meta["segment"] = top.raw("segment")
    return meta


def read_shared_parameters(p: Fields) -> dict[str, Any]:
    """The parameters both kinds of primitive have, validated."""
    return {"n_basis": None if p.raw("n_basis", None) is None else p.integer("n_basis", minimum=2),
            "stiffness": p.number("stiffness", positive=True),
            "damping": None if p.raw("damping", None) is None else p.number("damping", positive=True),
            "regularization": (None if p.raw("regularization", None) is None
                               else p.number("regularization", nonnegative=True))}


def read_weights(learned: Fields) -> np.ndarray:
    """The weights, shape (n_dims, n_basis), at least one dimension and two basis functions."""
    weights = learned.array("weights", (None, None))
    if weights.shape[0] < 1 or weights.shape[1] < 2:
        raise learned.error(f"needs at least 1 dimension and 2 basis functions, got shape {weights.shape}", "weights")
    return weights


def optional_float(value: Any) -> float | None:
    return None if value is None else float(value)


def primitive_head(fmt: str, dmp: Any, name: str | None, dimensions: list[str] | None) -> dict[str, Any]:
    """The head of a primitive file (discrete or rhythmic): its format, the optional name and
    dimension names, and the parameters both kinds have (n_basis, stiffness, damping)."""
    dmp._check_fitted()
    data: dict[str, Any] = {"format": fmt}
    if name is not None:
        data["name"] = str(name)
    if dimensions is not None:
        data["dimensions"] = [str(d) for d in dimensions]
    data["parameters"] = {"n_basis": dmp.n_basis, "stiffness": float(dmp.stiffness),
                          "damping": optional_float(dmp.damping)}
    return data


def save_dmp(path: str | os.PathLike, dmp: DMP, **meta: Any) -> None:
    """Write a DMP atomically to a YAML (or ``.json``) file; ``meta`` as in :func:`dmp_to_dict`."""
    write_mapping(path, dmp_to_dict(dmp, **meta))


def load_dmp(path: str | os.PathLike) -> DMP:
    """Read a DMP file; raises :class:`modelio.ModelFileError` naming the file and field."""
    return load_dmp_with_meta(path)[0]


def load_dmp_with_meta(path: str | os.PathLike) -> tuple[DMP, dict[str, Any]]:
    """Read a DMP file and its metadata (name, dimensions, segment)."""
    return dmp_from_dict(read_mapping(path), str(path))


__all__ = ["FORMAT", "dmp_to_dict", "dmp_from_dict", "save_dmp", "load_dmp", "load_dmp_with_meta", "ModelFileError"]
