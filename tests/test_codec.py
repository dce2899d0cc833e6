"""Wire codec: round trips for every message type and refusal of every kind of malformed frame."""

from __future__ import annotations

import dataclasses
import math
import struct
import zlib

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from hri.core.messages import (
    N_KEYPOINTS,
    ArmState,
    BodyRegion,
    Heartbeat,
    Hitbox,
    HitboxSet,
    Message,
    MessageError,
    NodeState,
    SafetyMap,
    Skeleton3D,
    SkeletonSet,
    SpeedCommand,
    SpeedLimits,
    implied_speed_bound,
)
from hri.transport.codec import (
    HEADER_SIZE,
    SequenceFilter,
    decode,
    decode_envelope,
    encode,
)

finite = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False, width=64)
nonneg = st.floats(0.0, 1e6, allow_nan=False, allow_infinity=False)
stamps = st.floats(0.0, 1e9, allow_nan=False, allow_infinity=False)
seqs = st.integers(0, 2**63 - 1)
frame_ids = st.text(st.characters(min_codepoint=33, max_codepoint=126), min_size=1, max_size=64)


def arr(shape: tuple[int, ...], elements: st.SearchStrategy[float] = finite,
        ) -> st.SearchStrategy[np.ndarray]:
    return hnp.arrays(np.float64, shape, elements=elements)


@st.composite
def skeleton_sets(draw: st.DrawFn) -> SkeletonSet:
    frame_id = draw(frame_ids)
    n = draw(st.integers(0, 3))
    ids = draw(st.lists(st.integers(0, 2**31 - 1), min_size=n, max_size=n, unique=True))
    k = N_KEYPOINTS
    people = tuple(
        Skeleton3D(track_id=i, stamp_s=draw(stamps), frame_index=draw(st.integers(0, 2**40)),
                   keypoints=draw(arr((k, 3))), covariance=draw(arr((k, 3, 3))),
                   velocity=draw(arr((k, 3))),
                   confidence=draw(arr((k,), st.floats(0.0, 1.0))),
                   valid=draw(hnp.arrays(np.bool_, (k,))),
                   velocity_covariance=draw(st.none() | arr((k, 3, 3), nonneg)),
                   seq=draw(seqs), frame_id=frame_id)
        for i in ids)
    return SkeletonSet(stamp_s=draw(stamps), frame_index=draw(st.integers(0, 2**40)),
                       skeletons=people, seq=draw(seqs), frame_id=frame_id)


@st.composite
def hitboxes(draw: st.DrawFn) -> Hitbox:
    common = dict(p0=draw(arr((3,))), p1=draw(arr((3,))), radius=draw(st.floats(1e-6, 10.0)),
                  region=draw(st.sampled_from(BodyRegion)),
                  track_id=draw(st.integers(-1, 2**31 - 1)))
    if not draw(st.booleans()):  # a sender without direction: the defaults
        return Hitbox(speed_bound=draw(st.floats(0.0, 10.0)), **common)  # type: ignore[arg-type]
    speeds = st.floats(-10.0, 10.0)
    v0, v1 = draw(arr((3,), speeds)), draw(arr((3,), speeds))
    sigma = draw(st.floats(0.0, 5.0))
    bound = float(implied_speed_bound(v0, v1, sigma)) + draw(st.sampled_from([0.0, 0.5]))
    return Hitbox(speed_bound=bound, v0=v0, v1=v1, speed_sigma=sigma,
                  measured=draw(st.booleans()), **common)  # type: ignore[arg-type]


@st.composite
def hitbox_sets(draw: st.DrawFn) -> HitboxSet:
    boxes = tuple(draw(st.lists(hitboxes(), max_size=25)))
    return HitboxSet(stamp_s=draw(stamps), hitboxes=boxes, seq=draw(seqs),
                     frame_id=draw(frame_ids))


