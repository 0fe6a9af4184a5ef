"""The order in which a demonstration handles the task's entities, read from its contact sensor.

Two demonstrations that serve the teabag before the water and the water before the teabag touch
the teabag and the kettle in opposite orders; a corrected approach or a pause changes nothing of
that. The motion library is told these groups (:meth:`motion.library.MotionLibrary.fit`,
``groups``), because the cost of aligning velocity profiles, its own test for another order, also
separates demos with a corrected approach from smooth ones (docs/design.md, "Kinds from the
order the entities are touched"). Only recorded readings are used: the contact columns of the
demo files.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from motion.kinds import MIN_KIND  # the fewest demos of one order that the library makes a kind


def contact_columns(demo) -> list[str]:
    """The demo's discrete contact columns of entities (``<entity>_contact``)."""
    return [c["name"] for c in demo.columns
            if c.get("entity") and c.get("kind") == "discrete" and c["name"] == f"{c['entity']}_contact"]


def touch_order(demo) -> tuple[str, ...]:
    """The entities the demo touches, in the order of the median time of their contact readings.

    A median, not the first reading: a contact that flickers on for a tick at the threshold
    moves it by that tick's weight alone. Missing readings (NaN) are no contact.
    """
    times = {}
    for name in contact_columns(demo):
        on = np.asarray(demo.column(name), dtype=float) > 0.5  # NaN compares False: missing is no contact
        if on.any():
            times[name[: -len("_contact")]] = float(np.median(np.asarray(demo.t)[on]))
    return tuple(sorted(times, key=times.__getitem__))


def order_groups(demos: Sequence) -> np.ndarray | None:
    """Each demo's group by :func:`touch_order`, shape (n_demos,): groups numbered by their first
    demo, -1 for an order fewer than ``MIN_KIND`` demos share. One order seen is one group: the
    demos are one kind. None when no order has that many demos (the library's own search decides),
    or when the demos record no contact at all."""
    orders = [touch_order(d) for d in demos]
    counts = {o: orders.count(o) for o in orders}
    kept = [o for o in dict.fromkeys(orders) if counts[o] >= MIN_KIND and o]
    if not kept:
        return None
    return np.array([kept.index(o) if o in kept else -1 for o in orders])
