"""Typed, validated access to the fields of a loaded mapping.

``Fields(data, path)`` wraps one mapping; every getter either returns a value of the promised type
and shape or raises :class:`ModelFileError` naming the file and the dotted field.
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from modelio.errors import ModelFileError


class Fields:
    """Validated view of a mapping read from ``path``; ``prefix`` is the dotted path to it."""

    def __init__(self, data: Any, path: str | None = None, prefix: str = ""):
        self.path = path
        self.prefix = prefix
        if not isinstance(data, dict):
            raise self.error("expected a mapping", None)
        self.data = data

    def _name(self, key: str | None) -> str | None:
        if key is None:
            return self.prefix or None
        return f"{self.prefix}.{key}" if self.prefix else key

    def error(self, message: str, key: str | None) -> ModelFileError:
        return ModelFileError(message, self.path, self._name(key))

    def require_format(self, expected: str) -> "Fields":
        """Check the ``format`` field names ``expected`` (the file's kind and version)."""
        if self.string("format") != expected:
            raise self.error(f"expected {expected!r}, got {self.raw('format')!r}", "format")
        return self

    def only(self, known: tuple[str, ...]) -> "Fields":
        """Refuse a key not in ``known``: a typo (``unavailable_sensor:``) must not read as if the
        key were absent."""
        unknown = sorted(map(str, set(self.data) - set(known)))
        if unknown:
            raise self.error(f"unknown key (known: {', '.join(known)})", unknown[0])
        return self

    def has(self, key: str) -> bool:
        return key in self.data

    def raw(self, key: str, default: Any = ...) -> Any:
        if key not in self.data:
            if default is ...:
                raise self.error("missing", key)
            return default
        return self.data[key]

    def sub(self, key: str) -> "Fields":
        value = self.raw(key)
        if not isinstance(value, dict):
            self._bad(key, "a mapping")
        return Fields(value, self.path, self._name(key))

    def _bad(self, key: str, what: str):
        raise self.error(f"expected {what}, got {type(self.raw(key)).__name__} {self.raw(key)!r:.60}", key)

    def string(self, key: str, default: Any = ..., choices: tuple[str, ...] | None = None) -> str:
        value = self.raw(key, default)
        if not isinstance(value, str):
            self._bad(key, "a string")
        if choices is not None and value not in choices:
            raise self.error(f"must be one of {list(choices)}, got {value!r}", key)
        return value

    def number(self, key: str, default: Any = ..., positive: bool = False, nonnegative: bool = False) -> float:
        value = self.raw(key, default)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self._bad(key, "a number")
        value = float(value)
        if not math.isfinite(value):
            raise self.error(f"must be finite, got {value}", key)
        if positive and value <= 0:
            raise self.error(f"must be positive, got {value}", key)
        if nonnegative and value < 0:
            raise self.error(f"must not be negative, got {value}", key)
        return value

    def boolean(self, key: str, default: Any = ...) -> bool:
        value = self.raw(key, default)
        if not isinstance(value, bool):
            self._bad(key, "true or false")
        return value

    def integer(self, key: str, default: Any = ..., minimum: int | None = None) -> int:
        value = self.raw(key, default)
        if isinstance(value, bool) or not isinstance(value, int):
            self._bad(key, "an integer")
        if minimum is not None and value < minimum:
            raise self.error(f"must be at least {minimum}, got {value}", key)
        return int(value)

    def array(self, key: str, shape: tuple[int | None, ...] | None = None, default: Any = ...) -> np.ndarray:
        """A finite float array; ``None`` in ``shape`` leaves that axis free."""
        value = self.raw(key, default)
        if _holds_bool(value):  # numpy would read true as 1.0: a silent cast
            raise self.error("expected a (nested) list of numbers, got true/false in it", key)
        try:
            arr = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise self.error("expected a (nested) list of numbers", key) from None
        if shape is not None:
            if arr.ndim != len(shape) or any(s is not None and s != a for s, a in zip(shape, arr.shape)):
                want = "x".join("n" if s is None else str(s) for s in shape)
                raise self.error(f"expected shape {want}, got {'x'.join(map(str, arr.shape)) or 'scalar'}", key)
        if not np.all(np.isfinite(arr)):
            raise self.error("contains a non-finite value", key)
        return arr


def _holds_bool(value: Any) -> bool:
    """Whether a value, or anything in its nested lists, is a boolean."""
    if isinstance(value, (bool, np.bool_)):
        return True
    return isinstance(value, (list, tuple)) and any(_holds_bool(v) for v in value)
