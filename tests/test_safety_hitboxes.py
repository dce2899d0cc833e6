from __future__ import annotations

import numpy as np
import pytest
from bodies import STANDING
from hypothesis import given, settings
from hypothesis import strategies as st

from control.arm.robots import get_robot
from control.safety.hitboxes import (
    LAYOUT,
    UNMEASURED_SPEED_BOUND,
    BodyDimensions,
    HitboxArrays,
    HitboxModel,
)
from control.safety.limits import RULE_NAMES, arm_scene, decide, make_rule
from control.safety.pairs import SafetyParams
from hri.core.errors import ConfigError
from hri.core.messages import BodyRegion, Hitbox, HitboxSet, Skeleton3D
from hri.transport.codec import decode, encode

# Body segments whose points must lie in a hitbox of the given region (skeleton lines).
SEGMENTS = [(2, 3, BodyRegion.UPPER_ARM), (3, 4, BodyRegion.FOREARM), (8, 9, BodyRegion.THIGH),
            (9, 10, BodyRegion.LOWER_LEG), (14, 15, BodyRegion.EYES), (16, 17, BodyRegion.HEAD),
            (1, 8, BodyRegion.TORSO), (5, 6, BodyRegion.UPPER_ARM), (6, 7, BodyRegion.FOREARM),
            (12, 13, BodyRegion.LOWER_LEG)]


def skeleton(kp: np.ndarray = STANDING, valid: np.ndarray | None = None, sigma: float = 0.0,
             velocity: np.ndarray | None = None, stamp: float = 5.0) -> Skeleton3D:
    return Skeleton3D(
        track_id=3, stamp_s=stamp, frame_index=0, keypoints=kp,
        covariance=np.tile(np.eye(3) * sigma**2, (18, 1, 1)),
        velocity=np.zeros((18, 3)) if velocity is None else velocity,
        confidence=np.ones(18), valid=np.ones(18, bool) if valid is None else valid)


def _point_in(hb: HitboxArrays, p: np.ndarray, mask: np.ndarray) -> bool:
    ab = hb.p1 - hb.p0
    den = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-18)
    t = np.clip(np.einsum("ij,ij->i", p - hb.p0, ab) / den, 0.0, 1.0)
    d = np.linalg.norm(p - (hb.p0 + t[:, None] * ab), axis=1)
    return bool(np.any((d <= hb.radius + 1e-9) & mask))


def test_one_person_gives_20_tagged_hitboxes() -> None:
    hb = HitboxModel().from_skeleton(skeleton())
    assert len(hb) == 20 == len(LAYOUT)
    regions = [BodyRegion(int(r)) for r in hb.region]
    assert regions.count(BodyRegion.HAND) == 2 and regions.count(BodyRegion.TORSO) == 4
    assert {BodyRegion.HEAD, BodyRegion.FACE, BodyRegion.EYES} <= set(regions)
    assert hb.measured.all() and np.all(hb.track_id == 3) and hb.stamp_s == 5.0
    # The eyes and the nose are inside the face/eyes/head spheres.
    head_mask = np.isin(hb.region, [BodyRegion.FACE, BodyRegion.EYES, BodyRegion.HEAD])
    for k in (0, 14, 15, 16, 17):
        assert _point_in(hb, STANDING[k], head_mask)


def test_radius_grows_with_keypoint_uncertainty() -> None:
    model = HitboxModel(k_sigma=3.0)
    tight = model.from_skeleton(skeleton(sigma=0.0))
    loose = model.from_skeleton(skeleton(sigma=0.02))
    grow = loose.radius - tight.radius
    hands = tight.region == BodyRegion.HAND
    assert np.allclose(grow[~hands], 3.0 * 0.02)
    # The hand tip is extrapolated from wrist and elbow: its error adds up (1 + 2·0.75)·σ.
    assert np.allclose(grow[hands], 2.5 * 3.0 * 0.02)


@settings(max_examples=80, deadline=None)
@given(mask=st.lists(st.booleans(), min_size=18, max_size=18).filter(any),
       shift=st.tuples(st.floats(-2, 2), st.floats(-2, 2), st.floats(0, 0.5)))
