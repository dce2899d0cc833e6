"""The blocks-world cell in MuJoCo: a table, free-jointed blocks and the arm with a suction tool.

The plan executor (:mod:`control.tasks.execute`) drives the arm here and reads the final block
configuration back to check it against the planning goal.

The cell owns no MuJoCo state: it hands its table, blocks and welds to
:class:`control.sim.Simulation` as :class:`control.sim.mjcf.SceneExtras` and composes that
simulation (the only owner of ``MjModel``/``MjData``), so MuJoCo warnings raise and a control
period that is not a whole multiple of the physics step is refused here too.

Simplifications, stated:

- **Suction tool** = a weld equality constraint between the arm's last body and the block,
  activated on pick (at the current relative pose) and released on place. The cup attaches to
  whatever block's top face lies under the tool point, and refuses when another block's volume
  covers the tool point (the cup cannot seal) — so a plan that grasps a covered block fails in
  the simulator, not just in the bookkeeping.
- **Arm motion is prescribed** (``Simulation(arm_motion="prescribed")``): every physics step the
  arm's joints are set to the exact constant-acceleration solution of the commanded ``qdd``
  (computed torque is applied too, so the joint solve that moves the blocks sees a consistent
  arm). The arm therefore realises the controller's model exactly, whatever the carried block
  weighs; the blocks are fully dynamic.
- The arm does not collide with blocks or the table (contact bits): the cell has no gripper
  geometry, and the executor keeps the arm above the towers by its travel height.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from types import TracebackType

import numpy as np

from control.arm.robot import FloatArray, Robot
from control.planning.moves import TABLE, BlockLayout, Configuration
from control.sim.mjcf import SceneExtras, build_mjcf
from control.sim.simulation import Simulation
from hri.core.errors import ConfigError

# Contact bit of blocks and table: disjoint from the arm's (1), people's (2) and floor's (4).
BLOCK_BIT = 8
TABLE_THICKNESS = 0.04
# The cup seals on a face within this distance of the tool point [m].
SUCTION_REACH = 0.004


def cell_layout(n_blocks: int, *, table_top: float = 0.2, x: float = 0.45,
                block_size: float = 0.05, slot_pitch: float = 0.1, hover: float = 0.08
                ) -> BlockLayout:
    """Return the table slots for n_blocks blocks: one slot per block, centred on y = 0.

    table_top: height of the table surface [m]; x: distance of the slot row from the arm's
    base along world x [m]. Every slot and tower height of up to n_blocks lies in the Panda's
    workspace with the tool pointing down.
    """
    if n_blocks < 1:
        raise ConfigError(f"the cell needs at least one block, got {n_blocks}")
    y0 = -0.5 * (n_blocks - 1) * slot_pitch
    return BlockLayout(block_size=block_size, p_world_slot0=(x, y0, table_top),
                       slot_pitch=slot_pitch, hover=hover, slots=n_blocks)


def _vec(v: FloatArray | tuple[float, ...]) -> str:
    return " ".join(repr(float(x)) for x in v)


def blocks_extras(robot: Robot, p_world_blocks: Mapping[str, tuple[float, float, float]],
                  layout: BlockLayout) -> SceneExtras:
    """Return the cell's MJCF additions: table, bodies ``block_<name>``, welds ``suction_<name>``.

    p_world_blocks: block name -> centre of the block in the world [m].
    """
    half = 0.5 * layout.block_size
    x0, y0, z_top = layout.p_world_slot0
    y_end = y0 + (layout.slots - 1) * layout.slot_pitch
    table_half = (0.5 * layout.slot_pitch + 0.05, 0.5 * (y_end - y0) + layout.slot_pitch,
                  0.5 * TABLE_THICKNESS)
    bits = f'contype="{BLOCK_BIT}" conaffinity="{BLOCK_BIT}"'
    bodies = [
        f'<geom name="table" type="box" '
        f'pos="{_vec((x0, 0.5 * (y0 + y_end), z_top - table_half[2]))}" '
        f'size="{_vec(table_half)}" {bits} rgba="0.55 0.4 0.25 1"/>',
    ]
    welds = []
    last = f"link{robot.dof - 1}"
    for name, p in p_world_blocks.items():
        bodies.append(
            f'<body name="block_{name}" pos="{_vec(p)}"><freejoint name="block_{name}"/>'
            f'<geom name="block_{name}" type="box" size="{_vec((half, half, half))}" '
            f'density="500" {bits} rgba="0.2 0.6 0.3 1"/></body>'
        )
        welds.append(f'<weld name="suction_{name}" body1="{last}" body2="block_{name}" '
                     'active="false"/>')
    return SceneExtras(worldbody=tuple(bodies), equality=tuple(welds))


def blocks_mjcf(robot: Robot, p_world_blocks: Mapping[str, tuple[float, float, float]],
                layout: BlockLayout, timestep: float) -> str:
    """MJCF text of the cell: the arm scene plus :func:`blocks_extras`."""
    return build_mjcf(robot, people_capsules=0, floor=True, timestep=timestep,
                      extras=blocks_extras(robot, p_world_blocks, layout))


@dataclass(frozen=True)
class BlockPose:
    """Pose of one block from the simulator: centre p_world (3,) [m], R_world_block (3, 3)."""

    name: str
    p_world: FloatArray
    R_world_block: FloatArray


@dataclass(frozen=True)
class SuctionEvent:
    """What the cup did: ok, the block it holds or released (or None), and why not when not ok."""

    ok: bool
    block: str | None
    detail: str


class BlocksSimulation:
    """The blocks cell, stepped one control period at a time, over a composed :class:`Simulation`.

    robot: the arm (base at its T_world_base); p_world_blocks: initial block centres [m];
    layout: the table slots; timestep: physics step h [s]; control_period: the call period of
    :meth:`step` [s], a whole multiple (≥ 1) of h; q0: the arm's joints at reset (default zeros).
    Use as a context manager or call :meth:`close`.
    """

    def __init__(self, robot: Robot, p_world_blocks: Mapping[str, tuple[float, float, float]],
                 layout: BlockLayout, *, timestep: float = 5e-4, control_period: float = 5e-4,
                 q0: FloatArray | None = None) -> None:
        self.robot = robot
        self.layout = layout
        self.names = tuple(p_world_blocks)
        self.simulation = Simulation(
            robot, timestep=timestep, control_period=control_period, floor=True,
            extras=blocks_extras(robot, p_world_blocks, layout), arm_motion="prescribed")
        self.timestep = self.simulation.timestep
        self.control_period = self.simulation.control_period
        self.n_substeps = self.simulation.n_substeps
        self.xml = self.simulation.xml
        self.held: str | None = None
        self.reset(q0)

    # -- lifecycle -------------------------------------------------------------------------------
    def __enter__(self) -> BlocksSimulation:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()

    def close(self) -> None:
        """Release MuJoCo's model and data; the object is unusable afterwards."""
        self.simulation.close()

    def reset(self, q: FloatArray | None = None) -> None:
        """Time 0, arm at q (default zeros) and at rest, blocks at their initial centres."""
        self.simulation.reset(q)
        self.held = None

    # -- stepping --------------------------------------------------------------------------------
    def step(self, qdd_command: FloatArray) -> None:
        """Advance one control period with constant joint accelerations qdd, shape (dof,)."""
        self.simulation.step(qdd_command)

    @property
    def q(self) -> FloatArray:
        """Arm joint values [rad or m], shape (dof,) (a copy)."""
        return self.simulation.q

    @property
    def qd(self) -> FloatArray:
        """Arm joint speeds [rad/s or m/s], shape (dof,) (a copy)."""
        return self.simulation.qd

    @property
    def time(self) -> float:
        """Simulated time since the last reset [s]."""
        return self.simulation.time

    def tool_position(self) -> FloatArray:
        """Return the tool point (suction cup) in the world, shape (3,) [m]."""
        return self.simulation.tool_pose()[:3, 3]

    def block_poses(self) -> dict[str, BlockPose]:
        """Pose of every block, read from the simulator."""
        out = {}
        for b in self.names:
            T = self.simulation.body_pose(f"block_{b}")
            out[b] = BlockPose(b, T[:3, 3].copy(), T[:3, :3].copy())
        return out

    def block_speed(self) -> float:
        """Largest linear speed of any block [m/s] (settling check)."""
        return max((float(np.linalg.norm(self.simulation.free_body_velocity(f"block_{b}")))
                    for b in self.names), default=0.0)

    # -- suction ---------------------------------------------------------------------------------
    def _covering(self, p: FloatArray, poses: Mapping[str, BlockPose], skip: str | None
                  ) -> str | None:
        half = 0.5 * self.layout.block_size
        for b, pose in poses.items():
            if b == skip:
                continue
            local = pose.R_world_block.T @ (p - pose.p_world)
            if np.all(np.abs(local) <= half + SUCTION_REACH):
                return b
        return None

    def suction_on(self) -> SuctionEvent:
        """Attach the block whose top face is under the tool point (weld at the current pose)."""
        if self.held is not None:
            return SuctionEvent(False, self.held, f"the cup already holds {self.held!r}")
        p = self.tool_position()
        half = 0.5 * self.layout.block_size
        poses = self.block_poses()
        under = None
        for b, pose in poses.items():
            top = pose.p_world + pose.R_world_block[:, 2] * half
            local = pose.R_world_block.T @ (p - pose.p_world)
            if abs(float(p[2] - top[2])) <= SUCTION_REACH and np.all(np.abs(local[:2]) <= half):
                under = b
                break
        if under is None:
            return SuctionEvent(False, None, f"no block top face under the cup at "
                                f"{np.round(p, 3).tolist()}")
        cover = self._covering(p, poses, under)
        if cover is not None:
            return SuctionEvent(False, None, f"block {under!r} is covered by {cover!r}: the cup "
                                "cannot seal")
        self.simulation.set_weld(f"suction_{under}", True)
        self.held = under
        return SuctionEvent(True, under, "attached")

    def suction_off(self) -> SuctionEvent:
        """Release the held block (deactivate its weld)."""
        if self.held is None:
            return SuctionEvent(False, None, "the cup holds nothing")
        b = self.held
        self.simulation.set_weld(f"suction_{b}", False)
        self.held = None
        return SuctionEvent(True, b, "released")


