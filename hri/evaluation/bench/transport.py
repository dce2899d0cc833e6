"""Zenoh hop latency between two processes on loopback for the real messages, plus codec cost.

The benchmark's nodes (perception, safety and controller, one session each, as in the cell)
publish each message type at a steady rate, signed; a receiver process (a child started here)
records, per frame, the arrival time and the time after the sender check and full decoding and
validation, both against the sender's ``stamp_s`` taken just before it builds, encodes and signs
the message (CLOCK_MONOTONIC is shared by all processes of a Linux machine). So ``latency_us`` =
build + encode + sign + zenoh hop + verify + decode/validate, ``hop_us`` = build + encode +
sign + zenoh hop. It also times encode/decode and sign/verify in-process (``auth``: µs per
message), and how long a health watcher takes to see a SIGKILLed node go, with and without a
forged liveliness token on its key (which hides the real token's end from a token watcher).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import queue
import signal
import subprocess
import sys
import threading
import time
from typing import Any

import numpy as np

from hri.core.messages import (
    N_KEYPOINTS,
    BodyRegion,
    Heartbeat,
    Hitbox,
    HitboxSet,
    Message,
    SafetyMap,
    Skeleton3D,
    SkeletonSet,
    SpeedCommand,
)
from hri.core.stats import summarize
from hri.transport.keys import Topic

RECEIVER = "recorder"
HUB = "supervisor"
TOPICS: dict[str, Topic] = {
    "skeleton_set": Topic.SKELETONS, "hitbox_set": Topic.HITBOXES,
    "safety_map": Topic.SAFETY_MAP, "speed_command": Topic.COMMAND,
}
_ROLE_OF = {"skeleton_set": "perception", "hitbox_set": "safety", "safety_map": "safety",
            "speed_command": "controller"}
"""The node (role) that publishes each message, as in the cell."""


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``hri bench transport``."""
    parser.add_argument("--count", type=int, default=500, help="frames per message type")
    parser.add_argument("--rate-hz", type=float, default=200.0, help="publish rate per type")
    parser.add_argument("--kills", type=int, default=3,
                        help="receiver processes killed to time liveliness loss, each with and "
                        "without a forged token (0: skip)")
    parser.add_argument("--voxel", type=float, default=0.05,
                        help="safety map voxel size [m] over a 2 m cube")


def sample_messages(rng: np.random.Generator, voxel_m: float) -> dict[str, Message]:
    """Build one frame's messages, sized as in the pipeline (2 people, 20 hitboxes, 7 links)."""
    k = N_KEYPOINTS
    people = tuple(
        Skeleton3D(track_id=t, stamp_s=0.0, frame_index=0,
                   keypoints=rng.normal([0.0, 0.0, 1.0], 0.4, size=(k, 3)),
                   covariance=np.tile(np.eye(3) * 4e-4, (k, 1, 1)),
                   velocity=rng.normal(0.0, 0.3, size=(k, 3)),
                   confidence=rng.uniform(0.3, 1.0, size=k), valid=rng.uniform(size=k) > 0.1)
        for t in (1, 2))
    regions = list(BodyRegion)
    boxes = tuple(
        Hitbox(p0=rng.normal(0.0, 0.5, 3), p1=rng.normal(0.0, 0.5, 3),
               radius=float(rng.uniform(0.04, 0.12)), region=regions[i % len(regions)],
               speed_bound=1.6, track_id=1 + i % 2)
        for i in range(20))
    n = max(1, round(2.0 / voxel_m))
    return {
        "skeleton_set": SkeletonSet(stamp_s=0.0, frame_index=0, skeletons=people),
        "hitbox_set": HitboxSet(stamp_s=0.0, hitboxes=boxes),
        "safety_map": SafetyMap(stamp_s=0.0, origin=np.array([-1.0, -1.0, 0.0]), voxel_size=voxel_m,
                                allowed_speed=rng.uniform(0.0, 1.5, (n, n, n)).astype(np.float32)),
        "speed_command": SpeedCommand(stamp_s=0.0, time_scale=0.8,
                                      link_speed=np.full(7, 0.5)),
    }


def codec_cost(messages: dict[str, Message], repeats: int = 300) -> dict[str, dict[str, Any]]:
    """Encode and decode time per message type [µs] and frame size [bytes], in-process."""
    from hri.transport.codec import decode, encode

    out: dict[str, dict[str, Any]] = {}
    for name, msg in messages.items():
        frame = encode(msg)
        enc, dec = [], []
        for _ in range(repeats):
            t0 = time.perf_counter()
            encode(msg)
            t1 = time.perf_counter()
            decode(frame)
            t2 = time.perf_counter()
            enc.append(t1 - t0)
            dec.append(t2 - t1)
        out[name] = {"bytes": len(frame), "encode_us": summarize(enc, 1e6),
                     "decode_us": summarize(dec, 1e6)}
    return out


