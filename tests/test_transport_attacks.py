"""The attacks of issue 16, made again by a process on the same machine, now failing.

Each test makes the attack as it was measured (real zenoh on 127.0.0.1) and checks that it no
longer changes what the arm does; a control run with a stolen key shows that the same frames
would have worked had the MAC not been checked, so each test can fail.

- forged empty hitbox sets at 100 Hz leave the controller's time scales unchanged;
- a frozen controller (SIGSTOP) plus forged speed commands (and its own captured ones,
  replayed) leave the arm at rest;
- a forged liveliness token does not hide perception's death from the controller.
"""

from __future__ import annotations

import os
import queue
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import zenoh

from control.arm.robots import get_robot
from control.safety.hitboxes import HitboxModel
from control.tasks.cycle import WaypointCycle
from hri.core.messages import ArmState, HitboxSet, RejectReason, Skeleton3D, SpeedCommand
from hri.pipeline.config import ControllerConfig, SafetyConfig, TaskConfig
from hri.pipeline.nodes.controller import ControllerNode, task_path
from hri.pipeline.nodes.safety import safety_params
from hri.pipeline.nodes.simulation import SimulationNode
from hri.pipeline.replay import Cell
from hri.transport.auth import CellKeys
from hri.transport.codec import encode
from hri.transport.config import free_port, loopback_hub, loopback_peer
from hri.transport.health import HealthWatcher
from hri.transport.keyfiles import load_or_create
from hri.transport.keys import Topic
from hri.transport.session import Node, TypedPublisher, undeclare

DEADLINE_S = 10.0
T = 0.01
Q0 = np.array([0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.8])


def _controller(robot: Any, cfg: SafetyConfig, node: Node, watch: tuple[str, ...]
                ) -> ControllerNode:
    """The deployed controller, its arm on the default waypoint sweep (from Q0)."""
    task = WaypointCycle.for_task(robot, TaskConfig(kind="waypoints"))
    return ControllerNode(robot, cfg, safety_params(cfg, ControllerConfig(period_s=T)), node,
                          path=task_path(robot, task.waypoints, ControllerConfig(period_s=T)),
                          watch=watch)


def person_near(stamp: float) -> HitboxSet:
    """A person 1.1 m from the Panda's base: the hri rule slows the arm, does not stop it."""
    kp = np.tile([1.1, 0.0, 1.0], (18, 1)) + np.random.default_rng(0).normal(0, 0.1, (18, 3))
    sk = Skeleton3D(track_id=1, stamp_s=stamp, frame_index=0, keypoints=kp,
                    covariance=np.tile(np.eye(3) * 1e-4, (18, 1, 1)),
                    velocity=np.zeros((18, 3)), confidence=np.ones(18),
                    valid=np.ones(18, dtype=bool))
    return HitboxModel().from_skeletons([sk], stamp).to_message()


def raw_session(port: int, cell: str) -> Any:
    """A zenoh session of a process that holds none of the cell's keys."""
    return zenoh.open(loopback_peer(port, cell).to_zenoh())


# --- 1. forged hitboxes ---------------------------------------------------------------------

Forge = Callable[[float, int], int]
"""Publish the forgeries of cycle k at play time t; return how many frames were sent."""
Forger = Callable[[Cell, list[Any]], Forge]
"""Set a forger up in the cell; what it opens goes into the list (closed after the run)."""


def _time_scales(forgers: list[Forger], cycles: int = 120,
                 cell_name: str = "attack-hb") -> tuple[list[float], dict[RejectReason, int]]:
    """Lock-step: each cycle the legitimate safety node (every 10th) and the forgers publish,
    the controller waits until every frame sent was handled, then decides."""
    with Cell.loopback(cell_name, names=("safety", "controller", "simulation",
                                         "perception")) as cell:
        n = cell.nodes
        robot = get_robot("panda")
        cfg = SafetyConfig()
        ctl = _controller(robot, cfg, n["controller"], watch=())
        boxes = n["safety"].publisher(Topic.HITBOXES)
        arm = n["simulation"].publisher(Topic.ARM_STATE)
        held: list[Any] = []
        setups = [f(cell, held) for f in forgers]
        assert boxes.wait_matched(DEADLINE_S) and arm.wait_matched(DEADLINE_S)
        sent = 0
        scales: list[float] = []
        try:
            for k in range(cycles):
                t = 1.0 + k * T
                if k % 10 == 0:
                    boxes.publish(person_near(t))
                    sent += 1
                for forge in setups:
                    sent += forge(t, k)
                arm.publish(ArmState(stamp_s=t, q=Q0, qd=np.zeros(7)))
                assert ctl.sync(sent, k + 1, DEADLINE_S), f"frames lost at cycle {k}"
                scales.append(float(ctl.step(t).command.time_scale))
            stats = ctl._sub_hb.stats() if ctl._sub_hb is not None else None  # noqa: SLF001
        finally:
            ctl.close()
            for h in held:
                h.close()
    assert stats is not None
    return scales, dict(stats.rejected)