@dataclass(frozen=True)
class SimulatedConfiguration:
    """Block configuration read from simulated poses; problems: blocks off the slot grid."""

    configuration: Configuration
    problems: tuple[str, ...]


def read_configuration(poses: Mapping[str, BlockPose], layout: BlockLayout,
                       tol: float | None = None) -> SimulatedConfiguration:
    """Which block rests on which, from the simulated poses and the slot grid.

    A block belongs to slot round((y − y0)/pitch) at level round((z − z_table)/size − ½); it
    must lie within `tol` [m] (default a quarter block) of that grid point and stand upright
    (within 10°), and a block above level 0 needs a block one level below in its slot.
    """
    size = layout.block_size
    tol_m = 0.25 * size if tol is None else tol
    x0, y0, z0 = layout.p_world_slot0
    below: dict[str, str] = {}
    slot: dict[str, int] = {}
    level: dict[str, int] = {}
    problems: list[str] = []
    for b, pose in poses.items():
        x, y, z = (float(v) for v in pose.p_world)
        s = round((y - y0) / layout.slot_pitch)
        lv = round((z - z0) / size - 0.5)
        grid = np.array(layout.p_world(s, lv)) if 0 <= s < layout.slots and lv >= 0 else None
        if grid is None or float(np.max(np.abs(pose.p_world - grid))) > tol_m:
            problems.append(f"block {b!r} at {np.round(pose.p_world, 3).tolist()} is not on a "
                            "table slot or tower")
            continue
        if float(abs(pose.R_world_block[2, 2])) < math.cos(math.radians(10.0)):
            problems.append(f"block {b!r} is tipped over")
            continue
        slot[b], level[b] = s, lv
    for b, lv in level.items():
        if lv == 0:
            below[b] = TABLE
            continue
        under = [c for c in level if slot[c] == slot[b] and level[c] == lv - 1]
        if not under:
            problems.append(f"block {b!r} floats at level {lv} of slot {slot[b]}")
            continue
        below[b] = under[0]
    return SimulatedConfiguration(Configuration(below, slot), tuple(problems))
