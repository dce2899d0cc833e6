from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hri.core.errors import InputDataError
from perception.calibration import load_calibration, load_pose2sim_toml
from perception.qualisys import load_qualisys_qca

ROOT = Path(__file__).resolve().parents[1]
QCA = ROOT / "tests" / "data" / "pose2sim" / "Calib.qca.txt"
TOML = ROOT / "datasets" / "pose2sim_balancing" / "calibration.toml"


def test_qca_equals_pose2sims_own_toml_of_the_same_cameras() -> None:
    # Pose2Sim's TOML of these four cameras (0.4.15's Calib_qualisys.toml, cam01/cam02
    # rescaled 1088 -> 1080 px wide for their resampled videos, datasets/README.md).
    qca, toml = load_qualisys_qca(QCA), load_pose2sim_toml(TOML)
    assert qca.names == ("cam01", "cam02", "cam03", "cam04")
    assert all(c.image_size == (1088, 1920) for c in qca)
    for cam in qca:
        theirs = toml[cam.name]
        ours = cam.with_image_size(*theirs.image_size)
        np.testing.assert_allclose(ours.K, theirs.K, rtol=1e-12, atol=1e-9)
        np.testing.assert_allclose(ours.dist, theirs.dist, rtol=1e-9, atol=1e-15)
        np.testing.assert_allclose(ours.R, theirs.R, atol=1e-9)
        np.testing.assert_allclose(ours.t, theirs.t, atol=1e-9)  # metres
        # The QCA position (mm, camera centre in the world) is the optical centre.
        np.testing.assert_allclose(cam.centre_world, theirs.centre_world, atol=1e-9)


def test_qca_cameras_look_at_the_person_the_toml_cameras_see() -> None:
    qca = load_qualisys_qca(QCA)
    p_world = np.array([[0.0, 0.0, 1.0]])  # about the subject's hips
    for cam in qca:
        assert cam.to_camera(p_world)[0, 2] > 1.0  # in front of the camera, metres away
        u, v = cam.project(p_world)[0]
        assert 0 <= u < cam.image_size[0] and 0 <= v < cam.image_size[1]


def test_load_calibration_recognises_qca_by_its_double_suffix(tmp_path: Path) -> None:
    assert load_calibration(QCA).names == load_qualisys_qca(QCA).names
    plain = tmp_path / "calib.txt"
    plain.write_text(QCA.read_text())
    with pytest.raises(InputDataError, match=r"unknown calibration file type.*'\.qca\.txt'"):
        load_calibration(plain)


def _edited(tmp_path: Path, old: str, new: str) -> Path:
    text = QCA.read_text()
    assert old in text
    path = tmp_path / "bad.qca.txt"
    path.write_text(text.replace(old, new, 1))
    return path


def test_bad_qca_files_are_refused_by_name(tmp_path: Path) -> None:
    with pytest.raises(InputDataError, match=r"camera 'cam01'.*no attribute 'focalLengthU'"):
        load_qualisys_qca(_edited(tmp_path, 'focalLengthU="107599.671875"', ""))
    with pytest.raises(InputDataError, match=r"camera 'cam01'.*x='far'.*not a number"):
        load_qualisys_qca(_edited(tmp_path, 'x="1460.2323709212087"', 'x="far"'))
    with pytest.raises(InputDataError, match="cannot read Qualisys calibration"):
        load_qualisys_qca(_edited(tmp_path, "</calibration>", ""))
    with pytest.raises(InputDataError, match="not a rotation"):
        load_qualisys_qca(_edited(tmp_path, 'r11="0.5536380477336265"', 'r11="3.0"'))


def test_inactive_cameras_are_left_out(tmp_path: Path) -> None:
    path = _edited(tmp_path, 'active="1" avg-residual="0.444749"',
                   'active="0" avg-residual="0.444749"')
    assert load_qualisys_qca(path).names == ("cam01", "cam03", "cam04")
