"""Scenario people, perception model and task: bounds, no ground-truth leaks, determinism."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from control.arm.kinematics import tool_pose
from control.safety.regions import load_regions
from control.sim.oracle import true_capsules
from control.sim.person import PERSON_KINDS
from control.tasks.pick_place import pick_place_task
from hri.core.errors import ConfigError, InputDataError
from hri.evaluation.scenarios.people import coco_from_trc, generate, recorded_sequence
from hri.evaluation.scenarios.perception_model import ObservationFeed, PerceptionParams, observe
from hri.evaluation.scenarios.suite import make_specs, scenario_inputs

DT = 0.004


@pytest.mark.parametrize("kind", ["walker", "reacher", "leaner", "worker", "recorded"])
def test_people_stay_inside_the_acceleration_bounds_the_safety_model_assumes(kind: str) -> None:
    regions = load_regions()
    for seed in range(3):
        person = generate(kind, np.random.default_rng(seed), 12.0, DT)  # type: ignore[arg-type]
        caps = true_capsules([person])
        for v in (caps.v0, caps.v1):
            acc = np.linalg.norm(np.gradient(v, DT, axis=0), axis=2)[3:-3].max(axis=0)
            bound = regions.human_accels[caps.region]
            assert np.all(acc <= bound * 1.05), (kind, seed, acc - bound)


def test_walkers_and_reachers_move_at_the_drawn_speeds() -> None:
    speeds = [np.linalg.norm(generate("walker", np.random.default_rng(s), 12.0, DT)
                             .velocity[:, 1], axis=1).max() for s in range(8)]
    assert min(speeds) >= 0.45 and max(speeds) <= 2.05 and max(speeds) > 1.0


def test_recorded_person_is_the_real_trial_placed_in_the_cell() -> None:
    seq = recorded_sequence()
    assert seq.shape == (100, 18, 3)
    height = seq[0, :, 2].max() - seq[0, :, 2].min()
    assert 1.4 < height < 2.0
    p = generate("recorded", np.random.default_rng(0), 6.0, DT)
    assert p.keypoints[:, 1, 0].min() > 0.9  # stays on the far side of the table


def test_trc_without_the_needed_markers_is_refused() -> None:
    with pytest.raises(InputDataError, match="lacks markers"):
        coco_from_trc(("Nose", "Neck"), np.zeros((1, 2, 3)))
    with pytest.raises(ConfigError, match="unknown person kind"):
        generate("dancer", np.random.default_rng(0), 1.0, DT)  # type: ignore[arg-type]


def test_perception_delivers_the_past_with_noise_never_the_present() -> None:
    person = generate("walker", np.random.default_rng(3), 12.0, DT)
    params = PerceptionParams()
    obs = observe([person], params, np.random.default_rng(1), 12.0)
    delays = np.array([o.deliver_s - o.stamp_s for o in obs])
    assert delays.min() >= params.latency_min_s and delays.max() <= params.latency_max_s
    bound = params.noise_bound_sigmas * params.keypoint_sigma
    err_stamp, err_now, moving = [], [], []
    for o in obs:
        sk = o.skeletons[0]
        truth_then = person.keypoints[person.index(o.stamp_s)]
        truth_now = person.keypoints[person.index(o.deliver_s)]
        v = sk.valid
        assert np.all(np.linalg.norm(sk.keypoints[v] - truth_then[v], axis=1) <= bound + 1e-12)
        err_stamp.append(np.linalg.norm(sk.keypoints[v] - truth_then[v], axis=1).mean())
        err_now.append(np.linalg.norm(sk.keypoints[v] - truth_now[v], axis=1).mean())
        moving.append(np.linalg.norm(person.velocity[person.index(o.stamp_s), 1]) > 0.5)
    m = np.array(moving)
    assert m.sum() > 10
    # While the person walks, what the controller gets lags the truth of its own instant.
    assert np.mean(np.array(err_now)[m]) > np.mean(np.array(err_stamp)[m]) + 0.02
    # Missed frames and dropouts: fewer frames than captured.
    assert len(obs) < 12.0 * params.rate_hz


def test_noise_free_perception_is_exactly_the_truth_at_the_capture_stamp() -> None:
    person = generate("reacher", np.random.default_rng(5), 6.0, DT)
    params = PerceptionParams(keypoint_sigma=0.0, velocity_sigma=0.0, miss_prob=0.0,
                              keypoint_miss_prob=0.0, dropout_rate_hz=0.0)
    obs = observe([person], params, np.random.default_rng(0), 6.0)
    assert len(obs) == int(6.0 * params.rate_hz) + 1
    feed = ObservationFeed(obs)
    assert feed.latest(0.0) is None  # nothing has arrived at the first capture
    for o in obs[::10]:
        np.testing.assert_array_equal(o.skeletons[0].keypoints,
                                      person.keypoints[person.index(o.stamp_s)])
        latest = feed.latest(o.deliver_s)
        assert latest is not None and latest.stamp_s >= o.stamp_s


def test_perception_parameters_are_validated() -> None:
    with pytest.raises(ConfigError, match="miss_prob must lie in"):
        PerceptionParams(miss_prob=1.5)
    with pytest.raises(ConfigError, match="latency_s must be >= 0"):
        PerceptionParams(latency_s=-0.01)


def test_scenarios_are_deterministic_per_seed_and_new_per_seed() -> None:
    a = make_specs("standard", 5, 7)
    assert a == make_specs("standard", 5, 7)
    params = PerceptionParams()
    scenario_inputs.cache_clear()
    p1, o1, _ = scenario_inputs(a[0], params, DT)
    scenario_inputs.cache_clear()
    p2, o2, _ = scenario_inputs(dataclasses.replace(a[0]), params, DT)
    np.testing.assert_array_equal(p1[0].keypoints, p2[0].keypoints)
    np.testing.assert_array_equal(o1[5].hitboxes.p0, o2[5].hitboxes.p0)
    p3, _, _ = scenario_inputs(make_specs("standard", 1, 8)[0], params, DT)
    assert not np.array_equal(p1[0].keypoints[0], p3[0].keypoints[0])
    with pytest.raises(ConfigError, match="unknown suite"):
        make_specs("easy", 1, 0)


def test_every_kind_appears_in_the_standard_suite() -> None:
    kinds = {k for s in make_specs("standard", 60, 0) for k in s.kinds}
    assert kinds == set(PERSON_KINDS)


def test_pick_and_place_waypoints_put_the_tool_on_the_table_points() -> None:
    task = pick_place_task()
    for q, p in zip(task.waypoints, task.tool_points, strict=True):
        assert np.linalg.norm(tool_pose(task.robot, q)[:3, 3] - p) < 1e-4


# ---- measured perception profile ------------------------------------------------------------

from control.safety.profile import DEFAULT_PROFILE, load_profile, profile_from_json  # noqa: E402
from hri.core.messages import KEYPOINT_NAMES  # noqa: E402
from hri.evaluation.profile import build_profile, map_to_coco18, sample_errors, sample_latencies  # noqa: E402

EVAL_JOINTS = ["r_shoulder", "l_shoulder", "r_elbow", "l_elbow", "r_wrist", "l_wrist", "r_hip",
               "l_hip", "r_knee", "l_knee", "r_ankle", "l_ankle"]


def _eval_json(n: int = 40) -> dict[str, object]:
    # Frame f, joint j: error (f, j, 1000·j) mm; joint 4 (r_wrist) missing on even frames.
    frames = [[None if (j == 4 and f % 2 == 0) else [float(f), float(j), 1000.0 * j]
               for j in range(12)] for f in range(n)]
    return {"frames": n, "subject_found_frames": n, "rate_hz": 20.0,
            "error_vectors_mm": {"joints": EVAL_JOINTS, "frames": frames}}


E2E = {"frames_in": 100, "input_hz": 30.0, "latency_ms": {"n": 90, "p50": 1.0, "p99": 2.0},
       "stages_ms": {"perception": {"p50": 100.0, "p99": 180.0},
                     "safety": {"p50": 5.0, "p99": 20.0}}}


def test_unmapped_keypoints_take_the_nearest_measured_joints_error() -> None:
    ev = _eval_json(3)["error_vectors_mm"]
    assert isinstance(ev, dict)
    rows = [list(r) for r in ev["frames"]]
    rows[1][1] = None  # l_shoulder missing in frame 1
    err = map_to_coco18(rows, EVAL_JOINTS)
    k = {n: i for i, n in enumerate(KEYPOINT_NAMES)}
    np.testing.assert_allclose(err[0, k["r_eye"]], err[0, k["r_shoulder"]])
    np.testing.assert_allclose(err[0, k["l_ear"]], err[0, k["l_shoulder"]])
    np.testing.assert_allclose(err[2, k["nose"]],
                               0.5 * (err[2, k["r_shoulder"]] + err[2, k["l_shoulder"]]))
    assert np.isnan(err[1, k["neck"]]).all() and np.isnan(err[1, k["l_eye"]]).all()
    assert np.isfinite(err[1, k["r_ear"]]).all()
    with pytest.raises(InputDataError, match="unknown joints"):
        map_to_coco18([[None]], ["pelvis"])


def test_profile_is_built_from_the_measurements_and_read_back(tmp_path: object) -> None:
    prof_json = build_profile(_eval_json(), E2E, provenance={"command": "test"})
    k = {n: i for i, n in enumerate(KEYPOINT_NAMES)}
    # r_wrist missing in half of the frames; the latency from perception + safety stages.
    assert prof_json["missed_keypoint_rate"][k["r_wrist"]] == pytest.approx(0.5)
    lat = prof_json["latency"]
    assert lat["p50_s"] == pytest.approx(0.105) and lat["p99_s"] == pytest.approx(0.2)
    assert prof_json["miss_prob"] == pytest.approx(0.1)
    # Bound: the 95% quantile of the error norm [m] of each joint.
    norms = np.linalg.norm(map_to_coco18(
        _eval_json()["error_vectors_mm"]["frames"], EVAL_JOINTS), axis=2) * 1e-3  # type: ignore[index]
    assert prof_json["bound_m"][k["l_ankle"]] == pytest.approx(
        np.nanquantile(norms[:, k["l_ankle"]], 0.95), abs=1e-4)
    import json
    from pathlib import Path

    path = Path(str(tmp_path)) / "p.json"
    path.write_text(json.dumps(prof_json))
    prof = load_profile(path)
    assert prof.errors.shape == (40, 18, 3) and prof == load_profile(path)
    assert np.isnan(prof.errors[0, k["r_wrist"]]).all()
    assert prof.errors[3, k["r_elbow"]] == pytest.approx([0.003, 0.002, 2.0])
    with pytest.raises(InputDataError, match="schema"):
        profile_from_json(prof_json | {"schema": "x"})
    with pytest.raises(InputDataError, match="error_vectors_mm"):
        build_profile({"frames": 1}, None, provenance={})


def test_sampled_errors_are_whole_runs_of_consecutive_measured_frames() -> None:
    prof = profile_from_json(build_profile(_eval_json(), None, provenance={}))
    draws = sample_errors(prof, np.random.default_rng(1), 200, 30.0)
    src = np.rint(draws[:, 2, 0] * 1e3).astype(int)  # r_shoulder dx = source frame index
    steps = np.diff(src)
    run = int(round(prof.run_s * 30.0))
    # Within a run the 60 Hz samples advance 2 per 30 Hz frame; runs start anew.
    assert np.all((steps == 2) | (np.arange(1, 200) % run == 0))
    assert len(set(src[::run])) > 10
    lat = sample_latencies(prof, np.random.default_rng(2), 4000)
    assert lat.min() >= prof.latency_min_s and lat.max() <= prof.latency_max_s


def test_perception_from_the_profile_carries_its_errors_and_bounds() -> None:
    prof = load_profile(DEFAULT_PROFILE)
    person = generate("worker", np.random.default_rng(0), 2.0, DT)
    params = PerceptionParams(profile=prof)
    obs = observe([person], params, np.random.default_rng(3), 2.0)
    assert obs and all(o.deliver_s - o.stamp_s >= prof.latency_min_s - 1e-12 for o in obs)
    flat = prof.errors.reshape(len(prof.errors), -1)
    sig = prof.bounds(np.arange(len(prof.errors))) / params.noise_bound_sigmas
    for o in obs[:20]:
        sk = o.skeletons[0]
        truth = person.keypoints[person.index(o.stamp_s)]
        err = np.where(sk.valid[:, None], sk.keypoints - truth, np.nan).reshape(-1)
        # Every perceived frame's error is one measured frame's (missing joints invalid), and
        # it reports that frame's bound.
        hit = np.all(np.isclose(flat, err[None], atol=1e-9) | np.isnan(err)[None], axis=1)
        assert hit.any()
        reported = np.sqrt(sk.covariance[:, 0, 0])
        assert any(np.allclose(reported[sk.valid], sig[f][sk.valid])
                   for f in np.flatnonzero(hit))
    assert PerceptionParams(profile=prof).summary()["mode"] == "profile"
