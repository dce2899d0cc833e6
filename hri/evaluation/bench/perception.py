"""3D people benchmark: sustained skeleton rate and frame-to-skeleton latency for two views.

The Pose2Sim videos are decoded and resampled to the working resolution (480 px high,
270/272 × 480: the 640×480 class) before timing starts, so the figures measure perception
alone, not H.264 decoding. Frames are fed as fast as the pipeline takes them; latency of a
frame = the time from handing it over to its SkeletonSet; the rate counts published subject
skeletons per second of wall time; the CPU time per frame is also given, since on a shared
machine wall time mostly measures the other processes. The configuration is the same
`PeopleConfig` as `hri eval perception` (same flags and defaults), so the accuracy figures of
that command belong to the speed measured here. Stage costs (network, grouping, tracking,
triangulation, ...) are medians per frame [ms]; the image-motion stage also per view.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path
from typing import Any

import numpy as np

from hri.core.stats import summarize

TARGET_RATE_HZ = 30.0
TARGET_P99_MS = 60.0
TARGET_MOTION_MS_PER_VIEW = 3.0


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of `hri bench perception`."""
    from hri.evaluation.perception import add_pipeline_arguments

    parser.add_argument("--recording", type=Path, default=Path("datasets/pose2sim_balancing"))
    parser.add_argument("--views", default="cam01,cam04", help="two comma-separated views")
    parser.add_argument("--frames", type=int, default=100, help="frames per pass")
    parser.add_argument("--passes", type=int, default=1,
                        help="passes over the frames (the pipeline's state carries over)")
    parser.add_argument("--warmup", type=int, default=5, help="frames run before timing")
    parser.add_argument("--depth", action=argparse.BooleanOptionalAction, default=True,
                        help="also time the depth stage on the OAK-D pairs (hri.bench.depth)")
    add_pipeline_arguments(parser)


def run(args: argparse.Namespace) -> dict[str, Any]:
    """Run the benchmark; JSON-ready result."""
    from dataclasses import replace

    from hri.evaluation.bench.machine import precision_used
    from hri.evaluation.perception import options_from_args
    from perception.builder import config_json, make_estimators, make_top_down
    from perception.people import STAGES, PeoplePipeline
    from perception.recording import RigFrame, open_recording

    options = options_from_args(args)
    views = tuple(v.strip() for v in args.views.split(","))
    rec = open_recording(args.recording, views=views)
    estimators = make_estimators(options)
    top_down = make_top_down(options)
    pipe = PeoplePipeline(rec.rig, estimators, options.config, top_down=top_down)
    # decode and resample up front; the pipeline accepts frames already at working size
    import cv2

    frames: list[RigFrame] = []
    for f in rec.frames(stop=args.frames):
        small = {}
        for cam in pipe.cameras:
            small[cam.name] = np.asarray(cv2.resize(f.views[cam.name], cam.image_size,
                                                    interpolation=cv2.INTER_AREA), np.uint8)
        frames.append(replace(f, views=small))
    if not frames:
        return {"ok": False, "error": "no frames could be read"}

    for f in frames[: args.warmup]:
        pipe.step(f)
    pipe.close()
    # fresh state, warm networks
    pipe = PeoplePipeline(rec.rig, estimators, options.config, top_down=top_down)

    latency: list[float] = []
    stages: dict[str, list[float]] = {s: [] for s in STAGES}
    published = 0
    subject_frames = 0
    t_start = time.perf_counter()
    cpu_start = time.process_time()
    period = 1.0 / rec.info.fps
    for p in range(args.passes):
        for f in frames:
            # later passes continue the clock so the Kalman filters see increasing stamps
            frame = replace(f, stamp_s=f.stamp_s + p * len(frames) * period)
            t0 = time.perf_counter()
            res = pipe.step(frame)
            latency.append(time.perf_counter() - t0)
            for s, ms in res.stages_ms.items():
                stages[s].append(ms)
            published += len(res.skeletons.skeletons)
            subject_frames += any(s.track_id == res.subject_id
                                  for s in res.skeletons.skeletons)
    wall = time.perf_counter() - t_start
    cpu_ms = 1e3 * (time.process_time() - cpu_start) / max(1, len(latency))
    pipe.close()
    lat = summarize(latency, 1e3)
    rate = subject_frames / wall
    depth: dict[str, Any] | None = None
    if args.depth:
        from hri.evaluation.bench.depth import measure_depth_stage

        depth = measure_depth_stage()
    return {
        "views": list(views),
        "image_size_px": {c.name: list(c.image_size) for c in pipe.cameras},
        "frames": len(latency),
        "skeleton_rate_hz": rate,
        "frame_rate_hz": len(latency) / wall,
        "skeletons_published": published,
        "latency_ms": {"p50": lat["p50"], "p90": lat["p90"], "p99": lat["p99"],
                       "max": lat["max"]},
        "stages_ms": {s: float(np.median(v)) if v else 0.0 for s, v in stages.items()},
        # the image-motion stage (flow, displacements) per view and frame [ms]
        "motion_ms_per_view": {"p50": float(np.median(stages["motion"])) / len(views),
                               "p99": float(np.percentile(stages["motion"], 99)) / len(views),
                               "target": TARGET_MOTION_MS_PER_VIEW},
        "stages_ms_p99": {s: float(np.percentile(v, 99)) if v else 0.0
                          for s, v in stages.items()},
        "counters": dict(pipe.counters),
        # CPU time of this process per frame (all its threads) is far less sensitive to other
        # processes on a shared machine than wall time; cores / cpu time bounds the rate.
        "cpu_ms_per_frame": cpu_ms,
        "rate_bound_hz_on_cpus": {"cpus": os.cpu_count(),
                                  "hz": 1e3 * (os.cpu_count() or 1) / cpu_ms if cpu_ms else None},
        "load_average_1min": os.getloadavg()[0],
        "cpu_count": os.cpu_count(),
        # the same dict as `hri eval perception` reports: one configuration, both figures
        "config": config_json(options),
        "precision_used": precision_used(estimators[0].backend),
        "crop_precision_used": top_down[0].net.precision_used if top_down else None,
        "depth_stage": depth,
        "targets": {"skeleton_rate_hz": TARGET_RATE_HZ, "latency_p99_ms": TARGET_P99_MS,
                    "met": bool(rate >= TARGET_RATE_HZ and lat["p99"] <= TARGET_P99_MS)},
        "ok": True,
    }
