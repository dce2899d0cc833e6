from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from control.arm.kinematics import link_segments
from control.arm.robots import get_robot
from control.safety.hitboxes import HitboxArrays
from control.safety.limits import (
    RULE_NAMES,
    FixedZonesRule,
    HriRule,
    MinOfRules,
    SafetyScene,
    decide,
    link_speeds,
    make_rule,
    time_scale,
)
from control.safety.pairs import (
    SafetyParams,
    fast_link_limits,
    hitbox_limits,
    pair_geometry,
    prepare,
)
from control.safety.separation import max_link_speed_unmeasured
from hri.core.errors import ConfigError
from hri.core.messages import BodyRegion

ROBOT = get_robot("panda")
Q = np.array([0.0, -0.4, 0.0, -2.0, 0.0, 1.6, 0.8])
SEG = link_segments(ROBOT, Q)
NOMINAL = link_speeds(SEG, link_segments(ROBOT, Q + 0.8 * 1e-6), 1e-6)
PARAMS = SafetyParams()


def boxes(p0: list[list[float]], p1: list[list[float]] | None = None, *,
          region: BodyRegion | list[BodyRegion] = BodyRegion.TORSO, radius: float = 0.1,
          v: list[float] | None = None, measured: bool = True, sigma: float = 0.0,
          stamp: float = 10.0) -> HitboxArrays:
    a = np.array(p0, dtype=float)
    b = a.copy() if p1 is None else np.array(p1, dtype=float)
    n = a.shape[0]
    regions = [region] * n if isinstance(region, BodyRegion) else region
    vel = np.zeros((n, 3)) if v is None else np.tile(np.array(v, dtype=float), (n, 1))
    return HitboxArrays(p0=a, p1=b, radius=np.full(n, radius),
                        region=np.array([int(r) for r in regions], dtype=np.int64),
                        v0=vel, v1=vel.copy(), speed_sigma=np.full(n, sigma),
                        measured=np.full(n, measured), track_id=np.zeros(n, dtype=np.int64),
                        stamp_s=stamp)


def scene(hb: HitboxArrays, now: float = 10.05, valid: bool = True) -> SafetyScene:
    return SafetyScene(now_s=now, link_segments=SEG, link_radii=ROBOT.radii,
                       link_speed_nominal=NOMINAL, base_world=ROBOT.T_world_base[:3, 3],
                       hitboxes=hb, perception_stamp_s=hb.stamp_s, perception_valid=valid)


def test_unguarded_ignores_people_even_when_touching() -> None:
    hb = boxes([SEG[6, 1].tolist()], region=BodyRegion.FACE)
    d = decide(make_rule("unguarded"), scene(hb, valid=False), PARAMS)
    assert d.time_scale == 1.0 and not d.brake


@pytest.mark.parametrize(("distance", "scale"), [(3.0, 1.0), (2.0, 0.3), (1.0, 0.0)])
def test_fixed_zones_by_distance_from_base(distance: float, scale: float) -> None:
    base = ROBOT.T_world_base[:3, 3]
    # A standing person's capsule: the closest surface point is `distance` from the base.
    centre = base + np.array([distance + 0.1, 0.0, 0.0])
    hb = boxes([[centre[0], 0.0, base[2]]], [[centre[0], 0.0, base[2] + 1.7]], radius=0.1)
    d = decide(make_rule("fixed-zones"), scene(hb), PARAMS)
    assert d.time_scale == pytest.approx(scale)
    assert np.allclose(d.link_speed, scale * NOMINAL)


def test_ssm_classic_one_scale_no_regions_no_direction() -> None:
    far = [[1.0, 0.3, 0.5], [1.2, -0.4, 0.9]]
    results = []
    for region in (BodyRegion.HAND, BodyRegion.FACE):
        for v in ([0.0, 0.0, 0.0], [1.5, 0.0, 0.0], [-1.5, 0.0, 0.0]):
            hb = boxes(far, region=region, v=v)
            results.append(decide(make_rule("ssm-classic"), scene(hb), PARAMS).link_speed)
    for r in results:
        assert np.allclose(r, results[0])  # blind to region and to direction
        assert np.allclose(r, r[0])  # one limit for the whole robot
    hb = boxes(far)
    gap, _ = pair_geometry(SEG, ROBOT.radii, hb)
    expect = max_link_speed_unmeasured(gap.min(), v_c=0.0, margin=PARAMS.margin,
                                       T_r=PARAMS.reaction_time(0.05), a_s=PARAMS.stop_decel)
    assert results[0][0] == pytest.approx(float(expect))


