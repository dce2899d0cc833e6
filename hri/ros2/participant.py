"""One ROS 2 node on rmw_zenoh, without ROS: a zenoh session that joins a ROS 2 graph.

It announces itself as rmw_zenoh does (a node liveliness token, one token per publisher and
subscription; `hri.ros2.graph`), so ``ros2 node list`` and ``ros2 topic list`` show it, and
publishes CDR (`hri.ros2.cdr`) with rmw_zenoh's attachment. Received samples are checked
before anything uses them: attachment, CDR, and the per-publisher sequence; refusals are
counted per reason and logged (rate-limited), never raised into zenoh's thread.

The session is its own, apart from the cell's: nothing a ROS peer sends reaches the cell's
keys through it.
"""

from __future__ import annotations

import contextlib
import logging
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import TracebackType
from typing import Any, Literal, get_args

import numpy as np
import zenoh

from hri.core.errors import InputDataError
from hri.ros2 import cdr
from hri.ros2.graph import (
    Attachment,
    AttachmentError,
    Qos,
    check_namespace,
    check_node_name,
    entity_token,
    node_token,
    topic_key,
)
from hri.ros2.idl import get_type, type_hash
from hri.transport.codec import SequenceFilter
from hri.transport.config import TransportConfig
from hri.transport.session import TransportError, undeclare, watch_matching

log = logging.getLogger("hri.ros2")

RosReject = Literal["no_attachment", "bad_attachment", "bad_cdr", "out_of_order", "replayed"]
ROS_REJECT_REASONS: tuple[RosReject, ...] = get_args(RosReject)
_LOG_FIRST = 10
_LOG_EVERY = 1000
NODE_ID = 0
"""The participant holds one node; rmw_zenoh numbers a context's entities from 0."""


@dataclass
class RosReceiveStats:
    """Counters of one subscription: samples seen, accepted, refused per reason."""

    received: int = 0
    accepted: int = 0
    rejected: dict[str, int] = field(default_factory=dict)
    callback_errors: int = 0


class RosPublisher:
    """Publishes one topic: CDR payload, rmw_zenoh attachment, a liveliness token while open."""

    def __init__(self, session: zenoh.Session, key: str, token: str, type_name: str,
                 qos: Qos, gid: bytes, wall_ns: Callable[[], int]) -> None:
        self.key = key
        self.token_key = token
        self.type_name = type_name
        self._gid = gid
        self._wall_ns = wall_ns
        self._seq = 0
        self._lock = threading.Lock()
        self._matched = threading.Event()
        reliability = (zenoh.Reliability.RELIABLE if qos.reliability == "reliable"
                       else zenoh.Reliability.BEST_EFFORT)
        # keep-last: never block the bridge behind a slow ROS subscriber
        self._pub = session.declare_publisher(
            key, congestion_control=zenoh.CongestionControl.DROP, reliability=reliability)
        self._listener = watch_matching(self._pub, self._matched)
        self._token = session.liveliness().declare_token(token)

    @property
    def sent(self) -> int:
        """Messages published so far."""
        return self._seq

    def publish(self, value: Mapping[str, Any]) -> int:
        """Encode and send ``value``; returns its sequence number."""
        payload = cdr.encode(self.type_name, value)
        with self._lock:
            seq = self._seq
            self._seq += 1
        att = Attachment(seq, self._wall_ns(), self._gid).encode()
        self._pub.put(payload, attachment=att)
        return seq

    def wait_matched(self, timeout_s: float) -> bool:
        """Wait until a subscriber matches the key; False after ``timeout_s``."""
        return self._matched.wait(timeout_s)

    def close(self) -> None:
        """Withdraw the token and undeclare the publisher."""
        undeclare(self._token)
        undeclare(self._listener)
        undeclare(self._pub)


