from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hri.core.errors import InputDataError
from perception.calibration import CameraModel, Rig, calibrate_stereo, load_calibration
from perception.stereo import (
    RectifiedGeometry,
    SgbmParams,
    StereoRectifier,
    backproject,
    depth_at,
    depth_from_disparity,
    depth_image,
    depth_to_points,
    disparity,
    make_sgbm,
    to_point_cloud,
)

ROOT = Path(__file__).resolve().parents[1]
OAKD = ROOT / "datasets" / "stereodemo_oakd"
OPENCV_DATA = Path("/usr/share/doc/opencv-doc/examples/data")
needs_oakd = pytest.mark.skipif(not (OAKD / "selfie_left.png").is_file(),
                                reason="run `python datasets/build.py` (tools/setup.sh does)")
needs_opencv_doc = pytest.mark.skipif(not (OPENCV_DATA / "aloeGT.png").is_file(),
                                      reason="Debian opencv-doc not installed (tools/setup.sh)")

GEOM = RectifiedGeometry(fx=450.0, fy=450.0, cx_left=300.0, cx_right=290.0, cy=240.0,
                         baseline=0.075, image_size=(640, 480))


@needs_oakd
def test_selfie_person_is_closer_than_the_room() -> None:
    geometry = RectifiedGeometry.from_rig(load_calibration(OAKD / "stereodemo_calibration.json"))
    left = cv2.imread(str(OAKD / "selfie_left.png"))
    right = cv2.imread(str(OAKD / "selfie_right.png"))
    z = depth_image(left, right, geometry)
    face = z[90:210, 320:430]
    torso = z[300:470, 280:560]
    door = z[0:250, 440:520]
    assert np.isfinite(face).mean() > 0.8 and np.isfinite(door).mean() > 0.7
    assert 0.45 < np.nanmedian(face) < 0.8  # an arm's length selfie
    assert 0.5 < np.nanmedian(torso) < 0.9
    assert 1.3 < np.nanmedian(door) < 2.5
    # Keypoint depth lookup on the same image: the nose region, and a pixel off the image.
    d = depth_at(z, np.array([[375.0, 150.0], [-10.0, 5.0], [np.nan, 3.0]]), window=7)
    assert 0.45 < d[0] < 0.8 and np.isnan(d[1]) and np.isnan(d[2])
    pcd = to_point_cloud(z, geometry.K_left, image=left, max_depth=5.0)
    pts = depth_to_points(z, geometry.K_left, max_depth=5.0)
    assert len(pcd.points) == len(pts) > 100_000
    np.testing.assert_allclose(np.asarray(pcd.points), pts)
    assert np.asarray(pcd.colors).shape == (len(pts), 3)


