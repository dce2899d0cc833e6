from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from control.arm.kinematics import (
    _dh_frames,
    body_and_dh_frames,
    chain,
    check_link_lengths,
    forward_kinematics,
    ik_2r,
    jacobian,
    joint_positions,
    link_segments,
    link_segments_flat,
    rot_x,
    rot_z,
    rotation_error,
    solve_ik,
    tool_pose,
    trans,
)
from control.arm.robot import DHJoint, Robot
from control.arm.robots import ROBOT_NAMES, get_robot
from hri.core.errors import ConfigError, InputDataError, UnreachableError

ROBOTS = {name: get_robot(name) for name in ROBOT_NAMES}


def _fd_jacobian(name: str, q: np.ndarray, eps: float = 1e-6) -> np.ndarray:
    robot = ROBOTS[name]
    J = np.zeros((6, robot.dof))
    for i in range(robot.dof):
        dq = np.zeros(robot.dof)
        dq[i] = eps
        Tp, Tm = tool_pose(robot, q + dq), tool_pose(robot, q - dq)
        J[:3, i] = (Tp[:3, 3] - Tm[:3, 3]) / (2 * eps)
        J[3:, i] = rotation_error(Tp[:3, :3], Tm[:3, :3]) / (2 * eps)
    return J


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_frames_are_rigid_and_consistent(name: str) -> None:
    robot = ROBOTS[name]
    rng = np.random.default_rng(11)
    for _ in range(5):
        q = robot.random_q(rng)
        F = forward_kinematics(robot, q)
        assert F.shape == (robot.dof + 1, 4, 4)
        for T in F:
            np.testing.assert_allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3), atol=1e-12)
            assert np.linalg.det(T[:3, :3]) == pytest.approx(1.0, abs=1e-12)
        np.testing.assert_allclose(F[0], robot.T_world_base)
        np.testing.assert_allclose(joint_positions(robot, q), F[:, :3, 3])


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_jacobian_matches_finite_differences(name: str) -> None:
    robot = ROBOTS[name]
    rng = np.random.default_rng(7)
    for _ in range(4):
        q = robot.random_q(rng)
        np.testing.assert_allclose(jacobian(robot, q), _fd_jacobian(name, q), atol=1e-7)


@pytest.mark.parametrize("name", ["panda", "ur5e", "arm4"])
def test_jacobian_of_a_point_on_an_intermediate_frame(name: str) -> None:
    robot = ROBOTS[name]
    rng = np.random.default_rng(8)
    q = robot.random_q(rng)
    frame = robot.dof // 2
    p_frame = rng.normal(size=3) * 0.1
    J = jacobian(robot, q, frame=frame, p_frame=p_frame)
    eps = 1e-6

    def point(qq: np.ndarray) -> np.ndarray:
        T = forward_kinematics(robot, qq)[frame]
        return T[:3, :3] @ p_frame + T[:3, 3]

    for i in range(robot.dof):
        dq = np.zeros(robot.dof)
        dq[i] = eps
        np.testing.assert_allclose(J[:3, i], (point(q + dq) - point(q - dq)) / (2 * eps), atol=1e-7)
    assert np.all(J[:, frame:] == 0.0)
    with pytest.raises(ConfigError, match="frame must be in 0"):
        jacobian(robot, q, frame=robot.dof + 1)


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_link_segments_are_rigid_in_their_bodies_and_chain_to_the_tool(name: str) -> None:
    robot = ROBOTS[name]
    rng = np.random.default_rng(13)
    local = None
    for _ in range(5):
        q = robot.random_q(rng)
        B, _F = body_and_dh_frames(robot, q)
        seg = link_segments(robot, q)
        assert seg.shape == (robot.dof, 2, 3)
        # Each segment, seen from its own body, is the same at every q.
        inv = np.linalg.inv(B)
        pts = np.einsum("nij,nkj->nki", inv[:, :3, :3], seg) + inv[:, None, :3, 3]
        if local is None:
            local = pts
        np.testing.assert_allclose(pts, local, atol=1e-12)
        # Each segment starts on its joint axis and the last one ends at the tool point.
        for i in range(robot.dof):
            z, o = B[i, :3, 2], B[i, :3, 3]
            r = seg[i, 0] - o
            assert np.linalg.norm(r - (r @ z) * z) < 1e-12
        np.testing.assert_allclose(seg[-1, 1], tool_pose(robot, q)[:3, 3], atol=1e-12)


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_ik_round_trip_position_and_pose(name: str) -> None:
    robot = ROBOTS[name]
    rng = np.random.default_rng(21)
    for _ in range(2):
        q_true = robot.random_q(rng)
        T = tool_pose(robot, q_true)
        q = solve_ik(robot, T[:3, 3], rng=rng)
        assert robot.within_limits(q)
        np.testing.assert_allclose(tool_pose(robot, q)[:3, 3], T[:3, 3], atol=1e-6)
        q = solve_ik(robot, T[:3, 3], T[:3, :3], q0=robot.random_q(rng), rng=rng)
        assert robot.within_limits(q)
        T_got = tool_pose(robot, q)
        np.testing.assert_allclose(T_got[:3, 3], T[:3, 3], atol=1e-6)
        assert np.linalg.norm(rotation_error(T[:3, :3], T_got[:3, :3])) < 1e-6


