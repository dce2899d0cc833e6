"""Plan execution: a blocks-world plan becomes joint-space waypoints run by the arm's controller.

Pipeline: PDDL plan → :func:`control.planning.moves_from_plan` (pick / place points) → tool
waypoints per move (travel height above the block → approach → contact → suction on/off →
approach → travel) → joint targets by inverse kinematics (tool pointing down, each solve seeded
with the previous waypoint's joints so consecutive targets stay on one branch) → one
point-to-point reach per waypoint under the time-triggered controller (`control.motion.multi.cycle`,
parallel mode synchronised onto the straight joint-space line; sequential where the parallel
path is refused) in the MuJoCo blocks cell (:mod:`control.sim.blocks`) → the final block
configuration read from the simulator and checked against the goal.

Travel height: the tool rises to ``table + n_blocks·size + hover`` between places, so the carried
block passes ``hover`` above the tallest tower the other blocks can form; the joint-space line
between two travel points is not a Cartesian line, and this margin covers its dip.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from control.arm.kinematics import solve_ik, tool_pose
from control.arm.robot import FloatArray, Robot
from control.motion.joint import integrate
from control.motion.loop import SimulatedClock, TimeTriggeredLoop
from control.motion.multi import (
    ControllerParams,
    MotionRefusedError,
    check_parallel_path,
    cycle,
    synchronised,
)
from control.planning.moves import BlockLayout, initial_configuration, moves_from_plan
from control.planning.pddl import Problem
from hri.core.errors import ConfigError

Action = Literal["none", "attach", "release"]

# The Panda's "ready" posture: tool pointing straight down above the table.
PANDA_HOME = (0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785)


@dataclass(frozen=True)
class ExecuteConfig:
    """Settings of plan execution.

    T: control period [s]; sub_period: the simulator's call period [s] (T/sub_period integral);
    timestep: physics step [s]; brake_fraction: model B as a fraction of a_max; tol: arrival
    tolerance per joint [rad]; max_reach_s: give up a reach after this much simulated time [s];
    settle_s: the arm holds still this long after a release so the block settles [s].
    """

    T: float = 0.002
    sub_period: float = 5e-4
    timestep: float = 5e-4
    brake_fraction: float = 0.7
    tol: float = 1e-4
    max_reach_s: float = 10.0
    settle_s: float = 0.05


@dataclass(frozen=True)
class Waypoint:
    """One joint-space target of a pick-and-place cycle.

    move: index of the plan move it belongs to; label: what it is ("travel", "approach",
    "contact"); p_world_tool: (3,) tool point target [m]; q: (dof,) joint target [rad];
    action: the suction action once the arm has arrived.
    """

    move: int
    label: str
    p_world_tool: FloatArray
    q: FloatArray
    action: Action


@dataclass(frozen=True)
class MoveStatus:
    """Outcome of one plan move: its PDDL step, pick/place, block, success and what happened."""

    step: str
    kind: str
    block: str
    ok: bool
    detail: str
    sim_seconds: float


@dataclass(frozen=True)
class ExecutionReport:
    """Outcome of executing a plan in the blocks cell.

    moves: per move; below / slot: the simulated final configuration; unmet: goal atoms the
    simulated configuration violates; problems: blocks off the slot grid, tipped or floating;
    sim_seconds: simulated time [s]; wall_seconds: wall time of the run [s]; cycles: control
    cycles run; reaches: point-to-point reaches run; sequential_reaches: those of them run in
    sequential mode because the parallel joint-space line was refused.
    """

    moves: tuple[MoveStatus, ...]
    below: dict[str, str]
    slot: dict[str, int]
    unmet: tuple[str, ...]
    problems: tuple[str, ...]
    sim_seconds: float
    wall_seconds: float
    cycles: int
    reaches: int
    sequential_reaches: int

    @property
    def goal_met(self) -> bool:
        """Every goal atom holds in the simulated final configuration."""
        return not self.unmet

    def as_dict(self) -> dict[str, Any]:
        """Plain JSON-ready dict."""
        return {
            "goal_met": self.goal_met, "unmet": list(self.unmet),
            "problems": list(self.problems), "below": self.below, "slot": self.slot,
            "moves": [{"step": m.step, "kind": m.kind, "block": m.block, "ok": m.ok,
                       "detail": m.detail, "sim_seconds": m.sim_seconds} for m in self.moves],
            "sim_seconds": self.sim_seconds, "wall_seconds": self.wall_seconds,
            "cycles": self.cycles, "reaches": self.reaches,
            "sequential_reaches": self.sequential_reaches,
        }


def _block_names(problem: Problem) -> list[str]:
    """Blocks of the initial state: every object of an `on` or `ontable` atom."""
    return sorted({a.args[0] for a in problem.init if a.predicate in ("on", "ontable")})


def pick_and_place_targets(robot: Robot, problem: Problem, plan: Sequence[str],
                           layout: BlockLayout, q_home: FloatArray | None = None,
                           rng: np.random.Generator | None = None) -> list[Waypoint]:
    """Joint-space waypoints of a blocks plan's moves, in execution order.

    Each move gives travel → approach → contact (suction action) → approach → travel; the
    tool points down as at q_home (default: the Panda's ready posture). Raises
    PlanInvalidError for a plan that is not a blocks-world plan and UnreachableError for a
    waypoint the arm cannot reach.
    """
    q_prev = robot.check_q(np.array(PANDA_HOME) if q_home is None else q_home)
    gen = rng if rng is not None else np.random.default_rng(0)
    R_world_down = tool_pose(robot, q_prev)[:3, :3]
    if R_world_down[2, 2] > -0.99:
        raise ConfigError("q_home must point the tool down (tool z axis along −z of the world)")
    moves, _ = moves_from_plan(problem, plan, layout)
    n_blocks = len(_block_names(problem))
    half = 0.5 * layout.block_size
    z_travel = layout.p_world_slot0[2] + n_blocks * layout.block_size + layout.hover
    out: list[Waypoint] = []
    last_p: FloatArray | None = None
    for i, mv in enumerate(moves):
        contact = np.array(mv.p_world) + (0.0, 0.0, half)
        approach = np.array(mv.p_world_hover) + (0.0, 0.0, half)
        travel = np.array((contact[0], contact[1], max(z_travel, approach[2])))
        action: Action = "attach" if mv.kind == "pick" else "release"
        points: list[tuple[str, FloatArray, Action]] = [
                  ("travel", travel, "none"), ("approach", approach, "none"),
                  ("contact", contact, action), ("approach", approach, "none"),
                  ("travel", travel, "none")]
        for label, p, act in points:
            if last_p is not None and act == "none" and float(np.linalg.norm(p - last_p)) < 1e-3:
                continue
            q = solve_ik(robot, p, R_world_down, q0=q_prev, rng=gen, tol_pos=1e-6, tol_rot=1e-5)
            out.append(Waypoint(i, label, p, q, act))
            q_prev, last_p = q, p
    return out


def _reach(sim: Any, params: ControllerParams, seq: ControllerParams, q_target: FloatArray,
           cfg: ExecuteConfig) -> tuple[bool, int, str]:
    """Drive the arm to q_target (at rest); returns (arrived, cycles, mode used)."""
    q0 = sim.q
    try:
        check_parallel_path(params, q0, q_target)
        p, mode = synchronised(params, q0, q_target), "parallel"
    except MotionRefusedError:
        p, mode = seq, "sequential"
    k = round(cfg.T / cfg.sub_period)
    tau = cfg.sub_period
    n = len(q0)
    state: dict[str, Any] = {"arrived": False, "cache": None}

    def one_cycle(index: int, deadline: float) -> bool:
        q, qd = sim.q, sim.qd
        qd = np.where(np.abs(qd) < p.speed_floor, 0.0, qd)
        cmd = cycle(q, qd, q_target, p, state["cache"])
        state["cache"] = cmd.cache
        if cmd.arrived:
            state["arrived"] = True
            return False
        if not np.any(qd) and not np.any(cmd.qdd):
            return False  # a fixed point short of the target: stalled
        # k sub-periods that follow the model exactly (as in control.tasks.reach.run_reach).
        for j in range(1, k + 1):
            target_qd = np.array([integrate(float(q[i]), float(qd[i]), float(cmd.qdd[i]),
                                            j * tau)[1] for i in range(n)])
            sim.step((target_qd - sim.qd) / tau)
        return True

    loop = TimeTriggeredLoop(cfg.T, SimulatedClock(), keep_ticks=False)
    stats = loop.run(one_cycle, max(1, math.ceil(cfg.max_reach_s / cfg.T)))
    return bool(state["arrived"]), stats.cycles, mode


def execute_plan(problem: Problem, plan: Sequence[str], *, robot: Robot | None = None,
                 layout: BlockLayout | None = None, config: ExecuteConfig | None = None,
                 now_s: Callable[[], float] = time.perf_counter,
                 progress: Callable[[MoveStatus], None] | None = None) -> ExecutionReport:
    """Run a blocks plan on the simulated arm and check the final configuration against the goal.

    The plan is not validated here (a wrong plan runs, and the simulator shows what it does);
    robot: default the Panda; layout: default :func:`control.sim.blocks.cell_layout`;
    now_s: wall clock for the report's wall_seconds; progress: called after every move.
    """
    from control.arm.robots import panda
    from control.sim.blocks import BlocksSimulation, cell_layout, read_configuration

    started = now_s()
    arm = robot if robot is not None else panda()
    names = _block_names(problem)
    if not names:
        raise ConfigError(f"problem {problem.name!r} has no blocks (no 'on' or 'ontable' atom in "
                          "its initial state); execution accepts blocks-world tasks only")
    lay = layout if layout is not None else cell_layout(len(names))
    cfg = config if config is not None else ExecuteConfig()
    init = initial_configuration(problem, lay)
    p_blocks = {b: lay.p_world(init.slot[b], init.level(b)) for b in names}
    moves, _ = moves_from_plan(problem, plan, lay)
    q_home = np.array(PANDA_HOME) if arm.name == "panda" else 0.5 * (arm.q_min + arm.q_max)
    waypoints = pick_and_place_targets(arm, problem, plan, lay, q_home)
    params = ControllerParams.for_robot(arm, cfg.T, mode="parallel",
                                        brake_fraction=cfg.brake_fraction, tol=cfg.tol)
    seq = ControllerParams.for_robot(arm, cfg.T, mode="sequential",
                                     brake_fraction=cfg.brake_fraction, tol=cfg.tol)
    statuses: list[MoveStatus] = []
    cycles = 0
    reaches = 0
    sequential = 0
    with BlocksSimulation(arm, p_blocks, lay, timestep=cfg.timestep,
                          control_period=cfg.sub_period, q0=q_home) as sim:
        current = 0
        notes: list[str] = []
        ok = True
        t_move = sim.time
        aborted = False

        def finish(index: int) -> None:
            mv = moves[index]
            status = MoveStatus(mv.step, mv.kind, mv.block, ok,
                                "; ".join(notes) if notes else "done", sim.time - t_move)
            statuses.append(status)
            if progress is not None:
                progress(status)

        for wp in waypoints:
            if wp.move != current:
                finish(current)
                current, notes, ok, t_move = wp.move, [], True, sim.time
            arrived, n_cycles, mode = _reach(sim, params, seq, wp.q, cfg)
            cycles += n_cycles
            reaches += 1
            sequential += mode == "sequential"
            if not arrived:
                ok = False
                notes.append(f"{wp.label} not reached ({mode} control stopped after "
                             f"{n_cycles} cycles)")
                aborted = True
                break
            if wp.action == "attach":
                ev = sim.suction_on()
                if not ev.ok or ev.block != moves[wp.move].block:
                    ok = False
                    notes.append(f"suction: {ev.detail}" if not ev.ok else
                                 f"suction took {ev.block!r}, not {moves[wp.move].block!r}")
            elif wp.action == "release":
                ev = sim.suction_off()
                if not ev.ok:
                    ok = False
                    notes.append(f"suction: {ev.detail}")
                for _ in range(max(0, round(cfg.settle_s / cfg.sub_period))):
                    sim.step(np.zeros(arm.dof))
        if waypoints:
            finish(current)
        for mv in moves[len(statuses):]:
            statuses.append(MoveStatus(mv.step, mv.kind, mv.block, False,
                                       "not run: execution stopped" if aborted else "not run",
                                       0.0))
        # Let the blocks come to rest before reading where they are.
        for _ in range(round(0.2 / cfg.sub_period)):
            sim.step(np.zeros(arm.dof))
        simulated = read_configuration(sim.block_poses(), lay)
        sim_seconds = sim.time
    unmet = tuple(simulated.configuration.satisfies(problem))
    return ExecutionReport(
        moves=tuple(statuses), below=dict(simulated.configuration.below),
        slot=dict(simulated.configuration.slot), unmet=unmet, problems=simulated.problems,
        sim_seconds=sim_seconds, wall_seconds=now_s() - started, cycles=cycles, reaches=reaches,
        sequential_reaches=sequential,
    )
