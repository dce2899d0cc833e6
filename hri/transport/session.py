"""Typed publish/subscribe over zenoh: nodes publish messages and receive only valid, fresh ones.

A ``Node`` owns one zenoh session and signs as its role (its name) with the cell's keys. Its
publishers stamp every frame with the publisher's random ``source`` id and a sequence number and
seal it (`hri.transport.auth`); its subscribers check the seal first — the one role that may
send on the key, the MAC — then decode, check the message type against the topic and the order
per publisher, and hand the message over (callback or bounded queue). Every refused frame is
counted per reason and logged; nothing a peer sends can raise inside the zenoh callback thread.

``zenoh.open`` succeeds even when no peer is reachable, so connectivity is checked explicitly:
``Node.wait_for_peers`` and ``TypedPublisher.wait_matched`` wait with a deadline.
"""

from __future__ import annotations

import collections
import contextlib
import dataclasses
import logging
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import TracebackType
from typing import Any, Generic, Literal, TypeVar, overload

import numpy as np
import zenoh

from hri.core.errors import ConfigError, HriError
from hri.core.messages import (
    REJECT_REASONS,
    ArmState,
    Heartbeat,
    HitboxSet,
    Message,
    MessageError,
    RejectReason,
    SafetyMap,
    SkeletonSet,
    SpeedCommand,
    SpeedLimits,
)
from hri.transport.auth import (
    TRAILER_SIZE,
    CellKeys,
    KeySealer,
    Sender,
    Signer,
    Verifier,
    sender_role,
    session_id,
)
from hri.transport.codec import DEFAULT_MAX_BYTES, SequenceFilter, decode_envelope, encode
from hri.transport.config import (
    TOPIC_SENDER,
    NodeRole,
    TransportConfig,
    is_loopback,
    node_role,
)
from hri.transport.keys import (
    PER_NODE_TOPICS,
    TOPIC_TYPES,
    Topic,
    check_name,
    key_expr,
    node_of_key,
)

log = logging.getLogger("hri.transport")

M = TypeVar("M", bound=Message)

_LOG_FIRST = 10
_LOG_EVERY = 1000


def undeclare(entity: Any) -> None:
    """Undeclare a zenoh entity (publisher, subscriber, token, listener)."""
    # zenoh's stubs leave undeclare()/close() unannotated; calling through Any keeps mypy strict.
    entity.undeclare()


def watch_matching(publisher: zenoh.Publisher, matched: threading.Event) -> Any:
    """Keep matched set while publisher has a matching subscriber; returns the listener.

    Set at once when a subscriber already matches (the listener reports changes only).
    """
    def on_matching(status: zenoh.MatchingStatus) -> None:
        if status.matching:
            matched.set()
        else:
            matched.clear()

    listener = publisher.declare_matching_listener(on_matching)
    if publisher.matching_status.matching:  # type: ignore[attr-defined]
        matched.set()
    return listener


class TransportError(HriError):
    """The zenoh session could not be opened, or a peer was not reached before a deadline."""


# Safety data and commands must never wait behind a slow receiver (DROP), skip batching
# (express) and go first on a shared link (priority). Each priority has its own small transmit
# queue (2 batches of 64 KB, a frame waits at most 1 ms before it is dropped), so the large
# safety map gets a lower priority of its own: its fragments would otherwise fill the queue the
# hitboxes need and get them dropped (seen in `hri bench transport`).
_PRIORITY: dict[Topic, zenoh.Priority] = {
    Topic.COMMAND: zenoh.Priority.REAL_TIME,
    Topic.ARM_STATE: zenoh.Priority.REAL_TIME,
    Topic.HITBOXES: zenoh.Priority.INTERACTIVE_HIGH,
    Topic.SAFETY_MAP: zenoh.Priority.DATA_HIGH,
    Topic.SKELETONS: zenoh.Priority.INTERACTIVE_HIGH,
    Topic.DEPTH: zenoh.Priority.DATA_HIGH,
    Topic.OCCUPANCY: zenoh.Priority.INTERACTIVE_HIGH,
    Topic.SPEED_LIMITS: zenoh.Priority.INTERACTIVE_HIGH,
    Topic.HEARTBEAT: zenoh.Priority.DATA,
}


@dataclass(frozen=True)
class ReceiveStats:
    """Counters of one subscriber: frames seen, accepted, refused per reason, overflowed."""

    received: int
    accepted: int
    rejected: dict[RejectReason, int] = field(default_factory=dict)
    overflowed: int = 0
    """Accepted messages dropped unread because the queue was full (oldest first)."""

    @property
    def rejected_total(self) -> int:
        """Sum of refusals over every reason."""
        return sum(self.rejected.values())


