"""The typed messages that cross stages (perception → safety → controller → arm), in SI units.

Every message is a frozen dataclass with keyword-only fields and carries

- ``stamp_s``: the time [s] the underlying camera frame was taken (kept end to end, so the
  controller can measure latency from exposure to command),
- ``seq``: the publisher's sequence number (monotonic per publisher),
- ``frame_id``: the name of the coordinate frame its geometry is expressed in,
- ``schema_version``: the version of this module's field layout (``SCHEMA_VERSION``).

Constructors validate shapes, dtypes and finiteness and store read-only copies of the arrays, so
a message that exists is well formed; the wire format lives in ``hri.transport.codec`` alone.
Keypoints follow the COCO-18 (OpenPose) order of ``KEYPOINT_NAMES``.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field, fields
from typing import Any, ClassVar, Literal, TypeVar, get_args

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import InputDataError, choices

SCHEMA_VERSION = 3
"""Version 2 added the hitbox direction fields (v0, v1, speed_sigma, measured) and the
skeleton velocity covariance, version 3 the unexplained voxels of an `Occupancy`; a receiver
accepts only its own version (no silent upgrade of older frames: an older publisher must be
restarted with the new code)."""
N_KEYPOINTS = 18
KEYPOINT_NAMES: tuple[str, ...] = (
    "nose", "neck", "r_shoulder", "r_elbow", "r_wrist", "l_shoulder", "l_elbow", "l_wrist",
    "r_hip", "r_knee", "r_ankle", "l_hip", "l_knee", "l_ankle", "r_eye", "l_eye", "r_ear", "l_ear",
)
MAX_FRAME_ID_LEN = 64

FloatArray = NDArray[np.float64]
Float32Array = NDArray[np.float32]
BoolArray = NDArray[np.bool_]


RejectReason = Literal[
    "truncated", "oversized", "bad_magic", "wrong_version", "wrong_type", "bad_crc",
    "bad_layout", "invalid_value", "unexpected_type", "out_of_order", "replayed",
    "unsigned", "wrong_sender", "bad_mac",
]
"""Why a message was refused; receivers count rejections per reason. The last three are the
sender check (`hri.transport.auth`), made before the frame is decoded."""
REJECT_REASONS: tuple[RejectReason, ...] = get_args(RejectReason)


class MessageError(InputDataError):
    """A message is malformed: wrong shape, dtype, non-finite value, bad header or bytes.

    ``reason`` names the class of fault (see ``RejectReason``); the text says what was wrong.
    """

    def __init__(self, text: str, reason: RejectReason = "invalid_value") -> None:
        super().__init__(text)
        self.reason: RejectReason = reason


class BodyRegion(enum.IntEnum):
    """Body region of a hitbox (ISO/TS 15066 body model, coarsened); values are wire ids."""

    HEAD = 0
    FACE = 1
    EYES = 2
    NECK = 3
    TORSO = 4
    UPPER_ARM = 5
    FOREARM = 6
    HAND = 7
    THIGH = 8
    LOWER_LEG = 9
    FOOT = 10
    UNKNOWN = 11
    """Occupancy no pose explains (depth points); treated as a person, strictest rules apply."""


def _check_array(
    name: str, value: Any, shape: tuple[int | None, ...], dtype: type[np.generic],
    *, finite: bool = True,
) -> NDArray[Any]:
    """Return a read-only copy of value as dtype after checking its shape (None = any length)."""
    arr = np.asarray(value)
    if arr.ndim != len(shape) or any(s is not None and s != a for s, a in zip(shape, arr.shape,
                                                                              strict=True)):
        want = "(" + ", ".join("n" if s is None else str(s) for s in shape) + ")"
        raise MessageError(f"{name} has shape {arr.shape}, expected {want}", "bad_layout")
    if dtype is np.bool_:
        if arr.dtype != np.bool_:
            raise MessageError(f"{name} has dtype {arr.dtype}, expected bool", "bad_layout")
    elif not (np.issubdtype(arr.dtype, np.floating) or np.issubdtype(arr.dtype, np.integer)):
        raise MessageError(f"{name} has dtype {arr.dtype}, expected a real number type",
                           "bad_layout")
    out = np.array(arr, dtype=dtype, copy=True)
    if finite and dtype is not np.bool_ and not np.all(np.isfinite(out)):
        raise MessageError(f"{name} contains NaN or infinity; only finite values are accepted")
    out.flags.writeable = False
    return out


def _check_scalar(name: str, value: float, *, minimum: float | None = None,
                  positive: bool = False) -> float:
    v = float(value)
    if not math.isfinite(v):
        raise MessageError(f"{name} is {v}; only finite values are accepted")
    if positive and v <= 0.0:
        raise MessageError(f"{name} is {v}; it must be > 0")
    if minimum is not None and v < minimum:
        raise MessageError(f"{name} is {v}; it must be >= {minimum}")
    return v


def _check_int(name: str, value: int, minimum: int = 0, maximum: int = 2**63 - 1) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise MessageError(f"{name} is {value!r}; an integer is required")
    v = int(value)
    if not minimum <= v <= maximum:
        raise MessageError(f"{name} is {v}; accepted range is [{minimum}, {maximum}]")
    return v


def _check_frame_id(frame_id: str) -> str:
    if not isinstance(frame_id, str) or not frame_id or len(frame_id) > MAX_FRAME_ID_LEN:
        raise MessageError(
            f"frame_id {frame_id!r} must be a non-empty string of at most {MAX_FRAME_ID_LEN} "
            "characters")
    if not frame_id.isascii() or not frame_id.isprintable():
        raise MessageError(f"frame_id {frame_id!r} must be printable ASCII")
    return frame_id


def _set(obj: object, name: str, value: object) -> None:
    # Frozen dataclasses normalise their own fields in __post_init__ through object.__setattr__.
    object.__setattr__(obj, name, value)


_T = TypeVar("_T")


def _unchecked(cls: type[_T], **values: Any) -> _T:
    """Build an instance without running ``__post_init__``: the codec's fast path only.

    The caller must already have checked, in bulk, everything the constructor checks, and must
    pass every field with read-only arrays of the right dtype and shape.
    """
    obj = object.__new__(cls)
    # The messages have no __slots__: filling __dict__ at once is what object.__setattr__ does
    # field by field, several times faster on the decoder's per-hitbox path.
    obj.__dict__.update(values)
    return obj


class _Message:
    """Shared behaviour: header validation and array-aware equality."""

    TYPE_NAME: ClassVar[str] = ""
    # Declared here for the type checker; every subclass defines them as dataclass fields.
    stamp_s: float
    seq: int
    frame_id: str
    schema_version: int

    def _check_header(self) -> None:
        _set(self, "stamp_s", _check_scalar("stamp_s", self.stamp_s, minimum=0.0))
        _set(self, "seq", _check_int("seq", self.seq))
        _set(self, "frame_id", _check_frame_id(self.frame_id))
        version = self.schema_version
        if version != SCHEMA_VERSION:
            raise MessageError(
                f"schema_version {version!r} is not supported; accepted: {SCHEMA_VERSION}",
            "wrong_version")

    def __eq__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        for f in fields(self):  # type: ignore[arg-type]
            a, b = getattr(self, f.name), getattr(other, f.name)
            if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
                if not (isinstance(a, np.ndarray) and isinstance(b, np.ndarray)
                        and a.shape == b.shape and a.dtype == b.dtype
                        and np.array_equal(a, b)):
                    return False
            elif a != b:
                return False
        return True

    __hash__ = None  # type: ignore[assignment]


@dataclass(frozen=True, kw_only=True, eq=False)
class Skeleton3D(_Message):
    """One tracked person in one frame, keypoints in ``frame_id`` (normally "world").

    keypoints: positions (18, 3) [m]; covariance: per-keypoint position covariance (18, 3, 3)
    [m²]; velocity: (18, 3) [m/s]; confidence: (18,) in [0, 1]; valid: (18,) bool — invalid
    keypoints keep finite placeholder values (zeros) and must be ignored by consumers;
    velocity_covariance: per-keypoint velocity covariance (18, 3, 3) [m²/s²], or None when the
    producer does not estimate it (consumers then use the perception stage's measured error).
    """

    TYPE_NAME: ClassVar[str] = "Skeleton3D"

    track_id: int
    stamp_s: float
    frame_index: int
    keypoints: FloatArray
    covariance: FloatArray
    velocity: FloatArray
    confidence: FloatArray
    valid: BoolArray
    velocity_covariance: FloatArray | None = None
    seq: int = 0
    frame_id: str = "world"
    schema_version: int = SCHEMA_VERSION

    def __post_init__(self) -> None:
        self._check_header()
        _set(self, "track_id", _check_int("track_id", self.track_id, 0, 2**31 - 1))
        _set(self, "frame_index", _check_int("frame_index", self.frame_index))
        k = N_KEYPOINTS
        _set(self, "keypoints", _check_array("keypoints", self.keypoints, (k, 3), np.float64))
        _set(self, "covariance",
             _check_array("covariance", self.covariance, (k, 3, 3), np.float64))
        _set(self, "velocity", _check_array("velocity", self.velocity, (k, 3), np.float64))
        conf = _check_array("confidence", self.confidence, (k,), np.float64)
        if np.any(conf < 0.0) or np.any(conf > 1.0):
            raise MessageError("confidence values must lie in [0, 1]")
        _set(self, "confidence", conf)
        _set(self, "valid", _check_array("valid", self.valid, (k,), np.bool_))
        if self.velocity_covariance is not None:
            vcov = _check_array("velocity_covariance", self.velocity_covariance, (k, 3, 3),
                                np.float64)
            if np.any(np.diagonal(vcov, axis1=1, axis2=2) < 0.0):
                raise MessageError("velocity_covariance has a negative variance on its "
                                   "diagonal; variances must be >= 0")
            _set(self, "velocity_covariance", vcov)


@dataclass(frozen=True, kw_only=True, eq=False)
class SkeletonSet(_Message):
    """All people perceived in one rig frame (possibly none)."""

    TYPE_NAME: ClassVar[str] = "SkeletonSet"

    stamp_s: float
    frame_index: int
    skeletons: tuple[Skeleton3D, ...] = ()
    seq: int = 0
    frame_id: str = "world"
    schema_version: int = SCHEMA_VERSION

    def __post_init__(self) -> None:
        self._check_header()
        _set(self, "frame_index", _check_int("frame_index", self.frame_index))
        _set(self, "skeletons", tuple(self.skeletons))
        for s in self.skeletons:
            if not isinstance(s, Skeleton3D):
                raise MessageError(f"skeletons must hold Skeleton3D, got {type(s).__name__}")
            if s.frame_id != self.frame_id:
                raise MessageError(
                    f"skeleton track {s.track_id} is in frame {s.frame_id!r} but the set is in "
                    f"{self.frame_id!r}")
        ids = [s.track_id for s in self.skeletons]
        if len(set(ids)) != len(ids):
            raise MessageError(f"track ids must be unique within a frame, got {ids}")


def _zeros3() -> FloatArray:
    return np.zeros(3)


def _no_points() -> Float32Array:
    return np.zeros((0, 3), np.float32)


SPEED_BOUND_RTOL = 1e-9
"""Relative rounding slack when checking ``speed_bound`` against the velocity fields."""


def implied_speed_bound(v0: FloatArray, v1: FloatArray, speed_sigma: FloatArray | float
                        ) -> FloatArray:
    """Largest capsule-point speed [m/s] the direction fields allow: max(|v0|, |v1|) + sigma.

    v0, v1: (..., 3) [m/s]; speed_sigma: (...) [m/s]. A rigid-or-stretching segment's point
    velocities are convex combinations of its endpoint velocities, so the endpoints bound it.
    """
    bound: FloatArray = (np.maximum(np.linalg.norm(v0, axis=-1), np.linalg.norm(v1, axis=-1))
                         + speed_sigma)
    return bound


@dataclass(frozen=True, kw_only=True, eq=False)
class Hitbox:
    """A capsule around one body segment: segment p0–p1 (3,) [m] swept by ``radius`` [m].

    speed_bound: the largest speed [m/s] any point of the capsule may move at over the system's
    reaction time (measured speed plus its uncertainty, or the ISO 13855 default), for
    receivers that ignore direction; it must be at least max(|v0|, |v1|) + speed_sigma;
    track_id: the person it belongs to, -1 for unknown occupancy;
    v0, v1: estimated velocity (3,) [m/s] of the capsule's end points p0, p1;
    speed_sigma: bound [m/s] on the error of that estimate (k·sigma), added to any closing
    speed; measured: True when v0, v1 and speed_sigma are measured and may be used
    direction-aware, False when the ISO 13855 worst-case human speed applies (the default, so
    a hitbox built without the direction fields is treated conservatively).
    """

    p0: FloatArray
    p1: FloatArray
    radius: float
    region: BodyRegion
    speed_bound: float
    track_id: int = -1
    v0: FloatArray = field(default_factory=_zeros3)
    v1: FloatArray = field(default_factory=_zeros3)
    speed_sigma: float = 0.0
    measured: bool = False

    def __post_init__(self) -> None:
        _set(self, "p0", _check_array("p0", self.p0, (3,), np.float64))
        _set(self, "p1", _check_array("p1", self.p1, (3,), np.float64))
        _set(self, "radius", _check_scalar("radius", self.radius, positive=True))
        _set(self, "speed_bound", _check_scalar("speed_bound", self.speed_bound, minimum=0.0))
        try:
            _set(self, "region", BodyRegion(self.region))
        except ValueError:
            raise MessageError(
                f"region {self.region!r} is unknown; accepted: "
                f"{choices(r.name for r in BodyRegion)}") from None
        _set(self, "track_id", _check_int("track_id", self.track_id, -1, 2**31 - 1))
        _set(self, "v0", _check_array("v0", self.v0, (3,), np.float64))
        _set(self, "v1", _check_array("v1", self.v1, (3,), np.float64))
        _set(self, "speed_sigma", _check_scalar("speed_sigma", self.speed_sigma, minimum=0.0))
        if not isinstance(self.measured, bool | np.bool_):
            raise MessageError(f"measured is {self.measured!r}; a bool is required")
        _set(self, "measured", bool(self.measured))
        implied = float(implied_speed_bound(self.v0, self.v1, self.speed_sigma))
        if self.speed_bound < implied * (1.0 - SPEED_BOUND_RTOL):
            raise MessageError(
                f"speed_bound is {self.speed_bound} m/s but the velocity fields imply "
                f"max(|v0|, |v1|) + speed_sigma = {implied} m/s; speed_bound must be >= that")

    __eq__ = _Message.__eq__
    __hash__ = None  # type: ignore[assignment]


@dataclass(frozen=True, kw_only=True, eq=False)
class HitboxSet(_Message):
    """All hitboxes of one frame in ``frame_id`` (normally "world")."""

    TYPE_NAME: ClassVar[str] = "HitboxSet"

    stamp_s: float
    hitboxes: tuple[Hitbox, ...] = ()
    seq: int = 0
    frame_id: str = "world"
    schema_version: int = SCHEMA_VERSION

    def __post_init__(self) -> None:
        self._check_header()
        _set(self, "hitboxes", tuple(self.hitboxes))
        for h in self.hitboxes:
            if not isinstance(h, Hitbox):
                raise MessageError(f"hitboxes must hold Hitbox, got {type(h).__name__}")


@dataclass(frozen=True, kw_only=True, eq=False)
class SafetyMap(_Message):
    """Voxel heat-map of the workspace: the allowed robot speed [m/s] in each voxel.

    origin: world position (3,) [m] of the corner of voxel (0, 0, 0); voxel_size [m];
    allowed_speed: (nx, ny, nz) float32 [m/s], voxel (i, j, k) spans
    origin + voxel_size·[i, i+1) × [j, j+1) × [k, k+1).
    """

    TYPE_NAME: ClassVar[str] = "SafetyMap"

    stamp_s: float
    origin: FloatArray
    voxel_size: float
    allowed_speed: Float32Array
    seq: int = 0
    frame_id: str = "world"
    schema_version: int = SCHEMA_VERSION

    def __post_init__(self) -> None:
        self._check_header()
        _set(self, "origin", _check_array("origin", self.origin, (3,), np.float64))
        _set(self, "voxel_size", _check_scalar("voxel_size", self.voxel_size, positive=True))
        speed = _check_array("allowed_speed", self.allowed_speed, (None, None, None), np.float32)
        if speed.size == 0:
            raise MessageError(f"allowed_speed has shape {speed.shape}; every axis must be >= 1")
        if np.any(speed < 0.0):
            raise MessageError("allowed_speed values must be >= 0 m/s")
        _set(self, "allowed_speed", speed)

    @property
    def shape(self) -> tuple[int, int, int]:
        """Grid size (nx, ny, nz) in voxels."""
        nx, ny, nz = self.allowed_speed.shape
        return int(nx), int(ny), int(nz)


@dataclass(frozen=True, kw_only=True, eq=False)
class SpeedLimits(_Message):
    """Per-link allowed Cartesian speed [m/s] (n_links,), as the safety rules computed them."""

    TYPE_NAME: ClassVar[str] = "SpeedLimits"

    stamp_s: float
    link_speed: FloatArray
    seq: int = 0
    frame_id: str = "world"
    schema_version: int = SCHEMA_VERSION

    def __post_init__(self) -> None:
        self._check_header()
        speed = _check_array("link_speed", self.link_speed, (None,), np.float64)
        if np.any(speed < 0.0):
            raise MessageError("link_speed values must be >= 0 m/s")
        _set(self, "link_speed", speed)


@dataclass(frozen=True, kw_only=True, eq=False)
class SpeedCommand(_Message):
    """What the controller applies to the arm this cycle.

    time_scale: trajectory time scaling in [0, 1] (0 = hold/brake, 1 = nominal timing);
    link_speed: per-link allowed speed (n_links,) [m/s]; brake: True when the controller
    brakes (fail safe); ``stamp_s`` is the camera stamp of the perception data it used.
    """

    TYPE_NAME: ClassVar[str] = "SpeedCommand"

    stamp_s: float
    time_scale: float
    link_speed: FloatArray
    brake: bool = False
    seq: int = 0
    frame_id: str = "base"
    schema_version: int = SCHEMA_VERSION

    def __post_init__(self) -> None:
        self._check_header()
        scale = _check_scalar("time_scale", self.time_scale, minimum=0.0)
        if scale > 1.0:
            raise MessageError(f"time_scale is {scale}; accepted range is [0, 1]")
        _set(self, "time_scale", scale)
        speed = _check_array("link_speed", self.link_speed, (None,), np.float64)
        if np.any(speed < 0.0):
            raise MessageError("link_speed values must be >= 0 m/s")
        _set(self, "link_speed", speed)
        if not isinstance(self.brake, bool | np.bool_):
            raise MessageError(f"brake is {self.brake!r}; a bool is required")
        _set(self, "brake", bool(self.brake))


@dataclass(frozen=True, kw_only=True, eq=False)
class ArmState(_Message):
    """Measured joint state: q (n,) [rad or m], qd (n,) [rad/s or m/s] at ``stamp_s``."""

    TYPE_NAME: ClassVar[str] = "ArmState"

    stamp_s: float
    q: FloatArray
    qd: FloatArray
    seq: int = 0
    frame_id: str = "base"
    schema_version: int = SCHEMA_VERSION

    def __post_init__(self) -> None:
        self._check_header()
        q = _check_array("q", self.q, (None,), np.float64)
        qd = _check_array("qd", self.qd, (None,), np.float64)
        if q.shape != qd.shape:
            raise MessageError(
                f"q has shape {q.shape} but qd has shape {qd.shape}; they must match")
        _set(self, "q", q)
        _set(self, "qd", qd)


class NodeState(enum.IntEnum):
    """Coarse state a node reports in its heartbeat; values are wire ids."""

    STARTING = 0
    OK = 1
    DEGRADED = 2
    STOPPING = 3


@dataclass(frozen=True, kw_only=True, eq=False)
class Heartbeat(_Message):
    """A node's periodic sign of life; ``stamp_s`` is the node's clock when it was sent."""

    TYPE_NAME: ClassVar[str] = "Heartbeat"

    node: str
    stamp_s: float
    state: NodeState = NodeState.OK
    seq: int = 0
    frame_id: str = "none"
    schema_version: int = SCHEMA_VERSION

    def __post_init__(self) -> None:
        self._check_header()
        _check_frame_id(self.node)  # same rule as frame names: short printable ASCII
        try:
            _set(self, "state", NodeState(self.state))
        except ValueError:
            raise MessageError(
                f"state {self.state!r} is unknown; accepted: "
                f"{choices(s.name for s in NodeState)}") from None


@dataclass(frozen=True, kw_only=True, eq=False)
class DepthCloud(_Message):
    """The occupied points of one stereo depth frame, in ``frame_id`` (normally "world").

    points: (N, 3) float32 [m], one per occupied voxel of ``voxel_size`` [m] (voxel
    down-sampled); viewpoint: (3,) [m] the left rectified camera's centre, where every point's
    viewing ray starts (what lies behind a point along it is unseen); valid_fraction: share of
    the pair's pixels with a valid disparity, in [0, 1] (the receiver judges the frame by it);
    frame_index: the source frame.
    """

    TYPE_NAME: ClassVar[str] = "DepthCloud"

    stamp_s: float
    frame_index: int
    points: Float32Array
    viewpoint: FloatArray
    voxel_size: float
    valid_fraction: float
    seq: int = 0
    frame_id: str = "world"
    schema_version: int = SCHEMA_VERSION

    def __post_init__(self) -> None:
        self._check_header()
        _set(self, "frame_index", _check_int("frame_index", self.frame_index))
        _set(self, "points", _check_array("points", self.points, (None, 3), np.float32))
        _set(self, "viewpoint", _check_array("viewpoint", self.viewpoint, (3,), np.float64))
        _set(self, "voxel_size", _check_scalar("voxel_size", self.voxel_size, positive=True))
        frac = _check_scalar("valid_fraction", self.valid_fraction, minimum=0.0)
        if frac > 1.0:
            raise MessageError(f"valid_fraction is {frac}; accepted range is [0, 1]")
        _set(self, "valid_fraction", frac)


@dataclass(frozen=True, kw_only=True, eq=False)
class Occupancy(_Message):
    """Occupancy that no skeleton, background or robot link explains, from one depth frame.

    hitboxes: UNKNOWN-region capsules (track_id −1, unmeasured: the ISO 13855 speed bounds
    them), which the controller guards like a person of unknown speed; voxels: how many
    unexplained voxels they cover; points: (M, 3) float32 [m] those voxels' centres, for a
    viewer (the capsules are what is guarded); valid: False when the depth frame could not
    be judged (too few valid pixels, no background model yet) — then ``hitboxes`` and
    ``points`` are empty and a cell that declares depth brakes; ``stamp_s`` is the depth
    frame's camera stamp.
    """

    TYPE_NAME: ClassVar[str] = "Occupancy"

    stamp_s: float
    frame_index: int
    hitboxes: tuple[Hitbox, ...] = ()
    voxels: int = 0
    points: Float32Array = field(default_factory=_no_points)
    valid: bool = True
    seq: int = 0
    frame_id: str = "world"
    schema_version: int = SCHEMA_VERSION

    def __post_init__(self) -> None:
        self._check_header()
        _set(self, "frame_index", _check_int("frame_index", self.frame_index))
        _set(self, "voxels", _check_int("voxels", self.voxels))
        _set(self, "points", _check_array("points", self.points, (None, 3), np.float32))
        if not isinstance(self.valid, bool | np.bool_):
            raise MessageError(f"valid is {self.valid!r}; a bool is required")
        _set(self, "valid", bool(self.valid))
        _set(self, "hitboxes", tuple(self.hitboxes))
        for h in self.hitboxes:
            if not isinstance(h, Hitbox):
                raise MessageError(f"hitboxes must hold Hitbox, got {type(h).__name__}")
            if h.region != BodyRegion.UNKNOWN or h.measured or h.track_id != -1:
                raise MessageError(
                    f"occupancy hitboxes are region UNKNOWN, unmeasured, track_id -1; got "
                    f"{h.region.name}, measured={h.measured}, track_id={h.track_id}")
        if not self.valid and (self.hitboxes or len(self.points)):
            raise MessageError("an invalid occupancy frame carries no hitboxes and no points; "
                               "accepted: valid=False with hitboxes=() and no points")


Message = (SkeletonSet | HitboxSet | SafetyMap | SpeedLimits | SpeedCommand | ArmState | Heartbeat
           | DepthCloud | Occupancy)
"""A top-level message (one that is published on its own key)."""

MESSAGE_TYPES: tuple[type[Message], ...] = (
    SkeletonSet, HitboxSet, SafetyMap, SpeedLimits, SpeedCommand, ArmState, Heartbeat,
    DepthCloud, Occupancy,
)

__all__ = [
    "KEYPOINT_NAMES", "MESSAGE_TYPES", "N_KEYPOINTS", "REJECT_REASONS", "SCHEMA_VERSION",
    "ArmState", "BodyRegion", "DepthCloud", "Heartbeat", "Hitbox", "HitboxSet", "Message",
    "MessageError", "NodeState", "Occupancy", "RejectReason", "SafetyMap", "Skeleton3D",
    "SkeletonSet", "SpeedCommand", "SpeedLimits", "implied_speed_bound",
]
