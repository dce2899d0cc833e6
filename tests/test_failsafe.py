"""Fail-safe: late, missing, invalid or disordered perception, corrupt frames, a stalled camera
and a jumping clock are detected, reported, and the arm is stopped or slowed — never a crash."""

from __future__ import annotations

import json
import math
import shutil
from dataclasses import replace
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pytest

from control.arm.robot import Robot
from control.arm.robots import get_robot
from control.safety.hitboxes import HitboxModel
from hri.core.messages import ArmState, Skeleton3D, SkeletonSet
from hri.pipeline.config import CellConfig, ControllerConfig, SafetyConfig
from hri.pipeline.faults import LinkFaults
from hri.pipeline.nodes.controller import ControllerNode, task_path
from hri.pipeline.nodes.safety import safety_params
from hri.pipeline.nodes.source import CameraSource
from hri.pipeline.replay import Cell, run_replay
from perception.recording import open_recording

REPO = Path(__file__).resolve().parents[1]
BALANCING = REPO / "datasets" / "pose2sim_balancing"
needs_balancing = pytest.mark.skipif(
    not (BALANCING / "videos" / "cam04.mp4").is_file(),
    reason="run `python datasets/build.py` (tools/setup.sh does) to build the videos")


def close_cell(rule: str = "hri") -> CellConfig:
    """The arm 0.7 m from the person's hips: its task sweeps through where they reach.

    The task is the fixed joint-space sweep (``kind = "waypoints"``), not the planned blocks
    task, whose table is beside the arm: the sweep is what makes the unguarded arm hit them.
    Perception at 10 Hz (every 6th frame): a dropped or late set then ages the data past the
    limit, which is what these tests inject.
    """
    cfg = CellConfig()
    return replace(cfg, perception=replace(cfg.perception, detector="keypoints2d",
                                           views=("cam01", "cam03"), every=6,
                                           network_every=1),
                   robot=replace(cfg.robot, offset_m=(0.7, 0.0, 0.0)),
                   task=replace(cfg.task, kind="waypoints"),
                   safety=replace(cfg.safety, rule=rule))  # type: ignore[arg-type]


@needs_balancing
def test_dropped_delayed_reordered_perception_causes_no_violation() -> None:
    # Without guarding, this scene has the arm run into the person: the oracle can fire.
    unguarded = run_replay(close_cell("unguarded"), max_frames=150)
    assert unguarded.violations >= 1
    assert unguarded.faults["oracle_violations"].get("separation", 0) >= 1
    # the pipeline's oracle judges the arm's speed towards each capsule too, as the suite's
    assert unguarded.faults["oracle_violations"].get("separation-directed", 0) >= 1
    injected: dict[str, Any] = {}

    def faults(built: dict[str, Any]) -> None:
        link: LinkFaults[Any] = LinkFaults(np.random.default_rng(7), drop=0.3, delay_max=3,
                                           reorder=True)
        built["safety"].link_faults = link
        injected["link"] = link

    guarded = run_replay(close_cell("hri"), max_frames=150, configure=faults)
    link = injected["link"]
    assert link.dropped >= 3 and link.delayed >= 3
    assert guarded.violations == 0
    assert guarded.faults["oracle_violations"] == {}  # no S_p, head or contact-speed onset
    # the damage was seen: data went stale (brake) or arrived older than what was in use
    assert guarded.watchdog["stale"] + guarded.faults["hitboxes_late_dropped"] > 0
    assert guarded.stopped_s > 0.0


@needs_balancing
def test_close_cell_hri_keeps_separation_at_true_speeds() -> None:
    # The per-region oracle (S_p at the TRUE speeds and positions, issue 5) never fires for the
    # hri rule on the real perception, although the person comes into contact with the arm:
    # they walk into it while it stands braked, which must not knock it into motion.
    guarded = run_replay(close_cell("hri"), max_frames=150)
    assert guarded.faults["oracle_violations"] == {}
    assert guarded.violations == 0
    assert guarded.faults["contact_cycles"] > 0  # the scene is close: the person touches it
    assert guarded.stopped_s > 0.0


