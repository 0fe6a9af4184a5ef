"""The demonstration file format (docs/data-format.md): one CSV and one YAML manifest per demo.

``demo_000.csv`` has a header naming every column with its unit, e.g. ``q1 [rad]``, and one row
per 25 Hz sample. ``demo_000.yaml`` says what the columns are (name, kind, unit), the rate, the
placement and the seed. Ground truth (segment labels, task predicates) goes to
``truth/demo_000.yaml``, for evaluation only. Researchers can bring their own demos in this format.
"""
from __future__ import annotations

import csv
import hashlib
import io
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from modelio import Fields, ModelFileError, atomic_write_text, read_fields, read_mapping, write_mapping
from sim.noise import SensorModel
from sim.physics import read_physics

FORMAT = "skilligent.demo/1"
JOINTS = [f"q{k}" for k in range(1, 8)]
ROBOT_COLUMNS = (
    [("t", "s")] + [(q, "rad") for q in JOINTS] + [("gripper", "m"), ("gripper_command", "m")]
    + [(f"ee_{a}", "m") for a in "xyz"] + [(f"ee_q{a}", "1") for a in "xyzw"]
)


@dataclass
class Demo:
    """One recorded demonstration.

    Attributes
    ----------
    id : str
    data : array, shape (n_samples, n_columns)
    columns : list of dict
        ``name``, ``unit`` and ``kind`` ("continuous" or "discrete" with ``states``) per column.
    meta : dict
        Rate, placement, seed and anything else the recorder knew.
    """

    id: str
    data: np.ndarray
    columns: list[dict]
    meta: dict = field(default_factory=dict)

    def column(self, name: str) -> np.ndarray:
        names = self.names
        if name not in names:
            raise KeyError(f"demo {self.id!r} has no column {name!r}")
        return self.data[:, names.index(name)]

    def block(self, names: list[str]) -> np.ndarray:
        idx = [self.names.index(n) for n in names]
        return self.data[:, idx]

    @property
    def names(self) -> list[str]:
        return [c["name"] for c in self.columns]

    @property
    def t(self) -> np.ndarray:
        return self.column("t")

    @property
    def entity_columns(self) -> list[dict]:
        return [c for c in self.columns if c.get("entity")]


def _csv_text(demo: Demo) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow([f"{c['name']} [{c['unit']}]" for c in demo.columns])
    for row in demo.data:
        writer.writerow([repr(float(v)) for v in row])
    return buf.getvalue()


def save_demo(folder: str | os.PathLike, demo: Demo, truth: dict | None = None) -> Path:
    """Write ``<id>.csv`` and ``<id>.yaml`` (and ``truth/<id>.yaml``) atomically; returns the manifest."""
    folder = Path(folder)
    text = _csv_text(demo)
    atomic_write_text(folder / f"{demo.id}.csv", text)
    manifest = {
        "format": FORMAT,
        "id": demo.id,
        "csv": f"{demo.id}.csv",
        "sha256": hashlib.sha256(text.encode()).hexdigest(),
        "n_samples": int(len(demo.data)),
        "columns": demo.columns,
        **demo.meta,
    }
    write_mapping(folder / f"{demo.id}.yaml", manifest)
    if truth is not None:
        write_mapping(folder / "truth" / f"{demo.id}.yaml", truth)
    return folder / f"{demo.id}.yaml"


