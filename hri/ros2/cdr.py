"""CDR (XCDR1, little endian) of the described ROS 2 messages: what rmw_zenoh puts on the wire.

A message is a mapping of field name to value (nested messages are mappings too); numeric
sequences come back as read-only numpy arrays, other sequences as lists. The payload starts with
the 4-byte encapsulation header ``00 01 00 00`` (CDR, little endian); every primitive is
aligned to its own size, counted from the end of that header. The decoder trusts nothing: every
length is checked against the bytes left, and a malformed payload raises ``CdrError``.
"""

from __future__ import annotations

import struct
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from hri.core.errors import InputDataError
from hri.ros2.idl import TYPES, FieldType, MessageType, get_type

ENCAPSULATION_LE = b"\x00\x01\x00\x00"
HEADER_BYTES = 4
_PRIMITIVES: dict[str, tuple[str, int]] = {
    "bool": ("?", 1), "byte": ("B", 1), "int8": ("b", 1), "uint8": ("B", 1), "int16": ("h", 2),
    "uint16": ("H", 2), "int32": ("i", 4), "uint32": ("I", 4), "int64": ("q", 8),
    "uint64": ("Q", 8), "float32": ("f", 4), "float64": ("d", 8),
}
"""struct code and size (= alignment) of every fixed-size primitive."""
_DTYPES = {"byte": "u1", "int8": "i1", "uint8": "u1", "int16": "<i2", "uint16": "<u2",
           "int32": "<i4", "uint32": "<u4", "int64": "<i8", "uint64": "<u8", "float32": "<f4",
           "float64": "<f8"}
_INT_RANGE = {"byte": (0, 2**8 - 1), "int8": (-(2**7), 2**7 - 1), "uint8": (0, 2**8 - 1),
              "int16": (-(2**15), 2**15 - 1), "uint16": (0, 2**16 - 1),
              "int32": (-(2**31), 2**31 - 1), "uint32": (0, 2**32 - 1),
              "int64": (-(2**63), 2**63 - 1), "uint64": (0, 2**64 - 1)}
MAX_PAYLOAD_BYTES = 16 * 2**20
"""Largest payload decoded [bytes]; a bigger one is refused before any parsing."""


class CdrError(InputDataError):
    """A CDR payload is malformed, or a value does not fit its field."""


class _Writer:
    def __init__(self) -> None:
        self.buf = bytearray(ENCAPSULATION_LE)

    def align(self, n: int) -> None:
        pad = -(len(self.buf) - HEADER_BYTES) % n
        self.buf.extend(b"\x00" * pad)

    def primitive(self, kind: str, value: Any, where: str) -> None:
        code, size = _PRIMITIVES[kind]
        if kind == "bool":
            if not isinstance(value, bool | np.bool_):
                raise CdrError(f"{where} is {value!r}; a bool is required")
        elif kind in _INT_RANGE:
            if isinstance(value, bool) or not isinstance(value, int | np.integer):
                raise CdrError(f"{where} is {value!r}; an integer is required")
            lo, hi = _INT_RANGE[kind]
            if not lo <= int(value) <= hi:
                raise CdrError(f"{where} is {value}; {kind} accepts [{lo}, {hi}]")
        elif isinstance(value, bool) or not isinstance(value, int | float | np.number):
            raise CdrError(f"{where} is {value!r}; a number is required")
        self.align(size)
        self.buf.extend(struct.pack("<" + code, value))

    def string(self, value: Any, where: str) -> None:
        if not isinstance(value, str):
            raise CdrError(f"{where} is {value!r}; a string is required")
        raw = value.encode("utf-8")
        if b"\x00" in raw:
            raise CdrError(f"{where} contains a NUL character; CDR strings cannot hold one")
        self.primitive("uint32", len(raw) + 1, where)
        self.buf.extend(raw + b"\x00")


def _encode_value(w: _Writer, ft: FieldType, value: Any, where: str,
                  types: Mapping[str, MessageType]) -> None:
    if ft.sequence or ft.array:
        if isinstance(value, str | bytes | Mapping) or not isinstance(value, Sequence | np.ndarray):
            raise CdrError(f"{where} is {type(value).__name__}; a sequence is required")
        if ft.array and len(value) != ft.array:
            raise CdrError(f"{where} has {len(value)} elements; the array holds {ft.array}")
        if ft.sequence:
            w.primitive("uint32", len(value), where)
        element = FieldType(ft.base)
        if ft.base in _DTYPES and ft.base != "bool" and len(value):
            arr = np.asarray(value)
            if arr.ndim != 1 or not (np.issubdtype(arr.dtype, np.number)):
                raise CdrError(f"{where} must be a flat sequence of numbers")
            if ft.base in _INT_RANGE and not np.issubdtype(arr.dtype, np.integer):
                raise CdrError(f"{where} must hold integers")
            lo, hi = _INT_RANGE.get(ft.base, (None, None))
            if lo is not None and (arr.min() < lo or arr.max() > hi):
                raise CdrError(f"{where} holds values outside [{lo}, {hi}] of {ft.base}")
            w.align(_PRIMITIVES[ft.base][1])
            w.buf.extend(np.ascontiguousarray(arr, dtype=_DTYPES[ft.base]).tobytes())
            return
        for i, item in enumerate(value):
            _encode_value(w, element, item, f"{where}[{i}]", types)
    elif ft.base == "string":
        w.string(value, where)
    elif ft.nested:
        _encode_message(w, get_type(ft.base, types), value, where, types)
    else:
        w.primitive(ft.base, value, where)


