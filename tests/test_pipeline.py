"""The pipeline over zenoh on loopback: lock-step replay is deterministic and its summary sane."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from hri.cli.main import main
from hri.pipeline.config import CellConfig
from hri.pipeline.replay import run_replay
from hri.pipeline.timeline import PlayTimeline

REPO = Path(__file__).resolve().parents[1]
BALANCING = REPO / "datasets" / "pose2sim_balancing"
needs_balancing = pytest.mark.skipif(
    not (BALANCING / "videos" / "cam04.mp4").is_file(),
    reason="run `python datasets/build.py` (tools/setup.sh does) to build the videos")


def fast_cell(**robot: object) -> CellConfig:
    """Two views, the recording's own 2D keypoints: the nodes' logic without the network."""
    cfg = CellConfig()
    return replace(cfg, perception=replace(cfg.perception, detector="keypoints2d",
                                           views=("cam01", "cam03")),
                   robot=replace(cfg.robot, **robot))  # type: ignore[arg-type]


@needs_balancing
def test_replay_is_deterministic_and_counts_what_it_played() -> None:
    cfg = fast_cell()
    a = run_replay(cfg, max_frames=48)
    b = run_replay(cfg, max_frames=48)
    assert a.deterministic() == b.deterministic()
    assert a.wallclock and "e2e_latency_ms" in a.wallclock  # measured, not compared
    assert a.source_frames == 48 and a.frames == 24  # every 2nd frame
    assert a.control_cycles == round(48 / 60 / cfg.controller.period_s)
    # a result is used from stamp + latency_s on, at the next control period
    assert cfg.replay.latency_s * 1e3 <= a.latency_ms["p50"] <= a.latency_ms["p99"]
    assert a.latency_ms["p99"] <= (cfg.replay.latency_s + cfg.controller.period_s) * 1e3 + 1e-6
    # video frame 0 has no keypoint file (the videos are a frame behind them): no data
    assert a.faults["perception_failures"] == 1
    with_subject = a.frames - a.faults["perception_no_subject"]
    assert 20 <= with_subject < a.frames
    assert a.skeleton_rate_hz == pytest.approx(with_subject / 0.8)
    # before the first hitboxes are released the controller has no data and brakes: they
    # come from video frame 2 (frame 0 has none), latency_s after it
    assert a.watchdog["no_data"] == math.ceil((2 / 60 + cfg.replay.latency_s)
                                              / cfg.controller.period_s)
    assert math.isfinite(a.min_separation_m) and a.violations == 0


@needs_balancing
def test_summary_says_why_the_arm_was_slowed() -> None:
    # the arm 0.8 m from the hips doing the fixed sweep: slowed for part of the run
    cfg = fast_cell(offset_m=(0.8, 0.0, 0.0))
    cfg = replace(cfg, task=replace(cfg.task, kind="waypoints"))
    s = run_replay(cfg, max_frames=60)
    d = s.decisions
    slowed = s.watchdog["limited"] + s.watchdog["stopped"]
    assert slowed > 0
    # one closest-hitbox entry per slowed or stopped rule decision, none for the others
    assert sum(d["closest_when_slowed"].values()) == slowed
    assert 0.0 <= d["time_scale"]["p10"] <= d["time_scale"]["p50"] <= d["time_scale"]["p90"]
    assert d["time_scale"]["p90"] <= 1.0
    assert d["perceived_gap_m"]["p1"] <= d["perceived_gap_m"]["p50"]
    # measured hitboxes carry at least the velocity sigma term of the model (k·sigma)
    assert d["hitbox_speed_bound_m_s"]["p50"] >= 0.3 - 1e-9
    assert 0.0 <= d["unmeasured_share"] <= 1.0
    assert "closest when slowed" in s.text()


@needs_balancing
def test_hri_replay_cli_writes_the_summary_json(tmp_path: Path) -> None:
    out = tmp_path / "s.json"
    rc = main(["replay", str(BALANCING), "--detector", "keypoints2d", "--frames", "24",
               "--summary", str(out), "--no-progress", "--no-rerun"])
    assert rc == 0
    data = json.loads(out.read_text())
    for key in ("frames", "skeleton_rate_hz", "latency_ms", "violations", "min_separation_m",
                "task_cycles", "wallclock"):
        assert key in data
    assert set(data["latency_ms"]) == {"p50", "p99"}
    assert data["frames"] == 12  # every 2nd of the 24


@given(st.integers(2, 50), st.integers(0, 10_000), st.sampled_from(["restart", "bounce"]))
def test_looped_timeline_stays_in_range_and_moves_one_frame_per_tick(
        n: int, tick: int, loop: str) -> None:
    tl = PlayTimeline(0.0, 60.0, n, loop)  # type: ignore[arg-type]
    i0, _ = tl.position(tick)
    i1, d1 = tl.position(tick + 1)
    assert 0 <= i0 < n and 0 <= i1 < n
    if loop == "bounce":
        assert abs(i1 - i0) == 1  # continuous motion: no teleport at the ends
        assert i1 - i0 == d1
    else:
        assert i1 == (i0 + 1) % n


def test_timeline_maps_play_time_to_ticks() -> None:
    tl = PlayTimeline(2.0, 60.0, 100, "bounce")
    assert tl.tick_at(2.0) == 0 and tl.tick_at(2.0 + 1 / 60) == 1
    assert tl.at(2.0 + 99 / 60) == (99, 1)  # arrived forwards at the turn; next is 98
    assert tl.at(2.0 + 100 / 60) == (98, -1)
