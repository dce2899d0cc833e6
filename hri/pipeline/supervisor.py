"""The daemon's process supervisor: one process per node, restarts with backoff, arm stopped first.

Each node runs as ``python -m hri node NAME --config cell.toml`` in its own session (a terminal's
Ctrl-C reaches only the supervisor, which then stops the children in order). A child that exits
is restarted according to ``[supervisor].restart`` after an exponential backoff (initial, ×2,
capped). A run shorter than ``window_s`` is a failed run; once a node's runs failed
``max_restarts`` + 1 times in a row (a node that fails the same way at every start) the daemon
gives up with one line naming the node and the last error its stderr showed; a run of
``window_s`` or longer resets the count and the backoff. On stop the simulation/arm goes first
(it brakes to rest before exiting), then every other node at once; whatever has not exited
``stop_timeout_s`` after the stop began is killed. The supervisor also owns the cell's hub and
clock (`hri.pipeline.cellclock`). Everything is logged as JSON lines (``live.JsonLines``); the
children's stderr passes through the supervisor, which keeps each one's last error line.
"""

from __future__ import annotations

import contextlib
import json
import logging
import os
import signal
import subprocess
import sys
import threading
import time
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import IO

from hri.core.errors import ConfigError, HriError
from hri.pipeline.cellclock import CLOCK_NODE, ClockAnnouncer
from hri.pipeline.config import CellConfig, NodeName
from hri.pipeline.live import HUB_ENV, ORIGIN_ENV
from hri.transport.config import AccessPolicy, NodeRole, TransportConfig, is_loopback
from hri.transport.keyfiles import key_dir, load_or_create, write_dictionary
from hri.transport.session import Node

log = logging.getLogger("hri.pipeline.supervisor")

STOP_ORDER: tuple[NodeName, ...] = ("simulation", "ros2", "controller", "safety",
                                    "perception", "recorder")
"""Stop the arm first: the simulation brakes to rest (the ROS 2 bridge sends a speed override
of 0 to a real arm), then the rest may go."""


class SupervisorError(HriError):
    """A node kept failing beyond the restart budget, or could not be started."""


def error_line(line: str) -> str | None:
    """Return the error a child's stderr line reports, or None (INFO/WARNING, traceback frame).

    JSON log lines count at level ERROR or CRITICAL (their message); other text counts unless
    indented, so a traceback gives its last line (``ValueError: ...``) and the CLI its
    ``hri node: error: ...``.
    """
    text = line.strip()
    if not text or line[:1].isspace() or text.startswith("Traceback "):
        return None
    if text.startswith("{"):
        try:
            record = json.loads(text)
        except ValueError:
            return text
        if isinstance(record, dict) and "level" in record:
            if record["level"] not in ("ERROR", "CRITICAL"):
                return None
            return str(record.get("msg", text))
    return text


