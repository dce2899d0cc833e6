"""One-view limb recovery (perception.limbs): ray–sphere geometry on a synthetic rig."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hri.core.errors import InputDataError
from perception.association import Observation
from perception.calibration import CameraModel
from perception.limbs import (
    BoneLengths,
    RecoveryParams,
    camera_ray,
    ray_measurements,
    ray_sphere,
    recover_from_one_view,
    recover_point,
)
from perception.triangulation import triangulate

R_ELBOW, R_WRIST, R_SHOULDER = 3, 4, 2


def camera(name: str, centre: np.ndarray, dist: bool = True) -> CameraModel:
    """A camera at centre looking at (0, 0, 1) (z up world), 1080x1920, mild distortion."""
    target = np.array([0.0, 0.0, 1.0])
    z = (target - centre) / np.linalg.norm(target - centre)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R = np.stack([x, y, z])
    K = np.array([[1000.0, 0, 540], [0, 1000.0, 960], [0, 0, 1]])
    d = np.array([-0.1, 0.02, 0.001, -0.001, 0.0]) if dist else np.zeros(5)
    return CameraModel(name, K, d, R, -R @ centre, (1080, 1920))


def rig() -> list[CameraModel]:
    """Two cameras 90° apart, 4 m from the person."""
    return [camera("a", np.array([4.0, 0.0, 1.5])), camera("b", np.array([0.0, 4.0, 1.5]))]


unit = st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1)).filter(
    lambda v: np.linalg.norm(v) > 0.1)


@settings(max_examples=60, deadline=None)
@given(d=unit, c=st.tuples(st.floats(-2, 2), st.floats(-2, 2), st.floats(1, 4)),
       r=st.floats(0.05, 1.0))
def test_ray_sphere_roots_lie_on_the_sphere(d: tuple[float, float, float],
                                            c: tuple[float, float, float], r: float) -> None:
    o = np.zeros(3)
    u = np.array(d) / np.linalg.norm(d)
    centre = np.array(c)
    rho = float(np.linalg.norm(centre - o - np.dot(centre - o, u) * u))
    roots = ray_sphere(o, u, centre, r)
    if rho > r or np.dot(centre, u) + np.sqrt(max(r**2 - float(rho)**2, 0.0)) <= 0:
        assert roots is None
        return
    assert roots is not None
    for t in roots:
        if t > 0:
            assert np.linalg.norm(o + t * u - centre) == pytest.approx(r, abs=1e-9)
    assert roots[0] <= roots[1]


def test_ray_sphere_tolerance_touches_at_closest_point() -> None:
    o, u, centre = np.zeros(3), np.array([1.0, 0, 0]), np.array([2.0, 0.52, 0])
    assert ray_sphere(o, u, centre, 0.5) is None
    roots = ray_sphere(o, u, centre, 0.5, tolerance=0.05)
    assert roots is not None
    assert roots[0] == pytest.approx(2.0) and roots[1] == pytest.approx(2.0)


def test_camera_ray_passes_through_the_point() -> None:
    cam = rig()[0]
    p = np.array([0.1, -0.2, 1.3])
    o, u = camera_ray(cam, cam.project(p[None])[0])
    t = np.dot(p - o, u)
    assert np.linalg.norm(o + t * u - p) < 1e-6


def arm(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Shoulder, elbow, wrist (3,) each near the rig's centre, wrist 0.25 m from the elbow."""
    shoulder = np.array([0.0, 0.0, 1.4]) + rng.normal(0, 0.05, 3)
    elbow = shoulder + np.array([0.05, 0.1, -0.27])
    u = rng.normal(size=3)
    wrist = elbow + 0.25 * u / np.linalg.norm(u)
    return shoulder, elbow, wrist


def bones_of(elbow: np.ndarray, wrist: np.ndarray, n: int = 10) -> BoneLengths:
    b = BoneLengths()
    pts = np.zeros((18, 3))
    valid = np.zeros(18, bool)
    pts[R_ELBOW], pts[R_WRIST] = elbow, wrist
    valid[[R_ELBOW, R_WRIST]] = True
    for _ in range(n):
        b.add(pts, valid)
    return b


