"""The cell's one time base, shared by every node of a cell on one host or several.

Cell time is ``time.monotonic() − origin`` [s]; play time adds the source's start
(`live.PlayClock`). The daemon owns the cell's clock: it hands its origin to the nodes it
starts (``HRI_PLAY_ORIGIN``: exact, one host has one monotonic clock) and publishes its cell
time as the heartbeat ``hri/<cell>/heartbeat/supervisor`` every ``ANNOUNCE_S``. A node started
alone (`hri node`, here or on another host) takes its origin from those heartbeats
(`join_cell_clock`): the smallest ``arrival − stamp`` seen, so it runs behind the cell clock
by the smallest one-way delay, never ahead of it (its stamps look older than they are, not
fresher). Every node then checks its clock against the heartbeats while it runs
(`ClockCheck`); beyond ``[clock].max_offset_s`` either way it stops, so its liveliness goes and
the controller brakes. A one-way stamp cannot tell a clock that runs ahead from a slow link:
both count against the limit. Across hosts the monotonic clocks must also run at one rate,
which NTP or PTP keeps them to (README, "Time base").
"""

from __future__ import annotations

import collections
import logging
import math
import threading
import time
from collections.abc import Callable

from hri.core.errors import HriError
from hri.core.messages import Heartbeat
from hri.transport.keys import Topic
from hri.transport.session import Node, TypedPublisher, TypedSubscriber

log = logging.getLogger("hri.pipeline.clock")

CLOCK_NODE = "supervisor"
"""The node whose heartbeats carry the cell time (the daemon's own zenoh node)."""
ANNOUNCE_S = 0.1
"""The daemon publishes the cell time this often [s]."""
WINDOW_S = 5.0
"""Heartbeats a check compares over [s]: the smallest delay among ~50 is the link's floor."""
JOIN_SAMPLES = 10
"""Heartbeats a joining node waits for (at least one) before it takes the cell's origin."""


class ClockError(HriError):
    """A node found no cell clock to join, or its clock left the cell's by too much."""


class ClockAnnouncer:
    """Publishes the cell time ``clock()`` as the daemon's heartbeat every ``period_s``.

    clock: cell time [s] (``time.monotonic() − origin`` for the daemon).
    """

    def __init__(self, node: Node, clock: Callable[[], float],
                 period_s: float = ANNOUNCE_S) -> None:
        self._pub: TypedPublisher[Heartbeat] = node.publisher(Topic.HEARTBEAT)
        self._node = node.name
        self._clock = clock
        self._period_s = period_s
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="cell-clock", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        next_at = time.monotonic()
        while not self._stop.is_set():
            self._pub.publish(Heartbeat(node=self._node, stamp_s=max(self._clock(), 0.0)))
            next_at += self._period_s
            self._stop.wait(max(next_at - time.monotonic(), 0.0))

    def close(self) -> None:
        """Stop announcing."""
        self._stop.set()
        self._thread.join(1.0)


class OffsetWindow:
    """The cell clock's lead over this node's clock, from one-way stamps (pure; see module doc).

    Each heartbeat gives ``stamp − arrival`` = lead − delay, with both in cell time; the
    largest over the last ``window_s`` is the lead less the smallest delay: a lower bound of
    the lead, and of how far this clock is behind (when positive) or ahead (when negative,
    with the link's delay floor counted in).
    """

    def __init__(self, window_s: float = WINDOW_S) -> None:
        self.window_s = window_s
        self._samples: collections.deque[tuple[float, float]] = collections.deque()

    def add(self, arrival_s: float, stamp_s: float) -> None:
        """Record one heartbeat: its arrival on this node's clock and its stamp [s]."""
        self._samples.append((arrival_s, stamp_s - arrival_s))
        while self._samples and arrival_s - self._samples[0][0] > self.window_s:
            self._samples.popleft()

    @property
    def count(self) -> int:
        """Heartbeats in the window."""
        return len(self._samples)

    def lead_s(self) -> float:
        """Return the cell clock's lead less the smallest delay [s] (NaN: no heartbeat)."""
        return max((e for _, e in self._samples), default=math.nan)


