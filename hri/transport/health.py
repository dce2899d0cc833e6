"""Node health: signed heartbeats are evidence of life; a lost link or token, of death.

Each node holds an ``AliveToken``: a zenoh liveliness token under ``hri/<cell>/health/<node>``
plus a signed `Heartbeat` every ``HEARTBEAT_PERIOD_S`` (and a signed ``STOPPING`` one when it
closes). A token carries no MAC and zenoh merges tokens of one key from several sessions, so a
forged token would both fake life and hide the real token's end. A ``HealthWatcher``
therefore counts a node alive only from its signed heartbeats, and counts it gone as soon as

- the zenoh link to the session that signed them closes (a killed process: at once),
- its liveliness token vanishes (a client of a router, where access rules keep the token the
  node's own),
- it says ``STOPPING``, or
- no heartbeat came for ``timeout_s`` (a hung node; None: never, for lock-step replay).

A signed heartbeat from another publisher instance (a restarted node) revives a node at once.
The stream it went with revives it only ``REVIVE_SEQ`` numbers past the last heartbeat seen
before it went, once it has kept beating for ``REVIVE_HOLD_S``, while its token is declared;
a stream that said ``STOPPING`` never counts again. So the heartbeats a closing node queued
before its ``STOPPING`` never bring it back, whether the token's DELETE overtakes them or a
stalled link flushes them in one burst. In peer mode a heartbeat counts only when it came from
a session linked to ours: a signed frame replayed by another process is not life.
`HealthLedger` is these rules alone (evidence and time in, events out); `HealthWatcher` feeds
it from zenoh.
"""

from __future__ import annotations

import contextlib
import math
import threading
import time
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from types import TracebackType
from typing import Any, Literal

import zenoh

from hri.core.messages import Heartbeat, NodeState
from hri.transport.auth import Sender, session_id
from hri.transport.keys import Topic, key_expr, node_of_key
from hri.transport.session import Node, TypedPublisher, TypedSubscriber, undeclare

__all__ = ["HEARTBEAT_PERIOD_S", "HEARTBEAT_TIMEOUT_S", "REVIVE_SEQ", "AliveToken",
           "HealthEvent", "HealthLedger", "HealthWatcher", "Stream"]

HEARTBEAT_PERIOD_S = 0.05
"""A node signs a heartbeat this often [s]."""
HEARTBEAT_TIMEOUT_S = 1.0
"""A node with no heartbeat for this long [s] is gone: a hung process (a killed one is seen at
once by its link). Twenty periods, so a heavily loaded machine does not brake the arm for a
late heartbeat thread; a hung perception or safety node is braked for sooner by its stale
hitboxes (``[safety].max_perception_age_s``)."""
REVIVE_SEQ = 3
"""The stream a node went with counts again only this many numbers past its last heartbeat
seen before (frames in flight when a link closed are not life)."""
REVIVE_HOLD_S = HEARTBEAT_TIMEOUT_S
"""... and only once it has kept beating this long [s] (no longer gap) without ``STOPPING``:
a closing node's queue, flushed late, ends in its ``STOPPING`` within one burst. As long as
the silence that times a node out, for the same reason (a loaded machine runs late)."""
_RETIRED = 16
"""Streams remembered per node as finished (``STOPPING``) or superseded (a restart)."""

Cause = Literal["heartbeat", "stopping", "token_gone", "link_closed", "timeout"]


@dataclass(frozen=True)
class HealthEvent:
    """A node appeared (``alive``) or went, seen at ``t_s`` on the watcher's clock, and why."""

    node: str
    alive: bool
    t_s: float
    cause: Cause = "heartbeat"