class RosSubscriber:
    """Receives one topic; ``callback(value, attachment)`` runs on zenoh's thread, quickly."""

    def __init__(self, session: zenoh.Session, key: str, token: str, type_name: str,
                 callback: Callable[[dict[str, Any], Attachment], None]) -> None:
        self.key = key
        self.token_key = token
        self.type_name = type_name
        self._callback = callback
        self._lock = threading.Lock()
        self._done = threading.Condition(self._lock)
        self._handled = 0
        self._stats = RosReceiveStats(rejected=dict.fromkeys(ROS_REJECT_REASONS, 0))
        self._filter = SequenceFilter()
        self._sub = session.declare_subscriber(key, self._on_sample)
        self._token = session.liveliness().declare_token(token)

    def _reject(self, reason: RosReject, text: str) -> None:
        with self._lock:
            self._stats.rejected[reason] += 1
            n = self._stats.rejected[reason]
            self._handled += 1
            self._done.notify_all()
        if n <= _LOG_FIRST or n % _LOG_EVERY == 0:
            log.warning("refused ROS sample on %s (%s, %d so far): %s", self.key, reason, n,
                        text)

    def _on_sample(self, sample: zenoh.Sample) -> None:
        with self._lock:
            self._stats.received += 1
        if sample.attachment is None:
            self._reject("no_attachment", "rmw_zenoh attaches sequence, time and GID")
            return
        try:
            att = Attachment.decode(sample.attachment.to_bytes())
        except AttachmentError as exc:
            self._reject("bad_attachment", str(exc))
            return
        try:
            value = cdr.decode(self.type_name, sample.payload.to_bytes())
        except InputDataError as exc:
            self._reject("bad_cdr", str(exc))
            return
        with self._lock:
            verdict = self._filter.check(int.from_bytes(att.gid, "little"), att.seq)
        if verdict is not None:
            self._reject("replayed" if verdict == "replayed" else "out_of_order",
                         f"seq {att.seq} from GID {att.gid.hex()}")
            return
        with self._lock:
            self._stats.accepted += 1
        try:
            self._callback(value, att)
        except Exception:  # a consumer bug must not kill zenoh's thread; it is reported
            with self._lock:
                self._stats.callback_errors += 1
            log.exception("ROS subscription callback for %s failed", self.key)
        finally:
            with self._lock:
                self._handled += 1
                self._done.notify_all()

    def wait_handled(self, count: int, timeout_s: float) -> bool:
        """Wait until ``count`` samples were refused or handed to the callback (and it returned)."""
        with self._done:
            return self._done.wait_for(lambda: self._handled >= count, timeout_s)

    def stats(self) -> RosReceiveStats:
        """Snapshot the counters (refusals only for reasons that occurred)."""
        with self._lock:
            s = self._stats
            return RosReceiveStats(s.received, s.accepted,
                                   {r: n for r, n in s.rejected.items() if n},
                                   s.callback_errors)

    def close(self) -> None:
        """Withdraw the token and undeclare the subscriber."""
        undeclare(self._token)
        undeclare(self._sub)


class RosParticipant:
    """A ROS 2 node ``namespace/node_name`` in domain ``domain_id``, on its own zenoh session.

    transport: how that session joins the ROS graph (normally a peer connected to the
    rmw_zenoh router, ``tcp/127.0.0.1:7447``); wall_ns: the source clock of attachments [ns
    since the UNIX epoch]. Use as a context manager.
    """

    def __init__(self, transport: TransportConfig, *, domain_id: int, namespace: str,
                 node_name: str, rng: np.random.Generator | None = None,
                 wall_ns: Callable[[], int] = time.time_ns) -> None:
        self.domain_id = domain_id
        self.namespace = check_namespace(namespace)
        self.node_name = check_node_name(node_name)
        self._rng = rng if rng is not None else np.random.default_rng()
        self._wall_ns = wall_ns
        try:
            self.session = zenoh.open(transport.to_zenoh())
        except zenoh.ZError as exc:
            raise TransportError(f"ROS 2 node {node_name!r} could not open its zenoh session "
                                 f"(connect {list(transport.connect)}): {exc}") from None
        self.session_id = str(self.session.info.zid())
        self._next_entity = NODE_ID + 1
        self._entities: list[RosPublisher | RosSubscriber] = []
        self.node_token_key = node_token(domain_id, self.session_id, NODE_ID, namespace,
                                         node_name)
        self._node_token = self.session.liveliness().declare_token(self.node_token_key)

    def _keys(self, kind: Literal["MP", "MS"], topic: str, type_name: str,
              qos: Qos) -> tuple[str, str]:
        dds, digest = get_type(type_name).dds_name, type_hash(type_name)
        token = entity_token(kind, self.domain_id, self.session_id, NODE_ID,
                             self._next_entity, self.namespace, self.node_name, topic, dds,
                             digest, qos)
        self._next_entity += 1
        return topic_key(self.domain_id, topic, dds, digest), token

    def publisher(self, topic: str, type_name: str, qos: Qos) -> RosPublisher:
        """Declare a publisher of ``type_name`` on the absolute ``topic``."""
        key, token = self._keys("MP", topic, type_name, qos)
        pub = RosPublisher(self.session, key, token, type_name, qos,
                           self._rng.bytes(16), self._wall_ns)
        self._entities.append(pub)
        return pub

    def subscriber(self, topic: str, type_name: str, qos: Qos,
                   callback: Callable[[dict[str, Any], Attachment], None]) -> RosSubscriber:
        """Subscribe to ``topic`` (only publishers of the identical type definition match)."""
        key, token = self._keys("MS", topic, type_name, qos)
        sub = RosSubscriber(self.session, key, token, type_name, callback)
        self._entities.append(sub)
        return sub

    def remove(self, entity: RosPublisher | RosSubscriber) -> None:
        """Close one publisher or subscription (its token goes: the graph forgets it)."""
        entity.close()
        self._entities.remove(entity)

    def close(self) -> None:
        """Close every entity, the node token, then the session."""
        for e in reversed(self._entities):
            with contextlib.suppress(zenoh.ZError):  # already gone with its session
                e.close()
        self._entities.clear()
        undeclare(self._node_token)
        if not self.session.is_closed():
            session: Any = self.session
            session.close()

    def __enter__(self) -> RosParticipant:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()


__all__ = ["ROS_REJECT_REASONS", "RosParticipant", "RosPublisher", "RosReceiveStats",
           "RosSubscriber"]
