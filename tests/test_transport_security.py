"""Cell security: user/password authentication, access rules enforced by a router, and TLS."""

from __future__ import annotations

import shutil
import subprocess
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from hri.core.errors import ConfigError
from hri.core.messages import BodyRegion, Heartbeat, Hitbox, HitboxSet, Message, SpeedCommand
from hri.transport.auth import CellKeys, sender_role
from hri.transport.codec import encode
from hri.transport.config import (
    AccessPolicy,
    Credentials,
    NodeRole,
    TlsFiles,
    TransportConfig,
    free_port,
    from_table,
    is_loopback,
    loopback_hub,
)
from hri.transport.health import AliveToken, HealthWatcher
from hri.transport.keys import Topic
from hri.transport.session import Node, TransportError, node_config, undeclare

DEADLINE_S = 10.0
CELL = "seccell"
KEYS = CellKeys.generate(CELL)


def client(port: int, proto: str = "tcp", tls: TlsFiles | None = None,
           credentials: Credentials | None = None) -> TransportConfig:
    """A client of the router; without ``credentials`` the node presents its own (per role)."""
    return TransportConfig(cell=CELL, mode="client", listen=(),
                           connect=(f"{proto}/127.0.0.1:{port}",), credentials=credentials,
                           tls=tls)


@pytest.fixture()
def router(tmp_path: Path) -> Iterator[int]:
    port = free_port()
    dictionary = tmp_path / "users.txt"
    dictionary.write_text(KEYS.dictionary())
    config = TransportConfig(
        cell=CELL, mode="router", listen=(f"tcp/127.0.0.1:{port}",), dictionary_file=dictionary,
        access=AccessPolicy({r: (r.value,) for r in NodeRole}))
    with Node(config, "supervisor", keys=KEYS):
        yield port


def hitboxes(stamp_s: float) -> HitboxSet:
    return HitboxSet(stamp_s=stamp_s, hitboxes=(
        Hitbox(p0=[0, 0, 1], p1=[0, 0, 1.2], radius=0.1, region=BodyRegion.HEAD,
               speed_bound=1.6),))


def raw_put(node: Node, key: str, msg: Message, seq: int) -> None:
    """Publish as an insider would: a frame signed with the node's own key, on any key."""
    node.session.put(key, node.signer.for_key(key).seal(encode(msg, source=7, seq=seq)))


