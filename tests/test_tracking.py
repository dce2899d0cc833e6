from __future__ import annotations

import numpy as np
import pytest

from hri.core.errors import InputDataError
from perception.tracking import TrackingParams, ViewTracker, iou, keypoint_box, union_box

W, H = 320, 240


def scene(rng: np.random.Generator, shift: tuple[float, float],
          texture: np.ndarray) -> np.ndarray:
    """A smooth background with a textured 40x90 px 'person' whose top-left is at 60 + shift."""
    img = np.full((H, W, 3), 90, dtype=np.uint8)
    img[:, :, 1] = np.linspace(60, 140, W, dtype=np.uint8)[None, :]
    x, y = int(round(60 + shift[0])), int(round(50 + shift[1]))
    img[y:y + 90, x:x + 40] = texture
    return img


def person_keypoints(shift: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    grid = np.stack(np.meshgrid(np.linspace(64, 96, 3), np.linspace(55, 135, 6)), -1)
    kp = grid.reshape(-1, 2)[:18] + np.array(shift)
    return kp, np.ones(18)


@pytest.fixture()
def texture() -> np.ndarray:
    return np.random.default_rng(0).integers(0, 255, (90, 40, 3), dtype=np.uint8)


@pytest.mark.parametrize("kcf_scale", [1.0, 0.5])
def test_kcf_follows_box_and_keypoints_between_network_passes(texture: np.ndarray,
                                                              kcf_scale: float) -> None:
    # at kcf_scale < 1 the same scene is shown 1/kcf_scale times larger: KCF then works on
    # the image it saw at scale 1, and the box and keypoints come back in full-size pixels
    rng = np.random.default_rng(1)
    k = round(1 / kcf_scale)

    def big(img: np.ndarray) -> np.ndarray:
        return np.repeat(np.repeat(img, k, axis=0), k, axis=1)

    def kps(shift: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
        kp, conf = person_keypoints(shift)
        return (kp + 0.5) * k - 0.5, conf

    tr = ViewTracker("v", TrackingParams(kcf_scale=kcf_scale))
    ids = tr.update(big(scene(rng, (0, 0), texture)), [kps((0, 0))], full_frame=True)
    assert ids == [0]
    kp0 = tr.tracks[0].keypoints_px.copy()
    for i in range(1, 8):
        shift = (3.0 * i, 1.5 * i)
        tr.predict(big(scene(rng, shift, texture)))
        assert not tr.tracks[0].fresh
    moved = tr.tracks[0].keypoints_px - kp0
    np.testing.assert_allclose(moved.mean(axis=0), [21.0 * k, 10.5 * k], atol=3.0 * k)
    # the next network pass finds the person where KCF put the box: same id
    ids = tr.update(big(scene(rng, (24, 12), texture)), [kps((24, 12))], full_frame=False)
    assert ids == [0] and tr.tracks[0].fresh and tr.tracks[0].misses == 0


def test_new_people_sparse_detections_and_dropped_tracks(texture: np.ndarray) -> None:
    rng = np.random.default_rng(2)
    tr = ViewTracker("v", TrackingParams(max_misses=2))
    img = scene(rng, (0, 0), texture)
    far_kp, far_c = person_keypoints((180, 0))
    sparse_c = np.zeros(18)
    sparse_c[:3] = 1
    sparse_kp = np.where(sparse_c[:, None] > 0, far_kp + [0, 60], np.nan)
    ids = tr.update(img, [person_keypoints((0, 0)), (far_kp, far_c), (sparse_kp, sparse_c)],
                    full_frame=True)
    assert ids == [0, 1, -1]  # too few parts to start a track
    # a short occlusion: ROI passes that miss person 1 keep it (KCF holds the box) ...
    for _ in range(2):
        tr.predict(img)
        tr.update(img, [person_keypoints((0, 0))], full_frame=False)
    assert [t.track_id for t in tr.tracks] == [0, 1]
    # ... a third miss drops it; a person coming back gets a new view-local id
    tr.predict(img)
    tr.update(img, [person_keypoints((0, 0))], full_frame=False)
    assert [t.track_id for t in tr.tracks] == [0]
    assert tr.update(img, [person_keypoints((0, 0)), (far_kp, far_c)],
                     full_frame=True) == [0, 2]


def test_boxes() -> None:
    kp = np.array([[10.0, 20.0], [30.0, 60.0], [np.nan, np.nan]])
    box = keypoint_box(kp, np.array([1.0, 1.0, 0.0]), pad=0.1)
    assert box == pytest.approx((8.0, 16.0, 32.0, 64.0))
    assert keypoint_box(kp, np.array([1.0, 0.0, 0.0]), pad=0.1) is None
    assert iou((0, 0, 10, 10), (5, 0, 15, 10)) == pytest.approx(1 / 3)
    assert union_box([(10, 10, 20, 30), (40, 5, 50, 25)], 0.0, 100, 100) == (10, 5, 50, 30)
    assert union_box([(-10, -10, 20, 30)], 0.5, 25, 100) == (0.0, 0.0, 25.0, 50.0)
    assert union_box([], 0.1, 10, 10) is None
    with pytest.raises(InputDataError, match="min_iou is 1.5"):
        TrackingParams(min_iou=1.5)
