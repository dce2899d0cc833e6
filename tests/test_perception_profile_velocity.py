"""Measured keypoint velocity errors in the perception profile and their use by the suite."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import pytest

from control.safety.profile import profile_from_json
from hri.core.errors import ConfigError, InputDataError
from hri.core.messages import KEYPOINT_NAMES
from hri.evaluation.profile import build_profile, map_to_coco18
from hri.evaluation.scenarios.people import generate
from hri.evaluation.scenarios.perception_model import PerceptionParams, observe

EVAL_JOINTS = ["r_shoulder", "l_shoulder", "r_elbow", "l_elbow", "r_wrist", "l_wrist", "r_hip",
               "l_hip", "r_knee", "l_knee", "r_ankle", "l_ankle"]
K = {n: i for i, n in enumerate(KEYPOINT_NAMES)}


def _eval(n: int = 90, seed: int = 0) -> dict[str, Any]:
    """An eval JSON with position and velocity errors whose size the reported std follows.

    r_wrist is missing every 5th frame; the velocity of the first and last frame is not
    scored (as the reference has no central difference there).
    """
    rng = np.random.default_rng(seed)
    vstd = np.where((np.arange(n) // 15) % 2 == 1, 1.2, 0.2)  # m/s, in 15-frame blocks
    pos, pstd, vel, vs = [], [], [], []
    for f in range(n):
        prow: list[Any] = []
        psrow: list[Any] = []
        vrow: list[Any] = []
        vsrow: list[Any] = []
        for j in range(len(EVAL_JOINTS)):
            if j == 4 and f % 5 == 0:
                prow.append(None)
                psrow.append(None)
                vrow.append(None)
                vsrow.append(None)
                continue
            prow.append([float(x) for x in rng.normal(0.0, 20.0, 3)])
            psrow.append(30.0)
            if f in (0, n - 1):
                vrow.append(None)
                vsrow.append(None)
            else:
                vrow.append([float(x) for x in rng.normal(0.0, vstd[f] / np.sqrt(3), 3)])
                vsrow.append(float(vstd[f]))
        pos.append(prow)
        pstd.append(psrow)
        vel.append(vrow)
        vs.append(vsrow)
    return {"frames": n, "subject_found_frames": n, "rate_hz": 20.0,
            "error_vectors_mm": {"joints": EVAL_JOINTS, "frames": pos, "std_mm": pstd},
            "velocity_error_vectors_mps": {"joints": EVAL_JOINTS, "frames": vel,
                                           "std_mps": vs}}


def _roundtrip(data: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = json.loads(json.dumps(data))
    return out


@pytest.mark.parametrize("mode", ["coverage", "per-frame-floor"])
def test_velocity_bounds_cover_the_measured_velocity_errors(mode: str) -> None:
    ev = _eval()
    prof_json = _roundtrip(build_profile(ev, None, provenance={}, uncertainty=mode))  # type: ignore[arg-type]
    prof = profile_from_json(prof_json)
    assert prof.has_velocity and prof.velocity_errors is not None
    verr = prof.velocity_errors
    n = verr.shape[0]
    norms = np.linalg.norm(verr, axis=2)
    bounds = prof.velocity_bounds(np.arange(n))
    for k in (K["r_shoulder"], K["l_knee"], K["r_wrist"]):
        ok = np.isfinite(norms[:, k])
        assert np.mean(norms[ok, k] <= bounds[ok, k] + 1e-9) >= 0.95 - 1.0 / ok.sum()
    if mode == "per-frame-floor":
        # the std follows the error: calm frames report a smaller bound than episode ones
        b = bounds[:, K["r_shoulder"]]
        assert b[5] < 0.5 * b[20]
    summary = prof_json["velocity"]
    assert summary["error_mps_median"] == pytest.approx(float(np.nanmedian(norms)), rel=1e-2)


def test_velocity_errors_stay_aligned_with_the_positions_and_fill_the_ends() -> None:
    ev = _eval()
    prof = profile_from_json(_roundtrip(build_profile(ev, None, provenance={})))
    assert prof.velocity_errors is not None and prof.velocity_std is not None
    pos_missing = np.isnan(prof.errors).any(axis=2)
    vel_missing = np.isnan(prof.velocity_errors).any(axis=2)
    np.testing.assert_array_equal(pos_missing, vel_missing)
    # frame 0 has no velocity in the eval: it takes frame 1's (the nearest) for r_shoulder
    raw = map_to_coco18(ev["velocity_error_vectors_mps"]["frames"], EVAL_JOINTS)
    np.testing.assert_allclose(prof.velocity_errors[0, K["r_shoulder"]],
                               raw[1, K["r_shoulder"]], atol=1e-3)
    assert prof.velocity_std[0, K["r_shoulder"]] == pytest.approx(0.2, abs=1e-4)


def test_malformed_velocity_sections_are_refused_by_name() -> None:
    ev = _eval(30)
    bad = dict(ev)
    bad["velocity_error_vectors_mps"] = {"joints": EVAL_JOINTS, "frames": []}
    with pytest.raises(InputDataError, match="needs joints, frames and std_mps"):
        build_profile(bad, None, provenance={})
    short = _roundtrip(build_profile(ev, None, provenance={}))
    short["velocity"]["std_frames_mps"] = short["velocity"]["std_frames_mps"][:-1]
    with pytest.raises(InputDataError, match="must match the position frames"):
        profile_from_json(short)
    # an older profile (no velocity section) reads, and leaves velocities parametric
    old = _roundtrip(build_profile(ev, None, provenance={}))
    del old["velocity"]
    assert not profile_from_json(old).has_velocity


def test_the_suite_adds_the_replayed_frames_velocity_error_and_reports_its_bound() -> None:
    prof = profile_from_json(_roundtrip(build_profile(_eval(), None, provenance={},
                                                      uncertainty="per-frame-floor")))
    assert prof.velocity_errors is not None
    params = PerceptionParams(profile=prof)
    assert params.measured_velocity
    person = generate("worker", np.random.default_rng(0), 3.0, 0.004)
    obs = observe([person], params, np.random.default_rng(1), 3.0)
    all_vb = prof.velocity_bounds(np.arange(prof.errors.shape[0]))
    k = params.noise_bound_sigmas
    seen = set()
    for o in obs:
        sk = o.skeletons[0]
        i = person.index(o.stamp_s)
        err = sk.keypoints - person.keypoints[i]
        # which measured frame this suite frame replays: its position error says
        f = int(np.argmin(np.nansum(np.abs(prof.errors - err[None]), axis=(1, 2))))
        ok = sk.valid
        np.testing.assert_allclose(sk.velocity[ok] - person.velocity[i][ok],
                                   prof.velocity_errors[f, ok], atol=1e-9)
        assert sk.velocity_covariance is not None
        np.testing.assert_allclose(np.sqrt(sk.velocity_covariance[ok, 0, 0]) * k,
                                   all_vb[f, ok], rtol=1e-9)
        seen.add(round(float(all_vb[f, K["r_shoulder"]]), 6))
    assert len(seen) == 2  # calm and episode frames report their own velocity bounds
    # the parametric model stays available for comparison
    par = PerceptionParams(profile=prof, velocity_model="parametric")
    assert not par.measured_velocity
    o = observe([person], par, np.random.default_rng(1), 1.0)[0]
    assert o.skeletons[0].velocity_covariance is None
    with pytest.raises(ConfigError, match="velocity_model 'x'"):
        PerceptionParams(profile=prof, velocity_model="x")  # type: ignore[arg-type]


def test_the_committed_profile_was_measured_with_todays_fast_perception() -> None:
    """The safety node calibrates with the committed profile and the suite measures with it:
    both are only right for the perception configuration the profile was measured with."""
    from control.safety.profile import load_profile
    from perception.builder import people_config_digest
    from perception.people import PROFILES

    prof = load_profile()
    recorded = prof.provenance.get("eval_config", {}).get("people_config_sha256")
    assert recorded == people_config_digest(PROFILES["fast"]), (
        "perception's fast PeopleConfig changed since control/safety/profiles/fast.json "
        "was measured: regenerate it with `.venv/bin/python tools/perception_profile.py`")
    assert prof.has_velocity
