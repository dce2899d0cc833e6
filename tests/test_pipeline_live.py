"""Live operation: newest-frame pacing, loops on one play-time grid, bounded node statistics."""

from __future__ import annotations

import threading
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from control.arm.robots import get_robot
from control.safety.hitboxes import HitboxModel
from hri.core.messages import ArmState, Skeleton3D
from hri.pipeline.config import CellConfig, ControllerConfig, PerceptionConfig, SafetyConfig
from hri.pipeline.live import PaceStats, PlayClock, paced_recording, run_periodic
from hri.pipeline.nodes.controller import ControllerNode, task_path
from hri.pipeline.nodes.perception import run_options
from hri.pipeline.nodes.safety import safety_params
from hri.pipeline.replay import build_scene

REPO = Path(__file__).resolve().parents[1]
BALANCING = REPO / "datasets" / "pose2sim_balancing"
needs_balancing = pytest.mark.skipif(
    not (BALANCING / "videos" / "cam04.mp4").is_file(),
    reason="run `python datasets/build.py` (tools/setup.sh does) to build the videos")


class SteppedClock(PlayClock):
    """Play time that moves only when slept through or advanced (the test's injected clock)."""

    def __init__(self, start_s: float = 0.0) -> None:
        super().__init__(0.0, 0.0)
        self.t = start_s

    def now(self) -> float:
        return self.t

    def sleep_until(self, t: float) -> None:
        self.t = max(self.t, t)


@needs_balancing
@pytest.mark.parametrize("work_periods", [0.5, 2.5])
def test_a_slow_consumer_gets_the_newest_frame_and_the_skipped_ones_are_counted(
        work_periods: float) -> None:
    cfg = CellConfig()
    cfg = replace(cfg, perception=replace(cfg.perception, views=("cam01",)),
                  source=replace(cfg.source, loop="restart"))
    scene = build_scene(cfg, None)
    tl = scene.timeline
    every = 2
    period = every / tl.fps
    clock = SteppedClock(tl.start_s)
    stats = PaceStats()
    stop = threading.Event()
    ticks = []
    for item in paced_recording(scene, clock, every, stop, stats):
        # the frame handed over is the newest one captured: its stamp is at most one period old
        assert -1e-9 <= clock.now() - item.frame.stamp_s < period + 1e-9
        ticks.append(item.tick)
        clock.t += work_periods * period  # the consumer's work
        if len(ticks) == 20:
            break
    steps = np.diff(ticks)
    assert np.all(steps % every == 0) and np.all(steps > 0)
    assert stats.delivered == 20
    assert stats.dropped_stale == int(np.sum(steps // every - 1))
    if work_periods < 1.0:
        assert stats.dropped_stale == 0  # a fast consumer waits for each frame
    else:
        assert stats.dropped_stale >= 19  # it missed at least one frame between any two


def test_loops_run_on_one_play_time_grid_with_the_phase_added() -> None:
    T, phase = 0.01, 0.004
    clock = SteppedClock(0.0123)
    stop = threading.Event()
    seen: list[float] = []

    def step(now: float) -> None:
        seen.append(now)
        clock.t += 0.0017  # the cycle's own work
        if len(seen) == 5:
            stop.set()

    run_periodic(clock, T, phase, step, stop)
    # loop time 0.0083 → next grid instant 0.01 → play times 0.014, 0.024, …
    assert seen == pytest.approx([0.014 + k * T for k in range(5)], abs=1e-12)


def _person(stamp: float) -> Skeleton3D:
    kp = np.tile([2.5, 0.0, 1.0], (18, 1)) + np.random.default_rng(0).normal(0, 0.1, (18, 3))
    return Skeleton3D(track_id=1, stamp_s=stamp, frame_index=0, keypoints=kp,
                      covariance=np.tile(np.eye(3) * 1e-4, (18, 1, 1)),
                      velocity=np.zeros((18, 3)), confidence=np.ones(18),
                      valid=np.ones(18, dtype=bool))


@pytest.mark.parametrize("history", [4, None])
def test_live_controller_keeps_a_bounded_window_of_its_statistics(history: int | None) -> None:
    robot = get_robot("panda")
    cfg = SafetyConfig()
    q = np.array([0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.8])
    sweep = np.stack([q, q + np.array([0.4, 0.2, 0.0, 0.2, 0.0, 0.0, 0.0])])
    ctl = ControllerNode(robot, cfg, safety_params(cfg, ControllerConfig()),
                         path=task_path(robot, sweep, ControllerConfig()), watch=(),
                         history=history)
    ctl.offer_arm_state(ArmState(stamp_s=0.0, q=q, qd=np.zeros(7)))
    n = 12
    for k in range(n):
        stamp = 1.0 + 0.1 * k
        ctl.offer_hitboxes(HitboxModel().from_skeletons([_person(stamp)], stamp).to_message())
        ctl.step(stamp + 0.02)
    kept = n if history is None else history
    assert len(ctl.counters.gaps_m) == kept and len(ctl.counters.latency_s) == kept
    assert ctl.counters.latency_s[-1] == pytest.approx(0.02)
    assert ctl.counters.cycles == n  # the counts are totals, only the series are windows


@pytest.mark.parametrize("n_views", [1, 2, 4, 6])
def test_the_tracking_stage_gets_an_estimator_per_view_on_the_benchmarked_defaults(
        n_views: int) -> None:
    from perception.builder import RunOptions

    base = RunOptions()
    cell = PerceptionConfig(threads=1)
    opts = run_options(cell, frame_gap_s=1 / 30, n_views=n_views)
    # a frame's network passes (one per view at most) never share an estimator
    assert opts.workers >= n_views and opts.workers >= base.workers
    assert (opts.backend, opts.precision) == (base.backend, base.precision)
    assert opts.config.image_height == 0  # frames come at the source's scale already
    # ages count network periods: every network_every-th frame of those 1/30 s apart
    assert opts.config.kalman.max_age_s == pytest.approx(
        max(0.1, cell.kalman_max_age_gaps * cell.network_every / 30))


def test_hitboxes_go_out_before_the_heat_map_is_built() -> None:
    from control.safety.hitboxes import HitboxArrays
    from hri.core.messages import SafetyMap, SkeletonSet
    from hri.pipeline.nodes.safety import SafetyNode

    events: list[str] = []

    class Watched(SafetyNode):
        def heatmap(self, hb: HitboxArrays) -> SafetyMap:
            events.append("heat-map")
            return super().heatmap(hb)

    cfg = SafetyConfig()
    node = Watched(cfg, safety_params(cfg, ControllerConfig()), get_robot("panda"))
    node.on_processed = lambda _stamp: events.append("hitboxes")
    for k in range(cfg.map_every + 1):
        _, heat = node.process(SkeletonSet(stamp_s=1.0 + k, frame_index=k,
                                           skeletons=(_person(1.0 + k),)))
        assert (heat is not None) == (k % cfg.map_every == 0)
    assert events[:2] == ["hitboxes", "heat-map"]
    assert events.count("heat-map") == 2 and events.count("hitboxes") == cfg.map_every + 1
