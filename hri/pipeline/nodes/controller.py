"""Controller node: each period T, the arm's speed from the newest hitboxes, or a brake (fail safe).

Each cycle it decides the time scaling with `control.safety.decider.Decider` — the decider the
scenario suite measures — from the arm's last measured joint state on the cell's task path
and the newest perceived hitboxes. It brakes when perception is late (older than
``max_perception_age_s``), missing (the perception or safety node is gone: no signed
heartbeat, its link or token lost — `HealthWatcher`), invalid, when no arm state came or the
newest is older than ``max_arm_state_age_s``, or when its own clock jumps backwards. Every
fault is counted and named in ``watchdog`` — none is ignored.
"""

from __future__ import annotations

import collections
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Literal, get_args

import numpy as np
from numpy.typing import NDArray

from control.arm.robot import Robot
from control.safety.combine import decide_with_occupancy
from control.safety.decider import Decided, Decider, TaskPath
from control.safety.hitboxes import HitboxArrays
from control.safety.limits import SpeedDecision, make_rule
from control.safety.pairs import SafetyParams, pair_geometry
from hri.core.errors import ConfigError
from hri.core.messages import ArmState, BodyRegion, HitboxSet, Occupancy, SpeedCommand
from hri.pipeline.config import ControllerConfig, SafetyConfig
from hri.pipeline.nodes.depth_gate import DepthGate
from hri.pipeline.nodes.lockstep import pull
from hri.pipeline.window import SampleWindow
from hri.transport.health import HEARTBEAT_TIMEOUT_S, HealthWatcher
from hri.transport.keys import Topic
from hri.transport.session import Node, TypedPublisher, TypedSubscriber

FloatArray = NDArray[np.float64]

Watchdog = Literal["ok", "limited", "stopped", "stale", "invalid", "missing", "no_data",
                   "no_arm_state", "stale_arm_state", "clock_jump", "no_depth", "depth_stale",
                   "depth_invalid"]
WATCHDOG_STATES: tuple[Watchdog, ...] = get_args(Watchdog)


def task_path(robot: Robot, waypoints: FloatArray, controller: ControllerConfig) -> TaskPath:
    """Return the decider's view of the cell's task: its waypoint cycle, the arm's braking."""
    return TaskPath.build(robot, waypoints, controller.brake_fraction)


@dataclass(frozen=True)
class ControlOutcome:
    """One cycle: the command sent, why, and the perception age it used [s] (NaN: none)."""

    command: SpeedCommand
    watchdog: Watchdog
    age_s: float
    min_gap_m: float


@dataclass
class ControllerCounters:
    """Cycles per watchdog state, hitbox sets refused as older than the current one, jumps.

    latency_s: for each perception result, its camera stamp to the first period that used it.
    The per-sample series keep the newest ``history`` samples (None: all, for a replay's
    summary); a daemon runs for days, and a list growing at 100 Hz is a leak. The float series
    are `SampleWindow`s, whose memory is taken whole when they are built: a ``deque(maxlen)``
    filling at the perception rate (10 Hz) grew for 1000 s of a soak before it was full.
    """

    history: int | None = None
    cycles: int = 0
    states: dict[str, int] = field(default_factory=lambda: dict.fromkeys(WATCHDOG_STATES, 0))
    late_dropped: int = 0
    clock_jumps: int = 0
    latency_s: SampleWindow = field(init=False)
    events: collections.deque[str] = field(init=False)
    """Faults in words (clock jumps), the newest ``history``."""
    gaps_m: SampleWindow = field(init=False)
    """Per cycle with hitboxes: smallest link–hitbox surface gap of the perceived people [m]."""
    closest: collections.Counter[str] = field(default_factory=collections.Counter)
    """Per slowed or stopped cycle: the closest hitbox's region, ``(unmeasured)`` when it is."""

    def __post_init__(self) -> None:
        self.latency_s = SampleWindow(self.history)
        self.events = collections.deque(maxlen=self.history)
        self.gaps_m = SampleWindow(self.history)