def _forgers() -> list[Forger]:
    """Three attackers, each an empty set stamped "now" every cycle (100 Hz each)."""

    def unsigned(cell: Cell, held: list[Any]) -> Forge:
        s = raw_session(cell.port, cell.hub.cell)
        held.append(s)
        pub = s.declare_publisher(cell.hub.key(Topic.HITBOXES))
        _wait_matching(pub)

        def forge(t: float, k: int) -> int:
            pub.put(encode(HitboxSet(stamp_s=t, hitboxes=()), source=99, seq=k))
            return 1
        return forge

    def stranger(cell: Cell, held: list[Any]) -> Forge:
        # the right cell and role, its own keys: a well-formed trailer, a wrong MAC
        node = Node(loopback_peer(cell.port, cell.hub.cell), "safety",
                    keys=CellKeys.generate(cell.hub.cell))
        held.append(node)
        pub = node.publisher(Topic.HITBOXES)
        assert pub.wait_matched(DEADLINE_S)
        return lambda t, k: (pub.publish(HitboxSet(stamp_s=t, hitboxes=())), 1)[1]

    def insider(cell: Cell, held: list[Any]) -> Forge:
        # perception, with its real key, publishing hitboxes itself (skipping safety)
        node = cell.nodes["perception"]
        key = node.key(Topic.HITBOXES)
        seal = node.signer.for_key(key).seal
        raw = node.session.declare_publisher(key)

        def forge(t: float, k: int) -> int:
            raw.put(seal(encode(HitboxSet(stamp_s=t, hitboxes=()), source=98, seq=k)))
            return 1
        return forge

    return [unsigned, stranger, insider]


def _stolen(cell: Cell, held: list[Any]) -> Forge:
    """The control: the same forgery signed with the safety node's real key."""
    node = Node(loopback_peer(cell.port, cell.hub.cell), "safety", keys=cell.keys)
    held.append(node)
    pub: TypedPublisher[HitboxSet] = node.publisher(Topic.HITBOXES)
    assert pub.wait_matched(DEADLINE_S)
    return lambda t, k: (pub.publish(HitboxSet(stamp_s=t, hitboxes=())), 1)[1]


def _wait_matching(pub: Any) -> None:
    deadline = time.monotonic() + DEADLINE_S
    while not pub.matching_status.matching:
        assert time.monotonic() < deadline, "the forger's publisher matched no subscriber"
        time.sleep(0.01)


def test_forged_hitboxes_leave_the_time_scales_unchanged() -> None:
    baseline, none = _time_scales([])
    assert none == {}
    assert 0.0 < np.median(baseline) < 1.0  # the person slows the arm
    attacked, refused = _time_scales(_forgers())
    assert attacked == baseline  # cycle for cycle
    assert refused == {"unsigned": 120, "bad_mac": 120, "wrong_sender": 120}
    # Had the MAC not been checked, the forgery would have won (full speed beside the person).
    stolen, _ = _time_scales([_stolen])
    assert np.mean(np.array(stolen) == 1.0) > 0.8 > np.mean(np.array(baseline) == 1.0)


# --- 2. a frozen controller and forged commands ---------------------------------------------

CONTROLLER = """
import sys, time
from pathlib import Path
import numpy as np
from hri.core.messages import SpeedCommand
from hri.transport.config import loopback_peer
from hri.transport.keyfiles import load_or_create
from hri.transport.keys import Topic
from hri.transport.session import Node
keys = load_or_create(sys.argv[2], Path(sys.argv[3]))
node = Node(loopback_peer(int(sys.argv[1]), sys.argv[2]), "controller", keys=keys)
pub = node.publisher(Topic.COMMAND)
pub.wait_matched(10.0)
print("ready", flush=True)
while True:  # full speed, every period, until frozen
    pub.publish(SpeedCommand(stamp_s=time.monotonic(), time_scale=1.0, link_speed=np.ones(7)))
    time.sleep(0.01)
"""


