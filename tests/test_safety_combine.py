"""Decisions of several perception sources: the strictest keeps every part's limits."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from control.safety.combine import strictest
from control.safety.limits import SpeedDecision, time_scale
from hri.core.errors import ConfigError

speeds = st.lists(st.floats(0.0, 5.0), min_size=3, max_size=3)


@settings(max_examples=100, deadline=None)
@given(st.lists(speeds, min_size=1, max_size=4), speeds)
def test_strictest_keeps_every_limit(parts: list[list[float]], nominal: list[float]) -> None:
    nom = np.array(nominal)
    ds = [SpeedDecision(time_scale(np.array(p), nom), np.array(p), False, "ok") for p in parts]
    out = strictest(ds, nom)
    assert not out.brake
    assert np.all(out.link_speed <= np.min(parts, axis=0) + 1e-12)
    assert out.time_scale <= min(d.time_scale for d in ds) + 1e-12
    moving = nom > 1e-12
    assert np.all(out.time_scale * nom[moving] <= out.link_speed[moving] + 1e-9)


def test_a_brake_wins_and_nothing_is_refused() -> None:
    free = SpeedDecision(1.0, np.full(2, np.inf), False, "ok")
    stale = SpeedDecision(0.0, np.zeros(2), True, "stale")
    assert strictest([free, stale], np.ones(2)) is stale
    with pytest.raises(ConfigError, match="at least one decision"):
        strictest([], np.ones(2))
