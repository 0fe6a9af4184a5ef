"""What a running skill keeps clear: the learned threshold, the kept pairs, the live watch."""
import numpy as np
import pytest

from skilligent.clearance import STILL_TICKS, Watch, kept_pairs, largest_changes, learn_clearance, still_threshold

PAIRS = {"cup_hand_distance": ("cup", "hand"), "cup_kettle_distance": ("cup", "kettle")}


def test_the_threshold_falls_between_jitter_and_motion():
    rng = np.random.default_rng(0)
    jitter = 10 ** rng.normal(-2.8, 0.3, 300)  # about 1.6 mm
    motion = 10 ** rng.normal(-1.2, 0.3, 300)  # about 6 cm
    zeros = np.zeros(500)  # pairs nothing touched: below the resolution, no change at all
    th = still_threshold(np.concatenate([jitter, motion, zeros]))
    assert 0.003 < th < 0.04
    assert np.mean(jitter < th) > 0.95 and np.mean(motion > th) > 0.95


def test_one_group_gives_no_threshold_and_nothing_is_kept():
    rng = np.random.default_rng(1)
    assert still_threshold(10 ** rng.normal(-2.0, 0.2, 200)) is None
    assert still_threshold(np.zeros(100)) is None
    assert kept_pairs([{"cup_hand_distance": 0.0}], None) == {}


def test_a_pair_is_kept_when_nine_segments_in_ten_kept_it():
    changes = [{"cup_hand_distance": 0.001, "cup_kettle_distance": 0.05} for _ in range(9)]
    changes.append({"cup_hand_distance": 0.03, "cup_kettle_distance": 0.001})
    assert kept_pairs(changes, 0.01) == {"cup_hand_distance": 0.01}
    changes.append({"cup_hand_distance": 0.03, "cup_kettle_distance": 0.001})
    assert kept_pairs(changes, 0.01) == {}