def describe_offset(lead_s: float, max_offset_s: float, *, judge_ahead: bool = True
                    ) -> str | None:
    """Say why a lead (`OffsetWindow.lead_s`) is beyond ``max_offset_s``, or None when not.

    A lead above the limit is certain (a delay only lowers it); one below ``-max_offset_s`` may
    be a few slow heartbeats, so it is judged only when ``judge_ahead`` (a full window).
    """
    if math.isnan(lead_s) or abs(lead_s) <= max_offset_s or (lead_s < 0 and not judge_ahead):
        return None
    if lead_s > 0:
        return (f"runs {lead_s:.3f} s behind the cell clock (beyond [clock].max_offset_s = "
                f"{max_offset_s:g} s)")
    return (f"runs {-lead_s:.3f} s ahead of the cell clock, or its heartbeats are delayed by "
            f"that much at least (beyond [clock].max_offset_s = {max_offset_s:g} s)")


def join_cell_clock(node: Node, timeout_s: float, *, samples: int = JOIN_SAMPLES) -> float:
    """Return the cell's origin on this process's monotonic clock, from the daemon's heartbeats.

    Waits for ``samples`` heartbeats (at least one within ``timeout_s``); the origin is the
    smallest ``arrival − stamp``, which puts this node behind the cell clock by the smallest
    one-way delay seen, never ahead. ``ClockError`` when no heartbeat came.
    """
    got: list[float] = []
    cond = threading.Condition()

    def on_beat(msg: Heartbeat) -> None:
        arrival = time.monotonic()
        with cond:
            got.append(arrival - msg.stamp_s)
            cond.notify_all()

    sub: TypedSubscriber[Heartbeat] = node.subscriber(Topic.HEARTBEAT, node=CLOCK_NODE,
                                                      callback=on_beat)
    try:
        with cond:
            if not cond.wait_for(lambda: bool(got), timeout_s):
                raise ClockError(
                    f"node {node.name!r} heard no cell clock within {timeout_s:g} s: no "
                    f"heartbeat on {node.key(Topic.HEARTBEAT, CLOCK_NODE)}; start the cell's "
                    "daemon first (`hri run --config CELL.toml`, whose [supervisor].nodes may "
                    "leave this node out: it owns the cell's hub and clock), or check "
                    "[transport]")
            cond.wait_for(lambda: len(got) >= samples, samples * ANNOUNCE_S * 2)
            origin = min(got)
    finally:
        sub.close()
    log.info("joined the cell clock", extra={"node": node.name, "heartbeats": len(got),
                                             "spread_s": round(max(got) - origin, 6)})
    return origin


class ClockCheck:
    """Compares this node's cell time with the daemon's heartbeats while the node runs.

    origin: this process's cell origin [s, monotonic]; on_fault: called once, from a zenoh
    thread, with the reason when the clocks part by more than ``max_offset_s`` (a node stops
    then). Heartbeats that do not come are not a fault here: liveliness and the controller's
    watchdog deal with missing peers.
    """

    def __init__(self, node: Node, origin: float, max_offset_s: float,
                 on_fault: Callable[[str], None], *, window_s: float = WINDOW_S,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.origin = origin
        self.max_offset_s = max_offset_s
        self.window = OffsetWindow(window_s)
        self.fault: str | None = None
        self._name = node.name
        self._clock = clock
        self._on_fault = on_fault
        self._lock = threading.Lock()
        self._sub: TypedSubscriber[Heartbeat] = node.subscriber(
            Topic.HEARTBEAT, node=CLOCK_NODE, callback=self._on_beat)

    def _on_beat(self, msg: Heartbeat) -> None:
        arrival = self._clock() - self.origin
        with self._lock:
            self.window.add(arrival, msg.stamp_s)
            if self.fault is not None:
                return
            why = describe_offset(self.window.lead_s(), self.max_offset_s,
                                  judge_ahead=self.window.count >= JOIN_SAMPLES)
            if why is None:
                return
            self.fault = f"node {self._name!r} {why}; stopping"
        log.error(self.fault, extra={"event": "clock_fault", "node": self._name})
        self._on_fault(self.fault)

    def lead_s(self) -> float:
        """Return the current `OffsetWindow.lead_s` [s] (NaN before the first heartbeat)."""
        with self._lock:
            return self.window.lead_s()

    def close(self) -> None:
        """Stop checking."""
        self._sub.close()


__all__ = ["ANNOUNCE_S", "CLOCK_NODE", "ClockAnnouncer", "ClockCheck", "ClockError",
           "OffsetWindow", "describe_offset", "join_cell_clock"]
