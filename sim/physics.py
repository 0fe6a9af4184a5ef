"""The world's physics settings: what demonstrations record and models carry, so that learning and
evaluation run the same physics (the keywords of :class:`sim.world.TeaWorld`)."""
from __future__ import annotations

from typing import Any, Mapping

from modelio import Fields

PHYSICS_DEFAULTS = {"coupled_fingers": False, "box_finger_pads": False}


def physics_settings(data: Mapping[str, Any] | None) -> dict:
    """Physics settings with the defaults filled in; an unknown name or a non-boolean is an error."""
    data = dict(data or {})
    unknown = sorted(set(data) - set(PHYSICS_DEFAULTS))
    if unknown:
        raise ValueError(f"unknown physics setting(s) {unknown}; known: {sorted(PHYSICS_DEFAULTS)}")
    bad = [k for k, v in data.items() if not isinstance(v, bool)]
    if bad:
        raise ValueError(f"physics setting {bad[0]!r} must be true or false, got {data[bad[0]]!r}")
    return {**PHYSICS_DEFAULTS, **data}


def read_physics(fields: Fields, key: str = "world") -> dict:
    """The physics settings under ``key`` of a loaded file (the defaults if absent); a bad one is
    a :class:`modelio.ModelFileError` naming the file and the field."""
    if not fields.has(key):
        return physics_settings(None)
    data = fields.raw(key)
    if not isinstance(data, dict):
        raise fields.error("expected a mapping of physics settings", key)
    try:
        return physics_settings(data)
    except ValueError as exc:
        raise fields.error(str(exc), key) from None
