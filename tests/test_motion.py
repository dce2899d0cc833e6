from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.typing import NDArray

from hri.core.errors import InputDataError
from hri.evaluation.motion import FlowSamples, fit_noise
from perception.calibration import CameraModel
from perception.kalman import KalmanParams, KeypointKalman
from perception.motion import (
    Displacement,
    FlowNoise,
    KeypointFlow,
    MotionParams,
    MotionStage,
    carry_keypoints,
    carry_tracks,
    displacements,
    flow_noise_from_json,
    flow_velocity,
    follow,
    grey_image,
    load_flow_noise,
    projection_jacobian,
)

ROOT = Path(__file__).resolve().parents[1]


def _camera(name: str, yaw: float, dist: tuple[float, ...] = (0.05, -0.01, 0.001, 0.0)
            ) -> CameraModel:
    """A camera 4 m from the origin looking at it, turned by yaw about the vertical."""
    c, s = np.cos(yaw), np.sin(yaw)
    # optical axis towards the origin, image y down (world z up)
    z = -np.array([c, s, 0.0])
    x = np.array([-s, c, 0.0])
    y = np.cross(z, x)
    R = np.stack([x, y, z])
    centre = 4.0 * np.array([c, s, 0.0]) + np.array([0.0, 0.0, 1.0])
    K = np.array([[420.0, 0.0, 136.0], [0.0, 420.0, 240.0], [0.0, 0.0, 1.0]])
    return CameraModel(name, K, np.array(dist), R, -R @ centre, (272, 480))


def _ideal(cam: CameraModel, p: np.ndarray) -> np.ndarray:
    h = np.c_[p, np.ones(len(p))] @ cam.P.T
    out: np.ndarray = h[:, :2] / h[:, 2:]
    return out


Image = NDArray[np.uint8]


