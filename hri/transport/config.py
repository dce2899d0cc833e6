"""Zenoh configuration of a node: loopback-only by default, or a cell with routers, TLS and ACL.

The default is safe on any machine: peer mode, multicast scouting off, explicit 127.0.0.1
endpoints. Gossip stays on because it only travels over sessions already open (never multicast)
and, with peer-to-peer routing, is what lets two peers that both connected to a hub find each
other; without it their messages are not forwarded.

A cell spread over several hosts runs a router (a Python session in mode ``router``; no
``zenohd`` is needed) that listens on TLS, checks user/password credentials against a dictionary
file and enforces access rules derived from ``TOPIC_SENDER``: each topic may be published only by
its one role (hitboxes and the safety map by the safety node, commands by the controller, a
node's heartbeat and liveliness token by that node). Nodes are then clients of the router, so
every message passes the rules; each node has its own credentials (`hri.transport.auth`).
These rules sit on top of the frames' MACs, which every receiver checks whatever the topology.

Off loopback every link must be encrypted and authenticated: an endpoint on another address
needs ``tls/`` (or ``quic/``) and either user/password authentication (a router's dictionary, a
client's per-node credentials) or mutual TLS; a plain ``tcp/0.0.0.0`` is refused.

Pure: building the configuration reads no files and no environment; only ``to_zenoh`` imports
zenoh.
"""

from __future__ import annotations

import enum
import ipaddress
import json
import math
import re
import socket
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal, get_args

from hri.core.errors import ConfigError, choices
from hri.transport.codec import DEFAULT_MAX_BYTES
from hri.transport.keys import Topic, cell_prefix, check_name, key_expr

if TYPE_CHECKING:
    import zenoh

Mode = Literal["peer", "client", "router"]
MODES: tuple[Mode, ...] = get_args(Mode)
PROTOCOLS = ("tcp", "tls", "udp", "quic")
_ENDPOINT = re.compile(r"^(?P<proto>[a-z]+)/(?P<host>\[[0-9a-fA-F:]+\]|[A-Za-z0-9.\-]+):"
                       r"(?P<port>\d{1,5})$")
LOOPBACK_HOST = "127.0.0.1"


class NodeRole(enum.Enum):
    """What a node does in the cell; keys, access rules and the MACs are per role.

    A node's name is its role (``hri/<cell>/heartbeat/safety`` is the safety node's), so a
    receiver knows which one key may sign each key expression.
    """

    SOURCE = "source"
    PERCEPTION = "perception"
    SAFETY = "safety"
    CONTROLLER = "controller"
    SIMULATION = "simulation"
    RECORDER = "recorder"
    SUPERVISOR = "supervisor"
    ROS2 = "ros2"
    """The ROS 2 bridge: publishes into the cell only the arm state of a ROS arm driver."""


TOPIC_SENDER: dict[Topic, NodeRole] = {
    Topic.SKELETONS: NodeRole.PERCEPTION,
    Topic.DEPTH: NodeRole.PERCEPTION,
    Topic.OCCUPANCY: NodeRole.SAFETY,
    Topic.HITBOXES: NodeRole.SAFETY,
    Topic.SAFETY_MAP: NodeRole.SAFETY,
    Topic.SPEED_LIMITS: NodeRole.CONTROLLER,
    Topic.COMMAND: NodeRole.CONTROLLER,
    Topic.ARM_STATE: NodeRole.SIMULATION,
}
"""The one role that may publish each data topic; per-node topics (heartbeat, liveliness)
belong to the node they are named after (`node_role`). A cell whose arm state comes from ROS
names the bridge instead (``TransportConfig.arm_state_sender``, from ``[ros2].arm_state``)."""
ARM_STATE_SENDERS = (NodeRole.SIMULATION, NodeRole.ROS2)


def topic_senders(arm_state: NodeRole = NodeRole.SIMULATION) -> dict[Topic, NodeRole]:
    """Return `TOPIC_SENDER` for a cell whose arm state comes from ``arm_state``."""
    if arm_state not in ARM_STATE_SENDERS:
        raise ConfigError(f"arm_state_sender is {arm_state.value!r}; accepted: "
                          f"{choices(r.value for r in ARM_STATE_SENDERS)}")
    return {**TOPIC_SENDER, Topic.ARM_STATE: arm_state}


