from __future__ import annotations

import json
import shutil
from pathlib import Path

import cv2
import numpy as np
import pytest

from hri.core.errors import InputDataError
from perception.calibration import load_calibration, save_pose2sim_toml
from perception.recording import (
    BODY25_TO_COCO18,
    RigFrame,
    open_recording,
    read_openpose_json,
    read_trc,
)

ROOT = Path(__file__).resolve().parents[1]
BALANCING = ROOT / "datasets" / "pose2sim_balancing"
STEREO_CAL = ROOT / "datasets" / "stereodemo_oakd" / "stereodemo_calibration.json"
needs_balancing = pytest.mark.skipif(
    not (BALANCING / "videos" / "cam04.mp4").is_file(),
    reason="run `python datasets/build.py` (tools/setup.sh does) to build the videos")


def _copy_recording(tmp: Path, views: tuple[str, ...] = ("cam01", "cam03")) -> Path:
    """A small copy of the Balancing recording: two views, symlinked videos."""
    out = tmp / "rec"
    (out / "videos").mkdir(parents=True)
    meta = json.loads((BALANCING / "recording.json").read_text())
    meta["views"] = list(views)
    meta["videos"] = {v: f"videos/{v}.mp4" for v in views}
    for v in views:
        (out / "videos" / f"{v}.mp4").symlink_to(BALANCING / "videos" / f"{v}.mp4")
    shutil.copy(BALANCING / "calibration.toml", out / "calibration.toml")
    (out / "recording.json").write_text(json.dumps(meta))
    return out


@needs_balancing
def test_balancing_recording_yields_synchronised_frames() -> None:
    rec = open_recording(BALANCING, views=["cam04", "cam01"])
    assert rec.views == ("cam04", "cam01") and rec.rig.names == ("cam04", "cam01")
    frames = list(rec.frames(stop=3))
    assert [f.frame_index for f in frames] == [0, 1, 2]
    assert [f.stamp_s for f in frames] == pytest.approx([0.0, 1 / 60, 2 / 60])
    f = frames[0]
    assert isinstance(f, RigFrame) and f.names == ("cam04", "cam01")
    assert f.views["cam04"].shape == (1920, 1088, 3) and f.views["cam01"].shape == (1920, 1080, 3)
    assert not np.array_equal(frames[0].views["cam01"], frames[2].views["cam01"])
    assert rec.counters.delivered == 3 and rec.counters.skipped == 0


@needs_balancing
def test_calibration_with_wrong_image_size_is_refused(tmp_path: Path) -> None:
    rec = _copy_recording(tmp_path)
    rig = load_calibration(rec / "calibration.toml")
    # The original Pose2Sim calibration says 1088 wide for every camera.
    rig = type(rig)(tuple(c.with_image_size(1088, 1920) for c in rig))
    save_pose2sim_toml(rec / "calibration.toml", rig)
    with pytest.raises(InputDataError) as err:
        open_recording(rec)
    assert str(err.value) == ("calibration for camera 'cam01' has image size 1088x1920 but the "
                              "video is 1080x1920")


@needs_balancing
def test_calibration_missing_a_camera_is_refused(tmp_path: Path) -> None:
    rec = _copy_recording(tmp_path)
    rig = load_calibration(rec / "calibration.toml").renamed({"cam03": "cam_03"})
    save_pose2sim_toml(rec / "calibration.toml", rig)
    with pytest.raises(InputDataError, match=r"no camera for view\(s\) 'cam03'; it has 'cam01'"):
        open_recording(rec)


