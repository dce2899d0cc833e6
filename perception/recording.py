"""Recorded rigs as a frame source: a folder of synchronised videos + calibration → `RigFrame`s.

Format (see datasets/README.md): `recording.json` (name, fps, frame_count, views, layout,
videos, calibration, licence, source), the calibration file, `videos/<view>.<ext>` (or an image
sequence `videos/<view>/%04d.png`, or one side-by-side video split into two views),
optional `reference/*.trc` and `keypoints2d/`.

Bad input is either refused when the recording is opened (`InputDataError` naming the
problem and what is accepted) or counted and skipped while frames are read
(`Recording.counters`); reading never raises in the middle of a run.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, get_args

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import InputDataError, choices
from perception.calibration import Rig, load_calibration

ImageArray = NDArray[np.uint8]
FloatArray = NDArray[np.float64]

Layout = Literal["one-video-per-view", "side-by-side"]
LAYOUTS: tuple[Layout, ...] = get_args(Layout)

OpenPoseModel = Literal["BODY_25", "BODY_25B", "COCO"]
OPENPOSE_MODELS: tuple[OpenPoseModel, ...] = get_args(OpenPoseModel)
# Index, in each OpenPose model, of the COCO-18 keypoints (nose, neck, r_shoulder … l_ear).
# BODY_25B (OpenPose's experimental model, used by Pose2Sim's demos) starts with the 17 COCO
# points in COCO order (nose, l_eye, r_eye, l_ear, r_ear, l_shoulder, ...), then Neck=17,
# Head=18 and six foot points; BODY_25 has Neck=1 and MidHip=8.
COCO18_INDEX: dict[OpenPoseModel, tuple[int, ...]] = {
    "BODY_25": (0, 1, 2, 3, 4, 5, 6, 7, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18),
    "BODY_25B": (0, 17, 6, 8, 10, 5, 7, 9, 12, 14, 16, 11, 13, 15, 2, 1, 4, 3),
    "COCO": tuple(range(18)),
}
BODY25_TO_COCO18 = COCO18_INDEX["BODY_25"]
# TRC marker names of Pose2Sim's reference skeleton → COCO-18 names of hri.core.messages.
TRC_TO_COCO18: dict[str, str] = {
    "Nose": "nose", "Neck": "neck",
    "RShoulder": "r_shoulder", "RElbow": "r_elbow", "RWrist": "r_wrist",
    "LShoulder": "l_shoulder", "LElbow": "l_elbow", "LWrist": "l_wrist",
    "RHip": "r_hip", "RKnee": "r_knee", "RAnkle": "r_ankle",
    "LHip": "l_hip", "LKnee": "l_knee", "LAnkle": "l_ankle",
}


@dataclass(frozen=True)
class RigFrame:
    """One synchronised set of images from every view of a rig.

    views: view name → image (H, W, 3) uint8 BGR, in the rig's view order;
    stamp_s: capture time [s] on the source's clock; frame_index: index in the source.
    """

    views: Mapping[str, ImageArray]
    stamp_s: float
    frame_index: int

    @property
    def names(self) -> tuple[str, ...]:
        """View names in order."""
        return tuple(self.views)


@dataclass
class FrameCounters:
    """What a reader skipped or cut, by cause (mutable tally owned by one reader)."""

    delivered: int = 0
    empty: int = 0
    wrong_size: int = 0
    truncated_at: int | None = None
    notes: list[str] = field(default_factory=list)

    @property
    def skipped(self) -> int:
        """Frames read but not delivered."""
        return self.empty + self.wrong_size


@dataclass(frozen=True)
class RecordingInfo:
    """The parsed `recording.json` of a recording folder."""

    path: Path
    name: str
    fps: float
    frame_count: int
    views: tuple[str, ...]
    layout: Layout
    videos: Mapping[str, Path]
    calibration: Path
    licence: str
    source: Mapping[str, Any]
    start_s: float = 0.0
    reference_trc: Path | None = None
    keypoints2d: Mapping[str, Path] = field(default_factory=dict)
    keypoints2d_model: OpenPoseModel | None = None
    keypoints2d_image_size: Mapping[str, tuple[int, int]] = field(default_factory=dict)
    reference_axes: tuple[int, int, int] = (0, 1, 2)
    reference_frame_offset: int = 0
    """Video frame i shows reference row i + this (``reference.video_frame_offset``)."""
    keypoints2d_frame_offset: int = 0
    """Video frame i has keypoint file i + this (``keypoints2d.video_frame_offset``)."""


def _need(meta: Mapping[str, Any], key: str, kind: type | tuple[type, ...], where: Path) -> Any:
    if key not in meta:
        raise InputDataError(f"{where}: missing key {key!r}; a recording.json needs name, fps, "
                             "frame_count, views, videos, calibration, licence")
    value = meta[key]
    if not isinstance(value, kind) or isinstance(value, bool):
        raise InputDataError(f"{where}: {key!r} is {value!r}, accepted: {kind}")
    return value


def read_recording_info(path: str | Path) -> RecordingInfo:
    """Parse and check `recording.json` in a recording folder (files must exist)."""
    root = Path(path)
    meta_path = root / "recording.json"
    if not meta_path.is_file():
        raise InputDataError(f"{root} is not a recording: no recording.json (see "
                             "datasets/README.md for the format)")
    try:
        meta = json.loads(meta_path.read_text())
    except (OSError, json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputDataError(f"{meta_path}: not valid JSON: {exc}") from exc
    if not isinstance(meta, dict):
        raise InputDataError(f"{meta_path}: top level must be an object")
    name = _need(meta, "name", str, meta_path)
    fps = float(_need(meta, "fps", (int, float), meta_path))
    if not (math.isfinite(fps) and fps > 0):
        raise InputDataError(f"{meta_path}: fps = {fps}; accepted: a finite number > 0")
    frame_count = _need(meta, "frame_count", int, meta_path)
    if frame_count <= 0:
        raise InputDataError(f"{meta_path}: frame_count = {frame_count}; accepted: > 0")
    views = tuple(_need(meta, "views", list, meta_path))
    distinct = len(set(views)) == len(views)
    if not views or not all(isinstance(v, str) and v for v in views) or not distinct:
        raise InputDataError(f"{meta_path}: views = {list(views)}; accepted: a non-empty list "
                             "of distinct names")
    layout = meta.get("layout", "one-video-per-view")
    if layout not in LAYOUTS:
        raise InputDataError(f"{meta_path}: layout {layout!r}; accepted: {choices(LAYOUTS)}")
    videos_meta = _need(meta, "videos", dict, meta_path)
    if layout == "side-by-side":
        if len(views) != 2 or len(videos_meta) != 1:
            raise InputDataError(f"{meta_path}: a side-by-side recording has 2 views and 1 "
                                 f"video; it has {len(views)} views and {len(videos_meta)} videos")
    else:
        missing = [v for v in views if v not in videos_meta]
        if missing:
            raise InputDataError(f"{meta_path}: no video for view(s) {choices(missing)}")
    videos = {k: root / str(v) for k, v in videos_meta.items()}
    for k, p in videos.items():
        # "frames/%04d.png" is an image sequence (OpenCV CAP_IMAGES): check its first file.
        first = Path(str(p) % 0) if "%" in p.name else p
        if "%" in p.name and not first.is_file():
            first = Path(str(p) % 1)
        if not first.is_file():
            raise InputDataError(f"video {str(p)!r} for {k!r} does not exist (run "
                                 "`python datasets/build.py` for the shipped data sets)")
    calibration = root / str(_need(meta, "calibration", str, meta_path))
    if not calibration.is_file():
        raise InputDataError(f"calibration file {calibration} does not exist")
    ref = meta.get("reference", {}).get("skeleton_trc")
    kp_meta = meta.get("keypoints2d", {})
    kp = kp_meta.get("dirs", {})
    kp_model = kp_meta.get("model")
    if kp and kp_model not in OPENPOSE_MODELS:
        raise InputDataError(f"{meta_path}: keypoints2d.model {kp_model!r}; accepted: "
                             f"{choices(OPENPOSE_MODELS)}")
    axes = tuple(meta.get("reference", {}).get("axes_to_world", (0, 1, 2)))
    if sorted(axes) != [0, 1, 2]:
        raise InputDataError(f"{meta_path}: reference.axes_to_world {list(axes)}; accepted: a "
                             "permutation of [0, 1, 2]")
    offset = _frame_offset(meta, "reference", frame_count, meta_path)
    kp_offset = _frame_offset(meta, "keypoints2d", frame_count, meta_path)
    return RecordingInfo(
        path=root, name=name, fps=fps, frame_count=frame_count, views=views, layout=layout,
        videos=videos, calibration=calibration, licence=str(_need(meta, "licence", str, meta_path)),
        source=meta.get("source", {}), start_s=float(meta.get("start_s", 0.0)),
        reference_trc=root / ref if ref else None,
        keypoints2d={v: root / d for v, d in kp.items()},
        keypoints2d_model=kp_model,
        keypoints2d_image_size={v: (int(w), int(h)) for v, (w, h)
                                in kp_meta.get("image_size", {}).items()},
        reference_axes=(int(axes[0]), int(axes[1]), int(axes[2])),
        reference_frame_offset=offset,
        keypoints2d_frame_offset=kp_offset,
    )


def _frame_offset(meta: Mapping[str, Any], section: str, frame_count: int, where: Path) -> int:
    """``section.video_frame_offset`` of recording.json: which of its frames video frame i shows."""
    offset = meta.get(section, {}).get("video_frame_offset", 0)
    if not isinstance(offset, int) or isinstance(offset, bool) or abs(offset) > frame_count:
        raise InputDataError(f"{where}: {section}.video_frame_offset {offset!r}; accepted: an "
                             f"integer of at most the frame count ({frame_count}) either way")
    return offset


class _Video:
    """One opened video file (owns its cv2.VideoCapture)."""

    def __init__(self, path: Path) -> None:
        import cv2

        self.path = path
        # An image sequence goes through OpenCV's own reader: FFmpeg's would rescale every
        # image to the first one's size and hide a wrong-size frame.
        api = cv2.CAP_IMAGES if "%" in path.name else cv2.CAP_ANY
        self.cap = cv2.VideoCapture(str(path), api)
        if not self.cap.isOpened():
            raise InputDataError(f"cannot open video {str(path)!r}: not a readable video "
                                 "(accepted: files OpenCV/FFmpeg decode, e.g. MP4/H.264)")
        ok, frame = self.cap.read()
        if not ok or frame is None or frame.size == 0:
            self.cap.release()
            raise InputDataError(f"video {str(path)!r} has no decodable frame (truncated or "
                                 "corrupt)")
        self.first: ImageArray | None = np.asarray(frame, dtype=np.uint8)
        self.height, self.width = int(frame.shape[0]), int(frame.shape[1])
        self.frame_count = int(self.cap.get(cv2.CAP_PROP_FRAME_COUNT))

    def read(self) -> ImageArray | None:
        """Next frame, or None at the end (or where decoding fails)."""
        if self.first is not None:
            first, self.first = self.first, None
            return first
        try:
            ok, frame = self.cap.read()
        except Exception:  # cv2 raises cv2.error on some corrupt streams: end, never crash
            return None
        return np.asarray(frame, dtype=np.uint8) if ok and frame is not None else None

    def close(self) -> None:
        self.cap.release()


class Recording:
    """An opened recording: its metadata, calibration (checked against the videos) and frames.

    Iterate with `frames()` (a generator); each call re-opens the videos. Counters of skipped
    and cut frames of the last iteration are in `counters`.
    """

    def __init__(self, info: RecordingInfo, rig: Rig, sizes: Mapping[str, tuple[int, int]]):
        self.info = info
        self.rig = rig
        self.sizes = dict(sizes)
        self.counters = FrameCounters()

    @property
    def views(self) -> tuple[str, ...]:
        """View names in order."""
        return self.info.views

    def frames(self, *, start: int = 0, stop: int | None = None) -> Iterator[RigFrame]:
        """Yield the RigFrames of frames [start, stop); skipped frames are counted."""
        self.counters = c = FrameCounters()
        stop = self.info.frame_count if stop is None else min(stop, self.info.frame_count)
        videos = {k: _Video(p) for k, p in self.info.videos.items()}
        try:
            for index in range(stop):
                raw = {k: v.read() for k, v in videos.items()}
                if any(f is None for f in raw.values()):
                    ended = sorted(k for k, f in raw.items() if f is None)
                    c.truncated_at = index
                    c.notes.append(f"video(s) {choices(ended)} ended at frame {index} of "
                                   f"{self.info.frame_count}")
                    return
                if index < start:
                    continue
                views = self._split(raw, index, c)
                if views is None:
                    continue
                c.delivered += 1
                yield RigFrame(views=views,
                               stamp_s=self.info.start_s + index / self.info.fps,
                               frame_index=index)
        finally:
            for v in videos.values():
                v.close()

    __iter__ = frames

    def _split(self, raw: Mapping[str, ImageArray | None], index: int,
               c: FrameCounters) -> dict[str, ImageArray] | None:
        views: dict[str, ImageArray] = {}
        if self.info.layout == "side-by-side":
            (frame,) = raw.values()
            assert frame is not None
            half = frame.shape[1] // 2 if frame.ndim >= 2 else 0
            views = {self.views[0]: frame[:, :half], self.views[1]: frame[:, half:2 * half]}
        else:
            for k in self.views:
                f = raw[k]
                assert f is not None
                views[k] = f
        for k, img in views.items():
            if img.size == 0 or img.ndim != 3 or img.shape[2] != 3:
                c.empty += 1
                c.notes.append(f"frame {index}: view {k!r} is empty (shape {img.shape})")
                return None
            if (img.shape[1], img.shape[0]) != self.sizes[k]:
                c.wrong_size += 1
                w, h = self.sizes[k]
                c.notes.append(f"frame {index}: view {k!r} is {img.shape[1]}x{img.shape[0]}, "
                               f"expected {w}x{h}")
                return None
        return views

    def read_reference(self) -> TrcData:
        """Read the reference 3D skeleton of this recording (InputDataError when none)."""
        if self.info.reference_trc is None:
            raise InputDataError(f"recording {self.info.name!r} has no reference skeleton")
        return read_trc(self.info.reference_trc)

    def reference_world(self) -> tuple[tuple[str, ...], FloatArray]:
        """Return the reference skeleton in the world frame: marker names, (F, M, 3) [m].

        Pose2Sim writes TRC files Y-up with world axes permuted (x_trc, y_trc, z_trc) =
        (y_world, z_world, x_world); `reference.axes_to_world` in recording.json says so.
        """
        trc = self.read_reference()
        return trc.marker_names, trc.positions[..., list(self.info.reference_axes)]

    def read_keypoints2d(self, view: str, frame_index: int) -> tuple[OpenPosePerson, ...]:
        """OpenPose people of one view and frame, in the video's pixel frame (COCO-18).

        Keypoints computed on frames of another size (`keypoints2d.image_size`) are rescaled
        with the pixel-centre convention. A missing file gives no people.
        """
        path = self.keypoints2d_path(view, frame_index)
        if not path.is_file():
            return ()
        model = self.info.keypoints2d_model
        assert model is not None
        w, h = self.sizes[view]
        src = self.info.keypoints2d_image_size.get(view, (w, h))
        scale = np.array([w / src[0], h / src[1]])
        out = []
        for p in read_openpose_json(path):
            k = p.coco18(model).copy()
            seen = k[:, 2] > 0
            k[seen, :2] = (k[seen, :2] + 0.5) * scale - 0.5
            out.append(OpenPosePerson(k, p.person_id))
        return tuple(out)

    def keypoints2d_path(self, view: str, frame_index: int) -> Path:
        """Return the OpenPose JSON path of one view and frame (the file may not exist)."""
        if view not in self.info.keypoints2d:
            raise InputDataError(f"recording {self.info.name!r} has no 2D keypoints for view "
                                 f"{view!r}; it has {choices(self.info.keypoints2d)}")
        return self.info.keypoints2d[view] / f"{view}.{frame_index:04d}.json"


def open_recording(path: str | Path, *, views: Sequence[str] | None = None) -> Recording:
    """Open a recording folder: metadata, videos and calibration, checked against each other.

    views: a subset of the recording's views, in the order wanted (default: all).
    Raises InputDataError for a missing/corrupt video or a calibration that does not match
    the videos (camera names, image sizes).
    """
    info = read_recording_info(path)
    if views is not None:
        unknown = [v for v in views if v not in info.views]
        if unknown:
            raise InputDataError(f"recording {info.name!r} has no view(s) {choices(unknown)}; "
                                 f"it has {choices(info.views)}")
        if info.layout == "side-by-side" and list(views) != list(info.views):
            raise InputDataError("a side-by-side recording is read with both of its views")
        info = RecordingInfo(**{**info.__dict__, "views": tuple(views),
                                "videos": {v: info.videos[v] for v in views}
                                if info.layout != "side-by-side" else info.videos})
    sizes: dict[str, tuple[int, int]] = {}
    for key, p in info.videos.items():
        video = _Video(p)
        video.close()
        if video.frame_count and video.frame_count < info.frame_count:
            raise InputDataError(f"video {str(p)!r} has {video.frame_count} frames but "
                                 f"recording.json says frame_count = {info.frame_count}")
        if info.layout == "side-by-side":
            if video.width % 2:
                raise InputDataError(f"side-by-side video {str(p)!r} is {video.width} px wide; "
                                     "accepted: an even width (two equal halves)")
            for v in info.views:
                sizes[v] = (video.width // 2, video.height)
        else:
            sizes[key] = (video.width, video.height)
    rig = load_calibration(info.calibration)
    missing = [v for v in info.views if v not in rig.names]
    if missing:
        raise InputDataError(f"calibration {info.calibration.name} has no camera for view(s) "
                             f"{choices(missing)}; it has {choices(rig.names)}")
    rig = rig.select(info.views)
    rig.check_views(sizes)
    return Recording(info, rig, sizes)


# ---------------------------------------------------------------- TRC reference skeletons


@dataclass(frozen=True)
class TrcData:
    """A TRC marker file: names, times and positions, converted to metres.

    positions: (frames, markers, 3) [m] in the file's own axes (Pose2Sim writes Y-up);
    missing values are NaN. frame_numbers: the file's Frame# column.
    """

    marker_names: tuple[str, ...]
    times_s: FloatArray
    frame_numbers: NDArray[np.int64]
    positions: FloatArray
    data_rate_hz: float
    units_in_file: str
    up_axis: Literal["Y"] = "Y"

    def marker(self, name: str) -> FloatArray:
        """Trajectory (frames, 3) [m] of one marker."""
        if name not in self.marker_names:
            raise InputDataError(f"TRC has no marker {name!r}; it has {choices(self.marker_names)}")
        return self.positions[:, self.marker_names.index(name)]


_UNIT_SCALE = {"m": 1.0, "mm": 1e-3, "cm": 1e-2}


def read_trc(path: str | Path) -> TrcData:
    """Read a TRC file (tab separated; header rows, then Frame#, Time, X1 Y1 Z1 …)."""
    path = Path(path)
    try:
        lines = path.read_text().splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise InputDataError(f"cannot read TRC {path}: {exc}") from exc
    if len(lines) < 5 or not lines[0].startswith("PathFileType"):
        raise InputDataError(f"{path} is not a TRC file (first line must start 'PathFileType')")
    keys = lines[1].split("\t")
    vals = lines[2].split("\t")
    header = dict(zip(keys, vals, strict=False))
    units = header.get("Units", "").strip()
    if units not in _UNIT_SCALE:
        raise InputDataError(f"{path}: units {units!r}; accepted: {choices(_UNIT_SCALE)}")
    try:
        n_markers = int(header["NumMarkers"])
        rate = float(header["DataRate"])
    except (KeyError, ValueError) as exc:
        raise InputDataError(f"{path}: header lacks NumMarkers/DataRate: {exc}") from exc
    names = tuple(n.strip() for n in lines[3].split("\t")[2:] if n.strip())
    if len(names) != n_markers:
        raise InputDataError(f"{path}: header says {n_markers} markers, names row has "
                             f"{len(names)}")
    rows = []
    for i, line in enumerate(lines[5:], start=6):
        if not line.strip():
            continue
        cells = line.split("\t")
        if len(cells) < 2 + 3 * n_markers:
            cells += [""] * (2 + 3 * n_markers - len(cells))
        try:
            rows.append([float(c) if c.strip() else math.nan for c in cells[: 2 + 3 * n_markers]])
        except ValueError as exc:
            raise InputDataError(f"{path}:{i}: not a number: {exc}") from exc
    if not rows:
        raise InputDataError(f"{path}: no data rows")
    data = np.asarray(rows, dtype=np.float64)
    return TrcData(
        marker_names=names,
        times_s=data[:, 1].copy(),
        frame_numbers=data[:, 0].astype(np.int64),
        positions=data[:, 2:].reshape(len(data), n_markers, 3) * _UNIT_SCALE[units],
        data_rate_hz=rate,
        units_in_file=units,
    )


# ---------------------------------------------------------------- OpenPose 2D keypoints


@dataclass(frozen=True)
class OpenPosePerson:
    """One person of an OpenPose JSON file: keypoints (K, 3) as (u [px], v [px], confidence).

    Undetected keypoints have confidence 0 (OpenPose writes 0, 0, 0).
    """

    keypoints: FloatArray
    person_id: int = -1

    def coco18(self, model: OpenPoseModel) -> FloatArray:
        """Return the COCO-18 keypoints (18, 3) of a person detected with `model`.

        The file does not say which model wrote it (BODY_25 and BODY_25B both have 25
        points): the recording's metadata does (`keypoints2d.model`).
        """
        if model not in COCO18_INDEX:
            raise InputDataError(f"OpenPose model {model!r}; accepted: {choices(OPENPOSE_MODELS)}")
        need = 18 if model == "COCO" else 25
        if len(self.keypoints) != need:
            raise InputDataError(f"OpenPose person has {len(self.keypoints)} keypoints but "
                                 f"{model} has {need}")
        return self.keypoints[list(COCO18_INDEX[model])]


def read_openpose_json(path: str | Path) -> tuple[OpenPosePerson, ...]:
    """Read the people of one OpenPose JSON frame file (`pose_keypoints_2d`)."""
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputDataError(f"cannot read OpenPose JSON {path}: {exc}") from exc
    people = data.get("people") if isinstance(data, dict) else None
    if not isinstance(people, list):
        raise InputDataError(f"{path}: no 'people' list; accepted: OpenPose JSON output")
    out = []
    for i, p in enumerate(people):
        flat = np.asarray(p.get("pose_keypoints_2d", []), dtype=np.float64)
        if flat.size == 0 or flat.size % 3:
            raise InputDataError(f"{path}: person {i} has {flat.size} pose values; accepted: "
                                 "a multiple of 3 (u, v, confidence)")
        pid = p.get("person_id", [-1])
        pid_int = int(pid[0] if isinstance(pid, list) and pid else pid)
        out.append(OpenPosePerson(flat.reshape(-1, 3), pid_int))
    return tuple(out)
