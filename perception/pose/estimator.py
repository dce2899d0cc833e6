"""2D pose estimation of one view: crop (ROI) -> letterbox to network size -> backend -> people.

Keypoints come back in pixels of the original image whatever crop and scale the network saw,
with the time of each stage measured by an injected clock.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from concurrent.futures import Executor
from dataclasses import dataclass

import cv2
import numpy as np

from hri.core.errors import InputDataError
from perception.pose.backend import PoseBackend, check_image
from perception.pose.decode import DecodeParams, PersonParts, decode
from perception.pose.skeleton import (
    HEATMAP_MIRROR_SOURCE,
    NET_STRIDE,
    PAF_MIRROR_SIGN,
    PAF_MIRROR_SOURCE,
)
from perception.pose.types import Detections2D, Pose2D, PoseTiming

# Output cell (i, j) covers input pixels 8i..8i+7: training targets were drawn at full
# resolution and area-averaged by 8, so a cell centre is input pixel 8i + 3.5.
CELL_CENTRE_PX = (NET_STRIDE - 1) / 2.0


@dataclass(frozen=True)
class InputSize:
    """Largest network input [px]; both multiples of 8.

    With `shrink`, the input is cut down to the image's aspect ratio (rounded up to a multiple
    of `step` px, itself a multiple of 8) instead of padding the whole box: a portrait frame
    in a 432x368 box runs at 208x368. A coarser step gives fewer distinct input shapes (each
    new shape costs the runtime a kernel compilation and memory).
    """

    width: int
    height: int
    shrink: bool = True
    step: int = NET_STRIDE

    def __post_init__(self) -> None:
        for name, v in (("width", self.width), ("height", self.height), ("step", self.step)):
            if v <= 0 or v % NET_STRIDE:
                raise InputDataError(
                    f"input {name} {v} px must be a positive multiple of {NET_STRIDE}")

    def fit(self, width: int, height: int) -> tuple[float, int, int]:
        """Scale and network (width, height) for an image of width x height px."""
        scale = min(self.width / width, self.height / height)
        if not self.shrink:
            return scale, self.width, self.height
        net_w = min(self.width, _round_up(width * scale, self.step))
        net_h = min(self.height, _round_up(height * scale, self.step))
        return scale, net_w, net_h


def _round_up(v: float, step: int) -> int:
    return max(step, int(np.ceil(v / step - 1e-9)) * step)


def check_roi(roi: tuple[float, float, float, float], width: int,
              height: int) -> tuple[int, int, int, int]:
    """Clip an (x0, y0, x1, y1) pixel box to the image; raise if nothing is left."""
    if len(roi) != 4 or not all(np.isfinite(v) for v in roi):
        raise InputDataError(f"roi {roi!r} must be 4 finite numbers (x0, y0, x1, y1) px")
    x0 = int(np.floor(max(0.0, roi[0])))
    y0 = int(np.floor(max(0.0, roi[1])))
    x1 = int(np.ceil(min(float(width), roi[2])))
    y1 = int(np.ceil(min(float(height), roi[3])))
    if x1 - x0 < 1 or y1 - y0 < 1:
        raise InputDataError(
            f"roi {roi!r} leaves no pixels inside the {width}x{height} image; "
            "expected x0 < x1, y0 < y1 overlapping the image")
    return x0, y0, x1, y1


class PoseEstimator:
    """Multi-person 2D poses of one image with a chosen backend and input size.

    flip: also run the network on the mirrored input and average the two sets of maps (the
    mirrored ones brought back: columns flipped, left/right channels swapped, PAF x negated) —
    test-time augmentation that halves the network's left/right-asymmetric errors at twice
    the cost; clock: monotonic seconds used only to report the timing breakdown.
    """

    def __init__(self, backend: PoseBackend, input_size: InputSize | None = None,
                 params: DecodeParams | None = None,
                 clock: Callable[[], float] = time.perf_counter, *, flip: bool = False) -> None:
        self.backend = backend
        self.flip = flip
        self.input_size = input_size if input_size is not None else InputSize(432, 368)
        self.params = params if params is not None else DecodeParams()
        self._clock = clock

    def estimate(self, image_bgr: np.ndarray,
                 roi: tuple[float, float, float, float] | None = None, *,
                 stamp_s: float = 0.0, frame_id: int = 0, view: str = "",
                 mirror: tuple[PoseBackend, Executor] | None = None) -> Detections2D:
        """People in image (H, W, 3) uint8 BGR, optionally only inside roi (x0, y0, x1, y1) px.

        mirror: with flip, run the mirrored pass on this other backend in that executor, at
        the same time as this backend's pass (the caller guarantees nobody else uses it now).
        """
        t0 = self._clock()
        image = check_image(image_bgr)
        height, width = image.shape[:2]
        box = (0, 0, width, height) if roi is None else check_roi(roi, width, height)
        crop = image[box[1]:box[3], box[0]:box[2]]
        scale, net_w, net_h = self.input_size.fit(crop.shape[1], crop.shape[0])
        net_input, scale_xy = letterbox(crop, scale, net_w, net_h)
        t1 = self._clock()
        heatmaps, pafs = (flip_averaged(self.backend, net_input, mirror) if self.flip
                          else self.backend.infer(net_input))
        t2 = self._clock()
        people = decode(heatmaps, pafs, self.params)
        poses = tuple(_to_image(p, scale_xy, box) for p in people)
        t3 = self._clock()
        timing = PoseTiming(preprocess_ms=1e3 * (t1 - t0), network_ms=1e3 * (t2 - t1),
                            grouping_ms=1e3 * (t3 - t2))
        return Detections2D(poses=poses, image_size_px=(width, height), roi_px=box,
                            input_size_px=(net_w, net_h), timing=timing, stamp_s=stamp_s,
                            frame_id=frame_id, view=view)


def flip_averaged(backend: PoseBackend, net_input: np.ndarray,
                  mirror: tuple[PoseBackend, Executor] | None = None
                  ) -> tuple[np.ndarray, np.ndarray]:
    """Return maps (19, h, w), (38, h, w) averaged over the input and its horizontal mirror.

    Input column x ↔ W − 1 − x is output cell j ↔ w − 1 − j exactly, as W = 8w and a cell's
    centre is input pixel 8j + 3.5 (see CELL_CENTRE_PX). mirror: (backend, executor) that runs
    the mirrored pass concurrently (else this backend runs both, one after the other).
    """
    flipped = np.ascontiguousarray(net_input[:, ::-1])
    if mirror is None:
        heatmaps, pafs = backend.infer(net_input)
        m_heat, m_paf = mirrored_maps(*backend.infer(flipped))
    else:
        other = mirror[1].submit(mirror[0].infer, flipped)
        heatmaps, pafs = backend.infer(net_input)
        m_heat, m_paf = mirrored_maps(*other.result())
    return 0.5 * (heatmaps + m_heat), 0.5 * (pafs + m_paf)


def mirrored_maps(heatmaps: np.ndarray, pafs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return the maps of a mirrored image in the original image's columns and channels."""
    sign = np.asarray(PAF_MIRROR_SIGN, dtype=pafs.dtype)[:, None, None]
    return (heatmaps[list(HEATMAP_MIRROR_SOURCE), :, ::-1],
            pafs[list(PAF_MIRROR_SOURCE), :, ::-1] * sign)


