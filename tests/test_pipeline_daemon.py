"""The daemon: node processes under the supervisor; killing perception brakes the arm at once,
the supervisor restarts it and the arm resumes; stopping stops the arm first."""

from __future__ import annotations

import threading
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from hri.core.messages import ArmState, SpeedCommand
from hri.pipeline.config import CellConfig, load_cell_config
from hri.pipeline.live import cell_keys
from hri.pipeline.supervisor import STOP_ORDER, Supervisor
from hri.transport.config import free_port, loopback_peer
from hri.transport.health import HealthEvent, HealthWatcher
from hri.transport.keys import Topic
from hri.transport.session import Node

REPO = Path(__file__).resolve().parents[1]
BALANCING = REPO / "datasets" / "pose2sim_balancing"
needs_balancing = pytest.mark.skipif(
    not (BALANCING / "videos" / "cam04.mp4").is_file(),
    reason="run `python datasets/build.py` (tools/setup.sh does) to build the videos")


AGE_LIMIT_S = 1.0
"""The longest perception age a cell may trust: hitboxes left by a dead perception node would
brake the arm only this long after its last frame, 100 controller periods; the loss itself
brakes it within a few."""
PERIODS_AFTER_DEATH = 25
"""Moving commands allowed after the test's watcher saw perception go: the controller's own
watcher sees it independently, and two loaded cores may deschedule either process for a
while. A quarter of the stale-hitbox brake above, so a controller blind to the loss fails."""


def _cell(tmp: Path, port: int) -> tuple[CellConfig, Path]:
    path = tmp / "cell.toml"
    path.write_text(f"""
[transport]
cell = "daemon-test"
listen = ["tcp/127.0.0.1:{port}"]
[source]
path = "{BALANCING}"
[perception]
detector = "keypoints2d"
views = ["cam01", "cam03"]
[safety]
max_perception_age_s = {AGE_LIMIT_S}
[supervisor]
backoff_initial_s = 0.2
""")
    return load_cell_config(path), path


def _wait(pred: object, timeout_s: float) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if pred():  # type: ignore[operator]
            return True
        time.sleep(0.01)
    return False


def _next_departure(watcher: HealthWatcher, name: str, timeout_s: float) -> HealthEvent | None:
    """The next event saying ``name`` went (other nodes' events are skipped)."""
    deadline = time.monotonic() + timeout_s
    while (left := deadline - time.monotonic()) > 0:
        event = watcher.next_event(left)
        if event is not None and event.node == name and not event.alive:
            return event
    return None


@needs_balancing
def test_killed_perception_brakes_the_arm_and_is_restarted(tmp_path: Path) -> None:
    port = free_port()
    cfg, path = _cell(tmp_path, port)
    sup = Supervisor(cfg, path, nodes=("perception", "safety", "controller", "simulation"))
    sup.open_hub(cfg.transport)
    stop = threading.Event()
    commands: list[tuple[float, SpeedCommand]] = []
    states: list[tuple[float, ArmState]] = []
    # The supervisor made the cell's keys (under the suite's XDG_STATE_HOME); the observer
    # checks what it receives with them, as the nodes do.
    with Node(loopback_peer(port, cfg.transport.cell), "recorder", keys=cell_keys(cfg)) as obs:
        obs.subscriber(Topic.COMMAND, callback=lambda m: commands.append((time.monotonic(), m)))
        obs.subscriber(Topic.ARM_STATE, callback=lambda m: states.append((time.monotonic(), m)))
        # No heartbeat timeout: a loaded machine's late heartbeat thread must not count here,
        # only what the kill does (its link closes, its token goes).
        watcher = HealthWatcher(obs, timeout_s=None)
        sup.start()
        runner = threading.Thread(target=sup.run, args=(stop,), daemon=True)
        runner.start()
        try:
            def moving() -> bool:
                return any(not c.brake and c.time_scale > 0 for _, c in commands[-5:])

            assert _wait(moving, 60.0), "the arm never got a moving command"
            while watcher.next_event(0.0) is not None:  # forget the start-up events
                pass
            pid = sup.kill("perception")
            event = _next_departure(watcher, "perception", 30.0)
            assert event is not None, "the test's watcher never saw perception go"
            t_gone = event.t_s
            assert _wait(lambda: any(t > t_gone and c.brake for t, c in commands), 30.0)
            after = [c for t, c in commands if t > t_gone]
            # The controller brakes on its first cycle after its own watcher sees the loss
            # (latency is measured by `hri bench`, not asserted in tests).
            first_brake = next(i for i, c in enumerate(after) if c.brake)
            assert first_brake <= PERIODS_AFTER_DEATH, \
                f"{first_brake} moving commands after perception died"
            # the arm comes to rest (braking) while perception is away
            assert _wait(lambda: any(t > t_gone and float(np.max(np.abs(s.qd))) < 1e-6
                                     for t, s in states), 30.0)
            # restarted with backoff, and the arm is commanded to move again
            assert _wait(lambda: sup.children["perception"].pid not in (None, pid), 60.0)
            n0 = len(commands)
            assert _wait(lambda: any(not c.brake and c.time_scale > 0
                                     for _, c in commands[n0:]), 120.0)
        finally:
            stop.set()
            runner.join(30.0)
            watcher.close()
    assert sup.children["perception"].exits == 1
    assert all(c.proc is None for c in sup.children.values())


def test_stop_order_puts_the_arm_first() -> None:
    assert STOP_ORDER[0] == "simulation"


def test_restart_budget_and_backoff(tmp_path: Path) -> None:
    # A node that exits at once: backoff doubles up to the cap, then the budget is spent.
    cfg = CellConfig()
    cfg = replace(cfg, supervisor=replace(cfg.supervisor, backoff_initial_s=0.01,
                                          backoff_max_s=0.04, max_restarts=3, window_s=60.0))
    sup = Supervisor(cfg, None, nodes=("safety",), python="false")
    sup.children["safety"].argv = ["false"]
    sup.start()
    delays: list[float] = []
    deadline = time.monotonic() + 10.0
    while sup.failed is None and time.monotonic() < deadline:
        sup.poll()
        child = sup.children["safety"]
        if child.restart_at is not None and len(delays) < len(child.restarts):
            delays.append(child.backoff_s)
        time.sleep(0.005)
    sup.shutdown()
    assert delays == [0.01, 0.02, 0.04]
    assert sup.failed is not None
    assert "node 'safety' failed 4 times in a row" in sup.failed
    assert "Last run: exit status 1" in sup.failed
