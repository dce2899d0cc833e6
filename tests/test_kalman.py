from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from filterpy.kalman import KalmanFilter
from hypothesis import given, settings
from hypothesis import strategies as st

from hri.core.errors import InputDataError
from perception.kalman import KalmanParams, KeypointKalman, process_noise, transition


def _random_cov(rng: np.random.Generator, n: int, scale: float) -> np.ndarray:
    A = rng.normal(size=(n, 3, 3)) * scale
    return np.asarray(A @ A.transpose(0, 2, 1) + np.eye(3) * scale**2)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 10_000), steps=st.integers(2, 12))
def test_vectorised_filter_equals_filterpy(seed: int, steps: int) -> None:
    rng = np.random.default_rng(seed)
    n = 4
    prm = KalmanParams(accel_std=3.0, init_vel_std=0.7, gate=1e9, max_age_s=0.5, speed_rel_std=0.0)
    ours = KeypointKalman(n, prm)
    refs: list[KalmanFilter | None] = [None] * n
    kf_t: dict[int, float] = {}
    t = 0.0
    truth = rng.normal(size=(n, 3))
    vel = rng.normal(size=(n, 3))
    for _ in range(steps):
        t += float(rng.uniform(0.005, 0.05))
        truth = truth + vel * 0.02
        z = truth + rng.normal(scale=0.01, size=(n, 3))
        R = _random_cov(rng, n, 0.01)
        valid = rng.random(n) > 0.2
        ours.predict(t)
        ours.update(z, R, valid)
        for k in range(n):
            kf = refs[k]
            if kf is not None:
                dt = t - kf_t[k]
                kf.F = transition(dt)
                kf.Q = process_noise(dt, prm.accel_std)
                kf.predict()
                kf_t[k] = t
            if not valid[k]:
                continue
            if kf is None:
                kf = KalmanFilter(dim_x=6, dim_z=3)
                kf.x = np.concatenate([z[k], np.zeros(3)])[:, None]
                kf.P = np.zeros((6, 6))
                kf.P[:3, :3] = R[k]
                kf.P[3:, 3:] = np.eye(3) * prm.init_vel_std**2
                kf.H = np.hstack([np.eye(3), np.zeros((3, 3))])
                refs[k] = kf
                kf_t[k] = t
            else:
                kf.update(z[k][:, None], R=R[k])  # z as a (3, 1) column (filterpy trap)
        for k in range(n):
            kf = refs[k]
            if kf is None:
                assert not ours.initialised[k]
                continue
            assert kf.x.shape == (6, 1)
            np.testing.assert_allclose(ours.x[k], kf.x[:, 0], rtol=1e-9, atol=1e-12)
            np.testing.assert_allclose(ours.P[k], kf.P, rtol=1e-9, atol=1e-14)



def test_constant_velocity_is_tracked_and_predicted() -> None:
    rng = np.random.default_rng(0)
    kf = KeypointKalman(2, KalmanParams(accel_std=0.5))
    v = np.array([[0.5, -0.2, 0.1], [0.0, 1.0, 0.0]])
    p0 = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.5]])
    R = np.tile(np.eye(3) * 1e-6, (2, 1, 1))
    for i in range(60):
        t = i / 60
        kf.predict(t)
        kf.update(p0 + v * t + rng.normal(scale=1e-3, size=(2, 3)), R, np.ones(2, bool))
    s = kf.state()
    np.testing.assert_allclose(s.velocity, v, atol=0.05)
    ahead = kf.predict_to(59 / 60 + 0.2)
    np.testing.assert_allclose(ahead.position, p0 + v * (59 / 60 + 0.2), atol=0.02)
    assert np.all(np.trace(ahead.covariance, axis1=1, axis2=2)
                  > np.trace(s.covariance, axis1=1, axis2=2))
    assert kf.stamp_s == pytest.approx(59 / 60)  # predict_to did not move the filter


def test_outlier_gated_then_restart_and_stale_keypoints_invalid() -> None:
    kf = KeypointKalman(1, KalmanParams(restart_after=3, max_age_s=0.1, confirm_updates=2))
    R = np.eye(3)[None] * 1e-4
    ok = np.ones(1, bool)
    for i in range(10):
        kf.predict(i * 0.01)
        kf.update(np.zeros((1, 3)), R, ok)
    kf.predict(0.10)
    assert not kf.update(np.full((1, 3), 2.0), R, ok)[0]  # a jump of 3.5 m: gated
    assert kf.gated == 1
    kf.predict(0.11)
    kf.update(np.full((1, 3), 2.0), R, ok)
    kf.predict(0.12)
    assert kf.update(np.full((1, 3), 2.0), R, ok)[0]  # third time: restarted on the data
    np.testing.assert_allclose(kf.x[:, :3], np.full((1, 3), 2.0))
    assert not kf.state().valid[0]  # a restart is reported once another update confirms it
    kf.predict(0.13)
    assert kf.update(np.full((1, 3), 2.0), R, ok)[0]
    np.testing.assert_allclose(kf.state().position, np.full((1, 3), 2.0), atol=1e-6)
    kf.predict(0.5)
    assert not kf.state().valid[0]  # not updated for longer than max_age_s


