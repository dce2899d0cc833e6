"""Limb keypoints one view sees, placed in 3D between triangulation and the Kalman filter.

A keypoint that triangulation left invalid (one view has it, or the views disagree) but whose
parent in the limb chain is measured lies on the view's ray at the bone's length from the
parent: the ray meets the sphere of that radius around the parent in up to two points, and
the one nearest the track's own prior (its Kalman estimate) is taken. The bone's length is the
track's own, measured from multi-view frames (`BoneLengths`). The covariance is honest: the
pixel noise across the ray; along it, how far the root moves when the bone length changes by
its std and when the ray's distance to the parent changes by the pixel noise and the parent's
error (both unbounded where the ray grazes the sphere), plus the parent's own covariance.

Measured on the Balancing recording (fast profile, cam01+cam04; `PeopleConfig.one_view_recovery`,
off by default): the 2D keypoints that one view alone has are themselves poor there (8 px median,
55 px p90 from the reference's projection) and so are their parents (112 mm median), so a
recovery is rarely right: fusing every recovery left the recovered keypoints at 143–183 mm median
(p90 330 mm) and dragged the rest (p90 134 → 180 mm); recovering only keypoints that no
multi-view measurement keeps alive, with the covariance limits below, recovers 8 keypoint-frames
(missing 180 → 172) at 93 mm median (max 113 mm). The cause of most missing keypoints is the
network not finding the part in the second view at all.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import InputDataError
from perception.association import Observation
from perception.calibration import CameraModel
from perception.triangulation import Triangulated

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

# (parent, child) COCO-18 pairs in recovery order: with `RecoveryParams.chain` a child
# recovered here may be the parent of the next (hip → knee → ankle, shoulder → elbow → wrist).
# A hip from the other hip was measured the worst (Balancing eval: 302 mm median at the time
# of recovery; OpenPose's hips are loosely defined), so hips and shoulders are never children.
LIMB_CHAIN: tuple[tuple[int, int], ...] = (
    (8, 9), (11, 12), (9, 10), (12, 13), (2, 3), (5, 6), (3, 4), (6, 7),
)


@dataclass(frozen=True)
class RecoveryParams:
    """Thresholds of `recover_from_one_view`.

    min_samples: multi-view measurements of a bone's length before it is used;
    min_bone_std_m: floor of a bone length's std [m] (keypoints are not joint centres);
    reach_sigma: a ray that misses the sphere by at most this many bone stds touches it
    (at its closest point); farther, the bone cannot reach the ray and nothing is recovered;
    max_along_std_m: a recovery whose std along the ray exceeds this [m] is not made;
    max_prior_m: the chosen root must lie within this distance [m] of the prior;
    chain: a keypoint recovered here may serve as the parent of the next (else parents must
    be triangulated).
    """

    min_samples: int = 5
    min_bone_std_m: float = 0.02
    reach_sigma: float = 2.0
    max_along_std_m: float = 0.15
    max_prior_m: float = 0.35
    chain: bool = False

    def __post_init__(self) -> None:
        if self.min_samples < 1:
            raise InputDataError(f"RecoveryParams.min_samples is {self.min_samples}; "
                                 "accepted: >= 1")
        for name in ("min_bone_std_m", "max_along_std_m", "max_prior_m"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise InputDataError(f"RecoveryParams.{name} is {v}; accepted: > 0")
        if not (np.isfinite(self.reach_sigma) and self.reach_sigma >= 0):
            raise InputDataError(f"RecoveryParams.reach_sigma is {self.reach_sigma}; "
                                 "accepted: >= 0")


class BoneLengths:
    """Running mean and std of one person's bone lengths (`LIMB_CHAIN`) [m]."""

    def __init__(self) -> None:
        self.count: dict[tuple[int, int], int] = {}
        self._mean: dict[tuple[int, int], float] = {}
        self._m2: dict[tuple[int, int], float] = {}

    @staticmethod
    def _key(a: int, b: int) -> tuple[int, int]:
        return (a, b) if a < b else (b, a)

    def add(self, points: FloatArray, valid: BoolArray) -> None:
        """Add the lengths of every bone whose two keypoints are valid in points (K, 3) [m]."""
        for a, b in LIMB_CHAIN:
            key = self._key(a, b)
            if not (valid[a] and valid[b]):
                continue
            length = float(np.linalg.norm(points[a] - points[b]))
            n = self.count.get(key, 0) + 1
            mean = self._mean.get(key, 0.0)
            delta = length - mean
            mean += delta / n
            self.count[key] = n
            self._mean[key] = mean
            self._m2[key] = self._m2.get(key, 0.0) + delta * (length - mean)

    def length(self, a: int, b: int, min_samples: int, min_std_m: float
               ) -> tuple[float, float] | None:
        """Return (mean, std) [m] of bone a–b, or None with fewer than min_samples samples."""
        key = self._key(a, b)
        n = self.count.get(key, 0)
        if n < min_samples:
            return None
        var = self._m2[key] / (n - 1) if n > 1 else 0.0
        return self._mean[key], max(float(np.sqrt(max(var, 0.0))), min_std_m)


