"""Sensors as a real robot has them: noise, bias, dropouts and delay on top of the physics.

:class:`SensorModel` holds the parameters, :class:`NoisySensors` applies them to one world's
readings, tick by tick, from its own seeded stream (the same seed gives the same readings).

* Motion capture (entity positions, and the distances computed from them and the robot's own,
  exactly known, grasp point): Gaussian noise per axis, and occlusions: a marker that is hidden
  reads as missing (``None``; its distances NaN) for a few ticks.
* Contact: the fingers' normal force on the entity, read with noise, thresholded and debounced
  (a new state must hold for ``contact_debounce`` ticks); near the threshold it can still flicker.
* Weight: a wrist load cell: the vertical force the hand exerts divided by g (the arm's vertical
  acceleration is in it: a carried load reads heavy while the arm speeds up upwards), with white
  noise and a bias drawn once per episode.
* Latency: every reading is delivered ``latency`` ticks late.

Defaults (docs/design.md, "Sensor noise", gives the sources): 1 mm per axis and about 3 % of
ticks occluded for motion capture, 0.5 N contact threshold with 0.15 N noise, a load cell with
6 g noise and 10 g bias, no latency. ``SensorModel.perfect()`` is the noiseless world.
"""
from __future__ import annotations

from collections import deque
from dataclasses import asdict, dataclass, fields, replace
from typing import Mapping

import numpy as np

G = 9.81
SENSOR_STREAM = 9011  # seeds the readings' noise; no other stream draws from it


@dataclass(frozen=True)
class SensorModel:
    """Parameters of the robot's sensors (SI units; see the module docstring)."""

    position_std: float = 0.001  # m per axis, motion capture
    occlusion_rate: float = 0.008  # per tick and entity: probability that a marker becomes hidden
    occlusion_ticks: tuple[int, int] = (2, 6)  # how long it stays hidden (uniform, inclusive)
    contact_threshold: float = 0.5  # N of finger normal force
    contact_std: float = 0.15  # N
    contact_debounce: int = 2  # ticks a new contact state must persist
    weight_std: float = 0.006  # kg (0.06 N)
    weight_bias_std: float = 0.01  # kg, drawn once per episode and entity
    weight_acceleration: bool = True  # the load cell reads force / g (acceleration uncompensated)
    latency: int = 0  # ticks

    @classmethod
    def perfect(cls) -> "SensorModel":
        """The noiseless sensors: exact positions, the physics' contact and compensated load."""
        return cls(0.0, 0.0, (0, 0), 0.0, 0.0, 1, 0.0, 0.0, False, 0)

    @property
    def is_perfect(self) -> bool:
        return self == SensorModel.perfect()

    def scaled(self, noise: float = 1.0, dropout: float | None = None, latency: int | None = None) -> "SensorModel":
        """The model with every noise spread and bias times ``noise``; ``dropout`` the share of ticks
        a marker is hidden (the occlusion rate is set to give it); ``latency`` in ticks."""
        if noise < 0 or (dropout is not None and not 0.0 <= dropout < 1.0) or (latency is not None and latency < 0):
            raise ValueError(f"bad sensor scales: noise {noise}, dropout {dropout}, latency {latency}")
        out = replace(self, position_std=self.position_std * noise, contact_std=self.contact_std * noise,
                      weight_std=self.weight_std * noise, weight_bias_std=self.weight_bias_std * noise)
        if dropout is not None:
            # Perfect sensors have no occlusion length: take the default one.
            ticks = out.occlusion_ticks if out.occlusion_ticks[1] else SensorModel.occlusion_ticks
            # A hidden spell of mean length L starting with rate r per visible tick hides r L / (1 + r L).
            rate = dropout / (_mean_length(ticks) * (1.0 - dropout)) if dropout > 0 else 0.0
            out = replace(out, occlusion_rate=rate, occlusion_ticks=ticks)
        if latency is not None:
            out = replace(out, latency=int(latency))
        return out

    def dropout_share(self) -> float:
        """The long-run share of ticks a marker is hidden."""
        mean = _mean_length(self.occlusion_ticks)
        return self.occlusion_rate * mean / (1.0 + self.occlusion_rate * mean)

    def as_dict(self) -> dict:
        d = asdict(self)
        d["occlusion_ticks"] = list(self.occlusion_ticks)
        return d

    @classmethod
    def from_dict(cls, data: Mapping | None) -> "SensorModel":
        """From :meth:`as_dict`'s mapping (None: the perfect sensors, as recorded before noise
        existed); raises ValueError naming an unknown or bad key."""
        if data is None:
            return cls.perfect()
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ValueError(f"unknown sensor settings {unknown}; known: {sorted(known)}")
        values = {}
        for k, v in data.items():
            if k == "occlusion_ticks":
                lo, hi = (int(x) for x in v)
                if not 0 <= lo <= hi:
                    raise ValueError(f"occlusion_ticks must be [lo, hi] with 0 <= lo <= hi, got {v}")
                values[k] = (lo, hi)
            elif k == "weight_acceleration":
                values[k] = bool(v)
            elif k in ("contact_debounce", "latency"):
                values[k] = int(v)
                if values[k] < (1 if k == "contact_debounce" else 0):
                    raise ValueError(f"{k} out of range: {v}")
            else:
                values[k] = float(v)
                if not np.isfinite(values[k]) or values[k] < 0:
                    raise ValueError(f"{k} must be a non-negative number, got {v}")
        return cls(**{**asdict(cls()), **values})


