"""The cell clock: one-way offsets, a lone node joining the daemon's clock, clocks that part."""

from __future__ import annotations

import math
import re
import threading
import time
from collections.abc import Iterator

import numpy as np
import pytest

from hri.pipeline.cellclock import (
    ClockAnnouncer,
    ClockCheck,
    ClockError,
    OffsetWindow,
    describe_offset,
    join_cell_clock,
)
from hri.transport.auth import CellKeys
from hri.transport.config import free_port, loopback_hub, loopback_peer
from hri.transport.session import Node

CELL = "clock-test"
KEYS = CellKeys.generate(CELL)


def test_offset_window_is_the_lead_less_the_smallest_delay() -> None:
    rng = np.random.default_rng(3)
    lead = 0.25  # the cell clock is 0.25 s ahead of this node's
    delays = rng.uniform(0.001, 0.05, 40)
    window = OffsetWindow(window_s=100.0)
    for i, d in enumerate(delays):
        sent = 10.0 + 0.1 * i  # on the cell clock
        window.add(arrival_s=sent - lead + d, stamp_s=sent)
    assert window.lead_s() == pytest.approx(lead - delays.min())
    assert window.lead_s() <= lead  # a delay can only hide a lead, never invent one


def test_offset_window_forgets_heartbeats_older_than_the_window() -> None:
    window = OffsetWindow(window_s=1.0)
    window.add(arrival_s=0.0, stamp_s=5.0)  # once 5 s behind ...
    for t in np.arange(0.5, 3.0, 0.1):
        window.add(arrival_s=float(t), stamp_s=float(t) - 0.002)  # ... now 2 ms of delay
    assert window.count == 11
    assert window.lead_s() == pytest.approx(-0.002)
    assert math.isnan(OffsetWindow().lead_s())  # no heartbeat yet


def test_describe_offset_names_the_direction_and_the_limit() -> None:
    assert describe_offset(0.004, 0.01) is None
    assert describe_offset(-0.009, 0.01) is None
    behind = describe_offset(0.5, 0.01)
    assert behind is not None and "0.500 s behind the cell clock" in behind
    assert "[clock].max_offset_s = 0.01 s" in behind
    ahead = describe_offset(-0.5, 0.01)
    assert ahead is not None and "0.500 s ahead of the cell clock" in ahead
    assert describe_offset(-0.5, 0.01, judge_ahead=False) is None  # maybe a slow heartbeat
    assert describe_offset(0.5, 0.01, judge_ahead=False) is not None  # certain either way


@pytest.fixture
def hub() -> Iterator[tuple[Node, int]]:
    port = free_port()
    with Node(loopback_hub(port, CELL), "supervisor", keys=KEYS) as node:
        yield node, port


def test_a_lone_node_joins_the_daemons_clock_never_ahead(hub: tuple[Node, int]) -> None:
    sup, port = hub
    origin = time.monotonic() - 1000.0  # the daemon has run for 1000 s
    announcer = ClockAnnouncer(sup, lambda: time.monotonic() - origin, period_s=0.02)
    try:
        with Node(loopback_peer(port, CELL), "controller", keys=KEYS) as node:
            node.wait_for_peers(1, 5.0)
            joined = join_cell_clock(node, timeout_s=5.0)
    finally:
        announcer.close()
    # behind by the smallest one-way delay it saw: joined >= origin; its own clock would be
    # 1000 s off (the lone node of before this cell clock)
    assert joined >= origin
    assert joined - origin < 0.25


def test_no_daemon_means_no_clock_and_says_what_to_start(hub: tuple[Node, int]) -> None:
    _, port = hub
    with Node(loopback_peer(port, CELL), "perception", keys=KEYS) as node, \
            pytest.raises(ClockError) as err:
        join_cell_clock(node, timeout_s=0.3)
    assert "'perception' heard no cell clock within 0.3 s" in str(err.value)
    assert "hri/clock-test/heartbeat/supervisor" in str(err.value)
    assert "hri run --config" in str(err.value)


@pytest.mark.parametrize(("skew_s", "words"), [(1.0, "behind"), (-1.0, "ahead of")])
def test_a_node_whose_clock_parts_from_the_cells_stops(hub: tuple[Node, int], skew_s: float,
                                                       words: str) -> None:
    sup, port = hub
    origin = time.monotonic()
    announcer = ClockAnnouncer(sup, lambda: time.monotonic() - origin + skew_s + 5.0,
                               period_s=0.02)
    stop = threading.Event()
    try:
        with Node(loopback_peer(port, CELL), "safety", keys=KEYS) as node:
            check = ClockCheck(node, origin - 5.0, 0.01, lambda _why: stop.set())
            assert stop.wait(10.0), "the node kept running on a clock 1 s off"
            check.close()
    finally:
        announcer.close()
    assert check.fault is not None and check.fault.endswith("; stopping")
    found = re.search(rf"node 'safety' runs ([0-9.]+) s {words} the cell clock", check.fault)
    assert found is not None, check.fault
    assert float(found.group(1)) == pytest.approx(1.0, abs=0.05)


def test_a_node_on_the_cells_clock_keeps_running(hub: tuple[Node, int]) -> None:
    sup, port = hub
    origin = time.monotonic() - 5.0
    announcer = ClockAnnouncer(sup, lambda: time.monotonic() - origin, period_s=0.02)
    faults: list[str] = []
    try:
        with Node(loopback_peer(port, CELL), "safety", keys=KEYS) as node:
            check = ClockCheck(node, origin, 0.01, faults.append)
            deadline = time.monotonic() + 10.0
            while check.window.count < 20 and time.monotonic() < deadline:
                time.sleep(0.02)
            lead = check.lead_s()
            check.close()
    finally:
        announcer.close()
    assert faults == [] and check.window.count >= 20
    assert -0.01 <= lead <= 0.0  # the same clock: only the link's delay floor