def _start(code: str, *args: str) -> subprocess.Popen[str]:
    child = subprocess.Popen([sys.executable, "-c", code, *args], stdin=subprocess.PIPE,
                             stdout=subprocess.PIPE, text=True,
                             env={**os.environ, "RUST_LOG": "off"})
    lines: queue.Queue[str] = queue.Queue()
    assert child.stdout is not None
    out = child.stdout
    threading.Thread(target=lambda: lines.put(out.readline()), daemon=True).start()
    try:
        assert lines.get(timeout=60.0).strip() == "ready"
    except BaseException:
        child.kill()
        raise
    return child


@pytest.fixture()
def keyed_hub(tmp_path: Path) -> Iterator[tuple[int, str, Path, CellKeys]]:
    cell = "attack-cmd"
    keys = load_or_create(cell, tmp_path / "keys")
    port = free_port()
    with Node(loopback_hub(port, cell), "supervisor", keys=keys):
        yield port, cell, tmp_path / "keys", keys


def _run_arm(sim: SimulationNode, until: Callable[[], bool], max_s: float,
             during: list[float] | None = None) -> bool:
    """Step the arm on wall time (one period per T) until ``until()``; record max |qd|."""
    deadline = time.monotonic() + max_s
    while time.monotonic() < deadline:
        state = sim.step(time.monotonic())
        if during is not None:
            during.append(float(np.max(np.abs(state.qd))))
        if until():
            return True
        time.sleep(T)
    return False


def _command_forgers(port: int, cell: str, keys: CellKeys, stolen: bool, stop: threading.Event,
                     captured: list[bytes]) -> tuple[Callable[[], None], list[Any]]:
    """Forged full-speed commands at 500 Hz (unsigned, foreign key, the arm's own key, and the
    controller's own signed frames captured while it ran, replayed in order)."""
    held: list[Any] = []
    raw = raw_session(port, cell)
    held.append(raw)
    key = f"hri/{cell}/control/command"
    raw_pub = raw.declare_publisher(key)
    stranger = Node(loopback_peer(port, cell), "controller",
                    keys=keys if stolen else CellKeys.generate(cell))
    held.append(stranger)
    signed = stranger.publisher(Topic.COMMAND)
    sim_insider = Node(loopback_peer(port, cell), "simulation", keys=keys)
    held.append(sim_insider)
    insider_pub = sim_insider.session.declare_publisher(key)
    seal = sim_insider.signer.for_key(key).seal
    assert signed.wait_matched(DEADLINE_S)
    _wait_matching(raw_pub)
    go = SpeedCommand(stamp_s=1.0, time_scale=1.0, link_speed=np.ones(7))

    def forge() -> None:
        for i in range(1_000_000):
            if stop.is_set():
                return
            msg = SpeedCommand(stamp_s=time.monotonic(), time_scale=1.0, link_speed=np.ones(7))
            signed.publish(msg)
            if not stolen:
                raw_pub.put(encode(go, source=77, seq=i))
                insider_pub.put(seal(encode(go, source=78, seq=i)))
                raw_pub.put(captured[i % len(captured)])
            time.sleep(0.002)
    return forge, held


