"""Offline replay: a recording through the same nodes, over zenoh on loopback, in lock-step.

One thread drives every node in a fixed order — source frame → perception → safety → (zenoh)
→ controller period by period → (zenoh) → simulation → (zenoh) → controller — and waits at
each hop until the frames sent were received (`nodes.lockstep`). Time is the recording's: a
perception result is used from ``stamp + replay.latency_s`` on (the modelled pipeline latency),
control periods advance play time by T, and nothing reads the wall clock except the
``wallclock`` section of the summary. The same recording and configuration therefore give the
same summary on every machine and every run. ``realtime`` only paces the loop to the recorded
speed (for watching it live); the order of work, and so the result, is unchanged.
"""

from __future__ import annotations

import contextlib
import math
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from control.arm.robot import Robot
from control.safety.hitboxes import HitboxArrays
from control.sim.oracle import Oracle
from control.tasks.cycle import WaypointCycle
from hri.core.errors import HriError
from hri.core.messages import ArmState
from hri.pipeline.config import CellConfig
from hri.pipeline.depth import make_depth_stage, make_occupancy, pose_rig, recording_views
from hri.pipeline.nodes.controller import ControllerNode, ControlOutcome, task_path
from hri.pipeline.nodes.perception import PerceptionNode, PerceptionResult, make_detector
from hri.pipeline.nodes.safety import SafetyNode, safety_params
from hri.pipeline.nodes.simulation import SimulationNode
from hri.pipeline.nodes.source import RecordingSource, SourceItem
from hri.pipeline.people_tally import PeopleTally
from hri.pipeline.placement import perceive_opening, place_beside_people
from hri.pipeline.scene import ReferencePerson, place_robot, reference_person, truth_capsules
from hri.pipeline.summary import Summary, percentiles_ms, quantiles, stage_stats_ms
from hri.pipeline.timeline import PlayTimeline
from hri.transport.auth import CellKeys
from hri.transport.config import NodeRole, free_port, loopback_hub, loopback_peer
from hri.transport.health import AliveToken
from hri.transport.session import Node

NODE_ORDER = ("perception", "safety", "controller", "simulation", "recorder")


class ReplayError(HriError):
    """A hop of the lock-step replay lost frames or a node did not come up in time."""


class RunSink(Protocol):
    """Where a run's observations go (the rerun recorder implements it).

    ``subscribe`` gets the recorder's zenoh node (the sink takes the published messages from
    there); the ``on_*`` hooks carry what never travels over zenoh.
    """

    def subscribe(self, node: Node) -> None:
        """Subscribe to the cell's messages through ``node``."""

    def wait_received(self, sent: Sequence[int], timeout_s: float) -> bool:
        """Wait until the hitbox sets, heat-maps, arm states, occupancy and depth frames arrived."""

    def on_frame(self, item: SourceItem, result: PerceptionResult) -> None:
        """Receive a source frame and its 2D keypoints / skeletons."""

    def on_control(self, now_s: float, outcome: ControlOutcome) -> None:
        """Receive one control period's decision (watchdog state, perception age)."""

    def on_arm(self, now_s: float, state: ArmState, truth: HitboxArrays | None,
               separation_m: float) -> None:
        """Receive the arm's state after a period, with the ground-truth people."""


@dataclass
class Cell:
    """The zenoh side of an in-process run: one hub plus one session and token per node.

    Every frame is signed and checked as in the daemon, with keys made in memory for the run.
    """

    nodes: dict[str, Node]
    tokens: list[AliveToken]
    hub: Node
    keys: CellKeys
    port: int

    @staticmethod
    @contextlib.contextmanager
    def loopback(cell: str, names: tuple[str, ...] = NODE_ORDER, timeout_s: float = 5.0,
                 keys: CellKeys | None = None,
                 arm_state_sender: NodeRole = NodeRole.SIMULATION) -> Iterator[Cell]:
        """Open a hub on a free loopback port and one peer per node name.

        arm_state_sender: the role whose arm state the cell accepts (the ROS 2 bridge's when a
        ROS arm driver is the arm).
        """
        keys = keys if keys is not None else CellKeys.generate(cell)
        port = free_port()
        hub = Node(replace(loopback_hub(port, cell), arm_state_sender=arm_state_sender),
                   "supervisor", keys=keys)
        nodes: dict[str, Node] = {}
        tokens: list[AliveToken] = []
        try:
            for n in names:
                nodes[n] = Node(replace(loopback_peer(port, cell),
                                        arm_state_sender=arm_state_sender), n, keys=keys)
                tokens.append(AliveToken(nodes[n]))
            for node in nodes.values():
                node.wait_for_peers(1, timeout_s)
            yield Cell(nodes, tokens, hub, keys, port)
        finally:
            for t in tokens:
                with contextlib.suppress(Exception):
                    t.close()
            for node in nodes.values():
                node.close()
            hub.close()


