"""The ROS 2 bridge on loopback zenoh, seen by plain zenoh peers that know only rmw_zenoh's format.

A "ROS side" of plain zenoh sessions (no hri code on it: keys written out from the documented
format, CDR through rosbags, attachments packed by hand) subscribes to what the bridge
publishes and publishes joint states that drive it; the cell side is hri's loopback cell.
Everything listens on 127.0.0.1 and closes at the end of each test.
"""

from __future__ import annotations

import contextlib
import json
import struct
import threading
from collections.abc import Iterator
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
import pytest
import zenoh

from control.arm.robots import get_robot
from hri.core.messages import (
    ArmState,
    BodyRegion,
    Heartbeat,
    Hitbox,
    HitboxSet,
    Skeleton3D,
    SkeletonSet,
    SpeedCommand,
)
from hri.pipeline.config import ControllerConfig, Ros2Config, SafetyConfig
from hri.pipeline.nodes.arm_watchdog import ArmWatchdog
from hri.pipeline.nodes.controller import ControllerNode, task_path
from hri.pipeline.nodes.ros2 import Ros2BridgeNode
from hri.pipeline.nodes.safety import safety_params
from hri.pipeline.replay import Cell
from hri.ros2.participant import RosParticipant
from hri.transport.config import NodeRole, free_port
from hri.transport.keys import Topic

rosbags = pytest.importorskip("rosbags.typesys", reason="pip install -e .[ros2] (rosbags)")
STORE = rosbags.get_typestore(rosbags.Stores.ROS2_JAZZY)
T = STORE.types

WAIT_S = 30.0  # a deadline for an event, never a wait: generous, for 2 cores that a parallel
# test saturates (graph tokens and first samples come in well under a second otherwise)
WALL_NS = 1_700_000_000_000_000_000
JOINTS = tuple(f"panda_joint{i}" for i in range(1, 8))
HASH = {  # the published RIHS01 hashes (sources: tests/test_ros2_interop.py)
    "Float64": "RIHS01_705ba9c3d1a09df43737eb67095534de36fd426c0587779bda2bc51fe790182a",
    "Float64MultiArray":
        "RIHS01_1025ddc6b9552d191f89ef1a8d2f60f3d373e28b283d8891ddcc974e8c55397f",
    "MarkerArray": "RIHS01_86cb8800b6fb05b5eff1abd7a56f62a5641d3ae9a1c29e78e67e704f1d067dcf",
    "PoseArray": "RIHS01_af0cc36d190e104d546d168d6b39df04fa4b4ccecf59cb4c9ed328d3d5004aa0",
    "JointState": "RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e",
}
KEY_OVERRIDE = f"0/speed_ovr/std_msgs::msg::dds_::Float64_/{HASH['Float64']}"
KEY_LIMITS = ("0/hri/link_speed_limits/std_msgs::msg::dds_::Float64MultiArray_/"
              f"{HASH['Float64MultiArray']}")
KEY_MARKERS = f"0/hri/hitboxes/visualization_msgs::msg::dds_::MarkerArray_/{HASH['MarkerArray']}"
KEY_PERSON_3 = ("0/hri/people/person_3/keypoints/geometry_msgs::msg::dds_::PoseArray_/"
                f"{HASH['PoseArray']}")
KEY_JOINTS = f"0/joint_states/sensor_msgs::msg::dds_::JointState_/{HASH['JointState']}"


def _session(endpoint: str, *, listen: bool = False) -> zenoh.Session:
    cfg: dict[str, Any] = {"mode": "peer", "scouting": {"multicast": {"enabled": False}},
                           "listen": {"endpoints": [endpoint if listen else
                                                    "tcp/127.0.0.1:0"]},
                           "connect": {"endpoints": [] if listen else [endpoint]}}
    return zenoh.open(zenoh.Config.from_json5(json.dumps(cfg)))


