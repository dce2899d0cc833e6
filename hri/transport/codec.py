"""The one wire format of the project: typed messages ⇄ compact little-endian bytes.

Layout of a frame (all integers little-endian)::

    header (40 bytes)  magic "HZ" | schema u16 | type u16 | flags u16 | source u64 | seq u64
                       | stamp_s f64 | payload length u32 | CRC32 u32
    payload            fields of the message type; arrays as
                       dtype code u8 | ndim u8 | ndim × u32 shape | raw little-endian values

On the wire each frame is followed by its sender's authentication trailer
(`hri.transport.auth`), checked before this module sees the frame.

The CRC covers the first 36 header bytes and the payload. ``source`` identifies the publisher
instance (a restarted node gets a new one), so ``SequenceFilter`` can keep per-publisher order.
Decoding checks everything (size limit, magic, version, type, CRC, dtypes, shapes, finiteness via
the message constructors) and raises ``MessageError`` with a precise ``reason``.
"""

from __future__ import annotations

import math
import struct
import zlib
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hri.core.messages import (
    MAX_FRAME_ID_LEN,
    N_KEYPOINTS,
    SCHEMA_VERSION,
    SPEED_BOUND_RTOL,
    ArmState,
    BodyRegion,
    DepthCloud,
    Heartbeat,
    Hitbox,
    HitboxSet,
    Message,
    MessageError,
    NodeState,
    Occupancy,
    RejectReason,
    SafetyMap,
    Skeleton3D,
    SkeletonSet,
    SpeedCommand,
    SpeedLimits,
    _unchecked,
    implied_speed_bound,
)

__all__ = [
    "DEFAULT_MAX_BYTES", "HEADER_SIZE", "MAGIC", "TYPE_IDS", "Envelope", "MessageError",
    "SequenceFilter", "decode", "decode_envelope", "encode",
]

MAGIC = b"HZ"
_HEADER = struct.Struct("<2sHHHQQdII")
HEADER_SIZE = _HEADER.size  # 40
_CRC_OFFSET = HEADER_SIZE - 4
DEFAULT_MAX_BYTES = 16 * 1024 * 1024
"""Largest frame accepted by default [bytes]: a 2 cm grid over 2 m³ is 4 MB of float32."""

TYPE_IDS: dict[type[Message], int] = {
    SkeletonSet: 1, HitboxSet: 2, SafetyMap: 3, SpeedLimits: 4, SpeedCommand: 5, ArmState: 6,
    Heartbeat: 7, DepthCloud: 8, Occupancy: 9,
}
_TYPES_BY_ID: dict[int, type[Message]] = {v: k for k, v in TYPE_IDS.items()}
_REGIONS: tuple[BodyRegion, ...] = tuple(sorted(BodyRegion))
assert [int(r) for r in _REGIONS] == list(range(len(_REGIONS))), "region ids must be 0..n-1"

# dtype code -> (numpy little-endian dtype, name for messages)
_DTYPES: dict[int, np.dtype[Any]] = {
    1: np.dtype("<f8"), 2: np.dtype("<f4"), 3: np.dtype("u1"), 4: np.dtype("<i4"),
    5: np.dtype("<u8"),
}
_F64, _F32, _U8, _I32, _U64 = 1, 2, 3, 4, 5
_U8S = struct.Struct("<B")
_U16 = struct.Struct("<H")
_U64S = struct.Struct("<Q")
_F64S = struct.Struct("<d")
_ARRAY_HEAD = struct.Struct("<BB")
_DIMS = [struct.Struct(f"<{n}I") for n in range(8)]


# --- encoding -------------------------------------------------------------------------------

class _Writer:
    __slots__ = ("parts",)

    def __init__(self) -> None:
        self.parts: list[bytes] = []

    def u8(self, v: int) -> None:
        self.parts.append(_U8S.pack(v))

    def u16(self, v: int) -> None:
        self.parts.append(_U16.pack(v))

    def u64(self, v: int) -> None:
        self.parts.append(_U64S.pack(v))

    def f64(self, v: float) -> None:
        self.parts.append(_F64S.pack(v))

    def text(self, s: str) -> None:
        raw = s.encode("ascii")
        self.parts.append(_U8S.pack(len(raw)) + raw)

    def array(self, code: int, arr: NDArray[Any]) -> None:
        a = np.ascontiguousarray(arr, dtype=_DTYPES[code])
        self.parts.append(struct.pack(f"<BB{a.ndim}I", code, a.ndim, *a.shape))
        self.parts.append(a.tobytes())