class TypedPublisher(Generic[M]):
    """Publishes messages of one topic's type, sealed; assigns ``seq`` itself (0, 1, 2, …)."""

    def __init__(self, session: zenoh.Session, key: str, topic: Topic, source: int,
                 sealer: KeySealer) -> None:
        self.key = key
        self.topic = topic
        self.source = source
        self._sealer = sealer
        self._type = TOPIC_TYPES[topic]
        self._seq = 0
        self._matched = threading.Event()
        self._pub = session.declare_publisher(
            key, congestion_control=zenoh.CongestionControl.DROP,
            priority=_PRIORITY[topic], express=True)
        self._listener = watch_matching(self._pub, self._matched)

    @property
    def sent(self) -> int:
        """Number of messages published so far."""
        return self._seq

    def publish(self, msg: M) -> int:
        """Encode and send ``msg`` with the next sequence number; returns that number."""
        if type(msg) is not self._type:
            raise MessageError(f"topic {self.topic.name} carries {self._type.__name__}, got "
                               f"{type(msg).__name__}", "unexpected_type")
        seq = self._seq
        self._pub.put(self._sealer.seal(encode(msg, source=self.source, seq=seq)))
        self._seq += 1
        return seq

    def wait_matched(self, timeout_s: float) -> bool:
        """Wait until at least one subscriber matches the key; False after ``timeout_s``."""
        return self._matched.wait(timeout_s)

    def close(self) -> None:
        """Undeclare the publisher (subscribers see no more frames from it)."""
        undeclare(self._listener)
        undeclare(self._pub)


