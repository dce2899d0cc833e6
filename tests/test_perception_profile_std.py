"""Per-frame reported uncertainty of the measured perception profile: calibration and use."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from control.safety.profile import profile_from_json
from hri.core.errors import InputDataError
from hri.core.messages import KEYPOINT_NAMES
from hri.evaluation.profile import build_profile, calibrate, map_std_to_coco18
from hri.evaluation.scenarios.people import generate
from hri.evaluation.scenarios.perception_model import PerceptionParams, observe

EVAL_JOINTS = ["r_shoulder", "l_shoulder", "r_elbow", "l_elbow", "r_wrist", "l_wrist", "r_hip",
               "l_hip", "r_knee", "l_knee", "r_ankle", "l_ankle"]
K = {n: i for i, n in enumerate(KEYPOINT_NAMES)}


def _episodic_eval(n: int = 120, seed: int = 0) -> dict[str, Any]:
    """An eval JSON whose errors come in episodes the reported std follows (mm)."""
    rng = np.random.default_rng(seed)
    std = np.where((np.arange(n) // 20) % 3 == 2, 150.0, 15.0)  # every third 20-frame block
    frames: list[list[list[float] | None]] = []
    stds: list[list[float | None]] = []
    for f in range(n):
        row: list[list[float] | None] = []
        srow: list[float | None] = []
        for j in range(len(EVAL_JOINTS)):
            if j == 4 and f % 7 == 0:
                row.append(None)
                srow.append(None)
                continue
            row.append([float(x) for x in rng.normal(0.0, std[f] / np.sqrt(3), 3)])
            srow.append(float(std[f]) * (1.0 + 0.1 * j))
        frames.append(row)
        stds.append(srow)
    return {"frames": n, "subject_found_frames": n, "rate_hz": 20.0,
            "error_vectors_mm": {"joints": EVAL_JOINTS, "frames": frames, "std_mm": stds}}


def _norms_stds(ev: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    from hri.evaluation.profile import map_to_coco18

    vec = ev["error_vectors_mm"]
    norm = np.linalg.norm(map_to_coco18(vec["frames"], EVAL_JOINTS), axis=2) * 1e-3
    return norm, map_std_to_coco18(vec["std_mm"], EVAL_JOINTS) * 1e-3


@pytest.mark.parametrize("mode", ["coverage", "per-frame", "per-frame-floor"])
def test_each_mode_covers_the_coverage_quantile_of_the_measured_errors(mode: str) -> None:
    ev = _episodic_eval()
    prof = profile_from_json(build_profile(ev, None, provenance={}, uncertainty=mode))  # type: ignore[arg-type]
    norm, _ = _norms_stds(ev)
    bounds = prof.bounds(np.arange(norm.shape[0]))
    for k in range(len(KEYPOINT_NAMES)):
        ok = np.isfinite(norm[:, k])
        covered = np.mean(norm[ok, k] <= bounds[ok, k] + 1e-9)
        assert covered >= 0.95 - 1.0 / ok.sum(), (mode, KEYPOINT_NAMES[k], covered)
    assert prof.summary()["uncertainty_mode"] == mode


def test_per_frame_bounds_are_small_when_the_pipeline_is_confident_and_wide_in_episodes() -> None:
    ev = _episodic_eval()
    norm, std = _norms_stds(ev)
    glob = profile_from_json(build_profile(ev, None, provenance={}, uncertainty="coverage"))
    per = profile_from_json(build_profile(ev, None, provenance={}, uncertainty="per-frame"))
    idx = np.arange(norm.shape[0])
    b_glob, b_per = glob.bounds(idx), per.bounds(idx)
    calm = std[:, K["r_elbow"]] < 0.05
    # confident frames: far below the one global number; episodes: above it
    assert np.all(b_per[calm, K["r_elbow"]] < 0.5 * b_glob[calm, K["r_elbow"]])
    assert np.all(b_per[~calm, K["r_elbow"]] > b_glob[~calm, K["r_elbow"]])
    assert b_per[:, K["r_elbow"]].mean() < b_glob[:, K["r_elbow"]].mean()


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 10_000), st.floats(0.5, 1.0))
def test_floor_and_factor_fit_covers_and_is_never_wider_on_average_than_one_number(
        seed: int, coverage: float) -> None:
    rng = np.random.default_rng(seed)
    n = int(rng.integers(5, 80))
    std = rng.uniform(0.01, 0.3, n)
    norm = np.abs(rng.normal(0.0, 1.0, n)) * (rng.uniform(0.0, 0.3) + rng.uniform(0, 3) * std)
    floor, factor = calibrate(norm, std, "per-frame-floor", coverage)
    g_floor, g_factor = calibrate(norm, std, "coverage", coverage)
    assert g_factor == 0.0 and floor >= 0.0 and factor >= 0.0
    bound = floor + factor * std
    assert np.mean(norm <= bound + 1e-12) >= coverage - 1.0 / n
    assert bound.mean() <= g_floor + 1e-12


def test_unmapped_keypoints_take_the_larger_shoulder_std_and_missing_stay_missing() -> None:
    rows = [[10.0 + j for j in range(12)], [None] + [1.0] * 11]
    std = map_std_to_coco18(rows, EVAL_JOINTS)  # type: ignore[arg-type]
    assert std[0, K["neck"]] == 11.0 and std[0, K["nose"]] == 11.0
    assert std[0, K["r_eye"]] == 10.0 and std[0, K["l_ear"]] == 11.0
    assert np.isnan(std[1, K["neck"]]) and np.isnan(std[1, K["r_ear"]])
    assert std[1, K["l_eye"]] == 1.0


def test_per_frame_modes_need_the_std_and_old_profiles_read_as_coverage() -> None:
    ev = _episodic_eval(30)
    del ev["error_vectors_mm"]["std_mm"]
    with pytest.raises(InputDataError, match="needs the eval's per-frame"):
        build_profile(ev, None, provenance={}, uncertainty="per-frame")
    with pytest.raises(InputDataError, match="unknown uncertainty mode"):
        build_profile(ev, None, provenance={}, uncertainty="median")  # type: ignore[arg-type]
    data = build_profile(ev, None, provenance={})
    del data["uncertainty"]
    old = profile_from_json(json.loads(json.dumps(data)))
    assert old.uncertainty_mode == "coverage"
    np.testing.assert_allclose(old.bounds(np.array([0, 3])), np.stack([old.bound_m] * 2))
    bad = build_profile(_episodic_eval(30), None, provenance={}, uncertainty="per-frame")
    bad["std_frames_mm"] = bad["std_frames_mm"][:-1]
    with pytest.raises(InputDataError, match="needs std_frames_mm"):
        profile_from_json(bad)


def test_the_suite_reports_each_frame_its_replayed_frames_bound() -> None:
    prof = profile_from_json(build_profile(_episodic_eval(), None, provenance={},
                                           uncertainty="per-frame"))
    params = PerceptionParams(profile=prof)
    person = generate("worker", np.random.default_rng(0), 3.0, 0.004)
    obs = observe([person], params, np.random.default_rng(1), 3.0)
    all_bounds = prof.bounds(np.arange(prof.errors.shape[0]))
    seen = set()
    for o in obs:
        sk = o.skeletons[0]
        err = sk.keypoints - person.keypoints[person.index(o.stamp_s)]
        f = int(np.argmin(np.nansum(np.abs(prof.errors - err[None]), axis=(1, 2))))
        ok = sk.valid
        np.testing.assert_allclose(np.sqrt(sk.covariance[ok, 0, 0]) * params.noise_bound_sigmas,
                                   all_bounds[f, ok], rtol=1e-9)
        seen.add(round(float(np.sqrt(sk.covariance[K["r_elbow"], 0, 0])), 6))
    assert len(seen) == 2  # calm and episode frames report their own bounds


def test_eval_perception_writes_the_pipelines_std_beside_each_error_vector(
        tmp_path: Path) -> None:
    from hri.cli.main import main

    out = tmp_path / "eval.json"
    rec = Path(__file__).resolve().parents[1] / "datasets" / "pose2sim_balancing"
    assert main(["eval", "perception", "--recording", str(rec), "--views", "cam01,cam04",
                 "--frames", "6", "--json", str(out)]) == 0
    vec = json.loads(out.read_text())["error_vectors_mm"]
    assert len(vec["std_mm"]) == len(vec["frames"]) >= 4
    for err_row, std_row in zip(vec["frames"], vec["std_mm"], strict=True):
        assert len(std_row) == len(err_row) == len(EVAL_JOINTS)
        for e, s in zip(err_row, std_row, strict=True):
            assert (e is None) == (s is None)
            assert s is None or 0.0 < s < 1000.0  # a position std in mm
    # the profile builds from it in every mode
    for mode in ("coverage", "per-frame", "per-frame-floor"):
        build_profile(json.loads(out.read_text()), None, provenance={}, uncertainty=mode)
