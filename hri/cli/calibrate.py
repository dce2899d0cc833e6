"""`hri calibrate stereo`: calibrate a stereo pair from chessboard image pairs (OpenCV YAML out)."""

from __future__ import annotations

import argparse
import glob
import json
import re
from pathlib import Path

from hri.core.errors import ConfigError


def _board(text: str) -> tuple[int, int]:
    m = re.fullmatch(r"(\d+)x(\d+)", text.strip())
    if not m:
        raise argparse.ArgumentTypeError(f"board {text!r}; accepted: COLSxROWS inner corners, "
                                         "e.g. 9x6")
    return int(m.group(1)), int(m.group(2))


def register(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Add `hri calibrate` with its `stereo` subcommand."""
    parser = subparsers.add_parser("calibrate", help="calibrate cameras from chessboard images")
    inner = parser.add_subparsers(dest="what", metavar="WHAT", required=True)
    st = inner.add_parser(
        "stereo", help="stereo pair from chessboard image pairs",
        description="Find the chessboard in each left/right pair (sorted glob order), "
        "calibrate both cameras and their relative pose, print the reprojection error and "
        "write an OpenCV YAML stereo calibration (M1 D1 M2 D2 R T, rectification R1 R2 P1 P2 Q).")
    st.add_argument("--left", required=True, metavar="GLOB", help="left images, e.g. 'left*.jpg'")
    st.add_argument("--right", required=True, metavar="GLOB", help="right images")
    st.add_argument("--board", type=_board, default=(9, 6), metavar="COLSxROWS",
                    help="inner corners of the chessboard (default 9x6)")
    st.add_argument("--square", type=float, default=0.025, metavar="M",
                    help="side of one square [m] (default 0.025)")
    st.add_argument("--out", type=Path, default=None, metavar="FILE",
                    help="write the calibration (.yml/.yaml/.xml)")
    st.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Calibrate, report, write; returns 0."""
    import cv2

    from perception.calibration import calibrate_stereo, save_opencv_stereo

    left = sorted(glob.glob(args.left))
    right = sorted(glob.glob(args.right))
    if not left or not right:
        raise ConfigError(f"no images match --left {args.left!r} ({len(left)}) or --right "
                          f"{args.right!r} ({len(right)})")
    if args.out is not None and args.out.suffix.lower() not in (".yml", ".yaml", ".xml"):
        raise ConfigError(f"--out {str(args.out)!r}; accepted suffixes: .yml, .yaml, .xml")
    result = calibrate_stereo(left, right, board=args.board, square=args.square)
    cam_l, cam_r = result.rig.cameras
    R1, R2, P1, P2, Q, _, _ = cv2.stereoRectify(cam_l.K, cam_l.dist, cam_r.K, cam_r.dist,
                                                cam_l.image_size, cam_r.R, cam_r.t.reshape(3, 1),
                                                alpha=0)
    summary = {
        "rms_px": result.rms_px, "rms_left_px": result.rms_left_px,
        "rms_right_px": result.rms_right_px, "pairs_used": result.pairs_used,
        "pairs_total": result.pairs_total, "rejected": list(result.rejected),
        "baseline_m": float((cam_r.t ** 2).sum() ** 0.5),
        "image_size": list(cam_l.image_size),
        "fx_px": [float(cam_l.K[0, 0]), float(cam_r.K[0, 0])],
    }
    if args.out is not None:
        save_opencv_stereo(args.out, result.rig, extra={
            "R1": R1, "R2": R2, "P1": P1, "P2": P2, "Q": Q, "rms": result.rms_px})
        summary["out"] = str(args.out)
    print(json.dumps(summary, indent=2))
    return 0