class TypedSubscriber(Generic[M]):
    """Receives one topic; keeps accepted messages in a bounded queue or passes them to a callback.

    The callback, when given, runs on a zenoh thread and must be quick; an exception it raises is
    logged and counted, never propagated into zenoh. ``sender_callback`` is the same with the
    `Sender` of each message (liveness judges the signing session). ``wake`` is set whenever
    a message is queued.
    """

    def __init__(self, session: zenoh.Session, key: str, topic: Topic, *, verifier: Verifier,
                 senders: Mapping[Topic, NodeRole] = TOPIC_SENDER,
                 callback: Callable[[M], None] | None = None,
                 sender_callback: Callable[[M, Sender], None] | None = None,
                 queue_size: int = 16, max_bytes: int = DEFAULT_MAX_BYTES,
                 clock: Callable[[], float] = time.monotonic,
                 wake: threading.Event | None = None) -> None:
        if queue_size < 1:
            raise ConfigError(f"queue_size is {queue_size}; it must be >= 1")
        if callback is not None and sender_callback is not None:
            raise ConfigError("give callback or sender_callback, not both")
        self.key = key
        self.topic = topic
        self._type = TOPIC_TYPES[topic]
        self._verifier = verifier
        self._senders = dict(senders)
        self._callback = callback
        self._sender_callback = sender_callback
        self._queued = callback is None and sender_callback is None
        self._max_bytes = max_bytes
        self._clock = clock
        self._wake = wake
        self._lock = threading.Lock()
        self._ready = threading.Condition(self._lock)
        self._queue: collections.deque[tuple[float, M]] = collections.deque(maxlen=queue_size)
        self._filters: dict[str, SequenceFilter] = {}
        self._received = 0
        self._handled = 0
        """Frames fully dealt with: queued (or handed to the callback) or refused."""
        self._accepted = 0
        self._overflowed = 0
        self._callback_errors = 0
        self._rejected: dict[RejectReason, int] = dict.fromkeys(REJECT_REASONS, 0)
        self._sub = session.declare_subscriber(key, self._on_sample)

    def _reject(self, reason: RejectReason, text: str, key: str) -> None:
        with self._lock:
            self._rejected[reason] += 1
            n = self._rejected[reason]
            self._handled += 1
            self._ready.notify_all()
        if n <= _LOG_FIRST or n % _LOG_EVERY == 0:
            log.warning("refused frame on %s (%s, %d so far): %s", key, reason, n, text)

    def _on_sample(self, sample: zenoh.Sample) -> None:
        key = str(sample.key_expr)
        with self._lock:
            self._received += 1
        data = sample.payload.to_bytes()
        if len(data) > self._max_bytes + TRAILER_SIZE:  # before hashing it
            self._reject("oversized", f"frame of {len(data)} bytes exceeds the limit of "
                         f"{self._max_bytes} bytes", key)
            return
        try:
            frame, sender = self._verifier.open(data, key,
                                                sender_role(self.topic, key, self._senders))
            env = decode_envelope(frame, max_bytes=self._max_bytes)
        except MessageError as exc:
            self._reject(exc.reason, str(exc), key)
            return
        msg = env.message
        if type(msg) is not self._type:
            self._reject("unexpected_type", f"topic {self.topic.name} carries "
                         f"{self._type.__name__}, got {type(msg).__name__}", key)
            return
        if isinstance(msg, Heartbeat) and msg.node != node_of_key(key):
            self._reject("wrong_sender", f"heartbeat of node {msg.node!r} on {key}", key)
            return
        with self._lock:
            verdict = self._filters.setdefault(key, SequenceFilter()).check(env.source, msg.seq)
        if verdict is not None:
            self._reject(verdict, f"seq {msg.seq} from source {env.source:#x}", key)
            return
        typed: M = msg  # type: ignore[assignment]  # checked against the topic's type above
        with self._lock:
            self._accepted += 1
            if self._queued:
                if len(self._queue) == self._queue.maxlen:
                    self._overflowed += 1
                self._queue.append((self._clock(), typed))
                self._handled += 1
                self._ready.notify_all()
                if self._wake is not None:
                    self._wake.set()
        if not self._queued:
            try:
                if self._sender_callback is not None:
                    self._sender_callback(typed, dataclasses.replace(sender, source=env.source))
                elif self._callback is not None:
                    self._callback(typed)
            except Exception:  # a consumer bug must not kill zenoh's thread; it is reported
                self._callback_errors += 1
                log.exception("subscriber callback for %s failed", key)
            finally:
                with self._lock:
                    self._handled += 1
                    self._ready.notify_all()

    def recv(self, timeout_s: float) -> M | None:
        """Oldest queued message, waiting up to ``timeout_s``; None when none arrived."""
        return self.recv_stamped(timeout_s)[1]

    def recv_stamped(self, timeout_s: float) -> tuple[float, M | None]:
        """Like ``recv``, plus the receive time on the subscriber's clock (NaN when none)."""
        with self._ready:
            if not self._queue:
                self._ready.wait_for(lambda: bool(self._queue), timeout=timeout_s)
            if not self._queue:
                return float("nan"), None
            t, msg = self._queue.popleft()
            return t, msg

    @property
    def handled(self) -> int:
        """Frames received and fully dealt with (queued, or refused, or the callback returned)."""
        with self._lock:
            return self._handled

    def wait_handled(self, count: int, timeout_s: float) -> bool:
        """Wait until a message is queued or ``count`` frames were handled; False on timeout.

        Frames are counted once queued or refused, so a waiter that sees the count reached
        finds every one of them in the queue (``received`` counts a frame on arrival, before
        it is decoded).
        """
        with self._ready:
            return self._ready.wait_for(
                lambda: bool(self._queue) or self._handled >= count, timeout=timeout_s)

    def try_recv(self) -> M | None:
        """Oldest queued message, or None at once."""
        return self.recv(0.0)

    def drain(self) -> list[M]:
        """Every queued message, oldest first (the queue is left empty)."""
        with self._lock:
            out = [m for _, m in self._queue]
            self._queue.clear()
        return out

    def stats(self) -> ReceiveStats:
        """Snapshot of the counters (refusals only for reasons that occurred)."""
        with self._lock:
            return ReceiveStats(
                received=self._received, accepted=self._accepted,
                rejected={r: n for r, n in self._rejected.items() if n},
                overflowed=self._overflowed)

    @property
    def callback_errors(self) -> int:
        """How many times the consumer's callback raised."""
        return self._callback_errors

    def close(self) -> None:
        """Undeclare the subscriber; queued messages stay readable."""
        undeclare(self._sub)


def node_config(config: TransportConfig, keys: CellKeys, name: str) -> TransportConfig:
    """``config`` as node ``name`` opens it: a client or router presents its own credentials.

    A router listening off loopback must check its users (a dictionary, or mutual TLS).
    """
    role = node_role(name)
    if config.mode != "peer" and config.credentials is None and config.connect:
        config = dataclasses.replace(config, credentials=keys.zenoh_credentials(role))
    exposed = [e for e in config.listen if not is_loopback(e)]
    mutual = config.tls is not None and config.tls.mutual
    if exposed and config.dictionary_file is None and not mutual:
        raise ConfigError(
            f"[transport].listen has {exposed[0]!r}, off loopback, but no users to check: "
            "accepted: the dictionary `hri run` writes from the cell's keys, "
            "[transport.auth].dictionary_file, or [transport.tls].mutual = true")
    return config


