"""Calibrated keypoint uncertainty: the bounds the safety node applies and the suite measures."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from bodies import STANDING
from hypothesis import given, settings
from hypothesis import strategies as st

from control.safety.calibration import (
    UncertaintyCalibration,
    calibrated_bounds,
    largest_std,
)
from control.safety.hitboxes import LAYOUT, HitboxModel
from hri.core.errors import ConfigError
from hri.core.messages import KEYPOINT_NAMES, N_KEYPOINTS, Skeleton3D

K = 3.5
R_SHOULDER, L_SHOULDER = KEYPOINT_NAMES.index("r_shoulder"), KEYPOINT_NAMES.index("l_shoulder")


def _skeleton(std_p: np.ndarray, std_v: np.ndarray | None, valid: np.ndarray | None = None
              ) -> Skeleton3D:
    cov = np.eye(3)[None] * (std_p ** 2)[:, None, None]
    vcov = None if std_v is None else np.eye(3)[None] * (std_v ** 2)[:, None, None]
    return Skeleton3D(track_id=3, stamp_s=1.0, frame_index=30, keypoints=STANDING.copy(),
                      covariance=cov, velocity=np.zeros((18, 3)), confidence=np.ones(18),
                      valid=np.ones(18, bool) if valid is None else valid,
                      velocity_covariance=vcov)


def _calibration(rng: np.random.Generator) -> UncertaintyCalibration:
    # positions uniform across keypoints: every hitbox then anchors on its own keypoints
    return UncertaintyCalibration(
        k_sigma=K, position_floor_m=np.full(18, rng.uniform(0.0, 0.1)),
        position_factor=np.full(18, rng.uniform(0.0, 3.0)),
        position_fallback_m=np.full(18, rng.uniform(0.1, 0.3)),
        velocity_floor_mps=rng.uniform(0.0, 1.0, 18), velocity_factor=rng.uniform(0.0, 2.0, 18),
        velocity_fallback_mps=rng.uniform(1.0, 2.0, 18))


def test_bounds_are_floor_plus_factor_times_std_and_the_fallback_without_a_std() -> None:
    floor = np.full(18, 0.05)
    factor = np.full(18, 2.0)
    factor[0] = 0.0
    fallback = np.full(18, 0.3)
    std = np.full((2, 18), 0.01)
    std[1, :3] = np.nan
    b = calibrated_bounds(std, floor, factor, fallback)
    assert b.shape == (2, 18)
    np.testing.assert_allclose(b[0], 0.05 + 2.0 * 0.01 * (factor > 0))
    assert b[1, 0] == pytest.approx(0.05)  # factor 0: its floor needs no std
    np.testing.assert_allclose(b[1, 1:3], 0.3)  # no std reported: the coverage bound
    np.testing.assert_allclose(b[1, 3:], 0.07)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_hitboxes_inflate_by_exactly_the_calibrated_bounds(seed: int) -> None:
    """After `apply`, the hitbox model's k·σ is the calibrated bound, whatever the k."""
    rng = np.random.default_rng(seed)
    cal = _calibration(rng)
    std_p, std_v = np.full(18, rng.uniform(0.005, 0.05)), rng.uniform(0.05, 1.0, 18)
    out = cal.apply(_skeleton(std_p, std_v))
    b_p = cal.position_floor_m + cal.position_factor * std_p
    b_v = cal.velocity_floor_mps + cal.velocity_factor * std_v
    np.testing.assert_allclose(K * largest_std(out.covariance), b_p, rtol=1e-9, atol=1e-12)
    assert out.velocity_covariance is not None
    np.testing.assert_allclose(K * largest_std(out.velocity_covariance), b_v, rtol=1e-9,
                               atol=1e-12)
    hb = HitboxModel(k_sigma=K, velocity_sigma=0.0).from_skeleton(out)
    for j, (a, b, _, _) in enumerate(LAYOUT):
        if a < N_KEYPOINTS and b < N_KEYPOINTS:  # both ends real keypoints
            assert hb.speed_sigma[j] == pytest.approx(max(b_v[a], b_v[b]), rel=1e-9)