def node_role(name: str) -> NodeRole:
    """Return the role of the node called ``name`` (a node's name is its role)."""
    try:
        return NodeRole(name)
    except ValueError:
        raise ConfigError(
            f"node name {name!r} is not a role of the cell; accepted: "
            f"{choices(r.value for r in NodeRole)} (a node signs as its role, and receivers "
            "accept each topic from one role only)") from None


def check_endpoint(endpoint: str) -> str:
    """Validate ``<proto>/<host>:<port>`` (proto one of ``PROTOCOLS``); return it unchanged."""
    m = _ENDPOINT.match(endpoint) if isinstance(endpoint, str) else None
    if m is None or m["proto"] not in PROTOCOLS or int(m["port"]) > 65535:
        raise ConfigError(
            f"endpoint {endpoint!r} is invalid; accepted: '<proto>/<host>:<port>' with proto "
            f"one of {choices(PROTOCOLS)}, e.g. 'tcp/127.0.0.1:7447'")
    return endpoint


def endpoint_protocol(endpoint: str) -> str:
    """Return the protocol part of an endpoint (``tls/host:7447`` → ``tls``)."""
    return endpoint.split("/", 1)[0]


ENCRYPTED = ("tls", "quic")
"""Protocols accepted off loopback."""


def is_loopback(endpoint: str) -> bool:
    """Whether an endpoint stays on this host (127.0.0.0/8, ::1 or ``localhost``)."""
    m = _ENDPOINT.match(endpoint)
    host = m["host"].strip("[]") if m is not None else ""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False  # a host name: another host as far as we know


