"""Unexplained occupancy: background, self-filter, hitboxes, shadow; a real person missed."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np
import pytest

from control.arm.robots import get_robot
from control.safety.hitboxes import HitboxArrays, HitboxModel
from control.safety.occupancy import (
    Background,
    BackgroundBuilder,
    RobotCapsules,
    UnexplainedOccupancy,
    UnexplainedParams,
    voxel_keys,
)
from hri.core.errors import ConfigError
from hri.core.messages import BodyRegion, DepthCloud, Skeleton3D
from perception.calibration import load_calibration
from perception.depth.stage import DepthStage
from perception.stereo import backproject, depth_at

ROOT = Path(__file__).resolve().parents[1]
OAKD = ROOT / "datasets" / "stereodemo_oakd"
needs_oakd = pytest.mark.skipif(not (OAKD / "selfie_left.png").is_file(),
                                reason="run `python datasets/build.py` (tools/setup.sh does)")
EMPTY = Background(np.zeros(0, np.int64), 0.05, 0)


def cloud(points: np.ndarray, stamp: float = 1.0, valid: float = 0.9,
          viewpoint: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> DepthCloud:
    return DepthCloud(stamp_s=stamp, frame_index=4, points=np.asarray(points, np.float32),
                      viewpoint=np.array(viewpoint), voxel_size=0.05, valid_fraction=valid)


def block(centre: tuple[float, float, float], half: tuple[float, float, float],
          step: float = 0.05) -> np.ndarray:
    axes = [np.arange(c - h, c + h + 1e-9, step) for c, h in zip(centre, half, strict=True)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)


def test_voxel_keys_tell_neighbours_apart() -> None:
    rng = np.random.default_rng(0)
    p = rng.uniform(-30, 30, (2000, 3))
    keys = voxel_keys(p, 0.05)
    idx = np.floor(p / 0.05).astype(np.int64)
    assert len(np.unique(keys)) == len(np.unique(idx, axis=0))
    assert voxel_keys(np.array([[0.01, 0.01, 0.01]]), 0.05)[0] == voxel_keys(
        np.array([[0.04, 0.049, 0.0]]), 0.05)[0]


def test_background_is_dilated_by_whole_voxels() -> None:
    b = BackgroundBuilder(0.05, dilation=1)
    b.add(np.array([[0.025, 0.025, 0.025]]))
    bg = b.build()
    assert bg.frames == 1 and bg.keys.size == 27
    near = np.array([[0.07, 0.07, -0.02], [-0.03, 0.02, 0.09]])  # neighbouring voxels
    far = np.array([[0.11, 0.02, 0.02], [0.02, -0.06, 0.02]])     # two voxels away
    assert bg.contains(near).all() and not bg.contains(far).any()
    assert not EMPTY.contains(near).any()


def test_background_robot_and_people_are_removed_and_the_rest_clustered() -> None:
    robot = get_robot("panda")
    q = np.array([0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.8])
    arm = RobotCapsules.at(robot, q, 0.0)
    # Points on the arm's link surfaces, a wall, a known person and an unknown one.
    on_arm = np.concatenate([a + np.linspace(0, 1, 12)[:, None] * (b - a) + [0, 0, r]
                             for a, b, r in zip(arm.p0, arm.p1, arm.radius, strict=True)])
    wall = block((3.0, 0.0, 1.0), (0.0, 1.5, 1.0))
    known = block((1.5, 1.0, 1.0), (0.1, 0.15, 0.6))
    unknown = block((1.5, -1.0, 1.0), (0.1, 0.15, 0.6))
    bg = UnexplainedOccupancy.background_of([(cloud(wall), None)])
    z3 = np.zeros((1, 3))
    person = HitboxArrays(p0=np.array([[1.5, 1.0, 0.4]]), p1=np.array([[1.5, 1.0, 1.6]]),
                          radius=np.array([0.25]), region=np.array([int(BodyRegion.TORSO)]),
                          v0=z3, v1=z3, speed_sigma=np.zeros(1), measured=np.ones(1, bool),
                          track_id=np.ones(1, np.int64), stamp_s=1.0)
    stage = UnexplainedOccupancy(UnexplainedParams(shadow=0.0), bg)
    pts = np.concatenate([on_arm, wall, known, unknown])
    res = stage(cloud(pts), person, RobotCapsules.at(robot, q, 0.08))
    assert res.valid and res.counts["background"] == len(wall)
    assert res.counts["robot"] == len(on_arm) and res.counts["people"] == len(known)
    assert len(res.hitboxes) == 1 and len(res.points) == len(unknown)
    hb = res.hitboxes
    assert hb.region[0] == BodyRegion.UNKNOWN and not hb.measured[0] and hb.track_id[0] == -1
    mid = 0.5 * (hb.p0[0] + hb.p1[0])
    np.testing.assert_allclose(mid, [1.5, -1.0, 1.0], atol=0.05)
    assert 0.15 <= hb.radius[0] < 0.3
    msg = res.to_message()
    assert msg.valid and msg.voxels == len(unknown) and msg.stamp_s == 1.0
    assert msg.hitboxes[0].speed_bound >= 1.6  # the ISO speed: unknown speed
    # Without the arm's state the arm itself is unexplained (the fail-safe side).
    blind = stage(cloud(pts), person, None)
    assert blind.counts["robot"] == 0 and len(blind.points) == len(unknown) + len(on_arm)


def test_shadow_extends_capsules_away_from_the_camera() -> None:
    front = block((2.0, 0.0, 1.0), (0.0, 0.2, 0.5))  # a sheet facing a camera at the origin
    flat = UnexplainedOccupancy(UnexplainedParams(shadow=0.0), EMPTY)(
        cloud(front, viewpoint=(0.0, 0.0, 1.0)), HitboxArrays.empty(1.0), None).hitboxes
    deep = UnexplainedOccupancy(UnexplainedParams(shadow=0.3), EMPTY)(
        cloud(front, viewpoint=(0.0, 0.0, 1.0)), HitboxArrays.empty(1.0), None).hitboxes
    assert len(flat) == len(deep) == 1
    centre_x = [float(0.5 * (h.p0[0, 0] + h.p1[0, 0])) for h in (flat, deep)]
    assert centre_x[0] == pytest.approx(2.0, abs=0.01)
    assert centre_x[1] == pytest.approx(2.15, abs=0.03)  # half the shadow further away
    assert deep.radius[0] > flat.radius[0]


def test_invalid_frames_and_capture() -> None:
    wall = block((3.0, 0.0, 1.0), (0.0, 1.0, 0.5))
    stage = UnexplainedOccupancy(UnexplainedParams(), capture_frames=2)
    first = stage(cloud(wall), HitboxArrays.empty(1.0), None)
    assert not first.valid and first.reason == "capturing the background (1 of 2 frames)"
    assert not first.to_message().valid and not first.to_message().hitboxes
    assert not stage(cloud(wall), HitboxArrays.empty(1.0), None).valid
    ok = stage(cloud(wall), HitboxArrays.empty(1.0), None)
    assert ok.valid and not len(ok.hitboxes) and ok.counts["background"] == len(wall)
    dark = stage(cloud(wall, valid=0.1), HitboxArrays.empty(1.0), None)
    assert not dark.valid and "10% of the pair's pixels have a depth" in dark.reason
    with pytest.raises(ConfigError, match="occupancy needs a background"):
        UnexplainedOccupancy()
    with pytest.raises(ConfigError, match="roi_min and roi_max go together"):
        UnexplainedParams(roi_min=(0.0, 0.0, 0.0))
    with pytest.raises(ConfigError, match="min_valid_fraction is 2.0"):
        UnexplainedParams(min_valid_fraction=2.0)


def _inside(hb: HitboxArrays, p: np.ndarray) -> bool:
    for a, b, r in zip(hb.p0, hb.p1, hb.radius, strict=True):
        t = float(np.clip((p - a) @ (b - a) / max(float((b - a) @ (b - a)), 1e-12), 0, 1))
        if np.linalg.norm(p - (a + t * (b - a))) <= r:
            return True
    return False


@needs_oakd
@pytest.mark.parametrize("name", ["selfie", "pov_hands"])
def test_real_person_the_network_misses_is_unknown_occupancy(name: str) -> None:
    """OAK-D pairs of a real person (0.35-0.9 m): with the pose network off, the person is
    unknown occupancy where the depth puts them; with it on, their hitboxes explain them."""
    rig = load_calibration(OAKD / "stereodemo_calibration.json")
    left = cv2.imread(str(OAKD / f"{name}_left.png"))
    right = cv2.imread(str(OAKD / f"{name}_right.png"))
    stage = DepthStage(rig)
    res = stage(left, right, stamp_s=0.0, frame_index=0)
    # No recording of the empty room exists: the monitored volume is 1.2 m in front of the
    # camera (camera frame = world), with no background.
    params = UnexplainedParams(roi_min=(-1.0, -1.0, 0.2), roi_max=(1.0, 1.0, 1.2))
    off = UnexplainedOccupancy(params, EMPTY)(res.cloud, HitboxArrays.empty(0.0), None)
    assert off.valid and len(off.hitboxes) >= 1
    # The person's body parts, located from the depth image at known pixels.
    parts = {"selfie": [(375, 150), (420, 380)],    # face, torso
             "pov_hands": [(215, 330), (445, 310)]}[name]  # left hand, right hand
    s = stage.params.scale
    cam = rig.cameras[0]
    for u, v in parts:
        z = float(depth_at(stage.depth(left, right), np.array([[(u + 0.5) * s - 0.5,
                                                              (v + 0.5) * s - 0.5]]),
                           window=7)[0])
        assert 0.3 < z < 0.95
        p = backproject(cam, np.array([[u, v]], float), np.array([z]))[0]
        assert _inside(off.hitboxes, p), (name, (u, v), p)
    # The pose network on the same image, its keypoints lifted by the depth: the person's
    # voxels are now explained and no unknown capsule covers them.
    from perception.builder import RunOptions, make_estimator

    opts = RunOptions()
    est = make_estimator(replace(opts, config=replace(opts.config, input_width=368,
                                                      input_height=208)))
    poses = est.estimate(left).poses
    if name == "pov_hands":
        # Hands alone: the network finds no person here (the case depth exists for).
        assert not poses or max(int((p.confidence > 0).sum()) for p in poses) < 4
        return
    assert poses
    pose = max(poses, key=lambda p: int((p.confidence > 0).sum()))
    uv = pose.keypoints_px
    zk = depth_at(stage.depth(left, right), (uv + 0.5) * s - 0.5, window=7)
    ok = np.isfinite(zk) & (pose.confidence > 0)
    kp = np.zeros((18, 3))
    kp[ok] = backproject(cam, uv[ok], zk[ok])
    sk = Skeleton3D(track_id=1, stamp_s=0.0, frame_index=0, keypoints=kp,
                    covariance=np.tile(np.eye(3) * 0.03 ** 2, (18, 1, 1)),
                    velocity=np.zeros((18, 3)), confidence=np.where(ok, pose.confidence, 0.0),
                    valid=ok)
    on = UnexplainedOccupancy(params, EMPTY)(
        res.cloud, HitboxModel().from_skeletons([sk], 0.0), None)
    assert on.counts["people"] > 100
    for u, v in parts:
        z = float(depth_at(stage.depth(left, right), np.array([[(u + 0.5) * s - 0.5,
                                                              (v + 0.5) * s - 0.5]]),
                           window=7)[0])
        p = backproject(cam, np.array([[u, v]], float), np.array([z]))[0]
        assert not _inside(on.hitboxes, p)
