"""BlazePose landmark refiner: crop geometry, heatmap refinement, fusion, and a real frame."""

from __future__ import annotations

from pathlib import Path
from typing import Literal

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hri.core.errors import InputDataError
from perception.pose.landmarks import (
    LANDMARK_PATHS,
    NET_SIZE,
    LandmarkModel,
    LandmarkRoi,
    _net_to_image,
    fuse_keypoints,
    openpose_hips,
    refine_with_heatmaps,
    to_coco18,
)
from perception.pose.skeleton import CocoPart
from perception.recording import open_recording

BALANCING = Path(__file__).resolve().parents[1] / "datasets" / "pose2sim_balancing"
# shoulders, elbows, wrists, hips, knees, ankles
LIMB_PARTS = [2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]

coord = st.floats(-2000.0, 2000.0)


@given(cx=coord, cy=coord, side=st.floats(20.0, 3000.0), rot=st.floats(-3.1, 3.1),
       u=st.floats(0.0, 255.0), v=st.floats(0.0, 255.0))
def test_roi_maps_its_centre_to_the_input_centre_and_inverts(cx: float, cy: float, side: float,
                                                             rot: float, u: float,
                                                             v: float) -> None:
    roi = LandmarkRoi((cx, cy), side, rot)
    affine = roi.image_to_net()
    centre_net = affine[:, :2] @ np.array([cx, cy]) + affine[:, 2]
    np.testing.assert_allclose(centre_net, [(NET_SIZE - 1) / 2] * 2, atol=1e-6)
    back = _net_to_image(affine, np.array([[u, v]]))
    again = affine[:, :2] @ back[0] + affine[:, 2]
    np.testing.assert_allclose(again, [u, v], atol=1e-6)
    # the crop spans side px of the image: its two edges are side apart
    edges = _net_to_image(affine, np.array([[-0.5, -0.5], [NET_SIZE - 0.5, -0.5]]))
    assert np.linalg.norm(edges[1] - edges[0]) == pytest.approx(side, rel=1e-6)


def test_a_rotated_roi_puts_its_up_direction_at_the_top_of_the_crop() -> None:
    # rotation +90 deg: the crop's up direction is the image's +x
    roi = LandmarkRoi((100.0, 100.0), 256.0, np.pi / 2)
    affine = roi.image_to_net()
    right_of_centre = affine[:, :2] @ np.array([150.0, 100.0]) + affine[:, 2]
    assert right_of_centre[1] < (NET_SIZE - 1) / 2 - 40  # above the crop centre
    assert right_of_centre[0] == pytest.approx((NET_SIZE - 1) / 2, abs=1e-9)


def test_roi_from_box_is_an_upright_square_around_the_box() -> None:
    roi = LandmarkRoi.from_box((10.0, 20.0, 50.0, 220.0))
    assert roi.centre_px == (30.0, 120.0)
    assert roi.side_px == pytest.approx(1.25 * 200.0)
    assert roi.rotation_rad == 0.0


@pytest.mark.parametrize(("box", "message"), [
    ((0.0, 0.0, -5.0, 10.0), "is inverted"),
    ((0.0, float("nan"), 5.0, 10.0), "4 finite numbers"),
    ((3.0, 3.0, 3.0, 3.0), "is empty"),
])
def test_bad_boxes_are_reported(box: tuple[float, float, float, float], message: str) -> None:
    with pytest.raises(InputDataError, match=message):
        LandmarkRoi.from_box(box)


@settings(max_examples=40)
@given(px=st.floats(6.0, 57.0), py=st.floats(6.0, 57.0), dx=st.floats(-5.0, 5.0),
       dy=st.floats(-5.0, 5.0))
def test_heatmap_refinement_finds_a_subcell_peak(px: float, py: float, dx: float,
                                                 dy: float) -> None:
    # one landmark's logit map: a sharp Gaussian peak at map position (px, py) (cell centres
    # at c + 0.5); the regressed point is a few cells off
    rows, cols = np.mgrid[0:64, 0:64]
    dist2 = (cols + 0.5 - px) ** 2 + (rows + 0.5 - py) ** 2
    logits = 12.0 * np.exp(-dist2 / (2 * 0.8**2)) - 8.0
    heatmaps = np.repeat(logits[:, :, None], 2, axis=2)
    regressed = np.array([[(px + dx) * 4.0, (py + dy) * 4.0]] * 2)
    out = refine_with_heatmaps(regressed, heatmaps)
    np.testing.assert_allclose(out, [[px * 4.0, py * 4.0]] * 2, atol=0.35 * 4.0)


def test_a_landmark_off_the_heatmap_is_kept() -> None:
    heatmaps = np.zeros((64, 64, 1))
    off = np.array([[-30.0, 300.0]])
    np.testing.assert_array_equal(refine_with_heatmaps(off, heatmaps), off)


