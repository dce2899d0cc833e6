"""The scenario task: a Panda on a table repeating a pick-and-place cycle through fixed waypoints.

Waypoints are tool positions (gripper pointing down) solved by inverse kinematics once, each
seeded from the previous so consecutive joint solutions stay on one branch; the arm moves
between them along straight joint-space lines (`control.safety.human_aware.PathFollower`), stopping
at each, with a dwell at the pick and the place (gripper time). Every line is checked free of self-
collision (`control.motion.multi.check_parallel_path`) and above the table top.
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from control.arm.kinematics import link_segments, solve_ik
from control.arm.robot import Robot
from control.arm.robots import get_robot
from control.motion.multi import ControllerParams, check_parallel_path
from hri.core.errors import UnreachableError

FloatArray = NDArray[np.float64]

TABLE_Z = 0.75
"""Height [m] of the table top the robot base stands on (the cell frame's z = TABLE_Z plane)."""
PICK_XY = (0.5, -0.3)
PLACE_XY = (0.5, 0.3)
WORK_HEIGHT = 0.12     # tool above the table top at pick/place [m]
APPROACH_HEIGHT = 0.32  # tool above the table top between them [m]
R_DOWN = np.diag([1.0, -1.0, -1.0])  # tool z axis pointing down


@dataclass(frozen=True, eq=False)
class PickPlaceTask:
    """A closed cycle of joint-space waypoints.

    waypoints: (W, dof) [rad]; the cycle runs 0 → 1 → … → W−1 → 0; dwell: (W,) time [s] the
    arm rests at each waypoint after arriving; tool_points: (W, 3) tool positions [m, world].
    """

    robot: Robot
    waypoints: FloatArray
    dwell: FloatArray
    tool_points: FloatArray

    @property
    def n_segments(self) -> int:
        """Segments per cycle (one per waypoint, the last returns to the first)."""
        return int(self.waypoints.shape[0])

    def segment(self, k: int) -> tuple[FloatArray, FloatArray]:
        """Start and end joint values of segment k (any integer; the cycle repeats)."""
        w = self.n_segments
        return self.waypoints[k % w], self.waypoints[(k + 1) % w]

    def workspace(self) -> FloatArray:
        """Tool points (W, 3) [m] — where people reach in to meet the arm."""
        return self.tool_points


def mounted_panda() -> Robot:
    """Return the Panda with its base on the table top (world origin on the floor below)."""
    T = np.eye(4)
    T[2, 3] = TABLE_Z
    return dataclasses.replace(get_robot("panda"), T_world_base=T)


@functools.lru_cache(maxsize=1)
def pick_place_task() -> PickPlaceTask:
    """Build the standard pick-and-place cycle (6 segments) for `mounted_panda`."""
    robot = mounted_panda()
    z_work, z_app = TABLE_Z + WORK_HEIGHT, TABLE_Z + APPROACH_HEIGHT
    points = np.array([
        [*PICK_XY, z_app], [*PICK_XY, z_work], [*PICK_XY, z_app],
        [*PLACE_XY, z_app], [*PLACE_XY, z_work], [*PLACE_XY, z_app],
    ])
    dwell = np.array([0.0, 0.15, 0.0, 0.0, 0.15, 0.0])
    q_prev = np.array([0.0, -0.2, 0.0, -2.2, 0.0, 2.0, 0.785])
    qs = []
    rng = np.random.default_rng(0)
    for p in points:
        q = solve_ik(robot, p, R_DOWN, q0=q_prev, rng=rng, tol_pos=1e-5, tol_rot=1e-4)
        qs.append(q)
        q_prev = q
    waypoints = np.array(qs)
    params = ControllerParams.for_robot(robot, 0.004)
    for k in range(len(waypoints)):
        a, b = waypoints[k], waypoints[(k + 1) % len(waypoints)]
        check_parallel_path(params, a, b)
        for s in np.linspace(0.0, 1.0, 21):
            seg = link_segments(robot, a + s * (b - a))
            low = seg[1:, :, 2].min() - float(robot.radii.max())
            if low < TABLE_Z + 0.01:
                raise UnreachableError(f"pick-and-place segment {k} dips to z = {low:.3f} m, "
                                       f"below the table top {TABLE_Z} m")
    return PickPlaceTask(robot=robot, waypoints=waypoints, dwell=dwell, tool_points=points)
