from __future__ import annotations

import shutil
from dataclasses import replace
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pytest

from hri.cli.main import main
from hri.core.errors import InputDataError
from hri.core.messages import KEYPOINT_NAMES
from perception.association import Observation, TrackPrediction
from perception.builder import RunOptions, make_estimators
from perception.calibration import CameraModel
from perception.people import (
    BONES,
    PROFILES,
    REACH_M,
    PeopleConfig,
    PeoplePipeline,
    PeopleResult,
    Tracks3D,
    bones_plausible,
    fill_from_depth,
    look_at_point,
    reach_plausible,
)
from perception.recording import TRC_TO_COCO18, RigFrame, open_recording
from perception.triangulation import Triangulated

ROOT = Path(__file__).resolve().parents[1]
REC = ROOT / "datasets" / "pose2sim_balancing"
VIEWS = ("cam01", "cam04")


@pytest.fixture(scope="module")
def real_frames() -> list[RigFrame]:
    rec = open_recording(REC, views=VIEWS)
    return list(rec.frames(stop=3))


@pytest.fixture(scope="module")
def pipeline_and_results(real_frames: list[RigFrame]) -> tuple[PeoplePipeline, list[PeopleResult]]:
    rec = open_recording(REC, views=VIEWS)
    # the OpenPose-style network's own keypoints (MoveNet crops: tests/test_topdown.py)
    opts = RunOptions(threads=1, workers=2, config=PROFILES["openpose"])
    with PeoplePipeline(rec.rig, make_estimators(opts), opts.config) as pipe:
        results = [pipe.step(f) for f in real_frames]
    return pipe, results


def test_subject_found_near_reference_with_stable_id(
        pipeline_and_results: tuple[PeoplePipeline, list[PeopleResult]]) -> None:
    pipe, results = pipeline_and_results
    rec = open_recording(REC, views=VIEWS)
    names, ref = rec.reference_world()
    ids = [r.subject_id for r in results]
    assert ids[0] is not None and len(set(ids)) == 1
    for i, r in enumerate(results):
        assert r.skipped == ""
        subj = next(s for s in r.skeletons.skeletons if s.track_id == r.subject_id)
        assert subj.frame_index == i and subj.stamp_s == pytest.approx(i / 60)
        errs = [np.linalg.norm(subj.keypoints[KEYPOINT_NAMES.index(c)] - ref[i, names.index(t)])
                for t, c in TRC_TO_COCO18.items() if subj.valid[KEYPOINT_NAMES.index(c)]]
        assert len(errs) >= 8
        assert np.median(errs) < 0.12  # metres; the full eval reports the real figure
        assert np.all(np.linalg.eigvalsh(subj.covariance[subj.valid]) > 0)
    # frame 0: no tracks anywhere, so the network sees both views (full images); then the
    # default "alternate" schedule gives it one view per frame, in turn
    assert pipe.config.schedule == "alternate"
    assert [set(r.network_views) for r in results] == [{"cam01", "cam04"}, {"cam04"}, {"cam01"}]
    assert pipe.counters["network_passes"] == 4 and pipe.counters["full_frame_passes"] == 2


def test_look_at_point_is_inside_the_camera_ring() -> None:
    rig = open_recording(REC).rig
    centre = look_at_point(list(rig))
    ring = rig.centres_world()
    assert np.linalg.norm(centre[:2] - ring[:, :2].mean(0)) < 1.5
    assert 0.0 < centre[2] < 2.0


def test_bad_frames_are_counted_and_skipped(
        pipeline_and_results: tuple[PeoplePipeline, list[PeopleResult]],
        real_frames: list[RigFrame]) -> None:
    pipe, _ = pipeline_and_results
    good = real_frames[-1]
    cam01 = good.views["cam01"]
    bad: list[tuple[dict[str, Any], str]] = [
        ({"cam01": cam01[:100], "cam04": good.views["cam04"]}, "is 1080x100, expected 1080x1920"),
        ({"cam01": np.zeros((0, 0, 3), np.uint8), "cam04": good.views["cam04"]},
         "not a non-empty (H, W, 3) uint8 image"),
        ({"cam01": cam01.astype(np.float32), "cam04": good.views["cam04"]}, "uint8"),
        ({"cam04": good.views["cam04"]}, "view 'cam01' is missing"),
    ]
    before = pipe.counters["skipped"]
    for k, (views, why) in enumerate(bad):
        res = pipe.step(RigFrame(views=views, stamp_s=good.stamp_s + (k + 1) / 60,
                                 frame_index=good.frame_index + k + 1))
        assert why in res.skipped
        assert res.skeletons.skeletons == ()
    res = pipe.step(replace(good, stamp_s=good.stamp_s - 1.0))  # time going backwards
    assert "before the previous frame's" in res.skipped
    assert pipe.counters["skipped"] == before + len(bad) + 1
    # the run goes on: frames at the working size are accepted as well as native ones
    small = {c.name: np.asarray(cv2.resize(good.views[c.name], c.image_size), np.uint8)
             for c in pipe.cameras}
    res = pipe.step(replace(good, views=small, stamp_s=good.stamp_s + 0.1,
                            frame_index=good.frame_index + 6))
    assert res.skipped == "" and res.subject_id is not None


