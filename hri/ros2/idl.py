"""The ROS 2 message types the bridge speaks, described once: their CDR layout and type hashes.

Each type is written as its ``.msg`` field list (the field names and types of the ROS 2 Jazzy and
Kilted definitions; constants and comments left out, as the hash leaves them out). The same
description drives `hri.ros2.cdr` and the REP-2011 type hash (``RIHS01_`` + SHA-256 over the
type description JSON, as `rosidl_generator_type_description` computes it), which rmw_zenoh
puts in every key expression so that only identical definitions talk.
"""

from __future__ import annotations

import hashlib
import json
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from hri.core.errors import InputDataError, choices

PRIMITIVE_IDS: dict[str, int] = {
    "int8": 2, "uint8": 3, "int16": 4, "uint16": 5, "int32": 6, "uint32": 7, "int64": 8,
    "uint64": 9, "float32": 10, "float64": 11, "bool": 15, "byte": 16, "string": 17,
}
"""``type_interfaces/msg/FieldType`` ids of the primitive types (nested types: 1)."""
NESTED_ID = 1
ARRAY_OFFSET = 48
"""A fixed-size array ``T[N]`` has the id of ``T`` plus this."""
SEQUENCE_OFFSET = 144
"""An unbounded sequence ``T[]`` has the id of ``T`` plus this."""
RIHS01_PREFIX = "RIHS01_"

_FIELD = re.compile(r"^(?P<type>[A-Za-z0-9_/]+)(?:\[(?P<size>\d*)\])?\s+(?P<name>[a-z][a-z0-9_]*)$")


class IdlError(InputDataError):
    """A type description is malformed or names a type that is not described."""


@dataclass(frozen=True)
class FieldType:
    """A field's type: a primitive name or a nested ``pkg/msg/Name``, alone or in a container.

    sequence: an unbounded sequence ``T[]``; array: a fixed size ``T[N]`` (0: not an array).
    """

    base: str
    sequence: bool = False
    array: int = 0

    @property
    def nested(self) -> bool:
        """Whether the element type is another message."""
        return self.base not in PRIMITIVE_IDS

    def type_id(self) -> int:
        """Return the ``FieldType`` id REP-2011 hashes (element id plus the container offset)."""
        base = NESTED_ID if self.nested else PRIMITIVE_IDS[self.base]
        if self.sequence:
            return base + SEQUENCE_OFFSET
        return base + ARRAY_OFFSET if self.array else base


@dataclass(frozen=True)
class Field:
    """One field of a message: its name and type."""

    name: str
    type: FieldType


@dataclass(frozen=True)
class MessageType:
    """A message: its full name (``pkg/msg/Name``) and fields in declaration order."""

    name: str
    fields: tuple[Field, ...]

    @property
    def dds_name(self) -> str:
        """The name rmw_zenoh keys by, e.g. ``std_msgs::msg::dds_::Float64_``."""
        pkg, kind, short = self.name.split("/")
        return f"{pkg}::{kind}::dds_::{short}_"


def parse_msg(name: str, text: str) -> MessageType:
    """Read a ``.msg`` field list (``type name`` per line; ``T[]`` and ``T[N]``; no constants).

    Nested types are written with their full name (``std_msgs/msg/Header``).
    """
    if not re.fullmatch(r"[a-z][a-z0-9_]*/msg/[A-Z][A-Za-z0-9]*", name):
        raise IdlError(f"message name {name!r} is invalid; accepted: 'pkg/msg/Name'")
    fields = []
    for line in text.strip().splitlines():
        m = _FIELD.match(line.strip())
        if m is None:
            raise IdlError(f"{name}: field line {line!r} is not 'type name', 'type[] name' or "
                           "'type[N] name'")
        base, size = m["type"], m["size"]
        if base not in PRIMITIVE_IDS and base.count("/") != 2:
            raise IdlError(f"{name}: field {m['name']!r} has type {base!r}; accepted: "
                           f"{choices(PRIMITIVE_IDS)} or a full 'pkg/msg/Name'")
        fields.append(Field(m["name"], FieldType(base, sequence=size == "",
                                                 array=int(size) if size else 0)))
    if not fields:
        raise IdlError(f"{name} has no fields")
    return MessageType(name, tuple(fields))


