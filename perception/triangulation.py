"""Multi-view triangulation of 2D keypoints into world points, with outlier views rejected.

Weighted DLT (keypoint confidences as information weights) on undistorted normalised image
points, vectorised over keypoints; with three or more views every pair of views is tried as a
minimal model and the largest set of views agreeing within a reprojection threshold is refitted
(exhaustive RANSAC: at most 6 pairs for 4 views). Each point gets a covariance from the projection
Jacobian and a pixel-noise model inflated by the reprojection residuals. NaN keypoints are
missing observations: a point with fewer than two inlier views is invalid, never NaN-valued.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from itertools import combinations

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import InputDataError
from perception.calibration import CameraModel

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]


@dataclass(frozen=True)
class TriangulationParams:
    """Thresholds of `triangulate`.

    max_reproj_px: a view whose reprojection error [px] exceeds this is an outlier;
    sigma_px: pixel noise of a keypoint with confidence 1 [px] (std; divided by √confidence);
    min_confidence: observations below this confidence are ignored.
    """

    max_reproj_px: float = 15.0
    sigma_px: float = 2.0
    min_confidence: float = 0.05

    def __post_init__(self) -> None:
        for name in ("max_reproj_px", "sigma_px"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise InputDataError(f"TriangulationParams.{name} is {v}; accepted: > 0")
        if not 0.0 <= self.min_confidence < 1.0:
            raise InputDataError(
                f"TriangulationParams.min_confidence is {self.min_confidence}; accepted: [0, 1)")


@dataclass(frozen=True)
class Triangulated:
    """World points of K keypoints seen in V views.

    points: (K, 3) [m], zeros where invalid; covariance: (K, 3, 3) [m²] (identity·1 m² where
    invalid); valid: (K,); inliers: (V, K) which views were used; reproj_px: (V, K)
    reprojection error [px] of each observation (NaN where not observed or invalid);
    confidence: (K,) mean confidence of the inlier observations (0 where invalid).
    """

    points: FloatArray
    covariance: FloatArray
    valid: BoolArray
    inliers: BoolArray
    reproj_px: FloatArray
    confidence: FloatArray


def normalise_views(cameras: Sequence[CameraModel], uv_px: FloatArray) -> FloatArray:
    """Undistorted normalised coordinates (V, K, 2) of distorted pixels (V, K, 2); NaN stays."""
    uv = np.asarray(uv_px, dtype=np.float64)
    return np.stack([cam.undistort_points(uv[i]) for i, cam in enumerate(cameras)])


def _extrinsics(cameras: Sequence[CameraModel]) -> FloatArray:
    return np.stack([np.hstack([c.R, c.t[:, None]]) for c in cameras])  # (V, 3, 4)


def _dlt(Rt: FloatArray, xy: FloatArray, w: FloatArray) -> FloatArray:
    """Weighted DLT: Rt (V, 3, 4), xy (V, K, 2) normalised, w (V, K) ≥ 0 → X (K, 3).

    w is an information weight (inverse variance, as in `_covariance`): each view's rows are
    scaled by √w, so its squared algebraic residual counts w times. Rows of a view with
    weight 0 vanish; points with fewer than 2 weighted views come out
    as garbage and must be masked by the caller.
    """
    xy0 = np.nan_to_num(xy)
    # rows: x·P3 − P1 and y·P3 − P2, each (V, K, 4)
    r1 = xy0[..., 0:1] * Rt[:, None, 2, :] - Rt[:, None, 0, :]
    r2 = xy0[..., 1:2] * Rt[:, None, 2, :] - Rt[:, None, 1, :]
    sw = np.sqrt(np.maximum(w, 0.0))
    A = np.concatenate([r1, r2], axis=0) * np.concatenate([sw, sw], axis=0)[..., None]
    A = np.transpose(A, (1, 0, 2))  # (K, 2V, 4)
    _, _, vt = np.linalg.svd(A)
    X = vt[:, -1, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        p = X[:, :3] / X[:, 3:4]
    return np.asarray(np.nan_to_num(p, nan=0.0, posinf=0.0, neginf=0.0))


def _reproj_px(cameras: Sequence[CameraModel], Rt: FloatArray, xy: FloatArray,
               p: FloatArray) -> tuple[FloatArray, BoolArray]:
    """Reprojection error [px] (V, K) of normalised observations xy and whether p is in front."""
    p_cam = np.einsum("vij,kj->vki", Rt[:, :, :3], p) + Rt[:, None, :, 3]
    z = p_cam[..., 2]
    front = z > 1e-6
    with np.errstate(divide="ignore", invalid="ignore"):
        proj = p_cam[..., :2] / z[..., None]
    f = np.array([[c.K[0, 0], c.K[1, 1]] for c in cameras])[:, None, :]
    err = np.linalg.norm((proj - xy) * f, axis=-1)
    return np.where(front, err, np.inf), front


def _covariance(cameras: Sequence[CameraModel], Rt: FloatArray, p: FloatArray, w: FloatArray,
                err: FloatArray, sigma_px: float) -> FloatArray:
    """Covariance (K, 3, 3) of p from the pixel Jacobian of each inlier view (weights w)."""
    p_cam = np.einsum("vij,kj->vki", Rt[:, :, :3], p) + Rt[:, None, :, 3]
    z = np.where(np.abs(p_cam[..., 2]) > 1e-9, p_cam[..., 2], 1e-9)
    x, y = p_cam[..., 0] / z, p_cam[..., 1] / z
    f = np.array([[c.K[0, 0], c.K[1, 1]] for c in cameras])  # (V, 2)
    # d(u)/d(p_cam) = fx/z · [1, 0, −x]; chain with R (world → camera).
    du = np.stack([np.ones_like(x), np.zeros_like(x), -x], axis=-1) * (f[:, None, 0] / z)[..., None]
    dv = np.stack([np.zeros_like(y), np.ones_like(y), -y], axis=-1) * (f[:, None, 1] / z)[..., None]
    R = Rt[:, :, :3]
    Ju = np.einsum("vki,vij->vkj", du, R)
    Jv = np.einsum("vki,vij->vkj", dv, R)
    # information weight: confidence / σ² per observation; residuals inflate σ when larger
    n_obs = (w > 0).sum(axis=0)
    rss = np.nansum(np.where(w > 0, err**2, 0.0), axis=0)
    dof = np.maximum(2 * n_obs - 3, 1)
    s2 = np.maximum(sigma_px**2, rss / dof)  # (K,)
    info = (np.einsum("vki,vkj,vk->kij", Ju, Ju, w) + np.einsum("vki,vkj,vk->kij", Jv, Jv, w))
    info = info / s2[:, None, None]
    info += np.eye(3) * 1e-9
    return np.asarray(np.linalg.inv(info))


def triangulate(cameras: Sequence[CameraModel], uv_px: FloatArray, confidence: FloatArray,
                params: TriangulationParams | None = None) -> Triangulated:
    """Triangulate K keypoints seen in V ≥ 2 views.

    uv_px: (V, K, 2) distorted pixel coordinates in each camera's image (NaN = not seen);
    confidence: (V, K) in [0, 1] (0 = not seen). Raises InputDataError on shape mismatch.
    """
    prm = params if params is not None else TriangulationParams()
    uv = np.asarray(uv_px, dtype=np.float64)
    conf = np.asarray(confidence, dtype=np.float64)
    n_views = len(cameras)
    if n_views < 2:
        raise InputDataError(f"triangulation needs at least 2 cameras, got {n_views}")
    if uv.ndim != 3 or uv.shape[0] != n_views or uv.shape[2] != 2:
        raise InputDataError(f"uv_px has shape {uv.shape}; expected ({n_views}, K, 2)")
    if conf.shape != uv.shape[:2]:
        raise InputDataError(f"confidence has shape {conf.shape}; expected {uv.shape[:2]}")
    seen = np.all(np.isfinite(uv), axis=-1) & np.isfinite(conf) & (conf >= prm.min_confidence)
    conf = np.where(seen, np.clip(np.nan_to_num(conf), 0.0, 1.0), 0.0)
    xy = normalise_views(cameras, np.where(seen[..., None], uv, np.nan))
    seen &= np.all(np.isfinite(xy), axis=-1)
    Rt = _extrinsics(cameras)
    n_kp = uv.shape[1]

    best_inl = np.zeros((n_views, n_kp), dtype=bool)
    best_score = np.full(n_kp, -np.inf)
    for i, j in combinations(range(n_views), 2):
        w = np.zeros((n_views, n_kp))
        w[i], w[j] = conf[i], conf[j]
        p = _dlt(Rt, xy, w)
        err, _ = _reproj_px(cameras, Rt, xy, p)
        inl = seen & (err <= prm.max_reproj_px)
        pair_ok = inl[i] & inl[j]
        # consensus: weighted count of agreeing views; ties broken by smaller error
        score = np.where(pair_ok, (inl * conf).sum(axis=0)
                         - 1e-6 * np.where(inl, err, 0.0).sum(axis=0), -np.inf)
        better = score > best_score
        best_score = np.where(better, score, best_score)
        best_inl[:, better] = inl[:, better]

    w = np.where(best_inl, conf, 0.0)
    p = _dlt(Rt, xy, w)
    err, front = _reproj_px(cameras, Rt, xy, p)
    inliers = best_inl & front & (err <= prm.max_reproj_px)
    valid = (inliers.sum(axis=0) >= 2) & np.all(np.isfinite(p), axis=-1)
    w = np.where(inliers, conf, 0.0)
    cov = _covariance(cameras, Rt, p, w, err, prm.sigma_px)
    cov_ok = np.all(np.isfinite(cov.reshape(n_kp, -1)), axis=1)
    valid &= cov_ok
    points = np.where(valid[:, None], p, 0.0)
    covariance = np.where(valid[:, None, None], cov, np.eye(3))
    reproj = np.where(seen & valid[None, :], err, np.nan)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean_conf = np.where(valid, w.sum(axis=0) / np.maximum(inliers.sum(axis=0), 1), 0.0)
    return Triangulated(points=points, covariance=covariance, valid=valid,
                        inliers=inliers & valid[None, :], reproj_px=reproj,
                        confidence=np.clip(mean_conf, 0.0, 1.0))
