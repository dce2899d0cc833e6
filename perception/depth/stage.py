"""The depth stage: one rectified stereo pair → SGBM on a downscaled copy → a world `DepthCloud`.

It runs in the perception node beside the pose views, on the same frame, and hands the safety
node the occupied voxels of the scene (`control.safety.occupancy` decides which of them no
skeleton, background or robot link explains). The pair's calibration is a rectified
two-camera `Rig` (`RectifiedGeometry.from_rig` checks it), posed in the world like every
other view: ``p_world = Rᵀ (p_camera − t)`` for the left camera.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import ConfigError, InputDataError
from hri.core.messages import DepthCloud
from perception.calibration import CameraModel, Rig
from perception.stereo import (
    RectifiedGeometry,
    SgbmParams,
    depth_from_disparity,
    depth_to_points,
    disparity,
    make_sgbm,
)

FloatArray = NDArray[np.float64]
Float32Array = NDArray[np.float32]
ImageArray = NDArray[np.uint8]


@dataclass(frozen=True)
class DepthParams:
    """Depth stage settings.

    scale: the pair is shrunk by this factor (INTER_AREA) before SGBM, in (0, 1]; sgbm: the
    matcher at that size; min_depth, max_depth: points outside [min, max] [m] along the
    optical axis are dropped (SGBM's far range is noise, its near range is outside the
    disparity search); voxel_size: the cloud's down-sampling voxel [m]; stride: every n-th
    pixel per axis is back-projected.
    """

    scale: float = 0.5
    sgbm: SgbmParams = field(default_factory=lambda: SgbmParams(num_disparities=64))
    min_depth: float = 0.3
    max_depth: float = 6.0
    voxel_size: float = 0.05
    stride: int = 2

    def __post_init__(self) -> None:
        if not 0.0 < self.scale <= 1.0:
            raise ConfigError(f"depth scale is {self.scale}; accepted: (0, 1]")
        if not 0.0 < self.min_depth < self.max_depth:
            raise ConfigError(f"depth range [{self.min_depth}, {self.max_depth}] m; accepted: "
                              "0 < min_depth < max_depth")
        if not self.voxel_size > 0.0:
            raise ConfigError(f"depth voxel_size is {self.voxel_size} m; accepted: > 0")
        if self.stride < 1:
            raise ConfigError(f"depth stride is {self.stride}; accepted: an integer >= 1")


@dataclass(frozen=True, eq=False)
class DepthResult:
    """One frame of the stage: the cloud, the depth image [m] at the working size, timings [s]."""

    cloud: DepthCloud
    depth: Float32Array
    sgbm_s: float
    points_s: float


def full_width_disparity(left: ImageArray, right: ImageArray, matcher: Any) -> Float32Array:
    """SGBM disparity (H, W) [px] of a rectified pair over the whole image width; NaN invalid.

    SGBM leaves the first min_disparity + num_disparities columns unmatched (its search would
    leave the right image); padding both images on the left with their edge column lets it
    search there, and a disparity larger than the column (a match inside the padding) is
    dropped. On the aloe pair the band's density goes from 0 to 76 % at 1.2 % bad pixels,
    the rest of the image unchanged (`hri eval stereo`).
    """
    import cv2

    band = int(matcher.getMinDisparity() + matcher.getNumDisparities())
    pad_l = np.asarray(cv2.copyMakeBorder(np.asarray(left), 0, 0, band, 0,
                                          cv2.BORDER_REPLICATE), dtype=np.uint8)
    pad_r = np.asarray(cv2.copyMakeBorder(np.asarray(right), 0, 0, band, 0,
                                          cv2.BORDER_REPLICATE), dtype=np.uint8)
    disp = disparity(pad_l, pad_r, matcher)[:, band:]
    cols = np.arange(disp.shape[1], dtype=np.float32)[None, :]
    disp[disp > cols] = np.nan
    return np.ascontiguousarray(disp)


def _scaled_pair(rig: Rig, scale: float) -> Rig:
    """Return the pair's cameras for images shrunk by ``scale`` (pixel-centre convention)."""
    cams = []
    for cam in rig:
        w, h = cam.image_size
        cams.append(cam.with_image_size(max(1, round(w * scale)), max(1, round(h * scale))))
    return Rig(tuple(cams), rig.source)


class DepthStage:
    """SGBM depth of one rectified pair, as world points voxel-down-sampled with open3d.

    pair: the rectified two-camera rig (left first) at the delivered image size; the matcher
    is built once and reused across frames.
    """

    def __init__(self, pair: Rig, params: DepthParams | None = None) -> None:
        self.params = params if params is not None else DepthParams()
        RectifiedGeometry.from_rig(pair)  # refuses an unrectified pair, naming why
        self.pair = pair
        self.left: CameraModel = pair.cameras[0]
        self.working = RectifiedGeometry.from_rig(_scaled_pair(pair, self.params.scale))
        self.viewpoint = self.left.centre_world
        self._matcher: Any = make_sgbm(self.params.sgbm)

    @property
    def names(self) -> tuple[str, str]:
        """The left and right view names."""
        left, right = self.pair.names
        return left, right

    def _working(self, image: ImageArray, which: str) -> ImageArray:
        import cv2

        a = np.asarray(image)
        w, h = self.left.image_size
        if a.ndim < 2 or a.shape[:2] != (h, w):
            raise InputDataError(f"{which} stereo image is {a.shape[1] if a.ndim > 1 else '?'}x"
                                 f"{a.shape[0] if a.ndim else '?'} but the pair's calibration "
                                 f"is {w}x{h}")
        if self.params.scale == 1.0:
            return a
        return np.asarray(cv2.resize(a, self.working.image_size, interpolation=cv2.INTER_AREA),
                          dtype=np.uint8)

    def depth(self, left: ImageArray, right: ImageArray) -> Float32Array:
        """Depth (h, w) [m] at the working size; NaN where invalid or outside the range."""
        disp = full_width_disparity(self._working(left, "left"), self._working(right, "right"),
                                    self._matcher)
        z = depth_from_disparity(disp, self.working)
        p = self.params
        z[~((z >= p.min_depth) & (z <= p.max_depth))] = np.nan
        return z

    @staticmethod
    def valid_fraction(depth: Float32Array) -> float:
        """Share of the pixels with a depth."""
        return float(np.isfinite(depth).mean()) if depth.size else 0.0

    def __call__(self, left: ImageArray, right: ImageArray, *, stamp_s: float,
                 frame_index: int) -> DepthResult:
        """Depth of one pair → its cloud in the world, stamped with the frame's camera stamp."""
        import open3d as o3d

        t0 = time.perf_counter()
        z = self.depth(left, right)
        t1 = time.perf_counter()
        p_cam = depth_to_points(z, self.working.K_left, stride=self.params.stride,
                                max_depth=self.params.max_depth)
        p_world = (p_cam - self.left.t) @ self.left.R  # Rᵀ (p − t), row-wise
        if p_world.shape[0]:
            cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(p_world))
            p_world = np.asarray(cloud.voxel_down_sample(self.params.voxel_size).points)
        msg = DepthCloud(stamp_s=stamp_s, frame_index=frame_index,
                         points=p_world.astype(np.float32).reshape(-1, 3),
                         viewpoint=self.viewpoint, voxel_size=self.params.voxel_size,
                         valid_fraction=min(max(self.valid_fraction(z), 0.0), 1.0))
        return DepthResult(msg, z, t1 - t0, time.perf_counter() - t1)
