"""Lock-step delivery over zenoh: wait until a subscriber has seen as many frames as were sent.

Replay runs every node in one thread, in a fixed order, and waits for each hop to deliver before
the next stage runs; results then depend on the recording alone, not on thread scheduling.
Waiting on the count of frames *received* (accepted or refused) rather than on a particular
message means a dropped or refused frame ends the wait as well.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from hri.transport.session import TypedSubscriber


def pull(sub: TypedSubscriber[Any], sent: int, timeout_s: float,
         handle: Callable[[Any], None]) -> bool:
    """Hand every queued message to ``handle`` until ``sent`` frames were received.

    Returns False when ``timeout_s`` [s] of wall time passed first (a frame was lost). It
    sleeps on the subscriber until a frame is queued or refused (no polling), and counts a
    frame only once it is in the queue or refused, so none is left behind for the next hop.
    """
    deadline = time.monotonic() + timeout_s
    while True:
        for msg in sub.drain():
            handle(msg)
        if sub.handled >= sent:
            for msg in sub.drain():
                handle(msg)
            return True
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            return False
        sub.wait_handled(sent, remaining)
