from __future__ import annotations

import hashlib
import json
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

from hri.core.messages import KEYPOINT_NAMES
from perception.calibration import load_calibration
from perception.recording import TRC_TO_COCO18, open_recording

ROOT = Path(__file__).resolve().parents[1]
DATASETS = ROOT / "datasets"
BALANCING = DATASETS / "pose2sim_balancing"
OAKD = DATASETS / "stereodemo_oakd"
built = pytest.mark.skipif(
    not (BALANCING / "videos" / "cam04.mp4").is_file() or not (OAKD / "toy_left.png").is_file(),
    reason="run `python datasets/build.py` (tools/setup.sh does)")


def test_datasets_is_not_a_python_package() -> None:
    assert not (DATASETS / "__init__.py").exists()


@built
def test_build_check_reports_complete() -> None:
    out = subprocess.run([sys.executable, str(DATASETS / "build.py"), "--check"],
                         capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "pose2sim_balancing present" in out.stdout


def test_licences_and_provenance_ship_with_the_data() -> None:
    assert "BSD 3-Clause License" in (BALANCING / "LICENSE").read_text()
    assert "MIT License" in (OAKD / "LICENSE").read_text()
    meta = json.loads((BALANCING / "recording.json").read_text())
    assert "BSD-3-Clause" in meta["licence"]
    assert set(meta["source"]) >= {"videos", "calibration", "reference", "keypoints2d"}
    assert "pose2sim==0.10.49" in meta["source"]["videos"]


@built
def test_videos_are_the_recorded_bytes() -> None:
    meta = json.loads((BALANCING / "recording.json").read_text())
    for rel, digest in meta["sha256"].items():
        assert hashlib.sha256((BALANCING / rel).read_bytes()).hexdigest() == digest, rel


@built
def test_every_view_has_one_keypoint_file_per_frame() -> None:
    for v in ("cam01", "cam02", "cam03", "cam04"):
        files = sorted((BALANCING / "keypoints2d" / v).glob("*.json"))
        assert [f.name for f in files] == [f"{v}.{i:04d}.json" for i in range(100)]


@built
def test_stereodemo_pairs_match_their_calibration() -> None:
    manifest = json.loads((OAKD / "manifest.json").read_text())
    assert len(manifest["pairs"]) == 12 and "selfie" in manifest["pairs"]
    left_cam = load_calibration(OAKD / manifest["calibration"]).cameras[0]
    for name in manifest["pairs"]:
        for side in ("left", "right"):
            img = cv2.imread(str(OAKD / f"{name}_{side}.png"), cv2.IMREAD_UNCHANGED)
            assert img is not None and (img.shape[1], img.shape[0]) == left_cam.image_size


@built
def test_calibration_keypoints_and_reference_agree() -> None:
    """Three independent Pose2Sim products fit together: triangulating the shipped OpenPose
    keypoints of cam01+cam04 with the shipped calibration lands near the TRC skeleton."""
    rec = open_recording(BALANCING, views=["cam01", "cam04"])
    names, ref = rec.reference_world()
    err = []
    for frame in range(0, 100, 5):
        kps = {v: rec.read_keypoints2d(v, frame)[0].keypoints for v in rec.views}
        for marker, coco in TRC_TO_COCO18.items():
            j = KEYPOINT_NAMES.index(coco)
            if min(kps[v][j, 2] for v in rec.views) < 0.3:
                continue
            rows = []
            for v in rec.views:
                cam = rec.rig[v]
                x, y = cam.undistort_points(kps[v][j, :2][None])[0]
                P = np.hstack([cam.R, cam.t[:, None]])
                rows += [x * P[2] - P[0], y * P[2] - P[1]]
            X = np.linalg.svd(np.array(rows))[2][-1]
            err.append(np.linalg.norm(X[:3] / X[3] - ref[frame, names.index(marker)]))
    assert len(err) > 150
    assert np.median(err) < 0.04  # metres; measured 27.5 mm (plain DLT, no outlier rejection)
