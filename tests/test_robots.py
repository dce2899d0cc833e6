from __future__ import annotations

import math

import numpy as np
import pytest

from control.arm.kinematics import jacobian, tool_pose
from control.arm.robots import ROBOT_NAMES, get_robot
from hri.core.errors import ConfigError


@pytest.mark.parametrize("name", ROBOT_NAMES)
def test_every_builtin_robot_is_consistent(name: str) -> None:
    robot = get_robot(name)
    assert robot.name == name
    assert robot.source, "every table must cite its source"
    assert np.all(robot.radii > 0.0)
    assert np.all(robot.q_min < robot.q_max)
    assert np.all(robot.v_max > 0.0) and np.all(robot.a_max > 0.0)
    # The tool never starts inside or below the floor at the middle of the limits.
    q_mid = 0.5 * (robot.q_min + robot.q_max)
    assert tool_pose(robot, q_mid)[2, 3] > 0.0


def test_dof_of_the_builtin_robots() -> None:
    dofs = {name: get_robot(name).dof for name in ROBOT_NAMES}
    assert dofs == {"planar2r": 2, "cartesian3p": 3, "arm4": 4, "panda": 7, "ur5e": 6, "iiwa14": 7}


def test_unknown_robot_lists_the_valid_names() -> None:
    with pytest.raises(ConfigError, match="unknown robot 'pr2'; valid robots: 'planar2r'") as e:
        get_robot("pr2")
    for name in ROBOT_NAMES:
        assert repr(name) in str(e.value)


def test_get_robot_returns_independent_objects() -> None:
    assert get_robot("panda") is not get_robot("panda")


def test_planar2r_matches_the_seed_geometry() -> None:
    robot = get_robot("planar2r")
    rng = np.random.default_rng(3)
    for _ in range(20):
        t1, t2 = robot.random_q(rng)
        p = tool_pose(robot, np.array([t1, t2]))[:3, 3]
        x = 0.5 * math.cos(t1) + 0.5 * math.cos(t1 + t2)
        y = 0.5 * math.sin(t1) + 0.5 * math.sin(t1 + t2)
        base = robot.T_world_base[:3, 3]
        np.testing.assert_allclose(p, base + np.array([x, y, 0.0]), atol=1e-12)


def test_cartesian3p_slides_along_world_x_y_and_down() -> None:
    robot = get_robot("cartesian3p")
    q = robot.random_q(np.random.default_rng(5))
    J = jacobian(robot, q)
    np.testing.assert_allclose(J[:3], [[1, 0, 0], [0, 1, 0], [0, 0, -1]], atol=1e-12)
    np.testing.assert_allclose(J[3:], 0.0, atol=1e-12)


def test_panda_and_ur5e_zero_pose_flange_positions() -> None:
    # Published zero poses: Panda flange at (a7, 0, d1 + d3 + d5 - d_flange);
    # UR5e flange at (a2 + a3, -(d4 + d6), d1 - d5).
    p_panda = tool_pose(get_robot("panda"), np.zeros(7))[:3, 3]
    np.testing.assert_allclose(p_panda, [0.088, 0.0, 0.333 + 0.316 + 0.384 - 0.107], atol=1e-12)
    p_ur = tool_pose(get_robot("ur5e"), np.zeros(6))[:3, 3]
    np.testing.assert_allclose(
        p_ur, [-0.425 - 0.3922, -(0.1333 + 0.0996), 0.1625 - 0.0997], atol=1e-12
    )


def test_iiwa14_stretched_height_is_the_sum_of_offsets() -> None:
    p = tool_pose(get_robot("iiwa14"), np.zeros(7))[:3, 3]
    np.testing.assert_allclose(p, [0.0, 0.0, 0.36 + 0.42 + 0.4 + 0.126], atol=1e-12)