def test_learned_clearance_keeps_what_segments_left_alone_and_names_the_agents():
    rng = np.random.default_rng(2)
    n = 40
    tracks, groups = [], {"carry": [], "wait": []}
    for k in range(12):
        t = np.linspace(0, 1, n)[:, None]
        cup = np.hstack([0.5 + 0.2 * t, 0 * t, 0 * t])
        cup[n // 2:] = cup[n // 2 - 1] + rng.normal(0, 1e-3, (n - n // 2, 3))  # set down: a millimetre's settling
        tracks.append({"cup": cup, "hand": np.tile([0.9, 0.0, 0.2], (n, 1)), "kettle": np.tile([0.4, 0.3, 0.0], (n, 1))})
        groups["carry"].append((k, 0, n // 2 - 1))
        groups["wait"].append((k, n // 2, n - 1))
    keeps, agents = learn_clearance(tracks, groups)
    assert set(keeps["carry"]) == {"hand_kettle_distance"}
    assert set(keeps["wait"]) == {"cup_hand_distance", "cup_kettle_distance", "hand_kettle_distance"}
    assert agents == ["hand", "kettle"]


def test_largest_changes_are_measured_from_the_segment_start():
    t = np.linspace(0, 1, 11)[:, None]
    tracks = {"cup": np.zeros((11, 3)), "hand": np.hstack([0.3 - 0.1 * t, 0 * t, 0 * t])}
    out = largest_changes(tracks, [("cup", "hand")], 2, 6)
    assert out["cup_hand_distance"] == pytest.approx(0.04)


def _watch():
    positions = {"cup": np.array([0.5, 0.0, 0.0]), "hand": np.array([0.8, 0.0, 0.2]),
                 "kettle": np.array([0.5, 0.1, 0.2])}
    return Watch({"cup_hand_distance": 0.01}, PAIRS, positions, ee=np.array([0.5, 0.1, 0.25]), agents=["hand"]), positions


def test_a_hand_coming_to_the_cup_breaks_the_watch_and_is_blamed():
    watch, pos = _watch()
    assert watch.broken(pos, np.array([0.5, 0.1, 0.25])) == []
    near = {**pos, "hand": np.array([0.6, 0.0, 0.1])}
    assert watch.broken(near, np.array([0.5, 0.1, 0.25])) == ["cup_hand_distance"]
    assert watch.blame(near, np.array([0.5, 0.1, 0.25])) == ["hand"]


def test_a_relation_the_robot_breaks_itself_blames_no_one():
    watch, pos = _watch()
    pushed = {**pos, "cup": np.array([0.56, 0.0, 0.0])}  # the cup moved, the person's hand did not
    assert watch.broken(pushed, np.array([0.5, 0.1, 0.25])) == ["cup_hand_distance"]
    assert watch.blame(pushed, np.array([0.5, 0.1, 0.25])) == []


def test_a_missing_position_breaks_nothing():
    watch, pos = _watch()
    assert watch.broken({**pos, "hand": None}, np.array([0.5, 0.1, 0.25])) == []


def test_what_moves_with_the_grasp_point_is_the_robots_own_doing():
    watch, pos = _watch()
    shift = np.array([0.0, -0.2, 0.0])
    carried = {**pos, "cup": pos["cup"] + 0.0, "hand": pos["hand"]}
    # The robot carries the cup away with its hand: the cup-hand distance changes, by its own doing.
    ee = np.array([0.5, 0.1, 0.25]) + shift
    carried["cup"] = pos["cup"] + shift
    assert watch.carried(carried, ee) == {"cup"}
    assert watch.broken(carried, ee) == []


def test_a_load_that_turns_with_the_hand_is_still_the_robots():
    """The hand yaws as it carries: the load's world-frame offset turns, its distance does not."""
    _, pos = _watch()
    ee0 = np.array([0.5, 0.1, 0.25])
    offset = np.array([0.0, 0.012, -0.011])
    start = {**pos, "kettle": ee0 + offset}
    watch = Watch({"cup_hand_distance": 0.005}, PAIRS, start, ee=ee0, agents=["hand"])
    ee = ee0 + np.array([0.03, -0.18, -0.02])
    turned = np.array([-offset[1], -offset[0], offset[2]])  # a quarter turn about the vertical
    now = {**start, "kettle": ee + turned}
    assert np.linalg.norm(turned - offset) > 0.015  # more than three times the allowed change
    assert watch.carried(now, ee) == {"kettle"}
    # The same kettle moved by someone else while the hand stays: not the robot's load.
    assert "kettle" not in watch.carried({**start, "kettle": start["kettle"] + [0.0, 0.1, 0.0]}, ee0)
    # The person's hand keeping its distance while both move is the person's own doing.
    hand = ee + np.linalg.norm(start["hand"] - ee0) * np.array([0.0, 0.0, 1.0])
    assert "hand" not in watch.carried({**now, "hand": hand}, ee)


def test_clear_once_the_intruder_is_back_and_nothing_moves():
    watch, pos = _watch()
    ee = np.array([0.5, 0.1, 0.25])
    near = {**pos, "hand": np.array([0.6, 0.0, 0.1])}
    watch.blame(near, ee)
    assert not any(watch.clear(near) for _ in range(STILL_TICKS + 2))  # still, but the hand is at the cup
    assert not watch.clear({**pos, "hand": np.array([0.7, 0.0, 0.15])})  # moving
    assert [watch.clear(pos) for _ in range(STILL_TICKS + 1)] == [False] * STILL_TICKS + [True]


def test_a_slow_hand_is_not_still():
    watch, pos = _watch()
    watch.blame({**pos, "hand": np.array([0.6, 0.0, 0.1])}, np.array([0.5, 0.1, 0.25]))
    path = [np.array([0.8, 0.0, 0.2]) + np.array([0.004 * k, 0.0, 0.0]) for k in range(20)]
    assert not any(watch.clear({**pos, "hand": h}) for h in path)


def test_clear_when_the_intruder_withdrew_elsewhere():
    watch, pos = _watch()
    ee = np.array([0.5, 0.1, 0.25])
    watch.blame({**pos, "hand": np.array([0.6, 0.0, 0.1])}, ee)
    watch.clear({**pos, "hand": np.array([0.6, 0.0, 0.1])})  # the closest approach, seen
    away = {**pos, "hand": np.array([0.9, -0.2, 0.3])}
    assert [watch.clear(away) for _ in range(STILL_TICKS + 1)][-1]


def test_a_hand_that_stops_near_its_closest_approach_has_not_withdrawn():
    watch, pos = _watch()
    ee = np.array([0.5, 0.1, 0.25])
    watch.blame({**pos, "hand": np.array([0.6, 0.0, 0.1])}, ee)
    watch.clear({**pos, "hand": np.array([0.6, 0.0, 0.1])})
    stays = {**pos, "hand": np.array([0.605, 0.0, 0.1])}
    assert not any(watch.clear(stays) for _ in range(STILL_TICKS + 2))
