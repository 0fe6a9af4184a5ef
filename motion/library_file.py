"""Motion library folders: ``library.yaml`` plus one DMP file per primitive.

``library.yaml`` (``format: skilligent.motion-library/1``)::

    format: skilligent.motion-library/1
    dimensions: [j1, ..., j7]            # optional
    representative: 0                    # demo the primitives were learned from
    whole_ramps: [7]                     # optional: channels whose ramps no boundary splits
    ramp_bounds: true                    # optional: those ramps also start and end segments
    path_dimensions: [ee_x, ee_y, ee_z]  # optional: names of the paths' coordinates
    primitives:
      - {name: m00, file: primitives/m00.yaml, path: primitives/m00.path.yaml}   # path optional
    kinds:                               # optional: the kinds of demonstration (labelling "kinds"),
      - [m00, m01, ...]                  #   each its primitives in order; absent: labelling "align"
    demos:                               # optional: how every demo was segmented and labelled
      - {id: demo_000, segments: [[0, 31], ...], labels: [m00, ...]}
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from modelio import Fields, ModelFileError, read_fields, write_mapping
from motion.library import MotionLibrary, Primitive
from motion.rhythmic_file import load_primitive_with_meta, primitive_to_dict

FORMAT = "skilligent.motion-library/1"


def save_library(folder: str | os.PathLike, library: MotionLibrary, dimensions: Sequence[str] | None = None,
                 demo_ids: Sequence[str] | None = None, path_dimensions: Sequence[str] | None = None) -> Path:
    """Write a fitted library into ``folder`` (atomically, file by file); returns the manifest path."""
    folder = Path(folder)
    entries = []
    for prim in library.primitives_:
        rel = f"primitives/{prim.name}.yaml"
        write_mapping(folder / rel, primitive_to_dict(prim.dmp, name=prim.name,
                                                      dimensions=list(dimensions) if dimensions else None,
                                                      segment=prim.source))
        entry = {"name": prim.name, "file": rel}
        if prim.path is not None:
            entry["path"] = f"primitives/{prim.name}.path.yaml"
            write_mapping(folder / entry["path"], primitive_to_dict(
                prim.path, name=prim.name, dimensions=list(path_dimensions) if path_dimensions else None,
                segment=prim.source))
        entries.append(entry)
    data: dict[str, Any] = {"format": FORMAT}
    if dimensions is not None:
        data["dimensions"] = list(dimensions)
    if path_dimensions is not None and any(p.path is not None for p in library.primitives_):
        data["path_dimensions"] = list(path_dimensions)
    data["representative"] = int(library.representative_)
    if len(library.whole_ramps):
        data["whole_ramps"] = [int(c) for c in library.whole_ramps]
        if library.ramp_bounds:
            data["ramp_bounds"] = True
    data["primitives"] = entries
    if library.labelling == "kinds":
        data["kinds"] = [[library.primitives_[p].name for p in seq] for seq in library.kinds_]
    if hasattr(library, "labels_"):
        ids = list(demo_ids) if demo_ids is not None else [f"demo_{k:03d}" for k in range(len(library.labels_))]
        data["demos"] = [
            {"id": ids[k], "segments": library.segments_[k].tolist(), "labels": library.segment_names(k)}
            for k in range(len(library.labels_))
        ]
    manifest = folder / "library.yaml"
    write_mapping(manifest, data)
    return manifest


def load_library(folder: str | os.PathLike) -> MotionLibrary:
    """Read a library folder; errors name the file and the field."""
    folder = Path(folder)
    manifest = folder / "library.yaml"
    top = read_fields(manifest, FORMAT)
    entries = top.raw("primitives")
    if not isinstance(entries, list) or not entries:
        raise top.error("expected a non-empty list", "primitives")
    # A file without kinds was written with the aligned labelling (one template of every primitive).
    lib = MotionLibrary(labelling="kinds" if top.has("kinds") else "align")
    if top.has("whole_ramps"):
        ramps = top.raw("whole_ramps")
        if not isinstance(ramps, list) or any(not isinstance(c, int) or isinstance(c, bool) or c < 0 for c in ramps):
            raise top.error("expected a list of channel indices (non-negative integers)", "whole_ramps")
        lib.whole_ramps = ramps
    lib.ramp_bounds = top.boolean("ramp_bounds", default=False)
    lib.primitives_ = []
    seen = set()
    for k, entry in enumerate(entries):
        f = Fields(entry, str(manifest), f"primitives[{k}]")
        name, rel = f.string("name"), f.string("file")
        if name in seen:
            raise f.error(f"duplicate primitive name {name!r}", "name")
        seen.add(name)
        dmp, meta = load_primitive_with_meta(folder / rel)
        path = load_primitive_with_meta(folder / f.string("path"))[0] if f.has("path") else None
        lib.primitives_.append(Primitive(name, dmp, meta.get("segment", {}), path))
    dims = {p.dmp.n_dims_ for p in lib.primitives_}
    if len(dims) != 1:
        raise ModelFileError(f"primitives differ in dimension: {sorted(dims)}", str(manifest), "primitives")
    path_dims = {p.path.n_dims_ for p in lib.primitives_ if p.path is not None}
    if len(path_dims) > 1:
        raise ModelFileError(f"primitive paths differ in dimension: {sorted(path_dims)}", str(manifest), "primitives")
    n_dims = next(iter(dims))
    if any(c >= n_dims for c in lib.whole_ramps):
        raise top.error(f"channel indices must be below the primitives' {n_dims} dimensions", "whole_ramps")
    lib.representative_ = top.integer("representative", minimum=0)
    names = [p.name for p in lib.primitives_]
    if top.has("kinds"):
        kinds = top.raw("kinds")
        if (not isinstance(kinds, list) or not kinds
                or any(not isinstance(seq, list) or not seq or any(n not in names for n in seq) for seq in kinds)):
            raise top.error(f"expected a non-empty list of non-empty lists of primitive names ({names})", "kinds")
        lib.kinds_ = [[names.index(n) for n in seq] for seq in kinds]
    if top.has("demos"):
        lib.segments_, lib.labels_ = [], []
        for k, demo in enumerate(top.raw("demos") or []):
            f = Fields(demo, str(manifest), f"demos[{k}]")
            labels = f.raw("labels")
            if not isinstance(labels, list) or any(lab not in names for lab in labels):
                raise f.error(f"labels must name primitives of this library ({names})", "labels")
            segs = f.array("segments", (len(labels), 2))
            # Sample indices: whole, not negative, in order (a float cast to int would pass for one).
            if (np.any(segs != np.round(segs)) or np.any(segs < 0) or np.any(segs >= 2**31)
                    or np.any(segs[:, 1] < segs[:, 0])):
                raise f.error("expected pairs of sample indices (whole numbers from 0, first <= last)", "segments")
            segs = segs.astype(int)
            lib.segments_.append(segs)
            lib.labels_.append([names.index(lab) for lab in labels])
    return lib
