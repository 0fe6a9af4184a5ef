"""Entity variables by name and kind, and the evidence a query brings.

A variable is ``continuous`` (a distance, in its own unit) or ``discrete`` (contact, weight level,
with named states). The names come from the data (the simulator's files), never from a list here.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Mapping, Sequence

import numpy as np

KINDS = ("continuous", "discrete")


@dataclass(frozen=True)
class Variable:
    """One entity variable.

    Attributes
    ----------
    name : str
    kind : {"continuous", "discrete"}
    states : tuple of int
        Discrete only: the values it takes (e.g. ``(0, 1)`` for contact).
    noise : float
        Continuous: the sensor's noise standard deviation (same unit as the variable).
        Discrete: the sensor's error rate, the probability that a reading is wrong.
    state_noise : tuple of float
        Discrete only, optional: the error rate in each state (as ``states``), where the sensor
        is wrong more often in some (a load cell reading the light teabag held); empty: ``noise``
        in every state.
    effect : bool
        Whether its change is part of an effect pattern (eq. 11). A variable that is not (a
        relation between two entities) is context: pre- and postcondition only.
    """

    name: str
    kind: str
    states: tuple[int, ...] = field(default=())
    noise: float = 0.0
    effect: bool = True
    state_noise: tuple[float, ...] = field(default=())

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"variable {self.name!r}: kind must be one of {KINDS}, got {self.kind!r}")
        if self.kind == "discrete" and len(self.states) < 2:
            raise ValueError(f"variable {self.name!r}: a discrete variable needs at least two states")
        if self.kind == "continuous" and self.states:
            raise ValueError(f"variable {self.name!r}: a continuous variable has no states")
        if not (math.isfinite(self.noise) and self.noise >= 0):
            raise ValueError(f"variable {self.name!r}: noise must be finite and non-negative")
        if self.kind == "discrete" and self.noise >= 1.0 - 1.0 / len(self.states):
            raise ValueError(f"variable {self.name!r}: an error rate of {self.noise} carries no information")
        if self.state_noise:
            if self.kind != "discrete" or len(self.state_noise) != len(self.states):
                raise ValueError(f"variable {self.name!r}: state_noise needs one error rate per state of a "
                                 f"discrete variable, got {len(self.state_noise)}")
            for rate in self.state_noise:
                if not (math.isfinite(rate) and 0.0 <= rate < 1.0 - 1.0 / len(self.states)):
                    raise ValueError(f"variable {self.name!r}: a state's error rate must lie in "
                                     f"[0, {1.0 - 1.0 / len(self.states):g}), got {rate}")

    @property
    def error_rates(self) -> tuple[float, ...]:
        """Discrete: the error rate in each state (``state_noise``, or ``noise`` in all)."""
        return tuple(self.state_noise) or (float(self.noise),) * len(self.states)

    @property
    def discrete(self) -> bool:
        return self.kind == "discrete"

    def state_index(self, value: Any) -> int:
        """Index of a discrete value among ``states``; a clear error for anything else."""
        if isinstance(value, (bool, np.bool_)):
            value = int(value)
        if isinstance(value, (float, np.floating)) and float(value).is_integer():
            value = int(value)
        if not isinstance(value, (int, np.integer)) or int(value) not in self.states:
            raise ValueError(f"variable {self.name!r} takes one of {list(self.states)}, got {value!r}")
        return self.states.index(int(value))


def is_missing(value: Any) -> bool:
    """None and NaN mean 'not observed'."""
    return value is None or (isinstance(value, (float, np.floating)) and math.isnan(value))


def parse_evidence(variables: Sequence[Variable], evidence: Mapping[str, Any],
                   index: Mapping[str, int] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Evidence as arrays: values (state indices for discrete variables) and an observed mask.

    Parameters
    ----------
    variables : sequence of Variable
    evidence : mapping name -> value
        ``None`` or NaN, or leaving a name out, means missing.
    index : mapping name -> position in ``variables``, optional
        Precomputed by a caller that parses evidence at every tick.

    Returns
    -------
    values : array of float, shape (n_variables,)
        The observed value, or the state index for discrete ones; 0 where missing.
    observed : array of bool, shape (n_variables,)

    Raises
    ------
    ValueError
        For a name no variable has, or a value of the wrong kind.
    """
    if index is None:
        index = {v.name: k for k, v in enumerate(variables)}
    if not index.keys() >= evidence.keys():
        unknown = [n for n in evidence if n not in index]
        raise ValueError(f"unknown variable(s) {unknown}; known: {[v.name for v in variables]}")
    values = np.zeros(len(variables))
    observed = np.zeros(len(variables), dtype=bool)
    for name, value in evidence.items():
        k = index[name]
        if is_missing(value):
            continue
        var = variables[k]
        if var.kind == "discrete":
            values[k] = var.state_index(value)
        else:
            if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
                raise ValueError(f"variable {name!r} is continuous, got {value!r}")
            if not math.isfinite(value):
                raise ValueError(f"variable {name!r}: infinite value {value!r}")
            values[k] = value
        observed[k] = True
    return values, observed
