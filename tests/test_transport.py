"""Typed pub/sub over zenoh on loopback: delivery, refusal counters, discovery and liveliness.

Each node is a role of the cell and signs with the cell's keys (`hri.transport.auth`); raw
frames below are sealed with the legitimate sender's key, so they reach the codec's checks.
"""

from __future__ import annotations

import dataclasses
import os
import queue
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from hri.core.errors import ConfigError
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
from hri.transport.auth import CellKeys
from hri.transport.codec import encode
from hri.transport.config import free_port, loopback_hub, loopback_peer
from hri.transport.health import AliveToken, HealthWatcher
from hri.transport.keyfiles import load_or_create
from hri.transport.keys import Topic
from hri.transport.session import Node, TransportError, undeclare

DEADLINE_S = 10.0  # generous: 2 shared cores; nothing waits this long when things work
CELL = "testcell"


KEYS = CellKeys.generate(CELL)


@pytest.fixture()
def hub() -> Iterator[tuple[int, Node]]:
    port = free_port()
    with Node(loopback_hub(port, CELL), "supervisor", keys=KEYS) as node:
        yield port, node


def peer(port: int, role: str, keys: CellKeys = KEYS) -> Node:
    return Node(loopback_peer(port, CELL), role, keys=keys)


@pytest.fixture()
def cell(hub: tuple[int, Node]) -> Iterator[dict[str, Node]]:
    """One peer per role that publishes something, plus the hub (``supervisor``) to receive."""
    port, hub_node = hub
    nodes = {r: peer(port, r) for r in ("perception", "safety", "controller", "simulation",
                                        "recorder")}
    try:
        for n in nodes.values():
            n.wait_for_peers(1, DEADLINE_S)
        yield {**nodes, "supervisor": hub_node}
    finally:
        for n in nodes.values():
            n.close()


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
    Topic.HEARTBEAT: Heartbeat(node="recorder", stamp_s=1.0),
}
SENDER = {Topic.SKELETONS: "perception", Topic.HITBOXES: "safety", Topic.SAFETY_MAP: "safety",
          Topic.SPEED_LIMITS: "controller", Topic.COMMAND: "controller",
          Topic.ARM_STATE: "simulation", Topic.HEARTBEAT: "recorder"}


def test_every_topic_delivers_its_message(cell: dict[str, Node]) -> None:
    subs = {topic: cell["supervisor"].subscriber(topic) for topic in SAMPLES}
    pubs = {topic: cell[SENDER[topic]].publisher(topic) for topic in SAMPLES}
    for topic, msg in SAMPLES.items():
        assert pubs[topic].wait_matched(DEADLINE_S)
        pubs[topic].publish(msg)
    for topic, msg in SAMPLES.items():
        got = subs[topic].recv(DEADLINE_S / 4)
        for _ in range(3):  # publishers drop rather than block: a loaded machine may lose one
            if got is not None:
                break
            pubs[topic].publish(msg)
            got = subs[topic].recv(DEADLINE_S / 4)
        assert got is not None, topic
        assert got == dataclasses.replace(msg, seq=got.seq), topic
        stats = subs[topic].stats()
        assert stats.rejected == {} and stats.accepted == stats.received >= 1, topic


def test_publisher_refuses_wrong_type(cell: dict[str, Node]) -> None:
    pub = cell["controller"].publisher(Topic.COMMAND)
    with pytest.raises(Exception, match="topic COMMAND carries SpeedCommand, got ArmState"):
        pub.publish(SAMPLES[Topic.ARM_STATE])  # type: ignore[arg-type]


def test_a_node_publishes_only_its_roles_topics(cell: dict[str, Node]) -> None:
    with pytest.raises(ConfigError, match="node 'perception' may not publish HITBOXES: "
                       "receivers accept it only from 'safety'"):
        cell["perception"].publisher(Topic.HITBOXES)
    with pytest.raises(ConfigError, match="may not publish COMMAND"):
        cell["simulation"].publisher(Topic.COMMAND)
    with pytest.raises(ConfigError, match="node name 'alice' is not a role of the cell"):
        Node(loopback_peer(free_port(), CELL), "alice", keys=KEYS)


def test_sequence_numbers_and_queue(cell: dict[str, Node]) -> None:
    sub = cell["recorder"].subscriber(Topic.ARM_STATE, queue_size=4)
    pub = cell["simulation"].publisher(Topic.ARM_STATE)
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


