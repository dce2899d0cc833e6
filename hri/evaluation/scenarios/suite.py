"""The safety scenario suite: N seeded scenarios × speed rules in MuJoCo, judged by the oracle.

One run: the Panda repeats the pick-and-place cycle (`task`) under the human-aware controller
(`control.safety.human_aware`) with one rule; people (`people`) move as kinematic capsules in
MuJoCo; the controller sees them only through `perception_model`; the `oracle` judges contacts and
separation from the ground truth. Every controller gets the same people and the same perceived
frames for a scenario (both drawn from the scenario's seed), so differences are the rules'.

Timing (a budget of minutes for 200 scenarios × 4 rules on 2 cores): control period 4 ms with
one physics step (the arm is prescribed, `oracle.ARM_MOTION`, so one step realises the
commanded motion exactly; contacts are read once per period either way); the rule decides at
the perception rate (30 Hz) and the joint guard runs every cycle; the people's MuJoCo capsules
are placed only while a person is within `LIVE_GAP` of the arm (farther, no contact is possible
and the capsules are parked); the separation oracle runs only while a person is within the
largest S_p the arm's current speed can need.
"""

from __future__ import annotations

import functools
import math
import multiprocessing
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from control.arm.kinematics import link_segments
from control.safety.combine import decide_with_occupancy
from control.safety.decider import Decided, Decider, TaskPath, decision_params
from control.safety.hitboxes import HitboxArrays
from control.safety.human_aware import PathState, advance, path_accel, stop_decels
from control.safety.limits import RULE_NAMES, make_rule
from control.safety.pairs import SafetyParams, pair_geometry
from control.sim.oracle import (
    ARM_MOTION,
    VIOLATION_KINDS,
    Oracle,
    TrueCapsules,
    Violation,
    arm_endpoint_velocities,
    arm_link_speeds,
    arm_moving,
    true_capsules,
)
from control.sim.person import PERSON_KINDS, PersonKind, PersonMotion
from control.tasks.pick_place import PickPlaceTask, pick_place_task
from hri.core.errors import ConfigError, choices
from hri.evaluation.scenarios.depth import DepthFeed, SuiteDepth
from hri.evaluation.scenarios.people import generate
from hri.evaluation.scenarios.perception_model import (
    Observation,
    ObservationFeed,
    PerceptionParams,
    observe,
)

FloatArray = NDArray[np.float64]

SuiteName = Literal["standard", "dangerous", "still", "missed"]
SUITES: tuple[SuiteName, ...] = ("standard", "dangerous", "still", "missed")
MissKind = Literal["never", "occluded"]
"""How perception misses a ``missed`` suite's first person: never detected, or lost for
``occluded_s`` around their closest approach to the arm's work points (behind an occluder)."""
LIVE_GAP = 0.12
"""Gap [m] below which the people's MuJoCo capsules follow the ground truth every cycle."""
HUMAN_SPEED_BOUND = 3.0
"""Bound [m/s] on any ground-truth body point's speed here (hand tips ≤ 2, walkers ≤ 2)."""
MAX_MARGIN = 0.2
"""Bound [m] on C + Z_d + Z_r + the largest region clearance (0.13 with the defaults)."""
KP, KD = 400.0, 40.0
"""Tracking gains [1/s², 1/s] holding the plant on the model's path (the arm is prescribed,
`oracle.ARM_MOTION`: they only absorb rounding and the ≤ 1e-4 σ step at an arrival)."""

_MIX: dict[SuiteName, tuple[tuple[PersonKind, float], ...]] = {
    "standard": (("recorded", 0.15), ("walker", 0.2), ("reacher", 0.3), ("leaner", 0.2),
                 ("worker", 0.15)),
    "dangerous": (("reacher", 0.6), ("leaner", 0.4)),
    "still": (("worker", 1.0),),
    "missed": (("reacher", 0.5), ("leaner", 0.3), ("worker", 0.2)),
}


