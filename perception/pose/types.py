"""Typed results of 2D pose estimation that cross into tracking and triangulation."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from hri.core.errors import InputDataError
from perception.pose.skeleton import N_PARTS


def _frozen_array(value: np.ndarray, shape: tuple[int, ...], what: str) -> np.ndarray:
    arr = np.array(value, dtype=np.float64)  # a private copy, then read-only
    if arr.shape != shape:
        raise InputDataError(f"{what} has shape {arr.shape}; expected {shape}")
    arr.flags.writeable = False
    return arr


def check_box(box_xyxy: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
    """Return a person's (x0, y0, x1, y1) box [px] as floats (the crop and ROI builders' check).

    InputDataError unless 4 finite numbers with x0 <= x1 and y0 <= y1.
    """
    if len(box_xyxy) != 4 or not all(np.isfinite(v) for v in box_xyxy):
        raise InputDataError(f"box {box_xyxy!r} must be 4 finite numbers (x0, y0, x1, y1) px")
    x0, y0, x1, y1 = (float(v) for v in box_xyxy)
    if x1 < x0 or y1 < y0:
        raise InputDataError(f"box {box_xyxy!r} is inverted; expected x0 <= x1 and y0 <= y1")
    return x0, y0, x1, y1


@dataclass(frozen=True)
class Pose2D:
    """One person in one image.

    keypoints_px: (18, 2) x right, y down, in pixels of the ORIGINAL image (not the crop or
    the network input); NaN where the part was not found. confidence: (18,) heatmap peak value,
    0 where not found. score: grouping score (sum of part and limb scores).
    """

    keypoints_px: np.ndarray
    confidence: np.ndarray
    score: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "keypoints_px",
                           _frozen_array(self.keypoints_px, (N_PARTS, 2), "keypoints_px"))
        object.__setattr__(self, "confidence",
                           _frozen_array(self.confidence, (N_PARTS,), "confidence"))
        found = self.found
        if np.any(np.isnan(self.keypoints_px[found])) or np.any(self.confidence[~found] != 0):
            raise InputDataError("a keypoint is found (confidence > 0) exactly when it is finite")

    @property
    def found(self) -> np.ndarray:
        """(18,) bool: which parts were detected."""
        return np.asarray(self.confidence > 0)

    @property
    def n_parts(self) -> int:
        """Number of detected parts."""
        return int(self.found.sum())

    def bbox_px(self) -> tuple[float, float, float, float]:
        """(x0, y0, x1, y1) of the detected keypoints in original-image pixels."""
        pts = self.keypoints_px[self.found]
        x0, y0 = pts.min(axis=0)
        x1, y1 = pts.max(axis=0)
        return float(x0), float(y0), float(x1), float(y1)


@dataclass(frozen=True)
class PoseTiming:
    """Where the time of one `estimate` call went [ms]: resize/letterbox, network, grouping."""

    preprocess_ms: float
    network_ms: float
    grouping_ms: float

    @property
    def total_ms(self) -> float:
        """Sum of the stages [ms]."""
        return self.preprocess_ms + self.network_ms + self.grouping_ms


@dataclass(frozen=True)
class Detections2D:
    """All people found in one image of one view.

    image_size_px: (width, height) of the original image; roi_px: (x0, y0, x1, y1) of the
    region the network saw (the whole image when no ROI was given); input_size_px: (width,
    height) of the network input.
    """

    poses: tuple[Pose2D, ...]
    image_size_px: tuple[int, int]
    roi_px: tuple[int, int, int, int]
    input_size_px: tuple[int, int]
    timing: PoseTiming
    stamp_s: float = 0.0
    frame_id: int = 0
    view: str = field(default="")