def free_port(host: str = LOOPBACK_HOST) -> int:
    """Return a TCP port free on ``host`` right now (tests and benchmarks; racy by nature)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind((host, 0))
        port: int = s.getsockname()[1]
        return port


@dataclass(frozen=True)
class TlsFiles:
    """TLS material (PEM files).

    ``certificate``/``private_key``: this node's own pair, needed to listen on ``tls/`` and,
    with ``mutual``, to connect (mTLS: the router checks the clients' certificates too).
    """

    root_ca: Path
    certificate: Path | None = None
    private_key: Path | None = None
    mutual: bool = False
    verify_name: bool = True
    """Check that the server certificate names the host connected to (keep on in a cell)."""

    def __post_init__(self) -> None:
        if (self.certificate is None) != (self.private_key is None):
            raise ConfigError("tls: give both certificate and private_key, or neither")
        if self.mutual and self.certificate is None:
            raise ConfigError("tls: mutual = true needs this node's certificate and private_key")


@dataclass(frozen=True)
class Credentials:
    """User/password of this node (zenoh ``usrpwd`` authentication)."""

    user: str
    password: str = field(repr=False)

    def __post_init__(self) -> None:
        if not self.user or ":" in self.user or not self.user.isprintable():
            raise ConfigError(f"auth user {self.user!r} must be non-empty printable text "
                              "without ':'")
        if not self.password:
            raise ConfigError(f"auth user {self.user!r} has an empty password")


@dataclass(frozen=True)
class AccessPolicy:
    """Which authenticated user names act in which role (enforced by the cell router)."""

    users: Mapping[NodeRole, tuple[str, ...]]

    def __post_init__(self) -> None:
        for role, names in self.users.items():
            if not isinstance(role, NodeRole):
                raise ConfigError(f"access: role {role!r} is unknown; accepted: "
                                  f"{choices(r.value for r in NodeRole)}")
            if isinstance(names, str) or not all(isinstance(n, str) and n for n in names):
                raise ConfigError(f"access: users of role {role.value!r} must be a list of "
                                  f"user names, got {names!r}")

    def all_users(self) -> tuple[str, ...]:
        """Every user named in any role, sorted, without repeats."""
        return tuple(sorted({u for names in self.users.values() for u in names}))

    def rules(self, cell: str, senders: Mapping[Topic, NodeRole] = TOPIC_SENDER
              ) -> dict[str, Any]:
        """Build the zenoh ``access_control`` section: deny by default, allow per role.

        senders: the one role that may publish each data topic (`topic_senders`).
        """
        everyone = self.all_users()
        if not everyone:
            raise ConfigError("access: no user is named in any role; nobody could talk")
        prefix = cell_prefix(cell)
        rules: list[dict[str, Any]] = [
            {"id": "subscribe", "permission": "allow", "flows": ["ingress", "egress"],
             "messages": ["declare_subscriber"], "key_exprs": [prefix]},
            {"id": "deliver", "permission": "allow", "flows": ["egress"],
             "messages": ["put", "delete"], "key_exprs": [prefix]},
            {"id": "watch", "permission": "allow", "flows": ["ingress", "egress"],
             "messages": ["declare_liveliness_subscriber", "liveliness_query", "reply"],
             "key_exprs": [key_expr(cell, Topic.HEALTH, "*")]},
            {"id": "see_tokens", "permission": "allow", "flows": ["egress"],
             "messages": ["liveliness_token"], "key_exprs": [key_expr(cell, Topic.HEALTH, "*")]},
        ]
        subjects: list[dict[str, Any]] = [{"id": "everyone", "usernames": list(everyone)}]
        policies: list[dict[str, Any]] = [
            {"id": "everyone", "rules": ["subscribe", "deliver", "watch", "see_tokens"],
             "subjects": ["everyone"]},
        ]
        for role in NodeRole:
            names = self.users.get(role, ())
            if not names:
                continue
            subjects.append({"id": f"role_{role.value}", "usernames": list(names)})
            # A node's own heartbeat and liveliness token, nobody else's.
            own = [f"heartbeat_{role.value}", f"token_{role.value}"]
            rules.append({"id": own[0], "permission": "allow", "flows": ["ingress"],
                          "messages": ["put"],
                          "key_exprs": [key_expr(cell, Topic.HEARTBEAT, role.value)]})
            rules.append({"id": own[1], "permission": "allow", "flows": ["ingress"],
                          "messages": ["liveliness_token"],
                          "key_exprs": [key_expr(cell, Topic.HEALTH, role.value)]})
            policies.append({"id": f"own_{role.value}", "rules": own,
                             "subjects": [f"role_{role.value}"]})
        for topic, role in senders.items():
            rule_id = f"publish_{topic.name.lower()}"
            rules.append({"id": rule_id, "permission": "allow", "flows": ["ingress"],
                          "messages": ["put", "delete"], "key_exprs": [key_expr(cell, topic)]})
            if self.users.get(role):
                policies.append({"id": rule_id, "rules": [rule_id],
                                 "subjects": [f"role_{role.value}"]})
        return {"enabled": True, "default_permission": "deny", "rules": rules,
                "subjects": subjects, "policies": policies}


@dataclass(frozen=True)
class TransportConfig:
    """Everything a node needs to join the cell's zenoh network.

    listen/connect: endpoints ``<proto>/<host>:<port>``; port 0 lets the OS choose.
    dictionary_file: user/password list (``user:password`` lines) a router checks against.
    lease_s: link lease [s]; a peer that stops answering (hung, cable cut) is declared gone after
    it. A killed process is noticed at once (its TCP connection closes).
    key_dir: the folder of the cell's per-role keys (`hri.transport.keyfiles`; None: the
    default under ``$XDG_STATE_HOME``), outside any repository.
    """

    cell: str = "default"
    mode: Mode = "peer"
    listen: tuple[str, ...] = (f"tcp/{LOOPBACK_HOST}:0",)
    connect: tuple[str, ...] = ()
    multicast_scouting: bool = False
    gossip: bool = True
    credentials: Credentials | None = None
    tls: TlsFiles | None = None
    dictionary_file: Path | None = None
    access: AccessPolicy | None = None
    lease_s: float | None = None
    max_message_bytes: int = DEFAULT_MAX_BYTES
    """Largest message zenoh reassembles [bytes]; bigger ones are dropped before any decoding."""
    key_dir: Path | None = None
    arm_state_sender: NodeRole = NodeRole.SIMULATION
    """The one role whose arm state the cell's nodes accept (`ARM_STATE_SENDERS`)."""

    def __post_init__(self) -> None:
        check_name("cell", self.cell)
        if self.mode not in MODES:
            raise ConfigError(f"mode {self.mode!r} is unknown; accepted: {choices(MODES)}")
        object.__setattr__(self, "listen", tuple(check_endpoint(e) for e in self.listen))
        object.__setattr__(self, "connect", tuple(check_endpoint(e) for e in self.connect))
        if self.mode == "client" and not self.connect:
            raise ConfigError("mode 'client' needs at least one connect endpoint (the router)")
        if not self.listen and not self.connect:
            raise ConfigError("give at least one listen or connect endpoint; multicast "
                              "discovery is not used")
        uses_tls = any(endpoint_protocol(e) == "tls" for e in (*self.listen, *self.connect))
        if uses_tls and self.tls is None:
            raise ConfigError("tls/ endpoints need a [tls] section with at least root_ca")
        if (self.tls is not None and self.tls.certificate is None
                and any(endpoint_protocol(e) == "tls" for e in self.listen)):
            raise ConfigError("listening on tls/ needs this node's certificate and private_key")
        if self.access is not None and self.mode != "router":
            raise ConfigError("access rules are enforced by the cell router; set mode = "
                              f"'router' (got {self.mode!r}) and make the nodes its clients")
        if self.access is not None and self.dictionary_file is None:
            raise ConfigError("access rules need authenticated users: give dictionary_file")
        self._check_exposure()
        topic_senders(self.arm_state_sender)  # refuses a role that may not send it
        if self.lease_s is not None and not (math.isfinite(self.lease_s) and self.lease_s > 0):
            raise ConfigError(f"lease_s is {self.lease_s}; it must be > 0 seconds")
        if not 1024 <= self.max_message_bytes <= 2**32 - 1:
            raise ConfigError(f"max_message_bytes is {self.max_message_bytes}; accepted range "
                              f"is [1024, {2**32 - 1}]")

    def senders(self) -> dict[Topic, NodeRole]:
        """Return the one role that may publish each data topic here (`topic_senders`)."""
        return topic_senders(self.arm_state_sender)

    def _check_exposure(self) -> None:
        """Refuse any endpoint off loopback that is not encrypted and authenticated."""
        mutual = self.tls is not None and self.tls.mutual
        for key, endpoints in (("listen", self.listen), ("connect", self.connect)):
            for e in endpoints:
                if is_loopback(e):
                    continue
                accepted = ("accepted: tcp/127.0.0.1:PORT (this host only), or "
                            f"{' or '.join(f'{p}/HOST:PORT' for p in ENCRYPTED)} with a "
                            "[transport.tls] section and authentication")
                if endpoint_protocol(e) not in ENCRYPTED:
                    raise ConfigError(
                        f"[transport].{key} has {e!r}, off loopback and unencrypted: anyone on "
                        f"the network could join the cell; {accepted}")
                # Authentication: a router checks users against its dictionary, a client (or
                # a router joining others) presents its node's credentials; peers have neither.
                authenticated = mutual or (self.mode == "router" if key == "listen"
                                           else self.mode in ("client", "router"))
                if not authenticated:
                    raise ConfigError(
                        f"[transport].{key} has {e!r}, off loopback, but a {self.mode!r} does "
                        f"not authenticate its {'clients' if key == 'listen' else 'links'}; "
                        "accepted: mode = 'router' to listen (users checked against its "
                        "dictionary), mode = 'client' to connect (per-node credentials), or "
                        "[transport.tls].mutual = true")

    def to_dict(self) -> dict[str, Any]:
        """Return the zenoh configuration as a JSON-ready dictionary (zenoh 1.x key names)."""
        out: dict[str, Any] = {
            "mode": self.mode,
            "listen": {"endpoints": list(self.listen)},
            "connect": {"endpoints": list(self.connect)},
            "scouting": {"multicast": {"enabled": self.multicast_scouting},
                         "gossip": {"enabled": self.gossip}},
        }
        transport: dict[str, Any] = {}
        if self.credentials is not None or self.dictionary_file is not None:
            usrpwd: dict[str, Any] = {}
            if self.credentials is not None:
                usrpwd["user"] = self.credentials.user
                usrpwd["password"] = self.credentials.password
            if self.dictionary_file is not None:
                usrpwd["dictionary_file"] = str(self.dictionary_file)
            transport["auth"] = {"usrpwd": usrpwd}
        link: dict[str, Any] = {"rx": {"max_message_size": self.max_message_bytes}}
        if self.tls is not None:
            tls: dict[str, Any] = {"root_ca_certificate": str(self.tls.root_ca),
                                   "verify_name_on_connect": self.tls.verify_name}
            if self.tls.certificate is not None and self.tls.private_key is not None:
                tls["listen_certificate"] = str(self.tls.certificate)
                tls["listen_private_key"] = str(self.tls.private_key)
                if self.tls.mutual:
                    tls["enable_mtls"] = True
                    tls["connect_certificate"] = str(self.tls.certificate)
                    tls["connect_private_key"] = str(self.tls.private_key)
            link["tls"] = tls
        if self.lease_s is not None:
            link["tx"] = {"lease": max(1, round(self.lease_s * 1000.0))}
        transport["link"] = link
        out["transport"] = transport
        if self.access is not None:
            out["access_control"] = self.access.rules(self.cell, self.senders())
        return out

    def json5(self) -> str:
        """Return the configuration as JSON text (valid JSON5), e.g. to save for zenoh tools."""
        return json.dumps(self.to_dict(), indent=2, sort_keys=True)

    def to_zenoh(self) -> zenoh.Config:
        """Build the ``zenoh.Config``; zenoh itself rejects unknown keys or values here."""
        import zenoh

        try:
            return zenoh.Config.from_json5(self.json5())
        except zenoh.ZError as exc:
            raise ConfigError(f"zenoh refused the configuration: {exc}") from None


