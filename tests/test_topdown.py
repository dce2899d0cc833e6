"""The top-down keypoint stage: crops of the associated people through MoveNet in the pipeline."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from hri.core.errors import InputDataError
from hri.core.messages import KEYPOINT_NAMES
from perception.association import Group
from perception.builder import RunOptions, config_json, make_estimators, make_top_down
from perception.people import PROFILES, PeopleConfig, PeoplePipeline, PeopleResult
from perception.pose.movenet import KeypointNet, MoveNetOnnx, TopDownEstimator
from perception.recording import TRC_TO_COCO18, RigFrame, open_recording
from perception.topdown import balance, crop_jobs, crop_targets, keypoint_extent
from perception.tracking import BoxTrack

ROOT = Path(__file__).resolve().parents[1]
REC = ROOT / "datasets" / "pose2sim_balancing"
MOVENET = PROFILES["fast"]


def run(views: tuple[str, ...], frames: list[RigFrame], config: PeopleConfig = MOVENET,
        top_down: list[TopDownEstimator] | None = None
        ) -> tuple[PeoplePipeline, list[PeopleResult]]:
    rec = open_recording(REC, views=views)
    opts = RunOptions(threads=1, workers=2, config=config)
    with PeoplePipeline(rec.rig, make_estimators(opts), config,
                        top_down=make_top_down(opts) if top_down is None else top_down) as pipe:
        return pipe, [pipe.step(f) for f in frames]


def subject_errors_m(views: tuple[str, ...], results: list[PeopleResult],
                     frames: list[RigFrame]) -> list[float]:
    rec = open_recording(REC, views=views)
    names, ref = rec.reference_world()
    medians = []
    for r, f in zip(results, frames, strict=True):
        subj = next(s for s in r.skeletons.skeletons if s.track_id == r.subject_id)
        errs = [np.linalg.norm(subj.keypoints[KEYPOINT_NAMES.index(c)]
                               - ref[f.frame_index, names.index(t)])
                for t, c in TRC_TO_COCO18.items() if subj.valid[KEYPOINT_NAMES.index(c)]]
        assert len(errs) >= 8
        medians.append(float(np.median(errs)))
    return medians


@pytest.fixture(scope="module")
def two_view_frames() -> list[RigFrame]:
    return list(open_recording(REC, views=("cam01", "cam04")).frames(stop=6))


@pytest.fixture(scope="module")
def two_views(two_view_frames: list[RigFrame]) -> tuple[PeoplePipeline, list[PeopleResult]]:
    return run(("cam01", "cam04"), two_view_frames)


def test_the_subject_is_measured_from_crops_in_both_views(
        two_views: tuple[PeoplePipeline, list[PeopleResult]],
        two_view_frames: list[RigFrame]) -> None:
    pipe, results = two_views
    ids = {r.subject_id for r in results}
    assert len(ids) == 1 and None not in ids
    # frame 0: no tracks, the finder sees both views; from frame 1 the subject (associated
    # across the two views) is cropped in both, the bystander cam01 alone sees is not
    assert [set(r.network_views) for r in results[:2]] == [{"cam01", "cam04"}, set()]
    assert pipe.counters["crops"] == 2 * (len(results) - 1)
    assert pipe.counters["crop_failures"] == 0
    assert len(pipe.trackers["cam01"].tracks) == 2  # the bystander rides on KCF
    # the filter needs a few frames; the full eval reports the real figure
    assert max(subject_errors_m(("cam01", "cam04"), results, two_view_frames)[2:]) < 0.08


class Flaky(KeypointNet):
    """A crop network that fails on every other call, in turns raising and returning junk."""

    name = "flaky"

    def __init__(self, net: KeypointNet) -> None:
        self.net, self.input_size, self.calls = net, net.input_size, 0

    def _run(self, crop_nhwc: np.ndarray) -> np.ndarray:
        self.calls += 1
        if self.calls % 4 == 1:
            raise RuntimeError("the accelerator went away")
        if self.calls % 4 == 3:
            return np.zeros((1, 1, 17, 3), np.float32)  # nothing scores: an empty crop
        return self.net._run(crop_nhwc)


def test_a_failing_crop_network_is_counted_and_skipped(
        two_view_frames: list[RigFrame]) -> None:
    net = MoveNetOnnx("thunder", threads=1)
    flaky = [Flaky(net), Flaky(net)]
    pipe, results = run(("cam01", "cam04"), two_view_frames,
                        top_down=[TopDownEstimator(f, MOVENET.crop) for f in flaky])
    assert pipe.counters["crops"] == 10 == sum(f.calls for f in flaky)
    # every call that raised or scored nothing is a counted failure; never a crash
    failed = sum(len([c for c in range(1, f.calls + 1) if c % 2 == 1]) for f in flaky)
    assert pipe.counters["crop_failures"] == failed >= 4
    assert all(r.skipped == "" for r in results)
    # KCF carries a track whose crop failed, so the subject is never lost
    assert all(any(s.track_id == r.subject_id for s in r.skeletons.skeletons) for r in results)


def test_people_leaving_and_coming_back_keep_their_id(
        two_view_frames: list[RigFrame]) -> None:
    # frames 2-3 black (everyone out of sight): the crops find nobody, the finder re-detects
    # on the following frames and the subject comes back with its id
    black = [replace(f, views={v: np.zeros_like(im) for v, im in f.views.items()})
             if f.frame_index in (2, 3) else f for f in two_view_frames]
    pipe, results = run(("cam01", "cam04"), black)
    assert pipe.counters["crop_failures"] >= 2
    first, last = results[1].subject_id, results[-1].subject_id
    assert first is not None and last == first
    assert any(s.track_id == last for s in results[-1].skeletons.skeletons)


def test_four_views_never_take_the_bystander_for_the_subject() -> None:
    views = ("cam01", "cam02", "cam03", "cam04")
    frames = list(open_recording(REC, views=views).frames(stop=4))
    pipe, results = run(views, frames)
    assert len({r.subject_id for r in results}) == 1
    assert max(subject_errors_m(views, results, frames)[1:]) < 0.1
    # the bystander, seen by cam01 and cam02, is a person of its own, cropped too
    assert max(len(r.skeletons.skeletons) for r in results) == 2
    assert pipe.counters["crop_failures"] == 0


def test_movenet_keypoints_need_their_crop_networks() -> None:
    rec = open_recording(REC, views=("cam01", "cam04"))
    opts = RunOptions(threads=1, workers=1, config=MOVENET)
    with pytest.raises(InputDataError, match="needs one top-down estimator per pose estimator"):
        PeoplePipeline(rec.rig, make_estimators(opts), MOVENET)
    with pytest.raises(InputDataError, match="accepted: 'openpose', 'movenet'"):
        PeopleConfig(keypoints="heatmaps")  # type: ignore[arg-type]


def test_the_crop_precision_is_the_runs_unless_set() -> None:
    default = RunOptions(workers=1, config=MOVENET)
    assert default.keypoint_precision == default.precision
    assert make_top_down(replace(default, precision="f32"))[0].net.precision_used == "f32"
    int8 = replace(default, crop_precision="int8")
    assert [t.net.precision_used for t in make_top_down(int8)] == ["int8"]
    assert config_json(int8)["crop_precision"] == "int8"
    assert config_json(int8)["precision"] == default.precision  # the finder's stays
    with pytest.raises(InputDataError, match="'int8' runs on the 'openvino' backend only"):
        make_top_down(replace(int8, backend="onnx"))
    with pytest.raises(InputDataError, match="crop_precision 'int4'; accepted: 'f32', 'bf16'"):
        RunOptions(crop_precision="int4")  # type: ignore[arg-type]


def _track(track_id: int, pts: list[tuple[float, float]] | None) -> BoxTrack:
    kp = np.full((18, 2), np.nan)
    conf = np.zeros(18)
    for i, p in enumerate(pts or []):
        kp[i], conf[i] = p, 0.9
    return BoxTrack(track_id, (0.0, 0.0, 1.0, 1.0), kp, conf, kcf=None)


def test_crop_targets_are_the_people_association_tied_to_a_track_or_a_second_view() -> None:
    views = ("a", "b")
    groups = [Group({0: 0, 1: 1}, None),  # two views, a new person
              Group({0: 1}, 7),  # one view, but a 3D track
              Group({1: 0}, None)]  # one view alone: not cropped
    targets = crop_targets(views, groups, [[10, 11], [20, 21]])
    assert targets == {"a": {10, 11}, "b": {21}}
    tracks = {"a": [_track(10, [(5, 5), (9, 20)]), _track(11, [(1, 1)])],
              "b": [_track(20, [(1, 1), (2, 2)]), _track(21, [(3, 4), (30, 40)])]}
    jobs = crop_jobs(views, tracks, targets)
    # track 11 has one keypoint only (no box); 20 is not a target
    assert [(j.view, j.track_id, j.box) for j in jobs] == [
        ("a", 10, (5.0, 5.0, 9.0, 20.0)), ("b", 21, (3.0, 4.0, 30.0, 40.0))]
    assert keypoint_extent(_track(1, None)) is None


def test_jobs_are_balanced_longest_first() -> None:
    shares = balance([2.0, 1.0, 1.0, 1.0], 2)
    assert shares == [[0], [1, 2, 3]] or shares == [[0, 3], [1, 2]]
    loads = [sum([2.0, 1.0, 1.0, 1.0][i] for i in s) for s in shares]
    assert max(loads) <= 3.0
    assert balance([1.0, 1.0], 1) == [[0, 1]]
    assert sorted(i for s in balance([1.0] * 5, 3) for i in s) == [0, 1, 2, 3, 4]


def test_the_cell_config_picks_the_keypoint_source() -> None:
    from hri.core.errors import ConfigError
    from hri.pipeline.config import PerceptionConfig, from_mapping
    from hri.pipeline.nodes.perception import run_options
    from perception.people import KEYPOINT_SOURCES

    # one default: the cell's is the pipeline's
    assert PerceptionConfig().keypoints == PeopleConfig().keypoints == "movenet"
    cfg = from_mapping({"perception": {"keypoints": "openpose"}})
    assert cfg.perception.keypoints == "openpose"
    people = run_options(cfg.perception).config
    assert people.keypoints == "openpose" and people.fix_left_right
    assert people.triangulation == PROFILES["openpose"].triangulation
    assert run_options(PerceptionConfig()).config.keypoints == "movenet"
    with pytest.raises(ConfigError, match=r"\[perception\].keypoints is 'blazepose'; accepted: "
                                          "'movenet', 'openpose'"):
        from_mapping({"perception": {"keypoints": "blazepose"}})
    assert set(KEYPOINT_SOURCES) == {"movenet", "openpose"}
