"""rmw_zenoh's naming on zenoh: topic key expressions, liveliness tokens, QoS text, attachments.

As rmw_zenoh's design documentation (docs/design.md, "Topic and Service name mapping to Zenoh
key expressions" and "Graph Cache") specifies them:

- data: ``<domain_id>/<fully qualified name without its leading '/'>/<dds type>/<type hash>``;
- a node's liveliness token ``@ros2_lv/<domain_id>/<session id>/<node id>/<node id>/NN/
  <enclave>/<namespace>/<node name>``, a publisher's (``MP``) or subscription's (``MS``)
  ``@ros2_lv/<domain_id>/<session id>/<node id>/<entity id>/<kind>/<enclave>/<namespace>/
  <node name>/<topic>/<dds type>/<type hash>/<qos>``, names mangled (every ``/`` → ``%``, an
  empty one ``%``);
- QoS ``<reliability>:<durability>:<history>,<depth>:<deadline s>,<ns>:<lifespan s>,<ns>:
  <liveliness>,<lease s>,<ns>``, each value left empty where it is rmw_zenoh's default (reliable,
  volatile, keep last, depth 42, infinite durations, automatic liveliness);
- each sample's attachment: sequence number (int64 LE), source time [ns since the UNIX epoch]
  (int64 LE), the GID's length (one byte, 16) and the 16-byte publisher GID.

Pure: builds and parses strings and bytes only.
"""

from __future__ import annotations

import re
import struct
from dataclasses import dataclass
from typing import Literal

from hri.core.errors import ConfigError, InputDataError

LIVELINESS_PREFIX = "@ros2_lv"
Reliability = Literal["reliable", "best_effort"]
RELIABILITIES: tuple[Reliability, ...] = ("reliable", "best_effort")
EntityKind = Literal["NN", "MP", "MS"]
DEFAULT_DEPTH = 42
"""rmw_zenoh's default history depth: a depth equal to it is left out of the QoS text."""
_RELIABILITY_ID = {"reliable": 1, "best_effort": 2}
_RELIABILITY_DEFAULT = "reliable"
GID_BYTES = 16
ATTACHMENT_BYTES = 8 + 8 + 1 + GID_BYTES
MAX_DOMAIN_ID = 232
_TOKEN = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


class AttachmentError(InputDataError):
    """A sample's attachment does not follow rmw_zenoh's layout."""


def check_domain_id(domain_id: int, where: str = "domain_id") -> int:
    """Validate a ROS domain id (an integer in [0, 232], as ``ROS_DOMAIN_ID``)."""
    if isinstance(domain_id, bool) or not isinstance(domain_id, int) or not (
            0 <= domain_id <= MAX_DOMAIN_ID):
        raise ConfigError(f"{where} is {domain_id!r}; accepted: an integer in [0, "
                          f"{MAX_DOMAIN_ID}]")
    return domain_id


def _check_tokens(name: str, where: str, what: str) -> None:
    for token in name.strip("/").split("/"):
        if not _TOKEN.match(token) or "__" in token:
            raise ConfigError(
                f"{where} is {name!r}: {what} token {token!r} is invalid; accepted: letters, "
                "digits and single underscores, not starting with a digit")


def check_topic_name(name: str, where: str = "topic") -> str:
    """Validate an absolute ROS 2 topic name such as ``/speed_ovr`` or ``/hri/hitboxes``."""
    if not isinstance(name, str) or not name.startswith("/") or name == "/" or name.endswith(
            "/") or "//" in name:
        raise ConfigError(f"{where} is {name!r}; accepted: an absolute ROS name like "
                          "'/speed_ovr' (starting with '/', no trailing or repeated '/')")
    _check_tokens(name, where, "a")
    return name


def check_namespace(ns: str, where: str = "namespace") -> str:
    """Validate a ROS namespace: ``/`` or an absolute name (``/cell1``)."""
    if ns == "/":
        return ns
    return check_topic_name(ns, where)


def check_node_name(name: str, where: str = "node_name") -> str:
    """Validate a ROS node name (one token: letters, digits, underscores)."""
    if not isinstance(name, str) or not _TOKEN.match(name) or "__" in name:
        raise ConfigError(f"{where} is {name!r}; accepted: letters, digits and single "
                          "underscores, not starting with a digit")
    return name


def mangle(name: str) -> str:
    """rmw_zenoh's mangling: every ``/`` becomes ``%``; an empty name is ``%``."""
    return name.replace("/", "%") if name else "%"