class StderrTap:
    """Copies a child's stderr to the daemon's (fd 2) and keeps its last error line."""

    def __init__(self, stream: IO[bytes], out_fd: int = 2) -> None:
        self.last_error: str | None = None
        self._stream = stream
        self._fd = out_fd
        self._thread = threading.Thread(target=self._run, name="stderr-tap", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        with self._stream:
            for raw in iter(self._stream.readline, b""):
                with contextlib.suppress(OSError):
                    os.write(self._fd, raw)
                err = error_line(raw.decode("utf-8", "replace"))
                if err is not None:
                    self.last_error = err

    def join(self, timeout_s: float) -> None:
        """Wait for the child's stderr to close (it has exited) up to ``timeout_s``."""
        self._thread.join(timeout_s)


@dataclass
class Child:
    """One supervised node process and its restart bookkeeping.

    failures: runs in a row shorter than ``window_s``; last_rc / last_error: how the last run
    ended (exit status, negative: the signal) and the last error line its stderr showed.
    """

    name: NodeName
    argv: list[str]
    proc: subprocess.Popen[bytes] | None = None
    started_at: float = 0.0
    backoff_s: float = 0.0
    restart_at: float | None = None
    restarts: deque[float] = field(default_factory=deque)
    exits: int = 0
    failures: int = 0
    last_rc: int | None = None
    last_error: str | None = None
    tap: StderrTap | None = None

    @property
    def pid(self) -> int | None:
        """Process id while running."""
        return self.proc.pid if self.proc is not None and self.proc.poll() is None else None


class Supervisor:
    """Starts, watches and stops the node processes of one cell (see module docstring).

    config_path: the ``cell.toml`` each node reads; python: the interpreter for the children;
    extra_args: per-node extra command-line arguments (e.g. the recorder's ``--rerun``);
    clock: monotonic seconds (injected for tests of the restart policy).
    """

    def __init__(self, cfg: CellConfig, config_path: Path | None, *,
                 nodes: Sequence[NodeName] | None = None, python: str = sys.executable,
                 extra_args: dict[str, list[str]] | None = None,
                 env: dict[str, str] | None = None,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.cfg = cfg
        self.policy = cfg.supervisor
        self._clock = clock
        self.origin = time.monotonic()
        base = [python, "-m", "hri", "node"]
        conf = ["--config", str(config_path)] if config_path is not None else []
        extra = extra_args or {}
        names = tuple(nodes) if nodes is not None else self.policy.nodes
        self.children = {n: Child(n, [*base, n, *conf, *extra.get(n, [])]) for n in names}
        self.env = dict(os.environ if env is None else env)
        self.env[ORIGIN_ENV] = repr(self.origin)
        self.env.setdefault("RERUN_ANALYTICS", "0")
        self.failed: str | None = None
        self._hub: Node | None = None
        self._announcer: ClockAnnouncer | None = None

    # -- lifecycle -----------------------------------------------------------------------------
    def cell_time(self) -> float:
        """Return the cell's clock [s]: monotonic time since the daemon's origin."""
        return time.monotonic() - self.origin

    def open_hub(self, transport: TransportConfig) -> None:
        """Make the cell's keys (first start), join the cell as its hub, publish its clock.

        Without routers the hub listens on loopback for this host's nodes; in mode ``router``
        it is the cell's router: its users are the nodes, each with the credentials of its own
        key (the dictionary is written next to the keys), and its access rules give each role
        its own topics (`AccessPolicy`), unless ``[transport]`` names both. With routers
        (``connect``) it joins them as their client, with its own credentials.
        """
        directory = key_dir(transport)
        keys = load_or_create(transport.cell, directory)
        if transport.connect:
            self._hub = Node(replace(transport, mode="client" if transport.mode == "router"
                                     else transport.mode, credentials=None,
                                     dictionary_file=None, access=None), CLOCK_NODE, keys=keys)
        else:
            local = [e for e in transport.listen if is_loopback(e)]
            if not local:
                raise ConfigError(f"[transport].listen is {list(transport.listen)}: the "
                                  "daemon's nodes need a loopback endpoint of the hub; "
                                  "accepted: add one such as 'tcp/127.0.0.1:7447'")
            if transport.mode == "router":
                transport = replace(
                    transport,
                    dictionary_file=(transport.dictionary_file
                                     or write_dictionary(keys, directory)),
                    access=transport.access or AccessPolicy({r: (r.value,) for r in NodeRole}))
            self._hub = Node(transport, CLOCK_NODE, keys=keys)
            self.env[HUB_ENV] = local[0]
        self._announcer = ClockAnnouncer(self._hub, self.cell_time)

    def start(self) -> None:
        """Start every node."""
        for child in self.children.values():
            self._spawn(child)

    def _spawn(self, child: Child) -> None:
        try:
            child.proc = subprocess.Popen(child.argv, env=self.env, start_new_session=True,
                                          stderr=subprocess.PIPE)
        except OSError as exc:
            raise SupervisorError(f"node {child.name!r} could not be started "
                                  f"({' '.join(child.argv)}): {exc}") from None
        assert child.proc.stderr is not None  # stderr=PIPE
        child.tap = StderrTap(child.proc.stderr)
        child.started_at = self._clock()
        child.restart_at = None
        log.info("spawned", extra={"event": "spawn", "node": child.name,
                                   "pid": child.proc.pid})

    def poll(self) -> None:
        """Notice exited children; restart those that are due (call every few 10 ms)."""
        now = self._clock()
        p = self.policy
        for child in self.children.values():
            if child.proc is not None and child.restart_at is None:
                rc = child.proc.poll()
                if rc is None:
                    continue
                self._exited(child, rc, now - child.started_at)
                if p.restart == "never" or (p.restart == "on-failure" and rc == 0):
                    child.proc = None
                    continue
                child.failures = child.failures + 1 if now - child.started_at < p.window_s \
                    else 0
                if child.failures > p.max_restarts:
                    self.failed = give_up_line(child, p.window_s, p.max_restarts)
                    log.error(self.failed, extra={"event": "give_up", "node": child.name})
                    return
                child.backoff_s = (min(2 * child.backoff_s, p.backoff_max_s)
                                   if child.failures > 1 else p.backoff_initial_s)
                child.restart_at = now + child.backoff_s
                child.restarts.append(now)
                log.info("restart scheduled", extra={"event": "backoff", "node": child.name,
                                                     "delay_s": child.backoff_s,
                                                     "failures": child.failures})
            elif child.restart_at is not None and now >= child.restart_at:
                self._spawn(child)

    def _exited(self, child: Child, rc: int, ran_s: float) -> None:
        child.exits += 1
        child.last_rc = rc
        if child.tap is not None:
            child.tap.join(1.0)  # its last lines may still be in the pipe
            child.last_error = child.tap.last_error
        log.warning("exited", extra={"event": "exit", "node": child.name, "rc": rc,
                                     "ran_s": round(ran_s, 3), "error": child.last_error})

    def run(self, stop: threading.Event, poll_s: float = 0.05) -> int:
        """Supervise until ``stop`` is set or a node spent its restarts; then stop all.

        Returns 0 after a stop, 1 when the daemon gave up (``failed`` says why).
        """
        try:
            while not stop.is_set() and self.failed is None:
                self.poll()
                stop.wait(poll_s)
        finally:
            self.shutdown()
        return 0 if self.failed is None else 1

    def kill(self, name: str, sig: int = signal.SIGKILL) -> int:
        """Send ``sig`` to a node (tests and tools); returns its pid."""
        child = self.children[name]  # type: ignore[index]
        pid = child.pid
        if pid is None:
            raise SupervisorError(f"node {name!r} is not running")
        os.kill(pid, sig)
        return pid

    def shutdown(self) -> None:
        """Stop the arm first, then every other node at once; kill what outlives the timeout.

        The whole stop takes at most ``stop_timeout_s`` (plus the kills): the simulation brakes
        to rest and exits, then the others get SIGTERM together.
        """
        deadline = time.monotonic() + self.policy.stop_timeout_s
        for child in self.children.values():
            child.restart_at = None
        arm = [self.children[n] for n in STOP_ORDER[:1] if n in self.children]
        rest = [c for c in self.children.values() if c not in arm]
        for group in (arm, rest):
            running = [c for c in group if c.proc is not None and c.proc.poll() is None]
            for child in running:
                assert child.proc is not None
                log.info("stopping", extra={"event": "stop", "node": child.name,
                                            "pid": child.proc.pid})
                child.proc.send_signal(signal.SIGTERM)
            for child in running:
                assert child.proc is not None
                try:
                    child.proc.wait(max(deadline - time.monotonic(), 0.0))
                except subprocess.TimeoutExpired:
                    log.warning("killed", extra={"event": "kill", "node": child.name,
                                                 "pid": child.proc.pid})
                    child.proc.kill()
                    child.proc.wait(5.0)
        for child in self.children.values():
            if child.tap is not None:
                child.tap.join(1.0)
            child.proc = None
        if self._announcer is not None:
            self._announcer.close()
            self._announcer = None
        if self._hub is not None:
            with contextlib.suppress(Exception):
                self._hub.close()
            self._hub = None


def give_up_line(child: Child, window_s: float, max_restarts: int) -> str:
    """Return the line the daemon ends with when ``child`` failed ``max_restarts`` + 1 times."""
    rc = child.last_rc
    if rc is not None and rc < 0:
        try:
            how = f"killed by {signal.Signals(-rc).name}"
        except ValueError:
            how = f"killed by signal {-rc}"
    else:
        how = f"exit status {rc}"
    error = child.last_error or "no error line on its stderr"
    return (f"node {child.name!r} failed {child.failures} times in a row, each run shorter "
            f"than [supervisor].window_s = {window_s:g} s (max_restarts {max_restarts}); "
            f"giving up. Last run: {how}: {error}")


def install_stop_handlers(stop: threading.Event) -> None:
    """SIGINT and SIGTERM set ``stop`` (the supervisor then stops the arm first)."""
    def handler(signum: int, _frame: object) -> None:
        log.info("signal", extra={"event": "signal", "signal": signal.Signals(signum).name})
        stop.set()

    signal.signal(signal.SIGINT, handler)
    signal.signal(signal.SIGTERM, handler)
