"""Camera models and calibration loaders: the geometry every view of a rig is interpreted with.

Conventions (fixed here once): pixel coordinates (u, v) with the origin at the centre of the
top-left pixel, u to the right, v down; camera optical frame x right, y down, z forward;
`R`, `t` map world to camera, `p_camera = R @ p_world + t`; distortion coefficients in
OpenCV order (k1, k2, p1, p2[, k3[, k4, k5, k6]]); image size as (width, height) in pixels;
lengths in metres.

Loaders: Pose2Sim TOML, OpenCV YAML/XML stereo calibration (`cv2.FileStorage`, keys of
OpenCV's stereo_calib sample: M1 D1 M2 D2 R T, optional image size), stereodemo JSON and
Qualisys QCA (`perception.qualisys`).
"""

from __future__ import annotations

import json
import math
import tomllib
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import InputDataError, choices

FloatArray = NDArray[np.float64]

CalibrationFormat = Literal["pose2sim-toml", "opencv", "stereodemo-json", "qualisys-qca"]
_SUFFIX_FORMAT: dict[str, CalibrationFormat] = {
    ".toml": "pose2sim-toml",
    ".yml": "opencv",
    ".yaml": "opencv",
    ".xml": "opencv",
    ".json": "stereodemo-json",
    ".qca.txt": "qualisys-qca",
    ".qca": "qualisys-qca",
}
_ORTHONORMAL_TOL = 1e-6


def _finite(name: str, what: str, a: FloatArray) -> None:
    if not np.all(np.isfinite(a)):
        raise InputDataError(f"calibration for camera {name!r}: {what} contains NaN or inf: {a}")


