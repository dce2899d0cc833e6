from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from control.safety.heatmap import (
    GAP_TABLE_STEP,
    MAP_FREE_SPEED,
    OccupancyParams,
    build_safety_map,
    lookup,
    occupancy_hitboxes,
    point_limits,
    remove_floor,
)
from control.safety.hitboxes import HitboxArrays
from control.safety.pairs import SafetyParams
from hri.core.errors import ConfigError
from hri.core.messages import BodyRegion

PARAMS = SafetyParams()


def random_hitboxes(rng: np.random.Generator, n: int) -> HitboxArrays:
    p0 = rng.uniform([-0.5, -0.5, 0.2], [0.5, 0.5, 1.2], (n, 3))
    p1 = p0 + rng.normal(0.0, 0.2, (n, 3))
    return HitboxArrays(p0=p0, p1=p1, radius=rng.uniform(0.03, 0.15, n),
                        region=rng.integers(0, len(BodyRegion), n).astype(np.int64),
                        v0=rng.normal(0, 0.7, (n, 3)), v1=rng.normal(0, 0.7, (n, 3)),
                        speed_sigma=rng.uniform(0, 0.3, n), measured=rng.random(n) < 0.7,
                        track_id=np.zeros(n, dtype=np.int64), stamp_s=1.0)


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_heatmap_agrees_with_direct_hitbox_computation(seed: int) -> None:
    rng = np.random.default_rng(seed)
    hb = random_hitboxes(rng, int(rng.integers(1, 6)))
    size, point_r = 0.1, 0.05
    origin = np.array([-1.0, -1.0, 0.0])
    m = build_safety_map(hb, PARAMS, origin=origin, shape=(20, 20, 15), voxel_size=size,
                         point_radius=point_r)
    pts = rng.uniform(origin, origin + size * np.array([20, 20, 15]), (300, 3))
    T_r = PARAMS.reaction_time(PARAMS.max_perception_age_s)
    from_map = lookup(m, pts)
    # Sound: never more than the exact (direction-aware or not) value at the point ...
    assert np.all(from_map <= point_limits(pts, hb, PARAMS, T_r, point_r) + 1e-9)
    assert np.all(from_map <= point_limits(pts, hb, PARAMS, T_r, point_r, isotropic=True)
                  + 1e-9)
    # ... and not stricter than the exact value one voxel diagonal closer.
    closer = point_limits(pts, hb, PARAMS, T_r, point_r + size * math.sqrt(3) + GAP_TABLE_STEP,
                          isotropic=True)
    assert np.all(from_map >= closer - 1e-5)


def test_lookup_outside_the_grid_is_fail_safe_and_empty_map_is_free() -> None:
    m = build_safety_map(HitboxArrays.empty(1.0), PARAMS, origin=np.zeros(3), shape=(4, 4, 4),
                         voxel_size=0.25)
    assert np.all(m.allowed_speed == np.float32(MAP_FREE_SPEED))
    pts = np.array([[0.5, 0.5, 0.5], [-0.1, 0.5, 0.5], [0.5, 0.5, 1.01]])
    assert lookup(m, pts).tolist() == [MAP_FREE_SPEED, 0.0, 0.0]
    assert lookup(m, pts, outside=7.0).tolist() == [MAP_FREE_SPEED, 7.0, 7.0]
    with pytest.raises(ConfigError, match="voxel_size must be > 0 m"):
        build_safety_map(HitboxArrays.empty(), PARAMS, origin=np.zeros(3), shape=(2, 2, 2),
                         voxel_size=0.0)


def _scene_cloud(rng: np.random.Generator, tilt: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    xy = rng.uniform(-1.5, 1.5, (6000, 2))
    floor = np.column_stack([xy, tilt * xy[:, 0] + rng.normal(0, 0.003, len(xy))])
    box = rng.uniform([0.6, 0.6, 0.3], [0.9, 0.8, 0.9], (1500, 3))  # unexplained object
    person = rng.uniform([-0.7, -0.2, 0.2], [-0.5, 0.0, 1.6], (1500, 3))  # inside a hitbox
    return np.concatenate([floor, box, person]), box


def _person() -> HitboxArrays:
    return HitboxArrays(p0=np.array([[-0.6, -0.1, 0.2]]), p1=np.array([[-0.6, -0.1, 1.6]]),
                        radius=np.array([0.2]), region=np.array([int(BodyRegion.TORSO)]),
                        v0=np.zeros((1, 3)), v1=np.zeros((1, 3)), speed_sigma=np.zeros(1),
                        measured=np.ones(1, bool), track_id=np.ones(1, dtype=np.int64),
                        stamp_s=2.0)


@pytest.mark.parametrize(("floor", "tilt"), [("ransac", 0.0), ("ransac", 0.03), ("z", 0.0)])
def test_occupancy_finds_the_unexplained_object_only(floor: str, tilt: float) -> None:
    rng = np.random.default_rng(1)
    cloud, box = _scene_cloud(rng, tilt)
    params = OccupancyParams(floor=floor)  # type: ignore[arg-type]
    found = occupancy_hitboxes(cloud, _person(), params, stamp_s=2.0)
    assert len(found) == 1
    assert found.region[0] == int(BodyRegion.UNKNOWN) and not found.measured[0]
    assert found.track_id[0] == -1 and found.stamp_s == 2.0
    # Every box point (bar the down-sampling error) lies in the capsule.
    ab = found.p1[0] - found.p0[0]
    t = np.clip((box - found.p0[0]) @ ab / (ab @ ab), 0.0, 1.0)
    d = np.linalg.norm(box - (found.p0[0] + t[:, None] * ab), axis=1)
    assert np.all(d <= found.radius[0] + params.voxel_size)


def test_floor_removal_keeps_objects_and_robot_exclusion_explains_points() -> None:
    rng = np.random.default_rng(2)
    cloud, box = _scene_cloud(rng)
    rest = remove_floor(cloud, OccupancyParams())
    assert np.all(rest[:, 2] > 0.02) and rest.shape[0] >= box.shape[0]
    centre = box.mean(axis=0)
    found = occupancy_hitboxes(cloud, _person(), OccupancyParams(), stamp_s=2.0,
                               exclude_p0=centre[None], exclude_p1=centre[None],
                               exclude_radius=np.array([0.5]))
    assert len(found) == 0
    with pytest.raises(ConfigError, match="floor method 'plane' is not one of 'ransac', 'z'"):
        OccupancyParams(floor="plane")  # type: ignore[arg-type]


def test_unknown_occupancy_gets_the_worst_case_speed() -> None:
    rng = np.random.default_rng(3)
    cloud, _ = _scene_cloud(rng)
    unknown = occupancy_hitboxes(cloud, _person(), OccupancyParams(), stamp_s=2.0)
    probe = unknown.p0[:1] + np.array([[0.0, 0.0, 0.0]])
    T_r = 0.1
    as_unknown = point_limits(probe + np.array([[0.0, -0.8, 0.0]]), unknown, PARAMS, T_r)
    still_hand = HitboxArrays(p0=unknown.p0, p1=unknown.p1, radius=unknown.radius,
                              region=np.array([int(BodyRegion.HAND)]), v0=unknown.v0,
                              v1=unknown.v1, speed_sigma=unknown.speed_sigma,
                              measured=np.ones(1, bool), track_id=unknown.track_id, stamp_s=2.0)
    as_hand = point_limits(probe + np.array([[0.0, -0.8, 0.0]]), still_hand, PARAMS, T_r)
    assert as_unknown[0] < as_hand[0]
