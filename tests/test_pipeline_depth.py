"""Depth in the running system: [depth] config, safety-node occupancy, the controller gate."""

from __future__ import annotations

import runpy
import sys
import threading
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from control.arm.kinematics import link_segments
from control.arm.robots import get_robot
from control.safety.hitboxes import HitboxArrays, HitboxModel
from control.safety.occupancy import (
    Background,
    OccupancyResult,
    UnexplainedOccupancy,
    UnexplainedParams,
)
from hri.core.errors import ConfigError
from hri.core.messages import (
    ArmState,
    BodyRegion,
    DepthCloud,
    Hitbox,
    Occupancy,
    SafetyMap,
    Skeleton3D,
    SkeletonSet,
)
from hri.pipeline.config import (
    CellConfig,
    ControllerConfig,
    SafetyConfig,
    from_mapping,
    load_cell_config,
)
from hri.pipeline.depth import occupancy_params, pose_views, source_views
from hri.pipeline.nodes.controller import ControllerNode, task_path
from hri.pipeline.nodes.depth_gate import DepthGate
from hri.pipeline.nodes.perception import Detector, PerceptionNode, ViewKeypoints
from hri.pipeline.nodes.safety import SafetyNode, safety_params
from hri.pipeline.nodes.source import SourceItem
from hri.pipeline.replay import Cell, Scene, run_replay
from hri.transport.keys import Topic
from hri.viz.sink import RerunSink, entity_rows

Q = np.array([0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.8])
PAIR = {"enabled": True, "left": "sl", "right": "sr"}


def test_depth_section_is_validated_by_name() -> None:
    cfg = from_mapping({"depth": {**PAIR, "roi_min": [0, 0, 0], "roi_max": [1, 1, 1]}})
    assert cfg.depth.views == ("sl", "sr") and cfg.depth.roi_max == (1.0, 1.0, 1.0)
    assert CellConfig().depth.views == ()  # a cell without depth
    cases = [({"enabled": True, "left": "a"}, "needs the stereo views: left and right"),
             ({**PAIR, "num_disparities": 40}, "num_disparities is 40; it must be a multiple"),
             ({**PAIR, "block_size": 4}, "block_size is 4; it must be odd"),
             ({**PAIR, "roi_min": [0, 0, 0]}, "roi_min and roi_max go together"),
             ({**PAIR, "roi_min": [0, 0, 2], "roi_max": [1, 1, 1]}, "must lie below roi_max"),
             ({**PAIR, "scale": 0.0}, r"\[depth\].scale is 0.0; it must be > 0"),
             ({**PAIR, "colour": 1}, r"\[depth\] has unknown keys \['colour'\]")]
    for table, message in cases:
        with pytest.raises(ConfigError, match=message):
            from_mapping({"depth": table})


def test_pose_views_never_include_the_pair() -> None:
    cfg = from_mapping({"depth": PAIR})
    views = ("c1", "c2", "sl", "sr")
    assert pose_views(cfg, views) == ("c1", "c2")
    assert source_views(cfg, views) == ("c1", "c2", "sl", "sr")
    with pytest.raises(ConfigError, match="views 'sl', 'sr' are not views of the source"):
        source_views(cfg, ("c1", "c2"))
    p = occupancy_params(cfg.depth)
    assert p.clusters.voxel_size == cfg.depth.voxel_m and p.clusters.floor == "none"


def unknown(at: tuple[float, float, float], stamp: float, radius: float = 0.2) -> Occupancy:
    box = Hitbox(p0=np.array(at), p1=np.array(at) + [0.0, 0.0, 0.5], radius=radius,
                 region=BodyRegion.UNKNOWN, speed_bound=2.0)
    return Occupancy(stamp_s=stamp, frame_index=0, hitboxes=(box,), voxels=40)


def test_gate_faults_in_order() -> None:
    gate = DepthGate(0.3, release_delay_s=0.1)
    assert gate.fault(0.0) == "no_depth"
    gate.offer(unknown((2.0, 0.0, 1.0), 1.0))
    gate.release(1.05)
    assert gate.fault(1.05) == "no_depth"  # not arrived yet in modelled time
    gate.release(1.1)
    assert gate.fault(1.1) is None and len(gate.hitboxes) == 1
    assert gate.hitboxes.stamp_s == 1.0 and not gate.hitboxes.measured[0]
    assert gate.fault(1.31) == "depth_stale"
    gate.offer(unknown((2.0, 0.0, 1.0), 0.9))  # older than the current one: dropped
    gate.offer(Occupancy(stamp_s=1.2, frame_index=1, valid=False))
    gate.release(2.0)
    assert gate.late_dropped == 1 and gate.fault(1.3) == "depth_invalid"