@needs_balancing
@pytest.mark.parametrize("damage", ["truncate", "garbage"])
def test_broken_mp4_is_refused_at_open(tmp_path: Path, damage: str) -> None:
    rec = _copy_recording(tmp_path)
    video = rec / "videos" / "cam03.mp4"
    data = video.read_bytes()
    video.unlink()
    rng = np.random.default_rng(3)
    video.write_bytes(data[: len(data) // 3] if damage == "truncate" else rng.bytes(20_000))
    with pytest.raises(InputDataError, match="cam03.mp4.*not a readable video"):
        open_recording(rec)


def _synthetic(tmp: Path, layout: str = "one-video-per-view", frames: int = 12,
               size: tuple[int, int] = (640, 480)) -> Path:
    """A recording written here: MJPG AVI per view with the stereodemo calibration."""
    out = tmp / "syn"
    (out / "videos").mkdir(parents=True)
    shutil.copy(STEREO_CAL, out / "calibration.json")
    rng = np.random.default_rng(7)
    w, h = size
    names = ["left", "right"]
    files = {"stereo": "videos/stereo.avi"} if layout == "side-by-side" else {
        v: f"videos/{v}.avi" for v in names}
    writers = {k: cv2.VideoWriter(str(out / p), cv2.VideoWriter_fourcc(*"MJPG"), 10,
                                  (2 * w, h) if layout == "side-by-side" else (w, h))
               for k, p in files.items()}
    for i in range(frames):
        for wr in writers.values():
            img = rng.integers(0, 255, (h, 2 * w if layout == "side-by-side" else w, 3), np.uint8)
            img[:, :w] = i * 10 % 255  # left half: brightness encodes the frame index
            wr.write(img)
    for wr in writers.values():
        wr.release()
    meta = {"name": "syn", "fps": 10, "frame_count": frames, "views": names, "layout": layout,
            "videos": files, "calibration": "calibration.json", "licence": "CC0 (test data)",
            "source": {"videos": "written by the test"}}
    (out / "recording.json").write_text(json.dumps(meta))
    return out


def test_side_by_side_video_is_split_into_two_views(tmp_path: Path) -> None:
    rec = open_recording(_synthetic(tmp_path, "side-by-side"))
    frames = list(rec.frames())
    assert len(frames) == 12 and rec.counters.truncated_at is None
    f = frames[5]
    assert f.views["left"].shape == f.views["right"].shape == (480, 640, 3)
    assert abs(float(f.views["left"].mean()) - 50) < 3  # the left half, frame 5
    assert abs(float(f.views["right"].mean()) - 127) < 10  # the noisy right half


def test_truncated_avi_ends_the_run_with_a_count(tmp_path: Path) -> None:
    root = _synthetic(tmp_path)
    video = root / "videos" / "right.avi"
    data = video.read_bytes()
    video.write_bytes(data[: len(data) // 2])
    rec = open_recording(root)
    frames = list(rec.frames())  # must not raise
    assert 0 < len(frames) < 12
    assert rec.counters.truncated_at == len(frames)
    assert "'right' ended at frame" in rec.counters.notes[0]


def test_image_sequence_with_a_wrong_size_frame_is_counted_and_skipped(tmp_path: Path) -> None:
    root = _synthetic(tmp_path, frames=6)
    seq = root / "videos" / "leftseq"
    seq.mkdir()
    for i in range(6):
        h = 400 if i == 2 else 480
        cv2.imwrite(str(seq / f"{i:03d}.png"), np.full((h, 640, 3), 20 * i, np.uint8))
    meta = json.loads((root / "recording.json").read_text())
    meta["videos"]["left"] = "videos/leftseq/%03d.png"
    (root / "recording.json").write_text(json.dumps(meta))
    rec = open_recording(root)
    frames = list(rec.frames())
    assert [f.frame_index for f in frames] == [0, 1, 3, 4, 5]
    assert rec.counters.wrong_size == 1
    assert "frame 2: view 'left' is 640x400, expected 640x480" in rec.counters.notes


def test_bad_metadata_is_refused(tmp_path: Path) -> None:
    root = _synthetic(tmp_path, frames=3)
    meta = json.loads((root / "recording.json").read_text())
    with pytest.raises(InputDataError, match="no recording.json"):
        open_recording(tmp_path)
    for key, value, message in [("fps", -1, "fps = -1.0; accepted"),
                                ("layout", "top-bottom", "layout 'top-bottom'; accepted"),
                                ("frame_count", 50, "has 3 frames but recording.json says")]:
        (root / "recording.json").write_text(json.dumps({**meta, key: value}))
        with pytest.raises(InputDataError, match=message):
            open_recording(root)
    (root / "recording.json").write_text(json.dumps(meta))
    with pytest.raises(InputDataError, match="has no view.*'centre'"):
        open_recording(root, views=["centre"])


@needs_balancing
def test_trc_reference_skeleton() -> None:
    trc = read_trc(BALANCING / "reference" / "Balancing_for_IK.trc")
    assert trc.positions.shape == (100, 21, 3) and trc.units_in_file == "m"
    assert trc.data_rate_hz == 60 and trc.times_s[1] - trc.times_s[0] == pytest.approx(1 / 60)
    # Y-up: the head is above the ankles by a standing person's height.
    lower_ankle = np.minimum(trc.marker("RAnkle")[:, 1], trc.marker("LAnkle")[:, 1])
    rise = trc.marker("Head")[:, 1] - lower_ankle
    assert np.all((rise > 1.3) & (rise < 1.9))
    shin = np.linalg.norm(trc.marker("RKnee") - trc.marker("RAnkle"), axis=1)
    assert np.all((shin > 0.3) & (shin < 0.55))
    with pytest.raises(InputDataError, match="no marker 'Tail'"):
        trc.marker("Tail")


def test_trc_in_millimetres_is_converted(tmp_path: Path) -> None:
    p = tmp_path / "mm.trc"
    p.write_text("PathFileType\t4\t(X/Y/Z)\tx.trc\n"
                 "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n100\t100\t2\t1\tmm\n"
                 "Frame#\tTime\tA\t\t\n\t\tX1\tY1\tZ1\n1\t0.0\t1000\t20\t\n2\t0.01\t5\t6\t7\n")
    trc = read_trc(p)
    np.testing.assert_allclose(trc.positions[1, 0], [0.005, 0.006, 0.007])
    assert np.isnan(trc.positions[0, 0, 2]) and trc.positions[0, 0, 0] == 1.0


@needs_balancing
def test_openpose_keypoints_follow_the_subject() -> None:
    rec = open_recording(BALANCING, views=["cam01"])
    raw = read_openpose_json(rec.keypoints2d_path("cam01", 0))
    assert len(raw) >= 1 and raw[0].keypoints.shape == (25, 3)
    with pytest.raises(InputDataError, match="has 25 keypoints but COCO has 18"):
        raw[0].coco18("COCO")
    people = rec.read_keypoints2d("cam01", 0)
    coco = people[0].keypoints
    assert coco.shape == (18, 3)
    assert BODY25_TO_COCO18[8] == 9  # COCO r_hip is BODY_25 RHip (8 is MidHip)
    nose, r_ankle, l_ankle = coco[0], coco[10], coco[13]
    assert nose[2] > 0.3 and r_ankle[2] > 0.3 and nose[1] < r_ankle[1]  # image v points down
    # cam01 sees the subject from the front: the right shoulder is on the image's left, and
    # shoulders sit between the nose and the ankles.
    r_sho, l_sho = coco[2], coco[5]
    assert r_sho[0] < l_sho[0]
    assert nose[1] < r_sho[1] < r_ankle[1] and nose[1] < l_sho[1] < l_ankle[1]
    w, h = rec.sizes["cam01"]
    assert 0 <= nose[0] < w and 0 <= nose[1] < h
    # Rescaled from the 1088-wide frames they were computed on to the 1080-wide video.
    body25b = raw[0].coco18("BODY_25B")
    assert coco[0, 0] == pytest.approx((body25b[0, 0] + 0.5) * 1080 / 1088 - 0.5)
    assert rec.read_keypoints2d("cam01", 100) == ()


@needs_balancing
def test_the_reference_row_a_video_frame_shows_is_the_recordings_and_checked(
        tmp_path: Path) -> None:
    from hri.evaluation.perception import recorded_frames

    rec = open_recording(BALANCING, views=["cam01"])
    # the videos are one frame behind the TRC and the keypoint files (datasets/build.py)
    assert rec.info.reference_frame_offset == -1
    rows = [(p.frame.frame_index, p.row) for p in recorded_frames(rec, stop=3)]
    assert rows == [(0, -1), (1, 0), (2, 1)]  # row -1 is not scored
    root = _copy_recording(tmp_path, views=("cam01",))
    meta = json.loads((root / "recording.json").read_text())
    for bad in (0.5, True, "1", 101):
        meta["reference"]["video_frame_offset"] = bad
        (root / "recording.json").write_text(json.dumps(meta))
        with pytest.raises(InputDataError, match=r"reference.video_frame_offset .*accepted"):
            open_recording(root)