def test_each_role_publishes_only_its_own_topics(router: int) -> None:
    names = ("controller", "perception", "recorder", "simulation", "safety")
    nodes = {n: Node(client(router), n, keys=KEYS) for n in names}
    try:
        ctrl, perc, rec, sim, safety = (nodes[n] for n in names)
        boxes = ctrl.subscriber(Topic.HITBOXES)
        beats = ctrl.subscriber(Topic.HEARTBEAT)
        tokens: list[tuple[str, str]] = []
        watch = ctrl.session.liveliness().declare_subscriber(
            ctrl.key(Topic.HEALTH, "*"), lambda s: tokens.append((str(s.kind), str(s.key_expr))))
        # A session delivers its own publications locally, so every subscriber here sits in
        # another client: what it gets has passed the router.
        commands = sim.subscriber(Topic.COMMAND)
        rec_beat = rec.publisher(Topic.HEARTBEAT)
        assert rec_beat.wait_matched(DEADLINE_S)  # the subscriptions reached the router
        stop = SpeedCommand(stamp_s=0.0, time_scale=0.0, link_speed=np.zeros(7), brake=False)
        for i in range(3):
            raw_put(rec, ctrl.key(Topic.HITBOXES), hitboxes(100.0 + i), i)
            raw_put(perc, ctrl.key(Topic.HITBOXES), hitboxes(100.0 + i), i)  # skips safety
            raw_put(rec, ctrl.key(Topic.COMMAND), stop, 10 + i)
            raw_put(perc, ctrl.key(Topic.COMMAND), stop, 10 + i)
            raw_put(rec, ctrl.key(Topic.HEARTBEAT, "perception"),
                    Heartbeat(node="perception", stamp_s=1.0), 20 + i)
        forged_token = rec.session.liveliness().declare_token(ctrl.key(Topic.HEALTH, "perception"))
        # Sentinels, each allowed for its own node, sent after the refused frames on the same
        # links: once they arrive, the router has already handled (and dropped) all before.
        own_token = rec.session.liveliness().declare_token(ctrl.key(Topic.HEALTH, "recorder"))
        rec_beat.publish(Heartbeat(node="recorder", stamp_s=1.0))
        perc_beat = perc.publisher(Topic.HEARTBEAT)
        assert perc_beat.wait_matched(DEADLINE_S)
        perc_beat.publish(Heartbeat(node="perception", stamp_s=1.0))
        got_beats = {beats.recv(DEADLINE_S).node for _ in range(2)}  # type: ignore[union-attr]
        assert got_beats == {"recorder", "perception"}

        good_boxes = safety.publisher(Topic.HITBOXES)
        assert good_boxes.wait_matched(DEADLINE_S)
        good_boxes.publish(hitboxes(1.0))
        ctrl_cmd = ctrl.publisher(Topic.COMMAND)
        assert ctrl_cmd.wait_matched(DEADLINE_S)
        ctrl_cmd.publish(SpeedCommand(stamp_s=1.0, time_scale=0.5, link_speed=np.ones(7)))

        first_box = boxes.recv(DEADLINE_S)
        assert first_box is not None and first_box.stamp_s == 1.0
        first_cmd = commands.recv(DEADLINE_S)
        assert first_cmd is not None and first_cmd.time_scale == 0.5
        assert boxes.drain() == [] and commands.drain() == [] and beats.drain() == []
        # Nothing was refused by the subscribers themselves: the router never forwarded it.
        assert boxes.stats().received == 1 and commands.stats().received == 1
        assert beats.stats().received == 2
        assert ("SampleKind.PUT", "hri/seccell/health/recorder") in tokens
        assert not any(k.endswith("/perception") for _, k in tokens)  # the forged token

        with HealthWatcher(ctrl) as watcher, AliveToken(perc):
            assert watcher.wait_until("perception", True, DEADLINE_S)
        for e in (watch, forged_token, own_token):
            undeclare(e)
    finally:
        for n in nodes.values():
            n.close()


def test_the_router_refuses_other_credentials(router: int) -> None:
    wrong = CellKeys.generate(CELL).zenoh_credentials(NodeRole.PERCEPTION)  # another cell's
    for creds in (wrong, Credentials("nobody", "x")):
        with pytest.raises(TransportError, match="could not open its zenoh session"):
            Node(client(router, credentials=creds), "perception", keys=KEYS)


def test_each_node_has_its_own_credentials() -> None:
    creds = {r: KEYS.zenoh_credentials(r) for r in NodeRole}
    assert {c.user for c in creds.values()} == {r.value for r in NodeRole}
    assert len({c.password for c in creds.values()}) == len(NodeRole)
    assert creds[NodeRole.SAFETY].password not in repr(creds[NodeRole.SAFETY])
    assert KEYS.dictionary().splitlines()[0] == (
        f"source:{creds[NodeRole.SOURCE].password}")
    # The client's zenoh configuration carries its own user, whatever the cell file said.
    shared = client(7447, credentials=Credentials("shared", "pw"))
    cfg = node_config(replace(shared, credentials=None), KEYS, "safety")
    assert cfg.credentials == creds[NodeRole.SAFETY]


# --- TLS ------------------------------------------------------------------------------------

def openssl(*args: str, cwd: Path) -> None:
    subprocess.run(["openssl", *args], cwd=cwd, check=True, capture_output=True, timeout=30)


def make_ca(d: Path, name: str) -> Path:
    openssl("req", "-x509", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:P-256", "-nodes",
            "-keyout", f"{name}.key", "-out", f"{name}.pem", "-days", "2",
            "-subj", f"/CN={name}", cwd=d)
    return d / f"{name}.pem"