def test_a_frozen_controller_and_forged_commands_leave_the_arm_at_rest(
        keyed_hub: tuple[int, str, Path, CellKeys]) -> None:
    port, cell, key_dir, keys = keyed_hub
    robot = get_robot("panda")
    cfg = ControllerConfig()
    task = WaypointCycle.for_task(robot, TaskConfig(kind="waypoints"))
    spy = raw_session(port, cell)  # anyone on the machine may listen to the commands
    captured: list[bytes] = []
    listening = spy.declare_subscriber(
        f"hri/{cell}/control/command",
        lambda s: captured.append(s.payload.to_bytes()) if len(captured) < 2000 else None)
    with Node(loopback_peer(port, cell), "simulation", keys=keys) as node:
        sim = SimulationNode(robot, cfg, task, node, keep_series=False)
        assert sim._sub is not None  # noqa: SLF001
        controller = _start(CONTROLLER, str(port), cell, str(key_dir))
        try:
            qd: list[float] = []
            assert _run_arm(sim, lambda: bool(qd) and qd[-1] > 0.1 and len(captured) >= 50,
                            30.0, qd), "the real controller never moved the arm"
            controller.send_signal(signal.SIGSTOP)  # frozen: its link stays, it sends nothing
            assert _run_arm(sim, lambda: bool(qd) and qd[-1] < 1e-6, 30.0, qd), \
                "the arm's watchdog did not bring it to rest"
            accepted = sim._sub.stats().accepted  # noqa: SLF001
            undeclare(listening)
            for stolen in (False, True):
                stop = threading.Event()
                forge, held = _command_forgers(port, cell, keys, stolen, stop, captured)
                thread = threading.Thread(target=forge, daemon=True)
                thread.start()
                during: list[float] = []
                t_end = time.monotonic() + 1.0
                _run_arm(sim, lambda: time.monotonic() > t_end, 5.0, during)  # noqa: B023
                stop.set()
                thread.join(DEADLINE_S)
                for h in held:
                    h.close()
                if not stolen:
                    assert max(during) == 0.0, "a forged command moved the arm"
                    stats = sim._sub.stats()  # noqa: SLF001
                    assert stats.accepted == accepted
                    assert min(stats.rejected.get(r, 0) for r in (
                        "unsigned", "bad_mac", "wrong_sender")) >= 100
                    # the captured real frames: each already seen from that publisher
                    assert stats.rejected.get("replayed", 0) + stats.rejected.get(
                        "out_of_order", 0) >= 100
                else:  # the control: with the controller's real key the forgery moves it
                    assert max(during) > 0.1
        finally:
            controller.send_signal(signal.SIGCONT)
            controller.kill()
            controller.wait(DEADLINE_S)
            sim.close()
            spy.close()


# --- 3. a forged liveliness token -----------------------------------------------------------

PERCEPTION = """
import sys
from pathlib import Path
from hri.transport.config import loopback_peer
from hri.transport.health import AliveToken
from hri.transport.keyfiles import load_or_create
from hri.transport.session import Node
keys = load_or_create(sys.argv[2], Path(sys.argv[3]))
node = Node(loopback_peer(int(sys.argv[1]), sys.argv[2]), "perception", keys=keys)
node.wait_for_peers(1, 10.0)
token = AliveToken(node)
print("ready", flush=True)
sys.stdin.read()  # alive until killed
"""


def test_a_forged_liveliness_token_does_not_hide_perceptions_death(
        keyed_hub: tuple[int, str, Path, CellKeys]) -> None:
    port, cell, key_dir, keys = keyed_hub
    robot = get_robot("panda")
    cfg = SafetyConfig()
    token_key = f"hri/{cell}/health/perception"
    with Node(loopback_peer(port, cell), "controller", keys=keys) as node:
        node.wait_for_peers(1, DEADLINE_S)
        # the deployed controller (its heartbeat timeout on), watching perception
        ctl = _controller(robot, cfg, node, watch=("perception",))
        watcher = HealthWatcher(node)  # the same evidence, to read why
        perception = _start(PERCEPTION, str(port), cell, str(key_dir))
        forger = raw_session(port, cell)
        token_events: list[str] = []
        try:
            assert ctl.wait_health("perception", True, DEADLINE_S)
            assert watcher.wait_until("perception", True, DEADLINE_S)
            forged = forger.liveliness().declare_token(token_key)
            # a watcher of tokens alone (what the controller trusted before)
            seen = threading.Event()

            def on_token(s: Any) -> None:
                token_events.append(str(s.kind))
                seen.set()
            # on the controller's own session, as the old token-only watcher was
            tokens = node.session.liveliness().declare_subscriber(token_key, on_token,
                                                                  history=True)
            assert seen.wait(DEADLINE_S)
            ctl.offer_arm_state(ArmState(stamp_s=1.0, q=Q0, qd=np.zeros(7)))
            ctl.offer_hitboxes(person_near(1.0))
            assert ctl.step(1.01).watchdog not in ("missing", "no_data")
            while watcher.next_event(0.0) is not None:
                pass
            perception.send_signal(signal.SIGKILL)
            assert ctl.wait_health("perception", False, DEADLINE_S)
            out = ctl.step(1.02)  # the next cycle brakes, the forged token notwithstanding
            assert out.watchdog == "missing" and out.command.brake
            event = watcher.next_event(DEADLINE_S)
            assert event is not None and not event.alive
            assert event.cause == "link_closed"  # seen at once, not after the timeout
            time.sleep(0.5)
            # The forgery is real: for a token watcher, perception never went.
            assert "SampleKind.DELETE" not in token_events
            undeclare(forged)
            undeclare(tokens)
        finally:
            perception.kill()
            perception.wait(DEADLINE_S)
            watcher.close()
            ctl.close()
            forger.close()