def test_config_is_validated() -> None:
    with pytest.raises(InputDataError, match="schedule 'sometimes'; accepted: 'all', 'alternate'"):
        PeopleConfig(schedule="sometimes")  # type: ignore[arg-type]


def test_truncated_or_corrupt_video_is_a_clear_error(tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    rec = tmp_path / "rec"
    shutil.copytree(REC, rec, ignore=shutil.ignore_patterns("keypoints2d", "*.mp4"))
    for v in ("cam01", "cam02", "cam03"):
        (rec / "videos" / f"{v}.mp4").symlink_to(REC / "videos" / f"{v}.mp4")
    # cam04 truncated to 3 frames (the recording says 100)
    cap = cv2.VideoCapture(str(REC / "videos" / "cam04.mp4"))
    out = cv2.VideoWriter(str(rec / "videos" / "cam04.mp4"), cv2.VideoWriter.fourcc(*"mp4v"),
                          60.0, (1088, 1920))
    for _ in range(3):
        ok, img = cap.read()
        assert ok
        out.write(img)
    out.release()
    cap.release()
    code = main(["eval", "perception", "--recording", str(rec), "--views", "cam01,cam04",
                 "--frames", "2"])
    assert code == 2
    assert "has 3 frames but recording.json says frame_count = 100" in capsys.readouterr().err
    (rec / "videos" / "cam04.mp4").write_bytes(b"\x00garbage" * 100)
    code = main(["eval", "perception", "--recording", str(rec), "--views", "cam01,cam04",
                 "--frames", "2"])
    assert code == 2
    assert "cam04.mp4" in capsys.readouterr().err


_BODY = np.random.default_rng(0).uniform([-0.2, -0.15, 0.0], [0.2, 0.15, 1.7], size=(18, 3))


def _seen(centre: tuple[float, float], rng: np.random.Generator) -> Triangulated:
    """A person's 18 keypoints around centre, 1 cm measurement noise (its covariance)."""
    body = _BODY + rng.normal(0.0, 0.01, size=(18, 3))
    pts = body + np.array([centre[0], centre[1], 0.0])
    return Triangulated(points=pts, covariance=np.tile(np.eye(3) * 1e-4, (18, 1, 1)),
                        valid=np.ones(18, bool), inliers=np.ones((2, 18), bool),
                        reproj_px=np.zeros((2, 18)), confidence=np.full(18, 0.8))


def test_ids_survive_occlusion_and_reentry_and_subject_is_latched() -> None:
    rng = np.random.default_rng(4)
    people = Tracks3D(PeopleConfig(lost_s=0.5, reid_s=5.0, reid_m=0.8), np.zeros(3))
    for i in range(30):  # bystander first (id 0), subject near the rig centre (id 1)
        t = i / 60
        preds = people.predict(t)
        ids = [p.track_id for p in preds]
        fused = [(ids[0] if ids else None, _seen((3.0, 0.0), rng), 2),
                 (ids[1] if len(ids) > 1 else None, _seen((0.2, 0.0), rng), 2)]
        people.update(t, fused)
    assert people.subject_id == 1
    assert [s.track_id for s in people.publish(29 / 60, 29).skeletons] == [0, 1]
    for i in range(30, 90):  # the subject is hidden for a second; the bystander stays
        t = i / 60
        people.predict(t)
        people.update(t, [(0, _seen((3.0, 0.0), rng), 2)])
        assert people.subject_id == 1  # never handed to the bystander
    assert [s.track_id for s in people.publish(89 / 60, 89).skeletons] == [0]
    t = 90 / 60
    people.predict(t)
    people.update(t, [(0, _seen((3.0, 0.0), rng), 2), (None, _seen((0.4, 0.2), rng), 2),
                      (None, _seen((1.6, 1.8), rng), 3)])
    published = people.publish(t, 90)
    assert [s.track_id for s in published.skeletons] == [0, 1, 2]  # re-entry keeps id 1
    assert people.counters == {"tracks_started": 4, "reidentified": 1}
    assert people.subject_id == 1
    # a single-view "person" never starts a track
    people.update(t + 0.01, [(None, _seen((-2.0, -2.0), rng), 1)])
    assert len(people.tracks) == 3


def test_a_track_whose_keypoints_aged_out_is_continued_by_the_same_person() -> None:
    # Kalman keypoints expire after max_age_s (0.1 s) but the track lives until lost_s: in
    # between it has nothing to reproject, so the person comes back as a "new" group
    rng = np.random.default_rng(5)
    cfg = PeopleConfig()  # max_age_s 0.1 s < lost_s 0.5 s
    people = Tracks3D(cfg, np.zeros(3))
    for i in range(10):
        people.predict(i / 60)
        ids = [p.track_id for p in people.tracks]
        people.update(i / 60, [(ids[0] if ids else None, _seen((0.2, 0.0), rng), 2)])
    assert people.subject_id == 0
    t = 20 / 60  # 10 frames unseen: 0.17 s > max_age_s, < lost_s
    preds = people.predict(t)
    assert len(preds) == 1 and not preds[0].valid.any()
    people.update(t, [(None, _seen((0.3, 0.1), rng), 2), (None, _seen((2.5, 0.0), rng), 2)])
    published = people.publish(t, 20)
    assert sorted(s.track_id for s in published.skeletons) == [0, 1]  # 0 continues, 1 is new
    assert people.subject_id == 0
    assert people.counters == {"tracks_started": 3, "reidentified": 1}


def test_single_view_keypoints_take_depth_from_the_depth_map() -> None:
    R = np.eye(3)
    cam = CameraModel("left", np.array([[400.0, 0, 320], [0, 400, 240], [0, 0, 1]]),
                      np.zeros(5), R, np.array([0.1, -0.2, 0.0]), (640, 480))
    rng = np.random.default_rng(8)
    p_world = np.column_stack([rng.uniform(-0.5, 0.5, 18), rng.uniform(-0.4, 0.4, 18),
                               rng.uniform(1.0, 3.0, 18)])
    uv = cam.project(p_world)
    z = cam.to_camera(p_world)[:, 2]
    depth = np.zeros((480, 640), np.float32)  # 0 = no depth
    for (u, v), zi in zip(np.round(uv).astype(int), z, strict=True):
        depth[v - 1:v + 2, u - 1:u + 2] = zi
    conf = np.ones(18)
    uv_obs = uv.copy()
    uv_obs[3] = np.nan
    conf[3] = 0.0
    got = fill_from_depth(None, cam, Observation(uv_obs, conf), depth, 0.02, 1.0)
    assert got.valid.tolist() == [i != 3 for i in range(18)]
    ok = got.valid
    np.testing.assert_allclose(got.points[ok], p_world[ok], atol=2e-3 * 3.0)
    # the uncertainty is largest along the viewing ray (z of this camera) and grows with z
    sd = np.sqrt(np.diagonal(got.covariance[ok], axis1=1, axis2=2))
    assert np.all(sd[:, 2] > sd[:, 0])
    np.testing.assert_allclose(sd[:, 2], 0.02 * z[ok], rtol=1e-6)  # depth map is float32
    assert np.all(np.isfinite(got.points)) and got.points[3].tolist() == [0.0, 0.0, 0.0]
    # keypoints already triangulated are kept; a pixel without depth stays invalid
    depth[:, :] = 0.0
    again = fill_from_depth(got, cam, Observation(uv, np.ones(18)), depth, 0.02, 1.0)
    assert again.valid.tolist() == got.valid.tolist()
    np.testing.assert_array_equal(again.points, got.points)


def _reference_skeleton() -> Triangulated:
    """The Balancing reference skeleton of frame 0 as a triangulation (COCO-18 order)."""
    rec = open_recording(REC, views=VIEWS)
    names, ref = rec.reference_world()
    pts = np.zeros((len(KEYPOINT_NAMES), 3))
    valid = np.zeros(len(KEYPOINT_NAMES), dtype=bool)
    for trc, coco in TRC_TO_COCO18.items():
        if trc in names and np.isfinite(ref[0, names.index(trc)]).all():
            k = KEYPOINT_NAMES.index(coco)
            pts[k], valid[k] = ref[0, names.index(trc)], True
    n = len(valid)
    return Triangulated(points=pts, covariance=np.tile(np.eye(3) * 1e-4, (n, 1, 1)),
                        valid=valid, inliers=np.tile(valid, (2, 1)),
                        reproj_px=np.zeros((2, n)), confidence=np.where(valid, 0.8, 0.0))


def test_a_real_skeleton_keeps_every_segment() -> None:
    tri = _reference_skeleton()
    checked = [(a, b) for a, b, _, _ in BONES if tri.valid[a] and tri.valid[b]]
    assert len(checked) >= 8  # the reference defines most segments
    out = bones_plausible(tri)
    np.testing.assert_array_equal(out.valid, tri.valid)


def test_a_keypoint_from_someone_else_breaks_its_segments_and_goes() -> None:
    tri = _reference_skeleton()
    r_wrist = KEYPOINT_NAMES.index("r_wrist")
    r_elbow = KEYPOINT_NAMES.index("r_elbow")
    assert tri.valid[r_wrist] and tri.valid[r_elbow]
    moved = tri.points.copy()
    moved[r_wrist] += np.array([1.2, 0.0, 0.0])  # a forearm of over a metre
    out = bones_plausible(replace(tri, points=moved))
    assert not out.valid[r_wrist] and out.valid[r_elbow]
    assert out.valid.sum() == tri.valid.sum() - 1
    # an elbow that breaks both of its segments goes, not the wrist or the shoulder
    moved = tri.points.copy()
    moved[r_elbow] += np.array([0.0, 0.0, 0.9])
    out = bones_plausible(replace(tri, points=moved))
    assert not out.valid[r_elbow] and out.valid[r_wrist]


def test_the_reach_table_is_a_metric_of_the_limb_chains() -> None:
    """Symmetric, zero on the diagonal, the triangle inequality holds, and each bone's own
    upper bound is its reach (no shorter path through other limbs)."""
    np.testing.assert_array_equal(REACH_M, REACH_M.T)
    np.testing.assert_array_equal(np.diag(REACH_M), 0.0)
    assert np.isfinite(REACH_M).all()
    via = REACH_M[:, :, None] + REACH_M[None, :, :]  # i -> k -> j
    assert np.all(REACH_M[:, None, :] <= via.transpose(0, 2, 1).min(axis=2)[:, None, :] + 1e-12)
    for a, b, _, hi in BONES:
        assert REACH_M[a, b] == pytest.approx(hi)


def test_a_real_skeleton_is_within_reach_of_itself() -> None:
    tri = _reference_skeleton()
    out = reach_plausible(tri)
    np.testing.assert_array_equal(out.valid, tri.valid)


def test_a_lone_keypoint_out_of_reach_goes_even_without_its_neighbours() -> None:
    """Two views' wrong elbows can agree epipolar-wise; with shoulder and wrist missing the
    bone test cannot see it, the distance to the neck (or to the track's prediction) can."""
    tri = _reference_skeleton()
    k = {n: KEYPOINT_NAMES.index(n) for n in ("neck", "r_shoulder", "r_elbow", "r_wrist")}
    valid = tri.valid.copy()
    valid[[k["r_shoulder"], k["r_wrist"]]] = False
    base = replace(tri, valid=valid)
    if not base.valid[k["neck"]]:  # the reference may lack a neck: put it mid-shoulder
        pts = base.points.copy()
        pts[k["neck"]] = 0.5 * (tri.points[k["r_shoulder"]]
                                + tri.points[KEYPOINT_NAMES.index("l_shoulder")])
        valid = base.valid.copy()
        valid[k["neck"]] = True
        base = replace(base, points=pts, valid=valid)
    assert bones_plausible(base).valid[k["r_elbow"]]
    assert reach_plausible(base).valid[k["r_elbow"]]
    moved = base.points.copy()
    away = base.points[k["r_elbow"]] - base.points[k["neck"]]
    moved[k["r_elbow"]] += 0.8 * away / np.linalg.norm(away)  # farther than any arm reaches
    out = reach_plausible(replace(base, points=moved))
    assert not out.valid[k["r_elbow"]]
    assert out.valid.sum() == base.valid.sum() - 1
    # the same elbow alone in this frame, but the track still predicts the neck
    alone = np.zeros_like(base.valid)
    alone[k["r_elbow"]] = True
    only = replace(base, points=moved, valid=alone)
    assert reach_plausible(only).valid[k["r_elbow"]]  # nothing to compare with
    track = TrackPrediction(0, base.points, base.valid)
    assert not reach_plausible(only, track).valid[k["r_elbow"]]
