"""Depth messages (`DepthCloud`, `Occupancy`): validation, codec round trips, malformed frames."""

from __future__ import annotations

import struct
import zlib

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from hri.core.messages import BodyRegion, DepthCloud, Hitbox, MessageError, Occupancy
from hri.transport.codec import HEADER_SIZE, decode, encode
from hri.transport.keys import TOPIC_TYPES, Topic

coord = st.floats(-50.0, 50.0, allow_nan=False, allow_infinity=False, width=32)
stamps = st.floats(0.0, 1e9, allow_nan=False, allow_infinity=False)


@st.composite
def clouds(draw: st.DrawFn) -> DepthCloud:
    n = draw(st.integers(0, 40))
    return DepthCloud(stamp_s=draw(stamps), frame_index=draw(st.integers(0, 2**40)),
                      points=draw(hnp.arrays(np.float32, (n, 3), elements=coord)),
                      viewpoint=np.array(draw(st.lists(coord, min_size=3, max_size=3))),
                      voxel_size=draw(st.floats(1e-3, 1.0)),
                      valid_fraction=draw(st.floats(0.0, 1.0)), seq=draw(st.integers(0, 99)))


def unknown_box(p0: tuple[float, float, float] = (0.0, 0.0, 1.0), radius: float = 0.2,
                **over: object) -> Hitbox:
    fields: dict[str, object] = dict(p0=np.array(p0), p1=np.array(p0) + 0.5, radius=radius,
                                     region=BodyRegion.UNKNOWN, speed_bound=2.0)
    fields.update(over)
    return Hitbox(**fields)  # type: ignore[arg-type]


@st.composite
def occupancies(draw: st.DrawFn) -> Occupancy:
    valid = draw(st.booleans())
    boxes = tuple(unknown_box((draw(coord), draw(coord), draw(coord)),
                              draw(st.floats(0.01, 2.0)))
                  for _ in range(draw(st.integers(0, 5)) if valid else 0))
    n = draw(st.integers(0, 50)) if valid else 0
    points = np.array(draw(st.lists(coord, min_size=3 * n, max_size=3 * n)),
                      np.float32).reshape(n, 3)
    return Occupancy(stamp_s=draw(stamps), frame_index=draw(st.integers(0, 2**40)),
                     hitboxes=boxes, voxels=draw(st.integers(0, 10_000)), points=points,
                     valid=valid, seq=draw(st.integers(0, 99)))


@settings(max_examples=40, deadline=None)
@given(st.one_of(clouds(), occupancies()))
def test_round_trip(msg: DepthCloud | Occupancy) -> None:
    assert decode(encode(msg)) == msg


@settings(max_examples=30, deadline=None)
@given(st.one_of(clouds(), occupancies()), st.data())
def test_truncated_frames_are_refused(msg: DepthCloud | Occupancy, data: st.DataObject) -> None:
    frame = encode(msg)
    cut = data.draw(st.integers(0, len(frame) - 1))
    with pytest.raises(MessageError) as err:
        decode(frame[:cut])
    assert err.value.reason == "truncated"


def test_topics_carry_the_depth_types() -> None:
    assert TOPIC_TYPES[Topic.DEPTH] is DepthCloud
    assert TOPIC_TYPES[Topic.OCCUPANCY] is Occupancy


def test_bad_clouds_are_refused_by_name() -> None:
    good = dict(stamp_s=1.0, frame_index=3, points=np.zeros((2, 3), np.float32),
                viewpoint=np.zeros(3), voxel_size=0.05, valid_fraction=0.5)
    with pytest.raises(MessageError, match=r"points has shape \(2, 2\), expected \(n, 3\)"):
        DepthCloud(**{**good, "points": np.zeros((2, 2), np.float32)})  # type: ignore[arg-type]
    with pytest.raises(MessageError, match="valid_fraction is 1.5; accepted range is"):
        DepthCloud(**{**good, "valid_fraction": 1.5})  # type: ignore[arg-type]
    with pytest.raises(MessageError, match="points contains NaN"):
        DepthCloud(**{**good, "points": np.full((1, 3), np.nan, np.float32)})  # type: ignore
    with pytest.raises(MessageError, match="voxel_size is 0.0; it must be > 0"):
        DepthCloud(**{**good, "voxel_size": 0.0})  # type: ignore[arg-type]


def test_occupancy_holds_only_unknown_unmeasured_boxes() -> None:
    with pytest.raises(MessageError, match="occupancy hitboxes are region UNKNOWN.*got HAND"):
        Occupancy(stamp_s=0.0, frame_index=0, hitboxes=(unknown_box(region=BodyRegion.HAND),))
    with pytest.raises(MessageError, match="got UNKNOWN, measured=True"):
        Occupancy(stamp_s=0.0, frame_index=0, hitboxes=(unknown_box(measured=True),))
    with pytest.raises(MessageError, match="track_id=4"):
        Occupancy(stamp_s=0.0, frame_index=0, hitboxes=(unknown_box(track_id=4),))
    invalid = "an invalid occupancy frame carries no hitboxes and no points"
    with pytest.raises(MessageError, match=invalid):
        Occupancy(stamp_s=0.0, frame_index=0, hitboxes=(unknown_box(),), valid=False)
    with pytest.raises(MessageError, match=invalid):
        Occupancy(stamp_s=0.0, frame_index=0, points=np.zeros((2, 3), np.float32), valid=False)
    with pytest.raises(MessageError, match="points has shape"):
        Occupancy(stamp_s=0.0, frame_index=0, points=np.zeros((2, 2), np.float32))


def test_occupancy_valid_flag_is_checked_on_decode() -> None:
    frame = bytearray(encode(Occupancy(stamp_s=1.0, frame_index=2, valid=False)))
    frame[HEADER_SIZE + 16] = 2  # after frame_index and voxels: the valid byte
    frame[36:40] = struct.pack("<I", zlib.crc32(bytes(frame[40:]), zlib.crc32(bytes(frame[:36]))))
    with pytest.raises(MessageError, match="Occupancy.valid is 2; accepted: 0 or 1"):
        decode(bytes(frame))