def test_malformed_replayed_and_foreign_frames_are_counted(cell: dict[str, Node]) -> None:
    a = cell["controller"]
    sub = cell["simulation"].subscriber(Topic.COMMAND)
    pub = a.publisher(Topic.COMMAND)
    assert pub.wait_matched(DEADLINE_S)
    key = a.key(Topic.COMMAND)
    seal = a.signer.for_key(key).seal  # the controller's own key: the codec checks the rest
    good = SpeedCommand(stamp_s=1.0, time_scale=1.0, link_speed=np.ones(3))
    frame5 = encode(good, source=42, seq=5)
    raw = a.session.declare_publisher(key)
    sent = [
        (seal(b"\x00" * 10), "truncated"),
        (seal(frame5), None),
        (seal(frame5), "replayed"),
        (seal(encode(good, source=42, seq=3)), "out_of_order"),
        (seal(frame5[:-1] + bytes([frame5[-1] ^ 1])), "bad_crc"),
        (seal(encode(SAMPLES[Topic.ARM_STATE], source=42, seq=6)), "unexpected_type"),
        (b"\x00" * 10, "unsigned"),
        (encode(good, source=43, seq=1), "unsigned"),
        (cell["perception"].signer.for_key(key).seal(encode(good, source=44, seq=1)),
         "wrong_sender"),
        (seal(encode(good, source=45, seq=1))[:-1] + b"\x00", "bad_mac"),
        (seal(encode(good, source=42, seq=7)), None),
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


def test_oversized_frames_are_refused_before_decoding(cell: dict[str, Node]) -> None:
    small = cell["recorder"].subscriber(Topic.ARM_STATE, max_bytes=500)
    pub = cell["simulation"].publisher(Topic.ARM_STATE)
    assert pub.wait_matched(DEADLINE_S)
    pub.publish(ArmState(stamp_s=1.0, q=np.zeros(100), qd=np.zeros(100)))  # ~1.7 KB
    pub.publish(ArmState(stamp_s=2.0, q=np.zeros(7), qd=np.zeros(7)))
    got = small.recv(DEADLINE_S)
    assert got is not None and got.stamp_s == 2.0
    assert small.stats().rejected == {"oversized": 1}


def test_callback_errors_are_contained(cell: dict[str, Node]) -> None:
    a, b = cell["recorder"], cell["supervisor"]
    calls: queue.Queue[float] = queue.Queue()

    def consumer(msg: Heartbeat) -> None:
        calls.put(msg.stamp_s)
        raise RuntimeError("consumer bug")

    sub = b.subscriber(Topic.HEARTBEAT, node="recorder", callback=consumer)
    pub = a.publisher(Topic.HEARTBEAT)
    assert pub.wait_matched(DEADLINE_S)
    pub.publish(Heartbeat(node="recorder", stamp_s=1.0))
    pub.publish(Heartbeat(node="recorder", stamp_s=2.0))
    assert calls.get(timeout=DEADLINE_S) == 1.0
    assert calls.get(timeout=DEADLINE_S) == 2.0  # the first failure did not stop delivery
    assert sub.callback_errors >= 1


def test_peers_of_a_hub_reach_each_other(hub: tuple[int, Node]) -> None:
    # The spokes only know the hub; gossip (over the sessions, no multicast) connects them.
    port, _ = hub
    with peer(port, "controller") as p1, peer(port, "recorder") as p2:
        sub = p2.subscriber(Topic.SPEED_LIMITS)
        pub = p1.publisher(Topic.SPEED_LIMITS)
        assert pub.wait_matched(DEADLINE_S)
        pub.publish(SAMPLES[Topic.SPEED_LIMITS])
        assert sub.recv(DEADLINE_S) == SAMPLES[Topic.SPEED_LIMITS]


def test_wait_for_peers_reports_an_absent_hub() -> None:
    port = free_port()  # nothing listens there
    with peer(port, "recorder") as node, \
            pytest.raises(TransportError, match=r"reached 0 of 1 peers within 0.2 s"):
        node.wait_for_peers(1, 0.2)


def test_watcher_sees_token_arrive_and_leave(cell: dict[str, Node]) -> None:
    a, b = cell["perception"], cell["supervisor"]
    early = AliveToken(a)  # started before the watcher: its next heartbeat says so
    # No heartbeat timeout: only what the node does (stop, withdraw) may count here, not how
    # late a loaded machine runs its heartbeat thread.
    with HealthWatcher(b, timeout_s=None) as watcher:
        assert watcher.wait_until("perception", True, DEADLINE_S)
        early.close()
        assert watcher.wait_until("perception", False, DEADLINE_S)
        # Restart once the watcher has the old token's DELETE too: zenoh may deliver it after
        # the next instance's first heartbeat, and a DELETE always counts (that order is in
        # tests/test_health_ledger.py). The heartbeats early had queued may still come after
        # the restart: they must not count.
        deadline = time.monotonic() + DEADLINE_S
        while not watcher.token_withdrawn("perception"):
            assert time.monotonic() < deadline, "the watcher never saw the token go"
            time.sleep(0.005)
        with AliveToken(a):
            assert watcher.wait_until("perception", True, DEADLINE_S)
        assert watcher.wait_until("perception", False, DEADLINE_S)
        events = []
        while (e := watcher.next_event(0.0)) is not None:
            events.append((e.node, e.alive, e.cause, e.t_s))
        # Closing says STOPPING (signed) and withdraws the token; whichever comes first counts.
        assert [e[:2] for e in events] == [("perception", True), ("perception", False),
                                           ("perception", True), ("perception", False)], events
        assert {e[2] for e in events if not e[1]} <= {"stopping", "token_gone"}


def test_a_token_alone_is_not_life(cell: dict[str, Node]) -> None:
    # Anyone may declare a liveliness token; only signed heartbeats make a node alive.
    with HealthWatcher(cell["supervisor"]) as watcher:
        token = cell["recorder"].session.liveliness().declare_token(
            cell["recorder"].key(Topic.HEALTH, "perception"))
        forged = cell["recorder"].session.declare_publisher(
            cell["recorder"].key(Topic.HEARTBEAT, "perception"))
        stranger = CellKeys.generate(CELL)  # the right cell, not its keys
        with Node(loopback_peer(free_port(), CELL), "perception", keys=stranger) as other:
            key = cell["recorder"].key(Topic.HEARTBEAT, "perception")
            frames = [encode(Heartbeat(node="perception", stamp_s=1.0), source=9, seq=i)
                      for i in range(3)]
            forged.put(frames[0])  # unsigned
            forged.put(other.signer.for_key(key).seal(frames[1]))  # another key
            forged.put(cell["recorder"].signer.for_key(key).seal(frames[2]))  # another role
        # A sentinel from the real recorder, on the same link, after the forgeries.
        with AliveToken(cell["recorder"]):
            assert watcher.wait_until("recorder", True, DEADLINE_S)
        assert not watcher.is_alive("perception")
        undeclare_all(token, forged)


def undeclare_all(*entities: object) -> None:
    for e in entities:
        undeclare(e)


CHILD = """
import sys
from pathlib import Path
from hri.transport.config import loopback_peer
from hri.transport.health import AliveToken
from hri.transport.keyfiles import load_or_create
from hri.transport.session import Node
keys = load_or_create(sys.argv[2], Path(sys.argv[3]))
node = Node(loopback_peer(int(sys.argv[1]), sys.argv[2]), "perception", keys=keys)
node.wait_for_peers(1, 10.0)
token = AliveToken(node)
print("ready", flush=True)
sys.stdin.read()  # hold the token until killed
"""


def test_watcher_notices_a_killed_process(tmp_path: Path) -> None:
    keys = load_or_create(CELL, tmp_path / "keys")
    port = free_port()
    with Node(loopback_hub(port, CELL), "supervisor", keys=keys) as hub_node, \
            HealthWatcher(hub_node, timeout_s=None) as watcher:
        child = subprocess.Popen(
            [sys.executable, "-c", CHILD, str(port), CELL, str(tmp_path / "keys")],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE, text=True, env={**os.environ, "RUST_LOG": "off"})
        try:
            lines: queue.Queue[str] = queue.Queue()
            assert child.stdout is not None
            threading.Thread(target=lambda: lines.put(child.stdout.readline()),  # type: ignore[union-attr]
                             daemon=True).start()
            assert lines.get(timeout=30.0).strip() == "ready"
            assert watcher.wait_until("perception", True, DEADLINE_S)
            while watcher.next_event(0.0) is not None:
                pass
            child.send_signal(signal.SIGKILL)
            event = watcher.next_event(DEADLINE_S)
            # No heartbeat timeout here: the closed link itself says the process is gone.
            assert event is not None and event.node == "perception" and not event.alive
            assert event.cause in ("link_closed", "token_gone")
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
    assert result["liveliness_loss_forged_token_ms"]["n"] == 1
    for name, cost in result["auth"].items():
        assert cost["sign_us"]["p50"] > 0 and cost["verify_us"]["p50"] > 0, name