def topic_key(domain_id: int, topic: str, dds_type: str, type_hash: str) -> str:
    """Build the key of a topic's data: ``0/chatter/std_msgs::msg::dds_::String_/RIHS01_…``."""
    check_domain_id(domain_id)
    check_topic_name(topic)
    return f"{domain_id}/{topic.strip('/')}/{dds_type}/{type_hash}"


@dataclass(frozen=True)
class Qos:
    """The QoS the bridge offers: reliability and a keep-last depth; volatile, automatic."""

    reliability: Reliability = "reliable"
    depth: int = 10

    def __post_init__(self) -> None:
        if self.reliability not in RELIABILITIES:
            raise ConfigError(f"reliability is {self.reliability!r}; accepted: "
                              f"{', '.join(RELIABILITIES)}")
        if isinstance(self.depth, bool) or not isinstance(self.depth, int) or not (
                1 <= self.depth <= 10_000):
            raise ConfigError(f"depth is {self.depth!r}; accepted: an integer in [1, 10000]")

    def token(self) -> str:
        """Write the compact QoS text of a liveliness token (defaults left empty)."""
        rel = "" if self.reliability == _RELIABILITY_DEFAULT else str(
            _RELIABILITY_ID[self.reliability])
        depth = "" if self.depth == DEFAULT_DEPTH else str(self.depth)
        # durability volatile and history keep-last are the defaults: empty
        return f"{rel}::,{depth}:,:,:,,"


def _token(domain_id: int, session_id: str, node_id: int, entity_id: int, kind: EntityKind,
           namespace: str, node: str, enclave: str) -> str:
    check_domain_id(domain_id)
    check_namespace(namespace)
    check_node_name(node)
    return (f"{LIVELINESS_PREFIX}/{domain_id}/{session_id}/{node_id}/{entity_id}/{kind}/"
            f"{mangle(enclave)}/{mangle(namespace)}/{node}")


def node_token(domain_id: int, session_id: str, node_id: int, namespace: str, node: str,
               enclave: str = "") -> str:
    """Build a node's liveliness token (kind ``NN``; its id is repeated as the entity id)."""
    return _token(domain_id, session_id, node_id, node_id, "NN", namespace, node, enclave)


def entity_token(kind: Literal["MP", "MS"], domain_id: int, session_id: str, node_id: int,
                 entity_id: int, namespace: str, node: str, topic: str, dds_type: str,
                 type_hash: str, qos: Qos, enclave: str = "") -> str:
    """Build a publisher's (``MP``) or subscription's (``MS``) liveliness token."""
    check_topic_name(topic)
    base = _token(domain_id, session_id, node_id, entity_id, kind, namespace, node, enclave)
    return f"{base}/{mangle(topic)}/{dds_type}/{type_hash}/{qos.token()}"


@dataclass(frozen=True)
class Attachment:
    """What rmw_zenoh attaches to each sample: publisher sequence, source time, publisher GID."""

    seq: int
    stamp_ns: int
    gid: bytes

    def __post_init__(self) -> None:
        if len(self.gid) != GID_BYTES:
            raise AttachmentError(f"gid has {len(self.gid)} bytes; it must have {GID_BYTES}")

    def encode(self) -> bytes:
        """Write the 33 attachment bytes."""
        return struct.pack("<qqB", self.seq, self.stamp_ns, GID_BYTES) + self.gid

    @staticmethod
    def decode(data: bytes) -> Attachment:
        """Parse attachment bytes; ``AttachmentError`` names what is wrong."""
        if len(data) != ATTACHMENT_BYTES:
            raise AttachmentError(f"attachment has {len(data)} bytes; rmw_zenoh's has "
                                  f"{ATTACHMENT_BYTES}")
        seq, stamp, n = struct.unpack_from("<qqB", data)
        if n != GID_BYTES:
            raise AttachmentError(f"attachment GID length is {n}; accepted: {GID_BYTES}")
        return Attachment(seq, stamp, bytes(data[17:]))


__all__ = ["ATTACHMENT_BYTES", "LIVELINESS_PREFIX", "RELIABILITIES", "Attachment",
           "AttachmentError", "Qos", "Reliability", "check_domain_id", "check_namespace",
           "check_node_name", "check_topic_name", "entity_token", "mangle", "node_token",
           "topic_key"]
