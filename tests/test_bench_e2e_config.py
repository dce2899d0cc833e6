"""`hri bench e2e` measures the cell it is given: --config's perception, options overriding it."""

from __future__ import annotations

import argparse
from pathlib import Path

import pytest

from hri.core.errors import ConfigError
from hri.evaluation.bench.e2e import add_arguments, bench_config

REPO = Path(__file__).resolve().parents[1]
needs_videos = pytest.mark.skipif(
    not (REPO / "datasets" / "pose2sim_balancing" / "videos" / "cam04.mp4").is_file(),
    reason="run `python datasets/build.py` (tools/setup.sh does) to build the videos")


def _args(*argv: str) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    add_arguments(parser)
    return parser.parse_args(list(argv))


@needs_videos
def test_the_default_is_two_views_at_30_hz_alternating() -> None:
    cfg, hz = bench_config(_args())
    assert hz == 30.0 and cfg.perception.every == 2
    assert cfg.perception.views == ("cam01", "cam03")
    assert cfg.perception.schedule == "alternate" and cfg.perception.detector == "people"


@needs_videos
def test_a_cell_configuration_is_measured_as_configured() -> None:
    cfg, hz = bench_config(_args("--config", str(REPO / "configs" / "cell.toml")))
    # the demo cell: every 2nd frame of 60 fps, all four views, the networks on all of them
    # every 3rd frame, quarter-size frames
    assert hz == pytest.approx(30.0) and cfg.perception.every == 2
    assert cfg.perception.network_every == 3
    assert cfg.perception.views == ("cam01", "cam02", "cam03", "cam04")
    assert cfg.perception.schedule == "all" and cfg.source.image_scale == 0.25
    over, hz = bench_config(_args("--config", str(REPO / "configs" / "cell.toml"),
                                  "--rate-hz", "20", "--views", "cam01,cam04"))
    assert hz == pytest.approx(20.0) and over.perception.views == ("cam01", "cam04")
    assert over.perception.schedule == "all"  # not given: the cell's


def test_config_and_depth_together_are_refused() -> None:
    with pytest.raises(ConfigError, match="--config and --depth"):
        bench_config(_args("--config", "configs/cell.toml", "--depth"))
