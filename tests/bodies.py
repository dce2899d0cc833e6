"""Test fixtures shared by the hitbox tests: a standing person's COCO-18 keypoints."""

from __future__ import annotations

import numpy as np

# A standing person (COCO-18, metres, z up), right arm forward.
STANDING = np.array([
    [0.00, 0.00, 1.65], [0.00, 0.00, 1.45], [0.00, -0.20, 1.45], [-0.25, -0.25, 1.35],
    [-0.50, -0.25, 1.25], [0.00, 0.20, 1.45], [0.00, 0.25, 1.15], [0.00, 0.27, 0.90],
    [0.00, -0.10, 0.95], [0.00, -0.10, 0.50], [0.00, -0.10, 0.08], [0.00, 0.10, 0.95],
    [0.00, 0.10, 0.50], [0.00, 0.10, 0.08], [-0.05, -0.03, 1.68], [-0.05, 0.03, 1.68],
    [0.03, -0.07, 1.65], [0.03, 0.07, 1.65],
])