def _enc_skeletons(w: _Writer, m: SkeletonSet) -> None:
    w.text(m.frame_id)
    w.u64(m.frame_index)
    sk = m.skeletons
    k = N_KEYPOINTS
    w.array(_I32, np.array([s.track_id for s in sk], dtype=np.int32))
    w.array(_U64, np.array([s.frame_index for s in sk], dtype=np.uint64))
    w.array(_F64, np.array([s.stamp_s for s in sk], dtype=np.float64))
    w.array(_U64, np.array([s.seq for s in sk], dtype=np.uint64))

    def stacked(name: str, shape: tuple[int, ...], dtype: type[np.generic]) -> NDArray[Any]:
        if not sk:
            return np.empty((0, *shape), dtype=dtype)
        return np.stack([getattr(s, name) for s in sk])

    w.array(_F64, stacked("keypoints", (k, 3), np.float64))
    w.array(_F64, stacked("covariance", (k, 3, 3), np.float64))
    w.array(_F64, stacked("velocity", (k, 3), np.float64))
    w.array(_F64, stacked("confidence", (k,), np.float64))
    w.array(_U8, stacked("valid", (k,), np.bool_))
    # Velocity covariance is optional per skeleton: a presence flag each, then only the
    # covariances that are present (m, 18, 3, 3), m = number of flags set.
    present = [s.velocity_covariance for s in sk if s.velocity_covariance is not None]
    w.array(_U8, np.array([s.velocity_covariance is not None for s in sk], dtype=np.uint8))
    w.array(_F64, np.stack(present) if present else np.empty((0, k, 3, 3)))


def _enc_hitboxes(w: _Writer, m: HitboxSet) -> None:
    w.text(m.frame_id)
    hb = m.hitboxes
    n = len(hb)
    w.array(_F64, np.array([h.p0 for h in hb], dtype=np.float64).reshape(n, 3))
    w.array(_F64, np.array([h.p1 for h in hb], dtype=np.float64).reshape(n, 3))
    w.array(_F64, np.array([h.radius for h in hb], dtype=np.float64))
    w.array(_F64, np.array([h.speed_bound for h in hb], dtype=np.float64))
    w.array(_U8, np.array([int(h.region) for h in hb], dtype=np.uint8))
    w.array(_I32, np.array([h.track_id for h in hb], dtype=np.int32))
    w.array(_F64, np.array([h.v0 for h in hb], dtype=np.float64).reshape(n, 3))
    w.array(_F64, np.array([h.v1 for h in hb], dtype=np.float64).reshape(n, 3))
    w.array(_F64, np.array([h.speed_sigma for h in hb], dtype=np.float64))
    w.array(_U8, np.array([h.measured for h in hb], dtype=np.uint8))


def _enc_map(w: _Writer, m: SafetyMap) -> None:
    w.text(m.frame_id)
    w.array(_F64, m.origin)
    w.f64(m.voxel_size)
    w.array(_F32, m.allowed_speed)


def _enc_limits(w: _Writer, m: SpeedLimits) -> None:
    w.text(m.frame_id)
    w.array(_F64, m.link_speed)


def _enc_command(w: _Writer, m: SpeedCommand) -> None:
    w.text(m.frame_id)
    w.f64(m.time_scale)
    w.u8(int(m.brake))
    w.array(_F64, m.link_speed)


def _enc_arm(w: _Writer, m: ArmState) -> None:
    w.text(m.frame_id)
    w.array(_F64, m.q)
    w.array(_F64, m.qd)


def _enc_heartbeat(w: _Writer, m: Heartbeat) -> None:
    w.text(m.frame_id)
    w.text(m.node)
    w.u8(int(m.state))


def _enc_depth(w: _Writer, m: DepthCloud) -> None:
    w.text(m.frame_id)
    w.u64(m.frame_index)
    w.f64(m.voxel_size)
    w.f64(m.valid_fraction)
    w.array(_F64, m.viewpoint)
    w.array(_F32, m.points)


