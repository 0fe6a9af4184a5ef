import numpy as np
import pytest

from motion.goal_frames import choose_goal_frame


def test_the_frame_in_which_the_ends_agree_wins():
    rng = np.random.default_rng(0)
    cup = rng.uniform(-0.3, 0.3, (20, 3))
    start = rng.uniform(-0.3, 0.3, (20, 3))
    ends = cup + [0.0, 0.0, 0.08] + rng.normal(0, 0.002, (20, 3))
    g = choose_goal_frame(ends, {"world": np.zeros_like(ends), "start": start, "cup": cup})
    assert g.frame == "cup"
    assert np.allclose(g.offset, [0, 0, 0.08], atol=0.003)
    assert g.spread < 0.005 < min(g.spreads["world"], g.spreads["start"])
    assert np.allclose(g.goal(np.array([1.0, 2.0, 3.0])), [1.0, 2.0, 3.0] + g.offset)


def test_a_relative_move_is_in_the_start_frame_and_outliers_do_not_pull():
    rng = np.random.default_rng(1)
    start = rng.uniform(-0.3, 0.3, (21, 3))
    ends = start + [0.0, 0.0, 0.1]
    ends[0] += 0.5  # one mislabelled instance
    g = choose_goal_frame(ends, {"world": np.zeros_like(ends), "start": start})
    assert g.frame == "start" and np.allclose(g.offset, [0, 0, 0.1])


def test_bad_input_is_refused():
    with pytest.raises(ValueError):
        choose_goal_frame(np.zeros((3, 2)), {"world": np.zeros((3, 2))})
    with pytest.raises(ValueError):
        choose_goal_frame(np.zeros((3, 3)), {})
