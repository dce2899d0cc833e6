"""A recording folder from a user's own synchronised videos and calibration file.

Everything a replay would refuse is refused here first, naming the video or camera: a video
that does not open, views whose frame rates or frame counts differ, a view without a camera
in the calibration, a calibration image size that is not the video's. The result is the
format of datasets/README.md (`recording.json`, `calibration.toml` in Pose2Sim's format,
`videos/<view>.<ext>`), read back with `open_recording` before it is reported.
"""

from __future__ import annotations

import json
import math
import re
import shutil
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from hri.core.errors import InputDataError, choices
from perception.calibration import Rig, load_calibration, save_pose2sim_toml
from perception.recording import Recording, open_recording

_FPS_TOL = 1e-3  # relative


@dataclass(frozen=True)
class VideoFacts:
    """What a video file says about itself (the container's own counts)."""

    view: str
    path: Path
    width: int
    height: int
    fps: float
    frame_count: int


def parse_video_args(items: Sequence[str]) -> dict[str, Path]:
    """Map view name → video from `VIEW=PATH` or `PATH` (the view is the file's stem)."""
    videos: dict[str, Path] = {}
    for item in items:
        view, sep, path = item.partition("=")
        p = Path(path) if sep else Path(item)
        name = view if sep else p.name.split(".")[0]
        if not re.fullmatch(r"[A-Za-z0-9_-]+", name):
            raise InputDataError(f"video {item!r} gives the view name {name!r}; accepted: "
                                 "VIEW=PATH or a file named after its camera (e.g. "
                                 "cam01.mp4), names of letters, digits, '_' and '-'")
        if name in videos:
            raise InputDataError(f"view {name!r} is given twice ({videos[name]} and {p}); "
                                 "accepted: one video per view")
        videos[name] = p
    if not videos:
        raise InputDataError("no videos given; accepted: one video per camera")
    return videos


def video_facts(view: str, path: Path) -> VideoFacts:
    """Open one video and read its size, frame rate and frame count."""
    import cv2

    if not path.is_file():
        raise InputDataError(f"video {str(path)!r} for view {view!r} does not exist")
    cap = cv2.VideoCapture(str(path))
    try:
        if not cap.isOpened():
            raise InputDataError(f"cannot open video {str(path)!r} for view {view!r}; "
                                 "accepted: files OpenCV/FFmpeg decode, e.g. MP4/H.264")
        ok, frame = cap.read()
        if not ok or frame is None or frame.size == 0:
            raise InputDataError(f"video {str(path)!r} for view {view!r} has no decodable "
                                 "frame (truncated or corrupt)")
        fps = float(cap.get(cv2.CAP_PROP_FPS))
        count = int(cap.get(cv2.CAP_PROP_FRAME_COUNT))
    finally:
        cap.release()
    return VideoFacts(view, path, int(frame.shape[1]), int(frame.shape[0]), fps, count)


def check_videos(facts: Sequence[VideoFacts], fps: float | None,
                 frame_count: int | None) -> tuple[float, int]:
    """Return the common (fps, frame count); refuse views that disagree.

    fps: given by the user (videos without a rate in their container); frame_count: use the
    first N frames of every view (each must have at least N).
    """
    rates = {f.view: f.fps for f in facts}
    if fps is None:
        unknown = [v for v, r in rates.items() if not (math.isfinite(r) and r > 0)]
        if unknown:
            raise InputDataError(f"video(s) of {choices(unknown)} state no frame rate; pass "
                                 "--fps")
        lo, hi = min(rates.values()), max(rates.values())
        if hi - lo > _FPS_TOL * hi:
            listed = ", ".join(f"{v} {r:g}" for v, r in rates.items())
            raise InputDataError(f"the videos' frame rates differ ({listed} fps); accepted: "
                                 "synchronised videos of one rate")
        fps = hi
    if not (math.isfinite(fps) and fps > 0):
        raise InputDataError(f"fps = {fps}; accepted: a finite number > 0")
    counts = {f.view: f.frame_count for f in facts}
    listed = ", ".join(f"{v} {n}" for v, n in counts.items())
    if frame_count is None:
        if len(set(counts.values())) != 1:
            raise InputDataError(f"the videos' frame counts differ ({listed}); accepted: "
                                 "synchronised videos of equal length, or --frame-count N to "
                                 "keep the first N frames of each")
        frame_count = next(iter(counts.values()))
    short = [v for v, n in counts.items() if n < frame_count]
    if frame_count <= 0 or short:
        raise InputDataError(f"frame count {frame_count}, but the videos have {listed}; "
                             "accepted: 1 to the shortest video's count")
    return fps, frame_count


def match_calibration(rig: Rig, facts: Sequence[VideoFacts], *, rescale: bool) -> Rig:
    """Return the calibration's cameras for the views, in view order, checked against the videos.

    rescale: accept a calibration made at another resolution and scale its intrinsics to the
    video's size (`CameraModel.with_image_size`); otherwise a size difference is refused.
    """
    views = [f.view for f in facts]
    missing = [v for v in views if v not in rig.names]
    if missing:
        raise InputDataError(f"the calibration has no camera for view(s) {choices(missing)}; "
                             f"it has {choices(rig.names)} (name each video VIEW=PATH after "
                             "its camera)")
    selected = rig.select(views)
    if rescale:
        cams = tuple(c.with_image_size(f.width, f.height) for c, f in
                     zip(selected.cameras, facts, strict=True))
        selected = Rig(cams, selected.source)
    selected.check_views({f.view: (f.width, f.height) for f in facts})
    return selected


def make_recording(videos: Mapping[str, Path], calibration: Path, out: Path, *,
                   name: str | None = None, licence: str = "unknown (the user's own)",
                   fps: float | None = None, frame_count: int | None = None,
                   rescale_calibration: bool = False, link: bool = False,
                   source: Mapping[str, Any] | None = None) -> Recording:
    """Check the videos against each other and the calibration, then write the folder.

    out must not exist or be empty; link: symlink the videos instead of copying them;
    source: provenance for recording.json (default: the input paths).
    Returns the recording opened from the written folder.
    """
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise InputDataError(f"output folder {out} exists and is not empty; accepted: a new "
                             "or empty folder")
    facts = [video_facts(view, path) for view, path in videos.items()]
    fps, frame_count = check_videos(facts, fps, frame_count)
    rig = match_calibration(load_calibration(calibration), facts,
                            rescale=rescale_calibration)
    (out / "videos").mkdir(parents=True, exist_ok=True)
    written: dict[str, str] = {}
    for f in facts:
        target = out / "videos" / f"{f.view}{f.path.suffix}"
        if link:
            target.symlink_to(f.path.resolve())
        else:
            shutil.copyfile(f.path, target)
        written[f.view] = str(target.relative_to(out))
    save_pose2sim_toml(out / "calibration.toml", rig)
    meta: dict[str, Any] = {
        "name": name or out.resolve().name,
        "fps": fps,
        "frame_count": frame_count,
        "views": [f.view for f in facts],
        "layout": "one-video-per-view",
        "videos": written,
        "calibration": "calibration.toml",
        "licence": licence,
        "source": {
            "made_by": "hri recording make",
            "videos": {f.view: str(f.path.resolve()) for f in facts},
            "calibration": str(calibration.resolve()),
            "calibration_rescaled_to_video": rescale_calibration,
        } if source is None else {"made_by": "hri recording make", **source},
    }
    (out / "recording.json").write_text(json.dumps(meta, indent=2) + "\n")
    return open_recording(out)
