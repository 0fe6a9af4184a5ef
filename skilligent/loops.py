"""A robot going round in circles: the same skills completed again and again, nothing new between.

A failed step that nothing in the models recovers (a kettle set down where no next step is
afforded, a teabag out of reach) sends the robot round the same few skills until the time limit:
approach, descend, close on nothing, approach again; or take hold of the kettle, pour the empty
kettle, set it down, take hold of it again. That is no progress, and a robot that sees it should
try another way, and stop and say so when there is none, rather than go on (rule
``break_loops``, :class:`skilligent.agent.Agent`).

The rounds are told by their primitives, not their options: a round may go through other sibling
options of the same primitives (another effect cluster of the same grasp) or skip one of them, and
is still no progress.
"""
from __future__ import annotations

from typing import Sequence

ROUNDS = 3  # a primitive completed this many times with nothing new between, nobody intervening, is a loop


def stalled_rounds(completed: Sequence[str], times: int = ROUNDS) -> tuple[str, ...] | None:
    """The loop the end of ``completed`` closes, or None.

    Parameters
    ----------
    completed : sequence of str
        The primitives completed since the last intervention, oldest first.
    times : int
        How many completions of the last primitive make a loop.

    Returns
    -------
    tuple of str or None
        When the last primitive has just completed for the ``times``-th time and every primitive
        completed since the first of those completions had been completed by then (the rounds
        between brought nothing new): the primitives of those rounds in the order they first came.
        ``abcabcabc`` closes the loop ``(a, b, c)``, and so does ``abcbcabc``, where one round skips
        ``a``; a task that does each step once, or fetches the teabag a second time, closes none.
    """
    if times < 2:
        raise ValueError(f"times must be at least 2, got {times}")
    if not completed:
        return None
    at = [i for i, p in enumerate(completed) if p == completed[-1]]
    if len(at) < times:
        return None
    first = at[-times]
    rounds = completed[first + 1:]
    if not set(rounds) <= set(completed[:first + 1]):
        return None
    return tuple(dict.fromkeys(rounds))