@dataclass
class Inbox:
    """Samples a plain subscriber received, per key, with their attachments."""

    samples: dict[str, list[tuple[bytes, bytes | None]]] = field(default_factory=dict)
    cond: threading.Condition = field(default_factory=threading.Condition)

    def __call__(self, sample: zenoh.Sample) -> None:
        att = None if sample.attachment is None else sample.attachment.to_bytes()
        with self.cond:
            self.samples.setdefault(str(sample.key_expr), []).append(
                (sample.payload.to_bytes(), att))
            self.cond.notify_all()

    def wait(self, key: str, count: int = 1) -> list[tuple[bytes, bytes | None]]:
        with self.cond:
            assert self.cond.wait_for(lambda: len(self.samples.get(key, [])) >= count,
                                      WAIT_S), (key, sorted(self.samples))
            return list(self.samples[key])


class Tokens:
    """The ROS graph's liveliness tokens as a plain liveliness subscriber sees them."""

    def __init__(self, session: zenoh.Session) -> None:
        self.alive: set[str] = set()
        self.cond = threading.Condition()
        self._sub = session.liveliness().declare_subscriber("@ros2_lv/0/**", self._on,
                                                            history=True)

    def _on(self, sample: zenoh.Sample) -> None:
        with self.cond:
            if sample.kind == zenoh.SampleKind.PUT:
                self.alive.add(str(sample.key_expr))
            else:
                self.alive.discard(str(sample.key_expr))
            self.cond.notify_all()

    def wait(self, predicate: Any) -> set[str]:
        with self.cond:
            assert self.cond.wait_for(lambda: predicate(self.alive), WAIT_S), sorted(self.alive)
            return set(self.alive)

    def close(self) -> None:
        self._sub.undeclare()  # type: ignore[no-untyped-call]


@dataclass
class Rig:
    """A plain-zenoh "ROS side" (a router stand-in and a peer) plus hri's loopback cell."""

    ros_side: zenoh.Session
    cell: Cell
    bridge: Ros2BridgeNode
    ros: RosParticipant
    now: list[float]

    def step(self, dt: float = 0.02) -> None:
        self.now[0] += dt
        self.bridge.step(self.now[0])


@contextlib.contextmanager
def rig(cfg: Ros2Config, cell_name: str) -> Iterator[Rig]:
    port = free_port()
    router = _session(f"tcp/127.0.0.1:{port}", listen=True)
    ros_side = _session(f"tcp/127.0.0.1:{port}")
    now = [100.0]
    try:
        sender = NodeRole.ROS2 if cfg.arm_state else NodeRole.SIMULATION
        with Cell.loopback(cell_name, names=("controller", "ros2", "safety", "perception"),
                           arm_state_sender=sender) as cell:
            ros_cfg = replace(cfg, connect=(f"tcp/127.0.0.1:{port}",))
            with RosParticipant(ros_cfg.transport(), domain_id=cfg.domain_id,
                                namespace=cfg.namespace, node_name=cfg.node_name,
                                wall_ns=lambda: WALL_NS) as ros:
                bridge = Ros2BridgeNode(ros_cfg, 7, ArmWatchdog(0.05, 0.5), cell.nodes["ros2"],
                                        ros, play_now=lambda: now[0], wall_ns=lambda: WALL_NS)
                yield Rig(ros_side, cell, bridge, ros, now)
    finally:
        ros_side.close()  # type: ignore[no-untyped-call]
        router.close()  # type: ignore[no-untyped-call]


def _person(track: int) -> Skeleton3D:
    kp = np.tile([2.0, 0.0, 1.0], (18, 1)) + np.arange(18)[:, None] * 0.01
    return Skeleton3D(track_id=track, stamp_s=99.9, frame_index=1, keypoints=kp,
                      covariance=np.tile(np.eye(3) * 1e-4, (18, 1, 1)),
                      velocity=np.zeros((18, 3)), confidence=np.ones(18),
                      valid=np.ones(18, dtype=bool))


def _joint_state(names: tuple[str, ...], q: np.ndarray, seq: int, gid: bytes) -> tuple[bytes,
                                                                                          bytes]:
    msg = T["sensor_msgs/msg/JointState"](
        header=T["std_msgs/msg/Header"](stamp=T["builtin_interfaces/msg/Time"](sec=1, nanosec=0),
                                        frame_id="base"),
        name=list(names), position=np.asarray(q, dtype=np.float64),
        velocity=np.zeros(len(names)), effort=np.zeros(0))
    payload = bytes(STORE.serialize_cdr(msg, "sensor_msgs/msg/JointState"))
    # rmw_zenoh's attachment, packed from its documented layout
    attachment = struct.pack("<qqB", seq, 1_700_000_000_000_000_000, 16) + gid
    return payload, attachment