def test_a_skeleton_without_velocity_covariance_gets_each_keypoints_fallback() -> None:
    rng = np.random.default_rng(1)
    cal = _calibration(rng)
    out = cal.apply(_skeleton(np.full(18, 0.02), None))
    assert out.velocity_covariance is not None
    np.testing.assert_allclose(K * largest_std(out.velocity_covariance),
                               np.where(cal.velocity_factor == 0.0, cal.velocity_floor_mps,
                                        cal.velocity_fallback_mps))


def test_invalid_keypoints_keep_their_placeholders() -> None:
    valid = np.ones(18, bool)
    valid[4] = False
    sk = _skeleton(np.full(18, 0.02), np.full(18, 0.3), valid)
    out = _calibration(np.random.default_rng(2)).apply(sk)
    np.testing.assert_array_equal(out.covariance[4], sk.covariance[4])
    assert not out.valid[4] and out.valid.sum() == 17


def test_the_reported_rule_keeps_the_uncalibrated_bounds() -> None:
    """`reported`: k · reported std for positions, k · velocity_sigma for velocities."""
    std_p = np.linspace(0.01, 0.05, 18)
    sk = _skeleton(std_p, np.full(18, 5.0))  # the Kalman's own velocity std is not used
    out = UncertaintyCalibration.reported(3.0, 0.4).apply(sk)
    np.testing.assert_allclose(largest_std(out.covariance), std_p, rtol=1e-12)
    assert out.velocity_covariance is not None
    np.testing.assert_allclose(largest_std(out.velocity_covariance), 0.4, rtol=1e-12)


def test_bad_calibrations_are_refused_by_name() -> None:
    cal = _calibration(np.random.default_rng(3))
    with pytest.raises(ConfigError, match="velocity_factor must be 18 finite values >= 0"):
        dataclasses.replace(cal, velocity_factor=np.full(18, -1.0))
    with pytest.raises(ConfigError, match="k_sigma must be > 0"):
        dataclasses.replace(cal, k_sigma=0.0)
    with pytest.raises(ConfigError, match="velocity_sigma must be >= 0"):
        UncertaintyCalibration.reported(3.0, float("nan"))


def test_the_safety_node_applies_the_committed_profiles_calibration() -> None:
    """`[safety].uncertainty = "profile"` (the default): a received skeleton's hitboxes
    inflate by the cell profile's calibrated bounds (`[safety].profile`, default the demo
    cell's) — the kind the safety suite reports."""
    from control.arm.robots import get_robot
    from control.safety.profile import load_profile
    from hri.core.messages import SkeletonSet
    from hri.pipeline.config import from_mapping
    from hri.pipeline.nodes.safety import SafetyNode, safety_params

    cfg = from_mapping({"safety": {"keypoint_hold": False}})
    assert cfg.safety.uncertainty == "profile"
    prof = load_profile(cfg.safety.profile)
    node = SafetyNode(cfg.safety, safety_params(cfg.safety, cfg.controller), get_robot("panda"))
    std_p, std_v = np.full(18, 0.03), np.full(18, 0.5)
    sk = _skeleton(std_p, std_v)
    sk = dataclasses.replace(sk, keypoints=sk.keypoints + [1.5, 0.0, 0.0])
    msg, _ = node.process(SkeletonSet(stamp_s=1.0, frame_index=30, skeletons=(sk,), seq=0))
    # the bounds from the profile file's own numbers
    fl, fa = np.asarray(prof.floor_m), np.asarray(prof.std_factor)
    b_p = fl + fa * 0.03
    if prof.has_velocity:
        b_v = np.asarray(prof.velocity_floor_mps) + np.asarray(prof.velocity_factor) * 0.5
    else:
        b_v = np.full(18, node.model.k_sigma * cfg.safety.velocity_sigma)
    torso = next(j for j, (a, b, _, _) in enumerate(LAYOUT)
                 if {a, b} == {R_SHOULDER, L_SHOULDER})
    h = msg.hitboxes[torso]
    assert h.speed_sigma == pytest.approx(max(b_v[R_SHOULDER], b_v[L_SHOULDER]), rel=1e-6)
    radius0 = node.model.dims.__getattribute__(LAYOUT[torso][3])
    assert h.radius == pytest.approx(radius0 + max(b_p[R_SHOULDER], b_p[L_SHOULDER]), rel=1e-6)
