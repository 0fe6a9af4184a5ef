"""The rhythmic DMP: period, mean cycle, reproduction, modulation and its file."""
import numpy as np
import pytest

from modelio import ModelFileError
from motion.rhythmic import RhythmicDMP, estimate_period
from motion.rhythmic_file import load_rhythmic_dmp, save_rhythmic_dmp

T = 0.8


def cycle(t):
    return np.stack([np.sin(2 * np.pi * t / T) + 0.3 * np.sin(4 * np.pi * t / T + 0.5),
                     0.5 * np.cos(2 * np.pi * t / T) + 2.0], axis=1)


def test_learns_the_period_and_reproduces_the_cycle_for_many_periods():
    t = np.arange(0, 6, 0.01)
    dmp = RhythmicDMP().fit(t, cycle(t))
    assert abs(dmp.period_ - T) < 1e-5
    assert dmp.harmonics_ == 2  # BIC finds the two harmonics the data have
    tt, xx, _ = dmp.rollout(0.001, 20.0)  # 25 periods: a wrong period would drift in phase
    assert np.abs(xx - cycle(tt)).max() < 0.01 * np.ptp(cycle(tt), axis=0).max()


def test_noisy_cycles_average_out():
    t = np.arange(0, 6, 0.01)
    X = cycle(t) + np.random.default_rng(0).normal(0, 0.02, (len(t), 2))
    dmp = RhythmicDMP().fit(t, X)
    tt, xx, _ = dmp.rollout(0.001, 8.0)
    assert np.abs(xx[1000:] - cycle(tt[1000:])).max() < 0.02


def test_anchor_amplitude_and_tempo_modulate_the_cycle():
    t = np.arange(0, 6, 0.01)
    dmp = RhythmicDMP().fit(t, cycle(t))
    tt, xx, _ = dmp.rollout(0.001, 8.0, anchor=[1.0, 3.0], amplitude=2.0)
    steady = (tt >= 2.0) & (tt < 2.0 + 7 * T)  # whole periods
    assert np.allclose(xx[steady].mean(axis=0), [1.0, 3.0], atol=0.02)
    assert np.allclose(np.ptp(xx[steady], axis=0), 2 * np.ptp(cycle(tt[steady]), axis=0), rtol=0.02)
    # It starts on the modulated cycle: the first period is the cycle moved and scaled already.
    modulated = np.array([1.0, 3.0]) + 2.0 * (cycle(tt) - dmp.anchor_)
    assert np.abs(xx[tt < T] - modulated[tt < T]).max() < 0.03 * np.ptp(modulated, axis=0).max()
    tt, xx, _ = dmp.rollout(0.001, 8.0, tau=2 * dmp.tau_)  # half the tempo: twice the period
    assert abs(estimate_period(tt[2000:], xx[2000:]) - 2 * T) < 1e-3


def test_a_stir_is_learned_from_the_simulator_recording():
    from sim.stirring import record_stirring

    r = record_stirring(1, strokes=8)
    a, b = r.boundaries
    dmp = RhythmicDMP().fit(r.t[a:b], r.pose[a:b, :3])
    # The strokes vary by +-15 %: the learned period is their average.
    assert abs(dmp.period_ - (r.t[b] - r.t[a]) / r.strokes) < 0.05 * dmp.period_


def test_round_trip_is_exact_and_bad_files_name_the_field(tmp_path):
    t = np.arange(0, 6, 0.01)
    dmp = RhythmicDMP().fit(t, cycle(t))
    path = tmp_path / "stir.yaml"
    save_rhythmic_dmp(path, dmp, name="stir", dimensions=["x", "y"])
    again = load_rhythmic_dmp(path)
    a, b = dmp.rollout(0.01, 3.0)[1], again.rollout(0.01, 3.0)[1]
    assert np.array_equal(a, b)
    path.write_text(path.read_text().replace("period: ", "period: -"))
    with pytest.raises(ModelFileError, match=r"stir\.yaml.*period"):
        load_rhythmic_dmp(path)


def test_too_short_a_demonstration_is_a_clear_error():
    t = np.arange(0, 0.5, 0.01)
    with pytest.raises(ValueError, match="cycle|oscillation"):
        RhythmicDMP().fit(t, cycle(t))
