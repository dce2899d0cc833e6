"""Typed pub/sub over zenoh on loopback: delivery, refusal counters, discovery and liveliness."""

from __future__ import annotations

import os
import queue
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator

import numpy as np
import pytest

from hri.core.messages import (
    N_KEYPOINTS,
    ArmState,
    BodyRegion,
    Heartbeat,
    Hitbox,
    HitboxSet,
    SafetyMap,
    Skeleton3D,
    SkeletonSet,
    SpeedCommand,
    SpeedLimits,
)
from hri.transport.codec import encode
from hri.transport.config import free_port, loopback_hub, loopback_peer
from hri.transport.health import AliveToken, HealthWatcher
from hri.transport.keys import Topic
from hri.transport.session import Node, TransportError

DEADLINE_S = 10.0  # generous: 2 shared cores; nothing waits this long when things work
CELL = "testcell"


@pytest.fixture()
def hub() -> Iterator[tuple[int, Node]]:
    port = free_port()
    with Node(loopback_hub(port, CELL), "hub") as node:
        yield port, node


@pytest.fixture()
def pair(hub: tuple[int, Node]) -> Iterator[tuple[Node, Node]]:
    port, _ = hub
    with Node(loopback_peer(port, CELL), "alice") as a, \
            Node(loopback_peer(port, CELL), "bob") as b:
        a.wait_for_peers(1, DEADLINE_S)
        b.wait_for_peers(1, DEADLINE_S)
        yield a, b


def skeleton_set(seq: int = 0) -> SkeletonSet:
    rng = np.random.default_rng(seq)
    k = N_KEYPOINTS
    people = tuple(
        Skeleton3D(track_id=t, stamp_s=2.0, frame_index=4, keypoints=rng.normal(size=(k, 3)),
                   covariance=np.tile(np.eye(3) * 1e-4, (k, 1, 1)),
                   velocity=rng.normal(size=(k, 3)), confidence=rng.uniform(size=k),
                   valid=rng.uniform(size=k) > 0.3)
        for t in (1, 2))
    return SkeletonSet(stamp_s=2.0, frame_index=4, skeletons=people)


SAMPLES = {
    Topic.SKELETONS: skeleton_set(),
    Topic.HITBOXES: HitboxSet(stamp_s=1.0, hitboxes=(
        Hitbox(p0=[0, 0, 1], p1=[0, 0, 1.3], radius=0.1, region=BodyRegion.HEAD,
               speed_bound=1.6, track_id=1),)),
    Topic.SAFETY_MAP: SafetyMap(stamp_s=1.0, origin=[-1, -1, 0], voxel_size=0.05,
                                allowed_speed=np.full((40, 40, 20), 0.5, np.float32)),
    Topic.SPEED_LIMITS: SpeedLimits(stamp_s=1.0, link_speed=np.linspace(0.1, 1.0, 7)),
    Topic.COMMAND: SpeedCommand(stamp_s=1.0, time_scale=0.25, link_speed=np.ones(7)),
    Topic.ARM_STATE: ArmState(stamp_s=1.0, q=np.arange(7.0), qd=np.zeros(7)),
    Topic.HEARTBEAT: Heartbeat(node="alice", stamp_s=1.0),
}


def test_every_topic_delivers_its_message(pair: tuple[Node, Node]) -> None:
    a, b = pair
    subs = {topic: b.subscriber(topic) for topic in SAMPLES}
    pubs = {topic: a.publisher(topic) for topic in SAMPLES}
    for topic, msg in SAMPLES.items():
        assert pubs[topic].wait_matched(DEADLINE_S)
        pubs[topic].publish(msg)
    for topic, msg in SAMPLES.items():
        assert subs[topic].recv(DEADLINE_S) == msg, topic  # seq 0 == the sample's default
        assert subs[topic].stats().accepted == 1


def test_publisher_refuses_wrong_type(pair: tuple[Node, Node]) -> None:
    pub = pair[0].publisher(Topic.COMMAND)
    with pytest.raises(Exception, match="topic COMMAND carries SpeedCommand, got ArmState"):
        pub.publish(SAMPLES[Topic.ARM_STATE])  # type: ignore[arg-type]