def _controller_node(robot: Robot, cfg: SafetyConfig, **kw: Any) -> ControllerNode:
    """A controller whose arm sweeps between two poses (the decider needs the task)."""
    q = np.array([0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.8])
    sweep = np.stack([q, q + np.array([0.4, 0.2, 0.0, 0.2, 0.0, 0.0, 0.0])])
    return ControllerNode(robot, cfg, safety_params(cfg, ControllerConfig()),
                          path=task_path(robot, sweep, ControllerConfig()), **kw)


def _controller(watch: tuple[str, ...] = ()) -> tuple[ControllerNode, Skeleton3D]:
    robot = get_robot("panda")
    cfg = SafetyConfig()
    ctl = _controller_node(robot, cfg, watch=watch)
    q = np.array([0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.8])
    ctl.offer_arm_state(ArmState(stamp_s=0.0, q=q, qd=np.zeros(7)))
    kp = np.tile([2.5, 0.0, 1.0], (18, 1)) + np.random.default_rng(0).normal(0, 0.1, (18, 3))
    person = Skeleton3D(track_id=1, stamp_s=1.0, frame_index=0, keypoints=kp,
                        covariance=np.tile(np.eye(3) * 1e-4, (18, 1, 1)),
                        velocity=np.zeros((18, 3)), confidence=np.ones(18),
                        valid=np.ones(18, dtype=bool))
    return ctl, person


def _hitboxes(person: Skeleton3D, stamp: float) -> Any:
    sk = replace(person, stamp_s=stamp)
    return HitboxModel().from_skeletons([sk], stamp).to_message()


def test_clock_jumps_are_detected_and_brake() -> None:
    ctl, person = _controller()
    ctl.offer_hitboxes(_hitboxes(person, 1.0))
    assert not ctl.step(1.05).command.brake  # a person 2.5 m away: the arm may move
    back = ctl.step(0.2)  # the clock jumped back
    assert back.watchdog == "clock_jump" and back.command.brake
    assert ctl.counters.clock_jumps == 1 and "clock went back" in ctl.counters.events[0]
    ahead = ctl.step(9.0)  # ... and forwards: the same data is now far too old
    assert ahead.watchdog == "stale" and ahead.command.brake


def test_perception_that_stops_arriving_brakes_after_the_age_limit() -> None:
    ctl, person = _controller()
    ctl.offer_hitboxes(_hitboxes(person, 1.0))
    limit = ctl.params.max_perception_age_s
    assert not ctl.step(1.0 + limit - 0.01).command.brake
    late = ctl.step(1.0 + limit + 0.01)
    assert late.watchdog == "stale" and late.command.brake and late.command.time_scale == 0.0
    assert late.age_s == pytest.approx(limit + 0.01)


def test_no_arm_state_or_no_perception_yet_means_brake() -> None:
    robot = get_robot("panda")
    cfg = SafetyConfig()
    ctl = _controller_node(robot, cfg, watch=())
    assert ctl.step(0.0).watchdog == "no_arm_state"
    ctl.offer_arm_state(ArmState(stamp_s=0.0, q=np.zeros(7), qd=np.zeros(7)))
    out = ctl.step(0.01)
    assert out.watchdog == "no_data" and out.command.brake


def test_lost_liveliness_brakes_within_one_cycle() -> None:
    with Cell.loopback("failsafe", names=("perception", "safety", "controller")) as cell:
        robot = get_robot("panda")
        cfg = SafetyConfig()
        ctl = _controller_node(robot, cfg, node=cell.nodes["controller"])
        try:
            assert ctl.wait_health("perception", True, 5.0)
            assert ctl.wait_health("safety", True, 5.0)
            _, person = _controller()
            ctl.offer_arm_state(ArmState(stamp_s=0.0, q=np.array(
                [0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.8]), qd=np.zeros(7)))
            ctl.offer_hitboxes(_hitboxes(person, 1.0))
            assert not ctl.step(1.05).command.brake
            cell.tokens[0].close()  # perception's token: the node is gone
            assert ctl.wait_health("perception", False, 5.0)
            out = ctl.step(1.06)  # the very next cycle
            assert out.watchdog == "missing" and out.command.brake
        finally:
            ctl.close()


