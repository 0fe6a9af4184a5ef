"""The arm's forward kinematics, on a pybullet client of its own.

Forward kinematics of a commanded posture cannot be asked of the simulated robot (its links are
where the physics put them); a kinematic copy of the same URDF in a separate DIRECT client answers
it without touching the world.
"""
from __future__ import annotations

import numpy as np
import pybullet as p
import pybullet_data


class ArmKinematics:
    """Grasp-point pose of any joint vector.

    Parameters
    ----------
    urdf : str
        The robot's URDF (a path, or relative to pybullet_data).
    joints : sequence of int
        The arm's joint indices, in the order of the joint vectors given to :meth:`pose`.
    link : int
        The link whose pose is wanted (the grasp point).
    """

    def __init__(self, urdf: str, joints, link: int):
        self.cid = p.connect(p.DIRECT)
        p.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=self.cid)
        self.robot = p.loadURDF(urdf, [0, 0, 0], useFixedBase=True, physicsClientId=self.cid)
        self.joints, self.link = tuple(joints), int(link)

    def pose(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Position (3,) and orientation quaternion x y z w (4,) of the link at joints ``q`` (n_joints,)."""
        for j, v in zip(self.joints, q):
            p.resetJointState(self.robot, j, float(v), physicsClientId=self.cid)
        state = p.getLinkState(self.robot, self.link, computeForwardKinematics=True, physicsClientId=self.cid)
        return np.array(state[4]), np.array(state[5])

    def close(self) -> None:
        if self.cid is not None and p.isConnected(self.cid):
            p.disconnect(self.cid)
        self.cid = None