@pytest.mark.parametrize("seed", range(8))
def test_wrist_seen_in_one_view_is_placed_where_it_is(seed: int) -> None:
    rng = np.random.default_rng(seed)
    cams = rig()
    shoulder, elbow, wrist = arm(rng)
    pts = np.zeros((18, 3))
    pts[[R_SHOULDER, R_ELBOW, R_WRIST]] = shoulder, elbow, wrist
    uv = np.stack([c.project(pts) for c in cams])
    conf = np.zeros((2, 18))
    conf[:, [R_SHOULDER, R_ELBOW]] = 1.0
    conf[0, R_WRIST] = 1.0  # the wrist only in view a
    uv[1, R_WRIST] = np.nan
    uv[:, conf.sum(0) == 0] = np.nan
    tri = triangulate(cams, uv, conf)
    assert not tri.valid[R_WRIST] and tri.valid[R_ELBOW]
    obs = [Observation(uv[i], conf[i]) for i in range(2)]
    prior = pts.copy()
    prior[R_WRIST] = wrist + rng.normal(0, 0.03, 3)  # the track's own rough estimate
    prior_ok = np.zeros(18, bool)
    prior_ok[R_WRIST] = True
    params = RecoveryParams(max_along_std_m=1.0)
    out, rec = recover_from_one_view(tri, cams, obs, bones_of(elbow, wrist), prior, prior_ok,
                                     1.0, 0.05, params)
    assert rec[R_WRIST] and rec.sum() == 1 and out.valid[R_WRIST]
    err = out.points[R_WRIST] - wrist
    # exact pixels and bone: the true root, up to the parent's triangulation error
    assert np.linalg.norm(err) < 0.01
    # the covariance covers the error (Mahalanobis² well below the 99.9 % χ²(3) gate)
    assert err @ np.linalg.solve(out.covariance[R_WRIST], err) < 16.3


def test_bone_that_cannot_reach_the_ray_recovers_nothing() -> None:
    cams = rig()
    elbow = np.array([0.0, 0.0, 1.2])
    far_wrist = elbow + np.array([0.0, 0.6, 0.0])  # 0.6 m away: no 0.25 m forearm reaches it
    uv = cams[0].project(far_wrist[None])[0]
    got = recover_point(cams[0], uv, 1.0, elbow, np.eye(3) * 1e-6, 0.25, 0.02, far_wrist,
                        RecoveryParams())
    # the ray from camera a (on +x) to the wrist passes 0.6 m from the elbow
    assert got is None


def test_root_far_from_the_prior_is_not_taken() -> None:
    cams = rig()
    elbow = np.array([0.0, 0.0, 1.2])
    wrist = elbow + np.array([0.0, 0.25, 0.0])
    uv = cams[0].project(wrist[None])[0]
    prm = RecoveryParams(max_prior_m=0.1)
    far_prior = wrist + np.array([0.0, 0.0, 0.5])
    assert recover_point(cams[0], uv, 1.0, elbow, np.eye(3) * 1e-6, 0.25, 0.02, far_prior,
                         prm) is None
    got = recover_point(cams[0], uv, 1.0, elbow, np.eye(3) * 1e-6, 0.25, 0.02, wrist, prm)
    assert got is not None and np.linalg.norm(got[0] - wrist) < 1e-3


def test_grazing_ray_is_uncertain_along_the_ray() -> None:
    cam = rig()[0]
    elbow = np.array([0.0, 0.0, 1.2])
    o, _ = camera_ray(cam, cam.project(elbow[None])[0])
    prm = RecoveryParams(max_along_std_m=10.0)
    # wrist straight across the ray (ρ = L, the ray touches the sphere) vs along it (ρ = 0)
    side = elbow + 0.25 * np.cross(elbow - o, [0, 0, 1]) / np.linalg.norm(
        np.cross(elbow - o, [0, 0, 1]))
    along = elbow + 0.25 * (o - elbow) / np.linalg.norm(o - elbow)
    stds = []
    for wrist in (side, along):
        got = recover_point(cam, cam.project(wrist[None])[0], 1.0, elbow, np.eye(3) * 1e-6,
                            0.25, 0.02, wrist, prm)
        assert got is not None
        d = (wrist - o) / np.linalg.norm(wrist - o)
        stds.append(float(np.sqrt(d @ got[1] @ d)))
    assert stds[0] > 3 * stds[1]
    # a strict limit refuses the grazing one only
    strict = RecoveryParams(max_along_std_m=0.5 * (stds[0] + stds[1]))
    assert recover_point(cam, cam.project(side[None])[0], 1.0, elbow, np.eye(3) * 1e-6,
                         0.25, 0.02, side, strict) is None


