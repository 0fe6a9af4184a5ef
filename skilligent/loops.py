"""A robot going round in circles: the same cycle of completed skills, again and again.

A failed step that nothing in the models recovers (a kettle set down where no next step is
afforded, a teabag out of reach) sends the robot round the same few skills until the time limit:
approach, descend, close on nothing, approach again. That is no progress, and a robot that sees it
should try another way, and stop and say so when there is none, rather than go on (rule
``break_loops``, :class:`skilligent.agent.Agent`).
"""
from __future__ import annotations

from typing import Sequence

CYCLES = 3  # the same cycle this many times in a row, nobody intervening in between, is a loop


def repeating_cycle(completed: Sequence[str], times: int = CYCLES) -> tuple[str, ...] | None:
    """The shortest cycle the end of ``completed`` (option ids, oldest first) repeats ``times``
    times in a row, or None. ``("a", "b", "a", "b", "a", "b")`` ends in ``("a", "b")`` three times;
    a task that does each step once, or fetches the teabag a second time, repeats nothing three times."""
    if times < 2:
        raise ValueError(f"times must be at least 2, got {times}")
    n = len(completed)
    for length in range(1, n // times + 1):
        tail = list(completed[n - times * length:])
        block = tail[:length]
        if tail == block * times:
            return tuple(block)
    return None
