"""Rendering a world to images with pybullet's CPU renderer (no display needed).

320 x 240 costs about 30 ms a frame. Frames are written as PNG, or gathered into a GIF (Pillow,
from the ``plot`` extra).
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pybullet as p


FOV = 50.0  # vertical field of view, degrees
PITCH = 30.0  # the camera looks down at the table by this much, degrees
MARGIN = 0.08  # m of room around what must be seen


def scene_box(world) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper corners (3,) of what a frame must show: every link of the arm as it stands
    now and every entity (the person's hand too), with a margin."""
    boxes = [p.getAABB(world.robot, link, physicsClientId=world.cid)
             for link in range(-1, p.getNumJoints(world.robot, physicsClientId=world.cid))]
    boxes += [p.getAABB(uid, physicsClientId=world.cid) for uid in world.bodies.values()]
    lo = np.min([b[0] for b in boxes], axis=0) - MARGIN
    hi = np.max([b[1] for b in boxes], axis=0) + MARGIN
    return lo, hi


def camera(world, width: int = 320, height: int = 240) -> tuple[list, list]:
    """View and projection matrices of a camera in front of the arm (on the -y side, looking
    down by ``PITCH``) placed just far enough back that every corner of :func:`scene_box` is in
    the image."""
    lo, hi = scene_box(world)
    target = (lo + hi) / 2.0
    pitch = np.radians(PITCH)
    forward = np.array([0.0, np.cos(pitch), -np.sin(pitch)])  # from the eye towards the target
    right = np.array([1.0, 0.0, 0.0])
    up = np.cross(right, forward)
    tan_v = np.tan(np.radians(FOV) / 2.0)
    tan_h = tan_v * width / height
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]) - target
    # A corner at c (relative to the target) is in view from eye = target - d forward if
    # |c.right| <= tan_h (d + c.forward) and |c.up| <= tan_v (d + c.forward).
    depth = corners @ forward
    distance = float(max(np.max(np.abs(corners @ right) / tan_h - depth), np.max(np.abs(corners @ up) / tan_v - depth)))
    eye = target - distance * forward
    view = p.computeViewMatrix(eye.tolist(), target.tolist(), up.tolist(), physicsClientId=world.cid)
    proj = p.computeProjectionMatrixFOV(FOV, width / height, 0.05, distance + 4.0, physicsClientId=world.cid)
    return view, proj


def frame(world, width: int = 320, height: int = 240, matrices: tuple | None = None) -> np.ndarray:
    """An RGB image of the scene, shape (height, width, 3), uint8, through ``matrices`` (view,
    projection; :func:`camera` of the world as it is now if None)."""
    view, proj = camera(world, width, height) if matrices is None else matrices
    _, _, rgba, _, _ = p.getCameraImage(width, height, view, proj, renderer=p.ER_TINY_RENDERER,
                                        physicsClientId=world.cid)
    return np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]


class Recorder:
    """Collects a frame every ``every`` samples; ``save`` writes a GIF or a folder of PNGs.

    The camera is placed at the first frame (:func:`camera`) and stays there, so the episode does
    not jump from frame to frame."""

    def __init__(self, every: int = 2, width: int = 320, height: int = 240):
        self.every, self.width, self.height = every, width, height
        self.frames: list[np.ndarray] = []
        self.matrices: tuple | None = None
        self._count = 0

    def __call__(self, world) -> None:
        if self._count % self.every == 0:
            if self.matrices is None:
                self.matrices = camera(world, self.width, self.height)
            self.frames.append(frame(world, self.width, self.height, self.matrices))
        self._count += 1

    @staticmethod
    def check_target(path: str | os.PathLike) -> None:
        """Raise ValueError unless ``path`` is a .gif file or a folder (no other format is written:
        ``ep.mp4`` would otherwise become a folder of PNGs)."""
        suffix = Path(path).suffix.lower()
        if suffix and suffix != ".gif":
            raise ValueError(f"{path}: can write a .gif or a folder of PNG frames, not {suffix}")

    def save(self, path: str | os.PathLike) -> Path:
        from PIL import Image

        self.check_target(path)
        path = Path(path)
        images = [Image.fromarray(f) for f in self.frames]
        if not images:
            raise ValueError("no frames recorded")
        if path.suffix.lower() == ".gif":
            path.parent.mkdir(parents=True, exist_ok=True)
            images[0].save(path, save_all=True, append_images=images[1:], duration=int(40 * self.every), loop=0)
        else:
            path.mkdir(parents=True, exist_ok=True)
            for k, im in enumerate(images):
                im.save(path / f"frame_{k:04d}.png")
        return path