def _encode_message(w: _Writer, mt: MessageType, value: Any, where: str,
                    types: Mapping[str, MessageType]) -> None:
    if not isinstance(value, Mapping):
        raise CdrError(f"{where} is {type(value).__name__}; a mapping of {mt.name}'s fields "
                       "is required")
    names = [f.name for f in mt.fields]
    missing = [n for n in names if n not in value]
    if missing:
        raise CdrError(f"{where} ({mt.name}) lacks fields {missing}; its fields: {names}")
    for f in mt.fields:
        _encode_value(w, f.type, value[f.name], f"{where}.{f.name}", types)


# The fast path: each type compiled once into a plan of steps over its flattened fields, runs
# of same-size primitives packed by one struct call (no padding can fall between them). A
# value the plan cannot pack (missing field, wrong type, out of range) is encoded again by the
# checking path above, which says what is wrong.
_Path = tuple[str, ...]


@dataclass(frozen=True)
class _Fixed:
    size: int
    packer: struct.Struct
    paths: tuple[_Path, ...]
    bools: tuple[int, ...]
    """Positions of the bool fields (struct's '?' would take any object)."""


@dataclass(frozen=True)
class _Str:
    path: _Path


@dataclass(frozen=True)
class _Seq:
    path: _Path
    type: FieldType


_Step = _Fixed | _Str | _Seq


def _get(value: Any, path: _Path) -> Any:
    for key in path:
        value = value[key]
    return value


def _compile(mt: MessageType, types: Mapping[str, MessageType]) -> tuple[_Step, ...]:
    steps: list[_Step] = []
    run: list[tuple[str, _Path]] = []

    def flush() -> None:
        if run:
            size = _PRIMITIVES[run[0][0]][1]
            codes = "".join(_PRIMITIVES[k][0] for k, _ in run)
            steps.append(_Fixed(size, struct.Struct("<" + codes), tuple(p for _, p in run),
                                tuple(i for i, (k, _) in enumerate(run) if k == "bool")))
            run.clear()

    def add(ft: FieldType, path: _Path) -> None:
        if ft.sequence or ft.array:
            flush()
            steps.append(_Seq(path, ft))
        elif ft.base == "string":
            flush()
            steps.append(_Str(path))
        elif ft.nested:
            for f in get_type(ft.base, types).fields:
                add(f.type, (*path, f.name))
        else:
            if run and _PRIMITIVES[run[0][0]][1] != _PRIMITIVES[ft.base][1]:
                flush()
            run.append((ft.base, path))

    for f in mt.fields:
        add(f.type, (f.name,))
    flush()
    return tuple(steps)


_PLANS: dict[str, tuple[_Step, ...]] = {}
"""Compiled plans of `TYPES` (other type tables take the checking path)."""


def _plan(name: str) -> tuple[_Step, ...]:
    plan = _PLANS.get(name)
    if plan is None:
        plan = _PLANS[name] = _compile(get_type(name), TYPES)
    return plan


_U32 = struct.Struct("<I")


def _run(w: _Writer, plan: tuple[_Step, ...], value: Any) -> None:
    buf = w.buf
    for step in plan:
        if isinstance(step, _Fixed):
            vals = [_get(value, p) for p in step.paths]
            for i in step.bools:
                if not isinstance(vals[i], bool | np.bool_):
                    raise TypeError("bool required")
            buf += b"\x00" * (-(len(buf) - HEADER_BYTES) % step.size)
            buf += step.packer.pack(*vals)
        elif isinstance(step, _Str):
            raw = _get(value, step.path).encode("utf-8")
            if b"\x00" in raw:
                raise TypeError("NUL in string")
            buf += b"\x00" * (-(len(buf) - HEADER_BYTES) % 4)
            buf += _U32.pack(len(raw) + 1)
            buf += raw
            buf += b"\x00"
        else:
            ft = step.type
            items = _get(value, step.path)
            if ft.base in _DTYPES or not ft.nested:
                _encode_value(w, ft, items, ".".join(step.path), TYPES)
                continue
            if isinstance(items, str | bytes | Mapping) or not isinstance(items, Sequence):
                raise TypeError("sequence required")
            if ft.array and len(items) != ft.array:
                raise TypeError("array size")
            if ft.sequence:
                buf += b"\x00" * (-(len(buf) - HEADER_BYTES) % 4)
                buf += _U32.pack(len(items))
            sub = _plan(ft.base)
            for item in items:
                _run(w, sub, item)


