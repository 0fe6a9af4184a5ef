"""The arm's forward kinematics in closed form, read from its URDF.

Forward kinematics of a commanded posture cannot be asked of the simulated robot (its links are
where the physics put them). A kinematic copy on a second pybullet client answered it before, at
about 170 us a call (seven joint resets and a link-state query); composing the URDF's joint
transforms in numpy gives the same pose (to 1e-7, the error of pybullet's own link frames) in a
fraction of that, with no second client.
"""
from __future__ import annotations

import functools
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pybullet_data


def _rpy_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """URDF's fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr, cp, sp, cy, sy = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), math.sin(yaw)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def _floats(text: str | None, default: str) -> list[float]:
    return [float(v) for v in (text or default).split()]


@functools.lru_cache(maxsize=8)
def _chain(urdf: str, link: str) -> tuple[tuple[np.ndarray, np.ndarray | None], ...]:
    """The joints from the URDF's root to ``link``: (4x4 origin, unit axis or None if fixed) each."""
    path = Path(urdf)
    if not path.is_absolute():
        path = Path(pybullet_data.getDataPath()) / urdf
    joints = {j.find("child").get("link"): j for j in ET.parse(path).getroot().iter("joint")}
    chain = []
    while link in joints:
        joint = joints[link]
        origin = joint.find("origin")
        T = np.eye(4)
        if origin is not None:
            T[:3, :3] = _rpy_matrix(*_floats(origin.get("rpy"), "0 0 0"))
            T[:3, 3] = _floats(origin.get("xyz"), "0 0 0")
        kind = joint.get("type")
        if kind not in ("revolute", "continuous", "fixed"):
            raise ValueError(f"{path}: joint {joint.get('name')!r} on the way to {link!r} is {kind}; "
                             "only revolute and fixed joints are handled")
        axis = None
        if kind != "fixed":
            axis = np.array(_floats(joint.find("axis").get("xyz") if joint.find("axis") is not None else None, "1 0 0"))
            axis /= np.linalg.norm(axis)
        chain.append((T, axis))
        link = joint.find("parent").get("link")
    return tuple(reversed(chain))


def _rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rotation matrix (3, 3) of ``angle`` about the unit ``axis`` (Rodrigues)."""
    x, y, z = axis
    c, s = math.cos(angle), math.sin(angle)
    C = 1.0 - c
    return np.array([[c + x * x * C, x * y * C - z * s, x * z * C + y * s],
                     [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
                     [z * x * C - y * s, z * y * C + x * s, c + z * z * C]])


def matrix_to_quaternion(m: np.ndarray) -> np.ndarray:
    """Quaternion x y z w (4,) of a rotation matrix (3, 3), with Bullet's choice of sign
    (btMatrix3x3::getRotation), so that it equals what pybullet reports."""
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    q = np.empty(4)
    if trace > 0.0:
        s = math.sqrt(trace + 1.0)
        q[3] = 0.5 * s
        s = 0.5 / s
        q[0], q[1], q[2] = (m[2, 1] - m[1, 2]) * s, (m[0, 2] - m[2, 0]) * s, (m[1, 0] - m[0, 1]) * s
    else:
        i = (2 if m[1, 1] < m[2, 2] else 1) if m[0, 0] < m[1, 1] else (2 if m[0, 0] < m[2, 2] else 0)
        j, k = (i + 1) % 3, (i + 2) % 3
        s = math.sqrt(m[i, i] - m[j, j] - m[k, k] + 1.0)
        q[i] = 0.5 * s
        s = 0.5 / s
        q[3] = (m[k, j] - m[j, k]) * s
        q[j] = (m[j, i] + m[i, j]) * s
        q[k] = (m[k, i] + m[i, k]) * s
    return q


class ArmKinematics:
    """Pose of one link of a fixed-base serial arm, for any joint vector.

    Parameters
    ----------
    urdf : str
        The robot's URDF (a path, or relative to pybullet_data).
    link : str
        The URDF name of the link whose frame is wanted (the grasp point).
    """

    def __init__(self, urdf: str, link: str):
        self.chain = _chain(str(urdf), link)
        self.n_joints = sum(axis is not None for _, axis in self.chain)

    def pose(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Position (3,) and orientation quaternion x y z w (4,) of the link at joints ``q``
        (n_joints,), the movable joints in their order from the base."""
        q = np.asarray(q, dtype=float).reshape(-1)
        if q.shape != (self.n_joints,):
            raise ValueError(f"q must have {self.n_joints} entries, got shape {q.shape}")
        T = np.eye(4)
        k = 0
        for origin, axis in self.chain:
            T = T @ origin
            if axis is not None:
                T[:3, :3] = T[:3, :3] @ _rotation(axis, q[k])
                k += 1
        return T[:3, 3].copy(), matrix_to_quaternion(T[:3, :3])

    def close(self) -> None:
        """Nothing to release (kept so that a world closes its kinematics the same way)."""