def test_missing_keypoints_stay_conservative(mask: list[bool],
                                             shift: tuple[float, float, float]) -> None:
    """The true body segments still lie inside the same-region hitboxes built without them."""
    kp = STANDING + np.array(shift)
    valid = np.array(mask)
    hb = HitboxModel().from_skeleton(skeleton(kp=kp, valid=valid))
    assert len(hb) == 20
    # Any hitbox with an inferred endpoint is unmeasured (worst-case speed applies).
    for (a, b, _, _), measured in zip(LAYOUT, hb.measured, strict=True):
        if a < 18 and b < 18 and not (valid[a] and valid[b]):
            assert not measured
    for a, b, region in SEGMENTS:
        for lam in np.linspace(0.0, 1.0, 7):
            p = (1 - lam) * kp[a] + lam * kp[b]
            assert _point_in(hb, p, hb.region == region), (a, b, region, lam)


def test_no_valid_keypoint_means_no_hitboxes() -> None:
    hb = HitboxModel().from_skeleton(skeleton(valid=np.zeros(18, bool)))
    assert len(hb) == 0


@settings(max_examples=60, deadline=None)
@given(v=st.tuples(st.floats(-2, 2), st.floats(-2, 2), st.floats(-1, 1)),
       horizon=st.floats(0.0, 0.5), frac=st.floats(0.0, 1.0), seed=st.integers(0, 2**16))
def test_swept_hitboxes_cover_the_predicted_motion(v: tuple[float, float, float],
                                                   horizon: float, frac: float,
                                                   seed: int) -> None:
    rng = np.random.default_rng(seed)
    vel = np.tile(np.array(v), (18, 1))
    model = HitboxModel(velocity_sigma=0.05)
    hb = model.from_skeleton(skeleton(velocity=vel))
    a_max = 4.0
    swept = hb.swept(horizon, a_max)
    t = frac * horizon
    # Any motion with the measured velocity, a velocity error within k·sigma and bounded
    # acceleration keeps the body inside the swept capsules.
    err_v = rng.normal(size=3)
    err_v *= model.k_sigma * model.velocity_sigma / np.linalg.norm(err_v)
    acc = rng.normal(size=3)
    acc *= a_max / np.linalg.norm(acc)
    moved = STANDING + (np.array(v) + err_v) * t + 0.5 * acc * t * t
    for a, b, region in SEGMENTS:
        for lam in (0.0, 0.5, 1.0):
            p = (1 - lam) * moved[a] + lam * moved[b]
            assert _point_in(swept, p, swept.region == region)


def test_message_round_trip_keeps_geometry_direction_and_bounds_speed() -> None:
    vel = np.zeros((18, 3))
    vel[4] = [0.0, 1.0, 0.0]
    hb = HitboxModel(velocity_sigma=0.1).from_skeleton(skeleton(velocity=vel))
    msg = hb.to_message(seq=7)
    assert isinstance(msg, HitboxSet) and msg.seq == 7 and len(msg.hitboxes) == 20
    hand = [h for h in msg.hitboxes if h.region == BodyRegion.HAND][0]
    # Hand tip = wrist + 0.75·(wrist − elbow) moves at 1.75 m/s; plus k·sigma = 0.3.
    assert hand.speed_bound == pytest.approx(1.75 + 0.3)
    assert hand.measured and hand.v1.tolist() == pytest.approx([0.0, 1.75, 0.0])
    back = HitboxArrays.from_message(msg)
    for name in ("p0", "p1", "radius", "region", "v0", "v1", "speed_sigma", "measured",
                 "track_id"):
        assert np.array_equal(getattr(back, name), getattr(hb, name)), name
    assert back.stamp_s == hb.stamp_s


def test_sender_without_direction_is_read_conservatively() -> None:
    far = HitboxSet(stamp_s=1.0, hitboxes=(
        Hitbox(p0=[1, 0, 1], p1=[1, 0, 1.3], radius=0.1, region=BodyRegion.TORSO,
               speed_bound=3.0),  # above the ISO speed: an isotropic measured bound
        Hitbox(p0=[1, 0, 1], p1=[1, 0, 1.3], radius=0.1, region=BodyRegion.TORSO,
               speed_bound=0.5),  # below it: the default measured=False means ISO applies
    ))
    hb = HitboxArrays.from_message(far)
    assert hb.measured.tolist() == [True, False]
    assert hb.speed_sigma.tolist() == [3.0, 0.0]
    assert not hb.v0.any() and not hb.v1.any()
    assert hb.speed_bound().tolist() == [3.0, UNMEASURED_SPEED_BOUND]


ROBOT = get_robot("panda")
PARAMS = SafetyParams()


