"""The arm's work: a pick-and-place cycle of joint-space waypoints, visited in order and repeated.

By default the cycle is planned: a blocks task solved by `control.planning` and turned into
joint targets by `control.tasks.execute.pick_and_place_targets` (`planned_cycle`); a cell may
instead give fixed joint waypoints.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal, Protocol

import numpy as np
from numpy.typing import NDArray

from control.arm.robot import Robot
from control.planning.domains import BLOCKS_DOMAIN
from hri.core.errors import ConfigError

FloatArray = NDArray[np.float64]


class TaskSpec(Protocol):
    """What a cell's ``[task]`` gives (`hri.pipeline.config.TaskConfig`)."""

    @property
    def kind(self) -> Literal["blocks", "waypoints"]:
        """Planned blocks task or given waypoints."""

    @property
    def blocks(self) -> int:
        """Blocks of the planned task."""

    @property
    def table_yaw_deg(self) -> float:
        """The table's turn about the base's z axis [deg]."""

    @property
    def waypoints(self) -> tuple[tuple[float, ...], ...]:
        """Joint waypoints [rad] of a ``waypoints`` task."""


@dataclass
class WaypointCycle:
    """Cursor over the waypoints (W, dof) [rad]; a cycle completes on returning to waypoint 0."""

    waypoints: FloatArray
    index: int = 1
    cycles: int = 0

    @staticmethod
    def for_robot(robot: Robot, waypoints: tuple[tuple[float, ...], ...]) -> WaypointCycle:
        """Check the waypoints against the robot's joint count and limits."""
        w = np.asarray(waypoints, dtype=np.float64)
        if w.ndim != 2 or w.shape[1] != robot.dof or w.shape[0] < 2:
            raise ConfigError(f"task waypoints have shape {w.shape}; expected (>= 2, "
                              f"{robot.dof}) for robot {robot.name!r}")
        for i, q in enumerate(w):
            if not robot.within_limits(q):
                raise ConfigError(f"task waypoint {i} {q.tolist()} is outside the joint limits "
                                  f"of {robot.name!r}")
            if np.array_equal(q, w[(i + 1) % len(w)]):
                raise ConfigError(f"task waypoints {i} and {(i + 1) % len(w)} are equal; "
                                  f"accepted: consecutive waypoints (the last and the first "
                                  f"too) that differ")
        return WaypointCycle(w)

    @staticmethod
    def for_task(robot: Robot, task: TaskSpec) -> WaypointCycle:
        """Build the cycle of a cell's ``[task]``: planned (``blocks``) or given waypoints."""
        if task.kind == "waypoints":
            return WaypointCycle.for_robot(robot, task.waypoints)
        q = planned_cycle(robot, task.blocks, math.radians(task.table_yaw_deg))
        return WaypointCycle.for_robot(robot, tuple(tuple(float(x) for x in r) for r in q))

    @property
    def start(self) -> FloatArray:
        """The first waypoint (where the arm starts)."""
        return np.asarray(self.waypoints[0])

    @property
    def target(self) -> FloatArray:
        """The waypoint the arm is moving to."""
        return np.asarray(self.waypoints[self.index])

    def arrived(self) -> None:
        """Advance to the next waypoint; count a cycle on reaching waypoint 0."""
        if self.index == 0:
            self.cycles += 1
        self.index = (self.index + 1) % len(self.waypoints)


_NAMES = "abcdefgh"


def _problem_text(n_blocks: int, goal: str, init: str) -> str:
    objs = " ".join(_NAMES[:n_blocks])
    return (f"(define (problem demo) (:domain blocks) (:objects {objs} - block)\n"
            f"  (:init {init} (handempty))\n  (:goal (and {goal})))")


def planned_cycle(robot: Robot, n_blocks: int, table_yaw_rad: float) -> FloatArray:
    """Joint waypoints (W, dof) [rad] of a planned blocks task that ends where it started.

    Two plans by `control.planning.solve`: stack the blocks into one tower (``a`` on ``b`` on
    …), then put them back on the table; `control.tasks.execute.pick_and_place_targets` turns both
    into joint targets for the cell's table (`control.sim.blocks.cell_layout`, in the base
    frame, turned by ``table_yaw_rad`` about the base's z axis). The tasks start and end at
    the travel point above the first block moved, so the list loops from its last waypoint
    to its first without the ready posture in between (the arm starts at waypoint 0). Raises
    ConfigError when a plan is not found.
    """
    import time

    from control.arm.robots import get_robot
    from control.planning import solve
    from control.planning.pddl import parse_domain_text, parse_problem_text
    from control.sim.blocks import cell_layout
    from control.tasks.execute import PANDA_HOME, pick_and_place_targets

    if not 2 <= n_blocks <= len(_NAMES):
        raise ConfigError(f"[task].blocks is {n_blocks}; accepted: 2 to {len(_NAMES)}")
    names = _NAMES[:n_blocks]
    on_table = " ".join(f"(ontable {x})" for x in names)
    clear_all = " ".join(f"(clear {x})" for x in names)
    tower = " ".join(f"(on {a} {b})" for a, b in zip(names, names[1:], strict=False))
    domain = parse_domain_text(BLOCKS_DOMAIN, "blocks.pddl")
    build = parse_problem_text(_problem_text(n_blocks, tower, f"{clear_all} {on_table}"),
                               domain)
    unbuild = parse_problem_text(_problem_text(
        n_blocks, on_table, f"(clear {names[0]}) (ontable {names[-1]}) {tower}"), domain)
    plan: list[str] = []
    for problem in (build, unbuild):
        result = solve(domain, problem, "gbfs", "hff", time.perf_counter, time_limit_s=10.0)
        if result.plan is None:
            raise ConfigError(f"no plan found for the demo's blocks task ({result.status})")
        plan.extend(result.plan)
    # Joint angles do not depend on where the base stands: plan for the base at the origin.
    base = get_robot(robot.name)
    q_home = np.array(PANDA_HOME) if robot.name == "panda" else 0.5 * (robot.q_min + robot.q_max)
    wps = pick_and_place_targets(base, build, plan, cell_layout(n_blocks), q_home,
                                 rng=np.random.default_rng(0))
    q = np.array([w.q for w in wps])
    q[:, 0] += table_yaw_rad  # the first joint turns the whole arm about the base's z axis
    return q
