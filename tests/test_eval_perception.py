from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from hri.cli.main import main

ROOT = Path(__file__).resolve().parents[1]
REC = ROOT / "datasets" / "pose2sim_balancing"


def test_eval_perception_short_slice(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "eval.json"
    code = main(["eval", "perception", "--recording", str(REC), "--views", "cam01,cam04",
                 "--frames", "10", "--threads", "1", "--json", str(out)])
    assert code == 0
    result = json.loads(out.read_text())
    assert json.loads(capsys.readouterr().out) == result
    for key in ("mpjpe_mm", "frames", "subject_found_frames", "id_switches", "rate_hz"):
        assert key in result
    assert result["frames"] == 10
    assert result["views"] == ["cam01", "cam04"]
    m = result["mpjpe_mm"]
    assert set(m) >= {"median", "p90", "per_joint"}
    assert math.isfinite(m["median"]) and m["median"] < 150.0  # loose: the CLI gives the figure
    assert m["p90"] >= m["median"]
    assert set(m["per_joint"]) == {"r_shoulder", "l_shoulder", "r_elbow", "l_elbow", "r_wrist",
                                   "l_wrist", "r_hip", "l_hip", "r_knee", "l_knee", "r_ankle",
                                   "l_ankle"}
    assert result["subject_found_frames"] >= 8
    assert result["id_switches"] == 0 and result["wrong_person_frames"] == 0
    assert result["rate_hz"] > 0
    assert set(result["stages_ms"]) >= {"network", "grouping", "tracking", "triangulation"}


def test_eval_perception_rejects_unknown_view(capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["eval", "perception", "--recording", str(REC), "--views", "cam01,cam09"])
    assert code == 2
    assert "no view(s) 'cam09'" in capsys.readouterr().err


def test_reference_velocity_is_the_central_difference_of_a_known_motion() -> None:
    import numpy as np

    from hri.evaluation.perception import reference_velocity

    fps = 60.0
    t = np.arange(7) / fps
    # joint 0 moves at a constant (1, -2, 0.5) m/s; joint 1 on a parabola x = 3 t²
    ref = np.zeros((7, 2, 3))
    ref[:, 0] = np.outer(t, [1.0, -2.0, 0.5])
    ref[:, 1, 0] = 3.0 * t * t
    vel = reference_velocity(ref, fps)
    assert np.isnan(vel[0]).all() and np.isnan(vel[-1]).all()
    np.testing.assert_allclose(vel[1:-1, 0], np.tile([1.0, -2.0, 0.5], (5, 1)), atol=1e-12)
    # the central difference of a parabola is exact: 6 t
    np.testing.assert_allclose(vel[1:-1, 1, 0], 6.0 * t[1:-1], atol=1e-12)


def test_eval_reports_velocity_errors_with_the_pipelines_velocity_std(tmp_path: Path) -> None:
    import numpy as np

    out = tmp_path / "eval.json"
    assert main(["eval", "perception", "--recording", str(REC), "--views", "cam01,cam04",
                 "--frames", "12", "--threads", "1", "--json", str(out)]) == 0
    result = json.loads(out.read_text())
    vec = result["velocity_error_vectors_mps"]
    pos = result["error_vectors_mm"]["frames"]
    assert len(vec["frames"]) == len(vec["std_mps"]) == len(pos) == result["subject_found_frames"]
    n_scored = 0
    for vrow, srow in zip(vec["frames"], vec["std_mps"], strict=True):
        for v, s in zip(vrow, srow, strict=True):
            assert (v is None) == (s is None)
            if v is not None:
                n_scored += 1
                assert len(v) == 3 and all(math.isfinite(x) for x in v)
                assert s > 0.0  # the Kalman's velocity covariance, published by the pipeline
    assert n_scored > 0
    summary = result["velocity_error_mps"]
    assert summary["samples"] == n_scored
    norms = [float(np.linalg.norm(v)) for row in vec["frames"] for v in row if v is not None]
    assert summary["median"] == pytest.approx(float(np.median(norms)), rel=1e-3, abs=1e-4)
    assert summary["p90"] >= summary["median"]