def _controller(depth: bool) -> ControllerNode:
    robot = get_robot("panda")
    cfg = SafetyConfig()
    sweep = np.stack([Q, Q + np.array([0.4, 0.2, 0.0, 0.2, 0.0, 0.0, 0.0])])
    ctl = ControllerNode(robot, cfg, safety_params(cfg, ControllerConfig()),
                         path=task_path(robot, sweep, ControllerConfig()), watch=(),
                         depth=depth)
    ctl.offer_arm_state(ArmState(stamp_s=0.0, q=Q, qd=np.zeros(7)))
    ctl.offer_hitboxes(HitboxArrays.empty(1.0).to_message())  # nobody perceived
    return ctl


def test_a_depth_cell_guards_unknown_occupancy_and_brakes_without_depth() -> None:
    tool = link_segments(get_robot("panda"), Q)[-1, 1]
    plain = _controller(depth=False)  # a cell without depth behaves as before
    assert plain.step(1.05).watchdog == "ok"
    ctl = _controller(depth=True)
    first = ctl.step(1.05)
    assert first.watchdog == "no_depth" and first.command.brake
    ctl.depth.offer(unknown((9.0, 0.0, 0.5), 1.0))  # type: ignore[union-attr]
    assert ctl.step(1.06).watchdog == "ok"  # unknown occupancy far away
    near = unknown((tool[0] + 0.45, tool[1], tool[2] - 0.2), 1.1)
    ctl.depth.offer(near)  # type: ignore[union-attr]
    out = ctl.step(1.12)
    assert out.watchdog in ("limited", "stopped") and out.command.time_scale < 1.0
    assert ctl.counters.closest["unknown (unmeasured)"] == 1
    assert out.min_gap_m == pytest.approx(0.45 - 0.2 - get_robot("panda").radii[-1], abs=0.1)
    assert ctl.step(1.1 + 0.31).watchdog == "depth_stale"  # depth stopped arriving
    ctl.depth.offer(Occupancy(stamp_s=1.45, frame_index=3, valid=False))  # type: ignore
    bad = ctl.step(1.46)
    assert bad.watchdog == "depth_invalid" and bad.command.brake
    assert ctl.counters.states["no_depth"] == 1 and ctl.counters.states["depth_invalid"] == 1


def _person(stamp: float, at: tuple[float, float, float]) -> SkeletonSet:
    kp = np.array(at) + np.random.default_rng(0).normal(0, 0.05, (18, 3))
    sk = Skeleton3D(track_id=1, stamp_s=stamp, frame_index=0, keypoints=kp,
                    covariance=np.tile(np.eye(3) * 1e-4, (18, 1, 1)), velocity=np.zeros((18, 3)),
                    confidence=np.ones(18), valid=np.ones(18, dtype=bool))
    return SkeletonSet(stamp_s=stamp, frame_index=0, skeletons=(sk,))


def _blob(centre: tuple[float, float, float]) -> np.ndarray:
    r = np.arange(-0.1, 0.101, 0.05)
    g = np.stack(np.meshgrid(r, r, r, indexing="ij"), -1)
    return g.reshape(-1, 3) + centre


def test_safety_node_explains_the_frame_and_self_filters() -> None:
    robot = get_robot("panda")
    cfg = replace(SafetyConfig(), uncertainty="reported")
    occ = UnexplainedOccupancy(UnexplainedParams(shadow=0.0),
                               Background(np.zeros(0, np.int64), 0.05, 0))
    node = SafetyNode(cfg, safety_params(cfg, ControllerConfig()), robot, occupancy=occ,
                      model=HitboxModel())
    seg = link_segments(robot, Q)
    on_arm = np.concatenate([a + np.linspace(0, 1, 10)[:, None] * (b - a)
                             for a, b in seg])  # link axes: inside the self-filter
    seen, missed = _blob((2.0, 1.0, 1.0)), _blob((2.0, -1.0, 1.0))
    cloud = DepthCloud(stamp_s=2.0, frame_index=5,
                       points=np.concatenate([on_arm, seen, missed]).astype(np.float32),
                       viewpoint=np.zeros(3), voxel_size=0.05, valid_fraction=0.9)
    node.process(_person(2.0, (2.0, 1.0, 1.0)))
    blind = node.process_depth(cloud)  # no arm state yet: the arm stays unexplained
    assert node.depth_counts["no_arm_state"] == 1 and len(blind.hitboxes) >= 2
    node.offer_arm_state(ArmState(stamp_s=1.99, q=Q, qd=np.zeros(7)))
    msg = node.process_depth(cloud)
    assert msg.valid and msg.stamp_s == 2.0 and msg.frame_index == 5
    assert len(msg.hitboxes) == 1 and msg.voxels == len(missed)
    # the unexplained voxels travel with it (for the recorder): only the missed person's
    assert msg.points.shape == (len(missed), 3)
    np.testing.assert_allclose(np.sort(msg.points, axis=0), np.sort(missed, axis=0), atol=0.03)
    mid = 0.5 * (msg.hitboxes[0].p0 + msg.hitboxes[0].p1)
    np.testing.assert_allclose(mid, [2.0, -1.0, 1.0], atol=0.05)
    # A cloud older than every hitbox set and 1 s from the arm state has nothing to explain
    # it: both blobs and the arm are unknown.
    early = node.process_depth(replace(cloud, stamp_s=1.0))
    assert len(early.hitboxes) == 3 and node.depth_counts["no_arm_state"] == 2


