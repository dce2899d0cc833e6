"""`hri demo`: the whole pipeline on the bundled recording; writes hri-demo.rrd and a summary."""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from hri.cli.args import RerunSinks, add_config_argument, add_rerun_arguments


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add `hri demo`."""
    parser = subparsers.add_parser(
        "demo", help="run the whole pipeline on the bundled Pose2Sim recording",
        description="Source, pose network, safety model, controller and MuJoCo arm over zenoh "
        "on loopback, on the bundled 4-camera recording (looped forwards/backwards), the Panda "
        "doing a planned pick-and-place cycle beside the person. Writes hri-demo.rrd and prints "
        "a summary.")
    parser.add_argument("--frames", type=int, default=None, metavar="N",
                        help="source frames to play (60 fps; default 3600 = 60 s)")
    parser.add_argument("--detector", choices=("people", "network", "keypoints2d"),
                        default="people",
                        help="people: the tracking stage (pose network + KCF + Kalman; "
                        "default); network: the pose network with a simple adapter; "
                        "keypoints2d: the recording's own OpenPose keypoints (fast)")
    parser.add_argument("--summary", type=Path, default=None, metavar="FILE.json",
                        help="also write the summary as JSON")
    parser.add_argument("--realtime", action="store_true", help="pace at the recorded speed")
    add_config_argument(parser)
    add_rerun_arguments(parser, Path("hri-demo.rrd"))
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run the demo."""
    os.environ.setdefault("RERUN_ANALYTICS", "0")
    from hri.pipeline.config import load_cell_config
    from hri.pipeline.demo import DEMO_FRAMES, run_demo

    cfg = load_cell_config(args.config) if args.config is not None else None
    frames = DEMO_FRAMES if args.frames is None else args.frames
    if frames < 1:
        from hri.core.errors import ConfigError

        raise ConfigError(f"--frames is {frames}; it must be >= 1")
    with RerunSinks(args, "hri-demo", "hri-demo") as sinks:
        summary = run_demo(frames=frames, sink=sinks.factory(), detector=args.detector, cfg=cfg,
                           realtime=args.realtime)
    print(summary.text())
    if sinks.file is not None:
        print(f"rerun recording       {sinks.file}  (open with: rerun {sinks.file})")
    if args.summary is not None:
        summary.write(args.summary)
    return 0
