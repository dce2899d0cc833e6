"""Zenoh key expressions of the cell: every topic lives under ``hri/<cell>/…``, built here only."""

from __future__ import annotations

import enum
import re

from hri.core.errors import ConfigError
from hri.core.messages import (
    ArmState,
    DepthCloud,
    Heartbeat,
    HitboxSet,
    Message,
    Occupancy,
    SafetyMap,
    SkeletonSet,
    SpeedCommand,
    SpeedLimits,
)

_NAME = re.compile(r"^[a-z0-9][a-z0-9_-]{0,62}$")


class Topic(enum.Enum):
    """A published stream; the value is its path below ``hri/<cell>/``."""

    SKELETONS = "perception/skeletons"
    DEPTH = "perception/depth"
    HITBOXES = "safety/hitboxes"
    SAFETY_MAP = "safety/map"
    OCCUPANCY = "safety/occupancy"
    SPEED_LIMITS = "control/limits"
    COMMAND = "control/command"
    ARM_STATE = "arm/state"
    HEARTBEAT = "heartbeat"
    """Per node: ``hri/<cell>/heartbeat/<node>``."""
    HEALTH = "health"
    """Liveliness tokens, per node: ``hri/<cell>/health/<node>``."""


TOPIC_TYPES: dict[Topic, type[Message]] = {
    Topic.SKELETONS: SkeletonSet,
    Topic.DEPTH: DepthCloud,
    Topic.HITBOXES: HitboxSet,
    Topic.SAFETY_MAP: SafetyMap,
    Topic.OCCUPANCY: Occupancy,
    Topic.SPEED_LIMITS: SpeedLimits,
    Topic.COMMAND: SpeedCommand,
    Topic.ARM_STATE: ArmState,
    Topic.HEARTBEAT: Heartbeat,
}
"""The message type each data topic carries (HEALTH carries liveliness tokens, no data)."""

PER_NODE_TOPICS = frozenset({Topic.HEARTBEAT, Topic.HEALTH})


def check_name(kind: str, name: str) -> str:
    """Validate a cell or node name: 1–63 of a-z, 0-9, '_' and '-', starting alphanumeric."""
    if not isinstance(name, str) or not _NAME.match(name):
        raise ConfigError(
            f"{kind} name {name!r} is invalid; accepted: 1-63 characters of a-z, 0-9, '_' and "
            "'-', starting with a letter or digit")
    return name


def key_expr(cell: str, topic: Topic, node: str | None = None) -> str:
    """Build the key of ``topic`` in ``cell``; per-node topics need ``node`` (``"*"``: all).

    >>> key_expr("cell1", Topic.HITBOXES)
    'hri/cell1/safety/hitboxes'
    >>> key_expr("cell1", Topic.HEALTH, "perception")
    'hri/cell1/health/perception'
    """
    check_name("cell", cell)
    if topic in PER_NODE_TOPICS:
        if node is None:
            raise ConfigError(f"topic {topic.name} is per node; give the node name (or '*')")
        if node != "*":
            check_name("node", node)
        return f"hri/{cell}/{topic.value}/{node}"
    if node is not None:
        raise ConfigError(f"topic {topic.name} is not per node; node must be None, got {node!r}")
    return f"hri/{cell}/{topic.value}"


def cell_prefix(cell: str) -> str:
    """``hri/<cell>/**``: everything of one cell (for access rules and recorders)."""
    return f"hri/{check_name('cell', cell)}/**"


def node_of_key(key: str) -> str:
    """Return the node name at the end of a per-node key (``hri/<cell>/health/<node>``)."""
    return key.rsplit("/", 1)[-1]
