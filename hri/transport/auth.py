"""Sender authentication of every frame: the cell's per-role keys and an HMAC-SHA256 trailer.

A publisher appends a trailer to each codec frame; a receiver checks it before decoding and
accepts a key expression only from its one legitimate role (`TOPIC_SENDER`; a per-node topic
from the node it is named after). Layout (52 bytes, after the frame)::

    magic "HA" | version u8 | role id u8 | session id (16 bytes) | tag (32 bytes)

    tag = HMAC-SHA256(key of the role,
                      "hri-mac-1" 0 cell 0 key expression 0 | the trailer's first 20 bytes | frame)

So a frame is bound to its cell, its key expression, the signing role and the zenoh session
that sent it (`Sender.session`: liveness is judged by that session's link, `hri.transport.health`).
Replays of a signed frame are the sequence filter's business (the frame's source and seq are
inside the MAC). Keys never appear in a ``repr`` or a log line; files: `hri.transport.keyfiles`.
"""

from __future__ import annotations

import hashlib
import hmac
import secrets
import struct
import threading
from collections import OrderedDict
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from hri.core.errors import ConfigError
from hri.core.messages import MessageError
from hri.transport.config import TOPIC_SENDER, Credentials, NodeRole
from hri.transport.keys import PER_NODE_TOPICS, Topic, check_name, node_of_key

__all__ = [
    "KEY_BYTES", "ROLE_IDS", "TRAILER_SIZE", "CellKeys", "Sender", "Signer", "Verifier",
    "sender_role", "session_id",
]

KEY_BYTES = 32
MAGIC = b"HA"
VERSION = 1
_HEAD = struct.Struct("<2sBB16s")
TAG_BYTES = hashlib.sha256().digest_size
TRAILER_SIZE = _HEAD.size + TAG_BYTES  # 52
_DOMAIN = b"hri-mac-1\x00"
_PASSWORD_DOMAIN = b"hri-zenoh-password-1\x00"

ROLE_IDS: dict[NodeRole, int] = {
    NodeRole.SOURCE: 1, NodeRole.PERCEPTION: 2, NodeRole.SAFETY: 3, NodeRole.CONTROLLER: 4,
    NodeRole.SIMULATION: 5, NodeRole.RECORDER: 6, NodeRole.SUPERVISOR: 7, NodeRole.ROS2: 8,
}
"""Wire id of each role (fixed: a renumbering would make every key sign something else)."""
_ROLES_BY_ID = {v: k for k, v in ROLE_IDS.items()}
assert set(ROLE_IDS) == set(NodeRole), "every role needs a wire id"


def session_id(zid: object) -> bytes:
    """Return the 16 bytes of a zenoh session id (``str(ZenohId)`` is its hex form)."""
    text = str(zid)
    if len(text) > 32:
        raise ConfigError(f"zenoh session id {text!r} is longer than 16 bytes")
    return bytes.fromhex(text.rjust(32, "0"))


def sender_role(topic: Topic, key: str, senders: Mapping[Topic, NodeRole] = TOPIC_SENDER
                ) -> NodeRole | None:
    """Return the one role that may sign ``key`` of ``topic`` (None: no role may).

    senders: the cell's role per data topic (`TransportConfig.senders`).
    """
    if topic in PER_NODE_TOPICS:
        try:
            return NodeRole(node_of_key(key))
        except ValueError:
            return None
    return senders.get(topic)


@dataclass(frozen=True)
class Sender:
    """Who signed an accepted frame: the role, its zenoh session, the publisher instance."""

    role: NodeRole
    session: bytes
    source: int = 0


class CellKeys:
    """The secret keys of a cell, one per role (all of them, or those one node needs).

    A node signs with its role's key and checks each topic with its sender role's key. Built in
    memory (``generate``: `hri demo` and `hri replay`) or read from the cell's key folder
    (`hri.transport.keyfiles`). ``origin`` says where they came from (for error messages).
    """

    def __init__(self, cell: str, keys: Mapping[NodeRole, bytes], origin: str = "memory") -> None:
        self.cell = check_name("cell", cell)
        for role, key in keys.items():
            if not isinstance(role, NodeRole):
                raise ConfigError(f"keys: {role!r} is not a role; accepted: "
                                  f"{', '.join(r.value for r in NodeRole)}")
            if not isinstance(key, bytes) or len(key) != KEY_BYTES:
                raise ConfigError(f"key of role {role.value!r} ({origin}) must be {KEY_BYTES} "
                                  "bytes")
        self._keys = dict(keys)
        self.origin = origin

    @classmethod
    def generate(cls, cell: str, roles: Iterable[NodeRole] = tuple(NodeRole)) -> CellKeys:
        """Fresh random keys, in memory only."""
        return cls(cell, {r: secrets.token_bytes(KEY_BYTES) for r in roles})

    @property
    def roles(self) -> frozenset[NodeRole]:
        """The roles whose keys are held."""
        return frozenset(self._keys)

    def key(self, role: NodeRole) -> bytes:
        """Return the key of ``role``; ``ConfigError`` when it is not held here."""
        try:
            return self._keys[role]
        except KeyError:
            raise ConfigError(
                f"no key of role {role.value!r} for cell {self.cell!r} ({self.origin}); held: "
                f"{', '.join(sorted(r.value for r in self._keys)) or 'none'}. Keys are made "
                "once, at the cell's first start: copy that role's key file from there") from None

    def zenoh_credentials(self, role: NodeRole) -> Credentials:
        """Derive the zenoh user/password of ``role``'s node from its key (user = role)."""
        password = hmac.new(self.key(role), _PASSWORD_DOMAIN + self.cell.encode(),
                            hashlib.sha256).hexdigest()
        return Credentials(role.value, password)

    def dictionary(self) -> str:
        """Return a router's ``user:password`` lines for every role held (secret: 0600)."""
        creds = [self.zenoh_credentials(r) for r in NodeRole if r in self._keys]
        return "".join(f"{c.user}:{c.password}\n" for c in creds)

    def __repr__(self) -> str:
        held = ", ".join(sorted(r.value for r in self._keys))
        return f"CellKeys(cell={self.cell!r}, roles=[{held}], origin={self.origin!r})"


