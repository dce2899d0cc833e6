"""The daemon as the cell's router: each node its own credentials, each role its own topics."""

from __future__ import annotations

import threading
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from hri.core.errors import ConfigError
from hri.core.messages import SpeedCommand
from hri.pipeline.config import load_cell_config
from hri.pipeline.live import cell_keys, node_transport
from hri.pipeline.supervisor import Supervisor
from hri.transport.config import (
    Credentials,
    NodeRole,
    TlsFiles,
    TransportConfig,
    free_port,
)
from hri.transport.keyfiles import DICTIONARY_NAME, key_dir
from hri.transport.keys import Topic
from hri.transport.session import Node

REPO = Path(__file__).resolve().parents[1]
BALANCING = REPO / "datasets" / "pose2sim_balancing"
needs_balancing = pytest.mark.skipif(
    not (BALANCING / "videos" / "cam04.mp4").is_file(),
    reason="run `python datasets/build.py` (tools/setup.sh does) to build the videos")


def _router_cell(tmp: Path, port: int) -> Path:
    path = tmp / "cell.toml"
    path.write_text(f"""
[transport]
cell = "router-test"
mode = "router"
listen = ["tcp/127.0.0.1:{port}"]
key_dir = "{tmp / 'keys'}"
[source]
path = "{BALANCING}"
[perception]
detector = "keypoints2d"
views = ["cam01", "cam03"]
""")
    return path


def test_nodes_of_a_router_daemon_are_its_clients_with_their_own_credentials(
        tmp_path: Path) -> None:
    cfg = load_cell_config(_router_cell(tmp_path, 7447))
    t = node_transport(cfg, "safety")
    assert (t.mode, t.connect, t.listen) == ("client", ("tcp/127.0.0.1:7447",), ())
    assert t.credentials is None and t.access is None  # the node presents its own (Node)
    # a cell's shared [transport.auth] user is never what a node presents to the routers
    remote = TransportConfig(cell="c", mode="client", listen=(),
                             connect=("tls/10.0.0.2:7447",), tls=TlsFiles(tmp_path / "ca.pem"),
                             credentials=Credentials("shared", "pw"))
    assert node_transport(replace(cfg, transport=remote), "safety").credentials is None


def test_a_daemon_needs_a_loopback_endpoint_for_its_own_nodes(tmp_path: Path) -> None:
    cfg = load_cell_config(_router_cell(tmp_path, 7447))
    exposed = TransportConfig(
        cell="router-test", mode="router", listen=("tls/0.0.0.0:7447",),
        tls=TlsFiles(root_ca=tmp_path / "ca.pem", certificate=tmp_path / "c.pem",
                     private_key=tmp_path / "k.pem"), key_dir=tmp_path / "k")
    with pytest.raises(ConfigError, match="nodes need a loopback endpoint of the hub; accepted: "
                       "add one such as 'tcp/127.0.0.1:7447'"):
        Supervisor(cfg, None).open_hub(exposed)


@needs_balancing
def test_a_router_daemon_carries_signed_commands_to_an_authenticated_observer(
        tmp_path: Path) -> None:
    port = free_port()
    path = _router_cell(tmp_path, port)
    cfg = load_cell_config(path)
    sup = Supervisor(cfg, path, nodes=("controller", "simulation"))
    sup.open_hub(cfg.transport)  # makes the keys and the router's dictionary
    dictionary = key_dir(cfg.transport) / DICTIONARY_NAME
    assert dictionary.stat().st_mode & 0o077 == 0
    keys = cell_keys(cfg)
    assert dictionary.read_text() == keys.dictionary()
    stop = threading.Event()
    got: list[SpeedCommand] = []
    runner = threading.Thread(target=sup.run, args=(stop,), daemon=True)
    try:
        with Node(node_transport(cfg, "recorder"), "recorder", keys=keys) as obs:
            assert obs.config.credentials == keys.zenoh_credentials(NodeRole.RECORDER)
            sub = obs.subscriber(Topic.COMMAND, callback=got.append)
            sup.start()
            runner.start()
            deadline = time.monotonic() + 60.0
            while len(got) < 5 and time.monotonic() < deadline:
                time.sleep(0.05)
            assert len(got) >= 5, "no command came through the router"
            # no perception in this cell: the controller brakes, and says so, signed
            assert all(c.brake and c.time_scale == 0.0 for c in got)
            assert sub.stats().rejected == {}
            assert np.all(np.asarray(got[-1].link_speed) == 0.0)
    finally:
        stop.set()
        if runner.is_alive():
            runner.join(30.0)
        else:
            sup.shutdown()


@needs_balancing
def test_hri_run_check_refuses_keys_inside_the_repository(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from hri.cli.main import main

    path = tmp_path / "cell.toml"
    path.write_text(f"""
[transport]
cell = "check-keys"
key_dir = "{REPO / 'configs' / 'keys'}"
[source]
path = "{BALANCING}"
""")
    assert main(["run", "--config", str(path), "--check"]) == 2
    err = capsys.readouterr().err
    assert "[transport].key_dir" in err and "keys must never be committed" in err
    assert not (REPO / "configs" / "keys").exists()