def test_coco18_mapping_neck_and_off_image_parts() -> None:
    rng = np.random.default_rng(3)
    lm = rng.uniform(10.0, 90.0, (33, 2))
    vis = rng.uniform(0.2, 1.0, 33)
    lm[28] = (-40.0, 50.0)  # right ankle outside the 100x100 image
    kp, conf = to_coco18(lm, vis, (100, 100))
    np.testing.assert_array_equal(kp[CocoPart.L_WRIST], lm[15])
    np.testing.assert_array_equal(kp[CocoPart.R_SHOULDER], lm[12])
    np.testing.assert_allclose(kp[CocoPart.NECK], (lm[11] + lm[12]) / 2)
    assert conf[CocoPart.NECK] == min(vis[11], vis[12])
    assert np.isnan(kp[CocoPart.R_ANKLE]).all() and conf[CocoPart.R_ANKLE] == 0.0
    assert np.array_equal(np.isfinite(kp[:, 0]), conf > 0)
    vis[13] = 0.3  # left elbow hidden
    kp, conf = to_coco18(lm, vis, (100, 100), min_visibility=0.5)
    assert np.isnan(kp[CocoPart.L_ELBOW]).all() and conf[CocoPart.L_ELBOW] == 0.0
    assert np.array_equal(np.isfinite(kp[:, 0]), conf >= 0.5)


finite_kp = st.lists(st.tuples(st.floats(0.0, 500.0), st.floats(0.0, 500.0)), min_size=18,
                     max_size=18)


@given(a=finite_kp, b=finite_kp, missing=st.lists(st.booleans(), min_size=18, max_size=18),
       gate=st.floats(0.5, 50.0))
def test_fusion_keeps_the_primary_unless_missing_or_far(a: list[tuple[float, float]],
                                                        b: list[tuple[float, float]],
                                                        missing: list[bool],
                                                        gate: float) -> None:
    p = np.array(a)
    r = np.array(b)
    miss = np.array(missing)
    p[miss] = np.nan
    pc = np.where(miss, 0.0, 0.7)
    rc = np.full(18, 0.9)
    kp, conf = fuse_keypoints(p, pc, r, rc, gate)
    far = np.linalg.norm(np.array(a) - r, axis=1) > gate
    take_r = miss | far
    np.testing.assert_array_equal(kp[take_r], r[take_r])
    np.testing.assert_array_equal(kp[~take_r], p[~take_r])
    np.testing.assert_array_equal(conf, np.where(take_r, 0.9, 0.7))


def test_fusion_leaves_a_part_missing_in_both_missing() -> None:
    p = np.full((18, 2), np.nan)
    kp, conf = fuse_keypoints(p, np.zeros(18), p.copy(), np.zeros(18))
    assert np.isnan(kp).all() and not conf.any()
    with pytest.raises(InputDataError, match="gate_px"):
        fuse_keypoints(p, np.zeros(18), p, np.zeros(18), gate_px=0.0)


def test_openpose_hips_raise_and_widen() -> None:
    kp = np.full((18, 2), np.nan)
    kp[CocoPart.R_SHOULDER], kp[CocoPart.L_SHOULDER] = (40.0, 0.0), (60.0, 0.0)
    kp[CocoPart.R_HIP], kp[CocoPart.L_HIP] = (45.0, 100.0), (55.0, 100.0)
    out = openpose_hips(kp, raise_fraction=0.1, widen_fraction=0.2)
    np.testing.assert_allclose(out[CocoPart.R_HIP], (44.0, 90.0))
    np.testing.assert_allclose(out[CocoPart.L_HIP], (56.0, 90.0))
    np.testing.assert_array_equal(out[CocoPart.R_SHOULDER], kp[CocoPart.R_SHOULDER])
    kp[CocoPart.L_SHOULDER] = np.nan  # incomplete torso: unchanged
    np.testing.assert_array_equal(openpose_hips(kp), kp)


def test_model_errors_name_what_is_accepted(tmp_path: Path) -> None:
    with pytest.raises(InputDataError, match="accepted: 'full', 'heavy'"):
        LandmarkModel("huge")  # type: ignore[arg-type]
    with pytest.raises(InputDataError, match="does not exist; rebuild with"):
        LandmarkModel(tmp_path / "none.tflite")
    with pytest.raises(InputDataError, match="accepted: 'f32', 'bf16'"):
        LandmarkModel("full", precision="f16")  # type: ignore[arg-type]
    with pytest.raises(InputDataError, match=r"min_visibility 1.0; accepted: \[0, 1\)"):
        LandmarkModel("full", min_visibility=1.0)


Frame = tuple[np.ndarray, np.ndarray]