def auth_cost(messages: dict[str, Message], repeats: int = 300) -> dict[str, dict[str, Any]]:
    """Sign and verify time per message type [µs] (HMAC-SHA256 over the frame), in-process."""
    from hri.transport.auth import CellKeys, Signer, Verifier, sender_role
    from hri.transport.codec import encode
    from hri.transport.keys import key_expr

    keys = CellKeys.generate("bench")
    verifier = Verifier(keys)
    out: dict[str, dict[str, Any]] = {}
    for name, msg in messages.items():
        topic = TOPICS[name]
        key = key_expr("bench", topic)
        role = sender_role(topic, key)
        assert role is not None
        sealer = Signer(keys, role, bytes(16)).for_key(key)
        frame = encode(msg)
        sealed = sealer.seal(frame)
        sign, verify = [], []
        for _ in range(repeats):
            t0 = time.perf_counter()
            sealer.seal(frame)
            t1 = time.perf_counter()
            verifier.open(sealed, key, role)
            t2 = time.perf_counter()
            sign.append(t1 - t0)
            verify.append(t2 - t1)
        out[name] = {"bytes": len(sealed), "sign_us": summarize(sign, 1e6),
                     "verify_us": summarize(verify, 1e6)}
    return out


def _receiver_main(port: int, cell: str, key_dir: str) -> None:
    """Child process: record arrival and decoded times of every frame, print them as JSON."""
    from pathlib import Path

    from hri.transport.auth import sender_role
    from hri.transport.codec import decode_envelope
    from hri.transport.config import loopback_peer
    from hri.transport.health import AliveToken
    from hri.transport.keyfiles import load_or_create
    from hri.transport.keys import key_expr
    from hri.transport.session import Node, undeclare

    done = threading.Event()
    lock = threading.Lock()
    records: dict[str, list[tuple[float, float]]] = {name: [] for name in TOPICS}
    keys = load_or_create(cell, Path(key_dir))
    with Node(loopback_peer(port, cell), RECEIVER, keys=keys) as node:
        node.wait_for_peers(1, 10.0)
        subs = []
        for name, topic in TOPICS.items():
            key = key_expr(cell, topic)
            role = sender_role(topic, key)

            def on_sample(sample: Any, name: str = name, key: str = key,
                          role: Any = role) -> None:
                t_arrive = time.monotonic()
                frame, _sender = node.verifier.open(sample.payload.to_bytes(), key, role)
                env = decode_envelope(frame)
                t_done = time.monotonic()
                with lock:
                    records[name].append((t_arrive - env.message.stamp_s,
                                          t_done - env.message.stamp_s))
            subs.append(node.session.declare_subscriber(key, on_sample))
        end = node.subscriber(Topic.HEARTBEAT, node=HUB, callback=lambda _m: done.set())
        with AliveToken(node):
            done.wait(600.0)
            with lock:
                print(json.dumps(records), flush=True)
            sys.stdin.read()  # keep the token until the parent closes stdin or kills us
        end.close()
        for s in subs:
            undeclare(s)


def _start_receiver(port: int, cell: str, key_dir: str) -> subprocess.Popen[str]:
    code = ("from hri.evaluation.bench.transport import _receiver_main; "
            f"_receiver_main({port}, {cell!r}, {key_dir!r})")
    return subprocess.Popen([sys.executable, "-c", code], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, text=True,
                            env={**os.environ, "RUST_LOG": os.environ.get("RUST_LOG", "off")})


def _read_line(proc: subprocess.Popen[str], timeout_s: float) -> str:
    lines: queue.Queue[str] = queue.Queue()
    stdout = proc.stdout
    assert stdout is not None
    threading.Thread(target=lambda: lines.put(stdout.readline()), daemon=True).start()
    try:
        return lines.get(timeout=timeout_s)
    except queue.Empty:
        return ""


def _time_loss(port: int, cell: str, key_dir: str, hub: Any, watcher: Any, forged: bool,
               kills: list[float], hidden: list[bool]) -> None:
    """Start a receiver, SIGKILL it, time until ``watcher`` sees it go [ms].

    forged: another session holds a liveliness token on the receiver's key meanwhile; a raw
    token subscriber on the watcher's session (``hub``) then records whether the real token's
    end was hidden from it.
    """
    import zenoh

    from hri.transport.config import loopback_peer
    from hri.transport.keys import key_expr

    token_key = key_expr(cell, Topic.HEALTH, RECEIVER)
    child = _start_receiver(port, cell, key_dir)
    forger: Any = None
    held: list[Any] = []  # the forger's tokens and the subscribers, declared until the end
    gone = threading.Event()
    try:
        if not watcher.wait_until(RECEIVER, True, 30.0):
            return
        if forged:
            forger = zenoh.open(loopback_peer(port, cell).to_zenoh())
            held.append(forger.liveliness().declare_token(token_key))
            # A second token on the same link, declared after the forged one: once the hub
            # has it, it has the forged one too.
            sentinel = key_expr(cell, Topic.HEALTH, "bench-sentinel")
            arrived = threading.Event()
            held.append(hub.session.liveliness().declare_subscriber(
                sentinel, lambda s: arrived.set(), history=True))
            held.append(hub.session.liveliness().declare_subscriber(
                token_key, lambda s: gone.set() if s.kind == zenoh.SampleKind.DELETE else None,
                history=True))
            held.append(forger.liveliness().declare_token(sentinel))
            arrived.wait(10.0)
        t_kill = time.monotonic()
        child.send_signal(signal.SIGKILL)
        if watcher.wait_until(RECEIVER, False, 30.0):
            kills.append((time.monotonic() - t_kill) * 1e3)
        if forged:
            hidden.append(not gone.wait(1.0))
    finally:
        child.kill()
        child.wait(30.0)
        for entity in held:
            entity.undeclare()
        if forger is not None:
            forger.close()