def test_head_never_allows_contact_but_a_still_hand_may_be_touched_slowly() -> None:
    tip = SEG[6, 1].tolist()
    face = decide(HriRule(), scene(boxes([tip], region=BodyRegion.FACE)), PARAMS)
    assert face.link_speed[6] == 0.0 and face.time_scale == 0.0
    hand = decide(HriRule(), scene(boxes([tip], region=BodyRegion.HAND)), PARAMS)
    contact = PARAMS.regions[BodyRegion.HAND].contact_speed
    # Still at the stamp, but the hand may accelerate at its bound until the arm has reacted
    # and then braked from its allowed speed v to rest: v + a_h·(T_r + v/a_s) = contact.
    a_h = PARAMS.regions[BodyRegion.HAND].human_accel
    T_r = PARAMS.reaction_time(0.05)
    a_s = PARAMS.stop_decel
    assert 0.0 < contact - a_h * T_r < contact
    v = hand.link_speed[6]
    assert 0.0 < v < contact - a_h * T_r
    assert v + a_h * (T_r + v / a_s) == pytest.approx(contact)
    # A hand pushing into the link at 1 m/s leaves only contact - 1 m/s for the robot.
    pushing = boxes([tip], region=BodyRegion.HAND, v=[0.0, 0.0, 1.0])
    gap, normal = pair_geometry(SEG[6:], ROBOT.radii[6:], pushing)
    assert gap[0, 0] < 0.0
    lim = hitbox_limits(gap, normal, pushing, PARAMS, PARAMS.reaction_time(0.05))
    assert lim[0, 0] <= contact


@pytest.mark.parametrize("rule", ["hri", "ssm-classic", "fixed-zones"])
def test_stale_invalid_or_future_perception_brakes(rule: str) -> None:
    hb = boxes([[3.0, 3.0, 1.0]])
    ok = decide(make_rule(rule), scene(hb), PARAMS)
    assert not ok.brake and ok.time_scale == 1.0
    stale = decide(make_rule(rule), scene(hb, now=10.0 + PARAMS.max_perception_age_s + 0.01),
                   PARAMS)
    invalid = decide(make_rule(rule), scene(hb, valid=False), PARAMS)
    future = decide(make_rule(rule), scene(hb, now=9.9), PARAMS)
    for d, reason in ((stale, "stale"), (invalid, "invalid"), (future, "stale")):
        assert d.brake and d.time_scale == 0.0 and d.reason == reason
        assert np.all(d.link_speed == 0.0)
    cmd = stale.to_command(stamp_s=10.0, seq=4)
    assert cmd.brake and cmd.time_scale == 0.0


def test_nobody_means_full_speed() -> None:
    for name in RULE_NAMES:
        d = decide(make_rule(name), scene(HitboxArrays.empty(10.0)), PARAMS)
        assert d.time_scale == 1.0 and not d.brake


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(1, 25))
def test_fused_hot_path_equals_reference(seed: int, n: int) -> None:
    rng = np.random.default_rng(seed)
    p0 = rng.uniform([-1.0, -1.0, 0.0], [1.5, 1.0, 1.8], (n, 3))
    p1 = np.where(rng.random((n, 1)) < 0.3, p0, p0 + rng.normal(0, 0.3, (n, 3)))
    regions = [BodyRegion(int(r)) for r in rng.integers(0, len(BodyRegion), n)]
    hb = HitboxArrays(p0=p0, p1=p1, radius=rng.uniform(0.03, 0.2, n),
                      region=np.array([int(r) for r in regions], dtype=np.int64),
                      v0=rng.normal(0, 1, (n, 3)), v1=rng.normal(0, 1, (n, 3)),
                      # up to 2.5 m/s: measured bounds above the ISO speed, shown or not
                      speed_sigma=rng.uniform(0, 1.0, n) ** 2 * 2.5,
                      measured=rng.random(n) < 0.7,
                      track_id=np.zeros(n, dtype=np.int64), stamp_s=0.0)
    T_r = float(rng.uniform(0.01, 0.3))
    gap, normal = pair_geometry(SEG, ROBOT.radii, hb)
    ref = hitbox_limits(gap, normal, hb, PARAMS, T_r)
    fast = fast_link_limits(SEG, ROBOT.radii, prepare(hb, PARAMS), T_r, PARAMS.stop_decel)
    assert np.allclose(fast, ref, rtol=1e-9, atol=1e-9)
    # One deceleration per link: the reference with the same per-link values.
    decels = rng.uniform(0.05, 8.0, SEG.shape[0])
    ref_links = hitbox_limits(gap, normal, hb, PARAMS, T_r, a_s=decels)
    per_link = fast_link_limits(SEG, ROBOT.radii, prepare(hb, PARAMS), T_r, decels)
    assert np.allclose(per_link, ref_links, rtol=1e-9, atol=1e-9)


