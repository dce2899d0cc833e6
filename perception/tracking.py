"""Per-view box tracks: KCF follows each person's box between network passes (before association).

A box comes from a person's 2D keypoints (padded, since keypoints stop short of the head top
and the soles); between network passes OpenCV's KCF (`opencv-contrib-python-headless`,
`cv2.TrackerKCF`) moves it, which bridges short occlusions and gives the region of interest
the network looks at next. Each box track keeps the last keypoints seen in it and shifts them
with the box, so a view the network skipped this frame still contributes observations.
"""

from __future__ import annotations

from collections.abc import Container, Sequence
from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray
from scipy.optimize import linear_sum_assignment

from hri.core.errors import InputDataError

FloatArray = NDArray[np.float64]
Box = tuple[float, float, float, float]  # x0, y0, x1, y1 [px]


@dataclass(frozen=True)
class TrackingParams:
    """Box tracking settings.

    pad: box padding around the keypoints, as a fraction of its size; min_iou: a detection
    continues a box track only above this overlap; max_misses: network passes in a row that
    may miss a track before it is dropped (KCF holds it meanwhile); min_parts: keypoints a
    detection needs to start a track; kcf_max_patch: KCF's working patch size [px²] (OpenCV
    5.1 ignores it: measured, an update costs the same at 64 and 48·48); kcf_scale: KCF runs
    on the image resampled by this factor, since its cost grows with the box area in pixels
    (a 150×300 px box: 12–14 ms per update at scale 1, about 3 ms at 0.5 on these CPUs).
    KCF places its box to whole pixels of the image it works on, so motion below about
    1 / kcf_scale px per frame is lost while KCF alone carries a box; between two network
    passes one frame apart (the alternating schedule) that is at most 2 px at 0.5.
    A box at scale 0.5 is tracked as the same box at half the size would be at scale 1.
    """

    pad: float = 0.15
    min_iou: float = 0.2
    max_misses: int = 5
    min_parts: int = 5
    kcf_max_patch: int = 48 * 48
    kcf_scale: float = 0.5

    def __post_init__(self) -> None:
        if not 0.0 <= self.pad <= 1.0:
            raise InputDataError(f"TrackingParams.pad is {self.pad}; accepted: [0, 1]")
        if not 0.0 < self.min_iou < 1.0:
            raise InputDataError(f"TrackingParams.min_iou is {self.min_iou}; accepted: (0, 1)")
        if not 0.0 < self.kcf_scale <= 1.0:
            raise InputDataError(f"TrackingParams.kcf_scale is {self.kcf_scale}; accepted: (0, 1]")
        if self.max_misses < 0 or self.min_parts < 1 or self.kcf_max_patch < 64:
            raise InputDataError("TrackingParams: max_misses >= 0, min_parts >= 1 and "
                                 "kcf_max_patch >= 64 are required")


def keypoint_box(keypoints_px: FloatArray, confidence: FloatArray, pad: float) -> Box | None:
    """Return the padded box (x0, y0, x1, y1) [px] of the found keypoints (None if < 2)."""
    ok = np.all(np.isfinite(keypoints_px), axis=1) & (confidence > 0)
    if int(ok.sum()) < 2:
        return None
    pts = keypoints_px[ok]
    x0, y0 = pts.min(axis=0)
    x1, y1 = pts.max(axis=0)
    w, h = max(x1 - x0, 8.0), max(y1 - y0, 8.0)
    return (float(x0 - pad * w), float(y0 - pad * h), float(x1 + pad * w), float(y1 + pad * h))


def iou(a: Box, b: Box) -> float:
    """Intersection over union of two boxes."""
    ix = max(0.0, min(a[2], b[2]) - max(a[0], b[0]))
    iy = max(0.0, min(a[3], b[3]) - max(a[1], b[1]))
    inter = ix * iy
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter
    return inter / union if union > 0 else 0.0