@pytest.fixture()
def certs(tmp_path: Path) -> Path:
    if shutil.which("openssl") is None:
        pytest.skip("openssl command not available to make test certificates")
    make_ca(tmp_path, "ca")
    make_ca(tmp_path, "other-ca")
    openssl("req", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:P-256", "-nodes",
            "-keyout", "router.key", "-out", "router.csr", "-subj", "/CN=localhost",
            cwd=tmp_path)
    (tmp_path / "ext.cnf").write_text("subjectAltName=IP:127.0.0.1,DNS:localhost\n")
    openssl("x509", "-req", "-in", "router.csr", "-CA", "ca.pem", "-CAkey", "ca.key",
            "-CAcreateserial", "-out", "router.pem", "-days", "2", "-extfile", "ext.cnf",
            cwd=tmp_path)
    return tmp_path


def test_tls_link_with_trusted_ca_only(certs: Path) -> None:
    port = free_port()
    (certs / "users.txt").write_text(KEYS.dictionary())
    router = TransportConfig(
        cell=CELL, mode="router", listen=(f"tls/127.0.0.1:{port}",),
        tls=TlsFiles(root_ca=certs / "ca.pem", certificate=certs / "router.pem",
                     private_key=certs / "router.key"), dictionary_file=certs / "users.txt")
    with Node(router, "supervisor", keys=KEYS):
        trusted = TransportConfig(cell=CELL, mode="client", listen=(),
                                  connect=(f"tls/127.0.0.1:{port}",),
                                  tls=TlsFiles(root_ca=certs / "ca.pem"))
        with Node(trusted, "safety", keys=KEYS) as a, Node(trusted, "controller", keys=KEYS) as b:
            sub = b.subscriber(Topic.HITBOXES)
            pub = a.publisher(Topic.HITBOXES)
            assert pub.wait_matched(DEADLINE_S)
            pub.publish(hitboxes(3.0))
            assert sub.recv(DEADLINE_S) == hitboxes(3.0)
        untrusting = TransportConfig(cell=CELL, mode="client", listen=(),
                                     connect=(f"tls/127.0.0.1:{port}",),
                                     tls=TlsFiles(root_ca=certs / "other-ca.pem"))
        with pytest.raises(TransportError, match="could not open its zenoh session"):
            Node(untrusting, "recorder", keys=KEYS)


# --- configuration (pure) -------------------------------------------------------------------

def test_default_config_is_loopback_only() -> None:
    d = TransportConfig().to_dict()
    assert d["mode"] == "peer"
    assert d["scouting"]["multicast"]["enabled"] is False
    assert d["listen"]["endpoints"] == ["tcp/127.0.0.1:0"]
    hub = loopback_hub(7447).to_dict()
    assert hub["listen"]["endpoints"] == ["tcp/127.0.0.1:7447"]
    loopback_hub(7447).to_zenoh()  # zenoh accepts it


def test_access_rules_grant_publishing_by_role() -> None:
    policy = AccessPolicy({NodeRole.PERCEPTION: ("p1",), NodeRole.CONTROLLER: ("c1",),
                           NodeRole.SIMULATION: ("s1",), NodeRole.SAFETY: ("f1",)})
    acl = policy.rules("cell1")
    assert acl["default_permission"] == "deny"
    rules = {r["id"]: r for r in acl["rules"]}
    subjects = {s["id"]: s["usernames"] for s in acl["subjects"]}

    def granted(rule: str) -> set[str]:
        return {u for p in acl["policies"] if rule in p["rules"] and p["id"] != "everyone"
                for s in p["subjects"] for u in subjects[s]}

    assert rules["publish_hitboxes"]["key_exprs"] == ["hri/cell1/safety/hitboxes"]
    assert granted("publish_skeletons") == {"p1"}
    assert granted("publish_hitboxes") == {"f1"}  # not perception: it would skip safety
    assert granted("publish_safety_map") == {"f1"}
    assert granted("publish_command") == {"c1"}
    assert granted("publish_arm_state") == {"s1"}
    # A node's heartbeat and liveliness token: that node only.
    assert rules["heartbeat_perception"]["key_exprs"] == ["hri/cell1/heartbeat/perception"]
    assert granted("heartbeat_perception") == {"p1"}
    assert rules["token_perception"]["key_exprs"] == ["hri/cell1/health/perception"]
    assert rules["token_perception"]["messages"] == ["liveliness_token"]
    assert granted("token_perception") == {"p1"}
    everyone = next(p for p in acl["policies"] if p["id"] == "everyone")
    assert not any("ingress" in rules[r]["flows"]
                   and {"put", "liveliness_token"} & set(rules[r]["messages"])
                   for r in everyone["rules"])


