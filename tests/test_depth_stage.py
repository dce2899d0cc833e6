"""The depth stage: SGBM accuracy on OpenCV's aloe pair, world clouds of real OAK-D pairs."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np
import pytest

from hri.core.errors import ConfigError, InputDataError
from hri.evaluation.stereo import OPENCV_DATA, aloe_accuracy, disparity_accuracy
from perception.calibration import CameraModel, Rig, load_calibration
from perception.depth.stage import DepthParams, DepthStage
from perception.stereo import SgbmParams

ROOT = Path(__file__).resolve().parents[1]
OAKD = ROOT / "datasets" / "stereodemo_oakd"
needs_oakd = pytest.mark.skipif(not (OAKD / "selfie_left.png").is_file(),
                                reason="run `python datasets/build.py` (tools/setup.sh does)")
needs_aloe = pytest.mark.skipif(not (OPENCV_DATA / "aloeGT.png").is_file(),
                                reason="Debian opencv-doc not installed (tools/setup.sh)")


@needs_aloe
def test_aloe_bad_pixel_rate_at_the_stage_scale() -> None:
    # Measured: 3.5 % of the estimated pixels off by > 2 px, 86 % of the ground truth
    # estimated (76 % in the search band plain SGBM leaves empty), at the stage's scale 0.5.
    acc = aloe_accuracy()
    assert acc.scale == DepthParams().scale and acc.image_size == (641, 555)
    assert acc.bad_rate < 0.045
    assert acc.density > 0.8 and acc.density_band > 0.7
    assert acc.median_error_px < 0.3
    assert acc.bad_rate_missing_as_bad == pytest.approx(
        acc.bad_rate * acc.density + 1 - acc.density)


@needs_aloe
def test_a_shifted_pair_scores_badly() -> None:
    # The score can fail: the right image moved by 6 px makes every disparity 6 px off.
    left = cv2.imread(str(OPENCV_DATA / "aloeL.jpg"))
    right = cv2.imread(str(OPENCV_DATA / "aloeR.jpg"))
    gt = cv2.imread(str(OPENCV_DATA / "aloeGT.png"), cv2.IMREAD_UNCHANGED)
    shifted = np.roll(right, 12, axis=1)
    acc = disparity_accuracy(left, shifted, gt, scale=0.5,
                             sgbm=replace(DepthParams().sgbm, num_disparities=128))
    assert acc.bad_rate > 0.8
    with pytest.raises(InputDataError, match="but the ground truth is 1282x1110"):
        disparity_accuracy(left[:10], right, gt, scale=0.5, sgbm=SgbmParams())


def _posed(rig: Rig, R: np.ndarray, c: np.ndarray) -> Rig:
    """The same pair moved: world → left camera rotation R, left centre c [m, world]."""
    cams = []
    for cam in rig:
        c_cam = -cam.R.T @ cam.t  # centre in the old world (= the left camera frame)
        cams.append(CameraModel(cam.name, cam.K, cam.dist, R, -R @ (c + R.T @ c_cam),
                                cam.image_size))
    return Rig(tuple(cams), rig.source)


@needs_oakd
def test_selfie_cloud_is_posed_in_the_world() -> None:
    rig = load_calibration(OAKD / "stereodemo_calibration.json")
    left = cv2.imread(str(OAKD / "selfie_left.png"))
    right = cv2.imread(str(OAKD / "selfie_right.png"))
    here = DepthStage(rig)(left, right, stamp_s=2.5, frame_index=7)
    R, _ = cv2.Rodrigues(np.array([0.3, -0.2, 0.1]))
    c = np.array([1.0, -2.0, 1.5])
    there = DepthStage(_posed(rig, R, c))(left, right, stamp_s=2.5, frame_index=7)
    a, b = here.cloud, there.cloud
    assert (a.stamp_s, a.frame_index, a.voxel_size) == (2.5, 7, 0.05)
    assert 0.7 < a.valid_fraction == pytest.approx(b.valid_fraction)
    np.testing.assert_allclose(b.viewpoint, c, atol=1e-9)
    # Voxel grids differ between the frames, so compare the clouds' extents, not points.
    moved = a.points.astype(np.float64) @ R + c  # p_world = Rᵀ p_cam + c, row-wise
    np.testing.assert_allclose(np.median(b.points, axis=0), np.median(moved, axis=0),
                               atol=0.05)
    assert abs(len(b.points) - len(a.points)) < 0.1 * len(a.points)
    # The person (face, torso) sits 0.45-0.9 m from the camera, the room beyond 1.3 m.
    z = here.depth
    assert 0.45 < np.nanmedian(z[45:105, 160:215]) < 0.8
    assert 1.3 < np.nanmedian(z[0:125, 220:260]) < 2.5


@needs_oakd
def test_stage_refuses_bad_input_by_name() -> None:
    rig = load_calibration(OAKD / "stereodemo_calibration.json")
    stage = DepthStage(rig)
    img = np.zeros((240, 320, 3), np.uint8)
    with pytest.raises(InputDataError, match="left stereo image is 320x240 but the pair's "
                                             "calibration is 640x480"):
        stage(img, img, stamp_s=0.0, frame_index=0)
    with pytest.raises(ConfigError, match=r"depth scale is 1.5; accepted: \(0, 1\]"):
        DepthParams(scale=1.5)
    with pytest.raises(ConfigError, match="0 < min_depth < max_depth"):
        DepthParams(min_depth=2.0, max_depth=1.0)
    rotated = Rig((rig.cameras[0], replace(rig.cameras[1], R=cv2.Rodrigues(
        np.array([0.0, 0.1, 0.0]))[0])))
    with pytest.raises(InputDataError, match="not a rectified stereo pair"):
        DepthStage(rotated)