class AliveToken:
    """A node's liveliness token and its signed heartbeats (a context manager)."""

    def __init__(self, node: Node, *, period_s: float = HEARTBEAT_PERIOD_S,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.key = key_expr(node.cell, Topic.HEALTH, node.name)
        self._name = node.name
        self._clock = clock
        self._period_s = period_s
        self._pub: TypedPublisher[Heartbeat] = node.publisher(Topic.HEARTBEAT)
        self._token = node.session.liveliness().declare_token(self.key)
        self._stop = threading.Event()
        self._beat(NodeState.OK)
        self._thread = threading.Thread(target=self._run, name=f"heartbeat-{node.name}",
                                        daemon=True)
        self._thread.start()

    def _beat(self, state: NodeState) -> None:
        self._pub.publish(Heartbeat(node=self._name, stamp_s=max(self._clock(), 0.0),
                                    state=state))

    def _run(self) -> None:
        while not self._stop.wait(self._period_s):
            try:
                self._beat(NodeState.OK)
            except zenoh.ZError:  # the session closed under us: the node is going
                return

    def close(self) -> None:
        """Say ``STOPPING`` (signed) and withdraw the token: watchers see this node leave."""
        if self._stop.is_set():
            return
        self._stop.set()
        self._thread.join()
        with contextlib.suppress(zenoh.ZError):
            self._beat(NodeState.STOPPING)
        undeclare(self._token)

    def __enter__(self) -> AliveToken:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()


Stream = tuple[bytes, int]
"""One heartbeat stream: (the signing zenoh session, the publisher's source id); one per
``AliveToken``, so a restarted node (new session or new token) is a new stream."""


@dataclass
class _Dead:
    """The stream a node went with: its last number seen before, how it has beaten since."""

    stream: Stream
    seq: int
    since_s: float = math.nan
    """First heartbeat of its current run towards revival (NaN: none)."""
    last_s: float = -math.inf


@dataclass
class _Peer:
    alive: bool = False
    last_s: float = -math.inf
    stream: Stream = (b"", 0)
    seq: int = -1
    dead: _Dead | None = None
    token_withdrawn: bool = False
    """Its token's DELETE came and no PUT since: the stream it went with cannot revive."""
    retired: deque[Stream] = field(default_factory=lambda: deque(maxlen=_RETIRED))
    """Streams that said ``STOPPING`` or were superseded by a restart: never life again."""


class HealthLedger:
    """The watcher's state machine: evidence in, `HealthEvent` out; no zenoh, no clock.

    Each method takes the evidence and the watcher's time ``now_s`` [s] and returns the
    events it caused; `HealthWatcher` feeds it under its lock.
    """

    def __init__(self) -> None:
        self._peers: dict[str, _Peer] = {}

    def _go(self, name: str, cause: Cause, now_s: float) -> HealthEvent | None:
        peer = self._peers.get(name)
        if peer is None or not peer.alive:
            return None
        peer.alive = False
        peer.dead = _Dead(peer.stream, peer.seq)
        return HealthEvent(node=name, alive=False, t_s=now_s, cause=cause)

    def heartbeat(self, msg: Heartbeat, stream: Stream, now_s: float) -> HealthEvent | None:
        """Take a signed heartbeat of ``msg.node`` from ``stream``."""
        peer = self._peers.setdefault(msg.node, _Peer())
        if stream in peer.retired:
            return None  # whatever of a finished or superseded instance is still in flight
        if msg.state == NodeState.STOPPING:
            peer.retired.append(stream)
            if peer.alive and stream == peer.stream:  # not an older instance's farewell
                return self._go(msg.node, "stopping", now_s)
            return None
        revived = False
        if not peer.alive:
            dead = peer.dead
            if dead is not None and dead.stream == stream:
                if not self._revives(peer, dead, msg.seq, now_s):
                    return None
            elif dead is not None:
                peer.retired.append(dead.stream)  # a restart: the old stream is done
            peer.alive, peer.dead, revived = True, None, True
        peer.last_s = now_s
        peer.stream, peer.seq = stream, msg.seq
        if not revived:
            return None
        return HealthEvent(node=msg.node, alive=True, t_s=now_s, cause="heartbeat")

    @staticmethod
    def _revives(peer: _Peer, dead: _Dead, seq: int, now_s: float) -> bool:
        """Whether this heartbeat of the stream ``peer`` went with brings it back."""
        if peer.token_withdrawn or seq < dead.seq + REVIVE_SEQ:
            dead.since_s = math.nan  # the run towards revival starts (again) after these
            return False
        if math.isnan(dead.since_s) or now_s - dead.last_s > REVIVE_HOLD_S:
            dead.since_s = now_s
        dead.last_s = now_s
        return now_s - dead.since_s >= REVIVE_HOLD_S

    def token_gone(self, name: str, now_s: float) -> HealthEvent | None:
        """Take the withdrawal of the liveliness token of ``name``."""
        peer = self._peers.get(name)
        if peer is None:
            return None
        peer.token_withdrawn = True
        return self._go(name, "token_gone", now_s)

    def token_declared(self, name: str) -> None:
        """Take a (re)declaration of the token of ``name``: no life, but its stream may revive."""
        peer = self._peers.get(name)
        if peer is not None:
            peer.token_withdrawn = False

    def link_closed(self, session: bytes, now_s: float) -> list[HealthEvent]:
        """Take the closing of the zenoh link to ``session``."""
        names = [n for n, p in self._peers.items() if p.alive and p.stream[0] == session]
        return [e for n in names if (e := self._go(n, "link_closed", now_s)) is not None]

    def expire(self, now_s: float, timeout_s: float) -> list[HealthEvent]:
        """Mark the nodes with no heartbeat for more than ``timeout_s`` [s] gone."""
        names = [n for n, p in self._peers.items() if p.alive and now_s - p.last_s > timeout_s]
        return [e for n in names if (e := self._go(n, "timeout", now_s)) is not None]

    def alive(self) -> frozenset[str]:
        """Names of the nodes alive now."""
        return frozenset(n for n, p in self._peers.items() if p.alive)

    def token_withdrawn(self, name: str) -> bool:
        """Whether the token of ``name`` (a node heard from) was withdrawn, not declared since."""
        peer = self._peers.get(name)
        return peer is not None and peer.token_withdrawn


class HealthWatcher:
    """Follows the health of every node of the cell (see the module docstring).

    ``on_change`` runs on a zenoh thread (or the timeout checker's) and must be quick.
    """

    def __init__(self, node: Node, *, clock: Callable[[], float] = time.monotonic,
                 on_change: Callable[[HealthEvent], None] | None = None,
                 max_events: int = 1024, timeout_s: float | None = HEARTBEAT_TIMEOUT_S) -> None:
        self._clock = clock
        self._on_change = on_change
        self._timeout_s = timeout_s
        self._cond = threading.Condition()
        self._ledger = HealthLedger()
        self._events: deque[HealthEvent] = deque(maxlen=max_events)
        self._own = node.session_id
        self._peer_mode = node.config.mode == "peer"
        self._linked: set[bytes] = set()
        self.ignored = 0
        """Signed heartbeats not taken as life: from a session with no link to ours."""
        self._links = node.session.info.declare_transport_events_listener(
            self._on_transport, history=True)
        self._beats: TypedSubscriber[Heartbeat] = TypedSubscriber(
            node.session, key_expr(node.cell, Topic.HEARTBEAT, "*"), Topic.HEARTBEAT,
            verifier=node.verifier, sender_callback=self._on_heartbeat, queue_size=1)
        self._tokens = node.session.liveliness().declare_subscriber(
            key_expr(node.cell, Topic.HEALTH, "*"), self._on_token, history=True)
        self._closed = threading.Event()
        self._expiry: threading.Thread | None = None
        if timeout_s is not None:
            self._expiry = threading.Thread(target=self._expire_loop, name="health-timeout",
                                            daemon=True)
            self._expiry.start()

    # -- evidence ------------------------------------------------------------------------------
    def _record(self, events: Sequence[HealthEvent | None]) -> list[HealthEvent]:
        """Queue the events the ledger returned (lock held); those to pass to ``on_change``."""
        out = [e for e in events if e is not None]
        if out:
            self._events.extend(out)
            self._cond.notify_all()
        return out

    def _notify(self, events: list[HealthEvent]) -> None:
        if self._on_change is not None:
            for e in events:
                self._on_change(e)

    def _on_heartbeat(self, msg: Heartbeat, sender: Sender) -> None:
        with self._cond:
            if self._peer_mode and sender.session not in self._linked \
                    and sender.session != self._own:
                self.ignored += 1
                return
            events = self._record([self._ledger.heartbeat(
                msg, (sender.session, sender.source), self._clock())])
        self._notify(events)

    def _on_token(self, sample: zenoh.Sample) -> None:
        name = node_of_key(str(sample.key_expr))
        with self._cond:
            if sample.kind != zenoh.SampleKind.DELETE:
                # no evidence of life (anyone may declare a token), only a condition of revival
                self._ledger.token_declared(name)
                return
            events = self._record([self._ledger.token_gone(name, self._clock())])
        self._notify(events)

    def _on_transport(self, event: Any) -> None:
        zid = session_id(event.transport.zid)
        with self._cond:
            if event.kind == zenoh.SampleKind.PUT:
                self._linked.add(zid)
                return
            self._linked.discard(zid)
            events = self._record(self._ledger.link_closed(zid, self._clock()))
        self._notify(events)

    def _expire(self) -> list[HealthEvent]:
        """Mark nodes whose heartbeats stopped as gone (lock held)."""
        if self._timeout_s is None:
            return []
        return self._record(self._ledger.expire(self._clock(), self._timeout_s))

    def _expire_loop(self) -> None:
        assert self._timeout_s is not None
        while not self._closed.wait(min(self._timeout_s / 5.0, 0.05)):
            with self._cond:
                events = self._expire()
            self._notify(events)

    # -- queries -------------------------------------------------------------------------------
    def alive(self) -> frozenset[str]:
        """Names of the nodes alive now."""
        with self._cond:
            events = self._expire()
            names = self._ledger.alive()
        self._notify(events)
        return names

    def is_alive(self, name: str) -> bool:
        """Whether ``name`` is alive now."""
        return name in self.alive()

    def token_withdrawn(self, name: str) -> bool:
        """Whether this watcher has taken the DELETE of ``name``'s token (and no PUT since).

        No evidence of life either way; zenoh may deliver a token's DELETE after heartbeats
        sent later, so a test that restarts a node waits for this first.
        """
        with self._cond:
            return self._ledger.token_withdrawn(name)

    def wait_until(self, name: str, alive: bool, timeout_s: float) -> bool:
        """Wait until ``name`` is (or is no longer) alive; False when ``timeout_s`` passes."""
        deadline = time.monotonic() + timeout_s
        while True:
            if (name in self.alive()) == alive:
                return True
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return False
            with self._cond:
                self._cond.wait(min(remaining, 0.05))

    def next_event(self, timeout_s: float) -> HealthEvent | None:
        """Oldest unread event, waiting up to ``timeout_s``; None when none came."""
        with self._cond:
            if not self._events:
                self._cond.wait_for(lambda: bool(self._events), timeout_s)
            return self._events.popleft() if self._events else None

    def close(self) -> None:
        """Stop watching."""
        self._closed.set()
        if self._expiry is not None:
            self._expiry.join()
        self._beats.close()
        for entity in (self._tokens, self._links):
            undeclare(entity)

    def __enter__(self) -> HealthWatcher:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()