def test_the_safety_node_judges_a_cloud_when_it_comes_and_before_the_heat_map() -> None:
    robot = get_robot("panda")
    cfg = replace(SafetyConfig(), uncertainty="reported", map_every=1)
    occ = UnexplainedOccupancy(UnexplainedParams(shadow=0.0),
                               Background(np.zeros(0, np.int64), 0.05, 0))
    cloud = DepthCloud(stamp_s=2.0, frame_index=5,
                       points=_blob((2.0, -1.0, 1.0)).astype(np.float32),
                       viewpoint=np.zeros(3), voxel_size=0.05, valid_fraction=0.9)
    with Cell.loopback("wake", names=("perception", "safety", "controller")) as cell:
        n = cell.nodes
        # depth_wait_s far longer than the test: only the cloud's arrival can wake the node
        node = SafetyNode(cfg, safety_params(cfg, ControllerConfig()), robot, n["safety"],
                          occupancy=occ, model=HitboxModel(), depth_wait_s=600.0)
        judged, taken = threading.Event(), threading.Event()
        events: list[str] = []
        heatmap = node.heatmap

        def occupied(_res: OccupancyResult) -> None:
            events.append("occupancy")
            judged.set()

        def mapped(hb: HitboxArrays) -> SafetyMap:
            events.append("map")
            return heatmap(hb)

        node.on_occupancy = occupied
        node.heatmap = mapped  # type: ignore[method-assign]
        node.on_depth_taken = lambda _stamp: taken.set()
        skeletons, depth = n["perception"].publisher(Topic.SKELETONS), \
            n["perception"].publisher(Topic.DEPTH)
        assert skeletons.wait_matched(10.0) and depth.wait_matched(10.0)
        skeletons.publish(_person(2.0, (2.0, 1.0, 1.0)))
        assert node.step(30.0) is not None  # the frame's hitboxes, published at once
        waiting = threading.Thread(target=node.step, args=(600.0,), daemon=True)
        waiting.start()  # no skeleton set comes next: the node waits on both topics
        depth.publish(cloud)
        try:
            assert judged.wait(30.0), "the cloud waited for the next skeleton set"
        finally:
            skeletons.publish(_person(2.1, (2.0, 1.0, 1.0)))  # ends a wait for skeletons
            waiting.join(30.0)
        assert node.occupancy_sent == 1 and node.depth_counts["frames"] == 1
        # A cloud that came before its frame's skeleton set waits for its hitboxes, then goes
        # out ahead of that set's heat-map (the map is for tools; the occupancy is guarded).
        node.step(30.0)  # the set of 2.1, if the wait above did not take it
        taken.clear()
        depth.publish(replace(cloud, stamp_s=3.0, frame_index=6))
        for _ in range(100):
            if taken.is_set():
                break
            node.step(0.3)  # wakes when the cloud comes; it waits for hitboxes of 3.0
        assert taken.is_set() and node.occupancy_sent == 1
        del events[:]
        skeletons.publish(_person(3.0, (2.0, 1.0, 1.0)))
        assert node.step(30.0) is not None
        assert events == ["occupancy", "map"] and node.occupancy_sent == 2


REPO = Path(__file__).resolve().parents[1]
BALANCING = REPO / "datasets" / "pose2sim_balancing"