def _enc_occupancy(w: _Writer, m: Occupancy) -> None:
    w.u64(m.frame_index)
    w.u64(m.voxels)
    w.u8(int(m.valid))
    _enc_hitboxes(w, HitboxSet(stamp_s=m.stamp_s, hitboxes=m.hitboxes, seq=m.seq,
                               frame_id=m.frame_id))
    w.array(_F32, m.points)


_ENCODERS: dict[type[Message], Callable[[_Writer, Any], None]] = {
    SkeletonSet: _enc_skeletons, HitboxSet: _enc_hitboxes, SafetyMap: _enc_map,
    SpeedLimits: _enc_limits, SpeedCommand: _enc_command, ArmState: _enc_arm,
    Heartbeat: _enc_heartbeat, DepthCloud: _enc_depth, Occupancy: _enc_occupancy,
}


def encode(msg: Message, *, source: int = 0, seq: int | None = None) -> bytes:
    """Serialise ``msg``; ``source`` is the publisher instance id, ``seq`` overrides ``msg.seq``.

    The message is already validated by its constructor, so encoding cannot fail on content.
    """
    try:
        encoder = _ENCODERS[type(msg)]
    except KeyError:
        raise MessageError(
            f"cannot encode {type(msg).__name__}; accepted: "
            f"{', '.join(t.__name__ for t in TYPE_IDS)}", "wrong_type") from None
    w = _Writer()
    encoder(w, msg)
    payload = b"".join(w.parts)
    head = _HEADER.pack(MAGIC, SCHEMA_VERSION, TYPE_IDS[type(msg)], 0, source,
                        msg.seq if seq is None else seq, msg.stamp_s, len(payload), 0)
    crc = zlib.crc32(payload, zlib.crc32(head[:_CRC_OFFSET]))
    return head[:_CRC_OFFSET] + struct.pack("<I", crc) + payload


# --- decoding -------------------------------------------------------------------------------

class _Reader:
    __slots__ = ("buf", "pos", "type_name")

    def __init__(self, buf: memoryview, pos: int, type_name: str) -> None:
        self.buf = buf
        self.pos = pos
        self.type_name = type_name

    def _take(self, n: int, what: str) -> memoryview:
        end = self.pos + n
        if end > len(self.buf):
            raise MessageError(
                f"{self.type_name} payload truncated in {what}: needs {n} bytes at offset "
                f"{self.pos}, frame has {len(self.buf)}", "truncated")
        out = self.buf[self.pos:end]
        self.pos = end
        return out

    def u8(self, what: str) -> int:
        return int(self._take(1, what)[0])

    def u64(self, what: str) -> int:
        v: int = _U64S.unpack(self._take(8, what))[0]
        return int(v)

    def f64(self, what: str) -> float:
        v: float = _F64S.unpack(self._take(8, what))[0]
        return v

    def text(self, what: str) -> str:
        n = self.u8(what)
        raw = bytes(self._take(n, what))
        try:
            return raw.decode("ascii")
        except UnicodeDecodeError:
            raise MessageError(f"{self.type_name}.{what} is not ASCII text",
                               "bad_layout") from None

    def array(self, what: str, code: int, shape: tuple[int | None, ...]) -> NDArray[Any]:
        if self.pos + 2 > len(self.buf):
            self._take(2, what)  # raises "truncated"
        got_code, ndim = _ARRAY_HEAD.unpack_from(self.buf, self.pos)
        if got_code != code:
            got = _DTYPES[got_code].name if got_code in _DTYPES else f"unknown code {got_code}"
            raise MessageError(
                f"{self.type_name}.{what} has dtype {got}, expected {_DTYPES[code].name}",
                "bad_layout")
        if ndim != len(shape):
            raise MessageError(
                f"{self.type_name}.{what} has {ndim} dimensions, expected {len(shape)}",
                "bad_layout")
        self.pos += 2
        dims: tuple[int, ...] = _DIMS[ndim].unpack(self._take(4 * ndim, what))
        for want, got_dim in zip(shape, dims, strict=True):
            if want is not None and want != got_dim:
                want_s = tuple("n" if s is None else s for s in shape)
                raise MessageError(
                    f"{self.type_name}.{what} has shape {dims}, expected {want_s}",
                    "bad_layout")
        dtype = _DTYPES[code]
        count = math.prod(dims)
        raw = self._take(count * dtype.itemsize, what)
        return np.frombuffer(raw, dtype=dtype, count=count).reshape(dims)

    def flag_array(self, what: str, shape: tuple[int | None, ...]) -> NDArray[np.bool_]:
        raw = self.array(what, _U8, shape)
        if raw.size and int(raw.max()) > 1:
            raise MessageError(f"{self.type_name}.{what} holds values other than 0/1",
                               "bad_layout")
        flags = raw.astype(np.bool_)
        flags.flags.writeable = False
        return flags


