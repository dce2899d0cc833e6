"""The reach task: the time-triggered controller drives the simulated arm to a random target.

Target choice: a random configuration inside the joint limits whose capsules are clear of each
other (the relative guards' gaps) and of the floor, along the path the chosen mode takes (if
whole-range draws keep failing, a target within ±1 rad / ±0.3 m of the start); its tool
position (forward kinematics) is the Cartesian target. The joint values themselves are
used as the target — they are an exact inverse-kinematics solution, so no IK branch choice or
residual enters (the final error is reported in joint space and at the tool).

Actuation: the controller's command holds for one period T, and a brake stops at rest
(`control.motion.joint`). The simulator realises a constant acceleration per call exactly at call
boundaries, so each period is played as k sub-periods τ = T/k; in each, the acceleration is
the one that lands on the model's speed at the sub-period end (zero once stopped), which never
reverses a joint. This deviates from the model only in the sub-period where a joint comes to
rest, by at most brake·τ²/8 in position — the stated tolerance of the checks below.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from control.arm.kinematics import link_segments, tool_pose
from control.arm.robot import Robot
from control.motion.joint import ControllerKind, integrate
from control.motion.loop import SimulatedClock, TimeTriggeredLoop
from control.motion.model import invariant
from control.motion.monitor import MonitorConfig, RuntimeMonitor
from control.motion.multi import (
    ControllerParams,
    Mode,
    MotionRefusedError,
    check_parallel_path,
    cycle,
    relative_gaps,
    relative_invariant_holds,
    synchronised,
    wrap_target,
)
from hri.core.errors import ConfigError, UnreachableError

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class ReachConfig:
    """Settings of one reach run.

    T: control period [s]; sub_period: τ, the simulator's call period [s] (T/τ integral);
    timestep: physics step [s]; brake_fraction: model B as a fraction of a_max (braking is
    commanded at a_max); max_cycles: give up after this many cycles; floor_clearance and
    clearance: [m] kept by the relative guards; path_margin: extra gap [m or rad] required along
    the planned path when drawing a target, so the conservative guards need not stall;
    brake_fault: fraction of a commanded deceleration the simulated actuator delivers (1:
    faithful; 0.8: the 20%-weak brake of the runtime-monitor test).
    """

    T: float = 0.002
    sub_period: float = 5e-4
    timestep: float = 2.5e-4
    brake_fraction: float = 0.7
    max_cycles: int = 60000
    floor_clearance: float = 0.01
    clearance: float = 0.005
    path_margin: float = 0.03
    tol: float = 1e-4
    brake_fault: float = 1.0


@dataclass(frozen=True)
class ReachResult:
    """Outcome of one reach run (JSON-ready through `as_dict`).

    q_start, q_target: (dof,) [rad or m]; p_target: (3,) tool target [m]; joint_error: max
    |q − q_target| at the end; tool_error: |p_tool − p_target| [m]; cycles: control cycles run;
    arrived: every joint at its target and at rest; stalled: at rest short of the target with a
    zero command, a fixed point (the seed controller's liveness gap); invariant_held: the joint
    invariants, the relative invariants and the model fit held at every cycle (within
    `tolerance`);
    violations: what broke first, if anything; min_gap: smallest relative gap seen [m or rad].
    """

    robot: str
    mode: Mode
    controller: ControllerKind
    q_start: FloatArray
    q_target: FloatArray
    p_target: FloatArray
    joint_error: float
    tool_error: float
    cycles: int
    arrived: bool
    stalled: bool
    invariant_held: bool
    violations: tuple[str, ...]
    min_gap: float
    tolerance: float
    monitor: dict[str, Any]
    overruns: int
    sim_seconds: float
    wall_seconds: float
    floor_contacts: int = 0
    extra: dict[str, Any] = field(default_factory=dict)

    def as_dict(self) -> dict[str, Any]:
        """Plain JSON-ready dict."""
        return {
            "robot": self.robot, "mode": self.mode, "controller": self.controller,
            "q_start": self.q_start.tolist(), "q_target": self.q_target.tolist(),
            "p_target": self.p_target.tolist(), "joint_error": self.joint_error,
            "tool_error": self.tool_error, "cycles": self.cycles, "arrived": self.arrived,
            "stalled": self.stalled,
            "invariant_held": self.invariant_held, "violations": list(self.violations),
            "min_gap": self.min_gap, "tolerance": self.tolerance, "monitor": self.monitor,
            "overruns": self.overruns, "sim_seconds": self.sim_seconds,
            "wall_seconds": self.wall_seconds, "floor_contacts": self.floor_contacts,
            **self.extra,
        }


def _floor_links(robot: Robot, floor_clearance: float) -> NDArray[np.bool_]:
    """Links checked against the floor: all but those that touch it at q = 0 (the mount)."""
    seg = link_segments(robot, np.zeros(robot.dof))
    low = seg[:, :, 2].min(axis=1) - robot.radii
    mounted = np.zeros(robot.dof, dtype=bool)
    for i in range(robot.dof):  # a link touching the floor at q = 0, and only its predecessors
        if low[i] < floor_clearance and (i == 0 or mounted[i - 1]):
            mounted[i] = True
    return ~mounted


def _clear(robot: Robot, params: ControllerParams, q: FloatArray, floor_clearance: float,
           margin: float | FloatArray = 0.0) -> bool:
    gaps = relative_gaps(robot, params.guards, q)
    if gaps.size and np.any(gaps < margin):
        return False
    seg = link_segments(robot, q)[_floor_links(robot, floor_clearance)]
    radii = robot.radii[_floor_links(robot, floor_clearance)]
    return bool(np.all(seg[:, :, 2] - radii[:, None] >= floor_clearance))


def _path(params: ControllerParams, q0: FloatArray, q1: FloatArray, samples: int = 60
          ) -> list[FloatArray]:
    """List configurations along the path the mode takes (joint by joint, or all at once)."""
    if params.mode == "parallel":
        return [q0 + s * (q1 - q0) for s in np.linspace(0.0, 1.0, samples + 1)]
    out: list[FloatArray] = []
    q = q0.copy()
    for i in range(len(q0)):
        for s in np.linspace(0.0, 1.0, samples // 2 + 1):
            p = q.copy()
            p[i] = q0[i] + s * (q1[i] - q0[i])
            out.append(p)
        q[i] = q1[i]
    return out


def choose_reach(robot: Robot, params: ControllerParams, rng: np.random.Generator,
                 floor_clearance: float = 0.01, attempts: int = 500, margin: float = 0.0
                 ) -> tuple[FloatArray, FloatArray]:
    """Draw (q_start, q_target) inside the limits, clear along the path the mode takes.

    margin: gap [m or rad] required along the path, capped per guarded row at half its gap in
    the DH zero configuration (some wrist pairs are always close).
    Raises UnreachableError when no such pair is found in `attempts` draws.
    """
    zero_gaps = relative_gaps(robot, params.guards, np.zeros(robot.dof))
    margin_rows = np.minimum(margin, 0.5 * np.maximum(zero_gaps, 0.0))
    # Half the draws over the whole range; then targets within ±1 rad (±0.3 m) of a clear
    # start, for arms whose long straight paths mostly self-collide (UR5e's ±2π joints).
    step = np.array([1.0 if j.kind == "revolute" else 0.3 for j in robot.joints])
    for attempt in range(attempts):
        q0 = robot.random_q(rng)
        if attempt < attempts // 2:
            q1 = wrap_target(robot, robot.random_q(rng))
        else:
            q1 = np.clip(q0 + rng.uniform(-step, step), robot.q_min, robot.q_max)
        if not (_clear(robot, params, q0, floor_clearance, margin_rows)
                and _clear(robot, params, q1, floor_clearance, margin_rows)):
            continue
        if params.mode == "parallel":
            try:
                check_parallel_path(params, q0, q1)
            except MotionRefusedError:
                continue
        if all(_clear(robot, params, q, floor_clearance, margin_rows)
               for q in _path(params, q0, q1)):
            return q0, q1
    raise UnreachableError(f"robot {robot.name!r}: no clear start/target pair found in "
                           f"{attempts} random draws (mode {params.mode!r})")


def _check_joints(params: ControllerParams, q: FloatArray, qd: FloatArray, q_target: FloatArray,
                  direction: FloatArray, tolerance: float, index: int, violations: list[str]
                  ) -> None:
    """Append a violation for every joint past its target or breaking ω² ≤ 2B(θf − θ).

    direction: (dof,) sign of q_target − q_start: the side a joint must never pass.
    """
    for i, lim in enumerate(params.limits):
        if direction[i] * (q[i] - q_target[i]) > tolerance:
            violations.append(f"cycle {index}: joint {i + 1} passed its target")
        s = 1.0 if q_target[i] >= q[i] else -1.0
        v = s * float(qd[i])
        if v > 0.0 and not invariant(s * q[i], v, s * q_target[i] + tolerance, lim.B):
            violations.append(f"cycle {index}: joint {i + 1} invariant ω² ≤ 2B(θf − θ) broken")


def run_reach(robot: Robot, rng: np.random.Generator, mode: Mode = "parallel",
              kind: ControllerKind = "max-admissible", config: ReachConfig | None = None,
              q_start: FloatArray | None = None, q_target: FloatArray | None = None
              ) -> ReachResult:
    """Run one time-triggered reach in MuJoCo (headless) and check safety at every cycle.

    q_start, q_target: optional fixed reach; parallel mode refuses a path that crosses a
    relative limit (MotionRefusedError), sequential mode takes the target inside the joint
    ranges (`wrap_target`). The joint invariants are checked at every sub-period boundary,
    the relative invariants and the model fit at every cycle.
    """
    from control.sim import Simulation  # heavy import (mujoco) only when simulating

    cfg = config if config is not None else ReachConfig()
    k = round(cfg.T / cfg.sub_period)
    if k < 1 or abs(k * cfg.sub_period - cfg.T) > 1e-9 * cfg.T:
        raise ConfigError(f"control period {cfg.T} s is not a whole multiple of the sub-period "
                          f"{cfg.sub_period} s")
    params = ControllerParams.for_robot(robot, cfg.T, kind=kind, mode=mode,
                                        brake_fraction=cfg.brake_fraction, tol=cfg.tol,
                                        clearance=cfg.clearance)
    if q_start is None or q_target is None:
        q0, q1 = choose_reach(robot, params, rng, cfg.floor_clearance, margin=cfg.path_margin)
    else:
        q0, q1 = robot.check_q(q_start), robot.check_q(q_target)
        if mode == "parallel":
            check_parallel_path(params, q0, q1)  # raises MotionRefusedError
        else:
            q1 = wrap_target(robot, q1)
    if mode == "parallel":
        params = synchronised(params, q0, q1)
    p_target = tool_pose(robot, q1)[:3, 3]
    brake_max = max(lim.brake_cmd for lim in params.limits)
    tolerance = brake_max * cfg.sub_period ** 2 / 8.0 + 1e-9
    monitor = RuntimeMonitor(T=cfg.T, limits=params.limits,
                             config=MonitorConfig(tol_pos=max(1e-6, 2 * tolerance)))
    violations: list[str] = []
    state: dict[str, Any] = {"arrived": False, "stalled": False, "min_gap": math.inf, "floor": 0,
                             "cache": None, "exact": 0, "stopped_by_monitor": False}
    direction = np.sign(q1 - q0)
    n = robot.dof
    tau = cfg.sub_period
    started = time.perf_counter()
    with Simulation(robot, timestep=cfg.timestep, control_period=tau) as sim:
        sim.reset(q0, np.zeros(n))

        def one_cycle(index: int, deadline: float) -> bool:
            q, qd = sim.q, sim.qd
            # Read rounding noise as rest, as the controller does (ControllerParams.speed_floor);
            # otherwise a command would count as "braking" a 1e-40 rad/s motion and hold.
            qd = np.where(np.abs(qd) < params.speed_floor, 0.0, qd)
            cmd = cycle(q, qd, q1, params, state["cache"])
            state["cache"] = cmd.cache
            state["exact"] += cmd.exact_gaps
            if cmd.arrived:
                state["arrived"] = True
                return False
            if not np.any(qd) and not np.any(cmd.qdd):
                # At rest with a zero command the next state is this one: a fixed point. It is
                # the seed controller's liveness gap (DESIGN.md §2) or a guard that holds.
                state["stalled"] = True
                return False
            qdd = monitor.filter(cmd.qdd, qd)
            if monitor.tripped and not np.any(qd):
                state["stopped_by_monitor"] = True
                return False
            # What the actuator delivers: a brake (command against the motion) scaled by the
            # injected fault, everything else as commanded.
            real = np.where(qdd * qd < 0.0, cfg.brake_fault * qdd, qdd)
            # Play the period as k sub-periods that follow the model exactly (module docstring).
            # Model states from the cycle start (a brake that reached rest keeps holding).
            for j in range(1, k + 1):
                target_qd = np.array([integrate(float(q[i]), float(qd[i]), float(real[i]),
                                                j * tau)[1] for i in range(n)])
                sim.step((target_qd - sim.qd) / tau)
                if j < k:  # inside the cycle too, at every sub-period boundary
                    _check_joints(params, sim.q, sim.qd, q1, direction, tolerance, index,
                                  violations)
            q_new, qd_new = sim.q, sim.qd
            monitor.check(index, q, qd, qdd, q_new, qd_new)
            _check_joints(params, q_new, qd_new, q1, direction, tolerance, index, violations)
            rel = relative_invariant_holds(robot, params.guards, q_new, qd_new)
            if not rel.all():
                violations.append(f"cycle {index}: relative invariant broken in rows "
                                  f"{np.flatnonzero(~rel).tolist()}")
            if params.guards.n_rows:
                gaps = relative_gaps(robot, params.guards, q_new)
                state["min_gap"] = min(state["min_gap"], float(gaps.min()))
            state["floor"] += sum(1 for c in sim.contacts() if c.other == "floor")
            return len(violations) < 20

        loop = TimeTriggeredLoop(cfg.T, SimulatedClock(), keep_ticks=False)
        stats = loop.run(one_cycle, cfg.max_cycles)
        q_end = sim.q
        p_end = sim.tool_pose()[:3, 3]
        sim_seconds = sim.time
    if monitor.tripped and cfg.brake_fault == 1.0:
        # A faithful plant that does not fit the model means the proofs do not describe it.
        violations.append("runtime monitor tripped: " + "; ".join(
            e.describe() for e in monitor.events[:2]))
    if state["floor"]:
        violations.append(f"{state['floor']} floor contact(s)")
    return ReachResult(
        robot=robot.name, mode=mode, controller=kind, q_start=q0, q_target=q1,
        p_target=p_target, joint_error=float(np.max(np.abs(q_end - q1))),
        tool_error=float(np.linalg.norm(p_end - p_target)), cycles=stats.cycles,
        arrived=bool(state["arrived"]), stalled=bool(state["stalled"]),
        invariant_held=not violations,
        violations=tuple(violations[:10]), min_gap=float(state["min_gap"]),
        tolerance=tolerance, monitor=monitor.report(), overruns=stats.overruns,
        sim_seconds=sim_seconds, wall_seconds=time.perf_counter() - started,
        floor_contacts=int(state["floor"]),
        extra={"exact_gap_cycles": int(state["exact"]),
               "stopped_by_monitor": bool(state["stopped_by_monitor"]),
               "brake_fault": cfg.brake_fault},
    )