@pytest.fixture(scope="module")
def stereo_recording(tmp_path_factory: pytest.TempPathFactory) -> Path:
    if not (BALANCING / "videos" / "cam04.mp4").is_file():
        pytest.skip("run `python datasets/build.py` (tools/setup.sh does) to build the videos")
    out = tmp_path_factory.mktemp("stereo") / "rec"
    argv, sys.argv = sys.argv, ["render_stereo_cell.py", "--out", str(out), "--frames", "24",
                                "--background-frames", "2"]
    try:
        with pytest.raises(SystemExit) as done:
            runpy.run_path(str(REPO / "tools" / "render_stereo_cell.py"), run_name="__main__")
    finally:
        sys.argv = argv
    assert done.value.code == 0
    return out


def _depth_cell(rec: Path) -> CellConfig:
    cfg = load_cell_config(REPO / "configs" / "depth-cell.toml")
    return replace(cfg.with_source(rec),
                   perception=replace(cfg.perception, detector="keypoints2d",
                                      views=("cam01", "cam03")),
                   depth=replace(cfg.depth, background=str(rec / "background")))


class _Blind(Detector):
    """A pose stage that never finds anyone (the network missing the person)."""

    def detect(self, item: SourceItem) -> dict[str, ViewKeypoints]:
        return {}


@pytest.mark.slow
def test_replay_with_depth_guards_the_person_the_pose_stage_misses(stereo_recording: Path,
                                                                    tmp_path: Path) -> None:
    cfg = _depth_cell(stereo_recording)
    path = tmp_path / "depth.rrd"
    sinks: list[RerunSink] = []

    def make(scene: Scene) -> RerunSink:
        sinks.append(RerunSink(scene.robot, scene.source.rig, path=path))
        return sinks[0]

    seen = run_replay(cfg, max_frames=24, sink=make)
    sinks[0].close()
    assert seen.faults["depth_frames"] == 4 and seen.faults["depth_invalid"] == 0
    assert seen.watchdog["no_depth"] == 0  # depth arrives with the first hitboxes
    # the recorder takes the clouds from zenoh, as a live recorder node does
    rows = entity_rows(path)
    assert rows["/world/depth/cloud"] == 4
    assert rows["/world/depth/unexplained"] == 4 and rows["/world/depth/unknown"] == 4

    def blind(built: dict[str, Any]) -> None:
        built["perception"].detector = _Blind()

    missed = run_replay(cfg, max_frames=24, configure=blind)
    assert missed.faults["perception_no_subject"] == 12  # every 2nd of the 24 frames
    # Nobody perceived, yet the person is guarded: as unknown occupancy, unmeasured.
    assert missed.faults["depth_unexplained_frames"] == 4
    assert missed.decisions["closest_when_slowed"].get("unknown (unmeasured)", 0) > 0

    def no_depth(built: dict[str, Any]) -> None:
        built["perception"].depth = None  # the stereo stage stops (a camera gone)

    dark = run_replay(cfg, max_frames=24, configure=no_depth)
    moving = dark.watchdog["ok"] + dark.watchdog["limited"] + dark.watchdog["stopped"]
    assert moving == 0 and dark.watchdog["no_depth"] > 0  # a depth cell brakes without depth


def test_depth_runs_on_every_nth_frame() -> None:
    oakd = REPO / "datasets" / "stereodemo_oakd"
    if not (oakd / "selfie_left.png").is_file():
        pytest.skip("run `python datasets/build.py` (tools/setup.sh does)")
    import cv2

    from hri.pipeline.config import PerceptionConfig
    from perception.calibration import Rig, load_calibration
    from perception.depth.stage import DepthStage
    from perception.recording import RigFrame

    pair = load_calibration(oakd / "stereodemo_calibration.json")
    rig = Rig((replace(pair.cameras[0], name="pose"), *pair.cameras))
    views = {"left": cv2.imread(str(oakd / "selfie_left.png")),
             "right": cv2.imread(str(oakd / "selfie_right.png"))}
    node = PerceptionNode(PerceptionConfig(detector="keypoints2d"), rig, _Blind(),
                          depth=DepthStage(pair), depth_every=2)
    assert node.rig.names == ("pose",)  # the pair is no pose view
    got = [node.step(SourceItem(RigFrame(views=views, stamp_s=0.1 * k, frame_index=k), k))
           for k in range(5)]
    node.close()
    assert [r.depth is not None for r in got] == [True, False, True, False, True]
    assert node.counters.depth_frames == 3 and got[2].depth.cloud.stamp_s == 0.2  # type: ignore
    assert from_mapping({"depth": {**PAIR, "every": 3}}).depth.every == 3
    with pytest.raises(ConfigError, match=r"\[depth\].every is 0; accepted range"):
        from_mapping({"depth": {**PAIR, "every": 0}})
