"""The rerun sink: a replay's recording read back has the entity tree and one row per event."""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path

import pytest

from hri.pipeline.config import CellConfig
from hri.pipeline.replay import Scene, run_replay
from hri.viz.sink import RerunSink, entity_rows

os.environ.setdefault("RERUN_ANALYTICS", "0")
BALANCING = Path(__file__).resolve().parents[1] / "datasets" / "pose2sim_balancing"
needs_balancing = pytest.mark.skipif(
    not (BALANCING / "videos" / "cam04.mp4").is_file(),
    reason="run `python datasets/build.py` (tools/setup.sh does) to build the videos")


def fast_cell() -> CellConfig:
    """Two views, the recording's own 2D keypoints."""
    cfg = CellConfig()
    return replace(cfg, perception=replace(cfg.perception, detector="keypoints2d",
                                           views=("cam01", "cam03")))


@needs_balancing
def test_replay_recording_has_cameras_cell_and_series(tmp_path: Path) -> None:
    path = tmp_path / "run.rrd"
    sinks: list[RerunSink] = []

    def make(scene: Scene) -> RerunSink:
        sinks.append(RerunSink(scene.robot, scene.source.rig, path=path))
        return sinks[0]

    cfg = fast_cell()
    summary = run_replay(cfg, max_frames=36, sink=make)
    sinks[0].close()
    rows = entity_rows(path)
    for view in ("cam01", "cam03"):
        assert rows[f"/cameras/{view}/image"] == summary.frames
        assert rows[f"/cameras/{view}/keypoints"] == summary.frames
        assert rows[f"/world/cameras/{view}"] >= 1  # static pose + pinhole
    n = summary.control_cycles
    assert rows["/series/time_scale"] == n
    assert rows["/series/watchdog_brake"] == n
    assert rows["/series/separation_m"] == n
    assert rows["/world/people/truth"] == n
    assert rows["/world/separation"] == n
    # latency is logged once the first perception result is in use
    assert 0 < rows["/series/latency_ms"] < n
    # fed by zenoh: every hitbox set and arm state the nodes published
    assert rows["/world/people/hitboxes"] == summary.frames
    assert rows["/world/arm"] >= n  # one per period (plus the initial state)
    assert rows["/world/heatmap"] >= 1
    assert "/world/people/skeleton" in rows


def test_sink_needs_an_output() -> None:
    from control.arm.robots import get_robot
    from hri.core.errors import ConfigError

    with pytest.raises(ConfigError, match="needs a path, spawn=True or serve_port"):
        RerunSink(get_robot("panda"), None)
