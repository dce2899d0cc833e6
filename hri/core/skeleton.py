"""The one COCO-18 skeleton topology (OpenPose order): parts, limbs and left/right mirror pairs.

Perception (network decoding, plausibility checks), the safety model's hitboxes and the
visualisation all name keypoints through this module, so no index table is written twice.
"""

from __future__ import annotations

from enum import IntEnum
from typing import Final


class CocoPart(IntEnum):
    """The 18 COCO parts in OpenPose order (the pose network's heatmap channel order)."""

    NOSE = 0
    NECK = 1
    R_SHOULDER = 2
    R_ELBOW = 3
    R_WRIST = 4
    L_SHOULDER = 5
    L_ELBOW = 6
    L_WRIST = 7
    R_HIP = 8
    R_KNEE = 9
    R_ANKLE = 10
    L_HIP = 11
    L_KNEE = 12
    L_ANKLE = 13
    R_EYE = 14
    L_EYE = 15
    R_EAR = 16
    L_EAR = 17


N_PARTS: Final = 18

P = CocoPart
LIMBS: Final[tuple[tuple[CocoPart, CocoPart], ...]] = (
    (P.NECK, P.R_SHOULDER), (P.NECK, P.L_SHOULDER),
    (P.R_SHOULDER, P.R_ELBOW), (P.R_ELBOW, P.R_WRIST),
    (P.L_SHOULDER, P.L_ELBOW), (P.L_ELBOW, P.L_WRIST),
    (P.NECK, P.R_HIP), (P.R_HIP, P.R_KNEE), (P.R_KNEE, P.R_ANKLE),
    (P.NECK, P.L_HIP), (P.L_HIP, P.L_KNEE), (P.L_KNEE, P.L_ANKLE),
    (P.NECK, P.NOSE), (P.NOSE, P.R_EYE), (P.R_EYE, P.R_EAR),
    (P.NOSE, P.L_EYE), (P.L_EYE, P.L_EAR),
    (P.R_SHOULDER, P.R_EAR), (P.L_SHOULDER, P.L_EAR),
)
"""Limbs: a tree from the neck outwards, then two redundant shoulder-ear links."""
N_TREE_LIMBS: Final = 17
TREE_LIMBS: Final = LIMBS[:N_TREE_LIMBS]
"""The skeleton as drawn: each part reached once from the neck."""

MIRRORED: Final[tuple[int, ...]] = (0, 1, 5, 6, 7, 2, 3, 4, 11, 12, 13, 8, 9, 10, 15, 14, 17, 16)
"""Part index -> its left/right counterpart (itself on the midline)."""

# Virtual points after the 18 parts, derived from them (the safety model's hitbox endpoints).
MID_HIP: Final = 18
MID_EAR: Final = 19
R_HAND_TIP: Final = 20
L_HAND_TIP: Final = 21
N_EXTENDED: Final = 22
VIRTUAL_PARENTS: Final[dict[int, tuple[CocoPart, CocoPart]]] = {
    MID_HIP: (P.R_HIP, P.L_HIP), MID_EAR: (P.R_EAR, P.L_EAR),
    R_HAND_TIP: (P.R_WRIST, P.R_ELBOW), L_HAND_TIP: (P.L_WRIST, P.L_ELBOW),
}
"""Each virtual point and the two parts it comes from (mid-points; wrist and elbow for a tip)."""
MIDPOINTS: Final = tuple((out, *VIRTUAL_PARENTS[out]) for out in (MID_HIP, MID_EAR))
"""(virtual point, part a, part b): the point is the mid-point of a and b."""
TIPS: Final = tuple((out, *VIRTUAL_PARENTS[out]) for out in (R_HAND_TIP, L_HAND_TIP))
"""(virtual point, wrist, elbow): the tip extrapolates the forearm beyond the wrist."""
