"""KeypointHold: a lost keypoint carried forward stays inside the bounds its hitboxes report."""

from __future__ import annotations

import numpy as np
import pytest
from bodies import STANDING
from hypothesis import given, settings
from hypothesis import strategies as st

from control.safety.hitboxes import (
    LAYOUT,
    UNMEASURED_SPEED_BOUND,
    HitboxModel,
    KeypointHold,
    keypoint_accels,
)
from control.safety.regions import load_regions
from hri.core.errors import ConfigError
from hri.core.messages import Skeleton3D

K = 3.0
MODEL = HitboxModel(k_sigma=K, velocity_sigma=0.1)
R_ELBOW, R_WRIST = 3, 4
FOREARM = [i for i, (a, b, r, _) in enumerate(LAYOUT) if (a, b) == (3, 4)][0]


def _sk(kp: np.ndarray, vel: np.ndarray, t: float, valid: np.ndarray, bound: float = 0.03
        ) -> Skeleton3D:
    return Skeleton3D(track_id=1, stamp_s=t, frame_index=int(round(t * 30)), keypoints=kp,
                      covariance=np.tile(np.eye(3) * (bound / K) ** 2, (18, 1, 1)),
                      velocity=vel, confidence=valid.astype(np.float64), valid=valid)


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 100_000), st.floats(0.0, 0.5))
def test_a_held_keypoint_bounds_the_true_motion_under_the_acceleration_bound(
        seed: int, tau: float) -> None:
    rng = np.random.default_rng(seed)
    hold = KeypointHold(velocity_bound=K * 0.1, k_sigma=K)
    p = STANDING.copy()
    v = rng.uniform(-0.8, 0.8, (18, 3))
    valid = np.ones(18, bool)
    b, s_v = 0.03, K * 0.1

    def err(n: float) -> np.ndarray:  # a measurement error of norm at most n
        d = rng.normal(size=(18, 3))
        out: np.ndarray = d / np.linalg.norm(d, axis=1, keepdims=True) * rng.uniform(0, n, (18, 1))
        return out

    hold.apply(_sk(p + err(b), v + err(s_v), 1.0, valid, b))
    # the truth moves on with piecewise-constant acceleration of norm <= the hold's bound
    steps = 10
    dt = tau / steps
    for _ in range(steps):
        a = rng.normal(size=(18, 3))
        a *= rng.uniform(0.0, hold.accel, (18, 1)) / np.linalg.norm(a, axis=1, keepdims=True)
        p, v = p + v * dt + 0.5 * a * dt * dt, v + a * dt
    lost = np.zeros(18, bool)
    lost[[3, 4, 9]] = True
    filled, extra, pos_only = hold.apply(_sk(p, v, 1.0 + tau, ~lost, b))
    bound = K * np.sqrt(filled.covariance[:, 0, 0])
    if tau <= hold.position_hold_s:
        assert filled.valid.all()
        gap = np.linalg.norm(filled.keypoints[lost] - p[lost], axis=1)
        assert np.all(gap <= bound[lost] + 1e-9)
        # measured holds: the velocity bound covers the truth and stays within the ISO speed
        meas = lost & ~pos_only
        dv = np.linalg.norm(filled.velocity[meas] - v[meas], axis=1)
        assert np.all(dv <= s_v + extra[meas] + 1e-9)
        assert np.all(np.linalg.norm(filled.velocity[meas], axis=1) + s_v + extra[meas]
                      <= UNMEASURED_SPEED_BOUND + 1e-9)
        if tau > hold.measured_hold_s:
            assert pos_only[lost].all() and np.all(extra == 0.0)
        elif tau == 0.0:
            assert not pos_only.any()
    else:
        assert not filled.valid[lost].any()


def test_a_held_forearm_stays_measured_then_unmeasured_then_bone_bounded() -> None:
    hold = KeypointHold(velocity_bound=K * 0.1, k_sigma=K)
    vel = np.zeros((18, 3))
    vel[:, 0] = 0.5
    valid = np.ones(18, bool)
    hold.apply(_sk(STANDING, vel, 0.0, valid))
    lost = valid.copy()
    lost[[R_ELBOW, R_WRIST]] = False
    fresh = MODEL.from_skeleton(_sk(STANDING, vel, 0.1, lost))  # no hold: bone-path bound
    assert not fresh.measured[FOREARM]
    seen = []
    for t in (0.1, 0.25, 0.6):
        hb = MODEL.from_skeleton(*hold.apply(_sk(STANDING + vel * t, vel, t, lost)))
        seen.append((bool(hb.measured[FOREARM]), float(hb.radius[FOREARM]),
                     float(hb.speed_sigma[FOREARM])))
    (m1, r1, s1), (m2, r2, _), (m3, r3, _) = seen
    assert m1 and s1 > K * 0.1 and r1 < fresh.radius[FOREARM]  # measured hold, tighter
    assert not m2 and r2 < fresh.radius[FOREARM]  # position-only hold
    assert not m3 and r3 == pytest.approx(fresh.radius[FOREARM])  # back to the bone path