def test_ik_rejects_a_target_beyond_reach_with_a_clear_message() -> None:
    robot = ROBOTS["panda"]
    with pytest.raises(UnreachableError) as e:
        solve_ik(robot, np.array([2.0, 0.0, 0.5]), rng=np.random.default_rng(0), restarts=2)
    msg = str(e.value)
    assert "robot 'panda' cannot reach p_world=[2.  0.  0.5]" in msg
    assert "best position residual" in msg
    assert "the target is 2.062 m from the base, the arm's reach is at most" in msg


def test_ik_rejects_an_off_plane_target_for_the_planar_arm() -> None:
    robot = ROBOTS["planar2r"]
    with pytest.raises(UnreachableError, match=r"best position residual 0\.1 m"):
        solve_ik(robot, np.array([0.5, 0.2, 0.6]), rng=np.random.default_rng(0), restarts=2)


def test_ik_rejects_malformed_targets() -> None:
    robot = ROBOTS["ur5e"]
    with pytest.raises(ConfigError, match="finite"):
        solve_ik(robot, np.array([np.nan, 0.0, 0.0]))
    with pytest.raises(ConfigError, match="rotation matrix"):
        solve_ik(robot, np.zeros(3), 2.0 * np.eye(3))


@given(
    l1=st.floats(0.1, 2.0),
    l2=st.floats(0.1, 2.0),
    t1=st.floats(-math.pi, math.pi),
    t2=st.floats(0.01, math.pi - 0.01),
    sign=st.sampled_from([1.0, -1.0]),
)
@settings(max_examples=200, deadline=None)
def test_ik_2r_both_branches_reach_and_one_is_the_original(
    l1: float, l2: float, t1: float, t2: float, sign: float
) -> None:
    t2 *= sign
    x = l1 * math.cos(t1) + l2 * math.cos(t1 + t2)
    y = l1 * math.sin(t1) + l2 * math.sin(t1 + t2)
    branches = ik_2r(l1, l2, x, y)
    assert branches[0][1] >= 0.0 >= branches[1][1]
    for a1, a2 in branches:
        assert l1 * math.cos(a1) + l2 * math.cos(a1 + a2) == pytest.approx(x, abs=1e-9)
        assert l1 * math.sin(a1) + l2 * math.sin(a1 + a2) == pytest.approx(y, abs=1e-9)
    mine = branches[0] if sign > 0 else branches[1]
    wrap = (mine - np.array([t1, t2]) + math.pi) % (2 * math.pi) - math.pi
    np.testing.assert_allclose(wrap, 0.0, atol=1e-6)


def test_ik_2r_rejects_points_outside_the_annulus() -> None:
    with pytest.raises(UnreachableError, match=r"outside the reachable annulus 0\.2 \.\. 1\.2 m"):
        ik_2r(0.7, 0.5, 1.3, 0.0)
    with pytest.raises(UnreachableError, match=r"\|cos θ2\| must be ≤ 1"):
        ik_2r(0.7, 0.5, 0.1, 0.0)


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_link_length_invariant_holds_for_fk_and_catches_corruption(name: str) -> None:
    robot = ROBOTS[name]
    rng = np.random.default_rng(17)
    for _ in range(5):
        q = robot.random_q(rng)
        p = joint_positions(robot, q)
        assert check_link_lengths(robot, q, p, tol=1e-12) == ()
        bad = p.copy()
        k = int(rng.integers(1, robot.dof + 1))
        bad[k] += np.array([0.0, 0.0, 0.01])
        violations = check_link_lengths(robot, q, bad, tol=1e-6)
        links = {v.link for v in violations}
        assert k in links and links <= {k, k + 1}
        for v in violations:
            assert abs(v.observed - v.expected) > 1e-6


def test_link_length_check_rejects_wrong_shapes() -> None:
    robot = ROBOTS["planar2r"]
    with pytest.raises(
        InputDataError, match=r"has 3 frame origins, got an array of shape \(2, 3\)"
    ):
        check_link_lengths(robot, np.zeros(2), np.zeros((2, 3)), tol=1e-6)


def test_wrong_joint_count_is_refused() -> None:
    with pytest.raises(ConfigError, match="robot 'panda' takes 7 joint values, got shape"):
        forward_kinematics(ROBOTS["panda"], np.zeros(6))


