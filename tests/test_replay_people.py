"""Replays report the people they tracked; a recording without reference places the arm itself."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from bodies import STANDING

from hri.core.errors import ConfigError
from hri.core.messages import Skeleton3D
from hri.pipeline.config import CellConfig, RobotConfig
from hri.pipeline.people_tally import PeopleTally
from hri.pipeline.placement import MIN_CLEARANCE_M, OpeningPeople, place_beside_people
from hri.pipeline.replay import run_replay
from hri.pipeline.summary import Summary

REPO = Path(__file__).resolve().parents[1]
BALANCING = REPO / "datasets" / "pose2sim_balancing"
MULTI = REPO / "datasets" / "pose2sim_multiperson"
built = pytest.mark.skipif(
    not (BALANCING / "videos" / "cam04.mp4").is_file()
    or not (MULTI / "videos" / "cam04.mp4").is_file(),
    reason="run `python datasets/build.py` (tools/setup.sh does) to build the videos")


def person(track: int, shift: tuple[float, float, float]) -> Skeleton3D:
    kp = STANDING + np.asarray(shift)
    return Skeleton3D(track_id=track, stamp_s=0.0, frame_index=0, keypoints=kp,
                      covariance=np.tile(np.eye(3) * 1e-4, (18, 1, 1)),
                      velocity=np.zeros((18, 3)), confidence=np.ones(18),
                      valid=np.ones(18, dtype=bool))


def test_tally_counts_tracks_crowds_and_subject_switches() -> None:
    tally = PeopleTally()
    ref, valid = STANDING, np.ones(18, dtype=bool)
    far = (3.0, 0.0, 0.0)
    tally.add([person(1, (0.02, 0, 0)), person(2, far)], ref, valid)
    tally.add([person(1, (0.05, 0, 0))], ref, valid)
    tally.add([person(2, far), person(3, (0.01, 0, 0)), person(4, (0, 3, 0))], ref, valid)
    tally.add([], ref, valid)
    tally.add([person(2, (0.4, 0, 0))], ref, valid)  # nobody within 0.3 m: subject missed
    d = tally.as_dict()
    assert d["tracks_started"] == 4 and d["max_simultaneous"] == 3
    assert d["per_frame_median"] == 1.0 and d["frames"] == 5
    assert d["track_frames"] == {"1": 2, "2": 3, "3": 1, "4": 1}
    assert (d["id_switches"], d["subject_found_frames"], d["subject_track_ids"]) == (1, 3, [1, 3])
    assert "ID switches 1" in PeopleTally.text(d)


def test_tally_without_reference_counts_no_switches() -> None:
    tally = PeopleTally()
    tally.add([person(5, (0, 0, 0))])
    d = tally.as_dict()
    assert d["tracks_started"] == 1 and "id_switches" not in d


def opening(*hips: tuple[float, float]) -> OpeningPeople:
    h = np.array([[x, y, 1.0] for x, y in hips])
    points = np.concatenate([STANDING - STANDING[8] + p for p in h])  # r_hip at each hip
    return OpeningPeople(h, points, frames=10, seconds=1.0)


def test_arm_stands_at_the_offset_from_the_people_and_faces_them() -> None:
    robot = place_beside_people(RobotConfig(offset_m=(0.0, 1.5, 0.0)),
                                opening((0.0, 0.0), (1.0, 0.0)), "mine")
    T = robot.T_world_base
    np.testing.assert_allclose(T[:3, 3], [0.5, 1.5, 0.0], atol=1e-12)
    np.testing.assert_allclose(T[:3, 0], [0.0, -1.0, 0.0], atol=1e-12)  # x axis to the centre


def test_placement_is_refused_in_one_line_naming_robot() -> None:
    with pytest.raises(ConfigError, match=r"^\[robot\] placement.*nobody was perceived") as e:
        place_beside_people(RobotConfig(), OpeningPeople(np.zeros((0, 3)), np.zeros((0, 3)),
                                                         6, 1.0), "mine")
    assert "\n" not in str(e.value)
    # the second person stands where the offset from the centre puts the base
    with pytest.raises(ConfigError, match=rf"^\[robot\] placement.*offset_m = \[0.0, 1.0, 0.0\]"
                                          rf".*at least {MIN_CLEARANCE_M} m") as e:
        place_beside_people(RobotConfig(offset_m=(0.0, 1.0, 0.0)),
                            opening((0.0, 0.0), (0.0, 2.0)), "mine")
    assert "\n" not in str(e.value)


def test_summary_does_not_print_zero_violations_without_ground_truth() -> None:
    s = Summary(frames=1, skeleton_rate_hz=1.0, latency_ms={"p50": 1.0, "p99": 2.0},
                violations=None, min_separation_m=math.inf, task_cycles=0, slowed_s=0.0,
                stopped_s=0.0, play_s=1.0, control_cycles=1, source_frames=1, watchdog={},
                faults={"oracle_violations": {}},
                people={"tracks_started": 2, "max_simultaneous": 2, "per_frame_median": 2.0,
                        "track_frames": {"0": 1, "1": 1}, "frames": 1})
    text = s.text()
    assert "violations            0" not in text and "not judged" in text
    assert "2 tracks started, at most 2 at once" in text
    assert json.loads(s.to_json())["violations"] is None


@built
def test_replay_with_reference_reports_one_tracked_subject() -> None:
    cfg = CellConfig()
    cfg = replace(cfg, perception=replace(cfg.perception, detector="keypoints2d",
                                          views=("cam01", "cam03")))
    s = run_replay(cfg, max_frames=36)
    p = s.people
    assert (p["frames"], p["tracks_started"], p["max_simultaneous"]) == (18, 1, 1)
    # video frame 0 has no keypoint file (the videos are a frame behind them)
    assert p["id_switches"] == 0 and p["subject_found_frames"] == 17
    assert s.violations == 0 and s.robot_base["placement"] == "reference"


@built
def test_recording_without_reference_places_the_arm_beside_the_people_perceived() -> None:
    cfg = CellConfig().with_source(MULTI)
    s = run_replay(cfg, max_frames=24)
    assert s.violations is None and "not judged" in s.text()
    assert s.robot_base["placement"] == "perceived"
    assert s.people["max_simultaneous"] == 2 and s.people["tracks_started"] >= 2
    assert s.people["frames"] == 12 and "id_switches" not in s.people
    # beside them, not inside them: the perceived gap stays positive
    assert s.decisions["perceived_gap_m"]["p1"] > 0.0
    bad = replace(cfg, robot=replace(cfg.robot, offset_m=(0.0, 0.0, 0.0)))
    with pytest.raises(ConfigError, match=r"^\[robot\] placement = \"beside-person\": recording "
                                          "'pose2sim_multiperson' has no reference skeleton"):
        run_replay(bad, max_frames=6)
