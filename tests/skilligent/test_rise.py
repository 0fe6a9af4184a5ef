"""Rise first: where an open hand below a skill's line of approach goes before the skill."""
import numpy as np

from skilligent.running_skill import RISE_MIN, rise_point

# The approach to the teabag as demonstrated: from 40 cm up, 29 cm to the side, down to 4 cm.
START, GOAL = np.array([0.46, 0.0, 0.40]), np.array([0.46, -0.29, 0.04])


def test_a_hand_beside_the_goal_and_low_rises_until_the_goal_lies_at_the_demonstrated_angle():
    ee, point = np.array([0.46, -0.29, 0.06]), np.array([0.44, -0.19, 0.04])
    up = rise_point(START, GOAL, ee, point)
    across = np.linalg.norm(point[:2] - ee[:2])
    assert np.allclose(up[:2], ee[:2])  # straight up
    assert np.isclose((up[2] - point[2]) / across, 0.36 / 0.29)  # the demonstrated slope


def test_no_rise_from_the_demonstrated_start_nor_above_the_line():
    assert rise_point(START, GOAL, START, GOAL) is None
    assert rise_point(START, GOAL, np.array([0.46, -0.1, 0.35]), GOAL) is None


def test_the_rise_is_capped_at_the_demonstrated_height_and_left_out_when_small():
    far = rise_point(START, GOAL, np.array([0.0, 0.5, 0.05]), GOAL)
    assert np.isclose(far[2], GOAL[2] + 0.36)
    near = np.array([GOAL[0], GOAL[1] + 0.5 * RISE_MIN, GOAL[2]])  # a few mm beside: under RISE_MIN
    assert rise_point(START, GOAL, near, GOAL) is None


def test_a_demonstration_that_did_not_come_down_asks_for_no_rise():
    lift_start, lift_goal = np.array([0.4, 0.0, 0.02]), np.array([0.4, 0.0, 0.15])
    assert rise_point(lift_start, lift_goal, np.array([0.3, 0.0, 0.02]), lift_goal) is None