def test_sequence_numbers_and_queue(pair: tuple[Node, Node]) -> None:
    a, b = pair
    sub = b.subscriber(Topic.ARM_STATE, queue_size=4)
    pub = a.publisher(Topic.ARM_STATE)
    assert pub.wait_matched(DEADLINE_S)
    for i in range(10):
        pub.publish(ArmState(stamp_s=float(i), q=np.zeros(2), qd=np.zeros(2)))
    # A sentinel on the same publisher: when it arrives, all before it have been handled.
    # Publishers drop under congestion (a loaded CI machine), so the sentinel is re-sent
    # until one arrives; each re-send is a new sequence number.
    received: list[ArmState] = []
    sent = 10
    deadline = time.monotonic() + DEADLINE_S
    while not received or received[-1].stamp_s != 99.0:
        assert time.monotonic() < deadline, "the sentinel never arrived"
        if not received or received[-1].stamp_s != 99.0:
            pub.publish(ArmState(stamp_s=99.0, q=np.ones(2), qd=np.zeros(2)))
            sent += 1
        m = sub.recv(0.5)
        while m is not None:
            received.append(m)
            if m.stamp_s == 99.0:
                break
            m = sub.recv(0.05)
    stats = sub.stats()
    rest = sub.drain()
    assert stats.accepted <= sent
    assert stats.overflowed == stats.accepted - len(received) - len(rest)
    seqs = [m.seq for m in received + list(rest)]
    assert seqs == sorted(seqs) and len(set(seqs)) == len(seqs)


def test_malformed_replayed_and_foreign_frames_are_counted(pair: tuple[Node, Node]) -> None:
    a, b = pair
    sub = b.subscriber(Topic.COMMAND)
    pub = a.publisher(Topic.COMMAND)
    assert pub.wait_matched(DEADLINE_S)
    key = a.key(Topic.COMMAND)
    good = SpeedCommand(stamp_s=1.0, time_scale=1.0, link_speed=np.ones(3))
    frame5 = encode(good, source=42, seq=5)
    raw = a.session.declare_publisher(key)
    sent = [
        (b"\x00" * 10, "truncated"),
        (frame5, None),
        (frame5, "replayed"),
        (encode(good, source=42, seq=3), "out_of_order"),
        (frame5[:-1] + bytes([frame5[-1] ^ 1]), "bad_crc"),
        (encode(SAMPLES[Topic.ARM_STATE], source=42, seq=6), "unexpected_type"),
        (encode(good, source=42, seq=7), None),
    ]
    pub.publish(good)  # the typed publisher: another source, accepted
    first = sub.recv(DEADLINE_S)
    assert first is not None and first.seq == 0
    for data, _ in sent:
        raw.put(data)
    # seq 7 is the raw publisher's last frame: when it is here, all before it were handled.
    accepted = [sub.recv(DEADLINE_S) for _ in range(2)]
    assert [m.seq for m in accepted if m is not None] == [5, 7]
    stats = sub.stats()
    expected: dict[str, int] = {}
    for _, reason in sent:
        if reason is not None:
            expected[reason] = expected.get(reason, 0) + 1
    assert stats.rejected == expected
    assert stats.received == len(sent) + 1
    raw.undeclare()


def test_oversized_frames_are_refused_before_decoding(pair: tuple[Node, Node]) -> None:
    a, b = pair
    small = b.subscriber(Topic.ARM_STATE, max_bytes=500)
    pub = a.publisher(Topic.ARM_STATE)
    assert pub.wait_matched(DEADLINE_S)
    pub.publish(ArmState(stamp_s=1.0, q=np.zeros(100), qd=np.zeros(100)))  # ~1.7 KB
    pub.publish(ArmState(stamp_s=2.0, q=np.zeros(7), qd=np.zeros(7)))
    got = small.recv(DEADLINE_S)
    assert got is not None and got.stamp_s == 2.0
    assert small.stats().rejected == {"oversized": 1}


def test_callback_errors_are_contained(pair: tuple[Node, Node]) -> None:
    a, b = pair
    calls: queue.Queue[float] = queue.Queue()

    def consumer(msg: Heartbeat) -> None:
        calls.put(msg.stamp_s)
        raise RuntimeError("consumer bug")

    sub = b.subscriber(Topic.HEARTBEAT, callback=consumer)
    pub = a.publisher(Topic.HEARTBEAT)
    assert pub.wait_matched(DEADLINE_S)
    pub.publish(Heartbeat(node="alice", stamp_s=1.0))
    pub.publish(Heartbeat(node="alice", stamp_s=2.0))
    assert calls.get(timeout=DEADLINE_S) == 1.0
    assert calls.get(timeout=DEADLINE_S) == 2.0  # the first failure did not stop delivery
    assert sub.callback_errors >= 1


