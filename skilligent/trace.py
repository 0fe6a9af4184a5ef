"""What an episode of skill inference did, tick by tick, and its CSV file."""
from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from modelio import atomic_write_text


@dataclass
class Trace:
    """What one episode did, tick by tick.

    Attributes
    ----------
    names : list of str
        Option ids, ``affordance/primitive`` (columns of ``mhat`` and ``m``).
    t : list of float
    running : list of str
        Option of the running skill at each tick ("" when idle).
    primitive : list of str
    events : list of str
        What happened at each tick ("" for nothing): ``start``, ``preempt``, ``complete``, ``done``
        and the person's interventions.
    mhat, m : lists of arrays, shape (n_options,)
    explanations : list of skilligent.explain.Explanation
        The ticks asked to be explained (``Agent(explain_at=...)``, ``skilligent run --explain``).
    """

    names: list[str]
    t: list[float] = field(default_factory=list)
    running: list[str] = field(default_factory=list)
    primitive: list[str] = field(default_factory=list)
    events: list[str] = field(default_factory=list)
    mhat: list[np.ndarray] = field(default_factory=list)
    m: list[np.ndarray] = field(default_factory=list)
    explanations: list = field(default_factory=list)

    def skills(self) -> list[tuple[float, str, str]]:
        """(time, option, primitive) of every skill started, in order."""
        return [(t, a, p) for t, a, p, e in zip(self.t, self.running, self.primitive, self.events)
                if any(tag.startswith(("start ", "preempt ")) for tag in e.split("; "))]

    def to_csv(self, path: str | Path) -> None:
        """One row per tick: t, running option, primitive, events, then mhat and m per option."""
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["t", "running", "primitive", "events"] + [f"mhat_{n}" for n in self.names]
                   + [f"m_{n}" for n in self.names])
        for k in range(len(self.t)):
            w.writerow([f"{self.t[k]:.2f}", self.running[k], self.primitive[k], self.events[k]]
                       + [f"{v:.6g}" for v in self.mhat[k]] + [f"{v:.6g}" for v in self.m[k]])
        atomic_write_text(path, buf.getvalue())
