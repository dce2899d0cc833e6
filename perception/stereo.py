"""Stereo depth for a rectified pair: SGBM disparity → depth image [m] → point cloud.

Feeds the depth lookup of keypoints seen in one view only and the occupancy part of the
safety model. Geometry of a rectified pair: same fx, fy, cy in both images, right camera at
+baseline along the left camera's x axis; with d = u_left − u_right,
Z = fx·B / (d − (cx_left − cx_right)).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import InputDataError, choices
from perception.calibration import CameraModel, Rig

if TYPE_CHECKING:
    import open3d

FloatArray = NDArray[np.float64]
Float32Array = NDArray[np.float32]
ImageArray = NDArray[np.uint8]

SgbmMode = Literal["sgbm", "sgbm-3way", "hh"]
_MODES: tuple[SgbmMode, ...] = ("sgbm", "sgbm-3way", "hh")


@dataclass(frozen=True)
class SgbmParams:
    """StereoSGBM settings; num_disparities is a multiple of 16, block_size odd."""

    num_disparities: int = 96
    min_disparity: int = 0
    block_size: int = 5
    uniqueness_ratio: int = 10
    speckle_window_size: int = 100
    speckle_range: int = 2
    disp12_max_diff: int = 1
    mode: SgbmMode = "sgbm-3way"

    def __post_init__(self) -> None:
        if self.num_disparities <= 0 or self.num_disparities % 16:
            raise InputDataError(f"num_disparities = {self.num_disparities}; accepted: a "
                                 "positive multiple of 16")
        if self.block_size < 1 or self.block_size % 2 == 0:
            raise InputDataError(f"block_size = {self.block_size}; accepted: odd and ≥ 1")
        if self.mode not in _MODES:
            raise InputDataError(f"SGBM mode {self.mode!r}; accepted: {choices(_MODES)}")


@dataclass(frozen=True)
class RectifiedGeometry:
    """Intrinsics of a rectified pair: fx, fy, cy shared, cx per image, baseline [m] > 0."""

    fx: float
    fy: float
    cx_left: float
    cx_right: float
    cy: float
    baseline: float
    image_size: tuple[int, int]

    @property
    def K_left(self) -> FloatArray:
        """Left rectified camera matrix (3, 3)."""
        return np.array([[self.fx, 0.0, self.cx_left], [0.0, self.fy, self.cy], [0, 0, 1.0]])

    @classmethod
    def from_rig(cls, rig: Rig, *, tol: float = 1e-6) -> RectifiedGeometry:
        """Read the geometry of a rig that is already rectified (e.g. stereodemo JSON).

        Raises InputDataError, naming the property, for a rig that is not a rectified pair.
        """
        if len(rig) != 2:
            raise InputDataError(f"a stereo pair has 2 cameras, this rig has {len(rig)}")
        left, right = rig.cameras
        bad = []
        if left.dist.size and np.abs(left.dist).max() > tol:
            bad.append(f"{left.name!r} has distortion")
        if right.dist.size and np.abs(right.dist).max() > tol:
            bad.append(f"{right.name!r} has distortion")
        R_rl = right.R @ left.R.T
        if np.abs(R_rl - np.eye(3)).max() > tol:
            bad.append("the cameras are rotated relative to each other")
        t_rl = right.t - R_rl @ left.t
        if abs(t_rl[1]) > tol or abs(t_rl[2]) > tol or t_rl[0] >= 0:
            bad.append(f"the right camera is not on the left camera's +x axis (t = {t_rl})")
        if not (np.isclose(left.K[0, 0], right.K[0, 0]) and np.isclose(left.K[1, 1], right.K[1, 1])
                and np.isclose(left.K[1, 2], right.K[1, 2])):
            bad.append("fx, fy or cy differ between the cameras")
        if left.image_size != right.image_size:
            bad.append(f"image sizes differ ({left.size_text} vs {right.size_text})")
        if bad:
            raise InputDataError("not a rectified stereo pair: " + "; ".join(bad)
                                 + " (rectify first with StereoRectifier)")
        return cls(float(left.K[0, 0]), float(left.K[1, 1]), float(left.K[0, 2]),
                   float(right.K[0, 2]), float(left.K[1, 2]), float(-t_rl[0]), left.image_size)


class StereoRectifier:
    """Rectification maps for a calibrated (unrectified) stereo rig, from cv2.stereoRectify."""

    def __init__(self, rig: Rig, *, alpha: float = 0.0) -> None:
        import cv2

        if len(rig) != 2:
            raise InputDataError(f"a stereo pair has 2 cameras, this rig has {len(rig)}")
        left, right = rig.cameras
        if left.image_size != right.image_size:
            raise InputDataError(f"stereo cameras differ in image size: {left.size_text} vs "
                                 f"{right.size_text}")
        R_rl = right.R @ left.R.T
        T_rl = right.t - R_rl @ left.t
        R1, R2, P1, P2, Q, _, _ = cv2.stereoRectify(left.K, left.dist, right.K, right.dist,
                                                    left.image_size, R_rl, T_rl.reshape(3, 1),
                                                    alpha=alpha)
        self.maps = (
            cv2.initUndistortRectifyMap(left.K, left.dist, R1, P1, left.image_size,
                                        cv2.CV_32FC1),
            cv2.initUndistortRectifyMap(right.K, right.dist, R2, P2, left.image_size,
                                        cv2.CV_32FC1),
        )
        self.R1 = np.asarray(R1, dtype=np.float64)
        self.geometry = RectifiedGeometry(
            fx=float(P1[0, 0]), fy=float(P1[1, 1]), cx_left=float(P1[0, 2]),
            cx_right=float(P2[0, 2]), cy=float(P1[1, 2]),
            baseline=float(-P2[0, 3] / P2[0, 0]), image_size=left.image_size)

    def rectify(self, left: ImageArray, right: ImageArray) -> tuple[ImageArray, ImageArray]:
        """Remap a raw pair into the rectified images."""
        import cv2

        (m1x, m1y), (m2x, m2y) = self.maps
        return (np.asarray(cv2.remap(left, m1x, m1y, cv2.INTER_LINEAR), dtype=np.uint8),
                np.asarray(cv2.remap(right, m2x, m2y, cv2.INTER_LINEAR), dtype=np.uint8))


def _grey(img: ImageArray, which: str) -> ImageArray:
    import cv2

    a: NDArray[Any] = np.asarray(img)
    if a.size == 0:
        raise InputDataError(f"{which} image is empty")
    if a.ndim == 3 and a.shape[2] == 3:
        a = cv2.cvtColor(a, cv2.COLOR_BGR2GRAY)
    elif a.ndim == 3 and a.shape[2] == 1:
        a = a[:, :, 0]
    if a.ndim != 2:
        raise InputDataError(f"{which} image has shape {a.shape}; accepted: (H, W), "
                             "(H, W, 1) or (H, W, 3) BGR")
    return np.ascontiguousarray(a, dtype=np.uint8)


def make_sgbm(params: SgbmParams = SgbmParams()) -> Any:
    """Build an OpenCV StereoSGBM matcher (reusable across frames)."""
    import cv2

    mode = {"sgbm": cv2.STEREO_SGBM_MODE_SGBM, "sgbm-3way": cv2.STEREO_SGBM_MODE_SGBM_3WAY,
            "hh": cv2.STEREO_SGBM_MODE_HH}[params.mode]
    b = params.block_size
    return cv2.StereoSGBM.create(
        minDisparity=params.min_disparity, numDisparities=params.num_disparities, blockSize=b,
        P1=8 * b * b, P2=32 * b * b, disp12MaxDiff=params.disp12_max_diff,
        uniquenessRatio=params.uniqueness_ratio, speckleWindowSize=params.speckle_window_size,
        speckleRange=params.speckle_range, mode=mode)


def disparity(left: ImageArray, right: ImageArray, matcher: Any | None = None) -> Float32Array:
    """Disparity (H, W) [px] of a rectified pair by SGBM; invalid pixels are NaN."""
    gl, gr = _grey(left, "left"), _grey(right, "right")
    if gl.shape != gr.shape:
        raise InputDataError(f"left image is {gl.shape[1]}x{gl.shape[0]} but right is "
                             f"{gr.shape[1]}x{gr.shape[0]}; accepted: equal sizes")
    m = matcher if matcher is not None else make_sgbm()
    raw = np.asarray(m.compute(gl, gr))
    disp = raw.astype(np.float32) / 16.0  # SGBM returns fixed point with 4 fractional bits
    disp[raw <= (m.getMinDisparity() - 1) * 16] = np.nan
    return disp


def depth_from_disparity(disp: Float32Array, geometry: RectifiedGeometry) -> Float32Array:
    """Depth Z (H, W) [m] from disparity [px]; non-positive or NaN disparity → NaN."""
    d = np.asarray(disp, dtype=np.float32) - np.float32(geometry.cx_left - geometry.cx_right)
    with np.errstate(divide="ignore", invalid="ignore"):
        z = np.float32(geometry.fx * geometry.baseline) / d
    z[~(d > 0)] = np.nan
    return z


def depth_image(left: ImageArray, right: ImageArray, geometry: RectifiedGeometry,
                matcher: Any | None = None) -> Float32Array:
    """Depth (H, W) [m] of a rectified pair (SGBM); invalid → NaN."""
    w, h = geometry.image_size
    if np.asarray(left).shape[:2] != (h, w):
        raise InputDataError(f"left image is {np.asarray(left).shape[1]}x"
                             f"{np.asarray(left).shape[0]} but the stereo calibration is {w}x{h}")
    return depth_from_disparity(disparity(left, right, matcher), geometry)


def depth_to_points(depth: Float32Array, K: FloatArray, *, stride: int = 1,
                    max_depth: float = np.inf) -> FloatArray:
    """Back-project a depth image to camera-frame points (N, 3) [m]; NaN pixels are dropped.

    p_camera = Z · K⁻¹ (u, v, 1); only every `stride`-th pixel per axis.
    """
    z = np.asarray(depth, dtype=np.float64)[::stride, ::stride]
    v, u = np.mgrid[0:depth.shape[0]:stride, 0:depth.shape[1]:stride]
    ok = np.isfinite(z) & (z > 0) & (z <= max_depth)
    zz = z[ok]
    x = (u[ok] - K[0, 2] - K[0, 1] * (v[ok] - K[1, 2]) / K[1, 1]) / K[0, 0] * zz
    y = (v[ok] - K[1, 2]) / K[1, 1] * zz
    return np.stack([x, y, zz], axis=-1)


def to_point_cloud(depth: Float32Array, K: FloatArray, *, image: ImageArray | None = None,
                   max_depth: float = 10.0, stride: int = 1) -> open3d.geometry.PointCloud:
    """Open3D point cloud (camera frame, metres) of a depth image, coloured by `image`."""
    import open3d as o3d

    pts = depth_to_points(depth, K, stride=stride, max_depth=max_depth)
    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts))
    if image is not None:
        img = np.asarray(image)[::stride, ::stride]
        z = np.asarray(depth)[::stride, ::stride]
        ok = np.isfinite(z) & (z > 0) & (z <= max_depth)
        col = img[ok].astype(np.float64) / 255.0
        col = np.repeat(col[:, None], 3, axis=1) if col.ndim == 1 else col[:, ::-1]  # BGR→RGB
        pcd.colors = o3d.utility.Vector3dVector(col)
    return pcd


def depth_at(depth: Float32Array, uv: FloatArray, *, window: int = 5,
             min_valid: int = 1) -> FloatArray:
    """Median depth [m] in a window × window box around each pixel (N, 2) → (N,).

    NaN where the box has fewer than `min_valid` valid pixels or lies outside the image.
    """
    if window < 1 or window % 2 == 0:
        raise InputDataError(f"window = {window}; accepted: odd and ≥ 1")
    pts = np.asarray(uv, dtype=np.float64).reshape(-1, 2)
    h, w = depth.shape
    r = window // 2
    out = np.full(len(pts), np.nan)
    for i, (u, v) in enumerate(pts):
        if not (np.isfinite(u) and np.isfinite(v)):
            continue
        iu, iv = int(round(u)), int(round(v))
        if not (0 <= iu < w and 0 <= iv < h):
            continue
        box = depth[max(0, iv - r):iv + r + 1, max(0, iu - r):iu + r + 1]
        vals = box[np.isfinite(box) & (box > 0)]
        if vals.size >= min_valid:
            out[i] = float(np.median(vals))
    return out


def backproject(camera: CameraModel, uv: FloatArray, z: FloatArray) -> FloatArray:
    """World points (N, 3) of pixels (N, 2) at camera depths z (N,) [m], undistorting first."""
    xy = camera.undistort_points(uv)
    p_cam = np.concatenate([xy, np.ones((len(xy), 1))], axis=1) * np.asarray(z)[:, None]
    return (p_cam - camera.t) @ camera.R