def test_the_hold_refuses_frames_out_of_stamp_order_and_bad_arguments() -> None:
    hold = KeypointHold(velocity_bound=0.3, k_sigma=K)
    valid = np.ones(18, bool)
    hold.apply(_sk(STANDING, np.zeros((18, 3)), 2.0, valid))
    with pytest.raises(ConfigError, match="stamp order"):
        hold.apply(_sk(STANDING, np.zeros((18, 3)), 1.0, valid))
    with pytest.raises(ConfigError, match="k_sigma must be > 0"):
        KeypointHold(velocity_bound=0.3, k_sigma=0.0)
    with pytest.raises(ConfigError, match="held_speed_sigma and position_only"):
        MODEL.from_skeleton(_sk(STANDING, np.zeros((18, 3)), 2.0, valid), np.zeros(3))


def test_each_keypoint_holds_with_the_largest_acceleration_of_its_regions() -> None:
    acc = keypoint_accels(load_regions().human_accels)
    table = load_regions().human_accels
    from hri.core.messages import BodyRegion

    assert acc[R_WRIST] == acc[R_ELBOW] == max(table[int(BodyRegion.HAND)],
                                               table[int(BodyRegion.FOREARM)])
    assert acc[2] == max(table[int(BodyRegion.UPPER_ARM)], table[int(BodyRegion.TORSO)])
    assert acc[10] == max(table[int(BodyRegion.LOWER_LEG)], table[int(BodyRegion.FOOT)])
    # a slower region holds longer: the measured hold ends when |v'| + s_v + a·τ passes ISO
    hold = KeypointHold(velocity_bound=0.3, k_sigma=K, accel=acc)
    valid = np.ones(18, bool)
    hold.apply(_sk(STANDING, np.zeros((18, 3)), 0.0, valid))
    lost = valid.copy()
    lost[[R_WRIST, 10]] = False
    _, _, pos_only = hold.apply(_sk(STANDING, np.zeros((18, 3)), 0.18, lost))
    assert pos_only[R_WRIST] and not pos_only[10]


def test_one_hold_serves_several_tracks_and_forgets_the_ones_gone() -> None:
    hold = KeypointHold(velocity_bound=0.3, k_sigma=K)
    valid = np.ones(18, bool)
    a = _sk(STANDING, np.zeros((18, 3)), 0.0, valid)
    hold.apply(a)
    b = Skeleton3D(track_id=2, stamp_s=0.1, frame_index=3, keypoints=STANDING + 1.0,
                   covariance=a.covariance, velocity=a.velocity, confidence=a.confidence,
                   valid=valid)
    hold.apply(b)
    assert hold.tracks == (1, 2)
    lost = valid.copy()
    lost[R_WRIST] = False
    filled, _, _ = hold.apply(_sk(STANDING, np.zeros((18, 3)), 0.1, lost))
    np.testing.assert_allclose(filled.keypoints[R_WRIST], STANDING[R_WRIST])  # its own track
    hold.apply(_sk(STANDING, np.zeros((18, 3)), 0.1 + hold.position_hold_s + 0.01, valid))
    assert set(hold.tracks) == {1}


@pytest.mark.parametrize("hold", [True, False])
def test_the_pipelines_safety_node_holds_lost_keypoints_as_the_suite_does(hold: bool) -> None:
    """The live/replay safety node applies the same hold the safety suite measures with
    (`[safety].keypoint_hold`, on by default); off, a lost forearm is unmeasured at once."""
    from control.arm.robots import get_robot
    from hri.core.messages import SkeletonSet
    from hri.pipeline.config import from_mapping
    from hri.pipeline.nodes.safety import SafetyNode, safety_params

    # velocity_sigma 0.3 m/s: the measured hold lasts while |v'| + k·0.3 + a·τ <= 2 m/s
    cfg = from_mapping({"safety": {"keypoint_hold": hold, "velocity_sigma": 0.3,
                                   "uncertainty": "reported"}})
    assert cfg.safety.keypoint_hold is hold
    node = SafetyNode(cfg.safety, safety_params(cfg.safety, cfg.controller), get_robot("panda"))
    vel = np.zeros((18, 3))
    valid = np.ones(18, bool)
    lost = valid.copy()
    lost[[R_ELBOW, R_WRIST]] = False
    for i, (t, v) in enumerate(((0.0, valid), (1 / 30, lost))):
        sk = _sk(STANDING + [1.5, 0.0, 0.0], vel, t, v)
        msg, _ = node.process(SkeletonSet(stamp_s=t, frame_index=i, skeletons=(sk,), seq=i))
    assert msg.hitboxes[FOREARM].measured is hold
    # an older set than the last one is taken without the hold, never refused
    old = _sk(STANDING + [1.5, 0.0, 0.0], vel, 0.02, lost)
    msg, _ = node.process(SkeletonSet(stamp_s=0.02, frame_index=9, skeletons=(old,), seq=9))
    assert not msg.hitboxes[FOREARM].measured
