"""The depth stage's cost per frame on real OAK-D pairs (part of `hri bench perception`).

Each rectified 640x480 pair of ``datasets/stereodemo_oakd`` goes through the stage with the
cell defaults (`hri.pipeline.config.DepthConfig`: SGBM on the pair shrunk to 320x240, the
world cloud voxel-down-sampled by open3d), ``repeats`` times, after one warm-up pass;
reported per frame [ms]: the whole stage, SGBM and the cloud, and the CPU time.
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

import numpy as np

from hri.core.paths import data_dir
from hri.core.stats import summarize


def measure_depth_stage(pairs_dir: Path | None = None, repeats: int = 5) -> dict[str, Any]:
    """Time the depth stage on every pair of ``pairs_dir`` (manifest.json) ``repeats`` times.

    pairs_dir: default the data sets' ``stereodemo_oakd`` (`hri.core.paths.data_dir`).
    """
    import cv2

    from hri.pipeline.config import DepthConfig
    from hri.pipeline.depth import depth_params
    from perception.calibration import load_calibration
    from perception.depth.stage import DepthStage

    if pairs_dir is None:
        pairs_dir = data_dir() / "stereodemo_oakd"
    manifest = json.loads((pairs_dir / "manifest.json").read_text())
    rig = load_calibration(pairs_dir / manifest["calibration"])
    read = [(cv2.imread(str(pairs_dir / f"{n}_left.png")),
             cv2.imread(str(pairs_dir / f"{n}_right.png"))) for n in manifest["pairs"]]
    pairs = [(np.asarray(a, np.uint8), np.asarray(b, np.uint8)) for a, b in read
             if a is not None and b is not None]
    if not pairs:
        return {"ok": False, "error": f"no stereo pair readable in {pairs_dir} (run "
                "`python datasets/build.py`)"}
    stage = DepthStage(rig, depth_params(DepthConfig()))
    for a, b in pairs:
        stage(a, b, stamp_s=0.0, frame_index=0)
    total, sgbm, points, valid = [], [], [], []
    cpu0 = time.process_time()
    for k in range(repeats):
        for a, b in pairs:
            t0 = time.perf_counter()
            res = stage(a, b, stamp_s=float(k), frame_index=k)
            total.append(time.perf_counter() - t0)
            sgbm.append(res.sgbm_s)
            points.append(res.points_s)
            valid.append(res.cloud.valid_fraction)
    cpu_ms = 1e3 * (time.process_time() - cpu0) / len(total)
    t = summarize(total, 1e3)
    return {"pairs": len(pairs), "frames": len(total),
            "image_size_px": list(rig.cameras[0].image_size),
            "working_size_px": list(stage.working.image_size),
            "ms_per_frame": {"p50": t["p50"], "p90": t["p90"], "p99": t["p99"]},
            "sgbm_ms_p50": summarize(sgbm, 1e3)["p50"],
            "cloud_ms_p50": summarize(points, 1e3)["p50"],
            "cpu_ms_per_frame": cpu_ms,
            "valid_fraction_p50": summarize(valid)["p50"], "ok": True}