def _same_length(type_name: str, **arrays: NDArray[Any]) -> int:
    lengths: dict[str, int] = {name: int(a.shape[0]) for name, a in arrays.items()}
    if len(set(lengths.values())) > 1:
        raise MessageError(f"{type_name} arrays disagree in length: {lengths}", "bad_layout")
    return next(iter(lengths.values()))


def _all_finite(*arrays: NDArray[Any]) -> bool:
    return all(bool(np.isfinite(a).all()) for a in arrays)


def _frame_id_ok(frame_id: str) -> bool:
    return 0 < len(frame_id) <= MAX_FRAME_ID_LEN and frame_id.isprintable()


def _dec_skeletons(r: _Reader, seq: int, stamp_s: float) -> SkeletonSet:
    frame_id = r.text("frame_id")
    frame_index = r.u64("frame_index")
    k = N_KEYPOINTS
    track = r.array("track_id", _I32, (None,))
    idx = r.array("frame_index", _U64, (None,))
    stamps = r.array("stamp_s", _F64, (None,))
    seqs = r.array("seq", _U64, (None,))
    kp = r.array("keypoints", _F64, (None, k, 3))
    cov = r.array("covariance", _F64, (None, k, 3, 3))
    vel = r.array("velocity", _F64, (None, k, 3))
    conf = r.array("confidence", _F64, (None, k))
    valid = r.flag_array("valid", (None, k))
    has_vcov = r.flag_array("velocity_covariance_present", (None,))
    vcov = r.array("velocity_covariance", _F64, (None, k, 3, 3))
    n = _same_length("SkeletonSet", track_id=track, frame_index=idx, stamp_s=stamps, seq=seqs,
                     keypoints=kp, covariance=cov, velocity=vel, confidence=conf, valid=valid,
                     velocity_covariance_present=has_vcov)
    n_vcov = int(has_vcov.sum())
    if vcov.shape[0] != n_vcov:
        raise MessageError(
            f"SkeletonSet.velocity_covariance holds {vcov.shape[0]} matrices but "
            f"velocity_covariance_present flags {n_vcov}; they must agree", "bad_layout")
    slot = np.cumsum(has_vcov) - 1  # index into vcov of each skeleton that has one
    vcovs: list[NDArray[np.float64] | None] = [
        vcov[int(slot[i])] if has_vcov[i] else None for i in range(n)]
    # Fast path: check in bulk what the constructors check one by one; on any doubt build the
    # messages through their constructors, which raise the precise error.
    fast = (
        _frame_id_ok(frame_id) and math.isfinite(stamp_s) and stamp_s >= 0.0
        and _all_finite(stamps, kp, cov, vel, conf, vcov)
        and bool((np.diagonal(vcov, axis1=2, axis2=3) >= 0.0).all())
        and bool((stamps >= 0.0).all()) and bool((track >= 0).all())
        and bool(((conf >= 0.0) & (conf <= 1.0)).all())
        and bool((idx < 2**63).all()) and bool((seqs < 2**63).all())
        and frame_index < 2**63 and seq < 2**63 and len(set(track.tolist())) == n
    )
    if fast:
        skeletons = tuple(
            _unchecked(Skeleton3D, track_id=t, stamp_s=st, frame_index=fi, keypoints=kp[i],
                       covariance=cov[i], velocity=vel[i], confidence=conf[i], valid=valid[i],
                       velocity_covariance=vcovs[i], seq=sq, frame_id=frame_id,
                       schema_version=SCHEMA_VERSION)
            for i, (t, st, fi, sq) in enumerate(zip(track.tolist(), stamps.tolist(),
                                                    idx.tolist(), seqs.tolist(), strict=True)))
        return _unchecked(SkeletonSet, stamp_s=stamp_s, frame_index=frame_index,
                          skeletons=skeletons, seq=seq, frame_id=frame_id,
                          schema_version=SCHEMA_VERSION)
    skeletons = tuple(
        Skeleton3D(track_id=int(track[i]), stamp_s=float(stamps[i]), frame_index=int(idx[i]),
                   keypoints=kp[i], covariance=cov[i], velocity=vel[i], confidence=conf[i],
                   valid=valid[i], velocity_covariance=vcovs[i], seq=int(seqs[i]),
                   frame_id=frame_id)
        for i in range(n))
    return SkeletonSet(stamp_s=stamp_s, frame_index=frame_index, skeletons=skeletons, seq=seq,
                       frame_id=frame_id)