@settings(max_examples=60, deadline=None)
@given(limits=st.lists(st.floats(0.0, 3.0), min_size=7, max_size=7),
       nominal=st.lists(st.floats(0.0, 2.0), min_size=7, max_size=7))
def test_time_scale_respects_every_link_limit(limits: list[float], nominal: list[float]) -> None:
    lim, nom = np.array(limits), np.array(nominal)
    s = time_scale(lim, nom)
    assert 0.0 <= s <= 1.0
    assert np.all(s * nom <= lim + 1e-12)
    if 0.0 < s < 1.0:  # the binding link is at its limit
        assert np.any(np.isclose(s * nom, lim))


def test_hri_slows_for_an_approaching_person_more_than_for_one_leaving() -> None:
    where = [[0.9, 0.0, 0.6]]
    towards = decide(HriRule(), scene(boxes(where, v=[-1.0, 0.0, 0.0])), PARAMS)
    away = decide(HriRule(), scene(boxes(where, v=[1.0, 0.0, 0.0])), PARAMS)
    still = decide(HriRule(), scene(boxes(where)), PARAMS)
    assert np.all(away.link_speed >= still.link_speed)
    assert np.all(still.link_speed >= towards.link_speed)
    assert np.any(away.link_speed > towards.link_speed)


@pytest.mark.parametrize("region", [BodyRegion.TORSO, BodyRegion.HAND, BodyRegion.HEAD])
def test_a_measurement_too_uncertain_to_show_a_fast_person_is_never_worse_than_none(
        region: BodyRegion) -> None:
    """n·v + k·σ above the ISO speed counts only when |v| − k·σ shows the person faster than
    it; otherwise the ISO speed bounds it, as for the same person unmeasured."""
    where = [[0.9, 0.0, 0.6]]
    unmeasured = decide(HriRule(), scene(boxes(where, region=region, measured=False)), PARAMS)
    for v, sigma in ((-1.0, 2.0), (-0.2, 2.5), (1.0, 1.5), (-2.2, 0.9)):
        uncertain = decide(HriRule(), scene(boxes(where, region=region, v=[v, 0.0, 0.0],
                                                  sigma=sigma)), PARAMS)
        assert np.all(uncertain.link_speed >= unmeasured.link_speed - 1e-12), (v, sigma)
    # shown faster than the ISO speed (3 m/s towards, k·σ 0.3): its measured bound holds
    fast = decide(HriRule(), scene(boxes(where, region=region, v=[-3.0, 0.0, 0.0],
                                         sigma=0.3)), PARAMS)
    assert np.all(fast.link_speed <= unmeasured.link_speed + 1e-12)
    assert np.any(fast.link_speed < unmeasured.link_speed)


def test_min_of_rules_and_errors() -> None:
    hb = boxes([[2.0, 0.0, 0.5]])
    both = MinOfRules((HriRule(), FixedZonesRule()))
    lim = both.link_limits(scene(hb), PARAMS)
    assert np.allclose(lim, np.minimum(HriRule().link_limits(scene(hb), PARAMS),
                                       FixedZonesRule().link_limits(scene(hb), PARAMS)))
    with pytest.raises(ConfigError, match="unknown speed rule 'fast'; accepted: 'hri'"):
        make_rule("fast")
    with pytest.raises(ConfigError, match="stop_decel must be > 0"):
        SafetyParams(stop_decel=0.0)
    with pytest.raises(ConfigError, match="fixed zones need"):
        FixedZonesRule(outer_m=1.0, stop_m=2.0)


