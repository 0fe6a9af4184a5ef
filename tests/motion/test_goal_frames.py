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


def test_a_few_instances_keep_the_frame_of_their_motion_unless_they_tell_the_frames_apart():
    # Three deliveries to a palm that stood within a millimetre of the same place: alone they
    # favour a goal fixed in the room, but the palm barely moved across them, so they cannot tell
    # the two frames apart and the primitive's frame (the palm) stands.
    rng = np.random.default_rng(2)
    ends = np.array([0.70, 0.08, 0.36]) + rng.normal(0, 0.0002, (3, 3))
    hand = ends - [0.0, 0.0, 0.13] + rng.normal(0, 0.001, (3, 3))
    origins = {"world": np.zeros_like(ends), "start": rng.uniform(-0.3, 0.3, (3, 3)), "hand": hand}
    alone = choose_goal_frame(ends, origins)
    assert alone.frame == "world"
    for spread in (0.002, 0.0001):  # fitting it as well as the primitive's sample, or not
        kept = choose_goal_frame(ends, origins, prior=("hand", spread))
        assert kept.frame == "hand" and np.allclose(kept.offset, [0, 0, 0.13], atol=0.003)
        assert kept.spreads == alone.spreads
    # Palms 10 cm apart with the ends fixed in the room do tell them apart; a prior that is no
    # candidate here (its entity moved) is ignored.
    far = {**origins, "hand": hand + rng.uniform(-0.05, 0.05, (3, 3))}
    assert choose_goal_frame(ends, far, prior=("hand", 0.002)).frame == "world"
    assert choose_goal_frame(ends, origins, prior=("kettle", 1.0)).frame == "world"
    # Between frames that move with the task the instances' own choice stands: the start fits
    # these ends worse than the palm, whatever the primitive chose.
    moving = {"start": ends - [0.0, 0.0, 0.05] + rng.normal(0, 0.003, (3, 3)), "hand": hand}
    assert choose_goal_frame(ends, moving, prior=("start", 0.01)).frame == "hand"


def test_a_few_instances_keep_their_primitives_entity_frame_over_a_start_they_favour():
    # Three descents over the cup after an approach that came low: alone they favour a short
    # move from their start (it ended low in them), but they fit the cup's frame as well as the
    # primitive's instances did, so the cup stands: its goal holds after the usual approach.
    rng = np.random.default_rng(4)
    cup = rng.uniform(-0.2, 0.2, (3, 3))
    ends = cup + [0.0, 0.11, 0.126] + rng.normal(0, 0.0015, (3, 3))
    origins = {"world": np.zeros_like(ends), "start": ends - [0.0, 0.0, -0.008] + rng.normal(0, 0.0003, (3, 3)),
               "cup": cup}
    assert choose_goal_frame(ends, origins).frame == "start"
    kept = choose_goal_frame(ends, origins, prior=("cup", 0.005))
    assert kept.frame == "cup" and np.allclose(kept.offset, [0.0, 0.11, 0.126], atol=0.003)
    # Fitting the cup worse than the primitive's own instances did, they keep their start.
    assert choose_goal_frame(ends, origins, prior=("cup", 0.001)).frame == "start"