def _dec_hitboxes(r: _Reader, seq: int, stamp_s: float) -> HitboxSet:
    frame_id = r.text("frame_id")
    p0 = r.array("p0", _F64, (None, 3))
    p1 = r.array("p1", _F64, (None, 3))
    radius = r.array("radius", _F64, (None,))
    speed = r.array("speed_bound", _F64, (None,))
    region = r.array("region", _U8, (None,))
    track = r.array("track_id", _I32, (None,))
    v0 = r.array("v0", _F64, (None, 3))
    v1 = r.array("v1", _F64, (None, 3))
    sigma = r.array("speed_sigma", _F64, (None,))
    measured = r.flag_array("measured", (None,))
    n = _same_length("HitboxSet", p0=p0, p1=p1, radius=radius, speed_bound=speed,
                     region=region, track_id=track, v0=v0, v1=v1, speed_sigma=sigma,
                     measured=measured)
    if n and int(region.max()) >= len(_REGIONS):
        raise MessageError(f"HitboxSet.region has unknown id {int(region.max())}; accepted: "
                           f"0-{len(_REGIONS) - 1}", "invalid_value")
    fast = (
        _frame_id_ok(frame_id) and math.isfinite(stamp_s) and stamp_s >= 0.0
        and _all_finite(p0, p1, radius, speed, v0, v1, sigma) and bool((radius > 0.0).all())
        and bool((speed >= 0.0).all()) and bool((sigma >= 0.0).all())
        and bool((track >= -1).all()) and seq < 2**63
    )
    if fast:
        implied = implied_speed_bound(v0, v1, sigma)
        fast = bool((speed >= implied * (1.0 - SPEED_BOUND_RTOL)).all())
    if fast:
        hitboxes = tuple(
            _unchecked(Hitbox, p0=p0[i], p1=p1[i], radius=rad, region=_REGIONS[reg],
                       speed_bound=sp, track_id=t, v0=v0[i], v1=v1[i], speed_sigma=sg,
                       measured=ms)
            for i, (rad, sp, reg, t, sg, ms) in enumerate(zip(
                radius.tolist(), speed.tolist(), region.tolist(), track.tolist(),
                sigma.tolist(), measured.tolist(), strict=True)))
        return _unchecked(HitboxSet, stamp_s=stamp_s, hitboxes=hitboxes, seq=seq,
                          frame_id=frame_id, schema_version=SCHEMA_VERSION)
    hitboxes = tuple(
        Hitbox(p0=p0[i], p1=p1[i], radius=float(radius[i]), region=_REGIONS[int(region[i])],
               speed_bound=float(speed[i]), track_id=int(track[i]), v0=v0[i], v1=v1[i],
               speed_sigma=float(sigma[i]), measured=bool(measured[i]))
        for i in range(n))
    return HitboxSet(stamp_s=stamp_s, hitboxes=hitboxes, seq=seq, frame_id=frame_id)


def _dec_map(r: _Reader, seq: int, stamp_s: float) -> SafetyMap:
    frame_id = r.text("frame_id")
    origin = r.array("origin", _F64, (3,))
    voxel = r.f64("voxel_size")
    speed = r.array("allowed_speed", _F32, (None, None, None))
    return SafetyMap(stamp_s=stamp_s, origin=origin, voxel_size=voxel, allowed_speed=speed,
                     seq=seq, frame_id=frame_id)