def _texture(rng: np.random.Generator, h: int = 480, w: int = 272) -> Image:
    img = rng.integers(0, 255, size=(h // 4, w // 4)).astype(np.uint8)
    return np.asarray(cv2.GaussianBlur(cv2.resize(img, (w, h), interpolation=cv2.INTER_CUBIC),
                                       (0, 0), 1.5), dtype=np.uint8)


def _bgr(img: Image) -> Image:
    return np.asarray(cv2.cvtColor(img, cv2.COLOR_GRAY2BGR), dtype=np.uint8)


def _shift(img: Image, dx: float, dy: float) -> Image:
    M = np.array([[1.0, 0.0, dx], [0.0, 1.0, dy]])
    return np.asarray(cv2.warpAffine(img, M, (img.shape[1], img.shape[0]),
                                     flags=cv2.INTER_CUBIC, borderMode=cv2.BORDER_REFLECT),
                      dtype=np.uint8)


def test_projection_jacobian_matches_finite_differences() -> None:
    rng = np.random.default_rng(0)
    cam = _camera("a", 0.3)
    p = rng.normal(scale=0.4, size=(20, 3)) + [0.0, 0.0, 1.0]
    J = projection_jacobian(cam, p)
    eps = 1e-6
    for k in range(3):
        d = np.zeros(3)
        d[k] = eps
        fd = (_ideal(cam, p + d) - _ideal(cam, p - d)) / (2 * eps)
        np.testing.assert_allclose(J[:, :, k], fd, rtol=1e-5, atol=1e-4)
    behind = projection_jacobian(cam, np.array([[8.0, 2.4, 1.0]]))  # behind the camera
    assert np.isnan(behind).all()


@settings(max_examples=15, deadline=None)
@given(dx=st.floats(-6.0, 6.0), dy=st.floats(-6.0, 6.0), seed=st.integers(0, 1000))
def test_flow_measures_a_known_image_shift(dx: float, dy: float, seed: int) -> None:
    rng = np.random.default_rng(seed)
    a = _texture(rng)
    b = _shift(a, dx, dy)
    pts = rng.uniform([60, 80], [210, 400], size=(12, 2))
    end, ok = follow(a, b, pts, MotionParams())
    assert ok.mean() > 0.8
    err = np.linalg.norm(end[ok] - pts[ok] - [dx, dy], axis=1)
    assert np.median(err) < 0.1 and err.max() < 0.25  # LK and cubic resampling, sub-pixel
    assert np.isnan(end[~ok]).all()


def test_textureless_and_occluded_windows_are_rejected() -> None:
    rng = np.random.default_rng(1)
    a = _texture(rng)
    a[:, :100] = 128  # a flat wall: no gradient for LK to lock on
    b = _shift(a, 2.0, 1.0)
    b[300:360, 180:240] = _texture(np.random.default_rng(99))[300:360, 180:240]  # occluder
    pts = np.array([[50.0, 200.0], [60.0, 100.0], [210.0, 330.0], [150.0, 100.0],
                    [np.nan, np.nan]])
    end, ok = follow(a, b, pts, MotionParams())
    assert ok.tolist() == [False, False, False, True, False]
    np.testing.assert_allclose(end[3] - pts[3], [2.0, 1.0], atol=0.1)


def test_stage_keeps_the_previous_image_and_undistorts_the_displacement() -> None:
    rng = np.random.default_rng(2)
    cam = _camera("a", 0.0, dist=(0.2, 0.0, 0.0, 0.0))
    stage = MotionStage([cam])
    a = _texture(rng)
    kp = rng.uniform([60, 80], [210, 400], size=(18, 2))
    assert stage.step({"a": _bgr(a)}, 0.0, {"a": {7: kp}}) == {}
    flows = stage.step({"a": _bgr(_shift(a, 3.0, 0.0))}, 1 / 60, {"a": {7: kp}})
    f = flows["a"][7]
    assert (f.t0_s, f.t1_s) == (0.0, 1 / 60) and f.ok.mean() > 0.8
    ideal = cam.undistort_points(f.end_px, output="pixel") \
        - cam.undistort_points(kp, output="pixel")
    np.testing.assert_allclose(f.du_px[f.ok], ideal[f.ok])
    # radial distortion: the undistorted displacement differs from the 3 px seen
    assert np.abs(f.du_px[f.ok, 0] - 3.0).max() > 0.05
    assert stage.counters["followed"] == int(f.ok.sum())
    # an image of another size: nothing is measured against the old one
    small = np.asarray(cv2.resize(_shift(a, 3.0, 0.0), (136, 240)), dtype=np.uint8)
    assert stage.step({"a": small}, 2 / 60, {"a": {7: kp}}) == {}
    assert grey_image(small).shape == (240, 136)


def _moving(v: np.ndarray, steps: int, dt: float = 1 / 60, pos_std: float = 0.2,
            flow_px_std: float = 0.05, seed: int = 0
            ) -> tuple[KeypointKalman, list[CameraModel], np.ndarray]:
    """A keypoint moving at v, poorly measured in position, well in two views' displacement."""
    rng = np.random.default_rng(seed)
    cams = [_camera("a", 0.0), _camera("b", 1.6)]
    kf = KeypointKalman(1, KalmanParams(accel_std=0.5, init_vel_std=2.0))
    p = np.array([[0.1, 0.0, 1.2]])
    for i in range(steps):
        t = i * dt
        kf.predict(t)
        p_prev, p = p, p + v * dt if i else p
        if i and kf.clone_ok[0]:
            for cam in cams:
                du = _ideal(cam, p) - _ideal(cam, p_prev) + rng.normal(0, flow_px_std, (1, 2))
                H = projection_jacobian(cam, kf.x[:, :3])
                kf.update_displacement(H, du, np.eye(2)[None] * flow_px_std**2,
                                       np.ones(1, bool))
        kf.update(p + rng.normal(0, pos_std, (1, 3)), np.eye(3)[None] * pos_std**2,
                  np.ones(1, bool))
    return kf, cams, p


def test_displacements_give_the_velocity_that_noisy_positions_cannot() -> None:
    v = np.array([[1.2, -0.5, 0.3]])
    with_flow, _, truth = _moving(v, 20)
    assert np.linalg.norm(with_flow.x[0, 3:] - v[0]) < 0.1
    assert np.linalg.norm(with_flow.x[0, :3] - truth[0]) < 0.05
    assert with_flow.displacements_gated == 0
    # the same positions alone leave the velocity far off after 20 frames
    alone = KeypointKalman(1, KalmanParams(accel_std=0.5, init_vel_std=2.0))
    rng = np.random.default_rng(0)
    p = np.array([[0.1, 0.0, 1.2]])
    for i in range(20):
        alone.predict(i / 60)
        p = p + v / 60 if i else p
        alone.update(p + rng.normal(0, 0.2, (1, 3)), np.eye(3)[None] * 0.04, np.ones(1, bool))
    assert np.linalg.norm(alone.x[0, 3:] - v[0]) > 0.3


def test_a_displacement_relates_two_frames_so_acceleration_lags_less() -> None:
    """Constant acceleration: the clone makes each displacement an exact measurement of
    p(t) − p(t−1); the estimate of v(t) lags by less than the interval's mean v(t − dt/2)."""
    cams = [_camera("a", 0.0), _camera("b", 1.6)]
    kf = KeypointKalman(1, KalmanParams(accel_std=20.0, init_vel_std=2.0))
    a, dt = np.array([6.0, 0.0, 0.0]), 1 / 60
    p0 = np.array([0.0, 0.0, 1.2])
    for i in range(40):
        t = i * dt
        kf.predict(t)
        p = p0 + 0.5 * a * t**2
        if i:
            for cam in cams:
                du = _ideal(cam, p[None]) - _ideal(cam, (p0 + 0.5 * a * (t - dt) ** 2)[None])
                kf.update_displacement(projection_jacobian(cam, kf.x[:, :3]), du,
                                       np.eye(2)[None] * 1e-4, np.ones(1, bool))
        kf.update(p[None], np.eye(3)[None] * 1e-4, np.ones(1, bool))
    # v(t) = a·t; displacement / dt, the interval's mean, lags by a·dt/2 = 0.05 m/s
    lag = a[0] * 39 * dt - kf.x[0, 3]
    assert 0.0 < lag < 0.6 * a[0] * dt / 2


def test_a_restart_breaks_the_clone_and_gross_displacements_are_gated() -> None:
    kf = KeypointKalman(1, KalmanParams(restart_after=1))
    R = np.eye(3)[None] * 1e-4
    cam = _camera("a", 0.0)
    kf.predict(0.0)
    kf.update(np.array([[0.0, 0.0, 1.0]]), R, np.ones(1, bool))
    kf.predict(1 / 60)
    assert kf.clone_ok[0] and kf.clone_stamp_s == 0.0
    H = projection_jacobian(cam, kf.x[:, :3])
    big = np.array([[60.0, 0.0]])  # 60 px in one frame: about 9 m/s at 4 m
    assert not kf.update_displacement(H, big, np.eye(2)[None] * 0.25, np.ones(1, bool))[0]
    assert kf.displacements_gated == 1
    kf.update(np.array([[2.0, 0.0, 1.0]]), R, np.ones(1, bool))  # gated once → restart
    assert not kf.clone_ok[0]
    assert not kf.update_displacement(H, np.zeros((1, 2)), np.eye(2)[None],
                                      np.ones(1, bool))[0]


def test_displacements_drop_flows_that_start_away_from_the_keypoint() -> None:
    rng = np.random.default_rng(3)
    cam = _camera("a", 0.0)
    prev = rng.normal(scale=0.3, size=(18, 3)) + [0.0, 0.0, 1.0]
    pos = prev + [0.01, 0.0, 0.0]
    start = cam.project(prev)
    start[1] += [15.0, 0.0]  # a box track whose keypoint sits on another limb
    known = np.ones(18, bool)
    known[2] = False  # the track has no estimate of this keypoint
    flow = KeypointFlow(start, start + 1.0, np.ones(18, bool), np.ones((18, 2)), 0.0, 1 / 60)
    noise = FlowNoise(gain=(0.5,) * 18, sigma_px=((0.4,),) * 18)
    d = displacements(cam, flow, pos, prev, known, MotionParams(noise=noise))
    assert not d.valid[1] and not d.valid[2] and d.valid[[0, *range(3, 18)]].all()
    np.testing.assert_allclose(d.H_px[0], 0.5 * projection_jacobian(cam, pos[:1])[0])
    np.testing.assert_allclose(d.R_px2[0], np.eye(2) * 0.16)
    assert (d.t0_s, d.t1_s) == (0.0, 1 / 60)


def test_flow_velocity_needs_two_views_and_recovers_the_motion() -> None:
    cams = [_camera("a", 0.0), _camera("b", 1.6)]
    p = np.array([[0.0, 0.1, 1.1], [0.2, -0.1, 0.7]])
    v = np.array([[0.8, -0.4, 0.2], [0.0, 1.0, -0.5]])
    dt = 1 / 60
    meas = []
    for cam in cams:
        du = _ideal(cam, p + v * dt) - _ideal(cam, p)
        meas.append(Displacement(projection_jacobian(cam, p + v * dt / 2), du,
                                 np.tile(np.eye(2), (2, 1, 1)), np.array([True, True]),
                                 0.0, dt))
    est, ok = flow_velocity(meas)
    assert ok.all()
    np.testing.assert_allclose(est, v, atol=0.01)
    one, ok1 = flow_velocity(meas[:1])
    assert not ok1.any()
    assert not flow_velocity([])[1].any()


def test_carry_moves_only_what_the_flow_followed() -> None:
    class Track:
        def __init__(self) -> None:
            self.track_id = 3
            self.keypoints_px = np.array([[10.0, 10.0], [20.0, 20.0]])

    t = Track()
    flow = KeypointFlow(t.keypoints_px.copy(), np.array([[12.0, 11.0], [np.nan, np.nan]]),
                        np.array([True, False]), np.zeros((2, 2)), 0.0, 0.1)
    carry_keypoints([t], {3: flow, 4: flow})
    np.testing.assert_allclose(t.keypoints_px, [[12.0, 11.0], [20.0, 20.0]])


def test_noise_model_regimes_scale_and_correlation() -> None:
    noise = FlowNoise(image_height_px=480, speed_edges_px=(1.0, 3.0),
                      sigma_px=((0.2, 0.4, 0.8),) * 18, correlation=0.6)
    inflate = np.sqrt(1.6 / 0.4)
    mags = np.array([0.5, 2.0, 5.0] + [0.0] * 15)
    np.testing.assert_allclose(noise.sigma(mags, 480)[:3], np.array([0.2, 0.4, 0.8]) * inflate)
    # at half the height the same motion is half the pixels: regimes and std scale with it
    np.testing.assert_allclose(noise.sigma(mags / 2, 240)[:3],
                               np.array([0.1, 0.2, 0.4]) * inflate)
    assert flow_noise_from_json(json.loads(json.dumps(noise.to_json()))) == noise
    with pytest.raises(InputDataError, match="speed_edges_px must ascend"):
        FlowNoise(speed_edges_px=(3.0, 1.0), sigma_px=((1.0, 1.0, 1.0),) * 18)
    with pytest.raises(InputDataError, match="18 rows of 2 values"):
        FlowNoise(speed_edges_px=(1.0,))
    with pytest.raises(InputDataError, match="correlation is 1.0"):
        FlowNoise(correlation=1.0)
    with pytest.raises(InputDataError, match="gain must be 18 values"):
        FlowNoise(gain=(1.0,))
    with pytest.raises(InputDataError, match="is malformed"):
        flow_noise_from_json({"gain": []})
    with pytest.raises(InputDataError, match="window_px is 8"):
        MotionParams(window_px=8)


def test_the_shipped_noise_model_is_measured() -> None:
    noise = load_flow_noise()
    assert "flow_noise.py" in noise.source and noise.correlation > 0
    assert all(0.3 < g <= 1.5 for g in noise.gain)


def test_fit_recovers_gain_noise_and_correlation_of_synthetic_samples() -> None:
    """Errors in both the reference and the flow, AR(1) in time: total least squares finds
    the gain that ordinary least squares (pulled down by the reference's noise) misses."""
    rng = np.random.default_rng(7)
    frames, kps, views = 400, (2, 4), ("a", "b")
    rows_f, rows_k, rows_v, meas, ref = [], [], [], [], []
    gain, sigma, rho = 0.8, 0.3, 0.7
    for k in kps:
        for v in views:
            e_r = np.zeros(2)
            e_d = np.zeros(2)
            for f in range(frames):
                true = rng.normal(0.0, 0.6, 2)
                e_r = rho * e_r + np.sqrt(1 - rho**2) * rng.normal(0.0, sigma, 2)
                e_d = rho * e_d + np.sqrt(1 - rho**2) * rng.normal(0.0, sigma, 2)
                rows_f.append(f)
                rows_k.append(k)
                rows_v.append(v)
                ref.append(true + e_r)
                meas.append(gain * true + e_d if f % 5 else np.full(2, np.nan))
    samples = FlowSamples(np.array(rows_f), np.array(rows_k), tuple(rows_v), np.array(meas),
                          np.array(ref), 480)
    model, summary = fit_noise(samples, speed_edges_px=(1.0,), min_samples=50)
    assert model.gain[2] == pytest.approx(gain, abs=0.06)
    assert model.gain[0] == pytest.approx(summary["pooled_gain"])  # nose: none, pooled
    ols = float(np.nansum(samples.measured_px * samples.reference_px)
                / np.sum(samples.reference_px[np.isfinite(samples.measured_px).all(1)] ** 2))
    assert ols < gain - 0.05  # what a plain regression would call the gain
    assert model.correlation == pytest.approx(rho, abs=0.08)
    assert summary["rejected_fraction"] == pytest.approx(0.2, abs=0.01)
    # what is left: the flow's noise and the reference's (scaled by the gain)
    expected = np.sqrt(sigma**2 + (gain * sigma) ** 2)
    assert model.sigma_px[2][1] == pytest.approx(expected, rel=0.2)


def test_pipeline_measures_and_fuses_the_subjects_motion() -> None:
    from perception.builder import RunOptions, make_estimators, make_top_down
    from perception.people import PeoplePipeline
    from perception.recording import open_recording

    rec = open_recording(ROOT / "datasets" / "pose2sim_balancing", views=("cam01", "cam04"))
    opts = RunOptions(threads=1, workers=2)
    with PeoplePipeline(rec.rig, make_estimators(opts), opts.config,
                        top_down=make_top_down(opts)) as pipe:
        results = [pipe.step(f) for f in rec.frames(stop=4)]
        assert pipe.motion is not None
        followed = pipe.motion.counters["followed"]
    assert results[0].displacements == {} and results[0].stages_ms["motion"] >= 0.0
    later = results[3]
    subject = later.displacements[later.subject_id]  # type: ignore[index]
    assert set(subject) == {"cam01", "cam04"}
    assert sum(int(d.valid.sum()) for d in subject.values()) >= 8
    assert followed >= 3 * 18
    off = replace(opts.config, motion=None)
    with PeoplePipeline(rec.rig, make_estimators(opts), off,
                        top_down=make_top_down(opts)) as plain:
        res = [plain.step(f) for f in rec.frames(stop=2)]
    assert plain.motion is None and res[1].displacements == {}


@pytest.mark.parametrize("profile", ["fast", "openpose"])
def test_between_network_frames_the_flow_carries_keypoints_at_camera_rate(profile: str) -> None:
    """network_every 3: the keypoint networks (MoveNet's crops and the finder, or the
    OpenPose-style network) run on frames 0 and 3 only; frames 1, 2 and 4 are carried by the
    flow (boxes moved without KCF) and still publish the subject with its displacements."""
    from perception.builder import RunOptions, make_estimators, make_top_down
    from perception.people import PROFILES, PeoplePipeline
    from perception.recording import open_recording

    rec = open_recording(ROOT / "datasets" / "pose2sim_balancing", views=("cam01", "cam04"))
    cfg = replace(PROFILES[profile], network_every=3, schedule="all")  # type: ignore[index]
    opts = RunOptions(threads=1, workers=2, config=cfg)
    passes, results = [], []
    with PeoplePipeline(rec.rig, make_estimators(opts), cfg, top_down=make_top_down(opts)) \
            as pipe:
        for f in rec.frames(stop=5):
            before = pipe.counters
            results.append(pipe.step(f))
            after = pipe.counters
            passes.append(sum(after.get(c, 0) - before.get(c, 0)
                              for c in ("network_passes", "crops", "kcf_updates")))
    assert passes[0] > 0 and passes[3] > 0
    assert passes[1] == passes[2] == passes[4] == 0  # no network, no KCF update
    for r in results[1:]:
        subj = next(s for s in r.skeletons.skeletons if s.track_id == r.subject_id)
        assert subj.valid.sum() >= 8
        assert r.displacements[subj.track_id]
    with pytest.raises(InputDataError, match="network_every is 0"):
        replace(cfg, network_every=0)


def test_boxes_no_3d_track_claims_keep_their_pose() -> None:
    """Before the two views' poses of the Balancing subject are grouped (cam02 + cam03: the
    finder's poses start just outside the epipolar gate), their boxes ride on KCF; the flow
    must not move their keypoints one by one (chained over many frames it drifted them apart,
    12.7 to 26.7 px of epipolar cost in 19 frames, and the subject was found 52 frames late)."""
    from perception.builder import RunOptions, make_estimators, make_top_down
    from perception.people import PeoplePipeline
    from perception.recording import open_recording

    rec = open_recording(ROOT / "datasets" / "pose2sim_balancing", views=("cam02", "cam03"))
    opts = RunOptions(threads=1, workers=2)
    checked = 0
    with PeoplePipeline(rec.rig, make_estimators(opts), opts.config,
                        top_down=make_top_down(opts)) as pipe:
        assert pipe.motion is not None
        first: dict[tuple[str, int], np.ndarray] = {}
        for f in rec.frames(stop=8):
            pipe.step(f)
            if pipe.people.tracks:
                break
            for view, tr in pipe.trackers.items():
                for t in tr.tracks:
                    kp0 = first.setdefault((view, t.track_id), t.keypoints_px.copy())
                    d = (t.keypoints_px - kp0)[np.isfinite(kp0).all(axis=1)]
                    np.testing.assert_allclose(d, np.broadcast_to(d[0], d.shape), atol=1e-6)
                    checked += int(f.frame_index > 0)
    assert checked >= 6  # boxes of both views followed over several frames
    assert pipe.motion.counters["followed"] > 0  # the flow ran (displacements measured)


def test_tracks_the_flow_moved_are_left_to_it_by_kcf() -> None:
    from perception.tracking import ViewTracker

    rng = np.random.default_rng(5)
    img = _bgr(_texture(rng))
    tr = ViewTracker("a")
    kp = rng.uniform([80, 100], [190, 380], size=(18, 2))
    tr.update(img, [(kp, np.full(18, 0.9))], full_frame=True)
    t = tr.tracks[0]
    flow = KeypointFlow(kp, kp + [2.0, -1.0], np.arange(18) < 10, np.zeros((18, 2)), 0.0, 0.1)
    box, corner = t.box, t.kcf_xy
    assert carry_tracks(tr.tracks, {t.track_id: flow}) == {t.track_id}
    np.testing.assert_allclose(t.keypoints_px, kp + [2.0, -1.0])  # followed or by the median
    np.testing.assert_allclose(np.subtract(t.box, box), [2.0, -1.0, 2.0, -1.0])
    np.testing.assert_allclose(np.subtract(t.kcf_xy, corner), [2.0, -1.0])
    assert tr.predict(_bgr(_shift(_texture(rng), 2.0, -1.0)), moved={t.track_id}) == 0
    few = KeypointFlow(kp, kp, np.arange(18) < 2, np.zeros((18, 2)), 0.0, 0.1)
    assert carry_tracks(tr.tracks, {t.track_id: few}) == set()
    # rigid: the pose is kept, every keypoint moves by the followed ones' median
    start = t.keypoints_px.copy()
    end = start + [1.0, 3.0]
    end[:3] += [[5.0, 0.0], [-4.0, 2.0], [0.0, 9.0]]  # three keypoints followed elsewhere
    spread = KeypointFlow(start, end, np.arange(18) < 12, np.zeros((18, 2)), 0.1, 0.2)
    assert carry_tracks(tr.tracks, {t.track_id: spread}, rigid=True) == {t.track_id}
    np.testing.assert_allclose(t.keypoints_px, start + [1.0, 3.0])


def test_a_decimated_cell_runs_without_the_flow_and_refuses_carried_frames() -> None:
    """The flow follows keypoints between camera-rate frames only: a cell whose processed
    frames are farther apart (the demo cell's 100 ms) runs without it, and asking it to carry
    keypoints between network passes there is a clear configuration error."""
    from hri.core.errors import ConfigError
    from hri.pipeline.config import PerceptionConfig
    from hri.pipeline.nodes.perception import MAX_FLOW_GAP_S, run_options

    each = PerceptionConfig(network_every=1)
    assert run_options(each, frame_gap_s=1 / 60).config.motion is not None
    assert run_options(each, frame_gap_s=0.1).config.motion is None
    assert run_options(each, frame_gap_s=MAX_FLOW_GAP_S).config.motion is not None
    with pytest.raises(ConfigError, match=r"network_every = 6 needs the image-motion stage"):
        run_options(PerceptionConfig(every=6, network_every=6), frame_gap_s=0.1)
    carried = run_options(PerceptionConfig(every=1, network_every=6), frame_gap_s=1 / 60)
    assert carried.config.motion is not None and carried.config.network_every == 6
