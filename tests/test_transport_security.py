"""Cell security: user/password authentication, access rules enforced by a router, and TLS."""

from __future__ import annotations

import shutil
import subprocess
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from hri.core.errors import ConfigError
from hri.core.messages import BodyRegion, Heartbeat, Hitbox, HitboxSet, SpeedCommand
from hri.transport.config import (
    AccessPolicy,
    Credentials,
    NodeRole,
    TlsFiles,
    TransportConfig,
    free_port,
    from_table,
    loopback_hub,
)
from hri.transport.health import AliveToken, HealthWatcher
from hri.transport.keys import Topic
from hri.transport.session import Node, TransportError

DEADLINE_S = 10.0
CELL = "seccell"
USERS = {"perception": "pw-perception", "controller": "pw-controller", "recorder": "pw-recorder",
         "simulation": "pw-simulation"}


def client(port: int, user: str, password: str, proto: str = "tcp",
           tls: TlsFiles | None = None) -> TransportConfig:
    return TransportConfig(cell=CELL, mode="client", listen=(),
                           connect=(f"{proto}/127.0.0.1:{port}",),
                           credentials=Credentials(user, password), tls=tls)


@pytest.fixture()
def router(tmp_path: Path) -> Iterator[int]:
    port = free_port()
    dictionary = tmp_path / "credentials.txt"
    dictionary.write_text("".join(f"{u}:{p}\n" for u, p in USERS.items()))
    config = TransportConfig(
        cell=CELL, mode="router", listen=(f"tcp/127.0.0.1:{port}",),
        credentials=Credentials("router", "pw-router"), dictionary_file=dictionary,
        access=AccessPolicy({NodeRole.PERCEPTION: ("perception",),
                             NodeRole.CONTROLLER: ("controller",),
                             NodeRole.RECORDER: ("recorder",),
                             NodeRole.SIMULATION: ("simulation",)}))
    with Node(config, "router"):
        yield port


def hitboxes(stamp_s: float) -> HitboxSet:
    return HitboxSet(stamp_s=stamp_s, hitboxes=(
        Hitbox(p0=[0, 0, 1], p1=[0, 0, 1.2], radius=0.1, region=BodyRegion.HEAD,
               speed_bound=1.6),))


def test_only_perception_publishes_safety_data_and_only_controller_commands(
        router: int) -> None:
    with Node(client(router, "controller", USERS["controller"]), "controller") as ctrl, \
            Node(client(router, "perception", USERS["perception"]), "perception") as perc, \
            Node(client(router, "recorder", USERS["recorder"]), "recorder") as other, \
            Node(client(router, "simulation", USERS["simulation"]), "simulation") as sim:
        boxes = ctrl.subscriber(Topic.HITBOXES)
        beats = ctrl.subscriber(Topic.HEARTBEAT)
        # A session delivers its own publications locally, so every subscriber here sits in
        # another client: what it gets has passed the router.
        commands = sim.subscriber(Topic.COMMAND)

        rogue_boxes = other.publisher(Topic.HITBOXES)
        rogue_cmd = other.publisher(Topic.COMMAND)
        perc_cmd = perc.publisher(Topic.COMMAND)
        rogue_beat = other.publisher(Topic.HEARTBEAT)
        for pub in (rogue_boxes, rogue_cmd, perc_cmd, rogue_beat):
            assert pub.wait_matched(DEADLINE_S)  # the router does tell them a subscriber exists
        stop = SpeedCommand(stamp_s=0.0, time_scale=0.0, link_speed=np.zeros(7), brake=False)
        for i in range(3):
            rogue_boxes.publish(hitboxes(100.0 + i))
            rogue_cmd.publish(stop)
            perc_cmd.publish(stop)
        # Sentinels, allowed for every user, sent after the refused frames on the same links:
        # once they arrive, the router has already handled (and dropped) everything before.
        rogue_beat.publish(Heartbeat(node="recorder", stamp_s=1.0))
        perc_beat = perc.publisher(Topic.HEARTBEAT)
        assert perc_beat.wait_matched(DEADLINE_S)
        perc_beat.publish(Heartbeat(node="perception", stamp_s=1.0))
        got_beats = {beats.recv(DEADLINE_S).node for _ in range(2)}  # type: ignore[union-attr]
        assert got_beats == {"recorder", "perception"}

        good_boxes = perc.publisher(Topic.HITBOXES)
        assert good_boxes.wait_matched(DEADLINE_S)
        good_boxes.publish(hitboxes(1.0))
        ctrl_cmd = ctrl.publisher(Topic.COMMAND)
        assert ctrl_cmd.wait_matched(DEADLINE_S)
        ctrl_cmd.publish(SpeedCommand(stamp_s=1.0, time_scale=0.5, link_speed=np.ones(7)))

        first_box = boxes.recv(DEADLINE_S)
        assert first_box is not None and first_box.stamp_s == 1.0
        first_cmd = commands.recv(DEADLINE_S)
        assert first_cmd is not None and first_cmd.time_scale == 0.5
        assert boxes.drain() == [] and commands.drain() == []
        # Nothing was refused by the subscribers themselves: the router never forwarded it.
        assert boxes.stats().received == 1 and commands.stats().received == 1

        with HealthWatcher(ctrl) as watcher, AliveToken(perc):
            assert watcher.wait_until("perception", True, DEADLINE_S)