@needs_opencv_doc
def test_aloe_disparity_matches_ground_truth() -> None:
    # Middlebury "Aloe" (OpenCV sample data): full-size ground truth, halved here for speed.
    left = cv2.imread(str(OPENCV_DATA / "aloeL.jpg"))
    right = cv2.imread(str(OPENCV_DATA / "aloeR.jpg"))
    gt = cv2.imread(str(OPENCV_DATA / "aloeGT.png"), cv2.IMREAD_UNCHANGED).astype(np.float32)
    half = (left.shape[1] // 2, left.shape[0] // 2)
    left, right = cv2.resize(left, half, interpolation=cv2.INTER_AREA), cv2.resize(
        right, half, interpolation=cv2.INTER_AREA)
    gt = cv2.resize(gt, half, interpolation=cv2.INTER_NEAREST) / 2
    d = disparity(left, right, make_sgbm(SgbmParams(num_disparities=128, block_size=5)))
    ok = np.isfinite(d) & (gt > 0)
    err = np.abs(d - gt)[ok]
    assert ok.mean() > 0.5
    assert np.median(err) < 0.5
    assert (err > 2).mean() < 0.10


@settings(max_examples=50, deadline=None)
@given(x=st.floats(-1.0, 1.0), y=st.floats(-1.0, 1.0), z=st.floats(0.3, 8.0))
def test_depth_from_disparity_inverts_rectified_projection(x: float, y: float, z: float) -> None:
    u_left = GEOM.fx * x / z + GEOM.cx_left
    u_right = GEOM.fx * (x - GEOM.baseline) / z + GEOM.cx_right
    d = np.array([[u_left - u_right]], dtype=np.float32)
    assert depth_from_disparity(d, GEOM)[0, 0] == pytest.approx(z, rel=1e-5)


def test_invalid_disparity_gives_nan_depth() -> None:
    d = np.array([[np.nan, 10.0, 5.0, 0.0, 20.0]], dtype=np.float32)  # 10 px = the cx offset
    z = depth_from_disparity(d, GEOM)
    assert np.all(np.isnan(z[0, :4]))
    assert z[0, 4] == pytest.approx(450.0 * 0.075 / 10.0)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_depth_to_points_reprojects_to_the_pixel_grid(seed: int) -> None:
    rng = np.random.default_rng(seed)
    depth = rng.uniform(0.5, 4.0, (12, 16)).astype(np.float32)
    depth[rng.random(depth.shape) < 0.2] = np.nan
    K = np.array([[300.0, 0.0, 8.0], [0.0, 310.0, 6.0], [0.0, 0.0, 1.0]])
    pts = depth_to_points(depth, K)
    uv = pts @ K.T
    uv = uv[:, :2] / uv[:, 2:]
    v, u = np.nonzero(np.isfinite(depth))
    np.testing.assert_allclose(uv, np.column_stack([u, v]), atol=1e-6)
    np.testing.assert_allclose(pts[:, 2], depth[v, u], rtol=1e-6)


def test_depth_at_takes_the_median_of_valid_pixels() -> None:
    depth = np.full((20, 20), np.nan, dtype=np.float32)
    depth[8:13, 8:13] = 2.0
    depth[10, 10] = 9.0  # one outlier in the window
    depth[0:3, 0:3] = 1.0
    out = depth_at(depth, np.array([[10.2, 9.8], [1.0, 1.0], [18.0, 18.0]]), window=5)
    assert out[0] == 2.0 and out[1] == 1.0 and np.isnan(out[2])
    with pytest.raises(InputDataError, match="window = 4; accepted: odd"):
        depth_at(depth, np.zeros((1, 2)), window=4)


def test_backproject_inverts_projection() -> None:
    rng = np.random.default_rng(5)
    R, _ = cv2.Rodrigues(rng.normal(size=3))
    cam = CameraModel("c", np.array([[700.0, 0, 320], [0, 700, 240], [0, 0, 1]]),
                      np.array([-0.1, 0.02, 0.0, 0.0]), R, rng.normal(size=3), (640, 480))
    p_cam = np.column_stack([rng.uniform(-0.5, 0.5, 20), rng.uniform(-0.4, 0.4, 20),
                             rng.uniform(1, 4, 20)])
    p_world = (p_cam - cam.t) @ cam.R
    np.testing.assert_allclose(backproject(cam, cam.project(p_world), p_cam[:, 2]), p_world,
                               atol=1e-6)


def test_unrectified_rig_is_refused_by_name() -> None:
    K = np.array([[500.0, 0, 320], [0, 500, 240], [0, 0, 1]])
    R, _ = cv2.Rodrigues(np.array([0.0, 0.1, 0.0]))
    rig = Rig((CameraModel("l", K, np.zeros(0), np.eye(3), np.zeros(3), (640, 480)),
               CameraModel("r", K, np.zeros(0), R, np.array([-0.1, 0, 0]), (640, 480))))
    with pytest.raises(InputDataError, match="not a rectified stereo pair: the cameras are rot"):
        RectifiedGeometry.from_rig(rig)
    with pytest.raises(InputDataError, match="left image is 320x240 but the stereo calibration"):
        depth_image(np.zeros((240, 320), np.uint8), np.zeros((240, 320), np.uint8), GEOM)
    with pytest.raises(InputDataError, match="num_disparities = 50"):
        SgbmParams(num_disparities=50)


@pytest.mark.skipif(not (OPENCV_DATA / "left01.jpg").is_file(), reason="opencv-doc missing")
def test_rectified_chessboard_corners_share_rows() -> None:
    lefts = [OPENCV_DATA / f"left{i:02d}.jpg" for i in (1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14)]
    rights = [Path(str(p).replace("left", "right")) for p in lefts]
    result = calibrate_stereo(lefts, rights, board=(9, 6), square=0.025)
    rect = StereoRectifier(result.rig)
    left, right = rect.rectify(cv2.imread(str(lefts[0]), 0), cv2.imread(str(rights[0]), 0))
    ok_l, c_l = cv2.findChessboardCorners(left, (9, 6))
    ok_r, c_r = cv2.findChessboardCorners(right, (9, 6))
    assert ok_l and ok_r
    c_l, c_r = c_l.reshape(-1, 2), c_r.reshape(-1, 2)
    dv = np.abs(c_l[:, 1] - c_r[:, 1])
    assert np.median(dv) < 0.5 and dv.max() < 1.5
    z = depth_from_disparity((c_l[:, 0] - c_r[:, 0]).astype(np.float32)[None],
                             rect.geometry)
    assert np.all((z > 0.1) & (z < 2.0))  # a hand-held board in front of the pair