def load_demo(manifest_path: str | os.PathLike) -> Demo:
    """Read one demo; any problem is an error naming the file, and the row and column for CSV data."""
    manifest_path = Path(manifest_path)
    top = read_fields(manifest_path, FORMAT)
    columns = top.raw("columns")
    if not isinstance(columns, list) or not columns:
        raise top.error("expected a list of columns", "columns")
    for k, c in enumerate(columns):
        f = Fields(c, str(manifest_path), f"columns[{k}]")
        f.string("name")
        f.string("unit")
        kind = f.string("kind", default="continuous", choices=("continuous", "discrete"))
        if kind == "discrete":
            f.array("states", (None,))
    names = [c["name"] for c in columns]
    if len(set(names)) != len(names):
        raise top.error("column names must be unique", "columns")
    if "t" not in names:
        raise top.error("needs a time column 't'", "columns")
    csv_path = manifest_path.parent / top.string("csv")
    try:
        text = csv_path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ModelFileError(f"cannot read: {exc.strerror or exc}", str(csv_path)) from exc
    if top.has("sha256") and hashlib.sha256(text.encode()).hexdigest() != top.string("sha256"):
        raise ModelFileError("content does not match the manifest's sha256 (edited or truncated)", str(csv_path))
    rows = list(csv.reader(io.StringIO(text)))
    header = [f"{c['name']} [{c['unit']}]" for c in columns]
    if not rows or rows[0] != header:
        got = rows[0] if rows else []
        bad = next((k for k, (a, b) in enumerate(zip(got, header)) if a != b), min(len(got), len(header)))
        raise ModelFileError(f"header column {bad + 1} should be {header[bad] if bad < len(header) else '(none)'!r}, "
                             f"got {got[bad] if bad < len(got) else '(missing)'!r}", str(csv_path), "row 1")
    data = np.empty((len(rows) - 1, len(columns)))
    for r, row in enumerate(rows[1:], start=2):
        if len(row) != len(columns):
            raise ModelFileError(f"has {len(row)} values, expected {len(columns)}", str(csv_path), f"row {r}")
        for k, value in enumerate(row):
            try:
                data[r - 2, k] = float(value)
            except ValueError:
                raise ModelFileError(f"column {header[k]!r}: not a number: {value!r}", str(csv_path), f"row {r}") from None
            if not np.isfinite(data[r - 2, k]):
                raise ModelFileError(f"column {header[k]!r}: missing or infinite value", str(csv_path), f"row {r}")
    for k, c in enumerate(columns):
        if c.get("kind") == "discrete":
            bad = np.flatnonzero(~np.isin(data[:, k], c["states"]))
            if len(bad):
                raise ModelFileError(f"column {header[k]!r}: {data[bad[0], k]} is not one of {c['states']}",
                                     str(csv_path), f"row {bad[0] + 2}")
    if top.has("n_samples") and top.integer("n_samples") != len(data):
        raise top.error(f"says {top.raw('n_samples')} samples, the CSV has {len(data)}", "n_samples")
    t = data[:, names.index("t")]
    if len(t) > 1 and np.any(np.diff(t) <= 0):
        r = int(np.flatnonzero(np.diff(t) <= 0)[0]) + 3
        raise ModelFileError("column 't [s]': time does not increase", str(csv_path), f"row {r}")
    meta = {k: v for k, v in top.data.items() if k not in ("format", "id", "csv", "sha256", "n_samples", "columns")}
    if "world" in meta:
        meta["world"] = read_physics(top)
    if "sensors" in meta:
        try:
            meta["sensors"] = SensorModel.from_dict(meta["sensors"]).as_dict()
        except (TypeError, ValueError) as err:
            raise top.error(str(err), "sensors") from None
    return Demo(top.string("id"), data, columns, meta)


def load_demo_folder(folder: str | os.PathLike) -> list[Demo]:
    """Every demo in a folder (``*.yaml`` manifests beside their CSVs), sorted by id."""
    folder = Path(folder)
    manifests = sorted(p for p in folder.glob("*.yaml") if p.name != "index.yaml")
    if not manifests:
        raise ModelFileError("no demo manifests (*.yaml) found", str(folder))
    return [load_demo(m) for m in manifests]


def load_truth(folder: str | os.PathLike, demo_id: str) -> dict[str, Any]:
    """Ground truth of a demo, for evaluation only."""
    return read_mapping(Path(folder) / "truth" / f"{demo_id}.yaml")
