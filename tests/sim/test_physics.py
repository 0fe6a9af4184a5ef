"""The world's physics settings, and the coupled fingers and box finger pads they select."""
import pybullet as p
import pytest

from sim.physics import PHYSICS_DEFAULTS, physics_settings
from sim.placements import make_placements
from sim.robot_model import box_pad_urdf_text
from sim.world import FINGER_JOINTS, HOME_Q, TeaWorld


def test_defaults_fill_in_and_bad_settings_are_errors():
    assert physics_settings(None) == PHYSICS_DEFAULTS == {"coupled_fingers": False, "box_finger_pads": False}
    assert physics_settings({"coupled_fingers": True}) == {"coupled_fingers": True, "box_finger_pads": False}
    with pytest.raises(ValueError, match="unknown physics setting"):
        physics_settings({"friction": 1.0})
    with pytest.raises(ValueError, match="true or false"):
        physics_settings({"coupled_fingers": 1})


def _finger_gap_under_a_push(coupled: bool) -> float:
    """Command the hand to 1 cm and push one finger open with 60 N (more than its 40 N motor) for
    0.4 s: how far apart the two finger joints end up (0 for mirror images)."""
    world = TeaWorld(make_placements(1, seed=0)[0], coupled_fingers=coupled)
    try:
        def push(w):  # external forces last one physics step: apply at every one
            p.applyExternalForce(w.robot, FINGER_JOINTS[0], [0, 60.0, 0], [0, 0, 0], p.LINK_FRAME,
                                 physicsClientId=w.cid)

        world.step_hooks.append(push)
        for _ in range(10):
            world.command(HOME_Q, 0.005)
            world.step()
        states = p.getJointStates(world.robot, FINGER_JOINTS, physicsClientId=world.cid)
        return abs(states[0][0] - states[1][0])
    finally:
        world.close()


def test_coupled_fingers_move_as_mirror_images():
    free, coupled = _finger_gap_under_a_push(False), _finger_gap_under_a_push(True)
    assert free > 0.02  # the pushed finger yields, the other keeps closing
    assert coupled < 0.002


def _pads(box: bool) -> tuple[list[int], float]:
    """Collision geometry type of both fingers, and the gap between them with each joint at 2 cm."""
    world = TeaWorld(make_placements(1, seed=0)[0], box_finger_pads=box)
    try:
        for j in FINGER_JOINTS:
            p.resetJointState(world.robot, j, 0.02, physicsClientId=world.cid)
        kinds = [p.getCollisionShapeData(world.robot, j, physicsClientId=world.cid)[0][2] for j in FINGER_JOINTS]
        closest = p.getClosestPoints(world.robot, world.robot, 0.1, *FINGER_JOINTS, physicsClientId=world.cid)
        return kinds, min(c[8] for c in closest)
    finally:
        world.close()


def test_box_finger_pads_replace_the_finger_hulls_and_keep_the_grip_width():
    (mesh_kinds, mesh_gap), (box_kinds, box_gap) = _pads(False), _pads(True)
    assert mesh_kinds == [p.GEOM_MESH] * 2 and box_kinds == [p.GEOM_BOX] * 2
    # The pads' inner faces stand where the mesh's do (to about a millimetre a finger), so the
    # commanded openings mean the same grip in both worlds.
    assert abs(box_gap - mesh_gap) < 0.003 and box_gap == pytest.approx(0.04, abs=1e-4)


def test_an_unexpected_panda_urdf_is_a_clear_error():
    with pytest.raises(ValueError, match="two finger collision meshes"):
        box_pad_urdf_text("<robot name='panda'/>")
