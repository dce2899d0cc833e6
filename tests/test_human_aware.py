"""Human-aware controller: guarded path control, per-link stopping bounds, fail-safe braking."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from control.arm.kinematics import link_segments
from control.safety.decider import decision_params
from control.safety.hitboxes import HitboxArrays
from control.safety.human_aware import (
    PathLimits,
    PathState,
    SegmentProfile,
    advance,
    path_accel,
    stop_decels,
)
from control.safety.limits import SafetyScene, make_rule
from control.tasks.pick_place import pick_place_task
from hri.core.messages import BodyRegion

T = 0.004


def _segment(k: int) -> tuple[np.ndarray, np.ndarray, PathLimits, SegmentProfile]:
    task = pick_place_task()
    q_a, q_b = task.segment(k)
    return (q_a, q_b, PathLimits.for_segment(task.robot, q_a, q_b, 0.7),
            SegmentProfile.build(task.robot, q_a, q_b, cells=100))


@settings(max_examples=25, deadline=None)
@given(k=st.integers(0, 5), scale=st.floats(0.0, 1.0), steps=st.integers(10, 400))
def test_path_control_keeps_the_braking_invariant_and_the_cap(k: int, scale: float,
                                                              steps: int) -> None:
    _, _, lim, _ = _segment(k)
    state = PathState()
    for i in range(steps):
        s = 1.0 if i < steps // 2 else scale  # the cap drops half way
        prev = state.sigma_dot
        state = advance(state, path_accel(state, lim, s, T), T)
        # The last, shortened brake may overshoot by at most B·T² (see path_accel).
        slack = lim.B * T * T
        assert state.sigma_dot ** 2 <= 2 * lim.B * (1.0 + slack - state.sigma) + 1e-9
        assert state.sigma <= 1.0 + slack
        # Above the cap the arm only brakes; below it, it never passes the cap.
        assert state.sigma_dot <= max(prev, s * lim.v) + 1e-12


def test_path_control_reaches_the_waypoint_without_stalling() -> None:
    _, _, lim, _ = _segment(3)
    state = PathState()
    for _ in range(5000):
        state = advance(state, path_accel(state, lim, 1.0, T), T)
        if state.sigma_dot == 0.0 and abs(1.0 - state.sigma) <= 1e-4:
            break
    assert abs(1.0 - state.sigma) <= 1e-4 and state.sigma_dot == 0.0


@settings(max_examples=20, deadline=None)
@given(k=st.integers(0, 5), sigma=st.floats(0.0, 0.95), frac=st.floats(0.05, 1.0))
def test_links_stop_within_the_distance_their_deceleration_promises(k: int, sigma: float,
                                                                    frac: float) -> None:
    # Independent of the k-profile algebra: brake the path and measure every link's travel
    # with forward kinematics.
    q_a, q_b, lim, prof = _segment(k)
    task = pick_place_task()
    sd = frac * min(lim.v, math.sqrt(2 * lim.B * (1.0 - sigma)))
    state = PathState(sigma, sd)
    k_eff, decel = stop_decels(prof, state, lim, T, 0.0)  # braked at once: no hold
    v0 = k_eff * sd  # the speed the rules are told (≥ the true one)
    dq = q_b - q_a
    seg0 = link_segments(task.robot, q_a + sigma * dq)
    travel = np.zeros(task.robot.dof)
    prev = seg0
    t = 0.0
    while state.sigma_dot > 0.0:
        state = advance(state, path_accel(state, lim, 0.0, T), T)
        t += T
        seg = link_segments(task.robot, q_a + min(state.sigma, 1.0) * dq)
        travel += np.linalg.norm(seg - prev, axis=2).max(axis=1)
        prev = seg
    # A cycle of slack for the shortened last brake (path_accel).
    assert np.all(travel <= v0 ** 2 / (2 * decel) + v0 * T + 1e-9)
    assert t <= float(np.max(v0 / decel)) + 2 * T


@settings(max_examples=30, deadline=None)
@given(k=st.integers(0, 5), sigma=st.floats(0.0, 0.9), hold=st.floats(0.0, 0.2))
def test_links_travel_no_further_than_promised_over_the_hold_and_the_brake(
        k: int, sigma: float, hold: float) -> None:
    # The decision's cap stands for the hold (and a cycle): the arm may cruise that long before
    # braking. Every link's travel, by forward kinematics, stays within the rule's reaction
    # travel k_eff·σ̇·(hold + T) plus its braking distance S_s = v²/(2a).
    q_a, q_b, lim, prof = _segment(k)
    task = pick_place_task()
    state = PathState(sigma, lim.v)
    k_eff, decel = stop_decels(prof, state, lim, T, hold)
    v0 = k_eff * lim.v
    dq = q_b - q_a
    prev = link_segments(task.robot, q_a + sigma * dq)
    travel = np.zeros(task.robot.dof)
    t = 0.0
    while state.sigma_dot > 0.0 and state.sigma < 1.0:
        cruise = t < hold + T
        state = (PathState(state.sigma + lim.v * T, lim.v) if cruise
                 else advance(state, path_accel(state, lim, 0.0, T), T))
        t += T
        seg = link_segments(task.robot, q_a + min(state.sigma, 1.0) * dq)
        travel += np.linalg.norm(seg - prev, axis=2).max(axis=1)
        prev = seg
    # A cycle of slack for the discrete hold and the shortened last brake.
    assert np.all(travel <= v0 * (hold + T) + v0 ** 2 / (2 * decel) + 2 * v0 * T + 1e-9)


def _scene_with(region: BodyRegion, x: float, speed: float, age: float) -> SafetyScene:
    seg = np.array([[[-0.3, 0.0, 1.0], [0.0, 0.0, 1.0]]])
    p = np.array([[x, 0.0, 1.0]])
    v = np.array([[-speed, 0.0, 0.0]])
    hb = HitboxArrays(p0=p, p1=p.copy(), radius=np.array([0.05]), region=np.array([int(region)]),
                      v0=v, v1=v.copy(), speed_sigma=np.array([0.1]), measured=np.ones(1, bool),
                      track_id=np.zeros(1, np.int64), stamp_s=0.0)
    return SafetyScene(now_s=age, link_segments=seg, link_radii=np.array([0.05]),
                       link_speed_nominal=np.array([1.0]), base_world=np.zeros(3), hitboxes=hb,
                       perception_stamp_s=0.0)


def test_contact_speed_allows_for_the_persons_acceleration_over_reaction_and_braking() -> None:
    params = decision_params(T, 1 / 30)
    rule = make_rule("hri")  # the pipeline's rule, fused path
    hand = params.regions[BodyRegion.HAND]
    # Touching a hand closing at 0.3 m/s (σ 0.1): only the contact speed minus what the hand
    # can reach by the time the link could be at rest (reaction time, then braking from v_c
    # at the stopping deceleration) is allowed: v_c + 0.4 + a_h·(T_r + v_c/a_s) = V.
    scene = _scene_with(BodyRegion.HAND, 0.05, 0.3, age=0.0)
    T_r = params.reaction_time(0.0)
    a_h, a_s = hand.human_accel, params.stop_decel
    expected = (hand.contact_speed - 0.4 - a_h * T_r) / (1.0 + a_h / a_s)
    assert 0.0 < expected < hand.contact_speed - 0.4 - a_h * T_r
    assert np.isclose(expected + 0.4 + a_h * (T_r + expected / a_s), hand.contact_speed)
    assert np.isclose(rule.link_limits(scene, params)[0], expected)
    late = _scene_with(BodyRegion.HAND, 0.05, 0.3, age=0.1)
    assert rule.link_limits(late, params)[0] < expected  # older data, less contact speed
    far = _scene_with(BodyRegion.HAND, 1.5, 0.3, age=0.06)
    assert rule.link_limits(far, params)[0] > 1.0
    face = _scene_with(BodyRegion.FACE, 0.05, 0.3, age=0.06)
    assert rule.link_limits(face, params)[0] == 0.0


@settings(max_examples=40, deadline=None)
@given(k=st.integers(0, 5), sigma=st.floats(0.0, 1.0), frac=st.floats(0.0, 1.5))
def test_compiled_stop_decels_equal_the_profile_reference(k: int, sigma: float,
                                                          frac: float) -> None:
    _, _, lim, prof = _segment(k)
    state = PathState(sigma, frac * lim.v)
    hold = 1 / 30
    k_eff, decel = stop_decels(prof, state, lim, T, hold)
    # The same bound from `SegmentProfile.at` and `max_over` (module docstring), the stretch
    # running over the decision's hold and a cycle before braking.
    sd = max(state.sigma_dot, lim.v)
    reach = min(1.0, sigma + sd * (T + hold) + sd * sd / (2.0 * lim.B))
    react = min(1.0, sigma + sd * (T + hold))
    k_now = prof.at(sigma)
    k_max = np.maximum(prof.max_over(sigma, reach), k_now) + 1e-9
    ref = np.maximum(np.maximum(k_now, prof.max_over(sigma, react)), 0.5 * k_max)
    np.testing.assert_allclose(k_eff, ref, rtol=1e-14, atol=0.0)
    np.testing.assert_allclose(decel, np.maximum(lim.B * ref * ref / k_max, 1e-3), rtol=1e-14)
