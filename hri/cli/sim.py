"""`hri sim`: run a time-triggered task on a simulated arm (MuJoCo, headless) and report safety."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

TASKS = ("reach", "seed-2r")


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add `hri sim`."""
    parser = subparsers.add_parser(
        "sim", help="simulate a time-triggered reach with a built-in robot (headless)",
        description="Drive a built-in robot in MuJoCo to a random reachable target with the "
        "time-triggered controller; print the final error, the cycle count and whether the "
        "safety invariant held at every cycle (exit status 1 if it did not).",
    )
    parser.add_argument("--robot", default="panda",
                        help="built-in robot: planar2r, cartesian3p, arm4, panda, ur5e, iiwa14")
    parser.add_argument("--task", default="reach", choices=TASKS,
                        help="reach: random reachable target; seed-2r: the seed paper's 2R "
                        "example (θ = (−10°, 170°), both joints +20°; planar2r only) — refused "
                        "in parallel mode, completed in sequential mode")
    parser.add_argument("--seed", type=int, default=0, help="random seed of the target")
    parser.add_argument("--mode", default="parallel", choices=("sequential", "parallel"),
                        help="move one joint at a time, or all joints at once")
    parser.add_argument("--controller", default="max-admissible",
                        choices=("seed", "max-admissible"), help="per-joint controller")
    parser.add_argument("--period", type=float, default=0.002, help="control period T [s]")
    parser.add_argument("--max-cycles", type=int, default=60000,
                        help="give up after this many control cycles")
    parser.add_argument("--brake-fault", type=float, default=1.0, metavar="FRACTION",
                        help="simulate an actuator that delivers only FRACTION of a commanded "
                        "deceleration (e.g. 0.8); the runtime monitor must trip and the arm stop")
    parser.add_argument("--json", type=Path, default=None, metavar="FILE",
                        help="also write the full result as JSON")
    parser.set_defaults(func=run)


def _stall_note(controller: str) -> str:
    if controller == "seed":
        return (" (stalled at rest short of the target: the seed controller's liveness gap, "
                "d < (A + B)·A·T²/(2B); try --controller max-admissible)")
    return " (stalled at rest: a relative-motion guard holds the arm)"


def run(args: argparse.Namespace) -> int:
    """Run the task; 0 if the invariant held at every cycle (even if the target was missed)."""
    import numpy as np

    from control.arm.robots import get_robot
    from control.motion.joint import check_kind
    from control.motion.multi import check_mode
    from control.tasks.reach import ReachConfig, run_reach
    from hri.core.errors import ConfigError

    robot = get_robot(args.robot)
    if not 0.0 < args.brake_fault <= 1.0:
        raise ConfigError(f"--brake-fault must be in (0, 1], got {args.brake_fault}")
    config = ReachConfig(T=args.period, sub_period=min(5e-4, args.period),
                         max_cycles=args.max_cycles, brake_fault=args.brake_fault)
    q_start = q_target = None
    if args.task == "seed-2r":
        if robot.name != "planar2r":
            raise ConfigError(f"task 'seed-2r' needs --robot planar2r, got {robot.name!r}")
        q_start, q_target = np.radians([-10.0, 170.0]), np.radians([10.0, 190.0])
    result = run_reach(robot, np.random.default_rng(args.seed), mode=check_mode(args.mode),
                       kind=check_kind(args.controller), config=config, q_start=q_start,
                       q_target=q_target)
    print(f"robot {result.robot}, task {args.task}, mode {result.mode}, "
          f"controller {result.controller}, T = {config.T * 1e3:g} ms, seed {args.seed}")
    print(f"target tool position [m]: {np.round(result.p_target, 4).tolist()} "
          f"(joint target used directly: FK of the target configuration, no IK)")
    print(f"cycles: {result.cycles} ({result.sim_seconds:.3f} s simulated, "
          f"{result.wall_seconds:.2f} s wall), arrived: {'yes' if result.arrived else 'no'}"
          + (_stall_note(result.controller) if result.stalled else ""))
    print(f"final error: joints {result.joint_error:.3g} (rad or m, max), tool "
          f"{result.tool_error * 1e3:.3g} mm")
    print(f"runtime monitor: {result.monitor['mismatches']} mismatch(es) in "
          f"{result.monitor['cycles_checked']} cycles; smallest relative gap "
          f"{result.min_gap:.4g}")
    if result.monitor["tripped"]:
        print(f"  tripped at cycle {result.monitor['tripped_at_cycle']} "
              f"(brake fault {args.brake_fault:g}); "
              + ("the arm braked to rest" if result.extra.get("stopped_by_monitor")
                 else "braking"))
        for line in result.monitor["first_events"][:2]:
            print(f"  {line}")
    held = "yes" if result.invariant_held else "NO"
    print(f"safety invariant held at every cycle: {held} (tolerance {result.tolerance:.2g})")
    for v in result.violations:
        print(f"  violation: {v}")
    if args.json is not None:
        args.json.write_text(json.dumps(result.as_dict(), indent=2) + "\n")
    return 0 if result.invariant_held else 1