def test_link_speeds_from_two_poses() -> None:
    qd = np.zeros(7)
    qd[0] = 1.0  # rotate the base joint at 1 rad/s
    dt = 1e-6
    v = link_speeds(SEG, link_segments(ROBOT, Q + qd * dt), dt)
    # The fastest point of each link moves at |omega| times its distance from the z axis.
    radial = np.linalg.norm((SEG - ROBOT.T_world_base[:3, 3])[..., :2], axis=2).max(axis=1)
    assert np.allclose(v, radial, atol=1e-4)


def test_arm_scene_matches_kinematics() -> None:
    from control.safety.limits import arm_scene

    qd = np.full(7, 0.5)
    hb = boxes([[1.0, 0.0, 0.5]])
    sc = arm_scene(ROBOT, Q, qd, hb, now_s=10.02)
    assert np.allclose(sc.link_segments, SEG)
    assert sc.link_points is not None and sc.link_points.shape == (7, 5, 3)
    assert np.allclose(sc.link_points[:, 0], SEG[:, 0]) and np.allclose(sc.link_points[:, -1],
                                                                        SEG[:, 1])
    # Link speeds scale linearly with the joint velocity (v_link(s) = s·v_link(1)).
    half = arm_scene(ROBOT, Q, qd / 2, hb, now_s=10.02)
    assert np.allclose(half.link_speed_nominal, sc.link_speed_nominal / 2, rtol=1e-4,
                       atol=1e-9)
    assert sc.perception_stamp_s == 10.0 and sc.age_s == pytest.approx(0.02)
    with pytest.raises(ConfigError, match="qd_nominal must have shape \\(7,\\)"):
        arm_scene(ROBOT, Q, np.zeros(3), hb, now_s=10.0)


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_required_separation_agrees_with_the_limits(seed: int) -> None:
    from control.safety.pairs import required_separation

    rng = np.random.default_rng(seed)
    n = 4
    p0 = rng.uniform([0.3, -0.8, 0.0], [1.5, 0.8, 1.5], (n, 3))
    hb = HitboxArrays(p0=p0, p1=p0 + rng.normal(0, 0.2, (n, 3)), radius=np.full(n, 0.08),
                      region=rng.integers(0, len(BodyRegion), n).astype(np.int64),
                      v0=rng.normal(0, 0.8, (n, 3)), v1=rng.normal(0, 0.8, (n, 3)),
                      speed_sigma=np.full(n, 0.1), measured=rng.random(n) < 0.8,
                      track_id=np.zeros(n, dtype=np.int64), stamp_s=0.0)
    T_r = 0.1
    gap, normal = pair_geometry(SEG, ROBOT.radii, hb)
    limit = hitbox_limits(gap, normal, hb, PARAMS, T_r)  # (7, n)
    for j in range(n):
        v = limit[:, j]
        sp, g = required_separation(SEG, ROBOT.radii, v, hb, PARAMS, T_r)
        assert np.all(sp[:, j] <= g[:, j] + 1e-9)  # at the limit: no violation
        faster = v * 1.01 + 1e-3
        sp2, _ = required_separation(SEG, ROBOT.radii, faster, hb, PARAMS, T_r)
        assert np.all(sp2[:, j] > g[:, j])  # faster than the limit: a violation