# --- off loopback: TLS and authentication or nothing ----------------------------------------

@pytest.mark.parametrize(("table", "text"), [
    ({"listen": ["tcp/0.0.0.0:7447"]},
     "[transport].listen has 'tcp/0.0.0.0:7447', off loopback and unencrypted"),
    ({"mode": "client", "listen": [], "connect": ["tcp/10.0.0.2:7447"]},
     "[transport].connect has 'tcp/10.0.0.2:7447', off loopback and unencrypted"),
    ({"listen": ["udp/192.168.1.5:7447"]}, "off loopback and unencrypted"),
    ({"listen": ["tls/0.0.0.0:7447"], "tls": {"root_ca": "ca.pem", "certificate": "c.pem",
                                               "private_key": "k.pem"}},
     "a 'peer' does not authenticate its clients"),
    ({"connect": ["tls/cell-router.lan:7447"], "tls": {"root_ca": "ca.pem"}},
     "a 'peer' does not authenticate its links"),
])
def test_off_loopback_needs_tls_and_authentication(table: dict[str, object], text: str) -> None:
    with pytest.raises(ConfigError) as err:
        from_table(table, env={})
    assert text in str(err.value)
    assert "accepted:" in str(err.value)


def test_off_loopback_accepted_forms(tmp_path: Path) -> None:
    tls = {"root_ca": "ca.pem", "certificate": "c.pem", "private_key": "k.pem"}
    router = from_table({"mode": "router", "listen": ["tls/0.0.0.0:7447", "tcp/127.0.0.1:7447"],
                         "tls": tls}, base_dir=tmp_path, env={})
    # ... but the router must have its users to check before it opens.
    with pytest.raises(ConfigError, match="off loopback, but no users to check"):
        node_config(router, KEYS, "supervisor")
    node_config(replace(router, dictionary_file=tmp_path / "users.txt"), KEYS, "supervisor")
    clientcfg = from_table({"mode": "client", "listen": [], "connect": ["tls/10.0.0.2:7447"],
                            "tls": {"root_ca": "ca.pem"}}, base_dir=tmp_path, env={})
    assert node_config(clientcfg, KEYS, "perception").credentials == KEYS.zenoh_credentials(
        NodeRole.PERCEPTION)
    mutual = from_table({"listen": ["tls/0.0.0.0:7447"], "tls": {**tls, "mutual": True}},
                        base_dir=tmp_path, env={})
    node_config(mutual, KEYS, "perception")  # mutual TLS authenticates peers
    for e in ("tcp/127.0.0.1:7447", "tcp/localhost:7447", "tcp/[::1]:7447", "tcp/127.0.0.9:1"):
        assert is_loopback(e), e
    for e in ("tcp/0.0.0.0:7447", "tcp/10.0.0.2:7447", "tcp/127.example.com:1", "tcp/[::]:1"):
        assert not is_loopback(e), e


def test_from_table_builds_a_cell_client(tmp_path: Path) -> None:
    table = {
        "cell": "cell7", "mode": "client", "connect": ["tls/10.0.0.2:7447"], "listen": [],
        "lease_s": 2.0,
        "auth": {"user": "perception", "password_env": "HRI_PW"},
        "tls": {"root_ca": "certs/ca.pem"},
    }
    cfg = from_table(table, base_dir=tmp_path, env={"HRI_PW": "secret"})
    assert cfg.credentials == Credentials("perception", "secret")
    assert cfg.tls is not None and cfg.tls.root_ca == tmp_path / "certs/ca.pem"
    d = cfg.to_dict()
    assert d["transport"]["link"]["tx"]["lease"] == 2000
    assert d["transport"]["auth"]["usrpwd"] == {"user": "perception", "password": "secret"}
    assert "secret" not in repr(cfg)