@dataclass(frozen=True)
class ScenarioSpec:
    """One scenario: its index, the suite seed and the people kinds (drawn from both).

    missed: how perception misses the first person (`MissKind`), None: it misses nobody;
    occluded_s: how long an ``occluded`` person stays unseen [s].
    """

    suite: SuiteName
    seed: int
    index: int
    kinds: tuple[PersonKind, ...]
    duration_s: float
    missed: MissKind | None = None
    occluded_s: float = 0.0

    def rng(self, stream: int) -> np.random.Generator:
        """Return the scenario's random stream (0: people, 1: perception)."""
        return np.random.default_rng([self.seed, self.index, stream])


@dataclass(frozen=True)
class RunConfig:
    """Settings shared by every run (SI units)."""

    control_period_s: float = 0.004
    decision_period_s: float = 1.0 / 30.0
    brake_fraction: float = 0.7
    perception: PerceptionParams = field(default_factory=PerceptionParams)
    depth: SuiteDepth | None = None
    """The cell's stereo depth (`hri.evaluation.scenarios.depth`), None: a cell without depth."""


@dataclass(frozen=True)
class RunResult:
    """Outcome of one scenario under one controller."""

    controller: str
    index: int
    kinds: tuple[str, ...]
    violations: tuple[Violation, ...]
    min_separation_m: float
    min_separation_moving_m: float
    cycles: float
    segments: int
    stopped_fraction: float
    sim_s: float
    wall_s: float
    people_left_s: float
    depth_frames: int = 0
    depth_unknown_share: float = 0.0
    """Share of the depth frames with UNKNOWN capsules (false occupancy or a missed person)."""


def make_specs(suite: str, n: int, seed: int, duration_s: float = 12.0) -> list[ScenarioSpec]:
    """Return the n scenarios of a suite for a seed (one or two people each)."""
    if suite not in SUITES:
        raise ConfigError(f"unknown suite {suite!r}; accepted: {choices(SUITES)}")
    if n < 1:
        raise ConfigError(f"need at least 1 scenario, got {n}")
    if not duration_s > 1.0:
        raise ConfigError(f"scenario duration must be > 1 s, got {duration_s}")
    mix = _MIX[suite]
    names = [k for k, _ in mix]
    probs = np.array([p for _, p in mix])
    specs = []
    for i in range(n):
        rng = np.random.default_rng([seed, i, 99])
        kinds = [names[int(rng.choice(len(names), p=probs))]]
        if suite == "standard" and rng.random() < 0.2:
            kinds.append("walker" if rng.random() < 0.5 else "worker")
        missed: MissKind | None = None
        occluded = 0.0
        if suite == "missed":
            missed = "never" if rng.random() < 0.5 else "occluded"
            occluded = float(rng.uniform(2.0, 5.0)) if missed == "occluded" else 0.0
            if rng.random() < 0.3:  # someone perception does see, beside the missed one
                kinds.append("walker" if rng.random() < 0.5 else "worker")
        specs.append(ScenarioSpec(suite=suite, seed=seed, index=i, kinds=tuple(kinds),
                                  duration_s=duration_s, missed=missed, occluded_s=occluded))
    return specs


def scenario_people(spec: ScenarioSpec, task: PickPlaceTask, dt: float) -> list[PersonMotion]:
    """Return the ground-truth people of a scenario."""
    rng = spec.rng(0)
    return [generate(k, rng, spec.duration_s, dt, track_id=j + 1, workspace=task.workspace())
            for j, k in enumerate(spec.kinds)]


def hidden_intervals(spec: ScenarioSpec, people: Sequence[PersonMotion], task: PickPlaceTask
                     ) -> dict[int, tuple[float, float]]:
    """Track id → [start, end) [s] during which perception misses that person (`MissKind`)."""
    if spec.missed is None or not people:
        return {}
    first = people[0]
    if spec.missed == "never":
        return {first.track_id: (-math.inf, math.inf)}
    ws = task.workspace()
    d = np.linalg.norm(first.keypoints[:, :, None, :] - ws[None, None], axis=3).min(axis=(1, 2))
    t_near = float(np.argmin(d)) * first.dt
    return {first.track_id: (t_near - 0.5 * spec.occluded_s, t_near + 0.5 * spec.occluded_s)}


