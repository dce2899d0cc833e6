"""The daemon's process supervisor: one process per node, restarts with backoff, arm stopped first.

Each node runs as ``python -m hri node NAME --config cell.toml`` in its own session (a terminal's
Ctrl-C reaches only the supervisor, which then stops the children in order). A child that exits
is restarted according to ``[supervisor].restart`` after an exponential backoff (initial, ×2,
capped), reset once the child has run ``window_s``; more than ``max_restarts`` restarts within
``window_s`` stops the daemon. On stop the simulation/arm goes first (it brakes to rest before
exiting), then the controller, safety, perception and recorder; SIGKILL after
``stop_timeout_s``. Everything is logged as JSON lines (``live.JsonLines``).
"""

from __future__ import annotations

import contextlib
import logging
import os
import signal
import subprocess
import sys
import threading
import time
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from hri.core.errors import HriError
from hri.pipeline.config import CellConfig, NodeName
from hri.pipeline.live import HUB_ENV, ORIGIN_ENV
from hri.transport.config import TransportConfig
from hri.transport.session import Node

log = logging.getLogger("hri.pipeline.supervisor")

STOP_ORDER: tuple[NodeName, ...] = ("simulation", "controller", "safety", "perception",
                                    "recorder")
"""Stop the arm first: the simulation brakes to rest, then the rest may go."""


class SupervisorError(HriError):
    """A node kept failing beyond the restart budget, or could not be started."""


@dataclass
class Child:
    """One supervised node process and its restart bookkeeping."""

    name: NodeName
    argv: list[str]
    proc: subprocess.Popen[bytes] | None = None
    started_at: float = 0.0
    backoff_s: float = 0.0
    restart_at: float | None = None
    restarts: deque[float] = field(default_factory=deque)
    exits: int = 0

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

    # -- lifecycle -----------------------------------------------------------------------------
    def open_hub(self, transport: TransportConfig) -> None:
        """Listen as the cell's loopback hub (unless the cell uses routers)."""
        if transport.connect:
            return
        self._hub = Node(transport, "supervisor")
        self.env[HUB_ENV] = transport.listen[0]

    def start(self) -> None:
        """Start every node."""
        for child in self.children.values():
            self._spawn(child)

    def _spawn(self, child: Child) -> None:
        try:
            child.proc = subprocess.Popen(child.argv, env=self.env, start_new_session=True)
        except OSError as exc:
            raise SupervisorError(f"node {child.name!r} could not be started "
                                  f"({' '.join(child.argv)}): {exc}") from None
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
                child.exits += 1
                ran = now - child.started_at
                log.warning("exited", extra={"event": "exit", "node": child.name, "rc": rc,
                                             "ran_s": round(ran, 3)})
                if p.restart == "never" or (p.restart == "on-failure" and rc == 0):
                    child.proc = None
                    continue
                while child.restarts and now - child.restarts[0] > p.window_s:
                    child.restarts.popleft()
                if len(child.restarts) >= p.max_restarts:
                    self.failed = (f"node {child.name!r} exited {len(child.restarts) + 1} "
                                   f"times within {p.window_s} s (max_restarts "
                                   f"{p.max_restarts}); giving up")
                    log.error("giving up", extra={"event": "give_up", "node": child.name})
                    return
                child.backoff_s = (p.backoff_initial_s if ran >= p.window_s or not
                                   child.backoff_s else min(2 * child.backoff_s,
                                                            p.backoff_max_s))
                child.restart_at = now + child.backoff_s
                child.restarts.append(now)
                log.info("restart scheduled", extra={"event": "backoff", "node": child.name,
                                                     "delay_s": child.backoff_s})
            elif child.restart_at is not None and now >= child.restart_at:
                self._spawn(child)

    def run(self, stop: threading.Event, poll_s: float = 0.05) -> int:
        """Supervise until ``stop`` is set or the restart budget is spent; then stop all."""
        try:
            while not stop.is_set() and self.failed is None:
                self.poll()
                stop.wait(poll_s)
        finally:
            self.shutdown()
        if self.failed is not None:
            log.error(self.failed, extra={"event": "failed"})
            return 1
        return 0

    def kill(self, name: str, sig: int = signal.SIGKILL) -> int:
        """Send ``sig`` to a node (tests and tools); returns its pid."""
        child = self.children[name]  # type: ignore[index]
        pid = child.pid
        if pid is None:
            raise SupervisorError(f"node {name!r} is not running")
        os.kill(pid, sig)
        return pid

    def shutdown(self) -> None:
        """Stop the arm first, then every other node; SIGKILL what does not stop in time."""
        order = [n for n in STOP_ORDER if n in self.children]
        order += [n for n in self.children if n not in order]
        for name in order:
            child = self.children[name]
            child.restart_at = None
            proc = child.proc
            if proc is None or proc.poll() is not None:
                continue
            log.info("stopping", extra={"event": "stop", "node": name, "pid": proc.pid})
            proc.send_signal(signal.SIGTERM)
            try:
                proc.wait(self.policy.stop_timeout_s)
            except subprocess.TimeoutExpired:
                log.warning("killed", extra={"event": "kill", "node": name, "pid": proc.pid})
                proc.kill()
                proc.wait(5.0)
            child.proc = None
        if self._hub is not None:
            with contextlib.suppress(Exception):
                self._hub.close()
            self._hub = None


def install_stop_handlers(stop: threading.Event) -> None:
    """SIGINT and SIGTERM set ``stop`` (the supervisor then stops the arm first)."""
    def handler(signum: int, _frame: object) -> None:
        log.info("signal", extra={"event": "signal", "signal": signal.Signals(signum).name})
        stop.set()

    signal.signal(signal.SIGINT, handler)
    signal.signal(signal.SIGTERM, handler)
