"""Rendering a world to images with pybullet's CPU renderer (no display needed).

320 x 240 costs about 30 ms a frame. Frames are written as PNG, or gathered into a GIF (Pillow,
from the ``plot`` extra).
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pybullet as p


def frame(world, width: int = 320, height: int = 240) -> np.ndarray:
    """An RGB image of the scene, shape (height, width, 3), uint8."""
    view = p.computeViewMatrix([0.55, -0.95, 0.65], [0.55, 0.0, 0.08], [0, 0, 1], physicsClientId=world.cid)
    proj = p.computeProjectionMatrixFOV(50, width / height, 0.05, 4.0, physicsClientId=world.cid)
    _, _, rgba, _, _ = p.getCameraImage(width, height, view, proj, renderer=p.ER_TINY_RENDERER,
                                        physicsClientId=world.cid)
    return np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]


class Recorder:
    """Collects a frame every ``every`` samples; ``save`` writes a GIF or a folder of PNGs."""

    def __init__(self, every: int = 2, width: int = 320, height: int = 240):
        self.every, self.width, self.height = every, width, height
        self.frames: list[np.ndarray] = []
        self._count = 0

    def __call__(self, world) -> None:
        if self._count % self.every == 0:
            self.frames.append(frame(world, self.width, self.height))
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
