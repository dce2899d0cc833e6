"""The time-triggered loop: runs the controller's cycle every period on absolute deadlines.

The clock is injected (a `Clock`: `now()` and `sleep_until(t)`), so the same loop runs on a
simulated clock in tests and in the simulator, and on the monotonic clock live. Deadlines are
absolute (`next_tick += period`), so jitter in one cycle never shifts later ones; a cycle that
ends after its successor's deadline is an overrun: it is counted and the missed ticks are
skipped (the phase is kept), because a late command is worse than a skipped one.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

from hri.core.errors import ConfigError


class Clock(Protocol):
    """A source of time [s] that can wait for an absolute instant."""

    def now(self) -> float:
        """Return the current time [s]."""
        ...

    def sleep_until(self, t: float) -> None:
        """Return at (or just after) time t [s]; immediately if t is past."""
        ...


class MonotonicClock:
    """The real clock for live operation (`time.monotonic`)."""

    def now(self) -> float:
        """Return the current monotonic time [s]."""
        return time.monotonic()

    def sleep_until(self, t: float) -> None:
        """Sleep until monotonic time t [s]."""
        delay = t - time.monotonic()
        if delay > 0.0:
            time.sleep(delay)


class SimulatedClock:
    """A clock that only moves when told: `sleep_until` jumps, `advance` models compute time."""

    def __init__(self, start: float = 0.0) -> None:
        self._t = float(start)

    def now(self) -> float:
        """Return the current simulated time [s]."""
        return self._t

    def sleep_until(self, t: float) -> None:
        """Jump to t if it lies ahead."""
        if t > self._t:
            self._t = t

    def advance(self, dt: float) -> None:
        """Let dt [s] pass (e.g. the time a cycle's computation takes)."""
        if dt < 0.0:
            raise ConfigError(f"a clock cannot go back: advance({dt}); accepted: dt >= 0")
        self._t += dt


@dataclass(frozen=True)
class LoopStats:
    """What a run of the loop did.

    cycles: cycles executed; overruns: cycles that ended after the next deadline;
    skipped_ticks: deadlines dropped because of overruns; max_lateness: the worst start delay
    of a cycle after its deadline [s]; tick_times: the deadline of each executed cycle [s].
    """

    cycles: int
    overruns: int
    skipped_ticks: int
    max_lateness: float
    tick_times: tuple[float, ...]


# A cycle receives its index and its deadline [s]; it returns False to stop the loop.
CycleFn = Callable[[int, float], bool]


class TimeTriggeredLoop:
    """Calls a cycle function every `period` seconds of an injected clock.

    period: control period T [s]; clock: the time source; keep_ticks: whether to record every
    deadline in the stats (tests; off for long live runs).
    """

    def __init__(self, period: float, clock: Clock, keep_ticks: bool = True) -> None:
        if not (math.isfinite(period) and period > 0.0):
            raise ConfigError(f"control period must be positive and finite, got {period}")
        self.period = period
        self.clock = clock
        self.keep_ticks = keep_ticks

    def run(self, cycle: CycleFn, max_cycles: int) -> LoopStats:
        """Run up to max_cycles cycles (or until cycle returns False) and report."""
        if max_cycles < 0:
            raise ConfigError(f"max_cycles must be >= 0, got {max_cycles}")
        start = self.clock.now()
        k_tick = 0  # index of the next deadline: start + k_tick·period (no accumulated drift)
        cycles = overruns = skipped = 0
        max_late = 0.0
        ticks: list[float] = []
        while cycles < max_cycles:
            deadline = start + k_tick * self.period
            self.clock.sleep_until(deadline)
            max_late = max(max_late, self.clock.now() - deadline)
            if self.keep_ticks:
                ticks.append(deadline)
            go_on = cycle(cycles, deadline)
            cycles += 1
            k_tick += 1
            now = self.clock.now()
            next_deadline = start + k_tick * self.period
            if now > next_deadline:
                overruns += 1
                # Skip every deadline already past; resume on the original phase.
                missed = math.floor((now - next_deadline) / self.period) + 1
                skipped += missed
                k_tick += missed
            if not go_on:
                break
        return LoopStats(cycles=cycles, overruns=overruns, skipped_ticks=skipped,
                         max_lateness=max_late, tick_times=tuple(ticks))