@pytest.mark.parametrize(("user", "password"), [("perception", "wrong"), ("nobody", "x")])
def test_bad_credentials_are_refused(router: int, user: str, password: str) -> None:
    with pytest.raises(TransportError, match="could not open its zenoh session"):
        Node(client(router, user, password), "intruder")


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
    router = TransportConfig(
        cell=CELL, mode="router", listen=(f"tls/127.0.0.1:{port}",),
        tls=TlsFiles(root_ca=certs / "ca.pem", certificate=certs / "router.pem",
                     private_key=certs / "router.key"))
    with Node(router, "router"):
        trusted = TransportConfig(cell=CELL, mode="client", listen=(),
                                  connect=(f"tls/127.0.0.1:{port}",),
                                  tls=TlsFiles(root_ca=certs / "ca.pem"))
        with Node(trusted, "a") as a, Node(trusted, "b") as b:
            sub = b.subscriber(Topic.HITBOXES)
            pub = a.publisher(Topic.HITBOXES)
            assert pub.wait_matched(DEADLINE_S)
            pub.publish(hitboxes(3.0))
            assert sub.recv(DEADLINE_S) == hitboxes(3.0)
        untrusting = TransportConfig(cell=CELL, mode="client", listen=(),
                                     connect=(f"tls/127.0.0.1:{port}",),
                                     tls=TlsFiles(root_ca=certs / "other-ca.pem"))
        with pytest.raises(TransportError, match="could not open its zenoh session"):
            Node(untrusting, "c")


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
                           NodeRole.SIMULATION: ("s1",)})
    acl = policy.rules("cell1")
    assert acl["default_permission"] == "deny"
    rules = {r["id"]: r for r in acl["rules"]}
    subjects = {s["id"]: s["usernames"] for s in acl["subjects"]}

    def publishers(topic_rule: str) -> set[str]:
        return {u for p in acl["policies"] if topic_rule in p["rules"] and p["id"] != "everyone"
                for s in p["subjects"] for u in subjects[s]}

    assert rules["publish_hitboxes"]["key_exprs"] == ["hri/cell1/safety/hitboxes"]
    assert publishers("publish_hitboxes") == {"p1"}
    assert publishers("publish_safety_map") == {"p1"}
    assert publishers("publish_command") == {"c1"}
    assert publishers("publish_arm_state") == {"s1"}
    everyone = next(p for p in acl["policies"] if p["id"] == "everyone")
    assert not any("put" in rules[r]["messages"] and "ingress" in rules[r]["flows"]
                   and rules[r]["key_exprs"] != ["hri/cell1/heartbeat/*"]
                   for r in everyone["rules"])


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