def loopback_hub(port: int, cell: str = "default") -> TransportConfig:
    """Configure a loopback peer listening on ``127.0.0.1:port`` for the others to join."""
    return TransportConfig(cell=cell, listen=(f"tcp/{LOOPBACK_HOST}:{port}",))


def loopback_peer(port: int, cell: str = "default") -> TransportConfig:
    """Configure a loopback peer that connects to the hub at ``127.0.0.1:port``.

    It listens itself on an OS-chosen port, so other peers reach it directly through gossip.
    """
    return TransportConfig(cell=cell, listen=(f"tcp/{LOOPBACK_HOST}:0",),
                           connect=(f"tcp/{LOOPBACK_HOST}:{port}",))


# --- from a TOML table ------------------------------------------------------------------------

_TOP_KEYS = {"cell", "mode", "listen", "connect", "multicast_scouting", "gossip", "auth", "tls",
             "access", "lease_s", "max_message_bytes", "key_dir"}


def _strings(table: Mapping[str, Any], key: str, where: str) -> tuple[str, ...]:
    value = table.get(key, [])
    if not isinstance(value, Sequence) or isinstance(value, str) or not all(
            isinstance(v, str) for v in value):
        raise ConfigError(f"{where}.{key} must be a list of strings, got {value!r}")
    return tuple(value)