def union_box(boxes: Sequence[Box], margin: float, width: int, height: int) -> Box | None:
    """Smallest box holding all boxes, grown by margin × its size, clipped to the image."""
    if not boxes:
        return None
    b = np.array(boxes)
    x0, y0 = b[:, 0].min(), b[:, 1].min()
    x1, y1 = b[:, 2].max(), b[:, 3].max()
    mw, mh = margin * (x1 - x0), margin * (y1 - y0)
    box = (max(0.0, x0 - mw), max(0.0, y0 - mh), min(float(width), x1 + mw),
           min(float(height), y1 + mh))
    if box[2] - box[0] < 16 or box[3] - box[1] < 16:
        return None
    return box


@dataclass
class BoxTrack:
    """One person's box in one view, with the keypoints last seen in it (image px)."""

    track_id: int
    box: Box
    keypoints_px: FloatArray
    confidence: FloatArray
    kcf: Any = field(repr=False)
    kcf_xy: tuple[float, float] = (0.0, 0.0)  # top-left of KCF's own (clipped) box [px]
    misses: int = 0
    fresh: bool = True  # keypoints come from this frame's network pass
    kcf_ok: bool = True


def kcf_image(image: NDArray[np.uint8], scale: float) -> NDArray[np.uint8]:
    """Return the image KCF works on: image resampled by scale (itself when scale is 1)."""
    if scale == 1.0:
        return image
    h, w = image.shape[:2]
    size = (max(8, round(w * scale)), max(8, round(h * scale)))
    return np.asarray(cv2.resize(image, size, interpolation=cv2.INTER_AREA), dtype=np.uint8)


def _make_kcf(small: NDArray[np.uint8], box: Box, max_patch: int,
              scale: float) -> tuple[Any, tuple[float, float]]:
    """Start KCF on box [px of the full image] in `small` (the image resampled by scale).

    Returns the tracker and the top-left of its box in full-image pixels.
    """
    params = cv2.TrackerKCF.Params()
    params.max_patch_size = max_patch
    kcf = cv2.TrackerKCF.create(params)
    h, w = small.shape[:2]
    x0, y0 = max(0, int(box[0] * scale)), max(0, int(box[1] * scale))
    x1, y1 = min(w, int(np.ceil(box[2] * scale))), min(h, int(np.ceil(box[3] * scale)))
    kcf.init(small, (x0, y0, max(4, x1 - x0), max(4, y1 - y0)))
    return kcf, (x0 / scale, y0 / scale)