@pytest.fixture(scope="module")
def cam01_frames() -> dict[int, Frame]:
    """cam01 frames 50 (the subject leans, an arm raised) and 99 at 480 px high, with OpenPose's
    subject (18, 2) [px] (NaN where OpenPose has nothing)."""
    if not (BALANCING / "recording.json").is_file():
        pytest.skip("datasets/pose2sim_balancing is not built (tools/setup.sh)")
    rec = open_recording(BALANCING, views=["cam01"])
    out: dict[int, Frame] = {}
    for frame in rec.frames(start=50, stop=100):
        if frame.frame_index not in (50, 99):
            continue
        image = frame.views["cam01"]
        height, width = image.shape[:2]
        small = cv2.resize(image, (round(width * 480 / height), 480),
                           interpolation=cv2.INTER_AREA)
        ref = rec.read_keypoints2d("cam01", frame.frame_index)[0].keypoints.copy()
        seen = ref[:, 2] > 0
        scale = np.array([small.shape[1] / width, 480 / height])
        ref[seen, :2] = (ref[seen, :2] + 0.5) * scale - 0.5
        ref[~seen, :2] = np.nan
        out[frame.frame_index] = (small, ref[:, :2])
    return out


def _box(ref: np.ndarray) -> tuple[float, float, float, float]:
    seen = ref[np.isfinite(ref[:, 0])]
    x0, y0 = seen.min(axis=0)
    x1, y1 = seen.max(axis=0)
    return float(x0), float(y0), float(x1), float(y1)


@pytest.fixture(scope="module")
def model() -> LandmarkModel:
    if not LANDMARK_PATHS["full"].is_file():
        pytest.skip("perception/weights/pose_landmark_full.tflite missing "
                    "(tools/build_landmark_weights.py)")
    return LandmarkModel("full", threads=1)


@pytest.mark.parametrize(("index", "passes"), [(50, 1), (99, 1), (99, 2)])
def test_refine_finds_the_subject_on_a_real_frame(model: LandmarkModel,
                                                  cam01_frames: dict[int, Frame],
                                                  index: int, passes: Literal[1, 2]) -> None:
    image, ref = cam01_frames[index]
    kp, conf = model.refine(image, _box(ref), passes=passes)
    assert kp.shape == (18, 2) and conf.shape == (18,)
    assert np.array_equal(np.isfinite(kp[:, 0]), conf > 0)
    err = np.linalg.norm(kp[LIMB_PARTS] - ref[LIMB_PARTS], axis=1)
    err = err[np.isfinite(ref[LIMB_PARTS, 0])]
    # measured 5.8 and 4.7 px (OpenPose itself is no ground truth): a wrong crop
    # mapping, a mirrored image or a left/right mix-up gives tens of px
    assert np.median(err) < 8.0
    for right, left in ((CocoPart.R_SHOULDER, CocoPart.L_SHOULDER),
                        (CocoPart.R_KNEE, CocoPart.L_KNEE)):
        assert np.linalg.norm(kp[right] - ref[right]) < np.linalg.norm(kp[right] - ref[left])


def test_tracking_roi_follows_the_person(model: LandmarkModel,
                                        cam01_frames: dict[int, Frame]) -> None:
    image, ref = cam01_frames[99]
    seen = ref[np.isfinite(ref[:, 0])]
    first = model.refine_roi(image, LandmarkRoi.from_box(_box(ref)))
    assert first.presence > 0.5 and first.next_roi is not None
    hip_mid = (ref[CocoPart.R_HIP] + ref[CocoPart.L_HIP]) / 2
    # MediaPipe's ROI is centred on the hips and covers the whole body
    assert np.linalg.norm(np.array(first.next_roi.centre_px) - hip_mid) < 25.0
    assert first.next_roi.side_px > np.ptp(seen[:, 1])
    second = model.refine_roi(image, first.next_roi)
    moved = np.linalg.norm(second.keypoints_px[LIMB_PARTS] - first.keypoints_px[LIMB_PARTS],
                           axis=1)
    assert np.nanmedian(moved) < 5.0


def test_refine_accepts_one_or_two_passes(model: LandmarkModel) -> None:
    grey = np.full((480, 270, 3), 128, dtype=np.uint8)
    with pytest.raises(InputDataError, match="passes 3; accepted: 1, 2"):
        model.refine(grey, (10.0, 10.0, 100.0, 300.0), passes=3)  # type: ignore[arg-type]


def test_an_empty_crop_has_no_person(model: LandmarkModel) -> None:
    grey = np.full((480, 270, 3), 128, dtype=np.uint8)
    result = model.refine_roi(grey, LandmarkRoi((135.0, 240.0), 300.0))
    assert result.presence < 0.5
    assert np.isnan(result.keypoints_px).all() and not result.confidence.any()
    assert result.next_roi is None