def _path(value: Any, key: str, base_dir: Path) -> Path:
    if not isinstance(value, str) or not value:
        raise ConfigError(f"{key} must be a file path string, got {value!r}")
    p = Path(value)
    return p if p.is_absolute() else base_dir / p


def _unknown(table: Mapping[str, Any], allowed: set[str], where: str) -> None:
    extra = sorted(set(table) - allowed)
    if extra:
        raise ConfigError(f"{where} has unknown keys {extra}; accepted: {choices(sorted(allowed))}")


def from_table(table: Mapping[str, Any], *, base_dir: Path = Path("."),
               env: Mapping[str, str] | None = None) -> TransportConfig:
    """Build a ``TransportConfig`` from the ``[transport]`` table of ``cell.toml``.

    Relative paths are taken from ``base_dir`` (the TOML file's folder). A password may be given
    as ``password_env = "NAME"``, looked up in ``env`` (pass ``os.environ``), so it stays out of
    the file. Every wrong field gets a message naming it and what is accepted.
    """
    where = "[transport]"
    _unknown(table, _TOP_KEYS, where)
    kwargs: dict[str, Any] = {}
    for key in ("cell", "mode"):
        if key in table:
            kwargs[key] = table[key]
    for key in ("listen", "connect"):
        if key in table:
            kwargs[key] = _strings(table, key, where)
    for key in ("multicast_scouting", "gossip"):
        if key in table:
            if not isinstance(table[key], bool):
                raise ConfigError(f"{where}.{key} must be true or false, got {table[key]!r}")
            kwargs[key] = table[key]
    if "lease_s" in table:
        if not isinstance(table["lease_s"], int | float) or isinstance(table["lease_s"], bool):
            raise ConfigError(f"{where}.lease_s must be a number of seconds")
        kwargs["lease_s"] = float(table["lease_s"])
    if "max_message_bytes" in table:
        value = table["max_message_bytes"]
        if not isinstance(value, int) or isinstance(value, bool):
            raise ConfigError(f"{where}.max_message_bytes must be an integer number of bytes")
        kwargs["max_message_bytes"] = value
    if "key_dir" in table:
        kwargs["key_dir"] = _path(table["key_dir"], f"{where}.key_dir", base_dir)
    auth = table.get("auth")
    if auth is not None:
        if not isinstance(auth, Mapping):
            raise ConfigError(f"{where}.auth must be a table")
        _unknown(auth, {"user", "password", "password_env", "dictionary_file"}, f"{where}.auth")
        if "user" in auth:
            if "password" in auth and "password_env" in auth:
                raise ConfigError(f"{where}.auth: give password or password_env, not both")
            if "password_env" in auth:
                name = auth["password_env"]
                if env is None or name not in env:
                    raise ConfigError(f"{where}.auth.password_env names {name!r}, which is not "
                                      "set in the environment")
                password = env[name]
            else:
                password = auth.get("password", "")
            if not isinstance(auth["user"], str) or not isinstance(password, str):
                raise ConfigError(f"{where}.auth user and password must be strings")
            kwargs["credentials"] = Credentials(auth["user"], password)
        elif "password" in auth or "password_env" in auth:
            raise ConfigError(f"{where}.auth: a password needs a user")
        if "dictionary_file" in auth:
            kwargs["dictionary_file"] = _path(auth["dictionary_file"],
                                              f"{where}.auth.dictionary_file", base_dir)
    tls = table.get("tls")
    if tls is not None:
        if not isinstance(tls, Mapping):
            raise ConfigError(f"{where}.tls must be a table")
        _unknown(tls, {"root_ca", "certificate", "private_key", "mutual", "verify_name"},
                 f"{where}.tls")
        if "root_ca" not in tls:
            raise ConfigError(f"{where}.tls needs root_ca (the CA certificate, PEM)")
        for key in ("mutual", "verify_name"):
            if key in tls and not isinstance(tls[key], bool):
                raise ConfigError(f"{where}.tls.{key} must be true or false")
        kwargs["tls"] = TlsFiles(
            root_ca=_path(tls["root_ca"], f"{where}.tls.root_ca", base_dir),
            certificate=(_path(tls["certificate"], f"{where}.tls.certificate", base_dir)
                         if "certificate" in tls else None),
            private_key=(_path(tls["private_key"], f"{where}.tls.private_key", base_dir)
                         if "private_key" in tls else None),
            mutual=bool(tls.get("mutual", False)), verify_name=bool(tls.get("verify_name", True)))
    access = table.get("access")
    if access is not None:
        if not isinstance(access, Mapping):
            raise ConfigError(f"{where}.access must be a table of role = [user names]")
        roles = {r.value: r for r in NodeRole}
        users: dict[NodeRole, tuple[str, ...]] = {}
        for name in access:
            if name not in roles:
                raise ConfigError(f"{where}.access has unknown role {name!r}; accepted: "
                                  f"{choices(roles)}")
            users[roles[name]] = _strings(access, name, f"{where}.access")
        kwargs["access"] = AccessPolicy(users)
    return TransportConfig(**kwargs)