@pytest.mark.parametrize("speed", [-3.0, -1.0, 0.0, 0.5, 2.5])
def test_fused_hot_path_equals_reference_on_crossing_points_and_fast_leavers(speed: float
                                                                          ) -> None:
    # Hitboxes whose axes cross link axes (no normal), point hitboxes, and people walking away
    # fast (the accel piece's C1 < 0 branch), for every region, measured or not.
    mid = 0.5 * (SEG[:, 0] + SEG[:, 1])
    p0 = np.concatenate([mid - [0.0, 0.2, 0.0], SEG[:, 0] + [0.3, 0.0, 0.0],
                         mid + [0.6, 0.1, 0.0]])
    p1 = np.concatenate([mid + [0.0, 0.2, 0.0], SEG[:, 0] + [0.3, 0.0, 0.0],
                         mid + [0.6, 0.1, 0.3]])
    n = p0.shape[0]
    rng = np.random.default_rng(int(10 * speed) + 40)
    away = (p0 - mid.mean(axis=0)) / np.linalg.norm(p0 - mid.mean(axis=0), axis=1)[:, None]
    hb = HitboxArrays(p0=p0, p1=p1, radius=rng.uniform(0.03, 0.2, n),
                      region=np.arange(n, dtype=np.int64) % len(BodyRegion),
                      v0=speed * away, v1=speed * away[::-1], speed_sigma=rng.uniform(0, 0.2, n),
                      measured=np.arange(n) % 3 != 0, track_id=np.zeros(n, dtype=np.int64),
                      stamp_s=0.0)
    for T_r in (0.005, 0.05, 0.4):
        gap, normal = pair_geometry(SEG, ROBOT.radii, hb)
        ref = hitbox_limits(gap, normal, hb, PARAMS, T_r)
        fast = fast_link_limits(SEG, ROBOT.radii, prepare(hb, PARAMS), T_r, PARAMS.stop_decel)
        np.testing.assert_allclose(fast, ref, rtol=1e-9, atol=1e-9)


def test_fused_hot_path_refuses_bad_shapes_and_decelerations() -> None:
    prep = prepare(boxes([[1.0, 0.0, 0.5]]), PARAMS)
    with pytest.raises(ConfigError, match=r"a_s must be one value or one per link \(7,\)"):
        fast_link_limits(SEG, ROBOT.radii, prep, 0.1, np.ones(6))
    with pytest.raises(ConfigError, match="all > 0 m/s²"):
        fast_link_limits(SEG, ROBOT.radii, prep, 0.1, 0.0)
    with pytest.raises(ConfigError, match=r"link_radii \(n,\), got \(7, 2, 3\) and \(6,\)"):
        fast_link_limits(SEG, ROBOT.radii[:6], prep, 0.1, 2.0)


def test_time_scale_brakes_on_an_undefined_limit_of_a_moving_link() -> None:
    nominal = np.array([0.0, 0.5, 1.0])
    assert time_scale(np.array([np.nan, 1.0, 2.0]), nominal) == 1.0  # the link at rest
    assert time_scale(np.array([1.0, np.nan, 2.0]), nominal) == 0.0
    assert time_scale(np.array([1.0, 0.25, np.inf]), nominal) == 0.5


def test_arm_scene_with_shared_segments_and_speeds_equals_the_computed_one() -> None:
    from control.safety.limits import arm_scene

    rng = np.random.default_rng(5)
    hb = boxes([[1.0, 0.0, 0.5]])
    for _ in range(5):
        q = ROBOT.random_q(rng)
        qd = rng.uniform(-1.0, 1.0, 7)
        own = arm_scene(ROBOT, q, qd, hb, now_s=10.02)
        # The speeds are the finite difference of the kinematics' segments (`link_speeds`).
        expect = link_speeds(link_segments(ROBOT, q), link_segments(ROBOT, q + qd * 1e-6), 1e-6)
        np.testing.assert_allclose(own.link_speed_nominal, expect, rtol=1e-12, atol=1e-12)
        shared = arm_scene(ROBOT, q, qd, hb, now_s=10.02, link_segments=link_segments(ROBOT, q))
        np.testing.assert_array_equal(shared.link_segments, own.link_segments)
        np.testing.assert_array_equal(shared.link_speed_nominal, own.link_speed_nominal)
        assert shared.link_points is not None and own.link_points is not None
        np.testing.assert_array_equal(shared.link_points, own.link_points)
        given_speed = arm_scene(ROBOT, q, qd, hb, now_s=10.02,
                                link_speed_nominal=2.0 * own.link_speed_nominal)
        np.testing.assert_array_equal(given_speed.link_speed_nominal,
                                      2.0 * own.link_speed_nominal)
    with pytest.raises(ConfigError, match="link_segments must have shape \\(7, 2, 3\\)"):
        arm_scene(ROBOT, Q, np.zeros(7), hb, now_s=10.0, link_segments=SEG[:3])
    with pytest.raises(ConfigError, match="link_speed_nominal must have shape \\(7,\\)"):
        arm_scene(ROBOT, Q, np.zeros(7), hb, now_s=10.0, link_speed_nominal=np.zeros(3))
    with pytest.raises(ConfigError, match="dt must be > 0 s"):
        arm_scene(ROBOT, Q, np.zeros(7), hb, now_s=10.0, dt=0.0)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), shape=st.tuples(st.integers(1, 6), st.integers(1, 6),
                                                       st.integers(1, 6)))
