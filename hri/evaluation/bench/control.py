"""Time one controller cycle (all joints and guards) for the Panda, and the simulator's speed.

Cycles are timed on the states of a real reach (parallel mode, max-admissible controller,
T = 1 ms, exact model plant), so the mix of cycles that recompute the capsule gaps and cycles
that bound them from the previous exact values (`control.motion.multi.GapCache`) is the one the
controller meets in operation; `cycle_exact_us` forces the exact computation every cycle.

`human_aware_cycle_us` times the full human-aware cycle on the same states (issue 5): the
deployed controller's decision (`control.safety.decider.Decider` with the `hri` rule, the task
being the reach and back) — the state located on the task, each link's nominal speed and
stopping deceleration, the link capsules from kinematics at q (computed once, shared by the
scene and the joint guards), 7 links against 20 hitboxes of a reaching person plus a heat-map
lookup of unknown occupancy — then the joint cycle with all braking guards
(`control.motion.multi.cycle`). The per-perception-frame hitbox constants (`pairs.prepare`) are
made once, as in operation (30 Hz perception, 1 kHz control). `safety_decision_us` is the
rule's decision alone on a fixed scene (`hri.evaluation.bench.human_aware_cycle`).
"""

from __future__ import annotations

import argparse
import time
from typing import Any

import numpy as np


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the benchmark's options."""
    parser.add_argument("--robot", default="panda", help="built-in robot (default panda)")
    parser.add_argument("--reaches", type=int, default=3, help="reaches whose states are timed")
    parser.add_argument("--seed", type=int, default=0, help="random seed of the reaches")
    parser.add_argument("--sim-seconds", type=float, default=2.0,
                        help="simulated time for the steps-per-second measurement [s]")


def _record_states(robot: Any, rng: np.random.Generator, T: float
                   ) -> tuple[list[tuple[Any, ...]], Any]:
    from control.motion.joint import integrate
    from control.motion.multi import ControllerParams, cycle, synchronised
    from control.tasks.reach import choose_reach

    base = ControllerParams.for_robot(robot, T, mode="parallel", brake_fraction=0.7)
    q0, q1 = choose_reach(robot, base, rng, margin=0.03)
    params = synchronised(base, q0, q1)
    q, qd, cache = q0.copy(), np.zeros(robot.dof), None
    states: list[tuple[Any, ...]] = []
    for _ in range(30000):
        states.append((q, qd, q1, cache))
        cmd = cycle(q, qd, q1, params, cache)
        cache = cmd.cache
        if cmd.arrived:
            break
        step = [integrate(float(a), float(b), float(c), T) for a, b, c in zip(q, qd, cmd.qdd,
                                                                               strict=True)]
        q = np.array([s[0] for s in step])
        qd = np.array([s[1] for s in step])
    return states, params


def _human_aware_samples(robot: Any, states: list[tuple[Any, ...]], params: Any, seed: int
                         ) -> list[float]:
    """Time the decider + joint guards on recorded states [µs]."""
    from control.motion.multi import cycle
    from control.safety.decider import Decider, TaskPath, decision_params
    from control.safety.limits import HriRule
    from hri.evaluation.bench.human_aware_cycle import cycle_scene

    scene0, safety_params = cycle_scene(seed)
    path = TaskPath.build(robot, np.stack([states[0][0], states[0][2]]), brake_fraction=0.7)
    decider = Decider(HriRule(), path, decision_params(params.T, params.T, safety_params))
    hitboxes, now_s, unknown = scene0.hitboxes, scene0.now_s, scene0.unknown_map
    samples: list[float] = []
    clock = time.perf_counter_ns
    for q, qd, q1, cache in states[::5]:
        t0 = clock()
        # The link capsules at q are computed once (in the scene) and shared with the guards.
        decided = decider.decide(q, qd, hitboxes, now_s, unknown_map=unknown)
        cycle(q, qd, q1, params, cache, link_segments=decided.scene.link_segments)
        samples.append((clock() - t0) * 1e-3)
    return samples


def run(args: argparse.Namespace) -> dict[str, Any]:
    """Run the benchmark and return its JSON-ready result."""
    from control.arm.robots import get_robot
    from control.motion.monitor import RuntimeMonitor
    from control.motion.multi import cycle
    from control.sim import Simulation
    from hri.core.stats import summarize
    from hri.evaluation.bench.human_aware_cycle import human_aware_cycle

    robot = get_robot(args.robot)
    rng = np.random.default_rng(args.seed)
    T = 1e-3
    samples: list[float] = []
    exact_samples: list[float] = []
    monitor_samples: list[float] = []
    n_exact = n_total = 0
    clock = time.perf_counter_ns
    for _ in range(args.reaches):
        states, params = _record_states(robot, rng, T)
        monitor = RuntimeMonitor(T=T, limits=params.limits)
        for q, qd, q1, cache in states:
            t0 = clock()
            cmd = cycle(q, qd, q1, params, cache)
            t1 = clock()
            samples.append((t1 - t0) * 1e-3)
            n_exact += cmd.exact_gaps
            n_total += 1
        for q, qd, q1, _ in states[::10]:
            t0 = clock()
            cycle(q, qd, q1, params, None)
            exact_samples.append((clock() - t0) * 1e-3)
            t0 = clock()
            monitor.check(0, q, qd, cmd.qdd, q, qd)
            monitor_samples.append((clock() - t0) * 1e-3)
    human_samples = _human_aware_samples(robot, states, params, args.seed)
    with Simulation(robot, timestep=2.5e-4, control_period=T) as sim:
        sim.reset(0.5 * (robot.q_min + robot.q_max))
        n_calls = max(1, round(args.sim_seconds / T))
        command = np.zeros(robot.dof)
        s0 = time.perf_counter()
        for _ in range(n_calls):
            sim.step(command)
        sim_elapsed = time.perf_counter() - s0
        physics_steps = n_calls * sim.n_substeps
    cycle_us = summarize(samples)
    return {
        "robot": robot.name,
        "control_period_s": T,
        "cycle_us": cycle_us,
        "cycle_exact_us": summarize(exact_samples),
        "monitor_check_us": summarize(monitor_samples),
        "exact_gap_fraction": n_exact / max(1, n_total),
        "guarded_pairs": int(params.guards.n_pairs),
        "human_aware_cycle_us": summarize(human_samples),
        "safety_decision_us": human_aware_cycle(iterations=1000, seed=args.seed)[
            "human_aware_cycle_us"],
        "target_human_aware_median_us": 200.0,
        "sim_steps_per_s": physics_steps / sim_elapsed,
        "sim_control_periods_per_s": n_calls / sim_elapsed,
        "sim_timestep_s": 2.5e-4,
        "target_cycle_median_us": 100.0,
        "ok": True,
    }
