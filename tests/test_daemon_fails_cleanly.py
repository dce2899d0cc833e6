"""The daemon fails cleanly (issue 16), on real processes: a node that fails at every start makes
`hri run` give up with one line; SIGINT stops `hri run --duration-s` at once; a node started
alone joins the cell's clock and the arm moves; `hri run --check` finds run-time failures."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from hri.cli.main import main
from hri.core.messages import SpeedCommand
from hri.pipeline.config import CellConfig, load_cell_config
from hri.pipeline.live import HUB_ENV, ORIGIN_ENV, PlayClock, cell_keys
from hri.pipeline.supervisor import Supervisor
from hri.transport.config import free_port, loopback_peer
from hri.transport.keys import Topic
from hri.transport.session import Node
from perception.recording import read_recording_info

REPO = Path(__file__).resolve().parents[1]
BALANCING = REPO / "datasets" / "pose2sim_balancing"
needs_balancing = pytest.mark.skipif(
    not (BALANCING / "videos" / "cam04.mp4").is_file(),
    reason="run `python datasets/build.py` (tools/setup.sh does) to build the videos")


def _write(tmp: Path, text: str) -> Path:
    path = tmp / "cell.toml"
    path.write_text(f'[source]\npath = "{BALANCING}"\n' + text)
    return path


def _env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in (ORIGIN_ENV, HUB_ENV)}
    env["PYTHONPATH"] = str(REPO) + os.pathsep + env.get("PYTHONPATH", "")
    env["RERUN_ANALYTICS"] = "0"
    return env


class _Lines:
    """Reads a process's stderr into a list on a thread (the test waits on what it logged)."""

    def __init__(self, proc: subprocess.Popen[str]) -> None:
        self.lines: list[str] = []
        self._cond = threading.Condition()
        assert proc.stderr is not None
        self._thread = threading.Thread(target=self._read, args=(proc.stderr,), daemon=True)
        self._thread.start()

    def _read(self, stream: object) -> None:
        for line in stream:  # type: ignore[attr-defined]
            with self._cond:
                self.lines.append(line.rstrip("\n"))
                self._cond.notify_all()

    def wait_for(self, text: str, count: int, timeout_s: float) -> bool:
        """Wait until ``count`` lines contain ``text``."""
        with self._cond:
            return self._cond.wait_for(
                lambda: sum(text in ln for ln in self.lines) >= count, timeout_s)

    def join(self) -> list[str]:
        self._thread.join(10.0)
        return self.lines


@needs_balancing
def test_a_node_failing_at_every_start_makes_hri_run_give_up_in_one_line(
        tmp_path: Path) -> None:
    # The cameras are gone: the perception node fails the same way at each start (the
    # preflight does not open devices), which the daemon used to restart forever, exiting 0.
    path = _write(tmp_path, f"""kind = "cameras"
devices = ["{tmp_path}/no-cam-1.mp4", "{tmp_path}/no-cam-2.mp4"]
views = ["cam01", "cam03"]
[perception]
detector = "keypoints2d"
[transport]
cell = "give-up"
listen = ["tcp/127.0.0.1:{free_port()}"]
[supervisor]
nodes = ["perception"]
backoff_initial_s = 0.05
backoff_max_s = 0.1
max_restarts = 2
window_s = 30.0
""")
    proc = subprocess.run([sys.executable, "-m", "hri", "run", "--config", str(path)],
                          capture_output=True, text=True, env=_env(), timeout=240, check=False)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    mine = [ln for ln in lines if ln.startswith("hri run:")]  # not the nodes' own stderr
    assert mine == [lines[-1]], mine  # ONE line, the last
    last = lines[-1]
    assert last.startswith("hri run: error: node 'perception' failed 3 times in a row, each "
                           "run shorter than [supervisor].window_s = 30 s (max_restarts 2); "
                           "giving up. Last run: exit status 2: ")
    assert "camera device" in last and "no-cam-1.mp4' could not be opened" in last
    spawns = [json.loads(ln) for ln in lines if '"event": "spawn"' in ln]
    assert len(spawns) == 3


