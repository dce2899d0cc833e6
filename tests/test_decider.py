"""The one decider: where the arm is on its task, per-link stopping, and suite = deployed node."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from control.arm.kinematics import link_segments
from control.arm.robots import get_robot
from control.safety.decider import (
    DECEL_GRID,
    Decided,
    Decider,
    TaskPath,
    decision_params,
)
from control.safety.hitboxes import HitboxArrays
from control.safety.human_aware import PathState, directed_rates, stop_decels
from control.safety.limits import make_rule
from control.safety.pairs import hitbox_limits, pair_geometry
from hri.core.errors import ConfigError
from hri.core.messages import ArmState, BodyRegion
from hri.evaluation.scenarios.suite import RunConfig, make_specs, run_scenario, task_path
from hri.pipeline.config import ControllerConfig, SafetyConfig
from hri.pipeline.nodes.controller import ControllerNode
from hri.pipeline.nodes.controller import task_path as cell_task_path
from hri.pipeline.nodes.safety import safety_params

T = 0.004
PATH = task_path(0.7)  # the suite's task, as the decider sees it


def _face_at(p: np.ndarray, stamp: float) -> HitboxArrays:
    p0 = p[None, :]
    z = np.zeros((1, 3))
    return HitboxArrays(p0=p0, p1=p0.copy(), radius=np.array([0.1]),
                        region=np.array([int(BodyRegion.FACE)]), v0=z, v1=z.copy(),
                        speed_sigma=np.array([0.1]), measured=np.ones(1, bool),
                        track_id=np.zeros(1, np.int64), stamp_s=stamp)


def _on(k: int, sigma: float, sigma_dot: float) -> tuple[np.ndarray, np.ndarray]:
    q_a, q_b = PATH.segment(k)
    return q_a + sigma * (q_b - q_a), sigma_dot * (q_b - q_a)


@settings(max_examples=40, deadline=None)
@given(k=st.integers(0, 5), sigma=st.floats(0.02, 0.98), frac=st.floats(0.01, 1.0))
def test_a_moving_arm_is_located_on_its_own_segment_only(k: int, sigma: float,
                                                          frac: float) -> None:
    q, qd = _on(k, sigma, frac * PATH.limits[k].v)
    (point,) = PATH.locate(q, qd)
    assert point.segment == k
    assert point.state.sigma == pytest.approx(sigma, abs=1e-12)
    assert point.state.sigma_dot == pytest.approx(frac * PATH.limits[k].v, rel=1e-12)


def test_an_arm_at_rest_on_a_waypoint_fits_both_segments_and_gets_the_stricter() -> None:
    q, qd = _on(1, 0.0, 0.0)  # at rest on waypoint 1: the end of segment 0, the start of 1
    points = PATH.locate(q, qd)
    assert {(p.segment, round(p.state.sigma, 9)) for p in points} >= {(0, 1.0), (1, 0.0)}
    decider = Decider(make_rule("hri"), PATH, decision_params(T, 1 / 30))
    tool = link_segments(PATH.robot, q)[-1, 1]
    face = _face_at(tool + np.array([0.5, 0.2, 0.0]), 0.0)
    each = [decider.decide_at(p, q, qd, face, 0.05).decision.time_scale for p in points]
    both = decider.decide(q, qd, face, 0.05)
    assert both.decision.time_scale == min(each) < 1.0
    assert both.point in points


def test_stale_perception_brakes_fresh_far_people_do_not() -> None:
    decider = Decider(make_rule("hri"), PATH, decision_params(T, 1 / 30))
    q, qd = _on(3, 0.3, PATH.limits[3].v)
    far_face = _face_at(np.array([3.0, 3.0, 1.5]), stamp=0.0)
    fresh = decider.decide(q, qd, far_face, 0.05).decision
    assert not fresh.brake and fresh.time_scale == 1.0
    stale = decider.decide(q, qd, far_face, 0.5).decision
    assert stale.brake and stale.reason == "stale" and stale.time_scale == 0.0
    invalid = decider.decide(q, qd, far_face, 0.05, perception_valid=False).decision
    assert invalid.brake and invalid.reason == "invalid"


def test_a_near_face_slows_the_arm_more_than_a_far_one() -> None:
    decider = Decider(make_rule("hri"), PATH, decision_params(T, 1 / 30))
    q, qd = _on(3, 0.5, PATH.limits[3].v)
    tool = link_segments(PATH.robot, q)[-1, 1]
    scales = [decider.decide(q, qd, _face_at(tool + np.array([d, 0.0, 0.0]), 0.0), 0.06)
              .decision.time_scale for d in (2.5, 0.9, 0.35)]
    assert scales[0] == 1.0 and scales[0] > scales[1] > scales[2] >= 0.0


def test_each_link_brakes_at_its_own_deceleration_and_the_hold_enters_the_reaction_time(
        ) -> None:
    params = decision_params(T, 1 / 30)
    decider = Decider(make_rule("hri"), PATH, params)
    state = PathState(0.5, PATH.limits[3].v)
    q, qd = _on(3, state.sigma, state.sigma_dot)
    tool = link_segments(PATH.robot, q)[-1, 1]
    people = _face_at(tool + np.array([0.6, 0.0, 0.0]), 0.0)
    got = decider.decide(q, qd, people, 0.06)
    k_eff, decels = stop_decels(PATH.profiles[3], got.point.state, PATH.limits[3], T, 1 / 30)
    scene = got.scene
    np.testing.assert_allclose(scene.link_decel, decels, rtol=1e-12)
    np.testing.assert_allclose(scene.link_speed_nominal, k_eff * PATH.limits[3].v, rtol=1e-12)
    # The reference maths with each link's own deceleration and T_r = age + T + the hold.
    T_r = 0.06 + T + 1 / 30
    assert params.reaction_time(scene.age_s) == pytest.approx(T_r)
    gap, normal = pair_geometry(scene.link_segments, scene.link_radii, people)
    # The hri scene carries the links' directed rates over the stretch (hold included).
    directed = directed_rates(PATH.profiles[3], got.point.state, PATH.limits[3], T, 1 / 30,
                              k_eff)
    assert scene.directed is not None
    np.testing.assert_allclose(scene.directed.lo, directed.lo, rtol=1e-12)
    np.testing.assert_allclose(scene.directed.hi, directed.hi, rtol=1e-12)
    ref = hitbox_limits(gap, normal, people, params, T_r, a_s=decels,
                        directed=directed).min(axis=1)
    np.testing.assert_allclose(got.decision.link_speed, ref, rtol=1e-9, atol=1e-9)
    # A face allows no contact: its pairs keep S_p with the links' full speed.
    full = hitbox_limits(gap, normal, people, params, T_r, a_s=decels).min(axis=1)
    np.testing.assert_array_equal(full, ref)
    # One deceleration for every link (the deployed controller before) is not what it uses.
    one = hitbox_limits(gap, normal, people, params, T_r).min(axis=1)
    assert not np.allclose(one, full, rtol=1e-3)
    # The baselines round each link's deceleration down to the grid: never faster.
    grid = np.floor(np.log(decels) / math.log(DECEL_GRID))
    rounded = hitbox_limits(gap, normal, people, params, T_r,
                            a_s=DECEL_GRID ** grid).min(axis=1)
    assert np.all(rounded <= got.decision.link_speed + 1e-12)


def _suite_decisions(controller: str) -> list[Decided]:
    seen: list[Decided] = []
    spec = make_specs("dangerous", 1, 3, duration_s=4.0)[0]  # a leaner reaching in
    run_scenario(spec, controller, RunConfig(), on_decision=seen.append)
    return seen


@pytest.mark.parametrize("controller", ["hri", "ssm-classic"])
def test_the_deployed_controller_decides_exactly_as_the_suite(controller: str) -> None:
    """The suite's own decisions of a scenario, replayed into a `ControllerNode` as its arm
    states and hitbox messages: every decision identical (time scale, link limits, reason)."""
    decisions = _suite_decisions(controller)
    cfg = RunConfig()
    node = ControllerNode(PATH.robot, SafetyConfig(rule=controller),
                          decision_params(cfg.control_period_s, cfg.decision_period_s),
                          path=PATH, watch=())
    compared = limited = 0
    stamp = -math.inf
    for suite in decisions:
        now = suite.scene.now_s
        hb = suite.scene.hitboxes
        node.offer_arm_state(ArmState(stamp_s=now, q=suite.q, qd=suite.qd))
        if hb.stamp_s < 0.0:  # nothing perceived yet: both brake
            assert suite.decision.brake and node.decide(now)[0].brake
            continue
        if hb.stamp_s > stamp:
            node.offer_hitboxes(hb.to_message())
            stamp = hb.stamp_s
        mine, _, _, _ = node.decide(now)
        assert node.last is not None and node.last.point == suite.point
        assert (mine.time_scale, mine.brake, mine.reason) == (
            suite.decision.time_scale, suite.decision.brake, suite.decision.reason)
        np.testing.assert_array_equal(mine.link_speed, suite.decision.link_speed)
        compared += 1
        limited += 0.0 < suite.decision.time_scale < 1.0
    assert compared > 0.8 * len(decisions) and limited > 5  # the leaner slows the arm


def test_the_cell_controller_adds_the_arm_watchdog_to_the_reaction_time() -> None:
    ctl = ControllerConfig(period_s=0.01, command_timeout_s=0.05)
    params = safety_params(SafetyConfig(), ctl)
    assert params.control_period_s == 0.01 and params.brake_delay_s == 0.05
    assert params.reaction_time(0.1) == pytest.approx(0.16)


def test_bad_tasks_and_holds_are_refused_by_name() -> None:
    robot = get_robot("panda")
    q = np.zeros(7)
    with pytest.raises(ConfigError, match="task segment 1 has equal ends"):
        TaskPath.build(robot, np.stack([q, q + 0.1, q + 0.1]), 1.0)
    with pytest.raises(ConfigError, match=r"task waypoints have shape \(1, 7\)"):
        TaskPath.build(robot, q[None, :], 1.0)
    with pytest.raises(ConfigError, match="decision hold 0.001 s must be >= control period"):
        decision_params(0.004, 0.001)
    path = cell_task_path(robot, np.stack([q, q + 0.1]), ControllerConfig())
    with pytest.raises(ConfigError, match="task path was built for robot 'panda', not for"):
        ControllerNode(get_robot("panda"), SafetyConfig(),
                       safety_params(SafetyConfig(), ControllerConfig()), path=path, watch=())
    decider = Decider(make_rule("hri"), path, decision_params(0.01, 0.05))
    with pytest.raises(ConfigError, match=r"qd must have shape \(7,\)"):
        decider.decide(q, np.zeros(3), HitboxArrays.empty(0.0), 0.0)