def test_plain_zenoh_subscribers_decode_what_the_bridge_publishes() -> None:
    with rig(Ros2Config(), "ros2pub") as r:
        inbox = Inbox()
        subs = [r.ros_side.declare_subscriber(k, inbox)
                for k in (KEY_OVERRIDE, KEY_LIMITS, KEY_MARKERS, KEY_PERSON_3)]
        try:
            assert r.bridge.wait_ready(WAIT_S)
            n = r.cell.nodes  # each topic from its one role
            pubs = {Topic.COMMAND: n["controller"].publisher(Topic.COMMAND),
                    Topic.HITBOXES: n["safety"].publisher(Topic.HITBOXES),
                    Topic.SKELETONS: n["perception"].publisher(Topic.SKELETONS)}
            for p in pubs.values():
                assert p.wait_matched(WAIT_S)
            cmd = SpeedCommand(stamp_s=99.9, time_scale=0.35, link_speed=np.full(7, 0.4))
            pubs[Topic.COMMAND].publish(cmd)
            hb = HitboxSet(stamp_s=99.9, hitboxes=(Hitbox(
                p0=np.array([2.0, 0.0, 1.0]), p1=np.array([2.0, 0.0, 1.4]), radius=0.08,
                region=BodyRegion.HAND, speed_bound=1.6, track_id=3),))
            pubs[Topic.HITBOXES].publish(hb)
            pubs[Topic.SKELETONS].publish(SkeletonSet(stamp_s=99.9, frame_index=1,
                                                      skeletons=(_person(3),)))
            for topic in (Topic.COMMAND, Topic.HITBOXES, Topic.SKELETONS):
                assert r.bridge.inputs[topic].wait_handled(1, WAIT_S)
            r.step()
            r.step()
            # a person's topic is declared when the track first appears; as with any new ROS
            # publisher, its first samples may precede discovery: the next frames arrive
            for _ in range(round(WAIT_S / 0.02)):
                with inbox.cond:
                    if inbox.cond.wait_for(lambda: KEY_PERSON_3 in inbox.samples, 0.02):
                        break
                r.bridge.offer_skeletons(SkeletonSet(stamp_s=99.9, frame_index=1,
                                                     skeletons=(_person(3),)))
                r.step()
            override = [STORE.deserialize_cdr(p, "std_msgs/msg/Float64").data
                        for p, _ in inbox.wait(KEY_OVERRIDE, 2)]
            assert 0.35 in override
            limits = STORE.deserialize_cdr(inbox.wait(KEY_LIMITS, 2)[-1][0],
                                           "std_msgs/msg/Float64MultiArray")
            np.testing.assert_array_equal(limits.data, np.full(7, 0.4))
            markers = STORE.deserialize_cdr(inbox.wait(KEY_MARKERS)[0][0],
                                            "visualization_msgs/msg/MarkerArray")
            assert [m.ns for m in markers.markers] == ["", "hand", "hand", "hand"]
            payload, att = inbox.wait(KEY_PERSON_3)[0]
            poses = STORE.deserialize_cdr(payload, "geometry_msgs/msg/PoseArray")
            assert poses.header.frame_id == "world" and len(poses.poses) == 18
            assert poses.poses[5].position.x == pytest.approx(2.05)
            # every sample carries rmw_zenoh's attachment: seq, source time, GID length, GID
            for key in (KEY_OVERRIDE, KEY_LIMITS):
                seqs = []
                for _, a in inbox.wait(key):
                    assert a is not None and len(a) == 33 and a[16] == 16
                    seq, stamp = struct.unpack_from("<qq", a)
                    assert stamp == WALL_NS
                    seqs.append(seq)
                assert seqs == list(range(len(seqs)))
        finally:
            for s in subs:
                s.undeclare()  # type: ignore[no-untyped-call]