def _dec_limits(r: _Reader, seq: int, stamp_s: float) -> SpeedLimits:
    frame_id = r.text("frame_id")
    speed = r.array("link_speed", _F64, (None,))
    return SpeedLimits(stamp_s=stamp_s, link_speed=speed, seq=seq, frame_id=frame_id)


def _dec_command(r: _Reader, seq: int, stamp_s: float) -> SpeedCommand:
    frame_id = r.text("frame_id")
    scale = r.f64("time_scale")
    brake = r.u8("brake")
    if brake > 1:
        raise MessageError(f"SpeedCommand.brake is {brake}; accepted: 0 or 1", "bad_layout")
    speed = r.array("link_speed", _F64, (None,))
    return SpeedCommand(stamp_s=stamp_s, time_scale=scale, link_speed=speed, brake=bool(brake),
                        seq=seq, frame_id=frame_id)


def _dec_arm(r: _Reader, seq: int, stamp_s: float) -> ArmState:
    frame_id = r.text("frame_id")
    q = r.array("q", _F64, (None,))
    qd = r.array("qd", _F64, (None,))
    return ArmState(stamp_s=stamp_s, q=q, qd=qd, seq=seq, frame_id=frame_id)


def _dec_heartbeat(r: _Reader, seq: int, stamp_s: float) -> Heartbeat:
    frame_id = r.text("frame_id")
    node = r.text("node")
    state = r.u8("state")
    if state not in {int(s) for s in NodeState}:
        raise MessageError(f"Heartbeat.state {state} is unknown; accepted: "
                           f"{', '.join(f'{int(s)} ({s.name})' for s in NodeState)}",
                           "invalid_value")
    return Heartbeat(node=node, stamp_s=stamp_s, state=NodeState(state), seq=seq,
                     frame_id=frame_id)


def _dec_depth(r: _Reader, seq: int, stamp_s: float) -> DepthCloud:
    frame_id = r.text("frame_id")
    frame_index = r.u64("frame_index")
    voxel = r.f64("voxel_size")
    frac = r.f64("valid_fraction")
    viewpoint = r.array("viewpoint", _F64, (3,))
    points = r.array("points", _F32, (None, 3))
    return DepthCloud(stamp_s=stamp_s, frame_index=frame_index, points=points,
                      viewpoint=viewpoint, voxel_size=voxel, valid_fraction=frac, seq=seq,
                      frame_id=frame_id)


def _dec_occupancy(r: _Reader, seq: int, stamp_s: float) -> Occupancy:
    frame_index = r.u64("frame_index")
    voxels = r.u64("voxels")
    valid = r.u8("valid")
    if valid > 1:
        raise MessageError(f"Occupancy.valid is {valid}; accepted: 0 or 1", "bad_layout")
    hb = _dec_hitboxes(r, seq, stamp_s)
    points = r.array("points", _F32, (None, 3))
    return Occupancy(stamp_s=stamp_s, frame_index=frame_index, hitboxes=hb.hitboxes,
                     voxels=voxels, points=points, valid=bool(valid), seq=seq,
                     frame_id=hb.frame_id)


_DECODERS: dict[type[Message], Callable[[_Reader, int, float], Message]] = {
    SkeletonSet: _dec_skeletons, HitboxSet: _dec_hitboxes, SafetyMap: _dec_map,
    SpeedLimits: _dec_limits, SpeedCommand: _dec_command, ArmState: _dec_arm,
    Heartbeat: _dec_heartbeat, DepthCloud: _dec_depth, Occupancy: _dec_occupancy,
}


@dataclass(frozen=True)
class Envelope:
    """A decoded frame: the message plus the header fields that are not part of it."""

    message: Message
    source: int
    size: int
    """Frame size [bytes]."""


