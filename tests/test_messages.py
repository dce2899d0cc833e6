"""Constructors of the typed messages validate shapes, dtypes, ranges and finiteness."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from hri.core.messages import (
    N_KEYPOINTS,
    ArmState,
    BodyRegion,
    Heartbeat,
    Hitbox,
    HitboxSet,
    MessageError,
    SafetyMap,
    Skeleton3D,
    SkeletonSet,
    SpeedCommand,
    implied_speed_bound,
)


def skeleton(track_id: int = 1, **over: object) -> Skeleton3D:
    rng = np.random.default_rng(abs(track_id))
    fields: dict[str, object] = dict(
        track_id=track_id, stamp_s=1.5, frame_index=7,
        keypoints=rng.normal(size=(N_KEYPOINTS, 3)),
        covariance=np.tile(np.eye(3) * 1e-4, (N_KEYPOINTS, 1, 1)),
        velocity=rng.normal(size=(N_KEYPOINTS, 3)),
        confidence=rng.uniform(size=N_KEYPOINTS),
        valid=np.ones(N_KEYPOINTS, dtype=bool),
    )
    fields.update(over)
    return Skeleton3D(**fields)  # type: ignore[arg-type]


def test_arrays_are_read_only_copies() -> None:
    kp = np.zeros((N_KEYPOINTS, 3))
    s = skeleton(keypoints=kp)
    kp[0, 0] = 5.0
    assert s.keypoints[0, 0] == 0.0
    with pytest.raises(ValueError):
        s.keypoints[0, 0] = 1.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.track_id = 3  # type: ignore[misc]


@pytest.mark.parametrize(("field", "value", "text"), [
    ("keypoints", np.zeros((17, 3)), "keypoints has shape (17, 3), expected (18, 3)"),
    ("covariance", np.zeros((18, 3)), "covariance has shape (18, 3), expected (18, 3, 3)"),
    ("velocity", np.full((18, 3), np.nan), "velocity contains NaN or infinity"),
    ("confidence", np.full(18, 1.5), "confidence values must lie in [0, 1]"),
    ("valid", np.ones(18), "valid has dtype float64, expected bool"),
    ("stamp_s", float("inf"), "stamp_s is inf; only finite values are accepted"),
    ("track_id", -2, "track_id is -2; accepted range is [0, 2147483647]"),
    ("frame_id", "", "frame_id '' must be a non-empty string"),
    ("schema_version", 1, "schema_version 1 is not supported; accepted: 3"),
    ("velocity_covariance", np.zeros((18, 3)),
     "velocity_covariance has shape (18, 3), expected (18, 3, 3)"),
    ("velocity_covariance", np.full((18, 3, 3), np.inf),
     "velocity_covariance contains NaN or infinity"),
    ("velocity_covariance", -np.tile(np.eye(3), (18, 1, 1)),
     "velocity_covariance has a negative variance on its diagonal"),
])
def test_skeleton_rejects(field: str, value: object, text: str) -> None:
    with pytest.raises(MessageError) as err:
        skeleton(**{field: value})
    assert text in str(err.value)


def test_skeleton_set_checks_members() -> None:
    with pytest.raises(MessageError, match=r"track ids must be unique within a frame, got \[1, 1"):
        SkeletonSet(stamp_s=1.0, frame_index=1, skeletons=(skeleton(1), skeleton(1)))
    with pytest.raises(MessageError, match="is in frame 'cam0' but the set is in 'world'"):
        SkeletonSet(stamp_s=1.0, frame_index=1, skeletons=(skeleton(1, frame_id="cam0"),))


def test_equality_compares_arrays() -> None:
    a = skeleton(1)
    assert a == skeleton(1)
    assert a != skeleton(1, keypoints=a.keypoints + 1e-9)
    assert a != skeleton(2)


def test_hitbox_region_and_ranges() -> None:
    h = Hitbox(p0=[0, 0, 0], p1=[0, 0, 0.3], radius=0.05, region=6, speed_bound=1.6)
    assert h.region is BodyRegion.FOREARM
    with pytest.raises(MessageError, match="region 99 is unknown; accepted: 'HEAD'"):
        Hitbox(p0=[0, 0, 0], p1=[0, 0, 0.3], radius=0.05, region=99, speed_bound=1.6)
    with pytest.raises(MessageError, match="radius is 0.0; it must be > 0"):
        Hitbox(p0=[0, 0, 0], p1=[0, 0, 0.3], radius=0.0, region=6, speed_bound=1.6)
    with pytest.raises(MessageError, match="hitboxes must hold Hitbox, got str"):
        HitboxSet(stamp_s=0.0, hitboxes=("x",))  # type: ignore[arg-type]


def test_safety_map_shape() -> None:
    m = SafetyMap(stamp_s=0.0, origin=[0, 0, 0], voxel_size=0.05,
                  allowed_speed=np.ones((4, 5, 6), dtype=np.float64))
    assert m.shape == (4, 5, 6) and m.allowed_speed.dtype == np.float32
    with pytest.raises(MessageError, match=r"allowed_speed has shape \(4, 5\), expected \(n, n"):
        SafetyMap(stamp_s=0.0, origin=[0, 0, 0], voxel_size=0.05, allowed_speed=np.ones((4, 5)))
    with pytest.raises(MessageError, match="allowed_speed values must be >= 0 m/s"):
        SafetyMap(stamp_s=0.0, origin=[0, 0, 0], voxel_size=0.05,
                  allowed_speed=-np.ones((1, 1, 1)))


def test_command_and_arm_state() -> None:
    with pytest.raises(MessageError, match=r"time_scale is 1.5; accepted range is \[0, 1\]"):
        SpeedCommand(stamp_s=0.0, time_scale=1.5, link_speed=np.ones(7))
    with pytest.raises(MessageError, match=r"q has shape \(7,\) but qd has shape \(6,\)"):
        ArmState(stamp_s=0.0, q=np.zeros(7), qd=np.zeros(6))
    with pytest.raises(MessageError, match="state 9 is unknown"):
        Heartbeat(node="perception", stamp_s=0.0, state=9)  # type: ignore[arg-type]


def test_skeleton_velocity_covariance_is_optional() -> None:
    a = skeleton(1)
    assert a.velocity_covariance is None
    vcov = np.tile(np.eye(3) * 0.01, (N_KEYPOINTS, 1, 1))
    b = skeleton(1, velocity_covariance=vcov)
    vcov[0, 0, 0] = 9.0  # the message holds its own read-only copy
    assert b.velocity_covariance is not None and b.velocity_covariance[0, 0, 0] == 0.01
    assert not b.velocity_covariance.flags.writeable
    assert a != b and b != a  # None against an array compares unequal, never raises
    assert b == skeleton(1, velocity_covariance=b.velocity_covariance)


def test_hitbox_direction_defaults_are_the_iso_worst_case() -> None:
    h = Hitbox(p0=[0, 0, 0], p1=[0, 0, 0.3], radius=0.05, region=6, speed_bound=1.6)
    assert h.measured is False and h.speed_sigma == 0.0
    assert np.array_equal(h.v0, np.zeros(3)) and np.array_equal(h.v1, np.zeros(3))
    assert not h.v0.flags.writeable


def hitbox(**over: object) -> Hitbox:
    fields: dict[str, object] = dict(p0=[0, 0, 0], p1=[0, 0, 0.3], radius=0.05, region=6,
                                     speed_bound=1.6, v0=[0.3, 0.4, 0.0], v1=[0.0, 0.0, 1.0],
                                     speed_sigma=0.2, measured=True)
    fields.update(over)
    return Hitbox(**fields)  # type: ignore[arg-type]


@pytest.mark.parametrize(("field", "value", "text"), [
    ("v0", [0.0, 0.0], "v0 has shape (2,), expected (3)"),
    ("v1", [0.0, np.nan, 0.0], "v1 contains NaN or infinity"),
    ("speed_sigma", -0.1, "speed_sigma is -0.1; it must be >= 0.0"),
    ("speed_sigma", np.inf, "speed_sigma is inf; only finite values are accepted"),
    ("measured", 1, "measured is 1; a bool is required"),
    ("speed_bound", 1.19, "speed_bound is 1.19 m/s but the velocity fields imply "
                          "max(|v0|, |v1|) + speed_sigma = 1.2 m/s"),
])
def test_hitbox_direction_fields_rejects(field: str, value: object, text: str) -> None:
    with pytest.raises(MessageError) as err:
        hitbox(**{field: value})
    assert text in str(err.value)


def test_hitbox_speed_bound_at_the_implied_bound_is_accepted() -> None:
    rng = np.random.default_rng(5)
    for _ in range(50):
        v0, v1, sigma = rng.normal(size=3), rng.normal(size=3), float(rng.uniform(0, 1))
        bound = float(implied_speed_bound(v0, v1, sigma))
        assert bound >= max(np.linalg.norm(v0), np.linalg.norm(v1))
        h = hitbox(v0=v0, v1=v1, speed_sigma=sigma, speed_bound=bound)
        assert h.speed_bound == bound