def letterbox(image: np.ndarray, scale: float, net_w: int,
              net_h: int) -> tuple[np.ndarray, np.ndarray]:
    """Resize by scale, place at the top-left of a black net_h x net_w canvas (no stretch).

    Returns the canvas and the (2,) scale actually applied per axis (x, y) after rounding.
    """
    h, w = image.shape[:2]
    new_w = min(net_w, max(1, round(w * scale)))
    new_h = min(net_h, max(1, round(h * scale)))
    interp = cv2.INTER_AREA if scale < 1.0 else cv2.INTER_LINEAR
    resized = cv2.resize(image, (new_w, new_h), interpolation=interp)
    scale_xy = np.array([new_w / w, new_h / h])
    if (new_w, new_h) == (net_w, net_h):
        return np.ascontiguousarray(resized), scale_xy
    canvas = np.zeros((net_h, net_w, 3), dtype=np.uint8)
    canvas[:new_h, :new_w] = resized
    return canvas, scale_xy


def _to_image(person: PersonParts, scale_xy: np.ndarray,
              box: tuple[int, int, int, int]) -> Pose2D:
    # cell -> network input px (pixel centres at integers) -> crop px -> image px
    p_input = person.xy * NET_STRIDE + CELL_CENTRE_PX
    p_image = (p_input + 0.5) / scale_xy - 0.5 + np.array([box[0], box[1]], dtype=np.float64)
    return Pose2D(keypoints_px=p_image, confidence=person.part_score, score=person.score)
