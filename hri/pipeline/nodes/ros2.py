"""ROS 2 bridge node: hri's outputs into a ROS 2 graph over rmw_zenoh, a ROS arm's joints in.

Every period (``[ros2].publish_rate_hz``) it publishes the speed override and per-link limits of
the newest `SpeedCommand` (0 and zeros once that command is older than the arm's command
timeout, or while the joint states it takes the arm state from are stale), the newest hitboxes
as markers and each tracked person's keypoints (`hri.ros2.convert`). ROS topics are declared on
the bridge's own `RosParticipant`; the cell sees only what this node publishes there.

Role: the bridge publishes into the cell only as the arm-state source (``[ros2].arm_state``):
then, and only then, it declares the one cell publisher it has, ``ARM_STATE``, fed by
``sensor_msgs/msg/JointState`` (`JointMap`). It subscribes to commands, hitboxes and skeletons
and publishes nothing else into the cell (`hri.transport.config.TOPIC_PUBLISHERS`: role
``ros2`` may publish ``ARM_STATE`` only).
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from hri.core.messages import ArmState, HitboxSet, SkeletonSet, SpeedCommand
from hri.pipeline.config import Ros2Config
from hri.pipeline.nodes.arm_watchdog import ArmWatchdog
from hri.ros2.convert import (
    JointMap,
    JointStateError,
    RosClock,
    hitbox_markers,
    link_limits,
    person_poses,
    speed_override,
)
from hri.ros2.graph import Attachment, Qos
from hri.ros2.participant import RosParticipant, RosPublisher, RosSubscriber
from hri.transport.keys import Topic
from hri.transport.session import Node, TypedPublisher, TypedSubscriber

log = logging.getLogger("hri.ros2")

FLOAT64 = "std_msgs/msg/Float64"
FLOAT64_ARRAY = "std_msgs/msg/Float64MultiArray"
MARKER_ARRAY = "visualization_msgs/msg/MarkerArray"
POSE_ARRAY = "geometry_msgs/msg/PoseArray"
JOINT_STATE = "sensor_msgs/msg/JointState"


def person_topic(prefix: str, track_id: int) -> str:
    """``<prefix>/person_<track id>/keypoints`` (a ROS name token may not start with a digit)."""
    return f"{prefix}/person_{track_id}/keypoints"


@dataclass
class BridgeCounters:
    """What the bridge did: periods, faults, messages in and out (nothing dropped unseen)."""

    periods: int = 0
    stale_command_periods: int = 0
    """Periods published as 0 because the newest command was too old (or none came)."""
    stale_joint_state_periods: int = 0
    """Periods (arm-state role) without a fresh joint state: override 0, no arm state."""
    joint_states: int = 0
    arm_states: int = 0
    joint_states_refused: dict[str, int] = field(default_factory=dict)
    """Per `JointStateError` reason."""
    hitbox_sets: int = 0
    person_poses: int = 0
    people_over_limit: int = 0
    """Skeletons left out because ``max_people`` person topics were open."""


class Ros2BridgeNode:
    """The bridge; ``step(now_s)`` publishes one period (see module docstring).

    dof: the robot's joints (links); watchdog: the arm's command limits (a command that came
    too long ago, or was built on too old perception, counts as none); play_now: the cell's
    play clock [s] (stamps the arm states it publishes); wall_ns: the ROS clock [ns since
    the UNIX epoch].
    """

    def __init__(self, cfg: Ros2Config, dof: int, watchdog: ArmWatchdog, node: Node | None,
                 ros: RosParticipant, *, play_now: Callable[[], float],
                 wall_ns: Callable[[], int] = time.time_ns) -> None:
        self.cfg = cfg
        self.dof = dof
        self.watchdog = watchdog
        self.ros = ros
        self._play_now = play_now
        self._wall_ns = wall_ns
        self.counters = BridgeCounters()
        self._lock = threading.Lock()
        self._cmd: SpeedCommand | None = None
        self._cmd_at = -math.inf
        self._hitboxes: HitboxSet | None = None
        self._skeletons: SkeletonSet | None = None
        self._joint_state_at = -math.inf
        self._stale_joint_states = True
        self._people: dict[int, tuple[RosPublisher, float]] = {}
        qos = Qos(cfg.reliability, cfg.depth)
        self._qos = qos
        self._override = ros.publisher(cfg.speed_override_topic, FLOAT64, qos)
        self._limits = ros.publisher(cfg.link_limits_topic, FLOAT64_ARRAY, qos)
        self._markers = ros.publisher(cfg.hitboxes_topic, MARKER_ARRAY, qos)
        self._arm_pub: TypedPublisher[ArmState] | None = None
        self.joint_states: RosSubscriber | None = None
        """The ROS subscription of the arm-state role (None without it)."""
        self._joint_map = JointMap(cfg.joint_names) if cfg.arm_state else None
        self.inputs: dict[Topic, TypedSubscriber[Any]] = {}
        """The cell subscriptions (commands, hitboxes, skeletons), for their counters."""
        if node is not None:
            self.inputs = {
                Topic.COMMAND: node.subscriber(Topic.COMMAND, callback=self._on_command),
                Topic.HITBOXES: node.subscriber(Topic.HITBOXES, callback=self.offer_hitboxes),
                Topic.SKELETONS: node.subscriber(Topic.SKELETONS,
                                                 callback=self.offer_skeletons)}
            if cfg.arm_state:
                self._arm_pub = node.publisher(Topic.ARM_STATE)
        if cfg.arm_state:
            self.joint_states = ros.subscriber(cfg.joint_states_topic, JOINT_STATE, qos,
                                               self._on_joint_state)

    # -- inputs --------------------------------------------------------------------------------
    def _on_command(self, cmd: SpeedCommand) -> None:
        self.offer_command(cmd, self._play_now())

    def offer_command(self, cmd: SpeedCommand, now_s: float) -> None:
        """Hand in the controller's command, received at play time ``now_s`` [s]."""
        with self._lock:
            self._cmd, self._cmd_at = cmd, now_s

    def offer_hitboxes(self, msg: HitboxSet) -> None:
        """Hand in a hitbox set (the newest is published next period)."""
        with self._lock:
            if self._hitboxes is None or msg.stamp_s >= self._hitboxes.stamp_s:
                self._hitboxes = msg

    def offer_skeletons(self, msg: SkeletonSet) -> None:
        """Hand in a skeleton set (the newest is published next period)."""
        with self._lock:
            if self._skeletons is None or msg.stamp_s >= self._skeletons.stamp_s:
                self._skeletons = msg

    def _on_joint_state(self, value: dict[str, Any], _att: Attachment) -> None:
        assert self._joint_map is not None
        now = self._play_now()
        with self._lock:
            self.counters.joint_states += 1
        try:
            state = self._joint_map.arm_state(value, now)
        except JointStateError as exc:
            with self._lock:
                refused = self.counters.joint_states_refused
                refused[exc.reason] = n = refused.get(exc.reason, 0) + 1
            if n <= 10 or n % 1000 == 0:
                log.warning("refused joint state (%s, %d so far): %s", exc.reason, n, exc)
            return
        with self._lock:
            self._joint_state_at = now
            if self._arm_pub is not None:
                self._arm_pub.publish(state)
                self.counters.arm_states += 1

    # -- the period ----------------------------------------------------------------------------
    def joint_states_fresh(self, now_s: float) -> bool:
        """Whether a valid joint state came within ``joint_state_timeout_s`` (arm-state role)."""
        with self._lock:
            return now_s - self._joint_state_at <= self.cfg.joint_state_timeout_s

    def step(self, now_s: float) -> None:
        """Publish one period at play time ``now_s`` [s]."""
        c = self.counters
        with self._lock:
            cmd, cmd_at = self._cmd, self._cmd_at
            hitboxes, self._hitboxes = self._hitboxes, None
            skeletons, self._skeletons = self._skeletons, None
        c.periods += 1
        refused = self.watchdog.check(cmd, cmd_at, now_s)
        fresh_cmd = cmd if refused == "none" else None
        if fresh_cmd is None:
            c.stale_command_periods += 1
        if self.cfg.arm_state:
            stale = not self.joint_states_fresh(now_s)
            if stale != self._stale_joint_states:
                (log.warning if stale else log.info)(
                    "joint states %s", "stale: speed override 0, no arm state" if stale
                    else "fresh again", extra={"node": "ros2", "topic":
                                               self.cfg.joint_states_topic})
                self._stale_joint_states = stale
            if stale:
                c.stale_joint_state_periods += 1
                fresh_cmd = None
        self._override.publish(speed_override(fresh_cmd))
        self._limits.publish(link_limits(fresh_cmd, self.dof))
        clock = RosClock(play_s=now_s, wall_ns=self._wall_ns())
        if hitboxes is not None:
            self._markers.publish(hitbox_markers(hitboxes, clock, self.cfg.marker_lifetime_s))
            c.hitbox_sets += 1
        if skeletons is not None:
            self._publish_people(skeletons, clock, now_s)
        self._expire_people(now_s)

    def _publish_people(self, msg: SkeletonSet, clock: RosClock, now_s: float) -> None:
        for person in msg.skeletons:
            entry = self._people.get(person.track_id)
            if entry is None:
                if len(self._people) >= self.cfg.max_people:
                    self.counters.people_over_limit += 1
                    continue
                pub = self.ros.publisher(person_topic(self.cfg.people_prefix, person.track_id),
                                         POSE_ARRAY, self._qos)
            else:
                pub = entry[0]
            pub.publish(person_poses(person, clock))
            self._people[person.track_id] = (pub, now_s)
            self.counters.person_poses += 1

    def _expire_people(self, now_s: float) -> None:
        for track, (pub, seen) in list(self._people.items()):
            if now_s - seen > self.cfg.person_timeout_s:
                self.ros.remove(pub)
                del self._people[track]

    @property
    def people_topics(self) -> tuple[str, ...]:
        """ROS topics of the people published now, by track id."""
        return tuple(person_topic(self.cfg.people_prefix, t) for t in sorted(self._people))

    def stop(self) -> None:
        """Publish a speed override of 0 (and zero limits) before the bridge goes away."""
        self._override.publish(speed_override(None))
        self._limits.publish(link_limits(None, self.dof))

    def wait_ready(self, timeout_s: float) -> bool:
        """Wait until ROS subscribers listen to the override, the limits and the hitboxes."""
        return all(p.wait_matched(timeout_s) for p in (self._override, self._limits,
                                                       self._markers))


__all__ = ["BridgeCounters", "Ros2BridgeNode", "person_topic"]
