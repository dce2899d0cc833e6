"""What every visual sink draws alike: one colour per body region, capsules as pose + length.

Shared by the rerun recorder (`hri.viz.sink`) and the ROS 2 bridge's markers
(`hri.ros2.convert`), so a hitbox has one colour wherever it is seen.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from hri.core.messages import BodyRegion

FloatArray = NDArray[np.float64]

# One colour per body region (RGB), sensitive regions red/orange, limbs green/blue.
REGION_COLOURS: dict[BodyRegion, tuple[int, int, int]] = {
    BodyRegion.HEAD: (230, 40, 40), BodyRegion.FACE: (255, 0, 80), BodyRegion.EYES: (255, 0, 160),
    BodyRegion.NECK: (255, 120, 0), BodyRegion.TORSO: (255, 200, 0),
    BodyRegion.UPPER_ARM: (60, 200, 60), BodyRegion.FOREARM: (40, 160, 120),
    BodyRegion.HAND: (40, 120, 255), BodyRegion.THIGH: (150, 90, 220),
    BodyRegion.LOWER_LEG: (110, 70, 200), BodyRegion.FOOT: (80, 80, 160),
    BodyRegion.UNKNOWN: (128, 128, 128),
}


def capsule_pose(p0: FloatArray, p1: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Lengths (n,) [m] and quaternions (n, 4) xyzw turning +z onto p1 − p0 (p0, p1: (n, 3)).

    +z is the axis of rerun's capsules and of ROS cylinder markers alike.
    """
    axis = p1 - p0
    length = np.linalg.norm(axis, axis=1)
    z = np.array([0.0, 0.0, 1.0])
    u = np.where(length[:, None] > 1e-12, axis / np.maximum(length, 1e-12)[:, None], z)
    cross = np.cross(z, u)
    w = 1.0 + u @ z
    quat = np.concatenate([cross, w[:, None]], axis=1)
    flip = w < 1e-9  # pointing down: 180° about x
    quat[flip] = (1.0, 0.0, 0.0, 0.0)
    quat /= np.linalg.norm(quat, axis=1, keepdims=True)
    return length, quat


__all__ = ["REGION_COLOURS", "capsule_pose"]
