"""The robot's URDF: pybullet_data's Franka Panda as shipped, or a copy with box finger pads.

The shipped fingers collide as the convex hull of ``finger.obj``. With two independent finger
motors a grasped bar slides off centre, and during the pour it comes to rest on the hull's
slanted tip: the contact normal turns from horizontal to about 74 degrees from it, and once the
hand opens the finger still carries the kettle (docs/design.md, "Decisions": the kettle hook). The box-pad
copy replaces each finger's collision by a box over the pad alone, the part of ``finger.obj``
that touches a held object (21 x 14 x 30 mm, its inner face where the mesh's is); visuals,
masses and joints are unchanged. The copy is derived at run time from the installed
pybullet_data (so its mesh paths are that installation's) and cached in the temp folder.
"""
from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path

import pybullet_data

from modelio import atomic_write_text

PANDA = "franka_panda/panda.urdf"
# Half the Panda hand's horizontal extent along its fingers' travel and across it, m (the hand
# link's collision box, pointing down: 212 x 71 mm).
HAND_HALF_EXTENT = (0.106, 0.036)
_FINGER_MESH = '<mesh filename="package://meshes/collision/finger.obj"/>'
PAD_SIZE = (0.021, 0.014, 0.030)  # m: across the finger, thickness, along the finger
PAD_CENTRE = 0.039  # m from the finger joint along the finger (the pad spans 24-54 mm in finger.obj)


def panda_urdf(box_finger_pads: bool = False) -> str:
    """Path of the Panda URDF to load: the shipped one (relative to pybullet_data) or the box-pad copy."""
    if not box_finger_pads:
        return PANDA
    text = box_pad_urdf_text((Path(pybullet_data.getDataPath()) / PANDA).read_text())
    digest = hashlib.sha256(text.encode()).hexdigest()[:12]
    path = Path(tempfile.gettempdir()) / f"skilligent-panda-box-pads-{digest}.urdf"
    if not path.exists():  # content-addressed: a file of this name is always this text
        atomic_write_text(path, text)
    return str(path)


def box_pad_urdf_text(shipped: str, root: str | os.PathLike | None = None) -> str:
    """The shipped URDF's text with both finger collisions replaced by pad boxes and the mesh
    paths made absolute under ``root`` (pybullet_data's franka_panda folder by default)."""
    root = Path(root or Path(pybullet_data.getDataPath()) / "franka_panda")
    parts = shipped.split(_FINGER_MESH)
    if len(parts) != 3:
        raise ValueError(f"expected two finger collision meshes in the Panda URDF, found {len(parts) - 1}")
    box = '<box size="%.3f %.3f %.3f"/>' % PAD_SIZE
    text = parts[0] + box + parts[1] + box + parts[2]
    # The pad's centre: half its thickness inwards of the mesh's inner face, along the finger.
    # The left finger's collision has no <origin>; the right one's is the mesh turned by pi.
    y = PAD_SIZE[1] / 2
    left = "<collision>\n      <geometry>\n        <box"
    right = '<collision>\n      <origin rpy="0 0 3.14159265359" xyz="0 0 0"/>\n      <geometry>\n        <box'
    if left not in text or right not in text:
        raise ValueError("the Panda URDF's finger collisions are not laid out as expected")
    text = text.replace(left, f'<collision>\n      <origin rpy="0 0 0" xyz="0 {y} {PAD_CENTRE}"/>\n'
                              "      <geometry>\n        <box", 1)
    text = text.replace(right, f'<collision>\n      <origin rpy="0 0 3.14159265359" xyz="0 {-y} {PAD_CENTRE}"/>\n'
                               "      <geometry>\n        <box", 1)
    return text.replace("package://meshes", str(root / "meshes"))
