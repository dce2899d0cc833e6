"""View weights from triangulation residuals: a biased view loses weight, two views cannot tell."""

from __future__ import annotations

import numpy as np
import pytest

from hri.core.errors import InputDataError
from perception.calibration import CameraModel
from perception.triangulation import TriangulationParams, triangulate
from perception.view_quality import ViewQuality, ViewQualityParams


def ring(n: int) -> list[CameraModel]:
    """n cameras on a 4 m circle looking at the origin (x right, y down, z forward)."""
    cams = []
    K = np.array([[500.0, 0, 320], [0, 500.0, 240], [0, 0, 1]])
    for i in range(n):
        a = 2 * np.pi * i / n
        c = np.array([4 * np.cos(a), 4 * np.sin(a), 1.0])
        z = -c / np.linalg.norm(c)
        x = np.cross(z, [0.0, 0.0, 1.0])
        x /= np.linalg.norm(x)
        y = np.cross(z, x)
        R = np.stack([x, y, z])
        cams.append(CameraModel(name=f"c{i}", K=K, dist=np.zeros(5), R=R, t=-R @ c,
                                image_size=(640, 480)))
    return cams


def observe(cams: list[CameraModel], points: np.ndarray, bias_px: np.ndarray,
            rng: np.random.Generator) -> np.ndarray:
    return np.stack([c.project(points) + bias_px[i] + rng.normal(0, 0.5, (len(points), 2))
                     for i, c in enumerate(cams)])


def test_a_biased_view_is_down_weighted_and_the_error_falls() -> None:
    rng = np.random.default_rng(0)
    cams = ring(4)
    bias = np.zeros((4, 2))
    bias[2] = (6.0, -4.0)  # view 2 is 7 px off on every keypoint
    quality = ViewQuality(4, 5, ViewQualityParams(halflife_updates=10))
    prm = TriangulationParams(max_reproj_px=20.0)
    errors_equal, errors_weighted = [], []
    for _ in range(60):
        points = rng.uniform(-0.5, 0.5, (5, 3))
        uv = observe(cams, points, bias, rng)
        conf = np.full((4, 5), 0.9)
        plain = triangulate(cams, uv, conf, prm)
        weighted = triangulate(cams, uv, conf * quality.weights(range(4)), prm)
        quality.update(range(4), weighted)
        errors_equal.append(np.linalg.norm(plain.points - points, axis=1).mean())
        errors_weighted.append(np.linalg.norm(weighted.points - points, axis=1).mean())
    w = quality.weights(range(4))
    # the biased view's weights are the smallest by far (the view opposite it takes some of its
    # residual: a weight is an information weight, so the biased view still pulls a little)
    assert np.all(w[2] < 0.5) and w[2].max() < 0.5 * w[[0, 1, 3]].min()
    assert np.all(w[[1, 3]] > 0.8)
    assert np.mean(errors_weighted[30:]) < 0.7 * np.mean(errors_equal[30:])


def test_two_views_keep_their_weights() -> None:
    rng = np.random.default_rng(1)
    cams = ring(2)
    quality = ViewQuality(2, 5)
    for _ in range(20):
        points = rng.uniform(-0.5, 0.5, (5, 3))
        uv = observe(cams, points, np.array([[8.0, 0.0], [0.0, 0.0]]), rng)
        quality.update(range(2), triangulate(cams, uv, np.full((2, 5), 0.9),
                                             TriangulationParams(max_reproj_px=30.0)))
    np.testing.assert_array_equal(quality.weights(range(2)), 1.0)


def test_params_are_checked() -> None:
    with pytest.raises(InputDataError, match="min_views >= 3"):
        ViewQualityParams(min_views=2)
