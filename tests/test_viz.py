"""The rerun sink: a replay's recording read back has the entity tree and one row per event."""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path

import numpy as np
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
    # fed by zenoh: every hitbox set and arm state the nodes published (video frame 0 has no
    # keypoint file: nothing is published for it)
    published = summary.frames - summary.faults["perception_failures"]
    assert summary.faults["perception_failures"] == 1
    assert rows["/world/people/envelopes"] == published
    # in-process, per perception frame: the people at their measured size, 2D limbs
    assert rows["/world/people/hitboxes"] == summary.frames
    assert rows["/cameras/cam01/limbs"] == summary.frames
    assert rows["/world/arm"] >= n  # one per period (plus the initial state)
    assert rows["/world/heatmap"] >= 1
    assert "/world/people/skeleton" in rows
    # what is shown first is smaller than what the controller keeps clear of
    measured, inflated = _radii(path, "/world/people/hitboxes"), _radii(path,
                                                                          "/world/people/envelopes")
    assert measured.size and inflated.size
    assert np.median(measured) < 0.5 * np.median(inflated)
    assert measured.max() < 0.3  # body dimensions, not uncertainty shells


def _radii(path: Path, entity: str) -> np.ndarray:
    import rerun.chunk as rc

    store = rc.RrdReader(str(path)).stream().collect()
    out = []
    for chunk in store.stream().to_chunks():
        batch = chunk.to_record_batch()
        # a frame without people (the first, which has no keypoint file) logs no radii
        if str(chunk.entity_path) == entity and "Capsules3D:radii" in batch.schema.names:
            column = batch.column("Capsules3D:radii")
            out += [np.asarray(v, dtype=np.float64) for v in column.to_pylist() if v]
    return np.concatenate(out) if out else np.zeros(0)


def test_blueprint_hides_the_layers_in_the_way_and_aims_at_the_cell() -> None:
    from control.arm.robots import get_robot
    from hri.pipeline.scene import T_yaw
    from hri.viz.blueprint import HIDDEN_LAYERS, blueprint, cell_eye

    assert set(HIDDEN_LAYERS) == {"world/people/envelopes", "world/heatmap",
                                  "world/separation"}
    T = T_yaw(1.0, 2.0, 0.0, 0.7)
    eye, target = map(np.asarray, cell_eye(T))
    look = (target - eye) / np.linalg.norm(target - eye)
    # the base and the space 1.5 m in front of it (where the people are) are both ahead
    for p in (T[:3, 3], T[:3, 3] + 1.5 * T[:3, 0]):
        ray = (p - eye) / np.linalg.norm(p - eye)
        assert ray @ look > 0.8
    assert eye[2] > target[2] > 0.0
    blueprint(("cam01",), get_robot("panda").T_world_base)  # builds with rerun's own checks


def test_sink_needs_an_output() -> None:
    from control.arm.robots import get_robot
    from hri.core.errors import ConfigError

    with pytest.raises(ConfigError, match="needs a path, spawn=True or serve_port"):
        RerunSink(get_robot("panda"), None)
