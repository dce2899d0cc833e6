"""`hri recording make`: a recording folder from synchronised videos and a calibration file."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add `hri recording` with its `make` subcommand."""
    parser = subparsers.add_parser("recording", help="make a recording folder from own videos")
    inner = parser.add_subparsers(dest="what", metavar="WHAT", required=True)
    mk = inner.add_parser(
        "make", help="recording folder from synchronised videos + a calibration file",
        description="Check the videos (they open, one frame rate, one frame count) and the "
        "calibration (a camera of the same name and image size for every video), then write "
        "OUT/recording.json, OUT/calibration.toml (Pose2Sim format) and OUT/videos/, ready for "
        "`hri replay OUT` and `hri eval perception --recording OUT`. Calibration formats: "
        "Pose2Sim .toml, Qualisys .qca.txt, OpenCV stereo .yml/.yaml/.xml, stereodemo .json.")
    mk.add_argument("--videos", nargs="+", required=True, metavar="[VIEW=]VIDEO",
                    help="one video per camera; the view is the file name's stem (cam01.mp4 "
                    "→ cam01) unless given as VIEW=PATH; it must name a calibration camera")
    mk.add_argument("--calibration", type=Path, required=True, metavar="FILE",
                    help="calibration of the same cameras")
    mk.add_argument("--out", type=Path, required=True, metavar="DIR",
                    help="new (or empty) recording folder")
    mk.add_argument("--name", default=None, help="recording name (default: the folder's)")
    mk.add_argument("--licence", default="unknown (the user's own)",
                    help="licence of the videos, stored in recording.json")
    mk.add_argument("--fps", type=float, default=None,
                    help="frame rate, for videos whose container states none")
    mk.add_argument("--frame-count", type=int, default=None, metavar="N",
                    help="keep the first N frames of every view (videos of unequal length)")
    mk.add_argument("--rescale-calibration", action="store_true",
                    help="the calibration was made at another resolution: scale its "
                    "intrinsics to each video's size instead of refusing")
    mk.add_argument("--link", action="store_true",
                    help="symlink the videos instead of copying them")
    mk.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Make the folder and print what it holds."""
    from perception.recording_make import make_recording, parse_video_args

    rec = make_recording(parse_video_args(args.videos), args.calibration, args.out,
                         name=args.name, licence=args.licence, fps=args.fps,
                         frame_count=args.frame_count,
                         rescale_calibration=args.rescale_calibration, link=args.link)
    info = rec.info
    sizes = ", ".join(f"{v} {w}x{h}" for v, (w, h) in rec.sizes.items())
    print(f"recording {info.name!r} in {args.out}: {len(info.views)} views ({sizes}), "
          f"{info.frame_count} frames at {info.fps:g} fps, calibration {rec.rig.source}")
    print("no reference skeleton: replays place the robot beside the people perceived and "
          "judge no violations (see `hri replay --help`)")
    return 0