@dataclass
class Scene:
    """What a run is about: the robot placed in the world, the recorded person, the timeline."""

    robot: Robot
    person: ReferencePerson | None
    timeline: PlayTimeline
    source: RecordingSource
    placement: str = "reference"
    """How the base was placed: "reference", "perceived" (no reference) or "fixed"."""
    _truth: tuple[int, int, HitboxArrays] | None = field(default=None, init=False, repr=False)

    def truth(self, t_s: float) -> HitboxArrays | None:
        """Ground-truth capsules at play time ``t_s``.

        They change only with the recorded frame (and play direction): the capsules of the last
        frame are kept, so the arm's every control period does not rebuild them.
        """
        if self.person is None:
            return None
        index, direction = self.timeline.at(t_s)
        if self._truth is None or self._truth[:2] != (index, direction):
            self._truth = (index, direction,
                           truth_capsules(self.person, index, t_s, float(direction)))
        return replace(self._truth[2], stamp_s=t_s)


def build_scene(cfg: CellConfig, max_ticks: int | None) -> Scene:
    """Open the recording, place the robot beside its person, set up the timeline.

    Without a reference skeleton, ``beside-person`` places the arm beside the people the
    cell's perception sees in the first second (`hri.pipeline.placement`), or refuses.
    """
    src = RecordingSource(cfg.source.path, views=recording_views(cfg),
                          loop=cfg.source.loop, image_scale=cfg.source.image_scale,
                          max_ticks=max_ticks, full_size_views=cfg.depth.views)
    try:
        person: ReferencePerson | None = reference_person(src.recording)
    except HriError:
        person = None  # a recording without reference: no oracle, the arm still runs
    if cfg.robot.placement == "fixed":
        robot, placement = place_robot(cfg.robot, person), "fixed"
    elif person is None:
        robot = place_beside_people(cfg.robot, perceive_opening(cfg), src.recording.info.name)
        placement = "perceived"
    else:
        robot, placement = place_robot(cfg.robot, person), "reference"
    tl = PlayTimeline(src.recording.info.start_s, src.fps, src.frame_count, cfg.source.loop)
    return Scene(robot, person, tl, src, placement)


@dataclass
class Wall:
    """Wall-clock samples [s] per stage (non-deterministic)."""

    detect: list[float] = field(default_factory=list)
    triangulate: list[float] = field(default_factory=list)
    safety: list[float] = field(default_factory=list)
    control: list[float] = field(default_factory=list)
    e2e: list[float] = field(default_factory=list)


