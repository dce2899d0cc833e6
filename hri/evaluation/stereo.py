"""Stereo accuracy against ground truth: OpenCV's Middlebury "Aloe" pair (`hri eval stereo`).

The depth stage's SGBM (block size, mode, P1/P2, searched over the full width:
`stage.full_width_disparity`) on the pair shrunk by its working scale;
the ground truth (full-size disparity [px], 0 = unknown) is resampled to that size and
scaled with it. Errors are in pixels of the evaluated size; the bad-pixel rate is the
Middlebury one, the share of pixels with an estimate whose error exceeds the threshold,
given with the density (share of ground-truth pixels that have an estimate) and the rate
counting missing estimates as bad. The pair and its ground truth come from Debian's
``opencv-doc`` (``/usr/share/doc/opencv-doc/examples/data``).
"""

from __future__ import annotations

import argparse
import time
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hri.core.errors import InputDataError
from perception.depth.stage import DepthParams, full_width_disparity
from perception.stereo import SgbmParams, make_sgbm

OPENCV_DATA = Path("/usr/share/doc/opencv-doc/examples/data")
ALOE_NUM_DISPARITIES = 128
"""Search range [px] at the default scale 0.5: the aloe ground truth reaches 211 px at full
size, 106 px at half size (the cell's default, 64, covers depths ≥ 0.6 m of the OAK-D)."""


@dataclass(frozen=True)
class StereoAccuracy:
    """Disparity errors of one pair [px at the evaluated size] and the matcher's time [ms]."""

    scale: float
    image_size: tuple[int, int]
    num_disparities: int
    threshold_px: float
    bad_rate: float
    density: float
    bad_rate_missing_as_bad: float
    density_band: float
    """Density in the first num_disparities columns (where plain SGBM matches nothing)."""
    median_error_px: float
    mean_error_px: float
    sgbm_ms: float


def disparity_accuracy(left: NDArray[np.uint8], right: NDArray[np.uint8],
                       gt_full: NDArray[Any], *, scale: float, sgbm: SgbmParams,
                       threshold_px: float = 2.0) -> StereoAccuracy:
    """Score SGBM on a pair against full-size ground truth gt_full (H, W) [px], 0 = unknown."""
    import cv2

    if left.shape[:2] != gt_full.shape[:2] or right.shape[:2] != gt_full.shape[:2]:
        raise InputDataError(f"pair is {left.shape[1]}x{left.shape[0]} / {right.shape[1]}x"
                             f"{right.shape[0]} but the ground truth is {gt_full.shape[1]}x"
                             f"{gt_full.shape[0]}; accepted: equal sizes")
    size = (max(1, round(left.shape[1] * scale)), max(1, round(left.shape[0] * scale)))
    if scale != 1.0:
        left = np.asarray(cv2.resize(left, size, interpolation=cv2.INTER_AREA), np.uint8)
        right = np.asarray(cv2.resize(right, size, interpolation=cv2.INTER_AREA), np.uint8)
    gt = np.asarray(cv2.resize(gt_full.astype(np.float32), size,
                               interpolation=cv2.INTER_NEAREST), np.float64) * scale
    matcher = make_sgbm(sgbm)
    t0 = time.perf_counter()
    d = full_width_disparity(left, right, matcher)
    ms = (time.perf_counter() - t0) * 1e3
    known = gt > 0
    est = known & np.isfinite(d)
    err = np.abs(d.astype(np.float64) - gt)[est]
    n_known = int(known.sum())
    if n_known == 0 or err.size == 0:
        raise InputDataError("no pixel has both a ground-truth and an estimated disparity")
    bad = int((err > threshold_px).sum())
    band = np.zeros_like(known)
    band[:, :min(sgbm.min_disparity + sgbm.num_disparities, known.shape[1])] = True
    n_band = int((known & band).sum())
    return StereoAccuracy(scale=scale, image_size=size, num_disparities=sgbm.num_disparities,
                          threshold_px=threshold_px, bad_rate=bad / err.size,
                          density=err.size / n_known,
                          bad_rate_missing_as_bad=(bad + n_known - err.size) / n_known,
                          density_band=int((est & band).sum()) / n_band if n_band else 0.0,
                          median_error_px=float(np.median(err)), mean_error_px=float(err.mean()),
                          sgbm_ms=ms)


def aloe_accuracy(scale: float | None = None, num_disparities: int = ALOE_NUM_DISPARITIES,
                  data_dir: Path = OPENCV_DATA) -> StereoAccuracy:
    """Score the depth stage's SGBM on the aloe pair (defaults: the stage's scale and matcher)."""
    import cv2

    paths = [data_dir / n for n in ("aloeL.jpg", "aloeR.jpg", "aloeGT.png")]
    missing = [str(p) for p in paths if not p.is_file()]
    if missing:
        raise InputDataError(f"aloe pair not found ({', '.join(missing)}); install the Debian "
                             "package opencv-doc (tools/setup.sh does)")
    left = np.asarray(cv2.imread(str(paths[0])), dtype=np.uint8)
    right = np.asarray(cv2.imread(str(paths[1])), dtype=np.uint8)
    gt = np.asarray(cv2.imread(str(paths[2]), cv2.IMREAD_UNCHANGED))
    stage = DepthParams()
    return disparity_accuracy(left, right, gt, scale=stage.scale if scale is None else scale,
                              sgbm=replace(stage.sgbm, num_disparities=num_disparities))


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of `hri eval stereo`."""
    parser.add_argument("--scale", type=float, default=None,
                        help="working scale of the pair (default: the depth stage's, 0.5)")
    parser.add_argument("--num-disparities", type=int, default=ALOE_NUM_DISPARITIES,
                        help="SGBM search range at that scale [px], a multiple of 16")
    parser.add_argument("--data", type=Path, default=OPENCV_DATA,
                        help="folder with aloeL.jpg, aloeR.jpg, aloeGT.png")


def run(args: argparse.Namespace) -> dict[str, Any]:
    """Run the evaluation; JSON-ready result."""
    acc = aloe_accuracy(args.scale, args.num_disparities, args.data)
    out = asdict(acc)
    out["image_size"] = list(acc.image_size)
    return {"pair": "aloe (Middlebury, OpenCV sample data)", **out}
