"""`hri eval cell`: the accuracy of a cell's own perception stage, as its daemon runs it.

`hri eval perception` scores an operating point of the tracking stage on the recording's
frames once, at its full rate. A cell runs something else: its ``[source]`` shrinks the frames
(``image_scale``) and loops the recording (``loop``), its ``[perception]`` runs the network on
every n-th frame (``every``) with its own input size, threads and Kalman settings. The
keypoint bounds the cell's safety node applies (`control.safety.calibration`, from a
perception profile) are only as good as the errors they were calibrated on, so this
evaluation builds the stage exactly as the perception node does (`nodes.perception.
run_options`, `RecordingSource`), plays ``ticks`` source frames of the looped recording and
hands every ``every``-th to it, and scores the subject against the reference skeleton (the
JSON of `hri eval perception`, plus a ``cell`` block). The scored skeleton is the published one
nearest the reference, whatever its track (`hri.evaluation.perception.score`,
``subject="nearest"``): the safety node treats every skeleton alike. `tools/perception_profile.py
--eval` turns it into the cell's profile (``[safety].profile``).

Looping: a ``bounce`` loop plays the recording backwards after each pass, so a frame shown
backwards has the reference velocity negated; at each reversal the played motion turns
round within one frame, which no person does and which no filter follows. Frames within
``settle_s`` after a reversal (or a ``restart`` jump) are stepped but not scored.
"""

from __future__ import annotations

import argparse
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from hri.core.errors import ConfigError

DEFAULT_TICKS = 1200
"""Source frames played by default (20 s of the 60 fps recording: 600 frames at every = 2)."""
DEFAULT_SETTLE_S = 0.5
"""Play time [s] after a loop reversal whose frames are not scored (module docstring)."""


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of `hri eval cell`."""
    parser.add_argument("--config", type=Path, default=Path("configs/cell.toml"),
                        help="the cell's TOML (its [source] and [perception] are evaluated)")
    parser.add_argument("--ticks", type=int, default=DEFAULT_TICKS,
                        help=f"source frames to play, looped as the cell loops them "
                             f"(default {DEFAULT_TICKS})")
    parser.add_argument("--settle-s", type=float, default=DEFAULT_SETTLE_S,
                        help="play time after a loop reversal that is not scored [s]")


def played_frames(source: Any, every: int, ticks: int, settle_s: float,
                  offset: int = 0) -> Iterator[Any]:
    """Yield the `PlayedFrame`s perception sees from a `RecordingSource`: every n-th tick.

    offset: the recording's `reference_frame_offset` (video frame i shows reference row
    i + offset).

    A frame is scored unless it lies within settle_s of play time after the play direction or
    position jumped (a bounce reversal or a restart).
    """
    from hri.evaluation.perception import PlayedFrame

    last_index: int | None = None
    last_direction = 1
    jumped_at = -float("inf")
    for item in source:
        if item.tick >= ticks:
            return
        index = item.frame.frame_index
        if last_index is not None and (item.direction != last_direction
                                       or index != last_index + item.direction):
            jumped_at = item.frame.stamp_s
        last_index, last_direction = index, item.direction
        if item.tick % every:
            continue
        yield PlayedFrame(item.frame, index + offset, item.direction,
                          scored=item.frame.stamp_s - jumped_at > settle_s)


def evaluate_cell(config_path: Path, ticks: int = DEFAULT_TICKS,
                  settle_s: float = DEFAULT_SETTLE_S) -> dict[str, Any]:
    """Run the cell's perception stage over its looped recording; return the eval JSON."""
    from hri.evaluation.perception import check_reference, score
    from hri.pipeline.config import load_cell_config
    from hri.pipeline.nodes.perception import run_options, warm_up
    from hri.pipeline.nodes.source import RecordingSource
    from perception.builder import make_estimators, make_top_down
    from perception.people import PeoplePipeline

    if ticks < 1:
        raise ConfigError(f"--ticks must be >= 1, got {ticks}")
    if not settle_s >= 0.0:
        raise ConfigError(f"--settle-s must be >= 0 s, got {settle_s}")
    cfg = load_cell_config(config_path)
    if cfg.source.kind != "recording":
        raise ConfigError(f"{config_path}: [source].kind is {cfg.source.kind!r}; `hri eval "
                          "cell` needs a recording with a reference skeleton (accepted: "
                          "'recording')")
    if cfg.perception.detector != "people":
        raise ConfigError(f"{config_path}: [perception].detector is "
                          f"{cfg.perception.detector!r}; `hri eval cell` scores the tracking "
                          "stage (accepted: 'people')")
    src = RecordingSource(cfg.source.path, views=cfg.perception.views or cfg.source.views,
                          loop=cfg.source.loop, image_scale=cfg.source.image_scale)
    check_reference(src.recording)
    every = cfg.perception.every
    options = run_options(cfg.perception, frame_gap_s=every / src.fps,
                          n_views=len(src.rig.names))
    estimators = make_estimators(options)
    warm_up(estimators, cfg.perception)
    with PeoplePipeline(src.rig, estimators, options.config,
                        top_down=make_top_down(options)) as pipe:
        result = score(src.recording, pipe, options,
                       played_frames(src, every, ticks, settle_s,
                                     src.recording.info.reference_frame_offset),
                       subject="nearest")
    result["views"] = list(src.views)
    result["cell"] = {
        "config": str(config_path), "ticks": ticks, "every": every,
        "network_every": cfg.perception.network_every,
        "sample_rate_hz": src.fps / every, "loop": cfg.source.loop,
        "image_scale": cfg.source.image_scale, "settle_s": settle_s,
        "loops_played": src.report.loops,
        "kalman_accel_std": cfg.perception.kalman_accel_std,
        "kalman_max_age_gaps": cfg.perception.kalman_max_age_gaps,
    }
    return result


def run(args: argparse.Namespace) -> dict[str, Any]:
    """Run `hri eval cell` and return its JSON result."""
    return evaluate_cell(args.config, args.ticks, args.settle_s)