@functools.lru_cache(maxsize=2)
def scenario_inputs(spec: ScenarioSpec, perception: PerceptionParams, dt: float
                    ) -> tuple[tuple[PersonMotion, ...], tuple[Observation, ...], TrueCapsules]:
    """Return people, perceived frames and true capsules of a scenario (memoised).

    Every controller of a scenario runs on the same inputs, usually in the same worker.
    """
    task = pick_place_task()
    people = scenario_people(spec, task, dt)
    hidden = hidden_intervals(spec, people, task)
    return (tuple(people), observe(people, perception, spec.rng(1), spec.duration_s, hidden),
            true_capsules(people))


@functools.lru_cache(maxsize=2)
def task_path(brake_fraction: float) -> TaskPath:
    """Return the standard task as the decider sees it (built once per process)."""
    task = pick_place_task()
    return TaskPath.build(task.robot, task.waypoints, brake_fraction)


def gap_lower_bound(seg: FloatArray, radii: FloatArray, mid: FloatArray, half: FloatArray,
                    radius: FloatArray) -> float:
    """Return a cheap lower bound [m] of the smallest link–capsule gap (centres − half lengths).

    seg: (n, 2, 3) links; mid (H, 3), half (H,), radius (H,): capsule centres, half axis
    lengths and radii.
    """
    c = 0.5 * (seg[:, 0] + seg[:, 1])
    hl = 0.5 * np.linalg.norm(seg[:, 1] - seg[:, 0], axis=1) + radii
    d = np.linalg.norm(c[:, None, :] - mid[None, :, :], axis=2)
    return float((d - hl[:, None] - (half + radius)[None, :]).min())


def _left_at(people: list[PersonMotion], caps_gap: FloatArray, dt: float) -> float:
    """Time [s] after which every person stays farther than 1 m from the arm (inf if never)."""
    far = caps_gap > 1.0
    if far.all():
        return 0.0
    last_near = int(np.flatnonzero(~far)[-1])
    return (last_near + 1) * dt if last_near + 1 < far.shape[0] else math.inf


