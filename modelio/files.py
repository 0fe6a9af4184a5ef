"""Atomic writes and safe reads of YAML/JSON mappings."""
from __future__ import annotations

import json
import os
import shutil
import tempfile
from pathlib import Path
from typing import Any, Callable

import yaml

from modelio.errors import ModelFileError
from modelio.fields import Fields

# libyaml's safe loader where PyYAML was built with it (its wheels are): the same documents and
# the same guarantee (plain data, no code run), parsed about ten times faster than in Python.
SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def default_mode(directory: bool = False) -> int:
    """The permissions a file (0666) or folder (0777) gets when created the usual way, under the
    process's umask; mkstemp and mkdtemp make theirs private (0600, 0700) instead."""
    umask = os.umask(0)
    os.umask(umask)
    return (0o777 if directory else 0o666) & ~umask


def atomic_write_text(path: str | os.PathLike, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` so that readers see either the old or the new file, never half."""
    atomic_write_bytes(path, text.encode("utf-8"))


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` so that readers see either the old or the new file, never half.

    The bytes go to a temporary file in the same folder, are flushed to disk, then renamed over the
    target (``os.replace`` is atomic on POSIX and Windows).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        os.fchmod(fd, default_mode())  # readable like any file the user writes, not mkstemp's 0600
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def replace_folder(out: str | os.PathLike, fill: Callable[[Path], None]) -> Path:
    """Write a folder whole or not at all: ``fill(tmp)`` writes into a sibling temporary folder,
    which then takes the place of ``out`` (an earlier folder there is replaced, none of its files
    left behind; an interruption leaves the earlier folder as it was). Returns ``out``."""
    final = Path(out)
    final.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{final.name}.", dir=final.parent))
    os.chmod(tmp, default_mode(directory=True))  # a folder like any other, not mkdtemp's private 0700
    try:
        fill(tmp)
        if final.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{final.name}.old.", dir=final.parent))
            old.rmdir()
            final.rename(old)
            tmp.rename(final)
            shutil.rmtree(old)
        else:
            tmp.rename(final)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return final


def write_mapping(path: str | os.PathLike, data: dict[str, Any]) -> None:
    """Atomically write a mapping as JSON (``.json``) or YAML (anything else)."""
    path = Path(path)
    if path.suffix.lower() == ".json":
        text = json.dumps(data, indent=2) + "\n"
    else:
        text = yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)
    atomic_write_text(path, text)


def read_mapping(path: str | os.PathLike) -> dict[str, Any]:
    """Read a YAML or JSON file that must hold a mapping; never executes anything in it."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ModelFileError(f"cannot read: {exc.strerror or exc}", str(path)) from exc
    try:
        data = json.loads(text) if path.suffix.lower() == ".json" else yaml.load(text, Loader=SAFE_LOADER)
    except (yaml.YAMLError, json.JSONDecodeError) as exc:
        raise ModelFileError(f"not valid {'JSON' if path.suffix.lower() == '.json' else 'YAML'}: {exc}", str(path)) from exc
    if not isinstance(data, dict):
        raise ModelFileError(f"expected a mapping at the top level, got {type(data).__name__}", str(path))
    return data


def read_fields(path: str | os.PathLike, expected_format: str) -> Fields:
    """Read a mapping file whose ``format`` must be ``expected_format``, as validated fields."""
    return Fields(read_mapping(path), str(path)).require_format(expected_format)
