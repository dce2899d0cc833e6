from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hri.cli.main import main
from hri.core.errors import InputDataError
from perception.calibration import (
    CameraModel,
    Rig,
    calibrate_stereo,
    load_calibration,
    load_opencv_stereo,
    load_pose2sim_toml,
    save_pose2sim_toml,
)

ROOT = Path(__file__).resolve().parents[1]
POSE2SIM_CAL = ROOT / "datasets" / "pose2sim_balancing" / "calibration.toml"
STEREODEMO_CAL = ROOT / "datasets" / "stereodemo_oakd" / "stereodemo_calibration.json"
OPENCV_DATA = Path("/usr/share/doc/opencv-doc/examples/data")
needs_opencv_doc = pytest.mark.skipif(not (OPENCV_DATA / "left01.jpg").is_file(),
                                      reason="Debian opencv-doc not installed (tools/setup.sh)")


def _camera(rng: np.random.Generator, dist: np.ndarray | None = None) -> CameraModel:
    R, _ = cv2.Rodrigues(rng.normal(size=3))
    K = np.array([[800.0, 0, 320], [0, 790, 240], [0, 0, 1]])
    d = np.array([-0.2, 0.05, 0.001, -0.0005, 0.0]) if dist is None else dist
    return CameraModel("c", K, d, R, rng.normal(size=3), (640, 480))


def test_pose2sim_calibration_loads_with_video_names_and_sizes() -> None:
    rig = load_calibration(POSE2SIM_CAL)
    assert rig.names == ("cam01", "cam02", "cam03", "cam04")
    assert [c.image_size for c in rig] == [(1080, 1920), (1080, 1920), (1088, 1920), (1088, 1920)]
    # The four cameras ring the subject: 2.9-6.7 m apart (DESIGN.md §5).
    c = rig.centres_world()
    dists = [np.linalg.norm(c[i] - c[j]) for i in range(4) for j in range(i + 1, 4)]
    assert min(dists) > 2.5 and max(dists) < 7.0


def test_projection_matches_opencv() -> None:
    rng = np.random.default_rng(1)
    cam = _camera(rng)
    p_cam = np.column_stack([rng.uniform(-1, 1, 50), rng.uniform(-1, 1, 50), rng.uniform(2, 5, 50)])
    p_world = (p_cam - cam.t) @ cam.R
    ref, _ = cv2.projectPoints(p_world, cv2.Rodrigues(cam.R)[0], cam.t, cam.K, cam.dist)
    np.testing.assert_allclose(cam.project(p_world), ref.reshape(-1, 2), atol=1e-6)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), x=st.floats(-0.5, 0.5), y=st.floats(-0.4, 0.4),
       z=st.floats(0.5, 10.0))
def test_undistort_inverts_project(seed: int, x: float, y: float, z: float) -> None:
    cam = _camera(np.random.default_rng(seed))
    p_world = (np.array([[x * z, y * z, z]]) - cam.t) @ cam.R
    uv = cam.project(p_world)
    np.testing.assert_allclose(cam.undistort_points(uv), [[x, y]], atol=1e-7)
    ideal = cam.undistort_points(uv, output="pixel")
    h = cam.P @ np.append(p_world[0], 1.0)
    np.testing.assert_allclose(ideal[0], h[:2] / h[2], atol=1e-4)


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10_000), w=st.integers(100, 4000), h=st.integers(100, 4000))
def test_with_image_size_follows_resampling(seed: int, w: int, h: int) -> None:
    cam = _camera(np.random.default_rng(seed), dist=np.zeros(0))
    p = (np.array([[0.1, -0.2, 3.0]]) - cam.t) @ cam.R
    uv = cam.project(p)[0]
    uv2 = cam.with_image_size(w, h).project(p)[0]
    s = np.array([w / 640, h / 480])
    np.testing.assert_allclose(uv2 + 0.5, (uv + 0.5) * s, rtol=1e-9, atol=1e-9)