def run_scenario(spec: ScenarioSpec, controller: str, config: RunConfig | None = None,
                 on_cycle: Callable[[int, float, PathState, float], None] | None = None,
                 on_decision: Callable[[Decided], None] | None = None
                 ) -> RunResult:
    """Simulate one scenario under one rule; on_cycle(i, t, state, scale) observes each cycle.

    The rule decides through `decider.Decider`, the deployed controller's decider, on the
    model's joint state; on_decision(decided) observes each decision (e.g.
    `tools/suite_stop_causes.py`: what stopped the arm).
    """
    from control.sim import Simulation  # mujoco only when simulating

    if controller not in RULE_NAMES:
        raise ConfigError(f"unknown controller {controller!r}; accepted: {choices(RULE_NAMES)}")
    cfg = config if config is not None else RunConfig()
    started = time.perf_counter()
    T, T_dec = cfg.control_period_s, cfg.decision_period_s
    task = pick_place_task()
    robot = task.robot
    n_cycles = int(round(spec.duration_s / T))
    people_t, observations, truth = scenario_inputs(spec, cfg.perception, T)
    people = list(people_t)
    feed = ObservationFeed(observations)
    mids = 0.5 * (truth.p0 + truth.p1)
    halves = 0.5 * np.linalg.norm(truth.p1 - truth.p0, axis=2)
    path = task_path(cfg.brake_fraction)
    decider = Decider(make_rule(controller), path, decision_params(T, T_dec))
    # A second decider for the depth's unknown occupancy: its own age, its own rule cache.
    depth_decider = Decider(make_rule(controller), path, decision_params(T, T_dec))
    oracle = Oracle(params=SafetyParams(control_period_s=T), T_r=T + T_dec)
    limits, profiles = path.limits, path.profiles
    radii = robot.radii
    h = truth.n_hitboxes
    k_seg, segments = 0, 0
    state = PathState()
    dwell = 0.0
    scale = 0.0
    next_decision = 0.0
    stopped = 0
    live = False
    gap_hist = np.full(n_cycles, np.inf)
    depth = (DepthFeed(cfg.depth, truth, T, observations) if cfg.depth is not None else None)
    depth_seen = 0
    with Simulation(robot, people_capsules=max(h, 1), timestep=T, control_period=T,
                    floor=False, arm_motion=ARM_MOTION) as sim:
        sim.reset(task.waypoints[0])
        for i in range(n_cycles):
            t = i * T
            q_a, q_b = task.segment(k_seg)
            pl = limits[k_seg % task.n_segments]
            prof = profiles[k_seg % task.n_segments]
            dq = q_b - q_a
            if depth is not None:
                depth.capture(i, sim.q)
            if t >= next_decision - 1e-12:
                next_decision += T_dec
                obs = feed.latest(t)
                hb = obs.hitboxes if obs is not None else HitboxArrays.empty(-1e9)
                q_now, qd_now = q_a + state.sigma * dq, state.sigma_dot * dq
                if depth is None:
                    decided = decider.decide(q_now, qd_now, hb, t)
                else:
                    # A cell with depth guards its unknown occupancy too, at that frame's own
                    # age; no depth yet (stale) or an invalid frame is a fault: brake.
                    frame = depth.latest(t)
                    decided = decide_with_occupancy(
                        decider, depth_decider, q_now, qd_now, hb,
                        frame.hitboxes if frame is not None else HitboxArrays.empty(-1e9), t,
                        occupancy_valid=frame is None or frame.valid)
                if on_decision is not None:
                    on_decision(decided)
                decision = decided.decision
                scale = 0.0 if decision.brake else decision.time_scale
            if dwell > 0.0:
                a = 0.0
                dwell -= T
            else:
                a = path_accel(state, pl, scale, T)
                if state.sigma_dot == 0.0 and a <= 0.0:
                    stopped += 1
            q_m = q_a + state.sigma * dq
            qd_m = state.sigma_dot * dq
            qdd = dq * a + KP * (q_m - sim.q) + KD * (qd_m - sim.qd)
            sim.step(qdd)
            state = advance(state, a, T)
            if on_cycle is not None:
                on_cycle(i, t, state, scale)
            if state.sigma_dot == 0.0 and abs(1.0 - state.sigma) <= 1e-4:
                k_seg += 1
                segments += 1
                state = PathState()
                dwell = float(task.dwell[k_seg % task.n_segments])
            # ---- the oracle, from the plant and the ground truth only ----
            if h == 0:
                continue
            t1 = t + T
            j = min(i + 1, truth.p0.shape[0] - 1)
            # The arm's own motion: the plant's actual joint state (`oracle.arm_link_speeds`;
            # prescribed, so people cannot shove it).
            q = sim.q
            seg = link_segments(robot, q)
            bound = gap_lower_bound(seg, radii, mids[j], halves[j], truth.radius)
            gap_hist[i] = bound
            v_link = arm_link_speeds(robot, q, sim.qd, seg)
            v_max = float(v_link.max())
            # Largest S_p any pair can need now: T_s,i = v_i/a_i ≤ 4σ̇/B_σ (human_aware), the
            # person and the link close at most at HUMAN_SPEED_BOUND and v_max until then.
            t_stop = T + T_dec + 4.0 * state.sigma_dot / pl.B
            s_max = (HUMAN_SPEED_BOUND + v_max) * t_stop + MAX_MARGIN
            if bound >= s_max and bound >= LIVE_GAP:
                if live:
                    sim.set_person_capsules(np.zeros((0, 2, 3)), np.zeros(0))
                    live = False
                    oracle.check_contacts(t1, [], truth.region)
                oracle.check_separation(t1, seg, radii, v_link * 0.0, v_link + 1.0,
                                        HitboxArrays.empty(t1))
                continue
            hb_true = truth.at(j, t1)
            geometry = pair_geometry(seg, radii, hb_true)
            g_min = float(geometry[0].min())
            gap_hist[i] = g_min
            oracle.min_separation = min(oracle.min_separation, g_min)
            if g_min < LIVE_GAP:
                sim.set_person_capsules(np.stack([truth.p0[j], truth.p1[j]], axis=1),
                                        truth.radius, truth.capsule_velocity(j))
                live = True
                found = [(c.link, c.other_index, float(v_link[c.link]),
                          max(c.approach_speed, 0.0))
                         for c in sim.contacts() if c.other == "person"]
                oracle.check_contacts(t1, found, truth.region)
            elif live:
                sim.set_person_capsules(np.zeros((0, 2, 3)), np.zeros(0))
                live = False
                oracle.check_contacts(t1, [], truth.region)
            if g_min < s_max:
                if arm_moving(v_link):
                    _, a_link = stop_decels(prof, state, pl, T, T_dec)
                    oracle.check_separation(t1, seg, radii, v_link, a_link, hb_true, geometry,
                                            arm_endpoint_velocities(robot, q, sim.qd, seg))
                else:
                    oracle.check_separation(t1, seg, radii, v_link, v_link + 1.0, hb_true,
                                            geometry)
        sim_s = sim.time
    if depth is not None:
        depth_seen = sum(n > 0 for n in depth.unknown_capsules)
    cycles = (segments + state.sigma) / task.n_segments
    return RunResult(controller=controller, index=spec.index, kinds=spec.kinds,
                     violations=tuple(oracle.violations),
                     min_separation_m=oracle.min_separation,
                     min_separation_moving_m=oracle.min_separation_moving,
                     cycles=cycles, segments=segments,
                     stopped_fraction=stopped / n_cycles, sim_s=sim_s,
                     wall_s=time.perf_counter() - started,
                     people_left_s=_left_at(people, gap_hist, T),
                     depth_frames=0 if depth is None else depth.captured,
                     depth_unknown_share=(depth_seen / depth.captured
                                          if depth is not None and depth.captured else 0.0))


