"""A recording of a rhythmic task phase for the motion layer's tests and benchmarks: the arm
reaches into the cup, stirs back and forth as a person does, and withdraws.

Nothing here is learned from; it is data with marked phases (reach, stir, withdraw) against which
segmentation is scored. The strokes vary like a person's: each stroke's period, amplitude and
direction is drawn around the recording's own, the stir's centre wanders, and the hand may pause
before it starts. Recorded from the physics at ``RATE_HZ``: the arm's measured joint positions and
the grasp point's pose.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sim.placements import make_placements
from sim.world import DOWN, HOME_Q, PHYSICS_HZ, SAMPLE_HZ, TeaWorld

RATE_HZ = 125  # every second physics step
STIR_DEPTH = 0.07  # grasp point above the table inside the cup, metres


@dataclass
class StirringRecording:
    """One recording.

    Attributes
    ----------
    t : array, shape (n_samples,)
        Seconds from the start.
    q : array, shape (n_samples, 7)
        Measured arm joint positions, radians.
    pose : array, shape (n_samples, 7)
        Measured grasp-point pose: position (metres) and orientation quaternion (x, y, z, w).
    boundaries : array of int, shape (2,)
        Samples where the stir begins and where the withdrawal begins (the marked phases).
    strokes : int
        Back-and-forth strokes (each a forth and a back).
    """

    t: np.ndarray
    q: np.ndarray
    pose: np.ndarray
    boundaries: np.ndarray
    strokes: int


def _min_jerk(u: np.ndarray) -> np.ndarray:
    # The time law of sim.paths.min_jerk written in another order: kept, because the recordings
    # (and the figures measured on them) are bit for bit these; with that helper's rounding the
    # five benchmark recordings segment differently (docs/results.md, "A rhythmic phase").
    u = np.clip(u, 0.0, 1.0)
    return u**3 * (10.0 - 15.0 * u + 6.0 * u**2)


def stirring_path(rng: np.random.Generator, centre: np.ndarray, home: np.ndarray,
                  strokes: int) -> tuple[np.ndarray, int, int]:
    """Grasp-point targets at the command rate (25 Hz), shape (n, 3), and the samples where the
    stir begins and where the withdrawal begins."""
    dt = 1.0 / SAMPLE_HZ
    period = rng.uniform(0.9, 1.4)  # a person's stir: about one stroke a second
    amplitude = rng.uniform(0.015, 0.025)
    heading = rng.uniform(0.0, np.pi)
    reach = int(rng.uniform(1.6, 2.4) / dt)
    pieces = [home + (centre - home) * _min_jerk(np.arange(reach) / reach)[:, None]]
    pieces.append(np.repeat(centre[None], int(rng.uniform(0.0, 0.3) / dt) + 1, axis=0))
    stir_begin = sum(len(x) for x in pieces)
    # Each stroke has its own period, amplitude and direction around the person's, and the centre
    # wanders; all are interpolated across a stroke so the hand moves smoothly. The stir swells in
    # over the first half stroke and dies out over the last, so it starts and ends at rest.
    periods = period * rng.uniform(0.85, 1.15, strokes)
    knots = np.concatenate([[0.0], np.cumsum(periods)])
    amplitudes = amplitude * rng.uniform(0.8, 1.2, strokes + 1)
    headings = heading + rng.normal(0.0, 0.12, strokes + 1)
    steps = np.column_stack([rng.normal(0.0, 0.0015, (strokes + 1, 2)), np.zeros(strokes + 1)])
    steps[0] = 0.0
    centres = centre + np.cumsum(steps, axis=0)
    tt = np.arange(1, int(knots[-1] / dt) + 1) * dt
    phase = 2 * np.pi * np.interp(tt, knots, np.arange(strokes + 1))
    A = np.interp(tt, knots, amplitudes)
    h = np.interp(tt, knots, headings)
    c = np.column_stack([np.interp(tt, knots, centres[:, j]) for j in range(3)])
    half = periods[0] / 2, periods[-1] / 2
    envelope = _min_jerk(tt / half[0]) * _min_jerk((knots[-1] - tt) / half[1])
    offset = (envelope * A * np.sin(phase))[:, None] * np.column_stack([np.cos(h), np.sin(h), np.zeros_like(h)])
    pieces.append(c + offset)
    stir_end = sum(len(x) for x in pieces)
    here = pieces[-1][-1]
    back = int(rng.uniform(1.6, 2.4) / dt)
    # The recording stops as the hand arrives home (a trimmed demonstration).
    pieces.append(here + (home - here) * _min_jerk(np.arange(1, back + 1) / back)[:, None])
    return np.vstack(pieces), stir_begin, stir_end


def record_stirring(seed: int, strokes: int | None = None, position_std: float = 0.0) -> StirringRecording:
    """Run the stirring task in the simulator and record the arm's joints and grasp-point pose at
    ``RATE_HZ``.

    Parameters
    ----------
    seed : int
        Draws the cup's placement and the person-like variation; the same seed gives the same
        recording.
    strokes : int, optional
        Back-and-forth strokes; drawn in [12, 20] by default.
    position_std : float
        Gaussian noise per axis on the recorded grasp-point position, metres (a motion-capture
        marker's, e.g. ``sim.noise.SensorModel().position_std``, 1 mm); 0 records the physics' own.
    """
    rng = np.random.default_rng([seed, 7])
    strokes = int(rng.integers(12, 21)) if strokes is None else int(strokes)
    placement = make_placements(1, seed)[0]
    decimate = PHYSICS_HZ // RATE_HZ
    with TeaWorld(placement) as world:
        home, _ = world.fk(HOME_Q)
        centre = np.array([*placement.cup, STIR_DEPTH])
        path, begin, end = stirring_path(rng, centre, home, strokes)
        samples: list[np.ndarray] = []
        count = [0]

        def record(w: TeaWorld) -> None:
            count[0] += 1
            if count[0] % decimate == 0:
                pos, orn = w.grasp_pose()
                samples.append(np.concatenate([w.joint_positions(), pos, orn]))

        # Settle in the IK's own posture for the start before recording: a person starts at rest.
        q = world.ik(path[0], DOWN)
        for _ in range(SAMPLE_HZ):
            world.command(q)
            world.step()
        world.step_hooks.append(record)
        for target in path:
            q = world.ik(target, DOWN)
            world.command(q)
            world.step()
    data = np.array(samples)
    if position_std > 0:
        data[:, 7:10] += np.random.default_rng([seed, 8]).normal(0.0, position_std, (len(data), 3))
    per_sample = PHYSICS_HZ // SAMPLE_HZ // decimate
    t = np.arange(len(data)) / RATE_HZ
    return StirringRecording(t, data[:, :7], data[:, 7:], np.array([begin, end]) * per_sample, strokes)
