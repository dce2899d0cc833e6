"""Calibrated keypoint uncertainty: what the perception stage reports → the bounds hitboxes use.

The pipeline's Kalman filter reports a position and a velocity covariance per keypoint, but
they are not calibrated: measured against the reference skeleton its normalised innovation is
several times what it should be, and part of the error (the keypoint definition offset, a
limb the filter trusts while it is mislabelled) is not in them at all. The hitboxes need a
bound that covers the actual error with a stated probability. Per keypoint, with s the
reported standard deviation (sqrt of the largest eigenvalue of the reported covariance):

    bound = floor + factor · s          (position [m] and velocity [m/s] alike)

calibrated on the measured errors of `hri eval perception` so that the chosen coverage of
them lies within (`control.safety.profile`: per keypoint the pair with the
smallest mean bound). Where the message has no covariance (a velocity without
``velocity_covariance``), the keypoint's coverage quantile of its error norm stands instead.

`UncertaintyCalibration.apply` rewrites a skeleton's covariances to (bound / k)² · I, so
`HitboxModel` (radius + k·σ, speed bound + k·σ_v) inflates by exactly the calibrated bound.
The safety node applies it to every received skeleton; the safety suite reports the same
bounds (`PerceptionProfile.bounds` / `velocity_bounds` call the functions here), so the suite
measures the rule the pipeline runs. `UncertaintyCalibration.reported` is the uncalibrated
rule (k · reported position std, one velocity std for every keypoint).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import ConfigError
from hri.core.messages import N_KEYPOINTS, Skeleton3D

FloatArray = NDArray[np.float64]


def largest_std(cov: FloatArray) -> FloatArray:
    """Return sqrt of the largest eigenvalue of each covariance (..., 3, 3), clipped at 0."""
    c = np.asarray(cov, dtype=np.float64)
    eig = np.linalg.eigvalsh(0.5 * (c + np.swapaxes(c, -1, -2)))[..., -1]
    out: FloatArray = np.sqrt(np.maximum(eig, 0.0))
    return out


def calibrated_bounds(std: FloatArray, floor: FloatArray, factor: FloatArray,
                      fallback: FloatArray) -> FloatArray:
    """Return floor + factor · std per keypoint, the fallback where std is not finite.

    std: (..., 18) reported standard deviations (NaN: none reported); floor, factor,
    fallback: (18,). A keypoint with factor 0 never needs a std (its bound is its floor).
    """
    s = np.asarray(std, dtype=np.float64)
    known = np.isfinite(s)
    b = floor + factor * np.where(known, s, 0.0)
    out: FloatArray = np.where(known | (factor == 0.0), b, fallback)
    return out


def _vector(name: str, value: object) -> FloatArray:
    arr = np.broadcast_to(np.asarray(value, dtype=np.float64), (N_KEYPOINTS,)).copy()
    if not np.all(np.isfinite(arr)) or np.any(arr < 0.0):
        raise ConfigError(f"uncertainty calibration {name} must be {N_KEYPOINTS} finite values "
                          f">= 0 (one per COCO-18 keypoint), got {value!r}")
    return arr


@dataclass(frozen=True)
class UncertaintyCalibration:
    """Per-keypoint bound = floor + factor · reported std, for positions and velocities.

    k_sigma: the hitbox model's k (covariances are written as (bound / k)²); position_*:
    floor [m], factor, fallback [m] (the bound where no std is reported); velocity_*: the same
    in m/s. Arrays (18,) in `hri.core.messages.KEYPOINT_NAMES` order (a scalar broadcasts).
    source: where the figures come from (for logs and result files).
    """

    k_sigma: float
    position_floor_m: FloatArray
    position_factor: FloatArray
    position_fallback_m: FloatArray
    velocity_floor_mps: FloatArray
    velocity_factor: FloatArray
    velocity_fallback_mps: FloatArray
    source: str = field(default="", compare=False)

    def __post_init__(self) -> None:
        if not (np.isfinite(self.k_sigma) and self.k_sigma > 0.0):
            raise ConfigError(f"uncertainty calibration k_sigma must be > 0, got "
                              f"{self.k_sigma}")
        for f in dataclasses.fields(self):
            if f.name not in ("k_sigma", "source"):
                object.__setattr__(self, f.name, _vector(f.name, getattr(self, f.name)))

    @staticmethod
    def reported(k_sigma: float, velocity_sigma: float) -> UncertaintyCalibration:
        """Return the uncalibrated rule: k · reported position std; k · velocity_sigma."""
        if not (np.isfinite(velocity_sigma) and velocity_sigma >= 0.0):
            raise ConfigError(f"velocity_sigma must be >= 0 m/s, got {velocity_sigma}")
        kv = k_sigma * velocity_sigma
        return UncertaintyCalibration(
            k_sigma=k_sigma, position_floor_m=np.zeros(N_KEYPOINTS),
            position_factor=np.full(N_KEYPOINTS, k_sigma),
            position_fallback_m=np.zeros(N_KEYPOINTS),
            velocity_floor_mps=np.full(N_KEYPOINTS, kv), velocity_factor=np.zeros(N_KEYPOINTS),
            velocity_fallback_mps=np.full(N_KEYPOINTS, kv),
            source=f"reported: k {k_sigma} x position std; velocity std {velocity_sigma} m/s")

    def position_bounds(self, std: FloatArray) -> FloatArray:
        """Return the position bounds [m] (..., 18) for reported stds (..., 18) [m]."""
        return calibrated_bounds(std, self.position_floor_m, self.position_factor,
                                 self.position_fallback_m)

    def velocity_bounds(self, std: FloatArray) -> FloatArray:
        """Return the velocity bounds [m/s] (..., 18) for reported stds (..., 18) [m/s]."""
        return calibrated_bounds(std, self.velocity_floor_mps, self.velocity_factor,
                                 self.velocity_fallback_mps)

    def apply(self, skeleton: Skeleton3D) -> Skeleton3D:
        """Return the skeleton with its covariances replaced by the calibrated (bound / k)² · I.

        Invalid keypoints keep their placeholders; a skeleton without a velocity covariance
        gets each keypoint's velocity fallback.
        """
        k = self.k_sigma
        b_p = self.position_bounds(largest_std(skeleton.covariance))
        v_std = (np.full(N_KEYPOINTS, np.nan) if skeleton.velocity_covariance is None
                 else largest_std(skeleton.velocity_covariance))
        b_v = self.velocity_bounds(v_std)
        eye = np.eye(3)[None]
        valid = np.asarray(skeleton.valid, dtype=bool)[:, None, None]
        cov = np.where(valid, eye * ((b_p / k) ** 2)[:, None, None], skeleton.covariance)
        vcov = eye * ((b_v / k) ** 2)[:, None, None]
        return dataclasses.replace(skeleton, covariance=cov, velocity_covariance=vcov)

    def summary(self) -> dict[str, object]:
        """JSON-ready description (rounded)."""
        def r(a: FloatArray) -> list[float]:
            return [round(float(x), 4) for x in a]
        return {"k_sigma": self.k_sigma, "source": self.source,
                "position_floor_m": r(self.position_floor_m),
                "position_factor": r(self.position_factor),
                "velocity_floor_mps": r(self.velocity_floor_mps),
                "velocity_factor": r(self.velocity_factor)}