def _run_job(job: tuple[ScenarioSpec, str, RunConfig]) -> RunResult:
    return run_scenario(*job)


def run_suite(specs: Sequence[ScenarioSpec], controllers: Sequence[str],
              config: RunConfig | None = None, workers: int = 1) -> list[RunResult]:
    """Run every scenario under every controller (in worker processes when workers > 1)."""
    cfg = config if config is not None else RunConfig()
    for c in controllers:
        if c not in RULE_NAMES:
            raise ConfigError(f"unknown controller {c!r}; accepted: {choices(RULE_NAMES)}")
    jobs = [(s, c, cfg) for s in specs for c in controllers]
    if workers <= 1:
        return [_run_job(j) for j in jobs]
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(workers) as pool:
        return list(pool.imap(_run_job, jobs, chunksize=2))


def aggregate(results: Sequence[RunResult], controllers: Sequence[str]) -> dict[str, Any]:
    """Per-controller figures (the JSON's `controllers` entry)."""
    by: dict[str, list[RunResult]] = {c: [r for r in results if r.controller == c]
                                      for c in controllers}
    base = sum(r.cycles for r in by.get("unguarded", []))
    out: dict[str, Any] = {}
    for c, rs in by.items():
        kinds: dict[str, int] = dict.fromkeys(VIOLATION_KINDS, 0)
        for r in rs:
            for v in r.violations:
                kinds[v.kind] = kinds.get(v.kind, 0) + 1
        sim_min = sum(r.sim_s for r in rs) / 60.0
        cycles = sum(r.cycles for r in rs)
        worst = [asdict(v) | {"scenario": r.index} for r in rs for v in r.violations[:1]][:5]
        out[c] = {
            "violations": sum(1 for r in rs if r.violations),
            "violation_events": sum(len(r.violations) for r in rs),
            "violations_by_kind": kinds,
            "min_separation_m": min((r.min_separation_m for r in rs), default=math.inf),
            "min_separation_moving_m": min((r.min_separation_moving_m for r in rs),
                                           default=math.inf),
            "cycles": cycles,
            "cycles_per_minute": cycles / sim_min if sim_min > 0 else 0.0,
            "cycles_rel_unguarded": cycles / base if base > 0 else None,
            "stopped_fraction": float(np.mean([r.stopped_fraction for r in rs])) if rs else 0.0,
            "wall_s_per_scenario": float(np.mean([r.wall_s for r in rs])) if rs else 0.0,
            "first_violations": worst,
            "violating_scenarios": [r.index for r in rs if r.violations],
        }
        if any(r.depth_frames for r in rs):
            out[c]["depth_unknown_share"] = float(np.mean([r.depth_unknown_share for r in rs]))
    return out


__all__ = ["PERSON_KINDS", "RunConfig", "RunResult", "ScenarioSpec", "SUITES", "aggregate",
           "make_specs", "run_scenario", "run_suite"]
