"""Turning the open hand a quarter about the vertical to clear a neighbour of a small object."""
import numpy as np
import pybullet as p

from skilligent.grasp_yaw import QUARTER, HandGeometry, clearance, clearing_yaw, finger_axis, turned

DOWN = np.array([1.0, 0.0, 0.0, 0.0])  # the demonstrated grasp: fingers travel along world y
PANDA = HandGeometry(0.106, 0.036, footprints={"cup": 0.026, "kettle": 0.08}, turnable=("teabag",))


def test_turning_matches_pybullets_composition_and_moves_the_finger_axis():
    for yaw in (0.3, -1.2, QUARTER):
        expected = p.multiplyTransforms([0, 0, 0], p.getQuaternionFromEuler([0, 0, yaw]), [0, 0, 0], DOWN)[1]
        assert np.allclose(turned(DOWN, yaw), expected, atol=1e-12)
    assert np.allclose(np.abs(finger_axis(DOWN)), [0, 1])
    assert np.allclose(np.abs(finger_axis(turned(DOWN, QUARTER))), [1, 0], atol=1e-12)


def test_a_cup_along_the_fingers_turns_the_hand_and_one_across_them_does_not():
    teabag = np.array([0.55, -0.11, 0.03])
    beside_along = {"teabag": teabag, "cup": teabag + [0.0, 0.08, 0.03]}  # the knocked teabag
    beside_across = {"teabag": teabag, "cup": teabag + [0.08, 0.0, 0.03]}
    far = {"teabag": teabag, "cup": teabag + [0.0, 0.25, 0.03]}
    assert clearance(teabag, finger_axis(DOWN), {"cup": beside_along["cup"]}, PANDA) < 0  # the hand would strike it
    assert clearing_yaw("teabag", teabag, DOWN, beside_along, PANDA) == QUARTER
    assert clearing_yaw("teabag", teabag, DOWN, beside_across, PANDA) == 0.0
    assert clearing_yaw("teabag", teabag, DOWN, far, PANDA) == 0.0  # the demonstrated yaw wherever it is clear
    assert clearing_yaw("cup", beside_along["cup"], DOWN, beside_along, PANDA) == 0.0  # not turnable
    hidden = {"teabag": teabag, "cup": None}  # a hidden marker is no neighbour
    assert clearing_yaw("teabag", teabag, DOWN, hidden, PANDA) == 0.0


def test_a_quarter_turn_that_clears_nothing_better_is_not_taken():
    teabag = np.array([0.5, 0.0, 0.03])
    boxed_in = {"teabag": teabag, "cup": teabag + [0.0, 0.07, 0.0], "kettle": teabag + [0.09, 0.0, 0.0]}
    assert clearing_yaw("teabag", teabag, DOWN, boxed_in, PANDA) == 0.0