def _random_people(rng: np.random.Generator, stamp: float) -> HitboxArrays:
    model = HitboxModel(velocity_sigma=float(rng.uniform(0.0, 0.2)))
    parts = []
    for track in range(int(rng.integers(1, 3))):
        # Somewhere 0.7–2.5 m from the base, facing anywhere, walking at up to 2 m/s.
        yaw = rng.uniform(-np.pi, np.pi)
        rot = np.array([[np.cos(yaw), -np.sin(yaw), 0], [np.sin(yaw), np.cos(yaw), 0], [0, 0, 1]])
        offset = np.array([*(rng.uniform(0.7, 2.5) * np.array([np.cos(yaw), np.sin(yaw)])), 0])
        kp = STANDING @ rot.T + offset
        vel = np.tile(rng.normal(size=3) * rng.uniform(0.0, 1.0), (18, 1))
        vel += rng.normal(scale=0.3, size=(18, 3))  # limbs move on their own
        valid = rng.uniform(size=18) > 0.15  # some keypoints missing: unmeasured hitboxes
        parts.append(model.from_skeleton(Skeleton3D(
            track_id=track, stamp_s=stamp, frame_index=0, keypoints=kp,
            covariance=np.tile(np.eye(3) * rng.uniform(0, 0.02) ** 2, (18, 1, 1)),
            velocity=vel, confidence=np.ones(18), valid=valid)))
    return HitboxArrays.concat(parts)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_wire_round_trip_gives_the_same_speed_decisions(seed: int) -> None:
    rng = np.random.default_rng(seed)
    hb = _random_people(rng, stamp=4.0)
    wire = decode(encode(hb.to_message(seq=3)))
    assert isinstance(wire, HitboxSet)
    back = HitboxArrays.from_message(wire)
    q = ROBOT.random_q(rng)
    qd = rng.normal(scale=1.0, size=ROBOT.dof)
    for name in RULE_NAMES:
        here = decide(make_rule(name), arm_scene(ROBOT, q, qd, hb, now_s=4.05), PARAMS)
        there = decide(make_rule(name), arm_scene(ROBOT, q, qd, back, now_s=4.05), PARAMS)
        assert there.time_scale == here.time_scale, name
        assert np.array_equal(there.link_speed, here.link_speed), name
        assert there.brake == here.brake and there.reason == here.reason


def test_direction_survives_the_wire() -> None:
    # A person walking away at 1.5 m/s allows a faster arm than one walking towards it; the
    # old isotropic wire form could not tell them apart.
    base = ROBOT.T_world_base[:3, 3]
    q = np.array([0.0, -0.4, 0.0, -2.0, 0.0, 1.6, 0.8])
    qd = np.full(ROBOT.dof, 0.8)
    scales = []
    for sign in (1.0, -1.0):
        kp = STANDING + base + np.array([0.9, 0.0, 0.0])
        vel = np.tile([sign * 1.5, 0.0, 0.0], (18, 1))
        hb = HitboxModel().from_skeleton(skeleton(kp=kp, velocity=vel, stamp=4.0))
        back = HitboxArrays.from_message(decode(encode(hb.to_message())))  # type: ignore[arg-type]
        scales.append(decide(make_rule("hri"), arm_scene(ROBOT, q, qd, back, now_s=4.05),
                             PARAMS).time_scale)
    away, towards = scales
    assert away > towards


def test_bad_dimensions_are_rejected_with_a_clear_message() -> None:
    with pytest.raises(ConfigError, match="body dimension 'hand' must be > 0 m"):
        BodyDimensions(hand=0.0)
    with pytest.raises(ConfigError, match="k_sigma must be > 0"):
        HitboxModel(k_sigma=0.0)
    with pytest.raises(ConfigError, match="bone graph must connect every keypoint"):
        HitboxModel(dims=BodyDimensions(bones=((0, 1, 0.3),)))


def test_several_people_in_one_message() -> None:
    from hri.core.messages import SkeletonSet

    a = skeleton(stamp=5.0)
    b = Skeleton3D(track_id=4, stamp_s=5.0, frame_index=0, keypoints=STANDING + [1.0, 0, 0],
                   covariance=np.zeros((18, 3, 3)), velocity=np.zeros((18, 3)),
                   confidence=np.ones(18), valid=np.ones(18, bool))
    hb = HitboxModel().from_skeleton_set(SkeletonSet(stamp_s=5.0, frame_index=0,
                                                     skeletons=(a, b)))
    assert len(hb) == 40 and sorted(set(hb.track_id.tolist())) == [3, 4]
    assert hb.stamp_s == 5.0
    empty = HitboxModel().from_skeleton_set(SkeletonSet(stamp_s=6.0, frame_index=1))
    assert len(empty) == 0 and empty.stamp_s == 6.0