class ViewTracker:
    """The box tracks of one view; IDs are unique within the view and never reused."""

    def __init__(self, view: str, params: TrackingParams | None = None) -> None:
        self.view = view
        self.params = params if params is not None else TrackingParams()
        self.tracks: list[BoxTrack] = []
        self._next_id = 0

    def predict(self, image: NDArray[np.uint8], *, stale_only: bool = False,
                moved: Container[int] = ()) -> int:
        """Move boxes with KCF to this image and shift their keypoints with them.

        stale_only: only the tracks this image's network pass did not refresh (a KCF update
        costs milliseconds; a refreshed box needs none); moved: ids of tracks already moved to
        this image (by the flow), which KCF leaves alone. Returns the number of KCF updates.
        """
        for t in self.tracks:
            if t.track_id in moved:
                t.fresh = False
        return self.carry(image, {t.track_id for t in self.tracks
                                  if not (stale_only and t.fresh) and t.track_id not in moved})

    def carry(self, image: NDArray[np.uint8], track_ids: set[int]) -> int:
        """Move the boxes of these tracks with KCF to this image (see `predict`)."""
        n = 0
        scale = self.params.kcf_scale
        small: NDArray[np.uint8] | None = None
        for t in self.tracks:
            if t.track_id not in track_ids:
                continue
            n += 1
            t.fresh = False
            if small is None:
                small = kcf_image(image, scale)
            ok, rect = t.kcf.update(small)
            t.kcf_ok = bool(ok)
            if not ok:
                continue
            x, y = float(rect[0]) / scale, float(rect[1]) / scale
            dx, dy = x - t.kcf_xy[0], y - t.kcf_xy[1]
            t.kcf_xy = (x, y)
            old = t.box
            t.box = (old[0] + dx, old[1] + dy, old[2] + dx, old[3] + dy)
            t.keypoints_px = t.keypoints_px + np.array([dx, dy])
        return n

    def refresh(self, image: NDArray[np.uint8], track_id: int, keypoints_px: FloatArray,
                confidence: FloatArray) -> bool:
        """Give a track this image's keypoints of its person (a top-down network's crop).

        The box follows the keypoints and KCF restarts on it (a fraction of a KCF update), so
        KCF can carry the track from here when a later crop fails. Returns False when the
        track is gone or the keypoints are too few for a box.
        """
        track = next((t for t in self.tracks if t.track_id == track_id), None)
        box = keypoint_box(keypoints_px, confidence, self.params.pad)
        if track is None or box is None:
            return False
        track.box = box
        track.keypoints_px = np.array(keypoints_px, dtype=np.float64)
        track.confidence = np.array(confidence, dtype=np.float64)
        track.kcf, track.kcf_xy = _make_kcf(kcf_image(image, self.params.kcf_scale), box,
                                            self.params.kcf_max_patch, self.params.kcf_scale)
        track.misses, track.fresh, track.kcf_ok = 0, True, True
        return True

    def boxes(self) -> list[Box]:
        """Return the current boxes of all tracks."""
        return [t.box for t in self.tracks]

    def update(self, image: NDArray[np.uint8], detections: Sequence[tuple[FloatArray, FloatArray]],
               *, full_frame: bool) -> list[int]:
        """Match detections (keypoints (K, 2), confidence (K,)) to tracks; return their track ids.

        Matched tracks restart KCF on the detection's box; unmatched detections with enough
        keypoints start tracks (−1 for those that do not); unmatched tracks count a miss, and
        are dropped after max_misses passes or when KCF lost them. full_frame: the network saw
        the whole image (only then may a missing track be a person who left).
        """
        prm = self.params
        boxes = [keypoint_box(k, c, prm.pad) for k, c in detections]
        cost = np.ones((len(self.tracks), len(detections)))
        for i, t in enumerate(self.tracks):
            for j, b in enumerate(boxes):
                if b is not None:
                    cost[i, j] = 1.0 - iou(t.box, b)
        pairs: list[tuple[int, int]] = []
        if cost.size:
            rows, cols = linear_sum_assignment(cost)
            pairs = [(int(r), int(c)) for r, c in zip(rows, cols, strict=True)
                     if cost[r, c] <= 1.0 - prm.min_iou]
        ids = [-1] * len(detections)
        matched_tracks = set()
        small = kcf_image(image, prm.kcf_scale) if detections else image
        for r, c in pairs:
            t = self.tracks[r]
            box = boxes[c]
            assert box is not None
            t.box = box
            t.keypoints_px = np.array(detections[c][0], dtype=np.float64)
            t.confidence = np.array(detections[c][1], dtype=np.float64)
            t.kcf, t.kcf_xy = _make_kcf(small, box, prm.kcf_max_patch, prm.kcf_scale)
            t.misses, t.fresh, t.kcf_ok = 0, True, True
            ids[c] = t.track_id
            matched_tracks.add(r)
        for i, t in enumerate(self.tracks):
            if i not in matched_tracks:
                t.misses += 1
                t.fresh = False
        self.tracks = [t for i, t in enumerate(self.tracks) if i in matched_tracks
                       or (t.kcf_ok and t.misses <= prm.max_misses
                           and not (full_frame and t.misses > 1))]
        for c, (kp, conf) in enumerate(detections):
            box = boxes[c]
            if ids[c] >= 0 or box is None or int((conf > 0).sum()) < prm.min_parts:
                continue
            if any(iou(box, t.box) > 0.5 for t in self.tracks):
                continue  # a duplicate of a person already tracked
            kcf, xy = _make_kcf(small, box, prm.kcf_max_patch, prm.kcf_scale)
            t = BoxTrack(self._next_id, box, np.array(kp, dtype=np.float64),
                         np.array(conf, dtype=np.float64), kcf, xy)
            self._next_id += 1
            self.tracks.append(t)
            ids[c] = t.track_id
        return ids