@st.composite
def safety_maps(draw: st.DrawFn) -> SafetyMap:
    shape = tuple(draw(st.lists(st.integers(1, 6), min_size=3, max_size=3)))
    speed = draw(hnp.arrays(np.float32, shape, elements=st.floats(0.0, 5.0, width=32)))
    return SafetyMap(stamp_s=draw(stamps), origin=draw(arr((3,))),
                     voxel_size=draw(st.floats(1e-3, 1.0)), allowed_speed=speed, seq=draw(seqs),
                     frame_id=draw(frame_ids))


@st.composite
def small_messages(draw: st.DrawFn) -> Message:
    n = draw(st.integers(0, 9))
    kind = draw(st.sampled_from(["limits", "command", "arm", "heartbeat"]))
    if kind == "limits":
        return SpeedLimits(stamp_s=draw(stamps), link_speed=draw(arr((n,), nonneg)),
                           seq=draw(seqs), frame_id=draw(frame_ids))
    if kind == "command":
        return SpeedCommand(stamp_s=draw(stamps), time_scale=draw(st.floats(0.0, 1.0)),
                            link_speed=draw(arr((n,), nonneg)), brake=draw(st.booleans()),
                            seq=draw(seqs), frame_id=draw(frame_ids))
    if kind == "arm":
        return ArmState(stamp_s=draw(stamps), q=draw(arr((n,))), qd=draw(arr((n,))),
                        seq=draw(seqs), frame_id=draw(frame_ids))
    return Heartbeat(node=draw(frame_ids), stamp_s=draw(stamps),
                     state=draw(st.sampled_from(NodeState)), seq=draw(seqs))


any_message = st.one_of(skeleton_sets(), hitbox_sets(), safety_maps(), small_messages())


def reseal(frame: bytes | bytearray) -> bytes:
    """Recompute the CRC after a deliberate edit, so only the edit itself is wrong."""
    b = bytearray(frame)
    b[36:40] = struct.pack("<I", zlib.crc32(bytes(b[40:]), zlib.crc32(bytes(b[:36]))))
    return bytes(b)


def reason_and_text(data: bytes, **kw: int) -> tuple[str, str]:
    with pytest.raises(MessageError) as err:
        decode(data, **kw)
    return err.value.reason, str(err.value)


@settings(max_examples=60, deadline=None)
@given(any_message, st.integers(0, 2**64 - 1))
def test_round_trip(msg: Message, source: int) -> None:
    env = decode_envelope(encode(msg, source=source))
    assert env.message == msg
    assert env.source == source


@settings(max_examples=40, deadline=None)
@given(any_message, st.data())
def test_every_truncation_is_refused(msg: Message, data: st.DataObject) -> None:
    frame = encode(msg)
    cut = data.draw(st.integers(0, len(frame) - 1))
    reason, _ = reason_and_text(frame[:cut])
    assert reason == "truncated"


@settings(max_examples=40, deadline=None)
@given(any_message, st.data())
def test_any_flipped_bit_is_caught_by_crc(msg: Message, data: st.DataObject) -> None:
    frame = bytearray(encode(msg))
    pos = data.draw(st.integers(HEADER_SIZE, len(frame) - 1)) if len(frame) > HEADER_SIZE \
        else data.draw(st.integers(8, 35))
    frame[pos] ^= 1 << data.draw(st.integers(0, 7))
    reason, _ = reason_and_text(bytes(frame))
    assert reason in {"bad_crc", "truncated", "bad_layout"}


@settings(max_examples=150, deadline=None)
@given(any_message, st.data())
def test_resealed_mutations_never_crash(msg: Message, data: st.DataObject) -> None:
    # Corruption that passes the CRC (a buggy or hostile sender) must still only ever raise
    # MessageError, or decode to a message that is itself valid.
    frame = bytearray(encode(msg))
    for _ in range(data.draw(st.integers(1, 4))):
        frame[data.draw(st.integers(0, len(frame) - 1))] = data.draw(st.integers(0, 255))
    try:
        out = decode(reseal(frame))
    except MessageError:
        return
    assert decode(encode(out)) == out


@settings(max_examples=100, deadline=None)
@given(st.binary(max_size=200))
def test_random_bytes_raise_message_error_only(blob: bytes) -> None:
    with pytest.raises(MessageError):
        decode(blob)


