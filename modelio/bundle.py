"""Files as bytes: what a worker process or another machine needs, packed into one plain mapping.

A campaign's workers get the model folder, scenario and graph files as their bytes, not as model
objects: they write them back out into a folder of their own and load them with the usual loaders,
which validate every field again there. A bundle is a plain ``dict`` of strings and bytes (no class
of ours), so any transport carries it and unpacking it runs no code.

``{"digest": sha256 of everything, "roots": {given path: key}, "files": {key/relative path: bytes}}``
"""
from __future__ import annotations

import hashlib
import os
import shutil
import tempfile
from pathlib import Path
from typing import Callable, Iterable

from modelio.files import atomic_write_bytes, default_mode


def read_tree(root: str | os.PathLike, keep: Callable[[str], bool] | None = None) -> dict[str, bytes]:
    """Every file under ``root`` (or ``root`` itself, if a file) by its path relative to ``root``
    (``/``-separated, sorted; a file's own name when ``root`` is a file); ``keep(relative path)``
    chooses some of them."""
    root = Path(root)
    if root.is_file():
        return {root.name: root.read_bytes()}
    if not root.is_dir():
        raise FileNotFoundError(f"{root}: no such file or folder")
    files = (p for p in sorted(root.rglob("*")) if p.is_file())
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in files
            if keep is None or keep(p.relative_to(root).as_posix())}


def write_tree(root: str | os.PathLike, files: dict[str, bytes]) -> None:
    """Write ``files`` (relative path -> bytes, as :func:`read_tree` gives) under ``root``, each
    atomically. A path that would leave ``root`` is refused."""
    root = Path(root)
    for rel, data in files.items():
        target = root / rel
        if Path(rel).is_absolute() or ".." in Path(rel).parts:
            raise ValueError(f"{rel!r}: a bundled path must stay inside its folder")
        atomic_write_bytes(target, data)


def pack(paths: Iterable[str | os.PathLike], keep: Callable[[str], bool] | None = None) -> dict:
    """One bundle of every given file or folder (each given path once, in the order given);
    ``keep(path relative to its folder)`` chooses a folder's files (all by default)."""
    roots: dict[str, str] = {}
    files: dict[str, bytes] = {}
    for path in paths:
        key = str(path)
        if key in roots:
            continue
        prefix = f"{len(roots)}"
        tree = read_tree(path, keep)
        roots[key] = prefix if Path(path).is_dir() else f"{prefix}/{next(iter(tree))}"
        files.update({f"{prefix}/{rel}": data for rel, data in tree.items()})
    return {"digest": pack_digest(files), "roots": roots, "files": files}


def unpack(bundle: dict, where: str | os.PathLike | None = None) -> dict[str, str]:
    """Write ``bundle`` out and return where each given path now is: into ``where`` if given, else
    once per machine into a folder named by its digest in the temporary folder (reused by every
    later call, until :func:`forget`). The files are checked against the digest first, so a bundle
    damaged on the way is refused, never loaded."""
    if pack_digest(bundle["files"]) != bundle["digest"]:
        raise ValueError("a bundle's files do not match its digest")
    if where is not None:
        write_tree(where, bundle["files"])
        return {given: str(Path(where) / key) for given, key in bundle["roots"].items()}
    home = _home()
    target = home / bundle["digest"]
    if not target.exists():
        home.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=".unpacking.", dir=home))
        os.chmod(tmp, default_mode(directory=True))
        try:
            write_tree(tmp, bundle["files"])
            tmp.rename(target)
        except OSError:
            if not target.exists():  # else another process won the race: its copy is the same bytes
                raise
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
    return {given: str(target / key) for given, key in bundle["roots"].items()}


def forget(bundle: dict) -> None:
    """Remove this machine's unpacked copy of ``bundle`` (if any)."""
    shutil.rmtree(_home() / bundle["digest"], ignore_errors=True)


def _home() -> Path:
    return Path(tempfile.gettempdir()) / f"skilligent-{os.getuid() if hasattr(os, 'getuid') else 'user'}" / "bundles"


def pack_digest(files: dict[str, bytes]) -> str:
    """The SHA-256 of a bundle's files: their names and contents, in name order."""
    digest = hashlib.sha256()
    for name in sorted(files):
        digest.update(name.encode() + b"\0" + hashlib.sha256(files[name]).digest())
    return digest.hexdigest()
