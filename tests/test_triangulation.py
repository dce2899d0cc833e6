from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hri.core.errors import InputDataError
from perception.calibration import CameraModel
from perception.triangulation import TriangulationParams, triangulate


def ring(n: int, radius: float = 4.0, dist: bool = True) -> list[CameraModel]:
    """n cameras on a circle at 1.5 m height looking at the origin region (z up world)."""
    cams = []
    for i in range(n):
        a = (2 * np.pi / n if n > 2 else 1.7) * i + 0.3  # 2 views: not collinear
        c = np.array([radius * np.cos(a), radius * np.sin(a), 1.5])
        target = np.array([0.0, 0.0, 1.0])
        z = (target - c) / np.linalg.norm(target - c)
        x = np.cross(z, [0.0, 0.0, 1.0])
        x /= np.linalg.norm(x)
        y = np.cross(z, x)
        R = np.stack([x, y, z])
        K = np.array([[1000.0 + 30 * i, 0, 540], [0, 1000.0 + 30 * i, 960], [0, 0, 1]])
        d = np.array([-0.1, 0.02, 0.001, -0.001, 0.0]) if dist else np.zeros(5)
        cams.append(CameraModel(f"c{i}", K, d, R, -R @ c, (1080, 1920)))
    return cams


def observe(cams: list[CameraModel], p: np.ndarray) -> np.ndarray:
    return np.stack([c.project(p) for c in cams])


points = st.lists(st.tuples(st.floats(-0.8, 0.8), st.floats(-0.8, 0.8), st.floats(0.1, 1.9)),
                  min_size=1, max_size=18)


@settings(max_examples=40, deadline=None)
@given(pts=points, n=st.integers(2, 4))
def test_exact_points_recovered(pts: list[tuple[float, float, float]], n: int) -> None:
    cams = ring(n)
    p = np.array(pts)
    res = triangulate(cams, observe(cams, p), np.ones((n, len(p))))
    assert res.valid.all()
    np.testing.assert_allclose(res.points, p, atol=1e-6)
    assert np.nanmax(res.reproj_px) < 1e-4
    # covariance: symmetric positive definite, about the pixel noise times depth / focal
    assert np.all(np.linalg.eigvalsh(res.covariance) > 0)
    assert np.all(np.sqrt(np.linalg.eigvalsh(res.covariance).max(axis=1)) < 0.05)


@settings(max_examples=30, deadline=None)
@given(pts=points, bad=st.integers(0, 3), seed=st.integers(0, 1000))
def test_outlier_view_rejected(pts: list[tuple[float, float, float]], bad: int,
                               seed: int) -> None:
    rng = np.random.default_rng(seed)
    cams = ring(4)
    p = np.array(pts)
    uv = observe(cams, p)
    uv[bad] += rng.uniform(60, 200, size=uv[bad].shape) * rng.choice([-1, 1], uv[bad].shape)
    res = triangulate(cams, uv, np.ones((4, len(p))))
    assert res.valid.all()
    assert not res.inliers[bad].any()
    assert res.inliers[[v for v in range(4) if v != bad]].all()
    np.testing.assert_allclose(res.points, p, atol=1e-6)


def test_noise_gives_covariance_that_matches_scatter() -> None:
    rng = np.random.default_rng(3)
    cams = ring(2, dist=False)
    p = np.array([[0.1, -0.2, 1.0]])
    sigma = 2.0
    est = []
    covs = []
    for _ in range(400):
        uv = observe(cams, p) + rng.normal(0, sigma, size=(2, 1, 2))
        r = triangulate(cams, uv, np.ones((2, 1)),
                        TriangulationParams(sigma_px=sigma, max_reproj_px=50))
        est.append(r.points[0])
        covs.append(r.covariance[0])
    scatter = np.cov(np.array(est).T)
    mean_cov = np.mean(covs, axis=0)
    # the predicted covariance has the scatter's size (within 50 % per principal axis)
    ratio = np.trace(scatter) / np.trace(mean_cov)
    assert 0.5 < ratio < 1.5


def test_nan_keypoints_are_invalid_not_propagated() -> None:
    cams = ring(3)
    p = np.array([[0.0, 0.0, 1.0], [0.2, 0.1, 1.4], [0.3, 0.3, 0.3]])
    uv = observe(cams, p)
    conf = np.ones((3, 3))
    uv[0, 1] = np.nan  # seen by two views: still valid
    uv[1, 2] = np.nan
    uv[2, 2] = np.nan  # seen by one view: invalid
    conf[0, 0] = np.nan  # NaN confidence = not seen; two views left
    res = triangulate(cams, uv, conf)
    assert res.valid.tolist() == [True, True, False]
    assert np.all(np.isfinite(res.points)) and np.all(np.isfinite(res.covariance))
    np.testing.assert_allclose(res.points[:2], p[:2], atol=1e-6)
    assert res.points[2].tolist() == [0.0, 0.0, 0.0]
    assert res.confidence[2] == 0.0
    assert not res.inliers[:, 2].any()


def test_two_views_that_disagree_give_invalid_point() -> None:
    cams = ring(2)
    p = np.array([[0.0, 0.0, 1.0]])
    uv = observe(cams, p)
    uv[1, 0, 1] += 300.0  # off the epipolar line: no consistent point
    res = triangulate(cams, uv, np.ones((2, 1)))
    assert not res.valid[0]


def test_shape_errors_are_named() -> None:
    cams = ring(2)
    with pytest.raises(InputDataError, match=r"uv_px has shape \(3, 5, 2\); expected \(2, K, 2\)"):
        triangulate(cams, np.zeros((3, 5, 2)), np.ones((3, 5)))
    with pytest.raises(InputDataError, match="at least 2 cameras"):
        triangulate(cams[:1], np.zeros((1, 5, 2)), np.ones((1, 5)))
    with pytest.raises(InputDataError, match="max_reproj_px is -1"):
        TriangulationParams(max_reproj_px=-1)


def test_confidence_is_an_information_weight() -> None:
    """A view's confidence weighs its squared pixel residual (as the covariance assumes).

    One of three views is off by 5 px: the point must sit at the minimiser of the
    confidence-weighted squared reprojection errors (within the DLT's algebraic-vs-pixel
    difference), and a lower confidence of that view must pull the point towards the others.
    """
    cams = ring(3, dist=False)
    p = np.array([0.1, -0.2, 1.0])
    uv = observe(cams, p[None])
    uv[0, 0] += [4.0, -3.0]
    prm = TriangulationParams(max_reproj_px=50)

    def weighted_optimum(w: np.ndarray) -> np.ndarray:
        x = p.copy()
        for _ in range(20):  # Gauss-Newton with a numerical Jacobian
            def r(y: np.ndarray) -> np.ndarray:
                return np.concatenate([np.sqrt(w[v]) * (c.project(y[None])[0] - uv[v, 0])
                                       for v, c in enumerate(cams)])
            J = np.stack([(r(x + e) - r(x - e)) / 2e-7 for e in np.eye(3) * 1e-7], axis=1)
            x = x - np.linalg.lstsq(J, r(x), rcond=None)[0]
        return x

    errors = []
    for w0 in (1.0, 0.25):
        w = np.array([w0, 1.0, 1.0])
        res = triangulate(cams, uv, w[:, None], prm)
        assert res.valid[0]
        assert np.linalg.norm(res.points[0] - weighted_optimum(w)) < 1.5e-3
        errors.append(np.linalg.norm(res.points[0] - p))
    assert errors[1] < 0.8 * errors[0]