@st.composite
def robot_and_q(draw: st.DrawFn) -> tuple[str, np.ndarray]:
    name = draw(st.sampled_from(ROBOT_NAMES))
    robot = ROBOTS[name]
    u = draw(st.lists(st.floats(0.0, 1.0), min_size=robot.dof, max_size=robot.dof))
    return name, robot.q_min + np.array(u) * (robot.q_max - robot.q_min)


@given(robot_and_q())
@settings(max_examples=60, deadline=None)
def test_property_jacobian_and_link_lengths_anywhere_in_the_limits(
    case: tuple[str, np.ndarray],
) -> None:
    name, q = case
    robot = ROBOTS[name]
    np.testing.assert_allclose(jacobian(robot, q), _fd_jacobian(name, q), atol=2e-7)
    assert check_link_lengths(robot, q, joint_positions(robot, q), tol=1e-12) == ()


def _reference_jacobian(robot: Robot, q: np.ndarray) -> np.ndarray:
    """The tool Jacobian from the numpy chain product, column by column (z × r; z)."""
    F = _dh_frames(chain(robot), q)
    B = F[1:] @ chain(robot).S_inv
    p = (F[-1] @ robot.T_last_tool)[:3, 3]
    J = np.zeros((6, robot.dof))
    for k, j in enumerate(robot.joints):
        z, o = B[k, :3, 2], B[k, :3, 3]
        J[:, k] = np.r_[np.cross(z, p - o), z] if j.kind == "revolute" else np.r_[z, 0, 0, 0]
    return J


@st.composite
def random_robot_and_q(draw: st.DrawFn) -> tuple[Robot, np.ndarray]:
    """A random DH table (either convention, any twists, mixed joint kinds) and a q in it."""
    n = draw(st.integers(1, 7))
    size = st.floats(-0.6, 0.6)
    angle = st.one_of(st.floats(-math.pi, math.pi),
                      st.sampled_from([0.0, math.pi / 2, -math.pi / 2, math.pi]))
    joints = tuple(
        DHJoint(a=draw(size), alpha=draw(angle), d=draw(size), theta=draw(angle),
                kind=draw(st.sampled_from(["revolute", "prismatic"])), q_min=-2.0, q_max=2.0,
                v_max=1.0, a_max=1.0, radius=0.05)
        for _ in range(n))
    rot = rot_z(draw(angle)) @ rot_x(draw(angle))
    base = trans(draw(size), draw(size), draw(size)) @ rot
    tool = trans(draw(size), draw(size), draw(size)) @ rot_x(draw(angle))
    robot = Robot(name="random", joints=joints,
                  convention=draw(st.sampled_from(["standard", "modified"])),
                  T_world_base=base, T_last_tool=tool)
    u = draw(st.lists(st.floats(-2.0, 2.0), min_size=n, max_size=n))
    return robot, np.array(u)


@given(random_robot_and_q())
@settings(max_examples=80, deadline=None)
def test_generated_chain_code_equals_the_numpy_chain_product(
    case: tuple[Robot, np.ndarray],
) -> None:
    robot, q = case
    c = chain(robot)
    F_ref = _dh_frames(c, q)
    B_ref = F_ref[1:] @ c.S_inv
    seg_ref = (F_ref[1:, :3, :3] @ c.seg_frame + F_ref[1:, :3, 3:]).transpose(0, 2, 1)
    B, F = body_and_dh_frames(robot, q)
    np.testing.assert_allclose(F, F_ref, rtol=0, atol=1e-12)
    np.testing.assert_allclose(forward_kinematics(robot, q), F_ref, rtol=0, atol=1e-12)
    np.testing.assert_allclose(B, B_ref, rtol=0, atol=1e-12)
    np.testing.assert_allclose(link_segments(robot, q), seg_ref, rtol=0, atol=1e-12)
    assert link_segments_flat(robot, q) == link_segments(robot, q).reshape(-1).tolist()
    np.testing.assert_allclose(jacobian(robot, q), _reference_jacobian(robot, q), rtol=0,
                               atol=1e-12)


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_generated_chain_code_equals_the_numpy_chain_product_on_built_ins(name: str) -> None:
    robot = ROBOTS[name]
    rng = np.random.default_rng(21)
    c = chain(robot)
    for _ in range(20):
        q = robot.random_q(rng)
        F_ref = _dh_frames(c, q)
        np.testing.assert_allclose(forward_kinematics(robot, q), F_ref, rtol=0, atol=1e-12)
        seg_ref = (F_ref[1:, :3, :3] @ c.seg_frame + F_ref[1:, :3, 3:]).transpose(0, 2, 1)
        np.testing.assert_allclose(link_segments(robot, q), seg_ref, rtol=0, atol=1e-12)
        np.testing.assert_allclose(jacobian(robot, q), _reference_jacobian(robot, q), rtol=0,
                                   atol=1e-12)
