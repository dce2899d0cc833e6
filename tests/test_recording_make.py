from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from hri.cli.main import main
from hri.core.errors import InputDataError
from perception.calibration import CameraModel, Rig, load_pose2sim_toml, save_pose2sim_toml
from perception.recording import open_recording
from perception.recording_make import make_recording, parse_video_args

ROOT = Path(__file__).resolve().parents[1]
BALANCING = ROOT / "datasets" / "pose2sim_balancing"
QCA = ROOT / "tests" / "data" / "pose2sim" / "Calib.qca.txt"


def _video(path: Path, frames: int, size: tuple[int, int], fps: float = 30.0) -> Path:
    import cv2

    w, h = size
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), fps, (w, h))
    rng = np.random.default_rng(frames)
    for i in range(frames):
        img = rng.integers(0, 255, (h, w, 3), dtype=np.uint8)
        img[:8, :8] = i  # frame number in the corner
        writer.write(img)
    writer.release()
    return path


def _rig(path: Path, names: tuple[str, ...], size: tuple[int, int]) -> Path:
    K = np.array([[60.0, 0.0, size[0] / 2 - 0.5], [0.0, 60.0, size[1] / 2 - 0.5], [0, 0, 1]])
    cams = tuple(CameraModel(n, K, np.zeros(4), np.eye(3), np.array([0.1 * i, 0.0, 2.0]), size)
                 for i, n in enumerate(names))
    save_pose2sim_toml(path, Rig(cams))
    return path


@pytest.fixture
def rig_files(tmp_path: Path) -> tuple[dict[str, Path], Path]:
    videos = {n: _video(tmp_path / f"{n}.mp4", 12, (64, 48)) for n in ("left", "right")}
    return videos, _rig(tmp_path / "calib.toml", ("left", "right", "spare"), (64, 48))


def test_made_recording_opens_and_reads_every_frame(tmp_path: Path,
                                                    rig_files: tuple[dict[str, Path], Path]
                                                    ) -> None:
    videos, calib = rig_files
    rec = make_recording(videos, calib, tmp_path / "rec", licence="CC0")
    meta = json.loads((tmp_path / "rec" / "recording.json").read_text())
    assert (meta["fps"], meta["frame_count"], meta["views"]) == (30.0, 12, ["left", "right"])
    assert meta["licence"] == "CC0" and meta["source"]["made_by"] == "hri recording make"
    again = open_recording(tmp_path / "rec")
    assert again.rig.names == ("left", "right") and again.sizes == {"left": (64, 48),
                                                                     "right": (64, 48)}
    frames = list(rec.frames())
    assert [f.frame_index for f in frames] == list(range(12))
    assert int(frames[5].views["right"][:8, :8].mean().round()) == 5
    assert load_pose2sim_toml(tmp_path / "rec" / "calibration.toml").names == ("left", "right")


def test_unequal_frame_counts_are_refused_then_cut_on_request(tmp_path: Path) -> None:
    videos = {"left": _video(tmp_path / "left.mp4", 12, (64, 48)),
              "right": _video(tmp_path / "right.mp4", 9, (64, 48))}
    calib = _rig(tmp_path / "c.toml", ("left", "right"), (64, 48))
    with pytest.raises(InputDataError, match=r"frame counts differ \(left 12, right 9\)"):
        make_recording(videos, calib, tmp_path / "a")
    assert not (tmp_path / "a").exists()
    with pytest.raises(InputDataError, match="frame count 10, but the videos have left 12, "
                                             "right 9"):
        make_recording(videos, calib, tmp_path / "b", frame_count=10)
    rec = make_recording(videos, calib, tmp_path / "c", frame_count=9)
    assert rec.info.frame_count == 9 and len(list(rec.frames())) == 9