@pytest.mark.parametrize(("table", "text"), [
    ({"mode": "daemon"}, "mode 'daemon' is unknown; accepted: 'peer', 'client', 'router'"),
    ({"colour": 1}, "[transport] has unknown keys ['colour']"),
    ({"connect": ["tcp/127.0.0.1"]}, "endpoint 'tcp/127.0.0.1' is invalid"),
    ({"mode": "client", "connect": []}, "mode 'client' needs at least one connect endpoint"),
    ({"connect": ["tls/127.0.0.1:7447"]}, "tls/ endpoints need a [tls] section"),
    ({"auth": {"user": "x", "password_env": "NOPE"}}, "names 'NOPE', which is not set"),
    ({"auth": {"password": "x"}}, "a password needs a user"),
    ({"access": {"perception": ["p"]}}, "access rules are enforced by the cell router"),
    ({"mode": "router", "access": {"pilot": ["p"]}}, "unknown role 'pilot'"),
    ({"mode": "router", "access": {"perception": ["p"]}}, "access rules need authenticated"),
    ({"tls": {"certificate": "c.pem"}}, "[transport].tls needs root_ca"),
    ({"cell": "Cell 1"}, "cell name 'Cell 1' is invalid"),
    ({"gossip": "yes"}, "[transport].gossip must be true or false"),
])
def test_from_table_explains_wrong_fields(table: dict[str, object], text: str) -> None:
    with pytest.raises(ConfigError) as err:
        from_table(table, env={})
    assert text in str(err.value)


# --- the arm state's one sender: the simulation, or the ROS 2 bridge ------------------------

def test_a_ros_arm_cell_takes_the_arm_state_from_the_bridge_only() -> None:
    from hri.pipeline.config import from_mapping

    joints = [f"panda_joint{i}" for i in range(1, 8)]
    cfg = from_mapping({"ros2": {"arm_state": True, "joint_names": joints},
                        "supervisor": {"nodes": ["perception", "safety", "controller"]}})
    assert cfg.transport.arm_state_sender is NodeRole.ROS2
    assert from_mapping({}).transport.arm_state_sender is NodeRole.SIMULATION
    key = "hri/c1/arm/state"
    assert sender_role(Topic.ARM_STATE, key, cfg.transport.senders()) is NodeRole.ROS2
    assert sender_role(Topic.ARM_STATE, key) is NodeRole.SIMULATION
    acl = AccessPolicy({r: (r.value,) for r in NodeRole}).rules("c1", cfg.transport.senders())
    granted = {u for p in acl["policies"] if "publish_arm_state" in p["rules"]
               for s in p["subjects"] for u in
               next(x["usernames"] for x in acl["subjects"] if x["id"] == s)}
    assert granted == {"ros2"}
    with pytest.raises(ConfigError, match="arm_state_sender is 'perception'; accepted: "
                       "'simulation', 'ros2'"):
        TransportConfig(arm_state_sender=NodeRole.PERCEPTION)


def test_the_simulations_arm_state_is_refused_where_the_bridge_is_the_arm() -> None:
    from hri.core.messages import ArmState
    from hri.pipeline.replay import Cell

    with Cell.loopback("rosarm", names=("simulation", "ros2", "controller"),
                       arm_state_sender=NodeRole.ROS2) as cell:
        n = cell.nodes
        with pytest.raises(ConfigError, match="may not publish ARM_STATE"):
            n["simulation"].publisher(Topic.ARM_STATE)
        sub = n["controller"].subscriber(Topic.ARM_STATE)
        bridge = n["ros2"].publisher(Topic.ARM_STATE)
        assert bridge.wait_matched(DEADLINE_S)
        key = n["simulation"].key(Topic.ARM_STATE)
        state = ArmState(stamp_s=1.0, q=np.zeros(7), qd=np.zeros(7))
        n["simulation"].session.put(key, n["simulation"].signer.for_key(key).seal(
            encode(state, source=5, seq=0)))
        bridge.publish(state)
        got = sub.recv(DEADLINE_S)
        assert got is not None and sub.wait_handled(2, DEADLINE_S)
        assert sub.stats().rejected == {"wrong_sender": 1} and sub.stats().accepted == 1
