"""`hri node NAME --config cell.toml`: run one pipeline node alone (the daemon starts these)."""

from __future__ import annotations

import argparse
from pathlib import Path

NODES = ("perception", "safety", "controller", "simulation", "recorder", "ros2")


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add `hri node`."""
    parser = subparsers.add_parser(
        "node", help="run one pipeline node (perception, safety, controller, simulation, "
        "recorder, ros2)",
        description="Run one node of the cell on the cell's clock until SIGINT/SIGTERM; it "
        "joins the cell through the daemon's hub (HRI_HUB, else [transport].listen) or the "
        "configured routers. Started alone (here or on another host) it takes the clock from "
        "the daemon's heartbeats (`hri run` must be running) and stops, exit status 1, if its "
        "clock parts from the cell's by more than [clock].max_offset_s. The simulation brakes "
        "the arm to rest before it exits; ros2 (the ROS 2 bridge, [ros2]) publishes a speed "
        "override of 0 before it exits.")
    parser.add_argument("name", choices=NODES)
    parser.add_argument("--config", type=Path, default=None, metavar="CELL.toml",
                        help="cell configuration (default: built-in defaults)")
    parser.add_argument("--rerun", type=Path, default=None, metavar="FILE",
                        help="recorder: write to FILE (default: spawn a viewer)")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run the node until a signal stops it."""
    import os
    import threading

    os.environ.setdefault("RERUN_ANALYTICS", "0")
    from hri.cli.args import RerunSinks
    from hri.pipeline.config import CellConfig, load_cell_config
    from hri.pipeline.live import run_node, setup_json_logging
    from hri.pipeline.supervisor import install_stop_handlers

    setup_json_logging()
    cfg = load_cell_config(args.config) if args.config is not None else CellConfig()
    stop = threading.Event()
    install_stop_handlers(stop)
    with RerunSinks(args, "hri-run", cfg.transport.cell) as sinks:
        if args.name == "recorder" and not sinks.wanted:
            sinks.spawn = sinks.wanted = True  # no file given: stream to a local viewer
        return run_node(args.name, cfg, stop, recorder=sinks.factory())
