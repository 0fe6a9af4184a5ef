"""The GIF's camera frames the arm, the objects and the person's hand."""
import numpy as np
import pybullet as p

from sim.placements import make_placements
from sim.render import Recorder, camera, frame, scene_box
from sim.world import TeaWorld


def _pixel(view, proj, point, width, height):
    """Where a world point lands in the image (column, row), and whether it is in front."""
    V = np.array(view).reshape(4, 4).T  # pybullet's matrices are column-major
    P = np.array(proj).reshape(4, 4).T
    clip = P @ V @ np.append(point, 1.0)
    ndc = clip[:3] / clip[3]
    return (ndc[0] + 1) / 2 * width, (1 - ndc[1]) / 2 * height, clip[3] > 0


def test_every_link_and_entity_is_in_the_picture():
    width, height = 320, 240
    for seed in range(4):
        with TeaWorld(make_placements(1, seed=seed)[0]) as w:
            view, proj = camera(w, width, height)
            boxes = [p.getAABB(w.robot, link, physicsClientId=w.cid) for link in range(-1, 12)]
            boxes += [p.getAABB(uid, physicsClientId=w.cid) for uid in w.bodies.values()]
            for lo, hi in boxes:
                for corner in np.array(np.meshgrid(*zip(lo, hi))).T.reshape(-1, 3):
                    col, row, ahead = _pixel(view, proj, corner, width, height)
                    assert ahead and 0 <= col <= width and 0 <= row <= height, (seed, corner, col, row)
            lo, hi = scene_box(w)
            assert np.all(lo < w.grasp_point("hand")) and np.all(w.grasp_point("hand") < hi)


def test_the_recorder_keeps_its_camera_and_sees_the_scene():
    with TeaWorld(make_placements(1, seed=0)[0]) as w:
        rec = Recorder(every=1, width=160, height=120)
        rec(w)
        first = rec.matrices
        w.command(w.joint_positions(), 0.04)
        w.step()
        rec(w)
        assert rec.matrices is first and len(rec.frames) == 2
        image = frame(w, 160, 120, first)
        assert image.shape == (120, 160, 3)
        # Not a blank view: the table, the arm and the objects make many distinct colours.
        assert len(np.unique(image.reshape(-1, 3), axis=0)) > 50
