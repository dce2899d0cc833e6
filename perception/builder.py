"""Building the people pipeline's pose estimators: shared by the node, evaluation and benchmarks.

`RunOptions` names what is built (backend, precisions, threads, workers and the `PeopleConfig`);
`config_json` and `people_config_digest` record it beside every measurement, so a profile or
a benchmark measured with other settings is noticed.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from typing import Any

from hri.core.errors import InputDataError, choices
from perception.people import PROFILES, PeopleConfig
from perception.pose.backend import BackendName, Precision, make_backend
from perception.pose.estimator import InputSize, PoseEstimator
from perception.pose.movenet import (
    CROP_PRECISIONS,
    KEYPOINT_BACKENDS,
    CropPrecision,
    TopDownEstimator,
    make_keypoint_net,
)


@dataclass(frozen=True)
class RunOptions:
    """How the pipeline is built: backend, threads, configuration.

    precision: the networks' OpenVINO precision; crop_precision: the top-down crop network's
    when it differs ("int8": the INT8 model), None = `precision`.
    """

    backend: BackendName = "openvino"
    precision: Precision = "bf16"
    threads: int = 1
    workers: int = 2
    config: PeopleConfig = PeopleConfig()
    crop_precision: CropPrecision | None = None

    def __post_init__(self) -> None:
        if self.crop_precision is not None and self.crop_precision not in CROP_PRECISIONS:
            raise InputDataError(f"RunOptions.crop_precision {self.crop_precision!r}; "
                                 f"accepted: {choices(CROP_PRECISIONS)} or None")

    @property
    def keypoint_precision(self) -> CropPrecision:
        """The precision the top-down crop network runs at."""
        return self.precision if self.crop_precision is None else self.crop_precision


def make_estimator(options: RunOptions) -> PoseEstimator:
    """Build one pose estimator of a configuration (backend, threads, network input size)."""
    cfg = options.config
    backend = make_backend(options.backend, intra_op_num_threads=options.threads,
                           precision=options.precision)
    return PoseEstimator(backend, InputSize(cfg.input_width, cfg.input_height,
                                            step=cfg.input_step), flip=cfg.flip)


def make_estimators(options: RunOptions) -> list[PoseEstimator]:
    """One estimator per worker thread."""
    if options.workers < 1 or options.threads < 1:
        raise InputDataError(f"workers = {options.workers}, threads = {options.threads}; "
                             "accepted: both >= 1")
    return [make_estimator(options) for _ in range(options.workers)]


def make_top_down(options: RunOptions) -> list[TopDownEstimator]:
    """One top-down crop estimator per worker when the configuration takes MoveNet keypoints.

    The crop network runs on the configuration's backend (ONNX Runtime for "torch", which
    has no MoveNet) with the same threads, at `options.keypoint_precision`.
    """
    if options.config.keypoints != "movenet":
        return []
    name = options.backend if options.backend in KEYPOINT_BACKENDS else "onnx"
    return [TopDownEstimator(make_keypoint_net(name, threads=options.threads,
                                               precision=options.keypoint_precision),
                             options.config.crop) for _ in range(options.workers)]


def config_json(options: RunOptions) -> dict[str, Any]:
    """Return the configuration of a run as JSON (the same dict in eval and bench results)."""
    c = options.config
    return {"profile": next((n for n, p in PROFILES.items() if p == c), "custom"),
            "backend": options.backend, "precision": options.precision,
            "crop_precision": options.keypoint_precision,
            "threads": options.threads, "workers": options.workers,
            "image_height": c.image_height, "input_size": [c.input_width, c.input_height],
            "flip": c.flip, "schedule": c.schedule, "full_every": c.full_every,
            "keypoints": c.keypoints, "crop_scale": c.crop.scale,
            "network_every": c.network_every, "motion": c.motion is not None,
            "kcf_scale": c.tracking.kcf_scale, "fragment_gate_px": c.fragment_gate_px,
            "people_config_sha256": people_config_digest(c)}


def people_config_digest(config: PeopleConfig) -> str:
    """Return a digest of every field of a `PeopleConfig` (nested ones included).

    Measurements made with one configuration (the safety suite's perception profile) record
    it, so a changed configuration is noticed.
    """
    return hashlib.sha256(repr(config).encode()).hexdigest()