def _mean_length(ticks: tuple[int, int]) -> float:
    """Mean length of an occlusion drawn uniformly from ``ticks`` (inclusive), ticks."""
    return 0.5 * (ticks[0] + ticks[1])


class NoisySensors:
    """One episode's sensors under ``model``, drawing from the stream ``(SENSOR_STREAM, *seed)``.

    Call :meth:`read` once per tick with the exact readings; it returns what the robot receives.
    """

    def __init__(self, model: SensorModel, entities, seed=()):
        self.model = model
        self.rng = np.random.default_rng([SENSOR_STREAM, *[int(s) for s in seed]])
        self.entities = list(entities)
        self.bias = {e: float(self.rng.normal(0.0, model.weight_bias_std)) if model.weight_bias_std > 0 else 0.0
                     for e in self.entities}
        self._hidden = {e: 0 for e in self.entities}  # ticks still to stay hidden
        self._contact = {e: 0 for e in self.entities}
        self._pending = {e: 0 for e in self.entities}  # ticks the raw contact has disagreed
        self._delay: deque = deque()

    def read(self, ee: np.ndarray, positions: Mapping[str, np.ndarray], finger_force: Mapping[str, float],
             load: Mapping[str, float], compensated: Mapping[str, float]) -> tuple[dict, dict]:
        """One tick.

        Parameters
        ----------
        ee : array, shape (3,)
            The grasp point (the robot's own kinematics: exact).
        positions : mapping entity -> array, shape (3,)
            Exact entity positions.
        finger_force : mapping entity -> float
            Mean normal force of the fingers on each entity over the tick, N.
        load, compensated : mapping entity -> float
            The load on the hand over the tick divided by g, and divided by g + a_z, kg.

        Returns
        -------
        entities : dict variable -> value
            ``<e>_distance`` (NaN while hidden), ``<e>_contact``, ``<e>_weight``.
        positions : dict entity -> array (3,) or None while hidden
        """
        m, rng = self.model, self.rng
        out, seen = {}, {}
        for e in self.entities:
            if self._hidden[e] > 0:
                self._hidden[e] -= 1
            elif m.occlusion_rate > 0 and rng.random() < m.occlusion_rate:
                self._hidden[e] = int(rng.integers(m.occlusion_ticks[0], m.occlusion_ticks[1] + 1))
            noise = rng.normal(0.0, m.position_std, 3) if m.position_std > 0 else np.zeros(3)
            if self._hidden[e] > 0:
                seen[e] = None
                out[f"{e}_distance"] = float("nan")
            else:
                seen[e] = np.asarray(positions[e], dtype=float) + noise
                out[f"{e}_distance"] = float(np.linalg.norm(np.asarray(ee, dtype=float) - seen[e]))
            force = finger_force.get(e, 0.0) + (rng.normal(0.0, m.contact_std) if m.contact_std > 0 else 0.0)
            raw = int(force > m.contact_threshold)
            self._pending[e] = self._pending[e] + 1 if raw != self._contact[e] else 0
            if self._pending[e] >= m.contact_debounce:
                self._contact[e], self._pending[e] = raw, 0
            out[f"{e}_contact"] = self._contact[e]
            weight = load[e] if m.weight_acceleration else compensated[e]
            out[f"{e}_weight"] = float(weight + self.bias[e] + (rng.normal(0.0, m.weight_std) if m.weight_std > 0 else 0.0))
        self._delay.append((out, seen))
        if len(self._delay) > m.latency:
            return self._delay.popleft()
        return self._delay[0]