class ControllerNode:
    """The human-aware speed controller.

    path: the task the arm executes (`task_path`), built for ``robot``; params: the rules'
    parameters (`nodes.safety.safety_params`); release_delay_s: a hitbox set counts as arrived
    only from ``stamp + release_delay_s`` on (lock-step replay models the pipeline latency this
    way, so results do not depend on how fast this machine is); watch: node names whose
    liveliness is required (empty: none); history: samples kept per counter series (None: all;
    live nodes keep a bounded window); max_arm_state_age_s: brake when the newest arm state is
    older than this [s] (the live node: ``[safety].max_arm_state_age_s``; in-process runs hand
    one in every period); liveness_timeout_s: a watched node without a signed heartbeat for
    this long is gone (None: only a lost link, token or a STOPPING heartbeat count, for
    lock-step replay, where wall time says nothing); depth: the cell declares depth
    (`depth_gate`): its unknown occupancy is guarded, and missing, late or invalid depth
    brakes.
    """

    def __init__(self, robot: Robot, cfg: SafetyConfig, params: SafetyParams,
                 node: Node | None = None, *, path: TaskPath, release_delay_s: float = 0.0,
                 watch: tuple[str, ...] = ("perception", "safety"),
                 on_outcome: Callable[[ControlOutcome], None] | None = None,
                 history: int | None = None,
                 max_arm_state_age_s: float = math.inf,
                 liveness_timeout_s: float | None = HEARTBEAT_TIMEOUT_S,
                 depth: bool = False) -> None:
        if path.robot is not robot:
            raise ConfigError(f"the controller's task path was built for robot "
                              f"{path.robot.name!r}, not for the controller's {robot.name!r} "
                              f"object; accepted: task_path(robot, ...) with the same robot")
        self.robot = robot
        self.cfg = cfg
        self.params = params
        self.decider = Decider(make_rule(cfg.rule), path, params)
        self.decider.warm_up()
        self.last: Decided | None = None
        """The last decision made from perception, with its scene (None before any)."""
        self.release_delay_s = release_delay_s
        self.max_arm_state_age_s = max_arm_state_age_s
        self.counters = ControllerCounters(history=history)
        self.on_outcome = on_outcome
        self.on_release: Callable[[float, float], None] | None = None
        """Called (perception stamp, now) when a hitbox set comes into use."""
        self.on_depth_release: Callable[[float, float], None] | None = None
        """Called (depth stamp, now) when an occupancy frame comes into use."""
        self._pending: collections.deque[HitboxSet] = collections.deque(maxlen=256)
        self._current: HitboxArrays | None = None
        self._current_stamp = -math.inf
        self._arm: ArmState | None = None
        self._last_now: float | None = None
        self._watch = watch
        self._health: HealthWatcher | None = None
        self._sub_hb: TypedSubscriber[HitboxSet] | None = None
        self._sub_arm: TypedSubscriber[ArmState] | None = None
        self._pub: TypedPublisher[SpeedCommand] | None = None
        self.depth = (DepthGate(params.max_perception_age_s, release_delay_s) if depth
                      else None)
        self._depth_decider = Decider(make_rule(cfg.rule), path, params)  # its own cache
        self._sub_occ: TypedSubscriber[Occupancy] | None = None
        if node is not None and self.depth is not None:
            self._sub_occ = node.subscriber(Topic.OCCUPANCY, queue_size=64)
        if node is not None:
            self._sub_hb = node.subscriber(Topic.HITBOXES, queue_size=256)
            self._sub_arm = node.subscriber(Topic.ARM_STATE, queue_size=64)
            self._pub = node.publisher(Topic.COMMAND)
            if watch:
                self._health = HealthWatcher(node, timeout_s=liveness_timeout_s)

    # -- inputs --------------------------------------------------------------------------------
    def offer_hitboxes(self, msg: HitboxSet) -> None:
        """Hand a hitbox set in directly (in-process use; the subscriber does the same)."""
        self._pending.append(msg)

    def offer_arm_state(self, msg: ArmState) -> None:
        """Hand the arm's measured state in directly."""
        if self._arm is None or msg.stamp_s >= self._arm.stamp_s:
            self._arm = msg

    def sync(self, hitboxes_sent: int, arm_states_sent: int, timeout_s: float,
             occupancy_sent: int = 0) -> bool:
        """Lock-step: wait until that many hitbox sets and arm states reached the subscribers.

        Counts frames received, accepted or refused, so a dropped or refused frame cannot make
        the wait hang; False when ``timeout_s`` passed first. occupancy_sent: occupancy
        frames likewise (a cell with depth).
        """
        ok = True
        if self._sub_occ is not None and self.depth is not None:
            ok &= pull(self._sub_occ, occupancy_sent, timeout_s, self.depth.offer)
        if self._sub_hb is not None:
            ok &= pull(self._sub_hb, hitboxes_sent, timeout_s, self._pending.append)
        if self._sub_arm is not None:
            ok &= pull(self._sub_arm, arm_states_sent, timeout_s, self.offer_arm_state)
        return ok

    def _drain(self, now_s: float) -> None:
        if self._sub_hb is not None:
            self._pending.extend(self._sub_hb.drain())
        if self._sub_arm is not None:
            for m in self._sub_arm.drain():
                self.offer_arm_state(m)
        if self.depth is not None:
            if self._sub_occ is not None:
                for occ in self._sub_occ.drain():
                    self.depth.offer(occ)
            before = self.depth.stamp_s
            self.depth.release(now_s)
            if self.on_depth_release is not None and self.depth.stamp_s > before:
                self.on_depth_release(self.depth.stamp_s, now_s)
        keep: collections.deque[HitboxSet] = collections.deque(maxlen=self._pending.maxlen)
        for msg in self._pending:
            if msg.stamp_s + self.release_delay_s > now_s:
                keep.append(msg)  # not yet "arrived" in modelled time
            elif msg.stamp_s > self._current_stamp:
                self._current = HitboxArrays.from_message(msg)
                self._current_stamp = msg.stamp_s
                self.counters.latency_s.append(now_s - msg.stamp_s)
                if self.on_release is not None:
                    self.on_release(msg.stamp_s, now_s)
            else:
                self.counters.late_dropped += 1
        self._pending = keep

    # -- the cycle -----------------------------------------------------------------------------
    def _missing(self) -> str | None:
        if self._health is None:
            return None
        alive = self._health.alive()
        gone = [n for n in self._watch if n not in alive]
        return ", ".join(gone) if gone else None

    def decide(self, now_s: float) -> tuple[SpeedDecision, Watchdog, float, float]:
        """Decide this cycle at ``now_s``; pure given the inputs received so far."""
        n = self.robot.dof
        brake = SpeedDecision(0.0, np.zeros(n), True, "invalid")
        jumped = self._last_now is not None and now_s < self._last_now
        self._last_now = now_s if self._last_now is None else max(self._last_now, now_s)
        if jumped:
            self.counters.clock_jumps += 1
            self.counters.events.append(f"clock went back to {now_s:.3f} s")
            return brake, "clock_jump", math.nan, math.nan
        self._drain(now_s)
        if self._arm is None:
            return brake, "no_arm_state", math.nan, math.nan
        if now_s - self._arm.stamp_s > self.max_arm_state_age_s:
            return brake, "stale_arm_state", math.nan, math.nan
        gone = self._missing()
        if gone is not None:
            return brake, "missing", math.nan, math.nan
        if self._current is None:
            return brake, "no_data", math.nan, math.nan
        hb = self._current
        stamp = self._current_stamp
        if self.depth is None:
            decided = self.decider.decide(self._arm.q, self._arm.qd, hb, now_s)
        else:
            fault = self.depth.fault(now_s)
            if fault is not None:
                return brake, fault, math.nan, math.nan
            # The unknown occupancy at its own age (`control.safety.combine`).
            decided = decide_with_occupancy(self.decider, self._depth_decider, self._arm.q,
                                            self._arm.qd, hb, self.depth.hitboxes, now_s)
            stamp = min(stamp, self.depth.stamp_s)
            hb = HitboxArrays.concat([hb, self.depth.hitboxes], stamp)
        self.last = decided
        d = decided.decision
        gap = math.inf
        if len(hb):
            seg = decided.scene.link_segments
            per_hitbox = pair_geometry(seg, self.robot.radii, hb)[0].min(axis=0)
            j = int(np.argmin(per_hitbox))
            gap = float(per_hitbox[j])
            self.counters.gaps_m.append(gap)
            if d.reason != "ok":
                name = BodyRegion(int(hb.region[j])).name.lower()
                self.counters.closest[name if hb.measured[j] else f"{name} (unmeasured)"] += 1
        return d, d.reason, now_s - stamp, gap

    def step(self, now_s: float) -> ControlOutcome:
        """Run one cycle at ``now_s`` [s]: decide, publish the command, report."""
        d, state, age, gap = self.decide(now_s)
        self.counters.cycles += 1
        self.counters.states[state] += 1
        used = self._current_stamp
        if self.depth is not None and math.isfinite(self.depth.stamp_s):
            used = min(used, self.depth.stamp_s)  # the older of the data it decided on
        stamp = used if math.isfinite(used) else max(now_s, 0.0)
        cmd = d.to_command(stamp_s=max(stamp, 0.0))
        if self._pub is not None:
            self._pub.publish(cmd)
        out = ControlOutcome(cmd, state, age, gap)
        if self.on_outcome is not None:
            self.on_outcome(out)
        return out

    def wait_health(self, name: str, alive: bool, timeout_s: float) -> bool:
        """Wait until the watcher sees ``name`` alive (or gone); False without a watcher."""
        return self._health is not None and self._health.wait_until(name, alive, timeout_s)

    @property
    def sent(self) -> int:
        """Commands published so far."""
        return 0 if self._pub is None else self._pub.sent

    def wait_ready(self, timeout_s: float) -> bool:
        """Wait until the command publisher has a subscriber and watched nodes are alive."""
        ok = self._pub is None or self._pub.wait_matched(timeout_s)
        if self._health is not None:
            for name in self._watch:
                ok &= self._health.wait_until(name, True, timeout_s)
        return ok

    def close(self) -> None:
        """Stop watching liveliness."""
        if self._health is not None:
            self._health.close()