def decode_envelope(data: bytes | bytearray | memoryview, *,
                    max_bytes: int = DEFAULT_MAX_BYTES) -> Envelope:
    """Parse and validate one frame; raises ``MessageError`` (with ``reason``) when malformed."""
    # Decoded arrays are views of the frame: it must be immutable (bytes, or a view of bytes).
    if not isinstance(data, bytes) and not (isinstance(data, memoryview)
                                            and isinstance(data.obj, bytes)):
        data = bytes(data)
    buf = memoryview(data)
    size = len(buf)
    if size > max_bytes:
        raise MessageError(f"frame of {size} bytes exceeds the limit of {max_bytes} bytes",
                           "oversized")
    if size < HEADER_SIZE:
        raise MessageError(f"frame truncated: {size} bytes, the header alone needs "
                           f"{HEADER_SIZE}", "truncated")
    magic, version, type_id, _flags, source, seq, stamp_s, length, crc = _HEADER.unpack_from(buf)
    if magic != MAGIC:
        raise MessageError(f"bad magic {bytes(magic)!r}; accepted: {MAGIC!r}", "bad_magic")
    if version != SCHEMA_VERSION:
        raise MessageError(f"schema version {version} is not supported; accepted: "
                           f"{SCHEMA_VERSION}", "wrong_version")
    msg_type = _TYPES_BY_ID.get(type_id)
    if msg_type is None:
        raise MessageError(
            f"message type id {type_id} is unknown; accepted: "
            f"{', '.join(f'{i} ({t.__name__})' for t, i in TYPE_IDS.items())}", "wrong_type")
    if HEADER_SIZE + length != size:
        kind: RejectReason = "truncated" if HEADER_SIZE + length > size else "bad_layout"
        raise MessageError(f"{msg_type.__name__} header announces {length} payload bytes but "
                           f"the frame carries {size - HEADER_SIZE}", kind)
    actual = zlib.crc32(buf[HEADER_SIZE:], zlib.crc32(buf[:_CRC_OFFSET]))
    if actual != crc:
        raise MessageError(f"{msg_type.__name__} CRC32 mismatch: header says {crc:#010x}, "
                           f"content gives {actual:#010x}", "bad_crc")
    reader = _Reader(buf, HEADER_SIZE, msg_type.__name__)
    try:
        message = _DECODERS[msg_type](reader, seq, stamp_s)
    except MessageError as exc:
        if str(exc).startswith(msg_type.__name__):
            raise
        raise MessageError(f"{msg_type.__name__}: {exc}", exc.reason) from None
    if reader.pos != size:
        raise MessageError(f"{msg_type.__name__} payload has {size - reader.pos} trailing "
                           "bytes", "bad_layout")
    return Envelope(message=message, source=source, size=size)


def decode(data: bytes | bytearray | memoryview, *,
           max_bytes: int = DEFAULT_MAX_BYTES) -> Message:
    """Parse and validate one frame into its message; raises ``MessageError`` when malformed."""
    return decode_envelope(data, max_bytes=max_bytes).message


# --- ordering -------------------------------------------------------------------------------

_WINDOW = 64


class SequenceFilter:
    """Per-publisher ordering: accepts strictly increasing ``seq`` from each ``source``.

    A sequence number at or below the newest one accepted from that source is refused:
    ``"replayed"`` when it was already seen within the last 64 numbers, ``"out_of_order"``
    otherwise. A new source (a restarted publisher) starts a fresh stream. At most
    ``max_sources`` sources are remembered (least recently active forgotten first).
    """

    def __init__(self, max_sources: int = 64) -> None:
        if max_sources < 1:
            raise MessageError(f"max_sources is {max_sources}; it must be >= 1")
        self._max_sources = max_sources
        # source -> (newest seq, bitmask of seen seqs: bit i set = newest - i seen)
        self._state: OrderedDict[int, tuple[int, int]] = OrderedDict()

    def check(self, source: int, seq: int) -> RejectReason | None:
        """Record ``(source, seq)``; return None when accepted, else the rejection reason."""
        state = self._state.get(source)
        if state is None:
            self._state[source] = (seq, 1)
            if len(self._state) > self._max_sources:
                self._state.popitem(last=False)
            return None
        newest, seen = state
        self._state.move_to_end(source)
        if seq > newest:
            shift = seq - newest
            seen = ((seen << shift) | 1) & ((1 << _WINDOW) - 1) if shift < _WINDOW else 1
            self._state[source] = (seq, seen)
            return None
        age = newest - seq
        if age < _WINDOW and (seen >> age) & 1:
            return "replayed"
        if age < _WINDOW:
            self._state[source] = (newest, seen | (1 << age))
        return "out_of_order"

    def forget(self, source: int) -> None:
        """Drop what is known about ``source`` (its publisher closed)."""
        self._state.pop(source, None)