def arm_frame() -> bytes:
    return encode(ArmState(stamp_s=1.0, q=np.arange(7.0), qd=np.zeros(7), seq=5))


def test_oversized_frame_refused() -> None:
    frame = encode(SafetyMap(stamp_s=0.0, origin=[0, 0, 0], voxel_size=0.02,
                             allowed_speed=np.ones((40, 40, 40), dtype=np.float32)))
    reason, text = reason_and_text(frame, max_bytes=100_000)
    assert reason == "oversized"
    assert f"frame of {len(frame)} bytes exceeds the limit of 100000 bytes" in text
    assert decode(frame).shape == (40, 40, 40)  # under the default limit


def test_wrong_magic_version_and_type() -> None:
    good = arm_frame()
    reason, text = reason_and_text(reseal(b"XX" + good[2:]))
    assert (reason, text) == ("bad_magic", "bad magic b'XX'; accepted: b'HZ'")
    reason, text = reason_and_text(reseal(good[:2] + struct.pack("<H", 9) + good[4:]))
    assert (reason, text) == ("wrong_version", "schema version 9 is not supported; accepted: 3")
    reason, text = reason_and_text(reseal(good[:4] + struct.pack("<H", 77) + good[6:]))
    assert reason == "wrong_type"
    assert text.startswith("message type id 77 is unknown; accepted: 1 (SkeletonSet)")


def test_wrong_type_id_with_valid_layout_of_another_type() -> None:
    # An ArmState payload announced as a SpeedLimits: the layouts differ, so it must not parse.
    good = arm_frame()
    reason, text = reason_and_text(reseal(good[:4] + struct.pack("<H", 4) + good[6:]))
    assert reason == "bad_layout"
    assert "SpeedLimits payload has" in text and "trailing bytes" in text


def test_crc_mismatch_message() -> None:
    frame = bytearray(arm_frame())
    frame[-1] ^= 0xFF
    reason, text = reason_and_text(bytes(frame))
    assert reason == "bad_crc"
    assert text.startswith("ArmState CRC32 mismatch: header says 0x")


def test_wrong_dtype_refused() -> None:
    frame = bytearray(arm_frame())
    pos = HEADER_SIZE + 1 + len("base")  # dtype code of q follows the frame id
    assert frame[pos] == 1
    frame[pos] = 2
    reason, text = reason_and_text(reseal(frame))
    assert (reason, text) == ("bad_layout", "ArmState.q has dtype float32, expected float64")


def test_wrong_shape_refused() -> None:
    s = Skeleton3D(track_id=3, stamp_s=1.0, frame_index=1, keypoints=np.zeros((18, 3)),
                   covariance=np.zeros((18, 3, 3)), velocity=np.zeros((18, 3)),
                   confidence=np.ones(18), valid=np.ones(18, bool))
    frame = bytearray(encode(SkeletonSet(stamp_s=1.0, frame_index=1, skeletons=(s,))))
    marker = struct.pack("<BB3I", 1, 3, 1, 18, 3)  # keypoints: float64, (1, 18, 3)
    pos = bytes(frame).index(marker)
    frame[pos:pos + len(marker)] = struct.pack("<BB3I", 1, 3, 1, 17, 3)
    reason, text = reason_and_text(reseal(frame))
    assert reason == "bad_layout"
    assert text == "SkeletonSet.keypoints has shape (1, 17, 3), expected ('n', 18, 3)"


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_values_refused(bad: float) -> None:
    frame = bytearray(arm_frame())
    value = struct.pack("<d", 3.0)  # q[3]
    pos = bytes(frame).index(value)
    frame[pos:pos + 8] = struct.pack("<d", bad)
    reason, text = reason_and_text(reseal(frame))
    assert reason == "invalid_value"
    assert text == "ArmState: q contains NaN or infinity; only finite values are accepted"


