"""Why an option was or was not chosen at one tick: its answer per variable, with the evidence.

An option's action probability mhat is the product of one answer per entity variable
(:class:`affordance.inference.AffordanceEvaluator`), so the variables whose answers are small say
why it is small: a distance outside the option's learned interval, a contact the effect has already
made, a missing reading priced by the precondition prior. ``skilligent run --explain T`` prints,
at the first decision tick at or after T, the option running or started, the demonstrated
successors of the option executed last and the most motivated options, each with the answers
below ``LOW`` and the readings they were given (None: missing).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np

LOW = 0.9  # an answer below this is listed: the variables that keep an option from being afforded
TOP = 3  # the most motivated options listed beside the running one and the successors


@dataclass
class OptionAnswer:
    option: str
    why: str  # "running", "successor" or "motivated"
    mhat: float
    m: float
    low: list[tuple[str, float, object]]  # (variable, answer, reading), smallest answer first


@dataclass
class Explanation:
    t: float
    active: str | None  # the option executed last, MVP's source
    events: str
    options: list[OptionAnswer] = field(default_factory=list)

    def lines(self) -> list[str]:
        """The explanation as text, one line per option and one per low answer."""
        out = [f"{self.t:6.2f} s  last executed {self.active or '-'}" + (f"; {self.events}" if self.events else "")]
        for o in self.options:
            out.append(f"    {o.option:14s} {o.why:9s} mhat {o.mhat:.3g}  m {o.m:.3g}"
                       + ("" if o.low else f"  (every answer >= {LOW})"))
            for name, p, reading in o.low:
                shown = "missing" if reading is None else f"{float(reading):.4g}"
                out.append(f"        {name:38s} {p:.3g}  (reading {shown})")
        return out


def explain_tick(t: float, names: Sequence[str], P: np.ndarray, mhat: np.ndarray, m: np.ndarray,
                 variables: Sequence[str], evidence: Mapping[str, object], running: int | None,
                 active: str | None, successors: Sequence[int], events: str = "") -> Explanation:
    """The answers of one tick's options of interest.

    Parameters
    ----------
    names : sequence of str, length n_options
    P : array, shape (n_options, n_variables)
        The per-variable answers (:meth:`AffordanceEvaluator.variable_probabilities`).
    mhat, m : arrays, shape (n_options,)
    variables : sequence of str, length n_variables
    evidence : mapping variable -> reading (None: missing)
    running : row of the option running or started this tick, or None
    active : the option executed last, or None
    successors : rows of ``active``'s demonstrated successors
    """
    rows: dict[int, str] = {}
    if running is not None:
        rows[int(running)] = "running"
    for r in successors:
        rows.setdefault(int(r), "successor")
    for r in np.argsort(-np.asarray(m), kind="stable")[:TOP]:
        rows.setdefault(int(r), "motivated")
    out = Explanation(t, active, events)
    for r, why in rows.items():
        low = sorted(((variables[j], float(P[r, j]), evidence.get(variables[j])) for j in range(len(variables))
                      if P[r, j] < LOW), key=lambda x: x[1])
        out.options.append(OptionAnswer(names[r], why, float(mhat[r]), float(m[r]), low))
    return out