def test_bone_lengths_need_samples() -> None:
    rng = np.random.default_rng(1)
    b = BoneLengths()
    pts = np.zeros((18, 3))
    valid = np.zeros(18, bool)
    valid[[R_ELBOW, R_WRIST]] = True
    lengths = 0.25 + rng.normal(0, 0.01, 20)
    for i, length in enumerate(lengths):
        pts[R_WRIST] = [length, 0, 0]
        b.add(pts, valid)
        if i == 3:
            assert b.length(R_ELBOW, R_WRIST, 5, 0.0) is None
    mean, std = b.length(R_WRIST, R_ELBOW, 5, 0.0) or (0.0, 0.0)
    assert mean == pytest.approx(lengths.mean())
    assert std == pytest.approx(lengths.std(ddof=1))
    floored = b.length(R_ELBOW, R_WRIST, 5, 0.05)
    assert floored is not None and floored[0] == pytest.approx(mean) and floored[1] == 0.05


def test_params_are_checked() -> None:
    with pytest.raises(InputDataError, match="min_samples is 0; accepted: >= 1"):
        RecoveryParams(min_samples=0)
    with pytest.raises(InputDataError, match="max_prior_m is -1"):
        RecoveryParams(max_prior_m=-1)


def test_ray_measurement_corrects_across_the_ray_only() -> None:
    cams = rig()
    pts = np.zeros((18, 3))
    wrist = np.array([0.1, 0.2, 1.1])
    pts[R_WRIST] = wrist
    uv = np.stack([c.project(pts) for c in cams])
    conf = np.zeros((2, 18))
    conf[0, R_WRIST] = 1.0
    uv[1] = np.nan
    uv[0, conf[0] == 0] = np.nan
    tri = triangulate(cams, uv, conf)
    obs = [Observation(uv[i], conf[i]) for i in range(2)]
    prior = np.zeros((18, 3))
    o, d = camera_ray(cams[0], uv[0, R_WRIST])
    offset = np.cross(d, [0.0, 0.0, 1.0])
    offset /= np.linalg.norm(offset)
    prior[R_WRIST] = wrist + 0.3 * d + 0.05 * offset  # off in depth and across the ray
    live = np.zeros(18, bool)
    live[R_WRIST] = True
    out, ray = ray_measurements(tri, cams, obs, prior, live, 1.0, 0.05, 3.0)
    assert ray[R_WRIST] and ray.sum() == 1
    p = out.points[R_WRIST]
    # on the ray (the view's information) at the prior's depth (the filter's)
    assert np.linalg.norm(np.cross(p - o, d)) < 1e-9
    assert np.dot(p - o, d) == pytest.approx(np.dot(prior[R_WRIST] - o, d))
    assert np.linalg.norm(p - (wrist + 0.3 * d)) < 1e-6
    cov = out.covariance[R_WRIST]
    assert np.sqrt(d @ cov @ d) == pytest.approx(3.0)
    assert np.sqrt(offset @ cov @ offset) < 0.01  # ~1 px at 4 m
    # no live track keypoint, or two views that see it: nothing added
    assert not ray_measurements(tri, cams, obs, prior, ~live, 1.0, 0.05, 3.0)[1].any()
    both = [Observation(uv[0], conf[0]), Observation(uv[0], conf[0])]
    assert not ray_measurements(tri, [cams[0], cams[0]], both, prior, live, 1.0, 0.05,
                                3.0)[1].any()


def test_ray_measurement_far_from_the_prior_is_gated() -> None:
    cams = rig()
    wrist = np.array([0.1, 0.2, 1.1])
    uv = np.full((2, 18, 2), np.nan)
    conf = np.zeros((2, 18))
    uv[0, R_WRIST] = cams[0].project(wrist[None])[0]
    conf[0, R_WRIST] = 1.0
    tri = triangulate(cams, uv, conf)
    obs = [Observation(uv[i], conf[i]) for i in range(2)]
    live = np.zeros(18, bool)
    live[R_WRIST] = True
    prior = np.zeros((18, 3))
    for shift_m, used in ((0.005, True), (0.2, False)):  # ~1.2 px and ~50 px at 4 m
        prior[R_WRIST] = wrist + np.array([0.0, 0.0, shift_m])
        got = ray_measurements(tri, cams, obs, prior, live, 1.0, 0.05, 3.0, gate_px=10.0)[1]
        assert bool(got[R_WRIST]) is used