def test_non_finite_in_fast_path_types() -> None:
    hs = HitboxSet(stamp_s=1.0, hitboxes=(
        Hitbox(p0=[0.25, 0, 0], p1=[0, 0, 1], radius=0.1, region=BodyRegion.HAND,
               speed_bound=2.0),))
    frame = bytearray(encode(hs))
    pos = bytes(frame).index(struct.pack("<d", 0.25))
    frame[pos:pos + 8] = struct.pack("<d", math.nan)
    reason, text = reason_and_text(reseal(frame))
    assert (reason, text) == ("invalid_value", "HitboxSet: p0 contains NaN or infinity; only "
                              "finite values are accepted")


def test_version_1_frames_are_refused_naming_both_versions() -> None:
    # Policy: strict. A version-1 hitbox frame has no direction fields; reading it as version
    # 2 would misparse it, and guessing its meaning would be a silent safety decision.
    good = arm_frame()
    reason, text = reason_and_text(reseal(good[:2] + struct.pack("<H", 1) + good[4:]))
    assert (reason, text) == ("wrong_version", "schema version 1 is not supported; accepted: 3")


def direction_box(**over: object) -> Hitbox:
    fields: dict[str, object] = dict(p0=[0, 0, 1], p1=[0, 0, 1.3], radius=0.1,
                                     region=BodyRegion.FOREARM, speed_bound=1.5,
                                     v0=[0.25, 0.0, 0.0], v1=[0.0, 1.0, 0.0], speed_sigma=0.5,
                                     measured=True, track_id=2)
    fields.update(over)
    return Hitbox(**fields)  # type: ignore[arg-type]


def test_hitbox_direction_fields_round_trip() -> None:
    hs = HitboxSet(stamp_s=3.0, hitboxes=(direction_box(), direction_box(measured=False)))
    back = decode(encode(hs))
    assert isinstance(back, HitboxSet)
    assert [h.measured for h in back.hitboxes] == [True, False]
    assert back.hitboxes[0].v0.tolist() == [0.25, 0.0, 0.0]
    assert back.hitboxes[0].v1.tolist() == [0.0, 1.0, 0.0]
    assert back.hitboxes[0].speed_sigma == 0.5
    assert not back.hitboxes[0].v1.flags.writeable


def _patch_value(frame: bytes, old: float, new: float) -> bytes:
    b = bytearray(frame)
    pos = bytes(b).index(struct.pack("<d", old))
    b[pos:pos + 8] = struct.pack("<d", new)
    return reseal(b)


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_non_finite_direction_fields_refused(bad: float) -> None:
    frame = encode(HitboxSet(stamp_s=1.0, hitboxes=(direction_box(),)))
    reason, text = reason_and_text(_patch_value(frame, 0.25, bad))
    assert (reason, text) == ("invalid_value", "HitboxSet: v0 contains NaN or infinity; only "
                              "finite values are accepted")
    reason, text = reason_and_text(_patch_value(frame, 0.5, bad))
    assert reason == "invalid_value"
    assert text == f"HitboxSet: speed_sigma is {bad}; only finite values are accepted"


def test_inconsistent_speed_bound_refused_on_decode() -> None:
    # A sender claiming a smaller isotropic bound than its own velocities: receivers that use
    # only speed_bound would under-estimate the person's speed.
    frame = encode(HitboxSet(stamp_s=1.0, hitboxes=(direction_box(),)))
    reason, text = reason_and_text(_patch_value(frame, 1.5, 1.0))
    assert reason == "invalid_value"
    assert text.startswith("HitboxSet: speed_bound is 1.0 m/s but the velocity fields imply "
                           "max(|v0|, |v1|) + speed_sigma = 1.5 m/s")


def test_direction_array_shapes_checked() -> None:
    frame = bytearray(encode(HitboxSet(stamp_s=1.0, hitboxes=(direction_box(),))))
    # v0 and v1 follow track_id: float64, 2 dims, (1, 3); make v1 (1, 2) and drop 8 bytes.
    marker = struct.pack("<BB2I", 1, 2, 1, 3)
    first = bytes(frame).index(marker)  # p0
    pos = first
    for _ in range(3):  # p0, p1, v0 → v1 is the fourth (1, 3) float64 array
        pos = bytes(frame).index(marker, pos + 1)
    frame[pos:pos + len(marker)] = struct.pack("<BB2I", 1, 2, 1, 2)
    reason, text = reason_and_text(reseal(frame))
    assert (reason, text) == ("bad_layout", "HitboxSet.v1 has shape (1, 2), expected ('n', 3)")
    frame = bytearray(encode(HitboxSet(stamp_s=1.0, hitboxes=(direction_box(),))))
    # measured is the last array: u8, 1 dim, (1,); a value of 2 is not a flag.
    assert frame[-1] == 1
    frame[-1] = 2
    reason, text = reason_and_text(reseal(frame))
    assert (reason, text) == ("bad_layout", "HitboxSet.measured holds values other than 0/1")