def test_toml_round_trip(tmp_path: Path) -> None:
    rig = load_pose2sim_toml(POSE2SIM_CAL)
    save_pose2sim_toml(tmp_path / "c.toml", rig)
    back = load_pose2sim_toml(tmp_path / "c.toml")
    for a, b in zip(rig, back, strict=True):
        assert a.name == b.name and a.image_size == b.image_size
        np.testing.assert_allclose(a.P, b.P, rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize(("change", "message"), [
    ({"K": np.diag([-5.0, 800, 1])}, "focal lengths fx=-5.0"),
    ({"R": np.diag([1.0, 1.0, 1.1])}, "R is not a rotation"),
    ({"R": np.diag([1.0, 1.0, -1.0])}, "R is not a rotation"),
    ({"t": np.array([0.0, np.nan, 0.0])}, "t contains NaN"),
    ({"dist": np.ones(3)}, "3 distortion coefficients, accepted: 0, 4, 5 or 8"),
    ({"image_size": (0, 480)}, "image size 0x480"),
])
def test_camera_validation_names_the_problem(change: dict[str, object], message: str) -> None:
    args: dict[str, object] = {"name": "cam02", "K": np.diag([800.0, 800, 1]), "dist": np.zeros(4),
                               "R": np.eye(3), "t": np.zeros(3), "image_size": (640, 480)}
    args.update(change)
    with pytest.raises(InputDataError, match="camera 'cam02'") as err:
        CameraModel(**args)  # type: ignore[arg-type]
    assert message in str(err.value)


def test_rig_checks_views_by_name_and_size() -> None:
    rig = load_calibration(POSE2SIM_CAL)
    with pytest.raises(InputDataError) as err:
        rig.check_views({"cam02": (1088, 1920)})
    assert str(err.value) == "calibration for camera 'cam02' has image size 1080x1920 but the " \
                             "video is 1088x1920"
    with pytest.raises(InputDataError, match="no calibration for view.*'cam05'.*'cam01'"):
        rig.check_views({"cam05": (1088, 1920)})
    with pytest.raises(InputDataError, match="more than once"):
        Rig((rig["cam01"], rig["cam01"]))


def test_stereodemo_json_is_a_rectified_pair() -> None:
    rig = load_calibration(STEREODEMO_CAL)
    left, right = rig.cameras
    assert left.image_size == (640, 480)
    assert math.isclose(np.linalg.norm(right.centre_world - left.centre_world), 0.075)
    assert right.centre_world[0] > 0  # right camera on the left camera's +x


def test_broken_files_are_refused(tmp_path: Path) -> None:
    bad = tmp_path / "c.toml"
    bad.write_text('[cam01]\nname = "cam01"\nsize = [640.0, 480.0]\n')
    with pytest.raises(InputDataError, match="missing key.*'matrix'"):
        load_calibration(bad)
    with pytest.raises(InputDataError, match="unknown calibration file type 'c.txt'"):
        load_calibration(tmp_path / "c.txt")
    with pytest.raises(InputDataError, match="does not exist"):
        load_calibration(tmp_path / "none.toml")


@needs_opencv_doc
def test_intrinsics_only_opencv_file_is_refused() -> None:
    with pytest.raises(InputDataError, match="missing key.*'R', 'T'"):
        load_opencv_stereo(OPENCV_DATA / "intrinsics.yml", image_size=(640, 480))


@needs_opencv_doc
def test_calibrate_stereo_cli_on_opencv_samples(tmp_path: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "stereo.yml"
    rc = main(["calibrate", "stereo", "--left", str(OPENCV_DATA / "left[0-9][0-9].jpg"),
               "--right", str(OPENCV_DATA / "right[0-9][0-9].jpg"), "--board", "9x6",
               "--square", "0.025", "--out", str(out)])
    assert rc == 0
    import json
    summary = json.loads(capsys.readouterr().out)
    assert summary["rms_px"] <= 0.5
    assert summary["pairs_used"] == 13
    rig = load_calibration(out)  # round trip through the loader
    left, right = rig.cameras
    assert left.image_size == (640, 480)
    # Independent reference: OpenCV's own stereo_calib run shipped as intrinsics.yml.
    fs = cv2.FileStorage(str(OPENCV_DATA / "intrinsics.yml"), cv2.FILE_STORAGE_READ)
    f_ref = fs.getNode("M1").mat()[0, 0]
    fs.release()
    assert abs(left.K[0, 0] - f_ref) / f_ref < 0.03
    # The pair is side by side: the right camera sits along +x of the left.
    c = right.centre_world
    assert c[0] > 0 and abs(c[1]) < 0.1 * c[0] and abs(c[2]) < 0.1 * c[0]
    assert math.isclose(np.linalg.norm(c), summary["baseline_m"], rel_tol=1e-9)


@needs_opencv_doc
def test_calibrate_stereo_needs_enough_boards() -> None:
    imgs = [OPENCV_DATA / "left01.jpg", OPENCV_DATA / "box.png"]
    with pytest.raises(InputDataError, match="found in both views of only 1 of 2 pairs"):
        calibrate_stereo(imgs, [OPENCV_DATA / "right01.jpg", OPENCV_DATA / "box_in_scene.png"],
                         board=(9, 6), square=0.025)
    with pytest.raises(InputDataError, match="2 left images but 1 right"):
        calibrate_stereo(imgs, imgs[:1], board=(9, 6), square=0.025)
