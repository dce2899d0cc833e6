"""Live operation: each node's own loop on the cell's clock, one node per process.

Play time is ``time.monotonic() − origin`` plus the source's start, with ``origin`` the cell's
(`hri.pipeline.cellclock`): given by the supervisor (``HRI_PLAY_ORIGIN``) to the nodes it
starts, taken from the daemon's clock heartbeats by a node started alone. So every process
agrees on it, checks that it keeps agreeing, and a restarted source picks up the recording
where the timeline is now. Nodes join the cell through the hub the daemon listens on
(``HRI_HUB``, or ``[transport].listen``), or through the configured routers. Every node signs
with its role's key from the cell's key folder (`hri.transport.keyfiles`; created at the
cell's first start) and checks what it receives. Each loop ends when its ``stop`` event is
set; the simulation then brakes the arm to rest first.
"""

from __future__ import annotations

import contextlib
import json
import logging
import math
import os
import sys
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from control.motion.loop import TimeTriggeredLoop
from control.tasks.cycle import WaypointCycle
from hri.core.errors import ConfigError, choices
from hri.pipeline.cellclock import ClockCheck, join_cell_clock
from hri.pipeline.config import NODE_NAMES, CellConfig
from hri.pipeline.depth import make_depth_stage, make_occupancy, pose_rig
from hri.pipeline.memory import HeapTrimmer, limit_arenas
from hri.pipeline.nodes.arm_watchdog import ArmWatchdog
from hri.pipeline.nodes.controller import ControllerNode, task_path
from hri.pipeline.nodes.perception import PerceptionNode, make_detector
from hri.pipeline.nodes.safety import SafetyNode, safety_params
from hri.pipeline.nodes.simulation import SimulationNode
from hri.pipeline.nodes.source import CameraSource, SourceItem
from hri.pipeline.replay import RunSink, Scene, build_scene
from hri.transport.auth import CellKeys
from hri.transport.config import TransportConfig, check_endpoint, is_loopback
from hri.transport.health import AliveToken
from hri.transport.keyfiles import key_dir, load_or_create
from hri.transport.session import Node
from perception.recording import RigFrame

ORIGIN_ENV = "HRI_PLAY_ORIGIN"
HUB_ENV = "HRI_HUB"
log = logging.getLogger("hri.pipeline")


class JsonLines(logging.Formatter):
    """One JSON object per log line: time, level, logger, message and any ``extra`` fields."""

    _SKIP = set(vars(logging.makeLogRecord({})))

    def format(self, record: logging.LogRecord) -> str:
        """Format the record as one JSON line."""
        out: dict[str, Any] = {"t": round(record.created, 6), "level": record.levelname,
                               "logger": record.name, "msg": record.getMessage()}
        out.update({k: v for k, v in vars(record).items() if k not in self._SKIP})
        return json.dumps(out, default=str)


def setup_json_logging(level: int = logging.INFO) -> None:
    """Send every ``hri`` log record to stderr as JSON lines."""
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(JsonLines())
    root = logging.getLogger("hri")
    root.handlers[:] = [handler]
    root.setLevel(level)
    root.propagate = False


def node_transport(cfg: CellConfig, name: str) -> TransportConfig:
    """Return the zenoh configuration of one node process of the daemon.

    With routers configured (``[transport].connect``) the node is their client with its own
    credentials (derived from its key: `hri.transport.session.node_config`), never the cell's
    shared ``[transport.auth]`` user. Otherwise it joins the daemon's hub (``HRI_HUB`` or the
    first loopback listen endpoint): as a loopback peer listening on an OS-chosen port of its
    own, or, when the daemon is the cell's router (``mode = "router"``), as its client.
    """
    t = cfg.transport
    if t.connect:
        return replace(t, mode="client" if t.mode == "router" else t.mode, credentials=None,
                       dictionary_file=None, access=None)
    local = [e for e in t.listen if is_loopback(e)]
    hub = os.environ.get(HUB_ENV) or (local[0] if local else "")
    if not hub:
        raise ConfigError(f"node {name!r} cannot find the hub: [transport].listen has no "
                          "loopback endpoint; accepted: one such as 'tcp/127.0.0.1:7447' for "
                          f"this host's nodes, or set {HUB_ENV}")
    check_endpoint(hub)
    if hub.endswith(":0"):
        raise ConfigError(f"node {name!r} cannot find the hub: [transport].listen is {hub!r} "
                          f"(port 0); give a fixed port or set {HUB_ENV}")
    if t.mode == "router":
        return TransportConfig(cell=t.cell, mode="client", listen=(), connect=(hub,),
                               tls=t.tls, lease_s=t.lease_s,
                               max_message_bytes=t.max_message_bytes, key_dir=t.key_dir,
                               arm_state_sender=t.arm_state_sender)
    return replace(t, listen=("tcp/127.0.0.1:0",), connect=(hub,))