def test_velocity_covariance_presence_must_match_matrices() -> None:
    k = N_KEYPOINTS
    s = Skeleton3D(track_id=3, stamp_s=1.0, frame_index=1, keypoints=np.zeros((k, 3)),
                   covariance=np.zeros((k, 3, 3)), velocity=np.zeros((k, 3)),
                   confidence=np.ones(k), valid=np.ones(k, bool),
                   velocity_covariance=np.tile(np.eye(3) * 0.25, (k, 1, 1)))
    plain = dataclasses.replace(s, track_id=4, velocity_covariance=None)
    msg = SkeletonSet(stamp_s=1.0, frame_index=1, skeletons=(plain, s))
    back = decode(encode(msg))
    assert isinstance(back, SkeletonSet) and back == msg
    assert back.skeletons[0].velocity_covariance is None
    frame = bytearray(encode(msg))
    flags = struct.pack("<BBI", 3, 1, 2) + bytes([0, 1])
    pos = bytes(frame).index(flags)
    frame[pos + len(flags) - 2] = 1  # both flagged, one matrix sent
    reason, text = reason_and_text(reseal(frame))
    assert (reason, text) == ("bad_layout", "SkeletonSet.velocity_covariance holds 1 matrices "
                              "but velocity_covariance_present flags 2; they must agree")
    reason, text = reason_and_text(_patch_value(encode(msg), 0.25, math.nan))
    assert reason == "invalid_value"
    assert text == ("SkeletonSet: velocity_covariance contains NaN or infinity; only finite "
                    "values are accepted")
    reason, text = reason_and_text(_patch_value(encode(msg), 0.25, -0.25))
    assert reason == "invalid_value"
    assert "velocity_covariance has a negative variance on its diagonal" in text


def test_header_stamp_and_seq_are_the_message_fields() -> None:
    env = decode_envelope(encode(HitboxSet(stamp_s=12.5, seq=3), seq=99, source=7))
    assert env.message.seq == 99 and env.message.stamp_s == 12.5 and env.source == 7


# --- sequence filter ------------------------------------------------------------------------

def test_sequence_filter_reasons() -> None:
    f = SequenceFilter()
    assert [f.check(1, s) for s in (0, 1, 5)] == [None, None, None]
    assert f.check(1, 5) == "replayed"
    assert f.check(1, 1) == "replayed"
    assert f.check(1, 3) == "out_of_order"
    assert f.check(1, 3) == "replayed"  # the late one, sent twice
    assert f.check(2, 0) is None  # another publisher (a restarted node) has its own stream
    assert f.check(1, 6) is None


@settings(max_examples=100, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 3), st.integers(0, 200)), max_size=200))
def test_sequence_filter_accepts_only_increasing(events: list[tuple[int, int]]) -> None:
    f = SequenceFilter()
    newest: dict[int, int] = {}
    seen: dict[int, set[int]] = {}
    for source, seq in events:
        verdict = f.check(source, seq)
        if source not in newest or seq > newest[source]:
            assert verdict is None
            newest[source] = seq
        elif seq in seen[source] and newest[source] - seq < 64:
            assert verdict == "replayed"
        else:
            assert verdict == "out_of_order"
        seen.setdefault(source, set()).add(seq)


def test_sequence_filter_forgets_oldest_source() -> None:
    f = SequenceFilter(max_sources=2)
    f.check(1, 10)
    f.check(2, 10)
    f.check(3, 10)  # source 1 is forgotten
    assert f.check(1, 0) is None
    assert f.check(3, 9) == "out_of_order"