@needs_balancing
def test_corrupt_frames_are_skipped_reported_and_the_arm_brakes(tmp_path: Path) -> None:
    views = ("cam01", "cam03")
    n, bad = 40, range(12, 24)
    root = tmp_path / "rec"
    meta = json.loads((BALANCING / "recording.json").read_text())
    rec = open_recording(BALANCING, views=list(views))
    for v in views:
        (root / "videos" / v).mkdir(parents=True)
    for f in rec.frames(stop=n):
        for v in views:
            img = f.views[v]
            if v == "cam03" and f.frame_index in bad:
                img = img[: img.shape[0] // 2]  # a damaged frame: wrong size
            cv2.imwrite(str(root / "videos" / v / f"{f.frame_index:04d}.jpg"), img)
    meta.update(views=list(views), frame_count=n,
                videos={v: f"videos/{v}/%04d.jpg" for v in views})
    meta.pop("sha256", None)
    meta["keypoints2d"]["dirs"] = {v: f"keypoints2d/{v}" for v in views}
    (root / "recording.json").write_text(json.dumps(meta))
    shutil.copy(BALANCING / "calibration.toml", root / "calibration.toml")
    (root / "keypoints2d").symlink_to(BALANCING / "keypoints2d")
    (root / "reference").symlink_to(BALANCING / "reference")
    cfg = replace(close_cell("hri"), source=replace(CellConfig().source, path=root,
                                                     loop="none"))
    summary = run_replay(cfg, max_frames=n)
    assert summary.faults["source_skipped"] == len(bad)
    assert "frames 12..23 skipped by the reader" in summary.faults["source_notes"][0]
    assert summary.frames == 5  # 0, 6, 24, 30, 36: frames 12 and 18 never came
    assert summary.watchdog["stale"] > 0  # the gap aged perception past its limit: brake
    assert summary.violations == 0


@needs_balancing
def test_a_camera_that_stops_delivering_is_reported_and_the_source_ends() -> None:
    rec = open_recording(BALANCING, views=["cam01", "cam03"])
    t = [0.0]

    def clock() -> float:
        t[0] += 0.05
        return t[0]

    # The videos play as "cameras" and then end: the devices stop delivering.
    src = CameraSource([str(rec.info.videos["cam01"]), str(rec.info.videos["cam03"])],
                       ["cam01", "cam03"], rec.rig, stall_s=0.5, clock=clock, give_up_s=1.0)
    items = list(src)
    assert len(items) == rec.info.frame_count
    assert sorted(src.report.stalled_views) == ["cam01", "cam03"]
    assert any("delivered nothing" in n for n in src.report.notes)
    assert "the source stops" in src.report.notes[-1]
    assert all(math.isfinite(i.frame.stamp_s) for i in items)


def test_fault_link_parameters_are_checked() -> None:
    from hri.core.errors import ConfigError

    with pytest.raises(ConfigError, match=r"drop probability 1.0; accepted: \[0, 1\)"):
        LinkFaults(np.random.default_rng(0), drop=1.0)


def test_withheld_frames_do_not_claim_an_empty_cell() -> None:
    from hri.core.errors import InputDataError
    from hri.pipeline.config import PerceptionConfig
    from hri.pipeline.nodes.perception import Detector, PerceptionNode, ViewKeypoints
    from hri.pipeline.nodes.source import SourceItem
    from perception.recording import RigFrame

    class Broken(Detector):
        def detect(self, item: SourceItem) -> dict[str, ViewKeypoints]:
            raise InputDataError("image has dtype float64; expected uint8 BGR (H, W, 3)")

    rig = open_recording(BALANCING, views=["cam01", "cam03"]).rig if \
        (BALANCING / "videos" / "cam04.mp4").is_file() else None
    if rig is None:
        pytest.skip("needs the Balancing recording")
    node = PerceptionNode(PerceptionConfig(), rig, Broken())
    item = SourceItem(RigFrame(views={}, stamp_s=0.0, frame_index=0), 0)
    result = node.step(item)
    assert node.counters.failures == 1 and node.counters.withheld == 1
    assert "expected uint8" in node.counters.notes[0]
    assert isinstance(result.skeletons, SkeletonSet)