def cell_keys(cfg: CellConfig) -> CellKeys:
    """Read the cell's keys from its key folder (all made at the cell's first start)."""
    return load_or_create(cfg.transport.cell, key_dir(cfg.transport))


def play_origin() -> float | None:
    """Monotonic time [s] of the cell's time zero from ``HRI_PLAY_ORIGIN`` (None: not set)."""
    value = os.environ.get(ORIGIN_ENV)
    if value is None:
        return None
    try:
        return float(value)
    except ValueError:
        raise ConfigError(f"{ORIGIN_ENV}={value!r} is not a number of seconds") from None


class PlayClock:
    """Play time [s] on the monotonic clock: ``now = monotonic − origin + start_s``."""

    def __init__(self, origin: float, start_s: float = 0.0) -> None:
        self.origin = origin
        self.start_s = start_s

    def now(self) -> float:
        """Return the current play time [s]."""
        return time.monotonic() - self.origin + self.start_s

    def sleep_until(self, t: float) -> None:
        """Sleep until play time ``t``."""
        delay = t - self.now()
        if delay > 0:
            time.sleep(delay)


@dataclass
class PaceStats:
    """What a paced source did: frames delivered, frames dropped because a newer one was due.

    A consumer slower than the frame rate always gets the newest frame; the ones it missed
    are counted here (a dropped frame costs no latency, a queued one would).
    """

    delivered: int = 0
    dropped_stale: int = 0
    unreadable: int = 0


def paced_recording(scene: Scene, clock: PlayClock, every: int,
                    stop: threading.Event,
                    stats: PaceStats | None = None) -> Iterator[SourceItem]:
    """Return the recording's frames at the recorded rate, following the shared timeline.

    The recording is decoded here, before the first frame is asked for, so a node counts as
    built (``on_built``) once its frames are ready, not seconds into its run. Only every
    ``every``-th tick is delivered (the perception rate). Each request gets the newest tick
    already "captured" (play time past its stamp), or sleeps until the next one is; ticks a
    slow consumer missed are dropped and counted in ``stats``, never queued.
    """
    cache: dict[int, dict[str, Any]] = {}
    for item in replace_loop(scene.source):
        cache[item.frame.frame_index] = dict(item.frame.views)
    return _paced(scene, cache, clock, every, stop, stats)


def _paced(scene: Scene, cache: dict[int, dict[str, Any]], clock: PlayClock, every: int,
           stop: threading.Event, stats: PaceStats | None) -> Iterator[SourceItem]:
    if not cache:
        return
    tl = scene.timeline
    st = stats if stats is not None else PaceStats()
    last = -1
    while not stop.is_set():
        tick = tl.tick_at(clock.now())
        tick -= tick % every
        if tick <= last:
            clock.sleep_until(tl.start_s + (last + every) / tl.fps)
            continue
        if last >= 0:
            st.dropped_stale += (tick - last) // every - 1
        last = tick
        index, direction = tl.position(tick)
        views = cache.get(index)
        if views is None:  # a frame the reader skipped (corrupt): nothing to deliver
            st.unreadable += 1
            continue
        st.delivered += 1
        yield SourceItem(RigFrame(views=views, stamp_s=tl.start_s + tick / tl.fps,
                                  frame_index=index), tick, direction)


