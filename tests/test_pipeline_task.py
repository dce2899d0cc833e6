"""The demo's task: a planned blocks task as a looping cycle of joint waypoints."""

from __future__ import annotations

import math

import numpy as np
import pytest

from control.arm.kinematics import tool_pose
from control.arm.robots import get_robot
from control.sim.blocks import cell_layout
from control.tasks.cycle import WaypointCycle, planned_cycle
from hri.core.errors import ConfigError
from hri.pipeline.config import TaskConfig


@pytest.fixture(scope="module")
def cycle2() -> np.ndarray:
    return planned_cycle(get_robot("panda"), 2, 0.0)


def test_planned_cycle_visits_both_blocks_with_the_tool_down_and_loops(
        cycle2: np.ndarray) -> None:
    robot = get_robot("panda")
    layout = cell_layout(2)
    tips = np.array([tool_pose(robot, q)[:3, 3] for q in cycle2])
    for q in cycle2:
        assert robot.within_limits(q)
        assert tool_pose(robot, q)[2, 2] < -0.999
    # suction contacts on the top face of a block on the table (pick a, put a down) and of a
    # block on the other (stack a on b, unstack it)
    x0, y0, z0 = layout.p_world_slot0
    slots_y = [y0 + i * layout.slot_pitch for i in range(2)]
    contact_z = sorted({round(z, 4) for z in tips[:, 2]})
    assert round(z0 + layout.block_size, 4) in contact_z
    assert round(z0 + 2 * layout.block_size, 4) in contact_z
    assert np.allclose(tips[:, 0], x0, atol=1e-5)
    assert all(min(abs(y - s) for s in slots_y) < 1e-5 for y in tips[:, 1])
    # build then unbuild: the last waypoint is where the first one is (the cycle closes)
    assert np.allclose(tips[0], tips[-1], atol=1e-5)
    # a tower of 2 and back: 4 moves, each with its contact point
    lowest = z0 + layout.block_size
    assert int(np.sum(np.isclose(tips[:, 2], lowest, atol=1e-5))) == 2  # pick a, put a down


def test_table_yaw_turns_the_whole_cycle_about_the_base(cycle2: np.ndarray) -> None:
    robot = get_robot("panda")
    turned = planned_cycle(robot, 2, math.radians(90.0))
    assert np.allclose(turned[:, 1:], cycle2[:, 1:])
    for q0, q1 in zip(cycle2, turned, strict=True):
        p0 = tool_pose(robot, q0)[:3, 3]
        p1 = tool_pose(robot, q1)[:3, 3]
        assert np.allclose(p1, (-p0[1], p0[0], p0[2]), atol=1e-6)


def test_cycle_counts_a_lap_only_after_every_waypoint() -> None:
    robot = get_robot("panda")
    task = WaypointCycle.for_task(robot, TaskConfig(blocks=2, table_yaw_deg=0.0))
    n = len(task.waypoints)
    assert n >= 8
    for _ in range(n - 1):
        task.arrived()
        assert task.cycles == 0
    task.arrived()
    assert task.cycles == 1 and task.index == 1


def test_fixed_waypoints_kind_and_bad_block_count() -> None:
    robot = get_robot("panda")
    fixed = WaypointCycle.for_task(robot, TaskConfig(kind="waypoints"))
    assert np.allclose(fixed.waypoints, TaskConfig().waypoints)
    with pytest.raises(ConfigError, match="blocks is 1; accepted: 2 to 8"):
        planned_cycle(robot, 1, 0.0)


def test_repeated_waypoints_are_refused_by_index() -> None:
    robot = get_robot("panda")
    q = (0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.8)
    other = (0.3, -0.3, 0.0, -2.0, 0.0, 1.9, 0.8)
    with pytest.raises(ConfigError, match="task waypoints 1 and 2 are equal"):
        WaypointCycle.for_robot(robot, (q, other, other))
    with pytest.raises(ConfigError, match="task waypoints 2 and 0 are equal"):
        WaypointCycle.for_robot(robot, (q, other, q))
    assert len(WaypointCycle.for_robot(robot, (q, other)).waypoints) == 2