_DEFINITIONS: tuple[tuple[str, str], ...] = (
    ("builtin_interfaces/msg/Time", "int32 sec\nuint32 nanosec"),
    ("builtin_interfaces/msg/Duration", "int32 sec\nuint32 nanosec"),
    ("std_msgs/msg/Header", "builtin_interfaces/msg/Time stamp\nstring frame_id"),
    ("std_msgs/msg/String", "string data"),
    ("std_msgs/msg/Float64", "float64 data"),
    ("std_msgs/msg/ColorRGBA", "float32 r\nfloat32 g\nfloat32 b\nfloat32 a"),
    ("std_msgs/msg/MultiArrayDimension", "string label\nuint32 size\nuint32 stride"),
    ("std_msgs/msg/MultiArrayLayout",
     "std_msgs/msg/MultiArrayDimension[] dim\nuint32 data_offset"),
    ("std_msgs/msg/Float64MultiArray", "std_msgs/msg/MultiArrayLayout layout\nfloat64[] data"),
    ("geometry_msgs/msg/Point", "float64 x\nfloat64 y\nfloat64 z"),
    ("geometry_msgs/msg/Vector3", "float64 x\nfloat64 y\nfloat64 z"),
    ("geometry_msgs/msg/Quaternion", "float64 x\nfloat64 y\nfloat64 z\nfloat64 w"),
    ("geometry_msgs/msg/Pose",
     "geometry_msgs/msg/Point position\ngeometry_msgs/msg/Quaternion orientation"),
    ("geometry_msgs/msg/PoseArray", "std_msgs/msg/Header header\ngeometry_msgs/msg/Pose[] poses"),
    ("sensor_msgs/msg/CompressedImage",
     "std_msgs/msg/Header header\nstring format\nuint8[] data"),
    ("sensor_msgs/msg/JointState",
     "std_msgs/msg/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\n"
     "float64[] effort"),
    ("visualization_msgs/msg/UVCoordinate", "float32 u\nfloat32 v"),
    ("visualization_msgs/msg/MeshFile", "string filename\nuint8[] data"),
    ("visualization_msgs/msg/Marker", """
        std_msgs/msg/Header header
        string ns
        int32 id
        int32 type
        int32 action
        geometry_msgs/msg/Pose pose
        geometry_msgs/msg/Vector3 scale
        std_msgs/msg/ColorRGBA color
        builtin_interfaces/msg/Duration lifetime
        bool frame_locked
        geometry_msgs/msg/Point[] points
        std_msgs/msg/ColorRGBA[] colors
        string texture_resource
        sensor_msgs/msg/CompressedImage texture
        visualization_msgs/msg/UVCoordinate[] uv_coordinates
        string text
        string mesh_resource
        visualization_msgs/msg/MeshFile mesh_file
        bool mesh_use_embedded_materials"""),
    ("visualization_msgs/msg/MarkerArray", "visualization_msgs/msg/Marker[] markers"),
)

TYPES: Mapping[str, MessageType] = {n: parse_msg(n, t) for n, t in _DEFINITIONS}
"""Every message type the bridge encodes or decodes, by full name."""


def get_type(name: str, types: Mapping[str, MessageType] = TYPES) -> MessageType:
    """Look up a described type; ``IdlError`` lists the described ones."""
    try:
        return types[name]
    except KeyError:
        raise IdlError(f"message type {name!r} is not described; accepted: "
                       f"{choices(sorted(types))}") from None


def referenced(name: str, types: Mapping[str, MessageType] = TYPES) -> list[str]:
    """Every type ``name`` refers to, directly or not, sorted by name (itself excluded)."""
    seen: set[str] = set()
    todo = [f.type.base for f in get_type(name, types).fields if f.type.nested]
    while todo:
        n = todo.pop()
        if n not in seen:
            seen.add(n)
            todo.extend(f.type.base for f in get_type(n, types).fields if f.type.nested)
    seen.discard(name)
    return sorted(seen)


def _individual(mt: MessageType) -> dict[str, Any]:
    return {"type_name": mt.name, "fields": [
        {"name": f.name, "type": {"type_id": f.type.type_id(), "capacity": f.type.array,
                                  "string_capacity": 0,
                                  "nested_type_name": f.type.base if f.type.nested else ""}}
        for f in mt.fields]}


def type_description_json(name: str, types: Mapping[str, MessageType] = TYPES) -> str:
    """Write the text REP-2011 hashes: the type and its sorted references, no default values.

    Key order as written, separators ``", "`` and ``": "``, ASCII only (what rosidl emits).
    """
    doc = {"type_description": _individual(get_type(name, types)),
           "referenced_type_descriptions": [_individual(get_type(n, types))
                                            for n in referenced(name, types)]}
    return json.dumps(doc, ensure_ascii=True, allow_nan=False, separators=(", ", ": "))


def type_hash(name: str, types: Mapping[str, MessageType] = TYPES) -> str:
    """``RIHS01_<sha256 hex>`` of ``name``'s type description."""
    digest = hashlib.sha256(type_description_json(name, types).encode("utf-8")).hexdigest()
    return RIHS01_PREFIX + digest


__all__ = ["TYPES", "Field", "FieldType", "IdlError", "MessageType", "get_type", "parse_msg",
           "referenced", "type_description_json", "type_hash"]