def replace_loop(src: Any) -> Iterator[SourceItem]:
    """One pass of a recording source, whatever its loop mode (to fill a cache)."""
    saved_loop, saved_max = src.loop, src.max_ticks
    src.loop, src.max_ticks = "none", None
    try:
        yield from src
    finally:
        src.loop, src.max_ticks = saved_loop, saved_max


@dataclass(frozen=True)
class BuiltNode:
    """A node as `run_node` built it, handed to ``on_built`` before its loop starts.

    name: node name; node: the `PerceptionNode`, `SafetyNode`, `ControllerNode` or
    `SimulationNode`; clock: the shared play clock; pace: the paced source's counters
    (perception on a recording only).
    """

    name: str
    node: Any
    clock: PlayClock
    pace: PaceStats | None = None


def run_node(name: str, cfg: CellConfig, stop: threading.Event, *,
             origin: float | None = None, transport: TransportConfig | None = None,
             on_ready: Callable[[], None] | None = None,
             recorder: Callable[[Scene], RunSink] | None = None,
             on_built: Callable[[BuiltNode], None] | None = None,
             keys: CellKeys | None = None) -> int:
    """Run one node until ``stop`` is set; returns an exit status (0: clean stop).

    Exit status 1: its clock left the cell's (`cellclock.ClockCheck`). origin: the cell's time
    zero [s, monotonic] (default: ``HRI_PLAY_ORIGIN``, else joined from the daemon's clock);
    on_built: called with the node once it is built (benchmarks attach their probes there);
    keys: the cell's keys (default: its key folder, `cell_keys`).
    """
    if name not in NODE_NAMES:
        raise ConfigError(f"unknown node {name!r}; accepted: {choices(NODE_NAMES)}")
    if name == "perception":
        # before any thread allocates (zenoh, network runtime, pose workers): see
        # hri.pipeline.memory; a process that already runs threads keeps its limit
        limited = limit_arenas(PERCEPTION_ARENAS)
        log.info("allocator", extra={"node": name, "malloc_arenas": PERCEPTION_ARENAS,
                                     "accepted": limited, "trim_s": TRIM_S})
    scene = build_scene(cfg, None)
    T = cfg.controller.period_s
    params = safety_params(cfg.safety, cfg.controller)
    tcfg = transport if transport is not None else node_transport(cfg, name)
    keys = keys if keys is not None else cell_keys(cfg)
    with Node(tcfg, name, keys=keys) as node, AliveToken(node):
        with contextlib.suppress(Exception):
            node.wait_for_peers(1, 10.0)
        origin = origin if origin is not None else play_origin()
        if origin is None:  # started alone: take the daemon's clock
            origin = join_cell_clock(node, cfg.clock.join_timeout_s)
        check = ClockCheck(node, origin, cfg.clock.max_offset_s, lambda _why: stop.set())
        clock = PlayClock(origin, scene.timeline.start_s)
        log.info("node started", extra={"node": name, "pid": os.getpid()})
        if on_ready is not None:
            on_ready()
        if name == "perception":
            rig = scene.source.rig
            det = make_detector(cfg.perception, scene.source.recording, cfg.source.image_scale,
                                pose_rig(cfg, rig), scene.source.fps)
            perception = PerceptionNode(cfg.perception, rig, det, node,
                                        depth=make_depth_stage(cfg.depth, rig)
                                        if cfg.depth.enabled else None, depth_every=cfg.depth.every)
            frames: Iterator[SourceItem]
            pace: PaceStats | None = None
            camera: CameraSource | None = None
            if cfg.source.kind == "cameras":
                views = cfg.source.views or scene.source.views
                camera = CameraSource(cfg.source.devices, views, scene.source.rig,
                                      stall_s=cfg.source.stall_s, clock=clock.now)
                frames = iter(camera)
            else:
                pace = PaceStats()
                frames = paced_recording(scene, clock, cfg.perception.every, stop, pace)
            if on_built is not None:
                on_built(BuiltNode(name, perception, clock, pace))
            next_report = clock.now() + REPORT_S
            trimmer = HeapTrimmer(TRIM_S)
            for item in frames:
                if stop.is_set():
                    break
                perception.step(item)
                trimmer.maybe_trim(clock.now())
                if clock.now() >= next_report:
                    _report_perception(perception, pace, camera)
                    next_report += REPORT_S
            _report_perception(perception, pace, camera)
            perception.close()
        elif name == "safety":
            safety = SafetyNode(cfg.safety, params, scene.robot, node, history=HISTORY,
                                occupancy=make_occupancy(cfg.depth, scene.source.rig)
                                if cfg.depth.enabled else None)
            if on_built is not None:
                on_built(BuiltNode(name, safety, clock))
            while not stop.is_set():
                safety.step(0.1)
        elif name == "controller":
            task = WaypointCycle.for_task(scene.robot, cfg.task)
            ctl = ControllerNode(scene.robot, cfg.safety, params, node,
                                 path=task_path(scene.robot, task.waypoints, cfg.controller),
                                 history=HISTORY,
                                 max_arm_state_age_s=cfg.safety.max_arm_state_age_s,
                                 depth=cfg.depth.enabled)
            if on_built is not None:
                on_built(BuiltNode(name, ctl, clock))
            try:
                run_periodic(clock, T, 0.0, ctl.step, stop)
            finally:
                ctl.close()
        elif name == "simulation":
            _run_arm(cfg, scene, node, clock, stop, on_built)
        elif name == "ros2":
            _run_ros2(cfg, scene, node, clock, stop, on_built)
        elif name == "recorder":
            if recorder is None:
                raise ConfigError("the recorder node needs a sink (hri node recorder --rerun F)")
            sink = recorder(scene)
            sink.subscribe(node)
            stop.wait()
        check.close()
        log.info("node stopped", extra={"node": name})
    return 0 if check.fault is None else 1