def run_replay(cfg: CellConfig, *, max_frames: int | None = None, realtime: bool = False,
               sink: Callable[[Scene], RunSink] | None = None, progress: bool = False,
               configure: Callable[[dict[str, Any]], None] | None = None,
               timeout_s: float | None = None) -> Summary:
    """Replay ``cfg.source`` through every node and summarise.

    sink: builds the recorder for the scene (e.g. a `hri.viz.sink.RerunSink`); the caller
    closes it.

    max_frames: cap on source frames (ticks) played — the recording is looped as configured
    until then (default: one pass); configure: called with the built nodes before the run
    (tests use it to inject faults); timeout_s: wall-clock wait per hop before ReplayError.
    """
    T = cfg.controller.period_s
    hop_timeout = cfg.replay.step_timeout_s if timeout_s is None else timeout_s
    scene = build_scene(cfg, max_frames)
    robot = scene.robot
    params = safety_params(cfg.safety, cfg.controller)
    task = WaypointCycle.for_task(robot, cfg.task)
    wall = Wall()
    t_start = time.perf_counter()
    with Cell.loopback(cfg.transport.cell) as cell:
        n = cell.nodes
        rig = scene.source.rig
        perception = PerceptionNode(cfg.perception, rig,
                                    make_detector(cfg.perception, scene.source.recording,
                                                  cfg.source.image_scale, pose_rig(cfg, rig),
                                                  scene.source.fps),
                                    n["perception"],
                                    depth=make_depth_stage(cfg.depth, rig)
                                    if cfg.depth.enabled else None, depth_every=cfg.depth.every)
        safety = SafetyNode(cfg.safety, params, robot, n["safety"],
                            occupancy=make_occupancy(cfg.depth, rig)
                            if cfg.depth.enabled else None)
        controller = ControllerNode(robot, cfg.safety, params, n["controller"],
                                    path=task_path(robot, task.waypoints, cfg.controller),
                                    release_delay_s=cfg.replay.latency_s,
                                    liveness_timeout_s=None, depth=cfg.depth.enabled)
        # The per-region oracle judges against a perfectly informed controller of this cell:
        # T_r = decision hold + control period (no perception latency, no sensing margin).
        oracle = Oracle(replace(params, sensing_z_d=0.0), T_r=2 * T)
        sim = SimulationNode(robot, cfg.controller, task, n["simulation"], truth=scene.truth,
                             oracle=oracle)
        built: dict[str, Any] = {"perception": perception, "safety": safety,
                                 "controller": controller, "simulation": sim, "cell": cell,
                                 "scene": scene}
        if configure is not None:
            configure(built)
        recorder = sink(scene) if sink is not None else None
        if recorder is not None:
            perception.observers.append(recorder.on_frame)
            recorder.subscribe(n["recorder"])
        try:
            for name, ready in (("perception", perception.wait_ready),
                                ("safety", safety.wait_ready),
                                ("controller", controller.wait_ready),
                                ("simulation", sim.wait_ready)):
                if not ready(hop_timeout):
                    raise ReplayError(f"node {name!r} found no subscriber / peers within "
                                      f"{hop_timeout} s on loopback")
            summary = _drive(cfg, scene, perception, safety, controller, sim, recorder, wall,
                             realtime, progress, hop_timeout)
            if recorder is not None:
                recorder.wait_received([safety.hitboxes_sent, safety.maps_sent, sim.sent,
                                        safety.occupancy_sent, perception.depth_sent],
                                       hop_timeout)
        finally:
            perception.close()
            controller.close()
            sim.close()
    summary.wallclock = {
        "elapsed_s": round(time.perf_counter() - t_start, 3),
        "e2e_latency_ms": percentiles_ms(wall.e2e),
        "stages_ms": {"detect": stage_stats_ms(wall.detect),
                      "triangulate": stage_stats_ms(wall.triangulate),
                      "safety+zenoh": stage_stats_ms(wall.safety),
                      "control_period": stage_stats_ms(wall.control)},
        "note": "processing + zenoh hops per perception frame; the play-time latency_ms adds "
                "the modelled replay.latency_s instead",
    }
    return summary


