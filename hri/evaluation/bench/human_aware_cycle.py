"""Timing of one full human-aware control cycle (``hri bench control``: human_aware_cycle_us).

One cycle: 7 Panda link capsules against 20 hitboxes (one person reaching towards the arm),
a heat-map lookup of 5 sample points per link in an unknown-occupancy map, the `hri` rule, the
fail-safe checks and the time scaling (`limits.decide`). Setup (kinematics, map building) is
outside the timed loop, as it runs at perception rate, not control rate.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from control.arm.robots import get_robot
from control.safety.heatmap import OccupancyParams, build_safety_map, occupancy_hitboxes
from control.safety.hitboxes import HitboxModel
from control.safety.limits import HriRule, SafetyScene, arm_scene, decide
from control.safety.pairs import SafetyParams
from hri.core.messages import Skeleton3D
from hri.core.stats import summarize

# A standing person 0.8 m in front of the base, right arm reaching forward (COCO-18, world).
_STANDING = np.array([
    [0.00, 0.00, 1.65], [0.00, 0.00, 1.45], [0.00, -0.20, 1.45], [-0.25, -0.25, 1.35],
    [-0.50, -0.25, 1.25], [0.00, 0.20, 1.45], [0.00, 0.25, 1.15], [0.00, 0.27, 0.90],
    [0.00, -0.10, 0.95], [0.00, -0.10, 0.50], [0.00, -0.10, 0.08], [0.00, 0.10, 0.95],
    [0.00, 0.10, 0.50], [0.00, 0.10, 0.08], [-0.05, -0.03, 1.68], [-0.05, 0.03, 1.68],
    [0.03, -0.07, 1.65], [0.03, 0.07, 1.65],
])


def demo_skeleton(rng: np.random.Generator, stamp_s: float, offset_x: float = 1.3
                  ) -> Skeleton3D:
    """Make a person facing the arm (−x) with the right hand reaching towards it, with noise."""
    kp = _STANDING + np.array([offset_x, 0.0, 0.0]) + rng.normal(0.0, 0.01, _STANDING.shape)
    vel = np.zeros((18, 3))
    vel[3:5, 0] = -0.6  # reaching hand and elbow approach the arm
    vel += rng.normal(0.0, 0.02, vel.shape)
    cov = np.tile(np.eye(3) * 0.01**2, (18, 1, 1))
    return Skeleton3D(track_id=1, stamp_s=stamp_s, frame_index=0, keypoints=kp, covariance=cov,
                      velocity=vel, confidence=np.ones(18), valid=np.ones(18, dtype=bool))


def cycle_scene(seed: int = 0) -> tuple[SafetyScene, SafetyParams]:
    """Build the benchmark's scene: Panda, one reaching person, a box on the table."""
    rng = np.random.default_rng(seed)
    robot = get_robot("panda")
    params = SafetyParams()
    model = HitboxModel()
    q = np.array([0.0, -0.4, 0.0, -2.0, 0.0, 1.6, 0.8])
    qd = np.full(robot.dof, 0.8)
    stamp = 100.0
    people = model.from_skeleton(demo_skeleton(rng, stamp))
    # A box left on the table: depth points no skeleton explains.
    box = rng.uniform([0.2, -1.6, 0.7], [0.4, -1.4, 0.9], (400, 3))
    unknown = occupancy_hitboxes(box, people, OccupancyParams(floor="z"), stamp_s=stamp)
    unknown_map = build_safety_map(unknown, params, origin=np.array([-1.0, -2.0, 0.0]),
                                   shape=(40, 60, 30), voxel_size=0.05,
                                   point_radius=float(robot.radii.max()))
    scene = arm_scene(robot, q, qd, people, stamp + 0.08, unknown_map=unknown_map)
    return scene, params


def human_aware_cycle(iterations: int = 2000, warmup: int = 200, seed: int = 0
                      ) -> dict[str, Any]:
    """Time `iterations` human-aware cycles; median/p99 in microseconds (`summarize`)."""
    scene, params = cycle_scene(seed)
    rule = HriRule()
    samples = np.empty(iterations)
    for i in range(warmup + iterations):
        start = time.perf_counter_ns()
        decision = decide(rule, scene, params)
        elapsed = time.perf_counter_ns() - start
        if i >= warmup:
            samples[i - warmup] = elapsed
    return {
        "human_aware_cycle_us": summarize(samples, scale=1e-3),
        "links": scene.n_links, "hitboxes": len(scene.hitboxes),
        "heatmap_points": 0 if scene.link_points is None else
        int(scene.link_points.shape[0] * scene.link_points.shape[1]),
        "time_scale": decision.time_scale,
    }