def test_the_graph_sees_the_bridge_node_and_its_topics() -> None:
    with rig(Ros2Config(namespace="/cell1", node_name="hri_bridge"), "ros2graph") as r:
        zid = r.ros.session_id
        want = {
            f"@ros2_lv/0/{zid}/0/0/NN/%/%cell1/hri_bridge",
            f"@ros2_lv/0/{zid}/0/1/MP/%/%cell1/hri_bridge/%speed_ovr/"
            f"std_msgs::msg::dds_::Float64_/{HASH['Float64']}/::,10:,:,:,,",
            f"@ros2_lv/0/{zid}/0/2/MP/%/%cell1/hri_bridge/%hri%link_speed_limits/"
            f"std_msgs::msg::dds_::Float64MultiArray_/{HASH['Float64MultiArray']}/::,10:,:,:,,",
            f"@ros2_lv/0/{zid}/0/3/MP/%/%cell1/hri_bridge/%hri%hitboxes/"
            f"visualization_msgs::msg::dds_::MarkerArray_/{HASH['MarkerArray']}/::,10:,:,:,,",
        }
        watch = Tokens(r.ros_side)
        try:
            # all four: zenoh may deliver one session's tokens in any order
            tokens = watch.wait(lambda alive: want <= alive)
        finally:
            watch.close()
        mine = {t for t in tokens if t.startswith(f"@ros2_lv/0/{zid}/")}
        assert mine == want, mine  # node + override + limits + hitboxes (no arm-state role)


def test_a_plain_joint_state_publisher_drives_the_arm_state() -> None:
    cfg = Ros2Config(arm_state=True, joint_names=JOINTS)
    with rig(cfg, "ros2arm") as r:
        got: list[ArmState] = []
        arrived = threading.Condition()

        def on_arm(msg: ArmState) -> None:
            with arrived:
                got.append(msg)
                arrived.notify_all()

        r.cell.nodes["controller"].subscriber(Topic.ARM_STATE, callback=on_arm)
        pub = r.ros_side.declare_publisher(KEY_JOINTS)
        try:
            sub = r.bridge.joint_states
            assert sub is not None
            gid = bytes(range(16))
            q = np.linspace(-0.6, 0.6, 7)
            names = ("panda_finger_joint1", *reversed(JOINTS))  # the driver's order, one extra
            # zenoh delivers once the ROS side's publisher has seen the bridge's subscription:
            # republish (as a driver does at its rate) until the first one has been handled
            seq = 0
            while not sub.wait_handled(1, 0.05):
                payload, att = _joint_state(names, np.r_[0.04, q[::-1]], seq, gid)
                pub.put(payload, attachment=att)
                seq += 1
                assert seq < WAIT_S / 0.05, "no joint state reached the bridge"
            with arrived:
                assert arrived.wait_for(lambda: bool(got), WAIT_S)
            np.testing.assert_allclose(got[0].q, q)  # mapped by name, in the robot's order
            assert got[0].stamp_s == r.now[0]  # stamped on the cell's play clock
            handled = sub.stats().received
            r.step(0.01)
            assert r.bridge.joint_states_fresh(r.now[0])
            # a stale joint state is a fault: override 0 and no arm state
            r.bridge.offer_command(SpeedCommand(stamp_s=r.now[0], time_scale=1.0,
                                                link_speed=np.ones(7)), r.now[0])
            r.step(0.2)
            assert not r.bridge.joint_states_fresh(r.now[0])
            assert r.bridge.counters.stale_joint_state_periods == 1
            # a joint state that lacks a joint is refused, counted, and publishes nothing
            with arrived:
                before = len(got)
            payload, att = _joint_state(JOINTS[:6], q[:6], seq + 100, gid)
            pub.put(payload, attachment=att)
            assert sub.wait_handled(handled + 1, WAIT_S)
            assert r.bridge.counters.joint_states_refused == {"missing_joint": 1}
            # a replayed sequence number from the same GID is refused
            payload, att = _joint_state(names, np.r_[0.04, q[::-1]], 0, gid)
            pub.put(payload, attachment=att)
            assert sub.wait_handled(handled + 2, WAIT_S)
            assert sub.stats().rejected == {"out_of_order": 1}
            with arrived:
                assert len(got) == before
        finally:
            pub.undeclare()  # type: ignore[no-untyped-call]