@needs_balancing
def test_sigint_stops_hri_run_with_a_duration_at_once(tmp_path: Path) -> None:
    path = _write(tmp_path, f"""[transport]
cell = "sigint"
listen = ["tcp/127.0.0.1:{free_port()}"]
[supervisor]
nodes = ["safety", "simulation"]
stop_timeout_s = 20.0
""")
    proc = subprocess.Popen([sys.executable, "-m", "hri", "run", "--config", str(path),
                             "--duration-s", "600"], stderr=subprocess.PIPE, text=True,
                            env=_env())
    lines = _Lines(proc)
    try:
        assert lines.wait_for('"msg": "node started"', 2, 120.0), lines.lines[-20:]
        proc.send_signal(signal.SIGINT)
        # stop_timeout_s bounds the stop, generously: a node killed at it fails the test below,
        # and two loaded cores may take seconds to run a node's exit. The rest is the
        # interpreter's exit. The duration (600 s) it used to wait out is far beyond.
        rc = proc.wait(timeout=90.0)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    out = lines.join()
    assert rc == 0, out[-10:]
    assert any('"msg": "arm at rest"' in ln for ln in out)
    assert not any('"event": "kill"' in ln for ln in out)  # every node stopped by itself


@needs_balancing
def test_a_perception_node_started_alone_shares_the_cells_clock(tmp_path: Path) -> None:
    port = free_port()
    path = _write(tmp_path, f"""[transport]
cell = "lone-node"
listen = ["tcp/127.0.0.1:{port}"]
[perception]
detector = "keypoints2d"
views = ["cam01", "cam03"]
[supervisor]
nodes = ["safety", "controller", "simulation"]
""")
    cfg = load_cell_config(path)
    sup = Supervisor(cfg, path, nodes=cfg.supervisor.nodes)
    sup.open_hub(cfg.transport)
    start_s = read_recording_info(BALANCING).start_s
    clock = PlayClock(sup.origin, start_s)  # the daemon's play time
    stop = threading.Event()
    ages: list[float] = []

    def on_command(cmd: SpeedCommand) -> None:
        if not cmd.brake and cmd.time_scale > 0:
            ages.append(clock.now() - cmd.stamp_s)  # the lone node's camera stamp

    runner = threading.Thread(target=sup.run, args=(stop,), daemon=True)
    lone: subprocess.Popen[str] | None = None
    with Node(loopback_peer(port, cfg.transport.cell), "recorder", keys=cell_keys(cfg)) as obs:
        obs.subscriber(Topic.COMMAND, callback=on_command)
        sup.start()
        runner.start()
        try:
            # `hri node` as an operator starts it: no HRI_PLAY_ORIGIN, no HRI_HUB
            lone = subprocess.Popen([sys.executable, "-m", "hri", "node", "perception",
                                     "--config", str(path)], stderr=subprocess.PIPE,
                                    text=True, env=_env())
            lines = _Lines(lone)
            deadline = time.monotonic() + 90.0
            while len(ages) < 20 and time.monotonic() < deadline and lone.poll() is None:
                time.sleep(0.05)
        finally:
            if lone is not None and lone.poll() is None:
                lone.send_signal(signal.SIGTERM)
                lone.wait(30.0)
            stop.set()
            runner.join(30.0)
    out = lines.join()
    assert any('"msg": "joined the cell clock"' in ln for ln in out), out[-10:]
    assert not any("clock_fault" in ln for ln in out), out[-10:]
    assert len(ages) >= 20, "the arm stayed braked beside a perception node started alone"
    # the lone node's stamps are on the daemon's time base: they arrive a little after they
    # were taken, never from the future, and typically well within the perception age limit
    # (the controller itself judged every one of these commands' perception fresh; an age
    # taken here also holds this observer's own delivery delay, seconds on a saturated
    # machine, so the median is judged, not the largest)
    assert min(ages) >= 0.0
    assert float(np.median(ages)) <= cfg.safety.max_perception_age_s
    assert lone is not None and lone.returncode == 0


