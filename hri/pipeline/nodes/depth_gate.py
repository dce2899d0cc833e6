"""The controller's depth gate: a cell with depth guards its unknown occupancy, brakes without it.

The safety node publishes one `Occupancy` per depth frame. The gate keeps the newest one that
has arrived (by stamp; older ones are dropped and counted) and says, each cycle, whether the
controller may use it: none yet (``no_depth``), older than the cell's
``max_perception_age_s`` (``depth_stale``: depth late or missing, e.g. the camera or the
perception node stopped), or marked invalid (``depth_invalid``) are perception faults that
brake, as for the skeletons. Otherwise its UNKNOWN capsules join the people's hitboxes.
"""

from __future__ import annotations

import collections
import math
from typing import Literal

from control.safety.hitboxes import HitboxArrays
from hri.core.errors import ConfigError
from hri.core.messages import HitboxSet, Occupancy

DepthFault = Literal["no_depth", "depth_stale", "depth_invalid"]
DEPTH_FAULTS: tuple[DepthFault, ...] = ("no_depth", "depth_stale", "depth_invalid")


class DepthGate:
    """The newest occupancy frame and whether it may be used at a time.

    max_age_s: older occupancy is a fault [s]; release_delay_s: a frame counts as arrived
    from ``stamp + release_delay_s`` on (lock-step replay's modelled latency, as for the
    hitboxes).
    """

    def __init__(self, max_age_s: float, release_delay_s: float = 0.0) -> None:
        if not max_age_s > 0.0:
            raise ConfigError(f"depth max_age_s is {max_age_s}; accepted: > 0")
        self.max_age_s = max_age_s
        self.release_delay_s = release_delay_s
        self.late_dropped = 0
        self._pending: collections.deque[Occupancy] = collections.deque(maxlen=64)
        self._current: Occupancy | None = None
        self._hitboxes = HitboxArrays.empty(0.0)

    def offer(self, msg: Occupancy) -> None:
        """Hand an occupancy frame in (it is used once it has arrived in modelled time)."""
        self._pending.append(msg)

    def release(self, now_s: float) -> None:
        """Take the frames that have arrived by now_s; the newest by stamp becomes current."""
        keep: collections.deque[Occupancy] = collections.deque(maxlen=self._pending.maxlen)
        for msg in self._pending:
            if msg.stamp_s + self.release_delay_s > now_s:
                keep.append(msg)
            elif self._current is None or msg.stamp_s > self._current.stamp_s:
                self._current = msg
                self._hitboxes = HitboxArrays.from_message(
                    HitboxSet(stamp_s=msg.stamp_s, hitboxes=msg.hitboxes))
            else:
                self.late_dropped += 1
        self._pending = keep

    @property
    def stamp_s(self) -> float:
        """Stamp [s] of the current frame (−inf before the first)."""
        return -math.inf if self._current is None else self._current.stamp_s

    def fault(self, now_s: float) -> DepthFault | None:
        """Return why the current frame may not be used at now_s [s], or None."""
        if self._current is None:
            return "no_depth"
        if not self._current.valid:
            return "depth_invalid"
        if now_s - self._current.stamp_s > self.max_age_s:
            return "depth_stale"
        return None

    @property
    def hitboxes(self) -> HitboxArrays:
        """The current frame's UNKNOWN capsules (stamped with it)."""
        return self._hitboxes