@dataclass(frozen=True)
class CameraModel:
    """A pinhole camera with OpenCV distortion, posed in the world.

    K: intrinsics (3, 3) [px]; dist: distortion (n,) with n in {0, 4, 5, 8};
    R: rotation world→camera (3, 3); t: translation world→camera (3,) [m];
    image_size: (width, height) [px]. Validated on construction.
    """

    name: str
    K: FloatArray
    dist: FloatArray
    R: FloatArray
    t: FloatArray
    image_size: tuple[int, int]

    def __post_init__(self) -> None:
        K = np.asarray(self.K, dtype=np.float64)
        dist = np.asarray(self.dist, dtype=np.float64).reshape(-1)
        R = np.asarray(self.R, dtype=np.float64)
        t = np.asarray(self.t, dtype=np.float64).reshape(-1)
        n = self.name
        if K.shape != (3, 3):
            raise InputDataError(f"calibration for camera {n!r}: K has shape {K.shape}, "
                                 "accepted: (3, 3)")
        if R.shape != (3, 3):
            raise InputDataError(f"calibration for camera {n!r}: R has shape {R.shape}, "
                                 "accepted: (3, 3)")
        if t.shape != (3,):
            raise InputDataError(f"calibration for camera {n!r}: t has shape {t.shape}, "
                                 "accepted: (3,)")
        if dist.size not in (0, 4, 5, 8):
            raise InputDataError(f"calibration for camera {n!r}: {dist.size} distortion "
                                 "coefficients, accepted: 0, 4, 5 or 8 (OpenCV order)")
        for what, a in (("K", K), ("distortion", dist), ("R", R), ("t", t)):
            _finite(n, what, a)
        if K[0, 0] <= 0 or K[1, 1] <= 0:
            raise InputDataError(f"calibration for camera {n!r}: focal lengths fx={K[0, 0]}, "
                                 f"fy={K[1, 1]} px; accepted: both > 0")
        if not np.allclose(K[2], [0.0, 0.0, 1.0]):
            raise InputDataError(f"calibration for camera {n!r}: last row of K is {K[2]}, "
                                 "accepted: [0, 0, 1]")
        err = float(np.abs(R.T @ R - np.eye(3)).max())
        if err > _ORTHONORMAL_TOL or np.linalg.det(R) < 0:
            raise InputDataError(f"calibration for camera {n!r}: R is not a rotation "
                                 f"(|RᵀR − I| = {err:.2e}, det = {np.linalg.det(R):.3f}); "
                                 "accepted: orthonormal with det +1")
        w, h = self.image_size
        if int(w) != w or int(h) != h or w <= 0 or h <= 0:
            raise InputDataError(f"calibration for camera {n!r}: image size {w}x{h}, "
                                 "accepted: positive whole pixels (width x height)")
        object.__setattr__(self, "K", K)
        object.__setattr__(self, "dist", dist)
        object.__setattr__(self, "R", R)
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "image_size", (int(w), int(h)))

    @property
    def P(self) -> FloatArray:
        """Projection matrix K [R | t] (3, 4), for undistorted pixels."""
        P: FloatArray = self.K @ np.hstack([self.R, self.t[:, None]])
        return P

    @property
    def centre_world(self) -> FloatArray:
        """Optical centre in the world frame (3,) [m]: −Rᵀ t."""
        return -self.R.T @ self.t

    @property
    def size_text(self) -> str:
        """Image size as 'WIDTHxHEIGHT' for messages."""
        return f"{self.image_size[0]}x{self.image_size[1]}"

    def to_camera(self, p_world: FloatArray) -> FloatArray:
        """Points in the camera frame (N, 3) from world points (N, 3)."""
        return np.asarray(p_world, dtype=np.float64) @ self.R.T + self.t

    def distort_normalized(self, xy: FloatArray) -> FloatArray:
        """Apply the distortion model to normalized image points (N, 2) → (N, 2)."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        d = np.zeros(8)
        d[: self.dist.size] = self.dist
        k1, k2, p1, p2, k3, k4, k5, k6 = d
        x, y = xy[:, 0], xy[:, 1]
        r2 = x * x + y * y
        radial = (1 + r2 * (k1 + r2 * (k2 + r2 * k3))) / (1 + r2 * (k4 + r2 * (k5 + r2 * k6)))
        xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x)
        yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y
        return np.stack([xd, yd], axis=-1)

    def project(self, p_world: FloatArray) -> FloatArray:
        """Distorted pixel coordinates (N, 2) of world points (N, 3); behind-camera → NaN."""
        p_cam = self.to_camera(np.asarray(p_world, dtype=np.float64).reshape(-1, 3))
        z = p_cam[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            xy = p_cam[:, :2] / z[:, None]
        xy[z <= 0] = np.nan
        xyd = self.distort_normalized(xy)
        uv = xyd @ self.K[:2, :2].T + self.K[:2, 2]
        return uv

    def undistort_points(self, uv: FloatArray, *,
                         output: Literal["normalized", "pixel"] = "normalized") -> FloatArray:
        """Remove distortion from pixels (N, 2).

        Returns normalized coordinates (x/z, y/z) or, with output="pixel", ideal pixels
        K·(x/z, y/z, 1) that `P` projects to. NaN inputs stay NaN.
        """
        import cv2

        uv = np.asarray(uv, dtype=np.float64).reshape(-1, 2)
        out = np.full_like(uv, np.nan)
        ok = np.all(np.isfinite(uv), axis=1)
        if ok.any():
            criteria = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 40, 1e-12)
            # OpenCV 5: criteria is a keyword of undistortPoints (5 fixed iterations without).
            xy = cv2.undistortPoints(uv[ok].reshape(-1, 1, 2), self.K, self.dist,
                                     criteria=criteria).reshape(-1, 2)
            out[ok] = xy
        if output == "pixel":
            out = out @ self.K[:2, :2].T + self.K[:2, 2]
        return out

    def with_image_size(self, width: int, height: int) -> CameraModel:
        """Return this camera for frames resampled to (width, height), K scaled per axis.

        Uses the pixel-centre convention: u' + ½ = (u + ½)·sx.
        """
        sx = width / self.image_size[0]
        sy = height / self.image_size[1]
        K = self.K.copy()
        K[0, 0] *= sx
        K[0, 1] *= sx
        K[1, 1] *= sy
        K[0, 2] = (K[0, 2] + 0.5) * sx - 0.5
        K[1, 2] = (K[1, 2] + 0.5) * sy - 0.5
        return replace(self, K=K, image_size=(width, height))


@dataclass(frozen=True)
class Rig:
    """The cameras of one rig, in view order; names are unique.

    baseline: for a rectified stereo pair, the distance between the optical centres [m].
    """

    cameras: tuple[CameraModel, ...]
    source: str = field(default="", compare=False)

    def __post_init__(self) -> None:
        if not self.cameras:
            raise InputDataError("calibration has no cameras; accepted: at least one")
        names = [c.name for c in self.cameras]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise InputDataError(f"calibration names camera(s) {choices(dup)} more than once")

    @property
    def names(self) -> tuple[str, ...]:
        """Camera names in view order."""
        return tuple(c.name for c in self.cameras)

    def __getitem__(self, name: str) -> CameraModel:
        for c in self.cameras:
            if c.name == name:
                return c
        raise InputDataError(f"calibration has no camera {name!r}; it has {choices(self.names)}")

    def __iter__(self) -> Iterator[CameraModel]:
        return iter(self.cameras)

    def __len__(self) -> int:
        return len(self.cameras)

    def select(self, names: Iterable[str]) -> Rig:
        """Return the sub-rig of the named cameras, in the given order."""
        return Rig(tuple(self[n] for n in names), self.source)

    def renamed(self, mapping: Mapping[str, str]) -> Rig:
        """Return the rig with cameras renamed (old name → new name; others kept)."""
        return Rig(tuple(replace(c, name=mapping.get(c.name, c.name)) for c in self.cameras),
                   self.source)

    def projection_matrices(self) -> FloatArray:
        """Stacked P = K [R | t] (n_cameras, 3, 4)."""
        return np.stack([c.P for c in self.cameras])

    def centres_world(self) -> FloatArray:
        """Optical centres in the world frame (n_cameras, 3) [m]."""
        return np.stack([c.centre_world for c in self.cameras])

    def check_views(self, sizes: Mapping[str, tuple[int, int]]) -> None:
        """Raise InputDataError unless the views match the cameras by name and size.

        sizes: view name → (width, height) [px] of its frames.
        """
        missing = [n for n in sizes if n not in self.names]
        if missing:
            raise InputDataError(f"no calibration for view(s) {choices(missing)}; the "
                                 f"calibration has camera(s) {choices(self.names)}")
        for name, (w, h) in sizes.items():
            cam = self[name]
            if cam.image_size != (w, h):
                raise InputDataError(f"calibration for camera {name!r} has image size "
                                     f"{cam.size_text} but the video is {w}x{h}")


# ---------------------------------------------------------------- loaders


def _rodrigues(rvec: Sequence[float], where: str) -> FloatArray:
    import cv2

    r = np.asarray(rvec, dtype=np.float64).reshape(-1)
    if r.shape != (3,) or not np.all(np.isfinite(r)):
        raise InputDataError(f"{where}: rotation {list(r)} is not a finite Rodrigues 3-vector")
    R, _ = cv2.Rodrigues(r)
    return np.asarray(R, dtype=np.float64)


def load_pose2sim_toml(path: str | Path) -> Rig:
    """Load a Pose2Sim calibration TOML (one table per camera, plus optional [metadata]).

    Keys per camera: name, size [w, h], matrix (3x3), distortions [k1, k2, p1, p2],
    rotation (Rodrigues, world→camera), translation [m], fisheye (must be false).
    """
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except (OSError, tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise InputDataError(f"cannot read Pose2Sim calibration {path}: {exc}") from exc
    cams = []
    for key, table in data.items():
        if key == "metadata" or not isinstance(table, dict):
            continue
        where = f"{path} [{key}]"
        need = ("size", "matrix", "distortions", "rotation", "translation")
        lacking = [k for k in need if k not in table]
        if lacking:
            raise InputDataError(f"{where}: missing key(s) {choices(lacking)}; a Pose2Sim "
                                 f"camera table needs {choices(need)}")
        if table.get("fisheye", False):
            raise InputDataError(f"{where}: fisheye cameras are not supported; accepted: "
                                 "fisheye = false")
        size = [float(v) for v in table["size"]]
        if len(size) != 2 or any(not math.isfinite(v) or v != int(v) for v in size):
            raise InputDataError(f"{where}: size {size}; accepted: [width, height] in pixels")
        cams.append(CameraModel(
            name=str(table.get("name", key)),
            K=np.asarray(table["matrix"], dtype=np.float64),
            dist=np.asarray(table["distortions"], dtype=np.float64),
            R=_rodrigues(table["rotation"], where),
            t=np.asarray(table["translation"], dtype=np.float64),
            image_size=(int(size[0]), int(size[1])),
        ))
    return Rig(tuple(cams), str(path))


def save_pose2sim_toml(path: str | Path, rig: Rig) -> None:
    """Write a rig as Pose2Sim TOML (readable by `load_pose2sim_toml`)."""
    import cv2

    def fmt(a: Any) -> str:
        return json.dumps(np.asarray(a, dtype=np.float64).tolist())

    lines = []
    for c in rig:
        rvec, _ = cv2.Rodrigues(c.R)
        lines += [
            f"[{c.name}]",
            f'name = "{c.name}"',
            f"size = {fmt([float(c.image_size[0]), float(c.image_size[1])])}",
            f"matrix = {fmt(c.K)}",
            f"distortions = {fmt(c.dist)}",
            f"rotation = {fmt(rvec.reshape(-1))}",
            f"translation = {fmt(c.t)}",
            "fisheye = false",
            "",
        ]
    Path(path).write_text("\n".join(lines))


def _fs_mat(fs: Any, key: str) -> FloatArray | None:
    node = fs.getNode(key)
    if node.empty():
        return None
    if node.isSeq():
        return np.asarray([node.at(i).real() for i in range(node.size())], dtype=np.float64)
    if node.isInt() or node.isReal():
        return np.asarray([node.real()], dtype=np.float64)
    m = node.mat() if node.isMap() else None
    if m is None:
        raise InputDataError(f"calibration key {key!r} is neither a number nor a matrix")
    return np.asarray(m, dtype=np.float64)


def load_opencv_stereo(path: str | Path, *, names: tuple[str, str] = ("left", "right"),
                       image_size: tuple[int, int] | None = None) -> Rig:
    """Load an OpenCV FileStorage (YAML/XML) stereo calibration as a two-camera rig.

    Keys: M1, D1, M2, D2 (intrinsics; K1/K2 accepted for M1/M2), and optionally R, T
    (right camera from left camera: p_right = R p_left + T, T in metres) and image_width,
    image_height (else pass `image_size`). The world frame is the left camera. An
    intrinsics-only file (OpenCV's sample intrinsics.yml) is rejected, naming the missing keys.
    """
    import cv2

    path = Path(path)
    if not path.is_file():
        raise InputDataError(f"OpenCV calibration {path} does not exist")
    try:
        fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)
    except cv2.error as exc:
        raise InputDataError(f"cannot parse OpenCV calibration {path}: {exc}") from exc
    if not fs.isOpened():
        raise InputDataError(f"cannot open OpenCV calibration {path}; accepted: YAML or XML "
                             "written by cv2.FileStorage")
    try:
        K1 = _fs_mat(fs, "M1") if not fs.getNode("M1").empty() else _fs_mat(fs, "K1")
        K2 = _fs_mat(fs, "M2") if not fs.getNode("M2").empty() else _fs_mat(fs, "K2")
        D1, D2 = _fs_mat(fs, "D1"), _fs_mat(fs, "D2")
        R, T = _fs_mat(fs, "R"), _fs_mat(fs, "T")
        w, h = _fs_mat(fs, "image_width"), _fs_mat(fs, "image_height")
    finally:
        fs.release()
    found = {"M1": K1, "D1": D1, "M2": K2, "D2": D2, "R": R, "T": T}
    lacking = [k for k, v in found.items() if v is None]
    if lacking:
        raise InputDataError(f"{path}: missing key(s) {choices(lacking)}; a stereo calibration "
                             "needs M1, D1, M2, D2, R, T")
    if image_size is None:
        if w is None or h is None:
            raise InputDataError(f"{path}: no image_width/image_height; pass image_size")
        image_size = (int(w.reshape(-1)[0]), int(h.reshape(-1)[0]))
    assert K1 is not None and K2 is not None and D1 is not None and D2 is not None
    assert R is not None and T is not None
    if R.size == 3:
        R = _rodrigues(R.reshape(-1).tolist(), str(path))
    left = CameraModel(names[0], K1, D1.reshape(-1), np.eye(3), np.zeros(3), image_size)
    right = CameraModel(names[1], K2, D2.reshape(-1), R.reshape(3, 3), T.reshape(-1),
                        image_size)
    return Rig((left, right), str(path))


def save_opencv_stereo(path: str | Path, rig: Rig, *,
                       extra: Mapping[str, Any] | None = None) -> None:
    """Write a two-camera rig as OpenCV FileStorage (YAML or XML by suffix).

    The right camera is stored relative to the left (R, T), as `load_opencv_stereo` reads it.
    extra: further matrices or numbers to store (e.g. rectification R1, R2, P1, P2, Q, rms).
    """
    import cv2

    if len(rig) != 2:
        raise InputDataError(f"a stereo calibration has 2 cameras, this rig has {len(rig)}")
    left, right = rig.cameras
    if left.image_size != right.image_size:
        raise InputDataError(f"stereo cameras differ in image size: {left.name!r} "
                             f"{left.size_text}, {right.name!r} {right.size_text}")
    R_rl = right.R @ left.R.T
    T_rl = right.t - R_rl @ left.t
    fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_WRITE)
    try:
        fs.write("image_width", int(left.image_size[0]))
        fs.write("image_height", int(left.image_size[1]))
        fs.write("M1", left.K)
        fs.write("D1", left.dist.reshape(1, -1))
        fs.write("M2", right.K)
        fs.write("D2", right.dist.reshape(1, -1))
        fs.write("R", R_rl)
        fs.write("T", T_rl.reshape(3, 1))
        for key, value in (extra or {}).items():
            if isinstance(value, float | int):
                fs.write(key, float(value))
            else:
                fs.write(key, np.asarray(value, dtype=np.float64))
    finally:
        fs.release()


def load_stereodemo_json(path: str | Path, *,
                         names: tuple[str, str] = ("left", "right")) -> Rig:
    """Load a stereodemo calibration JSON (a rectified pair) as a two-camera rig.

    Keys: width, height, fx, fy, cx0, cx1, cy, baseline_meters. Distortion is zero (the
    images are rectified); the right camera sits `baseline_meters` along +x of the left.
    """
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputDataError(f"cannot read stereodemo calibration {path}: {exc}") from exc
    need = ("width", "height", "fx", "fy", "cx0", "cx1", "cy", "baseline_meters")
    lacking = [k for k in need if k not in data]
    if lacking:
        raise InputDataError(f"{path}: missing key(s) {choices(lacking)}; a stereodemo "
                             f"calibration needs {choices(need)}")
    b = float(data["baseline_meters"])
    if not b > 0:
        raise InputDataError(f"{path}: baseline_meters = {b}; accepted: > 0")
    size = (int(data["width"]), int(data["height"]))

    def K(cx: float) -> FloatArray:
        return np.array([[data["fx"], 0.0, cx], [0.0, data["fy"], data["cy"]], [0, 0, 1]],
                        dtype=np.float64)

    left = CameraModel(names[0], K(float(data["cx0"])), np.zeros(0), np.eye(3), np.zeros(3),
                       size)
    right = CameraModel(names[1], K(float(data["cx1"])), np.zeros(0), np.eye(3),
                        np.array([-b, 0.0, 0.0]), size)
    return Rig((left, right), str(path))


def load_calibration(path: str | Path, fmt: CalibrationFormat | None = None) -> Rig:
    """Load a calibration file, choosing the loader from `fmt` or the file suffix."""
    path = Path(path)
    if fmt is None:
        lower = path.name.lower()
        # The longest matching suffix wins (".qca.txt" before a plain ".txt").
        fmt = next((f for suffix, f in sorted(_SUFFIX_FORMAT.items(), key=lambda kv: -len(kv[0]))
                    if lower.endswith(suffix)), None)
        if fmt is None:
            raise InputDataError(f"unknown calibration file type {path.name!r}; accepted "
                                 f"suffixes: {choices(_SUFFIX_FORMAT)}")
    if not path.is_file():
        raise InputDataError(f"calibration file {path} does not exist")
    if fmt == "pose2sim-toml":
        return load_pose2sim_toml(path)
    if fmt == "opencv":
        return load_opencv_stereo(path)
    if fmt == "qualisys-qca":
        from perception.qualisys import load_qualisys_qca

        return load_qualisys_qca(path)
    return load_stereodemo_json(path)


# ---------------------------------------------------------------- chessboard stereo calibration


@dataclass(frozen=True)
class StereoCalibration:
    """Result of `calibrate_stereo`: the rig (world = left camera) and its quality.

    rms_px: stereo RMS reprojection error [px] over both views; rms_left_px/rms_right_px:
    each camera's own calibration; pairs_used/pairs_total: pairs where both views found the board.
    """

    rig: Rig
    rms_px: float
    rms_left_px: float
    rms_right_px: float
    pairs_used: int
    pairs_total: int
    rejected: tuple[str, ...]


def _board_corners(image_path: Path, board: tuple[int, int]) -> tuple[Any, tuple[int, int]] | None:
    import cv2

    img = cv2.imread(str(image_path), cv2.IMREAD_GRAYSCALE)
    if img is None:
        raise InputDataError(f"cannot read image {str(image_path)!r}; accepted: files "
                             "cv2.imread decodes (PNG, JPEG, ...)")
    found, corners = cv2.findChessboardCorners(
        img, board, None, cv2.CALIB_CB_ADAPTIVE_THRESH | cv2.CALIB_CB_NORMALIZE_IMAGE)
    if not found:
        return None
    crit = (cv2.TERM_CRITERIA_EPS | cv2.TERM_CRITERIA_MAX_ITER, 30, 1e-3)
    corners = cv2.cornerSubPix(img, corners, (11, 11), (-1, -1), crit)
    return corners, (int(img.shape[1]), int(img.shape[0]))


def calibrate_stereo(left: Sequence[str | Path], right: Sequence[str | Path], *,
                     board: tuple[int, int], square: float,
                     names: tuple[str, str] = ("left", "right")) -> StereoCalibration:
    """Calibrate a stereo pair from chessboard image pairs (left[i] pairs with right[i]).

    board: inner corners (columns, rows), e.g. (9, 6); square: side of a square [m].
    Each camera is calibrated alone first, then jointly (cv2.stereoCalibrate, intrinsics
    refined from that guess). Raises InputDataError for unequal lists, unequal image sizes or
    fewer than 3 usable pairs.
    """
    import cv2

    if len(left) != len(right):
        raise InputDataError(f"{len(left)} left images but {len(right)} right images; "
                             "accepted: the same number, paired in sorted order")
    if not (square > 0 and math.isfinite(square)):
        raise InputDataError(f"square = {square} m; accepted: > 0")
    if board[0] < 2 or board[1] < 2:
        raise InputDataError(f"board {board[0]}x{board[1]}; accepted: at least 2x2 inner corners")
    obj = np.zeros((board[0] * board[1], 3), np.float32)
    obj[:, :2] = np.mgrid[0:board[0], 0:board[1]].T.reshape(-1, 2) * square
    objs: list[Any] = []
    pts_l: list[Any] = []
    pts_r: list[Any] = []
    rejected = []
    size: tuple[int, int] | None = None
    for lp, rp in zip(left, right, strict=True):
        a = _board_corners(Path(lp), board)
        b = _board_corners(Path(rp), board)
        for found in (a, b):
            if found is not None:
                if size is None:
                    size = found[1]
                elif found[1] != size:
                    raise InputDataError(f"image {Path(lp).name!r}/{Path(rp).name!r} is "
                                         f"{found[1][0]}x{found[1][1]} but earlier images are "
                                         f"{size[0]}x{size[1]}; accepted: one image size")
        if a is None or b is None:
            rejected.append(f"{Path(lp).name}/{Path(rp).name}")
            continue
        objs.append(obj)
        pts_l.append(a[0])
        pts_r.append(b[0])
    if len(objs) < 3 or size is None:
        raise InputDataError(f"the {board[0]}x{board[1]} board was found in both views of only "
                             f"{len(objs)} of {len(left)} pairs; accepted: at least 3")
    rms_l, K1, D1, _, _ = cv2.calibrateCamera(objs, pts_l, size, None, None)
    rms_r, K2, D2, _, _ = cv2.calibrateCamera(objs, pts_r, size, None, None)
    crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-6)
    rms, K1, D1, K2, D2, R, T, _, _ = cv2.stereoCalibrate(
        objs, pts_l, pts_r, K1, D1, K2, D2, size, flags=cv2.CALIB_USE_INTRINSIC_GUESS,
        criteria=crit)
    cam_l = CameraModel(names[0], K1, np.asarray(D1).reshape(-1), np.eye(3), np.zeros(3), size)
    cam_r = CameraModel(names[1], K2, np.asarray(D2).reshape(-1), R, np.asarray(T).reshape(-1),
                        size)
    return StereoCalibration(Rig((cam_l, cam_r), "chessboard"), float(rms), float(rms_l),
                             float(rms_r), len(objs), len(left), tuple(rejected))