def test_check_finds_what_used_to_fail_only_at_run_time(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = _write(tmp_path, """[perception]
views = ["cam01", "cam07"]
""")
    assert main(["run", "--config", str(path), "--check"]) == 2
    err = capsys.readouterr().err
    assert "[perception].views: recording 'pose2sim_balancing' has no view(s) 'cam07'" in err

    path = _write(tmp_path, """[safety]
profile = "nowhere/profile.json"
[task]
kind = "waypoints"
waypoints = [[0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.8], [0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 3.5]]
""")
    assert main(["run", "--config", str(path), "--check"]) == 2
    err = capsys.readouterr().err
    assert "has 2 problems" in err
    assert "[task]: task waypoint 1 [0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 3.5] is outside the " \
           "joint limits of 'panda'" in err
    assert "[safety].profile: cannot read perception profile" in err
    assert "nowhere/profile.json" in err

    assert main(["run", "--config", str(REPO / "configs" / "cell.toml"), "--check"]) == 0
    assert ": valid; nodes perception, safety, controller, simulation" in capsys.readouterr().out


def test_the_default_policy_gives_up_on_a_node_that_fails_at_every_start() -> None:
    # [supervisor] defaults: backoff capped at 10 s, max_restarts 20, window 60 s. Counted
    # within the window, the restarts never reached 20 (at most ~8 fit in 60 s), so such a
    # node was restarted forever. A fake clock plays the backoffs at once.
    now = [0.0]
    sup = Supervisor(CellConfig(), None, nodes=("controller",), clock=lambda: now[0])
    sup.children["controller"].argv = [sys.executable, "-c",
                                       "import sys; sys.exit('boom: no arm here')"]
    sup.start()
    delays: list[float] = []
    try:
        while sup.failed is None and len(delays) < 100:
            child = sup.children["controller"]
            assert child.proc is not None
            child.proc.wait(30.0)
            now[0] += 1.0  # each run fails 1 s after its start
            sup.poll()
            if child.restart_at is not None:
                delays.append(child.backoff_s)
                now[0] = child.restart_at
                sup.poll()  # spawns it again
    finally:
        sup.shutdown()
    assert len(delays) == 20  # 20 restarts, then the 21st failure in a row gives up
    assert delays[:6] == [0.5, 1.0, 2.0, 4.0, 8.0, 10.0] and set(delays[5:]) == {10.0}
    assert sup.failed == ("node 'controller' failed 21 times in a row, each run shorter than "
                          "[supervisor].window_s = 60 s (max_restarts 20); giving up. Last "
                          "run: exit status 1: boom: no arm here")


def test_a_run_longer_than_the_window_resets_the_count() -> None:
    now = [0.0]
    cfg = CellConfig()
    cfg = replace(cfg, supervisor=replace(cfg.supervisor, max_restarts=1))
    sup = Supervisor(cfg, None, nodes=("safety",), clock=lambda: now[0])
    sup.children["safety"].argv = [sys.executable, "-c", "raise SystemExit(3)"]
    sup.start()
    try:
        for ran_s in (1.0, 61.0, 1.0, 61.0, 1.0):  # never two short runs in a row
            child = sup.children["safety"]
            assert child.proc is not None
            child.proc.wait(30.0)
            now[0] += ran_s
            sup.poll()
            assert sup.failed is None and child.restart_at is not None
            now[0] = child.restart_at
            sup.poll()
        child.proc.wait(30.0)  # type: ignore[union-attr]
        now[0] += 1.0
        sup.poll()  # the second short run in a row
    finally:
        sup.shutdown()
    assert sup.failed is not None and "failed 2 times in a row" in sup.failed
    assert "Last run: exit status 3: no error line on its stderr" in sup.failed


def test_the_last_error_line_of_a_childs_stderr() -> None:
    from hri.pipeline.supervisor import error_line

    assert error_line('{"t": 1.0, "level": "INFO", "msg": "node started"}') is None
    assert error_line('{"t": 1.0, "level": "WARNING", "msg": "refused frame"}') is None
    assert error_line('{"t": 1.0, "level": "ERROR", "msg": "clock off"}') == "clock off"
    traceback = ["Traceback (most recent call last):", '  File "x.py", line 1, in <module>',
                 "    boom()", "RuntimeError: boom"]
    assert [error_line(ln) for ln in traceback] == [None, None, None, "RuntimeError: boom"]
    assert error_line("hri node: error: no such view\n") == "hri node: error: no such view"
    assert error_line("   \n") is None