class Node:
    """One process's (or thread's) membership of the cell: a zenoh session plus its endpoints.

    ``name`` is the node's role (`NodeRole`): it signs with that role's key from ``keys`` and
    may publish only that role's topics. Use as a context manager; ``close`` undeclares
    everything and closes the session.
    """

    def __init__(self, config: TransportConfig, name: str, *, keys: CellKeys,
                 rng: np.random.Generator | None = None) -> None:
        self.name = check_name("node", name)
        self.role = node_role(name)
        if keys.cell != config.cell:
            raise ConfigError(f"node {name!r} joins cell {config.cell!r} with the keys of cell "
                              f"{keys.cell!r}")
        keys.key(self.role)  # its own key, before anything is opened
        config = node_config(config, keys, name)
        self.config = config
        self.cell = config.cell
        self._rng = rng if rng is not None else np.random.default_rng()
        try:
            self.session = zenoh.open(config.to_zenoh())
        except zenoh.ZError as exc:
            raise TransportError(f"node {name!r} could not open its zenoh session "
                                 f"(connect {list(config.connect)}, listen "
                                 f"{list(config.listen)}): {exc}") from None
        self.session_id = session_id(self.session.info.zid())
        self.signer = Signer(keys, self.role, self.session_id)
        self.verifier = Verifier(keys)
        self._closables: list[TypedPublisher[Any] | TypedSubscriber[Any]] = []

    def key(self, topic: Topic, node: str | None = None) -> str:
        """Key of ``topic`` in this node's cell (per-node topics default to this node)."""
        if topic in PER_NODE_TOPICS and node is None:
            node = self.name
        return key_expr(self.cell, topic, node)

    @overload
    def publisher(self, topic: Literal[Topic.SKELETONS]) -> TypedPublisher[SkeletonSet]: ...
    @overload
    def publisher(self, topic: Literal[Topic.HITBOXES]) -> TypedPublisher[HitboxSet]: ...
    @overload
    def publisher(self, topic: Literal[Topic.SAFETY_MAP]) -> TypedPublisher[SafetyMap]: ...
    @overload
    def publisher(self, topic: Literal[Topic.SPEED_LIMITS]) -> TypedPublisher[SpeedLimits]: ...
    @overload
    def publisher(self, topic: Literal[Topic.COMMAND]) -> TypedPublisher[SpeedCommand]: ...
    @overload
    def publisher(self, topic: Literal[Topic.ARM_STATE]) -> TypedPublisher[ArmState]: ...
    @overload
    def publisher(self, topic: Literal[Topic.HEARTBEAT]) -> TypedPublisher[Heartbeat]: ...
    @overload
    def publisher(self, topic: Topic) -> TypedPublisher[Any]: ...
    def publisher(self, topic: Topic) -> TypedPublisher[Any]:
        """Declare a publisher for ``topic`` with a fresh random source id (own role's only)."""
        if topic is Topic.HEALTH:
            raise ConfigError("HEALTH carries liveliness tokens; use hri.transport.health")
        key = self.key(topic)
        allowed = sender_role(topic, key, self.config.senders())
        if allowed is not self.role:
            raise ConfigError(
                f"node {self.name!r} may not publish {topic.name}: receivers accept it only "
                f"from {allowed.value if allowed is not None else 'no role'!r}")
        source = int(self._rng.integers(1, 2**63, dtype=np.int64))
        pub: TypedPublisher[Any] = TypedPublisher(self.session, key, topic, source,
                                                  self.signer.for_key(key))
        self._closables.append(pub)
        return pub

    @overload
    def subscriber(self, topic: Literal[Topic.SKELETONS], *, node: str | None = None,
                   callback: Callable[[SkeletonSet], None] | None = None, queue_size: int = 16,
                   max_bytes: int = DEFAULT_MAX_BYTES,
                   wake: threading.Event | None = None) -> TypedSubscriber[SkeletonSet]: ...
    @overload
    def subscriber(self, topic: Literal[Topic.HITBOXES], *, node: str | None = None,
                   callback: Callable[[HitboxSet], None] | None = None, queue_size: int = 16,
                   max_bytes: int = DEFAULT_MAX_BYTES,
                   wake: threading.Event | None = None) -> TypedSubscriber[HitboxSet]: ...
    @overload
    def subscriber(self, topic: Literal[Topic.SAFETY_MAP], *, node: str | None = None,
                   callback: Callable[[SafetyMap], None] | None = None, queue_size: int = 16,
                   max_bytes: int = DEFAULT_MAX_BYTES,
                   wake: threading.Event | None = None) -> TypedSubscriber[SafetyMap]: ...
    @overload
    def subscriber(self, topic: Literal[Topic.SPEED_LIMITS], *, node: str | None = None,
                   callback: Callable[[SpeedLimits], None] | None = None, queue_size: int = 16,
                   max_bytes: int = DEFAULT_MAX_BYTES,
                   wake: threading.Event | None = None) -> TypedSubscriber[SpeedLimits]: ...
    @overload
    def subscriber(self, topic: Literal[Topic.COMMAND], *, node: str | None = None,
                   callback: Callable[[SpeedCommand], None] | None = None, queue_size: int = 16,
                   max_bytes: int = DEFAULT_MAX_BYTES,
                   wake: threading.Event | None = None) -> TypedSubscriber[SpeedCommand]: ...
    @overload
    def subscriber(self, topic: Literal[Topic.ARM_STATE], *, node: str | None = None,
                   callback: Callable[[ArmState], None] | None = None, queue_size: int = 16,
                   max_bytes: int = DEFAULT_MAX_BYTES,
                   wake: threading.Event | None = None) -> TypedSubscriber[ArmState]: ...
    @overload
    def subscriber(self, topic: Literal[Topic.HEARTBEAT], *, node: str | None = None,
                   callback: Callable[[Heartbeat], None] | None = None, queue_size: int = 16,
                   max_bytes: int = DEFAULT_MAX_BYTES,
                   wake: threading.Event | None = None) -> TypedSubscriber[Heartbeat]: ...
    @overload
    def subscriber(self, topic: Topic, *, node: str | None = None,
                   callback: Callable[[Any], None] | None = None, queue_size: int = 16,
                   max_bytes: int = DEFAULT_MAX_BYTES,
                   wake: threading.Event | None = None) -> TypedSubscriber[Any]: ...
    def subscriber(self, topic: Topic, *, node: str | None = None,
                   callback: Callable[[Any], None] | None = None, queue_size: int = 16,
                   max_bytes: int = DEFAULT_MAX_BYTES,
                   wake: threading.Event | None = None) -> TypedSubscriber[Any]:
        """Subscribe to ``topic``; for per-node topics ``node`` defaults to ``"*"`` (all).

        wake: set whenever a message is queued (one event shared by several subscribers lets
        a node wait for whichever topic comes first).
        """
        if topic is Topic.HEALTH:
            raise ConfigError("HEALTH carries liveliness tokens; use hri.transport.health")
        if topic in PER_NODE_TOPICS and node is None:
            node = "*"
        key = key_expr(self.cell, topic, node)
        senders = self.config.senders()
        if node != "*":
            sender = sender_role(topic, key, senders)
            if sender is None:
                raise ConfigError(f"no node may publish {key}: {node!r} is not a role")
            self.verifier.require(sender)  # the key to check it, before any frame comes
        sub: TypedSubscriber[Any] = TypedSubscriber(
            self.session, key, topic, verifier=self.verifier, senders=senders,
            callback=callback, queue_size=queue_size, max_bytes=max_bytes, wake=wake)
        self._closables.append(sub)
        return sub

    def peers(self) -> int:
        """Count the zenoh peers and routers this session is connected to now."""
        info = self.session.info
        return len(info.peers_zid()) + len(info.routers_zid())

    def wait_for_peers(self, count: int = 1, timeout_s: float = 5.0,
                       clock: Callable[[], float] = time.monotonic) -> None:
        """Wait until connected to at least ``count`` peers/routers, else ``TransportError``."""
        deadline = clock() + timeout_s
        done = threading.Event()
        listener = self.session.info.declare_transport_events_listener(
            lambda _event: done.set())
        try:
            while self.peers() < count:
                remaining = deadline - clock()
                if remaining <= 0:
                    raise TransportError(
                        f"node {self.name!r} reached {self.peers()} of {count} peers within "
                        f"{timeout_s} s (connect {list(self.config.connect)}); is the hub or "
                        "router running and are the endpoints right?")
                done.wait(min(remaining, 0.1))
                done.clear()
        finally:
            undeclare(listener)

    def close(self) -> None:
        """Undeclare publishers and subscribers, then close the session."""
        for c in reversed(self._closables):
            with contextlib.suppress(zenoh.ZError):  # already gone with its session
                c.close()
        self._closables.clear()
        if not self.session.is_closed():
            session: Any = self.session
            session.close()

    def __enter__(self) -> Node:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()