def encode(type_name: str, value: Mapping[str, Any],
           types: Mapping[str, MessageType] = TYPES) -> bytes:
    """Serialise ``value`` (every field of ``type_name``, by name) with the encapsulation header.

    Keys that are not fields are ignored; a missing field or a value that does not fit its
    field raises ``CdrError`` naming the field.
    """
    if types is TYPES:
        w = _Writer()
        try:
            _run(w, _plan(type_name), value)
            return bytes(w.buf)
        except (KeyError, IndexError, TypeError, struct.error, CdrError):
            pass  # the checking path below says what is wrong
    w = _Writer()
    _encode_message(w, get_type(type_name, types), value, type_name, types)
    return bytes(w.buf)


class _Reader:
    def __init__(self, data: bytes) -> None:
        self.data = data
        self.pos = HEADER_BYTES

    def need(self, n: int, what: str) -> None:
        if self.pos + n > len(self.data):
            raise CdrError(f"payload truncated: {what} needs {n} bytes at offset {self.pos}, "
                           f"{len(self.data) - self.pos} left")

    def align(self, n: int) -> None:
        self.pos += -(self.pos - HEADER_BYTES) % n

    def primitive(self, kind: str, where: str) -> Any:
        code, size = _PRIMITIVES[kind]
        self.align(size)
        self.need(size, where)
        (value,) = struct.unpack_from("<" + code, self.data, self.pos)
        if kind == "bool" and self.data[self.pos] > 1:
            raise CdrError(f"{where} is byte {self.data[self.pos]}; a bool is 0 or 1")
        self.pos += size
        return value

    def count(self, elem_bytes: int, where: str) -> int:
        n: int = self.primitive("uint32", where)
        if n * elem_bytes > len(self.data) - self.pos:
            raise CdrError(f"{where} claims {n} elements, more than the {len(self.data) - self.pos}"
                           " bytes left hold")
        return n

    def string(self, where: str) -> str:
        n = self.count(1, where)
        if n == 0:
            raise CdrError(f"{where} has length 0; a CDR string holds at least its NUL")
        raw = self.data[self.pos:self.pos + n]
        self.pos += n
        if raw[-1] != 0 or b"\x00" in raw[:-1]:
            raise CdrError(f"{where} is not one NUL-terminated string")
        try:
            return raw[:-1].decode("utf-8")
        except UnicodeDecodeError:
            raise CdrError(f"{where} is not valid UTF-8") from None


def _decode_value(r: _Reader, ft: FieldType, where: str,
                  types: Mapping[str, MessageType]) -> Any:
    if ft.sequence or ft.array:
        size = _PRIMITIVES[ft.base][1] if ft.base in _PRIMITIVES else 1
        n = r.count(size, where) if ft.sequence else ft.array
        if ft.base in _DTYPES:
            if n:
                r.align(size)
            r.need(n * size, where)
            arr = np.frombuffer(r.data, dtype=_DTYPES[ft.base], count=n, offset=r.pos).copy()
            r.pos += n * size
            arr.flags.writeable = False
            return arr
        element = FieldType(ft.base)
        return [_decode_value(r, element, f"{where}[{i}]", types) for i in range(n)]
    if ft.base == "string":
        return r.string(where)
    if ft.nested:
        return _decode_message(r, get_type(ft.base, types), where, types)
    return r.primitive(ft.base, where)


def _decode_message(r: _Reader, mt: MessageType, where: str,
                    types: Mapping[str, MessageType]) -> dict[str, Any]:
    return {f.name: _decode_value(r, f.type, f"{where}.{f.name}", types) for f in mt.fields}


def decode(type_name: str, data: bytes, types: Mapping[str, MessageType] = TYPES
           ) -> dict[str, Any]:
    """Parse a payload of ``type_name``; ``CdrError`` says what is wrong and where.

    Up to 3 bytes after the message are accepted (padding to 4 bytes, as some writers add).
    """
    mt = get_type(type_name, types)
    if len(data) > MAX_PAYLOAD_BYTES:
        raise CdrError(f"payload of {len(data)} bytes exceeds {MAX_PAYLOAD_BYTES}")
    if len(data) < HEADER_BYTES:
        raise CdrError(f"payload of {len(data)} bytes has no 4-byte encapsulation header")
    if bytes(data[:2]) != ENCAPSULATION_LE[:2]:
        raise CdrError(f"encapsulation {bytes(data[:2]).hex()} is not supported; accepted: "
                       "0001 (CDR, little endian)")
    r = _Reader(bytes(data))
    out = _decode_message(r, mt, type_name, types)
    if len(r.data) - r.pos > 3:
        raise CdrError(f"{len(r.data) - r.pos} bytes left after the {type_name} message")
    return out


__all__ = ["ENCAPSULATION_LE", "MAX_PAYLOAD_BYTES", "CdrError", "decode", "encode"]
