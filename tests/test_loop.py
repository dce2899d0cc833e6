from __future__ import annotations

import numpy as np
import pytest

from control.motion.loop import SimulatedClock, TimeTriggeredLoop
from hri.core.errors import ConfigError


def test_deadlines_are_absolute_despite_jitter() -> None:
    clock = SimulatedClock(start=5.0)
    rng = np.random.default_rng(0)
    period = 0.001
    starts: list[float] = []

    def cycle(k: int, deadline: float) -> bool:
        starts.append(clock.now())
        clock.advance(float(rng.uniform(0.0, 0.9 * period)))  # compute time below the period
        return True

    stats = TimeTriggeredLoop(period, clock).run(cycle, 500)
    assert stats.cycles == 500
    assert stats.overruns == 0
    # Every cycle starts exactly on start + k·T: no drift accumulates from the jitter.
    expected = 5.0 + period * np.arange(500)
    np.testing.assert_allclose(starts, expected, rtol=0, atol=1e-12)
    np.testing.assert_allclose(stats.tick_times, expected, rtol=0, atol=1e-12)


def test_overruns_are_counted_and_phase_kept() -> None:
    clock = SimulatedClock()
    period = 0.01
    slow = {3: 0.025, 7: 0.012}  # cycle index -> compute time [s]

    def cycle(k: int, deadline: float) -> bool:
        clock.advance(slow.get(k, 0.001))
        return True

    stats = TimeTriggeredLoop(period, clock).run(cycle, 10)
    assert stats.overruns == 2
    # Cycle 3 ran from 0.03 to 0.055: deadlines 0.04 and 0.05 are skipped, next is 0.06.
    # Cycle 5 (tick 0.08) ... cycle 7 at its tick runs 12 ms: skips one more.
    assert stats.skipped_ticks == 3
    ticks = np.array(stats.tick_times)
    np.testing.assert_allclose(ticks / period, np.round(ticks / period), atol=1e-9)
    assert ticks[4] == pytest.approx(0.06)


def test_stop_request_and_limits() -> None:
    clock = SimulatedClock()
    stats = TimeTriggeredLoop(0.002, clock).run(lambda k, t: k < 4, 100)
    assert stats.cycles == 5
    assert clock.now() == pytest.approx(0.008)
    with pytest.raises(ConfigError, match="control period must be positive"):
        TimeTriggeredLoop(0.0, clock)
    with pytest.raises(ConfigError, match="a clock cannot go back"):
        clock.advance(-1.0)