PERCEPTION_ARENAS = 2
"""glibc malloc arenas of the perception process (default 8 per core): measured in-process on
the soak's cell, 2 arenas hold ~100 MiB less at the same speed (tools/soak.py --in-process)."""
TRIM_S = 10.0
"""The perception node returns its free heap pages to the system this often [s] (the frees
of its pose threads otherwise stay resident: the soak's step-wise RSS growth)."""

REPORT_S = 10.0
"""A live perception node logs its counters this often [s]: nothing it drops goes unreported."""


def _report_perception(perception: PerceptionNode, pace: PaceStats | None,
                       camera: CameraSource | None) -> None:
    c = perception.counters
    extra: dict[str, Any] = {"node": "perception", "frames": c.frames,
                             "skeletons": c.skeletons, "no_subject": c.no_subject,
                             "failures": c.failures, "withheld": c.withheld}
    if perception.depth is not None:
        extra.update(depth_frames=c.depth_frames, depth_missing=c.depth_missing,
                     depth_failures=c.depth_failures)
    if pace is not None:
        extra.update(dropped_stale=pace.dropped_stale, unreadable=pace.unreadable)
    if camera is not None:
        extra.update(camera_incomplete=camera.report.skipped,
                     stalled_views=list(camera.report.stalled_views))
    log.info("perception counters", extra=extra)


class _PlayLoopClock:
    """`control.motion.loop.Clock` over play time, shifted by ``phase_s`` (loop = play − phase).

    ``align(period_s)`` sleeps to the next multiple of the period in loop time and makes the
    loop's first reading exactly that instant, so every process's loop runs on one grid of
    play time (its deadlines are ``k·T + phase``), whenever it started.
    """

    def __init__(self, clock: PlayClock, phase_s: float = 0.0) -> None:
        self._clock = clock
        self.phase_s = phase_s
        self._snap: tuple[float, float] | None = None

    def align(self, period_s: float) -> None:
        """Sleep to the next grid instant; the next ``now()`` reads it exactly."""
        grid = math.ceil(self.now() / period_s) * period_s
        self.sleep_until(grid)
        self._snap = (grid, period_s)

    def now(self) -> float:
        t = self._clock.now() - self.phase_s
        if self._snap is not None:
            (grid, period), self._snap = self._snap, None
            if grid <= t < grid + period:
                return grid
        return t

    def sleep_until(self, t: float) -> None:
        self._clock.sleep_until(t + self.phase_s)