def test_back_after_a_gap_starts_afresh_instead_of_inventing_a_velocity() -> None:
    """A keypoint unmeasured for longer than max_age_s has a grown covariance that passes
    almost any measurement; fusing it would turn the jump into a velocity (metres per
    second of drift). It restarts at rest and is reported only when confirmed."""
    kf = KeypointKalman(1, KalmanParams(max_age_s=0.1, confirm_updates=2))
    R = np.eye(3)[None] * 1e-4
    ok = np.ones(1, bool)
    for i in range(10):
        kf.predict(i / 60)
        kf.update(np.zeros((1, 3)), R, ok)
    kf.predict(0.5)  # 0.35 s without a measurement
    jump = np.array([[0.6, 0.0, 0.0]])
    assert kf.update(jump, R, ok)[0]
    np.testing.assert_allclose(kf.x[0, 3:], 0.0)  # no velocity out of the jump
    assert not kf.state().valid[0]
    kf.predict(0.5 + 1 / 60)
    kf.update(jump, R, ok)
    s = kf.state()
    assert s.valid[0] and np.linalg.norm(s.position[0] - jump[0]) < 0.01
    assert np.linalg.norm(s.velocity[0]) < 0.5


def test_a_contested_keypoint_is_hidden_until_the_data_agrees_again() -> None:
    params = KalmanParams(restart_after=3, max_age_s=0.5)
    R = np.eye(3)[None] * 1e-4
    ok = np.ones(1, bool)
    for hide in (True, False):
        kf = KeypointKalman(1, replace(params, hide_contested=hide))
        for i in range(10):
            kf.predict(i / 60)
            kf.update(np.zeros((1, 3)), R, ok)
        kf.predict(10 / 60)
        assert not kf.update(np.full((1, 3), 1.0), R, ok)[0]  # gated
        assert bool(kf.state().valid[0]) == (not hide)
        kf.predict(11 / 60)
        assert kf.update(np.zeros((1, 3)), R, ok)[0]  # back in agreement: a fresh start
        kf.predict(12 / 60)
        kf.update(np.zeros((1, 3)), R, ok)
        assert kf.state().valid[0]


def test_bad_use_is_refused() -> None:
    kf = KeypointKalman(1)
    with pytest.raises(InputDataError, match="before the first predict"):
        kf.update(np.zeros((1, 3)), np.eye(3)[None], np.ones(1, bool))
    kf.predict(1.0)
    with pytest.raises(InputDataError, match="before the filter time 1.0 s"):
        kf.predict(0.5)
    with pytest.raises(InputDataError, match="accel_std is 0"):
        KalmanParams(accel_std=0)
    kf.update(np.full((1, 3), np.nan), np.eye(3)[None], np.ones(1, bool))  # NaN: ignored
    assert not kf.initialised[0]


def test_reported_velocity_std_grows_with_speed() -> None:
    """speed_rel_std adds (k·|v|)² to the reported velocity covariance, nothing to the filter."""
    plain = KeypointKalman(2, KalmanParams(accel_std=2.0, speed_rel_std=0.0))
    grown = KeypointKalman(2, KalmanParams(accel_std=2.0, speed_rel_std=0.5))
    R = np.tile(np.eye(3) * 1e-4, (2, 1, 1))
    valid = np.ones(2, bool)
    for k in range(10):  # keypoint 0 still, keypoint 1 moving at 2 m/s along x
        t = k / 30
        z = np.array([[0.0, 0.0, 1.0], [2.0 * t, 0.0, 1.0]])
        for kf in (plain, grown):
            kf.predict(t)
            kf.update(z, R, valid)
    a, b = plain.state(), grown.state()
    np.testing.assert_allclose(a.velocity, b.velocity)
    np.testing.assert_allclose(a.covariance, b.covariance)
    speed = np.linalg.norm(b.velocity, axis=1)
    assert speed[1] > 1.5 > speed[0]
    extra = b.velocity_covariance - a.velocity_covariance
    np.testing.assert_allclose(extra, (0.5 * speed[:, None, None]) ** 2 * np.eye(3), atol=1e-12)
    future = grown.predict_to(0.5)
    s_f = np.linalg.norm(future.velocity, axis=1)
    assert np.all(np.linalg.eigvalsh(future.velocity_covariance)[:, 0]
                  >= (0.5 * s_f) ** 2 - 1e-12)
    with pytest.raises(InputDataError, match="speed_rel_std is -1"):
        KalmanParams(speed_rel_std=-1)