def run(args: argparse.Namespace) -> dict[str, Any]:
    """Run the benchmark; returns the JSON-ready result."""
    import tempfile
    from pathlib import Path

    from hri.transport.config import free_port, loopback_hub, loopback_peer
    from hri.transport.health import HealthWatcher
    from hri.transport.keyfiles import load_or_create
    from hri.transport.session import Node, TransportError

    rng = np.random.default_rng(0)
    messages = sample_messages(rng, args.voxel)
    result: dict[str, Any] = {"codec": codec_cost(messages), "auth": auth_cost(messages)}
    cell = "bench"
    port = free_port()
    period = 1.0 / args.rate_hz
    per_type: dict[str, Any] = {}
    kill_ms: list[float] = []
    forged_ms: list[float] = []
    hidden: list[bool] = []
    with tempfile.TemporaryDirectory(prefix="hri-bench-keys-") as tmp:
        key_dir = str(Path(tmp) / "keys")
        keys = load_or_create(cell, Path(key_dir))
        with Node(loopback_hub(port, cell), HUB, keys=keys) as hub, \
                HealthWatcher(hub) as watcher:
            senders = {role: Node(loopback_peer(port, cell), role, keys=keys)
                       for role in ("perception", "safety", "controller")}
            try:
                pubs = {name: senders[_ROLE_OF[name]].publisher(topic)
                        for name, topic in TOPICS.items()}
                end = hub.publisher(Topic.HEARTBEAT)
                child = _start_receiver(port, cell, key_dir)
                try:
                    if not watcher.wait_until(RECEIVER, True, 30.0):
                        raise TransportError("the receiver process did not come up within 30 s")
                    for name, pub in pubs.items():
                        if not pub.wait_matched(10.0):
                            raise TransportError(f"no subscriber matched {name} within 10 s")
                    next_t = time.monotonic()
                    for _ in range(args.count):
                        for name, pub in pubs.items():
                            # As a producer does: stamp, build, publish (encode, sign inside).
                            pub.publish(dataclasses.replace(messages[name],
                                                            stamp_s=time.monotonic()))
                        next_t += period
                        time.sleep(max(0.0, next_t - time.monotonic()))
                    end.wait_matched(10.0)
                    end.publish(Heartbeat(node=HUB, stamp_s=time.monotonic()))
                    line = _read_line(child, 60.0)
                    if not line:
                        raise TransportError("the receiver process sent no results within 60 s")
                    records: dict[str, list[list[float]]] = json.loads(line)
                    for name in TOPICS:
                        arr = np.asarray(records[name], dtype=np.float64).reshape(-1, 2)
                        per_type[name] = {
                            "bytes": result["auth"][name]["bytes"],
                            "received": int(arr.shape[0]), "sent": args.count,
                            "hop_us": summarize(arr[:, 0], 1e6),
                            "latency_us": summarize(arr[:, 1], 1e6),
                        }
                    t_kill = time.monotonic()
                    child.send_signal(signal.SIGKILL)
                    if watcher.wait_until(RECEIVER, False, 30.0):
                        kill_ms.append((time.monotonic() - t_kill) * 1e3)
                finally:
                    child.kill()
                    child.wait(30.0)
            finally:
                for node in senders.values():
                    node.close()
            for i in range(max(0, 2 * args.kills - 1)):
                forged = i % 2 == 0
                _time_loss(port, cell, key_dir, hub, watcher, forged,
                           forged_ms if forged else kill_ms, hidden)
    skel = per_type["skeleton_set"]["latency_us"]
    result.update({
        "latency_us": {"p50": skel["p50"], "p99": skel["p99"]},
        "latency_what": "skeleton_set: sender stamp before build+encode+sign -> receiver after "
                        "verify+decode+validation; two processes, zenoh peers on 127.0.0.1",
        "per_message": per_type,
        "liveliness_loss_ms": summarize(kill_ms),
        "liveliness_loss_forged_token_ms": summarize(forged_ms),
        "forged_token_hid_the_real_tokens_end": hidden,
        "rate_hz": args.rate_hz,
        "ok": all(v["received"] == v["sent"] for v in per_type.values()),
    })
    return result