def camera_ray(cam: CameraModel, uv_px: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Return the world ray (origin (3,), unit direction (3,)) of a distorted pixel (2,)."""
    xy = cam.undistort_points(np.asarray(uv_px, dtype=np.float64).reshape(1, 2))[0]
    d_cam = np.array([xy[0], xy[1], 1.0])
    d_world = cam.R.T @ (d_cam / np.linalg.norm(d_cam))
    return np.asarray(cam.centre_world, dtype=np.float64), np.asarray(d_world)


def ray_sphere(origin: FloatArray, direction: FloatArray, centre: FloatArray, radius: float,
               tolerance: float = 0.0) -> tuple[float, float] | None:
    """Return the ray parameters (t_near, t_far) where the ray meets the sphere.

    direction must be a unit vector; a ray passing at most `tolerance` [m] outside the sphere
    touches it at its closest point (t_near = t_far). None when it passes farther away or the
    sphere lies behind the origin.
    """
    t0 = float(np.dot(centre - origin, direction))  # closest approach
    rho = float(np.linalg.norm(origin + t0 * direction - centre))
    if rho > radius + tolerance:
        return None
    h = float(np.sqrt(max(radius**2 - rho**2, 0.0)))
    if t0 + h <= 0.0:
        return None
    return max(t0 - h, 0.0), t0 + h


def recover_point(cam: CameraModel, uv_px: FloatArray, sigma_px: float, parent: FloatArray,
                  parent_cov: FloatArray, bone_m: float, bone_std_m: float,
                  prior: FloatArray, params: RecoveryParams
                  ) -> tuple[FloatArray, FloatArray] | None:
    """Place a keypoint seen at uv_px (2,) in cam at bone_m [m] from parent (3,) on its ray.

    Returns (point (3,), covariance (3, 3)) [m, m²], the root nearest prior (3,), or None when
    the bone cannot reach the ray, the result is too uncertain along the ray, or it is farther
    than params.max_prior_m from the prior.
    """
    origin, d = camera_ray(cam, uv_px)
    roots = ray_sphere(origin, d, parent, bone_m, params.reach_sigma * bone_std_m)
    if roots is None:
        return None
    cands = [origin + t * d for t in roots]
    dist = [float(np.linalg.norm(c - prior)) for c in cands]
    k = int(np.argmin(dist))
    if dist[k] > params.max_prior_m:
        return None
    point = cands[k]
    t = roots[k]
    # along the ray: the half-chord h(L) = sqrt(L² − ρ²) moves by this much for L ± σ_L
    t0 = float(np.dot(parent - origin, d))
    rho = float(np.linalg.norm(origin + t0 * d - parent))

    def half_chord(length: float, r: float = rho) -> float:
        return float(np.sqrt(max(length**2 - r**2, 0.0)))

    length = max(bone_m, rho)
    h = half_chord(length)
    across = sigma_px * t / float(cam.K[0, 0])
    # the root moves along the ray when the bone length changes (σ_L) and when the ray's
    # distance ρ to the parent changes (pixel noise across the ray, the parent's own error):
    # ∂h/∂ρ = −ρ/h, unbounded where the ray grazes the sphere
    parent_std = float(np.sqrt(max(np.linalg.eigvalsh(parent_cov)[-1], 0.0)))
    d_rho = float(np.hypot(across, parent_std))
    by_length = max(half_chord(length + bone_std_m) - h, h - half_chord(length - bone_std_m))
    by_rho = max(h - half_chord(length, rho + d_rho),
                 half_chord(length, max(rho - d_rho, 0.0)) - h)
    along = float(np.hypot(by_length, by_rho))
    if along > params.max_along_std_m:
        return None
    cov = across**2 * (np.eye(3) - np.outer(d, d)) + along**2 * np.outer(d, d) \
        + np.asarray(parent_cov, dtype=np.float64)
    return point, cov


def recover_from_one_view(tri: Triangulated, cameras: Sequence[CameraModel],
                          observations: Sequence[Observation], bones: BoneLengths,
                          prior: FloatArray, prior_valid: BoolArray, sigma_px: float,
                          min_confidence: float, params: RecoveryParams
                          ) -> tuple[Triangulated, BoolArray]:
    """Fill invalid limb keypoints of tri from single-view rays and bone lengths.

    cameras[i] saw observations[i]; prior (K, 3) [m] with prior_valid (K,): the track's own
    estimate of each keypoint now (a root is chosen by it; no prior, no recovery). Returns the
    new Triangulated and which keypoints were recovered (K,).
    """
    points = tri.points.copy()
    cov = tri.covariance.copy()
    valid = tri.valid.copy()
    conf = tri.confidence.copy()
    recovered = np.zeros(len(valid), dtype=bool)
    measured = tri.valid
    for parent, child in LIMB_CHAIN:
        parent_ok = valid[parent] if params.chain else measured[parent]
        if valid[child] or not parent_ok or not prior_valid[child]:
            continue
        bone = bones.length(parent, child, params.min_samples, params.min_bone_std_m)
        if bone is None:
            continue
        best: tuple[float, FloatArray, FloatArray, float] | None = None
        for cam, obs in zip(cameras, observations, strict=True):
            c = float(obs.confidence[child])
            uv = obs.keypoints_px[child]
            if not (c >= min_confidence and np.all(np.isfinite(uv))):
                continue
            got = recover_point(cam, uv, sigma_px / np.sqrt(c), points[parent], cov[parent],
                                bone[0], bone[1], prior[child], params)
            if got is None:
                continue
            d = float(np.linalg.norm(got[0] - prior[child]))
            if best is None or d < best[0]:
                best = (d, got[0], got[1], c)
        if best is not None:
            _, points[child], cov[child], conf[child] = best
            valid[child] = recovered[child] = True
    if not recovered.any():
        return tri, recovered
    return replace(tri, points=points, covariance=cov, valid=valid, confidence=conf), recovered


def ray_measurements(tri: Triangulated, cameras: Sequence[CameraModel],
                     observations: Sequence[Observation], prior: FloatArray,
                     prior_valid: BoolArray, sigma_px: float, min_confidence: float,
                     along_std_m: float, gate_px: float = np.inf
                     ) -> tuple[Triangulated, BoolArray]:
    """Turn keypoints exactly one view sees into ray measurements for a live Kalman keypoint.

    A keypoint triangulation left invalid, seen by one view only, whose track estimate
    prior (K, 3) [m] is valid (prior_valid (K,)) gets the point of the view's ray nearest
    the prior, with covariance: the pixel noise across the ray, along_std_m [m] along it.
    With along_std_m far above the prior's std this is the filter's 2D (bearing) update:
    the view corrects the keypoint across its ray and the depth stays the prediction's.
    A view's keypoint farther than gate_px [px] from the prior's projection is not used (a
    fixed image-space gate: the prior's own covariance may be wide enough to pass anything).
    Returns the new Triangulated and which keypoints were added (K,).
    """
    seen = np.stack([(o.confidence >= min_confidence)
                     & np.all(np.isfinite(o.keypoints_px), axis=1) for o in observations])
    want = ~tri.valid & prior_valid & (seen.sum(axis=0) == 1)
    if not want.any():
        return tri, want
    points = tri.points.copy()
    cov = tri.covariance.copy()
    conf = tri.confidence.copy()
    for k in np.flatnonzero(want):
        v = int(np.flatnonzero(seen[:, k])[0])
        cam, obs = cameras[v], observations[v]
        if np.isfinite(gate_px):
            uv_prior = cam.project(prior[k][None])[0]
            if not np.linalg.norm(uv_prior - obs.keypoints_px[k]) <= gate_px:
                want[k] = False
                continue
        origin, d = camera_ray(cam, obs.keypoints_px[k])
        t = max(float(np.dot(prior[k] - origin, d)), 0.0)
        c = float(obs.confidence[k])
        across = sigma_px / np.sqrt(c) * t / float(cam.K[0, 0])
        points[k] = origin + t * d
        cov[k] = across**2 * (np.eye(3) - np.outer(d, d)) + along_std_m**2 * np.outer(d, d)
        conf[k] = c
    if not want.any():
        return tri, want
    return replace(tri, points=points, covariance=cov, valid=tri.valid | want,
                   confidence=conf), want