def test_peers_of_a_hub_reach_each_other(hub: tuple[int, Node]) -> None:
    # The spokes only know the hub; gossip (over the sessions, no multicast) connects them.
    port, _ = hub
    with Node(loopback_peer(port, CELL), "p1") as p1, Node(loopback_peer(port, CELL), "p2") as p2:
        sub = p2.subscriber(Topic.SPEED_LIMITS)
        pub = p1.publisher(Topic.SPEED_LIMITS)
        assert pub.wait_matched(DEADLINE_S)
        pub.publish(SAMPLES[Topic.SPEED_LIMITS])
        assert sub.recv(DEADLINE_S) == SAMPLES[Topic.SPEED_LIMITS]


def test_wait_for_peers_reports_an_absent_hub() -> None:
    port = free_port()  # nothing listens there
    with Node(loopback_peer(port, CELL), "lonely") as node, \
            pytest.raises(TransportError, match=r"reached 0 of 1 peers within 0.2 s"):
        node.wait_for_peers(1, 0.2)


def test_watcher_sees_token_arrive_and_leave(pair: tuple[Node, Node]) -> None:
    a, b = pair
    early = AliveToken(a)  # declared before the watcher: reported through history
    with HealthWatcher(b) as watcher:
        assert watcher.wait_until("alice", True, DEADLINE_S)
        early.close()
        assert watcher.wait_until("alice", False, DEADLINE_S)
        with AliveToken(a):
            assert watcher.wait_until("alice", True, DEADLINE_S)
        assert watcher.wait_until("alice", False, DEADLINE_S)
        events = []
        while (e := watcher.next_event(0.0)) is not None:
            events.append((e.node, e.alive))
        assert events == [("alice", True), ("alice", False), ("alice", True), ("alice", False)]


CHILD = """
import sys
from hri.transport.config import loopback_peer
from hri.transport.health import AliveToken
from hri.transport.session import Node
node = Node(loopback_peer(int(sys.argv[1]), sys.argv[2]), "perception")
node.wait_for_peers(1, 10.0)
token = AliveToken(node)
print("ready", flush=True)
sys.stdin.read()  # hold the token until killed
"""


def test_watcher_notices_a_killed_process(hub: tuple[int, Node]) -> None:
    port, hub_node = hub
    with HealthWatcher(hub_node) as watcher:
        child = subprocess.Popen(
            [sys.executable, "-c", CHILD, str(port), CELL], stdin=subprocess.PIPE,
            stdout=subprocess.PIPE, text=True, env={**os.environ, "RUST_LOG": "off"})
        try:
            lines: queue.Queue[str] = queue.Queue()
            assert child.stdout is not None
            threading.Thread(target=lambda: lines.put(child.stdout.readline()),  # type: ignore[union-attr]
                             daemon=True).start()
            assert lines.get(timeout=30.0).strip() == "ready"
            assert watcher.wait_until("perception", True, DEADLINE_S)
            child.send_signal(signal.SIGKILL)
            assert watcher.wait_until("perception", False, DEADLINE_S)
        finally:
            child.kill()
            child.wait(timeout=DEADLINE_S)


def test_bench_transport_runs_between_two_processes() -> None:
    import argparse

    from hri.evaluation.bench import transport as bench

    parser = argparse.ArgumentParser()
    bench.add_arguments(parser)
    result = bench.run(parser.parse_args(["--count", "5", "--kills", "1", "--voxel", "0.2"]))
    assert set(result["per_message"]) == set(bench.TOPICS)
    # Publishers drop rather than block when a queue is full (a loaded machine can make that
    # happen), so delivery is counted, not required; `ok` reports whether all arrived.
    received = [v["received"] for v in result["per_message"].values()]
    assert all(1 <= n <= 5 for n in received)
    assert result["ok"] is (min(received) == 5)
    assert result["latency_us"]["p50"] > 0 and result["liveliness_loss_ms"]["n"] == 1
