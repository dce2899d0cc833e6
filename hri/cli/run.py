"""`hri run --config cell.toml`: the live daemon: node processes, supervision, arm stopped first."""

from __future__ import annotations

import argparse
import logging
from pathlib import Path


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add `hri run`."""
    parser = subparsers.add_parser(
        "run", help="run the cell as a supervised daemon (one process per node)",
        description="Check the cell, start the nodes of [supervisor].nodes as processes on "
        "zenoh (a loopback hub on [transport].listen, or the configured routers) on the cell's "
        "clock, restart them with backoff when they exit, log JSON lines on stderr, and on "
        "SIGINT/SIGTERM stop the arm first. Gives up (exit status 2, one line naming the node "
        "and its last error) when a node fails [supervisor].max_restarts + 1 times in a row.")
    parser.add_argument("--config", type=Path, required=True, metavar="CELL.toml",
                        help="cell configuration (sample: configs/cell.toml)")
    parser.add_argument("--check", action="store_true",
                        help="only check the cell (configuration, recording views, task "
                        "waypoints, [safety].profile) and print what would run")
    parser.add_argument("--rerun", type=Path, default=None, metavar="FILE",
                        help="also run the recorder node, writing FILE")
    parser.add_argument("--duration-s", type=float, default=None, metavar="S",
                        help="stop after S seconds (CI cap)")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Validate, start and supervise."""
    import threading

    from hri.pipeline.config import load_cell_config
    from hri.pipeline.live import setup_json_logging
    from hri.pipeline.preflight import preflight
    from hri.pipeline.supervisor import Supervisor, SupervisorError, install_stop_handlers

    cfg = load_cell_config(args.config)
    nodes = list(cfg.supervisor.nodes)
    extra: dict[str, list[str]] = {}
    if args.rerun is not None:
        nodes.append("recorder")
        extra["recorder"] = ["--rerun", str(args.rerun)]
    checked = preflight(cfg)
    checked.raise_problems(str(args.config))
    if args.check:
        for warning in checked.warnings:
            print(f"warning: {warning}")
        if cfg.depth.enabled:
            print(f"depth: pair {cfg.depth.left}/{cfg.depth.right}, background "
                  f"{cfg.depth.background}; missing, late or invalid depth brakes")
        r = cfg.ros2
        ros2 = (f"; ROS 2 domain {r.domain_id} node {r.namespace.rstrip('/')}/{r.node_name} "
                f"connect {list(r.connect)}, arm state "
                f"{'from ' + r.joint_states_topic if r.arm_state else 'not taken'}"
                if "ros2" in nodes else "")
        print(f"{args.config}: valid; nodes {', '.join(nodes)}; source {cfg.source.kind} "
              f"{cfg.source.path if cfg.source.kind == 'recording' else cfg.source.devices}; "
              f"zenoh {cfg.transport.mode} listen {list(cfg.transport.listen)} connect "
              f"{list(cfg.transport.connect)}{ros2}")
        return 0
    setup_json_logging()
    for warning in checked.warnings:
        logging.getLogger("hri.run").warning("%s", warning)
    stop = threading.Event()
    install_stop_handlers(stop)
    sup = Supervisor(cfg, args.config.resolve(), nodes=nodes,
                     extra_args=extra)
    sup.open_hub(cfg.transport)
    timer = threading.Timer(args.duration_s, stop.set) if args.duration_s is not None else None
    try:
        sup.start()
        if timer is not None:
            timer.start()
        sup.run(stop)
    finally:
        sup.shutdown()  # (again: also when a node could not be started)
        if timer is not None:
            timer.cancel()  # a waiting timer thread would keep the process until the duration
    if sup.failed is not None:
        raise SupervisorError(sup.failed)
    return 0
