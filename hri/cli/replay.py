"""`hri replay RECORDING`: offline replay through the same nodes; deterministic summary JSON."""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from hri.cli.args import RerunSinks, add_config_argument, add_rerun_arguments


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add `hri replay`."""
    parser = subparsers.add_parser(
        "replay", help="replay a recording through the pipeline (deterministic)",
        description="Replay a recording folder through perception, safety, controller and "
        "simulation over zenoh on loopback, as fast as possible (progress on stderr) or at "
        "the recorded speed. Play time comes from the recording's timestamps, so the summary "
        "(except its 'wallclock' section) is the same on every run.")
    parser.add_argument("recording", type=Path, help="recording folder (recording.json)")
    parser.add_argument("--summary", type=Path, default=None, metavar="FILE.json",
                        help="write the summary JSON")
    parser.add_argument("--realtime", action="store_true", help="pace at the recorded speed")
    parser.add_argument("--frames", type=int, default=None, metavar="N",
                        help="source frames to play (default: one pass, or the loop as "
                        "configured when N is given)")
    parser.add_argument("--detector", choices=("people", "network", "keypoints2d"), default=None,
                        help="override [perception].detector")
    parser.add_argument("--loop", choices=("none", "restart", "bounce"), default=None,
                        help="override [source].loop (default here: none)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_config_argument(parser)
    add_rerun_arguments(parser, None)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Replay and print the summary."""
    os.environ.setdefault("RERUN_ANALYTICS", "0")
    from dataclasses import replace

    from hri.core.errors import ConfigError
    from hri.pipeline.config import CellConfig, load_cell_config
    from hri.pipeline.replay import run_replay

    cfg = load_cell_config(args.config) if args.config is not None else CellConfig()
    cfg = cfg.with_source(args.recording)
    loop = args.loop if args.loop is not None else ("none" if args.frames is None
                                                    else cfg.source.loop)
    cfg = replace(cfg, source=replace(cfg.source, loop=loop))
    if args.detector is not None:
        cfg = replace(cfg, perception=replace(cfg.perception, detector=args.detector))
    if args.frames is not None and args.frames < 1:
        raise ConfigError(f"--frames is {args.frames}; it must be >= 1")
    with RerunSinks(args, "hri-replay", str(args.recording)) as sinks:
        summary = run_replay(cfg, max_frames=args.frames, realtime=args.realtime,
                             sink=sinks.factory(), progress=not args.no_progress)
    print(summary.text())
    if args.summary is not None:
        summary.write(args.summary)
    return 0