def test_unequal_frame_rates_are_refused(tmp_path: Path) -> None:
    videos = {"left": _video(tmp_path / "left.mp4", 6, (64, 48), fps=30.0),
              "right": _video(tmp_path / "right.mp4", 6, (64, 48), fps=25.0)}
    calib = _rig(tmp_path / "c.toml", ("left", "right"), (64, 48))
    with pytest.raises(InputDataError, match=r"frame rates differ \(left 30, right 25 fps\)"):
        make_recording(videos, calib, tmp_path / "a")


def test_views_must_name_calibration_cameras(tmp_path: Path,
                                             rig_files: tuple[dict[str, Path], Path]) -> None:
    videos, calib = rig_files
    with pytest.raises(InputDataError, match=r"no camera for view\(s\) 'cam9'; it has 'left', "
                                             "'right', 'spare'"):
        make_recording({"cam9": videos["left"]}, calib, tmp_path / "a")


def test_a_size_mismatch_is_refused_or_rescaled_on_request(tmp_path: Path) -> None:
    videos = {"left": _video(tmp_path / "left.mp4", 6, (64, 48))}
    calib = _rig(tmp_path / "c.toml", ("left",), (128, 96))
    with pytest.raises(InputDataError, match="camera 'left' has image size 128x96 but the "
                                             "video is 64x48"):
        make_recording(videos, calib, tmp_path / "a")
    rec = make_recording(videos, calib, tmp_path / "b", rescale_calibration=True)
    assert rec.rig["left"].K[0, 0] == pytest.approx(30.0)
    assert json.loads((tmp_path / "b" / "recording.json").read_text())["source"][
        "calibration_rescaled_to_video"] is True


def test_a_broken_video_and_a_used_folder_are_refused(tmp_path: Path,
                                                      rig_files: tuple[dict[str, Path], Path]
                                                      ) -> None:
    videos, calib = rig_files
    bad = tmp_path / "right.avi"
    bad.write_bytes(b"not a video")
    with pytest.raises(InputDataError, match=r"video '.*right\.avi' for view 'right'"):
        make_recording({"left": videos["left"], "right": bad}, calib, tmp_path / "a")
    (tmp_path / "used").mkdir()
    (tmp_path / "used" / "x").write_text("")
    with pytest.raises(InputDataError, match="exists and is not empty"):
        make_recording(videos, calib, tmp_path / "used")


def test_video_arguments_name_their_views() -> None:
    assert parse_video_args(["a/cam01.mp4", "side=b/x.mp4"]) == {
        "cam01": Path("a/cam01.mp4"), "side": Path("b/x.mp4")}
    with pytest.raises(InputDataError, match="view 'cam01' is given twice"):
        parse_video_args(["a/cam01.mp4", "b/cam01.mp4"])
    with pytest.raises(InputDataError, match="view name 'a/b'"):
        parse_video_args(["a/b=c.mp4"])


@pytest.mark.skipif(not (BALANCING / "videos" / "cam04.mp4").is_file(),
                    reason="datasets/pose2sim_balancing is not built (tools/setup.sh)")
def test_cli_makes_the_balancing_recording_from_pose2sims_qca(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    videos = [str(BALANCING / "videos" / f"cam0{i}.mp4") for i in (1, 2, 3, 4)]
    # cam01/cam02 were resampled to 1080 px wide, the QCA is of the 1088-wide sensor crop.
    assert main(["recording", "make", "--videos", *videos, "--calibration", str(QCA),
                 "--out", str(tmp_path / "a")]) == 2
    assert "camera 'cam01' has image size 1088x1920 but the video is 1080x1920" in \
        capsys.readouterr().err
    assert main(["recording", "make", "--videos", *videos, "--calibration", str(QCA),
                 "--out", str(tmp_path / "b"), "--rescale-calibration", "--link"]) == 0
    assert "4 views" in capsys.readouterr().out
    made = open_recording(tmp_path / "b")
    shipped = open_recording(BALANCING)
    assert made.info.frame_count == shipped.info.frame_count == 100
    for ours, theirs in zip(made.rig, shipped.rig, strict=True):
        np.testing.assert_allclose(ours.P, theirs.P, rtol=1e-9, atol=1e-9)
