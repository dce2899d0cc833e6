"""SampleWindow (a live node's bounded statistics series) and the controller's use of it."""

from __future__ import annotations

import collections
import tracemalloc

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from control.arm.robots import get_robot
from control.safety.hitboxes import HitboxModel
from hri.core.errors import ConfigError
from hri.core.messages import ArmState, Skeleton3D
from hri.pipeline import window as window_module
from hri.pipeline.config import ControllerConfig, SafetyConfig
from hri.pipeline.nodes import controller as controller_module
from hri.pipeline.nodes.controller import ControllerNode, task_path
from hri.pipeline.nodes.safety import safety_params
from hri.pipeline.window import SampleWindow


@given(st.lists(st.floats(allow_nan=False), max_size=60), st.integers(1, 20))
def test_a_window_holds_the_newest_samples_in_order(xs: list[float], cap: int) -> None:
    w = SampleWindow(cap)
    for x in xs:
        w.append(x)
    kept = xs[len(xs) - min(cap, len(xs)):]
    assert len(w) == len(kept) and w.appended == len(xs)
    assert list(w) == kept
    assert w.values().tolist() == kept
    assert np.asarray(w).tolist() == kept and bool(w) == bool(kept)
    for i in range(-len(kept), len(kept)):
        assert w[i] == kept[i]


def test_an_unbounded_window_keeps_every_sample() -> None:
    w = SampleWindow(None)
    xs = np.random.default_rng(0).normal(size=300).tolist()
    for x in xs:
        w.append(x)
    assert list(w) == xs and w[-1] == xs[-1] and len(w) == 300


def test_indexing_past_the_window_raises() -> None:
    w = SampleWindow(3)
    w.append(1.0)
    with pytest.raises(IndexError, match="sample 1 of a window holding 1"):
        _ = w[1]


def test_a_window_needs_a_positive_capacity() -> None:
    with pytest.raises(ConfigError, match="capacity 0; accepted: >= 1 or None"):
        SampleWindow(0)


def _traced_growth(append: collections.abc.Callable[[float], None], n: int) -> int:
    """Traced heap growth [B] over n appends of distinct floats."""
    tracemalloc.start()
    try:
        before = tracemalloc.get_traced_memory()[0]
        for k in range(n):
            append(k * 0.001 + 0.5)
        return tracemalloc.get_traced_memory()[0] - before
    finally:
        tracemalloc.stop()


def test_a_window_takes_its_memory_when_built_not_while_it_fills() -> None:
    n = 5000
    w = SampleWindow(n)
    assert _traced_growth(w.append, n) < 2048
    # what it replaces: a deque(maxlen) grows by a float and a slot per sample until full
    d: collections.deque[float] = collections.deque(maxlen=n)
    assert _traced_growth(d.append, n) > 20 * n


def _person(stamp: float) -> Skeleton3D:
    kp = np.array([[0.6, 0.0, 0.4 + 0.07 * j] for j in range(18)])
    return Skeleton3D(track_id=0, stamp_s=stamp, frame_index=0, keypoints=kp,
                      covariance=np.tile(np.eye(3) * 1e-4, (18, 1, 1)),
                      velocity=np.zeros((18, 3)), confidence=np.ones(18),
                      valid=np.ones(18, dtype=bool))


def test_the_live_controllers_series_do_not_grow_while_their_window_fills() -> None:
    robot = get_robot("panda")
    cfg = SafetyConfig()
    history = 800
    q = np.array([0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.8])
    sweep = np.stack([q, q + np.array([0.4, 0.2, 0.0, 0.2, 0.0, 0.0, 0.0])])
    ctl = ControllerNode(robot, cfg, safety_params(cfg, ControllerConfig()),
                         path=task_path(robot, sweep, ControllerConfig()), watch=(),
                         history=history)
    ctl.offer_arm_state(ArmState(stamp_s=0.0, q=q, qd=np.zeros(7)))
    hb = HitboxModel().from_skeletons([_person(1.0)], 1.0).to_message()
    ctl.offer_hitboxes(hb)
    ctl.step(1.02)
    c = ctl.counters
    # one new perception result per cycle: both float series gain a sample every cycle
    tracemalloc.start()
    try:
        before = tracemalloc.take_snapshot()
        for k in range(1, history):
            stamp = 1.0 + 0.01 * k
            ctl.offer_hitboxes(type(hb)(stamp_s=stamp, hitboxes=hb.hitboxes))
            ctl.step(stamp + 0.02)
        after = tracemalloc.take_snapshot()
    finally:
        tracemalloc.stop()
    assert len(c.latency_s) == history and len(c.gaps_m) == history
    assert c.latency_s[-1] == pytest.approx(0.02)
    # What the controller's own lines (and the window's) allocated and still hold; the rest of
    # the traced heap moves by interpreter free lists while it warms up (tuples of shapes).
    own = [tracemalloc.Filter(True, controller_module.__file__),
           tracemalloc.Filter(True, window_module.__file__)]
    grown = sum(d.size_diff for d in after.filter_traces(own).compare_to(
        before.filter_traces(own), "filename"))
    # two deques would hold 2 x 800 x (24 + 8) B = 50 KiB more by now
    assert grown < 8 * 1024


def test_the_live_safety_nodes_series_do_not_grow_while_their_window_fills() -> None:
    from hri.core.messages import SkeletonSet
    from hri.pipeline.nodes import safety as safety_module
    from hri.pipeline.nodes.safety import SafetyNode

    cfg = SafetyConfig(map_every=10_000)  # no heat-map in the loop: only the series
    history = 300
    node = SafetyNode(cfg, safety_params(cfg, ControllerConfig()), get_robot("panda"),
                      history=history)
    node.process(SkeletonSet(stamp_s=1.0, frame_index=0, skeletons=(_person(1.0),), seq=0))
    tracemalloc.start()
    try:
        before = tracemalloc.take_snapshot()
        for k in range(1, history):
            stamp = 1.0 + 0.01 * k
            node.process(SkeletonSet(stamp_s=stamp, frame_index=k,
                                     skeletons=(_person(stamp),), seq=k))
        after = tracemalloc.take_snapshot()
    finally:
        tracemalloc.stop()
    assert len(node.speed_bounds) == len(node.unmeasured_share) == history
    own = [tracemalloc.Filter(True, safety_module.__file__),
           tracemalloc.Filter(True, window_module.__file__)]
    grown = sum(d.size_diff for d in after.filter_traces(own).compare_to(
        before.filter_traces(own), "filename"))
    # two deques would hold 2 x 300 x (24 + 8) B = 19 KiB more by now
    assert grown < 6 * 1024