ARM_PHASE = 0.4
"""The arm's period starts this fraction of T after the controller's on the shared grid: the
command decided at k·T (≈1 ms) and sent (a loopback hop, < 1 ms) is applied in the same
period, not up to T later as with loops started at arbitrary instants."""

HISTORY = 10_000
"""Samples a live node keeps per statistics series (it runs for days; replay keeps all)."""


def run_periodic(clock: PlayClock, period_s: float, phase_s: float,
                 step: Callable[[float], Any], stop: threading.Event) -> None:
    """Call ``step(play time)`` every period on the shared grid ``k·T + phase_s`` until stop."""
    loop_clock = _PlayLoopClock(clock, phase_s)
    loop_clock.align(period_s)
    loop = TimeTriggeredLoop(period_s, loop_clock, keep_ticks=False)
    loop.run(lambda _i, deadline: _tick(step, deadline + phase_s, stop), 2**62)


def _tick(step: Callable[[float], Any], deadline: float, stop: threading.Event) -> bool:
    step(deadline)
    return not stop.is_set()


def _run_arm(cfg: CellConfig, scene: Scene, node: Node, clock: PlayClock,
             stop: threading.Event,
             on_built: Callable[[BuiltNode], None] | None = None) -> None:
    """Run the arm's loop; on stop it brakes to rest before the node goes away."""
    task = WaypointCycle.for_task(scene.robot, cfg.task)
    sim = SimulationNode(scene.robot, cfg.controller, task, node, truth=scene.truth,
                         keep_series=False)
    if on_built is not None:
        on_built(BuiltNode("simulation", sim, clock))
    T = cfg.controller.period_s
    try:
        run_periodic(clock, T, ARM_PHASE * T, sim.step, stop)
        # Stop the arm first: brake (no command accepted any more) until at rest.
        sim.force_brake = True
        t = clock.now()
        for _ in range(round(5.0 / T)):
            sim.step(t)
            t += T
            if float(np.max(np.abs(sim.sim.qd))) < 1e-6:
                break
        log.info("arm at rest", extra={"node": "simulation",
                                       "speed": float(np.max(np.abs(sim.sim.qd)))})
    finally:
        sim.close()


def _run_ros2(cfg: CellConfig, scene: Scene, node: Node, clock: PlayClock,
              stop: threading.Event,
              on_built: Callable[[BuiltNode], None] | None = None) -> None:
    """Run the ROS 2 bridge's loop; on stop it publishes a speed override of 0 first."""
    from hri.pipeline.config import check_roles
    from hri.pipeline.nodes.ros2 import Ros2BridgeNode
    from hri.ros2.participant import RosParticipant

    r = cfg.ros2
    check_roles(cfg, (*cfg.supervisor.nodes, "ros2"))
    with RosParticipant(r.transport(), domain_id=r.domain_id, namespace=r.namespace,
                        node_name=r.node_name) as ros:
        bridge = Ros2BridgeNode(r, scene.robot.dof, ArmWatchdog.of(cfg.controller), node,
                                ros, play_now=clock.now)
        if on_built is not None:
            on_built(BuiltNode("ros2", bridge, clock))
        try:
            run_periodic(clock, 1.0 / r.publish_rate_hz, 0.0, bridge.step, stop)
        finally:
            bridge.stop()
            log.info("ros2 bridge counters", extra={"node": "ros2",
                                                    **vars(bridge.counters)})


__all__ = ["ARM_PHASE", "HISTORY", "BuiltNode", "JsonLines", "PaceStats", "PlayClock",
           "cell_keys", "node_transport", "paced_recording", "run_node", "run_periodic",
           "setup_json_logging"]