def test_padded_map_lookup_equals_heatmap_lookup(seed: int, shape: tuple[int, int, int]) -> None:
    from control.safety.heatmap import lookup
    from control.safety.limits import PaddedMap
    from hri.core.messages import SafetyMap

    rng = np.random.default_rng(seed)
    voxel = float(rng.uniform(0.02, 0.3))
    origin = rng.uniform(-1.0, 1.0, 3)
    grid = rng.uniform(0.0, 2.0, shape).astype(np.float32)
    m = SafetyMap(stamp_s=0.0, origin=origin, voxel_size=voxel, allowed_speed=grid)
    span = voxel * np.array(shape)
    # Inside, outside, far outside and exactly on voxel boundaries (corners included).
    pts = np.concatenate([
        origin + rng.uniform(-0.5, 1.5, (200, 3)) * span,
        origin + rng.uniform(-100.0, 100.0, (20, 3)),
        origin + voxel * rng.integers(-1, max(shape) + 2, (40, 3)),
    ])
    np.testing.assert_array_equal(PaddedMap.of(m).lookup(pts), lookup(m, pts))


CONTACT_REGIONS = [r for r in BodyRegion if PARAMS.regions[r].contact_speed > 0.0]


@settings(max_examples=60, deadline=None)
@given(v_n=st.floats(0.0, 2.5), sigma=st.floats(0.0, 0.3), age=st.floats(0.0, 0.25),
       offset=st.floats(0.0, 0.08), region=st.sampled_from(CONTACT_REGIONS),
       per_link=st.booleans())
def test_contact_speed_holds_while_the_person_accelerates_over_the_reaction_time(
        v_n: float, sigma: float, age: float, offset: float, region: BodyRegion,
        per_link: bool) -> None:
    # A body part touching the tool link (gap < 0), closing at v_n (+σ) at the stamp, keeps
    # accelerating at its region's bound until the arm has reacted (T_r after the stamp) and
    # braked from the allowed speed to rest (v/a_s more), never faster than the cap
    # max(ISO 13855, measured). Whatever the arm is allowed, the relative speed at contact
    # must stay within the region's limit (or the arm is at rest).
    tip = SEG[6, 1]
    axis = (SEG[6, 1] - SEG[6, 0]) / np.linalg.norm(SEG[6, 1] - SEG[6, 0])
    side = np.cross(axis, [1.0, 0.0, 0.0] if abs(axis[0]) < 0.9 else [0.0, 1.0, 0.0])
    side = side / np.linalg.norm(side)
    p = tip + offset * side  # offset 0: axes meet, the full speed is taken
    hb = boxes([p.tolist()], region=region, v=(-v_n * side).tolist(), sigma=sigma, radius=0.05)
    limit = PARAMS.regions[region]
    T_r = PARAMS.reaction_time(age)
    cap = max(2.0, v_n + sigma)
    gap, normal = pair_geometry(SEG, ROBOT.radii, hb)
    assert gap[6, 0] < 0.0
    decel = np.linspace(1.0, 4.0, 7) if per_link else None
    sc = SafetyScene(now_s=10.0 + age, link_segments=SEG, link_radii=ROBOT.radii,
                     link_speed_nominal=NOMINAL, base_world=ROBOT.T_world_base[:3, 3],
                     hitboxes=hb, perception_stamp_s=hb.stamp_s, link_decel=decel)
    fused = float(HriRule().link_limits(sc, PARAMS)[6])
    reference = float(hitbox_limits(gap, normal, hb, PARAMS, T_r, a_s=decel)[6, 0])
    a_s = float(decel[6]) if decel is not None else PARAMS.stop_decel
    for allowed in (fused, reference):
        assert allowed >= 0.0
        closing = min(cap, v_n + sigma + limit.human_accel * (T_r + allowed / a_s))
        assert allowed <= 1e-12 or allowed + closing <= limit.contact_speed + 1e-9
    assert fused == pytest.approx(reference, abs=1e-9)