@pytest.mark.parametrize("arm_state", [False, True])
def test_the_bridge_writes_nothing_into_the_cell_but_the_arm_state(arm_state: bool) -> None:
    cfg = Ros2Config(arm_state=arm_state, joint_names=JOINTS if arm_state else ())
    name = f"ros2role{int(arm_state)}"
    with rig(cfg, name) as r:
        seen = Inbox()
        spy = r.cell.nodes["controller"].session.declare_subscriber(f"hri/{name}/**", seen)
        pub = r.ros_side.declare_publisher(KEY_JOINTS)
        try:
            arm_key = f"hri/{name}/arm/state"
            # a driver publishing at 50 Hz; with the role, until its arm states reach the spy
            for i in range(round(WAIT_S / 0.02)):
                payload, att = _joint_state(JOINTS, np.zeros(7), i, bytes(16))
                pub.put(payload, attachment=att)
                r.step()
                with seen.cond:
                    if seen.cond.wait_for(lambda: arm_key in seen.samples, 0.02):
                        break
                if not arm_state and i >= 20:
                    break
            assert (arm_key in seen.samples) == arm_state
            r.bridge.offer_skeletons(SkeletonSet(stamp_s=r.now[0], frame_index=2,
                                                 skeletons=(_person(1),)))
            r.bridge.offer_hitboxes(HitboxSet(stamp_s=r.now[0]))
            r.step()
            r.bridge.stop()
            # then a marker of our own: zenoh delivers one publisher's samples in order, and
            # the bridge's would have come before it on the same link
            marker = r.cell.nodes["ros2"].publisher(Topic.HEARTBEAT)
            assert marker.wait_matched(WAIT_S)
            marker.publish(Heartbeat(node="ros2", stamp_s=1.0))
            seen.wait(f"hri/{name}/heartbeat/ros2")
            # the bridge's own heartbeats are its; the other nodes' are theirs
            keys = set(seen.samples) - {f"hri/{name}/heartbeat/{n}" for n in r.cell.nodes}
            assert keys == ({f"hri/{name}/arm/state"} if arm_state else set())
        finally:
            spy.undeclare()  # type: ignore[no-untyped-call]
            pub.undeclare()  # type: ignore[no-untyped-call]


def test_person_topics_come_and_go_with_their_tracks() -> None:
    cfg = Ros2Config(max_people=1, person_timeout_s=0.5)
    with rig(cfg, "ros2people") as r:
        watch = Tokens(r.ros_side)
        try:
            r.bridge.offer_skeletons(SkeletonSet(stamp_s=r.now[0], frame_index=1,
                                                 skeletons=(_person(3), _person(4))))
            r.step()
            assert r.bridge.people_topics == ("/hri/people/person_3/keypoints",)
            assert r.bridge.counters.people_over_limit == 1
            person = watch.wait(lambda alive: any("person_3" in k for k in alive))
            (token,) = [k for k in person if "person_3" in k]
            assert token.split("/")[9] == "%hri%people%person_3%keypoints"
            assert token.split("/")[5] == "MP"
            r.step(0.6)  # track 3 not seen for longer than person_timeout_s
            assert r.bridge.people_topics == ()
            watch.wait(lambda alive: token not in alive)  # the graph forgets the topic
        finally:
            watch.close()


def test_the_controller_brakes_on_a_stale_arm_state() -> None:
    robot = get_robot("panda")
    cfg = SafetyConfig()
    q = np.array([0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.8])
    sweep = np.stack([q, q + np.array([0.4, 0.2, 0.0, 0.2, 0.0, 0.0, 0.0])])
    ctl = ControllerNode(robot, cfg, safety_params(cfg, ControllerConfig()),
                         path=task_path(robot, sweep, ControllerConfig()), watch=(),
                         max_arm_state_age_s=cfg.max_arm_state_age_s)
    ctl.offer_arm_state(ArmState(stamp_s=1.0, q=q, qd=np.zeros(7)))
    ctl.offer_hitboxes(HitboxSet(stamp_s=1.0))
    assert ctl.step(1.0 + cfg.max_arm_state_age_s - 0.01).watchdog == "ok"
    late = ctl.step(1.0 + cfg.max_arm_state_age_s + 0.01)
    assert late.watchdog == "stale_arm_state" and late.command.brake
    ctl.offer_arm_state(ArmState(stamp_s=1.2, q=q, qd=np.zeros(7)))
    assert ctl.step(1.21).watchdog == "ok"