def _prefix(cell: str, key: str, head: bytes) -> bytes:
    return _DOMAIN + cell.encode() + b"\x00" + key.encode() + b"\x00" + head


class Signer:
    """Seals the frames one node publishes: its role's key, its session id."""

    def __init__(self, keys: CellKeys, role: NodeRole, session: bytes) -> None:
        if len(session) != 16:
            raise ConfigError(f"session id must be 16 bytes, got {len(session)}")
        self.role = role
        self.cell = keys.cell
        self._key = keys.key(role)
        self._head = _HEAD.pack(MAGIC, VERSION, ROLE_IDS[role], session)

    def for_key(self, key: str) -> KeySealer:
        """Return a sealer for one key expression (the MAC's prefix is computed once)."""
        mac = hmac.new(self._key, _prefix(self.cell, key, self._head), hashlib.sha256)
        return KeySealer(mac, self._head)


class KeySealer:
    """Appends the trailer to each frame of one key expression."""

    __slots__ = ("_head", "_mac")

    def __init__(self, mac: hmac.HMAC, head: bytes) -> None:
        self._mac = mac
        self._head = head

    def seal(self, frame: bytes) -> bytes:
        """Return ``frame`` followed by its authentication trailer."""
        h = self._mac.copy()
        h.update(frame)
        return b"".join((frame, self._head, h.digest()))


class Verifier:
    """Checks trailers against the cell's keys before anything is decoded (thread-safe)."""

    def __init__(self, keys: CellKeys, cache_size: int = 256) -> None:
        self.cell = keys.cell
        self._keys = keys
        self._lock = threading.Lock()
        self._cache: OrderedDict[tuple[str, bytes], hmac.HMAC] = OrderedDict()
        self._cache_size = cache_size

    def require(self, role: NodeRole) -> None:
        """``ConfigError`` unless the key of ``role`` is held (checked when subscribing)."""
        self._keys.key(role)

    def _mac(self, key: str, head: bytes, role: NodeRole) -> hmac.HMAC | None:
        with self._lock:
            mac = self._cache.get((key, head))
            if mac is not None:
                self._cache.move_to_end((key, head))
                return mac
        if role not in self._keys.roles:
            return None
        mac = hmac.new(self._keys.key(role), _prefix(self.cell, key, head), hashlib.sha256)
        with self._lock:
            self._cache[(key, head)] = mac
            if len(self._cache) > self._cache_size:
                self._cache.popitem(last=False)
        return mac

    def open(self, data: bytes, key: str, expected: NodeRole | None) -> tuple[memoryview, Sender]:
        """Check ``data`` received on ``key``; return the frame inside and who signed it.

        Raises ``MessageError`` with reason ``unsigned`` (no trailer), ``wrong_sender`` (signed
        by a role other than ``expected``, or nobody may send on ``key``) or ``bad_mac``.
        """
        n = len(data)
        if n < TRAILER_SIZE or data[n - TRAILER_SIZE:n - TRAILER_SIZE + 2] != MAGIC:
            raise MessageError(f"frame on {key} carries no authentication trailer; accepted: "
                               "frames signed with the cell's key of the sender's role",
                               "unsigned")
        head = data[n - TRAILER_SIZE:n - TAG_BYTES]
        _magic, version, role_id, session = _HEAD.unpack(head)
        if version != VERSION:
            raise MessageError(f"frame on {key} has authentication version {version}; "
                               f"accepted: {VERSION}", "unsigned")
        role = _ROLES_BY_ID.get(role_id)
        if expected is None:
            raise MessageError(f"frame on {key}: no role may publish there", "wrong_sender")
        if role is not expected:
            who = role.value if role is not None else f"unknown role id {role_id}"
            raise MessageError(f"frame on {key} is signed as {who}; accepted only from "
                               f"{expected.value}", "wrong_sender")
        mac = self._mac(key, head, role)
        if mac is None:
            raise MessageError(f"frame on {key}: this node holds no key of role "
                               f"{role.value!r} to check it", "bad_mac")
        h = mac.copy()
        frame = memoryview(data)[:n - TRAILER_SIZE]
        h.update(frame)
        if not hmac.compare_digest(h.digest(), data[n - TAG_BYTES:]):
            raise MessageError(f"frame on {key} fails its {role.value} MAC (forged, altered, "
                               "or signed with another cell's key)", "bad_mac")
        return frame, Sender(role, bytes(session))