def _drive(cfg: CellConfig, scene: Scene, perception: PerceptionNode, safety: SafetyNode,
           controller: ControllerNode, sim: SimulationNode, sink: RunSink | None, wall: Wall,
           realtime: bool, progress: bool, hop_timeout: float) -> Summary:
    T = cfg.controller.period_s
    every = cfg.perception.every
    src = scene.source
    t0 = scene.timeline.start_s
    k_cycle = 0
    skeletons = 0
    frames = 0
    ticks = 0
    people = PeopleTally()
    pace_origin = time.monotonic()
    bar = _progress(progress, src.max_ticks)

    def cycle(now: float) -> None:
        if not controller.sync(safety.hitboxes_sent, sim.sent, hop_timeout,
                               safety.occupancy_sent):
            raise ReplayError(f"controller did not receive its inputs within {hop_timeout} s "
                              f"at play time {now:.3f} s")
        c0 = time.perf_counter()
        outcome = controller.step(now)
        wall.control.append(time.perf_counter() - c0)
        if sink is not None:
            sink.on_control(now, outcome)
        if not sim.sync(controller.sent, now, hop_timeout):
            raise ReplayError(f"simulation did not receive command {controller.sent - 1} within "
                              f"{hop_timeout} s")
        state = sim.step(now)
        if sink is not None:
            sep = sim.stats.separation_m[-1] if sim.stats.separation_m else math.nan
            sink.on_arm(now, state, sim.last_truth, sep)

    sim.publish_state(t0)
    for item in src:
        ticks += 1
        if bar is not None:
            bar.update(1)
        t_frame = item.frame.stamp_s
        while t0 + k_cycle * T < t_frame - 1e-12:
            now = t0 + k_cycle * T
            if realtime:
                _sleep_until(pace_origin + (now - t0))
            cycle(now)
            k_cycle += 1
        if item.tick % every:
            continue
        frames += 1
        p0 = time.perf_counter()
        result = perception.step(item)
        skeletons += len(result.skeletons.skeletons) > 0
        if scene.person is not None:
            i = min(item.frame.frame_index, scene.person.n_frames - 1)
            people.add(result.skeletons.skeletons, scene.person.keypoints[i], scene.person.valid)
        else:
            people.add(result.skeletons.skeletons)
        wall.detect.append(result.detect_s)
        wall.triangulate.append(result.triangulate_s)
        s0 = time.perf_counter()
        safety.sync(perception.sent, hop_timeout)
        if perception.depth is not None and not safety.sync_depth(
                perception.depth_sent, sim.sent, hop_timeout):
            raise ReplayError(f"depth of frame {item.tick} did not reach the safety node within "
                              f"{hop_timeout} s")
        if not controller.sync(safety.hitboxes_sent, sim.sent, hop_timeout,
                               safety.occupancy_sent):
            raise ReplayError(f"hitboxes of frame {item.tick} did not reach the controller "
                              f"within {hop_timeout} s")
        done = time.perf_counter()
        wall.safety.append(done - s0)
        wall.e2e.append(done - p0 + (np.median(wall.control) if wall.control else 0.0))
    if bar is not None:
        bar.close()
    # finish the last frame period
    end = t0 + ticks / src.fps
    while t0 + k_cycle * T < end - 1e-12:
        cycle(t0 + k_cycle * T)
        k_cycle += 1
    st = sim.stats
    play_s = k_cycle * T
    return Summary(
        frames=frames,
        skeleton_rate_hz=round(skeletons / play_s, 6) if play_s > 0 else 0.0,
        latency_ms=percentiles_ms(list(controller.counters.latency_s)),
        violations=st.violations if scene.person is not None else None,
        min_separation_m=round(st.min_separation_m, 6) if math.isfinite(st.min_separation_m)
        else math.inf,
        task_cycles=sim.task.cycles,
        slowed_s=round(st.slowed_s, 6), stopped_s=round(st.stopped_s, 6),
        play_s=round(play_s, 6), control_cycles=k_cycle, source_frames=ticks,
        watchdog={k: v for k, v in controller.counters.states.items()},
        faults={"source_skipped": src.report.skipped, "source_notes": src.report.notes[:10],
                "perception_no_subject": perception.counters.no_subject,
                "perception_failures": perception.counters.failures,
                "perception_withheld": perception.counters.withheld,
                **({"depth_frames": perception.counters.depth_frames,
                    "depth_missing": perception.counters.depth_missing,
                    "depth_failures": perception.counters.depth_failures,
                    "depth_invalid": safety.depth_counts["invalid"],
                    "depth_unexplained_frames": safety.depth_counts["unexplained"]}
                   if perception.depth is not None else {}),
                "hitboxes_late_dropped": controller.counters.late_dropped,
                "arm_watchdog_brakes": st.watchdog_brakes,
                "contact_cycles": st.contact_cycles, "oracle_violations": dict(st.oracle),
                "clock_jumps":
                controller.counters.clock_jumps},
        decisions={
            "time_scale": quantiles(st.time_scale, (10, 50, 90)),
            "perceived_gap_m": quantiles(list(controller.counters.gaps_m), (1, 50)),
            "hitbox_speed_bound_m_s": quantiles(list(safety.speed_bounds), (50, 99)),
            "unmeasured_share": round(float(np.mean(safety.unmeasured_share)), 6)
            if safety.unmeasured_share else 0.0,
            "closest_when_slowed": dict(controller.counters.closest.most_common()),
        },
        people=people.as_dict(),
        robot_base={"placement": scene.placement,
                    "xyz": [round(float(v), 6) for v in scene.robot.T_world_base[:3, 3]]},
    )


def _sleep_until(t: float) -> None:
    delay = t - time.monotonic()
    if delay > 0:
        time.sleep(delay)


def _progress(enabled: bool, total: int | None) -> Any:
    if not enabled:
        return None
    from tqdm import tqdm  # type: ignore[import-untyped]

    return tqdm(total=total, unit="frame", file=sys.stderr, desc="replay")


def default_output(path: Path | None, name: str) -> Path:
    """``path`` or ``name`` in the working directory."""
    return path if path is not None else Path.cwd() / name
